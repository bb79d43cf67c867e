/* JSON for the commands, built with cJSON. */
#ifndef VISCODEA_CLI_JSON_OUT_H
#define VISCODEA_CLI_JSON_OUT_H

#include <stdio.h>

#include "cJSON.h"
#include "viscodea/viscodea.h"

/* Adds a number that reads back as exactly the same double, or null when
 * v is NaN or infinite (JSON has neither). cJSON's own printer tries 15
 * digits first and keeps them when they are merely within an epsilon of
 * v, which loses the last bit of about one number in ten; this one prints
 * the fewest of 15, 16, 17 digits that round-trip. Returns 0, or -1 when
 * out of memory. */
int cli_json_add_number(cJSON *obj, const char *name, double v);

/* The resolved inputs, nested as in the INI file: {"elastomer": {...},
 * "equilibrium": {...}, "branch.NAME": {...}..., "electrode": {...},
 * "voltage": {...}, "solver": {...}, "geometry": {...}, "circuit": {...}}.
 * Unset values are null. NULL when out of memory. */
cJSON *cli_json_parameters(const vsc_config *cfg);

/* The `viscodea run --json` object (keys in the order docs/cli.md lists).
 * status is vsc_run()'s VSC_OK or VSC_INSTABILITY. NULL when out of
 * memory; the caller frees with cJSON_Delete(). */
cJSON *cli_json_run(const vsc_config *cfg, const vsc_result *res, int status);

/* Prints obj and a newline; 0, or -1 when out of memory. */
int cli_json_print(FILE *out, const cJSON *obj);

#endif /* VISCODEA_CLI_JSON_OUT_H */
