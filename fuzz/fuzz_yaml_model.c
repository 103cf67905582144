/* fuzz_yaml_model.c -- libFuzzer harness: the library's YAML path
 * (src/core/yaml.c: front checks, libyaml, the tree) and the hunting model
 * reader on it (src/dynamics/hunting_yaml.c).  Each input is read as a YAML
 * tree, every node visited (numbers, booleans, the message-safe text), then
 * read as a model.  Contracts checked: lines inside the text, texts without
 * NUL, messages without control characters, a model that was read passes
 * wr_hunting_model_check, a failed one is all NaN.  docs/fuzzing.md. */
#include "core/yaml_internal.h"
#include "fuzz_common.h"
#include "wheelrail/hunting.h"

static void no_controls(const char *msg) {
  for (const char *c = msg; *c; ++c) {
    wr_fuzz_require((unsigned char)*c >= 0x20 && *c != 0x7f, "messages have no control characters");
  }
}

/* Visit every node without recursion deeper than the tree (bounded by
 * WR_YAML_MAX_DEPTH). */
static void visit(const wr_yaml_node *n, long lines, int depth) {
  wr_fuzz_require(depth <= WR_YAML_MAX_DEPTH + 1, "nesting within the bound");
  wr_fuzz_require(n->line >= 1 && n->line <= lines, "node lines are lines of the text");
  char show[40];
  wr_yaml_show(n, show, sizeof show);
  wr_fuzz_require(strlen(show) < sizeof show, "shown text fits");
  no_controls(show);
  if (n->kind == WR_YAML_SCALAR) {
    wr_fuzz_require(strlen(n->text) == n->len, "scalar texts have no NUL inside");
    double v = 0.0;
    int b = 0;
    if (wr_yaml_number(n, &v) == WR_YAML_NUM_OK) {
      wr_fuzz_require(isfinite(v), "numbers are finite");
    }
    if (wr_yaml_bool(n, &b) == 0) {
      wr_fuzz_require(b == 0 || b == 1, "booleans are 0 or 1");
    }
    return;
  }
  size_t items = n->kind == WR_YAML_MAPPING ? 2 * n->n : n->n;
  for (size_t i = 0; i < items; ++i) {
    if (n->kind == WR_YAML_MAPPING && i % 2 == 0) {
      wr_fuzz_require(n->items[i]->kind == WR_YAML_SCALAR, "mapping keys are scalars");
    }
    visit(n->items[i], lines, depth + 1);
  }
}

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size) {
  wr_fuzz_init();
  const char *text = (const char *)data;
  long lines = 1;
  for (size_t i = 0; i < size; ++i) {
    lines += data[i] == '\n';
  }
  wr_yaml_doc *doc = NULL;
  wr_error err;
  wr_status st = wr_yaml_read_mem("fuzz.yaml", text, size, &doc, &err);
  if (st == WR_OK) {
    visit(wr_yaml_root(doc), lines, 1);
    wr_yaml_free(doc);
  } else {
    wr_fuzz_require(doc == NULL, "a failed read leaves no document");
    wr_fuzz_check_error(st, &err, "fuzz.yaml");
    no_controls(err.msg);
  }
  wr_hunting_model m;
  st = wr_hunting_model_read_mem("fuzz.yaml", text, size, &m, &err);
  if (st == WR_OK) {
    wr_error e2;
    wr_fuzz_require(wr_hunting_model_check(&m, &e2) == WR_OK, "a model read is a valid model");
  } else {
    wr_fuzz_check_error(st, &err, "fuzz.yaml");
    no_controls(err.msg);
    wr_fuzz_require(isnan(m.m) && isnan(m.lambda) && isnan(m.k1y), "a failed model is NaN");
  }
  return 0;
}
