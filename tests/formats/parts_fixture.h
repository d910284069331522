// A small PartsScene and GLB helpers shared by the read_parts and write_animation
// tests. The GLB is taken apart by hand (header, JSON chunk, BIN chunk) and the JSON
// parsed with nlohmann, so neither test depends on Shardkit's own reader to look
// inside the writer's output.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "shardkit/model.h"
#include "shardkit/track.h"

namespace shardkit::test::parts {

// A 1x1 RGB PNG (valid CRCs and zlib stream).
inline const std::vector<std::uint8_t> kPng1x1 = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
    0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x02, 0x00, 0x00,
    0x00, 0x90, 0x77, 0x53, 0xde, 0x00, 0x00, 0x00, 0x0c, 0x49, 0x44, 0x41, 0x54, 0x78,
    0x9c, 0x63, 0x38, 0xd0, 0xe0, 0x00, 0x00, 0x03, 0x84, 0x01, 0x81, 0x66, 0x5e, 0xe1,
    0x61, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

constexpr std::uint32_t kStone = 0, kPaint = 1, kInterior = 2;

// The 12 triangles of a box whose 8 corners are m.positions[0..7], corner i at
// (x, y, z) = (i & 1, i & 2, i & 4) high or low: flat normals, the same 4 UVs on
// each face, material top_material on the +z face and side_material elsewhere.
inline void add_box_faces(Mesh& m, const std::array<Vec2, 4>& uv, std::uint32_t side_material,
                          std::uint32_t top_material) {
  // Each face: 4 corners counter-clockwise seen from outside, and its normal.
  struct Face { std::array<std::uint32_t, 4> v; Vec3 n; };
  const Face faces[] = {{{0, 2, 3, 1}, {0, 0, -1}}, {{4, 5, 7, 6}, {0, 0, 1}},
                        {{0, 1, 5, 4}, {0, -1, 0}}, {{2, 6, 7, 3}, {0, 1, 0}},
                        {{0, 4, 6, 2}, {-1, 0, 0}}, {{1, 3, 7, 5}, {1, 0, 0}}};
  for (const Face& f : faces) {
    for (const auto& corners : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
      m.triangles.push_back({f.v[corners[0]], f.v[corners[1]], f.v[corners[2]]});
      m.triangle_material.push_back(f.n.z > 0 ? top_material : side_material);
      for (int c : corners) {
        m.corner_normals.push_back(f.n);
        m.corner_uvs.push_back(uv[c]);
      }
    }
  }
}

// A box of half-size h with flat normals and per-face UVs; coordinates that are not
// floats (1/3, 0.1) so float rounding shows. +z faces use top_material.
inline Mesh box(double h, std::uint32_t side_material, std::uint32_t top_material) {
  Mesh m;
  for (int i = 0; i < 8; ++i) {
    m.positions.push_back({(i & 1) ? h : -h / 3, (i & 2) ? 0.1 : -h, (i & 4) ? h : -h});
  }
  add_box_faces(m, {{{0, 0}, {1.0 / 3.0, 0}, {1, 0.7}, {0, 1}}}, side_material, top_material);
  return m;
}

// A tetrahedron without normals or UVs, its last face a cap.
inline Mesh tetrahedron() {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1.0 / 7.0, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  m.triangle_material = {kPaint, kPaint, kPaint, kInterior};
  return m;
}

inline Part make_part(std::string name, Mesh mesh, Vec3 com) {
  Part p;
  p.name = std::move(name);
  p.centre_of_mass = com;
  p.mesh = std::move(mesh);
  p.volume = 1.0 / 3.0;
  p.area = 6.000000000000001;
  p.mass = 0.1 + 0.2;
  p.inertia = {1.0 / 6.0, -0.0, 1e-300, 0, 1.0 / 7.0, 5e-324, 1e300, 2.5, 1.0 / 9.0};
  p.bbox_min = com - Vec3{0.5, 0.5, 0.5};
  p.bbox_max = com + Vec3{0.5, 0.5, 0.5};
  p.planes = {{0, 0, 1, -0.1}, {std::sqrt(0.5), std::sqrt(0.5), 0, 1.0 / 3.0}};
  p.closed = true;
  p.cap_count = 1;
  return p;
}

// Three parts: a textured box, a tetrahedron, and a part with no triangles.
inline PartsScene make_scene() {
  PartsScene s;
  s.root_name = "bunny";
  Material stone{"stone", {0.8, 0.7, 0.6, 1}, 0.0, 0.9, 0, false};
  Material paint{"paint", {0.1, 0.2, 0.9, 0.5}, 0.5, 0.4, -1, true};
  Material interior{"interior", {0.5, 0.5, 0.5, 1}, 0.0, 1.0, -1, false};
  s.materials = {stone, paint, interior};
  s.interior_material = kInterior;
  s.images = {{"stone_albedo", "image/png", kPng1x1}};
  s.parts.push_back(make_part("part_000", box(0.5, kStone, kInterior), {0.1, 1.0 / 3.0, -2.5e-8}));
  s.parts.push_back(make_part("part_001", tetrahedron(), {2, 0, 0}));
  Part empty = make_part("part_002", Mesh{}, {-1, 4, 1e-12});
  empty.closed = false;
  empty.cap_count = 0;
  empty.planes.clear();
  s.parts.push_back(std::move(empty));
  s.provenance.tool_version = "0.1.0";
  s.provenance.options = {"--plane", "1,0,0,0", "--density", "3"};
  s.provenance.inputs = {{"mesh", "bunny.glb", "fnv1a64:0123456789abcdef"}};
  return s;
}

inline Quat about_z(double angle) { return {0, 0, std::sin(angle / 2), std::cos(angle / 2)}; }

// make_scene()'s three parts in motion, `frames` frames at `fps`: part_000 at rest,
// part_001 at constant velocity and spin, part_002 falling (a parabola) with a spin
// that speeds up. In that order; tests arrange them as they need.
inline std::array<PieceTrack, 3> three_pieces(int frames, double fps) {
  PieceTrack rest{"part_000", {}, {}}, line{"part_001", {}, {}}, fall{"part_002", {}, {}};
  for (int i = 0; i < frames; ++i) {
    const double s = i / fps;
    rest.translation.push_back({0.1, 1.0 / 3.0, -2.5e-8});
    rest.rotation.push_back(Quat{});
    line.translation.push_back(Vec3{2, 0, 0} + Vec3{1, -2, 0.5} * s);
    line.rotation.push_back(about_z(0.3 * s));
    fall.translation.push_back({-1, 4 - 4.9 * s * s, 0});
    fall.rotation.push_back(about_z(2 * s * s));
  }
  return {rest, line, fall};
}

inline std::vector<std::uint8_t> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

inline std::uint32_t u32_at(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

// A GLB's JSON and BIN chunks.
struct Glb {
  nlohmann::json json;
  std::vector<std::uint8_t> bin;

  // The elements of an accessor (tightly packed, as the writer makes them).
  template <class T>
  std::vector<T> values(int accessor) const {
    const auto& a = json["accessors"][accessor];
    const auto& view = json["bufferViews"][a["bufferView"].get<int>()];
    const std::string type = a["type"];
    const std::size_t components = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : 4;
    const std::size_t n = a["count"].get<std::size_t>() * components;
    EXPECT_EQ(view["byteLength"].get<std::size_t>(), n * sizeof(T));
    std::vector<T> out(n);
    std::memcpy(out.data(), bin.data() + view["byteOffset"].get<std::size_t>() +
                                a.value("byteOffset", std::size_t{0}), n * sizeof(T));
    return out;
  }
};

inline Glb parse_glb(const std::vector<std::uint8_t>& bytes) {
  Glb out;
  if (bytes.size() < 20 || u32_at(bytes, 0) != 0x46546C67) {
    ADD_FAILURE() << "not a GLB";
    return out;
  }
  const std::uint32_t json_length = u32_at(bytes, 12);
  out.json = nlohmann::json::parse(bytes.begin() + 20, bytes.begin() + 20 + json_length);
  const std::size_t bin_at = 20 + json_length;
  if (bytes.size() >= bin_at + 8) {
    const std::uint32_t bin_length = u32_at(bytes, bin_at);
    out.bin.assign(bytes.begin() + bin_at + 8, bytes.begin() + bin_at + 8 + bin_length);
  }
  return out;
}

}  // namespace shardkit::test::parts
