/* viscodea fit CONFIG.ini [DATA.csv...] --free KEY[,KEY...] [options]
 *
 * Identifies configuration parameters from measured areal strain with the
 * library's fit engine (vsc_fit, src/fit.c). Datasets come from the command
 * line (the base configuration as is) and from [dataset.NAME] sections of
 * the configuration, each naming its file and its overrides:
 *
 *   [dataset.hydrogel]
 *   file = hydrogel.csv            ; relative to the configuration's folder
 *   electrode.thickness = 0.5e-3   ; any SECTION.KEY = VALUE: this experiment only
 *
 * Order of work, as in `run`: read and check every input (configuration,
 * overrides, data files, options), check the output paths, fit, build the
 * outputs in memory, write the files atomically, then print. */
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "fit/fit_cli.h"
#include "io/args.h"
#include "io/atomic_file.h"
#include "io/json_out.h"
#include "io/progress.h"
#include "plot/figures.h"
#include "plot/plot.h"
#include "viscodea/viscodea.h"

CLI_COMMAND(fit);

/* The minimiser's defaults (vsc_fit_params_default) as the options' values. */
static void fit_defaults(void *args) {
  fit_args *a = args;
  vsc_fit_params_default(&a->prm);
  a->starts = a->prm.starts;
  a->seed = (long)a->prm.seed;
  a->max_iter = a->prm.max_iterations;
  a->xtol = a->prm.xtol;
  a->gtol = a->prm.gtol;
}

#define A_(member) offsetof(fit_args, member)
static const cli_opt fit_opts[] = {
    {"--free", NULL, CLI_OPT_LIST, "KEY[,KEY...]", A_(frees), 0, 0,
     "the parameters to fit (repeatable); shared by\n"
     "every dataset, started from CONFIG.ini's values"},
    {"--bound", NULL, CLI_OPT_LIST, "KEY=LO:HI", A_(bounds), 0, 0,
     "keep KEY inside (LO, HI); either side may be\n"
     "empty: --bound branch.beta.tau=10:"},
    {"--linear", NULL, CLI_OPT_LIST, "KEY[,KEY...]", A_(linears), 0, 0,
     "fit KEY in linear space (default: log space for\n"
     "a positive start, which keeps it positive)"},
    {"--unset", NULL, CLI_OPT_LIST, "SECTION[.KEY]", A_(unsets), 0, 0,
     "drop a section (or SECTION.KEY) of CONFIG.ini before\n"
     "the --set overrides: --unset branch.beta (the\n"
     "elastomer without its Maxwell branch). Repeatable"},
    {"--set", NULL, CLI_OPT_LIST, "SECTION.KEY=VALUE", A_(sets), 0, 0, "override a key of CONFIG.ini (all datasets)"},
    {"--starts", NULL, CLI_OPT_LONG, "N", A_(starts), 1, 10000,
     "N starts: the configured values, then N-1 random\n"
     "ones (factor e^0.5 spread, or uniform within\n"
     "bounds); the best is reported (default 1)"},
    {"--seed", NULL, CLI_OPT_LONG, "N", A_(seed), 0, 2147483647L, "seed of the random starts (default 1)"},
    {"--max-iter", NULL, CLI_OPT_LONG, "N", A_(max_iter), 1, 100000, "iterations per start (default 100)"},
    {"--threads", "-j", CLI_OPT_LONG, "N", A_(threads), 1, CLI_MAX_THREADS,
     "run N simulations at a time: the Jacobian's\n"
     "2 x parameters x datasets, a residual's datasets\n"
     "(default: OMP_NUM_THREADS, else the number of\n"
     "cores, as for sweep). The result does not depend\n"
     "on N, to the last bit."},
    {"--xtol", NULL, CLI_OPT_REAL, "X", A_(xtol), 0, 0, "small-step convergence test (default 1e-8)"},
    {"--gtol", NULL, CLI_OPT_REAL, "X", A_(gtol), 0, 0, "small-gradient convergence test (default 1e-10)"},
    {"--output", "-o", CLI_OPT_TEXT, "FILE", A_(output), 0, 0,
     "write the fitted configuration: CONFIG.ini with\n"
     "the fitted values (and --set values) in place,\n"
     "without its [dataset.*] sections; only when the\n"
     "fit converged and determined every parameter"},
    {"--plot", NULL, CLI_OPT_TEXT, "FILE", A_(plot), 0, 0,
     "data (points) against the fitted model (the\n"
     "continuous solution), one panel per dataset (at\n"
     "most 6; .png, .svg or .pdf)"},
    {"--residuals", NULL, CLI_OPT_TEXT, "FILE", A_(residuals), 0, 0,
     "write every point as CSV: dataset, kind, x,\n"
     "measured, fitted, residual"},
    {"--json", NULL, CLI_OPT_FLAG, NULL, A_(json), 0, 0, "print one JSON object instead of the report"},
    {"--quiet", "-q", CLI_OPT_FLAG, NULL, A_(quiet), 0, 0,
     "no progress lines (they go to stderr, and only\n"
     "when it is a terminal)"},
    {"--help", "-h", CLI_OPT_HELP, NULL, A_(help), 0, 0, "show this help"},
};

