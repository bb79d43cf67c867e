/* viscodea sweep CONFIG.ini --vary KEY=VALUES [--vary ...] [--set K=V]...
 *                           [-j THREADS] [-o sweep.csv]
 *
 * The Cartesian product of the --vary values, one CSV row per case. Cases
 * run on THREADS OpenMP threads; in an MPI build, under mpirun, the cases
 * are dealt out to the ranks (case i to rank i mod N) and rank 0 gathers
 * the rows and writes the file. Every case writes only its own row and
 * the CSV is formatted from the rows in case order, so the output is the
 * same, bit for bit, for any number of threads or ranks. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#ifdef VISCODEA_HAVE_MPI
#include <mpi.h>
#endif

#include "atomic_file.h"
#include "cli.h"
#include "config_file.h"
#include "overrides.h"
#include "sweep_engine.h"
#include "sweep_spec.h"
#include "viscodea/viscodea.h"

CLI_COMMAND(sweep);

void cli_help_sweep(FILE *out) {
  fputs("usage: viscodea sweep CONFIG.ini --vary KEY=VALUES [--vary KEY=VALUES]...\n"
        "                      [--set SECTION.KEY=VALUE]... [-j THREADS] [-o SWEEP.csv]\n"
        "\n"
        "Run every combination (the Cartesian product) of the --vary values on the\n"
        "configuration CONFIG.ini and write one CSV row per case: the case number,\n"
        "the varied values, status (ok / instability / error), first_max_strain,\n"
        "last_max_strain, steady_max_strain, steady_residual_strain, shift,\n"
        "instability_time_s, instability_voltage_V, instability_cycle, error.\n"
        "Numbers read back exactly; an empty field is a value that does not exist\n"
        "(no limit cycle after an instability, no instability...).\n"
        "\n"
        "Options:\n"
        "  --vary KEY=v1,v2,...     the values of one key (numbers or names, e.g.\n"
        "                           electrode.model=gent,neo-hookean)\n"
        "  --vary KEY=start:stop:count\n"
        "                           count numbers evenly spaced from start to stop\n"
        "                           (both included). Repeatable: the last --vary\n"
        "                           varies fastest.\n"
        "  --set SECTION.KEY=VALUE  override one key of CONFIG.ini for every case\n"
        "  -j, --threads N          run N cases at a time (default: OMP_NUM_THREADS,\n"
        "                           else the number of cores; 1 per MPI rank under\n"
        "                           mpirun). The output does not depend on N.\n"
        "  -o, --output FILE        write the CSV to FILE (default: standard output)\n"
        "  -h, --help               show this help\n"
        "\n"
        "A case that cannot run (e.g. a prestretch below 1) is a row with status\n"
        "'error' and the reason; the sweep goes on. Progress and an ETA are shown\n"
        "on standard error when it is a terminal. In an MPI build,\n"
        "  mpirun -n 4 viscodea sweep ...\n"
        "splits the cases over 4 processes and writes the same CSV.\n"
        "\n"
        "Exit status: 0 the sweep finished (whatever its cases' outcomes);\n"
        "1 bad usage or configuration; 2 I/O error; 4 out of memory.\n",
        out);
}

typedef struct sweep_args {
  const char *config;
  const char **sets;
  int n_sets;
  const char **varies;
  int n_varies;
  int threads; /* 0: default */
  int help;
  const char *output;
} sweep_args;

static const char *option_value(int argc, char **argv, int *i, const char *name, int *missing) {
  const char *arg = argv[*i];
  const size_t len = strlen(name);
  if (strncmp(arg, name, len) != 0) {
    return NULL;
  }
  if (arg[len] == '=' && name[1] == '-') {
    return arg + len + 1;
  }
  if (arg[len] != '\0') {
    return NULL;
  }
  if (*i + 1 >= argc) {
    *missing = 1;
    return NULL;
  }
  return argv[++*i];
}

static int parse_threads(const char *text, int *n) {
  char *end = NULL;
  const long v = strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < 1 || v > 4096) {
    cli_errorf("sweep: -j %s: expected a whole number of threads from 1 to 4096", text);
    return CLI_EXIT_USAGE;
  }
  *n = (int)v;
  return CLI_EXIT_OK;
}

