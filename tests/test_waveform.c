/* Waveforms: values against hand computation, piece structure, the csv
 * reader's errors, config keys and validation, and the exact location of
 * the per-cycle maximum. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "viscodea/viscodea.h"
#include "vtest.h"
#include "waveform.h"

#define PI 3.14159265358979323846

static double eval_at(const vsc_waveform *w, double t, double *dv) {
  /* the piece containing t (the earlier one at a boundary) */
  const int n = vsc_waveform_n_pieces(w);
  for (int k = 0; k < n; k++) {
    const vsc_piece pc = vsc_waveform_piece(w, k);
    if (t <= pc.t1_s) {
      return vsc_waveform_eval(w, k, t, dv);
    }
  }
  return NAN;
}

static void base_voltage(vsc_voltage_params *v) {
  vsc_config c;
  vsc_config_init(&c);
  *v = c.voltage;
  v->peak_V = 1000.0;
  v->ramp_V_per_s = 100.0;
  v->cycles = 3;
}

static void test_shapes(void) {
  vsc_voltage_params p;
  vsc_waveform w;
  double dv = 0.0;
  vsc_error err;

  /* triangle 0 -> 1000 V in 10 s -> 0 */
  base_voltage(&p);
  CHECK(vsc_waveform_init(&w, &p, &err) == 0);
  CHECK(vsc_waveform_n_pieces(&w) == 6);
  CHECK_CLOSE(w.period_s, 20.0, 1e-15, 0.0);
  CHECK_CLOSE(eval_at(&w, 25.0, &dv), 500.0, 1e-14, 0.0);
  CHECK_CLOSE(dv, 100.0, 1e-15, 0.0);
  CHECK_CLOSE(eval_at(&w, 33.0, &dv), 700.0, 1e-14, 0.0);
  CHECK_CLOSE(dv, -100.0, 1e-15, 0.0);
  vsc_waveform_free(&w);

  /* unipolar sine: V = peak (1 - cos 2 pi f t)/2, f = 0.5 Hz */
  base_voltage(&p);
  p.waveform = VSC_WAVE_SINE;
  p.frequency_Hz = 0.5;
  CHECK(vsc_waveform_init(&w, &p, &err) == 0);
  CHECK(w.periodic == 1);
  CHECK_CLOSE(w.period_s, 2.0, 1e-15, 0.0);
  CHECK_CLOSE(eval_at(&w, 0.5, &dv), 500.0, 1e-13, 0.0);  /* quarter period: half the peak */
  CHECK_CLOSE(dv, 1000.0 * PI * 0.5, 1e-13, 0.0);         /* peak pi f sin(pi/2) */
  CHECK_CLOSE(eval_at(&w, 3.0, &dv), 1000.0, 1e-13, 0.0); /* second cycle's peak */
  CHECK_CLOSE(eval_at(&w, 4.0 / 3.0, &dv), 1000.0 * (1.0 - cos(2.0 * PI * 0.5 * 4.0 / 3.0)) / 2.0, 1e-13, 0.0);
  /* the peak is a piece boundary */
  CHECK_CLOSE(vsc_waveform_piece(&w, 0).t1_s, 1.0, 1e-15, 0.0);
  vsc_waveform_free(&w);

  /* bipolar sine: V = peak sin(2 pi f t) */
  p.bipolar = 1;
  CHECK(vsc_waveform_init(&w, &p, &err) == 0);
  CHECK_CLOSE(eval_at(&w, 0.5, &dv), 1000.0, 1e-13, 0.0);
  CHECK_CLOSE(eval_at(&w, 1.5, &dv), -1000.0, 1e-13, 0.0);
  CHECK_CLOSE(eval_at(&w, 0.25, &dv), 1000.0 * sin(PI * 0.25), 1e-13, 0.0);
  CHECK_CLOSE(dv, 1000.0 * PI * cos(PI * 0.25), 1e-13, 0.0);
  CHECK(vsc_waveform_n_pieces(&w) == 9);
  vsc_waveform_free(&w);

  /* trapezoid: 10 s up, 5 s high, 10 s down, 7 s low: period 32 s */
  base_voltage(&p);
  p.waveform = VSC_WAVE_TRAPEZOID;
  p.hold_high_s = 5.0;
  p.hold_low_s = 7.0;
  CHECK(vsc_waveform_init(&w, &p, &err) == 0);
  CHECK_CLOSE(w.period_s, 32.0, 1e-15, 0.0);
  CHECK(vsc_waveform_n_pieces(&w) == 12);
  CHECK_CLOSE(eval_at(&w, 12.0, &dv), 1000.0, 1e-14, 0.0);
  CHECK_CLOSE(dv, 0.0, 0.0, 0.0);
  CHECK_CLOSE(eval_at(&w, 20.0, &dv), 500.0, 1e-14, 0.0);
  CHECK_CLOSE(eval_at(&w, 28.0, &dv), 0.0, 0.0, 1e-12);
  CHECK_CLOSE(eval_at(&w, 32.0 + 15.0 + 2.5, &dv), 750.0, 1e-13, 0.0);
  vsc_waveform_free(&w);
  /* no holds: the triangle */
  p.hold_high_s = 0.0;
  p.hold_low_s = 0.0;
  CHECK(vsc_waveform_init(&w, &p, &err) == 0);
  CHECK(vsc_waveform_n_pieces(&w) == 6);
  CHECK_CLOSE(w.period_s, 20.0, 1e-15, 0.0);
  vsc_waveform_free(&w);

  /* step: 2 s rise, 100 s hold, one cycle, not periodic */
  base_voltage(&p);
  p.waveform = VSC_WAVE_STEP;
  p.rise_s = 2.0;
  p.hold_s = 100.0;
  CHECK(vsc_waveform_init(&w, &p, &err) == 0);
  CHECK(w.periodic == 0);
  CHECK(vsc_waveform_n_cycles(&w) == 1);
  CHECK(vsc_waveform_n_pieces(&w) == 2);
  CHECK_CLOSE(eval_at(&w, 0.5, &dv), 250.0, 1e-14, 0.0);
  CHECK_CLOSE(eval_at(&w, 50.0, &dv), 1000.0, 1e-14, 0.0);
  CHECK(vsc_waveform_piece(&w, 1).ends_cycle == 1);
  vsc_waveform_free(&w);
}

