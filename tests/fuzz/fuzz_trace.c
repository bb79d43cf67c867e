/* Fuzz harness: the measured voltage trace ([voltage] waveform = csv,
 * src/waveform.c), read from a file as in a real run, then simulated with
 * the seed hydrogel preset (cost capped as in fuzz_run). The input's first
 * byte chooses whether the trace is cut into cycles (period = 1 + byte/8 s)
 * or is one cycle; the rest is the file's content.
 *
 * Properties: no crash, leak or undefined behaviour; a documented status;
 * a refused trace is VSC_EINVAL with key "voltage.file" and a message that
 * starts with the file's name; a run reports only finite numbers. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fuzz.h"
#include "viscodea/viscodea.h"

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

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (size < 1) {
    return 0;
  }
  FUZZ_ASSERT(write_trace(data + 1, size - 1) == 0);
  vsc_config cfg;
  vsc_config_init_seed(&cfg, VSC_SEED_HYDROGEL);
  cfg.voltage.waveform = VSC_WAVE_CSV;
  snprintf(cfg.voltage.file, sizeof cfg.voltage.file, "%s", trace_path);
  cfg.voltage.period_s = data[0] < 128 ? NAN : 1.0 + (data[0] - 128) / 8.0;
  cfg.solver.max_steps = 20000;
  cfg.solver.samples_per_segment = 4;
  vsc_result *r = NULL;
  vsc_error err;
  memset(&err, 0, sizeof err);
  const int rc = vsc_run(&cfg, NULL, &r, &err);
  FUZZ_ASSERT(rc == VSC_OK || rc == VSC_INSTABILITY || rc == VSC_EINVAL || rc == VSC_ENOMEM ||
              rc == VSC_ESOLVER || rc == VSC_ENOEQUIL || rc == VSC_ENOCONV);
  if (rc < 0) {
    FUZZ_ASSERT(r == NULL && err.message[0] != '\0');
    if (strcmp(err.key, "voltage.file") == 0) {
      FUZZ_ASSERT(strncmp(err.message, trace_path, strlen(trace_path)) == 0);
    }
    return 0;
  }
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
