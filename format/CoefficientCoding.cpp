// Spec §16. The value contexts split each axis by the bit length of the magnitude just coded
// (the previous coefficient's largest component for x, this coefficient's earlier components
// for y and z): a coefficient's components and its neighbours in edge order share a scale,
// and the class lets the unary length codes learn one distribution per scale.
#include "format/CoefficientCoding.h"

#include "format/AdaptiveInteger.h"
#include "format/RangeDecoder.h"
#include "format/RangeEncoder.h"

#include <algorithm>
#include <cstdlib>
#include <string>

namespace mrmesh::format {

namespace {

constexpr int kClasses = 4;

struct SegmentModels {
    AdaptiveInteger gap;
    AdaptiveInteger value[3][kClasses];
};

int magnitudeClass(std::uint64_t magnitude) {
    int n = 0;
    while (n < kClasses - 1 && (magnitude >> n) != 0) ++n;
    return n;
}

std::uint64_t magnitude(std::int64_t v) {
    return v < 0 ? 0 - std::uint64_t(v) : std::uint64_t(v);
}

} // namespace

void encodeSegment(const Segment& segment, std::vector<std::uint8_t>& out) {
    out.clear();
    if (segment.edges.empty()) return;
    SegmentModels models;
    RangeEncoder rc;
    std::uint64_t previous = 0; // largest |q| of the previous coefficient
    for (std::size_t i = 0; i < segment.edges.size(); ++i) {
        models.gap.encodeUnsigned(rc,
                                  i == 0 ? segment.edges[0] : segment.edges[i] - segment.edges[i - 1] - 1);
        std::uint64_t soFar = 0;
        for (int a = 0; a < 3; ++a) {
            const std::int64_t q = segment.values[i][a];
            models.value[a][magnitudeClass(a == 0 ? previous : soFar)].encode(rc, q);
            soFar = std::max(soFar, magnitude(q));
        }
        previous = soFar;
    }
    out = rc.finish();
}

namespace {

Status decode(const std::uint8_t* data, std::size_t size, std::uint32_t count, std::uint64_t edgeCount,
              Segment& out) {
    out.edges.clear();
    out.values.clear();
    if (count == 0) {
        if (size != 0) return Status::failure(StatusCode::Invalid, "bytes in a segment of no coefficients");
        return Status::success();
    }
    RangeDecoder rc(data, size);
    if (!rc.valid())
        return Status::failure(StatusCode::Invalid, "the coefficient code starts with FF FF FF FF");
    // Memory grows with what has been decoded, not with the count the table claims: each
    // coefficient takes at least four adaptive bits, so the overrun check below stops a short
    // hostile string after a number of coefficients linear in its length.
    const std::size_t initial = std::min<std::size_t>(count, 4096);
    out.edges.reserve(initial);
    out.values.reserve(initial);
    SegmentModels models;
    std::uint64_t previous = 0, edge = 0;
    for (std::uint32_t i = 0; i < count; ++i) {
        std::uint64_t gap;
        if (!models.gap.decodeUnsigned(rc, gap))
            return Status::failure(StatusCode::Invalid, "an edge gap longer than the code allows");
        // Both terms are below 2^40, so the sum cannot wrap.
        edge = i == 0 ? gap : edge + 1 + gap;
        if (edge >= edgeCount)
            return Status::failure(StatusCode::Invalid,
                                   "coefficient " + std::to_string(i) + "'s edge " + std::to_string(edge) +
                                       " is not below E_j = " + std::to_string(edgeCount));
        out.edges.push_back(std::uint32_t(edge)); // the caller keeps E_j within 32 bits
        QuantizedVec value{};
        std::uint64_t soFar = 0;
        for (int a = 0; a < 3; ++a) {
            std::int64_t q;
            if (!models.value[a][magnitudeClass(a == 0 ? previous : soFar)].decode(rc, q))
                return Status::failure(StatusCode::Invalid, "a coefficient longer than the code allows");
            if (q < INT32_MIN || q > INT32_MAX)
                return Status::failure(StatusCode::Invalid,
                                       "coefficient " + std::to_string(i) + " has a component outside int32");
            value[a] = std::int32_t(q);
            soFar = std::max(soFar, magnitude(q));
        }
        out.values.push_back(value);
        previous = soFar;
        if (rc.overrun()) return Status::failure(StatusCode::Invalid, "the coefficient code is cut short");
    }
    if (!rc.consumedExactly())
        return Status::failure(StatusCode::Invalid, rc.overrun() ? "the coefficient code is cut short"
                                                                 : "bytes follow the last coefficient");
    return Status::success();
}

} // namespace

Status decodeSegment(const std::uint8_t* data, std::size_t size, std::uint32_t count, std::uint64_t edgeCount,
                     Segment& out) {
    return catchingExceptions("decoding a segment",
                              [&] { return decode(data, size, count, edgeCount, out); });
}

} // namespace mrmesh::format
