/* viscodea paper [-d OUTDIR]: reproduce the seed paper's study.
 *
 * Runs every case of the seed on the embedded defaults
 * (vsc_config_init_seed: the parameters of examples/paper-*.ini), draws
 * its figures (PNG + SVG + the CSV of the plotted data), and writes
 * report.md: the parameters, a table of results per case, each claim of
 * the seed against what the model computes, and "what it would take"
 * studies for the claims the model does not reproduce.
 * The study, the report and the CSVs are the library's (vsc_paper_*); the
 * figures are drawn here (figures.c). */
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "io/args.h"
#include "io/atomic_file.h"
#include "io/json_out.h"
#include "io/progress.h"
#include "paper/paper.h"
#include "plot/plot.h"
#include "viscodea/viscodea.h"

CLI_COMMAND(paper);

/* Processor time of the process, s: on a shared machine the wall time
 * measures the other users as well. */
static double cpu_s(void) { return (double)clock() / CLOCKS_PER_SEC; }

/* ---- the command --------------------------------------------------------------- */

typedef struct paper_args {
  cli_list none; /* no positional argument */
  const char *dir;
  int json;
  int help;
} paper_args;

#define A_(member) offsetof(paper_args, member)
static const cli_opt paper_opts[] = {
    {"--dir", "-d", CLI_OPT_TEXT, "OUTDIR", A_(dir), 0, 0, "output directory"},
    {"--json", NULL, CLI_OPT_FLAG, NULL, A_(json), 0, 0,
     "print the study's numbers as JSON on stdout (docs/paper.md) instead of the timing line"},
    {"--help", "-h", CLI_OPT_HELP, NULL, A_(help), 0, 0, "show this help"},
};

const cli_spec cli_spec_paper = {
    "paper",
    "[-d OUTDIR] [--json]",
    "Reproduce the seed paper's study on its embedded parameters (lambda_p = 3\n"
    "assumed: the seed does not state it) and write into OUTDIR (default\n"
    "./viscodea-paper/, created if missing):\n"
    "  fig2a  areal strain against voltage, cycles 1, 2, 30 (hydrogel, 4 kV, 250 V/s)\n"
    "  fig2b  areal strain against time over 30 cycles (same case)\n"
    "  fig3a  per-cycle maximum strain: hydrogel 4 kV, carbon grease 3.5 and 4 kV\n"
    "  fig3b  per-cycle maximum strain at 250, 500, 1000 V/s, carbon grease, 4 kV\n"
    "  fig3c  the same for hydrogel\n"
    "  fig4   homogeneous against circular (geometry.shape = circular; electrode\n"
    "         10 mm, ring 30 mm assumed), carbon grease and hydrogel, 4 kV\n"
    "  fig5   carbon grease, 4 kV: the 30-cycle shift against the ramp rate,\n"
    "         measured, the seed's model, a published multi-branch VHB model\n"
    "         (examples/vhb4910-wang2016.ini), the seed's with a slow branch\n"
    "each as .png, .svg and .csv (the plotted data), and report.md: the\n"
    "parameters, a table per case, every claim of the seed against the model,\n"
    "and what the model would need where it disagrees.\n",
    paper_opts,
    sizeof paper_opts / sizeof paper_opts[0],
    A_(none),
    0,
    0,
    NULL,
    "--json prints the study's numbers: each case's `run --json`, the\n"
    "bisections and the grids' sweep rows (docs/paper.md).\n"
    "Progress goes to stderr when it is a terminal. Files are replaced\n"
    "atomically, all of them or none.\n"
    "\n"
    "Exit status:\n"
    "  0  success\n"
    "  1  bad usage\n"
    "  2  I/O error: cannot create OUTDIR or write a file\n"
    "  4  numerical failure of a simulation\n",
    sizeof(paper_args),
    NULL,
};
#undef A_

/* mkdir -p. 0, or -1 with errno. */
static int make_dirs(const char *path) {
  char buf[4096];
  const size_t len = strlen(path);
  if (len == 0 || len >= sizeof buf) {
    errno = ENAMETOOLONG;
    return -1;
  }
  memcpy(buf, path, len + 1);
  for (size_t i = 1; i <= len; i++) {
    if (buf[i] == '/' || buf[i] == '\0') {
      const char saved = buf[i];
      buf[i] = '\0';
      if (mkdir(buf, 0777) != 0 && errno != EEXIST) {
        return -1;
      }
      buf[i] = saved;
    }
  }
  struct stat st;
  if (stat(path, &st) != 0) {
    return -1;
  }
  if (!S_ISDIR(st.st_mode)) {
    errno = ENOTDIR;
    return -1;
  }
  return 0;
}

