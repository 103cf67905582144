/* yaml.c -- the library's one safe YAML path: front checks, libyaml's event
 * parser, a bounded tree with line numbers, strict numbers and booleans.
 * The rules and the reasons are in core/yaml_internal.h.
 *
 * Algorithm: the whole input is in memory (at most WR_YAML_MAX_BYTES); one
 * pass over the bytes checks UTF-8 and the allowed characters; then
 * libyaml's events are turned into nodes with an explicit stack of the open
 * mappings and sequences (no recursion, depth bounded), each mapping's keys
 * checked for duplicates when it closes (sorted, O(k log k)).  Ref: the YAML
 * 1.1 spec (libyaml's level) sec. 5.1 (character set), 5.4 (line breaks);
 * RFC 3629 (UTF-8). */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "core/internal.h"
#include "core/yaml_internal.h"
#include "wheelrail/io.h"

#define READ_CHUNK 4096 /* first size of the file buffer (doubled as needed) */

/* A node and the capacity of its item array (the node comes first, so a
 * node pointer is its slot's pointer). */
typedef struct slot {
  wr_yaml_node node;
  size_t used, cap; /* items in use (a mapping: 2 per pair) and allocated */
} slot;

struct wr_yaml_doc {
  wr_yaml_node *root;
  slot **all; /* every node, for wr_yaml_free */
  size_t nall, capall;
};

/* ---- characters ----------------------------------------------------------- */

/* Length of the UTF-8 sequence at s (n bytes left) and its code point, or 0
 * when it is not valid UTF-8 (RFC 3629 table 3: no overlongs, no surrogates,
 * nothing past U+10FFFF). */
static size_t utf8_decode(const unsigned char *s, size_t n, uint32_t *cp) {
  unsigned char c = s[0];
  size_t len;
  uint32_t v;
  unsigned char lo = 0x80, hi = 0xBF; /* range of the second byte */
  if (c < 0x80) {
    *cp = c;
    return 1;
  } else if (c >= 0xC2 && c <= 0xDF) {
    len = 2;
    v = c & 0x1Fu;
  } else if (c >= 0xE0 && c <= 0xEF) {
    len = 3;
    v = c & 0x0Fu;
    lo = c == 0xE0 ? 0xA0 : 0x80;
    hi = c == 0xED ? 0x9F : 0xBF;
  } else if (c >= 0xF0 && c <= 0xF4) {
    len = 4;
    v = c & 0x07u;
    lo = c == 0xF0 ? 0x90 : 0x80;
    hi = c == 0xF4 ? 0x8F : 0xBF;
  } else {
    return 0;
  }
  if (n < len || s[1] < lo || s[1] > hi) {
    return 0;
  }
  for (size_t k = 1; k < len; ++k) {
    if (k > 1 && (s[k] < 0x80 || s[k] > 0xBF)) {
      return 0;
    }
    v = (v << 6) | (s[k] & 0x3Fu);
  }
  *cp = v;
  return len;
}

/* Check n bytes of text: 0 when every character is allowed, else -1 with the
 * offset of the first bad one in *off and the reason in why.  in_file: the
 * whole input (a BOM first and CR before LF allowed) rather than a scalar. */
static int text_check(const unsigned char *s, size_t n, int in_file, size_t *off, char *why,
                      size_t cap) {
  for (size_t i = 0; i < n;) {
    uint32_t cp;
    size_t len = utf8_decode(s + i, n - i, &cp);
    *off = i;
    if (len == 0) {
      snprintf(why, cap, "invalid UTF-8 (byte 0x%02X): save the file as UTF-8", s[i]);
      return -1;
    }
    if (cp == 0) {
      snprintf(
          why, cap,
          in_file ? "NUL byte: not a text file (binary, or UTF-16?)" : "NUL character in a text");
      return -1;
    }
    int ok = cp == '\t' || cp == '\n' || (cp >= 0x20 && cp < 0x7F) || cp > 0x9F;
    if (cp == '\r') {
      ok = in_file && i + 1 < n && s[i + 1] == '\n';
    }
    if (!ok) {
      snprintf(why, cap,
               cp == '\r'
                   ? "carriage return not followed by a line feed (use LF or CR LF line ends)"
                   : "control character U+%04X (only tab and line ends are allowed)",
               (unsigned)cp);
      return -1;
    }
    if (cp == 0x2028 || cp == 0x2029) {
      snprintf(why, cap, "Unicode line separator U+%04X (use LF or CR LF line ends)", (unsigned)cp);
      return -1;
    }
    if (cp == 0xFEFF && !(in_file && i == 0)) {
      snprintf(why, cap, "byte-order mark U+FEFF inside the text");
      return -1;
    }
    i += len;
  }
  return 0;
}

