/* viscodea response CONFIG.ini --frequencies LIST|START:STOP:COUNT [--log]
 *                             [-o response.csv] [--json] [--plot FILE]
 *                             [-j N] [--set SECTION.KEY=VALUE]...
 *
 * The frequency response by periodic steady states: the library computes
 * it (vsc_response_run); this file reads the arguments and writes the
 * table, the JSON, the CSV and the plot. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "atomic_file.h"
#include "cli.h"
#include "json_out.h"
#include "plot.h"
#include "response_plot.h"
#include "viscodea/viscodea.h"

CLI_COMMAND(response);

#define MAX_FREQUENCIES 100000

typedef struct resp_args {
  const char *config;
  const char **sets;
  int n_sets;
  int help;
  int json;
  int log;
  long jobs;
  const char *freq_spec;
  const char *csv;
  const char *plot;
} resp_args;

void cli_help_response(FILE *out) {
  fputs("usage: viscodea response CONFIG.ini --frequencies LIST|START:STOP:COUNT [--log]\n"
        "                         [-o RESPONSE.csv] [--json] [--plot FILE] [-j N]\n"
        "                         [--set SECTION.KEY=VALUE]...\n"
        "\n"
        "The frequency response of the actuator: at each frequency of its sine\n"
        "(voltage.waveform = sine, V = offset + amplitude sin 2 pi f t, or the peak\n"
        "form), the periodic steady state found directly by shooting on the\n"
        "one-period map (Newton with the monodromy matrix), each frequency from the\n"
        "previous one's orbit; its strain mean, amplitude and extremes, the first\n"
        "two harmonics, the heat and electrical work per cycle and the largest\n"
        "Floquet multiplier. With [inertia] the natural frequency is printed and\n"
        "frequencies below f0/1000 use the quasi-static model, the same there to\n"
        "1e-6 (docs/dynamics.md).\n"
        "\n"
        "Options:\n"
        "  --frequencies SPEC       Hz: a comma-separated list (10,100,1000), or\n"
        "                           START:STOP:COUNT, COUNT points from START to STOP\n"
        "  --log                    space START:STOP:COUNT logarithmically\n"
        "  -o, --output FILE        write one CSV row per frequency (frequency_Hz,\n"
        "                           status, strain_mean, ..., floquet_max)\n"
        "  --json                   print one JSON object instead of the table\n"
        "  --plot FILE              draw the first harmonic's amplitude and phase and\n"
        "                           the heat per cycle against the frequency (log\n"
        "                           axis), f0 dotted (.png, .svg or .pdf)\n"
        "  -j, --jobs N             threads for the monodromy matrices (default 1); the\n"
        "                           results do not depend on N\n"
        "  --set SECTION.KEY=VALUE  override one key of CONFIG.ini\n"
        "  -h, --help               show this help\n"
        "\n"
        "Exit status: 0 every frequency computed (ok or not periodic); 1 bad usage\n"
        "or configuration; 2 I/O error; 3 a frequency's orbit reaches an\n"
        "instability; 4 a frequency failed numerically (outputs are written in both\n"
        "cases).\n",
        out);
}

static int parse_args(int argc, char **argv, resp_args *a) {
  memset(a, 0, sizeof *a);
  a->jobs = 1;
  a->sets = malloc((size_t)argc * sizeof *a->sets);
  if (a->sets == NULL) {
    cli_errorf("response: out of memory");
    return CLI_EXIT_NUMERIC;
  }
  int options_done = 0;
  for (int i = 1; i < argc; i++) {
    const char *arg = argv[i];
    int missing = 0;
    const char *v = NULL;
    if (options_done || arg[0] != '-' || arg[1] == '\0') {
      if (a->config != NULL) {
        cli_errorf("response: one configuration file only, got '%s' and '%s'", a->config, arg);
        return CLI_EXIT_USAGE;
      }
      a->config = arg;
    } else if (strcmp(arg, "--") == 0) {
      options_done = 1;
    } else if (strcmp(arg, "-h") == 0 || strcmp(arg, "--help") == 0) {
      a->help = 1;
    } else if (strcmp(arg, "--json") == 0) {
      a->json = 1;
    } else if (strcmp(arg, "--log") == 0) {
      a->log = 1;
    } else if ((v = cli_option_value(argc, argv, &i, "--set", &missing)) != NULL) {
      a->sets[a->n_sets++] = v;
    } else if (!missing && (v = cli_option_value(argc, argv, &i, "--frequencies", &missing)) != NULL) {
      a->freq_spec = v;
    } else if (!missing && ((v = cli_option_value(argc, argv, &i, "-o", &missing)) != NULL ||
                            (!missing && (v = cli_option_value(argc, argv, &i, "--output", &missing)) != NULL))) {
      a->csv = v;
    } else if (!missing && (v = cli_option_value(argc, argv, &i, "--plot", &missing)) != NULL) {
      a->plot = v;
    } else if (!missing && ((v = cli_option_value(argc, argv, &i, "-j", &missing)) != NULL ||
                            (!missing && (v = cli_option_value(argc, argv, &i, "--jobs", &missing)) != NULL))) {
      char *end = NULL;
      errno = 0;
      a->jobs = strtol(v, &end, 10);
      if (end == v || *end != '\0' || errno != 0 || a->jobs < 1 || a->jobs > 256) {
        cli_errorf("response: --jobs %s: expected a whole number from 1 to 256", v);
        return CLI_EXIT_USAGE;
      }
    } else if (missing) {
      cli_errorf("response: option '%s' needs a value; see 'viscodea response --help'", arg);
      return CLI_EXIT_USAGE;
    } else {
      cli_errorf("response: unknown option '%s'; see 'viscodea response --help'", arg);
      return CLI_EXIT_USAGE;
    }
  }
  if (a->help) {
    return CLI_EXIT_OK;
  }
  if (a->config == NULL) {
    cli_errorf("response: no configuration file; usage: viscodea response CONFIG.ini --frequencies "
               "START:STOP:COUNT --log, e.g. viscodea response examples/loudspeaker-hydrogel.ini "
               "--frequencies 1:1e4:41 --log");
    return CLI_EXIT_USAGE;
  }
  if (a->freq_spec == NULL) {
    cli_errorf("response: --frequencies is required: a list (10,100,1000) or START:STOP:COUNT (Hz)");
    return CLI_EXIT_USAGE;
  }
  if (a->plot) {
    char msg[CLI_MSG_MAX];
    const int rc = cli_plot_check_format(a->plot, msg, sizeof msg);
    if (rc != CLI_EXIT_OK) {
      cli_errorf("response: --plot: %s", msg);
      return rc;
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

/* The fields of a point as (name, value): the JSON keys and, with their
 * unit suffix, the CSV columns. */
