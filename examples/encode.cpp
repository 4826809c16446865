// Encode a mesh made in memory with the C++ encoder API (<mrmesh/encoder.h>), then decode the
// bytes with the C decoder API and check the promise: every decoded vertex is within the
// stored bound of the surface. The surface here is a sphere of radius 1, so the check is
// against the sphere, widened by how far the input's flat triangles lie inside it.
//
//   encode [OUT.mrm]
#include <mrmesh/encoder.h>
#include <mrmesh/mrmesh_decoder.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <vector>

int main(int argc, char** argv) {
    // A UV sphere: rings × segments quads, two triangles each, and a cap vertex at each pole.
    const int rings = 12, segments = 24;
    std::vector<double> positions{0, 0, 1};
    for (int i = 1; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const double theta = std::numbers::pi * i / rings, phi = 2 * std::numbers::pi * j / segments;
            positions.insert(positions.end(), {std::sin(theta) * std::cos(phi),
                                               std::sin(theta) * std::sin(phi), std::cos(theta)});
        }
    positions.insert(positions.end(), {0, 0, -1});
    const std::uint32_t south = std::uint32_t(positions.size() / 3 - 1);
    auto at = [&](int ring, int j) { return std::uint32_t(1 + (ring - 1) * segments + (j % segments)); };
    std::vector<std::uint32_t> indices;
    for (int j = 0; j < segments; ++j) {
        indices.insert(indices.end(), {0, at(1, j), at(1, j + 1)});
        for (int i = 1; i + 1 < rings; ++i)
            indices.insert(indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j),
                                           at(i + 1, j + 1), at(i, j + 1)});
        indices.insert(indices.end(), {at(rings - 1, j), south, at(rings - 1, j + 1)});
    }

    mrmesh::EncoderOptions options; // ε1 0.5 %, ε2 0.7 % of the diagonal by default
    options.eps1 = mrmesh::Tolerance::percent(1);
    options.eps2 = mrmesh::Tolerance::length(0.01);
    options.name = "sphere";
    options.progress = [](const std::string& stage) {
        std::printf("  %s\n", stage.c_str());
        return true;
    };
    const mrmesh::EncoderResult r =
        mrmesh::encode(positions.data(), positions.size() / 3, indices.data(), indices.size() / 3, options);
    if (!r.ok()) {
        std::fprintf(stderr, "encode: %s: %s\n", mrmesh::encoderStatusName(r.status), r.message.c_str());
        return 1;
    }
    std::printf("%zu bytes: %u base faces, level %d, %zu checkpoints, bound %.6g (eps1 %.6g + eps2 %.6g)\n",
                r.bytes.size(), r.stats.baseFaces, r.stats.level, r.stats.checkpoints.size(),
                r.stats.errorBound, r.stats.eps1, r.stats.eps2);
    if (argc > 1)
        std::ofstream(argv[1], std::ios::binary)
            .write(reinterpret_cast<const char*>(r.bytes.data()), std::streamsize(r.bytes.size()));

    mrm_decoder* d = nullptr;
    mrm_mesh_info mi{};
    mrm_lod_request request{};
    request.mode = MRM_LOD_COMPLETE;
    if (mrm_decoder_create(nullptr, &d) != MRM_OK ||
        mrm_decoder_feed(d, r.bytes.data(), r.bytes.size()) != MRM_OK ||
        mrm_decoder_decode(d, &request, &mi) != MRM_OK) {
        std::fprintf(stderr, "decode: %s\n", d ? mrm_decoder_message(d) : "cannot create a decoder");
        mrm_decoder_destroy(d);
        return 1;
    }
    std::vector<double> decoded(3 * mi.vertex_count);
    mrm_decoder_write_positions_f64(d, decoded.data(), decoded.size());
    mrm_decoder_destroy(d);
    // Every point of the input lies between radius 1 and the smallest distance from the centre to
    // a triangle's plane, so every decoded vertex must lie within the bound of that shell.
    double inner = 1;
    for (std::size_t f = 0; f < indices.size(); f += 3) {
        const double* a = &positions[3 * indices[f]];
        const double* b = &positions[3 * indices[f + 1]];
        const double* c = &positions[3 * indices[f + 2]];
        const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]},
                     w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
        inner = std::min(inner,
                         std::fabs(n[0] * a[0] + n[1] * a[1] + n[2] * a[2]) / std::hypot(n[0], n[1], n[2]));
    }
    double worst = 0;
    for (std::size_t v = 0; v < mi.vertex_count; ++v) {
        const double radius = std::hypot(decoded[3 * v], decoded[3 * v + 1], decoded[3 * v + 2]);
        worst = std::max(worst, std::max(radius - 1, inner - radius));
    }
    std::printf("decoded %llu vertices; farthest from the input's shell: %.6g (bound %.6g)\n",
                (unsigned long long)mi.vertex_count, worst, mi.error_bound);
    if (worst > mi.error_bound) {
        std::fprintf(stderr, "encode: a decoded vertex lies beyond the error bound\n");
        return 1;
    }
    std::printf("ok\n");
    return 0;
}
