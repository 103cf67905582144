/* status.c -- texts of the status codes and the error report helpers.
 * See wheelrail/status.h for the contract. */
#include "wheelrail/status.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "core/internal.h"

const char *wr_strerror(wr_status s) {
  switch (s) {
    case WR_OK:
      return "success";
    case WR_NOCONTACT:
      return "no contact found (wheel lifted off the rail?)";
    case WR_EDGE:
      return "contact at the end of a profile's data";
    case WR_EDOM:
      return "argument out of range or not finite";
    case WR_EINVAL:
      return "invalid argument";
    case WR_ENOMEM:
      return "out of memory";
    case WR_EIO:
      return "input/output error";
    case WR_EPARSE:
      return "malformed input";
    case WR_EPROFILE:
      return "invalid profile geometry";
    case WR_ENOCONV:
      return "iteration did not converge";
    case WR_ENOTHERTZ:
      return "Hertz theory does not apply";
    case WR_ERANGE:
      return "outside the range covered";
    case WR_EUNSUP:
      return "unsupported";
    case WR_EINTR:
      return "interrupted";
    case WR_EDERAIL:
      return "derailment (a wheel climbed its flange onto the rail)";
  }
  return "unknown status";
}

void wr_error_clear(wr_error *err) {
  if (err == NULL) {
    return;
  }
  err->status = WR_OK;
  err->file[0] = '\0';
  err->line = 0;
  err->msg[0] = '\0';
}

void wr_error_format(const wr_error *err, char *buf, size_t n) {
  if (n == 0) {
    return;
  }
  if (err == NULL) {
    snprintf(buf, n, "unknown error");
    return;
  }
  const char *msg = err->msg[0] ? err->msg : wr_strerror(err->status);
  if (err->file[0] && err->line > 0) {
    snprintf(buf, n, "%s:%ld: %s", err->file, err->line, msg);
  } else if (err->file[0]) {
    snprintf(buf, n, "%s: %s", err->file, msg);
  } else {
    snprintf(buf, n, "%s", msg);
  }
}

/* A text cut to the buffer (snprintf wanted `len` bytes) ends in "..." so
 * that the cut shows: never a silently shortened path or message. */
static void mark_cut(char *buf, size_t size, int len) {
  static const char dots[] = "...";
  if (len >= 0 && (size_t)len >= size && size > sizeof dots) {
    memcpy(buf + size - sizeof dots, dots, sizeof dots);
  }
}

wr_status wr_error_set(wr_error *err, wr_status s, const char *file, long line, const char *fmt,
                       ...) {
  if (err == NULL) {
    return s;
  }
  err->status = s;
  if (file != NULL) {
    mark_cut(err->file, sizeof err->file, snprintf(err->file, sizeof err->file, "%s", file));
  } else {
    err->file[0] = '\0';
  }
  err->line = line;
  va_list ap;
  va_start(ap, fmt);
  mark_cut(err->msg, sizeof err->msg, vsnprintf(err->msg, sizeof err->msg, fmt, ap));
  va_end(ap);
  return s;
}
