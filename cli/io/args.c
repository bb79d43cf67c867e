/* The table-driven command line (args.h). */
#include "io/args.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "io/plausible.h"

/* The column at which an option's help starts in cli_help(). */
#define HELP_COLUMN 27

static void *at(void *args, size_t offset) { return (char *)args + offset; }

/* The option arg names: "--opt", "--opt=VALUE" (long options only) or
 * its alias; *value is then what follows '=', else NULL. */
static const cli_opt *find_opt(const cli_spec *spec, const char *arg, const char **value) {
  *value = NULL;
  for (size_t k = 0; k < spec->n_opts; k++) {
    const cli_opt *o = &spec->opts[k];
    const char *names[2] = {o->name, o->alias};
    for (int j = 0; j < 2; j++) {
      const size_t len = names[j] ? strlen(names[j]) : 0;
      if (len == 0 || strncmp(arg, names[j], len) != 0) {
        continue;
      }
      if (arg[len] == '\0') {
        return o;
      }
      if (arg[len] == '=' && names[j][1] == '-' && o->kind != CLI_OPT_FLAG && o->kind != CLI_OPT_HELP) {
        *value = arg + len + 1;
        return o;
      }
    }
  }
  return NULL;
}

static int list_add(cli_list *l, const char *item, int cap) {
  if (l->items == NULL && (l->items = malloc((size_t)cap * sizeof *l->items)) == NULL) {
    return -1;
  }
  l->items[l->n++] = item;
  return 0;
}

/* Stores value as o says; CLI_EXIT_OK or the status after a message. */
static int store(const cli_spec *spec, const cli_opt *o, const char *arg, const char *value, void *args, int cap) {
  char *end = NULL;
  errno = 0;
  switch (o->kind) {
  case CLI_OPT_FLAG:
  case CLI_OPT_HELP:
    *(int *)at(args, o->offset) = 1;
    return CLI_EXIT_OK;
  case CLI_OPT_TEXT:
    *(const char **)at(args, o->offset) = value;
    return CLI_EXIT_OK;
  case CLI_OPT_LIST:
    if (list_add(at(args, o->offset), value, cap) != 0) {
      cli_errorf("%s: out of memory", spec->command);
      return CLI_EXIT_NUMERIC;
    }
    return CLI_EXIT_OK;
  case CLI_OPT_LONG: {
    const long v = strtol(value, &end, 10);
    if (end == value || *end != '\0' || errno == ERANGE || v < o->lo || v > o->hi) {
      cli_errorf("%s: %s %s: expected a whole number from %ld to %ld", spec->command, arg, value, o->lo, o->hi);
      return CLI_EXIT_USAGE;
    }
    *(long *)at(args, o->offset) = v;
    return CLI_EXIT_OK;
  }
  case CLI_OPT_REAL: {
    const double v = strtod(value, &end);
    if (end == value || *end != '\0' || !isfinite(v)) {
      cli_errorf("%s: %s %s: expected a number", spec->command, arg, value);
      return CLI_EXIT_USAGE;
    }
    *(double *)at(args, o->offset) = v;
    return CLI_EXIT_OK;
  }
  }
  return CLI_EXIT_USAGE;
}

int cli_parse(const cli_spec *spec, int argc, char **argv, void *args) {
  memset(args, 0, spec->size);
  if (spec->defaults != NULL) {
    spec->defaults(args);
  }
  cli_list *pos = at(args, spec->positional);
  int help = 0;
  int options_done = 0;
  for (int i = 1; i < argc; i++) {
    const char *arg = argv[i];
    int rc = CLI_EXIT_OK;
    if (options_done || arg[0] != '-' || arg[1] == '\0') {
      if (spec->max_positional >= 0 && pos->n >= spec->max_positional) {
        if (spec->max_positional == 0) {
          cli_errorf("%s: unexpected argument '%s'; see 'viscodea %s --help'", spec->command, arg, spec->command);
        } else {
          cli_errorf("%s: one configuration file only, got '%s' and '%s'", spec->command, pos->items[0], arg);
        }
        return CLI_EXIT_USAGE;
      }
      if (list_add(pos, arg, argc) != 0) {
        cli_errorf("%s: out of memory", spec->command);
        return CLI_EXIT_NUMERIC;
      }
      continue;
    }
    if (strcmp(arg, "--") == 0) {
      options_done = 1;
      continue;
    }
    const char *value = NULL;
    const cli_opt *o = find_opt(spec, arg, &value);
    if (o == NULL) {
      cli_errorf("%s: unknown option '%s'; see 'viscodea %s --help'", spec->command, arg, spec->command);
      return CLI_EXIT_USAGE;
    }
    /* the option as written, without an "=VALUE" */
    char name[64];
    snprintf(name, sizeof name, "%.*s", value ? (int)(value - 1 - arg) : (int)strlen(arg), arg);
    const int takes_value = o->kind != CLI_OPT_FLAG && o->kind != CLI_OPT_HELP;
    if (takes_value && value == NULL) {
      if (i + 1 >= argc) {
        cli_errorf("%s: option '%s' needs a value (%s); see 'viscodea %s --help'", spec->command, arg, o->metavar,
                   spec->command);
        return CLI_EXIT_USAGE;
      }
      value = argv[++i];
    }
    /* an assignment without '=' ("--set voltage.peak 3000"): the next
     * word would be taken for a configuration file */
    if (o->metavar != NULL && strchr(o->metavar, '=') != NULL && strchr(value, '=') == NULL) {
      if (i + 1 < argc && argv[i + 1][0] != '-') {
        cli_errorf("%s: %s %s: expected %s, with '='; did you mean '%s %s=%s'?", spec->command, name, value, o->metavar,
                   name, value, argv[i + 1]);
      } else {
        cli_errorf("%s: %s %s: expected %s, with '='", spec->command, name, value, o->metavar);
      }
      return CLI_EXIT_USAGE;
    }
    if ((rc = store(spec, o, name, value, args, argc)) != CLI_EXIT_OK) {
      return rc;
    }
    help |= o->kind == CLI_OPT_HELP;
  }
  if (!help && pos->n < spec->min_positional) {
    cli_errorf("%s: %s", spec->command, spec->no_positional);
    return CLI_EXIT_USAGE;
  }
  return CLI_EXIT_OK;
}

