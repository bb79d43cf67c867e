/* Limit cycle by Powell's hybrid method (GSL hybridsj) on
 * F(y) = P(y) - y, P the map of the state over one voltage cycle.
 * The Jacobian is a forward difference of P; P itself is integrated at
 * tighter tolerances than the run so that the difference quotient and the
 * fixed point are accurate (the map contracts slowly when tau >> period,
 * which amplifies the integration error of P by 1/(1 - P')). */
#include "steady.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_multiroots.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "viscodea/viscodea.h"

#define STEADY_MAX_ITERS 60
#define FD_REL_STEP 1e-6

typedef struct map_ctx {
  vsc_driver *d;
  const vsc_system *sys;
  const vsc_waveform *wf;
  double tol_scale;
  int unstable; /* the map reached a fold */
  int failed;   /* the integration failed */
  vsc_error err;
} map_ctx;

/* Model-state part of the system (the quadratures are not part of the
 * cycle map's state). */
static int n_model(const vsc_system *sys) { return sys->n - sys->n_quad; }

static int eval_map(map_ctx *mc, const double *y0, double *y1) {
  double y[VSC_MAX_STATES] = {0};
  memcpy(y, y0, (size_t)n_model(mc->sys) * sizeof *y0);
  int k0 = 0;
  int k1 = 0;
  vsc_waveform_cycle_pieces(mc->wf, 0, &k0, &k1);
  const int rc = vsc_driver_pieces(mc->d, k0, k1, y, mc->tol_scale, NULL, &mc->err);
  memcpy(y1, y, (size_t)n_model(mc->sys) * sizeof *y1);
  if (rc == VSC_INSTABILITY) {
    mc->unstable = 1;
    return GSL_EDOM;
  }
  if (rc != VSC_OK) {
    mc->failed = 1;
    return GSL_EFAILED;
  }
  return GSL_SUCCESS;
}

static int f_cb(const gsl_vector *x, void *params, gsl_vector *f) {
  map_ctx *mc = params;
  double y0[VSC_MAX_STATES] = {0};
  double y1[VSC_MAX_STATES] = {0};
  const int n = n_model(mc->sys);
  for (int i = 0; i < n; i++) {
    y0[i] = gsl_vector_get(x, (size_t)i);
  }
  const int rc = eval_map(mc, y0, y1);
  if (rc != GSL_SUCCESS) {
    return rc;
  }
  for (int i = 0; i < n; i++) {
    gsl_vector_set(f, (size_t)i, y1[i] - y0[i]);
  }
  return GSL_SUCCESS;
}

static int fdf_cb(const gsl_vector *x, void *params, gsl_vector *f, gsl_matrix *jac) {
  map_ctx *mc = params;
  const int n = n_model(mc->sys);
  int rc = f_cb(x, params, f);
  if (rc != GSL_SUCCESS) {
    return rc;
  }
  double y0[VSC_MAX_STATES];
  double y1[VSC_MAX_STATES];
  for (int j = 0; j < n; j++) {
    for (int i = 0; i < n; i++) {
      y0[i] = gsl_vector_get(x, (size_t)i);
    }
    const double h = FD_REL_STEP * fmax(fabs(y0[j]), 1.0);
    y0[j] += h;
    if ((rc = eval_map(mc, y0, y1)) != GSL_SUCCESS) {
      return rc;
    }
    for (int i = 0; i < n; i++) {
      const double fi = y1[i] - y0[i];
      gsl_matrix_set(jac, (size_t)i, (size_t)j, (fi - gsl_vector_get(f, (size_t)i)) / h);
    }
  }
  return GSL_SUCCESS;
}

static int df_cb(const gsl_vector *x, void *params, gsl_matrix *jac) {
  map_ctx *mc = params;
  gsl_vector *f = gsl_vector_alloc((size_t)n_model(mc->sys));
  if (f == NULL) {
    return GSL_ENOMEM;
  }
  const int rc = fdf_cb(x, params, f, jac);
  gsl_vector_free(f);
  return rc;
}

