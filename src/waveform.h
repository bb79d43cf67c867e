/* Voltage waveforms as sequences of smooth pieces.
 *
 * A waveform is cut into pieces on which V(t) is smooth; every kink is a
 * piece boundary, hence an integration boundary. The extrema of the supply
 * voltage are piece boundaries too (the peak of a sine), so that the peak
 * supply voltage of a cycle is seen without sampling. Pieces are numbered
 * 0..n_pieces-1 in time order; each belongs to one cycle. Evaluation takes
 * the piece index, so that V'(t) at a kink is the one of the piece being
 * integrated. New waveforms add a case to waveform.c without touching the
 * integrator.
 *
 * Periodic waveforms (triangle, sine, trapezoid) store the pieces of one
 * cycle and repeat them; the others (step, csv) store every piece. */
#ifndef VSC_WAVEFORM_H
#define VSC_WAVEFORM_H

#include <math.h>

#include "viscodea/viscodea.h"

typedef enum vsc_seg_kind {
  VSC_SEG_LINEAR = 0, /* V = v0 + slope (tau - t0) */
  VSC_SEG_COSINE = 1, /* V = amp (1 - cos(omega tau)) / 2 */
  VSC_SEG_SINE = 2,   /* V = amp sin(omega tau) */
  VSC_SEG_BIASED = 3  /* V = off + amp sin(omega tau): the sine's bias-plus-signal form */
} vsc_seg_kind;

/* A stored piece. For a periodic waveform tau and the times are relative to
 * the start of the cycle; otherwise they are the run's times. */
typedef struct vsc_seg {
  double t0_s, t1_s;
  vsc_seg_kind kind;
  double v0_V;          /* linear: V at t0 */
  double slope_V_per_s; /* linear: dV/dt */
  int cycle;            /* non-periodic: 0-based cycle */
  int ends_cycle;       /* 1 when t1 ends its cycle */
} vsc_seg;

typedef struct vsc_waveform {
  vsc_voltage_params p;
  int periodic;    /* 1: every cycle is the same (a limit cycle can exist) */
  double period_s; /* duration of one cycle, s (periodic); of the run otherwise */
  int n_cycles;
  int n_seg;    /* stored pieces: one cycle's (periodic) or all */
  vsc_seg *seg; /* fixed[] for the periodic shapes, allocated for csv */
  vsc_seg fixed[4];
  int *cycle_first; /* non-periodic: first piece of cycle c, n_cycles + 1 entries */
  int fixed_first[2];
  double amp_V;           /* sine amplitude */
  double omega_rad_per_s; /* sine angular frequency */
  double off_V;           /* sine, bias-plus-signal form: the bias */
} vsc_waveform;

typedef struct vsc_piece {
  double t0_s;      /* start, s */
  double t1_s;      /* end, s */
  int cycle;        /* 0-based cycle it belongs to */
  int starts_cycle; /* 1 when t0 is the start of its cycle */
  int ends_cycle;   /* 1 when t1 is the end of its cycle */
} vsc_piece;

/* Returns VSC_OK (0), or a negative status with a message in err:
 * VSC_EINVAL for unusable parameters; for a csv trace VSC_EIO when the
 * file cannot be read, VSC_EFORMAT for a malformed one (err->key
 * "voltage.file", the message names the file and line: vsc_table_read()).
 * Free with vsc_waveform_free(). */
int vsc_waveform_init(vsc_waveform *w, const vsc_voltage_params *p, vsc_error *err);

/* The csv waveform of a trace already in memory (n rows, times strictly
 * increasing), cut by p->period_s as vsc_waveform_init() does: for the fuzz
 * harness of the trace reader (tests/fuzz/fuzz_trace.c). */
int vsc_waveform_init_trace(vsc_waveform *w, const vsc_voltage_params *p, const double *t_s, const double *v_V,
                            size_t n, vsc_error *err);

/* The trace in a table (columns time and voltage, in SI; times strictly
 * increasing; at least two rows), as malloc'd arrays; VSC_OK, or
 * VSC_EFORMAT "FILE:LINE: ..." (key "voltage.file"), VSC_ENOMEM. */
int vsc_trace_from_table(const vsc_table *tab, double **t_s, double **v_V, size_t *n, vsc_error *err);
void vsc_waveform_free(vsc_waveform *w);

int vsc_waveform_n_pieces(const vsc_waveform *w);
int vsc_waveform_n_cycles(const vsc_waveform *w);

/* Pieces [*k0, *k1) of cycle c (0-based). */
void vsc_waveform_cycle_pieces(const vsc_waveform *w, int c, int *k0, int *k1);

/* Piece k (0 <= k < n_pieces). */
vsc_piece vsc_waveform_piece(const vsc_waveform *w, int k);

/* V (V) and dV/dt (V/s) at time t using the formula of piece k. */
double vsc_waveform_eval(const vsc_waveform *w, int k, double t_s, double *dvdt_V_per_s);

/* The formula of piece k, for evaluating it many times (the integrator's
 * right-hand side): vsc_formula_eval(f, t) == vsc_waveform_eval(w, k, t). */
typedef struct vsc_formula {
  vsc_seg_kind kind;
  double t_off; /* subtracted from t: the start of the cycle (periodic) */
  double t0_s;  /* linear: start of the stored segment */
  double v0_V, slope_V_per_s;
  double amp_V, omega_rad_per_s;
  double off_V; /* VSC_SEG_BIASED */
} vsc_formula;

void vsc_waveform_formula(const vsc_waveform *w, int k, vsc_formula *f);

static inline double vsc_formula_eval(const vsc_formula *f, double t_s, double *dvdt_V_per_s) {
  const double tau = t_s - f->t_off;
  switch (f->kind) {
  case VSC_SEG_COSINE: {
    const double ph = f->omega_rad_per_s * tau;
    *dvdt_V_per_s = 0.5 * f->amp_V * f->omega_rad_per_s * sin(ph);
    return 0.5 * f->amp_V * (1.0 - cos(ph));
  }
  case VSC_SEG_SINE: {
    const double ph = f->omega_rad_per_s * tau;
    *dvdt_V_per_s = f->amp_V * f->omega_rad_per_s * cos(ph);
    return f->amp_V * sin(ph);
  }
  case VSC_SEG_BIASED: {
    const double ph = f->omega_rad_per_s * tau;
    *dvdt_V_per_s = f->amp_V * f->omega_rad_per_s * cos(ph);
    return f->off_V + f->amp_V * sin(ph);
  }
  case VSC_SEG_LINEAR:
    break;
  }
  *dvdt_V_per_s = f->slope_V_per_s;
  return f->v0_V + f->slope_V_per_s * (tau - f->t0_s);
}

#endif
