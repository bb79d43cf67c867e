/* Periodic steady state: fixed point of the one-cycle map of the state. */
#ifndef VSC_STEADY_H
#define VSC_STEADY_H

#include "driver.h"

/* y_guess: starting state (e.g. after the last simulated cycle); n states.
 * Fills out (found = 0 with a note when there is no limit cycle or the
 * iteration failed; that is not an error of the run). Returns VSC_OK or a
 * negative status for failures that are (out of memory). */
int vsc_steady_solve(vsc_driver *d, const vsc_system *sys,
                     const vsc_waveform *wf, const double *y_guess,
                     double map_tol_scale, vsc_steady *out, vsc_error *err);

#endif