int vsc_steady_solve(vsc_driver *d, const vsc_system *sys, const vsc_waveform *wf, const double *y_guess,
                     double map_tol_scale, vsc_steady *out, vsc_error *err) {
  memset(out, 0, sizeof *out);
  const int n = n_model(sys);
  map_ctx mc = {.d = d, .sys = sys, .wf = wf, .tol_scale = map_tol_scale};
  double y[VSC_MAX_STATES] = {0};
  if (n == 0) {
    /* Purely elastic: every cycle is the same; the first one is the limit. */
    out->found = 1;
    memcpy(y, y_guess, (size_t)sys->n * sizeof *y);
  } else {
    gsl_multiroot_function_fdf fn = {.f = f_cb, .df = df_cb, .fdf = fdf_cb, .n = (size_t)n, .params = &mc};
    gsl_multiroot_fdfsolver *s = gsl_multiroot_fdfsolver_alloc(gsl_multiroot_fdfsolver_hybridsj, (size_t)n);
    gsl_vector *x = gsl_vector_alloc((size_t)n);
    if (s == NULL || x == NULL) {
      gsl_multiroot_fdfsolver_free(s);
      gsl_vector_free(x);
      if (err) {
        err->status = VSC_ENOMEM;
        snprintf(err->message, sizeof err->message, "out of memory in the steady-state solver");
      }
      return VSC_ENOMEM;
    }
    for (int i = 0; i < n; i++) {
      gsl_vector_set(x, (size_t)i, y_guess[i]);
    }
    int status = gsl_multiroot_fdfsolver_set(s, &fn, x);
    int iter = 0;
    while (status == GSL_SUCCESS && iter < STEADY_MAX_ITERS) {
      iter++;
      status = gsl_multiroot_fdfsolver_iterate(s);
      if (status != GSL_SUCCESS) {
        break;
      }
      double fmax = 0.0;
      double dxmax = 0.0;
      double xmax = 0.0;
      for (int i = 0; i < n; i++) {
        fmax = fmax > fabs(gsl_vector_get(s->f, (size_t)i)) ? fmax : fabs(gsl_vector_get(s->f, (size_t)i));
        dxmax = dxmax > fabs(gsl_vector_get(s->dx, (size_t)i)) ? dxmax : fabs(gsl_vector_get(s->dx, (size_t)i));
        xmax = xmax > fabs(gsl_vector_get(s->x, (size_t)i)) ? xmax : fabs(gsl_vector_get(s->x, (size_t)i));
      }
      out->map_residual = fmax;
      if (dxmax <= 1e-13 * xmax || fmax <= 1e-14 * xmax) {
        status = GSL_SUCCESS;
        out->found = 1;
        break;
      }
    }
    out->iterations = iter;
    for (int i = 0; i < n; i++) {
      y[i] = gsl_vector_get(s->x, (size_t)i);
    }
    gsl_multiroot_fdfsolver_free(s);
    gsl_vector_free(x);
    if (!out->found) {
      if (mc.unstable) {
        snprintf(out->note, sizeof out->note,
                 "no limit cycle: cycling from the candidate states reaches the instability");
      } else if (mc.failed) {
        snprintf(out->note, sizeof out->note, "no limit cycle: integration of the cycle map failed: %.100s",
                 mc.err.message);
      } else {
        snprintf(out->note, sizeof out->note, "steady-state iteration did not converge in %d iterations (%s)",
                 iter, gsl_strerror(status));
      }
      return VSC_OK;
    }
  }
  /* One cycle on the limit cycle, tracked, for its metrics. */
  vsc_track tr;
  vsc_track_init(&tr, 0, 0);
  int k0 = 0;
  int k1 = 0;
  vsc_waveform_cycle_pieces(wf, 0, &k0, &k1);
  for (int i = n; i < sys->n; i++) {
    y[i] = 0.0;
  }
  const int rc = vsc_driver_pieces(d, k0, k1, y, map_tol_scale, &tr, &mc.err);
  if (rc == VSC_OK && tr.n_cycles == 1) {
    out->max_strain = tr.cycles[0].max_strain;
    out->time_of_max_s = tr.cycles[0].time_of_max_s;
    out->residual_strain = tr.cycles[0].residual_strain;
    out->dissipation_J_per_m3 = tr.cycles[0].dissipation_J_per_m3;
    out->electrical_work_J_per_m3 = tr.cycles[0].electrical_work_J_per_m3;
    out->resistor_heat_J_per_m3 = tr.cycles[0].resistor_heat_J_per_m3;
    out->film_peak_V = tr.cycles[0].film_peak_V;
  } else {
    out->found = 0;
    snprintf(out->note, sizeof out->note, "%s",
             rc == VSC_INSTABILITY ? "no limit cycle: the periodic state reaches the instability"
                                   : "integration of the limit cycle failed");
  }
  vsc_track_free(&tr);
  return VSC_OK;
}
