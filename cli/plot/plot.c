/* Plots with PLplot: see plot.h.
 *
 * PLplot keeps global state and ends the process on a fatal error
 * (plexit); everything that could make it fail is checked here first (the
 * driver is installed, the temporary file can be created), and its exit
 * handler turns such an exit into the I/O status with a message. PLplot
 * writes only to stderr, so a command's stdout (--json) stays clean. */
#include "plot/plot.h"

#include <math.h>
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "io/atomic_file.h"
#include "plot/plplot_dl.h"

typedef struct series {
  char *label; /* PLplot-escaped, or NULL */
  double *x, *y;
  size_t n;
  int flags;
  int style; /* colour, marker and line style index; -1: black */
  int hline; /* 1: a horizontal reference line at yline */
  double yline;
  int mark; /* MARK_FLAG series: the cli_mark_shape */
} series;

/* A heat map's grid (cli_panel_heatmap). */
typedef struct heat {
  double *x, *y, *z; /* nx, ny, nx * ny */
  size_t nx, ny;
  char *zlabel;
} heat;

typedef struct panel {
  char *title, *xlabel, *ylabel;
  series *s;
  int n_s, cap;
  int n_styles; /* data series so far: the next one's style */
  double xr[2], yr[2];
  int fixed_x, fixed_y;
  double yspan_min;
  cli_legend_pos legend;
  int x_integer;
  char **names[2]; /* categorical x, y tick labels, or NULL */
  size_t n_names[2];
  double weight; /* relative height; 0 means 1 */
  heat *heat;
} panel;

struct cli_figure {
  int n_panels;
  panel p[CLI_PLOT_MAX_PANELS];
};

/* Okabe-Ito colours (colour-blind safe) in the order series use them:
 * blue, vermillion, bluish green, reddish purple, orange, sky blue, then
 * a brown and a dark grey. The markers and line styles below, not the
 * colours alone, keep series apart in grey. */
static const unsigned char palette[][3] = {{0, 114, 178}, {213, 94, 0},   {0, 158, 115}, {204, 121, 167},
                                           {230, 159, 0}, {86, 180, 233}, {120, 90, 20}, {60, 60, 60}};
#define N_PALETTE ((int)(sizeof palette / sizeof palette[0]))
#define COL_BG 0
#define COL_FG 1
#define COL_GRID 2
#define COL_SERIES 3
/* Filled and open shapes alternate so that neighbours differ in grey. */
static const char *const markers[] = {"●", "■", "▲", "◆", "▼", "○", "□", "△"};
#define N_MARKERS ((int)(sizeof markers / sizeof markers[0]))
/* PLplot's built-in line styles: 1 solid, 3 long dashes, 4 long dash
 * short gap, 5 dash-dot, 2 short dashes... */
static const int line_styles[] = {1, 3, 5, 4, 2, 6, 7, 8};
#define N_LINE_STYLES ((int)(sizeof line_styles / sizeof line_styles[0]))

#define TEXT_SCALE 0.9     /* legend text, relative to the tick labels */
#define COLOUR_BAR_W 0.025 /* colour bar width, fraction of the page */
#define COLOUR_BAR_GAP 0.02
#define LEGEND_GAP 0.015 /* between the axes and a legend outside them, fraction of the viewport */

cli_figure *cli_figure_new(int n_panels) {
  if (n_panels < 1 || n_panels > CLI_PLOT_MAX_PANELS) {
    return NULL;
  }
  cli_figure *fig = calloc(1, sizeof *fig);
  if (fig != NULL) {
    fig->n_panels = n_panels;
  }
  return fig;
}

void cli_figure_free(cli_figure *fig) {
  if (fig == NULL) {
    return;
  }
  for (int i = 0; i < fig->n_panels; i++) {
    panel *p = &fig->p[i];
    free(p->title);
    free(p->xlabel);
    free(p->ylabel);
    for (int k = 0; k < p->n_s; k++) {
      free(p->s[k].label);
      free(p->s[k].x);
      free(p->s[k].y);
    }
    free(p->s);
    for (int a = 0; a < 2; a++) {
      for (size_t k = 0; k < p->n_names[a]; k++) {
        free(p->names[a][k]);
      }
      free(p->names[a]);
    }
    if (p->heat != NULL) {
      free(p->heat->x);
      free(p->heat->y);
      free(p->heat->z);
      free(p->heat->zlabel);
      free(p->heat);
    }
  }
  free(fig);
}

/* A copy with PLplot's escape character '#' doubled, so text is literal. */
static char *escaped(const char *text) {
  if (text == NULL) {
    return NULL;
  }
  size_t len = 0;
  for (const char *c = text; *c; c++) {
    len += (*c == '#') ? 2 : 1;
  }
  char *out = malloc(len + 1);
  if (out == NULL) {
    return NULL;
  }
  char *o = out;
  for (const char *c = text; *c; c++) {
    if (*c == '#') {
      *o++ = '#';
    }
    *o++ = *c;
  }
  *o = '\0';
  return out;
}

static panel *get_panel(cli_figure *fig, int i) {
  return (fig != NULL && i >= 0 && i < fig->n_panels) ? &fig->p[i] : NULL;
}

int cli_panel_labels(cli_figure *fig, int i, const char *title, const char *xlabel, const char *ylabel) {
  panel *p = get_panel(fig, i);
  if (p == NULL) {
    return -1;
  }
  free(p->title);
  free(p->xlabel);
  free(p->ylabel);
  p->title = escaped(title ? title : "");
  p->xlabel = escaped(xlabel ? xlabel : "");
  p->ylabel = escaped(ylabel ? ylabel : "");
  return (p->title && p->xlabel && p->ylabel) ? 0 : -1;
}

static series *new_series(panel *p) {
  if (p->n_s == p->cap) {
    const int cap = p->cap ? 2 * p->cap : 8;
    series *s = realloc(p->s, (size_t)cap * sizeof *s);
    if (s == NULL) {
      return NULL;
    }
    p->s = s;
    p->cap = cap;
  }
  series *s = &p->s[p->n_s];
  memset(s, 0, sizeof *s);
  return s;
}

/* A new series of panel i with a copy of label and of the n points; NULL
 * when out of memory. The caller sets its kind and style, then counts it
 * (p->n_s++). */
static series *points_series(cli_figure *fig, int i, const char *label, const double *x, const double *y, size_t n) {
  panel *p = get_panel(fig, i);
  series *s = p ? new_series(p) : NULL;
  if (s == NULL) {
    return NULL;
  }
  s->label = escaped(label);
  s->x = malloc((n ? n : 1) * sizeof *s->x);
  s->y = malloc((n ? n : 1) * sizeof *s->y);
  if ((label && !s->label) || !s->x || !s->y) {
    free(s->label);
    free(s->x);
    free(s->y);
    return NULL;
  }
  if (n > 0) {
    memcpy(s->x, x, n * sizeof *x);
    memcpy(s->y, y, n * sizeof *y);
  }
  s->n = n;
  return s;
}

int cli_panel_series(cli_figure *fig, int i, const char *label, const double *x, const double *y, size_t n, int flags) {
  series *s = points_series(fig, i, label, x, y, n);
  if (s == NULL) {
    return -1;
  }
  panel *p = get_panel(fig, i);
  s->flags = flags ? flags : CLI_PLOT_LINE;
  s->style = p->n_styles++;
  p->n_s++;
  return s->style;
}

int cli_panel_hline(cli_figure *fig, int i, double y, const char *label, int like_series) {
  panel *p = get_panel(fig, i);
  series *s = p ? new_series(p) : NULL;
  if (s == NULL) {
    return -1;
  }
  s->label = escaped(label);
  if (label && !s->label) {
    return -1;
  }
  s->hline = 1;
  s->yline = y;
  s->flags = CLI_PLOT_LINE;
  s->style = like_series;
  p->n_s++;
  return 0;
}

/* Internal flag: a series of two points drawn as a vertical bracket. */
#define BRACKET_FLAG 0x100

