/* The CSV of `viscodea sweep`: one row per case, formatted
 * deterministically from the library's rows (vsc_sweep_row) by the result
 * schema (VSC_GROUP_SWEEP), so that it does not depend on the threads or
 * ranks that ran the cases. No printing to the user, no exiting. */
#ifndef VISCODEA_CLI_SWEEP_CSV_H
#define VISCODEA_CLI_SWEEP_CSV_H

#include <stdio.h>

#include "viscodea/viscodea.h"

/* The header line (with '\n'): case, the varied keys, then the columns of
 * VSC_GROUP_SWEEP (status, first_max_strain, ..., instability_cycle, with
 * the optional columns in extras (VSC_FIELD_ENERGY: the last cycle's
 * energies; VSC_FIELD_STABILITY: the critical voltages), error). 0, or -1
 * on a write error. */
int sweep_csv_header(FILE *f, const vsc_sweep *sw, int extras);

/* The line of case case_index (0-based; written 1-based): its varied
 * values as applied, and row's fields, numbers in the fewest digits that
 * read back exactly, a value that does not exist empty, the error quoted
 * as RFC 4180 requires. 0, or -1 on a write error. */
int sweep_csv_row(FILE *f, const vsc_sweep *sw, int extras, long case_index, const vsc_sweep_row *row);

#endif
