// The one translation unit that compiles tinygltf. It is built here rather than linked from
// Debian's libtinygltf so that its configuration is ours: no image decoding (textures are
// ignored, the readers install a no-op image callback) and no loading of external images (see TinyGltf.h).
//
// TINYGLTF_ENABLE_DRACO is deliberately NOT defined. tinygltf 2.7's Draco path indexes
// bufferViews, buffers and accessors without bounds checks, dereferences a missing Draco
// attribute as a null pointer and copies attributes of more than 4 components into a
// 4-element stack array. Those faults depend on the decoded Draco data, so no validation of
// the JSON beforehand can rule them out. GltfReader.cpp decodes KHR_draco_mesh_compression
// itself (convert/DracoMesh.h) from the buffers tinygltf has loaded, after checking them.
#define TINYGLTF_IMPLEMENTATION
#include "convert/TinyGltf.h"