int cli_panel_bracket(cli_figure *fig, int i, double x, double y0, double y1, int like_series) {
  panel *p = get_panel(fig, i);
  series *s = p ? new_series(p) : NULL;
  if (s == NULL) {
    return -1;
  }
  s->x = malloc(2 * sizeof *s->x);
  s->y = malloc(2 * sizeof *s->y);
  if (!s->x || !s->y) {
    free(s->x);
    free(s->y);
    return -1;
  }
  s->x[0] = s->x[1] = x;
  s->y[0] = y0;
  s->y[1] = y1;
  s->n = 2;
  s->flags = BRACKET_FLAG;
  s->style = like_series;
  p->n_s++;
  return 0;
}

/* Internal flags: special markers (cli_panel_marks) and a vertical line. */
#define MARK_FLAG 0x200
#define VLINE_FLAG 0x400

int cli_panel_marks(cli_figure *fig, int i, const char *label, const double *x, const double *y, size_t n,
                    cli_mark_shape shape, int like_series) {
  series *s = points_series(fig, i, label, x, y, n);
  if (s == NULL) {
    return -1;
  }
  s->flags = MARK_FLAG;
  s->mark = (int)shape;
  s->style = like_series;
  get_panel(fig, i)->n_s++;
  return 0;
}

int cli_panel_vline(cli_figure *fig, int i, double x) {
  panel *p = get_panel(fig, i);
  series *s = p ? new_series(p) : NULL;
  if (s == NULL) {
    return -1;
  }
  s->x = malloc(sizeof *s->x);
  s->y = malloc(sizeof *s->y);
  if (!s->x || !s->y) {
    free(s->x);
    free(s->y);
    return -1;
  }
  s->x[0] = x;
  s->y[0] = NAN;
  s->n = 1;
  s->flags = VLINE_FLAG;
  s->style = -1;
  p->n_s++;
  return 0;
}

static double *copy_doubles(const double *v, size_t n) {
  double *out = malloc((n ? n : 1) * sizeof *out);
  if (out != NULL && n > 0) {
    memcpy(out, v, n * sizeof *v);
  }
  return out;
}

int cli_panel_heatmap(cli_figure *fig, int i, const double *x, size_t nx, const double *y, size_t ny, const double *z,
                      const char *zlabel) {
  panel *p = get_panel(fig, i);
  if (p == NULL || p->heat != NULL || nx == 0 || ny == 0) {
    return -1;
  }
  heat *h = calloc(1, sizeof *h);
  if (h == NULL) {
    return -1;
  }
  h->x = copy_doubles(x, nx);
  h->y = copy_doubles(y, ny);
  h->z = copy_doubles(z, nx * ny);
  h->zlabel = escaped(zlabel ? zlabel : "");
  h->nx = nx;
  h->ny = ny;
  if (!h->x || !h->y || !h->z || !h->zlabel) {
    free(h->x);
    free(h->y);
    free(h->z);
    free(h->zlabel);
    free(h);
    return -1;
  }
  p->heat = h;
  return 0;
}

void cli_panel_yspan_min(cli_figure *fig, int i, double span) {
  panel *p = get_panel(fig, i);
  if (p != NULL && span > 0.0 && isfinite(span)) {
    p->yspan_min = span;
  }
}

void cli_panel_xinteger(cli_figure *fig, int i) {
  panel *p = get_panel(fig, i);
  if (p != NULL) {
    p->x_integer = 1;
  }
}

int cli_panel_axis_names(cli_figure *fig, int i, char axis, const char *const *names, size_t n) {
  panel *p = get_panel(fig, i);
  const int a = axis == 'y' ? 1 : 0;
  if (p == NULL || n == 0) {
    return -1;
  }
  char **copy = calloc(n, sizeof *copy);
  if (copy == NULL) {
    return -1;
  }
  for (size_t k = 0; k < n; k++) {
    copy[k] = escaped(names[k]);
    if (copy[k] == NULL) {
      for (size_t j = 0; j < k; j++) {
        free(copy[j]);
      }
      free(copy);
      return -1;
    }
  }
  for (size_t k = 0; k < p->n_names[a]; k++) {
    free(p->names[a][k]);
  }
  free(p->names[a]);
  p->names[a] = copy;
  p->n_names[a] = n;
  return 0;
}

void cli_panel_height(cli_figure *fig, int i, double weight) {
  panel *p = get_panel(fig, i);
  if (p != NULL && weight > 0.0 && isfinite(weight)) {
    p->weight = weight;
  }
}

void cli_panel_xrange(cli_figure *fig, int i, double lo, double hi) {
  panel *p = get_panel(fig, i);
  if (p != NULL && lo < hi) {
    p->xr[0] = lo;
    p->xr[1] = hi;
    p->fixed_x = 1;
  }
}

void cli_panel_yrange(cli_figure *fig, int i, double lo, double hi) {
  panel *p = get_panel(fig, i);
  if (p != NULL && lo < hi) {
    p->yr[0] = lo;
    p->yr[1] = hi;
    p->fixed_y = 1;
  }
}

void cli_panel_legend(cli_figure *fig, int i, cli_legend_pos pos) {
  panel *p = get_panel(fig, i);
  if (p != NULL) {
    p->legend = pos;
  }
}

/* ---- formats --------------------------------------------------------- */

typedef struct format {
  const char *ext;
  const char *device;
  int raster;
} format;

static const format formats[] = {{".png", "pngcairo", 1}, {".svg", "svgcairo", 0}, {".pdf", "pdfcairo", 0}};

static const format *format_of(const char *path) {
  const size_t len = strlen(path);
  for (size_t i = 0; i < sizeof formats / sizeof formats[0]; i++) {
    const size_t el = strlen(formats[i].ext);
    if (len > el) {
      const char *tail = path + len - el;
      int same = 1;
      for (size_t c = 0; c < el; c++) {
        const char a = tail[c];
        const char lower = (a >= 'A' && a <= 'Z') ? (char)(a - 'A' + 'a') : a;
        same = same && lower == formats[i].ext[c];
      }
      if (same) {
        return &formats[i];
      }
    }
  }
  return NULL;
}

static int device_installed(const char *device) {
  /* plgDevs lists the drivers PLplot found; plinit with a missing one
   * would prompt for another on stdin. */
  const char *menu[64];
  const char *names[64];
  const char **pm = menu, **pn = names;
  int n = 64;
  plgDevs(&pm, &pn, &n);
  for (int i = 0; i < n; i++) {
    if (names[i] && strcmp(names[i], device) == 0) {
      return 1;
    }
  }
  return 0;
}

int cli_plot_check_format(const char *path, char *msg, size_t n) {
  const format *f = format_of(path);
  if (f == NULL) {
    cli_msgf(msg, n, "'%s': a plot is a .png, .svg or .pdf file", path);
    return CLI_EXIT_USAGE;
  }
  char why[512];
  if (cli_plplot_load(why, sizeof why) != 0) {
    cli_msgf(msg, n, "'%s': %s", path, why);
    return CLI_EXIT_IO;
  }
  if (!device_installed(f->device)) {
    cli_msgf(msg, n, "'%s': PLplot's %s driver is not installed (Debian: plplot-driver-cairo)", path, f->device);
    return CLI_EXIT_IO;
  }
  return CLI_EXIT_OK;
}

/* ---- drawing ----------------------------------------------------------- */

static int exit_handler(const char *message) {
  fprintf(stderr, "viscodea: plotting failed: %s\n", message ? message : "PLplot error");
  return CLI_EXIT_IO;
}

/* The edges of the cells centred at c[0 .. n-1] (increasing): n + 1
 * values, halfway between centres and half a step beyond the ends. */
static void cell_edges(const double *c, size_t n, double *e) {
  if (n == 1) {
    const double half = c[0] != 0.0 ? 0.05 * fabs(c[0]) : 0.5;
    e[0] = c[0] - half;
    e[1] = c[0] + half;
    return;
  }
  e[0] = c[0] - 0.5 * (c[1] - c[0]);
  for (size_t i = 1; i < n; i++) {
    e[i] = 0.5 * (c[i - 1] + c[i]);
  }
  e[n] = c[n - 1] + 0.5 * (c[n - 1] - c[n - 2]);
}

