/* docs/output.md from the library's result schema (vsc_schema_*): every
 * output field with its name, CSV column, unit, type and meaning, and the
 * naming rule. `output_md [FILE]` writes it to FILE (default stdout);
 * `make output-doc` regenerates the committed file, and the test
 * docs_output checks that the committed file is what this program writes.
 * The schema itself is include/viscodea/schema.h. */
#include <stdio.h>
#include <string.h>

#include "viscodea/viscodea.h"

static const char *const intro = "# Output fields\n"
                                 "\n"
                                 "Every field viscodea writes: the JSON of `viscodea run --json`, the CSVs of\n"
                                 "`run` (`-o`, `--cycles-csv`, `--profiles`), `sweep` and `stability -o`, and\n"
                                 "the results of the Python binding. This file is generated from the\n"
                                 "library's result schema (`include/viscodea/schema.h`, exported as\n"
                                 "`vsc_schema_group()`, `vsc_schema_field()`) by `tools/output_md.c`; do not\n"
                                 "edit it: `make output-doc` writes it, and the test `docs_output` fails when\n"
                                 "it differs from what the schema says.\n"
                                 "\n"
                                 "## The naming rule\n"
                                 "\n"
                                 "A field has one **name**: its key in JSON and in the Python binding's\n"
                                 "dicts and attributes. The name carries no unit (`time_of_max`,\n"
                                 "`electrical_work`, `period`): its unit is part of the schema, listed\n"
                                 "below (SI throughout; a dimensionless field has none). A **CSV column**\n"
                                 "carries the unit as a suffix: the name, then `_` and the unit's token\n"
                                 "(`time_of_max_s`, `electrical_work_J_per_m3`, `film_peak_voltage_V`);\n"
                                 "a dimensionless field's column is its name. The tokens:\n"
                                 "\n"
                                 "| unit | token |\n"
                                 "|---|---|\n"
                                 "| s | `_s` |\n"
                                 "| V | `_V` |\n"
                                 "| m | `_m` |\n"
                                 "| m^3 | `_m3` |\n"
                                 "| Pa | `_Pa` |\n"
                                 "| C | `_C` |\n"
                                 "| J/m^3 | `_J_per_m3` |\n"
                                 "| Hz | `_Hz` |\n"
                                 "| deg | `_deg` |\n"
                                 "\n"
                                 "A value that does not exist (a steady state that was not found, an\n"
                                 "instability that did not occur, an energy without energy accounting) is\n"
                                 "`null` in JSON, an empty cell in a CSV and `None` in Python, never NaN.\n"
                                 "Every object of a group has every key of its group. Columns marked *per\n"
                                 "branch* stand once per Maxwell branch, named `NAME_BRANCH` (`xi_beta`).\n"
                                 "The C struct members keep their historical names (the last column).\n"
                                 "\n"
                                 "## Renamed and new keys (version 0.1, issue 15)\n"
                                 "\n"
                                 "Where a key disagreed with the rule it was renamed:\n"
                                 "\n"
                                 "- `run --json`: `period_s` is `period`, `active_volume_m3` is\n"
                                 "  `active_volume`; in `instability`, `radius_m` is `radius` and\n"
                                 "  `deformed_radius_m` is `deformed_radius`.\n"
                                 "- `run --cycles-csv`: `film_peak_V` is `film_peak_voltage_V` (the JSON\n"
                                 "  key `film_peak_voltage` and its unit).\n"
                                 "- Python: `Result.period_s` is `Result.period`, `Result.active_volume_m3`\n"
                                 "  is `Result.active_volume`; the history's `film_voltage_V` and `charge_C`\n"
                                 "  are `film_voltage` and `charge` (as `time_s`, `voltage_V` were already\n"
                                 "  `time`, `voltage`).\n"
                                 "\n"
                                 "New: every cycle has `max_stretch`, `residual_stretch` and `end_time` (in\n"
                                 "JSON, Python and at the end of the cycles CSV); the top level has\n"
                                 "`n_cycles`; `instability.direction` is always present (`null` for a\n"
                                 "pull-in). The top-level keys of `run --json` follow the schema: `parameters`,\n"
                                 "`cycles`, the summary's fields in the order below, then `instability`,\n"
                                 "`steady`, `stats`.\n";