const cli_spec cli_spec_fit = {
    "fit",
    "CONFIG.ini [DATA.csv...] --free KEY[,KEY...] [options]",
    "Fit configuration parameters (any real-valued key: equilibrium.mu,\n"
    "branch.beta.mu, branch.beta.tau, electrode.mu, ...) so that the simulated\n"
    "areal strain matches measured areal strain, by nonlinear least squares\n"
    "(GSL trust-region Levenberg-Marquardt). Report the fitted values, standard\n"
    "errors, 95 % intervals, the correlation matrix and the residual RMS.\n"
    "\n"
    "Data (CSV with a header line; '#' lines are skipped):\n"
    "  time,areal_strain[,voltage]  a time history (time in s from the start of\n"
    "                               the run; voltage, if given, is checked\n"
    "                               against the configured waveform)\n"
    "  cycle,max_strain             per-cycle maxima (cycle numbers from 1)\n"
    "Units in the column names are converted: time (ms), areal_strain [%].\n"
    "A history written by 'viscodea run -o' (time_s, ..., areal_strain) is read\n"
    "as is. Several experiments are fitted jointly: each DATA.csv on the command\n"
    "line uses CONFIG.ini as is; each [dataset.NAME] section of CONFIG.ini names\n"
    "a file and the keys that differ for that experiment:\n"
    "  [dataset.hydrogel]\n"
    "  file = hydrogel.csv            ; relative to CONFIG.ini's folder\n"
    "  electrode.thickness = 0.5e-3   ; SECTION.KEY = VALUE\n",
    fit_opts,
    sizeof fit_opts / sizeof fit_opts[0],
    A_(positional),
    1,
    -1,
    "no configuration file; usage: viscodea fit CONFIG.ini [DATA.csv...] --free KEY[,KEY...]",
    "Exit status:\n"
    "  0  the fit converged and the data determine every free parameter\n"
    "  1  bad usage, configuration or data (the message names file and line),\n"
    "     or the simulation fails at the starting values\n"
    "  2  I/O error: cannot read an input or write an output\n"
    "  4  the fit did not converge (the report says why; -o is not written),\n"
    "     or out of memory\n"
    "  5  the fit converged, but the data do not determine every free parameter\n"
    "     (the report names them and the combinations that are determined; -o\n"
    "     is not written; --plot, --residuals and --json are)\n",
    sizeof(fit_args),
    fit_defaults,
};
#undef A_

static int parse_args(int argc, char **argv, fit_args *a) {
  const int rc = cli_parse(&cli_spec_fit, argc, argv, a);
  if (rc != CLI_EXIT_OK || a->help) {
    return rc;
  }
  a->prm.starts = (int)a->starts;
  a->prm.seed = (unsigned long)a->seed;
  a->prm.max_iterations = (int)a->max_iter;
  a->prm.xtol = a->xtol;
  a->prm.gtol = a->gtol;
  a->prm.jobs = a->threads > 0 ? (int)a->threads : cli_default_threads();
  a->config = a->positional.items[0];
  a->data = a->positional.items + 1;
  a->n_data = a->positional.n - 1;
  if (a->frees.n == 0) {
    cli_errorf("fit: no --free KEY: name the parameters to fit, e.g. --free equilibrium.mu,branch.beta.tau");
    return CLI_EXIT_USAGE;
  }
  return CLI_EXIT_OK;
}

/* ---- free parameters ------------------------------------------------------- */

