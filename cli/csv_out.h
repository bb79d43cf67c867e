/* CSV outputs of a run. Both match cli_write_fn: ctx is a vsc_result. */
#ifndef VISCODEA_CLI_CSV_OUT_H
#define VISCODEA_CLI_CSV_OUT_H

#include <stdio.h>

/* The time history: a header of column names with units
 * (vsc_result_history_name: time_s, voltage_V, stretch, xi_NAME...,
 * areal_strain), then one row per sample, every number with 17 significant
 * digits so that it reads back exactly. */
int cli_csv_history(FILE *fp, const void *result);

/* One row per completed cycle: cycle,max_strain,time_of_max_s,residual_strain. */
int cli_csv_cycles(FILE *fp, const void *result);

#endif /* VISCODEA_CLI_CSV_OUT_H */
