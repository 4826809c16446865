// The base complex of a disk-shaped sheet (a face of a CAD part between its creases) taken
// from its own corners, instead of from Voronoi tiles (Eck et al. §5.1), whose conditions want
// several tiles along every boundary and so many of them on a thin sheet.
//
// The sheet is mapped harmonically onto a convex polygon (§4): its corners on the circle, each
// side as long in angle as its boundary arc (circleBoundary). The polygon is triangulated and
// the preimages of the diagonals cut into the sheet (§5.2's PathInsertion), so each triangle
// is a region of M', mapped harmonically onto its base face (§6). The triangulation maximises
// the smallest angle of the base triangles in space (dynamic programming over the polygon), so
// that a corner triple in a straight line is avoided where the polygon allows.
//
// A sheet with fewer than three corners gets boundary points added where its boundary is
// longest between them; the glue (CreaseGlue.h) copies them to the other sides of its creases.
#pragma once

#include "codec/encode/remesh/maps/HarmonicMap.h"
#include "codec/encode/remesh/parametrization/Parametrization.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mrmesh {

struct SheetPolygonOptions {
    // More corners than this: the O(n³) triangulation and n − 2 long thin regions are not worth
    // it; the sheet is tiled instead.
    std::uint32_t maxCorners = 256;
    HarmonicMapOptions harmonic;
};

// isCorner per vertex of sheet. The parametrization's first sheet.vertexCount() M' vertices
// are the sheet's. Empty, with `why`, when the sheet is not a disk or a map does not embed.
std::optional<Parametrization> polygonParametrization(const TriangleMesh& sheet,
                                                      const std::vector<std::uint8_t>& isCorner,
                                                      const SheetPolygonOptions& options, std::string& why);

} // namespace mrmesh
