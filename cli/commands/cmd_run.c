/* viscodea run CONFIG.ini [--set SECTION.KEY=VALUE]... [--json]
 *                         [-o history.csv] [--cycles-csv cycles.csv]
 *                         [--plot FILE.{png,svg,pdf} [--data MEASURED.csv]]
 *                         [--profiles PROFILES.csv]
 *
 * Order of work, so that a failure leaves nothing behind: read and check
 * every input, check the output paths, run, build every output in memory,
 * write the files atomically, and only then print to stdout. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "io/args.h"
#include "io/atomic_file.h"
#include "io/csv_out.h"
#include "io/json_out.h"
#include "io/plausible.h"
#include "io/progress.h"
#include "io/report.h"
#include "plot/figures.h"
#include "plot/plot.h"
#include "plot/run_plot.h"
#include "viscodea/viscodea.h"

CLI_COMMAND(run);

typedef struct run_args {
  cli_list config; /* the positional CONFIG.ini */
  cli_list sets;   /* --set, in order */
  cli_list unsets; /* --unset, in order */
  int json;
  int help;
  const char *history;    /* -o */
  const char *cycles_csv; /* --cycles-csv */
  const char *plot;       /* --plot */
  const char *data;       /* --data: measured points overlaid on the plot */
  const char *profiles;   /* --profiles: radial profiles (shape = circular) */
} run_args;

#define A_(member) offsetof(run_args, member)
static const cli_opt run_opts[] = {
    {"--unset", NULL, CLI_OPT_LIST, "SECTION[.KEY]", A_(unsets), 0, 0,
     "drop a section (or SECTION.KEY) of CONFIG.ini before\n"
     "the --set overrides: --unset branch.beta (the\n"
     "elastomer without its Maxwell branch). Repeatable"},
    {"--set", NULL, CLI_OPT_LIST, "SECTION.KEY=VALUE", A_(sets), 0, 0,
     "override one key of CONFIG.ini, after the file;\n"
     "the last dot separates the key:\n"
     "--set branch.beta.tau=150. Repeatable; a later\n"
     "--set of the same key wins."},
    {"--json", NULL, CLI_OPT_FLAG, NULL, A_(json), 0, 0,
     "print one JSON object instead of the tables (its\n"
     "keys, units and meanings: docs/output.md)"},
    {"--output", "-o", CLI_OPT_TEXT, "FILE", A_(history), 0, 0,
     "write the time history as CSV (time_s,\n"
     "voltage_V, stretch, xi_BRANCH..., areal_strain)"},
    {"--cycles-csv", NULL, CLI_OPT_TEXT, "FILE", A_(cycles_csv), 0, 0,
     "write one CSV row per cycle: every cycle field of\n"
     "docs/output.md, its unit in the column's name\n"
     "(cycle, max_strain, time_of_max_s, residual_strain,\n"
     "the energy per cycle in J/m^3 of reference\n"
     "elastomer: electrical_work_J_per_m3, ...,\n"
     "film_peak_voltage_V, ...)"},
    {"--plot", NULL, CLI_OPT_TEXT, "FILE", A_(plot), 0, 0,
     "draw into FILE (.png, .svg or .pdf) the strain and\n"
     "the voltage against time and the per-cycle maximum\n"
     "strain (with the steady state), titled with the\n"
     "INI and the --set overrides; an instability is\n"
     "marked with its time and voltage"},
    {"--profiles", NULL, CLI_OPT_TEXT, "FILE", A_(profiles), 0, 0,
     "geometry.shape = circular: radial profiles at every\n"
     "cycle's strain maximum (at = peak) and end (at = end),\n"
     "and at the instability that ended the run (at =\n"
     "instability): cycle, at, time_s, voltage_V, R_m\n"
     "(reference radius), r_m, lambda1, lambda2, xi1_NAME,\n"
     "xi2_NAME, s1_Pa, s2_Pa, one row per radial element;\n"
     "with --plot, two more panels show the last cycle's\n"
     "profiles"},
    {"--data", NULL, CLI_OPT_TEXT, "MEASURED.csv", A_(data), 0, 0,
     "overlay measured areal strain on the plot: a CSV\n"
     "with the columns time,areal_strain (a history) or\n"
     "cycle,max_strain (per-cycle maxima); units in the\n"
     "names are converted: time (ms), areal_strain [%]"},
    {"--help", "-h", CLI_OPT_HELP, NULL, A_(help), 0, 0, "show this help"},
};

