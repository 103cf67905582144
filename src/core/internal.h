/* core/internal.h -- helpers shared by the library's modules (not public). */
#ifndef WR_CORE_INTERNAL_H
#define WR_CORE_INTERNAL_H

#include <stdio.h>

#include "wheelrail/status.h"

#define WR_PI 3.14159265358979323846

/* Fill err (may be NULL) and return s. */
wr_status wr_error_set(wr_error *err, wr_status s, const char *file, long line,
                       const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

/* A line reader that counts lines and strips the newline and a trailing '\r'.
 * Returns the line (owned by the reader) or NULL at end of file. */
typedef struct wr_linereader {
  FILE *fp;
  char *buf;
  size_t cap;
  long lineno;
} wr_linereader;
void wr_linereader_init(wr_linereader *lr, FILE *fp);
char *wr_linereader_next(wr_linereader *lr);
void wr_linereader_free(wr_linereader *lr);

/* Parse a finite double at *p, skipping leading blanks; advances *p.  Returns 0
 * on success, -1 when there is no number, -2 when it is not finite. */
int wr_parse_double(const char **p, double *out);

/* Skip spaces and tabs. */
const char *wr_skip_blanks(const char *p);

#endif
