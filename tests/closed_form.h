/* Independent closed forms of the seed's model (docs/model.md) for the
 * tests of the physics and of the stability curves: the Gent stress, and
 * the force balance (1') solved for the voltage. Written out here, apart
 * from the library's code under test. */
#ifndef VSC_TEST_CLOSED_FORM_H
#define VSC_TEST_CLOSED_FORM_H

#include <math.h>

#include "viscodea/viscodea.h"

/* Gent equibiaxial Cauchy stress (Pa) at stretch a (jlim infinite:
 * neo-Hookean). */
static double gent(double mu, double jlim, double a) {
  const double i1m3 = 2.0 * a * a + pow(a, -4.0) - 3.0;
  return mu * (a * a - pow(a, -4.0)) / (isinf(jlim) ? 1.0 : 1.0 - i1m3 / jlim);
}

/* (1') solved for V at stretch lam with every branch at xi (xi <= 0: the
 * branches relaxed, carrying no stress), for Gent springs. NaN when
 * V^2 < 0. */
static double volts(const vsc_config *c, double lam, double xi) {
  const double lp = c->prestretch;
  const double h0 = c->thickness_m;
  double a = gent(c->equilibrium.mu_Pa, c->equilibrium.jlim, lam) -
             gent(c->equilibrium.mu_Pa, c->equilibrium.jlim, lp) * lam / lp;
  for (int b = 0; b < c->n_branches && xi > 0.0; b++) {
    a += gent(c->branch[b].spring.mu_Pa, c->branch[b].spring.jlim, lam / xi);
  }
  if (c->electrode_thickness_m > 0.0) {
    a += c->electrode_thickness_m * lp * lp / h0 * gent(c->electrode.mu_Pa, c->electrode.jlim, lam / lp);
  }
  return sqrt(a * h0 * h0 / (c->permittivity_F_per_m * pow(lam, 4.0)));
}

#endif
