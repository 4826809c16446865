// Consistent orientation (step 9 of cleanMesh). Components are the classes of faces joined
// across edges with exactly two faces; each is walked breadth-first from its lowest face,
// deciding for every face whether it must be flipped so that each shared edge is run once
// in each direction. Of the two consistent orientations the one that flips fewer faces is
// applied (ties keep the lowest face as it is), so an already consistent mesh is untouched.
// A component where the walk meets a contradiction is non-orientable: it is left as it was.
// A closed consistent component whose signed volume is negative is then reversed as a
// whole, when asked; those reversals are counted separately from the agreement flips.
#pragma once

#include "mesh/EdgeIncidence.h"
#include "mesh/TriangleMesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mrmesh {

struct Orientation {
    std::uint64_t components = 0;
    std::uint64_t flippedFaces = 0;       // flipped to agree with their component
    std::uint64_t invertedComponents = 0; // closed components reversed to face outward
    bool orientable = true;
    std::string firstProblem; // names the first non-orientable component, "" if none
};

// `edges` must describe mesh.triangles (faces are flipped in place, each once its component
// is done, so the incidence stays valid for the components still to come).
// `inputId` names vertices in the message as the input mesh numbered them.
Orientation orientFaces(TriangleMesh& mesh, const EdgeIncidence& edges, const std::vector<VertexId>& inputId,
                        bool outward);

} // namespace mrmesh