static int parse_args(int argc, char **argv, sweep_args *a) {
  memset(a, 0, sizeof *a);
  a->sets = malloc((size_t)argc * sizeof *a->sets);
  a->varies = malloc((size_t)argc * sizeof *a->varies);
  if (a->sets == NULL || a->varies == NULL) {
    cli_errorf("sweep: out of memory");
    return CLI_EXIT_NUMERIC;
  }
  int options_done = 0;
  for (int i = 1; i < argc; i++) {
    const char *arg = argv[i];
    int missing = 0;
    const char *v = NULL;
    if (options_done || arg[0] != '-' || arg[1] == '\0') {
      if (a->config != NULL) {
        cli_errorf("sweep: one configuration file only, got '%s' and '%s'", a->config, arg);
        return CLI_EXIT_USAGE;
      }
      a->config = arg;
    } else if (strcmp(arg, "--") == 0) {
      options_done = 1;
    } else if (strcmp(arg, "-h") == 0 || strcmp(arg, "--help") == 0) {
      a->help = 1;
    } else if ((v = option_value(argc, argv, &i, "--vary", &missing)) != NULL) {
      a->varies[a->n_varies++] = v;
    } else if (!missing && (v = option_value(argc, argv, &i, "--set", &missing)) != NULL) {
      a->sets[a->n_sets++] = v;
    } else if (!missing && ((v = option_value(argc, argv, &i, "-j", &missing)) != NULL ||
                            (!missing && (v = option_value(argc, argv, &i, "--threads", &missing)) != NULL))) {
      if (parse_threads(v, &a->threads) != CLI_EXIT_OK) {
        return CLI_EXIT_USAGE;
      }
    } else if (!missing && ((v = option_value(argc, argv, &i, "-o", &missing)) != NULL ||
                            (!missing && (v = option_value(argc, argv, &i, "--output", &missing)) != NULL))) {
      a->output = v;
    } else if (missing) {
      cli_errorf("sweep: option '%s' needs a value; see 'viscodea sweep --help'", arg);
      return CLI_EXIT_USAGE;
    } else {
      cli_errorf("sweep: unknown option '%s'; see 'viscodea sweep --help'", arg);
      return CLI_EXIT_USAGE;
    }
  }
  if (a->help) {
    return CLI_EXIT_OK;
  }
  if (a->config == NULL) {
    cli_errorf("sweep: no configuration file; usage: viscodea sweep CONFIG.ini --vary KEY=VALUES..., "
               "e.g. viscodea sweep examples/paper-hydrogel.ini --vary voltage.ramp=250,500,1000");
    return CLI_EXIT_USAGE;
  }
  if (a->n_varies == 0) {
    cli_errorf("sweep: nothing to vary: give at least one --vary KEY=v1,v2,... or --vary KEY=start:stop:count");
    return CLI_EXIT_USAGE;
  }
  return CLI_EXIT_OK;
}

static void print_diagnostic(const char *path, const char *msg) {
  const size_t len = strlen(path);
  if (strncmp(msg, path, len) == 0 && msg[len] == ':') {
    fprintf(stderr, "%s\n", msg);
  } else {
    cli_errorf("%s", msg);
  }
}

/* Reads the file, applies --set and --vary, and checks the first case: a
 * missing key, or a bad value of a key that is not varied, would fail
 * every case, so it is a configuration error now; a bad value of a varied
 * key fails only the cases that have it. */
static int load(const sweep_args *a, vsc_config *base, cli_origins *org, sweep_spec *spec) {
  char msg[CLI_MSG_MAX];
  int rc = cli_config_load(a->config, base, org, msg, sizeof msg);
  for (int i = 0; i < a->n_sets && rc == CLI_EXIT_OK; i++) {
    rc = cli_override_apply(base, org, a->sets[i], msg, sizeof msg);
  }
  if (rc != CLI_EXIT_OK) {
    print_diagnostic(a->config, msg);
    return rc;
  }
  for (int i = 0; i < a->n_varies; i++) {
    if (sweep_spec_add(spec, a->varies[i], base, msg, sizeof msg) != 0) {
      cli_errorf("sweep: %s", msg);
      return CLI_EXIT_USAGE;
    }
  }
  vsc_config first;
  vsc_error err;
  memset(&err, 0, sizeof err);
  if (sweep_spec_apply(spec, 0, base, &first, &err) == VSC_OK && vsc_config_validate(&first, &err) == VSC_OK) {
    return CLI_EXIT_OK;
  }
  for (int k = 0; k < spec->n_axes; k++) {
    if (err.status != VSC_EMISSING && strcmp(err.key, spec->axis[k].key) == 0) {
      return CLI_EXIT_OK;
    }
  }
  cli_origins_explain(org, &err, msg, sizeof msg);
  print_diagnostic(a->config, msg);
  return CLI_EXIT_USAGE;
}

