/* mrmesh encoder, C form of <mrmesh/encoder.h> (docs/library.md): a triangle mesh in caller
 * arrays in, the bytes of an .mrm file and the statistics of `mrmesh encode --stats` out.
 *
 * Errors: every call returns an mrm_encode_result; nothing throws across this interface. On
 * failure the result object (when it could be allocated) carries the message, the CLI's.
 *
 * Threads: no global state; separate calls may run concurrently. The progress callback runs on
 * the calling thread.
 *
 * Memory: mrm_encode copies what it needs from the arrays before returning. The result object
 * owns the bytes and the message until mrm_encoding_destroy.
 *
 * Link: mrmesh::encoder (CMake), or libmrmesh_encoder.a with the libraries its CMake package
 * names; the C++ runtime is needed too (the implementation is C++20).
 */
#ifndef MRMESH_ENCODER_H
#define MRMESH_ENCODER_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Values stable across versions; new codes may be added. */
typedef enum mrm_encode_result {
    MRM_ENCODE_OK = 0,
    MRM_ENCODE_INVALID_ARGUMENT = -1, /* an option out of range, a NULL array or result pointer */
    MRM_ENCODE_INVALID_MESH = -2,     /* non-finite coordinates, bad indices, non-orientable... */
    MRM_ENCODE_CANNOT_ENCODE = -3,    /* ε1 not met by level max_level */
    MRM_ENCODE_CANCELLED = -4,        /* the progress callback returned 0 */
    MRM_ENCODE_OUT_OF_MEMORY = -5,
    MRM_ENCODE_INTERNAL = -6 /* a bug: please report the message */
} mrm_encode_result;

/* A static name ("MRM_ENCODE_INVALID_MESH"); "unknown" for other values. */
const char* mrm_encode_result_name(int result);

typedef struct mrm_encode_options {
    double eps1;                  /* remeshing tolerance (default 0.5, in percent) */
    uint32_t eps1_percent;        /* 1: eps1 is a percentage of the bounding-box diagonal (default) */
    double eps2;                  /* compression tolerance (default 0.7, in percent) */
    uint32_t eps2_percent;        /* 1 (default): percent; 0: an absolute length */
    uint32_t wavelet;             /* 0 lifted (default), 1 lazy */
    uint32_t sampling;            /* 0 hybrid (default), 1 parametric, 2 geometric */
    int32_t max_level;            /* 0..12 (default 7) */
    double feature_angle_degrees; /* 0 off (default), else (0, 180) */
    const char* name;             /* stored in the file; NULL or "" stores none */
    /* Called with each stage's name as it starts; return 0 to cancel. NULL: none. */
    int (*progress)(void* user, const char* stage);
    void* user;
} mrm_encode_options;

/* Fills in the defaults above. */
void mrm_encode_options_init(mrm_encode_options* options);

/* What `mrmesh encode --stats` reports (its JSON keys, but for checkpoints and seconds). */
typedef struct mrm_encode_stats {
    uint64_t input_faces; /* after cleaning */
    uint64_t tiles;
    uint32_t base_faces, base_vertices;
    int32_t level;
    uint64_t remesh_faces, coefficients, coefficient_candidates;
    uint64_t faces, vertices, bytes; /* of the complete file */
    double diagonal, eps1_requested, eps1, eps2, eps2_achieved;
    double eps_bound; /* the complete file's error bound */
    double quantization_step, quantization_error;
    uint32_t checkpoints; /* rows of the table (mrm_decoder_checkpoint_info gives them) */
    double seconds_total;
} mrm_encode_stats;

typedef struct mrm_encoding mrm_encoding;

/* Encodes 3·vertex_count coordinates and 3·triangle_count indices (counter-clockwise).
   options may be NULL for the defaults. *out receives a result object on success and, with
   the message, on every failure but MRM_ENCODE_OUT_OF_MEMORY (then it may be NULL); free it
   with mrm_encoding_destroy. */
mrm_encode_result mrm_encode(const mrm_encode_options* options, const double* positions, size_t vertex_count,
                             const uint32_t* indices, size_t triangle_count, mrm_encoding** out);
mrm_encode_result mrm_encode_f32(const mrm_encode_options* options, const float* positions,
                                 size_t vertex_count, const uint32_t* indices, size_t triangle_count,
                                 mrm_encoding** out);

/* The file's bytes (NULL and 0 after a failure), valid until mrm_encoding_destroy. */
const uint8_t* mrm_encoding_data(const mrm_encoding* encoding);
size_t mrm_encoding_size(const mrm_encoding* encoding);
/* "" after a success; never NULL for a non-NULL encoding. */
const char* mrm_encoding_message(const mrm_encoding* encoding);
/* MRM_ENCODE_INVALID_ARGUMENT when encoding or out is NULL or the encode failed. */
mrm_encode_result mrm_encoding_stats(const mrm_encoding* encoding, mrm_encode_stats* out);
/* NULL is ignored. */
void mrm_encoding_destroy(mrm_encoding* encoding);

#ifdef __cplusplus
}
#endif

#endif
