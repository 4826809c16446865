// What moving between checkpoints costs with IncrementalSynthesis, against decoding each
// checkpoint afresh, on one thread: the streaming order (checkpoint 0, 1, ..., K, as bytes
// arrive), the way back (K, ..., 0, a model receding), and random jumps. Times are the whole
// LodDecoder::prepare (synthesis, adaptive triangulation, normals), best of `repetitions`.
// Usage: incremental-moves FILE.mrm [repetitions]; prints one JSON object.
#include "codec/decode/Decoder.h"
#include "codec/decode/IncrementalSynthesis.h"
#include "format/MrmReader.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>
#include <vector>

using namespace mrmesh;

namespace {

double seconds(std::chrono::steady_clock::time_point from) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - from).count();
}

decode::LodRequest at(std::uint32_t k) {
    decode::LodRequest r;
    r.mode = decode::LodMode::Checkpoint;
    r.checkpoint = k;
    return r;
}

struct Walk {
    double fresh = 0, incremental = 0; // seconds over the whole walk
    std::uint64_t changed = 0, held = 0;
};

// The same sequence of checkpoints decoded afresh and by moves of one cache (whose first
// move, a fresh synthesis, is timed too).
Walk time(const format::MrmFile& f, const std::vector<std::uint32_t>& order, int repetitions) {
    Walk best{1e30, 1e30, 0, 0};
    for (int r = 0; r < repetitions; ++r) {
        auto start = std::chrono::steady_clock::now();
        for (std::uint32_t k : order) {
            decode::LodDecoder d;
            if (!d.prepare(f, at(k)).ok()) return {};
        }
        best.fresh = std::min(best.fresh, seconds(start));
        decode::IncrementalSynthesis cache;
        Walk w;
        start = std::chrono::steady_clock::now();
        for (std::uint32_t k : order) {
            decode::LodDecoder d;
            if (!d.prepare(f, at(k), {}, cache).ok()) return {};
            w.changed += cache.lastChanged();
        }
        best.incremental = std::min(best.incremental, seconds(start));
        best.changed = w.changed;
        best.held = cache.positions().size();
    }
    return best;
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: incremental-moves FILE.mrm [repetitions]\n");
        return 2;
    }
    const int repetitions = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
    std::ifstream in(argv[1], std::ios::binary);
    const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in),
                                          std::istreambuf_iterator<char>()};
    format::MrmFile f;
    if (!format::readMrm(bytes.data(), bytes.size(), f).ok()) {
        std::fprintf(stderr, "incremental-moves: cannot read %s\n", argv[1]);
        return 1;
    }
    const std::uint32_t K = f.reachedCheckpoint;
    std::vector<std::uint32_t> up, down, jumps;
    for (std::uint32_t k = 0; k <= K; ++k) up.push_back(k);
    down.assign(up.rbegin(), up.rend());
    std::mt19937 rng(5);
    for (std::uint32_t i = 0; i <= K; ++i) jumps.push_back(std::uint32_t(rng() % (K + 1)));
    std::printf("{\"file\": \"%s\", \"checkpoints\": %u, \"walks\": {", argv[1], K + 1);
    const char* names[] = {"streaming", "receding", "random"};
    const std::vector<std::uint32_t>* orders[] = {&up, &down, &jumps};
    for (int i = 0; i < 3; ++i) {
        const Walk w = time(f, *orders[i], repetitions);
        std::printf("%s\"%s\": {\"fresh_ms\": %.3f, \"incremental_ms\": %.3f, \"speedup\": %.2f, "
                    "\"vertices_changed\": %llu, \"vertices_held\": %llu}",
                    i ? ", " : "", names[i], 1e3 * w.fresh, 1e3 * w.incremental, w.fresh / w.incremental,
                    (unsigned long long)w.changed, (unsigned long long)w.held);
    }
    std::printf("}}\n");
    return 0;
}
