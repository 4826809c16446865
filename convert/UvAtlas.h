// `--uv param`: TEXCOORD_0 from the parametrization. Eck et al. §3 parametrize the surface
// over the base complex K⁰, one triangle per base face, and every decoded vertex is a dyadic
// point of a base face (codec/decode/ChartCoordinates.h). So one chart per base face serves
// every level of detail at once: a texture baked on the atlas maps onto each LOD, and a
// coarser LOD only interpolates the same charts more coarsely.
//
// Each chart is its base face laid out in the plane with its true edge lengths (longest side
// along u), so texels are as uniform as the base complex, and the distortion left is the
// parametrization's own. Charts are packed by height into shelves (bounding boxes, next fit)
// with a gutter between them and to the border, at the largest common scale that fits in
// [0, 1]², found by bisection. Bounding boxes waste about half the atlas; a texture baker
// needs non-overlap and gutters more than density, and both are guaranteed.
#pragma once

#include "convert/GltfWriter.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace mrmesh {

struct UvAtlasOptions {
    // Gap between charts and to the atlas border, in UV units: 4 texels of a 1024² texture,
    // so bilinear filtering and mipmaps down to 256² never mix two charts. With many charts
    // the gutters would fill the atlas: then it is halved, down to gutter / 16 (4 texels of
    // 16384²), while the charts cover less than a quarter of the square, and further only if
    // they would not fit at all. UvAtlas::gutter says what was used.
    double gutter = 4.0 / 1024;
    // A chart is at least this high against its longest side, so that a sliver base face
    // still gets texels; such a chart is then not similar to its face.
    double minimumAspect = 0.05;
};

struct UvAtlas {
    // Per base face: the UV of its corners 0, 1, 2, counter-clockwise (positive area).
    std::vector<std::array<std::array<double, 2>, 3>> corners;
    double gutter = 0;   // the gutter used
    double coverage = 0; // total chart area / atlas area
};

// positions: K⁰'s vertices; faces: K⁰'s faces (indices below positions.size()).
UvAtlas packBaseFaceAtlas(std::span<const std::array<double, 3>> positions,
                          std::span<const std::array<std::uint32_t, 3>> faces,
                          const UvAtlasOptions& options = {});

// Gives a decoded level TEXCOORD_0 from the atlas. A vertex on a seam between charts is
// split into one vertex per chart (same position and normal), so the triangles keep their
// shape and order. baseFaces: per triangle, its base face; barycentric: 6 per triangle, the
// (b1, b2) of each corner in that face (LodDecoder::writeCharts).
void applyUvAtlas(GltfLevel& level, std::span<const std::uint32_t> baseFaces,
                  std::span<const double> barycentric, const UvAtlas& atlas);

} // namespace mrmesh
