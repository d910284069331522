// render's input: an animated parts GLB with cameras, lights and particle groups
// (read_render_input_bytes), external buffer as fuzz.bin after the marker.
#include "../fuzz_checks.h"
#include "../fuzz_target.h"
#include "shardkit/io/read_render_input.h"

SHARDKIT_FUZZ_TARGET(animation) {
  using namespace shardkit;
  fuzz::SplitInput input = fuzz::split_side_file(data, size, "fuzz.bin");
  Result<RenderInput> scene = io::read_render_input_bytes(input.main, "fuzz.glb", input.base_dir);
  if (!scene) return fuzz::require_clean_error(scene.error(), "fuzz.glb");
  fuzz::check_render_input(*scene);
}
