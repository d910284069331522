#include "settings.h"

#include <algorithm>
#include <cctype>
#include <set>

#include "arguments.h"
#include "shardkit/text.h"

namespace shardkit::cli {
namespace {

// Options that only mean something in one of the two modes.
const std::set<std::string> kCompareOnly{"--max-rmse", "--max-diff", "--max-pixels", "--diff"};
const std::set<std::string> kRenderOnly{"-o",    "--output", "--frames", "--size",  "--samples", "--background",
                                        "--camera", "--eye", "--target", "--fov",   "--aov",     "--png",   "--compression",
                                        "--jobs",   "--device", "--seed",   "--threads", "--motion-blur", "--motion-samples",
                                        "--contact-sheet", "--sheet-columns"};

Result<std::array<int, 2>> parse_size(const std::string& text) {
  auto x = text.find('x');
  if (x == std::string::npos) return input_error("--size: '" + text + "' is not WxH (e.g. 1280x720)");
  Result<unsigned> w = parse_unsigned<unsigned>(text.substr(0, x), "--size");
  Result<unsigned> h = parse_unsigned<unsigned>(text.substr(x + 1), "--size");
  if (!w || !h) return input_error("--size: '" + text + "' is not WxH (e.g. 1280x720)");
  // 16384 is the smallest GL_MAX_RENDERBUFFER_SIZE among the drivers render targets.
  if (*w < 1 || *h < 1 || *w > 16384 || *h > 16384)
    return input_error("--size: " + text + ": width and height must be 1 to 16384");
  return std::array<int, 2>{int(*w), int(*h)};
}

// llvmpipe (Mesa 22.3, the software device) multisamples at 4 only: 2 is rounded up
// to 4, and GL_MAX_SAMPLES (colour, depth and the R32UI id target alike) is 4. So 8
// and 16 are offered only with --device gpu, where the renderer checks the device's
// own limit.
constexpr int kSoftwareMaxSamples = 4;

Result<int> parse_samples(const std::string& text) {
  Result<unsigned> n = parse_unsigned<unsigned>(text, "--samples");
  if (!n) return n.error();
  if (*n != 1 && *n != 2 && *n != 4 && *n != 8 && *n != 16)
    return input_error("--samples: must be 1, 2, 4, 8 or 16, got " + text);
  return int(*n);
}

Result<std::array<double, 4>> parse_background(const std::string& text) {
  std::size_t commas = 0;
  for (char c : text) commas += c == ',';
  Result<std::vector<double>> v = parse_list(text, commas == 3 ? 4 : 3, "--background");
  if (!v) return v.error();
  for (double x : *v)
    if (x < 0 || x > 1) return input_error("--background: components must be in 0..1, got " + text);
  return std::array<double, 4>{(*v)[0], (*v)[1], (*v)[2], v->size() == 4 ? (*v)[3] : 1.0};
}

Result<Vec3> parse_point(const std::string& text, const std::string& what) {
  Result<std::vector<double>> v = parse_list(text, 3, what);
  if (!v) return v.error();
  return Vec3{(*v)[0], (*v)[1], (*v)[2]};
}

// A fraction of a frame: 0 < SHUTTER <= 1 (1 = the whole frame, as a 360-degree shutter).
Result<double> parse_shutter(const std::string& text) {
  Result<double> v = parse_number(text, "--motion-blur");
  if (v && !(*v > 0 && *v <= 1)) return input_error("--motion-blur: the shutter must be in (0, 1] of a frame, got " + text);
  return v;
}

Result<int> parse_motion_samples(const std::string& text) {
  Result<unsigned> n = parse_unsigned<unsigned>(text, "--motion-samples");
  if (n && (*n < 2 || *n > 256)) return input_error("--motion-samples: must be 2 to 256, got " + text);
  if (!n) return n.error();
  return int(*n);
}

Result<double> parse_fov(const std::string& text) {
  Result<double> v = parse_number(text, "--fov");
  if (v && !(*v > 0 && *v < 180)) return input_error("--fov: must be between 0 and 180 degrees, got " + text);
  return v;
}

Result<AovSelection> parse_aovs(const std::string& text) {
  AovSelection a{false, false, false, false, false, false};
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t comma = std::min(text.find(',', start), text.size());
    std::string item = text.substr(start, comma - start);
    if (item == "rgba") a.rgba = true;
    else if (item == "z") a.z = true;
    else if (item == "n") a.n = true;
    else if (item == "p") a.p = true;
    else if (item == "v") a.v = true;
    else if (item == "id") a.id = true;
    else return input_error("--aov: unknown channel group '" + item + "' (choose from rgba,z,n,p,v,id)");
    start = comma + 1;
  }
  return a;
}

// The channels a --max-* prefix names: an EXR channel or an --aov group.
Result<std::vector<std::string>> channels_named(const std::string& name, const std::string& what) {
  if (name.empty()) return std::vector<std::string>{""};
  if (name == "id") return std::vector<std::string>{"id"};
  std::string all;
  for (const FloatChannelGroup& g : kFloatChannelGroups) {
    if (name == g.aov) return std::vector<std::string>(g.names, g.names + g.components);
    for (int c = 0; c < g.components; ++c) {
      if (name == g.names[c]) return std::vector<std::string>{g.names[c]};
      all += std::string(g.names[c]) + ", ";
    }
  }
  std::string groups;
  for (const FloatChannelGroup& g : kFloatChannelGroups) groups += std::string(groups.empty() ? "" : ", ") + g.aov;
  return input_error(what + ": unknown channel '" + name + "' (" + all + "id, or " + groups + ")");
}

// "[CHANNEL=]VALUE" for --max-rmse, --max-diff and --max-pixels.
Status store_tolerance(CompareCommand& cmp, const std::string& option, const std::string& text) {
  auto eq = text.find('=');
  std::string name = eq == std::string::npos ? "" : text.substr(0, eq);
  std::string value = eq == std::string::npos ? text : text.substr(eq + 1);
  Result<std::vector<std::string>> channels = channels_named(name, option);
  if (!channels) return channels.error();
  bool percent = option == "--max-pixels" && !value.empty() && value.back() == '%';
  if (percent) value.pop_back();
  Result<double> v = parse_non_negative(value, option);
  if (!v) return v.error();
  for (const std::string& c : *channels) {
    ToleranceGiven& t = cmp.given[c];
    if (option == "--max-rmse") t.max_rmse = *v;
    else if (option == "--max-diff") t.max_diff = *v;
    else t.max_pixels = *v, t.max_pixels_percent = percent;
  }
  return {};
}

struct Parsed {
  RenderCommand cmd;
  CompareCommand compare;
  std::vector<std::string> positional;
  std::set<std::string> seen;
  std::string device = "software";
};

Status parse_option(ArgumentCursor& cursor, Parsed& p) {
  const std::string& arg = cursor.option();
  RenderCommand& cmd = p.cmd;
  auto take = [&](auto&& parse_and_store) { return cursor.take(parse_and_store); };
  if (Status status; take_common_option(cursor, cmd.common, status)) return status;
  if (arg == "--png") cmd.png = true;
  else if (arg == "--compare") p.seen.insert(arg);
  else if (arg == "--camera") return take([&](const std::string& v) { return store(parse_name(v, arg), cmd.camera); });
  else if (arg == "--device") return cursor.take_text(p.device);
  else if (arg == "--diff") return cursor.take_text(p.compare.diff);
  else if (arg == "--frames") return take([&](const std::string& v) { return store(parse_frame_range(v), cmd.frames); });
  else if (arg == "--samples") return take([&](const std::string& v) { return store(parse_samples(v), cmd.samples); });
  else if (arg == "--fov") return take([&](const std::string& v) { return store(parse_fov(v), cmd.fov_degrees); });
  else if (arg == "--contact-sheet") return cursor.take_text(cmd.contact_sheet);
  else if (arg == "--sheet-columns")
    return take([&](const std::string& v) {
      Status s = store(parse_unsigned<int>(v, arg), cmd.sheet_columns);
      if (s && (cmd.sheet_columns < 1 || cmd.sheet_columns > 1024))
        return Status(input_error("--sheet-columns: must be 1 to 1024, got " + v));
      return s;
    });
  else if (arg == "--motion-blur")
    return take([&](const std::string& v) { return store(parse_shutter(v), cmd.motion_blur); });
  else if (arg == "--motion-samples")
    return take([&](const std::string& v) { return store(parse_motion_samples(v), cmd.motion_samples); });
  else if (arg == "--aov") return take([&](const std::string& v) { return store(parse_aovs(v), cmd.aovs); });
  else if (arg == "--compression")
    return take([&](const std::string& v) {
      if (io::parse_exr_compression(v, cmd.compression)) return Status();
      return Status(input_error("--compression: unknown compression '" + v + "' (choose from zip, zips, piz, rle, none, dwaa)"));
    });
  else if (arg == "--background")
    return take([&](const std::string& v) { return store(parse_background(v), cmd.background); });
  else if (arg == "--size")
    return take([&](const std::string& v) {
      Result<std::array<int, 2>> size = parse_size(v);
      if (size) cmd.width = (*size)[0], cmd.height = (*size)[1];
      return size ? Status() : Status(size.error());
    });
  else if (arg == "--eye" || arg == "--target")
    return take([&](const std::string& v) {
      Result<Vec3> point = parse_point(v, arg);
      if (point) (arg == "--eye" ? cmd.eye : cmd.target) = *point;
      return point ? Status() : Status(point.error());
    });
  else if (arg == "--jobs")
    return take([&](const std::string& v) {
      Status s = store(parse_unsigned<unsigned>(v, arg), cmd.jobs);
      if (s && cmd.jobs > 64) return Status(input_error("--jobs: must be 0 (automatic) to 64, got " + v));
      return s;
    });
  else if (kCompareOnly.count(arg))
    return take([&](const std::string& v) { return store_tolerance(p.compare, arg, v); });
  else if (arg.size() > 1 && arg[0] == '-')
    return unknown_option("render", arg);
  else p.positional.push_back(arg);
  return {};
}

Status check_compare(Parsed& p) {
  for (const std::string& o : p.seen)
    if (kRenderOnly.count(o)) return input_error(o + " is for rendering, not --compare (see render --help)");
  if (p.positional.size() != 2) return input_error("--compare needs two EXR files: render --compare A.exr B.exr");
  p.compare.first = p.positional[0];
  p.compare.second = p.positional[1];
  p.cmd.compare = p.compare;
  return {};
}

Status check_render(Parsed& p) {
  RenderCommand& cmd = p.cmd;
  for (const std::string& o : p.seen)
    if (kCompareOnly.count(o)) return input_error(o + " is for --compare (see render --help)");
  if (p.positional.empty()) return input_error("no scene given (see render --help)");
  if (p.positional.size() > 1) return input_error("too many files given: " + p.positional[1] + " (see render --help)");
  cmd.scene = p.positional[0];
  const std::string& output = cmd.common.output;
  if (output.empty()) return input_error("no output given: use -o 'frames/%04d.exr'");
  if (!ends_with_ignoring_case(output, ".exr")) return input_error("-o " + output + ": the output must end in .exr");
  if (Result<FramePattern> pattern = parse_frame_pattern(output); !pattern) return pattern.error();
  if (p.device != "software" && p.device != "gpu")
    return input_error("--device: '" + p.device + "' is not software or gpu");
  cmd.gpu = p.device == "gpu";
  if (!cmd.gpu && cmd.samples > kSoftwareMaxSamples)
    return input_error("--samples " + std::to_string(cmd.samples) + ": the software device (llvmpipe) has at most " +
                       std::to_string(kSoftwareMaxSamples) + " samples; 8 and 16 need --device gpu");
  if (cmd.eye.has_value() != cmd.target.has_value()) return input_error("--eye and --target go together");
  if (!cmd.contact_sheet.empty() && !ends_with_ignoring_case(cmd.contact_sheet, ".png"))
    return input_error("--contact-sheet " + cmd.contact_sheet + ": the sheet must end in .png");
  if (p.seen.count("--sheet-columns") && cmd.contact_sheet.empty())
    return input_error("--sheet-columns needs --contact-sheet FILE.png");
  if (p.seen.count("--motion-samples") && cmd.motion_blur == 0)
    return input_error("--motion-samples needs --motion-blur SHUTTER");
  if (!cmd.camera.empty() && (cmd.eye || p.seen.count("--fov")))
    return input_error("--camera takes the glTF camera's own position and fov: leave out --eye, --target and --fov");
  if (cmd.eye && *cmd.eye == *cmd.target) return input_error("--eye and --target are the same point");
  return {};
}

}  // namespace

