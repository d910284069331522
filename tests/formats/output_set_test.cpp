// Several outputs as one commit (output_set.h) and the check that no output is
// another output or an input (output_paths.h).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gltf_validator.h"
#include "shardkit/io/atomic_file.h"
#include "shardkit/io/byte_pieces.h"
#include "shardkit/io/output_paths.h"
#include "shardkit/io/output_set.h"

namespace shardkit::io {
namespace {

namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) { return test::test_output_dir("OutputSet." + name); }

void put(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

std::string text_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Every name in the folder, temporary files included.
std::vector<std::string> names_in(const std::string& dir) {
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(OutputSet, NothingIsReplacedBeforeCommitThenEverything) {
  const std::string dir = fresh_dir("Commit");
  put(dir + "/a.txt", "old a");
  put(dir + "/b.txt", "old b");
  OutputSet set;
  ASSERT_TRUE(set.stage(dir + "/a.txt", std::string_view("new a")).ok());
  ASSERT_TRUE(set.stage(dir + "/b.txt", std::string_view("new b")).ok());
  EXPECT_EQ(text_of(dir + "/a.txt"), "old a");
  EXPECT_EQ(names_in(dir).size(), 4u) << "two temporary files beside the old ones";
  ASSERT_TRUE(set.commit().ok());
  EXPECT_EQ(text_of(dir + "/a.txt"), "new a");
  EXPECT_EQ(text_of(dir + "/b.txt"), "new b");
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"a.txt", "b.txt"}));
}

// A GLB is staged as pieces that point into the encoder's storage (byte_pieces.h):
// more pieces than one writev takes (IOV_MAX, 1024 on Linux), empty ones left out,
// a large one among them, and the file holds exactly their bytes in order.
TEST(OutputSet, PiecesAreWrittenInOrderPastOneWritevsWorth) {
  const std::string dir = fresh_dir("Pieces");
  std::vector<std::string> storage;
  for (int i = 0; i < 3000; ++i) storage.push_back(std::to_string(i) + (i % 7 == 0 ? "" : ","));
  storage[1500] = std::string(3 << 20, 'x');  // 3 MB in the middle
  BytePieces pieces;
  std::string expected;
  for (const std::string& s : storage) {
    pieces.add(s);
    expected += s;
  }
  pieces.add_zeros(3);
  expected.append(3, '\0');
  EXPECT_EQ(pieces.size(), expected.size());
  const std::vector<std::uint8_t> joined = pieces.joined();
  EXPECT_EQ(std::string(joined.begin(), joined.end()), expected);
  OutputSet set;
  ASSERT_TRUE(set.stage(dir + "/pieces.bin", pieces).ok());
  ASSERT_TRUE(set.commit().ok());
  EXPECT_EQ(text_of(dir + "/pieces.bin"), expected);
}

// The tester's case: the second output fails, so the first keeps its old content
// and no temporary file is left.
TEST(OutputSet, AFailingSecondOutputLeavesTheFirstAsItWas) {
  const std::string dir = fresh_dir("SecondFails");
  put(dir + "/first.glb", "old first");
  {
    OutputSet set;
    ASSERT_TRUE(set.stage(dir + "/first.glb", std::string_view("new first")).ok());
    Status second = set.stage(dir + "/gone/second.csv", std::string_view("new second"));
    ASSERT_FALSE(second.ok());
    EXPECT_EQ(second.error().message,
              dir + "/gone/second.csv: cannot write: directory " + dir + "/gone does not exist");
  }
  EXPECT_EQ(text_of(dir + "/first.glb"), "old first");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"first.glb"});
}

TEST(OutputSet, NewFilesHaveThePlainPermissions) {
  const std::string dir = fresh_dir("Mode");
  const mode_t mask = ::umask(022);
  ASSERT_TRUE(write_file_atomically(dir + "/f.txt", std::string_view("x")).ok());
  ::umask(mask);
  EXPECT_EQ(fs::status(dir + "/f.txt").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read);
}

TEST(OutputPaths, TheSameFileUnderAnotherSpellingIsRefused) {
  const std::string dir = fresh_dir("Spellings");
  fs::create_directories(dir + "/sub");
  put(dir + "/in.glb", "parts");
  fs::create_symlink(dir + "/in.glb", dir + "/link.glb");
  fs::create_hard_link(dir + "/in.glb", dir + "/hard.glb");
  const std::vector<NamedPath> inputs{{"PARTS", dir + "/in.glb"}, {"SCRIPT", "-"}};
  const std::vector<std::pair<std::string, std::string>> same{
      {dir + "/out.glb", dir + "/./out.glb"}, {dir + "/out.glb", dir + "/sub/../out.glb"}};
  for (const auto& [a, b] : same) {
    Status s = check_distinct_files({{"-o", a}, {"--track", b}}, inputs);
    ASSERT_FALSE(s.ok()) << b;
    EXPECT_EQ(s.error().message, "--track " + b + ": the same file as -o " + a);
    EXPECT_EQ(s.error().kind, ErrorKind::Input);
  }
  for (const std::string& alias : {dir + "/in.glb", dir + "/link.glb", dir + "/hard.glb", dir + "/sub/../in.glb"}) {
    Status s = check_distinct_files({{"-o", alias}}, inputs);
    ASSERT_FALSE(s.ok()) << alias;
    EXPECT_EQ(s.error().message, "-o " + alias + ": the same file as PARTS " + dir + "/in.glb");
  }
}

TEST(OutputPaths, DistinctFilesStandardStreamsAndAbsentOptionsPass) {
  const std::string dir = fresh_dir("Distinct");
  EXPECT_TRUE(check_distinct_files({{"-o", dir + "/a.glb"}, {"--track", dir + "/a.csv"}, {"--particle-track", ""}},
                                   {{"PARTS", "-"}, {"SCRIPT", dir + "/s.txt"}})
                  .ok());
  EXPECT_TRUE(check_distinct_files({{"-o", "-"}, {"--report", "-"}}, {{"INPUT", "-"}}).ok());
  EXPECT_FALSE(check_outputs({{"-o", dir + "/missing/a.glb"}}, {}).ok()) << "check_outputs checks the folders too";
}

}  // namespace
}  // namespace shardkit::io
