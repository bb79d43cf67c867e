/* Progress on a terminal for the long commands: one line on stderr,
 * rewritten in place at most every CLI_PROGRESS_EVERY_S, with the elapsed
 * time and an ETA from the fraction done; nothing when stderr is not a
 * terminal, and nothing for a command that ends within CLI_PROGRESS_AFTER_S
 * (no flicker). The line is cleared when the work ends, so the command's
 * own messages follow on a clean line. */
#ifndef VISCODEA_CLI_PROGRESS_H
#define VISCODEA_CLI_PROGRESS_H

#define CLI_PROGRESS_EVERY_S 0.25
#define CLI_PROGRESS_AFTER_S 1.0

typedef struct cli_progress {
  double after_s;   /* CLI_PROGRESS_AFTER_S, or $VISCODEA_PROGRESS_AFTER (the tests: 0) */
  int on;           /* draw at all (stderr is a terminal, the user did not ask for quiet) */
  const char *what; /* "run", "sweep": the line's head */
  double start_s;   /* monotonic clock at the start */
  double last_s;    /* last line drawn */
  int drawn;        /* a line is on the screen */
} cli_progress;

/* Monotonic clock, s. */
double cli_now_s(void);

/* Start: on when stderr is a terminal and show is set. */
void cli_progress_start(cli_progress *p, const char *what, int show);

/* Fraction done in [0, 1] and a detail ("cycle 3 of 30"); throttled. */
void cli_progress_update(cli_progress *p, double fraction, const char *detail);

/* A line drawn regardless of the throttle (a new phase: "steady state");
 * fraction NaN: a phase of unknown length (no percentage, no ETA). */
void cli_progress_force(cli_progress *p, double fraction, const char *detail);

/* Clears the line (if one was drawn). */
void cli_progress_end(cli_progress *p);

#endif
