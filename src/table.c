/* The CSV table reader: one grammar for every table the library and its
 * callers read (a voltage trace, a fit's data, `run --data`), and the one
 * rule for column names and units. The grammar and the rule are documented
 * in viscodea.h ("CSV tables"). A pure function of the bytes, fuzzed on its
 * own (tests/fuzz/fuzz_csv.c). */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "input.h"
#include "viscodea/viscodea.h"

/* Longest cell text converted (a number never needs more; longer text is
 * reported instead of copied). */
#define CELL_MAX 128
/* Longest column name kept. */
#define NAME_MAX_LEN 256

/* ---- the quantities the readers know, and their units ------------------- */

typedef struct unit_def {
  const char *unit;
  double to_si;
} unit_def;

typedef struct quantity_def {
  const char *name;
  const unit_def *units; /* NULL-terminated; "" is "no unit" */
  const char *unit_list; /* for messages */
} quantity_def;

/* no unit: SI */
static const unit_def time_units[] = {{"", 1.0}, {"s", 1.0}, {"ms", 1e-3}, {"min", 60.0}, {"h", 3600.0}, {NULL, 0}};
static const unit_def voltage_units[] = {{"", 1.0}, {"V", 1.0}, {"kV", 1e3}, {NULL, 0}};
static const unit_def strain_units[] = {{"", 1.0}, {"-", 1.0}, {"1", 1.0}, {"%", 0.01}, {NULL, 0}};
static const unit_def count_units[] = {{"", 1.0}, {"-", 1.0}, {NULL, 0}};

static const quantity_def quantities[] = {
    {"time", time_units, "none (s), s, ms, min or h"},
    {"voltage", voltage_units, "none (V), V or kV"},
    {"areal_strain", strain_units, "none, -, 1 or %"},
    {"max_strain", strain_units, "none, -, 1 or %"},
    {"cycle", count_units, "none or -"},
};
#define N_QUANTITIES (sizeof quantities / sizeof quantities[0])

static int same_ci(const char *a, const char *b) {
  for (; *a && *b; a++, b++) {
    char x = *a;
    char y = *b;
    x = (x >= 'A' && x <= 'Z') ? (char)(x - 'A' + 'a') : x;
    y = (y >= 'A' && y <= 'Z') ? (char)(y - 'A' + 'a') : y;
    if (x != y) {
      return 0;
    }
  }
  return *a == *b;
}

static const quantity_def *find_quantity(const char *name) {
  for (size_t i = 0; i < N_QUANTITIES; i++) {
    if (strcmp(quantities[i].name, name) == 0) {
      return &quantities[i];
    }
  }
  return NULL;
}

static const unit_def *find_unit(const quantity_def *q, const char *unit) {
  for (const unit_def *u = q->units; u->unit; u++) {
    if (same_ci(u->unit, unit)) {
      return u;
    }
  }
  return NULL;
}

/* 1 when word is a unit of some quantity ("_UNIT" suffixes). */
static int is_unit_word(const char *word) {
  if (word[0] == '\0') {
    return 0;
  }
  for (size_t i = 0; i < N_QUANTITIES; i++) {
    if (find_unit(&quantities[i], word)) {
      return 1;
    }
  }
  return 0;
}

/* ---- the table ---------------------------------------------------------- */

typedef struct column {
  char *name;            /* as written */
  char *quantity;        /* normalised name without its unit */
  char *unit;            /* as written, "" for none */
  double to_si;          /* factor applied to the values (1 for unknown quantities) */
  const quantity_def *q; /* or NULL */
} column;

struct vsc_table {
  char *file;
  size_t n_cols;
  column *cols;
  size_t n_rows;
  double *values; /* n_rows x n_cols */
  int *lines;
  int header_line;
};

void vsc_table_free(vsc_table *t) {
  if (t == NULL) {
    return;
  }
  for (size_t i = 0; i < t->n_cols && t->cols; i++) {
    free(t->cols[i].name);
    free(t->cols[i].quantity);
    free(t->cols[i].unit);
  }
  free(t->cols);
  free(t->values);
  free(t->lines);
  free(t->file);
  free(t);
}

static char *dup_range(const char *b, const char *e) {
  char *p = malloc((size_t)(e - b) + 1);
  if (p) {
    memcpy(p, b, (size_t)(e - b));
    p[e - b] = '\0';
  }
  return p;
}

