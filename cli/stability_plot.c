/* The plot of `viscodea stability`: both quasi-static curves, their
 * critical points and the configured peak voltage, with PLplot's cairo
 * drivers (PNG, SVG or PDF by the file's extension). */
#include "stability_plot.h"

#include <math.h>
#include <plplot.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

const char *stab_plot_device(const char *path) {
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

int stab_plot_draw(FILE *fp, const void *ctx_) {
  const stab_plot_ctx *ctx = ctx_;
  const stab_data *d = ctx->d;
  /* plend() closes the stream PLplot was given; the atomic writer owns fp
   * and closes it itself, so PLplot gets its own stream on a duplicate of
   * the descriptor. */
  fflush(fp);
  const int fd = dup(fileno(fp));
  FILE *own = fd >= 0 ? fdopen(fd, "wb") : NULL;
  if (own == NULL) {
    if (fd >= 0) {
      close(fd);
    }
    return -1;
  }
  plsdev(ctx->device);
  plsfile(own);
  plsetopt("geometry", "900x640");
  plscolbg(255, 255, 255);
  plscol0(15, 0, 0, 0); /* text and axes */
  plinit();
  plfont(1);
  /* x: areal strain; y: kV. The y range keeps the critical points and the
   * peak voltage in view and cuts the rise towards the stiffening limit. */
  double y_max_kV = 0.0;
  double v_crit = 0.0;
  for (int m = 0; m < 2; m++) {
    if (d->curve[m].exists) {
      v_crit = fmax(v_crit, d->curve[m].critical_V);
    }
  }
  if (v_crit > 0.0) {
    y_max_kV = 1.5e-3 * fmax(v_crit, ctx->cfg->voltage.peak_V);
  } else {
    /* no fold: show the curves up to 85 % of the way to the stiffening
     * limit, where they turn up steeply */
    const size_t i85 = (size_t)(0.85 * (double)(d->n - 1));
    const double v85 = fmax(d->curve[0].voltage_V[i85], d->curve[1].voltage_V[i85]);
    y_max_kV = 1.1e-3 * fmax(isfinite(v85) ? v85 : 0.0, ctx->cfg->voltage.peak_V);
  }
  if (!(y_max_kV > 0.0)) {
    y_max_kV = 1.0;
  }
  const double x_max = d->strain[d->n - 1];
  plcol0(15);
  pladv(0);
  plvpor(0.1, 0.95, 0.12, 0.9);
  plwind(0.0, x_max, 0.0, y_max_kV);
  plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
  char title[160];
  snprintf(title, sizeof title, "Quasi-static equilibrium, prestretch %.3g", d->prestretch);
  pllab("areal strain (#gl/#gl#dp#u)#u2#d - 1", "voltage (kV)", title);

  PLFLT *x = malloc(d->n * sizeof *x);
  PLFLT *y = malloc(d->n * sizeof *y);
  if (x == NULL || y == NULL) {
    free(x);
    free(y);
    plend();
    return -1;
  }
  static const int colour[2][3] = {{31, 119, 180}, {214, 39, 40}};
  for (int m = 0; m < 2; m++) {
    plscol0(2 + m, colour[m][0], colour[m][1], colour[m][2]);
    plcol0(2 + m);
    pllsty(m == 0 ? 1 : 2);
    plwidth(2.0);
    /* draw each admissible run of points, clipped to the window */
    size_t k = 0;
    for (size_t i = 0; i <= d->n; i++) {
      const int ok = i < d->n && isfinite(d->curve[m].voltage_V[i]) &&
                     1e-3 * d->curve[m].voltage_V[i] <= y_max_kV * 1.2;
      if (ok) {
        x[k] = d->strain[i];
        y[k] = 1e-3 * d->curve[m].voltage_V[i];
        k++;
      } else if (k > 0) {
        if (k > 1) {
          plline((PLINT)k, x, y);
        }
        k = 0;
      }
    }
    if (d->curve[m].exists) {
      PLFLT cx = d->curve[m].critical_strain;
      PLFLT cy = 1e-3 * d->curve[m].critical_V;
      pllsty(1);
      plssym(0.0, 1.4);
      plpoin(1, &cx, &cy, 4);
      char label[64];
      snprintf(label, sizeof label, "%.0f V", d->curve[m].critical_V);
      plschr(0.0, 0.8);
      plptex(cx, cy + 0.03 * y_max_kV, 1.0, 0.0, 0.5, label);
      plschr(0.0, 1.0);
    }
  }
  /* the configured peak voltage */
  plscol0(4, 90, 90, 90);
  plcol0(4);
  pllsty(3);
  plwidth(1.0);
  PLFLT px[2] = {0.0, x_max};
  PLFLT py[2] = {1e-3 * ctx->cfg->voltage.peak_V, 1e-3 * ctx->cfg->voltage.peak_V};
  plline(2, px, py);
  pllsty(1);

  /* legend */
  char text[3][96];
  for (int m = 0; m < 2; m++) {
    static const char *const name[2] = {"instantaneous (#gc = #gl#dp#u)", "relaxed (#gc = #gl)"};
    if (d->curve[m].exists) {
      snprintf(text[m], sizeof text[m], "%s, V#dc#u = %.0f V", name[m], d->curve[m].critical_V);
    } else {
      snprintf(text[m], sizeof text[m], "%s, no pull-in below the stiffening limit", name[m]);
    }
  }
  snprintf(text[2], sizeof text[2], "peak voltage %.0f V", ctx->cfg->voltage.peak_V);
  const char *texts[3] = {text[0], text[1], text[2]};
  PLINT opts[3] = {PL_LEGEND_LINE, PL_LEGEND_LINE, PL_LEGEND_LINE};
  PLINT tcol[3] = {15, 15, 15};
  PLINT lcol[3] = {2, 3, 4};
  PLINT lsty[3] = {1, 2, 3};
  PLFLT lwid[3] = {2.0, 2.0, 1.0};
  PLFLT lw = 0.0;
  PLFLT lh = 0.0;
  pllegend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, PL_POSITION_RIGHT | PL_POSITION_BOTTOM |
                                                                        PL_POSITION_INSIDE,
           0.03, 0.05, 0.1, 0, 0, 1, 0, 0, 3, opts, 1.0, 0.8, 2.0, 0.0, tcol, texts, NULL, NULL, NULL, NULL,
           lcol, lsty, lwid, NULL, NULL, NULL, NULL);
  free(x);
  free(y);
  const int bad = fflush(own) != 0 || ferror(own);
  plend(); /* closes own */
  return bad ? -1 : 0;
}

