// The traversal code of spec/FORMAT.md §15. Encoder and decoder run the same Traversal
// (the open border, the gate cursor, the candidate lists), so that both compute the same
// contexts from the same decoded state; only where a symbol comes from differs.
//
// Traversal, in coded numbering:
// - Faces are processed in coded order, their sides k = 0, 1, 2 in turn (the gate cursor). A
//   side still open when the cursor reaches it gets one symbol: is there a face across? A face
//   across side a → b is (b, a, c), and only its third vertex c is coded: new (the next index,
//   its position predicted by the parallelogram a + b − d of the gate's face (a, b, d)), one of
//   the candidates (the ends of the open sides leaving b, then the starts of the open sides
//   entering a, most recent first), or an index back from the newest vertex.
// - When the cursor reaches the end and faces remain, a component starts: a face whose three
//   corners are each new or an index back.
// - Coding stops when the stated number of faces is reached; sides still open are boundary.
#include "format/BaseComplexCoding.h"

#include "format/AdaptiveInteger.h"
#include "format/BaseEdges.h"
#include "format/RangeDecoder.h"
#include "format/RangeEncoder.h"

#include <algorithm>
#include <limits>
#include <string>
#include <unordered_map>

namespace mrmesh::format {

namespace {

using Face = std::array<std::uint32_t, 3>;
constexpr std::uint32_t kNil = 0xFFFFFFFFu;
constexpr int kCandidatesPerList = 8; // per end of the gate: bounded work at any hub

Status invalid(std::string message) {
    return Status::failure(StatusCode::Invalid, "BASE: " + std::move(message));
}

// The contexts of §R.3, one set per stream.
struct Models {
    AdaptiveBit across[2]; // context: was the previous gate's answer "a face"
    AdaptiveBit isNew[2];  // context: has the gate any candidate
    AdaptiveBit candidate[kCandidatesPerList * 2];
    AdaptiveBit startIsNew;
    AdaptiveInteger back;         // index back from the newest vertex
    AdaptiveInteger predicted[3]; // residual of a gate prediction, per axis
    AdaptiveInteger start[3];     // residual of a component's corner, per axis
};

// The decoded complex so far and its border: every side in a map by its ends (for pairing and
// the checks of addFace), the open ones also in per-vertex lists, most recent first (for
// candidates).
class Traversal {
  public:
    // Everything grows with what has been decoded, not with the counts a header claims, so
    // a stream that is cut short or garbage fails before it has cost more than it holds.
    Traversal() = default;

    Vector<Face> faces;
    Vector<QuantizedVec> positions;
    std::size_t cursorFace = 0;
    int cursorSide = 0;
    int lastAcross = 1;

    std::uint32_t from(std::uint32_t side) const { return faces[side / 3][side % 3]; }
    std::uint32_t to(std::uint32_t side) const { return faces[side / 3][(side % 3 + 1) % 3]; }
    bool isOpen(std::uint32_t side) const { return state_[side] == kOpen; }

    // Next side the cursor reaches, or kNil when it has caught up with the faces.
    std::uint32_t nextGate() {
        while (cursorFace < faces.size()) {
            const std::uint32_t side = std::uint32_t(3 * cursorFace + cursorSide);
            if (++cursorSide == 3) cursorSide = 0, ++cursorFace;
            if (isOpen(side)) return side;
        }
        return kNil;
    }

    void addVertex(const QuantizedVec& q) {
        positions.push_back(q);
        headOut_.push_back(kNil);
        headIn_.push_back(kNil);
    }

    // Appends a face whose corners are < positions.size(). A side whose reverse is open pairs
    // with it. False when a side repeats one already present in its direction, or its reverse
    // was declared boundary: no encoder writes either (the first breaks K⁰, the second would
    // give one complex two codes), so the traversal's numbering stays canonical.
    bool addFace(const Face& f) {
        const std::uint32_t t = std::uint32_t(faces.size());
        faces.push_back(f);
        for (int k = 0; k < 3; ++k) {
            nextOut_.push_back(kNil), prevOut_.push_back(kNil);
            nextIn_.push_back(kNil), prevIn_.push_back(kNil);
            state_.push_back(kPaired);
        }
        bool fine = true;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t side = 3 * t + std::uint32_t(k);
            const std::uint32_t u = f[k], v = f[(k + 1) % 3];
            if (!byEnds_.emplace(key(u, v), side).second) {
                fine = false;
                continue;
            }
            if (auto it = byEnds_.find(key(v, u)); it != byEnds_.end()) {
                if (state_[it->second] == kOpen)
                    close(it->second, kPaired);
                else
                    fine = fine && state_[it->second] != kBoundary;
                continue;
            }
            state_[side] = kOpen;
            link(nextOut_, prevOut_, headOut_, u, side);
            link(nextIn_, prevIn_, headIn_, v, side);
        }
        return fine;
    }

