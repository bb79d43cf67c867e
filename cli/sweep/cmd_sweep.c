/* viscodea sweep CONFIG.ini --vary KEY=VALUES [--vary ...] [--set K=V]...
 *                           [-j THREADS] [-o sweep.csv]
 *
 * The Cartesian product of the --vary values, one CSV row per case: the
 * library's sweep (vsc_sweep_*) runs the cases on THREADS threads; in an
 * MPI build, under mpirun, the cases
 * are dealt out to the ranks (case i to rank i mod N) and rank 0 gathers
 * the rows and writes the file. Every case writes only its own row and
 * the CSV is formatted from the rows in case order, so the output is the
 * same, bit for bit, for any number of threads or ranks. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#ifdef VISCODEA_HAVE_MPI
#include <mpi.h>
#endif

#include "cli.h"
#include "io/args.h"
#include "io/atomic_file.h"
#include "io/progress.h"
#include "plot/plot.h"
#include "plot/sweep_plot.h"
#include "sweep/sweep_csv.h"
#include "viscodea/viscodea.h"

CLI_COMMAND(sweep);

typedef struct sweep_args {
  cli_list config;
  cli_list sets;
  cli_list unsets;
  cli_list varies;
  long threads;  /* 0: default */
  long chunk;    /* --chunk; 0: default */
  int energy;    /* --energy */
  int stability; /* --stability */
  int help;
  const char *output;
  const char *plot;   /* --plot */
  const char *plot_y; /* --plot-y: the column */
  const char *plot_x; /* --plot-x: the key on the x axis */
} sweep_args;

#define A_(member) offsetof(sweep_args, member)
static const cli_opt sweep_opts[] = {
    {"--vary", NULL, CLI_OPT_LIST, "KEY=v1,v2,...", A_(varies), 0, 0,
     "the values of one key (numbers or names, e.g.\n"
     "electrode.model=gent,neo-hookean), or\n"
     "KEY=start:stop:count: count numbers evenly spaced\n"
     "from start to stop (both included). Repeatable:\n"
     "the last --vary varies fastest."},
    {"--unset", NULL, CLI_OPT_LIST, "SECTION[.KEY]", A_(unsets), 0, 0,
     "drop a section (or SECTION.KEY) of CONFIG.ini before\n"
     "the --set overrides: --unset branch.beta (the\n"
     "elastomer without its Maxwell branch). Repeatable"},
    {"--set", NULL, CLI_OPT_LIST, "SECTION.KEY=VALUE", A_(sets), 0, 0, "override one key of CONFIG.ini for every case"},
    {"--threads", "-j", CLI_OPT_LONG, "N", A_(threads), 1, CLI_MAX_THREADS,
     "run N cases at a time (default: OMP_NUM_THREADS,\n"
     "else the number of cores; 1 per MPI rank under\n"
     "mpirun). The output does not depend on N."},
    {"--output", "-o", CLI_OPT_TEXT, "FILE", A_(output), 0, 0, "write the CSV to FILE (default: standard output)"},
    {"--stability", NULL, CLI_OPT_FLAG, NULL, A_(stability), 0, 0,
     "add each case's quasi-static critical (pull-in)\n"
     "voltages and strains, as 'viscodea stability' gives\n"
     "them: instantaneous_critical_voltage_V,\n"
     "instantaneous_critical_strain,\n"
     "relaxed_critical_voltage_V, relaxed_critical_strain\n"
     "(empty without a pull-in; homogeneous membrane only)"},
    {"--energy", NULL, CLI_OPT_FLAG, NULL, A_(energy), 0, 0,
     "account energy as 'viscodea run' does (about 1.75x\n"
     "the cost) and add the last cycle's energies, J/m^3:\n"
     "last_electrical_work_J_per_m3, last_dissipation_J_per_m3,\n"
     "last_mechanical_work_J_per_m3,\n"
     "last_stored_energy_change_J_per_m3,\n"
     "last_resistor_heat_J_per_m3 (before error). Without\n"
     "it a row's numbers equal 'viscodea run --json' to\n"
     "the solver's accuracy, with it to the last bit."},
    {"--plot", NULL, CLI_OPT_TEXT, "FILE", A_(plot), 0, 0,
     "draw a result column against the varied key(s)\n"
     "into FILE (.png, .svg or .pdf): a line per value\n"
     "of a second varied key, or a heat map when both\n"
     "have more than 8 values; cases that ended at an\n"
     "instability (x) or failed are marked, not dropped.\n"
     "At most two keys with several values, 10^6 cases"},
    {"--plot-y", NULL, CLI_OPT_TEXT, "COLUMN", A_(plot_y), 0, 0,
     "the column to draw (default steady_max_strain):\n"
     "any numeric column of the CSV"},
    {"--plot-x", NULL, CLI_OPT_TEXT, "KEY", A_(plot_x), 0, 0,
     "the varied key on the x axis (default: the first\n"
     "--vary, a numeric one before one of names)"},
    {"--chunk", NULL, CLI_OPT_LONG, "N", A_(chunk), 1, 100000000L,
     "run and write the cases N at a time (default\n"
     "16384, rounded up to a multiple of the MPI ranks):\n"
     "memory is about 0.8 kB per case of a chunk"},
    {"--help", "-h", CLI_OPT_HELP, NULL, A_(help), 0, 0, "show this help"},
};

