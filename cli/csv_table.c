/* Strict numeric CSV: see csv_table.h for the accepted format. */
#include "csv_table.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Longest cell text converted (a number never needs more; longer text is
 * reported instead of copied). */
#define CELL_MAX 128
/* Longest column name kept. */
#define NAME_MAX_LEN 256

static int is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

static int failf(char *msg, size_t n, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static int failf(char *msg, size_t n, const char *fmt, ...) {
  if (msg && n) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, n, fmt, ap);
    va_end(ap);
  }
  return -1;
}

void cli_csv_free(cli_csv_table *t) {
  if (t == NULL) {
    return;
  }
  for (size_t i = 0; i < t->n_cols && t->names; i++) {
    free(t->names[i]);
  }
  free(t->names);
  free(t->values);
  free(t->lines);
  free(t);
}

int cli_csv_column(const cli_csv_table *t, const char *name) {
  for (size_t i = 0; t && i < t->n_cols; i++) {
    if (strcmp(t->names[i], name) == 0) {
      return (int)i;
    }
  }
  return -1;
}

/* [b, e) trimmed of blanks. */
static void trim(const char **b, const char **e) {
  while (*b < *e && is_blank(**b)) {
    (*b)++;
  }
  while (*e > *b && is_blank((*e)[-1])) {
    (*e)--;
  }
}

/* A printable excerpt of [b, e) for messages. */
static void excerpt(const char *b, const char *e, char *out, size_t n) {
  size_t k = 0;
  for (const char *p = b; p < e && k + 4 < n && k < 40; p++) {
    const unsigned char c = (unsigned char)*p;
    out[k++] = (c >= 0x20 && c != 0x7f) ? (char)c : '?';
  }
  if (e - b > 40 && k + 4 < n) {
    memcpy(out + k, "...", 3);
    k += 3;
  }
  out[k] = '\0';
}

typedef struct parser {
  const char *label;
  char *msg;
  size_t n;
  cli_csv_table *t;
  size_t cap_rows;
} parser;

static int parse_header(parser *ps, const char *b, const char *e, int line) {
  cli_csv_table *t = ps->t;
  size_t cols = 1;
  for (const char *p = b; p < e; p++) {
    cols += *p == ',';
  }
  t->names = calloc(cols, sizeof *t->names);
  if (t->names == NULL) {
    return -2;
  }
  t->header_line = line;
  const char *cb = b;
  for (size_t c = 0; c < cols; c++) {
    const char *ce = memchr(cb, ',', (size_t)(e - cb));
    if (ce == NULL) {
      ce = e;
    }
    const char *nb = cb;
    const char *ne = ce;
    trim(&nb, &ne);
    if (ne - nb >= 2 && *nb == '"' && ne[-1] == '"') {
      nb++;
      ne--;
    }
    if (memchr(nb, '"', (size_t)(ne - nb)) != NULL) {
      return failf(ps->msg, ps->n, "%s:%d: header column %zu: quotes only around a whole name", ps->label,
                   line, c + 1);
    }
    if (ne == nb) {
      return failf(ps->msg, ps->n,
                   "%s:%d: header column %zu has no name (the first line that is not blank or "
                   "'#' is the header: column names separated by commas)",
                   ps->label, line, c + 1);
    }
    if (ne - nb > NAME_MAX_LEN) {
      return failf(ps->msg, ps->n, "%s:%d: header column %zu: name longer than %d characters", ps->label,
                   line, c + 1, NAME_MAX_LEN);
    }
    t->names[c] = malloc((size_t)(ne - nb) + 1);
    if (t->names[c] == NULL) {
      t->n_cols = c;
      return -2;
    }
    memcpy(t->names[c], nb, (size_t)(ne - nb));
    t->names[c][ne - nb] = '\0';
    t->n_cols = c + 1;
    for (size_t k = 0; k < c; k++) {
      if (strcmp(t->names[k], t->names[c]) == 0) {
        return failf(ps->msg, ps->n, "%s:%d: column '%s' appears twice in the header", ps->label, line,
                     t->names[c]);
      }
    }
    cb = ce + 1;
  }
  return 0;
}

