/* The tracker (tracker.h): cycle metrics, instability, history, samples
 * and profiles from the states the driver reports. */
#include "tracker.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "spring.h"

static int fail(vsc_error *err, int status, const char *msg) { return vsc_error_set(err, status, NULL, "%s", msg); }

static size_t n_states(const vsc_tracker *t) { return (size_t)(t->sys->n > 0 ? t->sys->n : 1); }

static int common_init(vsc_tracker *t, const vsc_system *sys, const vsc_waveform *wf, vsc_error *err) {
  if (sys->n_quad > VSC_MAX_QUAD) {
    return fail(err, VSC_EINVAL, "inconsistent system description for the tracker (quadratures)");
  }
  t->sys = sys;
  t->wf = wf;
  t->y0 = calloc(n_states(t), sizeof *t->y0);
  if (t->y0 == NULL) {
    return fail(err, VSC_ENOMEM, "out of memory for the tracker");
  }
  t->grid_i = 1;
  return VSC_OK;
}

int vsc_tracker_init(vsc_tracker *t, const vsc_system *sys, const vsc_waveform *wf, vsc_result *res,
                     const vsc_run_options *opt, int per_piece, vsc_error *err) {
  memset(t, 0, sizeof *t);
  int rc = common_init(t, sys, wf, err);
  if (rc != VSC_OK) {
    return rc;
  }
  t->res = res;
  t->progress = opt->progress;
  t->user = opt->user;
  t->end_s = vsc_waveform_piece(wf, vsc_waveform_n_pieces(wf) - 1).t1_s;
  t->record_history = opt->record_history;
  t->per_piece = per_piece > 1 ? per_piece : 1;
  res->cols = (size_t)(2 + sys->n_hist);
  t->samp_t = opt->sample_times_s;
  t->n_samp = opt->n_sample_times;
  if (t->n_samp > 0) {
    res->samp = malloc(t->n_samp * res->cols * sizeof *res->samp);
    if (res->samp == NULL) {
      vsc_tracker_free(t);
      return fail(err, VSC_ENOMEM, "out of memory for the requested samples");
    }
  }
  if (opt->record_profiles && sys->ops->profile != NULL && sys->prof_rows > 0) {
    t->prof_len = sys->prof_rows * sys->prof_cols;
    t->max_prof = malloc(t->prof_len * sizeof *t->max_prof);
    if (t->max_prof == NULL) {
      vsc_tracker_free(t);
      return fail(err, VSC_ENOMEM, "out of memory for the profiles");
    }
    t->record_profiles = 1;
  }
  return VSC_OK;
}

int vsc_tracker_init_one(vsc_tracker *t, const vsc_system *sys, const vsc_waveform *wf, vsc_cycle *one,
                         vsc_error *err) {
  memset(t, 0, sizeof *t);
  t->one = one;
  t->per_piece = 1;
  return common_init(t, sys, wf, err);
}

void vsc_tracker_free(vsc_tracker *t) {
  free(t->y0);
  free(t->max_prof);
  t->y0 = NULL;
  t->max_prof = NULL;
}

static double volts(const vsc_tracker *t, int k, double time_s) {
  double dv = 0.0;
  return vsc_waveform_eval(t->wf, k, time_s, &dv);
}

/* One history-shaped row at time_s into row. */
static int fill_row(vsc_tracker *t, int k, double time_s, const double *y, double *row, vsc_error *err) {
  row[0] = time_s;
  row[1] = volts(t, k, time_s);
  if (t->sys->ops->history_row(t->sys->ctx, row[1], y, row + 2) != 0) {
    return fail(err, VSC_ENOEQUIL, "equilibrium solve failed while recording the history");
  }
  return VSC_OK;
}

static int push_history(vsc_tracker *t, int k, double time_s, const double *y, vsc_error *err) {
  if (!t->record_history) {
    return VSC_OK;
  }
  vsc_result *r = t->res;
  if (r->rows == t->cap_rows) {
    const size_t cap = t->cap_rows ? 2 * t->cap_rows : 1024;
    double *h = realloc(r->hist, cap * r->cols * sizeof *h);
    if (h == NULL) {
      return fail(err, VSC_ENOMEM, "out of memory recording the history");
    }
    r->hist = h;
    t->cap_rows = cap;
  }
  const int rc = fill_row(t, k, time_s, y, r->hist + r->rows * r->cols, err);
  if (rc == VSC_OK) {
    r->rows++;
  }
  return rc;
}

