#pragma once

#include <string>

#include <gtest/gtest.h>

namespace shardkit::test {

// Runs the Khronos glTF-Validator (tests/tools, installed by `make test`) on a file.
// Succeeds only with 0 errors and 0 warnings; the failure message carries the report.
::testing::AssertionResult PassesGltfValidator(const std::string& path);

// A fresh, empty directory under the build's test-outputs/ for one test's files.
std::string test_output_dir(const std::string& test_name);

// Like test_output_dir, but private to this process. ctest runs every test in a
// process of its own, in parallel; inputs that tests build once on first use go
// here so that a sibling process's fresh start cannot wipe them mid-test.
std::string process_output_dir(const std::string& name);

// ../shared/data/meshes, or "" when the checkout has no shared/ beside it.
std::string shared_meshes_dir();

}  // namespace shardkit::test
