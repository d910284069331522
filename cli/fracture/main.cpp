// fracture: a thin front-end. Parse arguments, read, cut, write; errors map to exit
// codes through cli/common/tool.h (0 ok, 1 internal, 2 usage or input).
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "progress_bar.h"
#include "report.h"
#include "settings.h"
#include "shardkit/build_info.h"
#include "shardkit/fracture/fracture.h"
#include "shardkit/io/atomic_file.h"
#include "shardkit/io/content_hash.h"
#include "shardkit/io/output_paths.h"
#include "shardkit/io/output_set.h"
#include "shardkit/io/read_model.h"
#include "shardkit/io/read_points.h"
#include "shardkit/io/write_gltf.h"
#include "shardkit/timer.h"
#include "tool.h"

namespace {

using namespace shardkit;

// Where the input's side files are read from: --side-files, else beside the input
// (the working directory for standard input).
std::string side_file_folder(const cli::FractureCommand& cmd, const io::InputLocation& where) {
  return cmd.side_files.empty() ? where.base_dir : cmd.side_files;
}

Result<Model> read_input(const cli::FractureCommand& cmd, const std::vector<std::uint8_t>& bytes) {
  const io::InputLocation where = io::input_location(cmd.input);
  std::string format = cmd.input_format;
  if (format.empty() && cmd.input != "-") format = io::format_from_extension(cmd.input);
  if (format.empty()) format = io::sniff_format(bytes);
  Result<Model> model = io::read_model_bytes(bytes, cli::display_name(cmd.input), side_file_folder(cmd, where), format);
  if (model && cmd.input == "-") model->name = "stdin";
  return model;
}

// The reader's warnings already name their file (which may be a side file); the
// library's are about the input, so they get its name here.
void name_warnings(fracture::FractureOutput& out, const Model& model, const std::string& name) {
  std::vector<std::string> named = model.warnings;
  for (const std::string& w : out.warnings) named.push_back(name + ": " + w);
  out.warnings = std::move(named);
}

Provenance provenance(const cli::FractureCommand& cmd, const std::vector<std::uint8_t>& input,
                      const std::vector<std::uint8_t>& points) {
  Provenance p{kVersion, cmd.recorded, {{"mesh", cli::file_name_only(cmd.input), io::content_hash(input)}}};
  if (!cmd.points_file.empty()) p.inputs.push_back({"points", cli::file_name_only(cmd.points_file), io::content_hash(points)});
  return p;
}

// --points FILE: read here, so settings parsing never touches files.
Status read_points(const cli::FractureCommand& cmd, std::vector<std::uint8_t>& bytes, fracture::FractureSettings& settings) {
  if (cmd.points_file.empty()) return {};
  Result<std::vector<std::uint8_t>> read = io::read_file_bytes(cmd.points_file);
  if (!read) return read.error();
  bytes = std::move(*read);
  Result<std::vector<Vec3>> points = io::read_seed_points(bytes, cli::display_name(cmd.points_file));
  if (!points) return points.error();
  settings.seed_points = std::move(*points);
  return {};
}

void print_summary(const cli::FractureCommand& cmd, const fracture::FractureOutput& out, std::size_t parts,
                   const std::string& name) {
  std::fprintf(stderr, "fracture: %s: %zu triangles, %zu planes, %zu seeds -> %zu parts, volume error %.3g -> %s\n",
               name.c_str(), out.input.input_triangles, out.planes_used.size(), out.seeds, parts,
               out.volume_error, cmd.common.output.c_str());
  for (const auto& [phase, ms] : out.timings_ms) std::fprintf(stderr, "  %-10s %9.2f ms\n", phase.c_str(), ms);
}

// The phases are wall-clock and follow one another, so what they leave of the run
// (hashing the input, naming warnings, the library's checks) is "other"; "total" is
// the run from reading the input to the GLB written.
void account_for_the_run(std::vector<std::pair<std::string, double>>& timings, double total_ms) {
  double phases = 0;
  for (const auto& [phase, ms] : timings) phases += ms;
  timings.push_back({"other", std::max(0.0, total_ms - phases)});
  timings.push_back({"total", total_ms});
}

int run(const cli::FractureCommand& cmd) {
  if (Status s = io::check_outputs({{"-o", cmd.common.output}, {"--report", cmd.report}}, {{"INPUT", cmd.input}}); !s)
    return cli::fail(s.error());
  if (Status s = cli::check_binary_stdout(cmd.common.output, "a binary GLB"); !s) return cli::fail(s.error());
  const SteadyTime run_start = now();
  SteadyTime start = run_start;
  fracture::FractureSettings settings = cmd.fracture;
  std::vector<std::uint8_t> points;
  if (Status s = read_points(cmd, points, settings); !s) return cli::fail(s.error());
  Result<std::vector<std::uint8_t>> bytes = io::read_file_bytes(cmd.input);
  if (!bytes) return cli::fail(bytes.error());
  Result<Model> model = read_input(cmd, *bytes);
  if (!model) return cli::fail(model.error());
  const std::string name = cli::display_name(cmd.input);
  const double read_ms = ms_since(start);

  cli::ProgressBar bar("fracture", !cmd.common.quiet());
  bar.stage("cutting");
  settings.on_progress = [&](std::size_t done, std::size_t total) { bar.update(double(done) / double(total)); };
  Result<fracture::FractureOutput> out = fracture::fracture_model(*model, settings);
  if (!out) return cli::fail({out.error().kind, name + ": " + out.error().message});
  out->timings_ms.insert(out->timings_ms.begin(), {"read", read_ms});
  name_warnings(*out, *model, name);

  PartsScene& scene = out->scene;
  scene.provenance = provenance(cmd, *bytes, points);
  start = now();
  bar.stage("writing");
  const Progress writing = [&](std::size_t done, std::size_t total) { bar.update(double(done) / double(total)); };
  // The GLB and the report are one set: both are replaced, or neither.
  io::OutputSet outputs;
  if (Status s = io::write_parts_scene(scene, cmd.common.output, outputs, writing); !s) return cli::fail(s.error());
  bar.finish();
  out->timings_ms.push_back({"write", ms_since(start)});

  start = now();
  nlohmann::ordered_json report;
  if (!cmd.report.empty()) report = cli::fracture_report(cmd, *out);
  const std::size_t part_count = scene.parts.size();
  // Freeing ten thousand parts takes a tenth of a second: done here, it is counted.
  scene.parts = {};
  *model = Model{};
  *bytes = {};
  out->timings_ms.push_back({"report", ms_since(start)});
  account_for_the_run(out->timings_ms, ms_since(run_start));

  if (!cmd.common.quiet())
    for (const std::string& w : out->warnings) cli::warn(w);
  if (cmd.common.verbose()) print_summary(cmd, *out, part_count, name);
  if (!cmd.report.empty())
    if (Status s = outputs.stage(cmd.report, cli::finish_report(std::move(report), out->timings_ms)); !s)
      return cli::fail(s.error());
  if (Status s = outputs.commit(); !s) return cli::fail(s.error());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return shardkit::cli::run_tool<shardkit::cli::FractureCommand>(
      {"fracture", shardkit::cli::parse_fracture_command, shardkit::cli::fracture_usage,
       shardkit::cli::fracture_version, run},
      argc, argv);
}
