/* viscodea response CONFIG.ini --frequencies LIST|START:STOP:COUNT [--log]
 *                             [-o response.csv] [--json] [--plot FILE]
 *                             [-j N] [--qs-ratio R] [--set SECTION.KEY=VALUE]...
 *
 * The frequency response by periodic steady states: the library computes
 * it (vsc_response_run); this file reads the arguments and writes the
 * table, the JSON and the CSV (both from the schema's VSC_GROUP_RESPONSE)
 * and the plot. */
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "io/args.h"
#include "io/atomic_file.h"
#include "io/csv_out.h"
#include "io/json_out.h"
#include "plot/plot.h"
#include "plot/response_plot.h"
#include "viscodea/viscodea.h"

CLI_COMMAND(response);

#define MAX_FREQUENCIES 100000

typedef struct resp_args {
  cli_list config;
  cli_list sets;
  cli_list unsets; /* --unset, in order */
  int help;
  int json;
  int log;
  long jobs;
  double qs_ratio;
  const char *freq_spec;
  const char *csv;
  const char *plot;
} resp_args;

static void resp_defaults(void *args) { ((resp_args *)args)->jobs = 1; }

#define A_(member) offsetof(resp_args, member)
static const cli_opt resp_opts[] = {
    {"--frequencies", NULL, CLI_OPT_TEXT, "SPEC", A_(freq_spec), 0, 0,
     "Hz: a comma-separated list (10,100,1000), or\n"
     "START:STOP:COUNT, COUNT points from START to STOP"},
    {"--log", NULL, CLI_OPT_FLAG, NULL, A_(log), 0, 0, "space START:STOP:COUNT logarithmically"},
    {"--output", "-o", CLI_OPT_TEXT, "FILE", A_(csv), 0, 0,
     "write one CSV row per frequency: frequency_Hz,\n"
     "status, strain_mean, ..., floquet_max (docs/output.md)"},
    {"--json", NULL, CLI_OPT_FLAG, NULL, A_(json), 0, 0,
     "print one JSON object instead of the table:\n"
     "natural_frequency and frequencies (docs/output.md)"},
    {"--plot", NULL, CLI_OPT_TEXT, "FILE", A_(plot), 0, 0,
     "draw the first harmonic's amplitude and phase and\n"
     "the heat per cycle against the frequency (log\n"
     "axis), f0 dotted (.png, .svg or .pdf)"},
    {"--jobs", "-j", CLI_OPT_LONG, "N", A_(jobs), 1, 256,
     "threads for the monodromy matrices (default 1); the\n"
     "results do not depend on N"},
    {"--qs-ratio", NULL, CLI_OPT_REAL, "R", A_(qs_ratio), 0, 0,
     "with [inertia], the quasi-static model below f0/R\n"
     "(default 1000, 30 for shape = circular)"},
    {"--unset", NULL, CLI_OPT_LIST, "SECTION[.KEY]", A_(unsets), 0, 0,
     "drop a section (or SECTION.KEY) of CONFIG.ini before the --set overrides. Repeatable"},
    {"--set", NULL, CLI_OPT_LIST, "SECTION.KEY=VALUE", A_(sets), 0, 0, "override one key of CONFIG.ini"},
    {"--help", "-h", CLI_OPT_HELP, NULL, A_(help), 0, 0, "show this help"},
};

