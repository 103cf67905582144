/* csv.c -- CSV fields per RFC 4180 (wheelrail/csv.h): quoting of text fields,
 * refusal of control bytes, numbers with empty fields for non-finite values. */
#include "wheelrail/csv.h"

#include <math.h>
#include <string.h>

/* Significant digits of a double that round-trip (DBL_DECIMAL_DIG). */
#define WR_CSV_MAX_DIGITS 17

static int is_bad_control(unsigned char c) {
  return (c < 0x20 && c != '\t' && c != '\r' && c != '\n') || c == 0x7f;
}

wr_status wr_csv_check_text(const char *s) {
  if (s == NULL) {
    return WR_EINVAL;
  }
  for (const unsigned char *c = (const unsigned char *)s; *c; ++c) {
    if (is_bad_control(*c)) {
      return WR_EINVAL;
    }
  }
  return WR_OK;
}

int wr_csv_needs_quotes(const char *s) {
  return s != NULL && strpbrk(s, ",\"\r\n") != NULL;
}

wr_status wr_csv_field(FILE *fp, int sep, const char *s) {
  if (sep) {
    fputc(',', fp);
  }
  wr_status st = wr_csv_check_text(s);
  if (st != WR_OK) {
    return st;
  }
  if (!wr_csv_needs_quotes(s)) {
    fputs(s, fp);
  } else {
    fputc('"', fp);
    for (const char *c = s; *c; ++c) {
      if (*c == '"') {
        fputc('"', fp);
      }
      fputc(*c, fp);
    }
    fputc('"', fp);
  }
  return ferror(fp) ? WR_EIO : WR_OK;
}

void wr_csv_number(FILE *fp, int sep, double v, int digits) {
  if (sep) {
    fputc(',', fp);
  }
  if (isfinite(v)) {
    int d = digits < 1 ? 1 : digits > WR_CSV_MAX_DIGITS ? WR_CSV_MAX_DIGITS : digits;
    fprintf(fp, "%.*g", d, v);
  }
}