#define RESP_FIELDS(X)                                                                                      \
  X("strain_mean", "", strain_mean)                                                                         \
  X("strain_amplitude", "", strain_amplitude)                                                               \
  X("strain_max", "", strain_max)                                                                           \
  X("strain_min", "", strain_min)                                                                           \
  X("h1_amplitude", "", h1_amplitude)                                                                       \
  X("h1_phase_deg", "", h1_phase_deg)                                                                       \
  X("h2_amplitude", "", h2_amplitude)                                                                       \
  X("h2_phase_deg", "", h2_phase_deg)                                                                       \
  X("heat_per_cycle", "_J_per_m3", heat_per_cycle_J_per_m3)                                                 \
  X("electrical_work_per_cycle", "_J_per_m3", electrical_work_per_cycle_J_per_m3)                           \
  X("floquet_max", "", floquet_max)

/* A number that reads back exactly (%.17g), empty when not finite. */
static void csv_number(FILE *fp, double v) {
  if (isfinite(v)) {
    fprintf(fp, ",%.17g", v);
  } else {
    fputs(",", fp);
  }
}

static int write_csv(FILE *fp, const void *ctx) {
  const resp_data *d = ctx;
  fputs("frequency_Hz,status", fp);
#define HEADER_(name, unit, member) fputs("," name unit, fp);
  RESP_FIELDS(HEADER_)
#undef HEADER_
  fputc('\n', fp);
  for (size_t i = 0; i < d->n; i++) {
    const vsc_response_point *p = &d->pts[i];
    fprintf(fp, "%.17g,%s", p->frequency_Hz, vsc_response_status_name(p->status));
#define ROW_(name, unit, member) csv_number(fp, p->member);
    RESP_FIELDS(ROW_)
#undef ROW_
    fputc('\n', fp);
  }
  return ferror(fp) ? -1 : 0;
}

