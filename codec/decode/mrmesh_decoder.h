/* mrmesh decoder: the C API a renderer embeds to read .mrm files (spec/FORMAT.md).
 *
 * What it is: a streaming reader and level-of-detail decoder for compressed multiresolution
 * meshes. Feed the bytes of an .mrm file as they arrive, in any chunking; once the header and
 * the checkpoint table are in (a few hundred bytes), every checkpoint the data has reached can
 * be decoded, each with a guaranteed error bound: no point of the decoded surface is farther
 * than that bound from the original mesh.
 *
 * Safe for untrusted input. Every entry point validates its arguments and the file; hostile
 * bytes give an error code and a message, never a crash, a hang, an unbounded allocation or
 * undefined behaviour. Every count is checked before it sizes an allocation, size arithmetic
 * is 64-bit, and the memory limit of mrm_decoder_options is honoured: an operation that would
 * need more fails with MRM_ERROR_OUT_OF_MEMORY and leaves the decoder as it was.
 *
 * Threads: no global state. A decoder is used by one thread at a time; separate decoders may
 * be used concurrently from different threads.
 *
 * Memory: the caller owns every output buffer. Each write call takes the buffer's capacity
 * in elements and fails with MRM_ERROR_BAD_ARGUMENT when it is too small; sizes come from
 * mrm_mesh_info after a decode call. Allocations whose size depends on the input or output
 * go through the allocator of mrm_decoder_options and count against the memory limit; error
 * messages and a few fixed-size objects use the C++ runtime's operator new.
 *
 * No exceptions or RTTI cross this interface; the implementation is C++17 and needs only the
 * C++ standard library and zstd (CMake target mrmesh::decoder, a static library).
 */
#ifndef MRMESH_DECODER_H
#define MRMESH_DECODER_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Result codes. The values are stable across versions; new codes may be added. */
typedef enum mrm_result {
    MRM_OK = 0,
    /* The data so far does not reach what was asked: the header or checkpoint table is not
       complete yet (feed more), or mrm_decoder_finish found the stream cut before it. */
    MRM_NEED_MORE_DATA = 1,
    MRM_ERROR_BAD_SIGNATURE = -1,       /* not an .mrm stream */
    MRM_ERROR_UNSUPPORTED_VERSION = -2, /* format version 0, or newer than this decoder */
    MRM_ERROR_UNSUPPORTED_CHUNK = -3,   /* an unknown critical chunk */
    MRM_ERROR_CHECKSUM = -4,            /* a chunk's CRC-32 differs: corrupted data */
    MRM_ERROR_INVALID = -5,             /* any other violation of the format */
    MRM_ERROR_LIMIT = -6,               /* valid, but beyond a limit of the format or max_faces */
    MRM_ERROR_OUT_OF_MEMORY = -7,       /* the memory limit, or the allocator returned NULL */
    MRM_ERROR_BAD_REQUEST = -8,         /* the file cannot give what was asked (see message) */
    MRM_ERROR_BAD_ARGUMENT = -9         /* NULL pointer, too small a buffer, call out of order */
} mrm_result;

/* A static name for a result ("MRM_ERROR_CHECKSUM"); "unknown" for values not listed. */
const char* mrm_result_name(int result);

/* Allocation hook. allocate returns NULL on failure, else memory aligned for any type
   (like malloc); deallocate receives what allocate returned with the same size. Both are
   called only from calls on the decoder they belong to, on the calling thread. */
typedef struct mrm_allocator {
    void* (*allocate)(void* user, size_t size);
    void (*deallocate)(void* user, void* pointer, size_t size);
    void* user;
} mrm_allocator;

typedef struct mrm_decoder_options {
    /* Largest number of bytes the decoder may hold at once (0: 1 GiB). */
    uint64_t memory_limit;
    /* Largest K^j a decode may build, in faces (0: 2^28): decoding a checkpoint that needs
       more gives MRM_ERROR_LIMIT, while the checkpoints within it stay decodable. */
    uint64_t max_faces;
    /* NULL: the C++ runtime's operator new and delete. */
    const mrm_allocator* allocator;
} mrm_decoder_options;

typedef struct mrm_decoder mrm_decoder;

/* Creates a decoder; options may be NULL for the defaults. *out is NULL on failure. */
mrm_result mrm_decoder_create(const mrm_decoder_options* options, mrm_decoder** out);
/* Frees the decoder and everything it holds. NULL is ignored. */
void mrm_decoder_destroy(mrm_decoder* decoder);
/* The last failure of a call on this decoder, in words ("" after a success). Valid until the
   next call on the decoder. */
const char* mrm_decoder_message(const mrm_decoder* decoder);

/* ---- Input ------------------------------------------------------------------------------ */

/* Appends bytes of the stream, in any chunking (size 0 is allowed). Returns MRM_OK once the
   checkpoint table is known, MRM_NEED_MORE_DATA before, or an error; an error is sticky (the
   stream is damaged: later feeds return it too, and nothing can be decoded). The bytes are
   copied only when they end inside a chunk. After an error every query and decode returns it
   too. */
mrm_result mrm_decoder_feed(mrm_decoder* decoder, const void* data, size_t size);
/* Says the stream ended: MRM_NEED_MORE_DATA when it ended before the checkpoint table was
   complete, else MRM_OK (a cut inside a later chunk is fine: the checkpoints before it stay
   decodable). */
mrm_result mrm_decoder_finish(mrm_decoder* decoder);

/* ---- What the file holds (after feed returned MRM_OK) ---------------------------------- */

