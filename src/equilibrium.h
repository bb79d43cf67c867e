/* Equilibrium stretch of the homogeneous model on the branch continuous
 * with the past (numerics on top of homog.h).
 *
 * At fixed dashpot stretches xi, R = lambda^4 (f(lambda) - c V^2) with
 * f = A / lambda^4, so the equilibrium voltage along the curve is
 * V^2 = f(lambda)/c. The stable branch is where f' > 0; it ends at the first
 * local maximum of f (the fold, pull-in). */
#ifndef VSC_EQUILIBRIUM_H
#define VSC_EQUILIBRIUM_H

#include "homog.h"

typedef struct vsc_eq {
  double lam;     /* root on the branch; the fold stretch when beyond == 1 */
  double dR_dlam; /* dR/dlambda at lam, Pa (> 0 on the branch) */
  double margin;  /* > 0 on the branch, 0 at the fold, < 0 beyond it */
  int beyond;     /* 1: c V^2 exceeds the fold value: no root on this branch */
  int iters;      /* Newton iterations used */
} vsc_eq;

/* Solve R(lambda; xi, V) = 0 starting from hint (a previous root). The step
 * from one iterate to the next is capped at max_step_rel * lambda while the
 * branch is being followed, and every iterate checks f' > 0, so that the
 * solution never jumps across a fold to another root.
 * Returns 0, or -1 when no admissible iterate could be found. */
int vsc_eq_solve(const vsc_homog *m, const double *xi, double voltage_V,
                 double hint, vsc_eq *out);

/* First fold of f above a stretch where f' > 0: lam_lo must have f' > 0.
 * Scans upward with the same step cap; *found = 0 when f' stays positive up
 * to the admissible limit (no fold). */
int vsc_eq_fold(const vsc_homog *m, const double *xi, double lam_lo,
                int *found, double *lam_fold, double *f_fold);

/* f(lambda) = A / lambda^4 (Pa) and f' (Pa per unit stretch). */
int vsc_eq_f(const vsc_homog *m, double lam, const double *xi, double *f,
             double *fp);

#endif
