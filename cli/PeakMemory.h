// Peak resident memory of this process, for --stats.
#pragma once

#include <sys/resource.h>

#include <cstdint>

namespace mrmesh::cli {

inline std::uint64_t peakMemoryBytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return std::uint64_t(usage.ru_maxrss) * 1024; // Linux reports kilobytes
}

} // namespace mrmesh::cli
