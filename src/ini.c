/* The INI reader: text -> entries with their lines (vsc_ini_parse), then
 * entries -> vsc_config through vsc_config_set() (vsc_ini_config), with
 * the --set overrides, a fit's [dataset.NAME] sections and relative paths;
 * and the messages that point at the line that set a key
 * (vsc_ini_locate). The grammar is documented in viscodea.h ("INI
 * grammar"). Bytes in, struct out: no global state, fuzzed
 * (tests/fuzz/fuzz_config.c, fuzz_set.c). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "input.h"
#include "viscodea/viscodea.h"

#define NAME_MAX_LEN 95 /* longest section or key name */
#define DATASET_PREFIX "dataset."
#define DATASET_PREFIX_LEN 8

typedef struct ini_entry {
  char *section; /* owned */
  char *key;     /* NULL for a section header */
  char *value;   /* NULL for a section header */
  int line;
} ini_entry;

typedef struct ini_override {
  char *section, *key, *value, *label;
} ini_override;

typedef struct ini_dataset {
  char *name; /* NAME of [dataset.NAME] */
  char *file; /* resolved against the base folder; NULL: none */
  int line;   /* of its first header */
} ini_dataset;

struct vsc_ini {
  char *file;     /* name in messages */
  char *base_dir; /* NULL: none */
  char *text;     /* a copy of the bytes, NUL-terminated */
  size_t len;
  ini_entry *e;
  size_t n, cap;
  ini_override *ov;
  size_t n_ov, cap_ov;
  ini_dataset *ds;
  int n_ds, cap_ds;
};

/* ---- small helpers ------------------------------------------------------ */

static char *dup_n(const char *p, size_t n) {
  char *s = malloc(n + 1);
  if (s) {
    memcpy(s, p, n);
    s[n] = '\0';
  }
  return s;
}

static char *dup_s(const char *p) { return dup_n(p, strlen(p)); }

/* Grows *items to hold one more element of size bytes; -1 when out of memory. */
static int reserve(void **items, size_t *cap, size_t used, size_t size) {
  if (used < *cap) {
    return 0;
  }
  const size_t want = *cap ? 2 * *cap : 16;
  void *p = realloc(*items, want * size);
  if (p == NULL) {
    return -1;
  }
  *items = p;
  *cap = want;
  return 0;
}

static void trim(const char **b, const char **e) {
  while (*b < *e && vsc_input_blank(**b)) {
    (*b)++;
  }
  while (*e > *b && vsc_input_blank((*e)[-1])) {
    (*e)--;
  }
}

static int is_dataset(const char *section) {
  return strncmp(section, DATASET_PREFIX, DATASET_PREFIX_LEN) == 0 && section[DATASET_PREFIX_LEN] != '\0';
}

void vsc_ini_free(vsc_ini *ini) {
  if (ini == NULL) {
    return;
  }
  for (size_t i = 0; i < ini->n; i++) {
    free(ini->e[i].section);
    free(ini->e[i].key);
    free(ini->e[i].value);
  }
  for (size_t i = 0; i < ini->n_ov; i++) {
    free(ini->ov[i].section);
    free(ini->ov[i].key);
    free(ini->ov[i].value);
    free(ini->ov[i].label);
  }
  for (int i = 0; i < ini->n_ds; i++) {
    free(ini->ds[i].name);
    free(ini->ds[i].file);
  }
  free(ini->e);
  free(ini->ov);
  free(ini->ds);
  free(ini->file);
  free(ini->base_dir);
  free(ini->text);
  free(ini);
}

/* ---- parsing ------------------------------------------------------------ */

/* (section, key) -> first entry, to find duplicates in linear time. */
typedef struct key_index {
  size_t *slot; /* entry index + 1, 0 empty */
  size_t cap;   /* a power of two */
  size_t used;
} key_index;

static uint64_t hash_key(const char *section, const char *key) {
  uint64_t h = 1469598103934665603ull;
  for (const char *p = section; *p; p++) {
    h = (h ^ (unsigned char)*p) * 1099511628211ull;
  }
  h = (h ^ 1u) * 1099511628211ull;
  for (const char *p = key; *p; p++) {
    h = (h ^ (unsigned char)*p) * 1099511628211ull;
  }
  return h;
}

/* The entry already holding (section, key), or NULL after recording entry
 * i as holding it; *oom = 1 when out of memory. */
