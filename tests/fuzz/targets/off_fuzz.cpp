// OFF through read_model_bytes (formats/import).
#include "../mesh_target.h"

SHARDKIT_FUZZ_TARGET(off) { shardkit::fuzz::read_mesh_format(data, size, "off"); }