/* Calls fn on every trimmed item of a comma-separated list. */
static int each_item(const char *list, const char *opt, int (*fn)(fit_state *, const char *, const char *),
                     fit_state *s) {
  const char *p = list;
  for (;;) {
    const char *comma = strchr(p, ',');
    size_t len = comma ? (size_t)(comma - p) : strlen(p);
    while (len > 0 && (*p == ' ' || *p == '\t')) {
      p++;
      len--;
    }
    while (len > 0 && (p[len - 1] == ' ' || p[len - 1] == '\t')) {
      len--;
    }
    char item[96];
    if (len == 0 || len >= sizeof item) {
      cli_errorf("fit: %s %s: expected KEY[,KEY...], e.g. %s equilibrium.mu,branch.beta.tau", opt, list, opt);
      return CLI_EXIT_USAGE;
    }
    memcpy(item, p, len);
    item[len] = '\0';
    const int rc = fn(s, item, opt);
    if (rc != CLI_EXIT_OK) {
      return rc;
    }
    if (comma == NULL) {
      return CLI_EXIT_OK;
    }
    p = comma + 1;
  }
}

static int add_free(fit_state *s, const char *key, const char *opt) {
  (void)opt;
  if (cli_fit_find_free(s, key)) {
    cli_errorf("fit: --free %s given twice", key);
    return CLI_EXIT_USAGE;
  }
  if (s->n_fp >= VSC_FIT_MAX_PARAMS) {
    cli_errorf("fit: at most %d free parameters", VSC_FIT_MAX_PARAMS);
    return CLI_EXIT_USAGE;
  }
  free_param *f = &s->fp[s->n_fp++];
  memset(f, 0, sizeof *f);
  snprintf(f->key, sizeof f->key, "%s", key);
  f->lower = f->upper = NAN;
  f->space = VSC_FIT_AUTO;
  /* The key must be one the base configuration holds, as a number. */
  vsc_error err;
  memset(&err, 0, sizeof err);
  if (vsc_config_get_number(&s->base, key, &f->start, &err) != VSC_OK) {
    cli_errorf("fit: --free %s: %s", key, err.message);
    return CLI_EXIT_USAGE;
  }
  if (isnan(f->start)) {
    cli_errorf("fit: --free %s: the configuration gives it no starting value", key);
    return CLI_EXIT_USAGE;
  }
  return CLI_EXIT_OK;
}

static int set_linear(fit_state *s, const char *key, const char *opt) {
  free_param *f = cli_fit_find_free(s, key);
  if (f == NULL) {
    cli_errorf("fit: %s %s: not a --free parameter", opt, key);
    return CLI_EXIT_USAGE;
  }
  f->space = VSC_FIT_LINEAR;
  return CLI_EXIT_OK;
}

static int parse_bound(fit_state *s, const char *arg) {
  const char *eq = strchr(arg, '=');
  const char *colon = eq ? strchr(eq + 1, ':') : NULL;
  if (eq == NULL || colon == NULL || eq == arg || (size_t)(eq - arg) >= 96) {
    cli_errorf("fit: --bound %s: expected KEY=LO:HI (either side may be empty), e.g. --bound branch.beta.tau=10:1e4",
               arg);
    return CLI_EXIT_USAGE;
  }
  char key[96];
  memcpy(key, arg, (size_t)(eq - arg));
  key[eq - arg] = '\0';
  free_param *f = cli_fit_find_free(s, key);
  if (f == NULL) {
    cli_errorf("fit: --bound %s: %s is not a --free parameter", arg, key);
    return CLI_EXIT_USAGE;
  }
  double b[2] = {NAN, NAN};
  const char *part[2] = {eq + 1, colon + 1};
  const size_t plen[2] = {(size_t)(colon - eq - 1), strlen(colon + 1)};
  for (int k = 0; k < 2; k++) {
    if (plen[k] == 0) {
      continue;
    }
    char text[64];
    if (plen[k] >= sizeof text) {
      cli_errorf("fit: --bound %s: bound too long", arg);
      return CLI_EXIT_USAGE;
    }
    memcpy(text, part[k], plen[k]);
    text[plen[k]] = '\0';
    char *end = NULL;
    b[k] = strtod(text, &end);
    if (end == text || *end != '\0' || isnan(b[k])) {
      cli_errorf("fit: --bound %s: '%s' is not a number", arg, text);
      return CLI_EXIT_USAGE;
    }
  }
  f->lower = b[0];
  f->upper = b[1];
  return CLI_EXIT_OK;
}

/* ---- configuration and [dataset.NAME] ------------------------------------- */

