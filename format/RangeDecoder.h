// The binary range decoder of spec/FORMAT.md §14. Safe for untrusted input: every byte
// string decodes to some bit sequence with bounded work, bytes past the end read as 0, and
// the two ways a string can be invalid (a first word no encoder writes, bytes the decoder
// never reached) are reported by valid() and consumedExactly() rather than by undefined
// behaviour. The hot path is inline: entropy decoding is most of a decoder's time per
// coefficient.
#pragma once

#include "format/AdaptiveBit.h"

#include <cstddef>
#include <cstdint>

namespace mrmesh::format {

class RangeDecoder {
  public:
    RangeDecoder(const std::uint8_t* data, std::size_t size);

    // False when the first four bytes are FF FF FF FF: the code value must lie below the
    // initial range, and every later step keeps it there (§R), so nothing else can break it.
    bool valid() const { return valid_; }

    int bit(AdaptiveBit& model) {
        const int b = split((range_ >> AdaptiveBit::kProbabilityBits) * model.zeroProbability);
        model.update(b);
        return b;
    }

    // A bit of probability one half that teaches no context (signs, low-order bits). It is the
    // adaptive step with the probability fixed at 2^15, so the invariant code < range holds.
    int bypass() { return split((range_ >> AdaptiveBit::kProbabilityBits) << 15); }

    // n ≤ 32 bypass bits, most significant first.
    std::uint32_t bypassBits(int n) {
        std::uint32_t v = 0;
        for (int i = 0; i < n; ++i) v = (v << 1) | std::uint32_t(bypass());
        return v;
    }

    // After the last symbol: every byte of the string was needed, and the decoder read at most
    // the four zeros past its end that an encoder may leave out. Anything else is a string that
    // was cut short or has trailing bytes.
    bool consumedExactly() const { return valid_ && position_ >= size_ && !overrun(); }

    // More than four bytes read past the end: no encoder wrote this string, so a caller decoding a
    // long structure can stop early instead of decoding zeros.
    bool overrun() const { return position_ > std::uint64_t(size_) + 4; }

    std::uint64_t position() const { return position_; } // bytes read, virtual zeros included

  private:
    // The interval splits at `bound`: below it is a 0, above it a 1.
    int split(std::uint32_t bound) {
        int b = 0;
        if (code_ < bound) {
            range_ = bound;
        } else {
            code_ -= bound;
            range_ -= bound;
            b = 1;
        }
        normalize();
        return b;
    }
    void normalize() {
        while (range_ < (1u << 24)) {
            range_ <<= 8;
            code_ = (code_ << 8) | next();
        }
    }
    std::uint32_t next() { return position_ < size_ ? data_[position_++] : (++position_, 0u); }

    const std::uint8_t* data_;
    std::size_t size_;
    std::uint64_t position_ = 0;
    std::uint32_t range_ = 0xFFFFFFFFu;
    std::uint32_t code_ = 0;
    bool valid_ = true;
};

} // namespace mrmesh::format
