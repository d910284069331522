#include "mesh_topology.h"

#include <algorithm>
#include <array>
#include <memory>
#include <numeric>

#include "shardkit/parallel.h"

namespace shardkit::fracture::detail {
namespace {

// One directed edge of a triangle, bucketed under its lower vertex.
// Eight bytes: the face index and the direction share a word, so the bucketing and
// sorting move a third less memory (faces stay below 2^31, the parts limit's far side).
struct HalfEdge {
  std::uint32_t other;     // the higher vertex
  std::uint32_t face_dir;  // face index << 1 | (lower -> higher in the triangle's winding)
  std::uint32_t face() const { return face_dir >> 1; }
  bool forward() const { return (face_dir & 1) != 0; }
};

// Half-edges grouped by lower vertex (a counting sort: linear time, deterministic).
struct EdgeBuckets {
  std::vector<std::uint32_t> start;  // vertex_count + 1 offsets
  // Left uninitialised until filled: zeroing ten megabytes first took 0.8 ms on igea.
  std::unique_ptr<HalfEdge[]> edges;
};

// The three half-edges of triangle t, each under its lower vertex.
template <class Emit>
void triangle_edges(const Triangle& t, Emit emit) {
  for (int c = 0; c < 3; ++c) {
    const std::uint32_t u = t[c], v = t[c == 2 ? 0 : c + 1];
    emit(std::min(u, v), std::max(u, v), u < v);
  }
}

// Large meshes are bucketed in triangle blocks, each counting and placing its own
// half-edges; block b's edges follow blocks 0..b-1's in every bucket, so each bucket
// holds its edges in triangle order, as the one-block pass gives them, so the result
// does not depend on the block count. It follows the size (at most kMaxBlocks, so the
// counts stay 32 bytes a vertex), and one thread takes one block, which spares it
// the blocks' prefix pass.
constexpr std::size_t kTrianglesPerBlock = 32768;
constexpr std::size_t kMaxBlocks = 8;
constexpr std::size_t kVerticesPerRange = 16384;

EdgeBuckets bucket_edges(const std::vector<Triangle>& triangles, const std::vector<std::uint32_t>* faces,
                         std::size_t vertex_count, const Parallel& parallel) {
  const std::size_t n = faces ? faces->size() : triangles.size();
  auto tri = [&](std::size_t i) -> const Triangle& { return triangles[faces ? (*faces)[i] : i]; };
  const std::size_t blocks =
      parallel.threads() < 2 ? 1 : std::clamp<std::size_t>(n / kTrianglesPerBlock, 1, kMaxBlocks);
  const std::size_t per_block = (n + blocks - 1) / std::max<std::size_t>(blocks, 1);
  auto block_range = [&](std::size_t b) { return std::pair{std::min(n, b * per_block), std::min(n, (b + 1) * per_block)}; };
  // counts[b][v]: block b's half-edges under vertex v, then where they start.
  std::vector<std::vector<std::uint32_t>> at(blocks, std::vector<std::uint32_t>(vertex_count, 0));
  parallel.for_each(blocks, [&](std::size_t b) {
    std::uint32_t* count = at[b].data();
    const auto [begin, end] = block_range(b);
    for (std::size_t i = begin; i < end; ++i)
      triangle_edges(tri(i), [&](std::uint32_t lo, std::uint32_t, bool) { ++count[lo]; });
  });
  EdgeBuckets out;
  out.start.assign(vertex_count + 1, 0);
  // Two passes over vertex ranges: each range's total, then (after a scan of the
  // totals) every bucket's start and every block's place within it.
  const std::size_t ranges = (vertex_count + kVerticesPerRange - 1) / kVerticesPerRange;
  std::vector<std::uint32_t> range_start(ranges + 1, 0);
  parallel.for_blocks(vertex_count, kVerticesPerRange, [&](std::size_t v0, std::size_t v1) {
    std::uint32_t total = 0;
    for (std::size_t v = v0; v < v1; ++v)
      for (std::size_t b = 0; b < blocks; ++b) total += at[b][v];
    range_start[v0 / kVerticesPerRange + 1] = total;
  });
  std::partial_sum(range_start.begin(), range_start.end(), range_start.begin());
  parallel.for_blocks(vertex_count, kVerticesPerRange, [&](std::size_t v0, std::size_t v1) {
    std::uint32_t running = range_start[v0 / kVerticesPerRange];
    for (std::size_t v = v0; v < v1; ++v) {
      out.start[v] = running;
      for (std::size_t b = 0; b < blocks; ++b) {
        const std::uint32_t count = at[b][v];
        at[b][v] = running;
        running += count;
      }
    }
  });
  out.start[vertex_count] = static_cast<std::uint32_t>(3 * n);
  out.edges.reset(new HalfEdge[3 * n]);
  parallel.for_each(blocks, [&](std::size_t b) {
    std::uint32_t* fill = at[b].data();
    const auto [begin, end] = block_range(b);
    for (std::size_t i = begin; i < end; ++i)  // a plain variable: clang 14 cannot capture a binding
      triangle_edges(tri(i), [&](std::uint32_t lo, std::uint32_t hi, bool forward) {
        out.edges[fill[lo]++] = {hi, static_cast<std::uint32_t>(i) << 1 | std::uint32_t{forward}};
      });
  });
  return out;
}

// Sorts each bucket so half-edges with the same endpoints are adjacent. Buckets hold
// a handful of edges, where an insertion sort beats std::sort's set-up; fans with
// many spokes fall back to std::sort.
void sort_bucket_range(EdgeBuckets& b, std::size_t v0, std::size_t v1) {
  auto less = [](const HalfEdge& x, const HalfEdge& y) {
    return x.other != y.other ? x.other < y.other : x.face_dir < y.face_dir;  // by face (each once)
  };
  HalfEdge* e = b.edges.get();
  for (std::size_t v = v0; v < v1; ++v) {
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

void sort_buckets(EdgeBuckets& b, const Parallel& parallel) {
  parallel.for_blocks(b.start.size() - 1, kVerticesPerRange, [&](std::size_t v0, std::size_t v1) {
    sort_bucket_range(b, v0, v1);
  });
}

// Calls visit(first, last) for each run of half-edges with the same endpoints
// (buckets already sorted).
template <class Visit>
void for_each_edge(const EdgeBuckets& b, std::size_t v0, std::size_t v1, Visit visit) {
  for (std::size_t v = v0; v < v1; ++v) {
    const HalfEdge *first = b.edges.get() + b.start[v], *last = b.edges.get() + b.start[v + 1];
    for (auto run = first; run != last;) {
      auto end = std::find_if(run, last, [&](const HalfEdge& e) { return e.other != run->other; });
      visit(run, end);
      run = end;
    }
  }
}

template <class Visit>
void for_each_edge(const EdgeBuckets& b, Visit visit) {
  for_each_edge(b, 0, b.start.size() - 1, visit);
}

bool manifold(const HalfEdge* first, const HalfEdge* last) {
  return last - first == 2 && first[0].forward() != first[1].forward();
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
  const Parallel one(1);
  EdgeBuckets b = bucket_edges(triangles, faces, vertex_count, one);
  sort_buckets(b, one);
  UnionFind sets(n);
  for_each_edge(b, [&](auto first, auto last) {
    if (manifold(first, last)) sets.unite(first[0].face(), first[1].face());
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
  const Parallel one(1);
  EdgeBuckets b = bucket_edges(triangles, nullptr, vertex_count, one);
  sort_buckets(b, one);
  EdgeCounts counts;
  for_each_edge(b, [&](auto first, auto last) {
    count_edge(counts, last - first, manifold(first, last));
  });
  return counts;
}

Topology analyze_topology(const std::vector<Triangle>& triangles, std::size_t vertex_count,
                          const Parallel& parallel) {
  Topology topo;
  EdgeBuckets b = bucket_edges(triangles, nullptr, vertex_count, parallel);
  sort_buckets(b, parallel);
  // Vertex ranges in parallel: each lists its manifold edges' face pairs and its
  // other edges (boundary and non-manifold, rare, judged once components are known);
  // the lists are then taken in range order, the order of one pass over the buckets.
  struct RangeEdges {
    std::vector<std::array<std::uint32_t, 2>> joins;
    std::vector<std::pair<std::size_t, std::size_t>> irregular;  // [first, last) into b.edges
    EdgeCounts counts;
  };
  const std::size_t vertices = b.start.size() - 1;
  std::vector<RangeEdges> ranges((vertices + kVerticesPerRange - 1) / kVerticesPerRange);
  parallel.for_blocks(vertices, kVerticesPerRange, [&](std::size_t v0, std::size_t v1) {
    RangeEdges& r = ranges[v0 / kVerticesPerRange];
    r.joins.reserve((b.start[v1] - b.start[v0]) / 2);
    for_each_edge(b, v0, v1, [&](const HalfEdge* first, const HalfEdge* last) {
      if (manifold(first, last)) {
        r.joins.push_back({first[0].face(), first[1].face()});
        return;
      }
      count_edge(r.counts, last - first, false);
      r.irregular.push_back({static_cast<std::size_t>(first - b.edges.get()), static_cast<std::size_t>(last - b.edges.get())});
    });
  });
  UnionFind sets(triangles.size());
  std::vector<std::pair<std::size_t, std::size_t>> irregular;
  for (const RangeEdges& r : ranges) {
    for (const auto& [f, g] : r.joins) sets.unite(f, g);
    topo.total.boundary += r.counts.boundary;
    topo.total.non_manifold += r.counts.non_manifold;
    irregular.insert(irregular.end(), r.irregular.begin(), r.irregular.end());
  }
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
    for (std::size_t e = first; e < last; ++e) uses.push_back({topo.labels[b.edges[e].face()], b.edges[e].forward()});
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
