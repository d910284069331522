// Guessing a mesh format from its first bytes, for standard input and files whose
// extension says nothing.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace shardkit::io::detail {

// "obj", "ply", "stl", "off", "gltf", "glb", "drc", or "" when nothing fits.
std::string sniff(const std::vector<std::uint8_t>& bytes);

// True when the size is exactly what a binary STL's triangle count promises.
bool stl_binary_size_matches(const std::vector<std::uint8_t>& bytes);

}  // namespace shardkit::io::detail