/* Every requested sample at or before time_s, from the state y there (so
 * only samples exactly at time_s are due: earlier ones were taken at their
 * own times). */
static int take_samples(vsc_tracker *t, int k, double time_s, const double *y, vsc_error *err) {
  while (t->i_samp < t->n_samp && t->samp_t[t->i_samp] <= time_s) {
    vsc_result *r = t->res;
    const int rc = fill_row(t, k, t->samp_t[t->i_samp], y, r->samp + t->i_samp * r->cols, err);
    if (rc != VSC_OK) {
      return rc;
    }
    t->i_samp++;
    r->samp_rows = t->i_samp;
  }
  return VSC_OK;
}

/* Append a profile snapshot: a copy of src, or computed from y at v. */
static int push_profile(vsc_tracker *t, int cycle, int at_end, double time_s, double v, const double *src,
                        const double *y, vsc_error *err) {
  vsc_result *r = t->res;
  if (r->n_prof == t->cap_prof) {
    const size_t cap = t->cap_prof ? 2 * t->cap_prof : 16;
    double *p = realloc(r->prof_data, cap * t->prof_len * sizeof *p);
    if (p == NULL) {
      return fail(err, VSC_ENOMEM, "out of memory recording profiles");
    }
    r->prof_data = p;
    vsc_profile *mt = realloc(r->prof, cap * sizeof *mt);
    if (mt == NULL) {
      return fail(err, VSC_ENOMEM, "out of memory recording profiles");
    }
    r->prof = mt;
    t->cap_prof = cap;
  }
  double *dst = r->prof_data + r->n_prof * t->prof_len;
  if (src != NULL) {
    memcpy(dst, src, t->prof_len * sizeof *dst);
  } else if (t->sys->ops->profile(t->sys->ctx, v, y, dst) != 0) {
    return fail(err, VSC_ENOEQUIL, "equilibrium solve failed while recording a profile");
  }
  vsc_profile *mt = &r->prof[r->n_prof++];
  mt->cycle = cycle + 1;
  mt->at_end = at_end;
  mt->time_s = time_s;
  mt->voltage_V = v;
  mt->data = NULL; /* set by the owner once the buffer stops moving */
  return VSC_OK;
}

/* The name of the spring vsc_extremes.lock_spring names, into buf. */
static const char *spring_name(const vsc_config *cfg, int which, char *buf, size_t n) {
  if (which == VSC_LOCK_EQUILIBRIUM) {
    return "equilibrium";
  }
  if (which == VSC_LOCK_ELECTRODE) {
    return "electrode";
  }
  snprintf(buf, n, "branch.%s", which >= 0 && which < cfg->n_branches ? cfg->branch[which].name : "?");
  return buf;
}

static const vsc_spring *spring_of(const vsc_config *cfg, int which) {
  if (which == VSC_LOCK_EQUILIBRIUM) {
    return &cfg->equilibrium;
  }
  if (which == VSC_LOCK_ELECTRODE) {
    return &cfg->electrode;
  }
  return &cfg->branch[which].spring;
}

/* The run's checks of a state (tracked states of the run only, not the
 * limit cycle's trial cycles): the largest supply voltage and true field,
 * and the strain-stiffening limit, a failure of the model (docs/model.md). */
