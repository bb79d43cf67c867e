/* report.md of the study (vsc_paper_report, paper.h): the parameters, a table per
 * case, each claim of the seed against the model, the "what it would
 * take" studies, homogeneous against circular, the figures. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "paper.h"

static const char *verdict(int agrees) { return agrees ? "**agrees**" : "**does not agree**"; }

/* "0.123456" or "n/a". */
static const char *fmt6(double v, char *buf, size_t n) {
  if (isfinite(v)) {
    snprintf(buf, n, "%.6f", v);
  } else {
    snprintf(buf, n, "n/a");
  }
  return buf;
}

/* The trend of three shifts (at 250, 500, 1000 V/s); "n/a" when one is
 * missing. */
static const char *trend_of(const double shift[3]) {
  for (int r = 0; r < 3; r++) {
    if (!isfinite(shift[r])) {
      return "n/a";
    }
  }
  if (shift[0] > shift[1] && shift[1] > shift[2]) {
    return "decreasing";
  }
  if (shift[0] < shift[1] && shift[1] < shift[2]) {
    return "increasing";
  }
  return "not monotonic";
}

/* The shifts of a row of a grid (NaN where a case failed). */
static const char *grid_trend(const vsc_sweep_row row[3]) {
  const double shift[3] = {row[0].summary.shift, row[1].summary.shift, row[2].summary.shift};
  return trend_of(shift);
}

/* 1 when the case ended at an instability. */
static int unstable(const vsc_sweep_row *r) { return r->status >= 0 && r->instability.occurred; }

static void grid_row(paper_text *fp, const char *param, const vsc_sweep_row row[3]) {
  char b[3][32];
  paper_printf(fp, "| %s |", param);
  for (int r = 0; r < 3; r++) {
    if (row[r].status < 0) {
      paper_printf(fp, " failed |");
    } else if (unstable(&row[r])) {
      paper_printf(fp, " instability |");
    } else {
      paper_printf(fp, " %s |", fmt6(row[r].summary.shift, b[r], sizeof b[r]));
    }
  }
  paper_printf(fp, " %s |\n", grid_trend(row));
}

static void report_parameters(paper_text *fp, const vsc_config *hg) {
  paper_printf(fp, "## Parameters\n\n"
                   "The seed's parameter set, as embedded in the program (`vsc_config_init_seed`; the same values as "
                   "`examples/paper-hydrogel.ini` and `examples/paper-carbon-grease.ini`, which differ only in the "
                   "electrode thickness). SI units.\n\n"
                   "| symbol | meaning | value | source |\n|---|---|---|---|\n");
  paper_printf(fp, "| H0 | elastomer thickness, unstretched | %g m | seed |\n", hg->thickness_m);
  paper_printf(fp,
               "| λp | equibiaxial prestretch | %g | **assumption**: the seed does not state it (docs/model.md) |\n",
               hg->prestretch);
  paper_printf(fp, "| ε | permittivity | %g F/m | seed |\n", hg->permittivity_F_per_m);
  paper_printf(fp, "| μα, Jα | equilibrium spring (%s) | %g Pa, %g | seed |\n",
               vsc_spring_model_name(hg->equilibrium.model), hg->equilibrium.mu_Pa, hg->equilibrium.jlim);
  paper_printf(fp, "| μβ, Jβ, τ | Maxwell branch (%s) | %g Pa, %g, %g s (η = τ μβ) | seed |\n",
               vsc_spring_model_name(hg->branch[0].spring.model), hg->branch[0].spring.mu_Pa, hg->branch[0].spring.jlim,
               hg->branch[0].tau_s);
  paper_printf(fp, "| μγ, Jγ | hydrogel electrode spring (%s), stress-free at λp | %g Pa, %g | seed |\n",
               vsc_spring_model_name(hg->electrode.model), hg->electrode.mu_Pa, hg->electrode.jlim);
  paper_printf(fp, "| H2 | electrode thickness, both layers | %g m (hydrogel), 0 (carbon grease) | seed |\n",
               hg->electrode_thickness_m);
  paper_printf(fp,
               "| V | triangular voltage, 0 → peak → 0 | peaks 3.5 kV and 4 kV; 250, 500, 1000 V/s; %d cycles | "
               "seed |\n",
               hg->voltage.cycles);
  paper_printf(fp, "| | solver | %s, rtol %g, atol %g | library defaults |\n\n", vsc_method_name(hg->solver.method),
               hg->solver.rtol, hg->solver.atol);
}

static void report_cases(paper_text *fp, const vsc_paper *p) {
  paper_printf(fp, "## Results per case\n\n"
                   "Areal strain (λ/λp)² − 1 (dimensionless). *Max*: the maximum of the continuous solution over a "
                   "cycle; *steady*: the periodic steady state, computed directly as the fixed point of the one-cycle "
                   "map; *shift*: steady max − first-cycle max (the seed's definition); the seed measured over 30 "
                   "cycles, so cycle-30 max − first max is listed too. `viscodea run PRESET --set voltage.peak=… "
                   "--set voltage.ramp=… --json` gives the same numbers.\n\n"
                   "| case | electrode | peak [V] | ramp [V/s] | period [s] | first max | cycle-30 max | steady max | "
                   "steady residual | shift | cycle-30 − first |\n"
                   "|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int i = 0; i < PAPER_N_CASES; i++) {
    const vsc_result *r = p->run[i].res;
    char b[6][32];
    const double first = vsc_result_first_max_strain(r), last = vsc_result_last_max_strain(r);
    paper_printf(fp, "| %s | %s | %g | %g | %g | %s | %s | %s | %s | %s | %s |\n", paper_cases[i].pub.id,
                 paper_cases[i].pub.electrode, paper_cases[i].pub.peak_V, paper_cases[i].pub.ramp_V_per_s,
                 vsc_config_period_s(&p->run[i].cfg), fmt6(first, b[0], 32), fmt6(last, b[1], 32),
                 fmt6(paper_steady_max(r), b[2], 32), fmt6(paper_steady_residual(r), b[3], 32),
                 fmt6(vsc_result_shift(r), b[4], 32), fmt6(last - first, b[5], 32));
  }
  paper_putc(fp, '\n');
  for (int i = 0; i < PAPER_N_CASES; i++) {
    const vsc_result *r = p->run[i].res;
    const double gap = paper_steady_max(r) - vsc_result_last_max_strain(r);
    const double shift = vsc_result_shift(r);
    if (isfinite(gap) && isfinite(shift) && fabs(gap) > 0.01 * fabs(shift)) {
      paper_printf(fp,
                   "- %s: after %d cycles the maximum is still %.4f below the steady state (%.0f%% of the "
                   "shift): 30 cycles do not reach it.\n",
                   paper_cases[i].pub.id, vsc_result_n_cycles(r), gap, 100.0 * gap / shift);
    }
    if (p->run[i].status == VSC_INSTABILITY) {
      paper_printf(fp, "- %s: the run ended at an electromechanical instability in cycle %d.\n", paper_cases[i].pub.id,
                   vsc_result_instability(r)->cycle);
    }
  }
  paper_putc(fp, '\n');
}

