/* Quasi-static limits: instantaneous (every branch frozen as it is at
 * rest: xi = lambda_p, a finite-linear branch's A = C^-1 of the
 * prestretch) and fully relaxed (xi = lambda, A = C^-1: the branches carry
 * no stress). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "circular.h"
#include "equilibrium.h"
#include "viscodea/viscodea.h"

static int setup(const vsc_config *cfg, vsc_quasistatic mode, vsc_homog *m, double *xi, vsc_error *err) {
  int rc = vsc_config_validate(cfg, err);
  if (rc != VSC_OK) {
    return rc;
  }
  vsc_config c = *cfg;
  if (mode == VSC_QS_RELAXED) {
    c.n_branches = 0;
  }
  vsc_homog_init(m, &c);
  /* instantaneous: every branch as it is at rest (dashpots at lambda_p, a
   * finite-linear branch's A = C^-1 of the prestretch) */
  vsc_homog_rest(m, xi);
  return VSC_OK;
}

/* message "what VALUE tail" */
static int fail(vsc_error *err, int status, const char *what, double v, const char *tail) {
  return vsc_error_set(err, status, NULL, "%s %g%s", what, v, tail);
}

static int refuse_circular(const vsc_config *cfg, const char *what, vsc_error *err) {
  if (cfg->geometry.shape != VSC_SHAPE_CIRCULAR) {
    return VSC_OK;
  }
  return vsc_error_set(err, VSC_EINVAL, "geometry.shape",
                       "%s is available for shape = homogeneous only (for circular, use vsc_equilibrium_stretch "
                       "or a run)",
                       what);
}

/* Circular: follow the branch from V = 0 in voltage steps, Newton on the
 * nodal radii warm-started from the previous step. Instantaneous: xi =
 * lambda_p everywhere; relaxed: no branch springs. stretch = r(A)/A. */
static int circular_stretch(const vsc_config *cfg, vsc_quasistatic mode, double voltage_V, double *stretch,
                            vsc_error *err) {
  vsc_config c = *cfg;
  if (mode == VSC_QS_RELAXED) {
    c.n_branches = 0;
  }
  vsc_circ *m = NULL;
  int rc = vsc_circ_alloc(&c, &m, err);
  if (rc != VSC_OK) {
    return rc;
  }
  const int n = vsc_circ_n_state(m);
  double *xi = malloc((size_t)(n + 1) * sizeof *xi);
  double *r = malloc((size_t)(m->ne + 1) * sizeof *r);
  if (xi == NULL || r == NULL) {
    free(xi);
    free(r);
    vsc_circ_free(m);
    return fail(err, VSC_ENOMEM, "out of memory at", voltage_V, " V");
  }
  vsc_circ_rest(m, xi); /* instantaneous: every branch as at rest */
  vsc_circ_uniform(m, r);
  rc = VSC_OK;
  const int steps = 64;
  for (int k = 1; k <= steps; k++) {
    vsc_circ_eq eq;
    if (vsc_circ_equilibrium(m, xi, voltage_V * k / steps, r, &eq) != 0) {
      rc = fail(err, VSC_ENOEQUIL, "no stable equilibrium of the circular membrane at", voltage_V * k / steps,
                " V on the branch from V = 0 (past a fold, pull-in)");
      break;
    }
  }
  if (rc == VSC_OK) {
    *stretch = r[m->ne_disc] / m->a_ref_m;
  }
  free(xi);
  free(r);
  vsc_circ_free(m);
  return rc;
}

int vsc_equilibrium_voltage(const vsc_config *cfg, vsc_quasistatic mode, double stretch, double *voltage_V,
                            vsc_error *err) {
  vsc_homog m;
  double xi[VSC_HOMOG_MAX_VISCOUS];
  int rc = setup(cfg, mode, &m, xi, err);
  if (rc != VSC_OK || (rc = refuse_circular(cfg, "vsc_equilibrium_voltage", err)) != VSC_OK) {
    return rc;
  }
  double f = 0.0;
  double fp = 0.0;
  if (!(stretch > 0.0) || vsc_eq_f(&m, stretch, xi, VSC_EQ_VOLTAGE, &f, &fp) != 0) {
    return fail(err, VSC_EINVAL, "stretch", stretch, " is outside the admissible range");
  }
  if (f < 0.0) {
    return fail(err, VSC_EINVAL, "no real voltage holds stretch", stretch, " (it needs a compressive load)");
  }
  const double v = sqrt(f / m.c_F_per_m3);
  if (!isfinite(v)) {
    return fail(err, VSC_EINVAL, "the voltage that holds stretch", stretch,
                " overflows (permittivity / thickness^2 too small)");
  }
  *voltage_V = v;
  return VSC_OK;
}

int vsc_equilibrium_stretch(const vsc_config *cfg, vsc_quasistatic mode, double voltage_V, double *stretch,
                            vsc_error *err) {
  vsc_homog m;
  double xi[VSC_HOMOG_MAX_VISCOUS];
  int rc = setup(cfg, mode, &m, xi, err);
  if (rc != VSC_OK) {
    return rc;
  }
  if (cfg->geometry.shape == VSC_SHAPE_CIRCULAR) {
    return circular_stretch(cfg, mode, voltage_V, stretch, err);
  }
  /* Follow the branch from V = 0 (where lambda = lambda_p) in voltage
   * steps, so that the root is the one continuous with the rest state. */
  double lam = m.lp;
  const int steps = 64;
  for (int k = 1; k <= steps; k++) {
    vsc_eq eq;
    if (vsc_eq_solve(&m, xi, voltage_V * k / steps, VSC_EQ_VOLTAGE, lam, &eq) != 0) {
      return fail(err, VSC_ENOCONV, "equilibrium solve failed at", voltage_V * k / steps, " V");
    }
    if (eq.beyond) {
      return fail(err, VSC_ENOEQUIL, "no equilibrium at", voltage_V, " V: past the fold (pull-in) of the branch");
    }
    lam = eq.lam;
  }
  *stretch = lam;
  return VSC_OK;
}

int vsc_critical_voltage(const vsc_config *cfg, vsc_quasistatic mode, int *exists, double *voltage_V, double *stretch,
                         vsc_error *err) {
  vsc_homog m;
  double xi[VSC_HOMOG_MAX_VISCOUS];
  int rc = setup(cfg, mode, &m, xi, err);
  if (rc != VSC_OK || (rc = refuse_circular(cfg, "vsc_critical_voltage", err)) != VSC_OK) {
    return rc;
  }
  double lam_f = 0.0;
  double f_f = 0.0;
  if (vsc_eq_fold(&m, xi, VSC_EQ_VOLTAGE, m.lp, exists, &lam_f, &f_f) != 0) {
    return fail(err, VSC_ENOCONV, "fold search failed from stretch", m.lp, "");
  }
  if (*exists) {
    const double v = sqrt(f_f / m.c_F_per_m3);
    if (!isfinite(v)) {
      return fail(err, VSC_EINVAL, "the critical voltage at stretch", lam_f,
                  " overflows (permittivity / thickness^2 too small)");
    }
    *voltage_V = v;
    *stretch = lam_f;
  }
  return VSC_OK;
}