#define PAPER_MAX_FIGURES 16 /* vsc_paper_n_figures(), at most */
#define N_OUTPUTS (3 * PAPER_MAX_FIGURES + 1)

/* A text the library made (the report, a CSV): a cli_write_fn. */
static int write_text(FILE *fp, const void *ctx) {
  fputs(ctx, fp);
  return ferror(fp) ? -1 : 0;
}

/* The texts of the outputs: report.md and each figure's CSV. */
typedef struct paper_texts {
  char *report;
  char *csv[PAPER_MAX_FIGURES];
} paper_texts;

static int write_all(const vsc_paper *p, const char *dir, char *msg, size_t n) {
  const int n_fig = vsc_paper_n_figures();
  cli_figure *figs[PAPER_MAX_FIGURES] = {NULL};
  paper_texts tx = {0};
  char paths[N_OUTPUTS][4096];
  cli_plot_file pfs[2 * PAPER_MAX_FIGURES];
  cli_output outs[N_OUTPUTS];
  int n_outs = 0;
  if (n_fig > PAPER_MAX_FIGURES) {
    cli_msgf(msg, n, "paper: the library has %d figures, more than this command's %d", n_fig, PAPER_MAX_FIGURES);
    return CLI_EXIT_NUMERIC;
  }
  int rc = CLI_EXIT_OK;
  vsc_error err;
  memset(&err, 0, sizeof err);
  for (int i = 0; i < n_fig && rc == CLI_EXIT_OK; i++) {
    const char *name = vsc_paper_figure_info(i)->name;
    if ((figs[i] = paper_build_figure(p, i)) == NULL) {
      cli_msgf(msg, n, "paper: out of memory building %s", name);
      rc = CLI_EXIT_NUMERIC;
      break;
    }
    const char *exts[2] = {"png", "svg"};
    for (int e = 0; e < 2; e++) {
      cli_msgf(paths[n_outs], sizeof paths[n_outs], "%s/%s.%s", dir, name, exts[e]);
      pfs[2 * i + e] = (cli_plot_file){figs[i], paths[n_outs]};
      if ((rc = cli_plot_check_format(paths[n_outs], msg, n)) != CLI_EXIT_OK) {
        break;
      }
      outs[n_outs] = (cli_output){paths[n_outs], cli_plot_write, &pfs[2 * i + e], NULL};
      n_outs++;
    }
    if (rc == CLI_EXIT_OK && vsc_paper_figure_csv(p, i, &tx.csv[i], &err) != VSC_OK) {
      cli_msgf(msg, n, "%s", err.message);
      rc = CLI_EXIT_NUMERIC;
    }
    if (rc == CLI_EXIT_OK) {
      cli_msgf(paths[n_outs], sizeof paths[n_outs], "%s/%s.csv", dir, name);
      outs[n_outs] = (cli_output){paths[n_outs], write_text, tx.csv[i], NULL};
      n_outs++;
    }
  }
  if (rc == CLI_EXIT_OK && vsc_paper_report(p, &tx.report, &err) != VSC_OK) {
    cli_msgf(msg, n, "%s", err.message);
    rc = CLI_EXIT_NUMERIC;
  }
  if (rc == CLI_EXIT_OK) {
    cli_msgf(paths[n_outs], sizeof paths[n_outs], "%s/report.md", dir);
    outs[n_outs] = (cli_output){paths[n_outs], write_text, tx.report, NULL};
    n_outs++;
    for (int i = 0; i < n_outs && rc == CLI_EXIT_OK; i++) {
      rc = cli_output_check(outs[i].path, NULL, 0, msg, n);
    }
  }
  if (rc == CLI_EXIT_OK) {
    rc = cli_write_outputs(outs, (size_t)n_outs, msg, n);
  }
  for (int i = 0; i < PAPER_MAX_FIGURES; i++) {
    cli_figure_free(figs[i]);
    vsc_free(tx.csv[i]);
  }
  vsc_free(tx.report);
  return rc;
}

/* ---- --json ------------------------------------------------------------------ */

/* The sweep row's fields a grid computes (no energy, no stability: those
 * would be null in every row). */
static int add_grid_row(cJSON *o, const vsc_sweep_row *row) {
  for (int i = 0; i < vsc_schema_n_fields(VSC_GROUP_SWEEP); i++) {
    const vsc_field_desc *f = vsc_schema_field(VSC_GROUP_SWEEP, i);
    if (!(f->flags & (VSC_FIELD_ENERGY | VSC_FIELD_STABILITY)) && cli_json_add_field(o, f, row) != 0) {
      return -1;
    }
  }
  return 0;
}

