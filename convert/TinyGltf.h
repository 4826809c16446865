// tinygltf as mrmesh configures it. Every file that includes tiny_gltf.h must include it
// through here: the configuration macros change the declarations (e.g. of TinyGLTF's
// default image writer), so they must be the same in every translation unit.
#pragma once

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#include <tiny_gltf.h>
#pragma GCC diagnostic pop
