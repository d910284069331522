// simulate: a thin front-end. Parse arguments, read the parts and the script, run,
// write; map errors to exit codes (0 ok, 1 internal, 2 usage or input).
#include <cstdio>
#include <string>
#include <vector>

#include "progress_bar.h"
#include "settings.h"
#include "shardkit/build_info.h"
#include "shardkit/io/atomic_file.h"
#include "shardkit/io/read_file.h"
#include "shardkit/io/read_parts.h"
#include "shardkit/io/write_animation.h"
#include "shardkit/io/write_track.h"
#include "shardkit/sim/script.h"
#include "shardkit/sim/simulate.h"

namespace {

using namespace shardkit;

int fail(const Error& e, bool prefix = true) {
  std::fprintf(stderr, "%s%s\n", prefix ? "simulate: " : "", e.message.c_str());
  return e.kind == ErrorKind::Input ? 2 : 1;
}

std::string stem(const std::string& path) {
  std::string name = path.substr(path.find_last_of('/') + 1);
  return name.substr(0, name.find('.'));
}

int run(const cli::SimulateCommand& cmd) {
  for (const std::string* out : {&cmd.output, &cmd.track, &cmd.particle_track})
    if (Status s = io::check_output_path(*out); !s) return fail(s.error());
  Result<std::vector<std::uint8_t>> script_bytes = io::read_file_bytes(cmd.script);
  if (!script_bytes) return fail(script_bytes.error());
  const std::string script_name = cmd.script == "-" ? "<stdin>" : cmd.script;
  Result<sim::Script> script =
      sim::parse_script(std::string_view(reinterpret_cast<const char*>(script_bytes->data()), script_bytes->size()),
                        script_name);
  if (!script) return fail(script.error(), /*prefix=*/false);  // already FILE:LINE:COL

  PartsScene parts;
  if (!cmd.parts.empty()) {
    Result<PartsScene> read = io::read_parts_scene(cmd.parts);
    if (!read) return fail(read.error());
    parts = std::move(*read);
  } else {
    parts.root_name = stem(cmd.script);
  }
  parts.tool_version = kVersion;
  parts.arguments = cmd.arguments;

  cli::ProgressBar bar("simulate", !cmd.quiet);
  sim::SimulateSettings settings;
  settings.seed = cmd.seed;
  settings.threads = cmd.threads;
  settings.on_progress = [&](int done, int total) { bar.update(double(done) / total); };
  Result<Track> track = sim::simulate(*script, cmd.parts.empty() ? nullptr : &parts, settings);
  bar.finish();
  if (!track) return fail({track.error().kind, script_name + ": " + track.error().message});

  io::AnimationOptions animation;
  animation.key_tolerance = cmd.key_tolerance;
  if (Status s = io::write_animated_scene(parts, *track, animation, cmd.output); !s) return fail(s.error());
  if (!cmd.track.empty())
    if (Status s = io::write_piece_track(*track, cmd.track); !s) return fail(s.error());
  if (!cmd.particle_track.empty())
    if (Status s = io::write_particle_track(*track, cmd.particle_track); !s) return fail(s.error());
  if (cmd.verbose) {
    std::size_t particles = 0;
    for (const ParticleTrack& g : track->groups)
      if (!g.frames.empty()) particles += g.frames.back().id.size();
    std::fprintf(stderr, "simulate: %s: %d frames at %g fps, %zu pieces, %zu particle groups (%zu live at the end) -> %s\n",
                 script_name.c_str(), track->frames, track->fps, track->pieces.size(), track->groups.size(), particles,
                 cmd.output.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    Result<cli::SimulateCommand> cmd = cli::parse_simulate_command({argv + 1, argv + argc});
    if (!cmd) return fail(cmd.error());
    if (cmd->show_help) return std::fputs(cli::simulate_usage().c_str(), stdout), 0;
    if (cmd->show_version) return std::fputs(cli::simulate_version().c_str(), stdout), 0;
    return run(*cmd);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "simulate: internal error: %s\n", e.what());
    return 1;
  }
}
