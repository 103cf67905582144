/* test_hunting_yaml.c -- reading hunting model files (docs/hunting.md format)
 * and writing the result tables.
 *
 * A complete file for model B must reproduce the built-in model field by
 * field; each validation error is provoked once and must name the right line. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "testutil.h"
#include "wheelrail/hunting.h"

static const char *model_b =
    "# model B of [MontenegroCalcada2023] sec. 4.3\n" /* 1 */
    "name: B\n"                                       /* 2 */
    "wheelset:\n"                                     /* 3 */
    "  mass: 1568          # kg\n"                    /* 4 */
    "  yaw_inertia: 656    # kg m^2\n"                /* 5 */
    "  r0: 0.4566          # m\n"                     /* 6 */
    "  l0: 0.7175          # m\n"                     /* 7 */
    "  axle_load: 98915    # N\n"                     /* 8 */
    "contact:\n"                                      /* 9 */
    "  conicity: 0.025\n"                             /* 10 */
    "  a: 5.667e-3\n"                                 /* 11 */
    "  b: 4.284e-3\n"                                 /* 12 */
    "  c11: 4.523\n"                                  /* 13 */
    "  c22: 4.121\n"                                  /* 14 */
    "  c23: 1.861\n"                                  /* 15 */
    "  c33: 0.996\n"                                  /* 16 */
    "  E: 2.1e11\n"                                   /* 17 */
    "  nu: 0.28\n"                                    /* 18 */
    "  mu: 0.3\n"                                     /* 19 */
    "suspension:\n"                                   /* 20 */
    "  spacing: 1.8\n"                                /* 21 */
    "  k1x: 135e3\n"                                  /* 22 */
    "  c1x: 0\n"                                      /* 23 */
    "  k1y: 250e3\n"                                  /* 24 */
    "  c1y: 0\n"                                      /* 25 */
    "options:\n"                                      /* 26 */
    "  gravitational_stiffness: false\n"              /* 27 */
    "  spin: false\n";                                /* 28 */

static const char *write_file(const char *name, const char *text) {
  static char path[1200];
  snprintf(path, sizeof path, "%s/%s", wr_test_tmpdir(), name);
  FILE *fp = fopen(path, "w");
  if (fp != NULL) {
    fputs(text, fp);
    fclose(fp);
  }
  return path;
}

/* model_b with line `line` (1-based) replaced by `repl` (a whole line or ""). */
static const char *variant(const char *name, int line, const char *repl) {
  static char buf[4096];
  char *o = buf;
  const char *p = model_b;
  for (int ln = 1; *p; ++ln) {
    const char *e = strchr(p, '\n');
    size_t len = e ? (size_t)(e - p) + 1 : strlen(p);
    if (ln == line) {
      o += sprintf(o, "%s", repl);
    } else {
      memcpy(o, p, len);
      o += len;
    }
    p += len;
  }
  *o = '\0';
  return write_file(name, buf);
}

static void expect_error(const char *what, const char *path, wr_status want, long line,
                         const char *word) {
  wr_hunting_model m;
  wr_error err;
  wr_status st = wr_hunting_model_read(path, &m, &err);
  char msg[1024];
  wr_error_format(&err, msg, sizeof msg);
  printf("  %s -> %s\n", what, msg);
  CHECK_STATUS(what, st, want);
  char w2[160];
  snprintf(w2, sizeof w2, "%s: line %ld", what, line);
  CHECK_NEAR(w2, (double)err.line, (double)line, 0.0);
  snprintf(w2, sizeof w2, "%s: message mentions '%s'", what, word);
  CHECK(w2, strstr(err.msg, word) != NULL);
  CHECK("error names the file", strcmp(err.file, path) == 0);
  CHECK("failed read leaves NaN", isnan(m.m) && isnan(m.lambda));
}

