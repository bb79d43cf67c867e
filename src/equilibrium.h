/* Equilibrium stretch of the homogeneous model on the branch continuous
 * with the past (numerics on top of homog.h).
 *
 * The electrical drive is either the voltage V across the film (voltage
 * control) or the film's charge, written as u = Q / C0 = V lambda^4 with
 * C0 the capacitance in the reference state (charge control, the film
 * behind a series resistance). Both are R = A(lambda; xi) - c X^2 lambda^p,
 * X = V with p = 4, X = u with p = -4, so
 *   R = lambda^p (f_p(lambda) - c X^2),   f_p = A lambda^-p,
 * and the equilibrium drive along the curve is X^2 = f_p(lambda)/c. The
 * stable branch (dR/dlambda > 0 at the root) is where f_p' > 0, i.e.
 * D_p = lambda A' - p A > 0; it ends at the first local maximum of f_p (the
 * fold). Under voltage control that is pull-in; under charge control
 * (D = lambda A' + 4 A) a fold needs a strongly softening A and is rare. */
#ifndef VSC_EQUILIBRIUM_H
#define VSC_EQUILIBRIUM_H

#include "homog.h"

enum {
  VSC_EQ_VOLTAGE = 4, /* X = V, the film voltage */
  VSC_EQ_CHARGE = -4  /* X = u = V lambda^4, the charge over C0 */
};

typedef struct vsc_eq {
  double lam;     /* root on the branch; the fold stretch when beyond == 1 */
  double dR_dlam; /* dR/dlambda at lam, Pa (> 0 on the branch) */
  double margin;  /* > 0 on the branch, 0 at the fold, < 0 beyond it */
  int beyond;     /* 1: c X^2 exceeds the fold value: no root on this branch */
  int iters;      /* Newton iterations used */
} vsc_eq;

/* Solve R(lambda; xi, X) = 0 (power p = VSC_EQ_VOLTAGE or VSC_EQ_CHARGE)
 * starting from hint (a previous root). The step from one iterate to the
 * next is capped at max_step_rel * lambda while the branch is being
 * followed, and every iterate checks f_p' > 0, so that the solution never
 * jumps across a fold to another root.
 * Returns 0, or -1 when no admissible iterate could be found. */
int vsc_eq_solve(const vsc_homog *m, const double *xi, double drive, int power, double hint, vsc_eq *out);

/* First fold of f_p above a stretch where f_p' > 0: lam_lo must have
 * f_p' > 0. Scans upward with the same step cap; *found = 0 when f_p' stays
 * positive up to the admissible limit (no fold). */
int vsc_eq_fold(const vsc_homog *m, const double *xi, int power, double lam_lo, int *found, double *lam_fold,
                double *f_fold);

/* f_p(lambda) = A lambda^-p (Pa) and f_p' (Pa per unit stretch). */
int vsc_eq_f(const vsc_homog *m, double lam, const double *xi, int power, double *f, double *fp);

#endif
