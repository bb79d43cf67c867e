/* viscodea stability CONFIG.ini [--set SECTION.KEY=VALUE]... [-o curves.csv]
 *                               [--plot FILE.png|.svg|.pdf] [--points N]
 *
 * The quasi-static voltage-stretch curves of the electroded region, with
 * the dashpots frozen at the prestretch (instantaneous) and fully relaxed,
 * and their critical (pull-in) voltages. No time integration. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "io/args.h"
#include "io/atomic_file.h"
#include "io/csv_out.h"
#include "io/json_out.h"
#include "plot/stability_plot.h"
#include "viscodea/viscodea.h"

CLI_COMMAND(stability);

typedef struct stab_args {
  cli_list config;
  cli_list sets;
  cli_list unsets;
  int help;
  int json;
  long points;
  const char *csv;
  const char *plot;
} stab_args;

#define DEFAULT_POINTS 400

static void stab_defaults(void *args) { ((stab_args *)args)->points = DEFAULT_POINTS; }

#define A_(member) offsetof(stab_args, member)
static const cli_opt stab_opts[] = {
    {"--unset", NULL, CLI_OPT_LIST, "SECTION[.KEY]", A_(unsets), 0, 0,
     "drop a section (or SECTION.KEY) of CONFIG.ini before\n"
     "the --set overrides: --unset branch.beta (the\n"
     "elastomer without its Maxwell branch). Repeatable"},
    {"--set", NULL, CLI_OPT_LIST, "SECTION.KEY=VALUE", A_(sets), 0, 0, "override one key of CONFIG.ini"},
    {"--output", "-o", CLI_OPT_TEXT, "FILE", A_(csv), 0, 0,
     "write the curves as CSV: stretch, areal_strain,\n"
     "voltage_instantaneous_V, voltage_relaxed_V\n"
     "(empty where a curve does not exist)"},
    {"--plot", NULL, CLI_OPT_TEXT, "FILE", A_(plot), 0, 0,
     "plot both curves, their critical points and the\n"
     "configured peak voltage (.png, .svg or .pdf); a\n"
     "pull-in far from the stiffening limit gets a panel\n"
     "of its own above the whole range"},
    {"--json", NULL, CLI_OPT_FLAG, NULL, A_(json), 0, 0,
     "print JSON instead of text: \"parameters\" (as run\n"
     "--json), \"peak_voltage\" (V) and \"curves\", one object\n"
     "per limit (docs/output.md, group stability_curve)"},
    {"--points", NULL, CLI_OPT_LONG, "N", A_(points), 2, 10000000L,
     "grid points from lambda_p to the stiffening\n"
     "limit (default 400)"},
    {"--help", "-h", CLI_OPT_HELP, NULL, A_(help), 0, 0, "show this help"},
};

const cli_spec cli_spec_stability = {
    "stability",
    "CONFIG.ini [--set SECTION.KEY=VALUE]...\n"
    "[-o CURVES.csv] [--plot FILE] [--points N] [--json]",
    "Quasi-static voltage-stretch curves of the electroded membrane, from the\n"
    "closed form of the force balance solved for the voltage:\n"
    "  instantaneous  dashpots frozen at the prestretch (xi = lambda_p): a ramp\n"
    "                 fast against every relaxation time;\n"
    "  relaxed        dashpots fully relaxed (xi = lambda): an infinitely slow\n"
    "                 ramp.\n"
    "Prints the critical (pull-in) voltage of each curve, the fold of V(lambda),\n"
    "or states that V rises monotonically up to the strain-stiffening limit.\n"
    "Neither value bounds the voltage at which cyclic creep folds in general:\n"
    "see docs/stability.md.\n",
    stab_opts,
    sizeof stab_opts / sizeof stab_opts[0],
    A_(config),
    1,
    1,
    "no configuration file; usage: viscodea stability CONFIG.ini [options], e.g. viscodea stability "
    "examples/paper-carbon-grease.ini --plot stability.png",
    "Exit status: 0 success; 1 bad usage or configuration; 2 I/O error;\n"
    "4 numerical failure.\n",
    sizeof(stab_args),
    stab_defaults,
};
#undef A_

static int parse_args(int argc, char **argv, stab_args *a) {
  const int rc = cli_parse(&cli_spec_stability, argc, argv, a);
  if (rc != CLI_EXIT_OK || a->help) {
    return rc;
  }
  if (a->plot) {
    char msg[CLI_MSG_MAX];
    const int frc = cli_plot_check_format(a->plot, msg, sizeof msg);
    if (frc != CLI_EXIT_OK) {
      cli_errorf("stability: --plot: %s", msg);
      return frc;
    }
  }
  return CLI_EXIT_OK;
}

/* cli_write_fn: the grid's points, VSC_GROUP_STABILITY_POINT records. */
static int write_csv(FILE *fp, const void *ctx) {
  size_t n = 0;
  const vsc_stability_point *pts = vsc_stability_points(ctx, &n);
  int bad = cli_csv_header(fp, VSC_GROUP_STABILITY_POINT, 0, 1) != 0 || fputc('\n', fp) == EOF;
  for (size_t i = 0; i < n && !bad; i++) {
    bad = cli_csv_record(fp, VSC_GROUP_STABILITY_POINT, &pts[i], 0, CLI_CSV_DIGITS_SHORTEST, 1) != 0 ||
          fputc('\n', fp) == EOF;
  }
  return bad ? -1 : 0;
}

