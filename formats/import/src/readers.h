// The per-format readers behind read_model_bytes. Each gets the whole file in memory
// and returns a Model whose messages name `source.name`. None of them throws on bad
// input; read_model_bytes still catches anything unexpected.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shardkit/model.h"
#include "shardkit/result.h"

namespace shardkit::io::detail {

struct Source {
  const std::vector<std::uint8_t>& bytes;
  std::string name;      // what messages call the file
  std::string base_dir;  // where side files (MTL, textures, buffers) are looked up
};

Result<Model> read_obj(const Source& source);
Result<Model> read_ply(const Source& source);
Result<Model> read_stl(const Source& source);
Result<Model> read_off(const Source& source);
Result<Model> read_gltf(const Source& source, bool binary);
Result<Model> read_drc(const Source& source);

// "NAME: message" as an input error.
inline Error file_error(const Source& source, const std::string& message) {
  return input_error(source.name + ": " + message);
}

}  // namespace shardkit::io::detail
