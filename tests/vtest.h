/* A tiny test harness: checks count failures, the exit code reports them. */
#ifndef VTEST_H
#define VTEST_H

#include <math.h>
#include <stdio.h>

static int vtest_failures = 0;
static int vtest_checks = 0;

#define CHECK(cond)                                                            \
  do {                                                                         \
    vtest_checks++;                                                            \
    if (!(cond)) {                                                             \
      vtest_failures++;                                                        \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
    }                                                                          \
  } while (0)

/* |a - b| <= atol + rtol |b| */
#define CHECK_CLOSE(a, b, rtol, atol)                                                                                 \
  do {                                                                                                                \
    vtest_checks++;                                                                                                   \
    const double va_ = (a), vb_ = (b);                                                                                \
    if (!(fabs(va_ - vb_) <= (atol) + (rtol)*fabs(vb_))) {                                                            \
      vtest_failures++;                                                                                               \
      fprintf(stderr, "%s:%d: CHECK_CLOSE failed: %s = %.17g, %s = %.17g (diff %.3g)\n", __FILE__, __LINE__, #a, va_, \
              #b, vb_, fabs(va_ - vb_));                                                                              \
    }                                                                                                                 \
  } while (0)

#define VTEST_DONE()                                                \
  do {                                                              \
    printf("%d checks, %d failed\n", vtest_checks, vtest_failures); \
    return vtest_failures ? 1 : 0;                                  \
  } while (0)

#endif
