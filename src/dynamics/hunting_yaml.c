/* hunting_yaml.c -- read a hunting model (wheelrail/hunting.h) from a YAML file.
 *
 * The format is documented in docs/hunting.md: a mapping with an optional
 * `name` and the sections wheelset, contact, suspension, flange, options; SI
 * units throughout.  Reading is strict, as the CLI shows the message verbatim:
 *   - a YAML syntax error            -> WR_EPARSE, line of the error
 *   - an unknown section or key      -> WR_EPARSE, line of the key
 *   - a section that is not a mapping or a value that is not a scalar
 *                                    -> WR_EPARSE, line of the value
 *   - a value that is not a number (or a boolean where one is expected)
 *                                    -> WR_EPARSE, line of the value
 *   - a missing required key         -> WR_EPARSE, line of its section (or 1)
 *   - a duplicate key                -> WR_EPARSE (libfyaml refuses it as a syntax error)
 *   - a value out of range           -> WR_EDOM, line of the value
 * Lines are 1-based (libfyaml's node marks are 0-based, its collected
 * diagnostics 1-based).  libfyaml's diagnostics are
 * collected (FYPCF_COLLECT_DIAG) instead of printed: the library never prints.
 *
 * Uses fy_document_build_from_file, fy_node_mapping_iterate and the scalar
 * tokens' start marks (fy_node_get_scalar_token + fy_token_start_mark; this
 * libfyaml has no fy_node_get_start_mark). */
#include <errno.h>
#include <libfyaml.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "wheelrail/hunting.h"

/* One key: where it goes and its range (value must be > lo, or >= lo when
 * closed, and < hi).  kind 0: number, 1: boolean (int field). */
typedef struct key_rule {
  const char *section, *key;
  size_t off;
  int kind, required;
  double lo;
  int closed;
  double hi;
} key_rule;

#define OFF(f) offsetof(wr_hunting_model, f)
static const key_rule rules[] = {
    {"wheelset", "mass", OFF(m), 0, 1, 0.0, 0, INFINITY},
    {"wheelset", "yaw_inertia", OFF(iz), 0, 1, 0.0, 0, INFINITY},
    {"wheelset", "r0", OFF(r0), 0, 1, 0.0, 0, INFINITY},
    {"wheelset", "l0", OFF(l0), 0, 1, 0.0, 0, INFINITY},
    {"wheelset", "axle_load", OFF(W), 0, 1, 0.0, 1, INFINITY},
    {"contact", "conicity", OFF(lambda), 0, 1, 0.0, 1, 1.0},
    {"contact", "a", OFF(a), 0, 1, 0.0, 0, INFINITY},
    {"contact", "b", OFF(b), 0, 1, 0.0, 0, INFINITY},
    {"contact", "c11", OFF(c11), 0, 1, 0.0, 0, INFINITY},
    {"contact", "c22", OFF(c22), 0, 1, 0.0, 0, INFINITY},
    {"contact", "c23", OFF(c23), 0, 0, 0.0, 1, INFINITY},
    {"contact", "c33", OFF(c33), 0, 0, 0.0, 1, INFINITY},
    {"contact", "E", OFF(E), 0, 0, 0.0, 0, INFINITY},
    {"contact", "nu", OFF(nu), 0, 0, -1.0, 0, 0.5},
    {"contact", "mu", OFF(mu), 0, 0, 0.0, 0, INFINITY},
    {"suspension", "spacing", OFF(l), 0, 0, 0.0, 1, INFINITY},
    {"suspension", "k1x", OFF(k1x), 0, 0, 0.0, 1, INFINITY},
    {"suspension", "c1x", OFF(c1x), 0, 0, 0.0, 1, INFINITY},
    {"suspension", "k1y", OFF(k1y), 0, 0, 0.0, 1, INFINITY},
    {"suspension", "c1y", OFF(c1y), 0, 0, 0.0, 1, INFINITY},
    {"flange", "enabled", OFF(flange), 1, 0, 0.0, 1, 2.0},
    {"flange", "gap", OFF(flange_gap), 0, 0, 0.0, 0, INFINITY},
    {"flange", "stiffness", OFF(flange_k), 0, 0, 0.0, 0, INFINITY},
    {"options", "gravitational_stiffness", OFF(gravity), 1, 0, 0.0, 1, 2.0},
    {"options", "spin", OFF(spin), 1, 0, 0.0, 1, 2.0},
};
#undef OFF
#define NRULES (sizeof rules / sizeof rules[0])
static const char *const sections[] = {"wheelset", "contact", "suspension", "flange", "options"};
#define NSECTIONS (sizeof sections / sizeof sections[0])