/* [b, e) trimmed of blanks. */
static void trim(const char **b, const char **e) {
  while (*b < *e && vsc_input_blank(**b)) {
    (*b)++;
  }
  while (*e > *b && vsc_input_blank((*e)[-1])) {
    (*e)--;
  }
}

/* Normalised name: lower case, blanks and '-' as '_', runs of them one. */
static char *normalise(const char *b, const char *e) {
  char *out = malloc((size_t)(e - b) + 1);
  if (out == NULL) {
    return NULL;
  }
  size_t k = 0;
  for (const char *p = b; p < e; p++) {
    char c = *p;
    if (vsc_input_blank(c) || c == '-' || c == '_') {
      if (k > 0 && out[k - 1] != '_') {
        out[k++] = '_';
      }
      continue;
    }
    out[k++] = (c >= 'A' && c <= 'Z') ? (char)(c - 'A' + 'a') : c;
  }
  while (k > 0 && out[k - 1] == '_') {
    k--;
  }
  out[k] = '\0';
  return out;
}

typedef struct parser {
  const char *file;
  vsc_error *err;
  vsc_table *t;
  size_t cap_rows;
} parser;

/* Column c's quantity and unit from its name (the column-name rule). */
static int name_column(parser *ps, column *col, size_t c, int line) {
  const char *b = col->name;
  const char *e = b + strlen(b);
  const char *ub = NULL;
  const char *ue = NULL;
  /* "NAME (UNIT)" or "NAME [UNIT]" */
  if (e > b && (e[-1] == ')' || e[-1] == ']')) {
    const char open = e[-1] == ')' ? '(' : '[';
    const char *o = e - 1;
    while (o > b && *o != open) {
      o--;
    }
    if (*o == open && o > b) {
      ub = o + 1;
      ue = e - 1;
      e = o;
    }
  }
  const char *nb = b;
  const char *ne = e;
  trim(&nb, &ne);
  while (ne > nb && (ne[-1] == '_' || ne[-1] == '-' || vsc_input_blank(ne[-1]))) {
    ne--; /* as normalise() drops them */
  }
  if (ub) {
    trim(&ub, &ue);
  }
  col->quantity = normalise(nb, ne);
  if (col->quantity == NULL) {
    return VSC_ENOMEM;
  }
  if (ub == NULL) {
    /* NAME_UNIT, when UNIT is a unit word: time_s, voltage_kV */
    const char *us = strrchr(col->quantity, '_');
    if (us && us != col->quantity && is_unit_word(us + 1)) {
      /* the unit as written: the same length at the end of the name */
      const size_t ul = strlen(us + 1);
      ub = ne - ul;
      ue = ne;
      col->quantity[us - col->quantity] = '\0';
    }
  }
  col->unit = ub ? dup_range(ub, ue) : dup_range(b, b);
  if (col->unit == NULL) {
    return VSC_ENOMEM;
  }
  col->to_si = 1.0;
  col->q = find_quantity(col->quantity);
  if (col->q == NULL) {
    return VSC_OK;
  }
  const unit_def *u = find_unit(col->q, col->unit);
  if (u == NULL) {
    return vsc_error_at(ps->err, VSC_EFORMAT, "", ps->file, line, "column %zu '%s': unit '%s' of %s is not one of %s",
                        c + 1, col->name, col->unit, col->q->name, col->q->unit_list);
  }
  col->to_si = u->to_si;
  for (size_t k = 0; k < c; k++) {
    if (ps->t->cols[k].q == col->q) {
      return vsc_error_at(ps->err, VSC_EFORMAT, "", ps->file, line,
                          "columns %zu '%s' and %zu '%s' are both %s: keep one", k + 1, ps->t->cols[k].name, c + 1,
                          col->name, col->q->name);
    }
  }
  return VSC_OK;
}

/* 1 when every comma-separated cell of [b, e) is a number: a first line
 * of data, the header missing. */
static int all_numbers(const char *b, const char *e) {
  for (const char *cb = b; cb <= e;) {
    const char *ce = memchr(cb, ',', (size_t)(e - cb));
    ce = ce ? ce : e;
    const char *vb = cb;
    const char *ve = ce;
    trim(&vb, &ve);
    char cell[CELL_MAX];
    char *end = NULL;
    if (ve == vb || ve - vb >= CELL_MAX) {
      return 0;
    }
    memcpy(cell, vb, (size_t)(ve - vb));
    cell[ve - vb] = '\0';
    (void)strtod(cell, &end);
    if (end == cell || *end != '\0') {
      return 0;
    }
    cb = ce + 1;
  }
  return 1;
}