static dataset *new_dataset(fit_state *s) {
  if (s->n_ds == s->cap_ds) {
    const int cap = s->cap_ds ? 2 * s->cap_ds : 4;
    dataset *p = realloc(s->ds, (size_t)cap * sizeof *p);
    if (p == NULL) {
      return NULL;
    }
    s->ds = p;
    s->cap_ds = cap;
  }
  dataset *d = &s->ds[s->n_ds++];
  memset(d, 0, sizeof *d);
  return d;
}

static dataset *find_dataset(fit_state *s, const char *name) {
  for (int i = 0; i < s->n_ds; i++) {
    if (strcmp(s->ds[i].name, name) == 0) {
      return &s->ds[i];
    }
  }
  return NULL;
}

/* The [dataset.NAME] sections the library read (vsc_ini_config with
 * VSC_INI_DATASETS has checked them): name, lines, file (relative to the
 * configuration's folder), and the overrides, for the report. */
static int ini_datasets(fit_state *s) {
  for (int k = 0; k < vsc_ini_n_datasets(s->ini); k++) {
    dataset *d = new_dataset(s);
    const char *file = vsc_ini_dataset_file(s->ini, k);
    if (d == NULL || (d->file = strdup(file)) == NULL) {
      cli_errorf("fit: out of memory");
      return CLI_EXIT_NUMERIC;
    }
    snprintf(d->name, sizeof d->name, "%s", vsc_ini_dataset_name(s->ini, k));
    char section[VSC_NAME_MAX + 16];
    snprintf(section, sizeof section, DATASET_PREFIX "%s", d->name);
    d->ini_index = k;
    d->line = vsc_ini_line(s->ini, section, NULL);
    d->file_line = vsc_ini_line(s->ini, section, "file");
    for (size_t i = 0; i < vsc_ini_n_entries(s->ini); i++) {
      const char *sec = NULL;
      const char *key = NULL;
      const char *value = NULL;
      int line = 0;
      vsc_ini_entry(s->ini, i, &sec, &key, &value, &line);
      const char *dot = key ? strrchr(key, '.') : NULL;
      if (key == NULL || strcmp(sec, section) != 0 || dot == NULL) {
        continue;
      }
      if (d->n_ovs == d->cap_ovs) {
        const int cap = d->cap_ovs ? 2 * d->cap_ovs : 8;
        override *p = realloc(d->ovs, (size_t)cap * sizeof *p);
        if (p == NULL) {
          cli_errorf("fit: out of memory");
          return CLI_EXIT_NUMERIC;
        }
        d->ovs = p;
        d->cap_ovs = cap;
      }
      override *o = &d->ovs[d->n_ovs++];
      memset(o, 0, sizeof *o);
      snprintf(o->section, sizeof o->section, "%.*s", (int)(dot - key), key);
      snprintf(o->key, sizeof o->key, "%s", dot + 1);
      snprintf(o->value, sizeof o->value, "%s", value);
      o->line = line;
    }
  }
  return CLI_EXIT_OK;
}

static int load_config(fit_state *s) {
  const int rc = cli_load_config(s->a.config, VSC_INI_DATASETS, &s->a.sets, &s->a.unsets,
                                 CLI_LOAD_VALIDATE | CLI_LOAD_RUN_COST, &s->base, &s->ini);
  if (rc != CLI_EXIT_OK) {
    return rc;
  }
  return ini_datasets(s);
}

/* Every dataset's configuration: the base plus its overrides, validated. */
static int build_datasets(fit_state *s) {
  for (int i = 0; i < s->n_ds; i++) {
    dataset *d = &s->ds[i];
    d->path = strdup(d->file);
    if (d->path == NULL) {
      cli_errorf("fit: out of memory");
      return CLI_EXIT_NUMERIC;
    }
    if (d->line == 0) {
      d->cfg = s->base; /* a file from the command line: the base as it is */
      continue;
    }
    for (int k = 0; k < d->n_ovs; k++) {
      const override *o = &d->ovs[k];
      char dotted[200];
      snprintf(dotted, sizeof dotted, "%s.%s", o->section, o->key);
      if (cli_fit_find_free(s, dotted)) {
        fprintf(stderr,
                "%s:%d: [dataset.%s] %s: is a --free parameter, shared by every dataset; a dataset "
                "cannot override it\n",
                s->a.config, o->line, d->name, dotted);
        return CLI_EXIT_USAGE;
      }
    }
    vsc_error err;
    memset(&err, 0, sizeof err);
    const int rc = vsc_ini_dataset_config(s->ini, d->ini_index, &s->base, &d->cfg, &err);
    if (rc != VSC_OK) {
      cli_print_error(NULL, &err);
      return cli_exit_for_status(rc);
    }
  }
  return CLI_EXIT_OK;
}

