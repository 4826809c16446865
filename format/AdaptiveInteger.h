// Integers over the range coder (spec/FORMAT.md §14.5): the bit length of |v| in unary, each
// position of the unary code with its own adaptive context, then the bits below the leading
// one in bypass, then a bypass sign. Small values cost a few adaptive bits; the long tail of a
// residual costs what its magnitude must.
#pragma once

#include "format/AdaptiveBit.h"
#include "format/RangeDecoder.h"
#include "format/RangeEncoder.h"

#include <cstdint>

namespace mrmesh::format {

struct AdaptiveInteger {
    // A length above this is invalid: no field coded this way exceeds 2^40 in magnitude.
    static constexpr int kMaxLength = 40;
    static constexpr int kContexts = 16; // unary positions ≥ 15 share the last context
    AdaptiveBit length[kContexts];

    AdaptiveBit& at(int i) { return length[i < kContexts ? i : kContexts - 1]; }

    // |v| < 2^(kMaxLength - 1): callers code bounded fields (int32 positions and their residuals).
    void encode(RangeEncoder& rc, std::int64_t v) {
        const std::uint64_t m = v < 0 ? 0 - std::uint64_t(v) : std::uint64_t(v);
        encodeUnsigned(rc, m);
        if (m != 0) rc.bypass(v < 0);
    }
    void encodeUnsigned(RangeEncoder& rc, std::uint64_t m) {
        int n = 0;
        while (n < 64 && (m >> n) != 0) ++n;
        for (int i = 0; i < n; ++i) rc.bit(at(i), 1);
        rc.bit(at(n), 0);
        for (int i = n - 2; i >= 0; --i) rc.bypass(int((m >> i) & 1u));
    }

    // False when the unary part runs to kMaxLength ones and beyond, which no encoder writes.
    bool decode(RangeDecoder& rc, std::int64_t& v) {
        std::uint64_t m;
        if (!decodeUnsigned(rc, m)) return false;
        v = m != 0 && rc.bypass() ? -std::int64_t(m) : std::int64_t(m);
        return true;
    }
    bool decodeUnsigned(RangeDecoder& rc, std::uint64_t& m) {
        int n = 0;
        while (n < kMaxLength && rc.bit(at(n))) ++n;
        if (n == kMaxLength) return false;
        m = n == 0 ? 0 : 1;
        for (int i = n - 2; i >= 0; --i) m = (m << 1) | std::uint64_t(rc.bypass());
        return true;
    }
};

} // namespace mrmesh::format
