// render end to end: fracture and simulate outputs in, EXR frames out; the frame
// selection and file names, byte-identical output across --jobs and chunked runs,
// previews, every error message, compare mode, and the committed golden images.
#include <algorithm>
#include <cstring>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "gltf_validator.h"
#include "shardkit/io/decode_image.h"
#include "shardkit/io/exr.h"

namespace shardkit::test {
namespace {

using json = nlohmann::json;

const std::string kExamples = SHARDKIT_EXAMPLES_DIR;
const std::string kGoldens = SHARDKIT_GOLDENS_DIR;

// Those parts thrown by the smoke-trails blast: 120 frames with parts and smoke.
const std::string& ring_blast() {
  static const std::string path = [] {
    const std::string glb = process_output_dir("RenderCli.Blast") + "/ring_blast.glb";
    CliRun run = run_simulate({ring_parts(), kExamples + "/scripts/smoke_trails.txt", "-o", glb, "-q"});
    EXPECT_EQ(run.exit_code, 0) << run.err;
    return glb;
  }();
  return path;
}

// A copy of a GLB with a perspective camera node added as a second root, as a
// camera rig added by hand would be. The node sits at `z` on the axis and looks
// down -z at the ring.
void add_camera(const std::string& in, const std::string& out, const std::string& name, double z) {
  std::string glb = read_text(in);
  std::uint32_t json_length = 0;
  std::memcpy(&json_length, glb.data() + 12, 4);
  json doc = json::parse(glb.substr(20, json_length));
  doc["cameras"] = json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.1}, {"zfar", 100}}}}});
  doc["nodes"].push_back({{"name", name}, {"camera", 0}, {"translation", {0, 0, z}}});
  doc["scenes"][0]["nodes"].push_back(doc["nodes"].size() - 1);
  std::string text = doc.dump();
  text.resize((text.size() + 3) / 4 * 4, ' ');
  const std::string bin = glb.substr(20 + json_length);
  const std::uint32_t length = std::uint32_t(20 + text.size() + bin.size()), text_length = std::uint32_t(text.size());
  std::string result = glb.substr(0, 8) + std::string(reinterpret_cast<const char*>(&length), 4) +
                       std::string(reinterpret_cast<const char*>(&text_length), 4) + glb.substr(16, 4) + text + bin;
  write_text(out, result);
}

// Small, fast frames for the tests that look at files, not pixels.
std::vector<std::string> tiny(std::vector<std::string> args) {
  args.insert(args.end(), {"--size", "32x18", "--samples", "1", "-q"});
  return args;
}

