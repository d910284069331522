// Scenery through files: write_parts_scene and write_animated_scene write each
// PartsScene::scenery as a node after the parts (no transform, its own mesh, its
// materials and images after the parts', extras.scenery), the files pass the
// validator, and read_parts_scene and read_render_input give the same scenery back
// without taking it for parts.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gltf_validator.h"
#include "parts_fixture.h"
#include "shardkit/io/read_parts.h"
#include "shardkit/io/read_render_input.h"
#include "shardkit/io/write_animation.h"
#include "shardkit/io/write_gltf.h"

namespace shardkit::io {
namespace {

using test::PassesGltfValidator;
using test::test_output_dir;
using namespace test::parts;

// A floor quad (float-exact coordinates, normals, UVs, textured) and a wall of two
// materials without normals or UVs, one of them unused by any triangle.
std::vector<Scenery> make_scenery() {
  Scenery floor;
  floor.name = "floor";
  floor.mesh.positions = {{-20, -1, -20}, {20, -1, -20}, {20, -1, 20}, {-20, -1, 20}};
  floor.mesh.triangles = {{0, 2, 1}, {0, 3, 2}};
  floor.mesh.triangle_material = {0, 0};
  for (int c = 0; c < 6; ++c) floor.mesh.corner_normals.push_back({0, 1, 0});
  floor.mesh.corner_uvs = {{0, 0}, {8, 8}, {8, 0}, {0, 0}, {0, 8}, {8, 8}};
  floor.materials = {Material{"floor_tiles", {0.5, 0.5, 0.25, 1}, 0.0, 0.75, 0, false}};
  floor.images = {{"tiles", "image/png", kPng1x1}};

  Scenery wall;
  wall.name = "wall";
  wall.mesh.positions = {{-3, -1, -5}, {3, -1, -5}, {3, 2, -5}, {-3, 2, -5}, {0, 3.5, -5}};
  wall.mesh.triangles = {{0, 1, 2}, {0, 2, 3}, {3, 2, 4}};
  wall.mesh.triangle_material = {1, 1, 0};
  wall.materials = {Material{"brick", {0.75, 0.25, 0.125, 1}, 0.0, 1.0, -1, false},
                    Material{"plaster", {0.9, 0.9, 0.9, 1}, 0.0, 0.5, -1, true},
                    Material{"unused", {0, 0, 0, 1}, 1.0, 0.25, -1, false}};
  return {floor, wall};
}

PartsScene scene_with_scenery() {
  PartsScene s = make_scene();
  s.scenery = make_scenery();
  return s;
}

Track short_track() {
  Track t;
  t.fps = 24;
  t.frames = 5;
  const auto pieces = three_pieces(t.frames, t.fps);
  t.pieces.assign(pieces.begin(), pieces.end());
  return t;
}

// Each triangle's corners (positions, normals, UVs) and material, in mesh order:
// the writer keeps the order within a material, and these meshes list their
// triangles grouped by ascending material.
void expect_same_scenery(const std::vector<Scenery>& got, const std::vector<Scenery>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) {
    const Scenery& g = got[k];
    const Scenery& w = want[k];
    SCOPED_TRACE(w.name);
    EXPECT_EQ(g.name, w.name);
    EXPECT_EQ(g.materials, w.materials);
    EXPECT_EQ(g.images, w.images);
    ASSERT_EQ(g.mesh.triangles.size(), w.mesh.triangles.size());
    EXPECT_EQ(g.mesh.positions.size(), w.mesh.positions.size());
    EXPECT_EQ(g.mesh.has_normals(), w.mesh.has_normals());
    EXPECT_EQ(g.mesh.has_uvs(), w.mesh.has_uvs());
    std::vector<std::size_t> order(w.mesh.triangles.size());
    for (std::size_t t = 0; t < order.size(); ++t) order[t] = t;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return w.mesh.triangle_material[a] < w.mesh.triangle_material[b];
    });
    for (std::size_t t = 0; t < order.size(); ++t) {
      const std::size_t o = order[t];
      EXPECT_EQ(g.mesh.triangle_material[t], w.mesh.triangle_material[o]) << "triangle " << t;
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(g.mesh.positions[g.mesh.triangles[t][c]], w.mesh.positions[w.mesh.triangles[o][c]])
            << "triangle " << t << " corner " << c;
        if (w.mesh.has_normals() && g.mesh.has_normals()) {
          EXPECT_EQ(g.mesh.corner_normals[3 * t + c], w.mesh.corner_normals[3 * o + c]);
        }
        if (w.mesh.has_uvs() && g.mesh.has_uvs()) {
          EXPECT_EQ(g.mesh.corner_uvs[3 * t + c], w.mesh.corner_uvs[3 * o + c]);
        }
      }
    }
  }
}

