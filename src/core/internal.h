/* core/internal.h -- helpers shared by the library's modules (not public). */
#ifndef WR_CORE_INTERNAL_H
#define WR_CORE_INTERNAL_H

#include <stdio.h>

#include "wheelrail/status.h"

#define WR_PI 3.14159265358979323846

/* Fill err (may be NULL) and return s. */
wr_status wr_error_set(wr_error *err, wr_status s, const char *file, long line, const char *fmt,
                       ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

/* Longest input line the readers accept [bytes]: far beyond any profile,
 * table or model line, so that an endless line (/dev/zero, a binary file)
 * is refused before it fills the memory. */
#define WR_LINE_MAX ((size_t)1 << 20)

/* Read one line (with its '\n', if any) from fp into *buf (grown, *cap its
 * size), NUL-terminated, its length in *len (it may contain NUL bytes).
 * WR_OK (*len = 0 at the end of the file: a line has at least one byte);
 * WR_ERANGE when the line is longer than max bytes; WR_ENOMEM; WR_EIO on a
 * read error. */
wr_status wr_read_line(FILE *fp, char **buf, size_t *cap, size_t max, size_t *len);

/* A line reader that counts lines and strips the newline and a trailing '\r'.
 * Returns the line (owned by the reader) or NULL at end of file or on an
 * error; status is then WR_OK (end of file) or the error of wr_read_line
 * (lines longer than WR_LINE_MAX, out of memory, read error). */
typedef struct wr_linereader {
  FILE *fp;
  char *buf;
  size_t cap;
  long lineno;
  wr_status status;
} wr_linereader;
void wr_linereader_init(wr_linereader *lr, FILE *fp);
char *wr_linereader_next(wr_linereader *lr);
void wr_linereader_free(wr_linereader *lr);

/* Parse a finite double at *p, skipping leading blanks; advances *p.  Returns 0
 * on success, -1 when there is no number, -2 when it is not finite. */
int wr_parse_double(const char **p, double *out);

/* Bytes of a buffer that holds wr_escape's result for `max` input bytes. */
#define WR_ESCAPED_SIZE(max) (4 * (max) + 4)

/* s for a message: at most max bytes of it, each control byte (< 0x20 but
 * TAB, and 0x7f) written as \xNN so that a bad line cannot move the cursor
 * or recolour the terminal, "..." when s was longer.  Writes into buf (n
 * bytes, WR_ESCAPED_SIZE(max) is enough) and returns it. */
const char *wr_escape(const char *s, size_t max, char *buf, size_t n);

/* Skip spaces and tabs. */
const char *wr_skip_blanks(const char *p);

#endif