static const ini_entry *index_key(key_index *x, const vsc_ini *ini, size_t i, int *oom) {
  if (2 * (x->used + 1) > x->cap) {
    const size_t cap = x->cap ? 2 * x->cap : 64;
    size_t *slot = calloc(cap, sizeof *slot);
    if (slot == NULL) {
      *oom = 1;
      return NULL;
    }
    for (size_t k = 0; k < x->cap; k++) {
      if (x->slot[k]) {
        const ini_entry *e = &ini->e[x->slot[k] - 1];
        size_t h = (size_t)hash_key(e->section, e->key) & (cap - 1);
        while (slot[h]) {
          h = (h + 1) & (cap - 1);
        }
        slot[h] = x->slot[k];
      }
    }
    free(x->slot);
    x->slot = slot;
    x->cap = cap;
  }
  const ini_entry *e = &ini->e[i];
  size_t h = (size_t)hash_key(e->section, e->key) & (x->cap - 1);
  while (x->slot[h]) {
    const ini_entry *o = &ini->e[x->slot[h] - 1];
    if (strcmp(o->section, e->section) == 0 && strcmp(o->key, e->key) == 0) {
      return o;
    }
    h = (h + 1) & (x->cap - 1);
  }
  x->slot[h] = i + 1;
  x->used++;
  return NULL;
}

static int add_entry(vsc_ini *ini, const char *section, const char *kb, size_t kn, const char *vb, size_t vn,
                     int line) {
  void *items = ini->e;
  if (reserve(&items, &ini->cap, ini->n, sizeof *ini->e) != 0) {
    return VSC_ENOMEM;
  }
  ini->e = items;
  ini_entry *e = &ini->e[ini->n];
  memset(e, 0, sizeof *e);
  e->line = line;
  e->section = dup_s(section);
  if (e->section == NULL) {
    return VSC_ENOMEM;
  }
  if (kb != NULL) {
    e->key = dup_n(kb, kn);
    e->value = dup_n(vb, vn);
    if (e->key == NULL || e->value == NULL) {
      free(e->section);
      free(e->key);
      free(e->value);
      return VSC_ENOMEM;
    }
  }
  ini->n++;
  return VSC_OK;
}

static ini_dataset *find_dataset(const vsc_ini *ini, const char *name) {
  for (int i = 0; i < ini->n_ds; i++) {
    if (strcmp(ini->ds[i].name, name) == 0) {
      return &ini->ds[i];
    }
  }
  return NULL;
}

/* A [dataset.NAME] header: its record (the first header's line). */
static int add_dataset(vsc_ini *ini, const char *section, int line) {
  const char *name = section + DATASET_PREFIX_LEN;
  if (find_dataset(ini, name) != NULL) {
    return VSC_OK;
  }
  void *items = ini->ds;
  size_t cap = (size_t)ini->cap_ds;
  if (reserve(&items, &cap, (size_t)ini->n_ds, sizeof *ini->ds) != 0) {
    return VSC_ENOMEM;
  }
  ini->ds = items;
  ini->cap_ds = (int)cap;
  ini_dataset *d = &ini->ds[ini->n_ds];
  memset(d, 0, sizeof *d);
  d->line = line;
  if ((d->name = dup_s(name)) == NULL) {
    return VSC_ENOMEM;
  }
  ini->n_ds++;
  return VSC_OK;
}

/* A "[name]" line (comment and surrounding blanks removed): the header's
 * entry; section becomes name. */
static int parse_header(vsc_ini *ini, const char *b, const char *e, int line, char *section, vsc_error *err) {
  const char *f = ini->file;
  if (e[-1] != ']') {
    if (memchr(b, ']', (size_t)(e - b)) != NULL) {
      return vsc_error_at(err, VSC_EFORMAT, "", f, line, "unexpected text after the section header");
    }
    return vsc_error_at(err, VSC_EFORMAT, "", f, line, "a section header needs a closing ']'");
  }
  const char *nb = b + 1;
  const char *ne = e - 1;
  trim(&nb, &ne);
  if (nb == ne) {
    return vsc_error_at(err, VSC_EFORMAT, "", f, line, "empty section name '[]'");
  }
  if (memchr(nb, '[', (size_t)(ne - nb)) != NULL || memchr(nb, ']', (size_t)(ne - nb)) != NULL) {
    return vsc_error_at(err, VSC_EFORMAT, "", f, line, "a section name cannot contain '[' or ']'");
  }
  if (ne - nb > NAME_MAX_LEN) {
    return vsc_error_at(err, VSC_EFORMAT, "", f, line, "section name longer than %d characters", NAME_MAX_LEN);
  }
  memcpy(section, nb, (size_t)(ne - nb));
  section[ne - nb] = '\0';
  int rc = add_entry(ini, section, NULL, 0, NULL, 0, line);
  if (rc == VSC_OK && is_dataset(section)) {
    rc = add_dataset(ini, section, line);
  }
  return rc;
}

/* A "key = value" line of [section] (comment and surrounding blanks
 * removed): its entry, unless the key is there already. */
