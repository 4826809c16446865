/* Decode an .mrm file with the C API of the installed decoder (docs/library.md):
 *
 *   decode FILE.mrm [TOLERANCE]   the whole file, or the coarsest checkpoint within TOLERANCE
 *   decode --version              the version of <mrmesh/version.h>
 *
 * Prints the file's table and what it decoded, and checks that every position is finite and
 * every index in range. Builds with CMake (find_package(mrmesh), examples/CMakeLists.txt) or
 * with pkg-config alone:
 *   cc decode.c $(pkg-config --cflags --libs --static mrmesh-decoder) -o decode
 */
#include <mrmesh/mrmesh_decoder.h>
#include <mrmesh/version.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int fail(const char* what, mrm_result r, const mrm_decoder* d) {
    fprintf(stderr, "decode: %s: %s (%s)\n", what, mrm_result_name(r), d ? mrm_decoder_message(d) : "");
    return 1;
}

int main(int argc, char** argv) {
    if (argc == 2 && strcmp(argv[1], "--version") == 0) {
        printf("mrmesh %s\n", MRMESH_VERSION_STRING);
        return 0;
    }
    if (argc < 2 || argc > 3) {
        fprintf(stderr, "usage: decode FILE.mrm [TOLERANCE] | decode --version\n");
        return 2;
    }
    FILE* f = fopen(argv[1], "rb");
    if (!f) {
        perror(argv[1]);
        return 2;
    }
    mrm_decoder* d = NULL;
    mrm_result r = mrm_decoder_create(NULL, &d);
    if (r != MRM_OK) return fail("create", r, NULL);
    /* Feed the file as it would arrive from a network: in pieces. */
    unsigned char chunk[4096];
    size_t n;
    while ((n = fread(chunk, 1, sizeof chunk, f)) > 0) {
        r = mrm_decoder_feed(d, chunk, n);
        if (r < 0) break;
    }
    fclose(f);
    if (r >= 0) r = mrm_decoder_finish(d);
    if (r != MRM_OK) {
        int code = fail(argv[1], r, d);
        mrm_decoder_destroy(d);
        return code;
    }
    mrm_file_info fi;
    mrm_decoder_file_info(d, &fi);
    printf("%s: %u levels, %u base faces, %u checkpoints, %llu bytes\n", argv[1], fi.levels, fi.base_faces,
           fi.checkpoints, (unsigned long long)fi.bytes_received);

    mrm_lod_request request;
    memset(&request, 0, sizeof request);
    request.mode = MRM_LOD_COMPLETE;
    if (argc == 3) {
        request.mode = MRM_LOD_TOLERANCE;
        request.tolerance = atof(argv[2]);
    }
    mrm_mesh_info mi;
    r = mrm_decoder_decode(d, &request, &mi);
    if (r != MRM_OK) {
        int code = fail("decode", r, d);
        mrm_decoder_destroy(d);
        return code;
    }
    float* positions = malloc(3 * mi.vertex_count * sizeof(float));
    uint32_t* indices = malloc(3 * mi.triangle_count * sizeof(uint32_t));
    int bad = !positions || !indices;
    if (!bad)
        bad = mrm_decoder_write_positions(d, positions, 3 * mi.vertex_count) != MRM_OK ||
              mrm_decoder_write_indices(d, indices, 3 * mi.triangle_count) != MRM_OK;
    for (uint64_t i = 0; !bad && i < 3 * mi.vertex_count; ++i) bad = !isfinite(positions[i]);
    for (uint64_t i = 0; !bad && i < 3 * mi.triangle_count; ++i) bad = indices[i] >= mi.vertex_count;
    if (!bad)
        printf("checkpoint %u: %llu vertices, %llu triangles, error bound %.6g\n", mi.checkpoint,
               (unsigned long long)mi.vertex_count, (unsigned long long)mi.triangle_count, mi.error_bound);
    else
        fprintf(stderr, "decode: the decoded mesh is not well formed\n");
    free(positions);
    free(indices);
    mrm_decoder_destroy(d);
    return bad ? 1 : 0;
}
