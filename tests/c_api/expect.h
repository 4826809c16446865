/* EXPECT(cond) for the C test programs of tests/c_api/: names the failed condition on stderr
 * and counts it in `failures` (each program returns non-zero when it is not 0). */
#ifndef MRMESH_TESTS_C_API_EXPECT_H
#define MRMESH_TESTS_C_API_EXPECT_H

#include <stdio.h>

static int failures = 0;
#define EXPECT(cond)                                                                                         \
    do {                                                                                                     \
        if (!(cond)) {                                                                                       \
            fprintf(stderr, "%s:%d: expected %s\n", __FILE__, __LINE__, #cond);                              \
            ++failures;                                                                                      \
        }                                                                                                    \
    } while (0)

#endif
