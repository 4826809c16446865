// The binary range encoder matching RangeDecoder (spec/FORMAT.md §14). Carries are
// propagated through a held byte and a run of pending 0xFF bytes, and finish() writes only
// as many bytes as the decoder needs to land in the final interval: it picks the point of the
// interval with the most trailing zero bytes and drops them, since the decoder reads zeros
// past the end, but never more than the four the decoder may read past the end (§R). An
// empty symbol sequence is zero bytes.
#pragma once

#include "format/AdaptiveBit.h"

#include <cstdint>
#include <vector>

namespace mrmesh::format {

class RangeEncoder {
  public:
    void bit(AdaptiveBit& model, int b) {
        split((range_ >> AdaptiveBit::kProbabilityBits) * model.zeroProbability, b);
        model.update(b);
    }
    void bypass(int b) { split((range_ >> AdaptiveBit::kProbabilityBits) << 15, b); }
    void bypassBits(std::uint32_t v, int n) {
        for (int i = n - 1; i >= 0; --i) bypass(int((v >> i) & 1u));
    }

    // The coded bytes; the encoder is spent afterwards.
    std::vector<std::uint8_t> finish();

  private:
    void split(std::uint32_t bound, int b) {
        if (b) {
            low_ += bound;
            range_ -= bound;
        } else {
            range_ = bound;
        }
        normalize();
    }
    void normalize() {
        while (range_ < (1u << 24)) {
            range_ <<= 8;
            ++shifts_;
            shiftLow();
        }
    }
    void shiftLow();

    std::uint64_t low_ = 0; // 32 bits and a carry
    std::uint32_t range_ = 0xFFFFFFFFu;
    std::uint8_t held_ = 0;       // the last byte out of low_, not yet final (a carry may reach it)
    bool holding_ = false;        // false until the first byte leaves low_
    std::uint64_t pendingFF_ = 0; // 0xFF bytes after held_, which a carry would turn into 0x00
    std::uint64_t shifts_ = 0;    // normalization shifts: the decoder reads 4 + shifts_ bytes in all
    std::vector<std::uint8_t> out_;
};

} // namespace mrmesh::format