const cli_spec cli_spec_sweep = {
    "sweep",
    "CONFIG.ini --vary KEY=VALUES [--vary KEY=VALUES]...\n"
    "[--set SECTION.KEY=VALUE]... [-j THREADS] [--energy] [--stability]\n"
    "[--chunk N] [-o SWEEP.csv]\n"
    "[--plot FILE [--plot-y COLUMN] [--plot-x KEY]]",
    "Run every combination (the Cartesian product) of the --vary values on the\n"
    "configuration CONFIG.ini and write one CSV row per case: the case number,\n"
    "the varied values, status (ok / instability / error), first_max_strain,\n"
    "last_max_strain, steady_max_strain, steady_residual_strain, shift,\n"
    "instability_time_s, instability_voltage_V, instability_cycle, error\n"
    "(docs/output.md). Numbers read back exactly; an empty field is a value\n"
    "that does not exist (no limit cycle after an instability, no\n"
    "instability...).\n",
    sweep_opts,
    sizeof sweep_opts / sizeof sweep_opts[0],
    A_(config),
    1,
    1,
    "no configuration file; usage: viscodea sweep CONFIG.ini --vary KEY=VALUES..., e.g. viscodea sweep "
    "examples/paper-hydrogel.ini --vary voltage.ramp=250,500,1000",
    "A case that cannot run (e.g. a prestretch below 1) is a row with status\n"
    "'error' and the reason; the sweep goes on. Progress and an ETA are shown\n"
    "on standard error when it is a terminal. In an MPI build,\n"
    "  mpirun -n 4 viscodea sweep ...\n"
    "splits the cases over 4 processes and writes the same CSV.\n"
    "\n"
    "Exit status: 0 the sweep finished (whatever its cases' outcomes);\n"
    "1 bad usage or configuration; 2 I/O error; 4 out of memory.\n",
    sizeof(sweep_args),
    NULL,
};
#undef A_

static int parse_args(int argc, char **argv, sweep_args *a) {
  const int rc = cli_parse(&cli_spec_sweep, argc, argv, a);
  if (rc != CLI_EXIT_OK || a->help) {
    return rc;
  }
  if (a->varies.n == 0) {
    cli_errorf("sweep: nothing to vary: give at least one --vary KEY=v1,v2,... or --vary KEY=start:stop:count");
    return CLI_EXIT_USAGE;
  }
  if ((a->plot_y != NULL || a->plot_x != NULL) && a->plot == NULL) {
    cli_errorf("sweep: --plot-y and --plot-x choose what --plot draws: give --plot FILE.png as well");
    return CLI_EXIT_USAGE;
  }
  if (a->plot != NULL) {
    char msg[CLI_MSG_MAX];
    const int frc = cli_plot_check_format(a->plot, msg, sizeof msg);
    if (frc != CLI_EXIT_OK) {
      cli_errorf("sweep: --plot %s", msg);
      return frc;
    }
  }
  return CLI_EXIT_OK;
}

/* Reads the file, applies --set and --vary, and checks the first case: a
 * missing key, or a bad value of a key that is not varied, would fail
 * every case, so it is a configuration error now; a bad value of a varied
 * key fails only the cases that have it. */
