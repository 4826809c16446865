// A loop over independent items on every core, for the encoder's stages whose items do not
// interact (base faces, knots of one level, sample chunks). std::thread rather than TBB: the
// loops are few and coarse, and a header keeps the decoder-free libraries free of a runtime.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <thread>
#include <vector>

namespace mrmesh {

// The worker count for `count` items of which each worker should get at least `minPerWorker`.
inline unsigned parallelWorkers(std::uint64_t count, std::uint64_t minPerWorker = 1) {
    const std::uint64_t cores = std::max(1u, std::thread::hardware_concurrency());
    return unsigned(std::clamp<std::uint64_t>(count / std::max<std::uint64_t>(1, minPerWorker), 1, cores));
}

// Calls body(item, worker) for every item in [0, count), worker in [0, workers), the items
// handed out in increasing order in blocks of `block`. The order of the calls is unspecified,
// so results that must not depend on it are written per item or per block and merged by the
// caller. The first exception thrown stops the handing out and is rethrown once all workers
// have stopped.
template <class Body>
void parallelFor(std::uint64_t count, unsigned workers, std::uint64_t block, Body&& body) {
    block = std::max<std::uint64_t>(1, block);
    workers = std::max(1u, workers);
    std::atomic<std::uint64_t> next{0};
    std::vector<std::exception_ptr> failures(workers);
    auto work = [&](unsigned worker) {
        try {
            for (std::uint64_t start; (start = next.fetch_add(block)) < count;)
                for (std::uint64_t i = start, end = std::min(count, start + block); i < end; ++i)
                    body(i, worker);
        } catch (...) {
            failures[worker] = std::current_exception();
            next = count;
        }
    };
    if (workers == 1) {
        work(0);
    } else {
        std::vector<std::thread> pool;
        pool.reserve(workers - 1);
        for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work, w);
        work(0);
        for (std::thread& t : pool) t.join();
    }
    for (const std::exception_ptr& e : failures)
        if (e) std::rethrow_exception(e);
}

} // namespace mrmesh
