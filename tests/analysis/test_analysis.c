/* test_analysis.c -- stability analysis (wheelrail/analysis.h).
 *
 *  - eigenvalues of the companion matrix of (s + 3)(s - 0.5)(s^2 + 2 s + 5)
 *    (roots -3, 0.5, -1 +- 2i) to 1e-12, its eigenvectors (A v = lambda v
 *    to 1e-12), the modes sorted least damped first with their damping
 *    ratios (-1, 1/sqrt(5), 1);
 *  - the central-difference linearisation of a known function to 1e-9;
 *  - the critical speed of A(V) = [0 1; -1 V-2] (growth (V - 2) / 2, the
 *    crossing at V = 2) by scan + Brent to 1e-10, and its ERANGE / ENOCONV
 *    cases;
 *  - the logarithmic decrement of exact exponential peaks (0.3 per peak, to
 *    1e-14), with skipped peaks, and its WR_EDOM cases;
 *  - the critical speed from a decrement: linear 2 - V (interpolation exact),
 *    1 - V^2 / 4 refined by Illinois to 1e-6, a NaN speed skipped in the
 *    bracketing, no sign change (WR_ERANGE), a failing callback's status;
 *  - a limit cycle's amplitude and frequency from its peaks. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <string.h>

#include "testutil.h"
#include "wheelrail/analysis.h"

static void test_eigen(void) {
  const double A[16] = {0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 7.5, -9.5, -8.5, -4.5};
  wr_eigen *e;
  CHECK_STATUS("alloc", wr_eigen_alloc(4, &e), WR_OK);
  double re[4], im[4], vr[16], vi[16];
  CHECK_STATUS("solve", wr_eigen_solve(e, A, re, im, vr, vi), WR_OK);
  wr_mode md[4];
  size_t nm;
  CHECK_STATUS("modes", wr_modes_sort(4, re, im, md, &nm), WR_OK);
  CHECK("3 modes (a pair counts once)", nm == 3);
  CHECK_NEAR("least damped: 0.5", md[0].re, 0.5, 1e-12);
  CHECK_NEAR("  zeta -1 (real, unstable)", md[0].zeta, -1.0, 1e-12);
  CHECK_NEAR("pair: re -1", md[1].re, -1.0, 1e-12);
  CHECK_NEAR("pair: im 2", md[1].im, 2.0, 1e-12);
  CHECK_NEAR("pair: freq 2 / (2 pi)", md[1].freq, 1.0 / 3.14159265358979323846, 1e-12);
  CHECK_NEAR("pair: zeta 1/sqrt(5)", md[1].zeta, 1.0 / sqrt(5.0), 1e-12);
  CHECK_NEAR("most damped: -3", md[2].re, -3.0, 1e-12);
  double res = 0.0;
  for (int k = 0; k < 4; ++k) {
    for (int i = 0; i < 4; ++i) {
      double sr = 0.0, si = 0.0;
      for (int j = 0; j < 4; ++j) {
        sr += A[i * 4 + j] * vr[j * 4 + k];
        si += A[i * 4 + j] * vi[j * 4 + k];
      }
      res = fmax(res, fabs(sr - (re[k] * vr[i * 4 + k] - im[k] * vi[i * 4 + k])));
      res = fmax(res, fabs(si - (re[k] * vi[i * 4 + k] + im[k] * vr[i * 4 + k])));
    }
  }
  CHECK_NEAR("A v = lambda v", res, 0.0, 1e-12);
  CHECK_STATUS("solve NULL", wr_eigen_solve(e, NULL, re, im, NULL, NULL), WR_EINVAL);
  wr_eigen_free(e);
  wr_eigen *e0;
  CHECK_STATUS("alloc n 0", wr_eigen_alloc(0, &e0), WR_EINVAL);
  CHECK("  no workspace", e0 == NULL);
  wr_eigen_free(NULL);
}

static int fn3(double t, const double *x, double *f, void *ud) {
  (void)ud;
  f[0] = x[0] * x[1] + t;
  f[1] = exp(x[1]);
  f[2] = x[2] * x[2] * x[2];
  return 0;
}

static int failing(double t, const double *x, double *f, void *ud) {
  (void)t;
  (void)x;
  (void)f;
  (void)ud;
  return 3;
}

static void test_linearise(void) {
  const double x[3] = {0.5, -0.3, 2.0};
  double J[9], w[9];
  CHECK_STATUS("linearise", wr_linearise(fn3, NULL, 1.0, x, 3, NULL, J, w), 0);
  const double want[9] = {-0.3, 0.5, 0, 0, exp(-0.3), 0, 0, 0, 12.0};
  double err = 0.0;
  for (int i = 0; i < 9; ++i) {
    err = fmax(err, fabs(J[i] - want[i]));
  }
  CHECK_NEAR("central differences against the analytic Jacobian", err, 0.0, 1e-9);
  CHECK_STATUS("a failing function's code", wr_linearise(failing, NULL, 0.0, x, 3, NULL, J, w), 3);
}

static double growth(double V, void *ud) {
  wr_eigen *e = ud;
  const double A[4] = {0, 1, -1, V - 2.0};
  double re[2], im[2];
  if (wr_eigen_solve(e, A, re, im, NULL, NULL) != WR_OK) {
    return NAN;
  }
  return fmax(re[0], re[1]);
}

static double nan_fn(double V, void *ud) {
  (void)ud;
  return V > 1.5 ? NAN : -1.0;
}

static void test_critical(void) {
  wr_eigen *e;
  wr_eigen_alloc(2, &e);
  double vc;
  CHECK_STATUS("critical", wr_critical_speed(growth, e, 0.5, 5.0, 10, 1e-12, &vc), WR_OK);
  CHECK_NEAR("crossing at V = 2", vc, 2.0, 1e-10);
  CHECK_STATUS("unstable at vmin", wr_critical_speed(growth, e, 2.5, 5.0, 10, 1e-12, &vc),
               WR_ERANGE);
  CHECK("  vc NaN", isnan(vc));
  CHECK_STATUS("stable to vmax", wr_critical_speed(growth, e, 0.5, 1.5, 10, 1e-12, &vc), WR_ERANGE);
  CHECK_STATUS("NaN growth", wr_critical_speed(nan_fn, NULL, 0.5, 5.0, 10, 1e-12, &vc), WR_ENOCONV);
  CHECK_STATUS("bad range", wr_critical_speed(growth, e, 5.0, 1.0, 10, 1e-12, &vc), WR_EDOM);
  CHECK_STATUS("no function", wr_critical_speed(NULL, e, 0.5, 5.0, 10, 1e-12, &vc), WR_EINVAL);
  wr_eigen_free(e);
}

static void test_logdec(void) {
  double p[8], d;
  for (int k = 0; k < 8; ++k) {
    p[k] = 2e-3 * exp(-0.3 * k);
  }
  p[0] = 1.0; /* a transient peak, skipped */
  CHECK_STATUS("logdec", wr_logdec(p, 8, 1, &d), WR_OK);
  CHECK_NEAR("delta 0.3", d, 0.3, 1e-14);
  CHECK_STATUS("too few peaks", wr_logdec(p, 2, 1, &d), WR_EDOM);
  CHECK("  NaN", isnan(d));
  p[4] = -1.0;
  CHECK_STATUS("a non-positive peak", wr_logdec(p, 8, 1, &d), WR_EDOM);
}

