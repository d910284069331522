// Vertices renumbered in order of first use by a list of corners: what compacting a
// mesh needs. The numbering is one cheap pass; the copies it drives run in parallel.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>


namespace shardkit::fracture::detail {

struct FirstUse {
  static constexpr std::uint32_t kUnused = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> renumber;  // old vertex -> new index, kUnused when no corner uses it
  std::vector<std::uint32_t> order;     // new index -> old vertex
};

// corner(k) is the vertex of corner k, for k < corners. One pass in corner order:
// a parallel version (atomic first-corner minima, then counts and a scan) measured
// slower on two cores than this pass, which only reads corners and writes two arrays.
template <class Corner>
FirstUse first_use_order(std::size_t corners, Corner corner, std::size_t vertex_count) {
  FirstUse out;
  out.renumber.assign(vertex_count, FirstUse::kUnused);
  for (std::size_t k = 0; k < corners; ++k) {
    std::uint32_t& r = out.renumber[corner(k)];
    if (r == FirstUse::kUnused) {
      r = static_cast<std::uint32_t>(out.order.size());
      out.order.push_back(corner(k));
    }
  }
  return out;
}

}  // namespace shardkit::fracture::detail
