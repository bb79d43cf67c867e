/* Provenance of configuration values: see origins.h. */
#include "origins.h"

#include <stdlib.h>
#include <string.h>

#include "cli.h"

void cli_origins_init(cli_origins *o, const char *path) {
  memset(o, 0, sizeof *o);
  o->path = path;
}

void cli_origins_free(cli_origins *o) {
  free(o->keys);
  free(o->sections);
  memset(o, 0, sizeof *o);
}

/* Returns the array grown to hold one more element (items itself when it
 * has room), or NULL when out of memory (items is then still valid). */
static void *reserve(void *items, size_t *cap, size_t used, size_t size) {
  if (used < *cap) {
    return items;
  }
  const size_t want = *cap ? 2 * *cap : 16;
  void *p = realloc(items, want * size);
  if (p != NULL) {
    *cap = want;
  }
  return p;
}

static size_t key_index(const cli_origins *o, const char *section, const char *key) {
  for (size_t i = 0; i < o->n_keys; i++) {
    if (strcmp(o->keys[i].section, section) == 0 && strcmp(o->keys[i].key, key) == 0) {
      return i;
    }
  }
  return o->n_keys;
}

const cli_key_origin *cli_origins_find_key(const cli_origins *o, const char *section, const char *key) {
  const size_t i = key_index(o, section, key);
  return i < o->n_keys ? &o->keys[i] : NULL;
}

int cli_origins_set_key(cli_origins *o, const char *section, const char *key, int line, const char *arg) {
  const size_t i = key_index(o, section, key);
  cli_key_origin *k = i < o->n_keys ? &o->keys[i] : NULL;
  if (k == NULL) {
    cli_key_origin *keys = reserve(o->keys, &o->cap_keys, o->n_keys, sizeof *o->keys);
    if (keys == NULL) {
      return -1;
    }
    o->keys = keys;
    k = &o->keys[o->n_keys++];
    snprintf(k->section, sizeof k->section, "%s", section);
    snprintf(k->key, sizeof k->key, "%s", key);
  }
  k->line = line;
  k->arg = arg;
  return 0;
}

const cli_section_origin *cli_origins_find_section(const cli_origins *o, const char *name) {
  for (size_t i = 0; i < o->n_sections; i++) {
    if (strcmp(o->sections[i].name, name) == 0) {
      return &o->sections[i];
    }
  }
  return NULL;
}

int cli_origins_add_section(cli_origins *o, const char *name, int line) {
  if (cli_origins_find_section(o, name) != NULL) {
    return 0;
  }
  cli_section_origin *sections = reserve(o->sections, &o->cap_sections, o->n_sections, sizeof *o->sections);
  if (sections == NULL) {
    return -1;
  }
  o->sections = sections;
  cli_section_origin *s = &o->sections[o->n_sections++];
  snprintf(s->name, sizeof s->name, "%s", name);
  s->line = line;
  return 0;
}

void cli_origins_explain(const cli_origins *o, const vsc_error *err, char *msg, size_t n) {
  /* The library names keys "section.key"; sections may contain dots
   * (branch.beta), keys never do, so the last dot separates them. */
  const char *dot = strrchr(err->key, '.');
  if (dot == NULL || dot == err->key) {
    cli_msgf(msg, n, "%s: %s", o->path, err->message);
    return;
  }
  char section[96];
  snprintf(section, sizeof section, "%.*s", (int)(dot - err->key), err->key);
  const char *key = dot + 1;
  if (err->status == VSC_EMISSING) {
    const cli_section_origin *s = cli_origins_find_section(o, section);
    if (s != NULL) {
      cli_msgf(msg, n, "%s:%d: [%s] %s: %s (add it to the [%s] section that starts on line %d)", o->path,
               s->line, section, key, err->message, section, s->line);
    } else {
      cli_msgf(msg, n, "%s: [%s] %s: %s (the file has no [%s] section)", o->path, section, key, err->message,
               section);
    }
    return;
  }
  const cli_key_origin *k = cli_origins_find_key(o, section, key);
  if (k != NULL && k->arg != NULL) {
    cli_msgf(msg, n, "--set %s: %s", k->arg, err->message);
  } else if (k != NULL) {
    cli_msgf(msg, n, "%s:%d: [%s] %s: %s", o->path, k->line, section, key, err->message);
  } else {
    /* A default value that is out of range only together with another
     * value: no line to point at, but still the file and the key. */
    cli_msgf(msg, n, "%s: [%s] %s: %s", o->path, section, key, err->message);
  }
}