const cli_spec cli_spec_run = {
    "run",
    "CONFIG.ini [--set SECTION.KEY=VALUE]... [--json]\n"
    "[-o HISTORY.csv] [--cycles-csv CYCLES.csv]\n"
    "[--plot FILE.png|FILE.svg|FILE.pdf [--data MEASURED.csv]]\n"
    "[--profiles PROFILES.csv]",
    "Simulate the actuator described by CONFIG.ini (see examples/*.ini) under\n"
    "its cyclic voltage; print each cycle's maximum and residual areal strain,\n"
    "the periodic steady state and the shift, or the instability that ended\n"
    "the run. SI units throughout.\n",
    run_opts,
    sizeof run_opts / sizeof run_opts[0],
    A_(config),
    1,
    1,
    "no configuration file; usage: viscodea run CONFIG.ini [options], e.g. viscodea run examples/paper-hydrogel.ini",
    "Output files are written only when the run succeeds (or ends at an\n"
    "instability), each to a temporary file renamed over the target.\n"
    "\n"
    "Exit status:\n"
    "  0  success\n"
    "  1  bad usage or configuration (the message names file, line and key)\n"
    "  2  I/O error: cannot read an input (the configuration, a voltage\n"
    "     trace, --data) or write an output\n"
    "  3  the run ended at an electromechanical instability; the report,\n"
    "     the JSON and the output files are still produced\n"
    "  4  numerical failure of the simulation, a spring at its stiffening limit\n"
    "     (the model does not hold there: docs/model.md), or out of memory\n",
    sizeof(run_args),
    NULL,
};
#undef A_

static int parse_args(int argc, char **argv, run_args *a) {
  const int rc = cli_parse(&cli_spec_run, argc, argv, a);
  if (rc != CLI_EXIT_OK || a->help) {
    return rc;
  }
  if (a->data != NULL && a->plot == NULL) {
    cli_errorf("run: --data overlays measured points on a plot: give --plot FILE.png as well");
    return CLI_EXIT_USAGE;
  }
  return CLI_EXIT_OK;
}

static int check_outputs(const run_args *a) {
  char msg[CLI_MSG_MAX];
  const char *inputs[] = {a->config.items[0], a->data};
  const size_t n_inputs = a->data ? 2 : 1;
  const char *outs[] = {a->history, a->cycles_csv, a->plot, a->profiles};
  const char *names[] = {"-o", "--cycles-csv", "--plot", "--profiles"};
  if (a->plot) {
    const int rc = cli_plot_check_format(a->plot, msg, sizeof msg);
    if (rc != CLI_EXIT_OK) {
      cli_errorf("--plot %s", msg);
      return rc;
    }
  }
  const int rc = cli_outputs_check(outs, names, 4, inputs, n_inputs);
  if (rc != CLI_EXIT_OK) {
    return rc;
  }
  if (a->json && cli_outputs_stdout(outs, 4)) {
    cli_errorf("run: --json and an output '-' would both write to standard output");
    return CLI_EXIT_USAGE;
  }
  return CLI_EXIT_OK;
}

/* Everything after a successful vsc_run(): files, then stdout. */
static int emit(const run_args *a, const vsc_config *cfg, const vsc_result *res, const cli_measured *measured) {
  cJSON *json = NULL;
  if (a->json && (json = cli_json_run(cfg, res)) == NULL) {
    cli_errorf("out of memory building the JSON output");
    return CLI_EXIT_NUMERIC;
  }
  cli_figure *fig = NULL;
  const cli_run_plot rp = {a->config.items[0], a->sets.items, a->sets.n, a->data, measured, cfg, res};
  if (a->plot && (fig = cli_run_figure(&rp)) == NULL) {
    cJSON_Delete(json);
    cli_errorf("out of memory building the plot");
    return CLI_EXIT_NUMERIC;
  }
  cli_plot_file pf = {fig, a->plot};
  cli_output outs[4];
  size_t n_outs = 0;
  if (a->history) {
    outs[n_outs++] = (cli_output){a->history, cli_csv_history, res, NULL};
  }
  if (a->cycles_csv) {
    outs[n_outs++] = (cli_output){a->cycles_csv, cli_csv_cycles, res, NULL};
  }
  if (a->plot) {
    outs[n_outs++] = (cli_output){a->plot, cli_plot_write, &pf, NULL};
  }
  if (a->profiles) {
    outs[n_outs++] = (cli_output){a->profiles, cli_csv_profiles, res, NULL};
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
  } else if (!cli_outputs_stdout((const char *const[]){a->history, a->cycles_csv, a->plot, a->profiles}, 4)) {
    cli_report_run(stdout, a->config.items[0], cfg, res); /* unless an output took stdout */
  }
  cJSON_Delete(json);
  cli_figure_free(fig);
  if (rc == CLI_EXIT_OK) {
    rc = cli_finish_stdout();
  }
  return rc;
}