/* The kind of value, in words. */
static void type_text(const vsc_field_desc *f, char *out, size_t n) {
  switch (f->type) {
  case VSC_TYPE_REAL:
    snprintf(out, n, "number");
    return;
  case VSC_TYPE_COUNT:
    snprintf(out, n, "whole number");
    return;
  case VSC_TYPE_BOOL:
    snprintf(out, n, "true / false");
    return;
  case VSC_TYPE_STATUS:
    snprintf(out, n, "`ok` / `instability` / `error`");
    return;
  case VSC_TYPE_TEXT:
    snprintf(out, n, "text");
    return;
  case VSC_TYPE_TERMS:
    snprintf(out, n, "object {parameter: number}");
    return;
  case VSC_TYPE_ENUM: {
    size_t used = (size_t)snprintf(out, n, "one of");
    char buf[64];
    for (int v = 0; v < 16; v++) {
      const char *name = vsc_schema_value_name(f, v, buf, sizeof buf);
      if (name != NULL && used < n) {
        used += (size_t)snprintf(out + used, n - used, "%s `%s`", used > 6 ? "," : "", name);
      }
    }
    return;
  }
  }
  snprintf(out, n, "?");
}

/* The field's flags in words ("" for none): what a reader of a table
 * needs besides the meaning. */
static void flags_text(const vsc_field_desc *f, int g, char *out, size_t n) {
  out[0] = '\0';
  size_t used = 0;
  static const struct {
    int flag;
    const char *text;
  } names[] = {{VSC_FIELD_PER_BRANCH, "per branch"},
               {VSC_FIELD_ENERGY, "with energy accounting only"},
               {VSC_FIELD_SWEEP, "a `sweep` column"},
               {VSC_FIELD_TABLE, "in the text report"},
               {VSC_FIELD_EXTRA, "a diagnostic: not in the command's JSON or CSV"}};
  for (size_t k = 0; k < sizeof names / sizeof names[0] && used < n; k++) {
    if ((f->flags & names[k].flag) && !(g == VSC_GROUP_SWEEP && names[k].flag == VSC_FIELD_SWEEP)) {
      used += (size_t)snprintf(out + used, n - used, "%s%s", used ? "; " : "", names[k].text);
    }
  }
}

/* text with '|' escaped for a Markdown table. */
static void cell(FILE *out, const char *text) {
  for (const char *p = text; *p; p++) {
    if (*p == '|') {
      fputc('\\', out);
    }
    fputc(*p, out);
  }
}

static void group(FILE *out, int g) {
  const vsc_group_desc *d = vsc_schema_group(g);
  fprintf(out, "\n## %s", d->name);
  if (d->type != NULL) {
    fprintf(out, " (`%s`)", d->type);
  }
  fprintf(out, "\n\n%c%s", d->meaning[0] >= 'a' && d->meaning[0] <= 'z' ? d->meaning[0] - 'a' + 'A' : d->meaning[0],
          d->meaning + 1);
  if (d->key != NULL && d->key[0]) {
    fprintf(out, "; in `%s --json`: `\"%s\"`", d->command, d->key);
  } else if (d->key != NULL) {
    fprintf(out, "; in `%s --json`: the top level", d->command);
  }
  fputs(".\n\n", out);
  const int structs = d->type != NULL;
  fprintf(out, "| name | CSV column | unit | type | meaning | notes |%s\n|---|---|---|---|---|---|%s\n",
          structs ? " C member |" : "", structs ? "---|" : "");
  for (int i = 0; i < d->n_fields; i++) {
    const vsc_field_desc *f = vsc_schema_field(g, i);
    if (f->flags & VSC_FIELD_PRESENCE) {
      continue; /* not an output: the record is null without it */
    }
    char type[160], flags[160];
    type_text(f, type, sizeof type);
    flags_text(f, g, flags, sizeof flags);
    const char *branch = (f->flags & VSC_FIELD_PER_BRANCH) ? "_BRANCH" : "";
    const char *token = f->column + strlen(f->name);
    fprintf(out, "| `%s%s` | `%s%s%s` | %s | %s | ", f->name, branch, f->name, branch, token,
            f->unit[0] ? f->unit : "-", type);
    cell(out, f->meaning);
    fprintf(out, " | %s |", flags);
    if (structs) {
      fprintf(out, " `%s` |", f->member);
    }
    fputc('\n', out);
  }
}

int main(int argc, char **argv) {
  FILE *out = stdout;
  if (argc > 2 || (argc == 2 && (out = fopen(argv[1], "w")) == NULL)) {
    fprintf(stderr, "usage: output_md [FILE]\n");
    return 1;
  }
  fputs(intro, out);
  for (int g = 0; g < VSC_N_GROUPS; g++) {
    group(out, g);
  }
  const int bad = ferror(out) != 0;
  if (out != stdout && fclose(out) != 0) {
    return 1;
  }
  return bad;
}