/* --json: the parameters, the configured peak and both curves. */
static int print_json(const vsc_stability *d, const vsc_config *cfg) {
  cJSON *root = cJSON_CreateObject();
  cJSON *params = cli_json_parameters(cfg);
  int ok = root != NULL && params != NULL && cJSON_AddItemToObject(root, "parameters", params);
  if (!ok) {
    cJSON_Delete(params);
  }
  ok = ok && cli_json_add_number(root, "peak_voltage", cfg->voltage.peak_V) == 0;
  cJSON *arr = ok ? cJSON_AddArrayToObject(root, "curves") : NULL;
  ok = arr != NULL;
  for (int m = 0; ok && m < 2; m++) {
    cJSON *o = cJSON_CreateObject();
    ok = o != NULL && cJSON_AddItemToArray(arr, o);
    if (!ok) {
      cJSON_Delete(o);
    }
    ok = ok && cli_json_add_fields(o, VSC_GROUP_STABILITY_CURVE, vsc_stability_curve_of(d, m)) == 0;
  }
  ok = ok && cli_json_print(stdout, root) == 0;
  cJSON_Delete(root);
  return ok ? 0 : -1;
}

/* The critical voltages, one line per curve, and the configured peak. */
static void summary(FILE *f, const vsc_stability *d, const vsc_config *cfg) {
  static const char *const what[2] = {"instantaneous (dashpots frozen at the prestretch)",
                                      "fully relaxed (branch springs unstressed)"};
  const double lp = vsc_stability_prestretch(d);
  for (int m = 0; m < 2; m++) {
    const vsc_stability_curve *c = vsc_stability_curve_of(d, m);
    if (c->exists) {
      fprintf(f, "%s: critical voltage %.6g V at stretch %.6g (areal strain %.4g)\n", what[m], c->critical_voltage_V,
              c->critical_stretch, c->critical_strain);
    } else if (isfinite(c->stretch_limit)) {
      const double strain = (c->stretch_limit / lp) * (c->stretch_limit / lp) - 1.0;
      fprintf(f,
              "%s: no pull-in: V rises monotonically up to the strain-stiffening limit, stretch %.6g "
              "(areal strain %.4g)\n",
              what[m], c->stretch_limit, strain);
    } else {
      fprintf(f, "%s: no pull-in up to stretch %.6g (%g lambda_p; no spring locks)\n", what[m],
              VSC_FOLD_SCAN_RATIO * lp, VSC_FOLD_SCAN_RATIO);
    }
  }
  fprintf(f, "configured peak voltage %.6g V\n", cfg->voltage.peak_V);
}

