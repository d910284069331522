#include "settings.h"

#include "arguments.h"

namespace shardkit::cli {

std::string simulate_usage() {
  return R"(Usage: simulate [PARTS.glb] SCRIPT -o OUT.glb [options]

Runs an action-list script (docs/script.md): the parts of PARTS.glb (from fracture)
ride the `pieces` group as rigid bodies, other groups are particles. OUT.glb is the
parts plus an animation named `simulate` (translation and rotation of every part at
every frame) and the particle groups in the SHARDKIT_particles extension. OUT.glb
records the options that shape it and its inputs' file names and content hashes,
never a folder or output name; '-o -' is refused when standard output is a terminal.
Without PARTS.glb the script simulates particle groups alone.

Options:
  -o, --output FILE           the animated GLB (.glb or .gltf; '-' = standard output)
  --track FILE                per frame and part: frame,time,node,tx,ty,tz,qx,qy,qz,qw
                              (.csv, or .jsonl for JSON lines)
  --particle-track FILE       per frame and live particle: frame,time,group,id,px,py,pz,vx,vy,vz,age
  --key-tolerance T           drop animation keys that linear interpolation gives back
                              within T (world units; radians for rotations). Default 0
  --seed N                    overrides the script's seed
  --threads N                 worker threads (0 = every hardware thread, the default);
                              the output is the same for any N
  -q, --quiet                 no warnings on stderr
  -v, --verbose               a summary on stderr
  -h, --help                  this text
  --version                   version and the build flags that affect determinism

SCRIPT may be '-' for standard input. Script errors are FILE:LINE:COL: message,
the line and a caret.
Exit codes: 0 success, 1 internal error, 2 usage or input error, 3 out of memory.
130 (SIGINT) and 143 (SIGTERM): stopped, with the GLB and the tracks all as they
were and no temporary file left. An output that names another output, PARTS or
SCRIPT is an input error.
)";
}

std::string simulate_version() {
  return version_text("simulate", "counter-based randomness only; output identical for any --threads");
}

namespace {

// Outputs, verbosity and thread counts never shape the output, so they are not recorded.
bool shapes_output(const std::string& option) {
  return option == "--key-tolerance" || option == "--seed";
}

Status parse_simulate_option(ArgumentCursor& cursor, SimulateCommand& cmd, std::vector<std::string>& positional) {
  const std::string& arg = cursor.option();
  if (Status status; take_common_option(cursor, cmd.common, status)) return status;
  if (arg == "--track") return cursor.take_text(cmd.track);
  if (arg == "--particle-track") return cursor.take_text(cmd.particle_track);
  if (arg == "--key-tolerance")
    return cursor.take([&](const std::string& v) { return store(parse_non_negative(v, arg), cmd.key_tolerance); });
  if (arg.size() > 1 && arg[0] == '-') return unknown_option("simulate", arg);
  positional.push_back(arg);
  return {};
}

}  // namespace

Result<SimulateCommand> parse_simulate_command(const std::vector<std::string>& args) {
  SimulateCommand cmd;
  std::vector<std::string> positional;
  ArgumentCursor cursor(args, "simulate");
  while (cursor.next()) {
    if (Status s = parse_simulate_option(cursor, cmd, positional); !s) return s.error();
    if (shapes_output(cursor.option())) cursor.record_into(cmd.recorded);
  }
  if (cmd.common.show_help || cmd.common.show_version) return cmd;
  const std::string& output = cmd.common.output;
  if (positional.empty()) return input_error("no script given (see simulate --help)");
  if (positional.size() > 2) return input_error("too many files given: " + positional[2] + " (see simulate --help)");
  cmd.script = positional.back();
  if (positional.size() == 2) cmd.parts = positional[0];
  if (output.empty()) return input_error("no output given: use -o OUT.glb");
  if (!is_gltf_path(output))
    return input_error("-o " + output + ": the output must end in .glb or .gltf (or be '-')");
  if (cmd.parts == "-" && cmd.script == "-") return input_error("PARTS and SCRIPT cannot both be standard input");
  int to_stdout = (output == "-") + (cmd.track == "-") + (cmd.particle_track == "-");
  if (to_stdout > 1) return input_error("only one of -o, --track and --particle-track can be '-'");
  return cmd;
}

}  // namespace shardkit::cli