static const char *write_file(const char *name, const char *text) {
  FILE *f = fopen(name, "w");
  if (f) {
    fputs(text, f);
    fclose(f);
  }
  return name;
}

static void test_csv(void) {
  vsc_voltage_params p;
  vsc_waveform w;
  vsc_error err;
  double dv = 0.0;
  base_voltage(&p);
  p.waveform = VSC_WAVE_CSV;
  /* columns in any order, extra columns, comments; times start at 1 s */
  snprintf(p.file, sizeof p.file, "%s",
           write_file("wf_trace.csv", "# measured\nvoltage, other, time\n0,9,1\n100,9,2\n\n300,9,4\n0,9,5\n"));
  CHECK(vsc_waveform_init(&w, &p, &err) == 0);
  CHECK(vsc_waveform_n_cycles(&w) == 1);
  CHECK(vsc_waveform_n_pieces(&w) == 3);
  CHECK_CLOSE(eval_at(&w, 0.5, &dv), 50.0, 1e-14, 0.0); /* run time 0.5 s = trace time 1.5 s */
  CHECK_CLOSE(eval_at(&w, 2.0, &dv), 200.0, 1e-14, 0.0);
  CHECK_CLOSE(dv, 100.0, 1e-14, 0.0);
  CHECK_CLOSE(eval_at(&w, 3.5, &dv), 150.0, 1e-14, 0.0);
  vsc_waveform_free(&w);
  /* the same trace in ms and kV, with a BOM and CRLF: the units are read
   * from the names and converted */
  snprintf(
      p.file, sizeof p.file, "%s",
      write_file("wf_units.csv", "\xEF\xBB\xBFTime (ms),Voltage [kV]\r\n1000,0\r\n2000,0.1\r\n4000,0.3\r\n5000,0\r\n"));
  CHECK(vsc_waveform_init(&w, &p, &err) == 0);
  CHECK(vsc_waveform_n_pieces(&w) == 3);
  CHECK_CLOSE(eval_at(&w, 0.5, &dv), 50.0, 1e-12, 0.0);
  CHECK_CLOSE(dv, 100.0, 1e-12, 0.0);
  CHECK_CLOSE(eval_at(&w, 3.5, &dv), 150.0, 1e-12, 0.0);
  vsc_waveform_free(&w);
  /* a unit the reader does not know is refused, not read as seconds */
  snprintf(p.file, sizeof p.file, "%s", write_file("wf_units.csv", "time (hours),voltage\n0,0\n1,5\n"));
  CHECK(vsc_waveform_init(&w, &p, &err) == VSC_EFORMAT);
  CHECK(strstr(err.message, "wf_units.csv:1:") != NULL && strstr(err.message, "unit 'hours'") != NULL);
  remove("wf_units.csv");
  snprintf(p.file, sizeof p.file, "%s",
           write_file("wf_trace.csv", "# measured\nvoltage, other, time\n0,9,1\n100,9,2\n\n300,9,4\n0,9,5\n"));

  /* period 1.5 s cuts 4 s of trace into 2 cycles (the rest is dropped) */
  p.period_s = 1.5;
  CHECK(vsc_waveform_init(&w, &p, &err) == 0);
  CHECK(vsc_waveform_n_cycles(&w) == 2);
  int k0 = 0;
  int k1 = 0;
  vsc_waveform_cycle_pieces(&w, 1, &k0, &k1);
  CHECK_CLOSE(vsc_waveform_piece(&w, k0).t0_s, 1.5, 1e-15, 0.0);
  CHECK_CLOSE(vsc_waveform_piece(&w, k1 - 1).t1_s, 3.0, 1e-15, 0.0);
  CHECK(vsc_waveform_piece(&w, k0).starts_cycle == 1);
  CHECK_CLOSE(vsc_waveform_eval(&w, k0, 1.5, &dv), 150.0, 1e-14, 0.0);
  vsc_waveform_free(&w);
  p.period_s = NAN;

  /* errors: file, line and reason */
  snprintf(p.file, sizeof p.file, "%s", write_file("wf_bad1.csv", "time,voltage\n0,0\n1,5\n1,7\n"));
  memset(&err, 0, sizeof err);
  CHECK(vsc_waveform_init(&w, &p, &err) != 0);
  CHECK(strcmp(err.key, "voltage.file") == 0);
  CHECK(strstr(err.message, "wf_bad1.csv:4:") != NULL);
  CHECK(strstr(err.message, "does not increase") != NULL);
  snprintf(p.file, sizeof p.file, "%s", write_file("wf_bad2.csv", "0,0\n1,5\n"));
  CHECK(vsc_waveform_init(&w, &p, &err) != 0);
  CHECK(strstr(err.message, "wf_bad2.csv:1:") != NULL && strstr(err.message, "header") != NULL);
  snprintf(p.file, sizeof p.file, "%s", write_file("wf_bad3.csv", "time,voltage\n0,0\n1,abc\n"));
  CHECK(vsc_waveform_init(&w, &p, &err) != 0);
  CHECK(strstr(err.message, "wf_bad3.csv:3:") != NULL && strstr(err.message, "abc") != NULL);
  snprintf(p.file, sizeof p.file, "%s", write_file("wf_bad4.csv", "time,voltage\n0,0\n"));
  CHECK(vsc_waveform_init(&w, &p, &err) != 0);
  CHECK(strstr(err.message, "two rows") != NULL);
  snprintf(p.file, sizeof p.file, "no_such_dir/none.csv");
  CHECK(vsc_waveform_init(&w, &p, &err) != 0);
  CHECK(err.status == VSC_EIO && strstr(err.message, "cannot read the voltage trace 'no_such_dir/none.csv'") != NULL);
  snprintf(p.file, sizeof p.file, "%s", write_file("wf_short.csv", "time,voltage\n0,0\n1,5\n"));
  p.period_s = 2.0;
  CHECK(vsc_waveform_init(&w, &p, &err) != 0);
  CHECK(strcmp(err.key, "voltage.period") == 0);
  remove("wf_trace.csv");
  remove("wf_bad1.csv");
  remove("wf_bad2.csv");
  remove("wf_bad3.csv");
  remove("wf_bad4.csv");
  remove("wf_short.csv");
}

