// Output files are written whole or not at all: the bytes go to a temporary file in
// the destination's directory, which is then renamed over the destination.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "shardkit/result.h"

namespace shardkit::io {

// Checks, before any work, that `path` could be written: its directory exists. A
// tool with several outputs checks them all first, so that a bad second path never
// leaves the first output behind. "-" and "" always pass.
Status check_output_path(const std::string& path);

// path "-" writes to standard output.
Status write_file_atomically(const std::string& path, const std::vector<std::uint8_t>& bytes);
Status write_file_atomically(const std::string& path, std::string_view text);

}  // namespace shardkit::io
