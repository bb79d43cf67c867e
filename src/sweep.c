#define _POSIX_C_SOURCE 200809L /* strdup */
/* Parameter sweeps (viscodea.h, vsc_sweep_*): the varied keys and their
 * values, the Cartesian product of them, and the cases run on a pool of
 * POSIX threads, each filling only its own row. */
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "viscodea/viscodea.h"

#define NUMBER_MAX 32 /* a formatted number of a range */
#define MAX_JOBS 4096

/* One varied key and its values. A value is applied as text, exactly as
 * vsc_config_set() reads it, and given back verbatim. */
typedef struct axis {
  char key[96];       /* dotted "section.key" */
  int n;              /* number of values (>= 1) */
  int is_range;       /* 1: start:stop:count (numbers made on demand); 0: a list */
  double start, stop; /* a range's ends */
  char **values;      /* a list's n values, owned; NULL for a range */
} axis;

struct vsc_sweep {
  vsc_config base;
  int n_axes;
  axis axis[VSC_SWEEP_MAX_AXES];
  long n_cases;
};

static void axis_free(axis *ax) {
  for (int i = 0; ax->values && i < ax->n; i++) {
    free(ax->values[i]);
  }
  free(ax->values);
  ax->values = NULL;
}

int vsc_sweep_new(const vsc_config *base, vsc_sweep **out, vsc_error *err) {
  if (base == NULL || out == NULL) {
    return vsc_error_set(err, VSC_EINVAL, NULL, "vsc_sweep_new: NULL argument");
  }
  *out = calloc(1, sizeof **out);
  if (*out == NULL) {
    return vsc_error_set(err, VSC_ENOMEM, NULL, "out of memory");
  }
  (*out)->base = *base;
  (*out)->n_cases = 1;
  return VSC_OK;
}

void vsc_sweep_free(vsc_sweep *s) {
  for (int a = 0; s && a < s->n_axes; a++) {
    axis_free(&s->axis[a]);
  }
  free(s);
}

/* The fewest of 15, 16, 17 significant digits that read back as v. */
static void shortest(char *buf, size_t len, double v) {
  for (int p = 15; p <= 17; p++) {
    snprintf(buf, len, "%.*g", p, v);
    if (strtod(buf, NULL) == v) {
      return;
    }
  }
}

static const char *axis_value(const axis *ax, int i, char *buf, size_t n) {
  if (!ax->is_range) {
    return ax->values[i];
  }
  double v = ax->start;
  if (i == ax->n - 1) {
    v = ax->stop;
  } else if (i > 0) {
    v = ax->start + (ax->stop - ax->start) * ((double)i / (double)(ax->n - 1));
  }
  shortest(buf, n, v);
  return buf;
}

/* vsc_config_set of "section.key" (the last dot separates them). */
static int set_text(vsc_config *cfg, const char *dotted, const char *value, vsc_error *err) {
  const char *dot = strrchr(dotted, '.');
  char section[96];
  if (dot == NULL || dot == dotted || dot[1] == '\0' || (size_t)(dot - dotted) >= sizeof section) {
    return vsc_error_set(err, VSC_EINVAL, dotted, "'%s': expected SECTION.KEY", dotted);
  }
  memcpy(section, dotted, (size_t)(dot - dotted));
  section[dot - dotted] = '\0';
  return vsc_config_set(cfg, section, dot + 1, value, err);
}

static int parse_number(const char *text, double *v) {
  char *end = NULL;
  errno = 0;
  *v = strtod(text, &end);
  return (end == text || *end != '\0' || errno == ERANGE || !isfinite(*v)) ? -1 : 0;
}

/* 1 when value is a number the key could hold but for its admissible
 * range (vsc_config_key_range): then only the cases with that value fail,
 * each with its error; anything else wrong with a value is refused now. */
static int outside_range(const char *dotted, const char *value) {
  double v = 0.0;
  vsc_key_range r;
  if (parse_number(value, &v) != 0 || vsc_config_key_range(dotted, &r, NULL) != VSC_OK ||
      (r.integer && v != floor(v))) {
    return 0;
  }
  const int inside = (r.lo_open ? v > r.lo : v >= r.lo) && (r.hi_open ? v < r.hi : v <= r.hi);
  return !inside;
}

