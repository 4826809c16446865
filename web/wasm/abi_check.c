/* The struct layouts web/mrmesh.js reads and writes in the wasm heap (wasm32: 4-byte size_t
 * and pointers, 8-byte aligned 64-bit fields). Compiled into mrmesh_decoder.js, so a change of
 * codec/decode/mrmesh_decoder.h that moves a field fails the build instead of the wrapper. */
#include "codec/decode/mrmesh_decoder.h"

#include <stddef.h>

#define LAYOUT(type, field, offset) _Static_assert(offsetof(type, field) == (offset), #type "." #field)

_Static_assert(sizeof(size_t) == 4 && sizeof(void*) == 4, "wasm32");

LAYOUT(mrm_decoder_options, memory_limit, 0);
LAYOUT(mrm_decoder_options, max_faces, 8);
LAYOUT(mrm_decoder_options, allocator, 16);
_Static_assert(sizeof(mrm_decoder_options) == 24, "mrm_decoder_options");

LAYOUT(mrm_file_info, format_version, 0);
LAYOUT(mrm_file_info, levels, 4);
LAYOUT(mrm_file_info, wavelet, 8);
LAYOUT(mrm_file_info, base_vertices, 12);
LAYOUT(mrm_file_info, base_faces, 16);
LAYOUT(mrm_file_info, checkpoints, 20);
LAYOUT(mrm_file_info, reached_checkpoint, 24);
LAYOUT(mrm_file_info, complete, 28);
LAYOUT(mrm_file_info, coefficients, 32);
LAYOUT(mrm_file_info, bytes_received, 40);
LAYOUT(mrm_file_info, box_min, 48);
LAYOUT(mrm_file_info, box_max, 72);
LAYOUT(mrm_file_info, eps1, 96);
LAYOUT(mrm_file_info, eps2, 104);
_Static_assert(sizeof(mrm_file_info) == 112, "mrm_file_info");

LAYOUT(mrm_checkpoint_info, end_offset, 0);
LAYOUT(mrm_checkpoint_info, coefficients, 8);
LAYOUT(mrm_checkpoint_info, faces, 16);
LAYOUT(mrm_checkpoint_info, vertices, 24);
LAYOUT(mrm_checkpoint_info, level, 32);
LAYOUT(mrm_checkpoint_info, reached, 36);
LAYOUT(mrm_checkpoint_info, error_bound, 40);
_Static_assert(sizeof(mrm_checkpoint_info) == 48, "mrm_checkpoint_info");

LAYOUT(mrm_lod_request, mode, 0);
LAYOUT(mrm_lod_request, checkpoint, 4);
LAYOUT(mrm_lod_request, tolerance, 8);
LAYOUT(mrm_lod_request, faces, 16);
LAYOUT(mrm_lod_request, bytes, 24);
LAYOUT(mrm_lod_request, level, 32);
LAYOUT(mrm_lod_request, uniform, 36);
_Static_assert(sizeof(mrm_lod_request) == 40, "mrm_lod_request");

LAYOUT(mrm_mesh_info, vertex_count, 0);
LAYOUT(mrm_mesh_info, triangle_count, 8);
LAYOUT(mrm_mesh_info, checkpoint, 16);
LAYOUT(mrm_mesh_info, level, 20);
LAYOUT(mrm_mesh_info, error_bound, 24);
_Static_assert(sizeof(mrm_mesh_info) == 32, "mrm_mesh_info");
