/* A small, strict reader of numeric CSV tables (measured data for
 * `viscodea fit`). A pure function: bytes in, a table or one diagnostic
 * out; no I/O, no global state, so it can be fuzzed on its own.
 *
 * Accepted input:
 *   - UTF-8 text, optional byte-order mark, LF or CRLF line ends;
 *   - blank lines and lines whose first non-blank character is '#' are
 *     skipped anywhere (exported data often carry such notes);
 *   - the first other line is the header: comma-separated column names,
 *     each optionally in double quotes (no quotes or commas inside),
 *     blanks around names ignored; names non-empty and distinct;
 *   - every following line has exactly as many comma-separated cells,
 *     each a finite number in C syntax (strtod; "nan", "inf" and empty
 *     cells are refused), blanks around a cell ignored.
 * Everything else is an error naming LABEL:LINE and what was expected. */
#ifndef VISCODEA_CLI_CSV_TABLE_H
#define VISCODEA_CLI_CSV_TABLE_H

#include <stddef.h>

typedef struct cli_csv_table {
  size_t n_cols;
  char **names;   /* n_cols column names, as in the header (quotes removed) */
  size_t n_rows;  /* data rows */
  double *values; /* n_rows x n_cols, row-major */
  int *lines;     /* 1-based line in the input of each data row */
  int header_line;
} cli_csv_table;

/* Parses len bytes of text (need not be NUL-terminated). On success
 * returns 0 and *out (the caller frees with cli_csv_free()). On error
 * returns -1, *out = NULL and msg holds "LABEL:LINE: reason" (or
 * "LABEL: reason" when no line applies); -2 when out of memory. label is
 * what messages call the input (the file's path). */
int cli_csv_parse(const char *text, size_t len, const char *label, cli_csv_table **out, char *msg, size_t n);

void cli_csv_free(cli_csv_table *t);

/* Index of the column named name (exact match), or -1. */
int cli_csv_column(const cli_csv_table *t, const char *name);

#endif /* VISCODEA_CLI_CSV_TABLE_H */
