// Every third-party mesh in ../shared/data/meshes through the real command line, with
// a tilted plane through its bounding-box centre. None may crash or fail internally;
// closed inputs must give closed parts that conserve volume; every output validates.
#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "gltf_validator.h"
#include "shardkit/io/read_model.h"

namespace shardkit::test {
namespace {

struct ManifestRow {
  std::string name, path, format;
  bool closed = false;
};

// What gtest prints for a row (instead of its bytes).
void PrintTo(const ManifestRow& row, std::ostream* os) { *os << row.path; }

std::vector<ManifestRow> manifest_rows() {
  std::vector<ManifestRow> rows;
  const std::string dir = shared_meshes_dir();
  if (!dir.empty()) {
    std::ifstream in(dir + "/MANIFEST.tsv");
    std::string line;
    std::getline(in, line);  // header: name path source license format tris ... closed ...
    while (std::getline(in, line)) {
      std::vector<std::string> cols;
      std::stringstream ss(line);
      for (std::string col; std::getline(ss, col, '\t');) cols.push_back(col);
      if (cols.size() > 8) rows.push_back({cols[0], cols[1], cols[4], cols[8] == "yes"});
    }
  }
  if (rows.empty()) rows.push_back({"no_shared_meshes", "", "", false});
  return rows;
}

class SharedMesh : public ::testing::TestWithParam<ManifestRow> {};

TEST_P(SharedMesh, CutsCleanlyOrFailsWithAnInputError) {
  const ManifestRow& row = GetParam();
  if (row.path.empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  const std::string input = shared_meshes_dir() + "/" + row.path;
  const std::string dir = test_output_dir("SharedMesh." + row.name);
  const std::string glb = dir + "/parts.glb", report = dir + "/report.json";

  std::vector<std::string> args{input, "-o", glb, "--report", report, "-q"};
  Result<Model> model = io::read_model(input);
  if (model.ok() && !model->mesh.positions.empty()) {
    Vec3 lo = model->mesh.positions[0], hi = lo;
    for (const Vec3& p : model->mesh.positions)
      for (int k = 0; k < 3; ++k)
        if (std::isfinite(p[k])) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    Vec3 c = (lo + hi) * 0.5, n{0.3, 0.5, 1.0};
    char plane[200];
    std::snprintf(plane, sizeof plane, "%.17g,%.17g,%.17g,%.17g", n.x, n.y, n.z, -dot(n, c));
    args.insert(args.end(), {"--plane", plane});
  }
  CliRun run = run_fracture(args);
  ASSERT_TRUE(run.exit_code == 0 || run.exit_code == 2) << "exit " << run.exit_code << ": " << run.err;
  if (run.exit_code == 2) {
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_FALSE(file_exists(glb));
    RecordProperty("result", run.err);
    return;
  }
  EXPECT_TRUE(PassesGltfValidator(glb));
  nlohmann::json r = nlohmann::json::parse(read_text(report));
  RecordProperty("parts", r["part_count"].get<int>());
  if (row.closed && r["mesh"]["closed"].get<bool>()) {
    EXPECT_LE(r["volume_error"].get<double>(), 1e-9);
    for (const auto& p : r["parts"]) EXPECT_TRUE(p["closed"].get<bool>()) << p["name"] << "\n" << r["warnings"];
  }
}

INSTANTIATE_TEST_SUITE_P(Manifest, SharedMesh, ::testing::ValuesIn(manifest_rows()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace shardkit::test
