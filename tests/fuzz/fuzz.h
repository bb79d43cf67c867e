/* Shared by the fuzz harnesses (tests/fuzz/fuzz_NAME.c).
 *
 * A harness defines LLVMFuzzerTestOneInput() and nothing else; it is built
 * twice: with libFuzzer (clang -fsanitize=fuzzer, `make fuzz`), and in every
 * ordinary build with replay.c, which feeds it the files of its seed corpus
 * and of its regression inputs, as the ctest fuzz_replay_NAME. */
#ifndef VISCODEA_FUZZ_H
#define VISCODEA_FUZZ_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* A property the code must have for every input. Failing it aborts, which
 * libFuzzer records as a crash with its input, like a sanitizer error. */
#define FUZZ_ASSERT(cond)                                                            \
  do {                                                                               \
    if (!(cond)) {                                                                   \
      fprintf(stderr, "%s:%d: FUZZ_ASSERT failed: %s\n", __FILE__, __LINE__, #cond); \
      abort();                                                                       \
    }                                                                                \
  } while (0)

#endif /* VISCODEA_FUZZ_H */
