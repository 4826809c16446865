#include "codec/decode/IncrementalSynthesis.h"

#include <algorithm>

namespace mrmesh::decode {

namespace {

bool isZero(const format::QuantizedVec& q) {
    return q[0] == 0 && q[1] == 0 && q[2] == 0;
}

} // namespace

format::Status IncrementalSynthesis::moveTo(const format::MrmFile& f, std::uint32_t k, int depth,
                                            std::uint64_t maxFaces) {
    const Fingerprint now{f.header.levels, std::uint32_t(f.base.positions.size()),
                          std::uint32_t(f.base.faces.size()), f.header.segmentCount, f.header.wavelet};
    // A jump across more coefficients than the target holds is cheaper to synthesize afresh:
    // a fresh synthesis visits the target's coefficients once, a move visits the difference
    // and the supports it reaches at every finer level.
    bool jump = false;
    if (valid_) {
        std::uint64_t differ = 0, target = 0;
        for (std::uint32_t s = std::min(k, checkpoint_); s < std::max(k, checkpoint_); ++s)
            differ += f.segments[s].edges.size();
        for (std::uint32_t s = 0; s < k; ++s) target += f.segments[s].edges.size();
        jump = differ > target;
    }
    if (!valid_ || !(now == fingerprint_) || moves_ >= kMovesBeforeRefresh || jump) {
        valid_ = false;
        if (format::Status s = synthesizeFresh(f, k, depth, maxFaces); !s.ok()) return s;
        fingerprint_ = now;
        valid_ = true;
        return format::Status::success();
    }
    // A move must not fail half-way: extendTo and applyDifference only allocate, and an
    // allocation failure (the caller's memory limit) leaves the state invalid, so the next
    // move starts afresh.
    valid_ = false;
    extendTo(depth);
    applyDifference(f, checkpoint_, k);
    checkpoint_ = k;
    ++moves_;
    valid_ = true;
    return format::Status::success();
}

format::Status IncrementalSynthesis::synthesizeFresh(const format::MrmFile& f, std::uint32_t k, int depth,
                                                     std::uint64_t maxFaces) {
    const format::Header& hd = f.header;
    std::vector<Face> baseFaces(f.base.faces.begin(), f.base.faces.end());
    // Counts for every level the face limit allows, so later moves can deepen the tables.
    int countLevels = depth;
    while (countLevels < hd.levels &&
           (std::uint64_t(baseFaces.size()) << (2 * (countLevels + 1))) <= maxFaces)
        ++countLevels;
    h_ = {};
    if (format::Status s =
            buildLeanHierarchy(baseFaces, std::uint32_t(f.base.positions.size()), countLevels, maxFaces, h_);
        !s.ok())
        return s;
    c_.clear();
    c_.reserve(h_.vertexCounts[depth]);
    c_.resize(f.base.positions.size());
    for (std::size_t i = 0; i < c_.size(); ++i)
        for (int a = 0; a < 3; ++a) c_[i][a] = hd.origin[a] + hd.baseStep * double(f.base.positions[i][a]);
    flags_.assign(depth, {});
    format::Vector<std::uint32_t> levelSegments;
    format::Vector<SparseCoefficient> w;
    LiftingWeightCache weights(hd.wavelet);
    for (int j = 0; j < depth; ++j) {
        levelSegments.clear();
        for (std::uint32_t s = 0; s < k; ++s)
            if (f.segments[s].level == j) levelSegments.push_back(s);
        if (format::Status s = gatherCoefficients(f, j, levelSegments, w); !s.ok()) return s;
        synthesizeLeanLevel(h_, j, hd.wavelet, w, weights, c_);
        flags_[j].assign(h_.edgeCounts[j], 0);
        for (const SparseCoefficient& s : w) flags_[j][s.edge] = s.w[0] != 0 || s.w[1] != 0 || s.w[2] != 0;
        if (j + 1 < depth) refineLeanLevel(h_);
    }
    held_ = depth;
    checkpoint_ = k;
    moves_ = 0;
    lastChanged_ = c_.size();
    adjacencyStart_.clear();
    adjacency_.clear();
    changed_.clear(); // a move that failed half-way may have left marks
    edgeDone_.clear();
    return format::Status::success();
}

// More levels of the current checkpoint, whose coefficients there are all zero: prediction
// only, the midpoints of K^j's edges.
void IncrementalSynthesis::extendTo(int depth) {
    for (; held_ < depth; ++held_) {
        if (int(h_.levels.size()) <= held_) refineLeanLevel(h_);
        const LeanLevel& l = h_.levels[held_];
        const std::uint32_t V = l.vertexCount, E = std::uint32_t(l.edges.size());
        c_.resize(std::size_t(V) + E);
        for (std::uint32_t e = 0; e < E; ++e) {
            const Vec3d &a = c_[l.edges[e][0]], &b = c_[l.edges[e][1]];
            for (int k = 0; k < 3; ++k) c_[V + e][k] = 0.5 * (a[k] + b[k]);
        }
        flags_.emplace_back(E, std::uint8_t(0));
    }
}

void IncrementalSynthesis::buildAdjacency(int level) {
    if (int(adjacency_.size()) <= level) {
        adjacencyStart_.resize(level + 1);
        adjacency_.resize(level + 1);
    }
    if (!adjacencyStart_[level].empty()) return;
    const LeanLevel& l = h_.levels[level];
    format::Vector<std::uint32_t>& start = adjacencyStart_[level];
    format::Vector<std::uint32_t>& edges = adjacency_[level];
    start.assign(std::size_t(l.vertexCount) + 1, 0);
    for (const Edge& e : l.edges) ++start[e[0] + 1], ++start[e[1] + 1];
    for (std::uint32_t v = 0; v < l.vertexCount; ++v) start[v + 1] += start[v];
    edges.resize(2 * l.edges.size());
    format::Vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::uint32_t e = 0; e < l.edges.size(); ++e)
        for (std::uint32_t v : l.edges[e]) edges[fill[v]++] = e;
}

