/* test_yaml.c -- the library's YAML path (core/yaml_internal.h): every front
 * check and refusal provoked once with the line it must name, the tree and
 * its lines, the strict numbers and booleans, and the message-safe texts. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/yaml_internal.h"
#include "testutil.h"

/* n bytes of text must be refused with WR_EPARSE at line `line`, the message
 * mentioning `word`. */
static void refused(const char *what, const char *text, size_t n, long line, const char *word) {
  wr_yaml_doc *doc = (wr_yaml_doc *)1;
  wr_error err;
  wr_status st = wr_yaml_read_mem("t.yaml", text, n, &doc, &err);
  printf("  %s -> t.yaml:%ld: %s\n", what, err.line, err.msg);
  char w[200];
  snprintf(w, sizeof w, "%s: refused", what);
  CHECK_STATUS(w, st, WR_EPARSE);
  snprintf(w, sizeof w, "%s: no document", what);
  CHECK(w, doc == NULL);
  snprintf(w, sizeof w, "%s: line %ld", what, line);
  CHECK_NEAR(w, (double)err.line, (double)line, 0.0);
  snprintf(w, sizeof w, "%s: message mentions '%s'", what, word);
  CHECK(w, strstr(err.msg, word) != NULL);
}

#define REFUSED(what, lit, line, word) refused((what), (lit), sizeof(lit) - 1, (line), (word))

static void test_front_checks(void) {
  REFUSED("invalid UTF-8", "a: 1\nb: \xff\n", 2, "UTF-8");
  REFUSED("overlong UTF-8", "a: \xc0\xaf\n", 1, "UTF-8");
  REFUSED("UTF-8 surrogate", "a: 1\n\nb: \xed\xa0\x80\n", 3, "UTF-8");
  REFUSED("past U+10FFFF", "a: \xf4\x90\x80\x80\n", 1, "UTF-8");
  REFUSED("truncated UTF-8", "a: \xe2\x82", 1, "UTF-8");
  REFUSED("NUL byte", "a: 1\0\n", 1, "NUL");
  REFUSED("control byte", "a: 1\nb: \x01\n", 2, "U+0001");
  REFUSED("DEL", "a: \x7f\n", 1, "U+007F");
  REFUSED("C1 control (NEL)",
          "a: 1\xc2\x85"
          "b: 2\n",
          1, "U+0085");
  REFUSED("bare CR", "a: 1\rb: 2\n", 1, "carriage return");
  REFUSED("line separator", "a: 1\xe2\x80\xa8", 1, "U+2028");
  REFUSED("BOM inside",
          "a: 1\n\xef\xbb\xbf"
          "b: 2\n",
          2, "byte-order mark");
  REFUSED("empty", "", 0, "no YAML document");
  REFUSED("only a comment", "# nothing\n", 0, "no YAML document");
  REFUSED("second document", "a: 1\n---\nb: 2\n", 2, "second YAML document");
  REFUSED("text after the end marker", "a: 1\n...\nb: 2\n", 3, "document start");
  REFUSED("alias", "a: &x 1\nb: *x\n", 1, "anchors");
  REFUSED("alias alone", "a: 1\nb: *x\n", 2, "aliases");
  REFUSED("tag", "a: !!str 1\n", 1, "tags");
  REFUSED("tag on a mapping", "a: !m {b: 1}\n", 1, "tags");
  REFUSED("mapping as a key", "? {a: 1}\n: 2\n", 1, "key must be a text");
  REFUSED("duplicate key", "a: 1\nb: 2\nb: 3\na: 4\n", 3, "duplicate key 'b' (first at line 2)");
  REFUSED("NUL by escape", "a: \"x\\0y\"\n", 1, "NUL character");
  REFUSED("control by escape", "a: \"x\\x01\"\n", 1, "U+0001");
  REFUSED("CR by escape", "a: \"x\\r\"\n", 1, "carriage return");
  REFUSED("syntax error", "a: [1, 2\nb: 3\n", 2, "YAML syntax error");
  REFUSED("syntax error without context", "a: 'x\n", 2, "YAML syntax error");
  wr_yaml_doc *doc;
  wr_error err;
  CHECK_STATUS("NULL buffer", wr_yaml_read_mem("t", NULL, 3, &doc, &err), WR_EINVAL);

  /* Nesting: WR_YAML_MAX_DEPTH levels are fine, one more is refused. */
  char deep[4 * WR_YAML_MAX_DEPTH + 8];
  size_t o = 0;
  for (int k = 0; k < WR_YAML_MAX_DEPTH; ++k) {
    deep[o++] = '[';
  }
  for (int k = 0; k < WR_YAML_MAX_DEPTH; ++k) {
    deep[o++] = ']';
  }
  CHECK_STATUS("nested as deep as allowed", wr_yaml_read_mem("t", deep, o, &doc, &err), WR_OK);
  wr_yaml_free(doc);
  memmove(deep + 1, deep, o);
  deep[0] = '[';
  deep[++o] = ']';
  refused("nested too deep", deep, o + 1, 1, "nested");

  /* Size and node count. */
  size_t big = WR_YAML_MAX_BYTES + 1;
  char *buf = malloc(big);
  if (buf != NULL) {
    memset(buf, '#', big);
    refused("larger than the limit", buf, big, 0, "larger than");
    char path[1200];
    snprintf(path, sizeof path, "%s/big.yaml", wr_test_tmpdir());
    FILE *fp = fopen(path, "wb");
    if (fp != NULL) {
      fwrite(buf, 1, big, fp);
      fclose(fp);
    }
    CHECK_STATUS("a file larger than the limit", wr_yaml_read_file(path, &doc, &err), WR_EPARSE);
    CHECK("  ... named", strstr(err.msg, "larger than") != NULL && strcmp(err.file, path) == 0);
    o = 0;
    buf[o++] = '[';
    for (int k = 0; k < WR_YAML_MAX_NODES; ++k) {
      buf[o++] = '1';
      buf[o++] = ',';
    }
    buf[o - 1] = ']';
    refused("too many nodes", buf, o, 1, "nodes");
    free(buf);
  }
  CHECK_STATUS("missing file", wr_yaml_read_file("/nonexistent/x.yaml", &doc, &err), WR_EIO);
  CHECK_STATUS("a directory", wr_yaml_read_file(wr_test_tmpdir(), &doc, &err), WR_EIO);
  CHECK_STATUS("NULL path", wr_yaml_read_file(NULL, &doc, &err), WR_EINVAL);
}

