#include "gltf_validator.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <unistd.h>

namespace shardkit::test {

::testing::AssertionResult PassesGltfValidator(const std::string& path) {
  namespace fs = std::filesystem;
  fs::path tool(SHARDKIT_VALIDATOR);
  if (!fs::exists(tool.parent_path() / "node_modules" / "gltf-validator")) {
    return ::testing::AssertionFailure()
           << "gltf-validator is not installed in " << tool.parent_path().string()
           << ": run `make test` (it runs npm install there)";
  }
  std::string command = "node '" + tool.string() + "' '" + path + "' 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return ::testing::AssertionFailure() << "cannot run node";
  std::string output;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe.get())) output += buffer.data();
  int status = pclose(pipe.release());
  if (status != 0) {
    return ::testing::AssertionFailure() << "glTF-Validator on " << path << ":\n" << output;
  }
  return ::testing::AssertionSuccess();
}

std::string test_output_dir(const std::string& test_name) {
  namespace fs = std::filesystem;
  fs::path dir = fs::path(SHARDKIT_TEST_OUTPUT_DIR) / test_name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string process_output_dir(const std::string& name) {
  return test_output_dir(name + "." + std::to_string(::getpid()));
}

std::string shared_meshes_dir() {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path dir(SHARDKIT_SHARED_MESHES);
  return fs::is_directory(dir, ec) ? fs::canonical(dir).string() : std::string();
}

}  // namespace shardkit::test