static int check_state(vsc_tracker *t, int k, double time_s, double v, double film, const double *y, vsc_error *err) {
  vsc_extremes x;
  if (t->res == NULL) {
    return VSC_OK;
  }
  if (fabs(v) > t->res->max_supply_V) {
    t->res->max_supply_V = fabs(v);
  }
  if (t->sys->ops->extremes == NULL) {
    return VSC_OK;
  }
  if (t->sys->ops->extremes(t->sys->ctx, v, y, &x) != 0) {
    return fail(err, VSC_ENOEQUIL, "equilibrium solve failed");
  }
  vsc_result *r = t->res;
  const double field = fabs(film) * x.area_stretch / r->cfg.thickness_m;
  if (field > r->max_true_field_V_per_m) {
    r->max_true_field_V_per_m = field;
  }
  if (!(x.lock_left < VSC_LOCK_LEFT_MIN)) {
    return VSC_OK;
  }
  char name[VSC_NAME_MAX + 16];
  const vsc_spring *s = spring_of(&r->cfg, x.lock_spring);
  const int gent = s->model == VSC_SPRING_GENT;
  char where[64] = "";
  if (isfinite(x.lock_radius_m)) {
    snprintf(where, sizeof where, " at r = %.4g mm", 1e3 * x.lock_radius_m);
  }
  return vsc_error_set(err, VSC_ELIMIT, NULL,
                       "at t = %.6g s (V = %.6g V, cycle %d) the %s spring (%s, %s = %.6g)%s has %.2g of "
                       "its extensibility at rest left (the limit is %g, docs/model.md); a real membrane "
                       "breaks down or ruptures before this: is the voltage (or another value) in its unit?",
                       time_s, v, vsc_waveform_piece(t->wf, k).cycle + 1,
                       spring_name(&r->cfg, x.lock_spring, name, sizeof name), vsc_spring_model_name(s->model),
                       gent ? "jlim" : "lambda_lock", gent ? s->jlim : s->lambda_lock, where, x.lock_left,
                       VSC_LOCK_LEFT_MIN);
}

/* Observe the state y at time_s and take it as a candidate maximum;
 * reset: the start of a cycle. */
static int candidate(vsc_tracker *t, int k, double time_s, const double *y, int reset, double *stretch, double *strain,
                     vsc_error *err) {
  double film = 0.0;
  const double v = volts(t, k, time_s);
  if (t->sys->ops->observe(t->sys->ctx, v, y, stretch, strain, &film) != 0) {
    return fail(err, VSC_ENOEQUIL, "equilibrium solve failed");
  }
  const int rc = check_state(t, k, time_s, v, film, y, err);
  if (rc != VSC_OK) {
    return rc;
  }
  if (reset || *strain < t->min_strain) {
    t->min_strain = *strain;
    t->min_time_s = time_s;
  }
  if (reset || *strain > t->max_strain) {
    t->max_strain = *strain;
    t->max_time_s = time_s;
    t->max_stretch = *stretch;
    if (t->record_profiles) {
      t->max_v = v;
      if (t->sys->ops->profile(t->sys->ctx, v, y, t->max_prof) != 0) {
        return fail(err, VSC_ENOEQUIL, "equilibrium solve failed while recording a profile");
      }
    }
  }
  if (reset || fabs(film) > t->film_max_V) {
    t->film_max_V = fabs(film);
  }
  if (reset) {
    /* what the cycle's energy balance starts from */
    t->v0 = v;
    t->lam0 = *stretch;
    memcpy(t->y0, y, (size_t)t->sys->n * sizeof *y);
    memset(t->quad, 0, sizeof t->quad);
  }
  return VSC_OK;
}

int vsc_tracker_failure(vsc_tracker *t, int k, double time_s, const double *y, vsc_error *err) {
  double film = 0.0;
  double stretch = 0.0;
  double strain = 0.0;
  const double v = volts(t, k, time_s);
  if (t->sys->ops->observe(t->sys->ctx, v, y, &stretch, &strain, &film) != 0) {
    return VSC_OK;
  }
  return check_state(t, k, time_s, v, film, y, err) == VSC_ELIMIT ? VSC_ELIMIT : VSC_OK;
}

int vsc_tracker_piece_start(vsc_tracker *t, int k, int first, const double *y, vsc_error *err) {
  const vsc_piece pc = vsc_waveform_piece(t->wf, k);
  t->grid_t0 = pc.t0_s;
  t->grid_t1 = pc.t1_s;
  t->grid_i = 1;
  int rc;
  if (first && t->res && (rc = push_history(t, k, pc.t0_s, y, err)) != VSC_OK) {
    return rc;
  }
  double stretch = 0.0;
  double strain = 0.0;
  if ((rc = candidate(t, k, pc.t0_s, y, pc.starts_cycle, &stretch, &strain, err)) != VSC_OK) {
    return rc;
  }
  if (first && t->res) {
    return take_samples(t, k, pc.t0_s, y, err);
  }
  return VSC_OK;
}

