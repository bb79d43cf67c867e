/* Warnings for implausible values: see plausible.h. */
#include "io/plausible.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* "viscodea: warning: FILE:LINE: [section] key = ...: why" for the key. */
static void warn_key(const vsc_ini *ini, const char *key, const char *what) {
  vsc_error err;
  memset(&err, 0, sizeof err);
  vsc_error_set(&err, VSC_ERANGE, key, "%s", what);
  if (ini == NULL) {
    fprintf(stderr, "viscodea: warning: %s: %s\n", key, what);
    return;
  }
  vsc_ini_locate(ini, &err);
  fprintf(stderr, "viscodea: warning: %s\n", err.message);
}

static int warn_cost(const vsc_config *cfg, const vsc_ini *ini);

int cli_warn_config(const vsc_config *cfg, const vsc_ini *ini, int run_cost) {
  const double h = cfg->thickness_m;
  const int n = run_cost ? warn_cost(cfg, ini) : 0;
  if (h >= CLI_THICKNESS_MIN_M && h <= CLI_THICKNESS_MAX_M) {
    return n;
  }
  char what[256];
  snprintf(what, sizeof what,
           "%g m is outside the %g-%g m (micrometre to centimetre) thickness of DE membranes; running it "
           "as given (is it in metres?)",
           h, CLI_THICKNESS_MIN_M, CLI_THICKNESS_MAX_M);
  warn_key(ini, "elastomer.thickness", what);
  return n + 1;
}

double cli_expected_cost_s(const vsc_config *cfg) {
  int cycles = 0;
  if (vsc_config_run_span(cfg, NULL, &cycles, NULL) != VSC_OK) {
    return NAN;
  }
  if (cfg->geometry.shape != VSC_SHAPE_CIRCULAR) {
    return 4e-5 * cycles;
  }
  const double n = cfg->geometry.elements > 0 ? cfg->geometry.elements : 32.0;
  return 3e-5 * n * cycles + 2.2 * pow(n / 4096.0, 1.6);
}

/* "45 s", "12 min", "3.2 h". */
static void rough_duration(char *buf, size_t n, double s) {
  if (s < 120.0) {
    snprintf(buf, n, "%.0f s", s);
  } else if (s < 7200.0) {
    snprintf(buf, n, "%.0f min", s / 60.0);
  } else {
    snprintf(buf, n, "%.2g h", s / 3600.0);
  }
}

static int warn_cost(const vsc_config *cfg, const vsc_ini *ini) {
  const double cost = cli_expected_cost_s(cfg);
  if (!(cost > CLI_COST_WARN_S)) {
    return 0;
  }
  char t[32];
  char what[320];
  rough_duration(t, sizeof t, cost);
  if (cfg->geometry.shape == VSC_SHAPE_CIRCULAR && cfg->geometry.elements > 4096) {
    snprintf(what, sizeof what,
             "%d elements: a run may take about %s (the circular model's cost grows as N^1.6; the default 32 "
             "elements resolve the strain to ~2e-7, docs/circular.md)",
             cfg->geometry.elements, t);
    warn_key(ini, "geometry.elements", what);
  } else {
    snprintf(what, sizeof what, "%d cycles: a run may take about %s", cfg->voltage.cycles, t);
    warn_key(ini, "voltage.cycles", what);
  }
  return 1;
}

int cli_warn_fields(const vsc_config *cfg, const vsc_summary *sum) {
  const double e = sum->true_field_V_per_m;
  if (!isfinite(e) || e == 0.0) {
    return 0; /* no voltage: deliberate */
  }
  if (e < CLI_FIELD_LOW_V_PER_M) {
    const double eps = vsc_config_permittivity_F_per_m(cfg);
    fprintf(stderr,
            "viscodea: warning: the true field at the peak is only %.3g V/m (nominal %.3g V/m): its Maxwell "
            "stress eps E^2 = %.3g Pa is far below any actuation (DE actuators work at 1e7-1e8 V/m); is the "
            "voltage in V and elastomer.thickness in m?\n",
            e, sum->nominal_field_V_per_m, eps * e * e);
    return 1;
  }
  if (e > CLI_FIELD_BREAKDOWN_V_PER_M) {
    fprintf(stderr,
            "viscodea: warning: the true field at the peak, %.3g MV/m (nominal %.3g MV/m), is above the "
            "breakdown strengths reported for VHB in the deformed state (~100-300 MV/m, docs/cli.md): a real "
            "membrane would break down before it\n",
            1e-6 * e, 1e-6 * sum->nominal_field_V_per_m);
    return 1;
  }
  return 0;
}