    void closeBoundary(std::uint32_t side) { close(side, kBoundary); }

    // The candidates for the third vertex of the face across gate a → b.
    int candidates(std::uint32_t gate, std::uint32_t* out) const {
        const std::uint32_t a = from(gate), b = to(gate);
        int n = 0;
        auto add = [&](std::uint32_t v) {
            if (v == a || v == b) return;
            for (int i = 0; i < n; ++i)
                if (out[i] == v) return;
            out[n++] = v;
        };
        int seen = 0;
        for (std::uint32_t s = headOut_[b]; s != kNil && seen < kCandidatesPerList; s = nextOut_[s], ++seen)
            add(to(s));
        seen = 0;
        for (std::uint32_t s = headIn_[a]; s != kNil && seen < kCandidatesPerList; s = nextIn_[s], ++seen)
            add(from(s));
        return n;
    }

  private:
    static std::uint64_t key(std::uint32_t u, std::uint32_t v) { return (std::uint64_t(u) << 32) | v; }

    static void link(Vector<std::uint32_t>& next, Vector<std::uint32_t>& prev, Vector<std::uint32_t>& head,
                     std::uint32_t vertex, std::uint32_t side) {
        next[side] = head[vertex];
        prev[side] = kNil;
        if (head[vertex] != kNil) prev[head[vertex]] = side;
        head[vertex] = side;
    }
    static void unlink(Vector<std::uint32_t>& next, Vector<std::uint32_t>& prev, Vector<std::uint32_t>& head,
                       std::uint32_t vertex, std::uint32_t side) {
        if (prev[side] != kNil)
            next[prev[side]] = next[side];
        else
            head[vertex] = next[side];
        if (next[side] != kNil) prev[next[side]] = prev[side];
    }
    void close(std::uint32_t side, std::uint8_t state) {
        if (state_[side] != kOpen) return;
        state_[side] = state;
        unlink(nextOut_, prevOut_, headOut_, from(side), side);
        unlink(nextIn_, prevIn_, headIn_, to(side), side);
    }