/* 1-based line of byte offset off. */
static long line_of(const char *buf, size_t off) {
  long line = 1;
  if (off == 0) {
    return line; /* buf may be NULL */
  }
  for (const char *p = buf; (p = memchr(p, '\n', off - (size_t)(p - buf))) != NULL; ++p) {
    ++line;
  }
  return line;
}

/* ---- the tree ------------------------------------------------------------- */

typedef struct builder {
  const char *name;
  wr_error *err;
  wr_yaml_doc *doc;
  slot *open[WR_YAML_MAX_DEPTH]; /* the open mappings and sequences */
  int depth;
  long last_line; /* lines of the text as an editor shows them (1 + its LFs) */
} builder;

/* 1-based line of a libyaml mark.  libyaml ends the text with a line break
 * of its own, so an empty value at the very end can be one past the last
 * line: it is put on the last line. */
static long mark_line(const builder *b, const yaml_mark_t *mk) {
  long line = (long)mk->line + 1;
  return line < b->last_line ? line : b->last_line;
}

static wr_status nomem(builder *b, long line) {
  return wr_error_set(b->err, WR_ENOMEM, b->name, line, "out of memory");
}

/* A new node in *out (owned by the document from now on). */
static wr_status new_node(builder *b, wr_yaml_kind kind, long line, slot **out) {
  wr_yaml_doc *d = b->doc;
  if (d->nall == WR_YAML_MAX_NODES) {
    return wr_error_set(b->err, WR_EPARSE, b->name, line,
                        "more than %d YAML nodes: not a model file", WR_YAML_MAX_NODES);
  }
  if (d->nall == d->capall) {
    size_t cap = d->capall ? 2 * d->capall : 64;
    slot **all = realloc(d->all, cap * sizeof *all);
    if (all == NULL) {
      return nomem(b, line);
    }
    d->all = all;
    d->capall = cap;
  }
  slot *s = calloc(1, sizeof *s);
  if (s == NULL) {
    return nomem(b, line);
  }
  s->node.kind = kind;
  s->node.line = line;
  d->all[d->nall++] = s;
  *out = s;
  return WR_OK;
}

/* Put s into the innermost open container (or make it the root). */
static wr_status attach(builder *b, slot *s) {
  if (b->depth == 0) {
    b->doc->root = &s->node;
    return WR_OK;
  }
  slot *p = b->open[b->depth - 1];
  if (p->node.kind == WR_YAML_MAPPING && p->used % 2 == 0 && s->node.kind != WR_YAML_SCALAR) {
    return wr_error_set(b->err, WR_EPARSE, b->name, s->node.line,
                        "a mapping key must be a text, not a %s",
                        s->node.kind == WR_YAML_MAPPING ? "mapping" : "sequence");
  }
  if (p->used == p->cap) {
    size_t cap = p->cap ? 2 * p->cap : 8;
    wr_yaml_node **items = realloc(p->node.items, cap * sizeof *items);
    if (items == NULL) {
      return nomem(b, s->node.line);
    }
    p->node.items = items;
    p->cap = cap;
  }
  p->node.items[p->used++] = &s->node;
  return WR_OK;
}

static int key_cmp(const void *a, const void *b) {
  wr_yaml_node *const *x = *(wr_yaml_node * *const *)a, *const *y = *(wr_yaml_node * *const *)b;
  int c = strcmp((*x)->text, (*y)->text);
  return c != 0 ? c : (x > y) - (x < y); /* equal keys in file order */
}

