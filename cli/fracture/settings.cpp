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
Output: .glb, or .gltf with an embedded buffer; '-' writes GLB to standard output
(refused when standard output is a terminal). The output records the options that
shape it and the input's file name and content hash, never a folder or output name.

Options:
  -o, --output FILE           output file (required)
  --plane A,B,C,D             a cutting plane; repeat for more, applied in order
  --density RHO               mass per cubic world unit (default 1)
  --max-parts N               refuse to make more than N parts (default 100000): checked on
                              the input's solids and after every plane, before more work
  --interior-material NAME    name of the caps' material (default interior)
  --interior-color R,G,B      linear base colour of the caps (default 0.8,0.35,0.25)
  --cap-uv-scale S            cap UVs: 1 UV unit = 1/S world units (default 1)
  --report FILE.json          a JSON report of parts, checks and timings ('-' = stdout)
  --format FMT                input format: obj, ply, stl, off, gltf, glb, drc
  --side-files DIR            folder of the input's side files (an OBJ's .mtl and textures, a
                              .gltf's buffers and images); default: the input's folder, or the
                              working directory for '-'
  --seed N                    recorded; plane cuts use no randomness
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
  return option != "-o" && option != "--output" && option != "--report" && option != "--side-files" &&
         option != "--threads" && option != "--max-parts" && option != "-q" && option != "--quiet" && option != "-v" && option != "--verbose";
}

Result<std::size_t> parse_max_parts(const std::string& text) {
  Result<std::size_t> n = parse_unsigned<std::size_t>(text, "--max-parts");
  if (n && *n == 0) return input_error("--max-parts: must be at least 1");
  return n;
}

Status parse_fracture_option(ArgumentCursor& cursor, FractureCommand& cmd, std::vector<std::string>& positional) {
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

Result<FractureCommand> parse_fracture_command(const std::vector<std::string>& args) {
  FractureCommand cmd;
  std::vector<std::string> positional;
  ArgumentCursor cursor(args, "fracture");
  while (cursor.next()) {
    const std::size_t before = positional.size();
    if (Status s = parse_fracture_option(cursor, cmd, positional); !s) return s.error();
    if (positional.size() == before && shapes_output(cursor.option())) cursor.record_into(cmd.recorded);
  }
  if (cmd.common.show_help || cmd.common.show_version) return cmd;
  cmd.fracture.threads = cmd.common.threads;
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