static int parse_header(parser *ps, const char *b, const char *e, int line) {
  vsc_table *t = ps->t;
  size_t cols = 1;
  for (const char *p = b; p < e; p++) {
    cols += *p == ',';
  }
  t->cols = calloc(cols, sizeof *t->cols);
  if (t->cols == NULL) {
    return VSC_ENOMEM;
  }
  t->header_line = line;
  if (all_numbers(b, e)) {
    return vsc_error_at(ps->err, VSC_EFORMAT, "", ps->file, line,
                        "expected a header naming the columns (e.g. time_s,areal_strain), got numbers");
  }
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
      return vsc_error_at(ps->err, VSC_EFORMAT, "", ps->file, line,
                          "header column %zu: quotes only around a whole name", c + 1);
    }
    if (ne == nb) {
      return vsc_error_at(ps->err, VSC_EFORMAT, "", ps->file, line,
                          "header column %zu has no name (the first line that is not blank or "
                          "'#' is the header: column names separated by commas)",
                          c + 1);
    }
    if (ne - nb > NAME_MAX_LEN) {
      return vsc_error_at(ps->err, VSC_EFORMAT, "", ps->file, line, "header column %zu: name longer than %d characters",
                          c + 1, NAME_MAX_LEN);
    }
    column *col = &t->cols[c];
    t->n_cols = c + 1;
    if ((col->name = dup_range(nb, ne)) == NULL) {
      return VSC_ENOMEM;
    }
    for (size_t k = 0; k < c; k++) {
      if (strcmp(t->cols[k].name, col->name) == 0) {
        return vsc_error_at(ps->err, VSC_EFORMAT, "", ps->file, line, "column '%s' appears twice in the header",
                            col->name);
      }
    }
    const int rc = name_column(ps, col, c, line);
    if (rc != VSC_OK) {
      return rc;
    }
    cb = ce + 1;
  }
  return VSC_OK;
}

static int parse_row(parser *ps, const char *b, const char *e, int line) {
  vsc_table *t = ps->t;
  if (t->n_rows == ps->cap_rows) {
    const size_t cap = ps->cap_rows ? 2 * ps->cap_rows : 256;
    if (cap > SIZE_MAX / sizeof(double) / t->n_cols) {
      return VSC_ENOMEM;
    }
    double *v = realloc(t->values, cap * t->n_cols * sizeof *v);
    if (v == NULL) {
      return VSC_ENOMEM;
    }
    t->values = v;
    int *l = realloc(t->lines, cap * sizeof *l);
    if (l == NULL) {
      return VSC_ENOMEM;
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
      return vsc_error_at(ps->err, VSC_EFORMAT, "", ps->file, line,
                          "%zu cells, but the header (line %d) has %zu columns", got + 1, t->header_line, t->n_cols);
    }
    const char *vb = cb;
    const char *ve = ce;
    trim(&vb, &ve);
    char shown[64];
    vsc_input_excerpt(vb, ve, shown, sizeof shown);
    const char *name = t->cols[c].name;
    if (ve == vb) {
      return vsc_error_at(ps->err, VSC_EFORMAT, "", ps->file, line, "column '%s' is empty: expected a number", name);
    }
    if (ve - vb >= CELL_MAX) {
      return vsc_error_at(ps->err, VSC_EFORMAT, "", ps->file, line, "column '%s': '%s' is not a number", name, shown);
    }
    char cell[CELL_MAX];
    memcpy(cell, vb, (size_t)(ve - vb));
    cell[ve - vb] = '\0';
    errno = 0;
    char *end = NULL;
    const double v = strtod(cell, &end);
    if (end == cell || *end != '\0') {
      return vsc_error_at(ps->err, VSC_EFORMAT, "", ps->file, line, "column '%s': '%s' is not a number", name, shown);
    }
    if (!isfinite(v)) {
      return vsc_error_at(ps->err, VSC_EFORMAT, "", ps->file, line, "column '%s': '%s' is not a finite number", name,
                          shown);
    }
    row[c] = v * t->cols[c].to_si;
    c++;
    if (ce == e) {
      break;
    }
    cb = ce + 1;
  }
  if (c < t->n_cols) {
    return vsc_error_at(ps->err, VSC_EFORMAT, "", ps->file, line,
                        "%zu cell(s), but the header (line %d) has %zu columns (missing '%s')", c, t->header_line,
                        t->n_cols, t->cols[c].name);
  }
  t->lines[t->n_rows++] = line;
  return VSC_OK;
}

