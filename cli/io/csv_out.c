/* CSV outputs: see csv_out.h. */
#include "io/csv_out.h"

#include <math.h>
#include <string.h>

#include "cli.h"

int cli_csv_text(FILE *fp, const char *text) {
  if (strpbrk(text, ",\"\r\n") == NULL) {
    return fputs(text, fp) < 0 ? -1 : 0;
  }
  int bad = fputc('"', fp) == EOF;
  for (const char *p = text; *p; p++) {
    bad |= (*p == '"' && fputc('"', fp) == EOF) || fputc(*p, fp) == EOF;
  }
  bad |= fputc('"', fp) == EOF;
  return bad ? -1 : 0;
}

static int skipped(const vsc_field_desc *f, int skip_flags) {
  return (f->flags & VSC_FIELD_PRESENCE) || (f->flags & skip_flags);
}

int cli_csv_header(FILE *fp, int group, int skip_flags, int first) {
  int bad = 0;
  for (int i = 0; i < vsc_schema_n_fields(group); i++) {
    const vsc_field_desc *f = vsc_schema_field(group, i);
    if (!skipped(f, skip_flags)) {
      bad |= fprintf(fp, "%s%s", first ? "" : ",", f->column) < 0;
      first = 0;
    }
  }
  return bad ? -1 : 0;
}

/* One cell: a number, a whole number, 0/1, an enum's name, a text. */
static int cell(FILE *fp, const vsc_field_desc *f, const void *record, cli_csv_digits digits) {
  if (!vsc_schema_present(f, record)) {
    return 0;
  }
  char buf[64] = "";
  int v = 0;
  switch (f->type) {
  case VSC_TYPE_REAL: {
    const double x = vsc_schema_number(f, record);
    if (digits == CLI_CSV_DIGITS_SHORTEST || !isfinite(x)) {
      cli_format_double(buf, sizeof buf, x);
    } else {
      snprintf(buf, sizeof buf, "%.17g", x);
    }
    return fputs(buf, fp) < 0 ? -1 : 0;
  }
  case VSC_TYPE_COUNT:
    return fprintf(fp, "%.0f", vsc_schema_number(f, record)) < 0 ? -1 : 0;
  case VSC_TYPE_BOOL:
  case VSC_TYPE_ENUM:
  case VSC_TYPE_STATUS: {
    memcpy(&v, (const char *)record + f->offset, sizeof v);
    if (f->type == VSC_TYPE_BOOL) {
      return fputs(v ? "1" : "0", fp) < 0 ? -1 : 0;
    }
    const char *name = vsc_schema_value_name(f, v, buf, sizeof buf);
    return name ? cli_csv_text(fp, name) : 0;
  }
  case VSC_TYPE_TEXT: {
    const char *text = (const char *)record + f->offset;
    return cli_csv_text(fp, memchr(text, '\0', f->size) ? text : "");
  }
  }
  return -1;
}

int cli_csv_record(FILE *fp, int group, const void *record, int skip_flags, cli_csv_digits digits, int first) {
  int bad = 0;
  for (int i = 0; i < vsc_schema_n_fields(group); i++) {
    const vsc_field_desc *f = vsc_schema_field(group, i);
    if (!skipped(f, skip_flags)) {
      bad |= (!first && fputc(',', fp) == EOF) || cell(fp, f, record, digits) != 0;
      first = 0;
    }
  }
  return bad ? -1 : 0;
}

int cli_csv_history(FILE *fp, const void *result) {
  const vsc_result *res = result;
  const size_t rows = vsc_result_history_rows(res);
  const size_t cols = vsc_result_history_cols(res);
  const double *data = vsc_result_history_data(res);
  for (size_t j = 0; j < cols; j++) {
    const char *name = vsc_result_history_name(res, j);
    fprintf(fp, "%s%s", j ? "," : "", name ? name : "?");
  }
  fputc('\n', fp);
  for (size_t i = 0; i < rows && !ferror(fp); i++) {
    for (size_t j = 0; j < cols; j++) {
      fprintf(fp, "%s%.17g", j ? "," : "", data[i * cols + j]);
    }
    fputc('\n', fp);
  }
  return ferror(fp) ? -1 : 0;
}

int cli_csv_cycles(FILE *fp, const void *result) {
  const vsc_result *res = result;
  cli_csv_header(fp, VSC_GROUP_CYCLE, 0, 1);
  fputc('\n', fp);
  for (int i = 0; i < vsc_result_n_cycles(res) && !ferror(fp); i++) {
    cli_csv_record(fp, VSC_GROUP_CYCLE, vsc_result_cycle(res, i), 0, CLI_CSV_DIGITS_17, 1);
    fputc('\n', fp);
  }
  return ferror(fp) ? -1 : 0;
}

int cli_csv_profiles(FILE *fp, const void *result) {
  const vsc_result *res = result;
  const size_t rows = vsc_result_profile_rows(res);
  const size_t cols = vsc_result_profile_cols(res);
  cli_csv_header(fp, VSC_GROUP_PROFILE, 0, 1);
  for (size_t j = 0; j < cols; j++) {
    const char *name = vsc_result_profile_name(res, j);
    fprintf(fp, ",%s", name ? name : "?");
  }
  fputc('\n', fp);
  for (size_t p = 0; p < vsc_result_n_profiles(res) && !ferror(fp); p++) {
    const vsc_profile *pr = vsc_result_profile(res, p);
    for (size_t i = 0; i < rows; i++) {
      cli_csv_record(fp, VSC_GROUP_PROFILE, pr, 0, CLI_CSV_DIGITS_17, 1);
      for (size_t j = 0; j < cols; j++) {
        fprintf(fp, ",%.17g", pr->data[i * cols + j]);
      }
      fputc('\n', fp);
    }
  }
  return ferror(fp) ? -1 : 0;
}
