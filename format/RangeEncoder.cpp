#include "format/RangeEncoder.h"

namespace mrmesh::format {

void RangeEncoder::shiftLow() {
    const std::uint64_t top = low_ >> 24; // the byte leaving low_, plus the carry at bit 8
    if (top != 0xFF) {
        const std::uint8_t carry = std::uint8_t(top >> 8);
        // Before the first byte there is nothing for a carry to reach: the coded value is a
        // fraction below 1, so the carry of the first byte is always 0.
        if (holding_) out_.push_back(std::uint8_t(held_ + carry));
        for (; pendingFF_ > 0; --pendingFF_) out_.push_back(std::uint8_t(0xFF + carry));
        held_ = std::uint8_t(top);
        holding_ = true;
    } else {
        ++pendingFF_;
    }
    low_ = (low_ & 0x00FFFFFFu) << 8;
}

std::vector<std::uint8_t> RangeEncoder::finish() {
    // The point of [low, low + range) with the most trailing zero bits, byte-aligned: k bytes of
    // it are significant, k = 0 (the value 0 or 2^32) up to 4 (low itself).
    int k = 0;
    std::uint64_t value = low_;
    for (; k <= 4; ++k) {
        const std::uint64_t unit = 1ull << (32 - 8 * k);
        value = (low_ + unit - 1) & ~(unit - 1);
        if (value < low_ + range_) break;
    }
    low_ = value;
    // k + 1 shifts move the k significant bytes and the first zero one through held_, which
    // releases everything before that zero.
    for (int i = 0; i <= k; ++i) shiftLow();
    // The decoder reads 4 + shifts_ bytes; it may read at most four of them past the end.
    while (out_.size() > shifts_ && out_.back() == 0) out_.pop_back();
    return std::move(out_);
}

} // namespace mrmesh::format