int vsc_table_parse(const char *text, size_t len, const char *file_name, vsc_table **out, vsc_error *err) {
  const char *file = file_name ? file_name : "(input)";
  if (out == NULL || (text == NULL && len > 0)) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_table_parse: NULL argument");
  }
  *out = NULL;
  parser ps = {file, err, calloc(1, sizeof(vsc_table)), 0};
  if (ps.t == NULL || (ps.t->file = dup_range(file, file + strlen(file))) == NULL) {
    vsc_table_free(ps.t);
    return vsc_error_set(err, VSC_ENOMEM, "", "%s: out of memory", file);
  }
  size_t pos = 0;
  if (len >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0) {
    pos = 3; /* a UTF-8 byte-order mark */
  }
  int line = 0;
  int rc = VSC_OK;
  while (pos < len && rc == VSC_OK) {
    const char *b = text + pos;
    const char *nl = memchr(b, '\n', len - pos);
    const char *e = nl ? nl : text + len;
    pos = (size_t)(e - text) + (nl ? 1 : 0);
    line++;
    if (line == INT32_MAX) {
      rc = vsc_error_at(err, VSC_EFORMAT, "", file, 0, "too many lines");
      break;
    }
    if (memchr(b, '\0', (size_t)(e - b)) != NULL) {
      rc = vsc_error_at(err, VSC_EFORMAT, "", file, line, "the line contains a NUL byte (is this a text file?)");
      break;
    }
    if (!vsc_input_utf8(b, (size_t)(e - b))) {
      rc = vsc_error_at(err, VSC_EFORMAT, "", file, line, "not UTF-8 text");
      break;
    }
    const char *tb = b;
    const char *te = e;
    trim(&tb, &te);
    if (tb == te || *tb == '#') {
      continue;
    }
    rc = ps.t->cols == NULL ? parse_header(&ps, tb, te, line) : parse_row(&ps, tb, te, line);
  }
  if (rc == VSC_OK && ps.t->cols == NULL) {
    rc = vsc_error_at(err, VSC_EFORMAT, "", file, 0,
                      "no header line: expected column names separated by commas, e.g. 'time,areal_strain'");
  } else if (rc == VSC_OK && ps.t->n_rows == 0) {
    rc = vsc_error_at(err, VSC_EFORMAT, "", file, ps.t->header_line, "a header but no data rows");
  }
  if (rc == VSC_ENOMEM) {
    vsc_error_set(err, VSC_ENOMEM, "", "%s: out of memory", file);
  }
  if (rc != VSC_OK) {
    vsc_table_free(ps.t);
    return rc;
  }
  *out = ps.t;
  return VSC_OK;
}

int vsc_table_read(const char *path, vsc_table **out, vsc_error *err) {
  if (path == NULL || out == NULL) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_table_read: NULL argument");
  }
  *out = NULL;
  char *text = NULL;
  size_t len = 0;
  int rc = vsc_input_read_file(path, VSC_TABLE_MAX_BYTES, "", "", &text, &len, err);
  if (rc == VSC_OK) {
    rc = vsc_table_parse(text, len, path, out, err);
  }
  free(text);
  return rc;
}

size_t vsc_table_rows(const vsc_table *t) { return t ? t->n_rows : 0; }

size_t vsc_table_cols(const vsc_table *t) { return t ? t->n_cols : 0; }

const double *vsc_table_data(const vsc_table *t) { return t ? t->values : NULL; }

const char *vsc_table_column_name(const vsc_table *t, size_t col) {
  return (t && col < t->n_cols) ? t->cols[col].name : NULL;
}

const char *vsc_table_column_unit(const vsc_table *t, size_t col) {
  return (t && col < t->n_cols) ? t->cols[col].unit : NULL;
}

int vsc_table_line(const vsc_table *t, size_t row) {
  if (t == NULL) {
    return 0;
  }
  if (row == (size_t)-1) {
    return t->header_line;
  }
  return row < t->n_rows ? t->lines[row] : 0;
}

const char *vsc_table_file_name(const vsc_table *t) { return t ? t->file : NULL; }

/* "a, b, c": the header's names, for messages. */
static void list_columns(const vsc_table *t, char *out, size_t n) {
  size_t used = 0;
  out[0] = '\0';
  for (size_t i = 0; i < t->n_cols && used + 4 < n; i++) {
    const int w = snprintf(out + used, n - used, "%s%s", i ? ", " : "", t->cols[i].name);
    if (w < 0) {
      break;
    }
    used += (size_t)w;
  }
}