static void data_range(const panel *p, double xr[2], double yr[2]) {
  xr[0] = yr[0] = INFINITY;
  xr[1] = yr[1] = -INFINITY;
  if (p->heat != NULL) {
    const heat *h = p->heat;
    xr[0] = h->x[0] - (h->nx > 1 ? 0.5 * (h->x[1] - h->x[0]) : (h->x[0] != 0.0 ? 0.05 * fabs(h->x[0]) : 0.5));
    xr[1] = h->x[h->nx - 1] +
            (h->nx > 1 ? 0.5 * (h->x[h->nx - 1] - h->x[h->nx - 2]) : (h->x[0] != 0.0 ? 0.05 * fabs(h->x[0]) : 0.5));
    yr[0] = h->y[0] - (h->ny > 1 ? 0.5 * (h->y[1] - h->y[0]) : (h->y[0] != 0.0 ? 0.05 * fabs(h->y[0]) : 0.5));
    yr[1] = h->y[h->ny - 1] +
            (h->ny > 1 ? 0.5 * (h->y[h->ny - 1] - h->y[h->ny - 2]) : (h->y[0] != 0.0 ? 0.05 * fabs(h->y[0]) : 0.5));
  }
  for (int k = 0; k < p->n_s; k++) {
    const series *s = &p->s[k];
    if (s->hline) {
      if (isfinite(s->yline)) {
        yr[0] = fmin(yr[0], s->yline);
        yr[1] = fmax(yr[1], s->yline);
      }
      continue;
    }
    for (size_t j = 0; j < s->n; j++) {
      /* a mark without a value and a vertical line widen x only */
      const int x_only = (s->flags & (MARK_FLAG | VLINE_FLAG)) != 0 && !isfinite(s->y[j]);
      if (isfinite(s->x[j]) && (isfinite(s->y[j]) || x_only)) {
        xr[0] = fmin(xr[0], s->x[j]);
        xr[1] = fmax(xr[1], s->x[j]);
      }
      if (isfinite(s->x[j]) && isfinite(s->y[j])) {
        yr[0] = fmin(yr[0], s->y[j]);
        yr[1] = fmax(yr[1], s->y[j]);
      }
    }
  }
}

/* Widens [lo, hi] by a margin (and makes an empty or single-valued range
 * a usable one). */
static void pad(double r[2], double frac) {
  if (!isfinite(r[0]) || !isfinite(r[1])) {
    r[0] = 0.0;
    r[1] = 1.0;
    return;
  }
  double span = r[1] - r[0];
  if (span <= 0.0) {
    span = fabs(r[0]) > 0.0 ? 0.1 * fabs(r[0]) : 1.0;
    r[0] -= 0.5 * span;
    r[1] += 0.5 * span;
    return;
  }
  r[0] -= frac * span;
  r[1] += frac * span;
}

static void set_colour(int style) { plcol0(style < 0 ? COL_FG : COL_SERIES + style % N_PALETTE); }

static const char *marker_of(int style) { return markers[(style < 0 ? 0 : style) % N_MARKERS]; }

static int line_style_of(int style) { return line_styles[(style < 0 ? 0 : style) % N_LINE_STYLES]; }

/* The legend glyphs of the special markers, in cli_mark_shape order. */
static const char *const mark_glyphs[] = {"✕", "⊘", "▽"};

/* A dashed pattern for reference lines, unlike any series' style. */
static void reference_dashes(void) {
  const PLINT mark[1] = {1500}, space[1] = {1500}; /* micrometres */
  plstyl(1, mark, space);
}

/* A dotted pattern for event lines. */
static void event_dots(void) {
  const PLINT mark[1] = {400}, space[1] = {1200}; /* micrometres */
  plstyl(1, mark, space);
}

static void draw_line(const series *s) {
  size_t j = 0;
  while (j < s->n) {
    while (j < s->n && !(isfinite(s->x[j]) && isfinite(s->y[j]))) {
      j++;
    }
    const size_t start = j;
    while (j < s->n && isfinite(s->x[j]) && isfinite(s->y[j])) {
      j++;
    }
    if (j - start >= 2) {
      plline((PLINT)(j - start), s->x + start, s->y + start);
    }
  }
}

/* Markers are drawn as polygons (exactly centred, vectors in SVG/PDF):
 * shape k % 5 of circle, square, triangle, diamond, inverted triangle,
 * filled for k < 5 and open (white inside) after. */
static void marker_at(int style, double x, double y, double rx, double ry) {
  const int k = style < 0 ? 0 : style % N_MARKERS;
  const int shape = k % 5;
  PLFLT px[17], py[17];
  PLINT n = 0;
  if (shape == 0) {
    for (n = 0; n < 16; n++) {
      const double a = 2.0 * M_PI * n / 16.0;
      px[n] = x + rx * cos(a);
      py[n] = y + ry * sin(a);
    }
  } else {
    /* unit polygons, scaled to the same visual area as the circle */
    static const double sq[4][2] = {{-0.85, -0.85}, {0.85, -0.85}, {0.85, 0.85}, {-0.85, 0.85}};
    static const double tri[3][2] = {{-1.1, -0.75}, {1.1, -0.75}, {0.0, 1.15}};
    static const double dia[4][2] = {{0.0, -1.2}, {1.2, 0.0}, {0.0, 1.2}, {-1.2, 0.0}};
    const double(*v)[2] = shape == 1 ? sq : (shape == 3 ? dia : tri);
    n = (shape == 1 || shape == 3) ? 4 : 3;
    const double flip = shape == 4 ? -1.0 : 1.0;
    for (PLINT i = 0; i < n; i++) {
      px[i] = x + rx * v[i][0];
      py[i] = y + flip * ry * v[i][1];
    }
  }
  if (k >= 5) {
    plcol0(COL_BG);
  }
  plfill(n, px, py);
  set_colour(style);
  px[n] = px[0];
  py[n] = py[0];
  plline(n + 1, px, py);
}

static void draw_markers(const series *s, double rx, double ry) {
  size_t step = 1, first = 0;
  if ((s->flags & CLI_PLOT_LINE) && s->n > 40) {
    /* about 12 markers per line, offset by series so that they do not
     * sit on one another where the lines meet */
    step = s->n / 12;
    first = ((size_t)(s->style < 0 ? 0 : s->style) * step / 3) % step;
  }
  for (size_t j = first; j < s->n; j += step) {
    if (isfinite(s->x[j]) && isfinite(s->y[j])) {
      marker_at(s->style, s->x[j], s->y[j], rx, ry);
    }
  }
}

/* A special marker (cli_mark_shape) at (x, y), radii rx, ry in world
 * units: a cross of two thick strokes on a white halo, a circle with a
 * slash, or an open inverted triangle. */
static void mark_at(int shape, int style, double x, double y, double rx, double ry) {
  if (shape == CLI_MARK_CROSS) {
    const double ax[2] = {x - rx, x + rx}, ay[2] = {y - ry, y + ry}, by[2] = {y + ry, y - ry};
    plcol0(COL_BG);
    plwidth(6.0);
    plline(2, ax, ay);
    plline(2, ax, by);
    set_colour(style);
    plwidth(3.0);
    plline(2, ax, ay);
    plline(2, ax, by);
    return;
  }
  if (shape == CLI_MARK_EMPTY) {
    const PLFLT tx[4] = {x - rx, x + rx, x, x - rx}, ty[4] = {y + 0.8 * ry, y + 0.8 * ry, y - 0.9 * ry, y + 0.8 * ry};
    plcol0(COL_BG);
    plfill(3, tx, ty);
    set_colour(style);
    plwidth(2.0);
    plline(4, tx, ty);
    return;
  }
  PLFLT px[25], py[25];
  for (int i = 0; i < 24; i++) {
    const double a = 2.0 * M_PI * i / 24.0;
    px[i] = x + rx * cos(a);
    py[i] = y + ry * sin(a);
  }
  px[24] = px[0];
  py[24] = py[0];
  plcol0(COL_BG);
  plfill(24, px, py);
  set_colour(style);
  plwidth(2.0);
  plline(25, px, py);
  const double sx[2] = {x - 0.7 * rx, x + 0.7 * rx}, sy[2] = {y - 0.7 * ry, y + 0.7 * ry};
  plline(2, sx, sy);
}

