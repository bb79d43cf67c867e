/* Human-readable report of a run: what was simulated, a table per cycle,
 * a summary. For people; scripts read --json. */
#ifndef VISCODEA_CLI_REPORT_H
#define VISCODEA_CLI_REPORT_H

#include <stdio.h>

#include "viscodea/viscodea.h"

/* config_path names the input in the heading. */
void cli_report_run(FILE *out, const char *config_path, const vsc_config *cfg, const vsc_result *res);

#endif /* VISCODEA_CLI_REPORT_H */