static int load(const sweep_args *a, vsc_ini **ini, vsc_sweep **sw) {
  vsc_config base;
  int rc = cli_load_config(a->config.items[0], 0, &a->sets, &a->unsets, CLI_LOAD_RUN_COST, &base, ini);
  if (rc != CLI_EXIT_OK) {
    return rc;
  }
  vsc_error err;
  memset(&err, 0, sizeof err);
  if (vsc_sweep_new(&base, sw, &err) != VSC_OK) {
    cli_errorf("sweep: %s", err.message);
    return CLI_EXIT_NUMERIC;
  }
  for (int i = 0; i < a->varies.n; i++) {
    const int st = vsc_sweep_add(*sw, a->varies.items[i], &err);
    if (st != VSC_OK) {
      cli_errorf("sweep: --vary %s", err.message);
      return st == VSC_ENOMEM ? CLI_EXIT_NUMERIC : CLI_EXIT_USAGE;
    }
  }
  vsc_config first;
  if (vsc_sweep_case_config(*sw, 0, &first, &err) == VSC_OK && vsc_config_validate(&first, &err) == VSC_OK) {
    return CLI_EXIT_OK;
  }
  for (int k = 0; k < vsc_sweep_n_axes(*sw); k++) {
    if (err.status != VSC_EMISSING && strcmp(err.key, vsc_sweep_axis_key(*sw, k)) == 0) {
      return CLI_EXIT_OK;
    }
  }
  return cli_config_failure(*ini, NULL, &err, err.status);
}

/* ---- progress on stderr -------------------------------------------------- */

typedef struct progress {
  int on;           /* stderr is a terminal (and this is rank 0) */
  double start_s;   /* monotonic clock at the start */
  double last_s;    /* last line printed */
  long done_before; /* this rank's cases finished in earlier chunks */
  long mine;        /* this rank's cases in all */
  long total;       /* all cases: shown counts are this rank's scaled to it */
} progress;

/* vsc_sweep_callback: done and total count the current chunk. */
static int show_progress(long done_in_chunk, long chunk_total, void *ctx) {
  progress *p = ctx;
  (void)chunk_total;
  const long done = p->done_before + done_in_chunk;
  const double t = cli_now_s();
  if (!p->on || (done < p->mine && t - p->last_s < 0.25)) {
    return 0;
  }
  p->last_s = t;
  const double elapsed = t - p->start_s;
  const double eta = done > 0 ? elapsed * (double)(p->mine - done) / (double)done : NAN;
  const double frac = (double)done / (double)p->mine;
  fprintf(stderr, "\rsweep: %ld/%ld cases (%3.0f%%), %.1f s elapsed, ETA %.1f s   ",
          (long)(frac * (double)p->total + 0.5), p->total, 100.0 * frac, elapsed, isfinite(eta) ? eta : 0.0);
  if (done == p->mine) {
    fputc('\n', stderr);
  }
  return 0;
}

/* ---- distribution over MPI ranks ----------------------------------------- */

#ifdef VISCODEA_HAVE_MPI
/* One chunk of n cases, case k of it on rank k mod size: rank 0 collects
 * every rank's rows into all (in case order), through recv (room for one
 * rank's share). Rows travel as bytes: every rank runs the same
 * executable. A chunk's share is far below INT_MAX bytes. */
static int gather_rows(vsc_sweep_row *all, const vsc_sweep_row *mine, vsc_sweep_row *recv, long n, int rank, int size) {
  if (rank != 0) {
    const long count = n > rank ? (n - rank + size - 1) / size : 0;
    return MPI_Send(mine, (int)(count * (long)sizeof *mine), MPI_BYTE, 0, 1, MPI_COMM_WORLD) == MPI_SUCCESS ? 0 : -1;
  }
  const long count0 = (n + size - 1) / size;
  for (long k = 0; k < count0; k++) {
    all[k * size] = mine[k];
  }
  for (int q = 1; q < size; q++) {
    const long count = n > q ? (n - q + size - 1) / size : 0;
    if (MPI_Recv(recv, (int)(count * (long)sizeof *recv), MPI_BYTE, q, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE) !=
        MPI_SUCCESS) {
      return -1;
    }
    for (long k = 0; k < count; k++) {
      all[q + k * size] = recv[k];
    }
  }
  return 0;
}
#endif

/* ---- the sweep, chunk by chunk ------------------------------------------- */

