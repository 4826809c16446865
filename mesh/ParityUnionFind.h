// Disjoint sets over 0..n-1 where every member also carries a parity relative to its set:
// the orientation bookkeeping of the non-manifold repair, where a member is a face and its
// parity says whether it must be flipped relative to the set's root for the set to be
// consistently oriented. Relating two members of one set with the wrong parity cannot be
// undone; the set is then marked conflicted (non-orientable) and stays so through unions.
// As in UnionFind, the root is always the smallest member, so that the result does not
// depend on the order in which relations arrive beyond which ones arrive.
#pragma once

#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace mrmesh {

class ParityUnionFind {
  public:
    explicit ParityUnionFind(std::size_t n) : parent_(n), parity_(n, 0), conflicted_(n, 0) {
        std::iota(parent_.begin(), parent_.end(), 0u);
    }

    struct Found {
        std::uint32_t root;
        bool parity; // relative to the root
    };

    Found find(std::uint32_t x) {
        std::uint32_t root = x;
        bool parity = false;
        while (parent_[root] != root) {
            parity ^= bool(parity_[root]);
            root = parent_[root];
        }
        // Full compression keeps a long chain from being walked again; every member on the
        // path learns its parity to the root, which is the parity still left to accumulate.
        bool rest = parity;
        while (parent_[x] != root && x != root) {
            const std::uint32_t next = parent_[x];
            const bool nextRest = rest ^ bool(parity_[x]);
            parent_[x] = root;
            parity_[x] = char(rest);
            x = next;
            rest = nextRest;
        }
        return {root, parity};
    }

    bool sameSet(std::uint32_t a, std::uint32_t b) { return find(a).root == find(b).root; }
    bool conflicted(std::uint32_t a) { return conflicted_[find(a).root] != 0; }

    // Whether relating a and b with parity difference `differ` keeps every consistent set
    // consistent: always for different sets, never a question for a conflicted one.
    bool admits(std::uint32_t a, std::uint32_t b, bool differ) {
        const Found fa = find(a), fb = find(b);
        return fa.root != fb.root || conflicted_[fa.root] || (fa.parity ^ fb.parity) == differ;
    }

    // Records that a and b differ in parity by `differ`. Returns false when that contradicts
    // what their set already implies (the set is then marked conflicted).
    bool relate(std::uint32_t a, std::uint32_t b, bool differ) {
        const Found fa = find(a), fb = find(b);
        if (fa.root == fb.root) {
            if ((fa.parity ^ fb.parity) == differ) return true;
            conflicted_[fa.root] = 1;
            return false;
        }
        const auto [low, high] =
            fa.root < fb.root ? std::pair{fa.root, fb.root} : std::pair{fb.root, fa.root};
        parent_[high] = low;
        parity_[high] = char(fa.parity ^ fb.parity ^ differ);
        conflicted_[low] = char(conflicted_[low] | conflicted_[high]);
        return true;
    }

  private:
    std::vector<std::uint32_t> parent_;
    std::vector<char> parity_;     // relative to parent_
    std::vector<char> conflicted_; // meaningful at roots
};

} // namespace mrmesh