static int parse_key(vsc_ini *ini, key_index *x, const char *b, const char *e, int line, const char *section,
                     vsc_error *err) {
  const char *f = ini->file;
  const char *eq = memchr(b, '=', (size_t)(e - b));
  if (eq == NULL) {
    char shown[80];
    vsc_input_excerpt(b, e, shown, sizeof shown);
    return vsc_error_at(err, VSC_EFORMAT, "", f, line, "expected '[section]' or 'key = value', found '%s'", shown);
  }
  const char *kb = b;
  const char *ke = eq;
  const char *vb = eq + 1;
  const char *ve = e;
  trim(&kb, &ke);
  trim(&vb, &ve);
  if (kb == ke) {
    return vsc_error_at(err, VSC_EFORMAT, "", f, line, "expected 'key = value': no key before the '='");
  }
  char key[NAME_MAX_LEN + 1];
  if (ke - kb > NAME_MAX_LEN) {
    return vsc_error_at(err, VSC_EFORMAT, "", f, line, "key longer than %d characters", NAME_MAX_LEN);
  }
  memcpy(key, kb, (size_t)(ke - kb));
  key[ke - kb] = '\0';
  if (section[0] == '\0') {
    return vsc_error_at(err, VSC_EFORMAT, "", f, line, "%s: key outside any section; put it below its [section] header",
                        key);
  }
  int rc = add_entry(ini, section, kb, (size_t)(ke - kb), vb, (size_t)(ve - vb), line);
  if (rc != VSC_OK) {
    return rc;
  }
  int oom = 0;
  const ini_entry *prev = index_key(x, ini, ini->n - 1, &oom);
  if (oom) {
    return VSC_ENOMEM;
  }
  if (prev != NULL) {
    char dotted[2 * NAME_MAX_LEN + 2];
    snprintf(dotted, sizeof dotted, "%s.%s", section, key);
    return vsc_error_at(err, VSC_EFORMAT, dotted, f, line, "[%s] %s: duplicate key, already set on line %d", section,
                        key, prev->line);
  }
  if (is_dataset(section) && strcmp(key, "file") == 0 && ve > vb) {
    ini_dataset *d = find_dataset(ini, section + DATASET_PREFIX_LEN);
    if ((d->file = vsc_input_join(ini->base_dir, ini->e[ini->n - 1].value)) == NULL) {
      return VSC_ENOMEM;
    }
  }
  return VSC_OK;
}

/* One line without its '\n'. section: the current section's name ("" before
 * any), replaced by a header. */
static int parse_line(vsc_ini *ini, key_index *x, const char *b, const char *e, int line, char *section,
                      vsc_error *err) {
  if (memchr(b, '\0', (size_t)(e - b)) != NULL) {
    return vsc_error_at(err, VSC_EFORMAT, "", ini->file, line, "the line contains a NUL byte (is this a text file?)");
  }
  if (!vsc_input_utf8(b, (size_t)(e - b))) {
    return vsc_error_at(err, VSC_EFORMAT, "", ini->file, line, "not UTF-8 text");
  }
  while (b < e && vsc_input_blank(*b)) {
    b++;
  }
  if (b == e || *b == ';' || *b == '#') {
    return VSC_OK;
  }
  /* a comment starts at ';' or '#' after a blank: "mu = 24.5e3 ; Pa" */
  for (const char *p = b + 1; p < e; p++) {
    if ((*p == ';' || *p == '#') && vsc_input_blank(p[-1])) {
      e = p;
      break;
    }
  }
  trim(&b, &e);
  return *b == '[' ? parse_header(ini, b, e, line, section, err) : parse_key(ini, x, b, e, line, section, err);
}

int vsc_ini_parse(const char *text, size_t len, const char *file_name, const char *base_dir, vsc_ini **out,
                  vsc_error *err) {
  const char *name = file_name ? file_name : "(input)";
  if (out == NULL || (text == NULL && len > 0)) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_ini_parse: NULL argument");
  }
  *out = NULL;
  if (len > VSC_INI_MAX_BYTES) {
    return vsc_error_set(err, VSC_EFORMAT, "", "%s: larger than %d bytes: not a viscodea configuration file", name,
                         VSC_INI_MAX_BYTES);
  }
  vsc_ini *ini = calloc(1, sizeof *ini);
  if (ini == NULL || (ini->file = dup_s(name)) == NULL ||
      (base_dir && base_dir[0] && (ini->base_dir = dup_s(base_dir)) == NULL) ||
      (ini->text = dup_n(text ? text : "", len)) == NULL) {
    vsc_ini_free(ini);
    return vsc_error_set(err, VSC_ENOMEM, "", "%s: out of memory reading the file", name);
  }
  ini->len = len;
  key_index x = {NULL, 0, 0};
  char section[NAME_MAX_LEN + 1] = "";
  size_t pos = 0;
  if (len >= 3 && memcmp(ini->text, "\xEF\xBB\xBF", 3) == 0) {
    pos = 3; /* a UTF-8 byte-order mark, as some editors write */
  }
  int line = 0;
  int rc = VSC_OK;
  while (pos < len && rc == VSC_OK) {
    const char *b = ini->text + pos;
    const char *nl = memchr(b, '\n', len - pos);
    const char *e = nl ? nl : ini->text + len;
    pos = (size_t)(e - ini->text) + (nl ? 1 : 0);
    if (++line == INT32_MAX) {
      rc = vsc_error_set(err, VSC_EFORMAT, "", "%s: too many lines", name);
      break;
    }
    rc = parse_line(ini, &x, b, e, line, section, err);
  }
  free(x.slot);
  if (rc == VSC_ENOMEM) {
    vsc_error_set(err, VSC_ENOMEM, "", "%s: out of memory reading the file", name);
  }
  if (rc != VSC_OK) {
    vsc_ini_free(ini);
    return rc;
  }
  *out = ini;
  return VSC_OK;
}

