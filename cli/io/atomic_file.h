/* Output files that are either completely written or not touched at all.
 *
 * Each output is written to a temporary file in its target's directory
 * (".NAME.XXXXXX"), flushed to disk, and renamed over the target only once
 * every output of the command has been written: a failure (a full disk, a
 * bad path) leaves every target as it was and removes the temporaries. */
#ifndef VISCODEA_CLI_ATOMIC_FILE_H
#define VISCODEA_CLI_ATOMIC_FILE_H

#include <stddef.h>
#include <stdio.h>

/* Writes the content; returns 0, or -1 after a failed write (the stream's
 * error flag is checked as well, so a writer may ignore fprintf's result). */
typedef int (*cli_write_fn)(FILE *fp, const void *ctx);

/* The path "-" is standard output, for every output of every command: it
 * is written after every file has been renamed into place (so a failed
 * file leaves stdout empty), directly (no temporary). A command whose
 * output goes there prints no report (cli_outputs_stdout()). */
#define CLI_STDOUT "-"
int cli_is_stdout(const char *path);
/* 1 when one of the n paths (NULL entries skipped) is "-". */
int cli_outputs_stdout(const char *const *paths, size_t n);

typedef struct cli_output {
  const char *path;   /* the target */
  cli_write_fn write; /* fills it */
  const void *ctx;    /* passed to write */
  char *tmp_;         /* private: the temporary file, while it exists */
} cli_output;

/* 1 when a and b name the same file: by device and inode when both exist,
 * else by their resolved absolute paths. */
int cli_same_file(const char *a, const char *b);

/* Checks, before any work is done, that path can be a target: it is not
 * one of the n_inputs files (CLI_EXIT_USAGE), its directory exists and it
 * is not a directory or a device (CLI_EXIT_IO). CLI_EXIT_OK otherwise; msg
 * holds the reason. */
int cli_output_check(const char *path, const char *const *inputs, size_t n_inputs, char *msg, size_t n);

/* cli_output_check() of each of the n_outs paths (NULL: not asked for),
 * then that no two name the same file ("NAME and NAME name the same file
 * 'PATH'", CLI_EXIT_USAGE); names[i] is the option of outs[i] ("-o").
 * The first failure is printed (cli_errorf) and returned. */
int cli_outputs_check(const char *const *outs, const char *const *names, size_t n_outs, const char *const *inputs,
                      size_t n_inputs);

/* Writes all outputs as described above. CLI_EXIT_OK, or CLI_EXIT_IO with
 * msg naming the file and the system's reason. */
int cli_write_outputs(cli_output *outs, size_t n_outs, char *msg, size_t n);

#endif /* VISCODEA_CLI_ATOMIC_FILE_H */