static void test_config(void) {
  vsc_config cfg;
  vsc_error err;
  vsc_config_init_seed(&cfg, VSC_SEED_HYDROGEL);
  CHECK(vsc_config_set(&cfg, "voltage", "waveform", "sinus", &err) == VSC_EINVAL);
  CHECK(strstr(err.message, "did you mean 'sine'") != NULL);
  CHECK(vsc_config_set(&cfg, "voltage", "waveform", "sine", &err) == VSC_OK);
  CHECK(vsc_config_validate(&cfg, &err) == VSC_EMISSING);
  CHECK(strcmp(err.key, "voltage.frequency") == 0);
  CHECK(vsc_config_set(&cfg, "voltage", "frequency", "0.1", &err) == VSC_OK);
  CHECK(vsc_config_validate(&cfg, &err) == VSC_OK);
  CHECK_CLOSE(vsc_config_period_s(&cfg), 10.0, 1e-15, 0.0);
  CHECK(vsc_config_set(&cfg, "voltage", "bipolar", "maybe", &err) == VSC_EINVAL);
  CHECK(vsc_config_set(&cfg, "voltage", "bipolar", "true", &err) == VSC_OK && cfg.voltage.bipolar == 1);
  double b = 0.0;
  CHECK(vsc_config_get_number(&cfg, "voltage.bipolar", &b, &err) == VSC_OK && b == 1.0);
  /* a range is checked when the key is set, and by validation for a
   * configuration filled in directly (one table of ranges, config.c) */
  CHECK(vsc_config_set(&cfg, "voltage", "frequency", "-1", &err) == VSC_EINVAL);
  CHECK(strcmp(err.key, "voltage.frequency") == 0 && strstr(err.message, "> 0 (Hz)") != NULL);
  cfg.voltage.frequency_Hz = -1.0;
  CHECK(vsc_config_validate(&cfg, &err) == VSC_EINVAL && strcmp(err.key, "voltage.frequency") == 0);

  vsc_config_init_seed(&cfg, VSC_SEED_HYDROGEL);
  CHECK(vsc_config_set(&cfg, "voltage", "waveform", "trapezoid", &err) == VSC_OK);
  CHECK(vsc_config_validate(&cfg, &err) == VSC_OK); /* holds default to 0 */
  CHECK(vsc_config_set_number(&cfg, "voltage.hold_high", -2.0, &err) == VSC_EINVAL);
  CHECK(strcmp(err.key, "voltage.hold_high") == 0 && strstr(err.message, ">= 0") != NULL);
  cfg.voltage.hold_high_s = -2.0;
  CHECK(vsc_config_validate(&cfg, &err) == VSC_EINVAL && strcmp(err.key, "voltage.hold_high") == 0);
  CHECK(strstr(err.message, ">= 0") != NULL);
  CHECK(vsc_config_set_number(&cfg, "voltage.hold_high", 3.0, &err) == VSC_OK);
  CHECK(vsc_config_set_number(&cfg, "voltage.hold_low", 5.0, &err) == VSC_OK);
  CHECK_CLOSE(vsc_config_period_s(&cfg), 32.0 + 8.0, 1e-15, 0.0);

  vsc_config_init_seed(&cfg, VSC_SEED_HYDROGEL);
  CHECK(vsc_config_set(&cfg, "voltage", "waveform", "step", &err) == VSC_OK);
  CHECK(vsc_config_validate(&cfg, &err) == VSC_EMISSING && strcmp(err.key, "voltage.rise") == 0);
  CHECK(vsc_config_set(&cfg, "voltage", "rise", "0", &err) == VSC_EINVAL && strcmp(err.key, "voltage.rise") == 0);
  cfg.voltage.rise_s = 0.0;
  CHECK(vsc_config_validate(&cfg, &err) == VSC_EINVAL && strcmp(err.key, "voltage.rise") == 0);
  CHECK(vsc_config_set(&cfg, "voltage", "rise", "1", &err) == VSC_OK);
  CHECK(vsc_config_validate(&cfg, &err) == VSC_EMISSING && strcmp(err.key, "voltage.hold") == 0);
  CHECK(vsc_config_set(&cfg, "voltage", "hold", "-1", &err) == VSC_EINVAL && strcmp(err.key, "voltage.hold") == 0);
  cfg.voltage.hold_s = -1.0;
  CHECK(vsc_config_validate(&cfg, &err) == VSC_EINVAL && strcmp(err.key, "voltage.hold") == 0);

  vsc_config_init_seed(&cfg, VSC_SEED_HYDROGEL);
  CHECK(vsc_config_set(&cfg, "voltage", "waveform", "csv", &err) == VSC_OK);
  CHECK(vsc_config_validate(&cfg, &err) == VSC_EMISSING && strcmp(err.key, "voltage.file") == 0);
  CHECK(vsc_config_set(&cfg, "voltage", "file", "trace.csv", &err) == VSC_OK);
  CHECK(strcmp(cfg.voltage.file, "trace.csv") == 0);
  CHECK(vsc_config_validate(&cfg, &err) == VSC_OK);
  CHECK(isnan(vsc_config_period_s(&cfg)));
  CHECK(vsc_config_set_number(&cfg, "voltage.file", 1.0, &err) == VSC_EINVAL);
  CHECK(vsc_config_set(&cfg, "voltage", "period", "0", &err) == VSC_EINVAL);
  cfg.voltage.period_s = 0.0;
  CHECK(vsc_config_validate(&cfg, &err) == VSC_EINVAL && strcmp(err.key, "voltage.period") == 0);
  /* a bad trace is reported by vsc_run with the file's line */
  cfg.voltage.period_s = NAN;
  snprintf(cfg.voltage.file, sizeof cfg.voltage.file, "%s", write_file("wf_run_bad.csv", "time,voltage\n0,0\n-1,5\n"));
  vsc_result *res = NULL;
  CHECK(vsc_run(&cfg, NULL, &res, &err) == VSC_EFORMAT && res == NULL);
  CHECK(strstr(err.message, "wf_run_bad.csv:3:") != NULL);
  CHECK(strcmp(err.file, "wf_run_bad.csv") == 0 && err.line == 3 && strcmp(err.key, "voltage.file") == 0);
  /* a trace that cannot be read is an I/O error naming the file */
  snprintf(cfg.voltage.file, sizeof cfg.voltage.file, "no_such_dir/none.csv");
  CHECK(vsc_run(&cfg, NULL, &res, &err) == VSC_EIO && res == NULL);
  CHECK(strstr(err.message, "no_such_dir/none.csv") != NULL && strcmp(err.key, "voltage.file") == 0);
  remove("wf_run_bad.csv");
  CHECK(strcmp(vsc_waveform_name(VSC_WAVE_TRAPEZOID), "trapezoid") == 0);
  CHECK(strcmp(vsc_waveform_name(VSC_WAVE_CSV), "csv") == 0);
}

