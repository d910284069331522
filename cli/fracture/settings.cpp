#include "settings.h"

#include "arguments.h"

namespace shardkit::cli {
namespace {

Result<fracture::Plane> parse_plane(const std::string& text) {
  Result<std::vector<double>> v = parse_list(text, 4, "--plane");
  if (!v) return v.error();
  fracture::Plane p{(*v)[0], (*v)[1], (*v)[2], (*v)[3]};
  if (p.a == 0 && p.b == 0 && p.c == 0)
    return input_error("--plane " + text + ": A, B and C are all zero, so it is not a plane");
  return p;
}

Result<fracture::SliceGrid> parse_slices(const std::string& text) {
  Result<std::vector<double>> v = parse_list(text, 3, "--slices");
  if (!v) return v.error();
  fracture::SliceGrid grid;
  for (int k = 0; k < 3; ++k) {
    const double n = (*v)[k];
    if (!(n >= 1 && n <= 10000) || n != static_cast<double>(static_cast<unsigned>(n)))
      return input_error("--slices " + text + ": each count must be a whole number from 1 to 10000");
    grid.counts[k] = static_cast<unsigned>(n);
  }
  return grid;
}

Status parse_jitter(const std::string& text, fracture::SliceGrid& grid) {
  Result<std::vector<double>> v = parse_list(text, 2, "--jitter");
  if (!v) return v.error();
  if (!((*v)[0] >= 0 && (*v)[0] < 90)) return input_error("--jitter " + text + ": the angle must be in [0, 90) degrees");
  if (!((*v)[1] >= 0 && (*v)[1] <= 0.5))
    return input_error("--jitter " + text + ": the offset must be in [0, 0.5] (a fraction of the slice spacing)");
  grid.jitter_degrees = (*v)[0];
  grid.jitter_offset = (*v)[1];
  return {};
}

Result<std::vector<std::size_t>> parse_counts(const std::string& text) {
  std::vector<std::size_t> counts;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    Result<std::size_t> n = parse_unsigned<std::size_t>(text.substr(start, comma - start), "--level-counts");
    if (!n) return n.error();
    if (*n == 0) return input_error("--level-counts " + text + ": every count must be at least 1");
    counts.push_back(*n);
    start = comma + 1;
  }
  return counts;
}

Result<std::size_t> parse_seed_count(const std::string& text) {
  Result<std::size_t> n = parse_unsigned<std::size_t>(text, "--voronoi");
  if (n && *n == 0) return input_error("--voronoi: must be at least 1");
  return n;
}

}  // namespace

std::string fracture_usage() {
  return R"(Usage: fracture INPUT -o OUTPUT.glb PATTERN [options]

Cuts a mesh into pieces, closes every cut with a triangulated cap and writes one
glTF node per connected part. PATTERN is one of:
  --plane A,B,C,D [--plane ...]     planes Ax+By+Cz+D=0 in the input's world units
  --voronoi N                       N Voronoi cells from seeds uniform in the volume
  --voronoi N --impact X,Y,Z --radius R
                                    seeds clustered around an impact point: small
                                    pieces within R of it, large ones farther out
  --points FILE                     Voronoi cells from seeds in FILE ("x y z" lines,
                                    '#' comments, or a PLY point cloud)
  --slices NX,NY,NZ [--jitter DEGREES,OFFSET]
                                    a grid of NX*NY*NZ pieces across the bounding box,
                                    each plane tilted up to DEGREES and shifted up to
                                    OFFSET (0..0.5) of the spacing
With --levels L --level-counts N2,..,NL, every piece is broken again, level by level.
With no pattern the parts are the input's separate solids.

Input: .obj (+.mtl), .ply, .stl, .off, .gltf, .glb, .drc; '-' reads standard input.
Output: .glb, or .gltf with an embedded buffer; '-' writes GLB to standard output
(refused when standard output is a terminal). The output records the options that
shape it and the input's file name and content hash, never a folder or output name.

Options:
  -o, --output FILE           output file (required)
  --plane A,B,C,D             a cutting plane; repeat for more, applied in order
  --voronoi N                 Voronoi cells from N random seeds inside the mesh
  --points FILE               Voronoi cells from the seeds in FILE; seeds outside the mesh
                              are kept and counted, repeats dropped with a warning
  --impact X,Y,Z              with --voronoi: cluster 3/4 of the seeds in a sphere here
  --radius R                  the impact sphere's radius (world units)
  --slices NX,NY,NZ           a grid of slices; --jitter DEGREES,OFFSET tilts and shifts them
  --levels L                  break every piece again, L levels deep: with
  --level-counts N2,..,NL     the Voronoi cell count of each level after the first (or
                              N1,N2,..,NL, N1 then being --voronoi). The GLB nests each
                              piece's node under its parent's; only leaves have meshes
  --density RHO               mass per cubic world unit (default 1)
  --max-parts N               refuse to make more than N parts (default 100000): checked
                              before any work against the seeds, slices and levels, then
                              on the input's solids, after every plane, cells and level
  --interior-material NAME    name of the caps' material (default interior)
  --interior-color R,G,B      linear base colour of the caps (default 0.8,0.35,0.25)
  --cap-uv-scale S            cap UVs: 1 UV unit = 1/S world units (default 1)
  --report FILE.json          a JSON report of parts, checks and timings ('-' = stdout)
  --format FMT                input format: obj, ply, stl, off, gltf, glb, drc
  --side-files DIR            folder of the input's side files (an OBJ's .mtl and textures, a
                              .gltf's buffers and images); default: the input's folder, or the
                              working directory for '-'
  --seed N                    seed for --voronoi, --impact and --jitter (default 0); the
                              same seed gives the same bytes
  --threads N                 worker threads (0 = every hardware thread, the default); the
                              output is the same for any N
  -q, --quiet                 no warnings on stderr
  -v, --verbose               a summary and timings on stderr
  -h, --help                  this text
  --version                   version and the build flags that affect determinism

Exit codes: 0 success, 1 internal error, 2 usage or input error, 3 out of memory.
130 (SIGINT) and 143 (SIGTERM): stopped, with the GLB and the report both as they
were and no temporary file left. An output that names another output or the input
is an input error.
)";
}