const cli_spec cli_spec_response = {
    "response",
    "CONFIG.ini --frequencies LIST|START:STOP:COUNT [--log]\n"
    "[-o RESPONSE.csv] [--json] [--plot FILE] [-j N]\n"
    "[--qs-ratio R] [--set SECTION.KEY=VALUE]...",
    "The frequency response of the actuator: at each frequency of its sine\n"
    "(voltage.waveform = sine, V = offset + amplitude sin 2 pi f t, or the peak\n"
    "form), the periodic steady state found directly by shooting on the\n"
    "one-period map (Newton with the monodromy matrix), each frequency from the\n"
    "previous one's orbit; its strain mean, amplitude and extremes, the first\n"
    "two harmonics, the heat and electrical work per cycle and the largest\n"
    "Floquet multiplier. With [inertia] the natural frequency is printed and\n"
    "frequencies below f0/1000 (f0/30 for shape = circular) use the\n"
    "quasi-static model (docs/dynamics.md).\n",
    resp_opts,
    sizeof resp_opts / sizeof resp_opts[0],
    A_(config),
    1,
    1,
    "no configuration file; usage: viscodea response CONFIG.ini --frequencies START:STOP:COUNT --log, e.g. "
    "viscodea response examples/loudspeaker-hydrogel.ini --frequencies 1:1e4:41 --log",
    "Exit status: 0 every frequency computed (ok or not periodic); 1 bad usage\n"
    "or configuration; 2 I/O error; 3 a frequency's orbit reaches an\n"
    "instability; 4 a frequency failed numerically (outputs are written in both\n"
    "cases).\n",
    sizeof(resp_args),
    resp_defaults,
};
#undef A_

static int parse_args(int argc, char **argv, resp_args *a) {
  const int rc = cli_parse(&cli_spec_response, argc, argv, a);
  if (rc != CLI_EXIT_OK || a->help) {
    return rc;
  }
  if (a->freq_spec == NULL) {
    cli_errorf("response: --frequencies is required: a list (10,100,1000) or START:STOP:COUNT (Hz)");
    return CLI_EXIT_USAGE;
  }
  if (!(a->qs_ratio >= 0.0)) {
    cli_errorf("response: --qs-ratio %g: expected a ratio > 0", a->qs_ratio);
    return CLI_EXIT_USAGE;
  }
  if (a->plot) {
    char msg[CLI_MSG_MAX];
    const int frc = cli_plot_check_format(a->plot, msg, sizeof msg);
    if (frc != CLI_EXIT_OK) {
      cli_errorf("response: --plot: %s", msg);
      return frc;
    }
  }
  return CLI_EXIT_OK;
}

/* A frequency of the specification: a finite number > 0. */
static int parse_freq(const char *text, size_t len, double *f) {
  char buf[64];
  if (len == 0 || len >= sizeof buf) {
    return -1;
  }
  memcpy(buf, text, len);
  buf[len] = '\0';
  char *end = NULL;
  *f = strtod(buf, &end);
  while (end && (*end == ' ' || *end == '\t')) {
    end++;
  }
  return (end == buf || *end != '\0' || !isfinite(*f) || !(*f > 0.0)) ? -1 : 0;
}

/* The frequencies of --frequencies (malloc'd into *out). */
static int parse_frequencies(const char *spec, int log_spacing, double **out, size_t *n) {
  *out = NULL;
  *n = 0;
  const char *c1 = strchr(spec, ':');
  if (c1 != NULL) {
    const char *c2 = strchr(c1 + 1, ':');
    double lo = 0.0;
    double hi = 0.0;
    char *end = NULL;
    long count = 0;
    if (c2 == NULL || strchr(c2 + 1, ':') != NULL || parse_freq(spec, (size_t)(c1 - spec), &lo) != 0 ||
        parse_freq(c1 + 1, (size_t)(c2 - c1 - 1), &hi) != 0) {
      cli_errorf("response: --frequencies %s: expected START:STOP:COUNT with START, STOP > 0 (Hz)", spec);
      return CLI_EXIT_USAGE;
    }
    errno = 0;
    count = strtol(c2 + 1, &end, 10);
    if (end == c2 + 1 || *end != '\0' || errno != 0 || count < 1 || count > MAX_FREQUENCIES ||
        (count == 1 && lo != hi)) {
      cli_errorf("response: --frequencies %s: COUNT must be a whole number from 1 to %d (1 only with START = "
                 "STOP)",
                 spec, MAX_FREQUENCIES);
      return CLI_EXIT_USAGE;
    }
    double *f = malloc((size_t)count * sizeof *f);
    if (f == NULL) {
      cli_errorf("response: out of memory");
      return CLI_EXIT_NUMERIC;
    }
    for (long i = 0; i < count; i++) {
      const double t = count > 1 ? (double)i / (double)(count - 1) : 0.0;
      f[i] = log_spacing ? exp(log(lo) + t * (log(hi) - log(lo))) : lo + t * (hi - lo);
    }
    f[0] = lo;
    f[count - 1] = hi;
    *out = f;
    *n = (size_t)count;
    return CLI_EXIT_OK;
  }
  if (log_spacing) {
    cli_errorf("response: --log spaces START:STOP:COUNT; --frequencies %s is a list", spec);
    return CLI_EXIT_USAGE;
  }
  size_t count = 1;
  for (const char *p = spec; *p; p++) {
    count += *p == ',';
  }
  if (count > MAX_FREQUENCIES) {
    cli_errorf("response: --frequencies: at most %d frequencies", MAX_FREQUENCIES);
    return CLI_EXIT_USAGE;
  }
  double *f = malloc(count * sizeof *f);
  if (f == NULL) {
    cli_errorf("response: out of memory");
    return CLI_EXIT_NUMERIC;
  }
  const char *p = spec;
  for (size_t i = 0; i < count; i++) {
    const char *e = strchr(p, ',');
    const size_t len = e ? (size_t)(e - p) : strlen(p);
    if (parse_freq(p, len, &f[i]) != 0) {
      cli_errorf("response: --frequencies %s: item %zu is not a frequency > 0 (Hz)", spec, i + 1);
      free(f);
      return CLI_EXIT_USAGE;
    }
    p = e ? e + 1 : p + len;
  }
  *out = f;
  *n = count;
  return CLI_EXIT_OK;
}