/* A csv trace of the triangle gives the triangle's results. */
static void test_csv_matches_triangle(void) {
  vsc_config tri;
  vsc_config_init_seed(&tri, VSC_SEED_CARBON_GREASE);
  tri.voltage.cycles = 3;
  vsc_run_options o;
  vsc_run_options_default(&o);
  o.record_history = 0;
  o.compute_energy = 1;
  vsc_result *a = NULL;
  vsc_result *b = NULL;
  vsc_error err;
  CHECK(vsc_run(&tri, &o, &a, &err) == VSC_OK);
  FILE *f = fopen("wf_tri.csv", "w");
  if (f == NULL) {
    CHECK(0);
    return;
  }
  fprintf(f, "time,voltage\n");
  for (int c = 0; c < 3; c++) {
    fprintf(f, "%d,0\n%d,4000\n", 32 * c, 32 * c + 16);
  }
  fprintf(f, "96,0\n");
  fclose(f);
  vsc_config csv = tri;
  csv.voltage.waveform = VSC_WAVE_CSV;
  snprintf(csv.voltage.file, sizeof csv.voltage.file, "wf_tri.csv");
  csv.voltage.period_s = 32.0;
  CHECK(vsc_run(&csv, &o, &b, &err) == VSC_OK);
  CHECK(vsc_result_n_cycles(b) == 3);
  for (int i = 0; i < 3 && a && b; i++) {
    const vsc_cycle *x = vsc_result_cycle(a, i);
    const vsc_cycle *y = vsc_result_cycle(b, i);
    CHECK_CLOSE(y->max_strain, x->max_strain, 1e-12, 0.0);
    CHECK_CLOSE(y->residual_strain, x->residual_strain, 1e-10, 0.0);
    CHECK_CLOSE(y->time_of_max_s, x->time_of_max_s, 1e-12, 0.0);
    CHECK_CLOSE(y->dissipation_J_per_m3, x->dissipation_J_per_m3, 1e-10, 0.0);
  }
  /* a measured trace is not periodic: no limit cycle */
  CHECK(vsc_result_steady(b)->found == 0);
  CHECK(strstr(vsc_result_steady(b)->note, "not applicable") != NULL);
  vsc_result_free(a);
  vsc_result_free(b);
  remove("wf_tri.csv");
}