static void test_tree(void) {
  static const char text[] =
      "\xef\xbb\xbf# a BOM first and CR LF line ends are fine\r\n"
      "a: 1.5\r\n"
      "b:\r\n"
      "  - x\r\n"
      "  - 'y z'\r\n"
      "c: {d: true, e: -2e-3}\r\n"
      "f: |\r\n"
      "  two\r\n"
      "  lines\r\n";
  wr_yaml_doc *doc;
  wr_error err;
  CHECK_STATUS("read", wr_yaml_read_mem("t.yaml", text, sizeof text - 1, &doc, &err), WR_OK);
  if (doc == NULL) {
    return;
  }
  const wr_yaml_node *r = wr_yaml_root(doc);
  CHECK("root: a mapping of 4 pairs at line 2",
        r->kind == WR_YAML_MAPPING && r->n == 4 && r->line == 2);
  double v = 0.0;
  int bv = 0;
  CHECK("a = 1.5 at line 2",
        wr_yaml_number(r->items[1], &v) == WR_YAML_NUM_OK && v == 1.5 && r->items[1]->line == 2);
  const wr_yaml_node *b = r->items[3];
  CHECK("b: a sequence of 2 from line 4", b->kind == WR_YAML_SEQUENCE && b->n == 2 && b->line == 4);
  CHECK("b[1] quoted 'y z' at line 5",
        b->items[1]->quoted && strcmp(b->items[1]->text, "y z") == 0 && b->items[1]->line == 5);
  const wr_yaml_node *c = r->items[5];
  CHECK("c: a flow mapping at line 6", c->kind == WR_YAML_MAPPING && c->n == 2 && c->line == 6);
  CHECK("c.d = true", wr_yaml_bool(c->items[1], &bv) == 0 && bv == 1);
  CHECK("c.e = -2e-3", wr_yaml_number(c->items[3], &v) == WR_YAML_NUM_OK && v == -2e-3);
  const wr_yaml_node *f = r->items[7];
  CHECK("f: a block text of two lines", f->quoted && strcmp(f->text, "two\nlines\n") == 0);
  char show[16];
  CHECK("shown on one line", strcmp(wr_yaml_show(f, show, sizeof show), "two\\nlines\\n") == 0);
  CHECK("cut with ...", strcmp(wr_yaml_show(f, show, 10), "two\\nl...") == 0);
  CHECK("a mapping shown", strcmp(wr_yaml_show(c, show, sizeof show), "a mapping") == 0);
  CHECK("a sequence shown", strcmp(wr_yaml_show(b, show, sizeof show), "a sequence") == 0);
  CHECK("not a number: a sequence", wr_yaml_number(b, &v) == WR_YAML_NUM_NONE);
  CHECK("not a number: quoted", wr_yaml_number(b->items[1], &v) == WR_YAML_NUM_NONE);
  CHECK("not a boolean: a number", wr_yaml_bool(r->items[1], &bv) != 0);
  wr_yaml_free(doc);
  wr_yaml_free(NULL);

  /* A cut inside a UTF-8 character drops the whole character. */
  static const char u[] = "k: aa\xc3\xa9\xc3\xa9\n";
  CHECK_STATUS("UTF-8 text", wr_yaml_read_mem("u", u, sizeof u - 1, &doc, &err), WR_OK);
  if (doc != NULL) {
    const wr_yaml_node *t = wr_yaml_root(doc)->items[1];
    CHECK("cut between characters", strcmp(wr_yaml_show(t, show, 8), "aa\xc3\xa9...") == 0);
    CHECK("cut inside a character", strcmp(wr_yaml_show(t, show, 7), "aa...") == 0);
    wr_yaml_free(doc);
  }
}