/* Where the legend goes. */
typedef struct legend_box {
  int h, v; /* -1 left/bottom, 0 centre, 1 right/top */
} legend_box;

/* Points of the data (samples and points along each segment) inside the
 * box of width w and height hgt (fractions of the axes) at corner or side
 * c, plus a margin. */
static long points_in_box(const panel *p, const double xr[2], const double yr[2], legend_box c, double w, double hgt) {
  const double mx = 0.02 + 0.02, my = 0.03 + 0.02; /* pllegend's offsets plus a clearance */
  double fx0 = c.h < 0 ? 0.0 : (c.h > 0 ? 1.0 - w - mx : 0.5 - 0.5 * w);
  double fy0 = c.v < 0 ? 0.0 : (c.v > 0 ? 1.0 - hgt - my : 0.5 - 0.5 * hgt);
  const double fx1 = c.h < 0 ? w + mx : (c.h > 0 ? 1.0 : 0.5 + 0.5 * w);
  const double fy1 = c.v < 0 ? hgt + my : (c.v > 0 ? 1.0 : 0.5 + 0.5 * hgt);
  const double x0 = xr[0] + fx0 * (xr[1] - xr[0]), x1 = xr[0] + fx1 * (xr[1] - xr[0]);
  const double y0 = yr[0] + fy0 * (yr[1] - yr[0]), y1 = yr[0] + fy1 * (yr[1] - yr[0]);
  long count = 0;
  enum { SUB = 8 };
  for (int k = 0; k < p->n_s; k++) {
    const series *s = &p->s[k];
    if (s->hline) {
      count += (isfinite(s->yline) && s->yline >= y0 && s->yline <= y1) ? 50 : 0;
      continue;
    }
    if (s->flags & VLINE_FLAG) {
      count += (s->x[0] >= x0 && s->x[0] <= x1) ? 50 : 0;
      continue;
    }
    for (size_t j = 0; j < s->n; j++) {
      const size_t sub = (j + 1 < s->n && (s->flags & CLI_PLOT_LINE)) ? SUB : 1;
      for (size_t q = 0; q < sub; q++) {
        const double t = (double)q / SUB;
        const double x = q ? s->x[j] + t * (s->x[j + 1] - s->x[j]) : s->x[j];
        double y = q ? s->y[j] + t * (s->y[j + 1] - s->y[j]) : s->y[j];
        if ((s->flags & MARK_FLAG) && !isfinite(y)) {
          y = yr[0]; /* drawn on the bottom edge */
        }
        /* a special marker weighs more: hiding it hides the point of the plot */
        const long weight = (s->flags & MARK_FLAG) ? 20 : 1;
        count += (x >= x0 && x <= x1 && y >= y0 && y <= y1) ? weight : 0;
      }
    }
  }
  return count;
}

