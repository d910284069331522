// The mesh formats' targets share one body: read the bytes as FORMAT, check the model,
// decode its embedded images as render would.
#pragma once

#include <string>

#include "fuzz_checks.h"
#include "fuzz_target.h"
#include "shardkit/io/decode_image.h"
#include "shardkit/io/read_model.h"

namespace shardkit::fuzz {

inline void read_mesh_format(const std::uint8_t* data, std::size_t size, const std::string& format,
                             const std::string& side_file_name = "") {
  const std::string name = "fuzz." + format;
  SplitInput input = side_file_name.empty() ? SplitInput{std::vector<std::uint8_t>(data, data + size), "."}
                                            : split_side_file(data, size, side_file_name);
  Result<Model> model = io::read_model_bytes(input.main, name, input.base_dir, format);
  if (!model) return require_clean_error(model.error(), name);
  check_model(*model);
  for (const Image& image : model->images) {
    Result<DecodedImage> decoded = io::decode_image(image);
    if (!decoded) {
      require(decoded.error().kind != ErrorKind::Internal, "internal error decoding an image");
      continue;
    }
    require(decoded->rgba.size() == 4ull * decoded->width * decoded->height, "decoded image size");
  }
}

}  // namespace shardkit::fuzz