/* v rounded to two decimals, the precision of the seed's quoted shifts. */
static double round2(double v) { return round(100.0 * v) / 100.0; }

/* Claim 1: max and residual strain grow with the cycle number and settle. */
static int claim_growth(const vsc_result *r, char *detail, size_t n) {
  const int nc = vsc_result_n_cycles(r);
  int grow = nc >= 2;
  for (int i = 1; i < nc; i++) {
    grow = grow && vsc_result_cycle(r, i)->max_strain >= vsc_result_cycle(r, i - 1)->max_strain &&
           vsc_result_cycle(r, i)->residual_strain >= vsc_result_cycle(r, i - 1)->residual_strain;
  }
  /* settled: the last cycle's increment is below 1% of the first one's */
  const double inc1 = nc >= 2 ? vsc_result_cycle(r, 1)->max_strain - vsc_result_cycle(r, 0)->max_strain : NAN;
  const double incl = nc >= 2 ? vsc_result_cycle(r, nc - 1)->max_strain - vsc_result_cycle(r, nc - 2)->max_strain : NAN;
  const int settle = isfinite(paper_steady_max(r)) && incl < 0.01 * inc1;
  snprintf(detail, n,
           "max %.4f (cycle 1) → %.4f (cycle %d), steady %.4f; residual %.4f → %.4f, steady %.4f; both grow "
           "monotonically: %s; the increment per cycle falls from %.2g to %.2g",
           vsc_result_first_max_strain(r), vsc_result_last_max_strain(r), nc, paper_steady_max(r),
           vsc_result_cycle(r, 0)->residual_strain, vsc_result_cycle(r, nc - 1)->residual_strain,
           paper_steady_residual(r), grow ? "yes" : "no", inc1, incl);
  return grow && settle;
}

