// PLY through read_model_bytes (formats/import).
#include "../mesh_target.h"

SHARDKIT_FUZZ_TARGET(ply) { shardkit::fuzz::read_mesh_format(data, size, "ply"); }
