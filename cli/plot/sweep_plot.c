/* The figure of `viscodea sweep --plot`: see sweep_plot.h. */
#include "plot/sweep_plot.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot/figures.h"

/* Value i of axis a as a number; NaN when it is a name. */
static double axis_number(const vsc_sweep *sw, int a, int i) {
  char buf[VSC_SWEEP_VALUE_MAX];
  const char *text = vsc_sweep_axis_value(sw, a, i, buf, sizeof buf);
  char *end = NULL;
  errno = 0;
  const double v = text ? strtod(text, &end) : NAN;
  return (text && end != text && *end == '\0' && errno != ERANGE && isfinite(v)) ? v : NAN;
}

static int axis_numeric(const vsc_sweep *sw, int a) {
  for (int i = 0; i < vsc_sweep_axis_size(sw, a); i++) {
    if (isnan(axis_number(sw, a, i))) {
      return 0;
    }
  }
  return 1;
}

/* A numeric column of the sweep's CSV: a number or a whole number of
 * VSC_GROUP_SWEEP, the optional ones (energies, critical voltages) only
 * when in extras. */
static int plottable(const vsc_field_desc *f, int extras) {
  return (f->type == VSC_TYPE_REAL || f->type == VSC_TYPE_COUNT) &&
         !(f->flags & (VSC_FIELD_ENERGY | VSC_FIELD_STABILITY) & ~extras);
}

/* The axes: x_key (NULL: the first varied key with two or more values, a
 * numeric one before names) on x, the other key with several values as
 * the lines (or the heat map's y). 0, or -1 with msg. */
static int choose_axes(sweep_plot *pl, const vsc_sweep *sw, const char *x_key, char *msg, size_t n) {
  /* the keys with more than one value */
  int dims[VSC_SWEEP_MAX_AXES], n_dims = 0;
  for (int a = 0; a < vsc_sweep_n_axes(sw); a++) {
    if (vsc_sweep_axis_size(sw, a) >= 2) {
      dims[n_dims++] = a;
    }
  }
  if (n_dims > 2) {
    snprintf(msg, n,
             "--plot draws against one or two varied keys; this sweep varies %d keys with more than one "
             "value (write the CSV with -o and plot it, or fix all but two with --set)",
             n_dims);
    return -1;
  }
  if (x_key != NULL) {
    pl->x_axis = -1;
    for (int a = 0; a < vsc_sweep_n_axes(sw); a++) {
      if (strcmp(vsc_sweep_axis_key(sw, a), x_key) == 0) {
        pl->x_axis = a;
      }
    }
    if (pl->x_axis < 0) {
      snprintf(msg, n, "--plot-x %s: not a key this sweep varies (give one of its --vary keys)", x_key);
      return -1;
    }
    for (int d = 0; d < n_dims; d++) {
      pl->s_axis = dims[d] != pl->x_axis ? dims[d] : pl->s_axis;
    }
  } else {
    pl->x_axis = n_dims > 0 ? dims[0] : 0;
    pl->s_axis = n_dims > 1 ? dims[1] : -1;
    if (pl->s_axis >= 0) {
      const int xn = axis_numeric(sw, pl->x_axis), sn = axis_numeric(sw, pl->s_axis);
      /* numbers on x rather than names; the key with fewer values as the lines */
      const int swap = (!xn && sn) || (xn == sn && vsc_sweep_axis_size(sw, pl->s_axis) > CLI_SWEEP_MAX_LINES &&
                                       vsc_sweep_axis_size(sw, pl->x_axis) <= CLI_SWEEP_MAX_LINES);
      if (swap) {
        const int t = pl->x_axis;
        pl->x_axis = pl->s_axis;
        pl->s_axis = t;
      }
    }
  }
  return 0;
}