typedef struct mrm_file_info {
    uint32_t format_version;     /* of this decoder, which read the file */
    uint32_t levels;             /* J: the finest uniform level is K^J */
    uint32_t wavelet;            /* 0 lazy, 1 lifted (spec §4) */
    uint32_t base_vertices;      /* m */
    uint32_t base_faces;         /* r */
    uint32_t checkpoints;        /* the number in the table: segments + 1 */
    uint32_t reached_checkpoint; /* the last checkpoint the bytes so far complete */
    uint32_t complete;           /* 1 when the whole file (MEND) has arrived */
    uint64_t coefficients;       /* in the whole file */
    uint64_t bytes_received;
    double box_min[3], box_max[3]; /* of the original mesh */
    double eps1, eps2;             /* encoder tolerances: remesh and compression */
} mrm_file_info;

mrm_result mrm_decoder_file_info(const mrm_decoder* decoder, mrm_file_info* out);

typedef struct mrm_checkpoint_info {
    uint64_t end_offset;   /* byte offset just past this checkpoint's data */
    uint64_t coefficients; /* coefficients decoded at this checkpoint */
    uint64_t faces;        /* triangles of its adaptive mesh */
    uint64_t vertices;     /* vertices of its adaptive mesh */
    int32_t level;         /* level of its last segment (-1 for checkpoint 0, the base) */
    uint32_t reached;      /* 1 when the bytes so far complete it */
    double error_bound;    /* spec §12: distance to the original, in the file's units */
} mrm_checkpoint_info;

/* Checkpoint `index` of the table, 0 ≤ index < mrm_file_info.checkpoints. */
mrm_result mrm_decoder_checkpoint_info(const mrm_decoder* decoder, uint32_t index, mrm_checkpoint_info* out);

/* ---- Decoding a level of detail --------------------------------------------------------- */

typedef enum mrm_lod_mode {
    MRM_LOD_COMPLETE = 0,   /* the last reached checkpoint */
    MRM_LOD_CHECKPOINT = 1, /* checkpoint `checkpoint` (it must be reached) */
    MRM_LOD_TOLERANCE = 2,  /* the first reached checkpoint whose bound is ≤ tolerance */
    MRM_LOD_FACES = 3,      /* the last reached checkpoint with ≤ faces triangles */
    MRM_LOD_BYTES = 4,      /* the last checkpoint within the first `bytes` bytes */
    MRM_LOD_LEVEL = 5       /* the uniform mesh K^level with all coefficients below it */
} mrm_lod_mode;

typedef struct mrm_lod_request {
    int32_t mode; /* mrm_lod_mode */
    uint32_t checkpoint;
    double tolerance; /* absolute, in the file's units */
    uint64_t faces;
    uint64_t bytes;
    uint32_t level;
    uint32_t uniform; /* 1: the uniform mesh K^depth instead of the adaptive one */
} mrm_lod_request;

typedef struct mrm_mesh_info {
    uint64_t vertex_count;
    uint64_t triangle_count;
    uint32_t checkpoint; /* the checkpoint decoded */
    uint32_t level;      /* the depth of its hierarchy */
    double error_bound;  /* its bound (spec §12) */
} mrm_mesh_info;

/* Decodes the requested level of detail and keeps it in the decoder for the write calls
   (replacing the previous one only on success). Fails with MRM_ERROR_BAD_REQUEST when no
   reached checkpoint fits the request, MRM_ERROR_LIMIT beyond max_faces,
   MRM_ERROR_OUT_OF_MEMORY beyond the memory limit. The output is crack-free; the adaptive
   mesh is exactly the decoded surface (spec §11). Moving from one checkpoint to another
   applies or removes only the coefficients that differ (synthesis is linear), so refining as
   bytes arrive, or coarsening as a model recedes, costs what changes; positions then differ
   from a fresh decode by float rounding only (a fresh synthesis every 64 moves keeps it so).
   Under a memory limit too tight for that state, the decoder falls back to decoding afresh. */
mrm_result mrm_decoder_decode(mrm_decoder* decoder, const mrm_lod_request* request, mrm_mesh_info* out);

/* The decoded mesh into caller buffers; capacity counts elements (floats, indices). Positions
   and normals take 3·vertex_count, indices 3·triangle_count (counter-clockwise triangles,
   oriented like the input). Normals are area-weighted and unit (0 where a vertex's faces have
   no area). */
mrm_result mrm_decoder_write_positions(const mrm_decoder* decoder, float* out, size_t capacity);
mrm_result mrm_decoder_write_positions_f64(const mrm_decoder* decoder, double* out, size_t capacity);
mrm_result mrm_decoder_write_normals(const mrm_decoder* decoder, float* out, size_t capacity);
mrm_result mrm_decoder_write_indices(const mrm_decoder* decoder, uint32_t* out, size_t capacity);

/* ---- Geomorphs (Eck et al. §1: smooth transitions between levels of detail) ------------- */

/* Prepares a blend between two reached checkpoints, coarse ≤ fine: the mesh is the fine
   checkpoint's (its sizes in *out), and for each of its vertices the decoder also holds where
   the coarse level's surface passes at the same parameter point (the coarse surface is
   piecewise linear over the same hierarchy, so this is exact). Replaces the decoded mesh. */
mrm_result mrm_decoder_decode_morph(mrm_decoder* decoder, uint32_t coarse_checkpoint,
                                    uint32_t fine_checkpoint, mrm_mesh_info* out);
/* Positions (1 − t)·coarse + t·fine, 0 ≤ t ≤ 1: t = 0 is exactly the coarse surface, t = 1
   the fine one, so a renderer can switch meshes at t = 0 without popping. Needs a preceding
   mrm_decoder_decode_morph. Indices and normals come from the write calls above. */
mrm_result mrm_decoder_write_morph_positions(const mrm_decoder* decoder, float t, float* out,
                                             size_t capacity);

#ifdef __cplusplus
}
#endif

#endif