static int add_grids(cJSON *root, const vsc_paper *p) {
  cJSON *arr = cJSON_AddArrayToObject(root, "grids");
  int ok = arr != NULL;
  for (int g = 0; ok && g < vsc_paper_n_grids(); g++) {
    const vsc_paper_grid *gr = vsc_paper_grid_info(g);
    cJSON *o = cJSON_CreateObject();
    ok = o != NULL && cJSON_AddItemToArray(arr, o) && cJSON_AddStringToObject(o, "name", gr->name) &&
         cJSON_AddStringToObject(o, "what", gr->what);
    cJSON *axes = ok ? cJSON_AddArrayToObject(o, "axes") : NULL;
    ok = ok && axes != NULL;
    for (int a = 0; ok && a < gr->n_axes; a++) {
      cJSON *ax = cJSON_CreateObject();
      cJSON *vals = cJSON_CreateArray();
      ok = ax != NULL && vals != NULL && cJSON_AddItemToArray(axes, ax) &&
           cJSON_AddStringToObject(ax, "key", gr->keys[a]) && cJSON_AddItemToObject(ax, "values", vals);
      for (int i = 0; ok && i < gr->counts[a]; i++) {
        cJSON *v = cli_json_create_number(gr->values[a][i]);
        ok = v != NULL && cJSON_AddItemToArray(vals, v);
      }
    }
    long n = 0;
    const vsc_sweep_row *rows = vsc_paper_grid_rows(p, g, &n);
    cJSON *ra = ok ? cJSON_AddArrayToObject(o, "rows") : NULL;
    ok = ok && ra != NULL;
    for (long k = 0; ok && k < n; k++) {
      cJSON *r = cJSON_CreateObject();
      ok = r != NULL && cJSON_AddItemToArray(ra, r) && add_grid_row(r, &rows[k]) == 0;
    }
  }
  return ok ? 0 : -1;
}

/* The `viscodea paper --json` object (docs/paper.md): "version", "cases"
 * ({"id", "electrode", "peak", "ramp", "circular", "result": the case's
 * `run --json`}), "bisections" (VSC_GROUP_PAPER_BISECTION records),
 * "grids" ({"name", "what", "axes": [{"key", "values"}], "rows": sweep
 * rows}), "runs". NULL when out of memory. */
static cJSON *paper_json(const vsc_paper *p) {
  cJSON *root = cJSON_CreateObject();
  int ok = root != NULL && cJSON_AddStringToObject(root, "version", vsc_version()) != NULL;
  cJSON *cases = ok ? cJSON_AddArrayToObject(root, "cases") : NULL;
  ok = ok && cases != NULL;
  for (int i = 0; ok && i < vsc_paper_n_cases(); i++) {
    const vsc_paper_case *c = vsc_paper_case_info(i);
    cJSON *o = cJSON_CreateObject();
    cJSON *res = cli_json_run(vsc_paper_case_config(p, i), vsc_paper_case_result(p, i));
    ok = o != NULL && res != NULL && cJSON_AddItemToArray(cases, o) && cJSON_AddStringToObject(o, "id", c->id) &&
         cJSON_AddStringToObject(o, "electrode", c->electrode) && cli_json_add_number(o, "peak", c->peak_V) == 0 &&
         cli_json_add_number(o, "ramp", c->ramp_V_per_s) == 0 && cJSON_AddBoolToObject(o, "circular", c->circular) &&
         cJSON_AddItemToObject(o, "result", res);
    if (!ok) {
      cJSON_Delete(res);
    }
  }
  const vsc_group_desc *bd = vsc_schema_group(VSC_GROUP_PAPER_BISECTION);
  cJSON *bis = ok ? cJSON_AddArrayToObject(root, bd->key) : NULL;
  ok = ok && bis != NULL;
  for (int i = 0; ok && i < vsc_paper_n_bisections(); i++) {
    cJSON *o = cJSON_CreateObject();
    ok = o != NULL && cJSON_AddItemToArray(bis, o) &&
         cli_json_add_fields(o, VSC_GROUP_PAPER_BISECTION, vsc_paper_bisection_of(p, i)) == 0;
  }
  ok = ok && add_grids(root, p) == 0 && cJSON_AddNumberToObject(root, "runs", vsc_paper_n_runs(p)) != NULL;
  if (!ok) {
    cJSON_Delete(root);
    return NULL;
  }
  return root;
}

/* The progress of the study: a line on stderr when it is a terminal, and
 * the time the cases end (the first study step starts). */
typedef struct paper_progress {
  int show;
  int total;
  double studies_t0, studies_c0; /* wall and processor time as the studies start; NaN before */
} paper_progress;