int sweep_plot_init(sweep_plot *pl, const vsc_sweep *sw, int extras, const char *y_name, const char *x_key, char *msg,
                    size_t n) {
  memset(pl, 0, sizeof *pl);
  pl->sweep = sw;
  pl->s_axis = -1;
  const char *want = y_name ? y_name : CLI_SWEEP_PLOT_DEFAULT_Y;
  char names[1024] = "";
  size_t used = 0;
  for (int k = 0; k < vsc_schema_n_fields(VSC_GROUP_SWEEP); k++) {
    const vsc_field_desc *f = vsc_schema_field(VSC_GROUP_SWEEP, k);
    if (!plottable(f, extras)) {
      continue;
    }
    if (strcmp(f->column, want) == 0) {
      pl->y = f;
    }
    used += (size_t)snprintf(names + used, used < sizeof names ? sizeof names - used : 0, "%s%s", used ? ", " : "",
                             f->column);
  }
  if (pl->y == NULL) {
    snprintf(msg, n, "--plot-y %s: not a result column of this sweep; one of: %s", want, names);
    return -1;
  }
  const long n_cases = vsc_sweep_n_cases(sw);
  if (n_cases > CLI_SWEEP_PLOT_MAX_CASES) {
    snprintf(msg, n, "--plot: %ld cases; a plot shows at most %ld (write the CSV with -o and plot a part of it)",
             n_cases, CLI_SWEEP_PLOT_MAX_CASES);
    return -1;
  }
  if (choose_axes(pl, sw, x_key, msg, n) != 0) {
    return -1;
  }
  pl->heat = pl->s_axis >= 0 && vsc_sweep_axis_size(sw, pl->s_axis) > CLI_SWEEP_MAX_LINES;
  const size_t cases = (size_t)n_cases;
  pl->value = malloc(cases * sizeof *pl->value);
  pl->status = malloc(cases);
  if (pl->value == NULL || pl->status == NULL) {
    sweep_plot_free(pl);
    snprintf(msg, n, "--plot: out of memory");
    return -1;
  }
  for (size_t c = 0; c < cases; c++) {
    pl->value[c] = NAN;
    pl->status[c] = -2;
  }
  return 0;
}

void sweep_plot_free(sweep_plot *pl) {
  free(pl->value);
  free(pl->status);
  pl->value = NULL;
  pl->status = NULL;
}

void sweep_plot_record(sweep_plot *pl, long case_index, const vsc_sweep_row *row) {
  if (pl->value == NULL || case_index < 0 || case_index >= vsc_sweep_n_cases(pl->sweep)) {
    return;
  }
  pl->value[case_index] = vsc_schema_number(pl->y, row);
  pl->status[case_index] = row->status == VSC_OK ? 0 : (row->status == VSC_INSTABILITY ? 1 : -1);
}

/* ---- the figure ---------------------------------------------------------- */

/* The case with axis x at index i and axis s at index j (the other axes
 * have one value). */
static long case_of(const vsc_sweep *sw, int x_axis, int i, int s_axis, int j) {
  long c = 0;
  for (int a = 0; a < vsc_sweep_n_axes(sw); a++) {
    const int k = a == x_axis ? i : (a == s_axis ? j : 0);
    c = c * vsc_sweep_axis_size(sw, a) + k;
  }
  return c;
}

static char *copy_text(const char *text) {
  const size_t len = strlen(text);
  char *out = malloc(len + 1);
  if (out != NULL) {
    memcpy(out, text, len + 1);
  }
  return out;
}

/* The order of an axis' values on the plot: ascending numbers, or the
 * names as given. pos[k]: the plotted position of value order[k]. Returns
 * 1 for numbers, 0 for names. */