// Adds the synthesis of segments [from, to) (to > from) or subtracts that of [to, from).
void IncrementalSynthesis::applyDifference(const format::MrmFile& f, std::uint32_t from, std::uint32_t to) {
    lastChanged_ = 0;
    if (from == to) return;
    const bool adding = to > from;
    const std::uint32_t lo = std::min(from, to), hi = std::max(from, to);
    const double sign = adding ? 1.0 : -1.0;
    const format::Header& hd = f.header;
    int lowest = held_;
    for (std::uint32_t s = lo; s < hi; ++s)
        for (const format::QuantizedVec& q : f.segments[s].values)
            if (!isZero(q)) {
                lowest = std::min<int>(lowest, f.segments[s].level);
                break;
            }
    if (lowest >= held_) return; // only explicit zeros differ: no position or flag changes
    // The scratch arrays persist across moves and are cleared through the lists of what was
    // set, so a move costs what it changes, not the size of K^held.
    const std::size_t V = c_.size();
    delta_.resize(V);
    changed_.resize(V, 0);
    changedList_.clear();
    auto touch = [&](std::uint32_t v) {
        if (!changed_[v]) {
            changed_[v] = 1;
            delta_[v] = {0, 0, 0};
            changedList_.push_back(v);
        }
    };
    LiftingWeightCache weights(hd.wavelet);
    format::Vector<SparseCoefficient> w;
    format::Vector<std::uint32_t> levelSegments;
    for (int j = lowest; j < held_; ++j) {
        levelSegments.clear();
        for (std::uint32_t s = lo; s < hi; ++s)
            if (f.segments[s].level == j) levelSegments.push_back(s);
        gatherCoefficients(f, j, levelSegments, w); // validated when these segments were first applied
        const LeanLevel& l = h_.levels[j];
        // Update (lifted): the endpoints move against the coefficient.
        for (SparseCoefficient& s : w) {
            for (double& x : s.w) x *= sign;
            flags_[j][s.edge] = adding && (s.w[0] != 0 || s.w[1] != 0 || s.w[2] != 0);
            if (hd.wavelet == format::Wavelet::Lazy || (s.w[0] == 0 && s.w[1] == 0 && s.w[2] == 0)) continue;
            const Edge& ab = l.edges[s.edge];
            const LiftingWeights alpha =
                weights.get(h_.fan(ab[0]), h_.fan(ab[1]), h_.boundary(j, s.edge) ? 1 : 2);
            touch(ab[0]);
            touch(ab[1]);
            for (int k = 0; k < 3; ++k) {
                delta_[ab[0]][k] -= alpha.a * s.w[k];
                delta_[ab[1]][k] -= alpha.b * s.w[k];
            }
        }
        // Predict: the midpoints of edges with a changed endpoint or their own coefficient.
        buildAdjacency(j);
        if (edgeDone_.size() < l.edges.size()) edgeDone_.resize(l.edges.size(), 0);
        doneList_.clear();
        const std::uint32_t Vj = l.vertexCount;
        auto predict = [&](std::uint32_t e, const double* own) {
            if (edgeDone_[e]) return;
            edgeDone_[e] = 1;
            doneList_.push_back(e);
            const std::uint32_t m = Vj + e;
            touch(m);
            const Edge& ab = l.edges[e];
            const Vec3d da = changed_[ab[0]] ? delta_[ab[0]] : Vec3d{0, 0, 0};
            const Vec3d db = changed_[ab[1]] ? delta_[ab[1]] : Vec3d{0, 0, 0};
            for (int k = 0; k < 3; ++k) delta_[m][k] = 0.5 * (da[k] + db[k]) + (own ? own[k] : 0.0);
        };
        for (const SparseCoefficient& s : w) predict(s.edge, s.w.data());
        const std::size_t before = changedList_.size();
        for (std::size_t i = 0; i < before; ++i) {
            const std::uint32_t v = changedList_[i];
            if (v >= Vj) continue; // a midpoint made at this level
            for (std::uint32_t a = adjacencyStart_[j][v]; a < adjacencyStart_[j][v + 1]; ++a)
                predict(adjacency_[j][a], nullptr);
        }
        for (std::uint32_t e : doneList_) edgeDone_[e] = 0;
    }
    for (std::uint32_t v : changedList_) {
        for (int k = 0; k < 3; ++k) c_[v][k] += delta_[v][k];
        changed_[v] = 0;
    }
    lastChanged_ = changedList_.size();
}

} // namespace mrmesh::decode
