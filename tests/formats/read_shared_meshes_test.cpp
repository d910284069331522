// Every shared test mesh through read_model: nothing crashes, and triangle counts
// match MANIFEST.tsv wherever the manifest's way of counting is the reader's.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "gltf_validator.h"
#include "shardkit/io/read_model.h"

namespace shardkit {
namespace {

namespace fs = std::filesystem;

// path -> tris column.
std::map<std::string, long> manifest_triangles(const std::string& dir) {
  std::ifstream in(dir + "/MANIFEST.tsv");
  std::map<std::string, long> out;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, '\t');) cells.push_back(cell);
    if (cells.size() > 5) out[cells[1]] = std::stol(cells[5]);
  }
  return out;
}

bool is_mesh_file(const fs::path& p) {
  static const std::set<std::string> skip = {".txt", ".md", ".tsv", ".js", ".png", ".jpg",
                                             ".jpeg", ".bin", ".mtl", ".json", ""};
  std::string name = p.filename().string();
  return skip.count(p.extension().string()) == 0 && name.rfind("LICENSE", 0) != 0;
}

// Where the reader counts differently from the manifest, on purpose.
std::map<std::string, long> expected_differences() {
  return {
      // EXT_mesh_gpu_instancing is expanded: 125 boxes; the manifest counts one.
      {"khronos/SimpleInstancing/glTF-Binary/SimpleInstancing.glb", 125 * 12},
      // Node 5 (the cube) is a child of 4 nodes; the reader draws it under each parent,
      // the manifest's tool once.
      {"draco/CubeScaledInstances/cube_att.gltf", 4 * 12},
  };
}

// Files the readers refuse, on purpose, with the message (after "PATH: ").
std::map<std::string, std::string> expected_errors() {
  return {
      // Positions must be finite (docs/robustness.md, "Readers").
      {"draco/inf_nan.obj", "vertex 0 has a non-finite coordinate (NaN or Inf)"},
  };
}

TEST(ReadSharedMeshes, EveryFileReadsWithManifestCounts) {
  std::string dir = test::shared_meshes_dir();
  if (dir.empty()) GTEST_SKIP() << "no shared meshes beside the checkout";
  auto manifest = manifest_triangles(dir);
  auto differences = expected_differences();
  const auto refusals = expected_errors();
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file() && is_mesh_file(entry.path())) {
      files.push_back(fs::relative(entry.path(), dir).string());
    }
  }
  std::sort(files.begin(), files.end());
  ASSERT_GT(files.size(), 50u);
  for (const std::string& file : files) {
    auto start = std::chrono::steady_clock::now();
    Result<Model> model = io::read_model(dir + "/" + file);
    std::chrono::duration<double, std::milli> elapsed = std::chrono::steady_clock::now() - start;
    double ms = elapsed.count();
#ifdef NDEBUG
    // The big ones (270k-triangle binary PLY, 4 MB OBJs) must stay well under a second.
    EXPECT_LT(ms, 1000.0) << file;
#endif
    if (auto refused = refusals.find(file); refused != refusals.end()) {
      EXPECT_FALSE(model.ok()) << file;
      if (!model) {
        EXPECT_EQ(model.error().message, dir + "/" + file + ": " + refused->second);
      }
      continue;
    }
    if (!model) {
      std::cout << file << "\tERROR\t" << model.error().message << "\n";
      ADD_FAILURE() << file << ": " << model.error().message;
      continue;
    }
    const Mesh& mesh = model->mesh;
    std::cout << file << "\t" << mesh.triangles.size() << " tris\t" << model->materials.size()
              << " mat\t" << model->images.size() << " img\t" << (mesh.has_normals() ? "N" : "-")
              << (mesh.has_uvs() ? "UV" : "--") << "\t" << model->warnings.size() << " warn\t"
              << ms << " ms";
    for (const auto& w : model->warnings) std::cout << "\n    " << w;
    std::cout << "\n";
    EXPECT_GE(model->materials.size(), 1u) << file;
    EXPECT_EQ(mesh.triangle_material.size(), mesh.triangles.size()) << file;
    for (std::uint32_t m : mesh.triangle_material) ASSERT_LT(m, model->materials.size()) << file;
    for (const auto& t : mesh.triangles) {
      for (auto i : t) ASSERT_LT(i, mesh.positions.size()) << file;
    }
    EXPECT_TRUE(mesh.corner_normals.empty() || mesh.corner_normals.size() == 3 * mesh.triangles.size());
    EXPECT_TRUE(mesh.corner_uvs.empty() || mesh.corner_uvs.size() == 3 * mesh.triangles.size());
    auto diff = differences.find(file);
    auto row = manifest.find(file);
    if (diff != differences.end()) {
      EXPECT_EQ(long(mesh.triangles.size()), diff->second) << file;
    } else if (row != manifest.end()) {
      EXPECT_EQ(long(mesh.triangles.size()), row->second) << file;
    }
  }
}

}  // namespace
}  // namespace shardkit
