// Reading input files whole. Every reader, the tools' own inputs (simulate's script)
// and the EXR reader start here, so none of them needs a format library for it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shardkit/result.h"

namespace shardkit::io {

// How an input path appears in messages ("stdin" for "-") and the folder its side
// files (MTL, textures, .bin buffers) are found in.
struct InputLocation {
  std::string name;
  std::string base_dir;
};
InputLocation input_location(const std::string& path);

// Reads a whole file (or standard input for "-").
Result<std::vector<std::uint8_t>> read_file_bytes(const std::string& path);

// What every path-taking reader does: read the file whole, then hand its bytes, its
// name for messages and its side-file folder to the reader of bytes.
template <class ReadBytes>
auto read_path_with(const std::string& path, ReadBytes&& read_bytes)
    -> decltype(read_bytes(std::vector<std::uint8_t>(), std::string(), std::string())) {
  Result<std::vector<std::uint8_t>> bytes = read_file_bytes(path);
  if (!bytes) return bytes.error();
  const InputLocation where = input_location(path);
  return read_bytes(*bytes, where.name, where.base_dir);
}

// Reads a whole file; false with errno's text in `why` when it cannot. For side files
// and callers that word their own message.
bool read_whole_file(const std::string& path, std::vector<std::uint8_t>& out, std::string& why);

}  // namespace shardkit::io
