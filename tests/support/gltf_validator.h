#pragma once

#include <string>

#include <gtest/gtest.h>

namespace shardkit::test {

// Runs the Khronos glTF-Validator (tests/tools, installed by `make test`) on a file.
// Succeeds only with 0 errors and 0 warnings; the failure message carries the report.
::testing::AssertionResult PassesGltfValidator(const std::string& path);

// A fresh, empty directory under the build's test-outputs/ for one test's files.
std::string test_output_dir(const std::string& test_name);

// ../shared/data/meshes, or "" when the checkout has no shared/ beside it.
std::string shared_meshes_dir();

}  // namespace shardkit::test
