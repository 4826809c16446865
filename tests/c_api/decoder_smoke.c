/* A C program that links only mrmesh::decoder (and, through it, zstd): it proves the header
 * is C and the library self-contained, and exercises the C API as an embedder would. Reads
 * an .mrm file, feeds it in 13-byte pieces through a counting allocator, and after every
 * piece decodes each newly reached checkpoint; then checks geomorphs, error codes and that
 * every allocated byte was freed. Prints "ok" and exits 0, or names the first failure. */
#include "mrmesh_decoder.h"

#include "expect.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct Counter {
    size_t live, peak, calls;
} Counter;

static void* counted_allocate(void* user, size_t size) {
    Counter* c = (Counter*)user;
    void* p = malloc(size ? size : 1);
    if (p) {
        c->live += size;
        if (c->live > c->peak) c->peak = c->live;
        ++c->calls;
    }
    return p;
}

static void counted_deallocate(void* user, void* pointer, size_t size) {
    Counter* c = (Counter*)user;
    c->live -= size;
    free(pointer);
}

static unsigned char* read_file(const char* path, size_t* size) {
    FILE* f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    unsigned char* data = (unsigned char*)malloc((size_t)n);
    if (data && fread(data, 1, (size_t)n, f) != (size_t)n) {
        free(data);
        data = NULL;
    }
    fclose(f);
    *size = (size_t)n;
    return data;
}

/* Decodes checkpoint k and checks the mesh against the table. */
static void decode_checkpoint(mrm_decoder* d, uint32_t k) {
    mrm_lod_request request;
    memset(&request, 0, sizeof request);
    request.mode = MRM_LOD_CHECKPOINT;
    request.checkpoint = k;
    mrm_mesh_info mesh;
    EXPECT(mrm_decoder_decode(d, &request, &mesh) == MRM_OK);
    mrm_checkpoint_info cp;
    EXPECT(mrm_decoder_checkpoint_info(d, k, &cp) == MRM_OK);
    EXPECT(mesh.checkpoint == k);
    EXPECT(mesh.triangle_count == cp.faces && mesh.vertex_count == cp.vertices);
    EXPECT(mesh.error_bound == cp.error_bound);
    size_t nv = (size_t)(3 * mesh.vertex_count), nt = (size_t)(3 * mesh.triangle_count);
    float* positions = (float*)malloc(nv * sizeof(float));
    float* normals = (float*)malloc(nv * sizeof(float));
    uint32_t* indices = (uint32_t*)malloc(nt * sizeof(uint32_t));
    EXPECT(mrm_decoder_write_positions(d, positions, nv - 1) == MRM_ERROR_BAD_ARGUMENT); /* too small */
    EXPECT(mrm_decoder_write_positions(d, positions, nv) == MRM_OK);
    EXPECT(mrm_decoder_write_normals(d, normals, nv) == MRM_OK);
    EXPECT(mrm_decoder_write_indices(d, indices, nt) == MRM_OK);
    for (size_t i = 0; i < nt; ++i) EXPECT(indices[i] < mesh.vertex_count);
    for (size_t i = 0; i < nv; ++i) EXPECT(isfinite(positions[i]));
    free(positions);
    free(normals);
    free(indices);
}

