#include "settings.h"

#include "arguments.h"

namespace shardkit::cli {

std::string simulate_usage() {
  return R"(Usage: simulate [PARTS.glb] SCRIPT -o OUT.glb [options]

Runs an action-list script (docs/script.md): the parts of PARTS.glb (from fracture)
ride the `pieces` group as rigid bodies, other groups are particles. OUT.glb is the
parts plus an animation named `simulate` (translation and rotation of every part at
every frame) and the particle groups in the SHARDKIT_particles extension.
Without PARTS.glb the script simulates particle groups alone.

Options:
  -o, --output FILE           the animated GLB (.glb or .gltf; '-' = standard output)
  --track FILE                per frame and part: frame,time,node,tx,ty,tz,qx,qy,qz,qw
                              (.csv, or .jsonl for JSON lines)
  --particle-track FILE       per frame and live particle: frame,time,group,id,px,py,pz,vx,vy,vz,age
  --key-tolerance T           drop animation keys that linear interpolation gives back
                              within T (world units; radians for rotations). Default 0
  --seed N                    overrides the script's seed
  --threads N                 worker threads (0 = up to 2, the default); the output is the same
  -q, --quiet                 no warnings on stderr
  -v, --verbose               a summary on stderr
  -h, --help                  this text
  --version                   version and the build flags that affect determinism

SCRIPT may be '-' for standard input. Script errors are FILE:LINE:COL: message,
the line and a caret.
Exit codes: 0 success, 1 internal error, 2 usage or input error.
)";
}

std::string simulate_version() {
  return version_text("simulate", "counter-based randomness only; output identical for any --threads");
}

Result<SimulateCommand> parse_simulate_command(const std::vector<std::string>& args) {
  SimulateCommand cmd;
  std::vector<std::string> positional;
  ArgumentCursor cursor(args, "simulate");
  while (cursor.next()) {
    const std::string& arg = cursor.option();
    Status status;
    auto take = [&](auto&& parse_and_store) { status = cursor.take(parse_and_store); };
    if (arg == "-h" || arg == "--help") cmd.show_help = true;
    else if (arg == "--version") cmd.show_version = true;
    else if (arg == "-q" || arg == "--quiet") cmd.quiet = true;
    else if (arg == "-v" || arg == "--verbose") cmd.verbose = true;
    else if (arg == "-o" || arg == "--output") status = cursor.take_text(cmd.output);
    else if (arg == "--track") status = cursor.take_text(cmd.track);
    else if (arg == "--particle-track") status = cursor.take_text(cmd.particle_track);
    else if (arg == "--key-tolerance")
      take([&](const std::string& v) { return store(parse_non_negative(v, arg), cmd.key_tolerance); });
    else if (arg == "--threads")
      take([&](const std::string& v) { return store(parse_unsigned<unsigned>(v, arg), cmd.threads); });
    else if (arg == "--seed")
      take([&](const std::string& v) {
        std::uint64_t seed = 0;
        Status s = store(parse_unsigned<std::uint64_t>(v, arg), seed);
        if (s) cmd.seed = seed;
        return s;
      });
    else if (arg.size() > 1 && arg[0] == '-')
      return input_error("unknown option " + arg + " (see simulate --help)");
    else positional.push_back(arg);
    if (!status) return status.error();
  }
  if (cmd.show_help || cmd.show_version) return cmd;
  cmd.arguments = recorded_arguments("simulate", args);
  if (positional.empty()) return input_error("no script given (see simulate --help)");
  if (positional.size() > 2) return input_error("too many files given: " + positional[2] + " (see simulate --help)");
  cmd.script = positional.back();
  if (positional.size() == 2) cmd.parts = positional[0];
  if (cmd.output.empty()) return input_error("no output given: use -o OUT.glb");
  if (!is_gltf_path(cmd.output))
    return input_error("-o " + cmd.output + ": the output must end in .glb or .gltf (or be '-')");
  if (cmd.parts == "-" && cmd.script == "-") return input_error("PARTS and SCRIPT cannot both be standard input");
  int to_stdout = (cmd.output == "-") + (cmd.track == "-") + (cmd.particle_track == "-");
  if (to_stdout > 1) return input_error("only one of -o, --track and --particle-track can be '-'");
  return cmd;
}

}  // namespace shardkit::cli
