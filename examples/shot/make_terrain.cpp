// make_terrain: the seed's fault-line terrain as a scenery GLB for `simulate`'s
// `scenery` statement (examples/shot/README.md).
#include <string>
#include <vector>

#include "arguments.h"
#include "shardkit/io/write_gltf.h"
#include "terrain.h"
#include "tool.h"

namespace shardkit::cli {
namespace {

struct TerrainCommand {
  CommonOptions common;
  shot::TerrainSettings terrain;
  int texels = 8;
  Vec3 origin;
  int boards = 1;
};

std::string usage() {
  return R"(Usage: make_terrain -o terrain.glb [--seed N] [--points N] [--spacing D] [--faults N]
                    [--step S] [--min H] [--max H] [--texels N] [--origin X,Y,Z] [--boards N]

The seed's terrain by fault formation: a grid of N x N height points (default 65,
0.96 apart, centred on the origin in the x-z plane); each of --faults random lines
through the centre (default 800) lifts or lowers everything on one side of it by
U(-S, S) (default 0.08). Edge points stay at height 0; a point pushed past --min or
--max (default -2, 2) is pushed back inside by a random amount, never clamped. Written
as one scenery node with smooth normals and a texture over the squares, lighter
higher up. The same seed gives the same bytes.

Options:
  -o, --output FILE   the GLB (or .gltf) to write
  --seed N            the random seed (default 1)
  --points N          height points a side, 3 to 4097 (default 65)
  --spacing D         between neighbouring points (default 0.96)
  --faults N          fault lines (default 800)
  --step S            the largest move of one fault (default 0.08)
  --min H, --max H    the height limits (default -2, 2)
  --texels N          texture pixels a square, 1 to 64 (default 8)
  --origin X,Y,Z      where the board's centre point goes (default 0,0,0)
  --boards N          N boards in a row along -z, seeds N, N + 1, ... (default 1): their
                      edges are at height 0, so the strip is seamless
  -q, -v              quiet / verbose
  -h, --help          this text
  --version           version and the build flags that affect determinism
Exit codes: 0 success, 1 internal error, 2 usage or input error.
)";
}

Result<int> parse_int(const std::string& text, const std::string& what) {
  Result<unsigned> n = parse_unsigned<unsigned>(text, what);
  if (!n) return n.error();
  if (*n > 10000000u) return input_error(what + ": '" + text + "' is too large");
  return int(*n);
}

Result<TerrainCommand> parse(const std::vector<std::string>& args) {
  TerrainCommand cmd;
  ArgumentCursor cursor(args, "make_terrain");
  shot::TerrainSettings& t = cmd.terrain;
  while (cursor.next()) {
    const std::string arg = cursor.option();
    auto take = [&](auto&& f) { return cursor.take(f); };
    Status s;
    if (take_common_option(cursor, cmd.common, s)) {
      if (!s) return s.error();
      continue;
    }
    if (arg == "--points") s = take([&](const std::string& v) { return store(parse_int(v, arg), t.points); });
    else if (arg == "--faults") s = take([&](const std::string& v) { return store(parse_int(v, arg), t.faults); });
    else if (arg == "--texels") s = take([&](const std::string& v) { return store(parse_int(v, arg), cmd.texels); });
    else if (arg == "--boards") s = take([&](const std::string& v) { return store(parse_int(v, arg), cmd.boards); });
    else if (arg == "--spacing") s = take([&](const std::string& v) { return store(parse_positive(v, arg), t.spacing); });
    else if (arg == "--step") s = take([&](const std::string& v) { return store(parse_non_negative(v, arg), t.fault_step); });
    else if (arg == "--min") s = take([&](const std::string& v) { return store(parse_number(v, arg), t.min_height); });
    else if (arg == "--max") s = take([&](const std::string& v) { return store(parse_number(v, arg), t.max_height); });
    else if (arg == "--origin")
      s = take([&](const std::string& v) {
        Result<std::vector<double>> p = parse_list(v, 3, arg);
        if (p) cmd.origin = {(*p)[0], (*p)[1], (*p)[2]};
        return p ? Status() : Status(p.error());
      });
    else return unknown_option("make_terrain", arg);
    if (!s) return s.error();
  }
  if (cmd.common.show_help || cmd.common.show_version) return cmd;
  if (cmd.common.output.empty()) return input_error("no output given: use -o terrain.glb");
  if (cmd.common.seed) t.seed = *cmd.common.seed;
  if (cmd.boards < 1 || cmd.boards > 64) return input_error("--boards: must be 1 to 64");
  return cmd;
}

// Board k (seed + k) sits one board's width further along -z than board k - 1: their
// edges are all at height 0, so the strip is seamless.
int run(const TerrainCommand& cmd) {
  PartsScene scene;
  scene.root_name = "terrain";
  const double width = (cmd.terrain.points - 1) * cmd.terrain.spacing;
  for (int k = 0; k < cmd.boards; ++k) {
    shot::TerrainSettings board = cmd.terrain;
    board.seed = cmd.terrain.seed + std::uint64_t(k);
    Result<shot::HeightField> field = shot::fault_line_terrain(board);
    if (!field) return fail(field.error());
    Result<Scenery> terrain = shot::terrain_scenery(*field, cmd.texels, cmd.origin + Vec3{0, 0, -width * k});
    if (!terrain) return fail(terrain.error());
    if (cmd.boards > 1) terrain->name = "terrain_" + std::to_string(k);
    scene.scenery.push_back(std::move(*terrain));
  }
  if (Status s = io::write_parts_scene(scene, cmd.common.output); !s) return fail(s.error());
  return 0;
}

}  // namespace
}  // namespace shardkit::cli

int main(int argc, char** argv) {
  using namespace shardkit::cli;
  return run_tool<TerrainCommand>(
      {"make_terrain", parse, usage, [] { return version_text("make_terrain", "counter-based random numbers from --seed"); },
       run},
      argc, argv);
}
