// Damaged inputs: truncated and byte-flipped copies of the small shared meshes must
// give a Model or an error message, never a crash or an exception.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "gltf_validator.h"
#include "shardkit/io/read_model.h"

namespace shardkit {
namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void expect_survives(const std::vector<std::uint8_t>& bytes, const fs::path& file) {
  Result<Model> model = io::read_model_bytes(bytes, file.filename().string(),
                                             file.parent_path().string(), "");
  if (!model) {
    EXPECT_FALSE(model.error().message.empty());
    EXPECT_EQ(model.error().message.find('\n'), std::string::npos) << model.error().message;
  } else {
    for (const auto& t : model->mesh.triangles) {
      for (auto i : t) ASSERT_LT(i, model->mesh.positions.size()) << file;
    }
  }
}

TEST(ReadRobustness, TruncatedAndFlippedFilesNeverCrash) {
  std::string dir = test::shared_meshes_dir();
  if (dir.empty()) GTEST_SKIP() << "no shared meshes";
  const std::vector<std::string> exts = {".obj", ".ply", ".stl", ".off", ".gltf", ".glb", ".drc"};
  std::uint64_t seed = 12345;
  auto next = [&] { return seed = seed * 6364136223846793005ULL + 1442695040888963407ULL; };
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file() && e.file_size() < 200000 &&
        std::find(exts.begin(), exts.end(), e.path().extension().string()) != exts.end()) {
      files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    std::vector<std::uint8_t> bytes = slurp(file);
    for (int cut = 1; cut <= 8; ++cut) {
      std::size_t keep = bytes.size() * cut / 9;
      expect_survives(std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + keep), file);
    }
    for (int round = 0; round < 12 && !bytes.empty(); ++round) {
      std::vector<std::uint8_t> damaged = bytes;
      for (int k = 0; k < 4; ++k) {
        damaged[next() % damaged.size()] = static_cast<std::uint8_t>(next() >> 56);
      }
      expect_survives(damaged, file);
    }
  }
}

}  // namespace
}  // namespace shardkit
