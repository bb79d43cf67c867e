/* CSV outputs, from the result schema: a record of a schema group is a
 * row, its fields the columns (name and unit token: time_of_max_s). The
 * run's files (history, cycles, profiles) match cli_write_fn: ctx is a
 * vsc_result. */
#ifndef VISCODEA_CLI_CSV_OUT_H
#define VISCODEA_CLI_CSV_OUT_H

#include <stdio.h>

#include "viscodea/viscodea.h"

/* How a REAL field is written: every number with 17 significant digits
 * (reads back exactly; the run's files), or the fewest digits that read
 * back exactly (cli_format_double; a sweep, a stability curve). A value
 * that does not exist (not finite, or its record absent) is an empty
 * cell either way. */
typedef enum cli_csv_digits { CLI_CSV_DIGITS_17 = 0, CLI_CSV_DIGITS_SHORTEST = 1 } cli_csv_digits;

/* A text cell, quoted as RFC 4180 requires when it holds a comma, a quote
 * or a line break. 0, or -1 on a write error. */
int cli_csv_text(FILE *fp, const char *text);

/* The columns of group's fields (not the PRESENCE one, nor those with a
 * flag of skip_flags, e.g. VSC_FIELD_ENERGY), each preceded by a comma but
 * the first when first is set. 0 or -1. */
int cli_csv_header(FILE *fp, int group, int skip_flags, int first);

/* The same fields of record as cells. 0 or -1. */
int cli_csv_record(FILE *fp, int group, const void *record, int skip_flags, cli_csv_digits digits, int first);

/* The time history: a header of the result's column names (schema group
 * VSC_GROUP_HISTORY: time_s, voltage_V, stretch, xi_NAME..., areal_strain),
 * then one row per sample, 17 significant digits. */
int cli_csv_history(FILE *fp, const void *result);

/* One row per completed cycle: the fields of VSC_GROUP_CYCLE
 * (cycle,max_strain,time_of_max_s,residual_strain, the energies in J/m^3,
 * film_peak_voltage_V, ...). */
int cli_csv_cycles(FILE *fp, const void *result);

/* Radial profiles of a shape = circular run: one row per element per
 * snapshot: the fields of VSC_GROUP_PROFILE (cycle, at = peak or end,
 * time_s, voltage_V), then the result's profile columns (schema group
 * VSC_GROUP_PROFILE_COLUMN: R_m, r_m, lambda1, lambda2, xi1_NAME,
 * xi2_NAME..., s1_Pa, s2_Pa). */
int cli_csv_profiles(FILE *fp, const void *result);

#endif /* VISCODEA_CLI_CSV_OUT_H */
