// One segment's coefficients over the range coder (spec/FORMAT.md §16): the gaps between the
// edges that carry a coefficient, then the three quantized components, each an adaptive
// integer whose context is the magnitude class of what came just before. The level and the
// count come from the checkpoint table, so the string holds nothing else.
//
// Gaps rather than a significance bit per edge of K^j: the decoder's work is then linear in
// the coefficients present, not in E_j, which at the fine levels is orders of magnitude more.
//
// decodeSegment is safe for untrusted input: its memory grows with the coefficients decoded,
// which a string cut short stops early, and every edge index is checked before it is stored.
#pragma once

#include "format/MrmFile.h"
#include "format/Status.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mrmesh::format {

// The segment's edges must be strictly increasing; they are not checked against E_j here.
void encodeSegment(const Segment& segment, std::vector<std::uint8_t>& out);

// Fills out.edges and out.values (out.level is left to the caller). Invalid names the rule
// broken: an edge at or past edgeCount, an integer no encoder writes, a string that is cut
// short or has bytes after the last coefficient; LimitExceeded when memory runs out. Never
// throws.
Status decodeSegment(const std::uint8_t* data, std::size_t size, std::uint32_t count, std::uint64_t edgeCount,
                     Segment& out);

} // namespace mrmesh::format
