/* JSON for the commands, built with cJSON. */
#ifndef VISCODEA_CLI_JSON_OUT_H
#define VISCODEA_CLI_JSON_OUT_H

#include <stdio.h>

#include "cJSON.h"
#include "viscodea/viscodea.h"

/* Adds a number that reads back as exactly the same double, or null when
 * v is NaN or infinite (JSON has neither): the fewest of 15, 16, 17
 * digits that round-trip (cli_format_double). cJSON's own printer keeps 15
 * digits when they are merely within an epsilon of v, which loses the
 * last bit of about one number in ten. Returns 0, or -1 when out of
 * memory. */
int cli_json_add_number(cJSON *obj, const char *name, double v);

/* The same number as an item (of an array), NULL when out of memory. */
cJSON *cli_json_create_number(double v);

/* Adds field f of record (a struct of its schema group) under its name:
 * a number (null when not finite), an integer, true/false, the name of an
 * enum's value (null for an empty one) or a string, by f->type; null when
 * the record holds no values (vsc_schema_present). 0, or -1 when out of
 * memory. */
int cli_json_add_field(cJSON *obj, const vsc_field_desc *f, const void *record);

/* Adds every output field of a group's record to obj (the PRESENCE field
 * is none). A dotted name nests the field in an object ("ci95.low":
 * {"ci95": {"low": ...}}), null when a presence field of that name is off
 * ("product"). 0 or -1. */
int cli_json_add_fields(cJSON *obj, int group, const void *record);

/* The same for a record with a TERMS field (a fit's): terms[j] names its
 * entry j, n_terms of them (the fit's parameters); an object of the
 * non-zero ones. */
int cli_json_add_fields_terms(cJSON *obj, int group, const void *record, const char *const *terms, int n_terms);

/* Adds the record under key: an object with its fields, or null when the
 * record holds no values (an instability that did not occur) or is NULL.
 * 0 or -1. */
int cli_json_add_record(cJSON *obj, const char *key, int group, const void *record);

/* The resolved inputs, nested as in the INI file: {"elastomer": {...},
 * "equilibrium": {...}, "branch.NAME": {...}..., "electrode": {...},
 * "voltage": {...}, "solver": {...}, "geometry": {...}, "circuit": {...}}.
 * Unset values are null. NULL when out of memory. */
cJSON *cli_json_parameters(const vsc_config *cfg);

/* The `viscodea run --json` object, from the result schema: "parameters",
 * "cycles" (VSC_GROUP_CYCLE records), the summary's fields
 * (VSC_GROUP_SUMMARY), "instability", "steady", "stats" (docs/output.md).
 * NULL when out of memory; the caller frees with cJSON_Delete(). */
cJSON *cli_json_run(const vsc_config *cfg, const vsc_result *res);

/* Prints obj and a newline; 0, or -1 when out of memory. */
int cli_json_print(FILE *out, const cJSON *obj);

#endif /* VISCODEA_CLI_JSON_OUT_H */
