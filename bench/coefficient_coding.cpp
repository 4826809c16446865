// Design experiment for format v2 (issue 14, spec/DESIGN-v2.md): how many bytes the
// coefficients of an existing v1 file would take under the candidate v2 codings, all with
// the range coder of format/RangeEncoder.h, against what v1's SEGM chunks (varint gaps and
// zigzag xyz under zstd) take. The quantized values are those of the file; nothing is
// re-encoded from a mesh, so every scheme codes the same information (the "frame" scheme
// re-quantizes the same vectors in a local frame with the same step, which moves each by
// at most √3/2 step: close, not bit-exact, which is why this is an experiment and not a coder).
//
// Schemes (per level j, every edge of K^j visited in index order):
//   gaps+xyz   v1 for reference: SEGM payload and chunk bytes as written.
//   sig+xyz    a significance bit per edge (context: level, whether its parent was significant),
//              then each of x, y, z as an adaptive Exp-Golomb magnitude and a bypass sign.
//   sig+frame  the same with the vector in the edge's local frame (normal of K^j's surface at
//              the edge, the edge direction, their cross product), contexts per component.
//   tangent_steps  the K0 frame with the tangential components at 1, 2, 4, 8 times the step:
//              bytes, and how far the decoded vertices move (in all, and along the normals).
// Usage: coefficient-coding FILE.mrm...; prints one JSON object per file.
//        coefficient-coding --base-seed OUT FILE.mrm: a fuzz seed of FILE's base complex.
#include "codec/decode/SubdivisionHierarchy.h"
#include "codec/decode/Synthesis.h"
#include "format/AdaptiveBit.h"
#include "format/BaseComplexCoding.h"
#include "format/ChunkLayout.h"
#include "format/MrmReader.h"
#include "format/RangeEncoder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

using namespace mrmesh;

