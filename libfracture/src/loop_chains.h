// Directed edges chained into closed loops, for caps: the plane cutter's loops in one
// plane and an open surface's loops on a Voronoi face. Key is a vertex index or a
// named point (ordered, with Key{} the least).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace shardkit::fracture::detail {

// The edges of the chains that close; chains that cannot (the cut ran into an open
// boundary) are dropped and counted in open_chains, closed ones in loops.
template <class Key>
std::vector<std::array<Key, 2>> closed_loops(std::vector<std::array<Key, 2>> edges, std::size_t& open_chains,
                                             std::size_t& loops) {
  using Edge = std::array<Key, 2>;
  std::sort(edges.begin(), edges.end());
  std::vector<bool> used(edges.size(), false);
  auto next_unused = [&](const Key& from) -> std::ptrdiff_t {
    auto it = std::lower_bound(edges.begin(), edges.end(), Edge{from, Key{}});
    for (; it != edges.end() && (*it)[0] == from; ++it)
      if (!used[it - edges.begin()]) return it - edges.begin();
    return -1;
  };
  // Chains that can only be open start where a point has more out- than in-edges:
  // walked first, one open chain is counted once.
  std::vector<std::pair<Key, int>> balance;
  for (const Edge& e : edges) {
    balance.push_back({e[0], 1});
    balance.push_back({e[1], -1});
  }
  std::sort(balance.begin(), balance.end());
  std::vector<Key> starts;
  for (std::size_t i = 0; i < balance.size();) {
    int net = 0;
    std::size_t j = i;
    for (; j < balance.size() && balance[j].first == balance[i].first; ++j) net += balance[j].second;
    for (int k = 0; k < net; ++k) starts.push_back(balance[i].first);
    i = j;
  }
  for (const Edge& e : edges) starts.push_back(e[0]);

  std::vector<Edge> closed;
  for (const Key& start : starts) {
    std::ptrdiff_t first = next_unused(start);
    if (first < 0) continue;
    std::vector<std::ptrdiff_t> chain;
    Key at = start;
    for (std::ptrdiff_t e = first; e >= 0; e = next_unused(at)) {
      used[e] = true;
      chain.push_back(e);
      at = edges[e][1];
      if (at == start) break;
    }
    if (at != start) {
      ++open_chains;
      continue;
    }
    ++loops;
    for (std::ptrdiff_t e : chain) closed.push_back(edges[e]);
  }
  return closed;
}

}  // namespace shardkit::fracture::detail
