/* Newton-Broyden on F(x) = P(x) - x, the fixed point of a one-period map
 * P: the limit cycle of a run (steady.c, the map of one voltage cycle) and
 * the periodic orbit of a frequency response (response.c, the map of one
 * period of the sine). The callers own the map, its Jacobian and the
 * measure of a step; this file owns the iteration:
 *
 *   dx = -J^-1 F(x); converged when size(dx, x) <= xtol (the step is then
 *   taken unevaluated: the callers check the point with a tighter map) or
 *   when max|F| <= ftol max|x|; a step from which the map cannot be
 *   integrated is halved; J is updated by Broyden's rank-one formula after
 *   every accepted step and replaced by the caller's Jacobian when the
 *   iteration stalls (the step no longer halves), when the step is
 *   singular, and, as the parameters ask, when the first step from an
 *   inherited J is beyond a trust size or no halving of a step can be
 *   integrated. Private to the library. */
#ifndef VSC_FIXED_POINT_H
#define VSC_FIXED_POINT_H

#include <gsl/gsl_matrix.h>
#include <gsl/gsl_permutation.h>

typedef struct vsc_fp_map {
  void *ctx;
  /* F(x) into f: 0, or -1 when the map cannot be integrated from x (the
   * reason kept by ctx) */
  int (*eval)(void *ctx, const double *x, double *f);
  /* F'(x) into jac, f = F(x): 0 or -1 */
  int (*jacobian)(void *ctx, const double *x, const double *f, gsl_matrix *jac);
  /* the size of a step dx from x, dimensionless (compared with xtol) */
  double (*size)(void *ctx, const double *dx, const double *x);
  /* forget the failure of a trial evaluation (may be NULL): called before
   * every trial step, after an accepted one and before a refresh that
   * follows a direction with no integrable step */
  void (*clear)(void *ctx);
} vsc_fp_map;

typedef struct vsc_fp_params {
  int max_iters;
  double xtol;         /* converged: the next step's size at most this */
  double stall_xtol;   /* stalled (the step no longer halves) but accepted at most this */
  double ftol;         /* converged: max|F| <= ftol max|x|; 0: not used */
  int halvings;        /* a step from which the map cannot be integrated: halved at most this often */
  double trust_step;   /* a step beyond it from an inherited Jacobian refreshes the Jacobian first (INFINITY: never) */
  int refresh_blocked; /* no halving can be integrated: refresh the Jacobian and go on (else stop) */
  int rearm;           /* an accepted step allows the next refresh (else one refresh per solve) */
} vsc_fp_params;

/* The iteration's linear algebra and state. */
typedef struct vsc_fp_work {
  int n;
  gsl_matrix *jac; /* F'(x) or its Broyden approximation */
  gsl_matrix *lu;
  gsl_permutation *perm;
  double *work;    /* 4 n */
  int jac_ok;      /* jac holds a Jacobian (an inherited one counts) */
  int iterations;  /* accepted steps, over every solve */
  double residual; /* max|F| at the last evaluated iterate */
} vsc_fp_work;

/* 0, or -1 out of memory (nothing to free then). */
int vsc_fp_work_alloc(vsc_fp_work *w, int n);
void vsc_fp_work_free(vsc_fp_work *w);

/* dx = -jac^-1 f; -1 when jac is singular or the step not finite. */
int vsc_fp_newton_step(vsc_fp_work *w, const double *f, double *dx);

/* Broyden's update J += ((df - J dx) dx^T) / (dx^T dx). */
void vsc_fp_broyden(gsl_matrix *jac, const double *dx, const double *df, int n);

/* max_i |v_i| */
double vsc_fp_vmax(const double *v, int n);

/* From x (f = F(x) when have_f, else evaluated here): 1 converged (x the
 * fixed point, f = F at the last evaluated iterate), 0 stalled or failed
 * (the map's ctx says which). A Jacobian in w (jac_ok) is used first. */
int vsc_fp_solve(const vsc_fp_map *m, const vsc_fp_params *par, vsc_fp_work *w, double *x, double *f, int have_f);

#endif