/* vsc_run_callback: the run's progress on a terminal (io/progress.h). */
static int run_progress(const vsc_run_progress *rp, void *user) {
  cli_progress *p = user;
  char detail[96];
  if (rp->phase == VSC_PROGRESS_STEADY) {
    cli_progress_force(p, NAN, "cycles done, solving for the periodic steady state");
    return 0;
  }
  snprintf(detail, sizeof detail, "cycle %d of %d, t = %.4g of %.4g s", rp->cycle, rp->n_cycles, rp->time_s, rp->end_s);
  cli_progress_update(p, rp->end_s > 0.0 ? rp->time_s / rp->end_s : 0.0, detail);
  return 0;
}

int cli_cmd_run(int argc, char **argv) {
  run_args a;
  int rc = parse_args(argc, argv, &a);
  if (cli_parse_done(&cli_spec_run, &rc, a.help, 0)) {
    cli_args_free(&cli_spec_run, &a);
    return rc;
  }
  vsc_config cfg;
  vsc_ini *ini = NULL;
  rc = cli_load_config(a.config.items[0], 0, &a.sets, &a.unsets, CLI_LOAD_VALIDATE | CLI_LOAD_RUN_COST, &cfg, &ini);
  if (rc == CLI_EXIT_OK && a.profiles != NULL && cfg.geometry.shape != VSC_SHAPE_CIRCULAR) {
    cli_errorf("run: --profiles needs geometry.shape = circular (the homogeneous model has no radius); "
               "e.g. --set geometry.shape=circular");
    rc = CLI_EXIT_USAGE;
  }
  if (rc == CLI_EXIT_OK) {
    rc = check_outputs(&a);
  }
  cli_measured measured;
  memset(&measured, 0, sizeof measured);
  if (rc == CLI_EXIT_OK && a.data) {
    rc = cli_measured_load(a.data, &measured);
  }
  vsc_result *res = NULL;
  int status = VSC_OK;
  if (rc == CLI_EXIT_OK) {
    vsc_run_options opt;
    vsc_run_options_default(&opt);
    opt.record_history = a.history != NULL || a.plot != NULL;
    opt.compute_energy = 1; /* the report, the JSON and the cycles CSV show the energy per cycle */
    cli_progress prog;
    cli_progress_start(&prog, "run", 1);
    opt.progress = prog.on ? run_progress : NULL;
    opt.user = &prog;
    vsc_error err;
    memset(&err, 0, sizeof err);
    status = vsc_run(&cfg, &opt, &res, &err);
    cli_progress_end(&prog);
    if (status < 0) {
      /* an error about a key (a voltage trace that cannot be read) points
       * at the line that set it; a numerical failure has none */
      char prefix[160];
      snprintf(prefix, sizeof prefix, "run failed: %s: ", vsc_status_string(status));
      rc = cli_config_failure(ini, prefix, &err, status);
    }
  }
  if (rc == CLI_EXIT_OK) {
    rc = emit(&a, &cfg, res, a.data ? &measured : NULL);
  }
  if (rc == CLI_EXIT_OK) {
    vsc_summary sum;
    vsc_result_summary(res, &sum);
    cli_warn_fields(&cfg, &sum); /* a unit slip runs, with a warning */
  }
  if (rc == CLI_EXIT_OK && status == VSC_INSTABILITY) {
    const vsc_instability *in = vsc_result_instability(res);
    if (in->kind == VSC_INSTAB_WRINKLING) {
      cli_errorf("the run ended when the membrane wrinkled (the %s stress reached zero at r = %.3f mm) at "
                 "t = %.3f s (V = %.1f V, cycle %d)",
                 in->direction == 1 ? "radial" : "hoop", 1e3 * in->radius_m, in->time_s, in->voltage_V, in->cycle);
    } else {
      cli_errorf("the run ended at an electromechanical instability at t = %.3f s (V = %.1f V, cycle %d)", in->time_s,
                 in->voltage_V, in->cycle);
    }
    rc = CLI_EXIT_INSTABILITY;
  }
  vsc_result_free(res);
  cli_measured_free(&measured);
  vsc_ini_free(ini);
  cli_args_free(&cli_spec_run, &a);
  return rc;
}
