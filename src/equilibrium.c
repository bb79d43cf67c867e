/* Safeguarded Newton for the equilibrium stretch, with fold detection. */
#include "equilibrium.h"

#include <math.h>

/* Largest relative step while following the branch into unexplored
 * territory. A fold (f' changing sign) narrower than this could be missed;
 * 2 % is far below the width of the folds of the spring laws here (an Ogden
 * term with |alpha| near its bound 50 changes its stress by a factor e per
 * step, and could hide a max-min pair narrower than that). */
#define BRANCH_STEP_REL 0.02
#define MAX_ITERS 2000
#define REL_TOL 1e-14
/* Newton converges quadratically: once a step is below EARLY_REL (and the
 * iterate is well inside the branch, where f''/f' is of order one), the
 * updated iterate is accurate to about EARLY_REL^2 and is accepted without
 * another evaluation. */
#define EARLY_REL 1e-7
#define EARLY_MARGIN 1e-2

int vsc_eq_f(const vsc_homog *m, double lam, const double *xi, int power, double *f, double *fp) {
  double a = 0.0;
  double a1 = 0.0;
  if (vsc_homog_A(m, lam, xi, &a, &a1, NULL) != 0) {
    return -1;
  }
  const double l2 = lam * lam;
  const double l4 = l2 * l2;
  if (power == VSC_EQ_VOLTAGE) {
    *f = a / l4;
    *fp = (lam * a1 - 4.0 * a) / (l4 * lam);
  } else {
    *f = a * l4;
    *fp = (lam * a1 + 4.0 * a) * l2 * lam;
  }
  return 0;
}

/* D = lambda A' - p A (sign of f_p') and D' = lambda A'' + (1 - p) A'. */
static int eval_d(const vsc_homog *m, double lam, const double *xi, int power, double *d, double *dd) {
  double a = 0.0;
  double a1 = 0.0;
  double a2 = 0.0;
  if (vsc_homog_A(m, lam, xi, &a, &a1, &a2) != 0) {
    return -1;
  }
  *d = lam * a1 - power * a;
  *dd = lam * a2 + (1 - power) * a1;
  return 0;
}

/* Scale that makes the margin lambda f_p' comparable between the two
 * controls near the prestretch (f_p' ~ A' lambda^-p-1): lambda_p^(p-4). */
static double margin_scale(const vsc_homog *m, int power) {
  if (power == VSC_EQ_VOLTAGE) {
    return 1.0;
  }
  const double l2 = m->lp * m->lp;
  const double l4 = l2 * l2;
  return 1.0 / (l4 * l4);
}

/* Zero of D in [lo, hi] with D(lo) > 0 >= D(hi): Newton safeguarded by
 * bisection. */
static int locate_fold(const vsc_homog *m, const double *xi, int power, double lo, double hi, double *lam_fold,
                       int *iters) {
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < 200; it++) {
    double d = 0.0;
    double dd = 0.0;
    if (eval_d(m, x, xi, power, &d, &dd) != 0) {
      return -1;
    }
    (*iters)++;
    if (d > 0.0) {
      lo = x;
    } else {
      hi = x;
    }
    double next = (dd != 0.0) ? x - d / dd : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) {
      next = 0.5 * (lo + hi);
    }
    if (fabs(next - x) <= REL_TOL * x || hi - lo <= REL_TOL * hi) {
      *lam_fold = next;
      return 0;
    }
    x = next;
  }
  return -1;
}

int vsc_eq_fold(const vsc_homog *m, const double *xi, int power, double lam_lo, int *found, double *lam_fold,
                double *f_fold) {
  /* Without a lock (every spring's stress finite at any stretch) the scan
   * ends at VSC_FOLD_SCAN_RATIO lambda_p: no fold below it. */
  const double lock = vsc_homog_lambda_limit(m, xi);
  const double lim = isfinite(lock) ? lock : VSC_FOLD_SCAN_RATIO * m->lp;
  double x = lam_lo;
  double f = 0.0;
  double fp = 0.0;
  int iters = 0;
  *found = 0;
  if (vsc_eq_f(m, x, xi, power, &f, &fp) != 0 || !(fp > 0.0)) {
    return -1;
  }
  for (int it = 0; it < 100000; it++) {
    double next = x * (1.0 + BRANCH_STEP_REL);
    if (next >= lim && !isfinite(lock)) {
      return 0; /* no fold up to the scan's end */
    }
    if (next >= lim) {
      next = 0.5 * (x + lim);
      if (next - x <= REL_TOL * x) {
        return 0; /* reached the stiffening limit: no fold */
      }
    }
    if (vsc_eq_f(m, next, xi, power, &f, &fp) != 0) {
      return -1;
    }
    if (!(fp > 0.0)) {
      if (locate_fold(m, xi, power, x, next, lam_fold, &iters) != 0) {
        return -1;
      }
      double fpf = 0.0;
      if (vsc_eq_f(m, *lam_fold, xi, power, f_fold, &fpf) != 0) {
        return -1;
      }
      *found = 1;
      return 0;
    }
    x = next;
  }
  return -1;
}