int vsc_ini_read(const char *path, vsc_ini **out, vsc_error *err) {
  if (path == NULL || out == NULL) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_ini_read: NULL argument");
  }
  *out = NULL;
  char *text = NULL;
  size_t len = 0;
  int rc = vsc_input_read_file(path, VSC_INI_MAX_BYTES, "configuration ", ": not a viscodea configuration file", &text,
                               &len, err);
  if (rc != VSC_OK) {
    return rc;
  }
  /* the folder of path: relative paths in the file start there */
  const char *slash = strrchr(path, '/');
  char *dir = slash ? dup_n(path, slash == path ? 1 : (size_t)(slash - path)) : NULL;
  if (slash && dir == NULL) {
    free(text);
    return vsc_error_set(err, VSC_ENOMEM, "", "%s: out of memory reading the file", path);
  }
  rc = vsc_ini_parse(text, len, path, dir, out, err);
  free(dir);
  free(text);
  return rc;
}

/* ---- overrides ---------------------------------------------------------- */

/* Copies [b, e) trimmed into out (n bytes); -1 when it does not fit. */
static int copy_trimmed(const char *b, const char *e, char *out, size_t n) {
  trim(&b, &e);
  if ((size_t)(e - b) >= n) {
    return -1;
  }
  memcpy(out, b, (size_t)(e - b));
  out[e - b] = '\0';
  return 0;
}

/* "SECTION.KEY=VALUE" into its parts (value malloc'd, the caller frees);
 * label names the assignment in messages. VSC_OK, VSC_EINVAL, VSC_ENOMEM. */
static int split_assignment(const char *assignment, const char *label, char *section, char *key, char **value,
                            vsc_error *err) {
  static const char expected[] = "expected SECTION.KEY=VALUE, e.g. branch.beta.tau=150";
  *value = NULL;
  const char *eq = strchr(assignment, '=');
  if (eq == NULL) {
    return vsc_error_set(err, VSC_EINVAL, "", "%s: no '=': %s", label, expected);
  }
  char dotted[2 * NAME_MAX_LEN + 2];
  if (copy_trimmed(assignment, eq, dotted, sizeof dotted) != 0) {
    return vsc_error_set(err, VSC_EINVAL, "", "%s: key too long: %s", label, expected);
  }
  const char *dot = strrchr(dotted, '.');
  if (dot == NULL || copy_trimmed(dotted, dot, section, NAME_MAX_LEN + 1) != 0 ||
      copy_trimmed(dot + 1, dot + 1 + strlen(dot + 1), key, NAME_MAX_LEN + 1) != 0 || section[0] == '\0' ||
      key[0] == '\0') {
    return vsc_error_set(err, VSC_EINVAL, dotted, "%s: '%s' is not SECTION.KEY: %s", label, dotted, expected);
  }
  const char *vb = eq + 1;
  const char *ve = vb + strlen(vb);
  trim(&vb, &ve);
  if ((*value = dup_n(vb, (size_t)(ve - vb))) == NULL) {
    return vsc_error_set(err, VSC_ENOMEM, "", "%s: out of memory", label);
  }
  return VSC_OK;
}

/* The assignment split and set on cfg (a scratch one to check it), with
 * messages "LABEL: reason" (label NULL: "--set ASSIGNMENT", copied into
 * label_buf). On VSC_OK *value is the value, malloc'd for the caller. */
static int apply_assignment(vsc_config *cfg, const char *assignment, const char **label, char *label_buf,
                            size_t label_n, char *section, char *key, char **value, vsc_error *err) {
  if (*label == NULL) {
    snprintf(label_buf, label_n, "--set %s", assignment);
    *label = label_buf;
  }
  int rc = split_assignment(assignment, *label, section, key, value, err);
  if (rc == VSC_OK && (rc = vsc_config_set(cfg, section, key, *value, err)) != VSC_OK) {
    vsc_error_set(err, rc, err->key, "%s: %s", *label, err->message);
    free(*value);
    *value = NULL;
  }
  return rc;
}

int vsc_config_override(vsc_config *cfg, const char *assignment, const char *label, vsc_error *err) {
  vsc_error scratch_err;
  err = err ? err : &scratch_err; /* the messages are built from it */
  if (cfg == NULL || assignment == NULL) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_config_override: NULL argument");
  }
  char buf[64 + 2 * NAME_MAX_LEN];
  char section[NAME_MAX_LEN + 1];
  char key[NAME_MAX_LEN + 1];
  char *value = NULL;
  const int rc = apply_assignment(cfg, assignment, &label, buf, sizeof buf, section, key, &value, err);
  free(value);
  return rc;
}