static void test_read_ok(void) {
  const char *path = write_file("model_b.yaml", model_b);
  wr_hunting_model m, b;
  wr_error err;
  CHECK_STATUS("read model B", wr_hunting_model_read(path, &m, &err), WR_OK);
  wr_hunting_model_builtin("B", &b);
  CHECK("name", strcmp(m.name, "B") == 0);
  const double *pm = &m.m, *pb = &b.m;
  /* All numbers from m through c1y are consecutive doubles in the struct. */
  int same = 1;
  for (const double *q = &b.m; q <= &b.c1y; ++q) {
    same &= pm[q - pb] == *q;
  }
  CHECK("every number equals the built-in model B", same);
  CHECK("no flange section: flange off", m.flange == 0);
  double v1, v2;
  wr_hunting_linear_critical(&m, 1.0, 150.0, 150, &v1, NULL);
  wr_hunting_linear_critical(&b, 1.0, 150.0, 150, &v2, NULL);
  CHECK_NEAR("same critical speed as the built-in", v1, v2, 0.0);
  /* A flange section switches the flange on; defaults fill the optional keys. */
  path = write_file("model_c.yaml",
                    "wheelset: {mass: 1568, yaw_inertia: 656, r0: 0.4566, l0: 0.7175,"
                    " axle_load: 98915}\n"
                    "contact: {conicity: 0.025, a: 5.667e-3, b: 4.284e-3, c11: 4.523, c22: 4.121}\n"
                    "flange:\n  gap: 0.008\n");
  CHECK_STATUS("read minimal flanged model", wr_hunting_model_read(path, &m, &err), WR_OK);
  CHECK("flange on", m.flange == 1);
  CHECK_NEAR("gap read", m.flange_gap, 0.008, 0.0);
  CHECK_NEAR("default flange stiffness 14.6 MN/m", m.flange_k, 14.6e6, 0.0);
  CHECK_NEAR("default E", m.E, 2.1e11, 0.0);
  CHECK_NEAR("default nu", m.nu, 0.28, 0.0);
  CHECK_NEAR("default mu", m.mu, 0.3, 0.0);
  CHECK_NEAR("no suspension section: k1y = 0", m.k1y, 0.0, 0.0);
}

