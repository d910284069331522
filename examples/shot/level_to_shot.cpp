// level_to_shot: a level file in the seed's format to the shot's inputs: the fleet's
// mesh, the Voronoi seeds that break its ships, and the simulate script that flies
// and hits them (examples/shot/README.md, "From a level to a shot").
#include <string>
#include <vector>

#include "arguments.h"
#include "level_shot.h"
#include "shardkit/io/atomic_file.h"
#include "shardkit/io/output_set.h"
#include "shardkit/io/read_file.h"
#include "shardkit/io/write_gltf.h"
#include "tool.h"

namespace shardkit::cli {
namespace {

struct LevelCommand {
  CommonOptions common;
  std::string levels;
  shot::ShotSettings shot;
};

std::string usage() {
  return R"(Usage: level_to_shot LEVELS -o DIR [--level N] [--seed N] [--scroll S] [--hit-after S]
                     [--settle S] [--time-unit S] [--terrain NAME]

Reads a level file in the seed's format (examples/shot/README.md) and writes, into
the folder DIR:
  fleet.glb   every enemy ship of the level where it waits, one closed mesh
              (hull and canopy materials, UVs)
  seeds.txt   Voronoi seeds, 24 an interceptor, 30 a fighter, 36 a boss, for
              fracture fleet.glb --points seeds.txt
  shot.txt    a simulate script: each ship flies along its velocity from its
              launch (the delays), is hit --hit-after seconds later, breaks where
              it is hit, and its pieces fall, smoke and land on the terrain; with a
              camera `game` that travels with the scroll. An ordinary script to read
              and edit (docs/script.md).

Options:
  -o, --output DIR    the folder to write into (it must exist)
  --level N           the level to start with, from 1 (default 1); `nextlevel` goes on
  --seed N            the seeds' and the script's random seed (default 1)
  --scroll S          units a second the terrain scrolls toward the camera (default 4)
  --hit-after S       seconds from a ship's launch to its hit (default 1.5)
  --settle S          seconds the shot runs on after the last hit (default 2)
  --time-unit S       seconds a level time unit (default 0.01: `normal` is 1 s)
  --terrain NAME      the scenery file the script names (default terrain.glb)
  -q, -v              quiet / verbose
  -h, --help          this text
  --version           version and the build flags that affect determinism
Exit codes: 0 success, 1 internal error, 2 usage or input error.
)";
}

Result<LevelCommand> parse(const std::vector<std::string>& args) {
  LevelCommand cmd;
  shot::ShotSettings& s = cmd.shot;
  ArgumentCursor cursor(args, "level_to_shot");
  std::vector<std::string> positional;
  while (cursor.next()) {
    const std::string arg = cursor.option();
    auto take = [&](auto&& f) { return cursor.take(f); };
    auto seconds = [&](double& target) {
      return take([&](const std::string& v) { return store(parse_non_negative(v, arg), target); });
    };
    Status st;
    if (take_common_option(cursor, cmd.common, st)) {
      if (!st) return st.error();
      continue;
    }
    if (arg == "--level")
      st = take([&](const std::string& v) {
        Result<unsigned> n = parse_unsigned<unsigned>(v, arg);
        if (n && (*n < 1 || *n > 100000)) return Status(input_error(arg + ": must be 1 to 100000"));
        if (n) s.first_level = int(*n) - 1;
        return n ? Status() : Status(n.error());
      });
    else if (arg == "--scroll") st = seconds(s.scroll);
    else if (arg == "--hit-after") st = seconds(s.hit_after);
    else if (arg == "--settle") st = seconds(s.settle);
    else if (arg == "--time-unit") st = take([&](const std::string& v) { return store(parse_positive(v, arg), s.time_unit); });
    else if (arg == "--terrain") st = cursor.take_text(s.terrain);
    else if (arg.size() > 1 && arg[0] == '-') return unknown_option("level_to_shot", arg);
    else positional.push_back(arg);
    if (!st) return st.error();
  }
  if (cmd.common.show_help || cmd.common.show_version) return cmd;
  if (positional.size() != 1) return input_error("give one level file (see level_to_shot --help)");
  if (cmd.common.output.empty()) return input_error("no output folder given: use -o DIR");
  if (s.terrain.empty() || s.terrain.find_first_of("\n\r#\"") != std::string::npos)
    return input_error("--terrain: a file name without newlines, '#' or '\"'");
  cmd.levels = positional[0];
  if (cmd.common.seed) s.seed = *cmd.common.seed;
  return cmd;
}

int run(const LevelCommand& cmd) {
  Result<std::vector<std::uint8_t>> bytes = io::read_file_bytes(cmd.levels);
  if (!bytes) return fail(bytes.error());
  const std::string name = io::input_location(cmd.levels).name;
  Result<std::vector<shot::Level>> levels = shot::parse_levels(std::string(bytes->begin(), bytes->end()), name);
  if (!levels) return fail(levels.error());
  Result<shot::ShotPlan> plan = shot::plan_shot(*levels, cmd.shot, name);
  if (!plan) return fail(Error{plan.error().kind, name + ": " + plan.error().message});
  PartsScene fleet;
  fleet.root_name = "fleet";
  Part hulls;
  hulls.name = "fleet";
  hulls.mesh = plan->fleet.mesh;
  hulls.closed = true;
  fleet.parts.push_back(std::move(hulls));
  fleet.materials = plan->fleet.materials;
  const std::string dir = cmd.common.output + "/";
  io::OutputSet outputs;
  Result<std::vector<std::uint8_t>> glb = io::encode_parts_scene(fleet, io::GltfContainer::Glb);
  if (!glb) return fail(glb.error());
  for (const char* file : {"fleet.glb", "seeds.txt", "shot.txt"})
    if (Status s = io::check_output_path(dir + file); !s) return fail(s.error());
  Status s = outputs.stage(dir + "fleet.glb", *glb);
  if (s) s = outputs.stage(dir + "seeds.txt", shot::seeds_text(plan->seeds));
  if (s) s = outputs.stage(dir + "shot.txt", plan->script);
  if (s) s = outputs.commit();
  if (!s) return fail(s.error());
  if (!cmd.common.quiet())
    std::printf("level_to_shot: %zu ships, %zu seeds, %.2f s: %sfleet.glb, seeds.txt, shot.txt\n", plan->ships.size(),
                plan->seeds.size(), plan->duration, dir.c_str());
  return 0;
}

}  // namespace
}  // namespace shardkit::cli

int main(int argc, char** argv) {
  using namespace shardkit::cli;
  return run_tool<LevelCommand>(
      {"level_to_shot", parse, usage, [] { return version_text("level_to_shot", "counter-based random numbers from --seed"); },
       run},
      argc, argv);
}