int vsc_ini_override(vsc_ini *ini, const char *assignment, const char *label, vsc_error *err) {
  vsc_error scratch_err;
  err = err ? err : &scratch_err; /* the messages are built from it */
  if (ini == NULL || assignment == NULL) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_ini_override: NULL argument");
  }
  /* the key and the value, checked now on a scratch configuration for a
   * message at the argument; applied by vsc_ini_config() */
  vsc_config scratch;
  vsc_config_init(&scratch);
  char buf[64 + 2 * NAME_MAX_LEN];
  char section[NAME_MAX_LEN + 1];
  char key[NAME_MAX_LEN + 1];
  char *value = NULL;
  const int rc = apply_assignment(&scratch, assignment, &label, buf, sizeof buf, section, key, &value, err);
  if (rc != VSC_OK) {
    return rc;
  }
  void *items = ini->ov;
  ini_override o = {dup_s(section), dup_s(key), value, dup_s(label)};
  if (o.section == NULL || o.key == NULL || o.label == NULL ||
      reserve(&items, &ini->cap_ov, ini->n_ov, sizeof *ini->ov) != 0) {
    free(o.section);
    free(o.key);
    free(o.value);
    free(o.label);
    return vsc_error_set(err, VSC_ENOMEM, "", "%s: out of memory", label);
  }
  ini->ov = items;
  ini->ov[ini->n_ov++] = o;
  return VSC_OK;
}

static int split_dotted(const char *dotted, char *section, char *key);

/* Removes entry i (its strings freed), keeping the order. */
static void drop_entry(vsc_ini *ini, size_t i) {
  free(ini->e[i].section);
  free(ini->e[i].key);
  free(ini->e[i].value);
  memmove(ini->e + i, ini->e + i + 1, (ini->n - i - 1) * sizeof *ini->e);
  ini->n--;
}

int vsc_ini_unset(vsc_ini *ini, const char *name, const char *label, vsc_error *err) {
  vsc_error scratch_err;
  err = err ? err : &scratch_err;
  if (ini == NULL || name == NULL) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_ini_unset: NULL argument");
  }
  char buf[64 + 2 * NAME_MAX_LEN];
  if (label == NULL) {
    snprintf(buf, sizeof buf, "--unset %s", name);
    label = buf;
  }
  char want[2 * NAME_MAX_LEN + 2];
  const char *p = name;
  while (*p == ' ' || *p == '\t') {
    p++;
  }
  snprintf(want, sizeof want, "%s", p);
  for (size_t len = strlen(want); len > 0 && (want[len - 1] == ' ' || want[len - 1] == '\t'); len--) {
    want[len - 1] = '\0';
  }
  size_t dropped = 0;
  for (size_t i = ini->n; i-- > 0;) {
    if (strcmp(ini->e[i].section, want) == 0) {
      drop_entry(ini, i);
      dropped++;
    }
  }
  if (dropped > 0) {
    for (int d = ini->n_ds; d-- > 0;) {
      if (is_dataset(want) && strcmp(ini->ds[d].name, want + DATASET_PREFIX_LEN) == 0) {
        free(ini->ds[d].name);
        free(ini->ds[d].file);
        memmove(ini->ds + d, ini->ds + d + 1, (size_t)(ini->n_ds - d - 1) * sizeof *ini->ds);
        ini->n_ds--;
      }
    }
    return VSC_OK;
  }
  char section[NAME_MAX_LEN + 1];
  char key[NAME_MAX_LEN + 1];
  if (split_dotted(want, section, key) == 0) {
    for (size_t i = ini->n; i-- > 0;) {
      if (ini->e[i].key != NULL && strcmp(ini->e[i].section, section) == 0 && strcmp(ini->e[i].key, key) == 0) {
        drop_entry(ini, i);
        dropped++;
      }
    }
  }
  if (dropped > 0) {
    return VSC_OK;
  }
  char list[400];
  size_t used = 0;
  list[0] = '\0';
  for (size_t i = 0; i < ini->n && used < sizeof list; i++) {
    if (ini->e[i].key == NULL) {
      used += (size_t)snprintf(list + used, sizeof list - used, "%s%s", used ? ", " : "", ini->e[i].section);
    }
  }
  return vsc_error_set(err, VSC_EINVAL, "", "%s: %s has no section [%s] and no such key; its sections: %s", label,
                       ini->file, want, list[0] ? list : "none");
}

/* ---- entries -> configuration ------------------------------------------- */

static int valid_dataset_name(const char *name) {
  const size_t len = strlen(name);
  if (len == 0 || len >= VSC_NAME_MAX) {
    return 0;
  }
  for (const char *p = name; *p; p++) {
    const char c = *p;
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-')) {
      return 0;
    }
  }
  return 1;
}

