/* Waveforms: triangle, sine, trapezoid, step, csv trace. */
#include "waveform.h"

#include "input.h"
#include "internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define TWO_PI 6.28318530717958647692
/* A period cut closer than this (relative to the period) to a row of the
 * trace is snapped onto the row, so that no sliver piece is created. */
#define CUT_SNAP_REL 1e-9

static int bad(vsc_error *err, const char *key, const char *msg) {
  return vsc_error_set(err, VSC_EINVAL, key, "%s", msg);
}

static void lin(vsc_seg *s, double t0, double t1, double v0, double slope) {
  memset(s, 0, sizeof *s);
  s->t0_s = t0;
  s->t1_s = t1;
  s->kind = VSC_SEG_LINEAR;
  s->v0_V = v0;
  s->slope_V_per_s = slope;
}

static void trig(vsc_seg *s, double t0, double t1, vsc_seg_kind kind) {
  memset(s, 0, sizeof *s);
  s->t0_s = t0;
  s->t1_s = t1;
  s->kind = kind;
}

/* ---- csv trace ----------------------------------------------------------- */

typedef struct trace {
  double *t, *v;
  size_t n;
} trace;

/* Columns time (s) and voltage (V) of a table (table.c reads the file and
 * converts the units), times strictly increasing, at least two rows. */
int vsc_trace_from_table(const vsc_table *tab, double **t_s, double **v_V, size_t *n, vsc_error *err) {
  *t_s = *v_V = NULL;
  *n = 0;
  size_t ct = 0;
  size_t cv = 0;
  int rc = vsc_table_find(tab, "time", &ct, err);
  if (rc == VSC_OK) {
    rc = vsc_table_find(tab, "voltage", &cv, err);
  }
  if (rc != VSC_OK) {
    return vsc_error_at(err, VSC_EFORMAT, "voltage.file", vsc_table_file_name(tab), vsc_table_line(tab, (size_t)-1),
                        "the header must name the columns 'time' (s) and 'voltage' (V), comma-separated");
  }
  const size_t rows = vsc_table_rows(tab);
  const size_t cols = vsc_table_cols(tab);
  const double *d = vsc_table_data(tab);
  if (rows < 2) {
    return vsc_error_at(err, VSC_EFORMAT, "voltage.file", vsc_table_file_name(tab), vsc_table_line(tab, rows - 1),
                        "the trace needs at least two rows");
  }
  for (size_t i = 1; i < rows; i++) {
    if (!(d[i * cols + ct] > d[(i - 1) * cols + ct])) {
      return vsc_error_at(err, VSC_EFORMAT, "voltage.file", vsc_table_file_name(tab), vsc_table_line(tab, i),
                          "time %.17g s does not increase (previous row: %.17g s)", d[i * cols + ct],
                          d[(i - 1) * cols + ct]);
    }
  }
  double *t = malloc(rows * sizeof *t);
  double *v = malloc(rows * sizeof *v);
  if (t == NULL || v == NULL) {
    free(t);
    free(v);
    return vsc_error_set(err, VSC_ENOMEM, "voltage.file", "out of memory for the voltage trace");
  }
  for (size_t i = 0; i < rows; i++) {
    t[i] = d[i * cols + ct];
    v[i] = d[i * cols + cv];
  }
  *t_s = t;
  *v_V = v;
  *n = rows;
  return VSC_OK;
}

/* The trace of a file. */
static int read_trace(const char *file, trace *tr, vsc_error *err) {
  memset(tr, 0, sizeof *tr);
  vsc_error local;
  if (err == NULL) {
    err = &local; /* the messages are built from it */
  }
  char *text = NULL;
  size_t len = 0;
  int rc = vsc_input_read_file(file, VSC_TABLE_MAX_BYTES, "the voltage trace ", "", &text, &len, err);
  if (rc != VSC_OK) {
    /* the key: the INI reader then names the line that set voltage.file */
    snprintf(err->key, sizeof err->key, "voltage.file");
    return rc;
  }
  vsc_table *tab = NULL;
  rc = vsc_table_parse(text, len, file, &tab, err);
  free(text);
  if (rc != VSC_OK) {
    /* a line of the trace: its file and line are in the message */
    snprintf(err->key, sizeof err->key, "voltage.file");
    return rc;
  }
  rc = vsc_trace_from_table(tab, &tr->t, &tr->v, &tr->n, err);
  vsc_table_free(tab);
  return rc;
}