/* A range from "start:stop:count". */
static int expand_range(axis *ax, const char *list, vsc_error *err) {
  char buf[3][NUMBER_MAX];
  const char *p = list;
  for (int i = 0; i < 3; i++) {
    const char *q = (i < 2) ? strchr(p, ':') : p + strlen(p);
    if (q == NULL || (size_t)(q - p) >= NUMBER_MAX) {
      return vsc_error_set(err, VSC_EINVAL, ax->key, "%s=%s: expected start:stop:count", ax->key, list);
    }
    memcpy(buf[i], p, (size_t)(q - p));
    buf[i][q - p] = '\0';
    p = q + 1;
  }
  if (parse_number(buf[0], &ax->start) != 0 || parse_number(buf[1], &ax->stop) != 0) {
    return vsc_error_set(err, VSC_EINVAL, ax->key, "%s=%s: start and stop must be finite numbers", ax->key, list);
  }
  char *end = NULL;
  errno = 0;
  const long count = strtol(buf[2], &end, 10);
  if (end == buf[2] || *end != '\0' || errno == ERANGE || count < 1 || count > VSC_SWEEP_MAX_CASES) {
    return vsc_error_set(err, VSC_EINVAL, ax->key, "%s=%s: count must be a whole number from 1 to %ld", ax->key, list,
                         VSC_SWEEP_MAX_CASES);
  }
  if (count == 1 && ax->start != ax->stop) {
    return vsc_error_set(err, VSC_EINVAL, ax->key, "%s=%s: a count of 1 needs start = stop", ax->key, list);
  }
  ax->is_range = 1;
  ax->n = (int)count;
  return VSC_OK;
}

/* A list of n values (copied). */
static int copy_values(axis *ax, const char *const *values, int n, vsc_error *err) {
  ax->values = calloc((size_t)n, sizeof *ax->values);
  if (ax->values == NULL) {
    return vsc_error_set(err, VSC_ENOMEM, ax->key, "out of memory");
  }
  ax->n = n;
  for (int i = 0; i < n; i++) {
    if (values[i] == NULL || values[i][0] == '\0') {
      return vsc_error_set(err, VSC_EINVAL, ax->key, "%s: empty value (value %d)", ax->key, i + 1);
    }
    if ((ax->values[i] = strdup(values[i])) == NULL) {
      return vsc_error_set(err, VSC_ENOMEM, ax->key, "out of memory");
    }
  }
  return VSC_OK;
}

/* A list from "v1,v2,...". */
static int expand_list(axis *ax, const char *list, vsc_error *err) {
  int n = 1;
  for (const char *p = list; *p; p++) {
    n += (*p == ',');
  }
  char *copy = strdup(list);
  const char **v = calloc((size_t)n, sizeof *v);
  int rc = (copy && v) ? VSC_OK : vsc_error_set(err, VSC_ENOMEM, ax->key, "out of memory");
  char *p = copy;
  for (int i = 0; rc == VSC_OK && i < n; i++) {
    char *q = strchr(p, ',');
    if (q != NULL) {
      *q = '\0';
    }
    if (*p == '\0') {
      rc = vsc_error_set(err, VSC_EINVAL, ax->key, "%s=%s: empty value (value %d)", ax->key, list, i + 1);
    }
    v[i] = p;
    p = q ? q + 1 : p;
  }
  if (rc == VSC_OK) {
    rc = copy_values(ax, v, n, err);
  }
  free(v);
  free(copy);
  return rc;
}

/* The key may be varied: not twice, not a branch the base lacks. */
static int check_key(const vsc_sweep *s, const char *key, vsc_error *err) {
  if (key[0] == '\0' || strlen(key) >= sizeof s->axis[0].key) {
    return vsc_error_set(err, VSC_EINVAL, NULL, "'%s': expected a key SECTION.KEY", key);
  }
  if (s->n_axes >= VSC_SWEEP_MAX_AXES) {
    return vsc_error_set(err, VSC_EINVAL, key, "at most %d keys can be varied", VSC_SWEEP_MAX_AXES);
  }
  for (int a = 0; a < s->n_axes; a++) {
    if (strcmp(s->axis[a].key, key) == 0) {
      return vsc_error_set(err, VSC_EINVAL, key, "%s is given twice: list all its values at once", key);
    }
  }
  /* a key of a [branch.NAME] the configuration does not have would
   * silently create a half-defined branch: refuse it */
  if (strncmp(key, "branch.", 7) == 0) {
    const char *name = key + 7;
    const char *dot = strrchr(name, '.');
    int found = 0;
    for (int b = 0; dot && b < s->base.n_branches; b++) {
      found |= (strlen(s->base.branch[b].name) == (size_t)(dot - name) &&
                strncmp(s->base.branch[b].name, name, (size_t)(dot - name)) == 0);
    }
    if (!found) {
      return vsc_error_set(err, VSC_EINVAL, key, "%s: the configuration has no [branch.%.*s] section", key,
                           dot ? (int)(dot - name) : (int)strlen(name), name);
    }
  }
  return VSC_OK;
}

