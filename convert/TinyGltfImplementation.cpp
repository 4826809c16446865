// The one translation unit that compiles tinygltf. It is built here rather than linked from
// Debian's libtinygltf so that its configuration is ours (see TinyGltf.h): no image
// decoding and no loading of external images, since textures are ignored.
//
// TINYGLTF_ENABLE_DRACO is deliberately NOT defined. tinygltf 2.7's Draco path indexes
// bufferViews, buffers and accessors without bounds checks, dereferences a missing Draco
// attribute as a null pointer and copies attributes of more than 4 components into a
// 4-element stack array. Those faults depend on the decoded Draco data, so no validation of
// the JSON beforehand can rule them out. GltfReader.cpp decodes KHR_draco_mesh_compression
// itself (convert/DracoMesh.h) from the buffers tinygltf has loaded, after checking them.
//
// Debian's libdraco.a carries its own compiled tinygltf (tiny_gltf_utils.cc.o, used by
// Draco's glTF transcoder). It stays out of the link as long as nothing references a
// tinygltf symbol this file does not define, which is why TinyGltf.h must configure every
// includer alike; linking Draco's glTF I/O functions would clash with this file.
#define TINYGLTF_IMPLEMENTATION
#include "convert/TinyGltf.h"
