// Reading an .mrm stream (spec §3-§8, checks of §13) into an MrmFile. The input is untrusted:
// every count is checked against the bytes present or the §13 limits before it sizes an
// allocation, and a partly received file decodes to its last reached checkpoint.
#pragma once

#include "format/MrmFile.h"
#include "format/Status.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace mrmesh::format {

struct ReadOptions {
    // The caller's output-face limit of §13. The reader builds no K^j, but a segment of level
    // j addresses edges of K^j, and E_j ≤ 3·maxFaces keeps per-level bookkeeping bounded: a
    // reached segment of a level beyond that is LimitExceeded (the decoder could not
    // synthesize it within the limit anyway).
    std::uint64_t maxFaces = 1ull << 28;
};

// Ok for a complete file (out.complete) and for a prefix that reaches a checkpoint (out holds
// the segments up to out.reachedCheckpoint); Truncated when the data ends before the end of
// CKPT. Every other failure names the rule and the offset in its message. `out` is reset to
// an empty MrmFile on failure. Never throws.
Status readMrm(const std::uint8_t* data, std::size_t size, MrmFile& out, const ReadOptions& options = {});

// The same reader fed as bytes arrive, in any chunking: after every feed(), file() is what
// readMrm would give for the bytes so far (same segments, reachedCheckpoint and complete),
// except that a stream cut inside the header chunks is not yet an error. finish() says the
// data ended (Truncated before the checkpoint table is complete). Errors are sticky and
// leave file() empty. Memory: the decoded file plus the bytes of at most one chunk in flight.
class MrmStreamReader {
  public:
    explicit MrmStreamReader(const ReadOptions& options = {});
    ~MrmStreamReader();
    MrmStreamReader(MrmStreamReader&&) noexcept;
    MrmStreamReader& operator=(MrmStreamReader&&) noexcept;

    Status feed(const std::uint8_t* data, std::size_t size);
    Status finish();
    const MrmFile& file() const;
    std::uint64_t bytesReceived() const;
    bool tableReady() const;      // HEAD, BASE and CKPT are read: the checkpoint table is known
    const Status& status() const; // the sticky error, or Ok

  private:
    struct State;
    std::unique_ptr<State> state_;
};

// An edge index that two of segments[first, last) both carry (spec §7: no edge of a level is
// in two segments), or nothing. Each segment's edges must already be strictly increasing.
// Uses a bitmap of edgeCount bits when that is no bigger than a sorted copy of the edges, so
// memory stays proportional to the coefficients present. Shared with the writer.
std::optional<std::uint32_t> findRepeatedEdge(const Vector<Segment>& segments, std::size_t first,
                                              std::size_t last, std::uint64_t edgeCount);

} // namespace mrmesh::format
