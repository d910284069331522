// render --compare's reader: decode_exr (formats/frames).
#include "../fuzz_checks.h"
#include "../fuzz_target.h"
#include "shardkit/io/exr.h"

SHARDKIT_FUZZ_TARGET(exr) {
  using namespace shardkit;
  Result<FrameImage> image = io::decode_exr(std::vector<std::uint8_t>(data, data + size), "fuzz.exr");
  if (!image) return fuzz::require_clean_error(image.error(), "fuzz.exr");
  fuzz::check_frame_image(*image);
}