/* Splits a dataset's "SECTION.KEY" at its last dot; -1 when it is not one. */
static int split_dotted(const char *dotted, char *section, char *key) {
  const char *dot = strrchr(dotted, '.');
  if (dot == NULL || dot == dotted || dot[1] == '\0' || (size_t)(dot - dotted) > NAME_MAX_LEN) {
    return -1;
  }
  memcpy(section, dotted, (size_t)(dot - dotted));
  section[dot - dotted] = '\0';
  snprintf(key, NAME_MAX_LEN + 1, "%s", dot + 1);
  return 0;
}

/* "FILE:LINE: [section] key: reason" from an error err already holds. */
static int at_key(const vsc_ini *ini, const ini_entry *e, vsc_error *err) {
  return vsc_error_at(err, err->status, err->key, ini->file, e->line, "[%s] %s: %s", e->section, e->key, err->message);
}

/* A line of a [dataset.NAME] section: "file = DATA.csv", or an override
 * "SECTION.KEY = VALUE" checked against a scratch configuration. */
static int dataset_entry(const vsc_ini *ini, const ini_entry *e, vsc_error *err) {
  if (strcmp(e->key, "file") == 0) {
    if (e->value[0] == '\0') {
      return vsc_error_at(err, VSC_EINVAL, "", ini->file, e->line, "[%s] file: expected the name of a data file",
                          e->section);
    }
    return VSC_OK;
  }
  char section[NAME_MAX_LEN + 1];
  char key[NAME_MAX_LEN + 1];
  if (split_dotted(e->key, section, key) != 0) {
    return vsc_error_at(err, VSC_EINVAL, "", ini->file, e->line,
                        "[%s] %s: expected 'file = DATA.csv' or an override 'SECTION.KEY = VALUE' (e.g. "
                        "electrode.thickness = 0)",
                        e->section, e->key);
  }
  vsc_config scratch;
  vsc_config_init(&scratch);
  const int rc = vsc_config_set(&scratch, section, key, e->value, err);
  return rc != VSC_OK ? at_key(ini, e, err) : VSC_OK;
}

/* A relative voltage.file written in the file names a file beside it; one
 * given by an override stays relative to the working directory. */
static int resolve_paths(const vsc_ini *ini, vsc_config *cfg, vsc_error *err) {
  for (size_t i = 0; i < ini->n_ov; i++) {
    if (strcmp(ini->ov[i].section, "voltage") == 0 && strcmp(ini->ov[i].key, "file") == 0) {
      return VSC_OK;
    }
  }
  const int line = vsc_ini_line(ini, "voltage", "file");
  if (line == 0 || cfg->voltage.file[0] == '\0' || cfg->voltage.file[0] == '/' || ini->base_dir == NULL) {
    return VSC_OK;
  }
  char *joined = vsc_input_join(ini->base_dir, cfg->voltage.file);
  if (joined == NULL) {
    return vsc_error_set(err, VSC_ENOMEM, "voltage.file", "out of memory");
  }
  const size_t len = strlen(joined);
  if (len >= sizeof cfg->voltage.file) {
    free(joined);
    return vsc_error_at(err, VSC_EINVAL, "voltage.file", ini->file, line,
                        "[voltage] file: the path beside the configuration is longer than %d characters",
                        VSC_PATH_MAX - 1);
  }
  memcpy(cfg->voltage.file, joined, len + 1);
  free(joined);
  return VSC_OK;
}

/* A finite-linear branch has no spring law: a "model = ..." line in its
 * section is refused at that line, whatever the order of the lines
 * (vsc_config_set() refuses a model after the kind, but it cannot tell a
 * "model = gent" before it from the default). */
static int finite_linear_models(const vsc_ini *ini, const vsc_config *cfg, vsc_error *err) {
  for (int b = 0; b < cfg->n_branches; b++) {
    if (cfg->branch[b].kind != VSC_BRANCH_FINITE_LINEAR) {
      continue;
    }
    char section[VSC_NAME_MAX + 8];
    snprintf(section, sizeof section, "branch.%s", cfg->branch[b].name);
    const int line = vsc_ini_line(ini, section, "model");
    if (line == 0) {
      continue;
    }
    char key[VSC_NAME_MAX + 16];
    snprintf(key, sizeof key, "%s.model", section);
    /* the kind given by an override is the one at fault */
    const ini_override *by = NULL;
    for (size_t i = 0; i < ini->n_ov; i++) {
      if (strcmp(ini->ov[i].section, section) == 0 && strcmp(ini->ov[i].key, "kind") == 0) {
        by = &ini->ov[i];
      }
    }
    if (by != NULL) {
      snprintf(key, sizeof key, "%s.kind", section);
      return vsc_error_set(err, VSC_EINVAL, key,
                           "%s: a finite-linear branch has no spring law (its keys: kind, mu (its modulus G, Pa), "
                           "tau (s)), but [%s] has a model on line %d of %s",
                           by->label, section, line, ini->file);
    }
    return vsc_error_at(err, VSC_EINVAL, key, ini->file, line,
                        "[%s] model: a finite-linear branch has no spring law (its keys: kind, mu (its modulus "
                        "G, Pa), tau (s)); remove the model, or set kind = maxwell",
                        section);
  }
  return VSC_OK;
}