/* The cases run in chunks of CHUNK_CASES (rounded to a multiple of the
 * number of ranks, at least MIN_CASES_PER_RANK per rank), and each chunk's
 * rows are written before the next chunk starts: memory stays bounded
 * (about 0.6 kB a row, 10 MB a chunk) whatever the number of cases, and the
 * file is still formatted in case order from finished rows only. The cost
 * is a wait at the end of each chunk for its slowest case: one case in
 * thousands. */
#define CHUNK_CASES 16384L
#define MIN_CASES_PER_RANK 64L

typedef struct sweep_job {
  const vsc_sweep *sweep;
  int extras; /* the optional columns: VSC_FIELD_ENERGY, VSC_FIELD_STABILITY */
  int rank, size, threads;
  long chunk;          /* cases per chunk, a multiple of size */
  vsc_sweep_row *rows; /* this rank's rows of one chunk */
  vsc_sweep_row *recv; /* rank 0 with several ranks: another rank's rows */
  vsc_sweep_row *all;  /* rank 0 with several ranks: one chunk's rows in case order */
  progress prog;
  sweep_plot *plot;         /* rank 0 with --plot: collects each case's value; NULL otherwise */
  long n_ok, n_inst, n_err; /* rank 0 */
  int ran;                  /* run_chunks was called */
  int comm_failed;          /* an MPI call failed */
} sweep_job;

/* Runs every chunk; rank 0 writes the header and each chunk's rows to fp
 * (NULL: do not write). Keeps going after a write error, so that every
 * rank takes part in every chunk; returns -1 after one. */
static int run_chunks(sweep_job *j, FILE *fp) {
  j->ran = 1;
  int bad = 0;
  if (fp && sweep_csv_header(fp, j->sweep, j->extras) != 0) {
    bad = 1;
  }
  const long n = vsc_sweep_n_cases(j->sweep);
  vsc_sweep_options opt;
  vsc_sweep_options_default(&opt);
  opt.jobs = j->threads;
  opt.compute_energy = (j->extras & VSC_FIELD_ENERGY) != 0;
  opt.compute_stability = (j->extras & VSC_FIELD_STABILITY) != 0;
  opt.progress = show_progress;
  opt.user = &j->prog;
  for (long c0 = 0; c0 < n; c0 += j->chunk) {
    const long len = (n - c0 < j->chunk) ? n - c0 : j->chunk;
    const long mine = len > j->rank ? (len - j->rank + j->size - 1) / j->size : 0;
    if (mine > 0 && vsc_sweep_run(j->sweep, &opt, c0 + j->rank, j->size, mine, j->rows, NULL) == VSC_ENOMEM) {
      bad = 1;
    }
    j->prog.done_before += mine;
    const vsc_sweep_row *rows = j->rows;
#ifdef VISCODEA_HAVE_MPI
    if (j->size > 1) {
      if (gather_rows(j->all, j->rows, j->recv, len, j->rank, j->size) != 0) {
        j->comm_failed = 1;
      }
      rows = j->all;
    }
#endif
    if (j->rank != 0) {
      continue;
    }
    for (long k = 0; k < len; k++) {
      const int st = rows[k].status;
      j->n_ok += st == VSC_OK;
      j->n_inst += st == VSC_INSTABILITY;
      j->n_err += st < 0;
      if (j->plot != NULL) {
        sweep_plot_record(j->plot, c0 + k, &rows[k]);
      }
      if (fp && !bad && sweep_csv_row(fp, j->sweep, j->extras, c0 + k, &rows[k]) != 0) {
        bad = 1;
      }
    }
  }
  return bad || j->comm_failed ? -1 : 0;
}

/* cli_write_fn for the atomic writer: runs the sweep into the temporary
 * file. ctx points to a (const) pointer to the mutable job. */
static int write_sweep(FILE *fp, const void *ctx) {
  sweep_job *const *j = ctx;
  return run_chunks(*j, fp);
}

/* Tells the other ranks whether rank 0 goes ahead (1) or gave up before
 * the first chunk (0). A no-op with one rank. */
static void share_go(const sweep_job *j, int *go) {
#ifdef VISCODEA_HAVE_MPI
  if (j->size > 1) {
    MPI_Bcast(go, 1, MPI_INT, 0, MPI_COMM_WORLD);
  }
#else
  (void)j;
  (void)go;
#endif
}

