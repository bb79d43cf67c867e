/* Newton-Broyden on F(x) = P(x) - x: fixed_point.h. */
#include "fixed_point.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void vsc_fp_work_free(vsc_fp_work *w) {
  gsl_matrix_free(w->jac);
  gsl_matrix_free(w->lu);
  gsl_permutation_free(w->perm);
  free(w->work);
  memset(w, 0, sizeof *w);
}

int vsc_fp_work_alloc(vsc_fp_work *w, int n) {
  memset(w, 0, sizeof *w);
  const size_t sn = (size_t)(n > 0 ? n : 1);
  w->n = n;
  w->jac = gsl_matrix_alloc(sn, sn);
  w->lu = gsl_matrix_alloc(sn, sn);
  w->perm = gsl_permutation_alloc(sn);
  w->work = malloc(4 * sn * sizeof *w->work);
  if (w->jac == NULL || w->lu == NULL || w->perm == NULL || w->work == NULL) {
    vsc_fp_work_free(w);
    return -1;
  }
  return 0;
}

double vsc_fp_vmax(const double *v, int n) {
  double m = 0.0;
  for (int i = 0; i < n; i++) {
    m = fmax(m, fabs(v[i]));
  }
  return m;
}

int vsc_fp_newton_step(vsc_fp_work *w, const double *f, double *dx) {
  const int n = w->n;
  int sign = 0;
  gsl_vector_const_view fv = gsl_vector_const_view_array(f, (size_t)n);
  gsl_vector_view dv = gsl_vector_view_array(dx, (size_t)n);
  if (gsl_matrix_memcpy(w->lu, w->jac) != GSL_SUCCESS || gsl_linalg_LU_decomp(w->lu, w->perm, &sign) != GSL_SUCCESS ||
      gsl_linalg_LU_solve(w->lu, w->perm, &fv.vector, &dv.vector) != GSL_SUCCESS) {
    return -1;
  }
  for (int i = 0; i < n; i++) {
    dx[i] = -dx[i];
    if (!isfinite(dx[i])) {
      return -1;
    }
  }
  return 0;
}

void vsc_fp_broyden(gsl_matrix *jac, const double *dx, const double *df, int n) {
  double dd = 0.0;
  for (int j = 0; j < n; j++) {
    dd += dx[j] * dx[j];
  }
  if (!(dd > 0.0)) {
    return;
  }
  for (int i = 0; i < n; i++) {
    double jd = 0.0;
    for (int j = 0; j < n; j++) {
      jd += gsl_matrix_get(jac, (size_t)i, (size_t)j) * dx[j];
    }
    const double r = (df[i] - jd) / dd;
    for (int j = 0; j < n; j++) {
      gsl_matrix_set(jac, (size_t)i, (size_t)j, gsl_matrix_get(jac, (size_t)i, (size_t)j) + r * dx[j]);
    }
  }
}

static void clear(const vsc_fp_map *m) {
  if (m->clear != NULL) {
    m->clear(m->ctx);
  }
}

/* The caller's Jacobian at x into w: 0 or -1. */
static int refresh(const vsc_fp_map *m, vsc_fp_work *w, const double *x, const double *f) {
  if (m->jacobian(m->ctx, x, f, w->jac) != 0) {
    return -1;
  }
  w->jac_ok = 1;
  return 0;
}

/* converged on the residual */
static int small_residual(const vsc_fp_params *par, vsc_fp_work *w, const double *x, const double *f) {
  w->residual = vsc_fp_vmax(f, w->n);
  return par->ftol > 0.0 && w->residual <= par->ftol * vsc_fp_vmax(x, w->n);
}

int vsc_fp_solve(const vsc_fp_map *m, const vsc_fp_params *par, vsc_fp_work *w, double *x, double *f, int have_f) {
  const int n = w->n;
  double *dx = w->work;
  double *xn = w->work + n;
  double *fn = w->work + 2 * n;
  double *df = w->work + 3 * n;
  if (!have_f && m->eval(m->ctx, x, f) != 0) {
    return 0;
  }
  if (small_residual(par, w, x, f)) {
    return 1; /* already the fixed point (no drive, or a run that ended on it) */
  }
  int refreshed = 0;
  if (!w->jac_ok) {
    if (refresh(m, w, x, f) != 0) {
      return 0;
    }
    refreshed = 1;
  }
  double prev = INFINITY;
  for (int iter = 0; iter < par->max_iters; iter++) {
    if (vsc_fp_newton_step(w, f, dx) != 0) {
      if (refreshed || refresh(m, w, x, f) != 0) {
        return 0;
      }
      refreshed = 1;
      continue;
    }
    const double s = m->size(m->ctx, dx, x);
    if (s <= par->xtol) {
      /* taken unevaluated: the caller checks the point with a tighter map */
      for (int i = 0; i < n; i++) {
        x[i] += dx[i];
      }
      return 1;
    }
    if (!refreshed && s > par->trust_step) {
      /* an inherited Jacobian that asks for a large step: a fresh one first */
      if (refresh(m, w, x, f) != 0) {
        return 0;
      }
      refreshed = 1;
      prev = INFINITY;
      continue;
    }
    if (iter >= 2 && s > 0.5 * prev) {
      /* no longer converging: the noise floor of P, or a poor Jacobian */
      if (s <= par->stall_xtol) {
        return 1;
      }
      if (!refreshed) {
        if (refresh(m, w, x, f) != 0) {
          return 0;
        }
        refreshed = 1;
        prev = INFINITY;
        continue;
      }
      return 0;
    }
    prev = s;
    /* the step, halved while the map cannot be integrated from there (a
     * Newton step into a state from which the period has no equilibrium) */
    int ok = 0;
    for (int half = 0; half < par->halvings && !ok; half++) {
      for (int i = 0; i < n; i++) {
        xn[i] = x[i] + dx[i];
      }
      clear(m);
      ok = m->eval(m->ctx, xn, fn) == 0;
      if (!ok) {
        for (int i = 0; i < n; i++) {
          dx[i] *= 0.5;
        }
      }
    }
    w->iterations++;
    if (!ok && par->refresh_blocked && !refreshed) {
      /* no step along this direction can be integrated: a fresh Jacobian */
      clear(m);
      if (refresh(m, w, x, f) != 0) {
        return 0;
      }
      refreshed = 1;
      prev = INFINITY;
      continue;
    }
    if (!ok) {
      return 0;
    }
    clear(m);
    for (int i = 0; i < n; i++) {
      df[i] = fn[i] - f[i];
    }
    vsc_fp_broyden(w->jac, dx, df, n);
    if (par->rearm) {
      refreshed = 0;
    }
    memcpy(x, xn, (size_t)n * sizeof *x);
    memcpy(f, fn, (size_t)n * sizeof *f);
    if (small_residual(par, w, x, f)) {
      return 1;
    }
  }
  return 0;
}
