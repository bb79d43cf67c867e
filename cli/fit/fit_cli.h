/* The state of `viscodea fit` shared by its files: cmd_fit.c (arguments,
 * configuration, [dataset.NAME], the fit), fit_state.c (lookups in the
 * state), fit_data.c (data files) and fit_report.c (report, JSON, fitted
 * INI, residual CSV). Private to them. */
#ifndef VISCODEA_CLI_FIT_CLI_H
#define VISCODEA_CLI_FIT_CLI_H

#include <stddef.h>
#include <stdio.h>

#include "cJSON.h"
#include "io/args.h"
#include "viscodea/viscodea.h"
#define DATASET_PREFIX "dataset."

typedef struct override {
  char section[96];
  char key[96];
  char value[256];
  int line;
} override;

typedef struct dataset {
  char name[VSC_NAME_MAX];
  int line;      /* of its [dataset.NAME] header; 0: from the command line */
  int ini_index; /* its index among the configuration's datasets (vsc_ini_dataset_name) */
  char *file;    /* as given on the command line, or the library's resolved path */
  char *path;    /* the file to read */
  int file_line; /* line of "file = ...", 0 from the command line */
  override *ovs;
  int n_ovs, cap_ovs;
  vsc_config cfg;
  vsc_table *table;
  vsc_fit_data_kind kind;
  double *x, *y; /* x: time (s) or cycle number; y: areal strain (SI, as the table reader converts) */
  size_t n;
} dataset;

typedef struct fit_args {
  cli_list positional;     /* CONFIG.ini, then the data files */
  const char *config;      /* positional.items[0] */
  const char *const *data; /* the data files: positional.items + 1 */
  int n_data;
  cli_list sets;    /* --set */
  cli_list unsets;  /* --unset */
  cli_list frees;   /* --free arguments (comma lists) */
  cli_list bounds;  /* --bound KEY=LO:HI */
  cli_list linears; /* --linear KEY[,KEY] */
  int json, help, quiet;
  const char *output;          /* -o fitted.ini */
  const char *plot;            /* --plot FILE.png|svg|pdf */
  const char *residuals;       /* --residuals FILE.csv */
  long starts, seed, max_iter; /* into prm */
  long threads;                /* -j; 0: cli_default_threads() */
  double xtol, gtol;
  vsc_fit_params prm;
} fit_args;

typedef struct free_param {
  char key[96];
  double lower, upper;
  vsc_fit_space space;
  double start;
} free_param;

typedef struct fit_state {
  fit_args a;
  vsc_config base;
  vsc_ini *ini; /* the configuration file, as the library read it */
  dataset *ds;
  int n_ds, cap_ds;
  free_param fp[VSC_FIT_MAX_PARAMS];
  int n_fp;
  vsc_fit *fit;
  int progress;         /* print progress on stderr */
  double progress_t0_s; /* cli_now_s() at the fit's start */
} fit_state;

/* fit_state.c: the free parameter named key, or NULL. */
free_param *cli_fit_find_free(const fit_state *s, const char *key);

/* fit_data.c: reads d->path into d->x, d->y with the library's table
 * reader and vsc_fit_table_points() (its rule for measured strain, every
 * bad-data class and the voltage column checked against d->cfg), the
 * error as "FILE:LINE: ..." on stderr (a data file that cannot be read is
 * named with the line of config that names it). CLI_EXIT_OK or the exit
 * status. */
int cli_fit_read_data(dataset *d, const char *config);
const char *cli_fit_kind_name(vsc_fit_data_kind k);

/* fit_report.c, after vsc_fit_run(). */
void cli_fit_report_text(FILE *out, const fit_state *s);
cJSON *cli_fit_report_json(const fit_state *s);                   /* NULL when out of memory */
char *cli_fit_ini(const fit_state *s);                            /* the fitted INI; NULL when out of memory */
int cli_fit_write_residuals(FILE *fp, const void *fit_state_ctx); /* a cli_write_fn */
double cli_fit_dataset_rms(const fit_state *s, int i);

#endif /* VISCODEA_CLI_FIT_CLI_H */