/* ---- data files ------------------------------------------------------------- */

/* ---- the fit ---------------------------------------------------------------------- */

/* One line per iteration: the start, the rms and the point; the elapsed
 * time, and once a start has ended the time left estimated from the
 * starts done (a start's iterations are not known ahead). */
static int on_progress(const vsc_fit_progress *p, void *user) {
  const fit_state *s = user;
  const int starts = s->a.prm.starts;
  fprintf(stderr, "  start %d/%d  iteration %3d  rms %.4e ", p->start + 1, starts, p->iteration, p->rms);
  for (int j = 0; j < p->n_params; j++) {
    fprintf(stderr, " %s=%.6g", p->keys[j], p->values[j]);
  }
  const double elapsed = cli_now_s() - s->progress_t0_s;
  fprintf(stderr, "  (%.1f s", elapsed);
  if (p->start > 0 && p->start < starts) {
    fprintf(stderr, ", ETA %.0f s", elapsed / p->start * (starts - p->start));
  }
  fputs(")\n", stderr);
  return 0;
}

static int setup_fit(fit_state *s) {
  vsc_error err;
  memset(&err, 0, sizeof err);
  if (vsc_fit_new(&s->fit, &err) != VSC_OK) {
    cli_errorf("fit: %s", err.message);
    return CLI_EXIT_NUMERIC;
  }
  size_t total = 0;
  for (int i = 0; i < s->n_ds; i++) {
    dataset *d = &s->ds[i];
    total += d->n;
    const int rc = vsc_fit_add_dataset(s->fit, d->name, &d->cfg, d->kind, d->x, d->y, d->n, &err);
    if (rc != VSC_OK) {
      cli_errorf("%s: %s", d->path, err.message);
      return cli_exit_for_status(rc);
    }
  }
  if (total <= (size_t)s->n_fp) {
    if (s->n_ds == 1) {
      fprintf(stderr, "%s: %zu data point%s for %d free parameter%s: need at least %d\n", s->ds[0].path, total,
              total == 1 ? "" : "s", s->n_fp, s->n_fp == 1 ? "" : "s", s->n_fp + 1);
    } else {
      cli_errorf("%zu data points in %d files for %d free parameters: need at least %d", total, s->n_ds, s->n_fp,
                 s->n_fp + 1);
    }
    return CLI_EXIT_USAGE;
  }
  for (int j = 0; j < s->n_fp; j++) {
    const free_param *f = &s->fp[j];
    const int rc = vsc_fit_add_parameter(s->fit, f->key, f->space, f->lower, f->upper, &err);
    if (rc != VSC_OK) {
      cli_errorf("--free %s: %s", f->key, err.message);
      return cli_exit_for_status(rc);
    }
  }
  const int rc = vsc_fit_set_params(s->fit, &s->a.prm, &err);
  if (rc != VSC_OK) {
    cli_errorf("fit: %s", err.message);
    return cli_exit_for_status(rc);
  }
  if (s->progress) {
    s->progress_t0_s = cli_now_s();
    vsc_fit_set_callback(s->fit, on_progress, s);
  }
  return CLI_EXIT_OK;
}

/* ---- outputs ------------------------------------------------------------------------ */

/* The fitted configuration as text (vsc_ini_rewrite). */
typedef struct text_out {
  const char *text;
} text_out;

static int write_text(FILE *fp, const void *ctx) {
  const text_out *t = ctx;
  return fputs(t->text, fp) < 0 ? -1 : 0;
}

