// OBJ with its MTL library: the input is "OBJ" + marker + "MTL" (fuzz_target.h); the MTL
// is written as fuzz.mtl beside it, which seeds name with `mtllib fuzz.mtl`.
#include "../mesh_target.h"

SHARDKIT_FUZZ_TARGET(obj) { shardkit::fuzz::read_mesh_format(data, size, "obj", "fuzz.mtl"); }