/* Pieces of a trace: one per row interval, cut at every multiple of the
 * period when one is given (the rest of the trace after the last whole
 * period is not simulated). Times start at 0 at the first row. */
static int csv_pieces(vsc_waveform *w, const trace *tr, vsc_error *err) {
  const double t_first = tr->t[0];
  const double dur = tr->t[tr->n - 1] - t_first;
  const double per = w->p.period_s;
  int n_cycles = 1;
  if (!isnan(per)) {
    const double k = floor(dur / per * (1.0 + CUT_SNAP_REL));
    if (k < 1.0) {
      char msg[240];
      snprintf(msg, sizeof msg, "%.120s: the trace lasts %g s, shorter than voltage.period = %g s", w->p.file, dur,
               per);
      return bad(err, "voltage.period", msg);
    }
    /* The pieces are stored for every cycle (~50 bytes each): 1e8 cycles
     * cut from a two-row trace took 5 GB before a step was made. A run of
     * more than 1e6 cycles (at least two pieces and some steps each) cannot
     * finish within the default step limit anyway. */
    if (k > 1e6) {
      char msg[240];
      snprintf(msg, sizeof msg, "voltage.period = %g s cuts the %g s trace into %.3g cycles; at most 1e6", per, dur, k);
      return bad(err, "voltage.period", msg);
    }
    n_cycles = (int)k;
  }
  const size_t cap = tr->n + (size_t)n_cycles + 1;
  w->seg = malloc(cap * sizeof *w->seg);
  w->cycle_first = malloc(((size_t)n_cycles + 1) * sizeof *w->cycle_first);
  if (w->seg == NULL || w->cycle_first == NULL) {
    return bad(err, "voltage.file", "out of memory for the voltage trace");
  }
  int n = 0;
  int c = 0;
  w->cycle_first[0] = 0;
  const double snap = isnan(per) ? 0.0 : CUT_SNAP_REL * per;
  for (size_t i = 0; i + 1 < tr->n && c < n_cycles; i++) {
    const double a = tr->t[i] - t_first;
    const double b = tr->t[i + 1] - t_first;
    const double slope = (tr->v[i + 1] - tr->v[i]) / (tr->t[i + 1] - tr->t[i]);
    double t0 = a;
    while (t0 < b && c < n_cycles) {
      const double cut = isnan(per) ? INFINITY : (c + 1) * per;
      double t1 = b;
      int ends = 0;
      if (cut <= b + snap) {
        t1 = (fabs(cut - b) <= snap) ? b : cut;
        ends = 1;
      }
      lin(&w->seg[n], t0, t1, tr->v[i] + slope * (t0 - a), slope);
      w->seg[n].cycle = c;
      w->seg[n].ends_cycle = ends;
      n++;
      if (ends) {
        c++;
        w->cycle_first[c] = n;
      }
      t0 = t1;
    }
  }
  if (isnan(per)) {
    w->seg[n - 1].ends_cycle = 1;
    w->cycle_first[1] = n;
  }
  w->n_seg = n;
  w->n_cycles = n_cycles;
  w->period_s = isnan(per) ? dur : per;
  return VSC_OK;
}

/* ---- init ---------------------------------------------------------------- */