/* Every value tried on a copy of the base: an unknown key or a value the
 * key cannot take is the user's typo, better reported before hours of
 * runs. Then the axis joins the sweep. */
static int admit(vsc_sweep *s, axis *ax, vsc_error *err) {
  if (s->n_cases > VSC_SWEEP_MAX_CASES / ax->n) {
    return vsc_error_set(err, VSC_EINVAL, ax->key, "more than %ld cases", VSC_SWEEP_MAX_CASES);
  }
  vsc_config c = s->base; /* one copy: each value overwrites the previous one */
  for (int i = 0; i < ax->n; i++) {
    char buf[NUMBER_MAX];
    const char *value = axis_value(ax, i, buf, sizeof buf);
    vsc_error e;
    memset(&e, 0, sizeof e);
    const int rc = set_text(&c, ax->key, value, &e);
    if (rc != VSC_OK && !outside_range(ax->key, value)) {
      if (err != NULL) {
        *err = e;
      }
      return rc;
    }
  }
  s->n_cases *= ax->n;
  s->axis[s->n_axes++] = *ax;
  return VSC_OK;
}

int vsc_sweep_add(vsc_sweep *s, const char *spec, vsc_error *err) {
  if (s == NULL || spec == NULL) {
    return vsc_error_set(err, VSC_EINVAL, NULL, "vsc_sweep_add: NULL argument");
  }
  const char *eq = strchr(spec, '=');
  if (eq == NULL || eq == spec || eq[1] == '\0') {
    return vsc_error_set(err, VSC_EINVAL, NULL, "'%s': expected KEY=v1,v2,... or KEY=start:stop:count", spec);
  }
  axis ax;
  memset(&ax, 0, sizeof ax);
  if ((size_t)(eq - spec) >= sizeof ax.key) {
    return vsc_error_set(err, VSC_EINVAL, NULL, "key '%.*s' is too long", (int)(eq - spec), spec);
  }
  memcpy(ax.key, spec, (size_t)(eq - spec));
  int rc = check_key(s, ax.key, err);
  if (rc == VSC_OK) {
    rc = strchr(eq + 1, ':') ? expand_range(&ax, eq + 1, err) : expand_list(&ax, eq + 1, err);
  }
  if (rc == VSC_OK) {
    rc = admit(s, &ax, err);
  }
  if (rc != VSC_OK) {
    axis_free(&ax);
  }
  return rc;
}

int vsc_sweep_add_values(vsc_sweep *s, const char *key, const char *const *values, int n, vsc_error *err) {
  if (s == NULL || key == NULL || (values == NULL && n > 0)) {
    return vsc_error_set(err, VSC_EINVAL, NULL, "vsc_sweep_add_values: NULL argument");
  }
  if (n < 1) {
    return vsc_error_set(err, VSC_EINVAL, key, "%s: no value to vary it over", key);
  }
  axis ax;
  memset(&ax, 0, sizeof ax);
  int rc = check_key(s, key, err);
  if (rc == VSC_OK) {
    snprintf(ax.key, sizeof ax.key, "%s", key);
    rc = copy_values(&ax, values, n, err);
  }
  if (rc == VSC_OK) {
    rc = admit(s, &ax, err);
  }
  if (rc != VSC_OK) {
    axis_free(&ax);
  }
  return rc;
}

long vsc_sweep_n_cases(const vsc_sweep *s) { return s ? s->n_cases : 0; }
int vsc_sweep_n_axes(const vsc_sweep *s) { return s ? s->n_axes : 0; }

const char *vsc_sweep_axis_key(const vsc_sweep *s, int a) {
  return (s && a >= 0 && a < s->n_axes) ? s->axis[a].key : NULL;
}

int vsc_sweep_axis_size(const vsc_sweep *s, int a) { return (s && a >= 0 && a < s->n_axes) ? s->axis[a].n : 0; }

