// The GLB's layout as docs/fracture.md promises it, read back from the file.
#include <cstring>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "gltf_validator.h"
#include "shapes.h"

namespace shardkit::test {
namespace {

using json = nlohmann::json;

std::string cube_off() {
  Mesh m = cube_mesh({0, 0, 0}, {1, 1, 1});
  std::string s = "OFF\n8 12 0\n";
  for (const Vec3& p : m.positions)
    s += std::to_string(int(p.x)) + " " + std::to_string(int(p.y)) + " " + std::to_string(int(p.z)) + "\n";
  for (const auto& t : m.triangles) s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  return s;
}

TEST(GlbContract, CubeHalvesCarryAnalyticExtras) {
  const std::string dir = test_output_dir("GlbContract.Cube");
  write_text(dir + "/cube.off", cube_off());
  CliRun run = run_fracture({dir + "/cube.off", "-o", dir + "/cube.glb", "--plane", "0,0,1,-0.5", "--density", "3",
                             "--interior-material", "marble", "--interior-color", "0.5,0.25,1"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  ASSERT_TRUE(PassesGltfValidator(dir + "/cube.glb"));
  json g = glb_json(read_text(dir + "/cube.glb"));
  ASSERT_FALSE(g.is_null());

  EXPECT_EQ(g["scene"], 0);
  ASSERT_EQ(g["scenes"][0]["nodes"], json::array({0}));
  const json& root = g["nodes"][0];
  EXPECT_EQ(root["name"], "cube");
  EXPECT_EQ(root["children"], json::array({1, 2}));
  // What made the file, and nothing of where: the input by name and hash, no paths.
  const json& extras = g["asset"]["extras"];
  ASSERT_EQ(extras["inputs"].size(), 1u);
  EXPECT_EQ(extras["inputs"][0]["role"], "mesh");
  EXPECT_EQ(extras["inputs"][0]["name"], "cube.off");
  EXPECT_EQ(extras["inputs"][0]["hash"].get<std::string>().rfind("fnv1a64:", 0), 0u);
  EXPECT_EQ(extras["options"][0], "--plane");
  EXPECT_EQ(extras.dump().find(dir), std::string::npos);

  const json& materials = g["materials"];
  ASSERT_EQ(materials.size(), 2u);
  EXPECT_EQ(materials[1]["name"], "marble");
  EXPECT_EQ(materials[1]["pbrMetallicRoughness"]["baseColorFactor"], json::array({0.5, 0.25, 1.0, 1.0}));

  for (int i : {1, 2}) {
    const json& node = g["nodes"][i];
    EXPECT_EQ(node["name"], i == 1 ? "part_000" : "part_001");
    const double z = i == 1 ? 0.25 : 0.75;
    EXPECT_EQ(node["translation"], json::array({0.5, 0.5, z}));
    const json& x = node["extras"];
    EXPECT_DOUBLE_EQ(x["volume"].get<double>(), 0.5);
    EXPECT_DOUBLE_EQ(x["mass"].get<double>(), 1.5);
    // A 1 x 1 x 0.5 box of mass 1.5 about its centre: m (b^2 + c^2) / 12.
    std::vector<double> inertia = x["inertia"];
    EXPECT_NEAR(inertia[0], 1.5 * 1.25 / 12, 1e-14);
    EXPECT_NEAR(inertia[4], 1.5 * 1.25 / 12, 1e-14);
    EXPECT_NEAR(inertia[8], 1.5 * 2.0 / 12, 1e-14);
    EXPECT_EQ(x["bbox_min"], json::array({0.0, 0.0, z - 0.25}));
    EXPECT_EQ(x["bbox_max"], json::array({1.0, 1.0, z + 0.25}));
    EXPECT_EQ(x["planes"], json::array({json::array({0.0, 0.0, 1.0, -0.5})}));
    EXPECT_EQ(x["closed"], true);
    EXPECT_EQ(x["cap_count"], 1);

    // Surface primitive first, the cap (material 1) last; positions about the pivot.
    const json& prims = g["meshes"][node["mesh"].get<int>()]["primitives"];
    ASSERT_EQ(prims.size(), 2u);
    EXPECT_EQ(prims[0]["material"], 0);
    EXPECT_EQ(prims[1]["material"], 1);
    const json& pos = g["accessors"][prims[0]["attributes"]["POSITION"].get<int>()];
    EXPECT_EQ(pos["min"], json::array({-0.5, -0.5, -0.25}));
    EXPECT_EQ(pos["max"], json::array({0.5, 0.5, 0.25}));
    EXPECT_TRUE(prims[1]["attributes"].contains("NORMAL"));
    EXPECT_TRUE(prims[1]["attributes"].contains("TEXCOORD_0"));
  }
}

}  // namespace
}  // namespace shardkit::test