/* ---- progress on stderr -------------------------------------------------- */

static double now_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

typedef struct progress {
  int on;         /* stderr is a terminal */
  double start_s; /* monotonic clock at the start */
  double last_s;  /* last line printed */
  long scale_num; /* the shown counts are this rank's scaled to the whole */
  long scale_den;
} progress;

static void show_progress(void *ctx, long done, long total) {
  progress *p = ctx;
  const double t = now_s();
  if (!p->on || (done < total && t - p->last_s < 0.25)) {
    return;
  }
  p->last_s = t;
  const double elapsed = t - p->start_s;
  const double eta = done > 0 ? elapsed * (double)(total - done) / (double)done : NAN;
  const long shown = done * p->scale_num / p->scale_den;
  const long all = total * p->scale_num / p->scale_den;
  fprintf(stderr, "\rsweep: %ld/%ld cases (%3.0f%%), %.1f s elapsed, ETA %.1f s   ", shown, all,
          100.0 * (double)done / (double)total, elapsed, isfinite(eta) ? eta : 0.0);
  if (done == total) {
    fputc('\n', stderr);
  }
}

/* ---- the CSV ------------------------------------------------------------- */

typedef struct table {
  const sweep_spec *spec;
  const sweep_row *rows;
} table;

static int write_csv(FILE *fp, const void *ctx) {
  const table *t = ctx;
  if (sweep_write_header(fp, t->spec) != 0) {
    return -1;
  }
  for (long i = 0; i < t->spec->n_cases; i++) {
    if (sweep_write_row(fp, t->spec, i, &t->rows[i]) != 0) {
      return -1;
    }
  }
  return 0;
}

static int emit(const sweep_args *a, const sweep_spec *spec, const sweep_row *rows, double elapsed_s) {
  table t = {spec, rows};
  int rc = CLI_EXIT_OK;
  if (a->output) {
    cli_output out = {a->output, write_csv, &t, NULL};
    char msg[CLI_MSG_MAX];
    rc = cli_write_outputs(&out, 1, msg, sizeof msg);
    if (rc != CLI_EXIT_OK) {
      cli_errorf("%s", msg);
      return rc;
    }
  } else {
    if (write_csv(stdout, &t) != 0) {
      cli_errorf("cannot write to standard output");
      return CLI_EXIT_IO;
    }
    rc = cli_finish_stdout();
  }
  long n_ok = 0;
  long n_inst = 0;
  long n_err = 0;
  for (long i = 0; i < spec->n_cases; i++) {
    n_ok += rows[i].status == VSC_OK;
    n_inst += rows[i].status == VSC_INSTABILITY;
    n_err += rows[i].status < 0;
  }
  fprintf(stderr, "sweep: %ld cases in %.2f s: %ld ok, %ld ended at an instability, %ld failed%s%s\n",
          spec->n_cases, elapsed_s, n_ok, n_inst, n_err, a->output ? "; wrote " : "", a->output ? a->output : "");
  return rc;
}

/* ---- distribution over MPI ranks ----------------------------------------- */

#ifdef VISCODEA_HAVE_MPI
/* Rows travel as bytes: every rank runs the same executable. Sent in
 * chunks so that a count never exceeds an int. */
#define ROWS_PER_MESSAGE 65536L

