// Symbolic names for the points cells are built from. A point is named by what
// defines it exactly, never by how a cell happened to reach it, so the cells on both
// sides of a face name (and round) every shared point alike.
#pragma once

#include <array>
#include <compare>
#include <cstdint>

namespace shardkit::fracture::detail {

enum class PointKind : std::uint32_t {
  original = 0,        // a: mesh vertex
  edge_point = 1,      // mesh edge a < b crossing the bisector of seeds c < d
  triangle_point = 2,  // mesh triangle a meeting the Voronoi edge of seeds b < c < d
  voronoi_vertex = 3,  // a: Voronoi vertex
  cap_extra = 4,       // a point a cap triangulation added: face a, number b
};

struct PointKey {
  std::array<std::uint32_t, 5> v{};  // kind, then its numbers
  PointKind kind() const { return static_cast<PointKind>(v[0]); }
  auto operator<=>(const PointKey&) const = default;
  bool operator==(const PointKey&) const = default;

  static PointKey original(std::uint32_t vertex) { return {{0, vertex, 0, 0, 0}}; }
  static PointKey voronoi_vertex(std::uint32_t vertex) { return {{3, vertex, 0, 0, 0}}; }
  static PointKey cap_extra(std::uint32_t face, std::uint32_t n) { return {{4, face, n, 0, 0}}; }
  static PointKey edge_point(std::uint32_t a, std::uint32_t b, std::uint32_t s, std::uint32_t t) {
    if (a > b) std::swap(a, b);
    if (s > t) std::swap(s, t);
    return {{1, a, b, s, t}};
  }
  static PointKey triangle_point(std::uint32_t triangle, std::uint32_t s, std::uint32_t t, std::uint32_t u) {
    if (s > t) std::swap(s, t);
    if (t > u) std::swap(t, u);
    if (s > t) std::swap(s, t);
    return {{2, triangle, s, t, u}};
  }
};

}  // namespace shardkit::fracture::detail