/* A mapping closes: refuse duplicate keys, naming the earliest repetition. */
static wr_status check_keys(builder *b, wr_yaml_node *m) {
  if (m->n < 2) {
    return WR_OK;
  }
  wr_yaml_node ***keys = malloc(m->n * sizeof *keys);
  if (keys == NULL) {
    return nomem(b, m->line);
  }
  for (size_t i = 0; i < m->n; ++i) {
    keys[i] = &m->items[2 * i];
  }
  qsort(keys, m->n, sizeof *keys, key_cmp);
  wr_yaml_node **dup = NULL, **first = NULL;
  for (size_t i = 0; i + 1 < m->n; ++i) {
    if (strcmp((*keys[i])->text, (*keys[i + 1])->text) == 0 && (dup == NULL || keys[i + 1] < dup)) {
      dup = keys[i + 1];
      first = keys[i];
    }
  }
  wr_status st = WR_OK;
  if (dup != NULL) {
    char show[80];
    st = wr_error_set(b->err, WR_EPARSE, b->name, (*dup)->line,
                      "duplicate key '%s' (first at line %ld)",
                      wr_yaml_show(*dup, show, sizeof show), (*first)->line);
  }
  free(keys);
  return st;
}

/* A scalar's node: its text checked and copied. */
static wr_status add_scalar(builder *b, const yaml_event_t *ev, long line) {
  const char *v = (const char *)ev->data.scalar.value;
  size_t len = ev->data.scalar.length, off;
  char why[160];
  if (text_check((const unsigned char *)v, len, 0, &off, why, sizeof why) != 0) {
    return wr_error_set(b->err, WR_EPARSE, b->name, line, "%s", why);
  }
  slot *s = NULL;
  wr_status st = new_node(b, WR_YAML_SCALAR, line, &s);
  if (st != WR_OK) {
    return st;
  }
  char *t = malloc(len + 1);
  if (t == NULL) {
    return nomem(b, line);
  }
  memcpy(t, v, len);
  t[len] = '\0';
  s->node.text = t;
  s->node.len = len;
  s->node.quoted = ev->data.scalar.style != YAML_PLAIN_SCALAR_STYLE;
  return attach(b, s);
}

static wr_status open_container(builder *b, wr_yaml_kind kind, long line) {
  if (b->depth == WR_YAML_MAX_DEPTH) {
    return wr_error_set(b->err, WR_EPARSE, b->name, line,
                        "mappings and sequences nested more than %d deep", WR_YAML_MAX_DEPTH);
  }
  slot *s = NULL;
  wr_status st = new_node(b, kind, line, &s);
  if (st == WR_OK) {
    st = attach(b, s);
  }
  if (st == WR_OK) {
    b->open[b->depth++] = s;
  }
  return st;
}

static wr_status close_container(builder *b) {
  slot *s = b->open[--b->depth];
  s->node.n = s->node.kind == WR_YAML_MAPPING ? s->used / 2 : s->used;
  return s->node.kind == WR_YAML_MAPPING ? check_keys(b, &s->node) : WR_OK;
}

/* The anchor and tag of a node event (NULL when none). */
static void anchor_tag(const yaml_event_t *ev, const unsigned char **anchor,
                       const unsigned char **tag) {
  *anchor = *tag = NULL;
  if (ev->type == YAML_SCALAR_EVENT) {
    *anchor = ev->data.scalar.anchor;
    *tag = ev->data.scalar.tag;
  } else if (ev->type == YAML_SEQUENCE_START_EVENT) {
    *anchor = ev->data.sequence_start.anchor;
    *tag = ev->data.sequence_start.tag;
  } else if (ev->type == YAML_MAPPING_START_EVENT) {
    *anchor = ev->data.mapping_start.anchor;
    *tag = ev->data.mapping_start.tag;
  }
}