static int write_sweep_go(FILE *fp, const void *ctx) {
  sweep_job *const *j = ctx;
  int go = 1;
  share_go(*j, &go);
  return run_chunks(*j, fp);
}

/* Rank 0: the output (file or stdout) and the summary. */
static int sweep_rank0(const sweep_args *a, sweep_job *j) {
  int rc = CLI_EXIT_OK;
  if (a->output && !cli_is_stdout(a->output)) {
    sweep_job *const ref = j;
    cli_output out = {a->output, write_sweep_go, &ref, NULL};
    char msg[CLI_MSG_MAX];
    rc = cli_write_outputs(&out, 1, msg, sizeof msg);
    if (!j->ran) {
      /* the temporary file could not be made: the other ranks must not
       * wait for chunks that will never come */
      int go = 0;
      share_go(j, &go);
    }
    if (rc != CLI_EXIT_OK) {
      cli_errorf("%s", msg);
    }
  } else {
    sweep_job *const ref = j;
    int go = 1;
    share_go(j, &go);
    if (write_sweep(stdout, &ref) != 0) {
      cli_errorf("%s", j->comm_failed ? "sweep: MPI: gathering the rows failed" : "cannot write to standard output");
      rc = CLI_EXIT_IO;
    } else {
      rc = cli_finish_stdout();
    }
  }
  /* the plot, from the finished cases, after the CSV */
  const int csv_written = a->output != NULL && !cli_is_stdout(a->output) && rc == CLI_EXIT_OK;
  int plotted = 0;
  if (rc == CLI_EXIT_OK && j->ran && j->plot != NULL) {
    cli_figure *fig = sweep_plot_figure(j->plot, a->config.items[0], a->sets.items, a->sets.n);
    char msg[CLI_MSG_MAX];
    if (fig == NULL) {
      cli_errorf("sweep: out of memory building the plot");
      rc = CLI_EXIT_NUMERIC;
    } else if ((rc = cli_figure_save(fig, a->plot, msg, sizeof msg)) != CLI_EXIT_OK) {
      cli_errorf("%s", msg);
    } else {
      plotted = 1;
    }
    cli_figure_free(fig);
  }
  if (j->ran) {
    fprintf(stderr, "sweep: %ld cases in %.2f s: %ld ok, %ld ended at an instability, %ld failed%s%s%s%s\n",
            vsc_sweep_n_cases(j->sweep), cli_now_s() - j->prog.start_s, j->n_ok, j->n_inst, j->n_err,
            csv_written ? "; wrote " : "", csv_written ? a->output : "",
            plotted ? (csv_written ? " and " : "; wrote ") : "", plotted ? a->plot : "");
  }
  return rc;
}

/* Buffers for one chunk. Returns 0, or -1 when out of memory. */
static int job_alloc(sweep_job *j) {
  const long share = (j->chunk + j->size - 1) / j->size;
  j->rows = calloc((size_t)share, sizeof *j->rows);
  if (j->rank == 0 && j->size > 1) {
    j->recv = calloc((size_t)share, sizeof *j->recv);
    j->all = calloc((size_t)j->chunk, sizeof *j->all);
    return (j->rows && j->recv && j->all) ? 0 : -1;
  }
  return j->rows ? 0 : -1;
}

/* The output paths (rank 0): not an input, not each other. */
static int check_outputs(const sweep_args *a) {
  const char *const outs[2] = {a->output, a->plot};
  const char *const names[2] = {"-o", "--plot"};
  const char *inputs[] = {a->config.items[0]};
  return cli_outputs_check(outs, names, 2, inputs, 1);
}

/* Cases per chunk for size ranks (--chunk, or 0: the default): a multiple
 * of size, at most CHUNK_CASES unless that leaves fewer than
 * MIN_CASES_PER_RANK per rank. */
static long chunk_cases(long chunk, int size) {
  long per_rank = CHUNK_CASES / size;
  if (per_rank < MIN_CASES_PER_RANK) {
    per_rank = MIN_CASES_PER_RANK;
  }
  if (chunk > 0) {
    per_rank = (chunk + size - 1) / size;
  }
  return per_rank * size;
}

/* The sweep on this rank: rank 0 writes the outputs, the others run their
 * share once rank 0 says go. */