/* The number grammar: decimal floating point only. */
static void test_numbers(void) {
  struct {
    const char *text;
    int want;
    double v;
  } cases[] = {{"0", 0, 0.0},    {"-12", 0, -12.0},     {"+.5", 0, 0.5},   {"5.", 0, 5.0},
               {"1e3", 0, 1e3},  {"2.5E-2", 0, 2.5e-2}, {"0x10", -1, 0},   {"0x1p3", -1, 0},
               {".inf", -1, 0},  {"inf", -1, 0},        {"nan", -1, 0},    {".NaN", -1, 0},
               {"1_000", -1, 0}, {"0o17", -1, 0},       {"1e", -1, 0},     {"1e+", -1, 0},
               {".", -1, 0},     {"+", -1, 0},          {"", -1, 0},       {"1.5 m", -1, 0},
               {"1,5", -1, 0},   {"1e999", -2, 0},      {"-1e999", -2, 0}, {"1e-400", 0, 0.0}};
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    char text[64];
    int len = snprintf(text, sizeof text, "k: %s\n", cases[i].text);
    wr_yaml_doc *doc;
    wr_error err;
    if (wr_yaml_read_mem("n", text, (size_t)len, &doc, &err) != WR_OK) {
      CHECK(cases[i].text, 0);
      continue;
    }
    double v = -1.0;
    int got = wr_yaml_number(wr_yaml_root(doc)->items[1], &v);
    char what[96];
    snprintf(what, sizeof what, "'%s' -> %d", cases[i].text, cases[i].want);
    CHECK(what, got == cases[i].want && (got != 0 || v == cases[i].v) && (got == 0 || v == -1.0));
    wr_yaml_free(doc);
  }
}

int main(void) {
  test_front_checks();
  test_tree();
  test_numbers();
  return wr_test_done();
}