static PLINT legend_position(const panel *p, const double xr[2], const double yr[2], double w, double hgt) {
  legend_box c = {1, 1};
  switch (p->legend) {
  case CLI_LEGEND_TOP_LEFT:
    c.h = -1;
    break;
  case CLI_LEGEND_TOP_RIGHT:
    break;
  case CLI_LEGEND_BOTTOM_LEFT:
    c.h = -1;
    c.v = -1;
    break;
  case CLI_LEGEND_BOTTOM_RIGHT:
    c.v = -1;
    break;
  default: {
    /* the emptiest place; ties go to the first in this order */
    static const legend_box order[8] = {{-1, 1}, {1, 1}, {1, -1}, {-1, -1}, {1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    long best = -1;
    for (int i = 0; i < 8; i++) {
      const long n = points_in_box(p, xr, yr, order[i], w, hgt);
      if (best < 0 || n < best) {
        best = n;
        c = order[i];
      }
    }
  }
  }
  PLINT pos = PL_POSITION_INSIDE | PL_POSITION_VIEWPORT;
  pos |= c.h < 0 ? PL_POSITION_LEFT : (c.h > 0 ? PL_POSITION_RIGHT : 0);
  pos |= c.v < 0 ? PL_POSITION_BOTTOM : (c.v > 0 ? PL_POSITION_TOP : 0);
  return pos;
}

/* The legend's size as fractions (w, h) of the current viewport, estimated
 * before drawing it (pllegend reports it only after): rows of text_spacing
 * character heights and a margin; the symbol column, the offset, the longest label's
 * width (text_mm) and a clearance. 0 when the panel has no legend entry.
 * A heat map panel has none: the map fills the axes. */
static double text_mm(const char *text);
static int legend_size(const panel *p, double text_scale, double *est_w, double *est_h) {
  double longest_mm = 0.0;
  int n = 0;
  for (int k = 0; k < p->n_s; k++) {
    if (p->s[k].label == NULL) {
      continue;
    }
    longest_mm = fmax(longest_mm, text_mm(p->s[k].label));
    n++;
  }
  if (n == 0 || p->legend == CLI_LEGEND_NONE || p->heat != NULL) {
    return 0;
  }
  PLFLT def_mm, ht_mm, sx0, sx1, sy0, sy1, vx0, vx1, vy0, vy1;
  plgchr(&def_mm, &ht_mm);
  plgspa(&sx0, &sx1, &sy0, &sy1);
  plgvpd(&vx0, &vx1, &vy0, &vy1);
  const double vw_mm = (vx1 - vx0) * (sx1 - sx0), vh_mm = (vy1 - vy0) * (sy1 - sy0);
  /* pllegend scales its text from the default character height */
  const double text_ht_mm = text_scale * def_mm;
  /* rows are text_spacing (1.7) of the current character height apart */
  *est_h = ((n - 1) * 1.7 + 1.9) * ht_mm / vh_mm;
  *est_w = 0.08 + (1.8 * text_ht_mm + longest_mm * text_ht_mm / ht_mm) / vw_mm;
  return 1;
}

/* With the legend placed automatically and every place for it hiding data,
 * raises the top of the y range (unless it is fixed) so that a band above
 * the data holds it. Call with the viewport set. Returns 0 when the legend
 * fits inside the axes (or there is none), -1 when it would hide data
 * wherever it went: it belongs outside. */
static int legend_headroom(const panel *p, const double xr[2], double yr[2], double y_data_max, double text_scale) {
  double w = 0.0, h = 0.0;
  if (p->legend != CLI_LEGEND_AUTO || !legend_size(p, text_scale, &w, &h)) {
    return 0;
  }
  static const legend_box order[8] = {{-1, 1}, {1, 1}, {1, -1}, {-1, -1}, {1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  for (int i = 0; i < 8; i++) {
    if (points_in_box(p, xr, yr, order[i], w, h) == 0) {
      return 0;
    }
  }
  /* the band: the legend's height, pllegend's offset and a clearance */
  const double band = h + 0.03 + 0.03;
  if (p->fixed_y || !isfinite(y_data_max) || band >= 0.5) {
    return -1;
  }
  yr[1] = yr[0] + (y_data_max - yr[0]) / (1.0 - band);
  return 0;
}

/* Draws the legend inside the axes where it hides the fewest data, or
 * (outside) right of them, centred. */
static void draw_legend(const panel *p, const double xr[2], const double yr[2], double text_scale, int outside) {
  if (p->legend == CLI_LEGEND_NONE || p->heat != NULL) {
    return;
  }
  enum { MAXL = 32 };
  PLINT opt[MAXL], tcol[MAXL], lcol[MAXL], lsty[MAXL], scol[MAXL], snum[MAXL];
  PLFLT lwid[MAXL], sscale[MAXL];
  const char *text[MAXL], *sym[MAXL];
  PLINT n = 0;
  for (int k = 0; k < p->n_s && n < MAXL; k++) {
    const series *s = &p->s[k];
    if (s->label == NULL) {
      continue;
    }
    const PLINT col = s->style < 0 ? COL_FG : COL_SERIES + s->style % N_PALETTE;
    const int is_mark = (s->flags & MARK_FLAG) != 0;
    opt[n] = 0;
    if (s->flags & CLI_PLOT_LINE) {
      opt[n] |= PL_LEGEND_LINE;
    }
    if (!s->hline && (s->flags & (CLI_PLOT_MARKERS | MARK_FLAG))) {
      opt[n] |= PL_LEGEND_SYMBOL;
    }
    tcol[n] = COL_FG;
    text[n] = s->label;
    lcol[n] = col;
    /* pllegend knows only the built-in styles: short dashes stand for the
     * reference lines */
    lsty[n] = s->hline ? 2 : line_style_of(s->style);
    lwid[n] = s->hline ? 1.5 : 2.5;
    scol[n] = col;
    sscale[n] = is_mark ? (s->mark == CLI_MARK_CROSS ? 1.4 : 1.0) : 0.7;
    /* markers along a line: two; points alone: three, one for a single point */
    snum[n] = (s->flags & CLI_PLOT_LINE) ? 2 : ((is_mark || s->n == 1) ? 1 : 3);
    sym[n] = is_mark ? mark_glyphs[s->mark] : marker_of(s->style);
    n++;
  }
  double est_w = 0.0, est_h = 0.0;
  if (n == 0 || !legend_size(p, text_scale, &est_w, &est_h)) {
    return;
  }
  PLFLT w, h;
  pllsty(1);
  const PLINT pos = outside ? PL_POSITION_OUTSIDE | PL_POSITION_VIEWPORT | PL_POSITION_RIGHT
                            : legend_position(p, xr, yr, est_w, est_h);
  const double dx = outside ? LEGEND_GAP : 0.02, dy = outside ? 0.0 : 0.03;
  pllegend(&w, &h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, pos, dx, dy, 0.08, COL_BG, COL_FG, 1, 0, 0, n, opt,
           0.8, text_scale, 1.7, 0.0, tcol, text, NULL, NULL, NULL, NULL, lcol, lsty, lwid, scol, sscale, snum, sym);
}

/* ---- tick labels -------------------------------------------------------- */

/* Tick labels are written here, not by PLplot, whose automatic scaling
 * puts a "(x10^-1)" apart from the numbers, at a corner of the axes. */

/* A round tick step (1, 2 or 5 times a power of ten) giving about target
 * ticks over [lo, hi] (five: 3 to 8). */
static double tick_step(double lo, double hi, double target) {
  const double span = hi - lo;
  if (!(span > 0.0) || !isfinite(span)) {
    return 1.0;
  }
  const double raw = span / target;
  const double mag = pow(10.0, floor(log10(raw)));
  const double f = raw / mag;
  return mag * (f < 1.5 ? 1.0 : (f < 3.0 ? 2.0 : (f < 7.0 ? 5.0 : 10.0)));
}

typedef struct tick_axis {
  double step;
  int exponent;       /* the labels are value / 10^exponent; the axis label says "(x10^exponent)" */
  int nsub;           /* minor intervals per step; 0: PLplot's choice */
  char *const *names; /* categories: the label of tick k is names[k]; NULL: numbers */
  size_t n_names;
} tick_axis;

/* Writes value (a multiple of the step) with as many decimals as the step
 * needs, or the category at value. */
static void tick_text(const tick_axis *a, double value, char *label, size_t n) {
  if (a->names != NULL) {
    const double k = round(value);
    const int ok = fabs(value - k) < 1e-6 && k >= 0.0 && k < (double)a->n_names;
    snprintf(label, n, "%s", ok ? a->names[(size_t)k] : "");
    return;
  }
  const double scale = pow(10.0, a->exponent);
  const double step = a->step / scale;
  double v = round(value / a->step) * step;
  if (fabs(v) < 1e-9 * step) {
    v = 0.0; /* no "-0" */
  }
  const int decimals = step >= 1.0 ? 0 : (int)ceil(-log10(step) - 1e-9);
  snprintf(label, n, "%.*f", decimals, v);
}

/* Labels longer than this many characters (0.00215, 4000000) are scaled by
 * a power of ten written once, with the axis label, so that they fit the
 * margin beside the y axis. */
#define TICK_LABEL_MAX 5

/* The ticks of [lo, hi]: integer ticks at whole numbers only (minor ticks
 * at each whole number when the step is small); names: one tick per
 * category. */
static tick_axis tick_axis_of(double lo, double hi, double target, int integer, char *const *names, size_t n_names) {
  tick_axis a = {tick_step(lo, hi, target), 0, 0, names, n_names};
  if (names != NULL) {
    a.step = 1.0;
    a.nsub = 1;
    return a;
  }
  if (integer) {
    a.step = fmax(1.0, round(a.step));
    a.nsub = a.step <= 10.0 ? (int)a.step : 0;
    return a;
  }
  const double big = fmax(fabs(lo), fabs(hi));
  size_t longest = 0;
  for (double k = ceil(lo / a.step); k <= floor(hi / a.step) && isfinite(k); k += 1.0) {
    char text[64];
    tick_text(&a, k * a.step, text, sizeof text);
    longest = strlen(text) > longest ? strlen(text) : longest;
  }
  if (longest > TICK_LABEL_MAX && big > 0.0 && (big < 1.0 || big >= 1e5)) {
    a.exponent = (int)floor(log10(big));
  }
  return a;
}

/* The width of text in mm at the current character height: PLplot 5.15
 * cannot measure a string, so it is summed from DejaVu Sans's advance
 * widths (cairo's "sans"; 1/1000 em, ASCII 32-126; 838 for anything else,
 * e.g. the minus sign), at the em size the cairo drivers give PLplot's
 * character height. */
static const short ascii_advance[95] = {318,  401, 460, 838, 636, 950, 780, 275, 390, 390, 500, 838, 318, 361, 318, 337,
                                        636,  636, 636, 636, 636, 636, 636, 636, 636, 636, 337, 337, 838, 838, 838, 531,
                                        1000, 684, 686, 698, 770, 632, 575, 775, 752, 295, 295, 656, 557, 863, 748, 787,
                                        603,  787, 695, 635, 611, 732, 684, 989, 685, 611, 685, 390, 337, 390, 838, 500,
                                        500,  613, 635, 550, 635, 615, 352, 635, 634, 278, 278, 579, 278, 974, 634, 612,
                                        635,  635, 411, 521, 392, 634, 592, 818, 592, 592, 525, 636, 337, 636, 838};
#define EM_PER_CHAR_HEIGHT 1.333

static double text_mm(const char *text) {
  PLFLT def_mm, ht_mm;
  plgchr(&def_mm, &ht_mm);
  double em = 0.0;
  for (const unsigned char *c = (const unsigned char *)text; *c; c++) {
    if (*c >= 32 && *c < 127) {
      em += ascii_advance[*c - 32];
    } else if ((*c & 0xC0) != 0x80) {
      em += 838.0; /* the first byte of a UTF-8 character */
    }
  }
  return em / 1000.0 * EM_PER_CHAR_HEIGHT * ht_mm;
}

/* The width in mm of the longest tick label of a, over [lo, hi], at the
 * current character size. */
static double longest_tick_mm(const tick_axis *a, double lo, double hi) {
  double w = 0.0;
  int count = 0;
  for (double k = ceil(lo / a->step - 1e-9); k <= floor(hi / a->step + 1e-9) && isfinite(k) && count < 200;
       k += 1.0, count++) {
    char text[128];
    tick_text(a, k * a->step, text, sizeof text);
    w = fmax(w, text_mm(text));
  }
  return w;
}

/* The axis label, with the labels' power of ten if they have one. */
static void axis_label(const char *label, const tick_axis *a, char *out, size_t n) {
  if (a->exponent == 0) {
    snprintf(out, n, "%s", label ? label : "");
  } else {
    snprintf(out, n, "%s (×10#u%d#d)", label ? label : "", a->exponent); /* #u #d: PLplot's super/subscript */
  }
}

static void tick_label(PLINT axis, PLFLT value, char *label, PLINT length, PLPointer data) {
  const tick_axis *a = (const tick_axis *)data + (axis == PL_Y_AXIS ? 1 : 0);
  tick_text(a, value, label, (size_t)length);
}

/* ---- layout ------------------------------------------------------------- */

/* Sizes shared by the panels of a figure, fixed before drawing. */
typedef struct layout {
  double def_mm, chr; /* character size (plschr) */
  double aspect;      /* page height / page width */
  double k;           /* a fraction of a one-panel page in fractions of this page's height */
  double left;        /* left edge of every panel's axes, fraction of the page width */
  double ylabel_disp; /* the y label's distance from the axes, character heights */
  double page_w_mm;
} layout;

/* The axes' ranges of panel p, with the viewport set: the data's range
 * with a margin (none around a heat map), at least the panel's minimum y
 * span, the fixed ranges, and room for the legend above the data unless
 * it goes outside. Returns -1 when the legend cannot go inside without
 * hiding data (see legend_headroom), else 0. */
static int panel_ranges(const panel *p, double xr[2], double yr[2], int outside) {
  data_range(p, xr, yr);
  if (p->yspan_min > 0.0 && isfinite(yr[0]) && isfinite(yr[1]) && yr[1] - yr[0] < p->yspan_min) {
    const double mid = 0.5 * (yr[0] + yr[1]);
    yr[0] = mid - 0.5 * p->yspan_min;
    yr[1] = mid + 0.5 * p->yspan_min;
  }
  const double y_data_max = yr[1];
  if (p->heat == NULL) {
    pad(xr, 0.02);
    pad(yr, 0.06);
  }
  if (p->names[0] != NULL) {
    xr[0] = fmin(xr[0], -0.5);
    xr[1] = fmax(xr[1], (double)p->n_names[0] - 0.5);
  }
  if (p->names[1] != NULL) {
    yr[0] = fmin(yr[0], -0.5);
    yr[1] = fmax(yr[1], (double)p->n_names[1] - 0.5);
  }
  if (p->fixed_x) {
    xr[0] = p->xr[0];
    xr[1] = p->xr[1];
  }
  if (p->fixed_y) {
    yr[0] = p->yr[0];
    yr[1] = p->yr[1];
  }
  return outside ? 0 : legend_headroom(p, xr, yr, y_data_max, TEXT_SCALE);
}

/* The ticks of a panel, with its viewport set: about five on each axis,
 * down to three on the y axis of a short panel. */
static void panel_ticks(const panel *p, const double xr[2], const double yr[2], tick_axis t[2]) {
  PLFLT sx0, sx1, sy0, sy1, vx0, vx1, vy0, vy1;
  plgspa(&sx0, &sx1, &sy0, &sy1);
  plgvpd(&vx0, &vx1, &vy0, &vy1);
  /* the axes' height as a fraction of the page width (the unit of every size here) */
  const double vh = (vy1 - vy0) * (sy1 - sy0) / (sx1 - sx0);
  const double y_target = fmin(5.0, fmax(3.0, 5.0 * vh / 0.26));
  t[0] = tick_axis_of(xr[0], xr[1], 5.0, p->x_integer, p->names[0], p->n_names[0]);
  t[1] = tick_axis_of(yr[0], yr[1], y_target, 0, p->names[1], p->n_names[1]);
}

/* The colour range of a heat map: its finite values' extremes. */
static void heat_range(const heat *h, double zr[2]) {
  zr[0] = INFINITY;
  zr[1] = -INFINITY;
  for (size_t i = 0; i < h->nx * h->ny; i++) {
    if (isfinite(h->z[i])) {
      zr[0] = fmin(zr[0], h->z[i]);
      zr[1] = fmax(zr[1], h->z[i]);
    }
  }
  if (!(zr[1] > zr[0])) {
    pad(zr, 0.0);
  }
}

/* The right edge of a panel's axes: room for its colour bar and its
 * labels, and for the last x tick label centred at the right end. */
static double panel_right(const panel *p, const layout *L, const double xr[2], const tick_axis *xt) {
  PLFLT def_mm, ht_mm;
  plgchr(&def_mm, &ht_mm);
  double right = 0.97;
  if (p->heat != NULL) {
    double zr[2];
    heat_range(p->heat, zr);
    const tick_axis zt = tick_axis_of(zr[0], zr[1], 5.0, 0, NULL, 0);
    const double labels_mm = longest_tick_mm(&zt, zr[0], zr[1]);
    right = 0.985 - COLOUR_BAR_GAP - COLOUR_BAR_W - (labels_mm + 3.2 * ht_mm) / L->page_w_mm;
  }
  const double last = floor(xr[1] / xt->step + 1e-9) * xt->step;
  char text[128];
  tick_text(xt, last, text, sizeof text);
  const double half_mm = 0.5 * text_mm(text);
  const double frac = (last - xr[0]) / (xr[1] - xr[0]);
  const double edge = 1.0 - 1.5 / L->page_w_mm; /* 1.5 mm from the page edge */
  const double end = L->left + frac * (right - L->left) + half_mm / L->page_w_mm;
  if (p->heat == NULL && end > edge) {
    right -= (end - edge) / fmax(frac, 0.5);
  }
  return right;
}

/* The panels' common left margin: the longest y tick label of any panel,
 * the gap and the y label. */
static void fit_left_margin(const cli_figure *fig, layout *L, double (*vy)[2]) {
  PLFLT def_mm, ht_mm;
  plgchr(&def_mm, &ht_mm);
  double longest_mm = 0.0;
  for (int i = 0; i < fig->n_panels; i++) {
    const panel *p = &fig->p[i];
    plvpor(0.13, 0.97, vy[i][0], vy[i][1]);
    double xr[2], yr[2];
    tick_axis t[2];
    panel_ranges(p, xr, yr, 0);
    panel_ticks(p, xr, yr, t);
    longest_mm = fmax(longest_mm, longest_tick_mm(&t[1], yr[0], yr[1]));
  }
  /* PLplot writes y tick labels about 0.8 character heights from the axis */
  L->ylabel_disp = fmax(5.2, longest_mm / ht_mm + 2.1);
  const double need_mm = (L->ylabel_disp + 1.1) * ht_mm + 1.5;
  L->left = fmax(0.13, need_mm / L->page_w_mm);
}

/* Viridis (colour-blind safe, increasing luminance), as PLplot's colour map 1. */
static void viridis(void) {
  static const double pos[] = {0.0, 0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875, 1.0};
  static const double rgb[][3] = {{68, 1, 84},    {71, 44, 122}, {59, 81, 139},  {44, 113, 142}, {33, 144, 141},
                                  {39, 173, 129}, {92, 200, 99}, {170, 220, 50}, {253, 231, 37}};
  PLFLT r[9], g[9], b[9], p[9];
  for (int i = 0; i < 9; i++) {
    p[i] = pos[i];
    r[i] = rgb[i][0] / 255.0;
    g[i] = rgb[i][1] / 255.0;
    b[i] = rgb[i][2] / 255.0;
  }
  plscmap1n(256);
  plscmap1l(1, 9, p, r, g, b, NULL);
}

/* The cells of a heat map (in the panel's window), then its colour bar in
 * a viewport right of the axes. Leaves the panel's viewport and window. */
static void draw_heat(const heat *h, const double vp[4], const double xr[2], const double yr[2]) {
  double zr[2];
  heat_range(h, zr);
  double *ex = malloc((h->nx + 1) * sizeof *ex);
  double *ey = malloc((h->ny + 1) * sizeof *ey);
  if (ex == NULL || ey == NULL) {
    free(ex);
    free(ey);
    return;
  }
  cell_edges(h->x, h->nx, ex);
  cell_edges(h->y, h->ny, ey);
  viridis();
  for (size_t j = 0; j < h->ny; j++) {
    for (size_t i = 0; i < h->nx; i++) {
      const double z = h->z[j * h->nx + i];
      if (!isfinite(z)) {
        continue;
      }
      /* a hair wider than the cell, so that no seam shows between neighbours */
      const double ox = 1e-3 * (ex[i + 1] - ex[i]), oy = 1e-3 * (ey[j + 1] - ey[j]);
      const PLFLT px[4] = {ex[i] - ox, ex[i + 1] + ox, ex[i + 1] + ox, ex[i] - ox};
      const PLFLT py[4] = {ey[j] - oy, ey[j] - oy, ey[j + 1] + oy, ey[j + 1] + oy};
      plcol1((z - zr[0]) / (zr[1] - zr[0]));
      plfill(4, px, py);
    }
  }
  free(ex);
  free(ey);
  /* the colour bar */
  plvpor(vp[1] + COLOUR_BAR_GAP, vp[1] + COLOUR_BAR_GAP + COLOUR_BAR_W, vp[2], vp[3]);
  plwind(0.0, 1.0, zr[0], zr[1]);
  enum { STRIPS = 128 };
  for (int k = 0; k < STRIPS; k++) {
    const double z0 = zr[0] + (zr[1] - zr[0]) * k / STRIPS, z1 = zr[0] + (zr[1] - zr[0]) * (k + 1) / STRIPS;
    const PLFLT px[4] = {0.0, 1.0, 1.0, 0.0}, py[4] = {z0, z0, z1, z1};
    plcol1((k + 0.5) / STRIPS);
    plfill(4, px, py);
  }
  const tick_axis t[2] = {{1.0, 0, 0, NULL, 0}, tick_axis_of(zr[0], zr[1], 5.0, 0, NULL, 0)};
  plcol0(COL_FG);
  plwidth(1.2);
  pllsty(1);
  plslabelfunc(tick_label, (PLPointer)t);
  plbox("bc", 0.0, 0, "bcmtv", t[1].step, 0);
  plslabelfunc(NULL, NULL);
  PLFLT def_mm, ht_mm;
  plgchr(&def_mm, &ht_mm);
  char label[512];
  axis_label(h->zlabel, &t[1], label, sizeof label);
  const double labels_chars = longest_tick_mm(&t[1], zr[0], zr[1]) / ht_mm;
  plmtex("rv", 0.0, 0.5, 0.5, ""); /* keeps PLplot's text state as for the labels */
  plmtex("r", labels_chars + 2.3, 0.5, 0.5, label);
  plvpor(vp[0], vp[1], vp[2], vp[3]);
  plwind(xr[0], xr[1], yr[0], yr[1]);
}

/* Draws the title's lines above the axes, centred on them, the first at
 * full size and the rest (what was run) smaller, each shrunk to fit the
 * page (avail_mm: the width centred on the axes) if need be. */
static void draw_title(const char *title, double avail_mm) {
  if (title == NULL || title[0] == '\0') {
    return;
  }
  char buf[1024];
  snprintf(buf, sizeof buf, "%s", title);
  char *lines[4];
  int n = 0;
  for (char *c = buf; n < 4;) {
    lines[n++] = c;
    char *nl = strchr(c, '\n');
    if (nl == NULL) {
      break;
    }
    *nl = '\0';
    c = nl + 1;
  }
  PLFLT def_mm, ht_mm;
  plgchr(&def_mm, &ht_mm);
  const double base = ht_mm / def_mm; /* the current scale */
  /* each line's scale first: a line's height sets the gap above it */
  double scale[4];
  for (int i = 0; i < n; i++) {
    scale[i] = (i == 0 ? 1.0 : 0.85) * base;
    plschr(0.0, scale[i]);
    const double w = text_mm(lines[i]);
    if (w > avail_mm) {
      scale[i] *= fmax(0.6, avail_mm / w);
    }
  }
  double disp_mm = 1.2 * ht_mm; /* from the axes up to the last line's baseline */
  for (int i = n - 1; i >= 0; i--) {
    plschr(0.0, scale[i]);
    PLFLT d2, h2;
    plgchr(&d2, &h2);
    plmtex("t", disp_mm / h2, 0.5, 0.5, lines[i]);
    if (i > 0) {
      /* this line's descent and a gap, then the next line's ascent */
      disp_mm += 0.5 * h2 + 1.15 * def_mm * scale[i - 1];
    }
  }
  plschr(0.0, base);
}

/* The number of lines of a title (0 without one). */
static int title_lines(const char *title) {
  if (title == NULL || title[0] == '\0') {
    return 0;
  }
  int n = 1;
  for (const char *c = title; *c; c++) {
    n += *c == '\n';
  }
  return n > 4 ? 4 : n;
}

static void draw_panel(const panel *p, const layout *L, double vy0, double vy1) {
  plschr(L->def_mm, L->chr);
  plvpor(L->left, 0.97, vy0, vy1);
  double xr[2], yr[2];
  tick_axis ticks[2];
  int outside = p->legend == CLI_LEGEND_OUTSIDE || panel_ranges(p, xr, yr, 0) != 0;
  panel_ticks(p, xr, yr, ticks);
  double right = panel_right(p, L, xr, &ticks[0]);
  plvpor(L->left, right, vy0, vy1);
  if (!outside) {
    outside = panel_ranges(p, xr, yr, 0) != 0; /* the legend's room depends on the width */
  }
  if (outside) {
    /* a legend that would hide data wherever it went goes right of the axes */
    double w = 0.0, h = 0.0;
    legend_size(p, TEXT_SCALE, &w, &h);
    right -= w * (right - L->left) + LEGEND_GAP + 0.01;
    plvpor(L->left, right, vy0, vy1);
  }
  panel_ranges(p, xr, yr, outside);
  panel_ticks(p, xr, yr, ticks);
  const double vx0 = L->left, vx1 = right;
  const double page_h_frac = L->k;
  const double aspect = L->aspect;
  plwind(xr[0], xr[1], yr[0], yr[1]);
  if (p->heat != NULL) {
    const double vp[4] = {vx0, vx1, vy0, vy1};
    draw_heat(p->heat, vp, xr, yr);
  }
  pllsty(1);
  plwidth(0.8);
  plcol0(COL_GRID);
  if (p->heat == NULL) {
    plbox("g", ticks[0].step, 0, "g", ticks[1].step, 0);
  }
  for (int k = 0; k < p->n_s; k++) {
    const series *s = &p->s[k];
    set_colour(s->style);
    if (s->hline) {
      if (!isfinite(s->yline)) {
        continue; /* a legend entry only */
      }
      plwidth(1.5);
      reference_dashes();
      const double x[2] = {xr[0], xr[1]}, y[2] = {s->yline, s->yline};
      plline(2, x, y);
      pllsty(1);
      continue;
    }
    if (s->flags & VLINE_FLAG) {
      if (isfinite(s->x[0])) {
        plwidth(1.5);
        event_dots();
        const double x[2] = {s->x[0], s->x[0]}, y[2] = {yr[0], yr[1]};
        plline(2, x, y);
        pllsty(1);
      }
      continue;
    }
    if (s->flags & MARK_FLAG) {
      continue; /* drawn last, above everything */
    }
    if (s->flags & BRACKET_FLAG) {
      if (isfinite(s->x[0]) && isfinite(s->y[0]) && isfinite(s->y[1])) {
        /* caps about half a marker wide, in page terms */
        const double cap = 0.004 * page_h_frac * aspect / (vx1 - vx0) * (xr[1] - xr[0]);
        const double vx[2] = {s->x[0], s->x[0]};
        const double cx[2] = {s->x[0] - cap, s->x[0] + cap};
        const double c0[2] = {s->y[0], s->y[0]}, c1[2] = {s->y[1], s->y[1]};
        plwidth(2.5);
        pllsty(1);
        plline(2, vx, s->y);
        plline(2, cx, c0);
        plline(2, cx, c1);
      }
      continue;
    }
    if (s->flags & CLI_PLOT_LINE) {
      plwidth(2.5);
      pllsty(line_style_of(s->style));
      draw_line(s);
      pllsty(1);
    }
    if (s->flags & CLI_PLOT_MARKERS) {
      plwidth(1.2);
      /* marker radius as a fraction of the page height; many measured
       * points get smaller markers */
      const double r = ((!(s->flags & CLI_PLOT_LINE) && s->n > 100) ? 0.0045 : 0.0075) * page_h_frac;
      draw_markers(s, r * aspect / (vx1 - vx0) * (xr[1] - xr[0]), r / (vy1 - vy0) * (yr[1] - yr[0]));
    }
  }
  for (int k = 0; k < p->n_s; k++) {
    const series *s = &p->s[k];
    if (!(s->flags & MARK_FLAG)) {
      continue;
    }
    const double r = 0.011 * page_h_frac;
    const double rx = r * aspect / (vx1 - vx0) * (xr[1] - xr[0]), ry = r / (vy1 - vy0) * (yr[1] - yr[0]);
    for (size_t j = 0; j < s->n; j++) {
      if (isfinite(s->x[j])) {
        /* no value: on the bottom edge, inside the axes */
        const double y = isfinite(s->y[j]) ? s->y[j] : yr[0] + 1.3 * ry;
        mark_at(s->mark, s->style, s->x[j], y, rx, ry);
      }
    }
  }
  plcol0(COL_FG);
  plwidth(1.2);
  pllsty(1);
  plslabelfunc(tick_label, (PLPointer)ticks);
  plbox("bcnsto", ticks[0].step, ticks[0].nsub, "bcnstvo", ticks[1].step, ticks[1].nsub);
  plslabelfunc(NULL, NULL);
  char label[512];
  axis_label(p->xlabel, &ticks[0], label, sizeof label);
  plmtex("b", 3.0, 0.5, 0.5, label);
  axis_label(p->ylabel, &ticks[1], label, sizeof label);
  plmtex("l", L->ylabel_disp, 0.5, 0.5, label);
  /* the title may reach into the margins, as far as the nearer page edge allows */
  const double centre = 0.5 * (vx0 + vx1);
  draw_title(p->title, 2.0 * fmin(centre, 1.0 - centre) * L->page_w_mm - 4.0);
  draw_legend(p, xr, yr, TEXT_SCALE, outside);
}

static double weight_of(const panel *p) { return p->weight > 0.0 ? p->weight : 1.0; }

static void render(const cli_figure *fig, const format *f, const char *file) {
  PLINT strm;
  plmkstrm(&strm);
  plsexit(exit_handler);
  plsdev(f->device);
  plsfnam(file);
  double total = 0.0;
  int extra_lines = 0;
  for (int i = 0; i < fig->n_panels; i++) {
    total += weight_of(&fig->p[i]);
    const int lines = title_lines(fig->p[i].title);
    extra_lines += lines > 1 ? lines - 1 : 0;
  }
  const int page_w = f->raster ? CLI_PLOT_PNG_WIDTH : CLI_PLOT_VECTOR_WIDTH;
  const int h1 = f->raster ? CLI_PLOT_PNG_HEIGHT : CLI_PLOT_VECTOR_HEIGHT;
  /* a title's further lines add their height to the page */
  const double line_h1 = 0.04; /* one more title line, fraction of a one-panel page */
  const int page_h = (int)lround(h1 * (0.5 + 0.5 * total + line_h1 * extra_lines));
  plspage(0.0, 0.0, page_w, page_h, 0, 0);
  plscmap0n(COL_SERIES + N_PALETTE);
  plscol0(COL_BG, 255, 255, 255);
  plscol0(COL_FG, 0, 0, 0);
  plscol0(COL_GRID, 215, 215, 215);
  for (int c = 0; c < N_PALETTE; c++) {
    plscol0(COL_SERIES + c, palette[c][0], palette[c][1], palette[c][2]);
  }
  plscolbg(255, 255, 255);
  plinit();
  pladv(0);
  /* Margins and text keep the sizes of a one-panel figure: k converts a
   * fraction of a one-panel page into a fraction of this page's height. */
  layout L;
  L.k = (double)h1 / (double)page_h;
  const double top = 1.0 - 0.05 * L.k, bottom = 0.03 * L.k;
  /* PLplot's default character height grows with the page's area; tie
   * it to the width instead, so that text has one size in every figure */
  PLFLT sx0, sx1, sy0, sy1;
  plgspa(&sx0, &sx1, &sy0, &sy1);
  L.page_w_mm = sx1 - sx0;
  L.def_mm = 0.0175 * L.page_w_mm;
  L.chr = 1.1;
  L.aspect = (double)page_h / (double)page_w;
  plschr(L.def_mm, L.chr);
  /* panels share the width; the left margin holds the y tick labels and
   * the y label, the bottom one the x label */
  double vy[CLI_PLOT_MAX_PANELS][2];
  const double room = top - bottom - line_h1 * L.k * extra_lines;
  double y1 = top;
  for (int i = 0; i < fig->n_panels; i++) {
    const int lines = title_lines(fig->p[i].title);
    const double title_room = lines > 1 ? line_h1 * L.k * (lines - 1) : 0.0;
    const double h = room * weight_of(&fig->p[i]) / total + title_room;
    vy[i][0] = y1 - h + 0.11 * L.k;
    vy[i][1] = y1 - (lines > 0 ? 0.065 : 0.02) * L.k - title_room;
    y1 -= h;
  }
  fit_left_margin(fig, &L, vy);
  for (int i = 0; i < fig->n_panels; i++) {
    draw_panel(&fig->p[i], &L, vy[i][0], vy[i][1]);
  }
  plend1();
}

/* Copies the file at src into fp. */
static int copy_into(FILE *fp, const char *src) {
  FILE *in = fopen(src, "rb");
  if (in == NULL) {
    return -1;
  }
  char buf[65536];
  size_t got;
  int bad = 0;
  while ((got = fread(buf, 1, sizeof buf, in)) > 0) {
    if (fwrite(buf, 1, got, fp) != got) {
      bad = 1;
      break;
    }
  }
  bad = bad || ferror(in);
  fclose(in);
  return bad ? -1 : 0;
}

int cli_plot_write(FILE *fp, const void *ctx) {
  const cli_plot_file *pf = ctx;
  const format *f = format_of(pf->path);
  char why[512];
  if (f == NULL) {
    return -1;
  }
  if (cli_plplot_load(why, sizeof why) != 0) {
    fprintf(stderr, "viscodea: '%s': %s\n", pf->path, why);
    return -1;
  }
  /* PLplot opens (and closes) its own output file by name: it draws into
   * a private temporary file, whose bytes then go into fp, the atomic
   * writer's temporary. */
  const char *dir = getenv("TMPDIR");
  char tmpl[4096];
  cli_msgf(tmpl, sizeof tmpl, "%s/viscodea-plot-XXXXXX", (dir && dir[0]) ? dir : "/tmp");
  const int fd = mkstemp(tmpl);
  if (fd < 0) {
    fprintf(stderr, "viscodea: cannot create a temporary file for the plot in %s\n", (dir && dir[0]) ? dir : "/tmp");
    return -1;
  }
  close(fd);
  render(pf->figure, f, tmpl);
  const int rc = copy_into(fp, tmpl);
  unlink(tmpl);
  return rc;
}

int cli_figure_save(const cli_figure *fig, const char *path, char *msg, size_t n) {
  int rc = cli_plot_check_format(path, msg, n);
  if (rc != CLI_EXIT_OK) {
    return rc;
  }
  cli_plot_file pf = {fig, path};
  cli_output out = {path, cli_plot_write, &pf, NULL};
  return cli_write_outputs(&out, 1, msg, n);
}
