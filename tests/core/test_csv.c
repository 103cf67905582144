/* test_csv.c -- the CSV field writer (src/core/csv.c, wheelrail/csv.h).
 *
 * Checks against RFC 4180 sec. 2 (rules 5-7) written out by hand: plain
 * fields as they are; fields with a comma, a double quote, CR or LF quoted
 * with the quotes doubled; a model name "B, soft\nx" (the logdec.csv
 * injection, a regression) stays one field of one row when read back by
 * an RFC 4180 parser written here; control bytes refused and written empty
 * (the row keeps its columns); numbers %.*g, empty when not finite. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "testutil.h"
#include "wheelrail/csv.h"

/* The fields of one RFC 4180 record at *p (advanced past its line end):
 * count returned, fields copied into f[i] (at most 8 of 128 bytes). */
static int parse_record(const char **p, char f[8][128]) {
  const char *c = *p;
  int n = 0;
  for (;;) {
    size_t k = 0;
    if (*c == '"') {
      ++c;
      while (*c && !(*c == '"' && c[1] != '"')) {
        if (*c == '"') {
          ++c; /* doubled quote */
        }
        if (k + 1 < 128) {
          f[n][k++] = *c;
        }
        ++c;
      }
      if (*c == '"') {
        ++c;
      }
    } else {
      while (*c && *c != ',' && *c != '\n') {
        if (k + 1 < 128) {
          f[n][k++] = *c;
        }
        ++c;
      }
    }
    f[n][k] = '\0';
    if (n < 7) {
      ++n;
    }
    if (*c == ',') {
      ++c;
      continue;
    }
    if (*c == '\n') {
      ++c;
    }
    break;
  }
  *p = c;
  return n;
}

static char *render(void (*fill)(FILE *), size_t *len) {
  char *buf = NULL;
  FILE *fp = open_memstream(&buf, len);
  if (fp == NULL) {
    return NULL;
  }
  fill(fp);
  fclose(fp);
  return buf;
}

static wr_status st_bad, st_name;

static void row_plain(FILE *fp) {
  wr_csv_field(fp, 0, "A1.1");
  wr_csv_field(fp, 1, "multi-hertz");
  wr_csv_number(fp, 1, 0.5, 9);
  wr_csv_number(fp, 1, NAN, 9);
  wr_csv_number(fp, 1, 1.0 / 3.0, 9);
  fputc('\n', fp);
}

static void row_injection(FILE *fp) {
  st_name = wr_csv_field(fp, 0, "B, soft \"x\"\nC,linear");
  wr_csv_number(fp, 1, 234.956, 9);
  st_bad = wr_csv_field(fp, 1, "esc\x1b[31m");
  wr_csv_field(fp, 1, "tab\tok");
  fputc('\n', fp);
  wr_csv_field(fp, 0, "next");
  fputc('\n', fp);
}

int main(void) {
  size_t len = 0;
  char *s = render(row_plain, &len);
  CHECK("plain fields as they are, NaN empty, 9 digits: \"A1.1,multi-hertz,0.5,,0.333333333\\n\"",
        s && strcmp(s, "A1.1,multi-hertz,0.5,,0.333333333\n") == 0);
  free(s);

  s = render(row_injection, &len);
  const char *want = "\"B, soft \"\"x\"\"\nC,linear\",234.956,,tab\tok\nnext\n";
  CHECK("comma, quotes and LF quoted with the quotes doubled (RFC 4180 rules 6, 7)",
        s && strcmp(s, want) == 0);
  CHECK_STATUS("  the name is accepted", st_name, WR_OK);
  CHECK_STATUS("  a field with ESC is refused (written empty)", st_bad, WR_EINVAL);
  if (s) {
    char f[8][128];
    const char *p = s;
    int n = parse_record(&p, f);
    CHECK("read back by an RFC 4180 parser: 4 fields in the first record", n == 4);
    CHECK("  field 1 is the whole name, field 2 the number",
          strcmp(f[0], "B, soft \"x\"\nC,linear") == 0 && strcmp(f[1], "234.956") == 0);
    n = parse_record(&p, f);
    CHECK("  and the second record is \"next\" alone (no injected row)",
          n == 1 && strcmp(f[0], "next") == 0);
  }
  free(s);

  CHECK("needs quotes: , \" CR LF yes; plain text no",
        wr_csv_needs_quotes("a,b") && wr_csv_needs_quotes("a\"b") && wr_csv_needs_quotes("a\rb") &&
            wr_csv_needs_quotes("a\nb") && !wr_csv_needs_quotes("left") &&
            !wr_csv_needs_quotes(NULL));
  CHECK_STATUS("check_text(NULL) = WR_EINVAL", wr_csv_check_text(NULL), WR_EINVAL);
  CHECK_STATUS("check_text(DEL) = WR_EINVAL", wr_csv_check_text("a\x7f"), WR_EINVAL);
  CHECK_STATUS("check_text(UTF-8 \"Kalker–Piotrowski\") = WR_OK",
               wr_csv_check_text("Kalker\xe2\x80\x93P"), WR_OK);
  return wr_test_done();
}
