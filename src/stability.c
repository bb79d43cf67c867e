/* Quasi-static voltage-stretch curves of the electroded membrane: the data
 * behind `viscodea stability` (viscodea.h, vsc_stability_compute).
 *
 * Two limits of the viscoelastic model, each the closed form of the force
 * balance (1') solved for V at given stretch (vsc_equilibrium_voltage):
 *   instantaneous: every dashpot frozen at the prestretch (xi = lambda_p),
 *                  the response to a ramp infinitely fast against tau;
 *   relaxed:       every dashpot fully relaxed (xi = lambda, the branch
 *                  springs carry no stress), a ramp infinitely slow.
 * On each, the critical (pull-in) voltage is the first local maximum of
 * V(lambda) above the prestretch, when there is one below the
 * strain-stiffening limit (vsc_critical_voltage). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "viscodea/viscodea.h"

struct vsc_stability {
  double prestretch;
  double lam_end; /* upper end of the grid (not a point of it) */
  size_t n;
  vsc_stability_point *points;
  vsc_stability_curve curve[2]; /* [VSC_QS_INSTANTANEOUS], [VSC_QS_RELAXED] */
};

static int admissible(const vsc_config *cfg, vsc_quasistatic mode, double lam) {
  double v = 0.0;
  return vsc_equilibrium_voltage(cfg, mode, lam, &v, NULL) == VSC_OK;
}

/* Supremum of the admissible stretch above lambda_p: every spring is
 * admissible below its Gent limit or Arruda-Boyce lock, so the admissible
 * set is an interval, found by doubling then bisection. INFINITY when none
 * is found below VSC_FOLD_SCAN_RATIO lambda_p, where the library's fold
 * search ends (springs without a lock only). */
static double stretch_limit(const vsc_config *cfg, vsc_quasistatic mode) {
  const double lp = cfg->prestretch;
  double lo = lp * (1.0 + 1e-9);
  double hi = 2.0 * lp;
  while (admissible(cfg, mode, hi)) {
    lo = hi;
    hi *= 2.0;
    if (hi > VSC_FOLD_SCAN_RATIO * lp) {
      return INFINITY;
    }
  }
  for (int it = 0; it < 200 && hi - lo > 1e-14 * hi; it++) {
    const double mid = 0.5 * (lo + hi);
    if (admissible(cfg, mode, mid)) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo;
}

static double areal(double lam, double lp) { return (lam / lp) * (lam / lp) - 1.0; }

void vsc_stability_free(vsc_stability *s) {
  if (s != NULL) {
    free(s->points);
    free(s);
  }
}

int vsc_stability_compute(const vsc_config *cfg, size_t n, vsc_stability **out, vsc_error *err) {
  if (out == NULL || cfg == NULL) {
    return vsc_error_set(err, VSC_EINVAL, NULL, "vsc_stability_compute: NULL argument");
  }
  *out = NULL;
  int rc = vsc_config_validate(cfg, err);
  if (rc != VSC_OK) {
    return rc;
  }
  n = n < 2 ? 2 : n;
  vsc_stability *s = calloc(1, sizeof *s);
  if (s == NULL || (s->points = malloc(n * sizeof *s->points)) == NULL) {
    vsc_stability_free(s);
    return vsc_error_set(err, VSC_ENOMEM, NULL, "out of memory");
  }
  const double lp = cfg->prestretch;
  s->prestretch = lp;
  double furthest = lp;
  for (int m = 0; m < 2; m++) {
    vsc_stability_curve *c = &s->curve[m];
    c->mode = m;
    c->stretch_limit = stretch_limit(cfg, (vsc_quasistatic)m);
    c->critical_voltage_V = NAN;
    c->critical_stretch = NAN;
    c->critical_strain = NAN;
    rc = vsc_critical_voltage(cfg, (vsc_quasistatic)m, &c->exists, &c->critical_voltage_V, &c->critical_stretch, err);
    if (rc != VSC_OK) {
      vsc_stability_free(s);
      return rc;
    }
    if (c->exists) {
      c->critical_strain = areal(c->critical_stretch, lp);
      furthest = fmax(furthest, c->critical_stretch);
    }
  }
  double hi = fmax(s->curve[0].stretch_limit, s->curve[1].stretch_limit);
  if (!isfinite(hi)) {
    hi = fmax(2.0 * furthest, 3.0 * lp);
  }
  s->lam_end = hi;
  s->n = n;
  for (size_t i = 0; i < n; i++) {
    /* n points on [lp, hi): the end is the stiffening limit, where V is
     * infinite */
    const double lam = lp + (hi - lp) * ((double)i / (double)n);
    double v[2];
    for (int m = 0; m < 2; m++) {
      if (vsc_equilibrium_voltage(cfg, (vsc_quasistatic)m, lam, &v[m], NULL) != VSC_OK) {
        v[m] = NAN;
      }
    }
    s->points[i] = (vsc_stability_point){lam, areal(lam, lp), v[0], v[1]};
  }
  *out = s;
  return VSC_OK;
}

const vsc_stability_curve *vsc_stability_curve_of(const vsc_stability *s, int mode) {
  return (s != NULL && (mode == VSC_QS_INSTANTANEOUS || mode == VSC_QS_RELAXED)) ? &s->curve[mode] : NULL;
}

const vsc_stability_point *vsc_stability_points(const vsc_stability *s, size_t *n) {
  if (n != NULL) {
    *n = s ? s->n : 0;
  }
  return s ? s->points : NULL;
}

double vsc_stability_stretch_end(const vsc_stability *s) { return s ? s->lam_end : NAN; }

double vsc_stability_prestretch(const vsc_stability *s) { return s ? s->prestretch : NAN; }
