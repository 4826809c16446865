// The correspondence follows the §9 numbering down the levels without any search: a face of
// K^{j+1} is a child of a face of K^j, and a rotation of the parent's corners rotates its
// corner children the same way (new child k ↔ old child (k + rotation) mod 3, middle ↔
// middle, all with the parent's rotation), so every face of every level has one old face and
// one rotation, and the sides of the two give the edge map, hence the new vertices' map.
#include "codec/encode/compress/CodedBaseOrder.h"

#include "format/BaseComplexCoding.h"
#include "mesh/Error.h"

#include <cstdint>

namespace mrmesh {

RenumberedRemesh renumberToCodedBaseOrder(const decode::SubdivisionHierarchy& h,
                                          const std::vector<decode::Vec3d>& positions) {
    const decode::HierarchyLevel& base = h.levels[0];
    const std::uint32_t m = base.vertexCount;
    format::BaseComplexChunk connectivity;
    connectivity.faces.assign(base.faces.begin(), base.faces.end());
    connectivity.positions.assign(m, format::QuantizedVec{0, 0, 0}); // the order ignores them
    std::vector<std::uint8_t> code;
    format::BaseComplexOrder order;
    if (format::Status s = format::encodeBaseComplex(connectivity, code, order); !s.ok())
        throwMeshError("cannot order the base complex: " + s.message);

    std::vector<std::uint32_t> newOfOld(m);
    for (std::uint32_t i = 0; i < m; ++i) newOfOld[order.inputVertex[i]] = i;
    std::vector<decode::Face> faces(base.faces.size());
    for (std::size_t t = 0; t < faces.size(); ++t) {
        const decode::Face& f = base.faces[order.inputFace[t]];
        for (int k = 0; k < 3; ++k) faces[t][k] = newOfOld[f[(k + order.rotation[t]) % 3]];
    }
    RenumberedRemesh out;
    const int J = h.finestLevel();
    if (format::Status s = decode::buildSubdivisionHierarchy(faces, m, J, ~0ull, out.hierarchy); !s.ok())
        throwMeshError("cannot rebuild the hierarchy in the base complex's coded order: " + s.message);

    std::vector<std::uint32_t> oldOfNew(h.vertexCount());
    for (std::uint32_t i = 0; i < m; ++i) oldOfNew[i] = order.inputVertex[i];
    std::vector<std::uint32_t> oldFace(order.inputFace.begin(), order.inputFace.end()), nextFace;
    std::vector<std::uint8_t> rotation(order.rotation.begin(), order.rotation.end()), nextRotation;
    for (int j = 0; j < J; ++j) {
        const decode::HierarchyLevel &was = h.levels[j], &is = out.hierarchy.levels[j];
        for (std::size_t t = 0; t < oldFace.size(); ++t)
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t e = is.faceSides[3 * t + k] >> 1;
                const std::uint32_t old =
                    was.faceSides[3 * std::size_t(oldFace[t]) + (k + rotation[t]) % 3] >> 1;
                oldOfNew[is.vertexCount + e] = was.vertexCount + old;
            }
        if (j + 1 == J) break;
        nextFace.resize(4 * oldFace.size());
        nextRotation.resize(4 * oldFace.size());
        for (std::size_t t = 0; t < oldFace.size(); ++t) {
            for (int k = 0; k < 3; ++k)
                nextFace[4 * t + k] = 4 * oldFace[t] + std::uint32_t((k + rotation[t]) % 3);
            nextFace[4 * t + 3] = 4 * oldFace[t] + 3;
            for (int k = 0; k < 4; ++k) nextRotation[4 * t + k] = rotation[t];
        }
        oldFace.swap(nextFace);
        rotation.swap(nextRotation);
    }
    out.positions.resize(oldOfNew.size());
    for (std::size_t v = 0; v < oldOfNew.size(); ++v) out.positions[v] = positions[oldOfNew[v]];
    return out;
}

} // namespace mrmesh