/* One event into the tree; *done at the end of the stream. */
static wr_status on_event(builder *b, const yaml_event_t *ev, int *docs, int *done) {
  long line = mark_line(b, &ev->start_mark);
  const unsigned char *anchor, *tag;
  anchor_tag(ev, &anchor, &tag);
  if (anchor != NULL || tag != NULL) {
    return wr_error_set(b->err, WR_EPARSE, b->name, line, "YAML %s are not supported here",
                        anchor != NULL ? "anchors (&name)" : "tags (!name)");
  }
  switch (ev->type) {
    case YAML_DOCUMENT_START_EVENT:
      if (++*docs > 1) {
        return wr_error_set(b->err, WR_EPARSE, b->name, line,
                            "a second YAML document: a file holds exactly one");
      }
      return WR_OK;
    case YAML_ALIAS_EVENT:
      return wr_error_set(b->err, WR_EPARSE, b->name, line,
                          "YAML aliases (*name) are not supported here");
    case YAML_SCALAR_EVENT:
      return add_scalar(b, ev, line);
    case YAML_SEQUENCE_START_EVENT:
      return open_container(b, WR_YAML_SEQUENCE, line);
    case YAML_MAPPING_START_EVENT:
      return open_container(b, WR_YAML_MAPPING, line);
    case YAML_SEQUENCE_END_EVENT:
    case YAML_MAPPING_END_EVENT:
      return close_container(b);
    case YAML_STREAM_END_EVENT:
      *done = 1;
      return WR_OK;
    default: /* stream start, document end, no event */
      return WR_OK;
  }
}

static wr_status syntax_error(builder *b, const yaml_parser_t *p) {
  if (p->error == YAML_MEMORY_ERROR) {
    return nomem(b, 0);
  }
  long line = mark_line(b, &p->problem_mark);
  if (p->context != NULL) {
    return wr_error_set(b->err, WR_EPARSE, b->name, line, "YAML syntax error: %s (%s at line %ld)",
                        p->problem ? p->problem : "unknown", p->context,
                        mark_line(b, &p->context_mark));
  }
  return wr_error_set(b->err, WR_EPARSE, b->name, line, "YAML syntax error: %s",
                      p->problem ? p->problem : "unknown");
}

static wr_status parse(builder *b, const char *buf, size_t n) {
  yaml_parser_t p;
  if (!yaml_parser_initialize(&p)) {
    return nomem(b, 0);
  }
  yaml_parser_set_input_string(&p, (const unsigned char *)buf, n);
  yaml_parser_set_encoding(&p, YAML_UTF8_ENCODING);
  wr_status st = WR_OK;
  int docs = 0, done = 0;
  while (st == WR_OK && !done) {
    yaml_event_t ev;
    if (!yaml_parser_parse(&p, &ev)) {
      st = syntax_error(b, &p);
      break;
    }
    st = on_event(b, &ev, &docs, &done);
    yaml_event_delete(&ev);
  }
  yaml_parser_delete(&p);
  if (st == WR_OK && b->doc->root == NULL) {
    st = wr_error_set(b->err, WR_EPARSE, b->name, 0, "no YAML document (empty file)");
  }
  return st;
}

/* ---- entry points --------------------------------------------------------- */

void wr_yaml_free(wr_yaml_doc *doc) {
  if (doc == NULL) {
    return;
  }
  for (size_t i = 0; i < doc->nall; ++i) {
    free((char *)doc->all[i]->node.text);
    free(doc->all[i]->node.items);
    free(doc->all[i]);
  }
  free(doc->all);
  free(doc);
}

const wr_yaml_node *wr_yaml_root(const wr_yaml_doc *doc) {
  return doc ? doc->root : NULL;
}

wr_status wr_yaml_read_mem(const char *name, const char *buf, size_t n, wr_yaml_doc **out,
                           wr_error *err) {
  wr_error_clear(err);
  if (out == NULL || (buf == NULL && n > 0)) {
    return wr_error_set(err, WR_EINVAL, name, 0, "NULL argument");
  }
  *out = NULL;
  if (n > WR_YAML_MAX_BYTES) {
    return wr_error_set(err, WR_EPARSE, name, 0, "larger than %zu bytes: not a model file",
                        WR_YAML_MAX_BYTES);
  }
  size_t off;
  char why[160];
  if (text_check((const unsigned char *)buf, n, 1, &off, why, sizeof why) != 0) {
    return wr_error_set(err, WR_EPARSE, name, line_of(buf, off), "%s", why);
  }
  builder b = {name, err, calloc(1, sizeof(wr_yaml_doc)), {NULL}, 0, line_of(buf, n)};
  if (b.doc == NULL) {
    return nomem(&b, 0);
  }
  wr_status st = parse(&b, n > 0 ? buf : "", n);
  if (st != WR_OK) {
    wr_yaml_free(b.doc);
    return st;
  }
  *out = b.doc;
  return WR_OK;
}

