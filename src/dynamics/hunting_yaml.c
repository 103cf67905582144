/* hunting_yaml.c -- read a hunting model (wheelrail/hunting.h) from a YAML file.
 *
 * The format is documented in docs/hunting.md: a mapping with an optional
 * `name` and the sections wheelset, contact, suspension, flange, options; SI
 * units throughout.  The file goes through the library's one YAML path
 * (core/yaml_internal.h: size, UTF-8 and character checks, libyaml, exactly
 * one document, bounded nesting, unique keys), which refuses a malformed file
 * with WR_EPARSE and its line.  On the tree it gives, reading is strict, as
 * the CLI shows the message verbatim:
 *   - an unknown section or key      -> WR_EPARSE, line of the key
 *   - a section that is not a mapping or a value that is not a scalar
 *                                    -> WR_EPARSE, line of the value
 *   - a value that is not a decimal number (hexadecimal, `.inf`, quoted,
 *     trailing text) or not true/false where a boolean is expected
 *                                    -> WR_EPARSE, line of the value
 *   - a missing required key         -> WR_EPARSE, line of its section (or 1)
 *   - a value out of range or overflowing (1e999)
 *                                    -> WR_EDOM, line of the value
 * Texts quoted in messages are escaped and cut (wr_yaml_show). */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "core/internal.h"
#include "core/yaml_internal.h"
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

#define SHOW_MAX 72 /* bytes of a bad value or key quoted in a message */

typedef struct reader {
  const char *path;
  wr_error *err;
  wr_hunting_model *m;
  int seen[NRULES];
  int section_seen[NSECTIONS];
  long section_line[NSECTIONS];
} reader;

static long node_line(const wr_yaml_node *n) {
  return n != NULL ? n->line : 0;
}

static wr_status set_value(reader *r, size_t k, const wr_yaml_node *val) {
  const key_rule *ru = &rules[k];
  long line = node_line(val);
  char show[SHOW_MAX];
  if (val->kind != WR_YAML_SCALAR) {
    return wr_error_set(r->err, WR_EPARSE, r->path, line, "%s.%s: expected a %s", ru->section,
                        ru->key, ru->kind ? "boolean" : "number");
  }
  if (ru->kind == 1) {
    int v;
    if (wr_yaml_bool(val, &v) != 0) {
      return wr_error_set(r->err, WR_EPARSE, r->path, line,
                          "%s.%s: expected true or false, got '%s'", ru->section, ru->key,
                          wr_yaml_show(val, show, sizeof show));
    }
    *(int *)((char *)r->m + ru->off) = v;
    return WR_OK;
  }
  double v = NAN;
  int e = wr_yaml_number(val, &v);
  if (e == WR_YAML_NUM_NONE) {
    return wr_error_set(r->err, WR_EPARSE, r->path, line,
                        "%s.%s: expected a decimal number, got '%s'", ru->section, ru->key,
                        wr_yaml_show(val, show, sizeof show));
  }
  int bad = !isfinite(v) || (ru->closed ? !(v >= ru->lo) : !(v > ru->lo)) || !(v < ru->hi);
  if (bad) {
    wr_yaml_show(val, show, sizeof show);
    if (isinf(ru->hi)) {
      return wr_error_set(r->err, WR_EDOM, r->path, line, "%s.%s = %s out of range (must be %s %g)",
                          ru->section, ru->key, show, ru->closed ? ">=" : ">", ru->lo);
    }
    return wr_error_set(r->err, WR_EDOM, r->path, line,
                        "%s.%s = %s out of range (must be in %s%g, %g))", ru->section, ru->key,
                        show, ru->closed ? "[" : "(", ru->lo, ru->hi);
  }
  *(double *)((char *)r->m + ru->off) = v;
  return WR_OK;
}

static wr_status read_section(reader *r, size_t si, const wr_yaml_node *sec, long key_line) {
  if (sec->kind != WR_YAML_MAPPING) {
    return wr_error_set(r->err, WR_EPARSE, r->path, key_line, "section '%s' must be a mapping",
                        sections[si]);
  }
  for (size_t i = 0; i < sec->n; ++i) {
    const wr_yaml_node *kn = sec->items[2 * i]; /* a scalar, unique (core/yaml.c) */
    size_t k = rule_index(sections[si], kn->text);
    if (k == NRULES) {
      char show[SHOW_MAX];
      return wr_error_set(r->err, WR_EPARSE, r->path, kn->line, "unknown key '%s' in section '%s'",
                          wr_yaml_show(kn, show, sizeof show), sections[si]);
    }
    r->seen[k] = 1;
    wr_status st = set_value(r, k, sec->items[2 * i + 1]);
    if (st != WR_OK) {
      return st;
    }
  }
  return WR_OK;
}

