/* Triangle waveform: 0 -> peak -> 0 at a constant ramp rate, repeated. */
#include "waveform.h"

#include <math.h>
#include <stdio.h>

int vsc_waveform_init(vsc_waveform *w, const vsc_voltage_params *p,
                      vsc_error *err) {
  w->p = *p;
  switch (p->waveform) {
  case VSC_WAVE_TRIANGLE:
    if (!(p->ramp_V_per_s > 0.0) || !(p->peak_V >= 0.0) || p->cycles < 1) {
      if (err) {
        err->status = VSC_EINVAL;
        snprintf(err->message, sizeof err->message,
                 "triangle waveform needs peak >= 0 V, ramp > 0 V/s, cycles >= 1");
      }
      return -1;
    }
    /* A zero peak still needs cycles of some duration: "peak = 0" rests for
     * as long as a 1 V cycle would take. */
    w->period_s = 2.0 * (p->peak_V > 0.0 ? p->peak_V : 1.0) / p->ramp_V_per_s;
    w->pieces_per_cycle = 2;
    return 0;
  }
  if (err) {
    err->status = VSC_EINVAL;
    snprintf(err->message, sizeof err->message, "unknown waveform");
  }
  return -1;
}

int vsc_waveform_n_pieces(const vsc_waveform *w) {
  return w->p.cycles * w->pieces_per_cycle;
}

int vsc_waveform_n_cycles(const vsc_waveform *w) { return w->p.cycles; }

vsc_piece vsc_waveform_piece(const vsc_waveform *w, int k) {
  vsc_piece pc;
  const int per = w->pieces_per_cycle;
  pc.cycle = k / per;
  const int j = k % per;
  const double start = pc.cycle * w->period_s;
  pc.t0_s = start + j * 0.5 * w->period_s;
  pc.t1_s = (j == per - 1) ? (pc.cycle + 1) * w->period_s
                           : start + (j + 1) * 0.5 * w->period_s;
  pc.ends_cycle = (j == per - 1);
  return pc;
}

double vsc_waveform_eval(const vsc_waveform *w, int k, double t_s,
                         double *dvdt_V_per_s) {
  const int per = w->pieces_per_cycle;
  const int cycle = k / per;
  const double start = cycle * w->period_s;
  const double half = 0.5 * w->period_s;
  const double slope = (w->p.peak_V > 0.0) ? w->p.ramp_V_per_s : 0.0;
  if (k % per == 0) {
    *dvdt_V_per_s = slope;
    return slope * (t_s - start);
  }
  *dvdt_V_per_s = -slope;
  return w->p.peak_V - slope * (t_s - start - half);
}