wr_status wr_yaml_read_file(const char *path, wr_yaml_doc **out, wr_error *err) {
  wr_error_clear(err);
  if (path == NULL || out == NULL) {
    return wr_error_set(err, WR_EINVAL, NULL, 0, "no file or document");
  }
  *out = NULL;
  FILE *fp = fopen(path, "rb");
  if (fp == NULL) {
    return wr_error_set(err, WR_EIO, path, 0, "cannot open: %s", strerror(errno));
  }
  char *buf = NULL;
  size_t n = 0, cap = 0;
  wr_status st = WR_OK;
  for (;;) {
    if (n == cap) {
      cap = cap ? 2 * cap : READ_CHUNK;
      char *nb = realloc(buf, cap);
      if (nb == NULL) {
        st = wr_error_set(err, WR_ENOMEM, path, 0, "out of memory");
        break;
      }
      buf = nb;
    }
    size_t want = cap - n;
    errno = 0;
    size_t got = fread(buf + n, 1, want, fp);
    n += got;
    if (n > WR_YAML_MAX_BYTES) { /* one byte past the limit is enough to know */
      st = wr_error_set(err, WR_EPARSE, path, 0, "larger than %zu bytes: not a model file",
                        WR_YAML_MAX_BYTES);
      break;
    }
    if (got < want) {
      if (ferror(fp)) {
        int e = errno;
        st = wr_error_set(err, WR_EIO, path, 0, "read error: %s", e ? strerror(e) : "unknown");
      }
      break;
    }
  }
  fclose(fp);
  if (st == WR_OK) {
    st = wr_yaml_read_mem(path, buf, n, out, err);
  }
  free(buf);
  return st;
}

/* ---- values --------------------------------------------------------------- */

int wr_yaml_number(const wr_yaml_node *n, double *v) {
  if (n == NULL || n->kind != WR_YAML_SCALAR || n->quoted) {
    return WR_YAML_NUM_NONE;
  }
  wr_status st = wr_parse_decimal(n->text, v); /* wheelrail/io.h: the strict grammar */
  return st == WR_OK ? WR_YAML_NUM_OK : st == WR_ERANGE ? WR_YAML_NUM_NONFINITE : WR_YAML_NUM_NONE;
}

int wr_yaml_bool(const wr_yaml_node *n, int *v) {
  if (n == NULL || n->kind != WR_YAML_SCALAR || n->quoted) {
    return -1;
  }
  if (strcmp(n->text, "true") == 0 || strcmp(n->text, "false") == 0) {
    *v = n->text[0] == 't';
    return 0;
  }
  return -1;
}

const char *wr_yaml_show(const wr_yaml_node *n, char *buf, size_t cap) {
  if (cap == 0) {
    return buf;
  }
  if (n == NULL || n->kind != WR_YAML_SCALAR) {
    snprintf(buf, cap, "%s",
             n == NULL                    ? "nothing"
             : n->kind == WR_YAML_MAPPING ? "a mapping"
                                          : "a sequence");
    return buf;
  }
  const size_t ell = 4; /* "..." and the NUL */
  size_t o = 0;
  for (size_t i = 0; i < n->len; ++i) {
    unsigned char c = (unsigned char)n->text[i];
    const char *esc = c == '\n' ? "\\n" : c == '\t' ? "\\t" : NULL;
    size_t need = esc != NULL ? 2 : 1;
    if (o + need + ell > cap) {
      if ((c & 0xC0) == 0x80) { /* inside a UTF-8 character: drop its first bytes too */
        while (o > 0 && ((unsigned char)buf[o - 1] & 0xC0) == 0x80) {
          --o;
        }
        o -= o > 0;
      }
      if (cap >= ell) {
        memcpy(buf + o, "...", 3);
        o += 3;
      }
      break;
    }
    if (esc != NULL) {
      memcpy(buf + o, esc, 2);
    } else {
      buf[o] = (char)c;
    }
    o += need;
  }
  buf[o < cap ? o : cap - 1] = '\0';
  return buf;
}