static size_t rule_index(const char *section, const char *key) {
  for (size_t k = 0; k < NRULES; ++k) {
    if (strcmp(rules[k].section, section) == 0 && strcmp(rules[k].key, key) == 0) {
      return k;
    }
  }
  return NRULES;
}

static long node_line(struct fy_node *n) {
  if (n == NULL) {
    return 0;
  }
  struct fy_token *t = fy_node_get_scalar_token(n);
  if (t == NULL && fy_node_is_mapping(n)) {
    void *it = NULL;
    struct fy_node_pair *p = fy_node_mapping_iterate(n, &it);
    if (p != NULL) {
      t = fy_node_get_scalar_token(fy_node_pair_key(p));
    }
  }
  if (t == NULL) {
    return 0;
  }
  const struct fy_mark *mk = fy_token_start_mark(t);
  return mk != NULL ? (long)mk->line + 1 : 0;
}

/* NUL-terminated copy of a scalar into buf; 0 on success. */
static int scalar_text(struct fy_node *n, char *buf, size_t cap) {
  size_t len = 0;
  const char *s = fy_node_is_scalar(n) ? fy_node_get_scalar(n, &len) : NULL;
  if (s == NULL || len + 1 > cap) {
    return -1;
  }
  memcpy(buf, s, len);
  buf[len] = '\0';
  return 0;
}

typedef struct reader {
  const char *path;
  wr_error *err;
  wr_hunting_model *m;
  int seen[NRULES];
  int section_seen[NSECTIONS];
  long section_line[NSECTIONS];
} reader;

static wr_status set_value(reader *r, size_t k, struct fy_node *val, long key_line) {
  const key_rule *ru = &rules[k];
  long line = node_line(val);
  if (line == 0) {
    line = key_line; /* sequences and empty values have no scalar mark */
  }
  char buf[128];
  if (!fy_node_is_scalar(val) || scalar_text(val, buf, sizeof buf) != 0) {
    return wr_error_set(r->err, WR_EPARSE, r->path, line, "%s.%s: expected a %s", ru->section,
                        ru->key, ru->kind ? "boolean" : "number");
  }
  if (ru->kind == 1) {
    int v;
    if (strcmp(buf, "true") == 0) {
      v = 1;
    } else if (strcmp(buf, "false") == 0) {
      v = 0;
    } else {
      return wr_error_set(r->err, WR_EPARSE, r->path, line,
                          "%s.%s: expected true or false, got '%s'", ru->section, ru->key, buf);
    }
    *(int *)((char *)r->m + ru->off) = v;
    return WR_OK;
  }
  char *end = NULL;
  errno = 0;
  double v = strtod(buf, &end);
  if (end == buf || *end != '\0') {
    return wr_error_set(r->err, WR_EPARSE, r->path, line, "%s.%s: expected a number, got '%s'",
                        ru->section, ru->key, buf);
  }
  int bad = !isfinite(v) || (ru->closed ? !(v >= ru->lo) : !(v > ru->lo)) || !(v < ru->hi);
  if (bad) {
    if (isinf(ru->hi)) {
      return wr_error_set(r->err, WR_EDOM, r->path, line, "%s.%s = %s out of range (must be %s %g)",
                          ru->section, ru->key, buf, ru->closed ? ">=" : ">", ru->lo);
    }
    return wr_error_set(r->err, WR_EDOM, r->path, line,
                        "%s.%s = %s out of range (must be in %s%g, %g))", ru->section, ru->key, buf,
                        ru->closed ? "[" : "(", ru->lo, ru->hi);
  }
  *(double *)((char *)r->m + ru->off) = v;
  return WR_OK;
}