int vsc_ini_config(const vsc_ini *ini, vsc_config *cfg, int flags, vsc_error *err) {
  vsc_error scratch_err;
  if (err == NULL) {
    err = &scratch_err; /* the messages are built from it */
  }
  if (ini == NULL || cfg == NULL) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_ini_config: NULL argument");
  }
  vsc_config_init(cfg);
  const int datasets = (flags & VSC_INI_DATASETS) != 0;
  int rc = VSC_OK;
  for (size_t i = 0; i < ini->n && rc == VSC_OK; i++) {
    const ini_entry *e = &ini->e[i];
    const int in_dataset = datasets && is_dataset(e->section);
    if (e->key == NULL) {
      if (in_dataset && !valid_dataset_name(e->section + DATASET_PREFIX_LEN)) {
        rc = vsc_error_at(err, VSC_EINVAL, "", ini->file, e->line,
                          "[%s]: a dataset name is 1 to %d letters, digits, '_' or '-'", e->section, VSC_NAME_MAX - 1);
      } else if (!in_dataset && (rc = vsc_config_declare_section(cfg, e->section, err)) != VSC_OK) {
        rc = vsc_error_at(err, rc, err->key, ini->file, e->line, "[%s]: %s", e->section, err->message);
      }
    } else if (in_dataset) {
      rc = dataset_entry(ini, e, err);
    } else if ((rc = vsc_config_set(cfg, e->section, e->key, e->value, err)) != VSC_OK) {
      rc = at_key(ini, e, err);
    }
  }
  for (int d = 0; datasets && d < ini->n_ds && rc == VSC_OK; d++) {
    if (ini->ds[d].file == NULL) {
      rc = vsc_error_at(err, VSC_EMISSING, "", ini->file, ini->ds[d].line, "[dataset.%s]: no 'file = DATA.csv'",
                        ini->ds[d].name);
    }
  }
  for (size_t i = 0; i < ini->n_ov && rc == VSC_OK; i++) {
    const ini_override *o = &ini->ov[i];
    if ((rc = vsc_config_set(cfg, o->section, o->key, o->value, err)) != VSC_OK) {
      rc = vsc_error_set(err, rc, err->key, "%s: %s", o->label, err->message);
    }
  }
  if (rc == VSC_OK) {
    rc = finite_linear_models(ini, cfg, err);
  }
  if (rc == VSC_OK) {
    rc = resolve_paths(ini, cfg, err);
  }
  return rc;
}

/* ---- where a key came from ---------------------------------------------- */

int vsc_ini_line(const vsc_ini *ini, const char *section, const char *key) {
  if (ini == NULL || section == NULL) {
    return 0;
  }
  for (size_t i = 0; i < ini->n; i++) {
    const ini_entry *e = &ini->e[i];
    if (strcmp(e->section, section) == 0 && (key == NULL ? e->key == NULL : e->key && strcmp(e->key, key) == 0)) {
      return e->line;
    }
  }
  return 0;
}

int vsc_ini_locate(const vsc_ini *ini, vsc_error *err) {
  if (err == NULL) {
    return VSC_EINVAL;
  }
  if (ini == NULL || err->file[0] != '\0') {
    return err->status; /* already names its place */
  }
  /* Sections may contain dots (branch.beta), keys never do: the last dot
   * separates them. */
  const char *dot = strrchr(err->key, '.');
  if (dot == NULL || dot == err->key) {
    return vsc_error_at(err, err->status, err->key, ini->file, 0, "%s", err->message);
  }
  char section[sizeof err->key];
  char key[sizeof err->key];
  snprintf(section, sizeof section, "%.*s", (int)(dot - err->key), err->key);
  snprintf(key, sizeof key, "%s", dot + 1);
  if (err->status == VSC_EMISSING) {
    const int line = vsc_ini_line(ini, section, NULL);
    if (line > 0) {
      return vsc_error_at(err, err->status, err->key, ini->file, line,
                          "[%s] %s: %s (add it to the [%s] section that starts on line %d)", section, key, err->message,
                          section, line);
    }
    return vsc_error_at(err, err->status, err->key, ini->file, 0, "[%s] %s: %s (the file has no [%s] section)", section,
                        key, err->message, section);
  }
  for (size_t i = ini->n_ov; i-- > 0;) {
    if (strcmp(ini->ov[i].section, section) == 0 && strcmp(ini->ov[i].key, key) == 0) {
      const size_t n = strlen(ini->ov[i].label);
      if (strncmp(err->message, ini->ov[i].label, n) == 0 && strncmp(err->message + n, ": ", 2) == 0) {
        return err->status; /* vsc_ini_config() named the override already */
      }
      return vsc_error_set(err, err->status, err->key, "%s: %s", ini->ov[i].label, err->message);
    }
  }
  /* A default value that is out of range only together with another value
   * has no line: still the file and the key. */
  return vsc_error_at(err, err->status, err->key, ini->file, vsc_ini_line(ini, section, key), "[%s] %s: %s", section,
                      key, err->message);
}

