/* The checks of the C test programs: each counts, and a failed one prints
 * where and what. Each program prints "N checks, M failed" at the end. */
#ifndef CHUTEDYN_TESTS_C_CHECK_H
#define CHUTEDYN_TESTS_C_CHECK_H

#include <stdio.h>

static int checks = 0, failures = 0;

#define CHECK(cond)                                                            \
  do {                                                                         \
    ++checks;                                                                  \
    if (!(cond)) {                                                             \
      ++failures;                                                              \
      fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
    }                                                                          \
  } while (0)

/* A call's status against the expected one, named on failure (needs
 * chutedyn_status_name from the C API). */
#define CHECK_STATUS(expr, expected)                                                      \
  do {                                                                                    \
    const chutedyn_status got_ = (expr);                                                  \
    ++checks;                                                                             \
    if (got_ != (expected)) {                                                             \
      ++failures;                                                                         \
      fprintf(stderr, "%s:%d: %s gave %d (%s), expected %s\n", __FILE__, __LINE__, #expr, \
              (int)got_, chutedyn_status_name(got_), #expected);                          \
    }                                                                                     \
  } while (0)

#endif /* CHUTEDYN_TESTS_C_CHECK_H */