static int axis_layout(const vsc_sweep *sw, int a, int *order, double *pos) {
  const int numeric = axis_numeric(sw, a);
  const int n = vsc_sweep_axis_size(sw, a);
  for (int k = 0; k < n; k++) {
    order[k] = k;
  }
  if (numeric) {
    /* insertion sort: a few values */
    for (int k = 1; k < n; k++) {
      const int v = order[k];
      int m = k;
      while (m > 0 && axis_number(sw, a, order[m - 1]) > axis_number(sw, a, v)) {
        order[m] = order[m - 1];
        m--;
      }
      order[m] = v;
    }
  }
  for (int k = 0; k < n; k++) {
    pos[k] = numeric ? axis_number(sw, a, order[k]) : (double)k;
  }
  return numeric;
}

/* The column's axis label: its name and unit (the schema's), kV for
 * voltages from 1 kV; returns the factor from the field's unit. */
static double value_label(const vsc_field_desc *f, double top, char *out, size_t n) {
  if (strcmp(f->unit, "V") == 0 && top >= 1000.0) {
    snprintf(out, n, "%s [kV]", f->name);
    return 1e-3;
  }
  if (strcmp(f->unit, "J/m^3") == 0) {
    snprintf(out, n, "%s [J/m³]", f->name);
  } else {
    snprintf(out, n, "%s [%s]", f->name, *f->unit ? f->unit : "-");
  }
  return 1.0;
}

typedef struct layout_axis {
  int axis;
  int n;
  int *order;
  double *pos;
  char **names; /* NULL when numeric */
} layout_axis;

static void layout_free(layout_axis *l) {
  for (int k = 0; l->names != NULL && k < l->n; k++) {
    free(l->names[k]);
  }
  free(l->names);
  free(l->order);
  free(l->pos);
  memset(l, 0, sizeof *l);
}

/* The plotted order and positions of an axis (axis < 0: one series
 * without a key), and its names when its values are not numbers. 0, or -1
 * when out of memory (free with layout_free either way). */
static int layout_make(const vsc_sweep *sw, int axis, layout_axis *l) {
  memset(l, 0, sizeof *l);
  l->axis = axis;
  l->n = axis >= 0 ? vsc_sweep_axis_size(sw, axis) : 1;
  l->order = calloc((size_t)l->n, sizeof *l->order);
  l->pos = calloc((size_t)l->n, sizeof *l->pos);
  if (l->order == NULL || l->pos == NULL) {
    return -1;
  }
  if (axis < 0 || axis_layout(sw, axis, l->order, l->pos)) {
    return 0;
  }
  l->names = calloc((size_t)l->n, sizeof *l->names);
  if (l->names == NULL) {
    return -1;
  }
  for (int k = 0; k < l->n; k++) {
    char buf[VSC_SWEEP_VALUE_MAX];
    l->names[k] = copy_text(vsc_sweep_axis_value(sw, axis, l->order[k], buf, sizeof buf));
    if (l->names[k] == NULL) {
      return -1;
    }
  }
  return 0;
}

/* The lines: one per value of the series axis, with the cases that ended
 * at an instability or failed marked in the line's colour. */
