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

}  // namespace

std::string fracture_usage() {
  return R"(Usage: fracture INPUT -o OUTPUT.glb --plane A,B,C,D [--plane A,B,C,D ...] [options]

Cuts a mesh by planes Ax+By+Cz+D=0 (in the input's world units), closes every cut
with a triangulated cap and writes one glTF node per connected part.

Input: .obj (+.mtl), .ply, .stl, .off, .gltf, .glb, .drc; '-' reads standard input.
Output: .glb, or .gltf with an embedded buffer; '-' writes GLB to standard output.

Options:
  -o, --output FILE           output file (required)
  --plane A,B,C,D             a cutting plane; repeat for more, applied in order
  --density RHO               mass per cubic world unit (default 1)
  --interior-material NAME    name of the caps' material (default interior)
  --interior-color R,G,B      linear base colour of the caps (default 0.8,0.35,0.25)
  --cap-uv-scale S            cap UVs: 1 UV unit = 1/S world units (default 1)
  --report FILE.json          a JSON report of parts, checks and timings ('-' = stdout)
  --format FMT                input format: obj, ply, stl, off, gltf, glb, drc
  --seed N                    recorded; plane cuts use no randomness
  --threads N                 worker threads (0 = up to 2, the default); the output is the same
  -q, --quiet                 no warnings on stderr
  -v, --verbose               a summary and timings on stderr
  -h, --help                  this text
  --version                   version and the build flags that affect determinism

Exit codes: 0 success, 1 internal error, 2 usage or input error.
)";
}

std::string fracture_version() {
  return version_text("fracture", "counter-based randomness only; output identical for any --threads");
}

Result<FractureCommand> parse_fracture_command(const std::vector<std::string>& args) {
  FractureCommand cmd;
  std::vector<std::string> positional;
  ArgumentCursor cursor(args, "fracture");
  while (cursor.next()) {
    const std::string& arg = cursor.option();
    Status status;
    auto take = [&](auto&& parse_and_store) { status = cursor.take(parse_and_store); };
    if (arg == "-h" || arg == "--help") cmd.show_help = true;
    else if (arg == "--version") cmd.show_version = true;
    else if (arg == "-q" || arg == "--quiet") cmd.verbosity = Verbosity::Quiet;
    else if (arg == "-v" || arg == "--verbose") cmd.verbosity = Verbosity::Verbose;
    else if (arg == "-o" || arg == "--output") status = cursor.take_text(cmd.output);
    else if (arg == "--report") status = cursor.take_text(cmd.report);
    else if (arg == "--format") status = cursor.take_text(cmd.input_format);
    else if (arg == "--interior-material")
      take([&](const std::string& v) { return store(parse_name(v, arg), cmd.fracture.interior_material_name); });
    else if (arg == "--plane")
      take([&](const std::string& v) { return store(parse_plane(v), cmd.fracture.planes.emplace_back()); });
    else if (arg == "--density")
      take([&](const std::string& v) { return store(parse_positive(v, arg), cmd.fracture.density); });
    else if (arg == "--cap-uv-scale")
      take([&](const std::string& v) { return store(parse_positive(v, arg), cmd.fracture.cap_uv_scale); });
    else if (arg == "--interior-color")
      take([&](const std::string& v) { return store(parse_colour(v, arg), cmd.fracture.interior_color); });
    else if (arg == "--threads")
      take([&](const std::string& v) { return store(parse_unsigned<unsigned>(v, arg), cmd.fracture.threads); });
    else if (arg == "--seed")
      take([&](const std::string& v) { return store(parse_unsigned<std::uint64_t>(v, arg), cmd.seed); });
    else if (arg.size() > 1 && arg[0] == '-')
      return input_error("unknown option " + arg + " (see fracture --help)");
    else positional.push_back(arg);
    if (!status) return status.error();
  }
  if (cmd.show_help || cmd.show_version) return cmd;
  cmd.arguments = recorded_arguments("fracture", args);
  if (positional.empty()) return input_error("no input file given (see fracture --help)");
  if (positional.size() > 1) return input_error("more than one input file given: " + positional[1]);
  cmd.input = positional[0];
  if (cmd.output.empty()) return input_error("no output given: use -o OUTPUT.glb");
  if (!is_gltf_path(cmd.output))
    return input_error("-o " + cmd.output + ": the output must end in .glb or .gltf (or be '-')");
  if (cmd.output == "-" && cmd.report == "-")
    return input_error("--report - and -o - would both write to standard output");
  return cmd;
}

}  // namespace shardkit::cli
