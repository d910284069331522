// DRC through read_model_bytes (formats/import).
#include "../mesh_target.h"

SHARDKIT_FUZZ_TARGET(drc) { shardkit::fuzz::read_mesh_format(data, size, "drc"); }
