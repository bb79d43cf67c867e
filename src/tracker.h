/* The tracker: turns what the driver reports (piece starts and ends,
 * located events, states at requested output times) into the result:
 * per-cycle metrics, the instability, the history, the requested samples
 * and the radial profiles, written straight into a vsc_result; or, for the
 * limit cycle, the metrics of one cycle into a vsc_cycle.
 *
 * It evaluates observables only (ops->observe, history_row, profile,
 * cycle_energy), never the right-hand side, and owns no integration
 * state: the driver calls it between steps with the state it asks for. */
#ifndef VSC_TRACKER_H
#define VSC_TRACKER_H

#include "result.h"
#include "system.h"
#include "waveform.h"

/* The event code vsc_tracker_event() receives for a located strain
 * minimum (the strain rate rising through zero), which the driver looks
 * for only when the tracker asks (track_minima). */
#define VSC_TRACK_MINIMUM (-1)

typedef struct vsc_tracker {
  const vsc_system *sys;
  const vsc_waveform *wf;
  vsc_result *res; /* cycles, instability, history, samples, profiles (NULL in one-cycle mode) */
  vsc_cycle *one;  /* one-cycle mode: the (last) completed cycle goes here */
  int one_done;    /* one-cycle mode: a cycle completed */
  int record_history;
  int per_piece; /* history rows per waveform piece (samples_per_segment) */
  int record_profiles;
  size_t prof_len; /* rows x cols of one profile */
  /* capacities of the result's arrays */
  size_t cap_rows, cap_prof;
  int cap_cycles;
  /* the history grid of the current piece: t0 + (t1 - t0) i / per_piece, i = grid_i .. per_piece */
  double grid_t0, grid_t1;
  int grid_i;
  /* requested sample times (borrowed), next one i_samp */
  const double *samp_t;
  size_t n_samp, i_samp;
  int track_minima; /* 1: the driver locates the strain minima too (0 by the init functions) */
  /* the current cycle: running maximum (and minimum), its start, its quadratures */
  double max_strain, max_time_s, max_stretch, max_v;
  double min_strain, min_time_s; /* the running minimum: exact at located minima when track_minima */
  long n_snaps;                  /* snap-throughs recorded so far (also in one-cycle mode) */
  size_t cap_snaps;
  double film_max_V;
  double *max_prof; /* profile at the running maximum */
  double v0, lam0;
  double *y0; /* state at the cycle's start (n values) */
  double quad[VSC_MAX_QUAD];
  vsc_run_callback progress; /* the run's (res mode only), or NULL */
  double end_s;              /* the run's end time, s */
  void *user;
} vsc_tracker;

/* Track into res (its arrays grow as needed and stay res's): history when
 * opt->record_history (per_piece rows per piece), opt's sample times, and
 * profiles when opt->record_profiles and the system has them. VSC_OK or
 * VSC_ENOMEM. */
int vsc_tracker_init(vsc_tracker *t, const vsc_system *sys, const vsc_waveform *wf, vsc_result *res,
                     const vsc_run_options *opt, int per_piece, vsc_error *err);
/* Track one cycle's metrics into *one (the limit cycle). */
int vsc_tracker_init_one(vsc_tracker *t, const vsc_system *sys, const vsc_waveform *wf, vsc_cycle *one, vsc_error *err);
/* Frees the tracker's own scratch (never the result's arrays). */
void vsc_tracker_free(vsc_tracker *t);

/* The driver's reports. k is the waveform piece, y the full state
 * (sys->n values). first: the first piece of this integration call. */
int vsc_tracker_piece_start(vsc_tracker *t, int k, int first, const double *y, vsc_error *err);
/* Earliest time at which an output is still wanted (INFINITY: none). */
double vsc_tracker_next_time(const vsc_tracker *t);
/* The state at that time: every output due then is taken. */
int vsc_tracker_output(vsc_tracker *t, int k, double time_s, const double *y, vsc_error *err);
/* A located reported event (VSC_EVENT_*, or VSC_TRACK_MINIMUM): a strain
 * or film-voltage maximum, a strain minimum, or, for VSC_EVENT_MARGIN and
 * VSC_EVENT_SNAP_BACK (reported by an inertial model), a snap-through out
 * of the lower branch's basin or back into it, which is recorded. */
int vsc_tracker_event(vsc_tracker *t, int k, int event, double time_s, const double *y, vsc_error *err);
/* After a failed step from the last accepted state y at time_s:
 * VSC_ELIMIT (err filled) when y is at the strain-stiffening limit, which
 * is then the failure's cause; VSC_OK otherwise (the failure stands). */
int vsc_tracker_failure(vsc_tracker *t, int k, double time_s, const double *y, vsc_error *err);
/* A terminal event (pull-in or wrinkling) at time_s: the run ends. */
int vsc_tracker_instability(vsc_tracker *t, int k, int event, double time_s, const double *y,
                            const vsc_event_site *site, vsc_error *err);
/* A step of piece k reached time_s: the progress callback. VSC_OK, or
 * VSC_ESTOPPED when it said stop. */
int vsc_tracker_step(vsc_tracker *t, int k, double time_s, vsc_error *err);
/* The end of piece k (state y, quadratures over the piece in y's last
 * n_quad values): cycle metrics and profiles at a cycle's end. */
int vsc_tracker_piece_end(vsc_tracker *t, int k, const double *y, vsc_error *err);

#endif