static int run_job(const sweep_args *a, sweep_job *j) {
  const long n = vsc_sweep_n_cases(j->sweep);
  const int rank = j->rank, size = j->size;
  j->prog = (progress){
      isatty(STDERR_FILENO) && rank == 0, cli_now_s(), 0.0, 0, n > rank ? (n - rank + size - 1) / size : 1, n};
  if (j->prog.mine < 1) {
    j->prog.mine = 1;
  }
  if (rank == 0) {
    return sweep_rank0(a, j);
  }
  int go = 0;
  share_go(j, &go);
  return go && run_chunks(j, NULL) != 0 ? CLI_EXIT_IO : CLI_EXIT_OK;
}

static int sweep_main(int argc, char **argv, int rank, int size) {
  sweep_args a;
  int rc = parse_args(argc, argv, &a);
  if (cli_parse_done(&cli_spec_sweep, &rc, a.help, rank != 0)) {
    cli_args_free(&cli_spec_sweep, &a);
    return rc;
  }
  vsc_ini *ini = NULL;
  vsc_sweep *sw = NULL;
  rc = load(&a, &ini, &sw);
  /* Every rank reads the same inputs and reaches the same verdict; only
   * the output path is checked on rank 0 alone, and shared. */
  if (rc == CLI_EXIT_OK && rank == 0) {
    rc = check_outputs(&a);
  }
  /* what to plot: every rank reaches the same verdict; rank 0 keeps the values */
  sweep_plot plot;
  memset(&plot, 0, sizeof plot);
  if (rc == CLI_EXIT_OK && a.plot) {
    char msg[CLI_MSG_MAX];
    const int extras = (a.energy ? VSC_FIELD_ENERGY : 0) | (a.stability ? VSC_FIELD_STABILITY : 0);
    if (sweep_plot_init(&plot, sw, extras, a.plot_y, a.plot_x, msg, sizeof msg) != 0) {
      cli_errorf("sweep: %s", msg);
      rc = strstr(msg, "out of memory") ? CLI_EXIT_NUMERIC : CLI_EXIT_USAGE;
    } else if (rank != 0) {
      sweep_plot_free(&plot);
    }
  }
  sweep_job j;
  memset(&j, 0, sizeof j);
  j.sweep = sw;
  j.extras = (a.energy ? VSC_FIELD_ENERGY : 0) | (a.stability ? VSC_FIELD_STABILITY : 0);
  j.plot = (rank == 0 && plot.value != NULL) ? &plot : NULL;
  j.rank = rank;
  j.size = size;
  j.threads = a.threads > 0 ? (int)a.threads : (size > 1 ? 1 : cli_default_threads());
  j.chunk = chunk_cases(a.chunk, size);
  if (rc == CLI_EXIT_OK && job_alloc(&j) != 0) {
    cli_errorf("sweep: out of memory");
    rc = CLI_EXIT_NUMERIC;
  }
#ifdef VISCODEA_HAVE_MPI
  /* a bad output path on rank 0, or memory on any rank, stops them all */
  if (size > 1) {
    MPI_Allreduce(MPI_IN_PLACE, &rc, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  }
#endif
  if (rc == CLI_EXIT_OK) {
    rc = run_job(&a, &j);
  }
#ifdef VISCODEA_HAVE_MPI
  if (size > 1) {
    MPI_Bcast(&rc, 1, MPI_INT, 0, MPI_COMM_WORLD);
  }
#endif
  free(j.rows);
  free(j.recv);
  free(j.all);
  sweep_plot_free(&plot);
  vsc_sweep_free(sw);
  vsc_ini_free(ini);
  cli_args_free(&cli_spec_sweep, &a);
  return rc;
}

int cli_cmd_sweep(int argc, char **argv) {
  int rank = 0;
  int size = 1;
#ifdef VISCODEA_HAVE_MPI
  if (MPI_Init(&argc, &argv) != MPI_SUCCESS) {
    cli_errorf("sweep: MPI_Init failed");
    return CLI_EXIT_IO;
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  /* The ranks read the same inputs and would repeat the same messages:
   * only rank 0 speaks. */
  if (rank != 0) {
    FILE *quiet = freopen("/dev/null", "w", stderr);
    (void)quiet; /* on failure the messages are merely repeated */
  }
#endif
  const int rc = sweep_main(argc, argv, rank, size);
#ifdef VISCODEA_HAVE_MPI
  MPI_Finalize();
#endif
  return rc;
}