/* ---- outputs ------------------------------------------------------------------ */

typedef struct resp_data {
  const vsc_config *cfg;
  const vsc_response_point *pts;
  size_t n;
  double f0_Hz;
} resp_data;

/* cli_write_fn: one VSC_GROUP_RESPONSE record per row, the diagnostics out. */
static int write_csv(FILE *fp, const void *ctx) {
  const resp_data *d = ctx;
  int bad = cli_csv_header(fp, VSC_GROUP_RESPONSE, VSC_FIELD_EXTRA, 1) != 0 || fputc('\n', fp) == EOF;
  for (size_t i = 0; i < d->n && !bad; i++) {
    bad = cli_csv_record(fp, VSC_GROUP_RESPONSE, &d->pts[i], VSC_FIELD_EXTRA, CLI_CSV_DIGITS_17, 1) != 0 ||
          fputc('\n', fp) == EOF;
  }
  return bad ? -1 : 0;
}

/* One frequency's object: the schema's fields but the diagnostics; when
 * the status is not ok its note, and the largest multipliers ([re, im])
 * when not periodic. */
static int json_point(cJSON *o, const vsc_response_point *p) {
  for (int i = 0; i < vsc_schema_n_fields(VSC_GROUP_RESPONSE); i++) {
    const vsc_field_desc *f = vsc_schema_field(VSC_GROUP_RESPONSE, i);
    if (!(f->flags & VSC_FIELD_EXTRA) && cli_json_add_field(o, f, p) != 0) {
      return -1;
    }
  }
  if (p->status == VSC_RESPONSE_NOT_PERIODIC) {
    cJSON *m = cJSON_AddArrayToObject(o, "multipliers");
    for (int k = 0; m != NULL && k < p->n_multipliers; k++) {
      const double z[2] = {p->multiplier_re[k], p->multiplier_im[k]};
      cJSON *pair = cJSON_CreateDoubleArray(z, 2);
      if (pair == NULL || !cJSON_AddItemToArray(m, pair)) {
        cJSON_Delete(pair);
        return -1;
      }
    }
    if (m == NULL) {
      return -1;
    }
  }
  if (p->status != VSC_RESPONSE_OK) {
    const int note = vsc_schema_find(VSC_GROUP_RESPONSE, "note");
    if (note < 0 || cli_json_add_field(o, vsc_schema_field(VSC_GROUP_RESPONSE, note), p) != 0) {
      return -1;
    }
  }
  return 0;
}

