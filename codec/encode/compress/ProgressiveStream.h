// Progressive order and checkpoints (spec/FORMAT.md §6, §7, §12): the kept coefficients go
// coarse to fine, by decreasing magnitude within a level, cut into segments; every segment
// end is a checkpoint whose bound is measured on what a decoder computes from the prefix.
#pragma once

#include "codec/encode/compress/LinfCompression.h"
#include "format/MrmFile.h"

#include <string>
#include <vector>

namespace mrmesh {

struct ProgressiveOptions {
    int segmentsPerLevel = 4;           // at most, for levels with many coefficients
    std::uint32_t minSegmentSize = 256; // coefficients; smaller levels stay one segment
    format::Wavelet wavelet = format::Wavelet::Lifted;
};

struct StreamDescription { // what HEAD says besides the codec's own numbers
    std::array<double, 3> boxMin{}, boxMax{};
    double epsilon1 = 0; // achieved remesh error
    double epsilon2 = 0; // requested
    std::string name;
};

// h built to J, `positions` M^J; the checkpoints' endOffset and coefficient counts are
// filled by the writer.
format::MrmFile buildProgressiveFile(const decode::SubdivisionHierarchy& h,
                                     const std::vector<decode::Vec3d>& positions, const LinfCompression& c,
                                     const StreamDescription& description, const ProgressiveOptions& options);

// τ of spec §12: rounding of output positions to binary32.
double binary32Margin(const std::array<double, 3>& boxMin, const std::array<double, 3>& boxMax);

} // namespace mrmesh
