// Topological invariants of a triangle mesh: components, boundary loops, Euler
// characteristic, genus, manifoldness and orientability. Computed from undirected edges
// alone, so it also describes meshes that HalfedgeMesh refuses (`mrmesh check` reports
// what it finds either way).
#pragma once

#include "mesh/TriangleMesh.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace mrmesh {

struct ComponentTopology {
    std::uint64_t vertices = 0, edges = 0, faces = 0;
    std::uint64_t boundaryLoops = 0;
    std::int64_t eulerCharacteristic = 0; // V - E + F
    bool orientable = true;
    // (2 - chi - loops) / 2 for a manifold orientable component; empty otherwise.
    std::optional<std::int64_t> genus;
};

struct MeshTopology {
    std::vector<ComponentTopology> components; // ordered by lowest face id
    std::uint64_t referencedVertices = 0, edges = 0, faces = 0;
    std::uint64_t boundaryLoops = 0;
    std::uint64_t nonManifoldEdges = 0;    // undirected edges with more than two faces
    std::uint64_t nonManifoldVertices = 0; // vertices whose faces form more than one fan
    std::uint64_t misorientedEdges = 0;    // interior edges used twice in the same direction
    std::int64_t eulerCharacteristic = 0;
    bool orientable = true;
    bool manifold() const { return nonManifoldEdges == 0 && nonManifoldVertices == 0; }
    // Sum over components when every component has one.
    std::optional<std::int64_t> genus;
};

// Faces with a repeated index are ignored (they have no edges of their own); cleaning
// removes them first. Boundary loops are the connected pieces of the boundary-edge graph,
// which is exact for vertex-manifold meshes.
MeshTopology analyzeTopology(const TriangleMesh& mesh);

} // namespace mrmesh