static int check_outputs(const fit_state *s) {
  char msg[CLI_MSG_MAX];
  const size_t n_in = 1 + (size_t)s->n_ds;
  const char **inputs = malloc(n_in * sizeof *inputs);
  if (inputs == NULL) {
    cli_errorf("fit: out of memory");
    return CLI_EXIT_NUMERIC;
  }
  inputs[0] = s->a.config;
  for (int i = 0; i < s->n_ds; i++) {
    inputs[1 + i] = s->ds[i].path;
  }
  const char *outs[] = {s->a.output, s->a.plot, s->a.residuals};
  int rc = CLI_EXIT_OK;
  for (size_t i = 0; i < 3 && rc == CLI_EXIT_OK; i++) {
    if (outs[i] && (rc = cli_output_check(outs[i], inputs, n_in, msg, sizeof msg)) != CLI_EXIT_OK) {
      cli_errorf("%s", msg);
    }
  }
  free(inputs);
  static const char *const names[] = {"-o", "--plot", "--residuals"};
  for (size_t i = 0; i < 3 && rc == CLI_EXIT_OK; i++) {
    for (size_t j = i + 1; j < 3 && rc == CLI_EXIT_OK; j++) {
      if (outs[i] && outs[j] && cli_same_file(outs[i], outs[j])) {
        cli_errorf("%s and %s name the same file '%s'", names[i], names[j], outs[i]);
        rc = CLI_EXIT_USAGE;
      }
    }
  }
  if (rc == CLI_EXIT_OK && s->a.json && cli_outputs_stdout(outs, 3)) {
    cli_errorf("fit: --json and an output '-' would both write to standard output");
    rc = CLI_EXIT_USAGE;
  }
  if (rc == CLI_EXIT_OK && s->a.plot && (rc = cli_plot_check_format(s->a.plot, msg, sizeof msg)) != CLI_EXIT_OK) {
    cli_errorf("--plot %s", msg);
  }
  if (rc == CLI_EXIT_OK && s->a.plot && s->n_ds > CLI_PLOT_MAX_PANELS) {
    cli_errorf("--plot draws one panel per dataset, at most %d; this fit has %d datasets (use --residuals for all)",
               CLI_PLOT_MAX_PANELS, s->n_ds);
    rc = CLI_EXIT_USAGE;
  }
  return rc;
}

/* The fitted model of dataset i as a continuous curve: a run at the fitted
 * values (vsc_fit_dataset_config) with a history (time, areal strain), or
 * every cycle's maximum for per-cycle data. *x and *y are malloc'ed; 0, or
 * -1 when the run fails or memory runs out. */
static int model_curve(const fit_state *s, int i, double **x, double **y, size_t *n) {
  *x = *y = NULL;
  *n = 0;
  vsc_config cfg;
  vsc_error err;
  memset(&err, 0, sizeof err);
  if (vsc_fit_dataset_config(s->fit, i, &cfg, &err) != VSC_OK) {
    return -1;
  }
  const int hist = s->ds[i].kind == VSC_FIT_HISTORY;
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = hist;
  o.compute_steady = 0;
  o.record_profiles = 0;
  vsc_result *res = NULL;
  if (vsc_run(&cfg, &o, &res, &err) < 0) {
    vsc_result_free(res);
    return -1;
  }
  const size_t rows = hist ? vsc_result_history_rows(res) : (size_t)vsc_result_n_cycles(res);
  *x = malloc((rows ? rows : 1) * sizeof **x);
  *y = malloc((rows ? rows : 1) * sizeof **y);
  if (*x == NULL || *y == NULL || rows == 0) {
    free(*x);
    free(*y);
    *x = *y = NULL;
    vsc_result_free(res);
    return -1;
  }
  if (hist) {
    const size_t cols = vsc_result_history_cols(res);
    const size_t tcol = cli_history_col(res, "time"), col = cli_history_col(res, "areal_strain");
    const double *h = vsc_result_history_data(res);
    for (size_t k = 0; k < rows; k++) {
      (*x)[k] = h[k * cols + tcol];
      (*y)[k] = h[k * cols + col];
    }
  } else {
    for (size_t k = 0; k < rows; k++) {
      (*x)[k] = (double)vsc_result_cycle(res, (int)k)->cycle;
      (*y)[k] = vsc_result_cycle(res, (int)k)->max_strain;
    }
  }
  *n = rows;
  vsc_result_free(res);
  return 0;
}

/* The figure (plot/plot.h): one panel per dataset, the measured points
 * and the fitted model as the continuous solution (a run at the fitted
 * values; the model at the data points if that run fails). NULL when out
 * of memory. */