namespace {

using Vec3 = decode::Vec3d;

Vec3 sub(const Vec3& a, const Vec3& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec3 normalized(const Vec3& a) {
    const double n = std::sqrt(dot(a, a));
    return n > 0 ? Vec3{a[0] / n, a[1] / n, a[2] / n} : Vec3{0, 0, 0};
}

// Adaptive Exp-Golomb of |v| (bit length in unary with a context per position, then the bits
// below the leading one in bypass) and a bypass sign.
// Ideal code lengths (bits) by category, for the breakdown: what the models paid.
struct Ledger {
    double significance = 0, magnitude[3] = {}, sign[3] = {};
};

double cost(const format::AdaptiveBit& m, int bit) {
    const double p0 = m.zeroProbability / 65536.0;
    return -std::log2(bit ? 1 - p0 : p0);
}

struct IntegerCoder {
    format::AdaptiveBit lengthBits[24];
    void code(format::RangeEncoder& rc, std::int64_t v, double& magnitude, double& sign) {
        const std::uint64_t m = std::uint64_t(v < 0 ? -v : v);
        int length = 0;
        while ((m >> length) != 0) ++length;
        for (int i = 0; i < length; ++i) {
            magnitude += cost(lengthBits[std::min(i, 23)], 1);
            rc.bit(lengthBits[std::min(i, 23)], 1);
        }
        if (length < 24) magnitude += cost(lengthBits[length], 0), rc.bit(lengthBits[length], 0);
        for (int i = length - 2; i >= 0; --i) rc.bypass(int((m >> i) & 1)), magnitude += 1;
        if (m != 0) rc.bypass(v < 0), sign += 1;
    }
};

struct LevelModels {
    format::AdaptiveBit significance[3]; // parent: none, insignificant, significant
    IntegerCoder component[3];
};

std::size_t codeScheme(const decode::SubdivisionHierarchy& h,
                       const std::vector<std::map<std::uint32_t, Vec3>>& byLevel,
                       const std::vector<std::vector<Vec3>>& framesPerLevel, bool inFrame, double step,
                       Ledger& ledger, double tangentialFactor = 1,
                       std::vector<std::vector<Vec3>>* reconstructed = nullptr) {
    format::RangeEncoder rc;
    std::vector<LevelModels> models(std::min<std::size_t>(byLevel.size(), 4) + 1);
    std::vector<std::uint8_t> parentSignificant, significant;
    for (std::size_t j = 0; j < byLevel.size(); ++j) {
        const decode::HierarchyLevel& level = h.levels[j];
        LevelModels& m = models[std::min<std::size_t>(j, 4)];
        significant.assign(level.edgeCount(), 0);
        const std::uint32_t parentEdges = j == 0 ? 0 : h.levels[j - 1].edgeCount();
        for (std::uint32_t e = 0; e < level.edgeCount(); ++e) {
            int context = 0;
            if (j > 0) {
                if (e < 2 * parentEdges) {
                    context = 1 + parentSignificant[e / 2];
                } else { // inner edge of face t of K^{j-1}: significant if a side was
                    const std::uint32_t t = (e - 2 * parentEdges) / 3;
                    bool any = false;
                    for (int k = 0; k < 3; ++k)
                        any = any || parentSignificant[h.levels[j - 1].faceSides[3 * t + k] >> 1];
                    context = 1 + any;
                }
            }
            const auto it = byLevel[j].find(e);
            const bool sig = it != byLevel[j].end();
            ledger.significance += cost(m.significance[context], sig);
            rc.bit(m.significance[context], sig);
            significant[e] = sig;
            if (!sig) continue;
            Vec3 v = it->second;
            if (inFrame) {
                const Vec3* f = &framesPerLevel[j][3 * std::size_t(e)];
                const Vec3 w = {v[0] * step, v[1] * step, v[2] * step};
                const double t = tangentialFactor * step;
                v = {std::round(dot(w, f[0]) / step), std::round(dot(w, f[1]) / t),
                     std::round(dot(w, f[2]) / t)};
                if (reconstructed)
                    for (int k = 0; k < 3; ++k)
                        (*reconstructed)[j][e][k] =
                            v[0] * step * f[0][k] + v[1] * t * f[1][k] + v[2] * t * f[2][k];
            }
            for (int c = 0; c < 3; ++c)
                m.component[c].code(rc, std::int64_t(v[c]), ledger.magnitude[c], ledger.sign[c]);
        }
        parentSignificant.swap(significant);
    }
    return rc.finish().size();
}

// Positions of the finest level from K0's and one dense coefficient array per level.
std::vector<Vec3> synthesizeAll(const decode::SubdivisionHierarchy& h, format::Wavelet wavelet,
                                std::vector<Vec3> c, const std::vector<std::vector<Vec3>>& w) {
    for (int j = 0; j < int(w.size()); ++j) decode::synthesizeLevel(h, j, wavelet, w[j], c);
    return c;
}

} // namespace

int main(int argc, char** argv) {
    // --base-seed OUT FILE.mrm: writes FILE's base complex as a seed of fuzz/fuzz_base_complex.cpp
    // (counts as two u16, then the §R.3 code), for scripts/fuzz-corpus.sh.
    if (argc == 4 && std::string(argv[1]) == "--base-seed") {
        std::ifstream in(argv[3], std::ios::binary);
        std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
        format::MrmFile f;
        std::vector<std::uint8_t> code;
        format::BaseComplexOrder order;
        if (!format::readMrm(bytes.data(), bytes.size(), f).ok() || f.base.positions.size() > 4095 ||
            f.base.faces.size() > 8192 || !format::encodeBaseComplex(f.base, code, order).ok())
            return 1;
        const std::uint32_t m = std::uint32_t(f.base.positions.size()) - 3,
                            r = std::uint32_t(f.base.faces.size()) - 1;
        std::ofstream out(argv[2], std::ios::binary);
        const std::uint8_t counts[4] = {std::uint8_t(m), std::uint8_t(m >> 8), std::uint8_t(r),
                                        std::uint8_t(r >> 8)};
        out.write(reinterpret_cast<const char*>(counts), 4);
        out.write(reinterpret_cast<const char*>(code.data()), std::streamsize(code.size()));
        return out ? 0 : 1;
    }
    for (int a = 1; a < argc; ++a) {
        std::ifstream in(argv[a], std::ios::binary);
        std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
        format::MrmFile f;
        if (!format::readMrm(bytes.data(), bytes.size(), f).ok()) {
            std::fprintf(stderr, "%s: not a readable .mrm file\n", argv[a]);
            return 1;
        }
        const int J = f.header.levels;
        decode::SubdivisionHierarchy h;
        std::vector<decode::Face> faces(f.base.faces.begin(), f.base.faces.end());
        if (!decode::buildSubdivisionHierarchy(faces, f.header.baseVertexCount, J, 1ull << 30, h).ok())
            return 1;
        std::size_t segmBytes = 0, segmChunks = 0, baseChunkBytes = 0;
        for (const auto& c : f.chunks)
            if (c.type == "BASE") baseChunkBytes = c.bytes;
        std::vector<std::uint8_t> baseCode;
        format::BaseComplexOrder baseOrder;
        if (!format::encodeBaseComplex(f.base, baseCode, baseOrder).ok()) return 1;
        for (const auto& c : f.chunks)
            if (c.type == "SEGM") segmBytes += c.bytes, ++segmChunks;
        std::vector<std::map<std::uint32_t, Vec3>> byLevel(J);
        std::size_t count = 0;
        double normalShare = 0, total = 0;
        for (const auto& s : f.segments)
            for (std::size_t i = 0; i < s.edges.size(); ++i, ++count)
                byLevel[s.level][s.edges[i]] = {double(s.values[i][0]), double(s.values[i][1]),
                                                double(s.values[i][2])};
        // Positions of every level with all coefficients, for the local frames.
        std::vector<Vec3> c(f.header.baseVertexCount);
        for (std::size_t v = 0; v < c.size(); ++v)
            for (int k = 0; k < 3; ++k)
                c[v][k] = f.header.origin[k] + f.header.baseStep * double(f.base.positions[v][k]);
        std::vector<std::vector<Vec3>> frames(J), baseFrames(J);
        // The base-derived frame: vertex normals of K0 (area-weighted) and the flat base
        // surface, both carried to every level by midpoints, so that the frame of an edge is
        // fixed once BASE is read and no refinement can change it.
        std::vector<Vec3> flat = c, normals(c.size(), Vec3{0, 0, 0});
        for (const decode::Face& t : h.levels[0].faces) {
            const Vec3 fn = cross(sub(c[t[1]], c[t[0]]), sub(c[t[2]], c[t[0]]));
            for (std::uint32_t v : t)
                for (int k = 0; k < 3; ++k) normals[v][k] += fn[k];
        }
        for (int j = 0; j < J; ++j) {
            const decode::HierarchyLevel& level = h.levels[j];
            frames[j].resize(3 * std::size_t(level.edgeCount()));
            baseFrames[j].resize(3 * std::size_t(level.edgeCount()));
            const std::size_t vertices = flat.size();
            for (std::uint32_t e = 0; e < level.edgeCount(); ++e) {
                const auto [a, b] = level.edges[e];
                const Vec3 n = normalized({normals[a][0] + normals[b][0], normals[a][1] + normals[b][1],
                                           normals[a][2] + normals[b][2]});
                Vec3 d = sub(flat[b], flat[a]);
                const double along = dot(d, n);
                for (int k = 0; k < 3; ++k) d[k] -= along * n[k];
                d = normalized(d);
                baseFrames[j][3 * e] = n, baseFrames[j][3 * e + 1] = d,
                                  baseFrames[j][3 * e + 2] = cross(n, d);
            }
            flat.resize(vertices + level.edgeCount());
            normals.resize(vertices + level.edgeCount());
            for (std::uint32_t e = 0; e < level.edgeCount(); ++e) {
                const auto [a, b] = level.edges[e];
                for (int k = 0; k < 3; ++k) {
                    flat[vertices + e][k] = 0.5 * (flat[a][k] + flat[b][k]);
                    normals[vertices + e][k] = normals[a][k] + normals[b][k];
                }
                normals[vertices + e] = normalized(normals[vertices + e]);
            }
            for (std::uint32_t e = 0; e < level.edgeCount(); ++e) {
                Vec3 n{0, 0, 0};
                for (std::uint32_t side : level.edgeSides[e]) {
                    if (side == decode::kNone) continue;
                    const decode::Face& t = level.faces[side / 3];
                    const Vec3 fn = cross(sub(c[t[1]], c[t[0]]), sub(c[t[2]], c[t[0]]));
                    for (int k = 0; k < 3; ++k) n[k] += fn[k];
                }
                n = normalized(n);
                Vec3 d = sub(c[level.edges[e][1]], c[level.edges[e][0]]);
                const double along = dot(d, n);
                for (int k = 0; k < 3; ++k) d[k] -= along * n[k];
                d = normalized(d);
                frames[j][3 * e] = n, frames[j][3 * e + 1] = d, frames[j][3 * e + 2] = cross(n, d);
            }
            std::vector<Vec3> w(level.edgeCount(), Vec3{0, 0, 0});
            for (const auto& [e, q] : byLevel[j]) {
                w[e] = {q[0] * f.header.levelStep[j], q[1] * f.header.levelStep[j],
                        q[2] * f.header.levelStep[j]};
                const Vec3* fr = &frames[j][3 * std::size_t(e)];
                normalShare += dot(w[e], fr[0]) * dot(w[e], fr[0]);
                total += dot(w[e], w[e]);
            }
            decode::synthesizeLevel(h, j, f.header.wavelet, w, c);
        }
        const double step = J > 0 ? f.header.levelStep[0] : 1;
        Ledger xyzLedger, frameLedger;
        const std::size_t xyz = codeScheme(h, byLevel, frames, false, step, xyzLedger);
        const std::size_t framed = codeScheme(h, byLevel, frames, true, step, frameLedger);
        const Ledger& l = frameLedger;
        Ledger baseLedger;
        const std::size_t baseFramed = codeScheme(h, byLevel, baseFrames, true, step, baseLedger);
        // Tangential components at a coarser step, in the frame from K0: bytes, and what the
        // decoded surface moves against the file's own decode, at its vertices (what the stored
        // bound charges) and along the vertex normals (what the surface moves, to first order).
        std::vector<std::vector<Vec3>> original(J);
        for (int j = 0; j < J; ++j) {
            original[j].assign(h.levels[j].edgeCount(), Vec3{0, 0, 0});
            for (const auto& [e, q] : byLevel[j])
                for (int k = 0; k < 3; ++k) original[j][e][k] = q[k] * f.header.levelStep[j];
        }
        std::vector<Vec3> base0(f.header.baseVertexCount);
        for (std::size_t v = 0; v < base0.size(); ++v)
            for (int k = 0; k < 3; ++k)
                base0[v][k] = f.header.origin[k] + f.header.baseStep * double(f.base.positions[v][k]);
        const std::vector<Vec3> reference = synthesizeAll(h, f.header.wavelet, base0, original);
        std::vector<Vec3> vertexNormals(reference.size(), Vec3{0, 0, 0});
        for (const decode::Face& t : h.levels[J].faces) {
            const Vec3 fn =
                cross(sub(reference[t[1]], reference[t[0]]), sub(reference[t[2]], reference[t[0]]));
            for (std::uint32_t v : t)
                for (int k = 0; k < 3; ++k) vertexNormals[v][k] += fn[k];
        }
        for (Vec3& n : vertexNormals) n = normalized(n);
        std::string tangentSteps;
        for (double factor : {1.0, 2.0, 4.0, 8.0}) {
            std::vector<std::vector<Vec3>> w = original;
            Ledger unused;
            const std::size_t bytesAt = codeScheme(h, byLevel, baseFrames, true, step, unused, factor, &w);
            const std::vector<Vec3> moved = synthesizeAll(h, f.header.wavelet, base0, w);
            double vertexError = 0, normalError = 0;
            for (std::size_t v = 0; v < moved.size(); ++v) {
                const Vec3 d = sub(moved[v], reference[v]);
                vertexError = std::max(vertexError, std::sqrt(dot(d, d)));
                normalError = std::max(normalError, std::abs(dot(d, vertexNormals[v])));
            }
            char item[160];
            std::snprintf(
                item, sizeof item,
                "%s{\"factor\": %g, \"bytes\": %zu, \"vertex_error\": %.4g, \"normal_error\": %.4g}",
                tangentSteps.empty() ? "" : ", ", factor, bytesAt, vertexError, normalError);
            tangentSteps += item;
        }
        const double lastBound = f.checkpoints.back().errorBound;
        std::printf(
            "{\"file\": \"%s\", \"bytes\": %zu, \"levels\": %d, \"coefficients\": %zu, \"segm_chunks\": %zu, "
            "\"segm_bytes\": %zu, \"sig_xyz_bytes\": %zu, \"sig_frame_bytes\": %zu, "
            "\"sig_base_frame_bytes\": %zu, "
            "\"normal_energy_share\": %.3f, \"base_chunk_bytes\": %zu, \"base_range_coded_bytes\": %zu, "
            "\"base_step_bits\": %.2f, "
            "\"frame_bytes_significance\": %.0f, "
            "\"frame_bytes_normal\": %.0f, \"frame_bytes_tangents\": %.0f, \"frame_bytes_signs\": %.0f, "
            "\"last_bound\": %.4g, \"step\": %.4g, \"tangent_steps\": [%s]}\n",
            argv[a], bytes.size(), J, count, segmChunks, segmBytes, xyz, framed, baseFramed,
            total > 0 ? normalShare / total : 0.0, baseChunkBytes, baseCode.size(),
            std::log2(
                std::max({f.header.boxMax[0] - f.header.boxMin[0], f.header.boxMax[1] - f.header.boxMin[1],
                          f.header.boxMax[2] - f.header.boxMin[2]}) /
                f.header.baseStep),
            l.significance / 8, l.magnitude[0] / 8, (l.magnitude[1] + l.magnitude[2]) / 8,
            (l.sign[0] + l.sign[1] + l.sign[2]) / 8, lastBound, step, tangentSteps.c_str());
    }
    return 0;
}