const char *vsc_sweep_axis_value(const vsc_sweep *s, int a, int i, char *buf, size_t n) {
  if (s == NULL || a < 0 || a >= s->n_axes || i < 0 || i >= s->axis[a].n || buf == NULL || n == 0) {
    return NULL;
  }
  const char *v = axis_value(&s->axis[a], i, buf, n);
  if (v != buf) {
    snprintf(buf, n, "%s", v);
  }
  return buf;
}

void vsc_sweep_case_indices(const vsc_sweep *s, long c, int *idx) {
  for (int a = s->n_axes - 1; a >= 0; a--) {
    idx[a] = (int)(c % s->axis[a].n);
    c /= s->axis[a].n;
  }
}

int vsc_sweep_case_config(const vsc_sweep *s, long c, vsc_config *out, vsc_error *err) {
  if (s == NULL || out == NULL || c < 0 || c >= s->n_cases) {
    return vsc_error_set(err, VSC_ERANGE, NULL, "case %ld is not a case of the sweep", c);
  }
  int idx[VSC_SWEEP_MAX_AXES];
  vsc_sweep_case_indices(s, c, idx);
  *out = s->base;
  for (int a = 0; a < s->n_axes; a++) {
    char buf[NUMBER_MAX];
    const int rc = set_text(out, s->axis[a].key, axis_value(&s->axis[a], idx[a], buf, sizeof buf), err);
    if (rc != VSC_OK) {
      return rc;
    }
  }
  return VSC_OK;
}

/* ---- running ----------------------------------------------------------------- */

void vsc_sweep_options_default(vsc_sweep_options *o) {
  memset(o, 0, sizeof *o);
  o->jobs = 1;
}

/* A row with every value unknown: NaN, no instability, no cycle. */
static void row_clear(vsc_sweep_row *row, int status) {
  memset(row, 0, sizeof *row);
  row->status = status;
  vsc_result_summary(NULL, &row->summary);
  row->summary.status = status;
  row->instability.time_s = row->instability.voltage_V = NAN;
  row->instability.stretch = row->instability.strain = NAN;
  row->instability.radius_m = row->instability.deformed_radius_m = NAN;
  vsc_cycle *c = &row->last_cycle;
  c->max_strain = c->time_of_max_s = c->max_stretch = c->residual_strain = c->residual_stretch = NAN;
  c->end_time_s = c->electrical_work_J_per_m3 = c->dissipation_J_per_m3 = c->mechanical_work_J_per_m3 = NAN;
  c->stored_energy_change_J_per_m3 = c->resistor_heat_J_per_m3 = c->film_peak_V = NAN;
  vsc_stability_curve *q[2] = {&row->stability_instantaneous, &row->stability_relaxed};
  for (int m = 0; m < 2; m++) {
    q[m]->mode = m;
    q[m]->critical_voltage_V = q[m]->critical_stretch = q[m]->critical_strain = q[m]->stretch_limit = NAN;
  }
}

/* The case's quasi-static limits into the row (NaN where they cannot be
 * computed: a circular membrane, a failed solve). */
#define SWEEP_STABILITY_POINTS 400
static void case_stability(const vsc_config *cfg, vsc_sweep_row *row) {
  vsc_stability *st = NULL;
  if (cfg->geometry.shape != VSC_SHAPE_HOMOGENEOUS ||
      vsc_stability_compute(cfg, SWEEP_STABILITY_POINTS, &st, NULL) != VSC_OK) {
    vsc_stability_free(st);
    return;
  }
  vsc_schema_copy(VSC_GROUP_STABILITY_CURVE, &row->stability_instantaneous, vsc_stability_curve_of(st, 0));
  vsc_schema_copy(VSC_GROUP_STABILITY_CURVE, &row->stability_relaxed, vsc_stability_curve_of(st, 1));
  vsc_stability_free(st);
}

/* One case: its values applied to the base, run without a history and
 * with the limit cycle. */