static void show_step(const paper_progress *pp, int k, const char *what) {
  if (pp->show) {
    fprintf(stderr, "\rviscodea paper: case %d of %d: %-48.48s", k, pp->total, what);
    fflush(stderr);
  }
}

static int on_step(int done, int total, const char *what, void *user) {
  paper_progress *pp = user;
  pp->total = total + 1; /* and the figures and report */
  if (done == vsc_paper_n_cases()) {
    pp->studies_t0 = cli_now_s();
    pp->studies_c0 = cpu_s();
  }
  show_step(pp, done + 1, what);
  return 0;
}

int cli_cmd_paper(int argc, char **argv) {
  paper_args a;
  int rc = cli_parse(&cli_spec_paper, argc, argv, &a);
  cli_args_free(&cli_spec_paper, &a);
  if (cli_parse_done(&cli_spec_paper, &rc, a.help, 0)) {
    return rc;
  }
  const char *dir = a.dir ? a.dir : "viscodea-paper";
  if (dir[0] == '\0') {
    cli_errorf("paper: the output directory is empty");
    return CLI_EXIT_USAGE;
  }
  /* "out/" and "out" name the same directory; paths are built as DIR/NAME */
  char dirbuf[4096];
  size_t dlen = strlen(dir);
  if (dlen >= sizeof dirbuf) {
    cli_errorf("paper: output directory name too long");
    return CLI_EXIT_USAGE;
  }
  memcpy(dirbuf, dir, dlen + 1);
  while (dlen > 1 && dirbuf[dlen - 1] == '/') {
    dirbuf[--dlen] = '\0';
  }
  dir = dirbuf;
  paper_progress pp = {isatty(STDERR_FILENO), vsc_paper_n_cases() + 6, NAN, NAN};
  char msg[CLI_MSG_MAX];
  vsc_paper *p = NULL;
  double cases_s = 0, cases_cpu_s = 0, studies_s = 0, studies_cpu_s = 0, plot_s = 0, plot_cpu_s = 0;
  if (make_dirs(dir) != 0) {
    cli_msgf(msg, sizeof msg, "paper: cannot create the output directory '%s': %s", dir, strerror(errno));
    rc = CLI_EXIT_IO;
  }
  if (rc == CLI_EXIT_OK) {
    vsc_paper_options opt;
    vsc_paper_options_default(&opt);
    opt.progress = on_step;
    opt.user = &pp;
    vsc_error err;
    memset(&err, 0, sizeof err);
    const double t0 = cli_now_s(), c0 = cpu_s();
    const int status = vsc_paper_run(&opt, &p, &err);
    const double t1 = cli_now_s(), c1 = cpu_s();
    if (status != VSC_OK) {
      cli_msgf(msg, sizeof msg, "%s", err.message);
      rc = CLI_EXIT_NUMERIC; /* a case failed, or out of memory */
    } else {
      cases_s = pp.studies_t0 - t0;
      cases_cpu_s = pp.studies_c0 - c0;
      studies_s = t1 - pp.studies_t0;
      studies_cpu_s = c1 - pp.studies_c0;
    }
  }
  if (rc == CLI_EXIT_OK) {
    show_step(&pp, pp.total, "figures and report");
    const double t1 = cli_now_s(), c1 = cpu_s();
    rc = write_all(p, dir, msg, sizeof msg);
    plot_s = cli_now_s() - t1;
    plot_cpu_s = cpu_s() - c1;
  }
  if (pp.show) {
    fprintf(stderr, "\r%-100s\r", "");
    fflush(stderr);
  }
  if (rc != CLI_EXIT_OK) {
    cli_errorf("%s", msg);
  } else if (a.json) {
    cJSON *json = paper_json(p);
    rc = json != NULL && cli_json_print(stdout, json) == 0 ? cli_finish_stdout() : CLI_EXIT_NUMERIC;
    if (json == NULL) {
      cli_errorf("paper: out of memory writing the JSON");
    }
    cJSON_Delete(json);
  } else {
    const int n_cases = vsc_paper_n_cases();
    printf("viscodea paper: %d cases (x2: without and with history) in %.3f s (CPU %.3f s), %d what-it-would-take "
           "runs in %.3f s (CPU %.3f s), %d figures (PNG, SVG, CSV) and report.md in %.3f s (CPU %.3f s); see "
           "%s/report.md\n",
           n_cases, cases_s, cases_cpu_s, vsc_paper_n_runs(p) - 2 * n_cases, studies_s, studies_cpu_s,
           vsc_paper_n_figures(), plot_s, plot_cpu_s, dir);
    rc = cli_finish_stdout();
  }
  vsc_paper_free(p);
  return rc;
}
