// Chord splitting for harmonic maps (Eck et al. §4, the degree >= 3 assumption on boundary vertices).
#include "codec/encode/remesh/maps/BoundaryChords.h"

#include <unordered_map>

namespace mrmesh {

namespace {

std::uint64_t key(VertexId from, VertexId to) {
    return (std::uint64_t(from) << 32) | to;
}

} // namespace

std::vector<ChordSplit> splitBoundaryChords(DiskPatch& patch) {
    const std::vector<std::uint32_t> loop = patch.boundaryIndices();
    // Directed edge -> the face that holds it; kept current while faces are split.
    std::unordered_map<std::uint64_t, FaceId> faceOf;
    faceOf.reserve(patch.triangles.size() * 3);
    for (FaceId f = 0; f < patch.triangles.size(); ++f)
        for (int k = 0; k < 3; ++k) faceOf[key(patch.triangles[f][k], patch.triangles[f][(k + 1) % 3])] = f;

    std::vector<std::pair<VertexId, VertexId>> chords;
    for (const Triangle& t : patch.triangles)
        for (int k = 0; k < 3; ++k) {
            VertexId a = t[k], b = t[(k + 1) % 3];
            // Each interior edge is seen from both faces; keep it once, from the a < b side.
            if (a < b && loop[a] != kInvalidId && loop[b] != kInvalidId && faceOf.count(key(b, a)))
                chords.emplace_back(a, b);
        }

    std::vector<ChordSplit> splits;
    for (auto [a, b] : chords) {
        ChordSplit split;
        split.a = a;
        split.b = b;
        split.midpoint = VertexId(patch.positions.size());
        patch.positions.push_back((patch.positions[a] + patch.positions[b]) * 0.5);
        const VertexId m = split.midpoint;
        // Face (from, to, c) holding from->to becomes (from, m, c), plus (m, to, c) appended.
        auto splitFace = [&](VertexId from, VertexId to, int side) {
            const FaceId f = faceOf.at(key(from, to));
            Triangle& t = patch.triangles[f];
            int k = 0;
            while (t[k] != from) ++k;
            const VertexId c = t[(k + 2) % 3];
            const FaceId g = FaceId(patch.triangles.size());
            faceOf.erase(key(from, to));
            t = {from, m, c};
            patch.triangles.push_back({m, to, c});
            faceOf[key(from, m)] = f;
            faceOf[key(m, c)] = f;
            faceOf[key(c, from)] = f;
            faceOf[key(m, to)] = g;
            faceOf[key(to, c)] = g;
            faceOf[key(c, m)] = g;
            split.replaced[side] = f;
            split.added[side] = g;
        };
        splitFace(a, b, 0);
        splitFace(b, a, 1);
        splits.push_back(split);
    }
    return splits;
}

} // namespace mrmesh