static wr_status read_section(reader *r, size_t si, struct fy_node *sec, long key_line) {
  if (!fy_node_is_mapping(sec)) {
    return wr_error_set(r->err, WR_EPARSE, r->path, key_line, "section '%s' must be a mapping",
                        sections[si]);
  }
  void *it = NULL;
  struct fy_node_pair *p;
  while ((p = fy_node_mapping_iterate(sec, &it)) != NULL) {
    struct fy_node *kn = fy_node_pair_key(p);
    char key[64];
    if (scalar_text(kn, key, sizeof key) != 0) {
      return wr_error_set(r->err, WR_EPARSE, r->path, node_line(kn), "bad key in section '%s'",
                          sections[si]);
    }
    size_t k = rule_index(sections[si], key);
    if (k == NRULES) {
      return wr_error_set(r->err, WR_EPARSE, r->path, node_line(kn),
                          "unknown key '%s' in section '%s'", key, sections[si]);
    }
    if (r->seen[k]) {
      return wr_error_set(r->err, WR_EPARSE, r->path, node_line(kn), "duplicate key '%s.%s'",
                          sections[si], key);
    }
    r->seen[k] = 1;
    wr_status st = set_value(r, k, fy_node_pair_value(p), node_line(kn));
    if (st != WR_OK) {
      return st;
    }
  }
  return WR_OK;
}

static wr_status read_root(reader *r, struct fy_node *root) {
  if (root == NULL || !fy_node_is_mapping(root)) {
    return wr_error_set(r->err, WR_EPARSE, r->path, node_line(root),
                        "a hunting model file must be a YAML mapping");
  }
  void *it = NULL;
  struct fy_node_pair *p;
  while ((p = fy_node_mapping_iterate(root, &it)) != NULL) {
    struct fy_node *kn = fy_node_pair_key(p), *vn = fy_node_pair_value(p);
    char key[64];
    long line = node_line(kn);
    if (scalar_text(kn, key, sizeof key) != 0) {
      return wr_error_set(r->err, WR_EPARSE, r->path, line, "bad top-level key");
    }
    if (strcmp(key, "name") == 0) {
      char buf[WR_HUNTING_NAME_MAX];
      if (scalar_text(vn, buf, sizeof buf) != 0 || buf[0] == '\0') {
        return wr_error_set(r->err, WR_EPARSE, r->path, node_line(vn),
                            "name: expected a text of at most %d characters",
                            WR_HUNTING_NAME_MAX - 1);
      }
      snprintf(r->m->name, sizeof r->m->name, "%s", buf);
      continue;
    }
    size_t si = 0;
    while (si < NSECTIONS && strcmp(sections[si], key) != 0) {
      ++si;
    }
    if (si == NSECTIONS) {
      return wr_error_set(r->err, WR_EPARSE, r->path, line, "unknown section '%s'", key);
    }
    if (r->section_seen[si]) {
      return wr_error_set(r->err, WR_EPARSE, r->path, line, "duplicate section '%s'", key);
    }
    r->section_seen[si] = 1;
    r->section_line[si] = line;
    if (si == 3) {
      r->m->flange = 1; /* a flange section switches the flange on unless enabled: false */
    }
    wr_status st = read_section(r, si, vn, line);
    if (st != WR_OK) {
      return st;
    }
  }
  for (size_t k = 0; k < NRULES; ++k) {
    if (rules[k].required && !r->seen[k]) {
      size_t si = 0;
      while (strcmp(sections[si], rules[k].section) != 0) {
        ++si;
      }
      return wr_error_set(r->err, WR_EPARSE, r->path, r->section_seen[si] ? r->section_line[si] : 1,
                          "missing required key '%s.%s'", rules[k].section, rules[k].key);
    }
  }
  /* Keys that become required with an option. */
  if (r->m->spin &&
      (!r->seen[rule_index("contact", "c23")] || !r->seen[rule_index("contact", "c33")])) {
    return wr_error_set(r->err, WR_EPARSE, r->path, r->section_line[1],
                        "options.spin: true needs contact.c23 and contact.c33");
  }
  if ((r->m->k1x > 0.0 || r->m->c1x > 0.0) && !r->seen[rule_index("suspension", "spacing")]) {
    return wr_error_set(r->err, WR_EPARSE, r->path, r->section_line[2],
                        "suspension.k1x/c1x need suspension.spacing");
  }
  return WR_OK;
}