static void report_claims(paper_text *fp, const vsc_paper *p) {
  const vsc_result *hg = paper_result_of(p, "hydrogel-4kV-250");
  const double hg_st = paper_steady_max(hg);
  const double cg_st = paper_steady_max(paper_result_of(p, "carbon-grease-4kV-250"));
  const double cg35_st = paper_steady_max(paper_result_of(p, "carbon-grease-3.5kV-250"));
  const char *cg_ids[3] = {"carbon-grease-4kV-250", "carbon-grease-4kV-500", "carbon-grease-4kV-1000"};
  const char *hg_ids[3] = {"hydrogel-4kV-250", "hydrogel-4kV-500", "hydrogel-4kV-1000"};
  double cg_shift[3], hg_shift[3], cg30[3], hg30[3];
  for (int r = 0; r < 3; r++) {
    const vsc_result *rc = paper_result_of(p, cg_ids[r]), *rh = paper_result_of(p, hg_ids[r]);
    cg_shift[r] = vsc_result_shift(rc);
    hg_shift[r] = vsc_result_shift(rh);
    cg30[r] = vsc_result_last_max_strain(rc) - vsc_result_first_max_strain(rc);
    hg30[r] = vsc_result_last_max_strain(rh) - vsc_result_first_max_strain(rh);
  }
  char detail[512];
  paper_printf(fp, "## The seed's claims against the model\n\n"
                   "Each claim the seed makes about its Fig. 2 and Fig. 3, the model's numbers from this run, and a "
                   "verdict. Nothing was "
                   "tuned.\n\n"
                   "| # | the seed claims | the model computes | verdict |\n|---|---|---|---|\n");
  const int c1 = claim_growth(hg, detail, sizeof detail);
  paper_printf(fp,
               "| 1 | Fig. 2 (hydrogel, 4 kV, 250 V/s): residual and maximum strain grow with the cycle number and "
               "settle to steady values | %s | %s |\n",
               detail, verdict(c1));
  paper_printf(fp,
               "| 2 | Fig. 3(a): the steady max strain with hydrogel at 4 kV is less than half of that with carbon "
               "grease at 4 kV | hydrogel %.4f, carbon grease %.4f: ratio %.3f (the claim needs < 0.5) | %s |\n",
               hg_st, cg_st, hg_st / cg_st, verdict(hg_st < 0.5 * cg_st));
  paper_printf(fp,
               "| 3 | Fig. 3(a): ... and less than with carbon grease at 3.5 kV | hydrogel 4 kV %.4f, carbon grease "
               "3.5 kV %.4f | %s |\n",
               hg_st, cg35_st, verdict(hg_st < cg35_st));
  int dec = cg_shift[0] > cg_shift[1] && cg_shift[1] > cg_shift[2];
  /* magnitude: the seed gives two decimals, so the model agrees when it
   * rounds to the same two decimals */
  int mag = 1;
  for (int r = 0; r < 3; r++) {
    mag = mag && round2(cg_shift[r]) == round2(paper_seed_cg_shift[r]);
  }
  paper_printf(fp,
               "| 4 | Fig. 3(b): carbon grease, 4 kV: shifts %.2f, %.2f, %.2f at 250, 500, 1000 V/s (decreasing) | "
               "shifts %.3f, %.3f, %.3f (cycle 30 − first: %.3f, %.3f, %.3f): %s; %.0f%%, %.0f%%, %.0f%% of the "
               "measured values | %s: magnitude %s (criterion: equal at the seed's two decimals), trend %s |\n",
               paper_seed_cg_shift[0], paper_seed_cg_shift[1], paper_seed_cg_shift[2], cg_shift[0], cg_shift[1],
               cg_shift[2], cg30[0], cg30[1], cg30[2], trend_of(cg_shift), 100 * cg_shift[0] / paper_seed_cg_shift[0],
               100 * cg_shift[1] / paper_seed_cg_shift[1], 100 * cg_shift[2] / paper_seed_cg_shift[2],
               verdict(dec && mag), mag ? "agrees" : "does not", dec ? "agrees" : "does not");
  /* hydrogel: magnitude within the seed's band read to +-0.005; "roughly
   * independent": a spread (max - min) below 20% of the smallest */
  int in_band = 1;
  double lo = INFINITY, hi = -INFINITY;
  for (int r = 0; r < 3; r++) {
    in_band = in_band && round2(hg_shift[r]) >= round2(paper_seed_hg_shift_band[0]) &&
              round2(hg_shift[r]) <= round2(paper_seed_hg_shift_band[1]);
    lo = fmin(lo, hg_shift[r]);
    hi = fmax(hi, hg_shift[r]);
  }
  /* "roughly independent": a spread no wider than the seed's own band */
  const double band_spread = (paper_seed_hg_shift_band[1] - paper_seed_hg_shift_band[0]) / paper_seed_hg_shift_band[0];
  const int flat = (hi - lo) / lo <= band_spread;
  const char *v5 = (in_band && flat) ? "**agrees**" : (in_band || flat) ? "**partly**" : "**does not agree**";
  paper_printf(fp,
               "| 5 | Fig. 3(c): hydrogel, 4 kV: shifts about %.2f–%.2f, roughly independent of the ramp rate | "
               "shifts %.3f, %.3f, %.3f at 250, 500, 1000 V/s (cycle 30 − first: %.3f, %.3f, %.3f): %s by %.0f%% "
               "from 250 to 1000 V/s | %s: magnitude %s (criterion: within the band at the seed's two decimals), "
               "independence %s (criterion: a spread (max − min)/min no wider than the seed's band, %.0f%%) |\n",
               paper_seed_hg_shift_band[0], paper_seed_hg_shift_band[1], hg_shift[0], hg_shift[1], hg_shift[2], hg30[0],
               hg30[1], hg30[2], hg_shift[2] > hg_shift[0] ? "rising" : "falling",
               100 * fabs(hg_shift[2] - hg_shift[0]) / lo, v5, in_band ? "agrees" : "does not",
               flat ? "agrees" : "does not", 100.0 * band_spread);
  paper_printf(fp, "| 6 | good model–experiment agreement for hydrogel and for carbon grease up to 3.5 kV; the carbon "
                   "grease 4 kV discrepancy is due to the constant-σp approximation | the seed's measured curves are "
                   "not available to this program (only the values quoted in its text); the circular boundary-value "
                   "problem that would test the σp explanation is not part of this comparison | **not checked** |\n\n");
}

static void report_bisection(paper_text *fp, const char *what, const vsc_paper_bisection *b, double seed_value,
                             double scale, const char *unit) {
  if (isfinite(b->value)) {
    paper_printf(fp, " %.3g %s (%.1f× the seed's; steady max %.4f, %d runs) |", b->value * scale, unit,
                 b->value / seed_value, b->achieved_max_strain, b->runs);
  } else {
    paper_printf(fp, " not found: %s |", b->note);
  }
  (void)what;
}

/* Claims 2 and 3: the electrode stiffness (modulus, thickness) the
 * hydrogel case would need, by bisection. */