static double grid_time(const vsc_tracker *t) {
  if (!t->record_history || t->grid_i > t->per_piece) {
    return INFINITY;
  }
  return t->grid_i == t->per_piece ? t->grid_t1 : t->grid_t0 + (t->grid_t1 - t->grid_t0) * t->grid_i / t->per_piece;
}

double vsc_tracker_next_time(const vsc_tracker *t) {
  if (t->res == NULL) {
    return INFINITY;
  }
  const double g = grid_time(t);
  const double s = t->i_samp < t->n_samp ? t->samp_t[t->i_samp] : INFINITY;
  return s < g ? s : g;
}

int vsc_tracker_output(vsc_tracker *t, int k, double time_s, const double *y, vsc_error *err) {
  int rc = take_samples(t, k, time_s, y, err);
  if (rc == VSC_OK && grid_time(t) <= time_s) {
    rc = push_history(t, k, time_s, y, err);
    t->grid_i++;
  }
  return rc;
}

/* A snap-through at time_s (an inertial model's state crossing the
 * boundary between the basins of the lower and the stiffened branch, out
 * or back): into the result's list. */
static int push_snap(vsc_tracker *t, int k, int event, double time_s, const double *y, double stretch, double strain,
                     vsc_error *err) {
  t->n_snaps++;
  vsc_result *r = t->res;
  if (r == NULL) {
    return VSC_OK;
  }
  if (r->n_snaps == t->cap_snaps) {
    const size_t cap = t->cap_snaps ? 2 * t->cap_snaps : 16;
    vsc_snap_through *s = realloc(r->snaps, cap * sizeof *s);
    if (s == NULL) {
      return fail(err, VSC_ENOMEM, "out of memory recording snap-throughs");
    }
    r->snaps = s;
    t->cap_snaps = cap;
  }
  vsc_event_site site = {NAN, NAN, 0, 1};
  const double v = volts(t, k, time_s);
  if (t->sys->ops->locate != NULL && t->sys->ops->locate(t->sys->ctx, event, v, y, &site) != 0) {
    return fail(err, VSC_ENOEQUIL, "evaluation failed locating a snap-through");
  }
  vsc_snap_through *s = &r->snaps[r->n_snaps++];
  s->time_s = time_s;
  s->voltage_V = v;
  s->stretch = stretch;
  s->strain = strain;
  s->cycle = vsc_waveform_piece(t->wf, k).cycle + 1;
  s->direction = site.direction < 0 ? 1 : 0; /* out of the lower basin, or back */
  return VSC_OK;
}

int vsc_tracker_step(vsc_tracker *t, int k, double time_s, vsc_error *err) {
  if (t->progress == NULL || t->res == NULL) {
    return VSC_OK;
  }
  const vsc_run_progress p = {VSC_PROGRESS_RUN, time_s, t->end_s, vsc_waveform_piece(t->wf, k).cycle + 1,
                              t->res->planned_cycles};
  return t->progress(&p, t->user) != 0 ? fail(err, VSC_ESTOPPED, "stopped by the progress callback") : VSC_OK;
}

int vsc_tracker_event(vsc_tracker *t, int k, int event, double time_s, const double *y, vsc_error *err) {
  double stretch = 0.0;
  double strain = 0.0;
  int rc = candidate(t, k, time_s, y, 0, &stretch, &strain, err);
  if (rc == VSC_OK && (event == VSC_EVENT_MARGIN || event == VSC_EVENT_SNAP_BACK)) {
    rc = push_snap(t, k, event, time_s, y, stretch, strain, err);
  }
  if (rc == VSC_OK && t->res) {
    rc = push_history(t, k, time_s, y, err);
  }
  return rc;
}

