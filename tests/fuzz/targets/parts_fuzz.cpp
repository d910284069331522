// simulate's input: a parts GLB or .gltf (read_parts_scene_bytes), external buffer as
// fuzz.bin after the marker (fuzz_target.h).
#include "../fuzz_checks.h"
#include "../fuzz_target.h"
#include "shardkit/io/read_parts.h"

SHARDKIT_FUZZ_TARGET(parts) {
  using namespace shardkit;
  fuzz::SplitInput input = fuzz::split_side_file(data, size, "fuzz.bin");
  Result<PartsScene> scene = io::read_parts_scene_bytes(input.main, "fuzz.glb", input.base_dir);
  if (!scene) return fuzz::require_clean_error(scene.error(), "fuzz.glb");
  fuzz::check_parts_scene(*scene);
}