// The parts' side of the scene as make_scene() has it.
void expect_parts_untouched(const PartsScene& got) {
  const PartsScene want = make_scene();
  ASSERT_EQ(got.parts.size(), want.parts.size());
  for (std::size_t i = 0; i < want.parts.size(); ++i) EXPECT_EQ(got.parts[i].name, want.parts[i].name);
  EXPECT_EQ(got.materials, want.materials);
  EXPECT_EQ(got.images.size(), want.images.size());
  EXPECT_EQ(got.interior_material, want.interior_material);
}

nlohmann::ordered_json gltf_json(const PartsScene& s) {
  auto bytes = encode_parts_scene(s, GltfContainer::Gltf);
  EXPECT_TRUE(bytes.ok()) << bytes.error().message;
  return nlohmann::ordered_json::parse(bytes->begin(), bytes->end());
}

std::vector<std::uint8_t> bytes_of(const nlohmann::ordered_json& j) {
  const std::string text = j.dump();
  return {text.begin(), text.end()};
}

std::string read_error(const nlohmann::ordered_json& j) {
  Result<PartsScene> r = read_parts_scene_bytes(bytes_of(j), "edited.gltf");
  EXPECT_FALSE(r.ok()) << "the edited file was read";
  if (r.ok()) return "";
  EXPECT_EQ(r.error().kind, ErrorKind::Input);
  return r.error().message;
}

// ---------------------------------------------------------------------------------------

TEST(SceneryIo, NodesFollowThePartsWithMaterialsAndImagesAfterTheirs) {
  const PartsScene s = scene_with_scenery();
  auto bytes = encode_parts_scene(s, GltfContainer::Glb);
  ASSERT_TRUE(bytes.ok()) << bytes.error().message;
  const Glb glb = parse_glb(*bytes);
  const auto& nodes = glb.json["nodes"];
  ASSERT_EQ(nodes.size(), 1 + 3 + 2);
  EXPECT_EQ(glb.json["nodes"][0]["children"], nlohmann::json::parse("[1,2,3,4,5]"));
  const auto& floor = nodes[4];
  const auto& wall = nodes[5];
  EXPECT_EQ(floor["name"], "floor");
  EXPECT_EQ(wall["name"], "wall");
  for (const auto* n : {&floor, &wall}) {
    EXPECT_FALSE(n->contains("translation"));
    EXPECT_FALSE(n->contains("rotation"));
    EXPECT_FALSE(n->contains("children"));
    EXPECT_EQ((*n)["extras"]["scenery"], true);
  }
  // Parts' materials 0-2 and image 0; the floor's material 3 and image 1; the wall's 4-6.
  EXPECT_EQ(floor["extras"]["materials"], nlohmann::json::parse("[3]"));
  EXPECT_EQ(floor["extras"]["images"], nlohmann::json::parse("[1]"));
  EXPECT_EQ(wall["extras"]["materials"], nlohmann::json::parse("[4,5,6]"));
  EXPECT_EQ(wall["extras"]["images"], nlohmann::json::parse("[]"));
  const auto& materials = glb.json["materials"];
  ASSERT_EQ(materials.size(), 7u);
  EXPECT_EQ(materials[3]["name"], "floor_tiles");
  EXPECT_EQ(materials[3]["pbrMetallicRoughness"]["baseColorTexture"]["index"], 1);
  EXPECT_EQ(materials[6]["name"], "unused");
  ASSERT_EQ(glb.json["images"].size(), 2u);
  EXPECT_EQ(glb.json["images"][1]["name"], "tiles");
  // Parts with triangles have meshes 0 and 1; the floor 2, the wall 3 (two primitives,
  // its materials in ascending order; no NORMAL or TEXCOORD_0: it has none).
  EXPECT_EQ(floor["mesh"], 2);
  EXPECT_EQ(wall["mesh"], 3);
  const auto& wall_primitives = glb.json["meshes"][3]["primitives"];
  ASSERT_EQ(wall_primitives.size(), 2u);
  EXPECT_EQ(wall_primitives[0]["material"], 4);
  EXPECT_EQ(wall_primitives[1]["material"], 5);
  EXPECT_FALSE(wall_primitives[0]["attributes"].contains("NORMAL"));
  EXPECT_FALSE(wall_primitives[0]["attributes"].contains("TEXCOORD_0"));
  const auto& floor_attributes = glb.json["meshes"][2]["primitives"][0]["attributes"];
  EXPECT_TRUE(floor_attributes.contains("NORMAL"));
  EXPECT_TRUE(floor_attributes.contains("TEXCOORD_0"));
  const std::vector<float> floor_positions = glb.values<float>(floor_attributes["POSITION"].get<int>());
  ASSERT_EQ(floor_positions.size(), 12u);
  EXPECT_EQ(floor_positions[0], -20.0f);
  EXPECT_EQ(floor_positions[1], -1.0f);
}