static cJSON *json_response(const resp_data *d) {
  int ok = 1;
  cJSON *root = cJSON_CreateObject();
  cJSON *params = cli_json_parameters(d->cfg);
  if (root == NULL || params == NULL || !cJSON_AddItemToObject(root, "parameters", params)) {
    cJSON_Delete(params);
    cJSON_Delete(root);
    return NULL;
  }
  ok = cli_json_add_number(root, "natural_frequency", d->f0_Hz) == 0;
  cJSON *arr = cJSON_AddArrayToObject(root, "frequencies");
  ok = ok && arr != NULL;
  for (size_t i = 0; i < d->n && ok; i++) {
    const vsc_response_point *p = &d->pts[i];
    cJSON *o = cJSON_CreateObject();
    ok = o != NULL && cJSON_AddItemToArray(arr, o);
    if (!ok) {
      cJSON_Delete(o);
      break;
    }
    ok = cli_json_add_number(o, "frequency", p->frequency_Hz) == 0 &&
         cJSON_AddStringToObject(o, "status", vsc_response_status_name(p->status)) != NULL;
#define JSON_(name, unit, member) ok = ok && cli_json_add_number(o, name, p->member) == 0;
    RESP_FIELDS(JSON_)
#undef JSON_
    if (ok && p->status == VSC_RESPONSE_NOT_PERIODIC) {
      /* the multipliers, largest first: [re, im] */
      cJSON *m = cJSON_AddArrayToObject(o, "multipliers");
      ok = m != NULL;
      for (int k = 0; ok && k < p->n_multipliers; k++) {
        const double z[2] = {p->multiplier_re[k], p->multiplier_im[k]};
        cJSON *pair = cJSON_CreateDoubleArray(z, 2);
        ok = pair != NULL && cJSON_AddItemToArray(m, pair);
      }
    }
    if (ok && p->status != VSC_RESPONSE_OK) {
      ok = cJSON_AddStringToObject(o, "note", p->note) != NULL;
    }
  }
  ok = ok && cJSON_AddStringToObject(root, "version", vsc_version()) != NULL;
  if (!ok) {
    cJSON_Delete(root);
    return NULL;
  }
  return root;
}

static void print_table(FILE *out, const resp_data *d, const char *config) {
  fprintf(out, "viscodea %s: frequency response of %s\n", vsc_version(), config);
  if (isfinite(d->f0_Hz)) {
    fprintf(out, "  natural frequency %.6g Hz (linearised about the offset, dashpots frozen at lambda_p)\n",
            d->f0_Hz);
  } else {
    fprintf(out, "  no inertia: the quasi-static model at every frequency\n");
  }
  fprintf(out, "\n  %-12s %-12s %-11s %-11s %-11s %-9s %-12s %-10s\n", "frequency_Hz", "status", "strain_mean",
          "strain_amp", "h1_amp", "h1_deg", "heat_J/m^3", "floquet");
  for (size_t i = 0; i < d->n; i++) {
    const vsc_response_point *p = &d->pts[i];
    fprintf(out, "  %-12.6g %-12s %-11.6g %-11.6g %-11.6g %-9.3f %-12.6g %-10.8f\n", p->frequency_Hz,
            vsc_response_status_name(p->status), p->strain_mean, p->strain_amplitude, p->h1_amplitude,
            p->h1_phase_deg, p->heat_per_cycle_J_per_m3, p->floquet_max);
  }
  for (size_t i = 0; i < d->n; i++) {
    const vsc_response_point *p = &d->pts[i];
    if (p->status != VSC_RESPONSE_OK) {
      fprintf(out, "  %.6g Hz: %s: %s\n", p->frequency_Hz, vsc_response_status_name(p->status), p->note);
    }
  }
}

static int check_outputs(const resp_args *a) {
  char msg[CLI_MSG_MAX];
  const char *inputs[] = {a->config};
  const char *outs[] = {a->csv, a->plot};
  for (size_t i = 0; i < 2; i++) {
    const int rc = outs[i] ? cli_output_check(outs[i], inputs, 1, msg, sizeof msg) : CLI_EXIT_OK;
    if (rc != CLI_EXIT_OK) {
      cli_errorf("%s", msg);
      return rc;
    }
  }
  if (a->csv && a->plot && cli_same_file(a->csv, a->plot)) {
    cli_errorf("-o and --plot name the same file '%s'", a->csv);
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
  cli_figure *fig = a->plot ? resp_plot_figure(d->pts, d->n, d->f0_Hz, a->config, a->sets, a->n_sets) : NULL;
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
      print_table(stdout, d, a->config);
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
  if (rc != CLI_EXIT_OK || a.help) {
    if (a.help && rc == CLI_EXIT_OK) {
      cli_help_response(stdout);
      rc = cli_finish_stdout();
    }
    free(a.sets);
    return rc;
  }
  double *freq = NULL;
  size_t n = 0;
  vsc_config cfg;
  vsc_ini *ini = NULL;
  vsc_response_point *pts = NULL;
  rc = parse_frequencies(a.freq_spec, a.log, &freq, &n);
  if (rc == CLI_EXIT_OK) {
    rc = cli_load_config(a.config, 0, a.sets, a.n_sets, 1, &cfg, &ini);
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
  free(a.sets);
  return rc;
}
