/* Voltage waveforms as sequences of smooth pieces.
 *
 * A waveform is cut into pieces on which V(t) is smooth; every kink is a
 * piece boundary, hence an integration boundary. Pieces are numbered
 * 0..n_pieces-1 in time order; each belongs to one cycle. Evaluation takes
 * the piece index, so that V'(t) at a kink is the one of the piece being
 * integrated. New waveforms add a case to waveform.c without touching the
 * integrator. */
#ifndef VSC_WAVEFORM_H
#define VSC_WAVEFORM_H

#include "viscodea/viscodea.h"

typedef struct vsc_waveform {
  vsc_voltage_params p;
  double period_s;  /* duration of one cycle, s */
  int pieces_per_cycle;
} vsc_waveform;

typedef struct vsc_piece {
  double t0_s;   /* start, s */
  double t1_s;   /* end, s */
  int cycle;     /* 0-based cycle it belongs to */
  int ends_cycle; /* 1 when t1 is the end of its cycle */
} vsc_piece;

/* Returns 0, or -1 with a message in err for unusable parameters. */
int vsc_waveform_init(vsc_waveform *w, const vsc_voltage_params *p,
                      vsc_error *err);

int vsc_waveform_n_pieces(const vsc_waveform *w);
int vsc_waveform_n_cycles(const vsc_waveform *w);

/* Piece k (0 <= k < n_pieces). */
vsc_piece vsc_waveform_piece(const vsc_waveform *w, int k);

/* V (V) and dV/dt (V/s) at time t using the formula of piece k. */
double vsc_waveform_eval(const vsc_waveform *w, int k, double t_s,
                         double *dvdt_V_per_s);

#endif