static cJSON *json_response(const resp_data *d) {
  cJSON *root = cJSON_CreateObject();
  cJSON *params = cli_json_parameters(d->cfg);
  if (root == NULL || params == NULL || !cJSON_AddItemToObject(root, "parameters", params)) {
    cJSON_Delete(params);
    cJSON_Delete(root);
    return NULL;
  }
  int ok = cli_json_add_number(root, "natural_frequency", d->f0_Hz) == 0;
  cJSON *arr = cJSON_AddArrayToObject(root, "frequencies");
  ok = ok && arr != NULL;
  for (size_t i = 0; i < d->n && ok; i++) {
    cJSON *o = cJSON_CreateObject();
    ok = o != NULL && cJSON_AddItemToArray(arr, o);
    if (!ok) {
      cJSON_Delete(o);
      break;
    }
    ok = json_point(o, &d->pts[i]) == 0;
  }
  ok = ok && cJSON_AddStringToObject(root, "version", vsc_version()) != NULL;
  if (!ok) {
    cJSON_Delete(root);
    return NULL;
  }
  return root;
}

/* The table: the fields the schema marks VSC_FIELD_TABLE, then the notes. */
static void print_table(FILE *out, const resp_data *d, const char *config) {
  fprintf(out, "viscodea %s: frequency response of %s\n", vsc_version(), config);
  if (isfinite(d->f0_Hz)) {
    fprintf(out, "  natural frequency %.6g Hz (linearised about the offset, dashpots frozen at lambda_p)\n", d->f0_Hz);
  } else if (!isnan(d->cfg->inertia.density_kg_per_m3)) {
    fprintf(out, "  no natural frequency: no stable equilibrium at the offset\n");
  } else {
    fprintf(out, "  no inertia: the quasi-static model at every frequency\n");
  }
  fputs("\n ", out);
  for (int i = 0; i < vsc_schema_n_fields(VSC_GROUP_RESPONSE); i++) {
    const vsc_field_desc *f = vsc_schema_field(VSC_GROUP_RESPONSE, i);
    if (f->flags & VSC_FIELD_TABLE) {
      fprintf(out, " %-13s", f->column);
    }
  }
  fputc('\n', out);
  for (size_t k = 0; k < d->n; k++) {
    fputc(' ', out);
    for (int i = 0; i < vsc_schema_n_fields(VSC_GROUP_RESPONSE); i++) {
      const vsc_field_desc *f = vsc_schema_field(VSC_GROUP_RESPONSE, i);
      if (!(f->flags & VSC_FIELD_TABLE)) {
        continue;
      }
      char buf[32];
      const char *name = f->type == VSC_TYPE_ENUM ? vsc_schema_value_name(f, d->pts[k].status, buf, sizeof buf) : NULL;
      if (name != NULL) {
        fprintf(out, " %-13s", name);
      } else {
        fprintf(out, " %-13.7g", vsc_schema_number(f, &d->pts[k]));
      }
    }
    fputc('\n', out);
  }
  for (size_t i = 0; i < d->n; i++) {
    const vsc_response_point *p = &d->pts[i];
    if (p->note[0] != '\0') {
      fprintf(out, "  %.6g Hz: %s: %s\n", p->frequency_Hz, vsc_response_status_name(p->status), p->note);
    }
  }
}

static int check_outputs(const resp_args *a) {
  const char *inputs[] = {a->config.items[0]};
  const char *outs[] = {a->csv, a->plot};
  const char *names[] = {"-o", "--plot"};
  const int rc = cli_outputs_check(outs, names, 2, inputs, 1);
  if (rc != CLI_EXIT_OK) {
    return rc;
  }
  if (a->json && cli_outputs_stdout(outs, 2)) {
    cli_errorf("response: --json and an output '-' would both write to standard output");
    return CLI_EXIT_USAGE;
  }
  return CLI_EXIT_OK;
}

/* The exit status of the points: 3 when an orbit reaches an instability,
 * 4 when one failed. */
static int points_status(const vsc_response_point *pts, size_t n) {
  int rc = CLI_EXIT_OK;
  for (size_t i = 0; i < n; i++) {
    if (pts[i].status == VSC_RESPONSE_FAILED) {
      return CLI_EXIT_NUMERIC;
    }
    if (pts[i].status == VSC_RESPONSE_INSTABILITY) {
      rc = CLI_EXIT_INSTABILITY;
    }
  }
  return rc;
}

