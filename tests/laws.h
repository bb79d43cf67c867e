/* Spring laws with VHB-like parameters, shared by the tests of the laws
 * (test_springs.c, test_laws.c). Every one validates as an equilibrium
 * spring at the seed's prestretch 3 and as a branch spring. */
#ifndef VSC_TEST_LAWS_H
#define VSC_TEST_LAWS_H

#include <math.h>

#include "viscodea/viscodea.h"

#define N_TEST_LAWS 6

/* Law i of the set, scaled so that its initial shear modulus is about
 * g0_Pa: gent, neo-hookean, mooney-rivlin, yeoh (negative c20), ogden
 * (three terms, one with a negative exponent), arruda-boyce (lambda_L of
 * Wang et al. 2016). */
static vsc_spring test_law(int i, double g0_Pa) {
  /* every key unset, as a configuration file starts a spring */
  vsc_config unset;
  vsc_config_init(&unset);
  vsc_spring s = unset.equilibrium;
  switch (i) {
  case 0:
    s.model = VSC_SPRING_GENT;
    s.mu_Pa = g0_Pa;
    s.jlim = 110.0;
    break;
  case 1:
    s.model = VSC_SPRING_NEO_HOOKEAN;
    s.mu_Pa = g0_Pa;
    break;
  case 2:
    s.model = VSC_SPRING_MOONEY_RIVLIN; /* G0 = 2 (c10 + c01) */
    s.c10_Pa = 0.42 * g0_Pa;
    s.c01_Pa = 0.08 * g0_Pa;
    break;
  case 3:
    s.model = VSC_SPRING_YEOH; /* G0 = 2 c10; c20^2 < 3 c10 c30 */
    s.c10_Pa = 0.5 * g0_Pa;
    s.c20_Pa = -4e-3 * g0_Pa;
    s.c30_Pa = 1e-4 * g0_Pa;
    break;
  case 4:
    s.model = VSC_SPRING_OGDEN; /* G0 = sum mu_p */
    s.ogden_mu_Pa[0] = 0.85 * g0_Pa;
    s.ogden_alpha[0] = 1.3;
    s.ogden_mu_Pa[1] = 0.002 * g0_Pa;
    s.ogden_alpha[1] = 5.0;
    s.ogden_mu_Pa[2] = 0.148 * g0_Pa;
    s.ogden_alpha[2] = -2.0;
    break;
  default:
    s.model = VSC_SPRING_ARRUDA_BOYCE; /* G0 = mu (3 L^2 - 1)/(3 (L^2 - 1)) ~ 1.019 mu */
    s.mu_Pa = g0_Pa / 1.019;
    s.lambda_lock = 5.99;
    break;
  }
  return s;
}

#endif