static void report_hydrogel_study(paper_text *fp, const vsc_paper *p, const vsc_config *hgp) {
  const vsc_config hg = *hgp;
  const double lp = hg.prestretch;
  const double weight = hg.electrode_thickness_m * lp * lp / hg.thickness_m; /* phi2/phi1 */
  const double mu_sum = hg.equilibrium.mu_Pa + hg.branch[0].spring.mu_Pa;
  paper_printf(fp,
               "### Claims 2 and 3: the hydrogel barely constrains the membrane in the model\n\n"
               "In the force balance (1') divided by φ1, the electrode enters as (φ2/φ1) σγ with φ2/φ1 = H2 λp²/H0 "
               "= %g: its small-strain weight is %g × %g Pa = %.3g kPa, against μα + μβ = %.3g kPa for the "
               "elastomer. So the hydrogel lowers the steady max strain only from %.4f to %.4f. The stiffness it "
               "would need, found by bisection on the steady max strain of the hydrogel case (4 kV, 250 V/s), one "
               "parameter at a time:\n\n",
               weight, weight, hg.electrode.mu_Pa, weight * hg.electrode.mu_Pa / 1e3, mu_sum / 1e3,
               paper_steady_max(paper_result_of(p, "carbon-grease-4kV-250")),
               paper_steady_max(paper_result_of(p, "hydrogel-4kV-250")));
  paper_printf(fp,
               "| target steady max strain | electrode modulus μγ (H2 = %g mm) | electrode thickness H2 (μγ = %g Pa) "
               "|\n|---|---|---|\n",
               hg.electrode_thickness_m * 1e3, hg.electrode.mu_Pa);
  paper_printf(fp, "| %.4f: half of carbon grease at 4 kV (claim 2) |", p->target_half);
  report_bisection(fp, "mu", &p->bis[BIS_MU_HALF], hg.electrode.mu_Pa, 1e-3, "kPa");
  report_bisection(fp, "h2", &p->bis[BIS_H2_HALF], hg.electrode_thickness_m, 1e3, "mm");
  paper_printf(fp, "\n| %.4f: carbon grease at 3.5 kV (claim 3) |", p->target_35);
  report_bisection(fp, "mu", &p->bis[BIS_MU_35], hg.electrode.mu_Pa, 1e-3, "kPa");
  report_bisection(fp, "h2", &p->bis[BIS_H2_35], hg.electrode_thickness_m, 1e3, "mm");
  paper_printf(fp,
               "\n\nFor small strains only the product H2 μγ matters (the electrode's weight above), so both routes "
               "need the same factor: an electrode about %.0f times stiffer or thicker than the seed's (μγ = %g Pa, "
               "H2 = %g mm) would give the seed's Fig. 3(a) in this model (claim 2); about %.0f times for claim 3. "
               "Whether the seed's hydrogel is stiffer than the quoted 0.6 kPa, or constrains the membrane by some "
               "other means (adhesion, its own viscoelasticity), cannot be told from here.\n\n",
               p->bis[BIS_MU_HALF].value / hg.electrode.mu_Pa, hg.electrode.mu_Pa, hg.electrode_thickness_m * 1e3,
               p->bis[BIS_MU_35].value / hg.electrode.mu_Pa);
}

/* What the tau and prestretch grids say: the model's scaling in tau / T,
 * the shift's monotone growth, its largest value, and whether any row
 * falls with the ramp rate (any_dec) as the seed measured. */
static void report_grid_verdict(paper_text *fp, const vsc_paper *p, double best, int any_dec) {
  /* The model's only time scales are tau and the period T = 2 peak / ramp,
   * so the shift can depend on them only through tau / T: check it on the
   * sweep (tau at 500 V/s against 2 tau at 250 V/s) before saying so. */
  double scaling_err = 0.0;
  int monotone = 1;
  double ceiling = -INFINITY;
  for (int i = 0; i < PAPER_N_TAU; i++) {
    if (i + 1 < PAPER_N_TAU && paper_sweep_tau_s[i + 1] == 2.0 * paper_sweep_tau_s[i]) {
      scaling_err = fmax(scaling_err, fabs(p->tau[i][1].summary.shift - p->tau[i + 1][0].summary.shift));
    }
    for (int r = 0; r < 3; r++) {
      ceiling = fmax(ceiling, p->tau[i][r].summary.shift);
    }
  }
  /* ordered by tau * ramp: rows double tau, columns double the ramp */
  for (int i = 0; i < PAPER_N_TAU; i++) {
    if (i > 0 && !(p->tau[i][0].summary.shift > p->tau[i - 1][0].summary.shift)) {
      monotone = 0;
    }
    for (int r = 1; r < 3; r++) {
      monotone = monotone && p->tau[i][r].summary.shift > p->tau[i][r - 1].summary.shift;
    }
  }
  paper_printf(fp, "\n");
  if (isfinite(scaling_err) && scaling_err < 1e-6) {
    paper_printf(fp,
                 "The τ table shows the model's scaling: its only time scales are τ and the period T = 2 × peak / "
                 "ramp, so the shift depends on them only through τ/T (the entry at τ and 500 V/s equals the one at "
                 "2τ and 250 V/s, %s). ",
                 scaling_err > 0.0 ? "to within 1e-6" : "to the last digit");
  }
  if (monotone) {
    paper_printf(fp,
                 "Over the whole sweep the shift grows monotonically with τ/T, up to %.3f at the largest τ/T swept; ",
                 ceiling);
  }
  paper_printf(fp, "the largest shift at 250 V/s in either sweep is %.3f, against the seed's %.2f. ", best,
               paper_seed_cg_shift[0]);
  if (!any_dec) {
    paper_printf(fp,
                 "No value in either sweep makes the shift fall with the ramp rate. With the seed's moduli, a single "
                 "Maxwell branch reproduces neither the magnitude nor the trend of Fig. 3(b) for any τ or λp swept. "
                 "The explanation has to lie outside this model: the seed itself blames its carbon-grease 4 kV "
                 "discrepancy on the constant-σp approximation, which only the circular boundary-value problem "
                 "removes; other candidates are relaxation that does not follow the single linear dashpot (a "
                 "stress-dependent viscosity, several branches with other moduli). This report cannot tell which.\n\n");
  } else {
    paper_printf(fp, "Some rows make the shift fall with the ramp rate (marked \"decreasing\"); none reaches the "
                     "measured magnitude.\n\n");
  }
}

