/* The circular membrane with inertia (docs/dynamics.md). */
#ifndef VSC_SYSTEM_CIRCULAR_DYN_H
#define VSC_SYSTEM_CIRCULAR_DYN_H

#include "viscodea/viscodea.h"

/* The lowest radial natural frequency (Hz) of the circular membrane with
 * [inertia], linearised about the equilibrium at voltage V with the
 * dashpots frozen at lambda_p. VSC_OK, VSC_ENOEQUIL beyond a fold. */
int vsc_circ_natural_frequency(const vsc_config *cfg, double voltage_V, double *f0_Hz, vsc_error *err);

#endif
