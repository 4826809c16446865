/* A C program on the C form of the encoder API (<mrmesh/mrmesh_encoder.h>): it proves the
 * header is C. Encodes an octahedron subdivided twice and pushed onto the unit sphere, decodes
 * the bytes with the decoder's C API and checks the promise on the sphere (every decoded
 * vertex within the bound of the input's shell), then the failures: each a result code and a
 * message. Prints "ok" and exits 0, or names the first failure. */
#include "mrmesh_decoder.h"
#include <mrmesh/mrmesh_encoder.h>

#include "expect.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

enum { kMaxVertices = 200, kMaxTriangles = 200 };
static double positions[3 * kMaxVertices];
static uint32_t indices[3 * kMaxTriangles];
static size_t vertexCount, triangleCount;

static uint32_t midpoint(uint32_t a, uint32_t b) {
    /* Linear search for an existing vertex at the same place: tiny meshes only. */
    double p[3];
    for (int k = 0; k < 3; ++k) p[k] = 0.5 * (positions[3 * a + k] + positions[3 * b + k]);
    for (size_t v = 0; v < vertexCount; ++v)
        if (positions[3 * v] == p[0] && positions[3 * v + 1] == p[1] && positions[3 * v + 2] == p[2])
            return (uint32_t)v;
    memcpy(&positions[3 * vertexCount], p, sizeof p);
    return (uint32_t)vertexCount++;
}