static int draw_lines(cli_figure *fig, const sweep_plot *pl, const layout_axis *lx, const layout_axis *ls, double scale,
                      long counts[3], int *on_edge) {
  const vsc_sweep *sw = pl->sweep;
  double *buf = malloc(8 * (size_t)lx->n * sizeof *buf);
  if (buf == NULL) {
    return -1;
  }
  double *x = buf, *y = buf + lx->n, *ix = buf + 2 * lx->n, *iy = buf + 3 * lx->n, *fx = buf + 4 * lx->n,
         *fy = buf + 5 * lx->n, *ex = buf + 6 * lx->n, *ey = buf + 7 * lx->n;
  int ok = 1;
  for (int j = 0; ok && j < ls->n; j++) {
    int ni = 0, nf = 0, ne = 0;
    for (int i = 0; i < lx->n; i++) {
      const long c = case_of(sw, lx->axis, lx->order[i], ls->axis, ls->axis >= 0 ? ls->order[j] : 0);
      x[i] = lx->pos[i];
      y[i] = scale * pl->value[c];
      if (pl->status[c] == 1) {
        ix[ni] = x[i];
        iy[ni++] = y[i];
        *on_edge |= !isfinite(y[i]);
      } else if (pl->status[c] == -1) {
        fx[nf] = x[i];
        fy[nf++] = NAN;
        *on_edge = 1;
      } else if (pl->status[c] == 0 && !isfinite(y[i])) {
        /* ran, but has no value (e.g. no limit cycle) */
        ex[ne] = x[i];
        ey[ne++] = NAN;
        *on_edge = 1;
      }
    }
    counts[0] += ni;
    counts[1] += nf;
    counts[2] += ne;
    char label[96 + VSC_SWEEP_VALUE_MAX + 64];
    char vbuf[VSC_SWEEP_VALUE_MAX];
    if (ls->axis >= 0) {
      snprintf(label, sizeof label, "%s = %s", vsc_sweep_axis_key(sw, ls->axis),
               vsc_sweep_axis_value(sw, ls->axis, ls->order[j], vbuf, sizeof vbuf));
    }
    const int style = cli_panel_series(fig, 0, ls->axis >= 0 ? label : NULL, x, y, (size_t)lx->n,
                                       CLI_PLOT_LINE | CLI_PLOT_MARKERS);
    ok = style >= 0 && (ni == 0 || cli_panel_marks(fig, 0, NULL, ix, iy, (size_t)ni, CLI_MARK_CROSS, style) == 0) &&
         (nf == 0 || cli_panel_marks(fig, 0, NULL, fx, fy, (size_t)nf, CLI_MARK_FAILED, style) == 0) &&
         (ne == 0 || cli_panel_marks(fig, 0, NULL, ex, ey, (size_t)ne, CLI_MARK_EMPTY, style) == 0);
  }
  free(buf);
  return ok ? 0 : -1;
}

/* The heat map over both axes, the marks at their cells' centres. */
static int draw_heat(cli_figure *fig, const sweep_plot *pl, const layout_axis *lx, const layout_axis *ls, double scale,
                     const char *zlabel, long counts[3]) {
  const vsc_sweep *sw = pl->sweep;
  const size_t cells = (size_t)lx->n * (size_t)ls->n;
  double *z = malloc(cells * sizeof *z);
  double *mx = malloc(2 * cells * sizeof *mx);
  double *my = malloc(2 * cells * sizeof *my);
  int ok = z && mx && my;
  size_t ni = 0, nf = 0;
  for (int j = 0; ok && j < ls->n; j++) {
    for (int i = 0; i < lx->n; i++) {
      const long c = case_of(sw, lx->axis, lx->order[i], ls->axis, ls->order[j]);
      z[(size_t)j * lx->n + i] = scale * pl->value[c];
      if (pl->status[c] == 1) {
        mx[ni] = lx->pos[i];
        my[ni++] = ls->pos[j];
      } else if (pl->status[c] == -1) {
        mx[cells + nf] = lx->pos[i];
        my[cells + nf++] = ls->pos[j];
      } else if (!isfinite(pl->value[c])) {
        counts[2]++;
      }
    }
  }
  ok = ok && cli_panel_heatmap(fig, 0, lx->pos, (size_t)lx->n, ls->pos, (size_t)ls->n, z, zlabel) == 0 &&
       (ni == 0 || cli_panel_marks(fig, 0, NULL, mx, my, ni, CLI_MARK_CROSS, -1) == 0) &&
       (nf == 0 || cli_panel_marks(fig, 0, NULL, mx + cells, my + cells, nf, CLI_MARK_FAILED, -1) == 0);
  counts[0] = (long)ni;
  counts[1] = (long)nf;
  free(z);
  free(mx);
  free(my);
  return ok ? 0 : -1;
}

