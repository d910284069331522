// GLB through read_model_bytes (formats/import).
#include "../mesh_target.h"

SHARDKIT_FUZZ_TARGET(glb) { shardkit::fuzz::read_mesh_format(data, size, "glb"); }