static void report_studies(paper_text *fp, const vsc_paper *p) {
  vsc_config hg;
  vsc_config_init_seed(&hg, VSC_SEED_HYDROGEL);
  paper_printf(fp, "## What would explain the disagreements (what it would take, not tuned results)\n\n"
                   "These runs change one parameter at a time away from the seed's values to find what the model would "
                   "need to reproduce a claim. They are answers to \"what would it take\", not fits: the seed's values "
                   "stay the model's parameters everywhere else in this report.\n\n");
  report_hydrogel_study(fp, p, &hg);
  paper_printf(fp,
               "### Claim 4: the carbon-grease shift and the ramp rate\n\n"
               "The seed measured %.2f, %.2f, %.2f at 250, 500, 1000 V/s. Shift (steady − first max) of carbon "
               "grease at 4 kV with the relaxation time τ changed (all else the seed's):\n\n"
               "| τ [s] | 250 V/s | 500 V/s | 1000 V/s | trend |\n|---|---|---|---|---|\n",
               paper_seed_cg_shift[0], paper_seed_cg_shift[1], paper_seed_cg_shift[2]);
  double best = -INFINITY;
  int any_dec = 0;
  char param[32];
  for (int i = 0; i < PAPER_N_TAU; i++) {
    snprintf(param, sizeof param, "%g%s", paper_sweep_tau_s[i],
             paper_sweep_tau_s[i] == hg.branch[0].tau_s ? " (seed)" : "");
    grid_row(fp, param, p->tau[i]);
    best = fmax(best, p->tau[i][0].summary.shift);
    any_dec |= strcmp(grid_trend(p->tau[i]), "decreasing") == 0;
  }
  paper_printf(fp, "\nWith the prestretch λp changed (the seed does not state it):\n\n"
                   "| λp | 250 V/s | 500 V/s | 1000 V/s | trend |\n|---|---|---|---|---|\n");
  for (int i = 0; i < PAPER_N_LP; i++) {
    snprintf(param, sizeof param, "%g%s", paper_sweep_prestretch[i],
             paper_sweep_prestretch[i] == hg.prestretch ? " (assumed)" : "");
    grid_row(fp, param, p->lp[i]);
    if (!unstable(&p->lp[i][0])) {
      best = fmax(best, p->lp[i][0].summary.shift);
    }
    any_dec |= strcmp(grid_trend(p->lp[i]), "decreasing") == 0;
  }
  int any_instability = 0;
  for (int i = 0; i < PAPER_N_LP; i++) {
    for (int r = 0; r < 3; r++) {
      any_instability |= unstable(&p->lp[i][r]);
    }
  }
  if (any_instability) {
    paper_printf(fp, "\n\"instability\": the run ends at an electromechanical instability (a fold of the equilibrium "
                     "branch) before a steady state exists.\n");
  }
  report_grid_verdict(fp, p, best, any_dec);
}

/* Homogeneous against circular (docs/circular.md). */
static void report_circular(paper_text *fp, const vsc_paper *p) {
  static const char *const pairs[][2] = {
      {"carbon-grease-3.5kV-250", "circular-carbon-grease-3.5kV-250"},
      {"carbon-grease-4kV-250", "circular-carbon-grease-4kV-250"},
      {"hydrogel-4kV-250", "circular-hydrogel-4kV-250"},
      {"carbon-grease-4kV-250", "circular-ring100-carbon-grease-4kV-250"},
  };
  paper_printf(fp,
               "## Homogeneous against circular\n\n"
               "The seed blames its carbon-grease 4 kV discrepancy on the constant-σp approximation of the "
               "homogeneous model. `geometry.shape = circular` removes it: the membrane is a radial boundary-value "
               "problem, an electroded disc inside a passive prestretched annulus on a rigid ring, with a viscous "
               "state at every radius (docs/circular.md). **The seed gives no geometry: an electrode radius of "
               "%g mm and a ring radius of %g mm in the prestretched state are assumed** (a ring of %g mm in the "
               "last row, to show how much the answer depends on it). Strain: of the electroded disc, "
               "(r(A)/(λp A))² − 1, as the seed measured it.\n\n"
               "| case | homogeneous first max | circular first max | homogeneous steady max | circular steady max "
               "| homogeneous shift | circular shift |\n|---|---|---|---|---|---|---|\n",
               1e3 * CIRC_ELECTRODE_M, 1e3 * CIRC_RING_M, 1e3 * CIRC_WIDE_RING_M);
  const size_t np = sizeof pairs / sizeof pairs[0];
  for (size_t k = 0; k < np; k++) {
    const vsc_result *h = paper_result_of(p, pairs[k][0]);
    const vsc_result *c = paper_result_of(p, pairs[k][1]);
    char b[6][32];
    paper_printf(fp, "| %s | %s | %s | %s | %s | %s | %s |\n", pairs[k][1],
                 fmt6(vsc_result_first_max_strain(h), b[0], 32), fmt6(vsc_result_first_max_strain(c), b[1], 32),
                 fmt6(paper_steady_max(h), b[2], 32), fmt6(paper_steady_max(c), b[3], 32),
                 fmt6(vsc_result_shift(h), b[4], 32), fmt6(vsc_result_shift(c), b[5], 32));
  }
  const vsc_result *h4 = paper_result_of(p, "carbon-grease-4kV-250");
  const vsc_result *c4 = paper_result_of(p, "circular-carbon-grease-4kV-250");
  const vsc_result *w4 = paper_result_of(p, "circular-ring100-carbon-grease-4kV-250");
  const vsc_result *ch = paper_result_of(p, "circular-hydrogel-4kV-250");
  const double sh = vsc_result_shift(h4), sc = vsc_result_shift(c4), sw = vsc_result_shift(w4);
  paper_printf(fp, "\nWhat it says about the seed's carbon-grease 4 kV discrepancy (measured shift %.2f at 250 V/s): ",
               paper_seed_cg_shift[0]);
  if (isfinite(sh) && isfinite(sc) && isfinite(sw)) {
    const int closer = fabs(sc - paper_seed_cg_shift[0]) < fabs(sh - paper_seed_cg_shift[0]);
    paper_printf(fp,
                 "the circular membrane gives a shift of %.3f (ring %g mm) and %.3f (ring %g mm) against the "
                 "homogeneous model's %.3f, %s the measured value. ",
                 sc, 1e3 * CIRC_RING_M, sw, 1e3 * CIRC_WIDE_RING_M, sh, closer ? "closer to" : "further from");
    if (!closer) {
      paper_printf(fp,
                   "The passive annulus holds the disc back: the actuated strain and its creep both shrink%s. "
                   "Replacing the constant-σp load by the annulus "
                   "therefore does not explain the large shift the seed measured with carbon grease at 4 kV; with "
                   "the seed's moduli and one Maxwell branch, the discrepancy must come from elsewhere (see the "
                   "studies above). ",
                   sw > sc ? ", and the more the smaller the ring" : "");
    }
  } else {
    paper_printf(fp, "a shift is missing (a run ended early or found no steady state): see the table. ");
  }
  paper_printf(fp,
               "Hydrogel against carbon grease, circular, 4 kV: steady max %.4f against %.4f.\n\n"
               "The electroded disc deforms homogeneously (equibiaxially, with uniform dashpot stretches), so its "
               "strain is that of a homogeneous membrane whose load is the annulus's reaction instead of a dead "
               "load; the stretch is inhomogeneous only in the annulus. Reproduce one row: `viscodea run "
               "examples/paper-carbon-grease.ini --set geometry.shape=circular --set "
               "geometry.electrode_radius=0.01 --set geometry.ring_radius=0.03 --json --profiles profiles.csv`.\n\n",
               paper_steady_max(ch), paper_steady_max(c4));
}

