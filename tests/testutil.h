/* testutil.h -- a small check framework for the CTest programs.
 *
 * Each check prints what it compares and against what source; a failed check
 * is counted and reported, and wr_test_done() returns the exit code (0 when
 * all checks passed, 77 = skipped when nothing ran because data is missing). */
#ifndef WR_TESTUTIL_H
#define WR_TESTUTIL_H

#include <stdio.h>

#include "wheelrail/exact.h"
#include "wheelrail/geometry.h"
#include "wheelrail/hunting.h"
#include "wheelrail/profile.h"

extern int wr_test_failures;
extern int wr_test_checks;

/* |got - want| <= tol; prints both and the source. */
int wr_check_near(const char *what, double got, double want, double tol, const char *file,
                  int line);
/* |got - want| <= rtol * |want| */
int wr_check_rel(const char *what, double got, double want, double rtol, const char *file,
                 int line);
int wr_check_true(const char *what, int cond, const char *file, int line);
int wr_check_status(const char *what, int got, int want, const char *file, int line);

#define CHECK_NEAR(what, got, want, tol) \
  wr_check_near((what), (got), (want), (tol), __FILE__, __LINE__)
#define CHECK_REL(what, got, want, rtol) \
  wr_check_rel((what), (got), (want), (rtol), __FILE__, __LINE__)
#define CHECK(what, cond) wr_check_true((what), (cond), __FILE__, __LINE__)
#define CHECK_STATUS(what, got, want) \
  wr_check_status((what), (int)(got), (int)(want), __FILE__, __LINE__)

/* Path of a file in ../shared/data/profiles, or NULL (with a message) when
 * the shared data is not present: tests then skip that part. */
const char *wr_test_shared_profile(const char *name);

/* The Manchester benchmark's pair, generated: S1002 wheels, UIC60-MB rails
 * (two checks).  Returns 1 when both were made. */
int wr_test_benchmark_profiles(wr_profile **wheel, wr_profile **rail);

/* A wr_geom of wheel and rail on both sides with the benchmark wheelset and
 * track and max_gap 1 mm (the candidates of the load sharing); NULL (a
 * failed check) when it cannot be made. */
wr_geom *wr_test_benchmark_geom(const wr_profile *wheel, const wr_profile *rail);

/* The exact solution of the linear wheelset, x(t) = expm(A t) x0 with A of
 * wr_hunting_linear_matrix at speed V (GSL's matrix exponential): the
 * reference of the time-domain solvers' tests. */
void wr_test_hunting_linear_exact(const wr_hunting_model *m, double V, const double x0[4], double t,
                                  double x[4]);

/* Entries of directory dir whose name contains ".tmp." (the atomic writer's
 * temporaries, wheelrail/io.h): 0 when none is left; 0 too when dir cannot
 * be opened. */
int wr_test_count_tmp(const char *dir);

/* The whole content of the file at path, NUL-terminated, malloc'd (free it);
 * NULL when it cannot be read. */
char *wr_test_read_file(const char *path);

/* The gap A x^2 + B y^2 [m] (A, B [1/m]) at the element centres of ws into h
 * (nx*ny entries, x fastest). */
void wr_test_hertz_gap(const wr_exact *ws, double A, double B, double *h);

/* A workspace (FFTW_ESTIMATE plans) of nx x ny elements over fac times the
 * bounding box of the Hertz ellipse with semi-axes a (x), b (y) [m], holding
 * the library's exact normal solution of the Hertzian gap for the force N [N]
 * (curvatures from tests/hertz_ref.h, independent of the library).  Failures
 * are failed checks; NULL if there is no workspace. */
wr_exact *wr_test_hertz_ws(const wr_material *m, double a, double b, double N, int nx, int ny,
                           double fac);

/* Zeroed heap storage of cap strips for s (p), set up by wr_strips_init
 * (wr_patch_init): the returned buffer is the caller's, for free(); NULL (a
 * failed check) when out of memory. */
double *wr_test_strips_storage(wr_strips *s, int cap);
double *wr_test_patch_storage(wr_patch *p, int cap);

/* Exit code of the test program. */
int wr_test_done(void);

/* Directory for scratch files of this test (created). */
const char *wr_test_tmpdir(void);

#endif
