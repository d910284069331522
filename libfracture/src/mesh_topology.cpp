#include "mesh_topology.h"

#include <algorithm>
#include <numeric>

namespace shardkit::fracture::detail {
namespace {

// One directed edge of a triangle, bucketed under its lower vertex.
struct HalfEdge {
  std::uint32_t other;  // the higher vertex
  std::uint32_t face;   // index into the face list
  bool forward;         // lower -> higher in the triangle's winding
};

// Half-edges grouped by lower vertex (a counting sort: linear time, deterministic).
struct EdgeBuckets {
  std::vector<std::uint32_t> start;  // vertex_count + 1 offsets
  std::vector<HalfEdge> edges;
};

EdgeBuckets bucket_edges(const std::vector<Triangle>& triangles, const std::vector<std::uint32_t>* faces,
                         std::size_t vertex_count) {
  const std::size_t n = faces ? faces->size() : triangles.size();
  auto tri = [&](std::size_t i) -> const Triangle& { return triangles[faces ? (*faces)[i] : i]; };
  EdgeBuckets b;
  b.start.assign(vertex_count + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Triangle& t = tri(i);
    ++b.start[std::min(t[0], t[1]) + 1];
    ++b.start[std::min(t[1], t[2]) + 1];
    ++b.start[std::min(t[2], t[0]) + 1];
  }
  std::partial_sum(b.start.begin(), b.start.end(), b.start.begin());
  b.edges.resize(3 * n);
  std::vector<std::uint32_t> fill(b.start.begin(), b.start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const Triangle& t = tri(i);
    for (int c = 0; c < 3; ++c) {
      std::uint32_t u = t[c], v = t[c == 2 ? 0 : c + 1];
      std::uint32_t lo = std::min(u, v), hi = std::max(u, v);
      b.edges[fill[lo]++] = {hi, static_cast<std::uint32_t>(i), u == lo};
    }
  }
  return b;
}

// Sorts each bucket so half-edges with the same endpoints are adjacent. Buckets hold
// a handful of edges, where an insertion sort beats std::sort's set-up; fans with
// many spokes fall back to std::sort.
void sort_buckets(EdgeBuckets& b) {
  auto less = [](const HalfEdge& x, const HalfEdge& y) {
    return x.other != y.other ? x.other < y.other : x.face < y.face;
  };
  HalfEdge* e = b.edges.data();
  for (std::size_t v = 0; v + 1 < b.start.size(); ++v) {
    const std::uint32_t first = b.start[v], last = b.start[v + 1];
    if (last - first > 16) {
      std::sort(e + first, e + last, less);
      continue;
    }
    for (std::uint32_t i = first + 1; i < last; ++i) {
      HalfEdge x = e[i];
      std::uint32_t j = i;
      for (; j > first && less(x, e[j - 1]); --j) e[j] = e[j - 1];
      e[j] = x;
    }
  }
}

// Calls visit(first, last) for each run of half-edges with the same endpoints
// (buckets already sorted).
template <class Visit>
void for_each_edge(const EdgeBuckets& b, Visit visit) {
  for (std::size_t v = 0; v + 1 < b.start.size(); ++v) {
    auto first = b.edges.begin() + b.start[v], last = b.edges.begin() + b.start[v + 1];
    for (auto run = first; run != last;) {
      auto end = std::find_if(run, last, [&](const HalfEdge& e) { return e.other != run->other; });
      visit(run, end);
      run = end;
    }
  }
}

struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

std::uint32_t label(const std::vector<Triangle>& triangles, const std::vector<std::uint32_t>* faces,
                    std::size_t vertex_count, std::vector<std::uint32_t>& labels) {
  const std::size_t n = faces ? faces->size() : triangles.size();
  EdgeBuckets b = bucket_edges(triangles, faces, vertex_count);
  sort_buckets(b);
  UnionFind sets(n);
  for_each_edge(b, [&](auto first, auto last) {
    if (last - first == 2 && first[0].forward != first[1].forward) sets.unite(first[0].face, first[1].face);
  });
  labels.assign(n, 0);
  std::vector<std::uint32_t> root_label(n, 0xffffffffu);
  std::uint32_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t r = sets.find(static_cast<std::uint32_t>(i));
    if (root_label[r] == 0xffffffffu) root_label[r] = count++;
    labels[i] = root_label[r];
  }
  return count;
}

void count_edge(EdgeCounts& counts, std::ptrdiff_t uses, bool opposite) {
  if (uses == 1) ++counts.boundary;
  else if (uses > 2 || !opposite) ++counts.non_manifold;
}

}  // namespace

EdgeCounts count_edges(const std::vector<Triangle>& triangles, std::size_t vertex_count) {
  EdgeBuckets b = bucket_edges(triangles, nullptr, vertex_count);
  sort_buckets(b);
  EdgeCounts counts;
  for_each_edge(b, [&](auto first, auto last) {
    count_edge(counts, last - first, last - first == 2 && first[0].forward != first[1].forward);
  });
  return counts;
}

Topology analyze_topology(const std::vector<Triangle>& triangles, std::size_t vertex_count) {
  Topology topo;
  EdgeBuckets b = bucket_edges(triangles, nullptr, vertex_count);
  sort_buckets(b);
  UnionFind sets(triangles.size());
  // One pass: manifold edges join their two triangles; the rest (boundary and
  // non-manifold edges, rare) are kept to be judged once components are known.
  std::vector<std::pair<std::size_t, std::size_t>> irregular;  // [first, last) into b.edges
  for_each_edge(b, [&](auto first, auto last) {
    if (last - first == 2 && first[0].forward != first[1].forward) {
      sets.unite(first[0].face, first[1].face);
      return;
    }
    count_edge(topo.total, last - first, false);
    irregular.push_back({static_cast<std::size_t>(first - b.edges.begin()), static_cast<std::size_t>(last - b.edges.begin())});
  });
  topo.labels.assign(triangles.size(), 0);
  std::vector<std::uint32_t> root_label(triangles.size(), 0xffffffffu);
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    std::uint32_t r = sets.find(static_cast<std::uint32_t>(i));
    if (root_label[r] == 0xffffffffu) root_label[r] = topo.count++;
    topo.labels[i] = root_label[r];
  }
  topo.component_edges.assign(topo.count, EdgeCounts{});
  // Each component judges an edge by its own half-edges: two solids that touch along
  // an edge are each closed once extracted.
  std::vector<std::pair<std::uint32_t, bool>> uses;  // (component, forward)
  for (auto [first, last] : irregular) {
    uses.clear();
    for (std::size_t e = first; e < last; ++e) uses.push_back({topo.labels[b.edges[e].face], b.edges[e].forward});
    std::sort(uses.begin(), uses.end());
    for (std::size_t i = 0; i < uses.size();) {
      std::size_t j = i;
      while (j < uses.size() && uses[j].first == uses[i].first) ++j;
      bool opposite = j - i == 2 && uses[i].second != uses[i + 1].second;
      count_edge(topo.component_edges[uses[i].first], static_cast<std::ptrdiff_t>(j - i), opposite);
      i = j;
    }
  }
  return topo;
}

std::uint32_t label_components(const std::vector<Triangle>& triangles, std::size_t vertex_count,
                               std::vector<std::uint32_t>& labels) {
  return label(triangles, nullptr, vertex_count, labels);
}

std::uint32_t label_components(const std::vector<Triangle>& triangles, const std::vector<std::uint32_t>& faces,
                               std::size_t vertex_count, std::vector<std::uint32_t>& labels) {
  return label(triangles, &faces, vertex_count, labels);
}

}  // namespace shardkit::fracture::detail