static cli_figure *fit_figure(const fit_state *s) {
  const vsc_fit_report *r = vsc_fit_get_report(s->fit);
  cli_figure *fig = cli_figure_new(s->n_ds);
  int ok = fig != NULL;
  for (int i = 0; ok && i < s->n_ds; i++) {
    size_t n = 0;
    const double *m = vsc_fit_dataset_model(s->fit, i, &n);
    double *cx = NULL, *cy = NULL;
    size_t cn = 0;
    const int dense = model_curve(s, i, &cx, &cy, &cn) == 0;
    /* a [dataset.NAME] by its name and file; a file on the command line
     * (named after it) by the file alone */
    char title[300];
    const dataset *d = &s->ds[i];
    snprintf(title, sizeof title, "%s%s%s%s: rms %.3g%s", d->line > 0 ? d->name : "", d->line > 0 ? " (" : "", d->file,
             d->line > 0 ? ")" : "", cli_fit_dataset_rms(s, i),
             !r->converged ? ", NOT CONVERGED" : (!r->identified ? ", not identified" : ""));
    const int hist = s->ds[i].kind == VSC_FIT_HISTORY;
    if (!hist) {
      cli_panel_xinteger(fig, i);
    }
    ok = cli_panel_labels(fig, i, title, hist ? "Time [s]" : "Cycle number [-]",
                          hist ? "Areal strain [-]" : "Maximum areal strain [-]") == 0 &&
         /* the model first (solid), the points drawn over it */
         (dense
              ? cli_panel_series(fig, i, "fitted model", cx, cy, cn, CLI_PLOT_LINE)
              : cli_panel_series(fig, i, "fitted model (at the data points)", s->ds[i].x, m, n, CLI_PLOT_LINE)) >= 0 &&
         cli_panel_series(fig, i, "measured", s->ds[i].x, s->ds[i].y, n, CLI_PLOT_MARKERS) >= 0;
    free(cx);
    free(cy);
  }
  if (!ok) {
    cli_figure_free(fig);
    return NULL;
  }
  return fig;
}

/* write_config: the fit is a result (converged, every parameter
 * determined), so -o is written. */
static int emit(fit_state *s, int write_config) {
  cJSON *json = NULL;
  if (s->a.json && (json = cli_fit_report_json(s)) == NULL) {
    cli_errorf("out of memory building the JSON output");
    return CLI_EXIT_NUMERIC;
  }
  cli_output outs[3];
  size_t n_outs = 0;
  char *ini = NULL;
  text_out ini_out = {NULL};
  if (s->a.output && write_config) {
    if ((ini = cli_fit_ini(s)) == NULL) {
      cJSON_Delete(json);
      cli_errorf("out of memory building the fitted configuration");
      return CLI_EXIT_NUMERIC;
    }
    ini_out.text = ini;
    outs[n_outs++] = (cli_output){s->a.output, write_text, &ini_out, NULL};
  }
  cli_figure *fig = NULL;
  cli_plot_file plot = {NULL, s->a.plot};
  if (s->a.plot && vsc_fit_dataset_model(s->fit, 0, NULL) != NULL) {
    if ((fig = fit_figure(s)) == NULL) {
      free(ini);
      cJSON_Delete(json);
      cli_errorf("out of memory building the plot");
      return CLI_EXIT_NUMERIC;
    }
    plot.figure = fig;
    outs[n_outs++] = (cli_output){s->a.plot, cli_plot_write, &plot, NULL};
  }
  if (s->a.residuals && vsc_fit_dataset_model(s->fit, 0, NULL) != NULL) {
    outs[n_outs++] = (cli_output){s->a.residuals, cli_fit_write_residuals, s, NULL};
  }
  char msg[CLI_MSG_MAX];
  int rc = cli_write_outputs(outs, n_outs, msg, sizeof msg);
  if (rc != CLI_EXIT_OK) {
    cli_errorf("%s", msg);
  } else if (json != NULL) {
    if (cli_json_print(stdout, json) != 0) {
      cli_errorf("out of memory printing the JSON output");
      rc = CLI_EXIT_NUMERIC;
    }
  } else if (cli_outputs_stdout((const char *const[]){s->a.output, s->a.plot, s->a.residuals}, 3)) {
    /* an output took stdout: no report */
  } else {
    cli_fit_report_text(stdout, s);
    if (s->a.output && write_config) {
      printf("\nfitted configuration written to %s\n", s->a.output);
    }
    if (fig) {
      printf("%splot written to %s\n", s->a.output && write_config ? "" : "\n", s->a.plot);
    }
    if (s->a.residuals && vsc_fit_dataset_model(s->fit, 0, NULL) != NULL) {
      printf("%sresiduals written to %s\n", (s->a.output && write_config) || fig ? "" : "\n", s->a.residuals);
    }
  }
  if ((s->a.plot || s->a.residuals) && vsc_fit_dataset_model(s->fit, 0, NULL) == NULL) {
    cli_errorf("no plot or residuals: the model could not be evaluated at the fitted values");
  }
  cJSON_Delete(json);
  free(ini);
  cli_figure_free(fig);
  if (rc == CLI_EXIT_OK) {
    rc = cli_finish_stdout();
  }
  return rc;
}