static void run_case(const vsc_sweep *s, const vsc_sweep_options *o, long c, vsc_sweep_row *row) {
  vsc_config cfg;
  vsc_error err;
  memset(&err, 0, sizeof err);
  vsc_result *res = NULL;
  int rc = vsc_sweep_case_config(s, c, &cfg, &err);
  const int cfg_ok = rc == VSC_OK;
  if (rc == VSC_OK) {
    vsc_run_options opt;
    vsc_run_options_default(&opt);
    opt.record_history = 0;
    opt.compute_steady = 1;
    opt.compute_energy = o->compute_energy != 0;
    rc = vsc_run(&cfg, &opt, &res, &err);
  }
  row_clear(row, rc);
  if (o->compute_stability && cfg_ok) {
    case_stability(&cfg, row);
  }
  if (rc < 0 || res == NULL) {
    /* the library's message names its key (and its file and line) */
    snprintf(row->error, sizeof row->error, "%.*s", (int)sizeof row->error - 1,
             err.message[0] ? err.message : vsc_status_string(rc));
    vsc_result_free(res);
    return;
  }
  vsc_result_summary(res, &row->summary);
  /* field by field, so that the padding stays zero: rows compare (and
   * travel between processes) as bytes */
  vsc_schema_copy(VSC_GROUP_INSTABILITY, &row->instability, vsc_result_instability(res));
  const int n = vsc_result_n_cycles(res);
  if (n > 0) {
    vsc_schema_copy(VSC_GROUP_CYCLE, &row->last_cycle, vsc_result_cycle(res, n - 1));
  }
  vsc_result_free(res);
}

typedef struct pool {
  const vsc_sweep *s;
  const vsc_sweep_options *o;
  long first, stride, count;
  vsc_sweep_row *rows;
  pthread_mutex_t lock;
  long next; /* the next k to run */
  long done;
  int stop;
} pool;

static void *worker(void *arg) {
  pool *p = arg;
  for (;;) {
    pthread_mutex_lock(&p->lock);
    const long k = p->stop ? p->count : p->next++;
    pthread_mutex_unlock(&p->lock);
    if (k >= p->count) {
      return NULL;
    }
    run_case(p->s, p->o, p->first + k * p->stride, &p->rows[k]);
    pthread_mutex_lock(&p->lock);
    p->done++;
    if (p->o->progress && !p->stop && p->o->progress(p->done, p->count, p->o->user) != 0) {
      p->stop = 1;
    }
    pthread_mutex_unlock(&p->lock);
  }
}

int vsc_sweep_run(const vsc_sweep *s, const vsc_sweep_options *opt, long first, long stride, long count,
                  vsc_sweep_row *rows, vsc_error *err) {
  vsc_sweep_options o;
  vsc_sweep_options_default(&o);
  if (opt != NULL) {
    o = *opt;
  }
  if (s == NULL || (rows == NULL && count > 0) || first < 0 || stride < 1 || count < 0 ||
      (count > 0 && first + (count - 1) * stride >= s->n_cases)) {
    return vsc_error_set(err, VSC_EINVAL, NULL, "vsc_sweep_run: no such cases (first %ld, stride %ld, count %ld)",
                         first, stride, count);
  }
  if (o.jobs < 1 || o.jobs > MAX_JOBS) {
    return vsc_error_set(err, VSC_EINVAL, NULL, "vsc_sweep_run: jobs = %d: expected 1 to %d", o.jobs, MAX_JOBS);
  }
  vsc_gsl_quiet_once();
  pool p = {s, &o, first, stride, count, rows, PTHREAD_MUTEX_INITIALIZER, 0, 0, 0};
  const int n_threads = (long)o.jobs < count ? o.jobs : (int)(count > 0 ? count : 1);
  pthread_t *th = n_threads > 1 ? calloc((size_t)(n_threads - 1), sizeof *th) : NULL;
  int started = 0;
  for (int t = 0; th != NULL && t < n_threads - 1; t++) {
    if (pthread_create(&th[t], NULL, worker, &p) != 0) {
      break; /* fewer threads: the others take the cases */
    }
    started++;
  }
  worker(&p); /* the calling thread is one of them */
  for (int t = 0; t < started; t++) {
    pthread_join(th[t], NULL);
  }
  free(th);
  pthread_mutex_destroy(&p.lock);
  if (p.stop) {
    for (long k = p.next < count ? p.next : count; k < count; k++) {
      row_clear(&rows[k], VSC_ESTOPPED);
      snprintf(rows[k].error, sizeof rows[k].error, "not run: %s", vsc_status_string(VSC_ESTOPPED));
    }
    return vsc_error_set(err, VSC_ESTOPPED, NULL, "the sweep was stopped after %ld of %ld cases", p.done, count);
  }
  return VSC_OK;
}
