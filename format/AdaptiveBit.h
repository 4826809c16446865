// One adaptive binary context of the range coder (spec/FORMAT.md §14.1): the
// probability that the next bit is 0, learnt from the bits coded with it. Shared by
// RangeDecoder and RangeEncoder so that both sides adapt identically by construction.
//
// The adaptation rate starts fast and slows to 1/64: after n bits the step is 2^-(1+⌊log2(n+1)⌋),
// close to the Krichevsky–Trofimov estimate while n is small. Files are small (a base complex
// of a few hundred faces, a level of a few hundred coefficients), so a context must be useful
// after a handful of bits; a fixed slow rate would waste most of a short stream learning.
#pragma once

#include <cstdint>

namespace mrmesh::format {

namespace detail {
// AdaptiveBit::shiftFor(n) for n < 31 (from 31 on it is the maximum, 6): a table spares its
// loop on every coded bit. Built from the same rule, so the two cannot differ.
constexpr int adaptationShift(unsigned n) {
    int shift = 1;
    for (unsigned m = n + 1; m > 1 && shift < 6; m >>= 1) ++shift;
    return shift;
}
inline constexpr int kShiftTableSize = 31;
struct ShiftTable {
    std::uint8_t shift[kShiftTableSize] = {};
    constexpr ShiftTable() {
        for (int n = 0; n < kShiftTableSize; ++n) shift[n] = std::uint8_t(adaptationShift(unsigned(n)));
    }
};
inline constexpr ShiftTable kShifts{};
} // namespace detail

struct AdaptiveBit {
    static constexpr int kProbabilityBits = 16;
    static constexpr int kMaxShift = 6;

    std::uint16_t zeroProbability = 1u << (kProbabilityBits - 1); // in units of 2^-16
    std::uint8_t seen = 0;                                        // bits coded, saturating

    // Stays within [63, 65473] for any bit sequence (the shift is ≥ 1 and each step moves at
    // most half the distance to 0 or 2^16), so neither coding interval is ever empty.
    void update(int bit) {
        const int shift = seen < detail::kShiftTableSize ? detail::kShifts.shift[seen] : kMaxShift;
        if (bit)
            zeroProbability = std::uint16_t(zeroProbability - (zeroProbability >> shift));
        else
            zeroProbability =
                std::uint16_t(zeroProbability + (((1u << kProbabilityBits) - zeroProbability) >> shift));
        if (seen < 255) ++seen;
    }

    static constexpr int shiftFor(std::uint8_t n) { return detail::adaptationShift(n); }
    static_assert(detail::adaptationShift(30) == kMaxShift - 1 && detail::adaptationShift(31) == kMaxShift);
};

} // namespace mrmesh::format
