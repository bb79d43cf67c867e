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

/* Radial profiles of a shape = circular run: one row per element per
 * snapshot (each cycle's strain maximum "peak" and its "end"): cycle, at,
 * time_s, voltage_V, then vsc_result_profile_name's columns (R_m, r_m,
 * lambda1, lambda2, xi1_NAME, xi2_NAME..., s1_Pa, s2_Pa). */
int cli_csv_profiles(FILE *fp, const void *result);

#endif /* VISCODEA_CLI_CSV_OUT_H */