int vsc_tracker_instability(vsc_tracker *t, int k, int event, double time_s, const double *y,
                            const vsc_event_site *site, vsc_error *err) {
  if (t->res == NULL) {
    return VSC_OK;
  }
  /* At a fold the state at the root is (just) past it; the observable is
   * that of the last equilibrium found. */
  double stretch = 0.0;
  double strain = 0.0;
  double film = 0.0;
  const double v = volts(t, k, time_s);
  if (t->sys->ops->observe(t->sys->ctx, v, y, &stretch, &strain, &film) != 0) {
    return fail(err, VSC_ENOEQUIL, "equilibrium solve failed");
  }
  int rc = push_history(t, k, time_s, y, err);
  if (rc != VSC_OK) {
    return rc;
  }
  vsc_instability *in = &t->res->inst;
  in->occurred = 1;
  in->time_s = time_s;
  in->voltage_V = v;
  in->stretch = stretch;
  in->strain = strain;
  in->cycle = vsc_waveform_piece(t->wf, k).cycle + 1;
  in->kind = event == VSC_EVENT_MARGIN    ? VSC_INSTAB_PULL_IN
             : event == VSC_EVENT_RUNAWAY ? VSC_INSTAB_RUNAWAY
                                          : VSC_INSTAB_WRINKLING;
  in->radius_m = site->radius_m;
  in->deformed_radius_m = site->deformed_radius_m;
  in->direction = event == VSC_EVENT_WRINKLE ? site->direction : 0;
  /* the profile at the instability, the one a user wants (after a fold:
   * of the last equilibrium, as the observation above) */
  if (t->record_profiles) {
    return push_profile(t, in->cycle - 1, VSC_PROFILE_AT_INSTABILITY, time_s, v, NULL, y, err);
  }
  return VSC_OK;
}

/* The cycle that ends at piece k: into the result's array, or *one. */
static int push_cycle(vsc_tracker *t, int k, const vsc_piece *pc, double stretch, double strain, const double *y,
                      vsc_error *err) {
  vsc_cycle *c = t->one;
  if (t->res != NULL) {
    vsc_result *r = t->res;
    if (r->n_cycles == t->cap_cycles) {
      const int cap = t->cap_cycles ? 2 * t->cap_cycles : 64;
      vsc_cycle *cs = realloc(r->cycles, (size_t)cap * sizeof *cs);
      if (cs == NULL) {
        return fail(err, VSC_ENOMEM, "out of memory recording cycles");
      }
      r->cycles = cs;
      t->cap_cycles = cap;
    }
    c = &r->cycles[r->n_cycles++];
  }
  c->cycle = pc->cycle + 1;
  c->max_strain = t->max_strain;
  c->time_of_max_s = t->max_time_s;
  c->max_stretch = t->max_stretch;
  c->residual_strain = strain;
  c->residual_stretch = stretch;
  c->end_time_s = pc->t1_s;
  c->film_peak_V = t->film_max_V;
  c->electrical_work_J_per_m3 = NAN;
  c->dissipation_J_per_m3 = NAN;
  c->mechanical_work_J_per_m3 = NAN;
  c->stored_energy_change_J_per_m3 = NAN;
  c->resistor_heat_J_per_m3 = NAN;
  t->one_done = 1;
  if (t->sys->energy && t->sys->ops->cycle_energy) {
    const double v1 = volts(t, k, pc->t1_s);
    if (t->sys->ops->cycle_energy(t->sys->ctx, t->v0, t->lam0, t->y0, v1, stretch, y, t->quad, c) != 0) {
      return fail(err, VSC_ENOEQUIL, "equilibrium solve failed in the energy balance");
    }
  }
  return VSC_OK;
}

int vsc_tracker_piece_end(vsc_tracker *t, int k, const double *y, vsc_error *err) {
  const vsc_piece pc = vsc_waveform_piece(t->wf, k);
  double stretch = 0.0;
  double strain = 0.0;
  int rc = candidate(t, k, pc.t1_s, y, 0, &stretch, &strain, err);
  if (rc != VSC_OK) {
    return rc;
  }
  const int nq = t->sys->n_quad;
  const int q0 = t->sys->n - nq;
  for (int i = 0; i < nq; i++) {
    t->quad[i] += y[q0 + i];
  }
  if (!pc.ends_cycle) {
    return VSC_OK;
  }
  if ((rc = push_cycle(t, k, &pc, stretch, strain, y, err)) != VSC_OK) {
    return rc;
  }
  if (t->record_profiles) {
    const double v_end = volts(t, k, pc.t1_s);
    if ((rc = push_profile(t, pc.cycle, 0, t->max_time_s, t->max_v, t->max_prof, NULL, err)) != VSC_OK ||
        (rc = push_profile(t, pc.cycle, 1, pc.t1_s, v_end, NULL, y, err)) != VSC_OK) {
      return rc;
    }
  }
  return VSC_OK;
}
