// STL through read_model_bytes (formats/import).
#include "../mesh_target.h"

SHARDKIT_FUZZ_TARGET(stl) { shardkit::fuzz::read_mesh_format(data, size, "stl"); }