static int check_outputs(const stab_args *a) {
  const char *inputs[] = {a->config.items[0]};
  const char *outs[] = {a->csv, a->plot};
  const char *names[] = {"-o", "--plot"};
  const int rc = cli_outputs_check(outs, names, 2, inputs, 1);
  if (rc != CLI_EXIT_OK) {
    return rc;
  }
  if (a->json && cli_is_stdout(a->csv)) {
    cli_errorf("stability: --json and -o - would both write to standard output");
    return CLI_EXIT_USAGE;
  }
  return CLI_EXIT_OK;
}

int cli_cmd_stability(int argc, char **argv) {
  stab_args a;
  int rc = parse_args(argc, argv, &a);
  if (cli_parse_done(&cli_spec_stability, &rc, a.help, 0)) {
    cli_args_free(&cli_spec_stability, &a);
    return rc;
  }
  vsc_config cfg;
  vsc_ini *ini = NULL;
  rc = cli_load_config(a.config.items[0], 0, &a.sets, &a.unsets, CLI_LOAD_VALIDATE, &cfg, &ini);
  if (rc == CLI_EXIT_OK) {
    rc = check_outputs(&a);
  }
  vsc_stability *d = NULL;
  if (rc == CLI_EXIT_OK && cfg.geometry.shape == VSC_SHAPE_CIRCULAR) {
    /* the library's message names its C functions; this one the commands */
    vsc_error err;
    vsc_error_set(&err, VSC_EINVAL, "geometry.shape",
                  "stability computes the curves of the homogeneous membrane only (geometry.shape = "
                  "homogeneous); for a circular membrane, 'viscodea run' stops at its pull-in or wrinkling "
                  "and reports where (docs/circular.md)");
    rc = cli_config_failure(ini, NULL, &err, VSC_EINVAL);
  }
  if (rc == CLI_EXIT_OK) {
    vsc_error err;
    memset(&err, 0, sizeof err);
    const int status = vsc_stability_compute(&cfg, (size_t)a.points, &d, &err);
    if (status != VSC_OK) {
      char prefix[160];
      snprintf(prefix, sizeof prefix, "stability: %s: ", vsc_status_string(status));
      rc = cli_config_failure(ini, prefix, &err, status);
    }
  }
  if (rc == CLI_EXIT_OK) {
    cli_figure *fig = a.plot ? stab_plot_figure(d, &cfg, a.config.items[0], a.sets.items, a.sets.n) : NULL;
    cli_plot_file pf = {fig, a.plot};
    cli_output outs[2];
    size_t n_outs = 0;
    if (a.csv) {
      outs[n_outs++] = (cli_output){a.csv, write_csv, d, NULL};
    }
    if (a.plot) {
      outs[n_outs++] = (cli_output){a.plot, cli_plot_write, &pf, NULL};
    }
    char msg[CLI_MSG_MAX];
    if (a.plot && fig == NULL) {
      cli_errorf("stability: out of memory building the plot");
      rc = CLI_EXIT_NUMERIC;
    } else if ((rc = cli_write_outputs(outs, n_outs, msg, sizeof msg)) != CLI_EXIT_OK) {
      cli_errorf("%s", msg);
    } else {
      if (a.json && print_json(d, &cfg) != 0) {
        cli_errorf("stability: out of memory printing the JSON output");
        rc = CLI_EXIT_NUMERIC;
      } else if (!a.json && !cli_is_stdout(a.csv)) { /* -o - took stdout */
        summary(stdout, d, &cfg);
      }
      rc = cli_finish_stdout();
    }
    cli_figure_free(fig);
  }
  vsc_stability_free(d);
  vsc_ini_free(ini);
  cli_args_free(&cli_spec_stability, &a);
  return rc;
}
