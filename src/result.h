/* The result object (internal layout). */
#ifndef VSC_RESULT_H
#define VSC_RESULT_H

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
  vsc_profile *prof;     /* n_prof snapshots, data pointing into prof_data */
  double *prof_data;
  size_t n_prof, prof_rows, prof_cols;
  char (*prof_names)[VSC_NAME_MAX + 16];
  /* snap-throughs of an inertial model, in time order */
  vsc_snap_through *snaps;
  size_t n_snaps;
};

#endif