static int write_all(const resp_args *a, const resp_data *d) {
  cli_figure *fig = a->plot ? resp_plot_figure(d->pts, d->n, d->f0_Hz, a->config.items[0], a->sets.items, a->sets.n)
                            : NULL;
  if (a->plot && fig == NULL) {
    cli_errorf("response: out of memory building the plot");
    return CLI_EXIT_NUMERIC;
  }
  cli_plot_file pf = {fig, a->plot};
  cli_output outs[2];
  size_t n_outs = 0;
  if (a->csv) {
    outs[n_outs++] = (cli_output){a->csv, write_csv, d, NULL};
  }
  if (a->plot) {
    outs[n_outs++] = (cli_output){a->plot, cli_plot_write, &pf, NULL};
  }
  cJSON *json = a->json ? json_response(d) : NULL;
  char msg[CLI_MSG_MAX];
  int rc = CLI_EXIT_OK;
  if (a->json && json == NULL) {
    cli_errorf("response: out of memory building the JSON");
    rc = CLI_EXIT_NUMERIC;
  } else if ((rc = cli_write_outputs(outs, n_outs, msg, sizeof msg)) != CLI_EXIT_OK) {
    cli_errorf("%s", msg);
  } else {
    if (json) {
      rc = cli_json_print(stdout, json) == 0 ? CLI_EXIT_OK : CLI_EXIT_NUMERIC;
    } else {
      print_table(stdout, d, a->config.items[0]);
    }
    const int out_rc = cli_finish_stdout();
    rc = rc != CLI_EXIT_OK ? rc : out_rc;
  }
  cJSON_Delete(json);
  cli_figure_free(fig);
  return rc;
}

int cli_cmd_response(int argc, char **argv) {
  resp_args a;
  int rc = parse_args(argc, argv, &a);
  if (cli_parse_done(&cli_spec_response, &rc, a.help, 0)) {
    cli_args_free(&cli_spec_response, &a);
    return rc;
  }
  double *freq = NULL;
  size_t n = 0;
  vsc_config cfg;
  vsc_ini *ini = NULL;
  vsc_response_point *pts = NULL;
  rc = parse_frequencies(a.freq_spec, a.log, &freq, &n);
  if (rc == CLI_EXIT_OK) {
    rc = cli_load_config(a.config.items[0], 0, &a.sets, &a.unsets, CLI_LOAD_VALIDATE, &cfg, &ini);
  }
  if (rc == CLI_EXIT_OK) {
    rc = check_outputs(&a);
  }
  vsc_error err;
  memset(&err, 0, sizeof err);
  double f0 = NAN;
  if (rc == CLI_EXIT_OK) {
    pts = calloc(n, sizeof *pts);
    if (pts == NULL) {
      cli_errorf("response: out of memory");
      rc = CLI_EXIT_NUMERIC;
    }
  }
  if (rc == CLI_EXIT_OK) {
    int status = vsc_response_natural_frequency(&cfg, &f0, &err);
    if (status == VSC_ENOEQUIL) {
      f0 = NAN; /* no equilibrium at the offset: no natural frequency to print */
      status = VSC_OK;
    }
    vsc_response_options o;
    vsc_response_options_default(&o);
    o.jobs = (int)a.jobs;
    o.qs_ratio = a.qs_ratio;
    if (status == VSC_OK) {
      status = vsc_response_run(&cfg, freq, n, &o, pts, &err);
    }
    if (status != VSC_OK) {
      char prefix[160];
      snprintf(prefix, sizeof prefix, "response: %s: ", vsc_status_string(status));
      rc = cli_config_failure(ini, prefix, &err, status);
    }
  }
  if (rc == CLI_EXIT_OK) {
    const resp_data d = {&cfg, pts, n, f0};
    rc = write_all(&a, &d);
    if (rc == CLI_EXIT_OK) {
      rc = points_status(pts, n);
    }
  }
  free(pts);
  free(freq);
  vsc_ini_free(ini);
  cli_args_free(&cli_spec_response, &a);
  return rc;
}
