// The one translation unit that compiles tinygltf (Debian's libtinygltf.so is not
// linked). Images are never decoded: readers keep the encoded bytes (see
// gltf_load.cpp's image callback), so stb_image is not compiled in; other files
// include tiny_gltf_config.h, which repeats those switches.
// TINYGLTF_ENABLE_DRACO is deliberately off: tinygltf's Draco decoder indexes
// accessors and decoded attributes without checks and crashes on damaged files, so
// read_gltf decodes KHR_draco_mesh_compression itself (gltf_draco.cpp).
#define TINYGLTF_IMPLEMENTATION
#include "tiny_gltf_config.h"
