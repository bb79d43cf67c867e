/* The circular membrane with inertia (system_circular_dyn.h). */
#include "system_circular_dyn.h"

#include <math.h>

int vsc_circ_natural_frequency(const vsc_config *cfg, double voltage_V, double *f0_Hz, vsc_error *err) {
  (void)cfg;
  (void)voltage_V;
  *f0_Hz = NAN;
  return vsc_error_set(err, VSC_EINVAL, "inertia.density", "[inertia] with geometry.shape = circular: not yet");
}
