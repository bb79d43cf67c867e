/* Fuzz harness: the measured voltage trace ([voltage] waveform = csv). The
 * input's first byte chooses whether the trace is cut into cycles (period
 * = 1 + byte/8 s) or is one cycle; the rest is the file's content. Bytes
 * in first: the library's table reader (vsc_table_parse), the trace's
 * columns (vsc_trace_from_table) and its pieces (vsc_waveform_init_trace);
 * then, as in a real run, from a file, simulated with the seed hydrogel
 * preset (cost capped as in fuzz_run).
 *
 * Properties: no crash, leak or undefined behaviour; a documented status;
 * the pieces of an accepted trace abut, in time order, each in one cycle;
 * a refused trace has key "voltage.file" and a message that starts with
 * the file's name; the file path agrees with the bytes path; a run reports
 * only finite numbers. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fuzz.h"
#include "viscodea/viscodea.h"
#include "waveform.h"

/* One scratch file per fuzzing process, rewritten for every input (a test
 * harness, not the library: the static state is deliberate). */
static char trace_path[64];
static int trace_fd = -1;

static void remove_trace(void) {
  if (trace_fd >= 0) {
    close(trace_fd);
    unlink(trace_path);
  }
}

static int write_trace(const uint8_t *data, size_t size) {
  if (trace_fd < 0) {
    const char *dir = getenv("TMPDIR");
    snprintf(trace_path, sizeof trace_path, "%.40s/viscodea-fuzz-XXXXXX", dir && *dir ? dir : "/tmp");
    trace_fd = mkstemp(trace_path);
    if (trace_fd < 0) {
      return -1;
    }
    atexit(remove_trace);
  }
  if (ftruncate(trace_fd, 0) != 0 || (size > 0 && pwrite(trace_fd, data, size, 0) != (ssize_t)size)) {
    return -1;
  }
  return 0;
}

/* The bytes path: 1 when the trace is accepted. */
static int check_bytes(const uint8_t *data, size_t size, double period_s) {
  vsc_table *tab = NULL;
  vsc_error err;
  memset(&err, 0, sizeof err);
  int rc = vsc_table_parse((const char *)data, size, "trace.csv", &tab, &err);
  FUZZ_ASSERT(rc == VSC_OK || rc == VSC_EFORMAT || rc == VSC_ENOMEM);
  if (rc != VSC_OK) {
    return 0;
  }
  double *t = NULL;
  double *v = NULL;
  size_t n = 0;
  rc = vsc_trace_from_table(tab, &t, &v, &n, &err);
  vsc_table_free(tab);
  FUZZ_ASSERT(rc == VSC_OK || rc == VSC_EFORMAT || rc == VSC_ENOMEM);
  if (rc != VSC_OK) {
    FUZZ_ASSERT(t == NULL && strcmp(err.key, "voltage.file") == 0);
    FUZZ_ASSERT(rc == VSC_ENOMEM || strncmp(err.message, "trace.csv", 9) == 0);
    return 0;
  }
  vsc_voltage_params p;
  memset(&p, 0, sizeof p);
  p.period_s = period_s;
  vsc_waveform w;
  rc = vsc_waveform_init_trace(&w, &p, t, v, n, &err);
  FUZZ_ASSERT(rc == VSC_OK || rc == VSC_EINVAL || rc == VSC_ENOMEM);
  if (rc == VSC_OK) {
    const int np = vsc_waveform_n_pieces(&w);
    FUZZ_ASSERT(np >= 1 && vsc_waveform_n_cycles(&w) >= 1);
    for (int k = 0; k < np; k++) {
      const vsc_piece pc = vsc_waveform_piece(&w, k);
      FUZZ_ASSERT(pc.t1_s > pc.t0_s && pc.cycle >= 0 && pc.cycle < vsc_waveform_n_cycles(&w));
      FUZZ_ASSERT(k == 0 ? pc.t0_s == 0.0 : pc.t0_s == vsc_waveform_piece(&w, k - 1).t1_s);
    }
    vsc_waveform_free(&w);
  }
  free(t);
  free(v);
  return rc == VSC_OK;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (size < 1) {
    return 0;
  }
  const double period_s = data[0] < 128 ? NAN : 1.0 + (data[0] - 128) / 8.0;
  const int accepted = check_bytes(data + 1, size - 1, period_s);
  FUZZ_ASSERT(write_trace(data + 1, size - 1) == 0);
  vsc_config cfg;
  vsc_config_init_seed(&cfg, VSC_SEED_HYDROGEL);
  cfg.voltage.waveform = VSC_WAVE_CSV;
  snprintf(cfg.voltage.file, sizeof cfg.voltage.file, "%s", trace_path);
  cfg.voltage.period_s = period_s;
  cfg.solver.max_steps = 20000;
  cfg.solver.samples_per_segment = 4;
  vsc_result *r = NULL;
  vsc_error err;
  memset(&err, 0, sizeof err);
  const int rc = vsc_run(&cfg, NULL, &r, &err);
  FUZZ_ASSERT(rc == VSC_OK || rc == VSC_INSTABILITY || rc == VSC_EINVAL || rc == VSC_EFORMAT || rc == VSC_ENOMEM ||
              rc == VSC_ESOLVER || rc == VSC_ENOEQUIL || rc == VSC_ENOCONV || rc == VSC_ELIMIT);
  if (rc < 0) {
    FUZZ_ASSERT(r == NULL && err.message[0] != '\0');
    if (strcmp(err.key, "voltage.file") == 0) {
      FUZZ_ASSERT(strncmp(err.message, trace_path, strlen(trace_path)) == 0);
      FUZZ_ASSERT(!accepted || rc == VSC_ENOMEM); /* the file path reads what the bytes path read */
    }
    return 0;
  }
  FUZZ_ASSERT(accepted);
  FUZZ_ASSERT(r != NULL);
  for (int k = 0; k < vsc_result_n_cycles(r); k++) {
    const vsc_cycle *c = vsc_result_cycle(r, k);
    FUZZ_ASSERT(isfinite(c->max_strain) && isfinite(c->residual_strain) && isfinite(c->time_of_max_s));
    FUZZ_ASSERT(c->max_strain >= c->residual_strain);
  }
  const size_t n = vsc_result_history_rows(r) * vsc_result_history_cols(r);
  const double *h = vsc_result_history_data(r);
  for (size_t i = 0; i < n; i++) {
    FUZZ_ASSERT(isfinite(h[i]));
  }
  vsc_result_free(r);
  return 0;
}
