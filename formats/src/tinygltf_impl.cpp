// The one translation unit that compiles tinygltf. Debian's libtinygltf.so is built
// without Draco, so we compile the header ourselves with KHR_draco_mesh_compression
// decoding on. Images are never decoded: readers keep the encoded bytes (see
// read_gltf.cpp's image callback), so stb_image is only needed to satisfy the header.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_ENABLE_DRACO
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#include <tiny_gltf.h>