TEST(SceneryIo, StaticAndAnimatedFilesPassTheValidator) {
  const std::string dir = test_output_dir("SceneryIo.StaticAndAnimatedFilesPassTheValidator");
  const PartsScene s = scene_with_scenery();
  for (const char* name : {"parts.glb", "parts.gltf"}) {
    const std::string path = dir + "/" + name;
    const Status written = write_parts_scene(s, path);
    ASSERT_TRUE(written.ok()) << written.error().message;
    EXPECT_TRUE(PassesGltfValidator(path)) << name;
  }
  for (const char* name : {"animated.glb", "animated.gltf"}) {
    const std::string path = dir + "/" + name;
    const Status written = write_animated_scene(s, short_track(), {}, path);
    ASSERT_TRUE(written.ok()) << written.error().message;
    EXPECT_TRUE(PassesGltfValidator(path)) << name;
  }
}

TEST(SceneryIo, PartsReaderGivesTheSameSceneryBack) {
  const PartsScene s = scene_with_scenery();
  for (GltfContainer container : {GltfContainer::Glb, GltfContainer::Gltf}) {
    auto bytes = encode_parts_scene(s, container);
    ASSERT_TRUE(bytes.ok()) << bytes.error().message;
    Result<PartsScene> back = read_parts_scene_bytes(*bytes, "mem");
    ASSERT_TRUE(back.ok()) << back.error().message;
    expect_parts_untouched(*back);
    expect_same_scenery(back->scenery, s.scenery);
    // Read and written again: the same bytes.
    auto again = encode_parts_scene(*back, container);
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(*again, *bytes);
  }
}

TEST(SceneryIo, AnimatedFileReadsBackForSimulateAndRender) {
  const PartsScene s = scene_with_scenery();
  auto bytes = encode_animated_scene(s, short_track(), {}, GltfContainer::Glb);
  ASSERT_TRUE(bytes.ok()) << bytes.error().message;
  const Glb glb = parse_glb(*bytes);
  for (const auto& channel : glb.json["animations"][0]["channels"])
    EXPECT_LE(channel["target"]["node"].get<int>(), 3) << "a channel targets a scenery node";

  Result<PartsScene> parts = read_parts_scene_bytes(*bytes, "mem.glb");
  ASSERT_TRUE(parts.ok()) << parts.error().message;
  expect_parts_untouched(*parts);
  expect_same_scenery(parts->scenery, s.scenery);

  Result<RenderInput> input = read_render_input_bytes(*bytes, "mem.glb");
  ASSERT_TRUE(input.ok()) << input.error().message;
  expect_parts_untouched(input->scene);
  expect_same_scenery(input->scene.scenery, s.scenery);
  EXPECT_EQ(input->track.frames, 5);
  EXPECT_EQ(input->track.pieces.size(), 3u);
}

TEST(SceneryIo, SameInputsGiveTheSameBytes) {
  const PartsScene s = scene_with_scenery();
  auto a = encode_animated_scene(s, short_track(), {}, GltfContainer::Glb);
  auto b = encode_animated_scene(scene_with_scenery(), short_track(), {}, GltfContainer::Glb);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(*a, *b);
  // Without scenery the file is what it was before scenery existed: no scenery node.
  auto plain = encode_parts_scene(make_scene(), GltfContainer::Glb);
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ(parse_glb(*plain).json["nodes"].size(), 4u);
}