static int gather_rows(sweep_row *all, const sweep_row *mine, long n_cases, int rank, int size) {
  if (rank != 0) {
    const long count = (n_cases - rank + size - 1) / size;
    for (long k = 0; k < count; k += ROWS_PER_MESSAGE) {
      const long m = (count - k < ROWS_PER_MESSAGE) ? count - k : ROWS_PER_MESSAGE;
      if (MPI_Send(mine + k, (int)(m * (long)sizeof *mine), MPI_BYTE, 0, 1, MPI_COMM_WORLD) != MPI_SUCCESS) {
        return -1;
      }
    }
    return 0;
  }
  const long count0 = (n_cases + size - 1) / size;
  for (long k = 0; k < count0; k++) {
    all[k * size] = mine[k];
  }
  sweep_row *buf = malloc((size_t)ROWS_PER_MESSAGE * sizeof *buf);
  if (buf == NULL) {
    return -1;
  }
  for (int q = 1; q < size; q++) {
    const long count = (n_cases - q + size - 1) / size;
    for (long k = 0; k < count; k += ROWS_PER_MESSAGE) {
      const long m = (count - k < ROWS_PER_MESSAGE) ? count - k : ROWS_PER_MESSAGE;
      if (MPI_Recv(buf, (int)(m * (long)sizeof *buf), MPI_BYTE, q, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE) !=
          MPI_SUCCESS) {
        free(buf);
        return -1;
      }
      for (long j = 0; j < m; j++) {
        all[q + (k + j) * size] = buf[j];
      }
    }
  }
  free(buf);
  return 0;
}
#endif

static int sweep_main(int argc, char **argv, int rank, int size) {
  sweep_args a;
  int rc = parse_args(argc, argv, &a);
  if (rc != CLI_EXIT_OK || a.help) {
    if (a.help && rc == CLI_EXIT_OK && rank == 0) {
      cli_help_sweep(stdout);
      rc = cli_finish_stdout();
    }
    free(a.sets);
    free(a.varies);
    return rc;
  }
  vsc_config base;
  cli_origins org;
  sweep_spec spec;
  sweep_spec_init(&spec);
  rc = load(&a, &base, &org, &spec);
  /* Every rank reads the same inputs and reaches the same verdict; only
   * the output path is checked on rank 0 alone, and shared. */
  if (rc == CLI_EXIT_OK && rank == 0 && a.output) {
    char msg[CLI_MSG_MAX];
    const char *inputs[] = {a.config};
    rc = cli_output_check(a.output, inputs, 1, msg, sizeof msg);
    if (rc != CLI_EXIT_OK) {
      cli_errorf("%s", msg);
    }
  }
#ifdef VISCODEA_HAVE_MPI
  if (size > 1) {
    MPI_Bcast(&rc, 1, MPI_INT, 0, MPI_COMM_WORLD);
  }
#endif
  const long n = spec.n_cases;
  const long mine = rc == CLI_EXIT_OK ? (n - rank + size - 1) / size : 0;
  sweep_row *rows = NULL;
  sweep_row *all = NULL;
  if (rc == CLI_EXIT_OK) {
    rows = calloc((size_t)(mine > 0 ? mine : 1), sizeof *rows);
    all = (rank == 0 && size > 1) ? calloc((size_t)n, sizeof *all) : rows;
    if (rows == NULL || all == NULL) {
      cli_errorf("sweep: out of memory for %ld rows", n);
      rc = CLI_EXIT_NUMERIC;
    }
  }
  /* An allocation failure on one rank cannot be hidden from the others. */
#ifdef VISCODEA_HAVE_MPI
  if (size > 1) {
    MPI_Allreduce(MPI_IN_PLACE, &rc, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  }
#endif
  if (rc == CLI_EXIT_OK) {
    const int threads = a.threads > 0 ? a.threads : (size > 1 ? 1 : sweep_max_threads());
    progress p = {isatty(STDERR_FILENO) && rank == 0, now_s(), 0.0, n, mine > 0 ? mine : 1};
    sweep_run_cases(&spec, &base, rank, size, mine, rows, threads, show_progress, &p);
#ifdef VISCODEA_HAVE_MPI
    if (size > 1 && gather_rows(all, rows, n, rank, size) != 0) {
      cli_errorf("sweep: MPI: gathering the rows failed");
      rc = CLI_EXIT_IO;
    }
#endif
    if (rc == CLI_EXIT_OK && rank == 0) {
      rc = emit(&a, &spec, all, now_s() - p.start_s);
    }
  }
#ifdef VISCODEA_HAVE_MPI
  if (size > 1) {
    MPI_Bcast(&rc, 1, MPI_INT, 0, MPI_COMM_WORLD);
  }
#endif
  if (all != rows) {
    free(all);
  }
  free(rows);
  sweep_spec_free(&spec);
  cli_origins_free(&org);
  free(a.sets);
  free(a.varies);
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
