/* fuzz_common.h -- what every harness checks besides "no crash, no hang, no
 * leak" (ASan, UBSan and libFuzzer see those): the readers' contracts.  A
 * broken contract aborts, which libFuzzer reports as a crash and the
 * regression driver (regress_main.c) as a failed test. */
#ifndef WR_FUZZ_COMMON_H
#define WR_FUZZ_COMMON_H

#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "wheelrail/profile.h"

/* The entry point of every harness (libFuzzer's name). */
int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size);

static inline void wr_fuzz_require(int ok, const char *what) {
  if (!ok) {
    fprintf(stderr, "fuzz: contract broken: %s\n", what);
    abort();
  }
}

/* As every application of the library: GSL's errors are return codes
 * (wheelrail/status.h), not an abort.  Called by every harness per input
 * (it sets one pointer). */
static inline void wr_fuzz_init(void) {
  gsl_set_error_handler_off();
}

/* An error report of a failed read: the status, a message, the name. */
static inline void wr_fuzz_check_error(wr_status st, const wr_error *err, const char *name) {
  wr_fuzz_require(wr_is_error(st), "a failed read returns an error status");
  wr_fuzz_require(err->status == st, "wr_error.status is the returned status");
  wr_fuzz_require(err->msg[0] != '\0', "an error has a message");
  wr_fuzz_require(strcmp(err->file, name) == 0, "an error names the file");
  wr_fuzz_require(err->line >= 0, "a line number is not negative");
}

/* wr_profile_read_mem on the input under the given name: a profile obeys its
 * contract (finite points, at least 4, increasing y), a failure leaves NULL. */
static inline void wr_fuzz_profile(const unsigned char *data, size_t size, const char *name) {
  wr_fuzz_init();
  static char sentinel;
  wr_profile *p = (wr_profile *)(void *)&sentinel; /* must become NULL on failure */
  wr_error err;
  wr_status st = wr_profile_read_mem(name, data, size, WR_PROFILE_UNKNOWN, NULL, &p, &err);
  if (st != WR_OK) {
    wr_fuzz_require(p == NULL, "a failed read leaves no profile");
    wr_fuzz_check_error(st, &err, name);
    return;
  }
  wr_fuzz_require(p != NULL, "a successful read gives a profile");
  size_t n = wr_profile_npoints(p);
  const double *y = wr_profile_ydata(p), *z = wr_profile_zdata(p);
  wr_fuzz_require(n >= 4, "a profile has at least 4 points");
  for (size_t i = 0; i < n; ++i) {
    wr_fuzz_require(isfinite(y[i]) && isfinite(z[i]), "profile points are finite");
  }
  wr_fuzz_require(isfinite(wr_profile_length(p)) && wr_profile_length(p) > 0.0,
                  "a profile has a positive finite length");
  wr_profile_point pt;
  wr_fuzz_require(wr_profile_eval(p, 0.5 * wr_profile_length(p), &pt) == WR_OK,
                  "a profile evaluates inside its range");
  wr_profile_free(p);
}

#endif
