// Experiment for the coefficient code (spec/FORMAT.md §16, issue 14): how many bytes other
// context choices would take on the quantized coefficients of existing version 2 files. Each
// variant codes every segment as its own range-coded string with fresh contexts, as §16 does,
// and prints the total per file; nothing is written.
//
//   build/bench/segment-contexts FILE.mrm...
//
//   v2        §16 as specified: edge gaps, x/y/z classed by the magnitude just coded.
//   parent    the same gaps; x/y/z classed by the parent's magnitude (the coefficient of edge
//             e >> 1 of level j − 1 when e is a half of it; class "inner" or "none" otherwise).
//   parent2   parent class × the class of the components already coded (for y and z).
//   children  the halves of every coefficient of level j − 1 are candidates: one bit each
//             (context: parent class) says which carry a coefficient; the others are coded as
//             gaps over the rest; values as parent2.
#include "format/AdaptiveInteger.h"
#include "format/BaseEdges.h"
#include "format/MrmReader.h"
#include "format/RangeEncoder.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

using namespace mrmesh;

namespace {

int lengthClass(std::uint64_t m, int classes) {
    int n = 0;
    while (n < classes - 1 && (m >> n) != 0) ++n;
    return n;
}

std::uint64_t maxAbs(const format::QuantizedVec& q) {
    std::uint64_t m = 0;
    for (int a = 0; a < 3; ++a) m = std::max<std::uint64_t>(m, q[a] < 0 ? 0 - std::uint64_t(q[a]) : q[a]);
    return m;
}

struct Values {
    static constexpr int kParent = 6, kSoFar = 4;
    format::AdaptiveInteger v[3][kParent][kSoFar];
    // parentClass in 0..kParent-1; combined: y and z also by what x (and y) were.
    void code(format::RangeEncoder& rc, const format::QuantizedVec& q, int parentClass, bool combined) {
        std::uint64_t soFar = 0;
        for (int a = 0; a < 3; ++a) {
            const int c2 = combined && a > 0 ? lengthClass(soFar, kSoFar) : 0;
            v[a][parentClass][c2].encode(rc, q[a]);
            soFar = std::max<std::uint64_t>(soFar, q[a] < 0 ? 0 - std::uint64_t(q[a]) : q[a]);
        }
    }
};

} // namespace

int main(int argc, char** argv) {
    std::printf("file,coefficients,v2,parent,parent2,children,candidates_hit,candidates\n");
    for (int a = 1; a < argc; ++a) {
        std::ifstream in(argv[a], std::ios::binary);
        std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
        format::MrmFile f;
        if (!format::readMrm(bytes.data(), bytes.size(), f).ok()) {
            std::fprintf(stderr, "%s: not a readable version 2 file\n", argv[a]);
            return 1;
        }
        format::EdgeTable edges;
        if (!format::buildBaseEdges(f.base.faces, f.header.baseVertexCount, edges).ok()) return 1;
        const auto E =
            format::edgeCountsPerLevel(edges.endpoints.size(), f.base.faces.size(), f.header.levels);
        std::vector<std::map<std::uint32_t, std::uint64_t>> magnitude(f.header.levels); // per level
        std::size_t total[4] = {}, coefficients = 0, hits = 0, candidatesTotal = 0;
        std::vector<std::map<std::uint32_t, bool>> codedAtLevel(f.header.levels);
        for (const format::Segment& s : f.segments) {
            const int j = s.level;
            coefficients += s.edges.size();
            auto parentClass = [&](std::uint32_t e) {
                if (j == 0) return 0;
                if (e >= 2 * E[j - 1]) return 1; // inner edge
                const auto it = magnitude[j - 1].find(e >> 1);
                return it == magnitude[j - 1].end() ? 2 : 3 + std::min(2, lengthClass(it->second, 8) / 3);
            };
            for (int variant = 0; variant < 4; ++variant) {
                if (s.edges.empty()) continue;
                format::RangeEncoder rc;
                format::AdaptiveInteger gap, prevValue[3][4];
                Values values;
                if (variant < 3) {
                    std::uint64_t previous = 0;
                    for (std::size_t i = 0; i < s.edges.size(); ++i) {
                        gap.encodeUnsigned(rc, i == 0 ? s.edges[0] : s.edges[i] - s.edges[i - 1] - 1);
                        if (variant == 0) {
                            std::uint64_t soFar = 0;
                            for (int x = 0; x < 3; ++x) {
                                const std::int64_t q = s.values[i][x];
                                prevValue[x][lengthClass(x == 0 ? previous : soFar, 4)].encode(rc, q);
                                soFar = std::max<std::uint64_t>(soFar, q < 0 ? 0 - std::uint64_t(q) : q);
                            }
                            previous = soFar;
                        } else {
                            values.code(rc, s.values[i], parentClass(s.edges[i]), variant == 2);
                        }
                    }
                } else {
                    // Candidates: halves of level j-1's coefficients not coded in an earlier
                    // segment of this level.
                    std::vector<std::uint32_t> candidates;
                    if (j > 0)
                        for (const auto& [e, m] : magnitude[j - 1])
                            for (std::uint32_t h : {2 * e, 2 * e + 1})
                                if (!codedAtLevel[j].count(h)) candidates.push_back(h);
                    std::vector<bool> isCandidate;
                    format::AdaptiveBit hit[3];
                    std::size_t next = 0;
                    std::vector<std::uint32_t> rest;
                    for (std::uint32_t c : candidates) {
                        const bool present = std::binary_search(s.edges.begin(), s.edges.end(), c);
                        rc.bit(hit[std::min(2, parentClass(c) - 3 + 1)], present);
                        hits += present;
                    }
                    candidatesTotal += candidates.size();
                    for (std::uint32_t e : s.edges)
                        if (!std::binary_search(candidates.begin(), candidates.end(), e)) rest.push_back(e);
                    gap.encodeUnsigned(rc, rest.size()); // how many others (the count is known in §16)
                    for (std::size_t i = 0; i < rest.size(); ++i)
                        gap.encodeUnsigned(rc, i == 0 ? rest[0] : rest[i] - rest[i - 1] - 1);
                    (void)next;
                    for (std::size_t i = 0; i < s.edges.size(); ++i)
                        values.code(rc, s.values[i], parentClass(s.edges[i]), true);
                }
                total[variant] += rc.finish().size();
            }
            for (std::size_t i = 0; i < s.edges.size(); ++i) {
                magnitude[j][s.edges[i]] = maxAbs(s.values[i]);
                codedAtLevel[j][s.edges[i]] = true;
            }
        }
        std::printf("%s,%zu,%zu,%zu,%zu,%zu,%zu,%zu\n", argv[a], coefficients, total[0], total[1], total[2],
                    total[3], hits, candidatesTotal);
    }
    return 0;
}
