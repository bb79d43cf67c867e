/* Progress lines: see progress.h. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include "io/progress.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

double cli_now_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

void cli_progress_start(cli_progress *p, const char *what, int show) {
  p->on = show && isatty(STDERR_FILENO);
  const char *after = getenv("VISCODEA_PROGRESS_AFTER");
  p->after_s = after != NULL && *after ? atof(after) : CLI_PROGRESS_AFTER_S;
  p->what = what;
  p->start_s = cli_now_s();
  p->last_s = p->start_s;
  p->drawn = 0;
}

/* "12.3 s", "4 min 05 s", "2 h 03 min". */
static void duration(char *buf, size_t n, double s) {
  if (!isfinite(s) || s < 0.0) {
    snprintf(buf, n, "?");
  } else if (s < 60.0) {
    snprintf(buf, n, "%.1f s", s);
  } else if (s < 3600.0) {
    snprintf(buf, n, "%d min %02d s", (int)(s / 60.0), (int)fmod(s, 60.0));
  } else {
    snprintf(buf, n, "%d h %02d min", (int)(s / 3600.0), (int)fmod(s / 60.0, 60.0));
  }
}

static void draw(cli_progress *p, double now, double fraction, const char *detail) {
  const double elapsed = now - p->start_s;
  const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : NAN;
  char e[32];
  char r[32];
  duration(e, sizeof e, elapsed);
  duration(r, sizeof r, eta);
  /* \033[K clears what a longer previous line left */
  if (isfinite(fraction)) {
    fprintf(stderr, "\r%s: %3.0f%% (%s), %s elapsed, ETA %s\033[K", p->what, 100.0 * fraction, detail ? detail : "", e,
            r);
  } else {
    fprintf(stderr, "\r%s: %s, %s elapsed\033[K", p->what, detail ? detail : "", e);
  }
  fflush(stderr);
  p->last_s = now;
  p->drawn = 1;
}

void cli_progress_update(cli_progress *p, double fraction, const char *detail) {
  if (!p->on) {
    return;
  }
  const double now = cli_now_s();
  if (now - p->start_s < p->after_s || (p->drawn && now - p->last_s < CLI_PROGRESS_EVERY_S)) {
    return;
  }
  draw(p, now, fraction, detail);
}

void cli_progress_force(cli_progress *p, double fraction, const char *detail) {
  if (p->on && cli_now_s() - p->start_s >= p->after_s) {
    draw(p, cli_now_s(), fraction, detail);
  }
}

void cli_progress_end(cli_progress *p) {
  if (p->drawn) {
    fputs("\r\033[K", stderr);
    fflush(stderr);
    p->drawn = 0;
  }
}