/* The optional name: one line, not empty, fits the model's name field. */
static wr_status read_name(reader *r, const wr_yaml_node *vn) {
  if (vn->kind != WR_YAML_SCALAR || vn->len == 0 || vn->len >= WR_HUNTING_NAME_MAX ||
      strpbrk(vn->text, "\n\t") != NULL) {
    return wr_error_set(r->err, WR_EPARSE, r->path, node_line(vn),
                        "name: expected a one-line text of at most %d characters",
                        WR_HUNTING_NAME_MAX - 1);
  }
  snprintf(r->m->name, sizeof r->m->name, "%s", vn->text);
  return WR_OK;
}

static wr_status read_root(reader *r, const wr_yaml_node *root) {
  if (root->kind != WR_YAML_MAPPING) {
    return wr_error_set(r->err, WR_EPARSE, r->path, node_line(root),
                        "a hunting model file must be a YAML mapping");
  }
  for (size_t i = 0; i < root->n; ++i) {
    const wr_yaml_node *kn = root->items[2 * i], *vn = root->items[2 * i + 1];
    long line = kn->line;
    if (strcmp(kn->text, "name") == 0) {
      wr_status st = read_name(r, vn);
      if (st != WR_OK) {
        return st;
      }
      continue;
    }
    size_t si = 0;
    while (si < NSECTIONS && strcmp(sections[si], kn->text) != 0) {
      ++si;
    }
    if (si == NSECTIONS) {
      char show[SHOW_MAX];
      return wr_error_set(r->err, WR_EPARSE, r->path, line, "unknown section '%s'",
                          wr_yaml_show(kn, show, sizeof show));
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

/* The model of a document that wr_yaml_read_* gave with status st (doc is
 * freed here); on any error every number of m is NaN. */
static wr_status model_from(const char *path, wr_status st, wr_yaml_doc *doc, wr_hunting_model *m,
                            wr_error *err) {
  /* Defaults for the optional keys (docs/hunting.md). */
  memset(m, 0, sizeof *m);
  snprintf(m->name, sizeof m->name, "model");
  m->E = 2.1e11;
  m->nu = 0.28;
  m->mu = 0.3;
  m->flange_gap = 7.0e-3;
  m->flange_k = 14.6e6;
  if (st == WR_OK) {
    reader r;
    memset(&r, 0, sizeof r);
    r.path = path;
    r.err = err;
    r.m = m;
    st = read_root(&r, wr_yaml_root(doc));
    if (st == WR_OK) {
      wr_error e2;
      st = wr_hunting_model_check(m, &e2);
      if (st != WR_OK) {
        wr_error_set(err, st, path, 0, "%s", e2.msg);
      }
    }
  }
  wr_yaml_free(doc);
  if (st != WR_OK) {
    /* No half-read model: every number NaN, so that a use fails the model check. */
    for (size_t k = 0; k < NRULES; ++k) {
      if (rules[k].kind == 0) {
        *(double *)((char *)m + rules[k].off) = NAN;
      }
    }
  }
  return st;
}

wr_status wr_hunting_model_read(const char *path, wr_hunting_model *m, wr_error *err) {
  wr_error_clear(err);
  if (path == NULL || m == NULL) {
    return wr_error_set(err, WR_EINVAL, NULL, 0, "no file or model");
  }
  wr_yaml_doc *doc = NULL;
  wr_status st = wr_yaml_read_file(path, &doc, err);
  return model_from(path, st, doc, m, err);
}

wr_status wr_hunting_model_read_mem(const char *name, const char *buf, size_t n,
                                    wr_hunting_model *m, wr_error *err) {
  wr_error_clear(err);
  if ((buf == NULL && n > 0) || m == NULL) {
    return wr_error_set(err, WR_EINVAL, name, 0, "no text or model");
  }
  wr_yaml_doc *doc = NULL;
  wr_status st = wr_yaml_read_mem(name, buf, n, &doc, err);
  return model_from(name, st, doc, m, err);
}
