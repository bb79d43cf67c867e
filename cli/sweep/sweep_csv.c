/* The sweep's CSV (sweep_csv.h). */
#include "sweep/sweep_csv.h"

#include "io/csv_out.h"

/* The flags of the optional columns not asked for. */
static int skipped(int extras) { return (VSC_FIELD_ENERGY | VSC_FIELD_STABILITY) & ~extras; }

int sweep_csv_header(FILE *f, const vsc_sweep *sw, int extras) {
  int bad = fputs("case", f) < 0;
  for (int a = 0; a < vsc_sweep_n_axes(sw); a++) {
    bad |= fputc(',', f) == EOF || cli_csv_text(f, vsc_sweep_axis_key(sw, a)) != 0;
  }
  bad |= cli_csv_header(f, VSC_GROUP_SWEEP, skipped(extras), 0) != 0;
  bad |= fputc('\n', f) == EOF;
  return bad ? -1 : 0;
}

int sweep_csv_row(FILE *f, const vsc_sweep *sw, int extras, long case_index, const vsc_sweep_row *row) {
  int idx[VSC_SWEEP_MAX_AXES];
  vsc_sweep_case_indices(sw, case_index, idx);
  int bad = fprintf(f, "%ld", case_index + 1) < 0;
  for (int a = 0; a < vsc_sweep_n_axes(sw); a++) {
    char buf[VSC_SWEEP_VALUE_MAX];
    bad |= fputc(',', f) == EOF || cli_csv_text(f, vsc_sweep_axis_value(sw, a, idx[a], buf, sizeof buf)) != 0;
  }
  bad |= cli_csv_record(f, VSC_GROUP_SWEEP, row, skipped(extras), CLI_CSV_DIGITS_SHORTEST, 0) != 0;
  bad |= fputc('\n', f) == EOF;
  return bad ? -1 : 0;
}