ChannelTolerance CompareCommand::for_channel(const std::string& channel) const {
  ChannelTolerance t;
  for (const std::string& key : {std::string(), channel}) {
    auto it = given.find(key);
    if (it == given.end()) continue;
    const ToleranceGiven& g = it->second;
    if (g.max_rmse) t.max_rmse = *g.max_rmse;
    if (g.max_diff) t.max_diff = *g.max_diff;
    if (g.max_pixels) t.max_pixels = *g.max_pixels, t.max_pixels_percent = g.max_pixels_percent;
  }
  return t;
}

std::string render_usage() {
  return R"(Usage: render SCENE.glb -o 'frames/%04d.exr' [options]
       render --compare A.exr B.exr [--max-rmse X] [--max-diff Y] [--max-pixels N] [--diff OUT.exr]

Renders the parts of SCENE.glb (from fracture or simulate) through OpenGL, one EXR
per frame of its animation: R, G, B, A (half, linear, premultiplied), Z (float,
depth along the camera's viewing axis; +inf for background), N.X, N.Y, N.Z (world
normals, half), id (uint: the glTF node index of the part or scenery node seen; 0
for background); with --aov p, P.X, P.Y, P.Z (world position, float); with --aov v,
motion vectors in pixels a frame, x right and y up: Vector.X, .Y (from the previous
frame) and .Z, .W (to the next), Blender's vector pass, with Nuke's forward.u/v
(= Vector.Z/W) and backward.u/v (= -Vector.X/Y).

Options:
  -o, --output PATTERN    EXR file names: %d, %04d or #### is the frame number
                          (#### = %04d, %% = %); no field only for a single frame
  --frames A-B[:STEP]     the animation frames to render (default: all; 0 when static)
  --size WxH              image size (default 1280x720)
  --samples N             MSAA samples per pixel: 1, 2 or 4 (default 4; llvmpipe makes
                          2 into 4); 8 or 16 with --device gpu, up to the device's limit
  --background R,G,B[,A]  linear, 0..1 (default 0,0,0,0)
  --camera NAME           a camera node of SCENE.glb
  --eye X,Y,Z --target X,Y,Z
                          a camera at eye looking at target, +y up
  --fov DEG               vertical field of view for --eye or the automatic camera (default 45)
  --compression NAME      EXR compression: zip (default; lossless, deflate level 1),
                          zips, piz, rle, none (lossless too) or dwaa (lossy on
                          R, G, B, N.Y and P.Y); sizes and costs in docs/render.md
  --aov LIST              channel groups to write: rgba,z,n,p,v,id (default
                          rgba,z,n,id: p, world positions, and v, motion vectors,
                          only when asked for)
  --motion-blur SHUTTER   motion blur in the beauty: the mean of sub-frame renders
                          over SHUTTER (0..1) of a frame, centred on it; the other
                          AOVs stay the frame's own
  --motion-samples N      sub-frame renders for --motion-blur, 2..256 (default 8)
  --png                   also an 8-bit sRGB PNG preview beside each EXR
  --contact-sheet FILE    also one PNG of every rendered frame, shrunk by the smallest
                          whole factor that makes it at most 320 pixels wide, in
                          frame order, left to right and top to bottom
  --sheet-columns N       frames a row of the contact sheet (default: ceil(sqrt(frames)))
  --jobs N                frames rendered at once, each job with its own GL context
                          (default 0: chosen from --threads, see docs/render.md); the
                          files are the same for every N
  --threads N             threads in all, llvmpipe's rasteriser threads included
                          (default 0: every hardware thread); the files are the same
  --device software|gpu   Mesa llvmpipe (default, deterministic) or a hardware EGL device
  --seed N                accepted for pipeline uniformity; render uses no randomness
  -q, --quiet             no warnings on stderr
  -v, --verbose           the GL renderer, frame count and timings on stderr
  -h, --help              this text
  --version               version and the build flags that affect determinism

Without --camera or --eye the camera frames the bounds of the whole animation, so
every frame, and every chunk of frames rendered separately, uses the same camera.

Compare mode prints one line per channel: channel, rmse, max abs diff, differing
pixels. A channel is within tolerance when at most --max-pixels pixels (a count, or
N%) differ by more than --max-diff, and the rmse of the others is at most --max-rmse.
Each takes [CHANNEL=]VALUE, CHANNEL an EXR channel (R, Z, N.X, id, ...) or a group
(rgba, z, n, p, v); every default is 0, an exact match. --diff OUT.exr writes |A - B|.
Exit 1 when a channel is beyond its tolerance.
Exit codes: 0 success, 1 internal error (or images beyond tolerance), 2 usage or input
error, 3 out of memory.
130 (SIGINT) and 143 (SIGTERM): stopped; the frames already written stay, the ones
being written are left as they were, and no temporary file is left. A frame that is
the scene, or a --diff that is A or B, is an input error.
)";
}

std::string render_version() {
  return version_text("render", "no randomness; files identical for any --jobs and any chunking of --frames");
}

Result<RenderCommand> parse_render_command(const std::vector<std::string>& args) {
  Parsed p;
  ArgumentCursor cursor(args, "render");
  while (cursor.next()) {
    if (cursor.option() != "--compare" && cursor.option().rfind("-", 0) == 0 && cursor.option().size() > 1)
      p.seen.insert(cursor.option());
    if (Status s = parse_option(cursor, p); !s) return s.error();
  }
  if (p.cmd.common.show_help || p.cmd.common.show_version) return p.cmd;
  Status checked = p.seen.count("--compare") ? check_compare(p) : check_render(p);
  if (!checked) return checked.error();
  return p.cmd;
}

}  // namespace shardkit::cli
