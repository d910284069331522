// Include this instead of <tiny_gltf.h>. The STB switches change what tinygltf's
// inline TinyGLTF constructor refers to, so every translation unit must see the same
// ones as gltf_load.cpp, which compiles tinygltf (else: undefined WriteImageData).
#pragma once

#ifndef TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE
#endif
#ifndef TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#endif
#include <tiny_gltf.h>
