/* Quasi-static voltage-stretch curves of the electroded region: the data
 * behind `viscodea stability`.
 *
 * Two limits of the viscoelastic model, each the closed form of the force
 * balance (1') solved for V at given stretch:
 *   instantaneous: every dashpot frozen at the prestretch (xi = lambda_p),
 *                  the response to a ramp infinitely fast against tau;
 *   relaxed:       every dashpot fully relaxed (xi = lambda, the branch
 *                  springs carry no stress), a ramp infinitely slow.
 * On each, the critical (pull-in) voltage is the first local maximum of
 * V(lambda) above the prestretch, when there is one below the
 * strain-stiffening limit. */
#ifndef VISCODEA_CLI_STABILITY_H
#define VISCODEA_CLI_STABILITY_H

#include <stddef.h>
#include <stdio.h>

#include "viscodea/viscodea.h"

typedef struct stab_curve {
  vsc_quasistatic mode;
  double lam_limit;  /* supremum of admissible stretch (strain-stiffening limit); INFINITY without one */
  int exists;        /* 1: a pull-in exists below lam_limit */
  double critical_V; /* critical voltage, V (NaN when none) */
  double critical_stretch; /* lambda at the fold (NaN when none) */
  double critical_strain;  /* areal strain (lambda/lambda_p)^2 - 1 at the fold (NaN when none) */
  double *voltage_V; /* V(stretch[i]) on this curve; NaN where not admissible */
} stab_curve;

typedef struct stab_data {
  double prestretch;
  double lam_hi;   /* upper end of the grid */
  size_t n;        /* grid points */
  double *stretch; /* lambda, from lambda_p up to (not including) lam_hi */
  double *strain;  /* areal strain (lambda/lambda_p)^2 - 1 */
  stab_curve curve[2]; /* [VSC_QS_INSTANTANEOUS], [VSC_QS_RELAXED] */
} stab_data;

/* Compute both curves on n >= 2 points. The grid runs from lambda_p to the
 * larger of the two strain-stiffening limits (or, with neo-Hookean springs
 * that have none, to twice the furthest fold / three times lambda_p).
 * Returns VSC_OK or a failure with err filled; free with stab_free(). */
int stab_compute(const vsc_config *cfg, size_t n, stab_data *out, vsc_error *err);

void stab_free(stab_data *d);

/* CSV: stretch,areal_strain,voltage_instantaneous_V,voltage_relaxed_V
 * (empty where a curve does not exist). Returns 0 or -1 on a write error. */
int stab_write_csv(FILE *f, const stab_data *d);

/* Human-readable summary of the critical voltages, one line per curve,
 * and a line comparing them with the configured peak voltage. */
int stab_write_summary(FILE *f, const stab_data *d, const vsc_config *cfg);

#endif
