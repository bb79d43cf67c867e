/* INI configuration files, read with libinih.
 *
 * inih's behaviour depends on how it was built (multi-line values,
 * inline-comment characters, line length, and Debian even makes some of it
 * run-time switches), and its handler is not told the line number. So
 * inih reads from our own reader, which hands it one line at a time
 * (counting them) in a normal form: leading blanks, comments ('; ...' and
 * '# ...', whole-line or after a blank) and trailing blanks removed, and
 * "[ name ]" written "[name]". inih then sees no indented line (which it
 * would take as a continuation of the previous value) and no comment, so
 * every build behaves the same, and the handler knows its line. */
#include "config_file.h"
#include "read_file.h"

#include <errno.h>
#include <ini.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"

typedef struct ini_ctx {
  const char *path;
  const char *text; /* whole file */
  size_t len, pos;  /* its length, and where the next line starts */
  int line;         /* number of the line last handed to inih */
  vsc_config *cfg;
  cli_origins *org;
  const cli_config_extra *extra; /* or NULL */
  int err_line; /* line of the first error found here, 0: none */
  int oom;
  char err[CLI_MSG_MAX];
} ini_ctx;

/* Keeps the first error only: later ones are often its consequences. */
static void record_error(ini_ctx *c, int line, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void record_error(ini_ctx *c, int line, const char *fmt, ...) {
  if (c->err_line != 0) {
    return;
  }
  c->err_line = line;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(c->err, sizeof c->err, fmt, ap);
  va_end(ap);
}

static int is_blank(char ch) {
  return ch == ' ' || ch == '\t' || ch == '\r' || ch == '\f' || ch == '\v';
}

/* Whether the library knows a section name (vsc_config_set on a scratch
 * copy with an empty key): a known section answers "unknown key", an
 * unknown one or a bad branch name answers with its own reason, which is
 * then the error. Reading anything else as "unknown" fails safe: an empty
 * known section would be refused, never an unknown one accepted. */
static int probe_section(ini_ctx *c, const char *name, int line) {
  vsc_config scratch;
  vsc_config_init(&scratch);
  vsc_error err;
  memset(&err, 0, sizeof err);
  const int rc = vsc_config_set(&scratch, name, "", "", &err);
  if (rc == VSC_EUNKNOWN_KEY && strncmp(err.message, "unknown key", 11) == 0) {
    return 0;
  }
  record_error(c, line, "%s:%d: [%s]: %s", c->path, line, name, err.message);
  return -1;
}

/* Whether a section belongs to the command (cli_config_extra). */
static int is_extra(const ini_ctx *c, const char *section) {
  if (c->extra == NULL) {
    return 0;
  }
  const size_t len = strlen(c->extra->prefix);
  return strncmp(section, c->extra->prefix, len) == 0 && section[len] != '\0';
}

/* Hands an entry of an extra section to the command. */
static int extra_entry(ini_ctx *c, const char *section, const char *key, const char *value, int line) {
  char why[CLI_MSG_MAX];
  why[0] = '\0';
  if (c->extra->on_entry(c->extra->user, section, key, value, line, why, sizeof why) != 0) {
    record_error(c, line, "%s:%d: [%s]%s%s: %s", c->path, line, section, key ? " " : "", key ? key : "", why);
    return -1;
  }
  return 0;
}

/* A "[name]" line, blanks and comment already removed: normal form into
 * out (room for n bytes), or "" after recording an error. */
static void lex_section(ini_ctx *c, const char *p, size_t len, char *out, size_t n) {
  if (p[len - 1] != ']') {
    if (memchr(p, ']', len) != NULL) {
      record_error(c, c->line, "%s:%d: unexpected text after the section header", c->path, c->line);
    } else {
      record_error(c, c->line, "%s:%d: a section header needs a closing ']'", c->path, c->line);
    }
    return;
  }
  const char *name = p + 1;
  size_t nlen = len - 2;
  while (nlen > 0 && is_blank(*name)) {
    name++;
    nlen--;
  }
  while (nlen > 0 && is_blank(name[nlen - 1])) {
    nlen--;
  }
  if (nlen == 0) {
    record_error(c, c->line, "%s:%d: empty section name '[]'", c->path, c->line);
    return;
  }
  if (memchr(name, '[', nlen) != NULL || memchr(name, ']', nlen) != NULL) {
    record_error(c, c->line, "%s:%d: a section name cannot contain '[' or ']'", c->path, c->line);
    return;
  }
  /* inih keeps the section name in a 50-byte buffer and would cut a
   * longer one silently (MAX_SECTION in ini.c, not in its header). */
  char sec[50];
  if (nlen >= sizeof sec || nlen + 3 >= n) {
    record_error(c, c->line, "%s:%d: section name longer than %zu characters", c->path, c->line,
                 sizeof sec - 1);
    return;
  }
  memcpy(sec, name, nlen);
  sec[nlen] = '\0';
  if (is_extra(c, sec)) {
    if (extra_entry(c, sec, NULL, NULL, c->line) != 0) {
      return;
    }
  } else if (probe_section(c, sec, c->line) != 0) {
    return;
  }
  if (cli_origins_add_section(c->org, sec, c->line) != 0) {
    c->oom = 1;
    return;
  }
  snprintf(out, n, "[%s]\n", sec);
}

/* The ini_reader: fgets-like, one line of the file per call. */
static char *read_line(char *str, int num, void *stream) {
  ini_ctx *c = stream;
  if (c->pos >= c->len || num < 4) {
    return NULL;
  }
  const char *p = c->text + c->pos;
  const char *nl = memchr(p, '\n', c->len - c->pos);
  size_t len = nl ? (size_t)(nl - p) : c->len - c->pos;
  c->pos += len + (nl ? 1 : 0);
  c->line++;
  str[0] = '\0';
  if (memchr(p, '\0', len) != NULL) {
    record_error(c, c->line, "%s:%d: the line contains a NUL byte (is this a text file?)", c->path, c->line);
    return str;
  }
  while (len > 0 && is_blank(*p)) {
    p++;
    len--;
  }
  if (len == 0 || *p == ';' || *p == '#') {
    return str;
  }
  /* A comment starts at ';' or '#' after a blank, as inih's inline
   * comments do: "mu = 24.5e3 ; Pa". */
  for (size_t i = 1; i < len; i++) {
    if ((p[i] == ';' || p[i] == '#') && is_blank(p[i - 1])) {
      len = i;
      break;
    }
  }
  while (len > 0 && is_blank(p[len - 1])) {
    len--;
  }
  if (*p == '[') {
    lex_section(c, p, len, str, (size_t)num);
    return str;
  }
  if (len + 2 > (size_t)num) {
    record_error(c, c->line, "%s:%d: line longer than %d characters (not counting comments)", c->path,
                 c->line, num - 2);
    return str;
  }
  memcpy(str, p, len);
  str[len] = '\n';
  str[len + 1] = '\0';
  return str;
}

static int on_key(void *user, const char *section, const char *name, const char *value) {
  ini_ctx *c = user;
  const int line = c->line;
  if (name == NULL) {
    /* inih built with INI_CALL_HANDLER_ON_NEW_SECTION: the reader has
     * already seen the header. */
    return 1;
  }
  if (c->err_line != 0) {
    return 1; /* the first error is reported; nothing after it matters */
  }
  if (value == NULL) {
    record_error(c, line, "%s:%d: %s: expected 'key = value'", c->path, line, name);
    return 0;
  }
  if (section[0] == '\0') {
    record_error(c, line, "%s:%d: %s: key outside any section; put it below its [section] header", c->path,
                 line, name);
    return 0;
  }
  const cli_key_origin *prev = cli_origins_find_key(c->org, section, name);
  if (prev != NULL) {
    record_error(c, line, "%s:%d: [%s] %s: duplicate key, already set on line %d", c->path, line, section,
                 name, prev->line);
    return 0;
  }
  vsc_error err;
  memset(&err, 0, sizeof err);
  if (is_extra(c, section)) {
    if (extra_entry(c, section, name, value, line) != 0) {
      return 0;
    }
  } else if (vsc_config_set(c->cfg, section, name, value, &err) != VSC_OK) {
    record_error(c, line, "%s:%d: [%s] %s: %s", c->path, line, section, name, err.message);
    return 0;
  }
  if (cli_origins_set_key(c->org, section, name, line, NULL) != 0) {
    c->oom = 1;
    return 0;
  }
  return 1;
}

/* The text of line `line` (1-based), for a syntax error inih found. */
static void quote_line(const ini_ctx *c, int line, char *out, size_t n) {
  const char *p = c->text;
  const char *end = c->text + c->len;
  for (int i = 1; i < line && p < end; i++) {
    const char *nl = memchr(p, '\n', (size_t)(end - p));
    p = nl ? nl + 1 : end;
  }
  while (p < end && is_blank(*p)) {
    p++;
  }
  size_t len = 0;
  while (p + len < end && p[len] != '\n' && p[len] != '\r' && len < 60) {
    len++;
  }
  snprintf(out, n, "%.*s%s", (int)len, p, len == 60 ? "..." : "");
}

/* An empty [branch.NAME] still declares a branch: create it (with the
 * default model) so that validation names the keys it lacks, rather than
 * dropping the section silently. */
static int create_empty_branches(ini_ctx *c) {
  for (size_t i = 0; i < c->org->n_sections; i++) {
    const cli_section_origin *s = &c->org->sections[i];
    if (strncmp(s->name, "branch.", 7) != 0) {
      continue;
    }
    int has_keys = 0;
    for (size_t k = 0; k < c->org->n_keys && !has_keys; k++) {
      has_keys = strcmp(c->org->keys[k].section, s->name) == 0;
    }
    vsc_error err;
    memset(&err, 0, sizeof err);
    if (!has_keys && vsc_config_set(c->cfg, s->name, "model", "gent", &err) != VSC_OK) {
      record_error(c, s->line, "%s:%d: [%s]: %s", c->path, s->line, s->name, err.message);
      return -1;
    }
  }
  return 0;
}

int cli_config_load(const char *path, vsc_config *cfg, cli_origins *org, char *msg, size_t n) {
  return cli_config_load_ex(path, cfg, org, NULL, msg, n);
}

int cli_config_parse_ex(const char *name, const char *text, size_t len, vsc_config *cfg, cli_origins *org,
                        const cli_config_extra *extra, char *msg, size_t n) {
  vsc_config_init(cfg);
  cli_origins_init(org, name);
  if (len > CLI_CONFIG_MAX_BYTES) {
    cli_msgf(msg, n, "%s: larger than %d bytes: not a viscodea configuration file", name, CLI_CONFIG_MAX_BYTES);
    return CLI_EXIT_USAGE;
  }
  ini_ctx c;
  memset(&c, 0, sizeof c);
  c.path = name;
  c.text = text;
  c.len = len;
  c.cfg = cfg;
  c.org = org;
  c.extra = extra;
  if (len >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0) {
    c.pos = 3; /* a UTF-8 byte-order mark, as some editors write */
  }
  const int ret = ini_parse_stream(read_line, &c, on_key, &c);
  if (ret == 0 && !c.oom && c.err_line == 0) {
    create_empty_branches(&c);
  }
  int rc = CLI_EXIT_OK;
  if (c.oom || ret == -2) {
    cli_msgf(msg, n, "%s: out of memory reading the file", name);
    rc = CLI_EXIT_NUMERIC;
  } else if (ret > 0 && (c.err_line == 0 || ret < c.err_line)) {
    /* inih's own syntax check fired first: a line that is neither a
     * section header nor key = value. */
    char quoted[80];
    quote_line(&c, ret, quoted, sizeof quoted);
    cli_msgf(msg, n, "%s:%d: expected '[section]' or 'key = value', found '%s'", name, ret, quoted);
    rc = CLI_EXIT_USAGE;
  } else if (c.err_line != 0) {
    cli_msgf(msg, n, "%s", c.err);
    rc = CLI_EXIT_USAGE;
  } else if (ret < 0) {
    cli_msgf(msg, n, "%s: the INI parser failed (code %d)", name, ret);
    rc = CLI_EXIT_IO;
  }
  return rc;
}

int cli_config_parse(const char *name, const char *text, size_t len, vsc_config *cfg, cli_origins *org,
                     char *msg, size_t n) {
  return cli_config_parse_ex(name, text, len, cfg, org, NULL, msg, n);
}

int cli_config_load_ex(const char *path, vsc_config *cfg, cli_origins *org, const cli_config_extra *extra,
                       char *msg, size_t n) {
  vsc_config_init(cfg);
  cli_origins_init(org, path);
  char *text = NULL;
  size_t len = 0;
  int rc = cli_read_file(path, "configuration ", CLI_CONFIG_MAX_BYTES, ": not a viscodea configuration file", &text,
                         &len, msg, n);
  if (rc != CLI_EXIT_OK) {
    return rc;
  }
  rc = cli_config_parse_ex(path, text, len, cfg, org, extra, msg, n);
  free(text);
  return rc;
}

/* A relative [voltage] file written in the configuration file names a
 * file beside it (as an #include does); one given by --set is relative to
 * the working directory, like every other command-line path. */
int cli_config_resolve_paths(const char *config_path, vsc_config *cfg, const cli_origins *org, char *msg,
                             size_t n) {
  const cli_key_origin *k = cli_origins_find_key(org, "voltage", "file");
  if (cfg->voltage.file[0] == '\0' || cfg->voltage.file[0] == '/' || k == NULL || k->line <= 0) {
    return CLI_EXIT_OK;
  }
  const char *slash = strrchr(config_path, '/');
  if (slash == NULL) {
    return CLI_EXIT_OK;
  }
  char joined[VSC_PATH_MAX];
  const int len = snprintf(joined, sizeof joined, "%.*s/%s", (int)(slash - config_path), config_path,
                           cfg->voltage.file);
  if (len < 0 || (size_t)len >= sizeof joined) {
    cli_msgf(msg, n, "%s:%d: [voltage] file: the path beside the configuration is longer than %d characters",
             config_path, k->line, VSC_PATH_MAX - 1);
    return CLI_EXIT_USAGE;
  }
  memcpy(cfg->voltage.file, joined, (size_t)len + 1);
  return CLI_EXIT_OK;
}
