// The fracture hierarchy (Part::level, Part::parent) seen from the tools that only
// move pieces: simulate takes the leaves, the pieces that carry meshes.
#pragma once

#include <vector>

#include "shardkit/model.h"

namespace shardkit {

// The scene with only its leaves (parts no other part names as parent), each at the
// top level, their neighbour indices renumbered. A flat scene comes back unchanged.
inline PartsScene leaf_parts(PartsScene scene) {
  std::vector<char> is_parent(scene.parts.size(), 0);
  for (const Part& p : scene.parts)
    if (p.parent >= 0 && static_cast<std::size_t>(p.parent) < is_parent.size()) is_parent[p.parent] = 1;
  std::vector<int> index(scene.parts.size(), -1);
  std::vector<Part> leaves;
  for (std::size_t i = 0; i < scene.parts.size(); ++i) {
    if (is_parent[i]) continue;
    index[i] = static_cast<int>(leaves.size());
    leaves.push_back(std::move(scene.parts[i]));
  }
  for (Part& p : leaves) {
    p.parent = -1;
    std::vector<Part::Neighbour> kept;
    for (const Part::Neighbour& n : p.neighbours)
      if (n.part >= 0 && static_cast<std::size_t>(n.part) < index.size() && index[n.part] >= 0)
        kept.push_back({index[n.part], n.area});
    p.neighbours = std::move(kept);
  }
  scene.parts = std::move(leaves);
  return scene;
}

}  // namespace shardkit
