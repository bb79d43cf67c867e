/* Hyperelastic springs under equibiaxial stretch (physics only). */
#ifndef VSC_SPRING_H
#define VSC_SPRING_H

#include "viscodea/viscodea.h"

/* Equibiaxial Cauchy stress of a spring at in-plane stretch a and its first
 * two derivatives with respect to a:
 *   sigma(a) = mu (a^2 - a^-4) / (1 - (2 a^2 + a^-4 - 3) / J)        (Pa)
 * Returns 0 inside the admissible range, -1 outside (a <= 0 or at/after the
 * Gent limit); the outputs are then untouched. d1/d2 may be NULL. */
int vsc_spring_eval(const vsc_spring *s, double a, double *sigma_Pa,
                    double *d1_Pa, double *d2_Pa);

/* Largest admissible equibiaxial stretch of the spring (+inf for
 * neo-Hookean): the root of 2 a^2 + a^-4 - 3 = J above 1. */
double vsc_spring_max_stretch(const vsc_spring *s);

/* Strain energy per unit reference volume at equibiaxial stretch a, J/m^3:
 *   W = -(mu J / 2) ln(1 - (2 a^2 + a^-4 - 3)/J)  (Gent),
 *   W = (mu / 2)(2 a^2 + a^-4 - 3)                (neo-Hookean). */
double vsc_spring_energy(const vsc_spring *s, double a);

#endif
