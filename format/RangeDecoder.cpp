#include "format/RangeDecoder.h"

namespace mrmesh::format {

RangeDecoder::RangeDecoder(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {
    for (int i = 0; i < 4; ++i) code_ = (code_ << 8) | next();
    valid_ = code_ < range_;
}

} // namespace mrmesh::format
