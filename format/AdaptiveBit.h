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

struct AdaptiveBit {
    static constexpr int kProbabilityBits = 16;
    static constexpr int kMaxShift = 6;

    std::uint16_t zeroProbability = 1u << (kProbabilityBits - 1); // in units of 2^-16
    std::uint8_t seen = 0;                                        // bits coded, saturating

    // Stays within [63, 65473] for any bit sequence (the shift is ≥ 1 and each step moves at
    // most half the distance to 0 or 2^16), so neither coding interval is ever empty.
    void update(int bit) {
        const int shift = shiftFor(seen);
        if (bit)
            zeroProbability = std::uint16_t(zeroProbability - (zeroProbability >> shift));
        else
            zeroProbability =
                std::uint16_t(zeroProbability + (((1u << kProbabilityBits) - zeroProbability) >> shift));
        if (seen < 255) ++seen;
    }

    static constexpr int shiftFor(std::uint8_t n) {
        int shift = 1;
        for (unsigned m = unsigned(n) + 1; m > 1 && shift < kMaxShift; m >>= 1) ++shift;
        return shift;
    }
};

} // namespace mrmesh::format