/* The four metrics of a row of the published-model table: first max,
 * cycle-30 max, steady max, shift (steady - first); from a sweep row, or
 * from a case's result when row is NULL. 0, or -1 (with why) when the run
 * failed or ended at an instability. */
static int published_metrics(const vsc_sweep_row *row, const vsc_result *res, double m[4], const char **why) {
  if (row != NULL) {
    if (row->status < 0 || row->instability.occurred) {
      *why = row->status < 0 ? "failed" : "instability";
      return -1;
    }
    m[0] = row->summary.first_max_strain;
    m[1] = row->summary.last_max_strain;
    m[2] = row->summary.steady_max_strain;
    m[3] = row->summary.shift;
    return 0;
  }
  m[0] = vsc_result_first_max_strain(res);
  m[1] = vsc_result_last_max_strain(res);
  m[2] = paper_steady_max(res);
  m[3] = vsc_result_shift(res);
  return 0;
}

static void published_row(paper_text *fp, const char *model, const char *electrode, double ramp,
                          const vsc_sweep_row *row, const vsc_result *res) {
  double m[4];
  const char *why = "";
  if (published_metrics(row, res, m, &why) != 0) {
    paper_printf(fp, "| %s | %s | %g | %s | | | | |\n", model, electrode, ramp, why);
    return;
  }
  char b[5][32];
  paper_printf(fp, "| %s | %s | %g | %s | %s | %s | %s | %s |\n", model, electrode, ramp, fmt6(m[0], b[0], 32),
               fmt6(m[1], b[1], 32), fmt6(m[2], b[2], 32), fmt6(m[3], b[3], 32), fmt6(m[1] - m[0], b[4], 32));
}

/* The seed's carbon-grease (e = 0) or hydrogel (e = 1) 4 kV cases. */
static const char *const seed_ids[2][3] = {{"carbon-grease-4kV-250", "carbon-grease-4kV-500", "carbon-grease-4kV-1000"},
                                           {"hydrogel-4kV-250", "hydrogel-4kV-500", "hydrogel-4kV-1000"}};
static const char *const pub_electrodes[2] = {"carbon grease", "hydrogel"};

static void seed_shifts(const vsc_paper *p, int e, double s30[3], double shift[3]) {
  for (int r = 0; r < 3; r++) {
    const vsc_result *res = paper_result_of(p, seed_ids[e][r]);
    s30[r] = vsc_result_last_max_strain(res) - vsc_result_first_max_strain(res);
    shift[r] = vsc_result_shift(res);
  }
}

/* The section's table: the seed's model, Wang et al.'s at both
 * prestretches, the measured shifts. */
static void published_table(paper_text *fp, const vsc_paper *p, const vsc_config *w) {
  paper_printf(fp,
               "## A published multi-branch VHB model\n\n"
               "Claim 4 is what the seed's one-branch model cannot produce. Can a published multi-branch model of "
               "VHB 4910? The set of Wang et al. (2016), as Stewart & Anand's FEniCS example DV06 uses it "
               "(`examples/vhb4910-wang2016.ini`): an equilibrium spring of model `%s` (μ = %g Pa, λL = %g) and three "
               "finite-linear branches (G = %g, %g, %g Pa; τ = %g, %g, %g s; docs/model.md), εr = %g, at its "
               "published prestretch λp = %g and at the seed's assumed %g, on the seed's experiment: %g mm film, "
               "%g V triangle, %d cycles, carbon grease, and the seed's hydrogel layer for the hydrogel rows. "
               "Nothing is fitted. *Shift*: steady max − first max (the seed's definition); *cycle-30 − first*: "
               "over the 30 cycles the seed measured.\n\n"
               "| model | electrode | ramp [V/s] | first max | cycle-30 max | steady max | shift | cycle-30 − first |\n"
               "|---|---|---|---|---|---|---|---|\n",
               vsc_spring_model_name(w->equilibrium.model), w->equilibrium.mu_Pa, w->equilibrium.lambda_lock,
               w->branch[0].spring.mu_Pa, w->branch[1].spring.mu_Pa, w->branch[2].spring.mu_Pa, w->branch[0].tau_s,
               w->branch[1].tau_s, w->branch[2].tau_s, w->relative_permittivity, paper_pub_prestretch[0],
               p->run[0].cfg.prestretch, 1e3 * w->thickness_m, w->voltage.peak_V, w->voltage.cycles);
  char model[64];
  snprintf(model, sizeof model, "seed (λp = %g)", p->run[0].cfg.prestretch);
  for (int e = 0; e < 2; e++) {
    for (int r = 0; r < 3; r++) {
      published_row(fp, model, pub_electrodes[e], paper_ramps_V_per_s[r], NULL, paper_result_of(p, seed_ids[e][r]));
    }
  }
  for (int l = 0; l < PAPER_N_PUB_LP; l++) {
    snprintf(model, sizeof model, "Wang et al. (λp = %g)", paper_pub_prestretch[l]);
    for (int e = 0; e < 2; e++) {
      for (int r = 0; r < 3; r++) {
        published_row(fp, model, pub_electrodes[e], paper_ramps_V_per_s[r], &p->pub[l][e][r], NULL);
      }
    }
  }
  paper_printf(fp,
               "| **measured (seed)** | carbon grease | 250, 500, 1000 | | | | | **%.2f, %.2f, %.2f** |\n"
               "| **measured (seed)** | hydrogel | 250, 500, 1000 | | | | | ≈ %.2f–%.2f |\n\n",
               paper_seed_cg_shift[0], paper_seed_cg_shift[1], paper_seed_cg_shift[2], paper_seed_hg_shift_band[0],
               paper_seed_hg_shift_band[1]);
}