int vsc_eq_solve(const vsc_homog *m, const double *xi, double drive, int power, double hint, vsc_eq *out) {
  const double target = m->c_F_per_m3 * drive * drive;
  const double mscale = margin_scale(m, power);
  const double lim = vsc_homog_lambda_limit(m, xi);
  double lam = hint;
  double f = 0.0;
  double fp = 0.0;
  int iters = 0;

  if (!(lam > 0.0) || !(lam < lim)) {
    lam = isfinite(lim) ? fmin(m->lp, 0.5 * (lim + 1.0)) : m->lp;
  }
  /* Step down until the start is on a stable branch (f' > 0) and admissible. */
  for (;;) {
    if (vsc_eq_f(m, lam, xi, power, &f, &fp) == 0 && fp > 0.0) {
      break;
    }
    lam /= 1.0 + BRANCH_STEP_REL;
    if (++iters > MAX_ITERS) {
      return -1;
    }
  }

  double lo = 0.0; /* verified point on the branch with f < target */
  double hi = lim; /* verified bound: f >= target there, or the fold */
  int hi_verified = 0;
  out->beyond = 0;
  for (;;) {
    if (++iters > MAX_ITERS) {
      return -1;
    }
    const double r = f - target;
    if (r < 0.0) {
      lo = lam;
    } else {
      hi = lam;
      hi_verified = 1;
    }
    double step = -r / fp;
    const double cap = BRANCH_STEP_REL * lam;
    if (step > cap) {
      step = cap;
    } else if (step < -cap) {
      step = -cap;
    }
    double next = lam + step;
    if (next <= lo || next >= hi) {
      /* Overshoot: bisect between verified points only, never towards an
       * unexplored bound, which may lie beyond a fold. */
      next = (hi_verified && lo > 0.0) ? 0.5 * (lo + hi) : (next >= hi) ? 0.5 * (lam + hi) : 0.5 * (lam + lo);
    }
    if (fabs(next - lam) <= REL_TOL * lam) {
      /* the last update too: the root to rounding, whatever the start
       * (f and f' are kept from lam: only the derivative outputs use them) */
      lam = next;
      break;
    }
    if (fabs(next - lam) <= EARLY_REL * lam && lam * fp * mscale > EARLY_MARGIN * m->mu_ref_Pa) {
      /* f and f' are kept from lam: only the derivative outputs use them. */
      lam = next;
      break;
    }
    double fn = 0.0;
    double fpn = 0.0;
    if (vsc_eq_f(m, next, xi, power, &fn, &fpn) != 0) {
      hi = next; /* inadmissible: the limit is closer than thought */
      continue;
    }
    if (!(fpn > 0.0)) {
      /* Crossed the fold between lam (f' > 0) and next. */
      double lam_f = 0.0;
      const double a = (next > lam) ? lam : next;
      const double b = (next > lam) ? next : lam;
      if (next < lam || locate_fold(m, xi, power, a, b, &lam_f, &iters) != 0) {
        return -1;
      }
      double ff = 0.0;
      double fpf = 0.0;
      if (vsc_eq_f(m, lam_f, xi, power, &ff, &fpf) != 0) {
        return -1;
      }
      if (target > ff) {
        out->lam = lam_f;
        out->dR_dlam = 0.0;
        out->margin = -(target - ff) * mscale / m->mu_ref_Pa;
        out->beyond = 1;
        out->iters = iters;
        return 0;
      }
      hi = lam_f;
      hi_verified = 1;
      next = 0.5 * (lam + lam_f);
      if (vsc_eq_f(m, next, xi, power, &fn, &fpn) != 0 || !(fpn > 0.0)) {
        return -1;
      }
    }
    lam = next;
    f = fn;
    fp = fpn;
  }
  const double l2 = lam * lam;
  out->lam = lam;
  if (power == VSC_EQ_VOLTAGE) {
    /* dR/dlambda = lambda^4 f' + 4 lambda^3 (f - target) */
    out->dR_dlam = l2 * l2 * fp + 4.0 * l2 * lam * (f - target);
  } else {
    /* dR/dlambda = lambda^-4 f' - 4 lambda^-5 (f - target) */
    out->dR_dlam = (fp - 4.0 * (f - target) / lam) / (l2 * l2);
  }
  out->margin = lam * fp * mscale / m->mu_ref_Pa;
  out->iters = iters;
  return 0;
}