void cli_args_free(const cli_spec *spec, void *args) {
  for (size_t k = 0; k < spec->n_opts; k++) {
    if (spec->opts[k].kind == CLI_OPT_LIST) {
      cli_list *l = at(args, spec->opts[k].offset);
      free(l->items);
      l->items = NULL;
      l->n = 0;
    }
  }
  cli_list *pos = at(args, spec->positional);
  free(pos->items);
  pos->items = NULL;
  pos->n = 0;
}

/* Writes text's lines, the first after what the line already holds, the
 * others indented by indent columns. */
static void lines(FILE *out, const char *text, int indent) {
  for (const char *p = text; *p;) {
    const char *nl = strchr(p, '\n');
    const int len = nl ? (int)(nl - p) : (int)strlen(p);
    fprintf(out, "%.*s\n", len, p);
    if (nl == NULL) {
      return;
    }
    p = nl + 1;
    if (*p) {
      fprintf(out, "%*s", indent, "");
    }
  }
}

void cli_help(FILE *out, const cli_spec *spec) {
  char lead[64];
  const int n = snprintf(lead, sizeof lead, "usage: viscodea %s ", spec->command);
  fputs(lead, out);
  lines(out, spec->usage, n);
  fputc('\n', out);
  fputs(spec->about, out);
  fputs("\nOptions:\n", out);
  for (size_t k = 0; k < spec->n_opts; k++) {
    const cli_opt *o = &spec->opts[k];
    char left[96];
    snprintf(left, sizeof left, "%s%s%s%s%s", o->alias ? o->alias : "", o->alias ? ", " : "", o->name,
             o->metavar ? " " : "", o->metavar ? o->metavar : "");
    if ((int)strlen(left) > HELP_COLUMN - 4) {
      fprintf(out, "  %s\n%*s", left, HELP_COLUMN, "");
    } else {
      fprintf(out, "  %-*s", HELP_COLUMN - 2, left);
    }
    lines(out, o->help, HELP_COLUMN);
  }
  if (spec->epilogue != NULL) {
    fputc('\n', out);
    fputs(spec->epilogue, out);
  }
}

int cli_load_config(const char *path, int flags, const cli_list *sets, const cli_list *unsets, int load,
                    vsc_config *cfg, vsc_ini **ini) {
  vsc_error err;
  memset(&err, 0, sizeof err);
  vsc_config_init(cfg);
  *ini = NULL;
  vsc_ini *doc = NULL;
  int rc = vsc_ini_read(path, &doc, &err);
  for (int i = 0; unsets != NULL && i < unsets->n && rc == VSC_OK; i++) {
    rc = vsc_ini_unset(doc, unsets->items[i], NULL, &err);
  }
  for (int i = 0; sets != NULL && i < sets->n && rc == VSC_OK; i++) {
    rc = vsc_ini_override(doc, sets->items[i], NULL, &err);
  }
  if (rc == VSC_OK) {
    rc = vsc_ini_config(doc, cfg, flags, &err);
  }
  if (rc == VSC_OK && (load & CLI_LOAD_VALIDATE)) {
    rc = vsc_config_validate(cfg, &err);
  }
  if (rc != VSC_OK) {
    const int exit_status = cli_config_failure(doc, NULL, &err, rc);
    vsc_ini_free(doc);
    return exit_status;
  }
  cli_warn_config(cfg, doc, load & CLI_LOAD_RUN_COST); /* a unit slip runs, with a warning */
  *ini = doc;
  return CLI_EXIT_OK;
}

int cli_config_failure(const vsc_ini *ini, const char *prefix, vsc_error *err, int status) {
  if (err->key[0] != '\0') {
    vsc_ini_locate(ini, err);
  }
  cli_print_error(prefix, err);
  return cli_exit_for_status(status);
}

int cli_parse_done(const cli_spec *spec, int *rc, int help, int quiet) {
  if (*rc != CLI_EXIT_OK) {
    return 1;
  }
  if (!help) {
    return 0;
  }
  if (!quiet) {
    cli_help(stdout, spec);
    *rc = cli_finish_stdout();
  }
  return 1;
}