wr_status wr_hunting_model_read(const char *path, wr_hunting_model *m, wr_error *err) {
  wr_error_clear(err);
  if (path == NULL || m == NULL) {
    return wr_error_set(err, WR_EINVAL, NULL, 0, "no file or model");
  }
  FILE *fp = fopen(path, "r");
  if (fp == NULL) {
    return wr_error_set(err, WR_EIO, path, 0, "cannot open: %s", strerror(errno));
  }
  fclose(fp);
  /* Defaults for the optional keys (docs/hunting.md). */
  memset(m, 0, sizeof *m);
  snprintf(m->name, sizeof m->name, "model");
  m->E = 2.1e11;
  m->nu = 0.28;
  m->mu = 0.3;
  m->flange_gap = 7.0e-3;
  m->flange_k = 14.6e6;

  struct fy_diag_cfg dc;
  fy_diag_cfg_default(&dc);
  dc.fp = NULL;
  dc.output_fn = NULL;
  dc.level = FYET_ERROR;
  struct fy_diag *diag = fy_diag_create(&dc);
  if (diag != NULL) {
    fy_diag_set_collect_errors(diag, true);
  }
  struct fy_parse_cfg pc = {NULL, FYPCF_QUIET | FYPCF_COLLECT_DIAG, NULL, diag};
  struct fy_document *doc = fy_document_build_from_file(&pc, path);
  wr_status st;
  if (doc == NULL) {
    long line = 0;
    char msg[256] = "YAML syntax error";
    void *it = NULL;
    struct fy_diag_error *de = diag != NULL ? fy_diag_errors_iterate(diag, &it) : NULL;
    if (de != NULL) {
      line = de->line; /* diagnostics count lines from 1, marks from 0 */
      if (de->msg != NULL) {
        snprintf(msg, sizeof msg, "YAML syntax error: %s", de->msg);
      }
    }
    st = wr_error_set(err, WR_EPARSE, path, line, "%s", msg);
  } else {
    reader r;
    memset(&r, 0, sizeof r);
    r.path = path;
    r.err = err;
    r.m = m;
    st = read_root(&r, fy_document_root(doc));
    if (st == WR_OK) {
      wr_error e2;
      st = wr_hunting_model_check(m, &e2);
      if (st != WR_OK) {
        wr_error_set(err, st, path, 0, "%s", e2.msg);
      }
    }
    fy_document_destroy(doc);
  }
  if (diag != NULL) {
    fy_diag_destroy(diag);
  }
  if (st != WR_OK) {
    /* No half-read model: every number NaN, so that a use fails the model check. */
    for (size_t k = 0; k < NRULES; ++k) {
      if (rules[k].kind == 0) {
        *(double *)((char *)m + rules[k].off) = NAN;
      }
    }
    return st;
  }
  return WR_OK;
}