int main(int argc, char** argv) {
    if (argc != 2) {
        fprintf(stderr, "usage: %s FILE.mrm\n", argv[0]);
        return 2;
    }
    size_t size = 0;
    unsigned char* data = read_file(argv[1], &size);
    if (!data) {
        fprintf(stderr, "cannot read %s\n", argv[1]);
        return 2;
    }

    Counter counter = {0, 0, 0};
    mrm_allocator allocator = {counted_allocate, counted_deallocate, &counter};
    mrm_decoder_options options;
    memset(&options, 0, sizeof options);
    options.allocator = &allocator;
    mrm_decoder* d = NULL;
    EXPECT(mrm_decoder_create(&options, &d) == MRM_OK && d != NULL);

    /* Streaming: after every piece, each newly reached checkpoint decodes. */
    uint32_t decoded = 0;
    int seen_table = 0;
    for (size_t at = 0; at < size; at += 13) {
        size_t n = size - at < 13 ? size - at : 13;
        int r = mrm_decoder_feed(d, data + at, n);
        EXPECT(r == MRM_OK || r == MRM_NEED_MORE_DATA);
        if (r != MRM_OK) {
            EXPECT(!seen_table); /* once known, the table stays known */
            continue;
        }
        seen_table = 1;
        mrm_file_info info;
        EXPECT(mrm_decoder_file_info(d, &info) == MRM_OK);
        EXPECT(info.bytes_received == at + n);
        while (decoded <= info.reached_checkpoint) decode_checkpoint(d, decoded++);
    }
    EXPECT(mrm_decoder_finish(d) == MRM_OK);
    mrm_file_info info;
    EXPECT(mrm_decoder_file_info(d, &info) == MRM_OK);
    EXPECT(info.complete == 1 && decoded == info.checkpoints &&
           info.reached_checkpoint + 1 == info.checkpoints);
    EXPECT(counter.calls > 0 && counter.peak > 0);

    /* A tolerance no checkpoint meets is a bad request with a message. */
    mrm_lod_request request;
    memset(&request, 0, sizeof request);
    request.mode = MRM_LOD_TOLERANCE;
    request.tolerance = 0;
    mrm_checkpoint_info last;
    EXPECT(mrm_decoder_checkpoint_info(d, info.checkpoints - 1, &last) == MRM_OK);
    if (last.error_bound > 0) {
        EXPECT(mrm_decoder_decode(d, &request, NULL) == MRM_ERROR_BAD_REQUEST);
        EXPECT(strlen(mrm_decoder_message(d)) > 0);
    }

    /* Geomorph from the base to the last checkpoint: t = 1 is the fine mesh's positions. */
    mrm_mesh_info morph;
    EXPECT(mrm_decoder_decode_morph(d, 0, info.checkpoints - 1, &morph) == MRM_OK);
    size_t nv = (size_t)(3 * morph.vertex_count);
    float* fine = (float*)malloc(nv * sizeof(float));
    float* blended = (float*)malloc(nv * sizeof(float));
    EXPECT(mrm_decoder_write_positions(d, fine, nv) == MRM_OK);
    EXPECT(mrm_decoder_write_morph_positions(d, 1.0f, blended, nv) == MRM_OK);
    for (size_t i = 0; i < nv; ++i) EXPECT(fabsf(fine[i] - blended[i]) <= 1e-6f * (1 + fabsf(fine[i])));
    EXPECT(mrm_decoder_write_morph_positions(d, 1.5f, blended, nv) == MRM_ERROR_BAD_ARGUMENT);
    free(fine);
    free(blended);
    mrm_decoder_destroy(d);
    EXPECT(counter.live == 0); /* everything allocated through the hook was freed through it */

    /* Errors: not an .mrm; a flipped byte; a memory limit too small for the data. */
    EXPECT(mrm_decoder_create(NULL, &d) == MRM_OK);
    EXPECT(mrm_decoder_feed(d, "not an mrm file", 15) == MRM_ERROR_BAD_SIGNATURE);
    EXPECT(mrm_decoder_feed(d, data, size) == MRM_ERROR_BAD_SIGNATURE); /* sticky */
    EXPECT(mrm_decoder_file_info(d, &info) == MRM_ERROR_BAD_SIGNATURE);
    mrm_decoder_destroy(d);

    unsigned char* damaged = (unsigned char*)malloc(size);
    memcpy(damaged, data, size);
    damaged[size / 2] ^= 0x10;
    EXPECT(mrm_decoder_create(NULL, &d) == MRM_OK);
    EXPECT(mrm_decoder_feed(d, damaged, size) == MRM_ERROR_CHECKSUM);
    mrm_decoder_destroy(d);
    free(damaged);

    options.memory_limit = 256;
    EXPECT(mrm_decoder_create(&options, &d) == MRM_OK);
    EXPECT(mrm_decoder_feed(d, data, size) == MRM_ERROR_OUT_OF_MEMORY);
    mrm_decoder_destroy(d);
    EXPECT(counter.live == 0);

    EXPECT(strcmp(mrm_result_name(MRM_ERROR_CHECKSUM), "MRM_ERROR_CHECKSUM") == 0);
    EXPECT(strcmp(mrm_result_name(12345), "unknown") == 0);
    mrm_decoder_destroy(NULL);
    free(data);
    if (failures) return 1;
    printf("ok\n");
    return 0;
}