/* Maxima located by events: with a dashpot, the strain under a sine
 * peaks after the voltage does; the reported maximum is the continuous
 * one, so no sample of a dense history exceeds it, and the densest
 * samples come within their spacing's O(h^2) of it. Trapezoid and step:
 * the creep makes the maximum the end of the hold, a piece boundary. */
static void test_maxima(void) {
  vsc_config cfg;
  vsc_config_init_seed(&cfg, VSC_SEED_CARBON_GREASE);
  cfg.branch[0].tau_s = 5.0; /* a lag that matters against the 20 s period */
  cfg.voltage.waveform = VSC_WAVE_SINE;
  cfg.voltage.frequency_Hz = 0.05;
  cfg.voltage.peak_V = 3000.0;
  cfg.voltage.cycles = 2;
  cfg.solver.samples_per_segment = 2000;
  vsc_result *r = NULL;
  vsc_error err;
  CHECK(vsc_run(&cfg, NULL, &r, &err) == VSC_OK);
  if (r) {
    const size_t rows = vsc_result_history_rows(r);
    const size_t cols = vsc_result_history_cols(r);
    const double *h = vsc_result_history_data(r);
    for (int c = 0; c < 2; c++) {
      const vsc_cycle *cy = vsc_result_cycle(r, c);
      double best = -1.0;
      for (size_t i = 0; i < rows; i++) {
        const double t = h[i * cols];
        if (t >= 20.0 * c && t <= 20.0 * (c + 1) && (h[i * cols + cols - 1] > best)) {
          best = h[i * cols + cols - 1];
        }
      }
      CHECK(cy->time_of_max_s > 20.0 * c + 10.0 + 0.1); /* after the voltage peak */
      CHECK(cy->time_of_max_s < 20.0 * c + 15.0);
      CHECK(best <= cy->max_strain + 1e-12);
      CHECK_CLOSE(best, cy->max_strain, 1e-7, 0.0);
    }
    vsc_result_free(r);
  }

  vsc_config_init_seed(&cfg, VSC_SEED_CARBON_GREASE);
  cfg.voltage.waveform = VSC_WAVE_TRAPEZOID;
  cfg.voltage.hold_high_s = 30.0;
  cfg.voltage.hold_low_s = 10.0;
  cfg.voltage.cycles = 2;
  CHECK(vsc_run(&cfg, NULL, &r, &err) == VSC_OK);
  if (r) {
    CHECK_CLOSE(vsc_result_cycle(r, 0)->time_of_max_s, 16.0 + 30.0, 1e-15, 0.0);
    CHECK_CLOSE(vsc_result_cycle(r, 1)->time_of_max_s, 72.0 + 16.0 + 30.0, 1e-15, 0.0);
    CHECK_CLOSE(vsc_result_cycle(r, 1)->end_time_s, 144.0, 1e-15, 0.0);
    CHECK(vsc_result_steady(r)->found == 1);
    vsc_result_free(r);
  }

  vsc_config_init_seed(&cfg, VSC_SEED_CARBON_GREASE);
  cfg.voltage.waveform = VSC_WAVE_STEP;
  cfg.voltage.rise_s = 4.0;
  cfg.voltage.hold_s = 600.0;
  CHECK(vsc_run(&cfg, NULL, &r, &err) == VSC_OK);
  if (r) {
    CHECK(vsc_result_n_cycles(r) == 1);
    CHECK_CLOSE(vsc_result_cycle(r, 0)->time_of_max_s, 604.0, 1e-15, 0.0);
    CHECK(vsc_result_steady(r)->found == 0);
    CHECK(strstr(vsc_result_steady(r)->note, "not periodic") != NULL);
    vsc_result_free(r);
  }
}

int main(void) {
  test_shapes();
  test_csv();
  test_config();
  test_csv_matches_triangle();
  test_maxima();
  VTEST_DONE();
}
