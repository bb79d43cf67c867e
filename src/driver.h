/* Time integration of a vsc_system over waveform pieces with CVODE (Adams
 * or BDF; dense Newton for small systems, functional iteration (Adams) or
 * matrix-free Newton-GMRES (BDF) for large ones), with the events the
 * study needs: the fold and wrinkling (instabilities) and local maxima of
 * the strain. Records per-cycle metrics
 * and, optionally, a time history. */
#ifndef VSC_DRIVER_H
#define VSC_DRIVER_H

#include "system.h"
#include "waveform.h"

typedef struct vsc_track {
  int record_history;
  double *hist;      /* rows x cols, row-major */
  size_t rows, cap, cols;
  vsc_cycle *cycles; /* completed cycles */
  int n_cycles, cap_cycles;
  vsc_instability inst;
  /* running maximum of the current cycle */
  double cur_max_strain, cur_max_time_s, cur_max_stretch;
  double cur_film_max_V; /* largest |film voltage| so far in the cycle */
  /* radial profiles (systems with a profile op), two per completed cycle */
  int record_profiles;
  size_t prof_len;         /* rows x cols of one snapshot */
  double *prof_data;       /* n_prof x prof_len */
  vsc_profile *prof_meta;  /* n_prof; data pointers left NULL */
  size_t n_prof, cap_prof;
  double *cur_max_prof;    /* profile at the running maximum */
  double cur_max_v;        /* voltage there, V */
  /* the current cycle's start, and its quadratures summed over its pieces */
  double cyc_v0, cyc_lam0;
  double cyc_y0[VSC_MAX_STATES];
  double *cyc_y0_big; /* the start state of larger systems (allocated on first use), else NULL */
  double quad_acc[VSC_MAX_QUAD];
  /* Requested output times (ascending, borrowed from the caller): the
   * integrator stops at each one exactly (CVODE's dense output, within the
   * run's tolerance) and stores a history-shaped row in samp. */
  const double *samp_t;
  size_t n_samp, i_samp; /* i_samp: next one to take */
  double *samp;          /* n_samp x cols, row-major; rows 0..i_samp-1 filled */
} vsc_track;

typedef struct vsc_driver vsc_driver;

/* Allocate CVODE for sys (sys and wf must outlive the driver). Returns VSC_OK or a negative status (err filled). */
int vsc_driver_new(const vsc_system *sys, const vsc_waveform *wf,
                   const vsc_solver_params *sp, vsc_driver **out,
                   vsc_error *err);
void vsc_driver_free(vsc_driver *d);

/* Integrate pieces [k0, k1) from state y (length sys->n), updated in place
 * to the state at the end. Times are those of the waveform pieces. Cycle
 * metrics go to track (may be NULL); a fold stops the integration with
 * VSC_INSTABILITY and track->inst filled. rtol_scale multiplies the
 * configured tolerances (1 for the run itself). The quadratures of sys
 * are set to 0 at every piece start; track sums them per cycle. k0 must be
 * the first piece of a cycle. */
int vsc_driver_pieces(vsc_driver *d, int k0, int k1, double *y,
                      double rtol_scale, vsc_track *track, vsc_error *err);

/* The configured relative tolerance (before any rtol_scale). */
double vsc_driver_rtol(const vsc_driver *d);

/* Statistics accumulated over every call so far. */
void vsc_driver_stats(vsc_driver *d, vsc_stats *st);

void vsc_track_init(vsc_track *t, int record_history, size_t cols);
/* Also record profiles of len = rows x cols doubles. VSC_OK or VSC_ENOMEM. */
int vsc_track_profiles(vsc_track *t, size_t len);
/* Ask for rows at times t_s[0..n-1] (ascending, inside the run; t_s stays
 * owned by the caller and must outlive the integration). VSC_ENOMEM or
 * VSC_OK. */
int vsc_track_sample_at(vsc_track *t, const double *t_s, size_t n, vsc_error *err);
void vsc_track_free(vsc_track *t);

#endif