TEST(RenderCli, HelpAndVersion) {
  CliRun help = run_render({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("Usage: render SCENE.glb -o 'frames/%04d.exr' [options]"), std::string::npos);
  EXPECT_NE(help.out.find("render --compare A.exr B.exr"), std::string::npos);
  EXPECT_NE(help.out.find("Exit codes: 0 success"), std::string::npos);
  EXPECT_NE(help.out.find("130 (SIGINT) and 143 (SIGTERM): stopped"), std::string::npos);
  CliRun version = run_render({"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out.rfind("render (shardkit) ", 0), 0u);
  EXPECT_NE(version.out.find("-ffp-contract=off"), std::string::npos);
}

TEST(RenderCli, FrameRangeNamesFilesByAnimationFrame) {
  const std::string dir = test_output_dir("RenderCli.FrameNames");
  CliRun run = run_render(tiny({ring_blast(), "-o", dir + "/f_%04d.exr", "--frames", "3-9:3", "--seed", "7"}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(list_dir(dir), (std::vector<std::string>{"f_0003.exr", "f_0006.exr", "f_0009.exr"}));
  Result<FrameImage> image = io::read_exr(dir + "/f_0006.exr");
  ASSERT_TRUE(image.ok()) << image.error().message;
  EXPECT_EQ(image->frame, 6);
  EXPECT_EQ(image->width, 32);
  EXPECT_EQ(image->height, 18);
}

TEST(RenderCli, HashesAndPlainFieldsAreFramePatterns) {
  const std::string dir = test_output_dir("RenderCli.Patterns");
  ASSERT_EQ(run_render(tiny({ring_blast(), "-o", dir + "/h.####.exr", "--frames", "10-11"})).exit_code, 0);
  ASSERT_EQ(run_render(tiny({ring_blast(), "-o", dir + "/d%d.exr", "--frames", "9-10"})).exit_code, 0);
  ASSERT_EQ(run_render(tiny({ring_blast(), "-o", dir + "/p%%%02d.exr", "--frames", "4"})).exit_code, 0);
  EXPECT_EQ(list_dir(dir), (std::vector<std::string>{"d10.exr", "d9.exr", "h.0010.exr", "h.0011.exr", "p%04.exr"}));
}

TEST(RenderCli, StaticFileIsFrameZeroAndNeedsNoFrameField) {
  const std::string dir = test_output_dir("RenderCli.Static");
  CliRun run = run_render(tiny({ring_parts(), "-o", dir + "/still.exr"}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(list_dir(dir), std::vector<std::string>{"still.exr"});
  Result<FrameImage> image = io::read_exr(dir + "/still.exr");
  ASSERT_TRUE(image.ok()) << image.error().message;
  EXPECT_EQ(image->frame, 0);
  // Every AOV by default, and the parts are in view.
  EXPECT_EQ(image->rgba.size(), 32u * 18u * 4u);
  EXPECT_EQ(image->depth.size(), 32u * 18u);
  EXPECT_EQ(image->normal.size(), 32u * 18u * 3u);
  EXPECT_EQ(image->id.size(), 32u * 18u);
  EXPECT_GT(std::count_if(image->id.begin(), image->id.end(), [](std::uint32_t id) { return id != 0; }), 20);
}

// --threads is the whole budget: one job for every two threads unless --jobs says,
// never more jobs than frames, and the rest of the budget to llvmpipe's rasteriser.
TEST(RenderCli, ThreadBudgetIsSharedBetweenJobsAndRasteriser) {
  const std::string dir = test_output_dir("RenderCli.ThreadBudget");
  auto plan_of = [&](std::vector<std::string> extra) {
    std::vector<std::string> args{ring_blast(), "-o", dir + "/%04d.exr", "--size", "32x18", "--samples", "1", "-v"};
    args.insert(args.end(), extra.begin(), extra.end());
    CliRun run = run_render(args);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    const std::size_t at = run.err.find(" rasteriser thread");
    if (at == std::string::npos) return std::string("no plan in: ") + run.err;
    const std::size_t from = run.err.rfind(", ", at) + 2;
    return run.err.substr(from, at - from);
  };
  EXPECT_EQ(plan_of({"--threads", "4", "--frames", "0-9"}), "2 jobs x 2");
  EXPECT_EQ(plan_of({"--threads", "4", "--frames", "5"}), "1 job x 4");
  EXPECT_EQ(plan_of({"--threads", "3", "--jobs", "3", "--frames", "0-5"}), "3 jobs x 1");
  EXPECT_EQ(plan_of({"--threads", "1", "--frames", "0-3"}), "1 job x 1");
}

TEST(RenderCli, ChunkedRunsGiveByteIdenticalFiles) {
  const std::string whole = test_output_dir("RenderCli.Whole"), chunks = test_output_dir("RenderCli.Chunks");
  ASSERT_EQ(run_render(tiny({ring_blast(), "-o", whole + "/%04d.exr", "--frames", "30-35"})).exit_code, 0);
  ASSERT_EQ(run_render(tiny({ring_blast(), "-o", chunks + "/%04d.exr", "--frames", "33-35"})).exit_code, 0);
  ASSERT_EQ(run_render(tiny({ring_blast(), "-o", chunks + "/%04d.exr", "--frames", "30-32"})).exit_code, 0);
  ASSERT_EQ(list_dir(whole).size(), 6u);
  ASSERT_EQ(list_dir(whole), list_dir(chunks));
  for (const std::string& name : list_dir(whole))
    EXPECT_EQ(read_text(whole + "/" + name), read_text(chunks + "/" + name)) << name;
}

TEST(RenderCli, PngPreviewBesideEachFrame) {
  const std::string dir = test_output_dir("RenderCli.Png");
  ASSERT_EQ(run_render(tiny({ring_blast(), "-o", dir + "/%04d.exr", "--frames", "1-2", "--png"})).exit_code, 0);
  EXPECT_EQ(list_dir(dir), (std::vector<std::string>{"0001.exr", "0001.png", "0002.exr", "0002.png"}));
  EXPECT_EQ(read_text(dir + "/0002.png").substr(0, 8), "\x89PNG\r\n\x1a\n");
}

TEST(RenderCli, AovChoosesTheChannels) {
  const std::string dir = test_output_dir("RenderCli.Aov");
  ASSERT_EQ(run_render(tiny({ring_parts(), "-o", dir + "/a.exr", "--aov", "rgba,id"})).exit_code, 0);
  // A preview is still possible when the EXR has no colour.
  ASSERT_EQ(run_render(tiny({ring_parts(), "-o", dir + "/b.exr", "--aov", "z", "--png"})).exit_code, 0);
  ASSERT_EQ(run_render(tiny({ring_parts(), "-o", dir + "/c.exr", "--aov", "p,id"})).exit_code, 0);
  ASSERT_EQ(run_render(tiny({ring_parts(), "-o", dir + "/all.exr"})).exit_code, 0);
  Result<FrameImage> a = io::read_exr(dir + "/a.exr"), b = io::read_exr(dir + "/b.exr");
  Result<FrameImage> c = io::read_exr(dir + "/c.exr"), all = io::read_exr(dir + "/all.exr");
  ASSERT_TRUE(a.ok() && b.ok() && c.ok() && all.ok());
  EXPECT_TRUE(all->position.empty()) << "P only when asked for";
  EXPECT_FALSE(all->rgba.empty() || all->depth.empty() || all->normal.empty() || all->id.empty());
  ASSERT_EQ(c->position.size(), c->id.size() * 3);
  EXPECT_TRUE(c->depth.empty());
  int seen = 0;
  for (std::size_t i = 0; i < c->id.size(); ++i) {
    const Vec3 p{c->position[i * 3], c->position[i * 3 + 1], c->position[i * 3 + 2]};
    if (c->id[i] == 0) {
      EXPECT_EQ(length(p), 0.0) << i;
    }
    else seen += length(p) > 0.1;
  }
  EXPECT_GT(seen, 20) << "the ring's pixels have their world positions";
  EXPECT_FALSE(a->rgba.empty());
  EXPECT_TRUE(a->depth.empty());
  EXPECT_TRUE(a->normal.empty());
  EXPECT_FALSE(a->id.empty());
  EXPECT_TRUE(b->rgba.empty());
  EXPECT_FALSE(b->depth.empty());
  EXPECT_TRUE(file_exists(dir + "/b.png"));
}

// --aov v writes the motion of the blast's flying parts and smoke; --motion-blur
// changes the beauty only, the same for any --jobs.
TEST(RenderCli, MotionVectorsAndBlurOfTheBlast) {
  const std::string dir = test_output_dir("RenderCli.Motion");
  auto render = [&](const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> args{ring_blast(), "-o", dir + "/" + name + "_%04d.exr", "--frames", "10-11", "--size",
                                  "160x90", "--samples", "1", "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    CliRun run = run_render(args);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    Result<FrameImage> im = io::read_exr(dir + "/" + name + "_0010.exr");
    EXPECT_TRUE(im.ok());
    return im.ok() ? *im : FrameImage{};
  };
  const FrameImage plain = render("plain", {});
  const FrameImage vectors = render("vectors", {"--aov", "rgba,z,v,id"});
  const FrameImage blurred = render("blurred", {"--motion-blur", "0.5", "--motion-samples", "4"});
  const FrameImage blurred2 = render("blurred2", {"--motion-blur", "0.5", "--motion-samples", "4", "--jobs", "2"});
  EXPECT_TRUE(plain.motion.empty()) << "vectors only when asked for";
  ASSERT_EQ(vectors.motion.size(), vectors.id.size() * 4);
  EXPECT_EQ(vectors.rgba, plain.rgba) << "asking for vectors leaves the beauty alone";
  int parts = 0, moving = 0, floor = 0, floor_moving = 0;
  for (std::size_t i = 0; i < vectors.id.size(); ++i) {
    const bool part = vectors.id[i] >= 1 && vectors.id[i] <= 8;  // the ring's 8 parts; 9 is the floor
    const double speed = std::hypot(vectors.motion[i * 4 + 2], vectors.motion[i * 4 + 3]);
    parts += part;
    moving += part && speed > 0.05;
    floor += vectors.id[i] == 9;
    floor_moving += vectors.id[i] == 9 && speed != 0;
  }
  EXPECT_GT(parts, 20);
  EXPECT_GT(moving, parts * 3 / 4) << "the blast's parts move on screen";
  EXPECT_GT(floor, 1000);
  EXPECT_LT(floor_moving, floor / 100) << "the scenery stands still (but for smoke puffs over it)";
  EXPECT_NE(blurred.rgba, plain.rgba);
  EXPECT_EQ(blurred.depth, plain.depth) << "Z and id from the frame's centre";
  EXPECT_EQ(blurred.id, plain.id);
  EXPECT_EQ(read_text(dir + "/blurred_0011.exr"), read_text(dir + "/blurred2_0011.exr"));
}

// --contact-sheet: the frames in list order, left to right then down, each tile the
// frame's own preview (at 32x18 they are not shrunk), the same bytes for any --jobs.
TEST(RenderCli, ContactSheetTilesTheFramesInOrder) {
  const std::string dir = test_output_dir("RenderCli.Sheet");
  auto sheet = [&](const std::string& name, const std::string& jobs, std::vector<std::string> extra) {
    std::vector<std::string> args = tiny({ring_blast(), "-o", dir + "/" + name + "_%04d.exr", "--frames", "20-80:20",
                                          "--png", "--contact-sheet", dir + "/" + name + ".png", "--jobs", jobs});
    args.insert(args.end(), extra.begin(), extra.end());
    CliRun run = run_render(args);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    return read_text(dir + "/" + name + ".png");
  };
  auto decoded = [](const std::string& bytes) {
    Image png{"", "image/png", std::vector<std::uint8_t>(bytes.begin(), bytes.end())};
    Result<DecodedImage> d = io::decode_image(png);
    EXPECT_TRUE(d.ok());
    return d.ok() ? *d : DecodedImage{};
  };
  const std::string one = sheet("a", "1", {}), two = sheet("b", "2", {});
  EXPECT_EQ(one, two) << "the same sheet for 1 and 2 jobs";
  const DecodedImage s = decoded(one);
  ASSERT_EQ(s.width, 64);  // 4 frames: 2 a row
  ASSERT_EQ(s.height, 36);
  const int frames[] = {20, 40, 60, 80};
  for (int k = 0; k < 4; ++k) {
    const DecodedImage f = decoded(read_text(dir + "/a_00" + std::to_string(frames[k]) + ".png"));
    ASSERT_EQ(f.width, 32);
    const int x0 = (k % 2) * 32, y0 = (k / 2) * 18;
    int differ = 0;
    for (int y = 0; y < 18; ++y)
      for (int x = 0; x < 32; ++x)
        for (int c = 0; c < 4; ++c)
          differ += s.rgba[((std::size_t(y0 + y) * 64) + std::size_t(x0 + x)) * 4 + c] != f.rgba[(std::size_t(y) * 32 + x) * 4 + c];
    EXPECT_EQ(differ, 0) << "tile " << k << " is frame " << frames[k];
  }
  const DecodedImage row = decoded(sheet("c", "1", {"--sheet-columns", "4"}));
  EXPECT_EQ(row.width, 128);
  EXPECT_EQ(row.height, 18);
  // 700 pixels wide: shrunk 3 times (the least whole factor to at most 320), rounded up.
  CliRun wide = run_render({ring_parts(), "-o", dir + "/w.exr", "--size", "700x20", "--samples", "1", "-q",
                            "--contact-sheet", dir + "/w.png"});
  ASSERT_EQ(wide.exit_code, 0) << wide.err;
  const DecodedImage w = decoded(read_text(dir + "/w.png"));
  EXPECT_EQ(w.width, 234);
  EXPECT_EQ(w.height, 7);
  CliRun jpg = run_render(tiny({ring_parts(), "-o", dir + "/x.exr", "--contact-sheet", dir + "/x.jpg"}));
  EXPECT_EQ(jpg.exit_code, 2);
  EXPECT_EQ(jpg.err, "render: --contact-sheet " + dir + "/x.jpg: the sheet must end in .png\n");
  CliRun alone = run_render(tiny({ring_parts(), "-o", dir + "/x.exr", "--sheet-columns", "3"}));
  EXPECT_EQ(alone.err, "render: --sheet-columns needs --contact-sheet FILE.png\n");
}

TEST(RenderCli, CompressionIsChosenAndKeepsTheBytesForAnyJobs) {
  const std::string dir = test_output_dir("RenderCli.Compression");
  auto frames = [&](const std::string& name, const std::string& compression, const std::string& jobs) {
    CliRun run = run_render(tiny({ring_blast(), "-o", dir + "/" + name + "_%04d.exr", "--frames", "2-5",
                                  "--compression", compression, "--jobs", jobs}));
    EXPECT_EQ(run.exit_code, 0) << run.err;
    std::string all;
    for (int f = 2; f <= 5; ++f) all += read_text(dir + "/" + name + "_000" + std::to_string(f) + ".exr");
    return all;
  };
  const std::string piz1 = frames("piz1", "piz", "1"), piz2 = frames("piz2", "piz", "2");
  EXPECT_EQ(piz1, piz2) << "the same bytes for 1 and 2 jobs";
  EXPECT_NE(piz1, frames("zip1", "zip", "1"));
  Result<FrameImage> piz = io::read_exr(dir + "/piz1_0003.exr"), zip = io::read_exr(dir + "/zip1_0003.exr");
  ASSERT_TRUE(piz.ok() && zip.ok());
  EXPECT_EQ(piz->rgba, zip->rgba);
  EXPECT_EQ(piz->depth, zip->depth);
  EXPECT_EQ(piz->id, zip->id);
  CliRun bad = run_render(tiny({ring_parts(), "-o", dir + "/x.exr", "--compression", "lzma"}));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err, "render: --compression: unknown compression 'lzma' (choose from zip, zips, piz, rle, none, dwaa)\n");
}

TEST(RenderCli, SceneCameraByName) {
  const std::string dir = test_output_dir("RenderCli.Camera");
  add_camera(ring_parts(), dir + "/with_camera.glb", "front", 6);
  CliRun run = run_render(tiny({dir + "/with_camera.glb", "-o", dir + "/front.exr", "--camera", "front"}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  Result<FrameImage> image = io::read_exr(dir + "/front.exr");
  ASSERT_TRUE(image.ok());
  // Face on from z = 6: the ring's hole is at the centre, its tube left of it.
  EXPECT_EQ(image->id[9 * 32 + 16], 0u);
  EXPECT_NE(image->id[9 * 32 + 12], 0u);
  EXPECT_GT(image->depth[9 * 32 + 12], 5.0);
  EXPECT_LT(image->depth[9 * 32 + 12], 6.0);

  CliRun unknown = run_render(tiny({dir + "/with_camera.glb", "-o", dir + "/x.exr", "--camera", "side"}));
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(unknown.err, "render: --camera side: no such camera; the scene has: front\n");
  CliRun none = run_render(tiny({ring_parts(), "-o", dir + "/x.exr", "--camera", "front"}));
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_EQ(none.err, "render: --camera front: the scene has no cameras\n");
}

TEST(RenderCli, EyeAndTarget) {
  const std::string dir = test_output_dir("RenderCli.Eye");
  CliRun run = run_render(tiny({ring_parts(), "-o", dir + "/e.exr", "--eye", "0,0,6", "--target", "0,0,0", "--fov",
                                "40", "--background", "0.2,0.3,0.4"}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  Result<FrameImage> image = io::read_exr(dir + "/e.exr");
  ASSERT_TRUE(image.ok());
  // The centre is background: opaque --background (A = 1 when left out), at half precision.
  const float* centre = &image->rgba[(9 * 32 + 16) * 4];
  EXPECT_NEAR(centre[0], 0.2, 1e-3);
  EXPECT_NEAR(centre[2], 0.4, 1e-3);
  EXPECT_EQ(centre[3], 1.0f);
  EXPECT_NE(image->id[9 * 32 + 12], 0u);
}

// Every sample count --help offers for the software device renders (the tester saw
// 8 and 16 offered, then refused by llvmpipe); -v says what the driver gave.
TEST(RenderCli, EverySoftwareSampleCountTheHelpOffersRenders) {
  const std::string dir = test_output_dir("RenderCli.Samples");
  EXPECT_NE(run_render({"--help"}).out.find("--samples N             MSAA samples per pixel: 1, 2 or 4"),
            std::string::npos);
  for (const char* n : {"1", "2", "4"}) {
    CliRun run = run_render({ring_parts(), "-o", dir + "/s" + n + ".exr", "--size", "32x18", "--samples", n, "-v"});
    EXPECT_EQ(run.exit_code, 0) << n << ": " << run.err;
    EXPECT_NE(run.err.find(std::string(n == std::string("1") ? "1" : "4") + " samples"), std::string::npos) << run.err;
  }
}

// A frame (here through a symlink) may not overwrite the scene, nor --diff an image
// it compares.
TEST(RenderCli, FramesAndDiffNeverOverwriteTheirInputs) {
  const std::string dir = test_output_dir("RenderCli.SameFile");
  const std::string scene = dir + "/scene.glb", parts = read_text(ring_parts());
  write_text(scene, parts);
  std::filesystem::create_directories(dir + "/f");
  std::filesystem::create_symlink(scene, dir + "/f/0000.exr");
  CliRun frames = run_render(tiny({scene, "-o", dir + "/f/%04d.exr"}));
  EXPECT_EQ(frames.exit_code, 2);
  EXPECT_EQ(frames.err, "render: -o " + dir + "/f/0000.exr: the same file as SCENE " + scene + "\n");
  EXPECT_EQ(read_text(scene), parts);

  ASSERT_EQ(run_render(tiny({scene, "-o", dir + "/a.exr"})).exit_code, 0);
  const std::string a = read_text(dir + "/a.exr");
  CliRun diff = run_render({"--compare", dir + "/a.exr", dir + "/a.exr", "--diff", dir + "/./a.exr"});
  EXPECT_EQ(diff.exit_code, 2);
  EXPECT_EQ(diff.err, "render: --diff " + dir + "/./a.exr: the same file as A " + dir + "/a.exr\n");
  EXPECT_EQ(read_text(dir + "/a.exr"), a);
}

// Every request error: one line, exit 2, and no file at all.
struct BadRequest {
  std::vector<std::string> args;  // after the scene; -o goes to the test's folder
  std::string message;            // stderr after "render: "
};

TEST(RenderCli, BadRequestsAreOneLineExitTwoAndWriteNothing) {
  const std::string dir = test_output_dir("RenderCli.Errors");
  const std::string out = dir + "/%04d.exr";
  const std::vector<BadRequest> cases = {
      {{"--frames", "100-130"}, "--frames 100-130: frame 130 is outside the animation (the animation has frames 0-119)\n"},
      {{"--frames", "9-3"}, "--frames: '9-3' is not A-B or A-B:STEP (whole frame numbers, A <= B, STEP >= 1)\n"},
      {{"--frames", "1-3:0"}, "--frames: '1-3:0' is not A-B or A-B:STEP (whole frame numbers, A <= B, STEP >= 1)\n"},
      {{"--size", "0x90"}, "--size: 0x90: width and height must be 1 to 16384\n"},
      {{"--size", "160"}, "--size: '160' is not WxH (e.g. 1280x720)\n"},
      {{"--samples", "3"}, "--samples: must be 1, 2, 4, 8 or 16, got 3\n"},
      {{"--samples", "8"}, "--samples 8: the software device (llvmpipe) has at most 4 samples; 8 and 16 need --device gpu\n"},
      {{"--samples", "16"}, "--samples 16: the software device (llvmpipe) has at most 4 samples; 8 and 16 need --device gpu\n"},
      {{"--aov", "rgba,alpha"}, "--aov: unknown channel group 'alpha' (choose from rgba,z,n,p,v,id)\n"},
      {{"--eye", "0,0,6"}, "--eye and --target go together\n"},
      {{"--motion-blur", "0"}, "--motion-blur: the shutter must be in (0, 1] of a frame, got 0\n"},
      {{"--motion-blur", "1.5"}, "--motion-blur: the shutter must be in (0, 1] of a frame, got 1.5\n"},
      {{"--motion-blur", "0.5", "--motion-samples", "1"}, "--motion-samples: must be 2 to 256, got 1\n"},
      {{"--motion-samples", "4"}, "--motion-samples needs --motion-blur SHUTTER\n"},
      {{"--device", "tpu"}, "--device: 'tpu' is not software or gpu\n"},
      {{"--max-rmse", "1"}, "--max-rmse is for --compare (see render --help)\n"},
  };
  for (const BadRequest& c : cases) {
    std::vector<std::string> args{ring_blast(), "-o", out};
    args.insert(args.end(), c.args.begin(), c.args.end());
    CliRun run = run_render(args);
    EXPECT_EQ(run.exit_code, 2) << c.message;
    EXPECT_EQ(run.err, "render: " + c.message);
  }
  CliRun no_field = run_render({ring_blast(), "-o", dir + "/one.exr", "--frames", "0-1"});
  EXPECT_EQ(no_field.exit_code, 2);
  EXPECT_EQ(no_field.err, "render: -o " + dir +
                              "/one.exr: 2 frames but no frame field in the name (add %04d or ####, or pick one "
                              "frame with --frames)\n");
  CliRun static_range = run_render({ring_parts(), "-o", out, "--frames", "0-1"});
  EXPECT_EQ(static_range.exit_code, 2);
  EXPECT_EQ(static_range.err, "render: --frames 0-1: frame 1 is outside the animation (a static scene has frame 0 only)\n");
  CliRun bad_pattern = run_render({ring_blast(), "-o", dir + "/%4d.exr"});
  EXPECT_EQ(bad_pattern.exit_code, 2);
  EXPECT_EQ(bad_pattern.err, "render: -o " + dir + "/%4d.exr: the frame field must be %d, %0Nd (N 1-9) or ####\n");
  CliRun not_exr = run_render({ring_blast(), "-o", dir + "/%04d.png"});
  EXPECT_EQ(not_exr.exit_code, 2);
  EXPECT_EQ(not_exr.err, "render: -o " + dir + "/%04d.png: the output must end in .exr\n");
  CliRun missing = run_render({dir + "/missing.glb", "-o", out});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err.rfind("render: " + dir + "/missing.glb: ", 0), 0u) << missing.err;
  EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1);
  write_text(dir + "/garbage.glb", "not a glb");
  CliRun garbage = run_render({dir + "/garbage.glb", "-o", out});
  EXPECT_EQ(garbage.exit_code, 2);
  EXPECT_EQ(garbage.err.rfind("render: " + dir + "/garbage.glb: ", 0), 0u) << garbage.err;
  EXPECT_EQ(list_dir(dir), std::vector<std::string>{"garbage.glb"});
}

// No EGL vendor library: glvnd finds no driver, as on a machine without Mesa's EGL.
TEST(RenderCli, EglStartFailureIsExitOneAndSaysWhatToInstall) {
  const std::string dir = test_output_dir("RenderCli.NoEgl");
  CliRun run = run_tool("/usr/bin/env", {"__EGL_VENDOR_LIBRARY_FILENAMES=" + dir + "/none.json", SHARDKIT_RENDER_EXE,
                                         ring_parts(), "-o", dir + "/x.exr"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err.rfind("render: OpenGL: ", 0), 0u) << run.err;
  EXPECT_NE(run.err.find("install libegl-mesa0 libgl1-mesa-dri"), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1);
  EXPECT_TRUE(list_dir(dir).empty());
}

TEST(RenderCli, CompareExitCodes) {
  const std::string dir = test_output_dir("RenderCli.Compare");
  ASSERT_EQ(run_render(tiny({ring_blast(), "-o", dir + "/%04d.exr", "--frames", "40-41"})).exit_code, 0);
  CliRun big = run_render({ring_blast(), "-o", dir + "/big.exr", "--frames", "40", "--size", "33x18", "-q"});
  ASSERT_EQ(big.exit_code, 0) << big.err;

  CliRun same = run_render({"--compare", dir + "/0040.exr", dir + "/0040.exr"});
  EXPECT_EQ(same.exit_code, 0) << same.err;
  EXPECT_EQ(same.out.rfind("channel ", 0), 0u);
  EXPECT_NE(same.out.find("\nR "), std::string::npos);
  EXPECT_NE(same.out.find("\nid "), std::string::npos);
  EXPECT_EQ(same.err, "");

  // Consecutive frames of a blast differ: beyond the default (exact) tolerance.
  CliRun differ = run_render({"--compare", dir + "/0040.exr", dir + "/0041.exr", "--diff", dir + "/diff.exr"});
  EXPECT_EQ(differ.exit_code, 1);
  EXPECT_NE(differ.out.find("beyond: "), std::string::npos);
  EXPECT_EQ(differ.err.rfind("render: " + dir + "/0040.exr vs " + dir + "/0041.exr: beyond tolerance in R", 0), 0u)
      << differ.err;
  Result<FrameImage> diff = io::read_exr(dir + "/diff.exr");
  ASSERT_TRUE(diff.ok());
  EXPECT_EQ(diff->width, 32);
  // Anything goes with a wide enough tolerance.
  CliRun loose = run_render({"--compare", dir + "/0040.exr", dir + "/0041.exr", "--max-diff", "1e30", "--max-pixels",
                             "100%", "--max-rmse", "1e30"});
  EXPECT_EQ(loose.exit_code, 0) << loose.out;
  // A channel's own value wins over the one for every channel, wherever it stands.
  CliRun one_strict = run_render({"--compare", dir + "/0040.exr", dir + "/0041.exr", "--max-rmse", "R=0", "--max-diff",
                                  "1e30", "--max-pixels", "100%", "--max-rmse", "1e30"});
  EXPECT_EQ(one_strict.exit_code, 1);
  EXPECT_EQ(one_strict.err, "render: " + dir + "/0040.exr vs " + dir + "/0041.exr: beyond tolerance in R\n");

  CliRun sizes = run_render({"--compare", dir + "/0040.exr", dir + "/big.exr"});
  EXPECT_EQ(sizes.exit_code, 2);
  EXPECT_NE(sizes.err.find("image sizes differ"), std::string::npos) << sizes.err;
  CliRun missing = run_render({"--compare", dir + "/0040.exr", dir + "/nope.exr"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err.rfind("render: " + dir + "/nope.exr: ", 0), 0u) << missing.err;
  CliRun one = run_render({"--compare", dir + "/0040.exr"});
  EXPECT_EQ(one.exit_code, 2);
  EXPECT_EQ(one.err, "render: --compare needs two EXR files: render --compare A.exr B.exr\n");
  CliRun bad_channel = run_render({"--compare", dir + "/0040.exr", dir + "/0041.exr", "--max-rmse", "Q=1"});
  EXPECT_EQ(bad_channel.exit_code, 2);
  EXPECT_EQ(bad_channel.err,
            "render: --max-rmse: unknown channel 'Q' (R, G, B, A, Z, N.X, N.Y, N.Z, P.X, P.Y, P.Z, Vector.X, Vector.Y, Vector.Z, Vector.W, id, or rgba, z, n, p, v)\n");
}

// The goldens (tests/goldens/README.md): the same llvmpipe build renders them
// exactly; the tolerance covers other Mesa versions. Colour may drift a little
// everywhere; Z, N and P must match except where an edge pixel picks another surface
// (at most 1% of the pixels), and so must id.
const std::vector<std::string> kGoldenTolerance = {
    "--max-rmse", "rgba=2e-3", "--max-diff", "rgba=0.05", "--max-pixels", "rgba=0.5%",
    "--max-rmse", "z=1e-3",    "--max-diff", "z=1e-3",    "--max-pixels", "z=1%",
    "--max-rmse", "n=1e-3",    "--max-diff", "n=1e-3",    "--max-pixels", "n=1%",
    "--max-rmse", "p=1e-3",    "--max-diff", "p=1e-3",    "--max-pixels", "p=1%",
    "--max-diff", "id=0",      "--max-pixels", "id=1%"};

void expect_matches_golden(const std::string& fresh, const std::string& golden) {
  std::vector<std::string> args{"--compare", golden, fresh};
  args.insert(args.end(), kGoldenTolerance.begin(), kGoldenTolerance.end());
  CliRun run = run_render(args);
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
}

TEST(RenderCli, RingPartsMatchTheGolden) {
  const std::string dir = test_output_dir("RenderCli.GoldenParts");
  CliRun run = run_render({ring_parts(), "-o", dir + "/ring_parts.exr", "--size", "160x90", "--samples", "4", "-q"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  expect_matches_golden(dir + "/ring_parts.exr", kGoldens + "/ring_parts_160x90.exr");
}

TEST(RenderCli, RingBlastFrameMatchesTheGolden) {
  const std::string dir = test_output_dir("RenderCli.GoldenBlast");
  CliRun run = run_render({ring_blast(), "-o", dir + "/ring_blast_%04d.exr", "--frames", "20", "--size", "160x90",
                           "--samples", "4", "--eye", "3,2.5,5", "--target", "0,0,0", "--fov", "40", "-q"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  expect_matches_golden(dir + "/ring_blast_0020.exr", kGoldens + "/ring_blast_0020_160x90.exr");
}

}  // namespace
}  // namespace shardkit::test
