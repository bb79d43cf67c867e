/* Fuzz harness: the CSV table reader of `viscodea fit` (cli/csv_table.c,
 * measured data), a pure function of the bytes.
 *
 * Properties, for every input: no crash, leak or undefined behaviour;
 * status 0, -1 or -2; a refusal is one line that starts with the label and
 * leaves no table; an accepted table has at least one column, distinct
 * non-empty names that cli_csv_column() finds again, finite values, and
 * data rows on increasing lines after the header. */
#include <math.h>
#include <string.h>

#include "csv_table.h"
#include "fuzz.h"

static const char LABEL[] = "data.csv";

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  cli_csv_table *t = NULL;
  char msg[1024];
  msg[0] = '\0';
  const int rc = cli_csv_parse((const char *)data, size, LABEL, &t, msg, sizeof msg);
  FUZZ_ASSERT(rc == 0 || rc == -1 || rc == -2);
  if (rc != 0) {
    FUZZ_ASSERT(t == NULL);
    if (rc == -1) {
      FUZZ_ASSERT(strncmp(msg, LABEL, sizeof LABEL - 1) == 0);
      FUZZ_ASSERT(strchr(msg, '\n') == NULL);
    }
    return 0;
  }
  FUZZ_ASSERT(t != NULL && t->n_cols >= 1);
  for (size_t c = 0; c < t->n_cols; c++) {
    FUZZ_ASSERT(t->names[c] != NULL && t->names[c][0] != '\0');
    FUZZ_ASSERT(cli_csv_column(t, t->names[c]) == (int)c);
  }
  int prev = t->header_line;
  FUZZ_ASSERT(prev >= 1);
  for (size_t r = 0; r < t->n_rows; r++) {
    FUZZ_ASSERT(t->lines[r] > prev);
    prev = t->lines[r];
    for (size_t c = 0; c < t->n_cols; c++) {
      FUZZ_ASSERT(isfinite(t->values[r * t->n_cols + c]));
    }
  }
  cli_csv_free(t);
  return 0;
}
