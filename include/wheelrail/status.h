/* wheelrail/status.h -- status codes and error reports of the whole library.
 *
 * Every library routine returns a wr_status.  WR_OK (0) is success.  Negative
 * codes are errors: the outputs are left NaN (or untouched where documented) and
 * nothing was allocated.  Positive codes are "keep going" signals: the call did
 * what it could and the result is valid but the caller should know (no contact
 * found, wheel lift, contact at the end of a profile).  The library never prints
 * and never exits; the CLI turns a status into a one-line message.
 *
 * Routines that read files or validate user data also fill a wr_error, which
 * names the file and line and says what is wrong, so that the message can be
 * shown to the user verbatim.  Passing NULL for the wr_error is allowed.
 *
 * GSL: the library checks the return code of every GSL routine that can fail
 * on valid input (spline and smoothing fits, the ODE steppers, eigenvalues,
 * root finders) and turns it into a wr_status; it never switches GSL's
 * process-wide error handler.  GSL's default handler aborts the program on
 * such an error, so an application calls gsl_set_error_handler_off() once at
 * start-up (the wheelrail command, the tests and the benchmarks do). */
#ifndef WHEELRAIL_STATUS_H
#define WHEELRAIL_STATUS_H

#include <stddef.h>

typedef enum wr_status {
  /* signals (>0): the result is valid; something to report */
  WR_NOCONTACT = 1, /* no contact point exists (e.g. wheel lifted off the rail) */
  WR_EDGE = 2,      /* contact found at the end of a profile's data: unreliable */
  WR_OK = 0,
  /* errors (<0) */
  WR_EDOM = -1,      /* argument out of range or not finite */
  WR_EINVAL = -2,    /* invalid argument or option (NULL pointer, unknown name) */
  WR_ENOMEM = -3,    /* allocation failed */
  WR_EIO = -4,       /* a file cannot be opened, read, written or renamed */
  WR_EPARSE = -5,    /* malformed input file (see wr_error for file and line) */
  WR_EPROFILE = -6,  /* invalid profile geometry (too few points, loops, ...) */
  WR_ENOCONV = -7,   /* an iteration did not converge */
  WR_ENOTHERTZ = -8, /* Hertz theory does not apply (non-positive curvatures) */
  WR_ERANGE = -9,    /* result outside the range a table or model covers */
  WR_EUNSUP = -10,   /* unsupported feature, format or option combination */
  WR_EINTR = -11,    /* interrupted by the caller's cancel flag */
  WR_EDERAIL = -12   /* derailment: a wheel climbed its flange onto the rail (dynamics) */
} wr_status;

/* Short English text of a status code; never NULL. */
const char *wr_strerror(wr_status s);

/* Non-zero when s is an error (as opposed to WR_OK or a signal). */
static inline int wr_is_error(wr_status s) {
  return s < 0;
}

/* Where and why: filled by readers and validators.  file may be "" when the
 * data did not come from a file, line is 0 when no line applies.  A file
 * name or message longer than its field is cut and ends in "...". */
typedef struct wr_error {
  wr_status status;
  char file[512];
  long line;
  char msg[512];
} wr_error;

/* Clear an error report (NULL is a no-op). */
void wr_error_clear(wr_error *err);

/* Format "file:line: msg" (or "msg" when no file is known) into buf. */
void wr_error_format(const wr_error *err, char *buf, size_t n);

#endif