    static constexpr std::uint8_t kOpen = 0, kPaired = 1, kBoundary = 2;
    Vector<std::uint32_t> nextOut_, prevOut_, nextIn_, prevIn_, headOut_, headIn_;
    Vector<std::uint8_t> state_; // per side
    std::unordered_map<std::uint64_t, std::uint32_t, std::hash<std::uint64_t>, std::equal_to<std::uint64_t>,
                       HookedAllocator<std::pair<const std::uint64_t, std::uint32_t>>>
        byEnds_;
};

std::array<std::int64_t, 3> parallelogram(const Traversal& tr, std::uint32_t gate) {
    const Face& f = tr.faces[gate / 3];
    const int k = int(gate % 3);
    const QuantizedVec &a = tr.positions[f[k]], &b = tr.positions[f[(k + 1) % 3]],
                       &d = tr.positions[f[(k + 2) % 3]];
    return {std::int64_t(a[0]) + b[0] - d[0], std::int64_t(a[1]) + b[1] - d[1],
            std::int64_t(a[2]) + b[2] - d[2]};
}

// The prediction of a component's i-th corner: the previous vertex for the first, the first
// corner for the second, the mean of the first two for the third.
std::array<std::int64_t, 3> startPrediction(const Traversal& tr, const Face& f, int i) {
    std::array<std::int64_t, 3> p{};
    if (i == 0) {
        if (!tr.positions.empty())
            for (int c = 0; c < 3; ++c) p[c] = tr.positions.back()[c];
    } else if (i == 1) {
        for (int c = 0; c < 3; ++c) p[c] = tr.positions[f[0]][c];
    } else {
        // Integer division truncates toward zero, as §R.3 says.
        for (int c = 0; c < 3; ++c) p[c] = (std::int64_t(tr.positions[f[0]][c]) + tr.positions[f[1]][c]) / 2;
    }
    return p;
}

Status encode(const BaseComplexChunk& base, std::vector<std::uint8_t>& out, BaseComplexOrder& order) {
    const std::uint32_t m = std::uint32_t(base.positions.size()), r = std::uint32_t(base.faces.size());
    if (base.positions.size() > kMaxBaseVertices || base.faces.size() > kMaxBaseFaces)
        return invalid("more vertices or faces than 2^24");
    EdgeTable edges;
    if (Status s = buildBaseEdges(base.faces, m, edges); !s.ok()) return s;
    auto opposite = [&](std::uint32_t inputSide) {
        const auto& sides = edges.sides[edges.faceSides[inputSide] >> 1];
        return sides[0] == inputSide ? sides[1] : sides[0];
    };

    Traversal tr;
    Models models;
    RangeEncoder rc;
    std::vector<std::uint32_t> codedVertex(m, kNil), codedFace(r, kNil);
    order = {};
    auto newVertex = [&](std::uint32_t input, const std::array<std::int64_t, 3>& prediction,
                         AdaptiveInteger* residual) {
        codedVertex[input] = std::uint32_t(tr.positions.size());
        order.inputVertex.push_back(input);
        tr.addVertex(base.positions[input]);
        for (int c = 0; c < 3; ++c)
            residual[c].encode(rc, std::int64_t(base.positions[input][c]) - prediction[c]);
    };
    auto codeBack = [&](std::uint32_t coded) {
        models.back.encodeUnsigned(rc, std::uint64_t(tr.positions.size() - 1 - coded));
    };
    auto addCoded = [&](std::uint32_t inputFace, int rotation) {
        const auto& g = base.faces[inputFace];
        codedFace[inputFace] = std::uint32_t(tr.faces.size());
        order.inputFace.push_back(inputFace);
        order.rotation.push_back(std::uint8_t(rotation));
        tr.addFace({codedVertex[g[rotation]], codedVertex[g[(rotation + 1) % 3]],
                    codedVertex[g[(rotation + 2) % 3]]});
    };

    std::uint32_t nextSeed = 0;
    while (tr.faces.size() < r) {
        const std::uint32_t gate = tr.nextGate();
        if (gate == kNil) {
            while (codedFace[nextSeed] != kNil) ++nextSeed;
            const auto& g = base.faces[nextSeed];
            Face coded{};
            for (int i = 0; i < 3; ++i) {
                const bool isNew = codedVertex[g[i]] == kNil;
                rc.bit(models.startIsNew, isNew);
                if (isNew)
                    newVertex(g[i], startPrediction(tr, coded, i), models.start);
                else
                    codeBack(codedVertex[g[i]]);
                coded[i] = codedVertex[g[i]];
            }
            addCoded(nextSeed, 0);
            continue;
        }
        const std::uint32_t t = gate / 3;
        const int k = int(gate % 3);
        const std::uint32_t inputSide = 3 * order.inputFace[t] + std::uint32_t((k + order.rotation[t]) % 3);
        const std::uint32_t across = opposite(inputSide);
        const bool hasFace = across != kNoFace;
        rc.bit(models.across[tr.lastAcross], hasFace);
        tr.lastAcross = hasFace;
        if (!hasFace) {
            tr.closeBoundary(gate);
            continue;
        }
        // The face across runs b → a, so its corner after the shared side's start is the third.
        const std::uint32_t g = across / 3;
        const int rotation = int(across % 3); // its corner 0 is b (the side across starts at b)
        const std::uint32_t third = base.faces[g][(rotation + 2) % 3];
        std::uint32_t list[2 * kCandidatesPerList];
        const int n = tr.candidates(gate, list);
        const bool isNew = codedVertex[third] == kNil;
        rc.bit(models.isNew[n > 0], isNew);
        if (isNew) {
            newVertex(third, parallelogram(tr, gate), models.predicted);
        } else {
            int found = -1;
            for (int i = 0; i < n && found < 0; ++i) {
                const bool match = list[i] == codedVertex[third];
                rc.bit(models.candidate[std::min(i, 2 * kCandidatesPerList - 1)], match);
                if (match) found = i;
            }
            if (found < 0) codeBack(codedVertex[third]);
        }
        addCoded(g, rotation);
    }
    out = rc.finish();
    return Status::success();
}

Status decode(const std::uint8_t* data, std::size_t size, std::uint32_t m, std::uint32_t r,
              BaseComplexChunk& out) {
    if (m < 3 || m > kMaxBaseVertices || r < 1 || r > kMaxBaseFaces)
        return invalid("vertex or face count outside the limits");
    RangeDecoder rc(data, size);
    if (!rc.valid()) return invalid("range-coded data starts with FF FF FF FF");
    Traversal tr;
    Models models;
    auto position = [&](const std::array<std::int64_t, 3>& prediction, AdaptiveInteger* residual) -> Status {
        if (tr.positions.size() == m) return invalid("more vertices than the header states");
        QuantizedVec q{};
        for (int c = 0; c < 3; ++c) {
            std::int64_t d;
            if (!residual[c].decode(rc, d)) return invalid("a position residual is too long");
            const std::int64_t v = prediction[c] + d;
            if (v < std::numeric_limits<std::int32_t>::min() || v > std::numeric_limits<std::int32_t>::max())
                return invalid("a base position leaves the int32 range");
            q[c] = std::int32_t(v);
        }
        tr.addVertex(q);
        return Status::success();
    };
    auto back = [&](std::uint32_t& vertex) -> Status {
        std::uint64_t d;
        if (!models.back.decodeUnsigned(rc, d) || d >= tr.positions.size())
            return invalid("a vertex index points before the first vertex");
        vertex = std::uint32_t(tr.positions.size() - 1 - d);
        return Status::success();
    };

    while (tr.faces.size() < r) {
        if (rc.overrun()) return invalid("range-coded data ends before the complex does");
        const std::uint32_t gate = tr.nextGate();
        if (gate == kNil) {
            Face f{};
            for (int i = 0; i < 3; ++i) {
                if (rc.bit(models.startIsNew)) {
                    if (Status s = position(startPrediction(tr, f, i), models.start); !s.ok()) return s;
                    f[i] = std::uint32_t(tr.positions.size() - 1);
                } else if (Status s = back(f[i]); !s.ok()) {
                    return s;
                }
            }
            if (!tr.addFace(f)) return invalid("a face repeats a side or closes a boundary side");
            continue;
        }
        const int hasFace = rc.bit(models.across[tr.lastAcross]);
        tr.lastAcross = hasFace;
        if (!hasFace) {
            tr.closeBoundary(gate);
            continue;
        }
        std::uint32_t list[2 * kCandidatesPerList];
        const int n = tr.candidates(gate, list);
        std::uint32_t third = kNil;
        if (rc.bit(models.isNew[n > 0])) {
            if (Status s = position(parallelogram(tr, gate), models.predicted); !s.ok()) return s;
            third = std::uint32_t(tr.positions.size() - 1);
        } else {
            for (int i = 0; i < n && third == kNil; ++i)
                if (rc.bit(models.candidate[std::min(i, 2 * kCandidatesPerList - 1)])) third = list[i];
            if (third == kNil)
                if (Status s = back(third); !s.ok()) return s;
        }
        if (!tr.addFace({tr.to(gate), tr.from(gate), third}))
            return invalid("a face repeats a side or closes a boundary side");
    }
    if (tr.positions.size() != m) return invalid("fewer vertices than the header states");
    if (!rc.consumedExactly()) return invalid("range-coded data does not end with the complex");
    EdgeTable edges;
    if (Status s = buildBaseEdges(tr.faces, m, edges); !s.ok()) return invalid(s.message);
    out.faces = std::move(tr.faces);
    out.positions = std::move(tr.positions);
    return Status::success();
}

} // namespace

Status encodeBaseComplex(const BaseComplexChunk& base, std::vector<std::uint8_t>& out,
                         BaseComplexOrder& order) {
    out.clear();
    return catchingExceptions("coding the base complex", [&] { return encode(base, out, order); });
}

Status decodeBaseComplex(const std::uint8_t* data, std::size_t size, std::uint32_t vertexCount,
                         std::uint32_t faceCount, BaseComplexChunk& out) {
    out = {};
    return catchingExceptions("decoding the base complex",
                              [&] { return decode(data, size, vertexCount, faceCount, out); });
}

} // namespace mrmesh::format