int vsc_waveform_init(vsc_waveform *w, const vsc_voltage_params *p, vsc_error *err) {
  memset(w, 0, sizeof *w);
  w->p = *p;
  w->seg = w->fixed;
  const double peak = p->peak_V;
  /* A zero peak still needs ramps of some duration: as long as 1 V takes. */
  const double ramp_s = (peak > 0.0 ? peak : 1.0) / p->ramp_V_per_s;
  const double slope = peak > 0.0 ? p->ramp_V_per_s : 0.0;
  w->periodic = 1;
  w->n_cycles = p->cycles;
  switch (p->waveform) {
  case VSC_WAVE_TRIANGLE:
    if (!(p->ramp_V_per_s > 0.0) || !(peak >= 0.0) || p->cycles < 1) {
      return bad(err, "voltage", "triangle waveform needs peak >= 0 V, ramp > 0 V/s, cycles >= 1");
    }
    w->period_s = 2.0 * ramp_s;
    lin(&w->seg[0], 0.0, ramp_s, 0.0, slope);
    lin(&w->seg[1], ramp_s, w->period_s, peak, -slope);
    w->n_seg = 2;
    break;
  case VSC_WAVE_SINE:
    if (vsc_voltage_biased(p)) {
      /* offset + amplitude sin: extrema at T/4 and 3T/4, as the bipolar sine */
      const double off = isnan(p->offset_V) ? 0.0 : p->offset_V;
      if (!(p->frequency_Hz > 0.0) || !(p->amplitude_V >= 0.0) || !isfinite(p->amplitude_V) || !isfinite(off) ||
          p->cycles < 1) {
        return bad(err, "voltage",
                   "sine waveform needs amplitude >= 0 V, a finite offset, frequency > 0 Hz, cycles >= 1");
      }
      w->period_s = 1.0 / p->frequency_Hz;
      w->amp_V = p->amplitude_V;
      w->off_V = off;
      w->omega_rad_per_s = TWO_PI * p->frequency_Hz;
      trig(&w->seg[0], 0.0, 0.25 * w->period_s, VSC_SEG_BIASED);
      trig(&w->seg[1], 0.25 * w->period_s, 0.75 * w->period_s, VSC_SEG_BIASED);
      trig(&w->seg[2], 0.75 * w->period_s, w->period_s, VSC_SEG_BIASED);
      w->n_seg = 3;
      break;
    }
    if (!(p->frequency_Hz > 0.0) || !(peak >= 0.0) || p->cycles < 1) {
      return bad(err, "voltage", "sine waveform needs peak >= 0 V, frequency > 0 Hz, cycles >= 1");
    }
    w->period_s = 1.0 / p->frequency_Hz;
    w->amp_V = peak;
    w->omega_rad_per_s = TWO_PI * p->frequency_Hz;
    if (p->bipolar) {
      /* extrema at T/4 (+peak) and 3T/4 (-peak) */
      trig(&w->seg[0], 0.0, 0.25 * w->period_s, VSC_SEG_SINE);
      trig(&w->seg[1], 0.25 * w->period_s, 0.75 * w->period_s, VSC_SEG_SINE);
      trig(&w->seg[2], 0.75 * w->period_s, w->period_s, VSC_SEG_SINE);
      w->n_seg = 3;
    } else {
      trig(&w->seg[0], 0.0, 0.5 * w->period_s, VSC_SEG_COSINE);
      trig(&w->seg[1], 0.5 * w->period_s, w->period_s, VSC_SEG_COSINE);
      w->n_seg = 2;
    }
    break;
  case VSC_WAVE_TRAPEZOID: {
    if (!(p->ramp_V_per_s > 0.0) || !(peak >= 0.0) || p->cycles < 1 || !(p->hold_high_s >= 0.0) ||
        !(p->hold_low_s >= 0.0)) {
      return bad(err, "voltage",
                 "trapezoid waveform needs peak >= 0 V, ramp > 0 V/s, hold_high >= 0 s, hold_low >= 0 s, "
                 "cycles >= 1");
    }
    double t = 0.0;
    int n = 0;
    lin(&w->seg[n++], t, ramp_s, 0.0, slope);
    t = ramp_s;
    if (p->hold_high_s > 0.0) {
      lin(&w->seg[n++], t, t + p->hold_high_s, peak, 0.0);
      t += p->hold_high_s;
    }
    lin(&w->seg[n++], t, t + ramp_s, peak, -slope);
    t += ramp_s;
    if (p->hold_low_s > 0.0) {
      lin(&w->seg[n++], t, t + p->hold_low_s, 0.0, 0.0);
      t += p->hold_low_s;
    }
    w->n_seg = n;
    w->period_s = t;
    w->seg[n - 1].t1_s = t;
    break;
  }
  case VSC_WAVE_STEP:
    if (!(p->rise_s > 0.0) || !(p->hold_s >= 0.0) || !(peak >= 0.0)) {
      return bad(err, "voltage", "step waveform needs peak >= 0 V, rise > 0 s, hold >= 0 s");
    }
    w->periodic = 0;
    w->n_cycles = 1;
    lin(&w->seg[0], 0.0, p->rise_s, 0.0, peak / p->rise_s);
    w->n_seg = 1;
    if (p->hold_s > 0.0) {
      lin(&w->seg[1], p->rise_s, p->rise_s + p->hold_s, peak, 0.0);
      w->n_seg = 2;
    }
    w->seg[w->n_seg - 1].ends_cycle = 1;
    w->period_s = p->rise_s + p->hold_s;
    w->cycle_first = w->fixed_first;
    w->cycle_first[0] = 0;
    w->cycle_first[1] = w->n_seg;
    break;
  case VSC_WAVE_CSV: {
    w->periodic = 0;
    w->seg = NULL;
    if (p->file[0] == '\0') {
      return bad(err, "voltage.file", "waveform csv needs voltage.file");
    }
    trace tr;
    int rc = read_trace(p->file, &tr, err);
    if (rc != VSC_OK) {
      return rc;
    }
    rc = csv_pieces(w, &tr, err);
    free(tr.t);
    free(tr.v);
    if (rc != VSC_OK) {
      vsc_waveform_free(w);
      return rc;
    }
    break;
  }
  default:
    return bad(err, "voltage.waveform", "unknown waveform");
  }
  if (w->periodic) {
    w->seg[w->n_seg - 1].ends_cycle = 1;
  }
  return VSC_OK;
}