/* ---- main ------------------------------------------------------------------------------ */

static void free_state(fit_state *s) {
  for (int i = 0; i < s->n_ds; i++) {
    free(s->ds[i].file);
    free(s->ds[i].path);
    free(s->ds[i].ovs);
    free(s->ds[i].x);
    free(s->ds[i].y);
    vsc_table_free(s->ds[i].table);
  }
  free(s->ds);
  vsc_fit_free(s->fit);
  vsc_ini_free(s->ini);
  cli_args_free(&cli_spec_fit, &s->a);
}

/* A dataset for each DATA.csv on the command line, named after the file. */
static int add_positional(fit_state *s) {
  for (int i = 0; i < s->a.n_data; i++) {
    const char *file = s->a.data[i];
    const char *base = strrchr(file, '/');
    base = base ? base + 1 : file;
    char name[VSC_NAME_MAX];
    snprintf(name, sizeof name, "%s", base);
    char *dot = strrchr(name, '.');
    if (dot && dot != name) {
      *dot = '\0';
    }
    char unique[VSC_NAME_MAX];
    snprintf(unique, sizeof unique, "%s", name);
    for (int k = 2; find_dataset(s, unique) != NULL; k++) {
      snprintf(unique, sizeof unique, "%.36s-%d", name, k);
    }
    dataset *d = new_dataset(s);
    if (d == NULL || (d->file = strdup(file)) == NULL) {
      cli_errorf("fit: out of memory");
      return CLI_EXIT_NUMERIC;
    }
    snprintf(d->name, sizeof d->name, "%s", unique);
  }
  if (s->n_ds == 0) {
    cli_errorf("fit: no data: give DATA.csv files after %s, or [dataset.NAME] sections in it", s->a.config);
    return CLI_EXIT_USAGE;
  }
  return CLI_EXIT_OK;
}

int cli_cmd_fit(int argc, char **argv) {
  fit_state s;
  memset(&s, 0, sizeof s);
  int rc = parse_args(argc, argv, &s.a);
  if (cli_parse_done(&cli_spec_fit, &rc, s.a.help, 0)) {
    free_state(&s);
    return rc;
  }
  s.progress = !s.a.quiet && !s.a.json && isatty(STDERR_FILENO);
  rc = load_config(&s);
  for (int i = 0; i < s.a.frees.n && rc == CLI_EXIT_OK; i++) {
    rc = each_item(s.a.frees.items[i], "--free", add_free, &s);
  }
  for (int i = 0; i < s.a.linears.n && rc == CLI_EXIT_OK; i++) {
    rc = each_item(s.a.linears.items[i], "--linear", set_linear, &s);
  }
  for (int i = 0; i < s.a.bounds.n && rc == CLI_EXIT_OK; i++) {
    rc = parse_bound(&s, s.a.bounds.items[i]);
  }
  if (rc == CLI_EXIT_OK) {
    rc = add_positional(&s);
  }
  if (rc == CLI_EXIT_OK) {
    rc = build_datasets(&s);
  }
  for (int i = 0; i < s.n_ds && rc == CLI_EXIT_OK; i++) {
    rc = cli_fit_read_data(&s.ds[i], s.a.config);
  }
  if (rc == CLI_EXIT_OK) {
    rc = check_outputs(&s);
  }
  if (rc == CLI_EXIT_OK) {
    rc = setup_fit(&s);
  }
  if (rc == CLI_EXIT_OK) {
    vsc_error err;
    memset(&err, 0, sizeof err);
    const int status = vsc_fit_run(s.fit, &err);
    if (status == VSC_OK || status == VSC_ENOCONV) {
      /* -o only for a result: converged, and every parameter determined */
      const vsc_fit_report *r = vsc_fit_get_report(s.fit);
      rc = emit(&s, status == VSC_OK && r->identified);
      if (rc == CLI_EXIT_OK && status == VSC_ENOCONV) {
        cli_errorf("%s%s", err.message, s.a.output ? "; the fitted configuration was not written" : "");
        rc = CLI_EXIT_NUMERIC;
      } else if (rc == CLI_EXIT_OK && !r->identified) {
        cli_errorf("fit: the data do not determine every free parameter: %s%s", r->note,
                   s.a.output ? "; the fitted configuration was not written" : "");
        rc = CLI_EXIT_NOT_IDENTIFIED;
      }
    } else {
      cli_errorf("fit: %s", err.message);
      rc = cli_exit_for_status(status);
    }
  }
  free_state(&s);
  return rc;
}