cli_figure *sweep_plot_figure(const sweep_plot *pl, const char *config, const char *const *sets, int n_sets) {
  const vsc_sweep *sw = pl->sweep;
  cli_figure *fig = cli_figure_new(1);
  layout_axis lx, ls;
  const int lx_ok = layout_make(sw, pl->x_axis, &lx) == 0;
  const int ls_ok = layout_make(sw, pl->s_axis, &ls) == 0;
  int ok = fig != NULL && lx_ok && ls_ok;
  const char *column = pl->y->column;
  const long n_cases = vsc_sweep_n_cases(sw);
  double top = 0.0;
  for (long c = 0; c < n_cases; c++) {
    top = isfinite(pl->value[c]) ? fmax(top, fabs(pl->value[c])) : top;
  }
  char ylabel[160];
  const double scale = value_label(pl->y, top, ylabel, sizeof ylabel);
  long counts[3] = {0, 0, 0}; /* instability, failed, no value */
  int on_edge = 0;
  if (ok && pl->heat) {
    ok = draw_heat(fig, pl, &lx, &ls, scale, ylabel, counts) == 0;
  } else if (ok) {
    ok = draw_lines(fig, pl, &lx, &ls, scale, counts, &on_edge) == 0;
  }
  const long n_inst = counts[0], n_failed = counts[1], n_empty = counts[2];
  /* the legend's entries for the marks (drawn in each line's colour) */
  char label[128];
  if (ok && !pl->heat && n_inst > 0) {
    snprintf(label, sizeof label, "ended at an instability (%ld case%s)", n_inst, n_inst == 1 ? "" : "s");
    ok = cli_panel_marks(fig, 0, label, NULL, NULL, 0, CLI_MARK_CROSS, -1) == 0;
  }
  if (ok && !pl->heat && n_failed > 0) {
    snprintf(label, sizeof label, "failed (%ld case%s)", n_failed, n_failed == 1 ? "" : "s");
    ok = cli_panel_marks(fig, 0, label, NULL, NULL, 0, CLI_MARK_FAILED, -1) == 0;
  }
  if (ok && !pl->heat && n_empty > 0) {
    snprintf(label, sizeof label, "ran, no %s (%ld case%s)", column, n_empty, n_empty == 1 ? "" : "s");
    ok = cli_panel_marks(fig, 0, label, NULL, NULL, 0, CLI_MARK_EMPTY, -1) == 0;
  }
  char first[512];
  snprintf(first, sizeof first, "%s: %s over %ld case%s", cli_base_name(config), column, n_cases,
           n_cases == 1 ? "" : "s");
  char title[1400];
  cli_fig_title(title, sizeof title, first, sets, n_sets);
  /* what the marks mean where no legend says it */
  if (pl->heat && (n_inst > 0 || n_failed > 0 || n_empty > 0)) {
    const size_t used = strlen(title);
    snprintf(title + used, sizeof title - used, "\n%s%s%s; white: no value", n_inst ? "✕ ended at an instability" : "",
             n_inst && n_failed ? ", " : "", n_failed ? "⊘ failed" : "");
  } else if (on_edge) {
    const size_t used = strlen(title);
    snprintf(title + used, sizeof title - used, "\non the bottom edge: cases without a value");
  }
  const char *xkey = vsc_sweep_axis_key(sw, pl->x_axis);
  ok = ok && cli_panel_labels(fig, 0, title, xkey, pl->heat ? vsc_sweep_axis_key(sw, pl->s_axis) : ylabel) == 0;
  if (ok && lx.names != NULL) {
    ok = cli_panel_axis_names(fig, 0, 'x', (const char *const *)lx.names, (size_t)lx.n) == 0;
  }
  if (ok && pl->heat && ls.names != NULL) {
    ok = cli_panel_axis_names(fig, 0, 'y', (const char *const *)ls.names, (size_t)ls.n) == 0;
  }
  layout_free(&lx);
  layout_free(&ls);
  if (!ok) {
    cli_figure_free(fig);
    return NULL;
  }
  return fig;
}