TEST(SceneryIo, BadSceneryIsAnInternalErrorOfTheWriter) {
  PartsScene s = scene_with_scenery();
  s.scenery[1].materials.clear();
  auto no_material = encode_parts_scene(s, GltfContainer::Glb);
  ASSERT_FALSE(no_material.ok());
  EXPECT_EQ(no_material.error().kind, ErrorKind::Internal);
  EXPECT_NE(no_material.error().message.find("scenery 'wall'"), std::string::npos) << no_material.error().message;

  s = scene_with_scenery();
  s.scenery[0].mesh.triangles[1][2] = 9;
  auto bad_index = encode_parts_scene(s, GltfContainer::Glb);
  ASSERT_FALSE(bad_index.ok());
  EXPECT_NE(bad_index.error().message.find("scenery 'floor'"), std::string::npos) << bad_index.error().message;

  s = scene_with_scenery();
  s.scenery[0].materials[0].base_color_image = 1;  // the floor has one image
  auto bad_image = encode_parts_scene(s, GltfContainer::Glb);
  ASSERT_FALSE(bad_image.ok());
  EXPECT_NE(bad_image.error().message.find("image index out of range"), std::string::npos)
      << bad_image.error().message;
}

TEST(SceneryIo, ReadersCheckTheSceneryNodesAndNameTheInput) {
  const nlohmann::ordered_json good = gltf_json(scene_with_scenery());
  auto expect_error = [&](nlohmann::ordered_json j, const std::string& says) {
    const std::string message = read_error(j);
    EXPECT_EQ(message.rfind("edited.gltf: ", 0), 0u) << message;
    EXPECT_NE(message.find(says), std::string::npos) << message;
    // The render reader reads the parts the same way.
    Result<RenderInput> r = read_render_input_bytes(bytes_of(j), "edited.gltf");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find(says), std::string::npos) << r.error().message;
  };
  nlohmann::ordered_json j = good;
  j["nodes"][4]["translation"] = {0, 1, 0};
  expect_error(j, "scenery 'floor' has a transform");

  j = good;
  j["nodes"][4]["extras"]["scenery"] = "yes";
  expect_error(j, "extras.scenery is not true or false");

  j = good;
  j["nodes"][5]["extras"]["materials"] = {4, 5, 99};
  expect_error(j, "scenery 'wall': extras.materials is not an array of distinct indices below 7");

  j = good;
  j["nodes"][5]["extras"].erase("materials");
  expect_error(j, "scenery 'wall' has no extras.materials");

  j = good;  // the wall's second primitive uses the floor's material
  j["meshes"][3]["primitives"][1]["material"] = 3;
  expect_error(j, "scenery 'wall': primitive 1 uses material 3, which is not in its extras.materials");

  j = good;  // the wall's materials out of the file's order
  j["nodes"][5]["extras"]["materials"] = {5, 4, 6};
  expect_error(j, "the scenery's extras.materials are not the file's last materials, in node order");

  j = good;  // a part's primitive uses a scenery material
  j["meshes"][1]["primitives"][0]["material"] = 4;
  expect_error(j, "part 'part_001' uses material 4, which belongs to the scenery");

  j = good;  // scenery nested under a part
  j["nodes"][0]["children"] = {1, 2, 3, 5};
  j["nodes"][1]["children"] = {4};
  expect_error(j, "node 4: scenery must be a child of the root");

  j = good;  // a part after the scenery among the root's children
  j["nodes"][0]["children"] = {1, 2, 4, 3, 5};
  expect_error(j, "node 3: a part after the scenery");
}

TEST(SceneryIo, AChannelOnASceneryNodeIsRefusedByTheRenderReader) {
  auto bytes = encode_animated_scene(scene_with_scenery(), short_track(), {}, GltfContainer::Gltf);
  ASSERT_TRUE(bytes.ok());
  auto j = nlohmann::ordered_json::parse(bytes->begin(), bytes->end());
  j["animations"][0]["channels"][0]["target"]["node"] = 4;
  Result<RenderInput> r = read_render_input_bytes(bytes_of(j), "edited.gltf");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("targets node 4, which is not a part"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace shardkit::io
