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
};

#endif