static void test_read_errors(void) {
  wr_hunting_model m;
  wr_error err;
  CHECK_STATUS("missing file", wr_hunting_model_read("/nonexistent/hunting.yaml", &m, &err),
               WR_EIO);
  CHECK("missing file: message names it", strcmp(err.file, "/nonexistent/hunting.yaml") == 0);
  expect_error("unknown key", variant("e1.yaml", 22, "  k1z: 135e3\n"), WR_EPARSE, 22, "k1z");
  expect_error("unknown section", variant("e2.yaml", 26, "option:\n"), WR_EPARSE, 26, "option");
  expect_error("missing required key", variant("e3.yaml", 5, ""), WR_EPARSE, 3, "yaw_inertia");
  expect_error("non-numeric", variant("e4.yaml", 11, "  a: five\n"), WR_EPARSE, 11, "number");
  expect_error("number with trailing text", variant("e5.yaml", 11, "  a: 5.667mm\n"), WR_EPARSE, 11,
               "5.667mm");
  expect_error("out of range", variant("e6.yaml", 4, "  mass: -1568\n"), WR_EDOM, 4, "mass");
  expect_error("nu out of range", variant("e7.yaml", 18, "  nu: 0.6\n"), WR_EDOM, 18, "nu");
  expect_error("not finite", variant("e8.yaml", 13, "  c11: .inf\n"), WR_EPARSE, 13, "c11");
  expect_error("bad boolean", variant("e9.yaml", 28, "  spin: maybe\n"), WR_EPARSE, 28, "true");
  /* The YAML layer refuses duplicate keys, at the second one. */
  expect_error("duplicate key", variant("e10.yaml", 23, "  k1x: 1\n"), WR_EPARSE, 23, "uplicate");
  expect_error("section not a mapping",
               write_file("e11.yaml",
                          "wheelset: {mass: 1, yaw_inertia: 1, r0: 1, l0: 1,"
                          " axle_load: 1}\n"
                          "contact: 3\n"),
               WR_EPARSE, 2, "mapping");
  expect_error("value not a scalar", variant("e12.yaml", 17, "  E: [1, 2]\n"), WR_EPARSE, 17,
               "number");
  expect_error("spin without c23",
               write_file("e13.yaml",
                          "wheelset: {mass: 1, yaw_inertia: 1, r0: 1, l0: 1,"
                          " axle_load: 1}\n"
                          "contact: {conicity: 0.1, a: 1, b: 1, c11: 1, c22: 1}\n"
                          "options: {spin: true}\n"),
               WR_EPARSE, 2, "c23");
  /* An unclosed flow sequence on line 12: libyaml notices at line 13, where
   * "c11: 4.523" cannot continue it, and names line 12 as the context. */
  expect_error("YAML syntax error", variant("e14.yaml", 12, "  b: [4.284e-3\n"), WR_EPARSE, 13,
               "syntax");
  expect_error("not a mapping", write_file("e15.yaml", "- 1\n- 2\n"), WR_EPARSE, 1, "mapping");
  /* Numbers are decimal only (regression: YAML accepted hexadecimal, which the
   * profile readers refuse); overflow is out of range, not infinity. */
  expect_error("hexadecimal number", variant("e16.yaml", 4, "  mass: 0x620\n"), WR_EPARSE, 4,
               "decimal");
  expect_error("hexadecimal float", variant("e17.yaml", 6, "  r0: 0x1.d3p-2\n"), WR_EPARSE, 6,
               "decimal");
  expect_error("inf without the dot", variant("e18.yaml", 6, "  r0: inf\n"), WR_EPARSE, 6,
               "decimal");
  expect_error("quoted number", variant("e19.yaml", 6, "  r0: \"0.4566\"\n"), WR_EPARSE, 6,
               "decimal");
  expect_error("overflowing number", variant("e20.yaml", 6, "  r0: 1e999\n"), WR_EDOM, 6, "r0");
  expect_error("name on two lines", variant("e21.yaml", 2, "name: \"B\\nC\"\n"), WR_EPARSE, 2,
               "one-line");
  expect_error(
      "name too long",
      variant("e22.yaml", 2,
              "name: xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx"
              "xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx\n"),
      WR_EPARSE, 2, "one-line");
  expect_error("value a mapping", variant("e23.yaml", 28, "  spin: {a: 1}\n"), WR_EPARSE, 28,
               "boolean");
  /* Exactly one document: a second one is refused, not ignored. */
  char two[4096];
  snprintf(two, sizeof two, "%s---\nname: C\n", model_b);
  expect_error("second document", write_file("e24.yaml", two), WR_EPARSE, 29, "second");
  snprintf(two, sizeof two, "%s...\n", model_b);
  wr_hunting_model m2;
  CHECK_STATUS("one document with an end marker is fine",
               wr_hunting_model_read(write_file("ok1.yaml", two), &m2, &err), WR_OK);
}

/* Regression: the hang, crash and leak of libfyaml 0.7.12: each must now be a
 * prompt WR_EPARSE naming the file and line (a hang would time the test out;
 * the leak shows under the sanitizer build). */