/* Index of quantity's column, or -1. */
static long column_of(const vsc_table *t, const quantity_def *q) {
  for (size_t i = 0; i < t->n_cols; i++) {
    if (t->cols[i].q == q) {
      return (long)i;
    }
  }
  return -1;
}

/* " (did you mean 'areal_strain'? column 'area strain (%)')" when a column
 * is a near miss of the quantity. */
static void near_miss(const vsc_table *t, const quantity_def *q, char *buf, size_t n) {
  buf[0] = '\0';
  for (size_t i = 0; i < t->n_cols; i++) {
    if (t->cols[i].q == NULL && vsc_edit_distance(t->cols[i].quantity, q->name) <= 2) {
      snprintf(buf, n, " (is column '%s' meant to be '%s'? name it so)", t->cols[i].name, q->name);
      return;
    }
  }
}

int vsc_table_find(const vsc_table *t, const char *quantity, size_t *col, vsc_error *err) {
  if (t == NULL || quantity == NULL) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_table_find: NULL argument");
  }
  const quantity_def *q = find_quantity(quantity);
  if (q == NULL) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_table_find: '%s' is not a quantity the reader knows", quantity);
  }
  const long i = column_of(t, q);
  if (i < 0) {
    char cols[256];
    char hint[160];
    list_columns(t, cols, sizeof cols);
    near_miss(t, q, hint, sizeof hint);
    return vsc_error_at(err, VSC_EMISSING, "", t->file, t->header_line, "no '%s' column%s; found: %s", quantity, hint,
                        cols);
  }
  if (col) {
    *col = (size_t)i;
  }
  return VSC_OK;
}

int vsc_table_strain_columns(const vsc_table *t, vsc_fit_data_kind *kind, size_t *x_col, size_t *y_col,
                             size_t *voltage_col, vsc_error *err) {
  if (t == NULL) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_table_strain_columns: NULL table");
  }
  const long tc = column_of(t, find_quantity("time"));
  const long sc = column_of(t, find_quantity("areal_strain"));
  const long cc = column_of(t, find_quantity("cycle"));
  const long mc = column_of(t, find_quantity("max_strain"));
  const long vc = column_of(t, find_quantity("voltage"));
  char cols[256];
  list_columns(t, cols, sizeof cols);
  char hint[160];
  if (cc >= 0 && tc >= 0) {
    return vsc_error_at(err, VSC_EFORMAT, "", t->file, t->header_line,
                        "both 'time' and 'cycle' columns: a file is either a time history (time, areal_strain) or "
                        "per-cycle maxima (cycle, max_strain)");
  }
  long x = -1;
  long y = -1;
  vsc_fit_data_kind k = VSC_FIT_HISTORY;
  if (cc >= 0 || mc >= 0) {
    if (cc < 0 || mc < 0) {
      near_miss(t, find_quantity(cc < 0 ? "cycle" : "max_strain"), hint, sizeof hint);
      return vsc_error_at(err, VSC_EFORMAT, "", t->file, t->header_line,
                          "per-cycle maxima need the columns 'cycle' and 'max_strain'%s; found: %s", hint, cols);
    }
    k = VSC_FIT_CYCLE_MAX;
    x = cc;
    y = mc;
  } else if (tc >= 0 || sc >= 0) {
    if (tc < 0 || sc < 0) {
      near_miss(t, find_quantity(tc < 0 ? "time" : "areal_strain"), hint, sizeof hint);
      return vsc_error_at(err, VSC_EFORMAT, "", t->file, t->header_line,
                          "a time history needs the columns 'time' (or 'time_s', 'time (ms)', ...) and "
                          "'areal_strain'%s; found: %s",
                          hint, cols);
    }
    x = tc;
    y = sc;
  } else {
    near_miss(t, find_quantity("areal_strain"), hint, sizeof hint);
    return vsc_error_at(err, VSC_EFORMAT, "", t->file, t->header_line,
                        "expected the columns 'time,areal_strain' (a time history) or 'cycle,max_strain' "
                        "(per-cycle maxima)%s; found: %s",
                        hint, cols);
  }
  if (kind) {
    *kind = k;
  }
  if (x_col) {
    *x_col = (size_t)x;
  }
  if (y_col) {
    *y_col = (size_t)y;
  }
  if (voltage_col) {
    *voltage_col = (k == VSC_FIT_HISTORY && vc >= 0) ? (size_t)vc : (size_t)-1;
  }
  return VSC_OK;
}