typedef struct {
  int kind;
  int calls;
} dec_ctx;

static wr_status decay(double V, double *delta, void *ud) {
  dec_ctx *c = ud;
  c->calls++;
  switch (c->kind) {
    case 0:
      *delta = 2.0 - V;
      break;
    case 1:
      *delta = 1.0 - V * V / 4.0;
      break;
    case 2:
      *delta = fabs(V - 2.0) < 0.1 ? NAN : 1.0 - V * V / 4.0;
      break;
    case 3:
      *delta = 1.0;
      break;
    default:
      return V > 2.0 ? WR_EDERAIL : (*delta = 1.0, WR_OK);
  }
  return WR_OK;
}

static void test_logdec_critical(void) {
  const double V[5] = {0.5, 1.0, 1.5, 2.5, 3.0};
  double delta[5], vc;
  dec_ctx c = {0, 0};
  CHECK_STATUS("linear decrement", wr_logdec_critical(decay, &c, V, 5, 0.0, delta, &vc), WR_OK);
  CHECK_NEAR("  interpolation exact", vc, 2.0, 1e-15);
  CHECK("  one call per speed, none more with v_tol 0", c.calls == 5 && delta[3] == -0.5);
  c.kind = 1;
  CHECK_STATUS("nonlinear decrement", wr_logdec_critical(decay, &c, V, 5, 1e-9, delta, &vc), WR_OK);
  CHECK_NEAR("  Illinois to the root", vc, 2.0, 1e-6);
  c.kind = 2;
  const double V2[5] = {0.5, 1.0, 2.0, 2.5, 3.0};
  CHECK_STATUS("a NaN speed skipped", wr_logdec_critical(decay, &c, V2, 5, 0.0, delta, &vc), WR_OK);
  CHECK("  bracketed across it", isnan(delta[2]) && vc > 1.0 && vc < 2.5);
  c.kind = 3;
  CHECK_STATUS("no sign change", wr_logdec_critical(decay, &c, V, 5, 0.0, NULL, &vc), WR_ERANGE);
  CHECK("  vc NaN", isnan(vc));
  c.kind = 4;
  CHECK_STATUS("a failing call's status", wr_logdec_critical(decay, &c, V, 5, 0.0, NULL, &vc),
               WR_EDERAIL);
  const double Vbad[3] = {1.0, 1.0, 2.0};
  CHECK_STATUS("speeds not increasing", wr_logdec_critical(decay, &c, Vbad, 3, 0.0, NULL, &vc),
               WR_EDOM);
}

static void test_cycle(void) {
  const double t[4] = {0.1, 0.3, 0.5, 0.7}, p[4] = {1.0, 3.0, 2.0, 2.5};
  double amp, f;
  CHECK_STATUS("cycle", wr_cycle_from_peaks(t, p, 4, &amp, &f), WR_OK);
  CHECK_NEAR("amplitude", amp, 3.0, 0.0);
  CHECK_NEAR("frequency 3 / 0.6 s", f, 5.0, 1e-12);
  wr_cycle_from_peaks(t, p, 1, &amp, &f);
  CHECK("one peak: no frequency", isnan(f));
  CHECK_STATUS("no arrays", wr_cycle_from_peaks(NULL, NULL, 2, &amp, &f), WR_EINVAL);
}

int main(void) {
  gsl_set_error_handler_off();
  test_eigen();
  test_linearise();
  test_critical();
  test_logdec();
  test_logdec_critical();
  test_cycle();
  return wr_test_done();
}