/* 1 when three 30-cycle shifts reproduce the measured carbon-grease ones:
 * falling with the ramp rate, each within 0.05 of the measured. */
static int reproduces_cg(const double s30[3]) {
  int close = 1;
  for (int r = 0; r < 3; r++) {
    close &= fabs(s30[r] - paper_seed_cg_shift[r]) <= 0.05;
  }
  return close && strcmp(trend_of(s30), "decreasing") == 0;
}

/* λ̄/λL of the equibiaxial membrane at prestretch lp and areal strain s
 * ((λ/λp)² − 1), λ̄ = sqrt(I1/3): how close an Arruda-Boyce spring is to
 * locking (1). */
static double lock_fraction(double lp, double s, double lambda_lock) {
  const double l2 = lp * lp * (1.0 + s);
  return sqrt((2.0 * l2 + 1.0 / (l2 * l2)) / 3.0) / lambda_lock;
}

/* The carbon-grease trends and the verdict. */
static void published_verdict(paper_text *fp, const vsc_paper *p, const vsc_config *w) {
  double s30[3], shift[3];
  seed_shifts(p, 0, s30, shift);
  int any = reproduces_cg(s30);
  paper_printf(fp,
               "Carbon grease against the ramp rate (measured cycle-30 − first: %.2f, %.2f, %.2f, decreasing): the "
               "seed's model: %.3f, %.3f, %.3f (%s; shift %s)",
               paper_seed_cg_shift[0], paper_seed_cg_shift[1], paper_seed_cg_shift[2], s30[0], s30[1], s30[2],
               trend_of(s30), trend_of(shift));
  for (int l = 0; l < PAPER_N_PUB_LP; l++) {
    paper_row_shifts(p->pub[l][0], s30, shift);
    any |= reproduces_cg(s30);
    paper_printf(fp, "; Wang et al. at λp = %g: %.3f, %.3f, %.3f (%s; shift %s)", paper_pub_prestretch[l], s30[0],
                 s30[1], s30[2], trend_of(s30), trend_of(shift));
  }
  const vsc_sweep_row *own = p->pub[0][0], *hg = p->pub[0][1], *lp3 = p->pub[1][0];
  paper_row_shifts(own, s30, shift);
  const double lp4_max = own[0].summary.steady_max_strain, lp3_max = lp3[0].summary.steady_max_strain;
  paper_printf(fp,
               ".\n\n**What it shows.** %s At its own prestretch the published model strains the film far more "
               "than the seed's model (first max %.3f against %.3f at 250 V/s) and creeps little: its carbon-grease "
               "30-cycle shifts are %.0f%%, %.0f%%, %.0f%% of the measured ones and %s with the ramp rate; with the "
               "hydrogel layer its shifts go from %.3f to %.3f (the seed measured about %.2f–%.2f, roughly "
               "constant). At the seed's assumed prestretch λp = %g its shifts are large (%.3f at 250 V/s) and %s, "
               "on strains %.1f times the seed's model's (steady max %.3f): the film is further from the "
               "Arruda-Boyce spring's stiffening (λ̄/λL = %.2f at that maximum, against %.2f at λp = %g) and "
               "strains and creeps more.\n\n",
               any ? "A model here reproduces the measured carbon-grease shifts (within 0.05, falling)."
                   : "No: neither the seed's one branch nor the published three reproduces the measured carbon-grease "
                     "shifts (criterion: falling with the ramp rate and within 0.05 of each).",
               own[0].summary.first_max_strain, vsc_result_first_max_strain(paper_result_of(p, seed_ids[0][0])),
               100 * s30[0] / paper_seed_cg_shift[0], 100 * s30[1] / paper_seed_cg_shift[1],
               100 * s30[2] / paper_seed_cg_shift[2], trend_of(s30), hg[0].summary.shift, hg[2].summary.shift,
               paper_seed_hg_shift_band[0], paper_seed_hg_shift_band[1], paper_pub_prestretch[1], lp3[0].summary.shift,
               grid_trend(lp3), lp3_max / paper_steady_max(paper_result_of(p, seed_ids[0][0])), lp3_max,
               lock_fraction(paper_pub_prestretch[1], lp3_max, w->equilibrium.lambda_lock),
               lock_fraction(paper_pub_prestretch[0], lp4_max, w->equilibrium.lambda_lock), paper_pub_prestretch[0]);
}

/* Why, and what a falling shift would take: the seed's model with a slow
 * branch. */
