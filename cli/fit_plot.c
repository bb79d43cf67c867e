/* Data against fit with PLplot (see fit_plot.h). PLplot keeps global
 * state: this runs once per process, from the CLI only. Written to the
 * stream given by atomic_file.c (plsfile), so the plot appears complete or
 * not at all. */
#include "fit_plot.h"

#include <math.h>
#include <plplot.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

const char *cli_fit_plot_device(const char *path) {
  const char *dot = strrchr(path, '.');
  if (dot == NULL) {
    return NULL;
  }
  if (strcmp(dot, ".png") == 0) {
    return "pngcairo";
  }
  if (strcmp(dot, ".svg") == 0) {
    return "svgcairo";
  }
  if (strcmp(dot, ".pdf") == 0) {
    return "pdfcairo";
  }
  return NULL;
}

static void range(const double *v, size_t n, double *lo, double *hi) {
  for (size_t i = 0; i < n; i++) {
    if (isfinite(v[i])) {
      *lo = fmin(*lo, v[i]);
      *hi = fmax(*hi, v[i]);
    }
  }
}

int cli_fit_plot_write(FILE *fp, const void *ctx) {
  const cli_fit_plot *p = ctx;
  const PLINT rows = (PLINT)p->n_panels;
  /* plend() closes the stream it was given: hand it a duplicate of the
   * descriptor, so that atomic_file.c still owns (and syncs, and closes) fp. */
  fflush(fp);
  const int fd = dup(fileno(fp));
  FILE *own = fd >= 0 ? fdopen(fd, "wb") : NULL;
  if (own == NULL) {
    if (fd >= 0) {
      close(fd);
    }
    return -1;
  }
  plsdev(p->device);
  plsfile(own);
  plspage(0.0, 0.0, 900, 330 * rows, 0, 0);
  plscolbg(255, 255, 255); /* white background, black axes */
  plscol0(15, 0, 0, 0);
  plssub(1, rows);
  plinit();
  for (size_t k = 0; k < p->n_panels; k++) {
    const cli_fit_panel *pa = &p->panels[k];
    double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
    range(pa->x, pa->n, &xlo, &xhi);
    range(pa->data, pa->n, &ylo, &yhi);
    range(pa->model, pa->n, &ylo, &yhi);
    if (!(xhi > xlo)) {
      xhi = xlo + 1.0;
    }
    if (!(yhi > ylo)) {
      yhi = ylo + 1e-3;
    }
    const double pad = 0.05 * (yhi - ylo);
    pladv(0);
    plvsta();
    plwind(xlo, xhi, ylo - pad, yhi + pad);
    plcol0(15);
    plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    pllab(pa->xlabel, "areal strain", pa->title);
    /* measured: small circles (blue); fitted: a line through the model at
     * the same points (red) */
    plcol0(9);
    plssym(0.0, 0.6);
    plpoin((PLINT)pa->n, pa->x, pa->data, 4);
    plcol0(1);
    plwidth(2.0);
    /* the model can be NaN past an instability: draw the finite runs */
    size_t i = 0;
    while (i < pa->n) {
      while (i < pa->n && !isfinite(pa->model[i])) {
        i++;
      }
      size_t j = i;
      while (j < pa->n && isfinite(pa->model[j])) {
        j++;
      }
      if (j > i + 1) {
        plline((PLINT)(j - i), pa->x + i, pa->model + i);
      }
      i = j;
    }
    plwidth(1.0);
    plcol0(15);
    plmtex("t", 0.6, 1.0, 1.0, "points: measured, line: fitted");
  }
  plend(); /* writes the file and closes own */
  /* PLplot reports no write error: an empty file is the sign of one. */
  struct stat st;
  return (fstat(fileno(fp), &st) == 0 && st.st_size > 0) ? 0 : -1;
}