std::string fracture_version() {
  return version_text("fracture", "counter-based randomness only; output identical for any --threads");
}

namespace {

// Options that shape the output are recorded in its provenance; outputs, verbosity,
// thread counts and folders are not, so they never change the bytes.
bool shapes_output(const std::string& option) {
  // --points names a file: its name and hash go into the provenance's inputs instead.
  return option != "-o" && option != "--output" && option != "--report" && option != "--side-files" && option != "--points" &&
         option != "--threads" && option != "--max-parts" && option != "-q" && option != "--quiet" && option != "-v" && option != "--verbose";
}

Result<std::size_t> parse_max_parts(const std::string& text) {
  Result<std::size_t> n = parse_unsigned<std::size_t>(text, "--max-parts");
  if (n && *n == 0) return input_error("--max-parts: must be at least 1");
  return n;
}

Status parse_fracture_option(ArgumentCursor& cursor, FractureCommand& cmd, std::vector<std::string>& positional,
                             bool& jitter_given, bool& slices_given) {
  const std::string& arg = cursor.option();
  auto take = [&](auto&& parse_and_store) { return cursor.take(parse_and_store); };
  if (Status status; take_common_option(cursor, cmd.common, status)) return status;
  if (arg == "--report") return cursor.take_text(cmd.report);
  if (arg == "--format") return cursor.take_text(cmd.input_format);
  if (arg == "--side-files") return cursor.take_text(cmd.side_files);
  if (arg == "--interior-material")
    return take([&](const std::string& v) { return store(parse_name(v, arg), cmd.fracture.interior_material_name); });
  if (arg == "--plane")
    return take([&](const std::string& v) { return store(parse_plane(v), cmd.fracture.planes.emplace_back()); });
  if (arg == "--voronoi")
    return take([&](const std::string& v) { return store(parse_seed_count(v), cmd.fracture.voronoi_count); });
  if (arg == "--points") return cursor.take_text(cmd.points_file);
  if (arg == "--impact")
    return take([&](const std::string& v) {
      Result<std::vector<double>> p = parse_list(v, 3, arg);
      if (!p) return Status(p.error());
      if (!cmd.fracture.impact) cmd.fracture.impact.emplace();
      cmd.has_impact = true;
      cmd.fracture.impact->centre = {(*p)[0], (*p)[1], (*p)[2]};
      return Status();
    });
  if (arg == "--radius")
    return take([&](const std::string& v) {
      if (!cmd.fracture.impact) cmd.fracture.impact.emplace();
      cmd.has_radius = true;
      return store(parse_positive(v, arg), cmd.fracture.impact->radius);
    });
  if (arg == "--slices")
    return take([&](const std::string& v) {
      slices_given = true;
      Result<fracture::SliceGrid> grid = parse_slices(v);
      if (!grid) return Status(grid.error());
      const fracture::SliceGrid old = cmd.fracture.slices.value_or(fracture::SliceGrid{});
      cmd.fracture.slices = *grid;
      cmd.fracture.slices->jitter_degrees = old.jitter_degrees;
      cmd.fracture.slices->jitter_offset = old.jitter_offset;
      return Status();
    });
  if (arg == "--jitter")
    return take([&](const std::string& v) {
      fracture::SliceGrid grid = cmd.fracture.slices.value_or(fracture::SliceGrid{});
      if (Status s = parse_jitter(v, grid); !s) return s;
      jitter_given = true;
      cmd.fracture.slices = grid;
      return Status();
    });
  if (arg == "--levels")
    return take([&](const std::string& v) { return store(parse_unsigned<std::size_t>(v, arg), cmd.levels); });
  if (arg == "--level-counts")
    return take([&](const std::string& v) { return store(parse_counts(v), cmd.level_counts); });
  if (arg == "--max-parts")
    return take([&](const std::string& v) { return store(parse_max_parts(v), cmd.fracture.max_parts); });
  if (arg == "--density")
    return take([&](const std::string& v) { return store(parse_positive(v, arg), cmd.fracture.density); });
  if (arg == "--cap-uv-scale")
    return take([&](const std::string& v) { return store(parse_positive(v, arg), cmd.fracture.cap_uv_scale); });
  if (arg == "--interior-color")
    return take([&](const std::string& v) { return store(parse_colour(v, arg), cmd.fracture.interior_color); });
  if (arg.size() > 1 && arg[0] == '-') return unknown_option("fracture", arg);
  positional.push_back(arg);
  return {};
}

}  // namespace