static void published_slow(paper_text *fp, const vsc_paper *p) {
  paper_printf(fp,
               "**Why no such model can.** At small strain a model of springs and branches is a linear viscoelastic "
               "solid: its strain is a sum of first-order lags (retardation times θk) of the electrostatic stress. "
               "From rest, the steady shift is then about Σ ΔJk ek(0) e^(−T/(2θk)) and the 30-cycle shift about "
               "Σ ΔJk ek(0) (e^(−T/(2θk)) − e^(−29.5T/θk)), ek(0) ≥ 0 the limit cycle's lag at the cycle start. A "
               "faster ramp is a shorter period T: every term of the steady shift grows, whatever the moduli and "
               "times. The 30-cycle shift can fall only through retardation times longer than the test (θk ≳ 30T: "
               "960 s at 250 V/s, 240 s at 1000 V/s), whose creep in 30 cycles grows in proportion to the time "
               "since the start. The published set's retardation times are all below 100 s (docs/paper.md gives the "
               "derivation and the times).\n\n"
               "**What a falling shift would take.** A branch slower than the test. The seed's model with one more "
               "finite-linear branch `[branch.slow]` of G = %g Pa (carbon grease, 4 kV, 30 cycles):\n\n"
               "| slow branch τ [s] | cycle-30 − first: 250 V/s | 500 V/s | 1000 V/s | trend | shift: 250 V/s | "
               "500 V/s | 1000 V/s | trend |\n|---|---|---|---|---|---|---|---|---|\n",
               PAPER_SLOW_MU_PA);
  double best = 0.0;
  for (int i = 0; i < PAPER_N_SLOW; i++) {
    double s30[3], shift[3];
    char b[6][32];
    paper_row_shifts(p->slow[i], s30, shift);
    best = fmax(best, s30[0]);
    paper_printf(fp, "| %g | %s | %s | %s | %s | %s | %s | %s | %s |\n", paper_slow_tau_s[i], fmt6(s30[0], b[0], 32),
                 fmt6(s30[1], b[1], 32), fmt6(s30[2], b[2], 32), trend_of(s30), fmt6(shift[0], b[3], 32),
                 fmt6(shift[1], b[4], 32), fmt6(shift[2], b[5], 32), trend_of(shift));
  }
  paper_printf(fp,
               "\nThe direction, at %.0f%% of the size at 250 V/s: the measured %.2f would need a much larger slow "
               "compliance, which only a fit to the seed's measured curves (not available to this program) could "
               "fix. Mechanisms outside these models (a stress-dependent viscosity, softening in the first cycles, "
               "heating) are candidates too. fig5 draws the carbon-grease shifts. Reproduce:\n\n"
               "```sh\nviscodea sweep examples/vhb4910-wang2016.ini --vary elastomer.prestretch=4,3 "
               "--vary electrode.thickness=0,0.5e-3 \\\n  --vary voltage.ramp=250,500,1000 --set electrode.mu=600 "
               "--set electrode.jlim=500\n"
               "viscodea sweep examples/paper-carbon-grease.ini --set branch.slow.kind=finite-linear "
               "--set branch.slow.mu=%g \\\n  --set branch.slow.tau=%g --vary branch.slow.tau=%g,%g "
               "--vary voltage.ramp=250,500,1000\n```\n\n",
               100 * best / paper_seed_cg_shift[0], paper_seed_cg_shift[0], PAPER_SLOW_MU_PA, paper_slow_tau_s[0],
               paper_slow_tau_s[0], paper_slow_tau_s[1]);
}

/* The seed's open question: does a published multi-branch VHB model give
 * the measured carbon-grease shifts? (docs/paper.md, "A published
 * multi-branch VHB model"). */
static void report_published(paper_text *fp, const vsc_paper *p) {
  vsc_config w;
  vsc_error err;
  memset(&err, 0, sizeof err);
  if (paper_config_wang2016(&w, &err) != VSC_OK) {
    paper_printf(fp, "## A published multi-branch VHB model\n\nNot run: %s\n\n", err.message);
    return;
  }
  published_table(fp, p, &w);
  published_verdict(fp, p, &w);
  published_slow(fp, p);
}

static void report_figures(paper_text *fp) {
  paper_printf(fp, "## Figures\n\nEach figure is a PNG, an SVG and the CSV of its data (strains dimensionless, time in "
                   "s, voltage in V).\n\n");
  for (int i = 0; i < PAPER_N_FIGURES; i++) {
    paper_printf(fp, "- [%s.png](%s.png) ([svg](%s.svg), [csv](%s.csv)): %s.\n", paper_figures[i].name,
                 paper_figures[i].name, paper_figures[i].name, paper_figures[i].name, paper_figures[i].what);
  }
  paper_putc(fp, '\n');
  for (int i = 0; i < PAPER_N_FIGURES; i++) {
    paper_printf(fp, "![%s](%s.png)\n\n", paper_figures[i].title, paper_figures[i].name);
  }
}

void paper_write_report(paper_text *fp, const vsc_paper *p) {
  paper_printf(fp,
               "# viscodea paper: reproduction of the seed's study\n\n"
               "Generated by `viscodea paper` (viscodea %s) from the seed paper's parameters embedded in the "
               "program, with no input file: \"Cyclic performance of viscoelastic dielectric elastomers with solid "
               "hydrogel electrodes\". The model is the project's reading of the seed (docs/model.md): force balance "
               "(1'), the seed's dashpot law (2), one Maxwell branch, a homogeneous equibiaxial membrane under "
               "constant prestress. **The prestretch λp = %g is an assumption**: the seed does not state it.\n\n",
               vsc_version(), p->run[0].cfg.prestretch);
  report_parameters(fp, &p->run[0].cfg);
  report_cases(fp, p);
  report_claims(fp, p);
  report_studies(fp, p);
  report_circular(fp, p);
  report_published(fp, p);
  report_figures(fp);
  paper_printf(fp,
               "## Reproduce\n\n```sh\nviscodea paper -d OUTDIR\n# one case, e.g. carbon grease at 4 kV, 500 V/s:\n"
               "viscodea run examples/paper-carbon-grease.ini --set voltage.ramp=500 --json\n```\n\n"
               "This run: %d simulations.\n",
               p->n_runs);
}

int vsc_paper_report(const vsc_paper *p, char **out, vsc_error *err) {
  if (p == NULL || out == NULL) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_paper_report: no study or no output");
  }
  paper_text t = {0};
  paper_write_report(&t, p);
  return paper_text_finish(&t, out, err);
}