static void sphere(void) {
    static const double octahedron[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                            {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    static const uint32_t faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                         {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    memcpy(positions, octahedron, sizeof octahedron);
    memcpy(indices, faces, sizeof faces);
    vertexCount = 6;
    triangleCount = 8;
    for (int round = 0; round < 2; ++round) {
        uint32_t old[3 * kMaxTriangles];
        const size_t n = triangleCount;
        memcpy(old, indices, 3 * n * sizeof(uint32_t));
        triangleCount = 0;
        for (size_t f = 0; f < n; ++f) {
            const uint32_t a = old[3 * f], b = old[3 * f + 1], c = old[3 * f + 2];
            const uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            const uint32_t split[4][3] = {{a, ab, ca}, {ab, b, bc}, {ca, bc, c}, {ab, bc, ca}};
            memcpy(&indices[3 * triangleCount], split, sizeof split);
            triangleCount += 4;
        }
    }
    for (size_t v = 0; v < vertexCount; ++v) {
        double* p = &positions[3 * v];
        const double r = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        for (int k = 0; k < 3; ++k) p[k] /= r;
    }
}

static int stages = 0;
static int countStages(void* user, const char* stage) {
    (void)user;
    EXPECT(stage && stage[0]);
    ++stages;
    return 1;
}
static int stopAtAnalysis(void* user, const char* stage) {
    return strcmp(stage, (const char*)user) != 0;
}

int main(void) {
    sphere();
    mrm_encode_options options;
    mrm_encode_options_init(&options);
    EXPECT(options.eps1 == 0.5 && options.eps1_percent == 1 && options.eps2 == 0.7 && options.max_level == 7);
    options.eps1 = 1;
    options.progress = countStages;
    mrm_encoding* e = NULL;
    EXPECT(mrm_encode(&options, positions, vertexCount, indices, triangleCount, &e) == MRM_ENCODE_OK);
    EXPECT(e && mrm_encoding_size(e) > 100 && strcmp(mrm_encoding_message(e), "") == 0);
    EXPECT(stages >= 5);
    mrm_encode_stats stats;
    EXPECT(mrm_encoding_stats(e, &stats) == MRM_ENCODE_OK);
    EXPECT(stats.bytes == mrm_encoding_size(e) && stats.input_faces == triangleCount);
    EXPECT(stats.eps_bound <= stats.eps1 + stats.eps2 && stats.eps1 <= stats.eps1_requested);

    /* Decode the complete file: every vertex within the bound of the shell the input's flat
       triangles span, between the smallest distance of a face plane from the centre and 1. */
    mrm_decoder* d = NULL;
    mrm_lod_request request;
    memset(&request, 0, sizeof request);
    mrm_mesh_info mi;
    EXPECT(mrm_decoder_create(NULL, &d) == MRM_OK);
    EXPECT(mrm_decoder_feed(d, mrm_encoding_data(e), mrm_encoding_size(e)) == MRM_OK);
    EXPECT(mrm_decoder_decode(d, &request, &mi) == MRM_OK);
    EXPECT(mi.error_bound == stats.eps_bound && mi.triangle_count == stats.faces);
    static double decoded[3 * 100000];
    EXPECT(3 * mi.vertex_count <= sizeof decoded / sizeof decoded[0]);
    EXPECT(mrm_decoder_write_positions_f64(d, decoded, sizeof decoded / sizeof decoded[0]) == MRM_OK);
    double inner = 1;
    for (size_t f = 0; f < triangleCount; ++f) {
        const double *a = &positions[3 * indices[3 * f]], *b = &positions[3 * indices[3 * f + 1]],
                     *c = &positions[3 * indices[3 * f + 2]];
        const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]},
                     w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
        const double h =
            fabs(n[0] * a[0] + n[1] * a[1] + n[2] * a[2]) / sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (h < inner) inner = h;
    }
    for (uint64_t v = 0; v < mi.vertex_count; ++v) {
        const double* p = &decoded[3 * v];
        const double r = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        EXPECT(r <= 1 + mi.error_bound && r >= inner - mi.error_bound);
    }
    mrm_decoder_destroy(d);
    mrm_encoding_destroy(e);

    /* Failures: a code, a message, no bytes. */
    options.progress = stopAtAnalysis;
    options.user = (void*)"wavelet analysis";
    EXPECT(mrm_encode(&options, positions, vertexCount, indices, triangleCount, &e) == MRM_ENCODE_CANCELLED);
    EXPECT(strcmp(mrm_encoding_message(e), "cancelled by the progress callback at 'wavelet analysis'") == 0);
    EXPECT(mrm_encoding_data(e) == NULL && mrm_encoding_size(e) == 0 && mrm_encoding_stats(e, &stats) < 0);
    mrm_encoding_destroy(e);
    options.progress = NULL;
    positions[7] = NAN;
    EXPECT(mrm_encode(&options, positions, vertexCount, indices, triangleCount, &e) ==
           MRM_ENCODE_INVALID_MESH);
    EXPECT(strcmp(mrm_encoding_message(e), "vertex 2 has a non-finite coordinate") == 0);
    mrm_encoding_destroy(e);
    positions[7] = 1;
    options.wavelet = 2;
    EXPECT(mrm_encode(&options, positions, vertexCount, indices, triangleCount, &e) ==
           MRM_ENCODE_INVALID_ARGUMENT);
    EXPECT(strstr(mrm_encoding_message(e), "wavelet") != NULL);
    mrm_encoding_destroy(e);
    EXPECT(mrm_encode(NULL, positions, vertexCount, indices, triangleCount, NULL) ==
           MRM_ENCODE_INVALID_ARGUMENT);
    EXPECT(mrm_encode(NULL, NULL, 3, indices, 1, &e) == MRM_ENCODE_INVALID_ARGUMENT);
    mrm_encoding_destroy(e);
    EXPECT(strcmp(mrm_encode_result_name(MRM_ENCODE_CANNOT_ENCODE), "MRM_ENCODE_CANNOT_ENCODE") == 0);
    mrm_encoding_destroy(NULL);

    /* Float positions give the same bytes as the same values in double. */
    float single[3 * kMaxVertices];
    for (size_t i = 0; i < 3 * vertexCount; ++i) {
        single[i] = (float)positions[i];
        positions[i] = single[i];
    }
    options.wavelet = 0;
    mrm_encoding* a = NULL;
    mrm_encoding* b = NULL;
    EXPECT(mrm_encode_f32(&options, single, vertexCount, indices, triangleCount, &a) == MRM_ENCODE_OK);
    EXPECT(mrm_encode(&options, positions, vertexCount, indices, triangleCount, &b) == MRM_ENCODE_OK);
    EXPECT(mrm_encoding_size(a) == mrm_encoding_size(b) &&
           memcmp(mrm_encoding_data(a), mrm_encoding_data(b), mrm_encoding_size(a)) == 0);
    mrm_encoding_destroy(a);
    mrm_encoding_destroy(b);

    if (failures) return 1;
    printf("ok\n");
    return 0;
}