static int parse_row(parser *ps, const char *b, const char *e, int line) {
  cli_csv_table *t = ps->t;
  if (t->n_rows == ps->cap_rows) {
    const size_t cap = ps->cap_rows ? 2 * ps->cap_rows : 256;
    if (cap > SIZE_MAX / sizeof(double) / t->n_cols) {
      return -2;
    }
    double *v = realloc(t->values, cap * t->n_cols * sizeof *v);
    if (v == NULL) {
      return -2;
    }
    t->values = v;
    int *l = realloc(t->lines, cap * sizeof *l);
    if (l == NULL) {
      return -2;
    }
    t->lines = l;
    ps->cap_rows = cap;
  }
  double *row = t->values + t->n_rows * t->n_cols;
  const char *cb = b;
  size_t c = 0;
  for (;;) {
    const char *ce = memchr(cb, ',', (size_t)(e - cb));
    if (ce == NULL) {
      ce = e;
    }
    if (c >= t->n_cols) {
      size_t got = c;
      for (const char *p = cb; p < e; p++) {
        got += *p == ',';
      }
      return failf(ps->msg, ps->n, "%s:%d: %zu cells, but the header (line %d) has %zu columns", ps->label,
                   line, got + 1, t->header_line, t->n_cols);
    }
    const char *vb = cb;
    const char *ve = ce;
    trim(&vb, &ve);
    char shown[64];
    excerpt(vb, ve, shown, sizeof shown);
    if (ve == vb) {
      return failf(ps->msg, ps->n, "%s:%d: column '%s' is empty: expected a number", ps->label, line,
                   t->names[c]);
    }
    if (ve - vb >= CELL_MAX) {
      return failf(ps->msg, ps->n, "%s:%d: column '%s': '%s' is not a number", ps->label, line, t->names[c],
                   shown);
    }
    char cell[CELL_MAX];
    memcpy(cell, vb, (size_t)(ve - vb));
    cell[ve - vb] = '\0';
    errno = 0;
    char *end = NULL;
    const double v = strtod(cell, &end);
    if (end == cell || *end != '\0') {
      return failf(ps->msg, ps->n, "%s:%d: column '%s': '%s' is not a number", ps->label, line, t->names[c],
                   shown);
    }
    if (!isfinite(v)) {
      return failf(ps->msg, ps->n, "%s:%d: column '%s': '%s' is not a finite number", ps->label, line,
                   t->names[c], shown);
    }
    row[c++] = v;
    if (ce == e) {
      break;
    }
    cb = ce + 1;
  }
  if (c < t->n_cols) {
    return failf(ps->msg, ps->n,
                 "%s:%d: %zu cell(s), but the header (line %d) has %zu columns (missing '%s')", ps->label,
                 line, c, t->header_line, t->n_cols, t->names[c]);
  }
  t->lines[t->n_rows++] = line;
  return 0;
}

int cli_csv_parse(const char *text, size_t len, const char *label, cli_csv_table **out, char *msg, size_t n) {
  *out = NULL;
  if (msg && n) {
    msg[0] = '\0';
  }
  parser ps = {label, msg, n, calloc(1, sizeof(cli_csv_table)), 0};
  if (ps.t == NULL) {
    failf(msg, n, "%s: out of memory", label);
    return -2;
  }
  size_t pos = 0;
  if (len >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0) {
    pos = 3;
  }
  int line = 0;
  int rc = 0;
  while (pos < len && rc == 0) {
    const char *b = text + pos;
    const char *nl = memchr(b, '\n', len - pos);
    const char *e = nl ? nl : text + len;
    pos = (size_t)(e - text) + (nl ? 1 : 0);
    line++;
    if (line == INT32_MAX) {
      rc = failf(msg, n, "%s: too many lines", label);
      break;
    }
    if (memchr(b, '\0', (size_t)(e - b)) != NULL) {
      rc = failf(msg, n, "%s:%d: the line contains a NUL byte (is this a text file?)", label, line);
      break;
    }
    const char *tb = b;
    const char *te = e;
    trim(&tb, &te);
    if (tb == te || *tb == '#') {
      continue;
    }
    rc = ps.t->names == NULL ? parse_header(&ps, tb, te, line) : parse_row(&ps, tb, te, line);
  }
  if (rc == 0 && ps.t->names == NULL) {
    rc = failf(msg, n,
               "%s: no header line: expected column names separated by commas, e.g. 'time,areal_strain'",
               label);
  } else if (rc == 0 && ps.t->n_rows == 0) {
    rc = failf(msg, n, "%s:%d: a header but no data rows", label, ps.t->header_line);
  }
  if (rc == -2) {
    failf(msg, n, "%s: out of memory", label);
  }
  if (rc != 0) {
    cli_csv_free(ps.t);
    return rc;
  }
  *out = ps.t;
  return 0;
}
