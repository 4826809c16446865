// Moving between checkpoints of one stream without synthesizing from scratch (issue: a
// renderer refining or coarsening a model as it moves). Synthesis (spec §10) is linear in the
// coefficients, so the positions of checkpoint k' are those of checkpoint k plus the synthesis
// of the coefficients that differ, added (finer) or subtracted (coarser). That difference is
// propagated sparsely: a coefficient on edge e of K^j changes, through the update, its two
// endpoints and, through the prediction, only the midpoints of edges next to changed
// vertices at each finer level; the rest of K^J is never visited. Moving one fine segment
// therefore costs its support, not the whole mesh.
//
// The state is the uniform K^held positions of the current checkpoint, held ≥ every depth
// asked so far: a coarser checkpoint's K^d is the first V_d of them, because levels whose
// coefficients are all zero leave the vertices they inherit unchanged and only add midpoints.
//
// The incremental sums round differently from a fresh synthesis (they are not bit-identical
// to §10's order of operations); the difference is a few units of rounding of the model's size
// per move, far below the τ of spec §12. After kMovesBeforeRefresh moves, or when the stream
// no longer matches, the next move synthesizes from scratch so that differences never pile up;
// so does a jump across more coefficients than the target checkpoint holds, which is cheaper
// that way.
#pragma once

#include "codec/decode/AdaptiveTriangulation.h"
#include "codec/decode/Synthesis.h"
#include "format/MrmFile.h"
#include "format/Status.h"

#include <cstdint>

namespace mrmesh::decode {

class IncrementalSynthesis {
  public:
    static constexpr std::uint32_t kMovesBeforeRefresh = 64;

    // Brings the state to checkpoint k with at least `depth` levels. The file must be the same
    // stream on every call (it may have grown); LodDecoder checked it, the segments before k
    // and r·4^depth ≤ maxFaces, and depth covers every non-zero coefficient before k.
    format::Status moveTo(const format::MrmFile& file, std::uint32_t k, int depth, std::uint64_t maxFaces);

    const LeanHierarchy& hierarchy() const { return h_; }    // tables of levels 0..held()-1
    const Buffer<Vec3d>& positions() const { return c_; }    // K^held() of checkpoint()
    const CoefficientFlags& flags() const { return flags_; } // per level < held()
    int held() const { return held_; }
    std::uint32_t checkpoint() const { return checkpoint_; }
    // Vertices whose position the last move changed (all of them after a fresh synthesis).
    std::uint64_t lastChanged() const { return lastChanged_; }

  private:
    struct Fingerprint {
        int levels = -1;
        std::uint32_t baseVertices = 0, baseFaces = 0, segments = 0;
        format::Wavelet wavelet = format::Wavelet::Lifted;
        bool operator==(const Fingerprint&) const = default;
    };

    format::Status synthesizeFresh(const format::MrmFile& f, std::uint32_t k, int depth,
                                   std::uint64_t maxFaces);
    void extendTo(int depth);
    void applyDifference(const format::MrmFile& f, std::uint32_t from, std::uint32_t to);
    void buildAdjacency(int level);

    Fingerprint fingerprint_;
    bool valid_ = false;
    LeanHierarchy h_;
    int held_ = 0;
    Buffer<Vec3d> c_;
    CoefficientFlags flags_;
    std::uint32_t checkpoint_ = 0;
    std::uint32_t moves_ = 0;
    std::uint64_t lastChanged_ = 0;
    // Per level: the edges at each vertex (CSR), built the first time a change reaches it.
    format::Vector<format::Vector<std::uint32_t>> adjacencyStart_, adjacency_;
    // Scratch of applyDifference: changes and which vertices/edges carry them.
    Buffer<Vec3d> delta_;
    format::Vector<std::uint8_t> changed_, edgeDone_;
    format::Vector<std::uint32_t> changedList_, doneList_;
};

} // namespace mrmesh::decode