static void test_defects(void) {
  static const char hang[] = "%\xff";
  static const char segv[] = "? y: \t\0";
  char quotes[80];
  memset(quotes, '\'', 72);
  strcpy(quotes + 72, "\n");
  struct {
    const char *what, *text;
    size_t n;
    long line;
    const char *word;
  } cases[] = {
      {"'%\\xff' (hung libfyaml)", hang, sizeof hang - 1, 1, "UTF-8"},
      {"'? y: \\t\\0' (crashed libfyaml)", segv, sizeof segv - 1, 1, "NUL"},
      {"a key of 72 single quotes (leaked in libfyaml)", quotes, strlen(quotes), 1, "mapping"},
      /* the same without the bytes the front checks refuse: libyaml's turn */
      {"'%' alone", "%", 1, 1, "directive"},
      {"'? y: \\t'", "? y: \t", 6, 1, "key must be a text"}};
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    char name[64];
    snprintf(name, sizeof name, "defect%zu.yaml", i);
    char path[1200];
    snprintf(path, sizeof path, "%s/%s", wr_test_tmpdir(), name);
    FILE *fp = fopen(path, "wb");
    if (fp != NULL) {
      fwrite(cases[i].text, 1, cases[i].n, fp);
      fclose(fp);
    }
    expect_error(cases[i].what, path, WR_EPARSE, cases[i].line, cases[i].word);
    wr_hunting_model m;
    wr_error err;
    CHECK_STATUS("the same from memory",
                 wr_hunting_model_read_mem("mem.yaml", cases[i].text, cases[i].n, &m, &err),
                 WR_EPARSE);
    CHECK("from memory: the name given is the file", strcmp(err.file, "mem.yaml") == 0);
  }
  wr_hunting_model m;
  wr_error err;
  CHECK_STATUS("model B from memory",
               wr_hunting_model_read_mem(NULL, model_b, strlen(model_b), &m, &err), WR_OK);
  CHECK_NEAR("model B from memory: mass", m.m, 1568.0, 0.0);
  CHECK_STATUS("from memory: NULL text", wr_hunting_model_read_mem("x", NULL, 1, &m, &err),
               WR_EINVAL);
  CHECK_STATUS("a directory", wr_hunting_model_read(wr_test_tmpdir(), &m, &err), WR_EIO);
}

static void test_writers(void) {
  char path[1200];
  snprintf(path, sizeof path, "%s/critical.csv", wr_test_tmpdir());
  wr_hunting_critical_row rows[2] = {{"B", "linear-eigenvalue", 65.265609},
                                     {"A", "linear-eigenvalue", NAN}};
  wr_error err;
  CHECK_STATUS("critical.csv", wr_hunting_critical_write(path, rows, 2, &err), WR_OK);
  FILE *fp = fopen(path, "r");
  char text[512] = "";
  if (fp != NULL) {
    size_t n = fread(text, 1, sizeof text - 1, fp);
    text[n] = '\0';
    fclose(fp);
  }
  CHECK("critical.csv content",
        strcmp(text,
               "model,method,critical_speed_kmh\nB,linear-eigenvalue,234.9561924\n"
               "A,linear-eigenvalue,nan\n") == 0);
  printf("%s", text);
  CHECK_STATUS("critical.csv into a missing directory",
               wr_hunting_critical_write("/nonexistent/dir/critical.csv", rows, 2, &err), WR_EIO);
  wr_hunting_critical_row bad = {"B\001C", "x", 1.0}; /* a comma is quoted (RFC 4180) */
  CHECK_STATUS("model name with a control byte", wr_hunting_critical_write(path, &bad, 1, &err),
               WR_EINVAL);
  CHECK("refused write left the previous file", access(path, R_OK) == 0);

  wr_hunting_model m;
  wr_hunting_model_builtin("B", &m);
  double V[3] = {40.0, 60.0, 80.0};
  wr_hunting_modes md[3];
  wr_hunting_damping_table(&m, V, 3, md);
  snprintf(path, sizeof path, "%s/damping.csv", wr_test_tmpdir());
  CHECK_STATUS("damping.csv", wr_hunting_damping_write(path, "B", md, 3, &err), WR_OK);
  int lines = 0;
  fp = fopen(path, "r");
  if (fp != NULL) {
    char line[512];
    while (fgets(line, sizeof line, fp) != NULL) {
      lines++;
    }
    fclose(fp);
  }
  CHECK("damping.csv: header + one row per mode", lines == 1 + md[0].n + md[1].n + md[2].n);
  wr_hunting_cycle c = {80.0, 7.7e-3, 2.1e-3, 3.5, 9e3, 10e3, 1, {0, 0, 0, 0}};
  snprintf(path, sizeof path, "%s/cycles.csv", wr_test_tmpdir());
  CHECK_STATUS("cycles.csv", wr_hunting_cycles_write(path, "C", &c, 1, &err), WR_OK);
  CHECK_STATUS("cycles: NULL model name", wr_hunting_cycles_write(path, NULL, &c, 1, &err),
               WR_EINVAL);
}

int main(void) {
  test_read_ok();
  test_read_errors();
  test_defects();
  test_writers();
  return wr_test_done();
}
