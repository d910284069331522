// Helpers shared by the reader tests: writing small files and measuring meshes.
#pragma once

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "shardkit/model.h"

namespace shardkit::test {

inline std::string write_file(const std::string& dir, const std::string& name,
                              const std::string& content) {
  std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

inline std::string write_bytes(const std::string& dir, const std::string& name,
                               const std::vector<std::uint8_t>& bytes) {
  return write_file(dir, name, std::string(bytes.begin(), bytes.end()));
}

// Six times the signed volume: positive for a closed mesh wound outward.
inline double signed_volume6(const Mesh& mesh) {
  double sum = 0;
  for (const auto& t : mesh.triangles) {
    sum += dot(mesh.positions[t[0]], cross(mesh.positions[t[1]], mesh.positions[t[2]]));
  }
  return sum;
}

// Appends a little-endian scalar.
template <class T>
void put(std::vector<std::uint8_t>& out, T value, bool big_endian = false) {
  std::uint8_t raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  for (std::size_t i = 0; i < sizeof(T); ++i) out.push_back(raw[big_endian ? sizeof(T) - 1 - i : i]);
}

}  // namespace shardkit::test