namespace {

// --levels L --level-counts: L - 1 counts for levels 2..L after the pattern, or L
// counts where the first is level 1's --voronoi.
Status apply_levels(FractureCommand& cmd) {
  if (cmd.levels == 0 && cmd.level_counts.empty()) return {};
  if (cmd.levels < 2) return input_error("--levels must be at least 2 (level 1 is the pattern itself)");
  if (cmd.level_counts.empty()) return input_error("--levels needs --level-counts");
  std::vector<std::size_t> counts = cmd.level_counts;
  if (counts.size() == cmd.levels) {
    if (cmd.fracture.voronoi_count > 0 && cmd.fracture.voronoi_count != counts[0])
      return input_error("--level-counts starts with " + std::to_string(counts[0]) + " but --voronoi says " +
                         std::to_string(cmd.fracture.voronoi_count));
    cmd.fracture.voronoi_count = counts[0];
    counts.erase(counts.begin());
  }
  if (counts.size() + 1 != cmd.levels)
    return input_error("--levels " + std::to_string(cmd.levels) + " needs " + std::to_string(cmd.levels - 1) + " or " +
                       std::to_string(cmd.levels) + " --level-counts, not " + std::to_string(cmd.level_counts.size()));
  cmd.fracture.level_counts = std::move(counts);
  return {};
}

// One pattern, and each option with the one it belongs to.
Status check_pattern(const FractureCommand& cmd, bool jitter_given, bool slices_given) {
  const fracture::FractureSettings& f = cmd.fracture;
  if (jitter_given && !slices_given) return input_error("--jitter needs --slices");
  if (cmd.has_impact && !cmd.has_radius) return input_error("--impact needs --radius");
  if (cmd.has_radius && !cmd.has_impact) return input_error("--radius needs --impact");
  if (f.impact && f.voronoi_count == 0) return input_error("--impact needs --voronoi N");
  const int patterns = !f.planes.empty() + (f.voronoi_count > 0) + !cmd.points_file.empty() + slices_given;
  if (patterns > 1) return input_error("give one pattern: --plane, --voronoi, --points or --slices (see fracture --help)");
  return {};
}

}  // namespace

Result<FractureCommand> parse_fracture_command(const std::vector<std::string>& args) {
  FractureCommand cmd;
  std::vector<std::string> positional;
  bool jitter_given = false, slices_given = false;
  ArgumentCursor cursor(args, "fracture");
  while (cursor.next()) {
    const std::size_t before = positional.size();
    if (Status s = parse_fracture_option(cursor, cmd, positional, jitter_given, slices_given); !s) return s.error();
    if (positional.size() == before && shapes_output(cursor.option())) cursor.record_into(cmd.recorded);
  }
  if (cmd.common.show_help || cmd.common.show_version) return cmd;
  cmd.fracture.threads = cmd.common.threads;
  cmd.fracture.seed = cmd.common.seed.value_or(0);
  if (Status s = apply_levels(cmd); !s) return s.error();
  if (Status s = check_pattern(cmd, jitter_given, slices_given); !s) return s.error();
  const std::string& output = cmd.common.output;
  if (positional.empty()) return input_error("no input file given (see fracture --help)");
  if (positional.size() > 1) return input_error("more than one input file given: " + positional[1]);
  cmd.input = positional[0];
  if (output.empty()) return input_error("no output given: use -o OUTPUT.glb");
  if (!is_gltf_path(output))
    return input_error("-o " + output + ": the output must end in .glb or .gltf (or be '-')");
  if (output == "-" && cmd.report == "-")
    return input_error("--report - and -o - would both write to standard output");
  return cmd;
}

}  // namespace shardkit::cli
