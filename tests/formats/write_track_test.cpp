// Tests for the track tables: exact text for a tiny Track in CSV and JSON lines,
// quoting, files on disk, and errors.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gltf_validator.h"
#include "parts_fixture.h"
#include "shardkit/io/write_track.h"

namespace shardkit::io {
namespace {

using test::test_output_dir;
using test::parts::read_file;

// Two frames at 4 fps, two pieces, one particle group.
Track tiny_track() {
  Track t;
  t.fps = 4;
  t.frames = 2;
  t.pieces.push_back({"part_000",
                      {{0, 0, 0}, {0.1, -2.5, 1e300}},
                      {Quat{}, {0, 0, 0.7071067811865476, 0.7071067811865476}}});
  t.pieces.push_back({"part_001", {{1.0 / 3.0, -0.0, 5e-324}, {2, 2, 2}}, {Quat{}, Quat{}}});
  ParticleSnapshot f0, f1;
  f0.id = {7};
  f0.position = {{0, 1, 2}};
  f0.velocity = {{0, -9.8, 0}};
  f0.color = {{1, 1, 1}};
  f0.age = {0};
  f0.size = {0.1};
  f0.alpha = {1};
  f1 = f0;
  f1.id = {7, std::numeric_limits<std::uint64_t>::max()};
  f1.position = {{0, 0.75, 2}, {1, 1, 1}};
  f1.velocity = {{0, -12.25, 0}, {0.5, 0, 0}};
  f1.color = {{1, 1, 1}, {1, 0, 0}};
  f1.age = {0.25, 0};
  f1.size = {0.1, 0.2};
  f1.alpha = {1, 1};
  t.groups.push_back({"dust", {f0, f1}});
  t.groups.push_back({"none", {ParticleSnapshot{}, ParticleSnapshot{}}});
  return t;
}

std::string text(const Result<std::string>& r) {
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r.ok() ? r.value() : std::string();
}

TEST(WriteTrack, PieceCsv) {
  EXPECT_EQ(text(format_piece_track(tiny_track(), TrackFormat::Csv)),
            "frame,time,node,tx,ty,tz,qx,qy,qz,qw\n"
            "0,0,part_000,0,0,0,0,0,0,1\n"
            "0,0,part_001,0.3333333333333333,-0,5e-324,0,0,0,1\n"
            "1,0.25,part_000,0.1,-2.5,1e+300,0,0,0.7071067811865476,0.7071067811865476\n"
            "1,0.25,part_001,2,2,2,0,0,0,1\n");
}

TEST(WriteTrack, PieceJsonLines) {
  const std::string out = text(format_piece_track(tiny_track(), TrackFormat::JsonLines));
  EXPECT_EQ(out,
            "{\"frame\":0,\"time\":0,\"node\":\"part_000\",\"tx\":0,\"ty\":0,\"tz\":0,"
            "\"qx\":0,\"qy\":0,\"qz\":0,\"qw\":1}\n"
            "{\"frame\":0,\"time\":0,\"node\":\"part_001\",\"tx\":0.3333333333333333,\"ty\":-0,"
            "\"tz\":5e-324,\"qx\":0,\"qy\":0,\"qz\":0,\"qw\":1}\n"
            "{\"frame\":1,\"time\":0.25,\"node\":\"part_000\",\"tx\":0.1,\"ty\":-2.5,"
            "\"tz\":1e+300,\"qx\":0,\"qy\":0,\"qz\":0.7071067811865476,\"qw\":0.7071067811865476}\n"
            "{\"frame\":1,\"time\":0.25,\"node\":\"part_001\",\"tx\":2,\"ty\":2,\"tz\":2,"
            "\"qx\":0,\"qy\":0,\"qz\":0,\"qw\":1}\n");
  // Each line is JSON, and the numbers parse back to the same doubles.
  std::vector<nlohmann::json> lines;
  for (std::size_t at = 0, end; (end = out.find('\n', at)) != std::string::npos; at = end + 1) {
    lines.push_back(nlohmann::json::parse(out.substr(at, end - at)));
  }
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[1]["tx"].get<double>(), 1.0 / 3.0);
  EXPECT_EQ(lines[2]["tx"].get<double>(), 0.1);
  EXPECT_EQ(lines[2]["tz"].get<double>(), 1e300);
}

TEST(WriteTrack, ParticleCsv) {
  EXPECT_EQ(text(format_particle_track(tiny_track(), TrackFormat::Csv)),
            "frame,time,group,id,px,py,pz,vx,vy,vz,age\n"
            "0,0,dust,7,0,1,2,0,-9.8,0,0\n"
            "1,0.25,dust,7,0,0.75,2,0,-12.25,0,0.25\n"
            "1,0.25,dust,18446744073709551615,1,1,1,0.5,0,0,0\n");
}

TEST(WriteTrack, ParticleJsonLines) {
  EXPECT_EQ(text(format_particle_track(tiny_track(), TrackFormat::JsonLines)),
            "{\"frame\":0,\"time\":0,\"group\":\"dust\",\"id\":7,\"px\":0,\"py\":1,\"pz\":2,"
            "\"vx\":0,\"vy\":-9.8,\"vz\":0,\"age\":0}\n"
            "{\"frame\":1,\"time\":0.25,\"group\":\"dust\",\"id\":7,\"px\":0,\"py\":0.75,\"pz\":2,"
            "\"vx\":0,\"vy\":-12.25,\"vz\":0,\"age\":0.25}\n"
            "{\"frame\":1,\"time\":0.25,\"group\":\"dust\",\"id\":18446744073709551615,\"px\":1,"
            "\"py\":1,\"pz\":1,\"vx\":0.5,\"vy\":0,\"vz\":0,\"age\":0}\n");
}

TEST(WriteTrack, NamesAreQuotedOrEscaped) {
  Track t = tiny_track();
  t.frames = 1;
  t.pieces.resize(1);
  t.pieces[0].node = "a \"b\", c";
  t.pieces[0].translation.resize(1);
  t.pieces[0].rotation.resize(1);
  t.groups.clear();
  EXPECT_EQ(text(format_piece_track(t, TrackFormat::Csv)),
            "frame,time,node,tx,ty,tz,qx,qy,qz,qw\n"
            "0,0,\"a \"\"b\"\", c\",0,0,0,0,0,0,1\n");
  t.pieces[0].node = "tab\there\\";
  EXPECT_EQ(text(format_piece_track(t, TrackFormat::JsonLines)),
            "{\"frame\":0,\"time\":0,\"node\":\"tab\\u0009here\\\\\",\"tx\":0,\"ty\":0,\"tz\":0,"
            "\"qx\":0,\"qy\":0,\"qz\":0,\"qw\":1}\n");
}

TEST(WriteTrack, EmptyTrackIsTheHeaderAlone) {
  Track t;
  EXPECT_EQ(text(format_piece_track(t, TrackFormat::Csv)), "frame,time,node,tx,ty,tz,qx,qy,qz,qw\n");
  EXPECT_EQ(text(format_particle_track(t, TrackFormat::Csv)),
            "frame,time,group,id,px,py,pz,vx,vy,vz,age\n");
  EXPECT_EQ(text(format_piece_track(t, TrackFormat::JsonLines)), "");
}

TEST(WriteTrack, FileFormatFollowsTheExtension) {
  const std::string dir = test_output_dir("WriteTrack.FileFormatFollowsTheExtension");
  const Track t = tiny_track();
  const auto as_string = [](const std::vector<std::uint8_t>& b) { return std::string(b.begin(), b.end()); };
  ASSERT_TRUE(write_piece_track(t, dir + "/pieces.csv").ok());
  ASSERT_TRUE(write_piece_track(t, dir + "/pieces.JSONL").ok());
  ASSERT_TRUE(write_particle_track(t, dir + "/particles.jsonl").ok());
  ASSERT_TRUE(write_particle_track(t, dir + "/particles.txt").ok());
  EXPECT_EQ(as_string(read_file(dir + "/pieces.csv")), text(format_piece_track(t, TrackFormat::Csv)));
  EXPECT_EQ(as_string(read_file(dir + "/pieces.JSONL")),
            text(format_piece_track(t, TrackFormat::JsonLines)));
  EXPECT_EQ(as_string(read_file(dir + "/particles.jsonl")),
            text(format_particle_track(t, TrackFormat::JsonLines)));
  EXPECT_EQ(as_string(read_file(dir + "/particles.txt")),
            text(format_particle_track(t, TrackFormat::Csv)));
}

TEST(WriteTrack, ErrorsNameThePathAndWriteNothing) {
  const std::string dir = test_output_dir("WriteTrack.ErrorsNameThePathAndWriteNothing");
  Track t = tiny_track();
  t.pieces[1].rotation.pop_back();
  const std::string path = dir + "/pieces.csv";
  const Status s = write_piece_track(t, path);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::Internal);
  EXPECT_EQ(s.error().message,
            path + ": track piece 'part_001' has 2 translations and 1 rotations for 2 frames");
  EXPECT_TRUE(read_file(path).empty());
  t = tiny_track();
  t.groups[0].frames[1].velocity[0].y = std::numeric_limits<double>::quiet_NaN();
  const Status nan = write_particle_track(t, dir + "/particles.jsonl");
  ASSERT_FALSE(nan.ok());
  EXPECT_EQ(nan.error().message,
            dir + "/particles.jsonl: particle group 'dust' frame 1 has a value that is not finite");
  const Status no_dir = write_piece_track(tiny_track(), dir + "/missing/pieces.csv");
  ASSERT_FALSE(no_dir.ok());
  EXPECT_EQ(no_dir.error().message.rfind(dir + "/missing/pieces.csv: cannot write: ", 0), 0u);
}

}  // namespace
}  // namespace shardkit::io
