/* Figures from run results, and measured data: see figures.h. */
#include "plot/figures.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

/* The column of field name of a column group, as a result names it. */
static const char *schema_column(int group, const char *name) {
  const vsc_field_desc *f = vsc_schema_field(group, vsc_schema_find(group, name));
  return f ? f->column : NULL;
}

size_t cli_history_col(const vsc_result *res, const char *name) {
  return vsc_result_history_column(res, schema_column(VSC_GROUP_HISTORY, name));
}

size_t cli_profile_col(const vsc_result *res, const char *name) {
  return vsc_result_profile_column(res, schema_column(VSC_GROUP_PROFILE_COLUMN, name));
}

/* Appends text to out[*used .. n), keeping it terminated. */
static void append(char *out, size_t n, size_t *used, const char *text) {
  if (*used + 1 >= n) {
    return;
  }
  const int w = snprintf(out + *used, n - *used, "%s", text);
  *used = w < 0 ? *used : (*used + (size_t)w < n ? *used + (size_t)w : n - 1);
}

void cli_fig_title(char *out, size_t n, const char *first_line, const char *const *sets, int n_sets) {
  size_t used = 0;
  out[0] = '\0';
  append(out, n, &used, first_line);
  /* the effective overrides: a later --set of the same key wins */
  int shown = 0, left = 0;
  for (int i = 0; i < n_sets; i++) {
    const char *eq = strchr(sets[i], '=');
    const size_t klen = eq ? (size_t)(eq - sets[i]) : strlen(sets[i]);
    int overridden = 0;
    for (int j = i + 1; j < n_sets && !overridden; j++) {
      overridden = strncmp(sets[j], sets[i], klen) == 0 && (sets[j][klen] == '=' || sets[j][klen] == '\0');
    }
    if (overridden) {
      continue;
    }
    /* about one line of text at the subtitle's size */
    if (shown > 0 && used + strlen(sets[i]) + 2 > strlen(first_line) + 1 + CLI_FIG_TITLE_LINE) {
      left++;
      continue;
    }
    append(out, n, &used, shown == 0 ? "\n--set " : ", ");
    append(out, n, &used, sets[i]);
    shown++;
  }
  if (left > 0) {
    char more[48];
    snprintf(more, sizeof more, " and %d more", left);
    append(out, n, &used, more);
  }
}

const char *cli_base_name(const char *path) {
  const char *slash = strrchr(path, '/');
  return slash ? slash + 1 : path;
}

int cli_history_cycle_rows(const vsc_result *res, double period_s, int c, size_t *first, size_t *last) {
  return vsc_result_history_cycle_rows(res, period_s, c, first, last);
}

/* Copies column col of rows [a, b] into a new array. */
static double *column(const vsc_result *res, size_t col, size_t a, size_t b) {
  const size_t cols = vsc_result_history_cols(res);
  const double *d = vsc_result_history_data(res);
  double *out = malloc((b - a + 1) * sizeof *out);
  if (out != NULL) {
    for (size_t i = a; i <= b; i++) {
      out[i - a] = d[i * cols + col];
    }
  }
  return out;
}

static int add_columns(cli_figure *fig, int panel, const vsc_result *res, size_t xcol, size_t a, size_t b,
                       const char *label, int flags) {
  double *x = column(res, xcol, a, b);
  double *y = column(res, cli_history_col(res, "areal_strain"), a, b);
  int rc = -1;
  if (x && y) {
    rc = cli_panel_series(fig, panel, label, x, y, b - a + 1, flags);
  }
  free(x);
  free(y);
  return rc;
}

int cli_fig_strain_history(cli_figure *fig, int panel, const vsc_result *res, const char *label, int flags) {
  const size_t rows = vsc_result_history_rows(res);
  if (rows == 0) {
    return cli_panel_series(fig, panel, label, NULL, NULL, 0, flags);
  }
  return add_columns(fig, panel, res, cli_history_col(res, "time"), 0, rows - 1, label, flags);
}

int cli_fig_strain_voltage(cli_figure *fig, int panel, const vsc_result *res, double period_s, int c, const char *label,
                           int flags) {
  size_t a, b;
  if (cli_history_cycle_rows(res, period_s, c, &a, &b) != 0) {
    return -1;
  }
  return add_columns(fig, panel, res, cli_history_col(res, "voltage"), a, b, label, flags);
}

int cli_fig_maxima(cli_figure *fig, int panel, const vsc_result *res, const char *label, int mark_steady,
                   const char *steady_label) {
  const int n = vsc_result_n_cycles(res);
  double *x = malloc((size_t)(n > 0 ? n : 1) * sizeof *x);
  double *y = malloc((size_t)(n > 0 ? n : 1) * sizeof *y);
  int s = -1;
  if (x && y) {
    for (int i = 0; i < n; i++) {
      const vsc_cycle *c = vsc_result_cycle(res, i);
      x[i] = c->cycle;
      y[i] = c->max_strain;
    }
    s = cli_panel_series(fig, panel, label, x, y, (size_t)n, CLI_PLOT_LINE | CLI_PLOT_MARKERS);
  }
  free(x);
  free(y);
  const vsc_steady *st = vsc_result_steady(res);
  if (s >= 0 && mark_steady && st->found && cli_panel_hline(fig, panel, st->max_strain, steady_label, s) != 0) {
    return -1;
  }
  return s;
}

/* ---- measured data --------------------------------------------------- */

void cli_measured_free(cli_measured *m) {
  free(m->x);
  free(m->y);
  memset(m, 0, sizeof *m);
}

int cli_measured_load(const char *path, cli_measured *m) {
  memset(m, 0, sizeof *m);
  vsc_error err;
  memset(&err, 0, sizeof err);
  vsc_table *t = NULL;
  size_t xc = 0;
  size_t yc = 0;
  int rc = vsc_table_read(path, &t, &err);
  if (rc == VSC_OK) {
    rc = vsc_table_strain_columns(t, &m->kind, &xc, &yc, NULL, &err);
  }
  if (rc != VSC_OK) {
    vsc_table_free(t);
    cli_print_error("--data: ", &err);
    return cli_exit_for_status(rc);
  }
  const size_t rows = vsc_table_rows(t);
  const size_t cols = vsc_table_cols(t);
  const double *d = vsc_table_data(t);
  m->x = malloc(rows * sizeof *m->x);
  m->y = malloc(rows * sizeof *m->y);
  if (m->x == NULL || m->y == NULL) {
    vsc_table_free(t);
    cli_measured_free(m);
    cli_errorf("--data %s: out of memory", path);
    return CLI_EXIT_NUMERIC;
  }
  for (size_t i = 0; i < rows; i++) {
    m->x[i] = d[i * cols + xc];
    m->y[i] = d[i * cols + yc];
  }
  m->n = rows;
  vsc_table_free(t);
  return CLI_EXIT_OK;
}
