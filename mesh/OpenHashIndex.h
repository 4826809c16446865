// A set of element ids keyed by a property of the element, for the "first element with this
// key" lookups of welding and duplicate removal. Open addressing over a flat array: no
// per-entry allocation, which is what dominates std::unordered_map at millions of entries.
// The table never iterates, so its layout cannot leak into any output order.
#pragma once

#include <bit>
#include <cstdint>
#include <vector>

namespace mrmesh {

class OpenHashIndex {
  public:
    explicit OpenHashIndex(std::size_t capacity)
        : slots_(std::bit_ceil(capacity * 2 + 2), kEmpty), mask_(slots_.size() - 1) {}

    // Returns the id already stored under an equal key, or stores `id` and returns it.
    // `hash` is the key's hash; `equal(other)` tells whether stored id `other` has the same key.
    template <class Equal> std::uint32_t findOrInsert(std::uint64_t hash, std::uint32_t id, Equal equal) {
        for (std::size_t i = hash & mask_;; i = (i + 1) & mask_) {
            if (slots_[i] == kEmpty) {
                slots_[i] = id;
                return id;
            }
            if (equal(slots_[i])) return slots_[i];
        }
    }

    static constexpr std::uint32_t kNotFound = 0xFFFFFFFFu;

    // The id stored under an equal key, or kNotFound.
    template <class Equal> std::uint32_t find(std::uint64_t hash, Equal equal) const {
        for (std::size_t i = hash & mask_;; i = (i + 1) & mask_) {
            if (slots_[i] == kEmpty) return kNotFound;
            if (equal(slots_[i])) return slots_[i];
        }
    }

  private:
    static constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;
    std::vector<std::uint32_t> slots_;
    std::size_t mask_;
};

// A 64-bit finaliser (splitmix64): spreads nearby keys over the whole table.
constexpr std::uint64_t mixBits(std::uint64_t x) {
    x ^= x >> 30;
    x *= 0xBF58476D1CE4E5B9ull;
    x ^= x >> 27;
    x *= 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

} // namespace mrmesh
