// Invariants the fuzz targets assert on every input. A violation aborts with a message, which
// libFuzzer reports as a crash and the replay driver as a failed test.
#pragma once

#include <cstdio>
#include <cstdlib>

#define MRMESH_FUZZ_CHECK(condition, what)                                                                   \
    do {                                                                                                     \
        if (!(condition)) {                                                                                  \
            std::fprintf(stderr, "%s:%d: fuzz invariant failed: %s (%s)\n", __FILE__, __LINE__, what,        \
                         #condition);                                                                        \
            std::abort();                                                                                    \
        }                                                                                                    \
    } while (0)
