/* The result object (internal layout). */
#ifndef VSC_RESULT_H
#define VSC_RESULT_H

#include <math.h>

#include "viscodea/viscodea.h"

struct vsc_result {
  vsc_config cfg;
  vsc_cycle *cycles;
  int n_cycles;
  vsc_instability inst;
  vsc_steady steady;
  vsc_stats stats;
  double *hist;
  size_t rows, cols;
  double *samp; /* sample rows x cols */
  size_t samp_rows;
  char (*names)[VSC_NAME_MAX + 8];
  /* radial profiles (shape = circular) */
  vsc_profile *prof; /* n_prof snapshots, data pointing into prof_data */
  double *prof_data;
  size_t n_prof, prof_rows, prof_cols;
  char (*prof_names)[VSC_NAME_MAX + 16];
  /* snap-throughs of an inertial model, in time order */
  vsc_snap_through *snaps;
  size_t n_snaps;
  double max_true_field_V_per_m; /* largest |V_film| area_stretch / H0 at the tracked states (tracker.c) */
  double max_supply_V;           /* largest |supply voltage| at the tracked states, V (tracker.c) */
  int planned_cycles;            /* cycles of the waveform (run.c) */
};

/* Values that do not exist become NaN, as the result schema promises
 * (include/viscodea/schema.h): the steady state's when it was not found,
 * its map residual when the root finder never ran. run.c calls it on every
 * result it returns. */
static inline void vsc_result_finish(vsc_result *res) {
  vsc_steady *st = &res->steady;
  if (!st->found) {
    st->max_strain = st->time_of_max_s = st->residual_strain = NAN;
    st->dissipation_J_per_m3 = st->electrical_work_J_per_m3 = st->resistor_heat_J_per_m3 = NAN;
    st->film_peak_V = NAN;
    if (st->iterations == 0) {
      st->map_residual = NAN;
    }
  }
}

#endif
