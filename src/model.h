/* The model of a configuration as the integrator sees it: which vsc_system
 * (quasi-static homogeneous in its two formulations, with inertia,
 * circular) and which integrator, chosen once for vsc_run() and for the
 * frequency response (response.c), so that both integrate a configuration
 * the same way. */
#ifndef VSC_MODEL_H
#define VSC_MODEL_H

#include "integrator.h"
#include "system.h"
#include "system_circular.h"
#include "system_circular_dyn.h"
#include "system_homog.h"
#include "system_inertial.h"
#include "waveform.h"

typedef struct vsc_model {
  vsc_system sys;
  vsc_integ_kind kind;
  vsc_homog_sys hs;
  vsc_inertial_sys is;
  vsc_circ_sys cs;
  vsc_circ_dyn_sys cd;
} vsc_model;

/* The integrator of method = auto (docs/numerics.md): explicit unless
 * stiff. */
vsc_integ_kind vsc_model_integrator(const vsc_config *cfg, const vsc_waveform *wf);

/* Build the system for a validated configuration and its waveform (the
 * integrator from vsc_model_integrator), energy accounting when energy !=
 * 0. VSC_OK or a negative status (err filled). Free with vsc_model_free. */
int vsc_model_build(vsc_model *m, const vsc_config *cfg, const vsc_waveform *wf, int energy, vsc_error *err);
void vsc_model_free(vsc_model *m);

#endif
