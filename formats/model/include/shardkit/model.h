// The data model: plain structs that every reader fills and every writer reads.
// libfracture and libsim include this header, never the readers or writers.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "shardkit/vec.h"

namespace shardkit {

// An encoded image (PNG or JPEG bytes as they were in the source), kept as it is so
// that writers can embed it without decoding.
struct Image {
  std::string name;
  std::string mime_type;  // "image/png" or "image/jpeg"
  std::vector<std::uint8_t> bytes;
  friend bool operator==(const Image&, const Image&) = default;
};

// A glTF metallic-roughness material. Readers of other formats map theirs onto it
// (OBJ: Kd -> base_color, map_Kd -> base_color_image, d -> alpha).
struct Material {
  std::string name;
  std::array<double, 4> base_color{1, 1, 1, 1};  // linear RGBA
  double metallic = 0.0;
  double roughness = 1.0;
  int base_color_image = -1;  // index into Model::images, -1 for none
  bool double_sided = false;
  friend bool operator==(const Material&, const Material&) = default;
};

// A triangle mesh in world space. Positions may be shared by triangles; normals and
// UVs live on the triangle corners (3 per triangle, in triangle order) so seams and
// hard edges survive welding and cutting. corner_normals / corner_uvs are either
// empty or exactly 3 * triangles.size() long.
struct Mesh {
  std::vector<Vec3> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise = outward
  std::vector<std::uint32_t> triangle_material;         // one per triangle
  std::vector<Vec3> corner_normals;
  std::vector<Vec2> corner_uvs;

  bool has_normals() const { return !corner_normals.empty(); }
  bool has_uvs() const { return !corner_uvs.empty(); }
};

// What a mesh reader returns: one mesh in world space (node transforms applied),
// its materials (at least one) and the images they use.
struct Model {
  std::string name;  // the input's file stem, used to name the output's root node
  Mesh mesh;
  std::vector<Material> materials;
  std::vector<Image> images;
  std::vector<std::string> warnings;  // things the reader skipped or repaired, one line each
};

// One closed piece of a fractured model.
struct Part {
  std::string name;       // "part_000", ...
  Vec3 centre_of_mass;    // world space; the node's translation
  Mesh mesh;              // positions relative to centre_of_mass
  double volume = 0;      // world units^3
  double area = 0;        // world units^2
  double mass = 0;        // volume * density
  std::array<double, 9> inertia{};  // row-major, about centre_of_mass, world axes
  Vec3 bbox_min, bbox_max;          // world space
  std::vector<std::array<double, 4>> planes;  // A,B,C,D of the planes that cut this part
  bool closed = false;    // every edge shared by exactly two opposite triangles
  int cap_count = 0;      // edge-connected groups of cap triangles
  // Parts this one shares cap area with (the faces of a crack), by index into the
  // scene's parts, ascending; symmetric, with the same area on both sides.
  struct Neighbour {
    int part = 0;
    double area = 0;
  };
  std::vector<Neighbour> neighbours;
  // Fracture levels (fracture --levels): a level-k part is the parent of the level-k+1
  // pieces it was broken into; only leaves carry meshes. Top-level parts: level 1,
  // parent -1. A parent comes before its children in PartsScene::parts.
  int level = 1;
  int parent = -1;        // index into the scene's parts
};

// One file that shaped an output: by its name without folders and the hash of its
// bytes, so moving or renaming nothing but folders changes nothing.
struct InputRecord {
  std::string role;  // "mesh", "parts", "script", ...
  std::string name;  // file name without folders; "-" for standard input
  std::string hash;  // content_hash() of its bytes
};

// What made an output, written into its asset extras: what a build cache or a farm
// needs to tell two outputs apart, and nothing that differs between two runs of the
// same job (no output paths, folders, working directory, clock or thread count).
struct Provenance {
  std::string tool_version;
  std::vector<std::string> options;  // the options that shape the result, as given
  std::vector<InputRecord> inputs;
};

// Static geometry that pieces land on (a floor, terrain, walls): what a script's
// `scenery` statement loads, and the Bounce domains that became colliders, drawn as
// meshes. Written as nodes without animation; render draws them, engines get them.
struct Scenery {
  std::string name;                 // the node's name
  Mesh mesh;                        // world space; triangle_material indexes materials
  std::vector<Material> materials;  // at least one
  std::vector<Image> images;        // what the materials' base_color_image index
};

// A fractured model: what `fracture` writes and `simulate` reads.
struct PartsScene {
  std::string root_name;
  std::vector<Part> parts;
  std::vector<Material> materials;  // surface materials first, then the interior one
  std::vector<Image> images;
  int interior_material = -1;       // index into materials
  Provenance provenance;            // written into the asset's extras
  std::vector<Scenery> scenery;     // static colliders, after the parts (simulate's output)
};

}  // namespace shardkit