int vsc_waveform_init_trace(vsc_waveform *w, const vsc_voltage_params *p, const double *t_s, const double *v_V,
                            size_t n, vsc_error *err) {
  memset(w, 0, sizeof *w);
  w->p = *p;
  w->p.waveform = VSC_WAVE_CSV;
  const trace tr = {(double *)t_s, (double *)v_V, n};
  if (n < 2) {
    return bad(err, "voltage.file", "the trace needs at least two rows");
  }
  const int rc = csv_pieces(w, &tr, err);
  if (rc != VSC_OK) {
    vsc_waveform_free(w);
  }
  return rc;
}

void vsc_waveform_free(vsc_waveform *w) {
  if (w->seg != w->fixed) {
    free(w->seg);
  }
  if (w->cycle_first != w->fixed_first) {
    free(w->cycle_first);
  }
  w->seg = NULL;
  w->cycle_first = NULL;
}

int vsc_waveform_n_pieces(const vsc_waveform *w) { return w->periodic ? w->n_cycles * w->n_seg : w->n_seg; }

int vsc_waveform_n_cycles(const vsc_waveform *w) { return w->n_cycles; }

void vsc_waveform_cycle_pieces(const vsc_waveform *w, int c, int *k0, int *k1) {
  if (w->periodic) {
    *k0 = c * w->n_seg;
    *k1 = (c + 1) * w->n_seg;
  } else {
    *k0 = w->cycle_first[c];
    *k1 = w->cycle_first[c + 1];
  }
}

vsc_piece vsc_waveform_piece(const vsc_waveform *w, int k) {
  vsc_piece pc;
  if (w->periodic) {
    const int j = k % w->n_seg;
    pc.cycle = k / w->n_seg;
    const double start = pc.cycle * w->period_s;
    pc.t0_s = start + w->seg[j].t0_s;
    /* the cycle's end from the cycle count, so that cycles abut exactly */
    pc.t1_s = (j == w->n_seg - 1) ? (pc.cycle + 1) * w->period_s : start + w->seg[j].t1_s;
    pc.starts_cycle = (j == 0);
    pc.ends_cycle = (j == w->n_seg - 1);
    return pc;
  }
  const vsc_seg *s = &w->seg[k];
  pc.cycle = s->cycle;
  pc.t0_s = s->t0_s;
  pc.t1_s = s->t1_s;
  pc.starts_cycle = (k == w->cycle_first[s->cycle]);
  pc.ends_cycle = s->ends_cycle;
  return pc;
}

void vsc_waveform_formula(const vsc_waveform *w, int k, vsc_formula *f) {
  const vsc_seg *s;
  f->t_off = 0.0;
  if (w->periodic) {
    s = &w->seg[k % w->n_seg];
    f->t_off = (k / w->n_seg) * w->period_s;
  } else {
    s = &w->seg[k];
  }
  f->kind = s->kind;
  f->t0_s = s->t0_s;
  f->v0_V = s->v0_V;
  f->slope_V_per_s = s->slope_V_per_s;
  f->amp_V = w->amp_V;
  f->omega_rad_per_s = w->omega_rad_per_s;
  f->off_V = w->off_V;
}

double vsc_waveform_eval(const vsc_waveform *w, int k, double t_s, double *dvdt_V_per_s) {
  vsc_formula f;
  vsc_waveform_formula(w, k, &f);
  return vsc_formula_eval(&f, t_s, dvdt_V_per_s);
}
