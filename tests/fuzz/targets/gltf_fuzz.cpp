// glTF JSON with an external buffer: the input is "JSON" + marker + "BIN" (fuzz_target.h);
// the buffer is written as fuzz.bin, which seeds name as their buffer's uri. Data URIs
// and Draco primitives come through the JSON itself.
#include "../mesh_target.h"

SHARDKIT_FUZZ_TARGET(gltf) { shardkit::fuzz::read_mesh_format(data, size, "gltf", "fuzz.bin"); }
