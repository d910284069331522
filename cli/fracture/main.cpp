// fracture: a thin front-end. Parse arguments, read, cut, write; map errors to exit
// codes (0 ok, 1 internal, 2 usage or input).
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "progress_bar.h"
#include "report.h"
#include "settings.h"
#include "shardkit/fracture/fracture.h"
#include "shardkit/io/atomic_file.h"
#include "shardkit/io/content_hash.h"
#include "shardkit/io/read_model.h"
#include "shardkit/io/write_gltf.h"
#include "shardkit/build_info.h"

namespace {

using namespace shardkit;

int exit_code(const Error& e) { return e.kind == ErrorKind::Input ? 2 : 1; }

int fail(const Error& e) {
  std::fprintf(stderr, "fracture: %s\n", e.message.c_str());
  return exit_code(e);
}

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::string display_name(const std::string& path) { return path == "-" ? "<stdin>" : path; }

int run(const cli::FractureCommand& cmd) {
  for (const std::string* out : {&cmd.output, &cmd.report})
    if (Status s = io::check_output_path(*out); !s) return fail(s.error());
  auto start = std::chrono::steady_clock::now();
  Result<std::vector<std::uint8_t>> bytes = io::read_file_bytes(cmd.input);
  if (!bytes) return fail(bytes.error());
  const io::InputLocation where = io::input_location(cmd.input);
  std::string format = cmd.input_format;
  if (format.empty() && cmd.input != "-") format = io::format_from_extension(cmd.input);
  if (format.empty()) format = io::sniff_format(*bytes);
  Result<Model> model = io::read_model_bytes(*bytes, display_name(cmd.input), where.base_dir, format);
  if (!model) return fail(model.error());
  if (cmd.input == "-") model->name = "stdin";
  double read_ms = ms_since(start);

  cli::ProgressBar bar("fracture", cmd.verbosity != cli::Verbosity::Quiet);
  fracture::FractureSettings settings = cmd.fracture;
  settings.on_progress = [&](std::size_t done, std::size_t total) { bar.update(double(done) / double(total)); };
  Result<fracture::FractureOutput> out = fracture::fracture_model(*model, settings);
  bar.finish();
  if (!out) return fail({out.error().kind, display_name(cmd.input) + ": " + out.error().message});
  out->timings_ms.insert(out->timings_ms.begin(), {"read", read_ms});

  PartsScene& scene = out->scene;
  scene.tool_version = kVersion;
  scene.arguments = cmd.arguments;
  scene.input_hash = io::content_hash(*bytes);
  start = std::chrono::steady_clock::now();
  if (Status s = io::write_parts_scene(scene, cmd.output); !s) return fail(s.error());
  out->timings_ms.push_back({"write", ms_since(start)});

  if (cmd.verbosity != cli::Verbosity::Quiet)
    for (const std::string& w : out->warnings)
      std::fprintf(stderr, "fracture: warning: %s: %s\n", display_name(cmd.input).c_str(), w.c_str());
  if (cmd.verbosity == cli::Verbosity::Verbose) {
    std::fprintf(stderr, "fracture: %s: %zu triangles, %zu planes -> %zu parts, volume error %.3g -> %s\n",
                 display_name(cmd.input).c_str(), out->input.input_triangles, cmd.fracture.planes.size(),
                 scene.parts.size(), out->volume_error, cmd.output.c_str());
    for (const auto& [phase, ms] : out->timings_ms) std::fprintf(stderr, "  %-10s %9.2f ms\n", phase.c_str(), ms);
  }
  if (!cmd.report.empty()) {
    if (Status s = io::write_file_atomically(cmd.report, cli::fracture_report_json(cmd, *out)); !s)
      return fail(s.error());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::vector<std::string> args(argv + 1, argv + argc);
    Result<cli::FractureCommand> cmd = cli::parse_fracture_command(args);
    if (!cmd) return fail(cmd.error());
    if (cmd->show_help) {
      std::fputs(cli::fracture_usage().c_str(), stdout);
      return 0;
    }
    if (cmd->show_version) {
      std::fputs(cli::fracture_version().c_str(), stdout);
      return 0;
    }
    return run(*cmd);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fracture: internal error: %s\n", e.what());
    return 1;
  }
}
