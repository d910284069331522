// Reading glTF accessors into plain arrays, with every bound checked: a bad offset,
// stride or count is a message, never an out-of-bounds read.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tiny_gltf_config.h"

namespace shardkit::io::detail {

// `components` numbers per element (3 for VEC3, ...) as doubles; normalised integer
// components are scaled as glTF says. Sparse accessors are applied.
bool read_accessor(const tinygltf::Model& model, int index, int components,
                   std::vector<double>& out, std::string& error);

// An index accessor (unsigned byte, short or int scalars).
bool read_indices(const tinygltf::Model& model, int index, std::vector<std::uint32_t>& out,
                  std::string& error);

}  // namespace shardkit::io::detail
