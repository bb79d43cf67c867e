/* Guards against unit slips (docs/cli.md, "Warnings for implausible
 * values"): a value a DE actuator does not have is run as given, never
 * refused, with a warning on stderr ("viscodea: warning: ...") naming the
 * value, the range it is outside and its source. */
#ifndef VISCODEA_CLI_PLAUSIBLE_H
#define VISCODEA_CLI_PLAUSIBLE_H

#include "viscodea/viscodea.h"

/* DE membranes are micrometres to centimetres thick, m. */
#define CLI_THICKNESS_MIN_M 1e-6
#define CLI_THICKNESS_MAX_M 1e-2
/* Below this true field (V/m) no DE actuates measurably: the Maxwell
 * stress eps E^2 is ~40 Pa for VHB (eps = 4.11e-11 F/m), 1e-3 of its
 * shear modulus. */
#define CLI_FIELD_LOW_V_PER_M 1e6
/* Above this true field (V/m) a VHB membrane has broken down: the upper
 * end of the breakdown strengths reported for it in the deformed state. */
#define CLI_FIELD_BREAKDOWN_V_PER_M 300e6

/* A run's expected cost, s, from timings of `viscodea run` on the
 * developers' 2-core machine (docs/cli.md): per cycle 4e-5 s homogeneous,
 * 3e-5 s per element circular, plus for the circular model a first cycle
 * and steady state of 2.2 s (N / 4096)^1.6 (4096 elements 2.2 s, 16384
 * 11 s, 32768 38 s measured). Above CLI_COST_WARN_S: a warning. */
#define CLI_COST_WARN_S 60.0
double cli_expected_cost_s(const vsc_config *cfg);

/* The configuration's own values (the thickness; the expected cost of a
 * run when run_cost is set); ini (may be NULL) locates the line that set
 * them. Returns the number of warnings. */
int cli_warn_config(const vsc_config *cfg, const vsc_ini *ini, int run_cost);

/* The run's fields at the peak (vsc_summary nominal_field, true_field).
 * Returns the number of warnings. */
int cli_warn_fields(const vsc_config *cfg, const vsc_summary *sum);

#endif
