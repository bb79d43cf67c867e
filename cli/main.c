/* viscodea: command dispatch, --help, --version. Each command lives in its
 * own cmd_NAME.c and is listed once in COMMAND_TABLE below. */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "io/args.h"
#include "viscodea/viscodea.h"

typedef struct cli_command {
  const char *name;
  const char *summary;
  int (*run)(int argc, char **argv);
  const cli_spec *spec; /* its options and help (io/args.h) */
} cli_command;

/* The commands, in the order --help lists them: X(NAME, summary), one line
 * each (cli/cmd_NAME.c implements NAME). */
#define COMMAND_TABLE(X)                                                              \
  X(run, "simulate one configuration and report per-cycle strains")                   \
  X(paper, "reproduce the seed paper's study: figures and a reproduction report")     \
  X(fit, "fit configuration parameters to measured areal strain")                     \
  X(sweep, "run the Cartesian product of parameter values, one CSV row per case")     \
  X(stability, "quasi-static voltage-stretch curves and critical (pull-in) voltages") \
  X(response, "frequency response by periodic steady states (harmonics, heat, Floquet multipliers)")

#define DECLARE_(name, summary) CLI_COMMAND(name);
COMMAND_TABLE(DECLARE_)
#undef DECLARE_

#define ENTRY_(name, summary) {#name, summary, cli_cmd_##name, &cli_spec_##name},
static const cli_command commands[] = {COMMAND_TABLE(ENTRY_)};
#undef ENTRY_
static const size_t n_commands = sizeof commands / sizeof commands[0];

static const cli_command *find_command(const char *name) {
  for (size_t i = 0; i < n_commands; i++) {
    if (strcmp(commands[i].name, name) == 0) {
      return &commands[i];
    }
  }
  return NULL;
}

static void print_usage(FILE *out) {
  fputs("usage: viscodea COMMAND [ARGS...]\n"
        "       viscodea --help | --version\n"
        "\n"
        "Viscoelastic dielectric elastomer actuators under cyclic voltage.\n"
        "\n"
        "Commands:\n",
        out);
  for (size_t i = 0; i < n_commands; i++) {
    fprintf(out, "  %-10s %s\n", commands[i].name, commands[i].summary);
  }
  fputs("\nGetting started:\n", out);
  /* Point only at commands this build has, so the advice always works. */
  if (find_command("paper")) {
    fputs("  viscodea paper                              reproduce the seed paper's figures\n", out);
  }
  fputs("  viscodea run examples/paper-hydrogel.ini    one run of a preset\n"
        "  viscodea help COMMAND                       options of a command\n"
        "\n"
        "Exit status: 0 success; 1 bad usage or configuration; 2 I/O error;\n"
        "3 the run ended at an electromechanical instability (outputs written);\n"
        "4 numerical failure.\n",
        out);
}

static void print_version(void) { printf("viscodea %s (library %s)\n", VSC_VERSION_STRING, vsc_version()); }

int main(int argc, char **argv) {
  if (argc < 2) {
    print_usage(stderr);
    return CLI_EXIT_USAGE;
  }
  const char *word = argv[1];
  if (strcmp(word, "--help") == 0 || strcmp(word, "-h") == 0) {
    print_usage(stdout);
    return cli_finish_stdout();
  }
  if (strcmp(word, "--version") == 0) {
    print_version();
    return cli_finish_stdout();
  }
  if (strcmp(word, "help") == 0) {
    if (argc < 3) {
      print_usage(stdout);
      return cli_finish_stdout();
    }
    const cli_command *c = find_command(argv[2]);
    if (c == NULL) {
      cli_errorf("help: unknown command '%s'; try 'viscodea --help'", argv[2]);
      return CLI_EXIT_USAGE;
    }
    cli_help(stdout, c->spec);
    return cli_finish_stdout();
  }
  const cli_command *c = find_command(word);
  if (c == NULL) {
    cli_errorf("unknown %s '%s'; try 'viscodea --help'", word[0] == '-' ? "option" : "command", word);
    return CLI_EXIT_USAGE;
  }
  return c->run(argc - 1, argv + 1);
}