/* ---- one-call readers --------------------------------------------------- */

static int config_of(vsc_config *cfg, vsc_ini *ini, int rc, vsc_error *err) {
  if (rc == VSC_OK) {
    rc = vsc_ini_config(ini, cfg, 0, err);
  }
  if (rc == VSC_OK && (rc = vsc_config_validate(cfg, err)) != VSC_OK) {
    vsc_ini_locate(ini, err);
  }
  vsc_ini_free(ini);
  return rc;
}

int vsc_config_read_ini(vsc_config *cfg, const char *path, vsc_error *err) {
  if (cfg == NULL) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_config_read_ini: NULL configuration");
  }
  vsc_ini *ini = NULL;
  const int rc = vsc_ini_read(path, &ini, err);
  return config_of(cfg, ini, rc, err);
}

int vsc_config_parse_ini(vsc_config *cfg, const char *text, size_t len, const char *file_name, const char *base_dir,
                         vsc_error *err) {
  if (cfg == NULL) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_config_parse_ini: NULL configuration");
  }
  vsc_ini *ini = NULL;
  const int rc = vsc_ini_parse(text, len, file_name, base_dir, &ini, err);
  return config_of(cfg, ini, rc, err);
}

/* ---- accessors ---------------------------------------------------------- */

const char *vsc_ini_file_name(const vsc_ini *ini) { return ini ? ini->file : NULL; }

const char *vsc_ini_text(const vsc_ini *ini, size_t *len) {
  if (len) {
    *len = ini ? ini->len : 0;
  }
  return ini ? ini->text : NULL;
}

size_t vsc_ini_n_entries(const vsc_ini *ini) { return ini ? ini->n : 0; }

int vsc_ini_entry(const vsc_ini *ini, size_t i, const char **section, const char **key, const char **value, int *line) {
  if (ini == NULL || i >= ini->n) {
    return VSC_ERANGE;
  }
  const ini_entry *e = &ini->e[i];
  if (section) {
    *section = e->section;
  }
  if (key) {
    *key = e->key;
  }
  if (value) {
    *value = e->value;
  }
  if (line) {
    *line = e->line;
  }
  return VSC_OK;
}

int vsc_ini_n_datasets(const vsc_ini *ini) { return ini ? ini->n_ds : 0; }

const char *vsc_ini_dataset_name(const vsc_ini *ini, int d) {
  return (ini && d >= 0 && d < ini->n_ds) ? ini->ds[d].name : NULL;
}

const char *vsc_ini_dataset_file(const vsc_ini *ini, int d) {
  return (ini && d >= 0 && d < ini->n_ds) ? ini->ds[d].file : NULL;
}

int vsc_ini_dataset_config(const vsc_ini *ini, int d, const vsc_config *base, vsc_config *cfg, vsc_error *err) {
  vsc_error scratch_err;
  if (err == NULL) {
    err = &scratch_err; /* the messages are built from it */
  }
  if (ini == NULL || base == NULL || cfg == NULL || d < 0 || d >= ini->n_ds) {
    return vsc_error_set(err, VSC_EINVAL, "", "vsc_ini_dataset_config: no dataset %d", d);
  }
  const ini_dataset *ds = &ini->ds[d];
  char section[NAME_MAX_LEN + 1];
  snprintf(section, sizeof section, DATASET_PREFIX "%s", ds->name);
  *cfg = *base;
  for (size_t i = 0; i < ini->n; i++) {
    const ini_entry *e = &ini->e[i];
    char sec[NAME_MAX_LEN + 1];
    char key[NAME_MAX_LEN + 1];
    if (e->key == NULL || strcmp(e->section, section) != 0 || strcmp(e->key, "file") == 0 ||
        split_dotted(e->key, sec, key) != 0) {
      continue;
    }
    int rc = vsc_config_set(cfg, sec, key, e->value, err);
    if (rc == VSC_OK && strcmp(sec, "voltage") == 0 && strcmp(key, "file") == 0 && cfg->voltage.file[0] != '/') {
      /* a trace named here is beside the file, as in [voltage] */
      char *joined = vsc_input_join(ini->base_dir, cfg->voltage.file);
      if (joined == NULL) {
        return vsc_error_set(err, VSC_ENOMEM, "voltage.file", "out of memory");
      }
      rc = vsc_config_set(cfg, sec, key, joined, err);
      free(joined);
    }
    if (rc != VSC_OK) {
      return at_key(ini, e, err);
    }
  }
  const int rc = vsc_config_validate(cfg, err);
  if (rc == VSC_OK) {
    return VSC_OK;
  }
  /* Point at the dataset's line that set the key, or else at its header. */
  const int line = vsc_ini_line(ini, section, err->key);
  if (line > 0) {
    return vsc_error_at(err, rc, err->key, ini->file, line, "[%s] %s: %s", section, err->key, err->message);
  }
  return vsc_error_at(err, rc, err->key, ini->file, ds->line, "[%s]: %s", section, err->message);
}
