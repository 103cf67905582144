/* core/yaml_internal.h -- the library's one way to read a YAML file (not public).
 *
 * Every YAML file kind (hunting models now; vehicles, tracks and plans later)
 * is read through wr_yaml_read_file or wr_yaml_read_mem, which give a small
 * read-only tree of mappings, sequences and scalars, each with the 1-based
 * line where it starts, so that the module that interprets the tree can name
 * the line of a bad value.  The parsing itself is libyaml's (yaml-0.1, event
 * API; fuzzed continuously upstream); in front of it the whole input is
 * checked so that nothing libyaml has not been made for reaches it, and the
 * tree it builds is bounded:
 *   - at most WR_YAML_MAX_BYTES bytes (a larger file is refused unread);
 *   - valid UTF-8 (no overlong forms, surrogates or code points past
 *     U+10FFFF), a byte-order mark only as the very first character;
 *   - no NUL and no control characters except tab, LF and CR directly before
 *     LF (CR LF line ends); no DEL, no C1 controls, no U+2028/U+2029 (libyaml
 *     would count NEL, LS and PS as line breaks and every later line number
 *     would be off);
 *   - exactly one document (an empty file, or a second document after `---`
 *     or `...`, is refused);
 *   - nesting at most WR_YAML_MAX_DEPTH deep and at most WR_YAML_MAX_NODES
 *     nodes in all: the work is linear in the input and bounded;
 *   - no anchors, aliases or tags (none of our formats needs them; aliases
 *     are the classic way to make a small file expand without bound);
 *   - mapping keys are scalars and unique (YAML requires it; libyaml does
 *     not check it);
 *   - a scalar's text (after quotes and escapes) obeys the same character
 *     rules, with LF allowed (block scalars) and CR not.
 * Every refusal is WR_EPARSE (WR_EIO for an unreadable file, WR_ENOMEM),
 * with the file and line in the wr_error.
 *
 * Values are interpreted strictly by wr_yaml_number and wr_yaml_bool: a
 * number is a plain (unquoted) scalar in decimal floating-point notation,
 * [+-] digits [. digits] [e [+-] digits] (or starting with '.'); no
 * hexadecimal or octal, no `.inf`/`.nan`, no YAML 1.1 `1_000`; a boolean is
 * plain `true` or `false`.
 *
 *   wr_yaml_doc *doc;
 *   if (wr_yaml_read_file(path, &doc, &err) == WR_OK) {
 *     const wr_yaml_node *root = wr_yaml_root(doc);
 *     for (size_t i = 0; root->kind == WR_YAML_MAPPING && i < root->n; ++i) {
 *       const wr_yaml_node *key = root->items[2 * i], *val = root->items[2 * i + 1];
 *       ...
 *     }
 *     wr_yaml_free(doc);
 *   }
 *
 * Reentrant (no global state; libyaml's parser is per call). */
#ifndef WR_CORE_YAML_INTERNAL_H
#define WR_CORE_YAML_INTERNAL_H

#include <stddef.h>

#include "wheelrail/status.h"

#define WR_YAML_MAX_BYTES ((size_t)1 << 20) /* input size limit: 1 MiB */
#define WR_YAML_MAX_DEPTH 32                /* mappings/sequences inside each other */
#define WR_YAML_MAX_NODES 100000            /* scalars + mappings + sequences */

typedef enum wr_yaml_kind { WR_YAML_SCALAR, WR_YAML_MAPPING, WR_YAML_SEQUENCE } wr_yaml_kind;

typedef struct wr_yaml_node wr_yaml_node;
struct wr_yaml_node {
  wr_yaml_kind kind;
  long line;            /* 1-based line of its first character */
  int quoted;           /* scalar written in quotes or as a block (not plain) */
  const char *text;     /* scalar: its text, NUL-terminated (no NUL inside) */
  size_t len;           /* scalar: strlen(text) */
  size_t n;             /* mapping: number of pairs; sequence: number of items */
  wr_yaml_node **items; /* mapping: key 0, value 0, key 1, ...; sequence: items */
};

typedef struct wr_yaml_doc wr_yaml_doc;

/* Read and parse the file at path (the rules above).  On success *out is the
 * document (wr_yaml_free it); on error *out is NULL and err names the file and
 * line.  WR_EIO: cannot open or read; WR_EPARSE: any refusal above, including a
 * YAML syntax error (libyaml's message); WR_ENOMEM. */
wr_status wr_yaml_read_file(const char *path, wr_yaml_doc **out, wr_error *err);

/* The same for n bytes at buf (need not be NUL-terminated); name is used in
 * messages as the file name (may be NULL). */
wr_status wr_yaml_read_mem(const char *name, const char *buf, size_t n, wr_yaml_doc **out,
                           wr_error *err);

void wr_yaml_free(wr_yaml_doc *doc); /* NULL is a no-op */

/* The document's root node (never NULL for a document that was read). */
const wr_yaml_node *wr_yaml_root(const wr_yaml_doc *doc);

enum { WR_YAML_NUM_OK = 0, WR_YAML_NUM_NONE = -1, WR_YAML_NUM_NONFINITE = -2 };

/* A strict decimal number (see above) into *v: WR_YAML_NUM_OK; WR_YAML_NUM_NONE
 * when n is not a plain scalar in that notation; WR_YAML_NUM_NONFINITE when it
 * is, but overflows a double (1e999).  *v is untouched on failure. */
int wr_yaml_number(const wr_yaml_node *n, double *v);

/* Plain `true` (1) or `false` (0) into *v: 0 on success, -1 otherwise. */
int wr_yaml_bool(const wr_yaml_node *n, int *v);

/* n's text made safe to quote in a one-line message: tab and LF shown as \t
 * and \n, cut (with "...") to fit cap bytes without splitting a UTF-8
 * character; a non-scalar shows as "a mapping" / "a sequence".  Returns buf. */
const char *wr_yaml_show(const wr_yaml_node *n, char *buf, size_t cap);

#endif
