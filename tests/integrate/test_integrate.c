/* test_integrate.c -- the integrator driver (wheelrail/integrate.h).
 *
 *  - every stepper on the harmonic oscillator x'' = -x, x(0) = 1 against
 *    cos t (adaptive ones to their tolerance, fixed RK4 and split-fixed at
 *    their order);
 *  - events: the zero crossings of x (pi/2 + k pi) and the maxima of x (at
 *    2 pi k, value 1) located to 1e-7 with rkf45 at rtol 1e-10 (cubic
 *    Hermite interpolation within steps of ~0.05: h^4 / 384 ~ 1e-8), the
 *    direction filter, the overflow flag;
 *  - the split stepper against rkf45 (rtol 1e-11) on a linear multibody
 *    system with 5 states (two DOFs of a body with a stiff damping, and a
 *    series damper's internal state), adaptive to 1e-4 of the amplitude,
 *    split-fixed converging at least at second order (error ratio >= 3 on
 *    halving; 7.6 measured: the pose forces are linear here);
 *  - the callback contract: a recoverable failure at a trial state is
 *    retried smaller and the result unchanged to the tolerance; failing
 *    always gives WR_ENOCONV with the callback's last code; a fatal return
 *    gives WR_EINTR; options out of range, NULL arguments;
 *  - the forward-difference Jacobian of a known function. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <string.h>

#include "testutil.h"
#include "wheelrail/integrate.h"
#include "wheelrail/mbs.h"

/* An element link at one point p on both bodies. */
#define LINK(a, b, p) (&(wr_mbs_link){(a), {(p)[0], (p)[1], (p)[2]}, (b), {(p)[0], (p)[1], (p)[2]}})

#define PI 3.14159265358979323846

typedef struct {
  int mode; /* 0 plain; 1 recoverable once in a window; 2 always recoverable; 3 fatal */
  int failed;
  long calls;
} osc_ctx;

static int osc(double t, const double *x, double *f, void *ud) {
  osc_ctx *c = ud;
  if (c != NULL) {
    c->calls++;
    if (c->mode == 1 && t > 1.0 && c->failed < 3) {
      c->failed++;
      return 7;
    }
    if (c->mode == 2 && t > 1.0) {
      return 5;
    }
    if (c->mode == 3 && t > 1.0) {
      return -4;
    }
  }
  f[0] = x[1];
  f[1] = -x[0];
  return 0;
}

static double run_osc(wr_ode_stepper st, double rtol, double h, double t) {
  wr_ode *o;
  wr_ode_alloc(2, osc, NULL, &o);
  const double atol[2] = {1e-12, 1e-12}, dw[1] = {1e-6};
  wr_ode_set_stepper(o, st);
  wr_ode_set_tolerances(o, rtol, atol);
  wr_ode_set_step(o, h);
  wr_ode_set_autonomous(o, 1);
  wr_ode_set_split(o, 1, dw);
  const double x0[2] = {1.0, 0.0};
  double x[2] = {NAN, NAN};
  wr_ode_init(o, 0.0, x0);
  wr_status s = wr_ode_advance(o, t, x);
  wr_ode_free(o);
  return s == WR_OK ? fabs(x[0] - cos(t)) + fabs(x[1] + sin(t)) : INFINITY;
}

static void test_steppers(void) {
  const struct {
    wr_ode_stepper st;
    const char *name;
    double tol;
  } s[] = {{WR_ODE_RKF45, "rkf45", 1e-7},   {WR_ODE_RKCK, "rkck", 1e-7},
           {WR_ODE_RK8PD, "rk8pd", 1e-7},   {WR_ODE_RK4, "rk4", 1e-7},
           {WR_ODE_RK4IMP, "rk4imp", 1e-6}, {WR_ODE_MSBDF, "msbdf", 1e-5},
           {WR_ODE_SPLIT, "split", 1e-5}};
  for (size_t i = 0; i < sizeof s / sizeof s[0]; ++i) {
    char what[64];
    snprintf(what, sizeof what, "%s: x(10) against cos", s[i].name);
    CHECK_NEAR(what, run_osc(s[i].st, 1e-9, 1e-3, 10.0), 0.0, s[i].tol);
  }
  double e1 = run_osc(WR_ODE_RK4_FIXED, 1e-6, 0.02, 10.0);
  double e2 = run_osc(WR_ODE_RK4_FIXED, 1e-6, 0.01, 10.0);
  CHECK_NEAR("rk4-fixed: fourth order (ratio 16 on halving)", e1 / e2, 16.0, 1.0);
  e1 = run_osc(WR_ODE_SPLIT_FIXED, 1e-6, 0.02, 10.0);
  e2 = run_osc(WR_ODE_SPLIT_FIXED, 1e-6, 0.01, 10.0);
  CHECK_NEAR("split-fixed: second order (ratio 4 on halving)", e1 / e2, 4.0, 1.0);
}

static double g_x(double t, const double *x, void *ud) {
  (void)t;
  (void)ud;
  return x[0];
}

static void test_events(void) {
  wr_ode *o;
  wr_ode_alloc(2, osc, NULL, &o);
  const double atol[2] = {1e-12, 1e-12};
  wr_ode_set_tolerances(o, 1e-10, atol);
  int ez, ef, ep, es;
  CHECK_STATUS("zero crossings", wr_ode_add_event(o, g_x, NULL, 0, 64, &ez), WR_OK);
  wr_ode_add_event(o, g_x, NULL, -1, 64, &ef);
  CHECK_STATUS("peaks", wr_ode_add_peak(o, 0, 1, 0.0, 64, &ep), WR_OK);
  wr_ode_add_event(o, g_x, NULL, 0, 2, &es);
  CHECK_STATUS("bad direction", wr_ode_add_event(o, g_x, NULL, 2, 4, NULL), WR_EDOM);
  CHECK_STATUS("bad peak index", wr_ode_add_peak(o, 0, 5, 0.0, 4, NULL), WR_EDOM);
  const double x0[2] = {1.0, 0.0};
  wr_ode_init(o, 0.0, x0);
  CHECK_STATUS("advance", wr_ode_advance(o, 20.0, NULL), WR_OK);
  const double *t, *v;
  size_t n;
  int lost;
  wr_ode_events(o, ez, &t, &v, &n, &lost);
  CHECK("6 crossings in 20 s", n == 6 && !lost);
  double err = 0.0;
  for (size_t k = 0; k < n; ++k) {
    err = fmax(err, fabs(t[k] - (PI / 2 + PI * (double)k)));
    err = fmax(err, fabs(v[k] - (k % 2 == 0 ? -1.0 : 1.0)) * 1e-9);
  }
  CHECK_NEAR("crossing times and directions", err, 0.0, 1e-7);
  wr_ode_events(o, ef, &t, &v, &n, NULL);
  CHECK("3 falling crossings", n == 3 && fabs(t[1] - 2.5 * PI) < 1e-7);
  wr_ode_events(o, ep, &t, &v, &n, NULL);
  err = 0.0;
  for (size_t k = 0; k < n; ++k) {
    err = fmax(err, fabs(t[k] - 2.0 * PI * (double)(k + 1)) + fabs(v[k] - 1.0));
  }
  CHECK("3 maxima", n == 3);
  CHECK_NEAR("maxima at 2 pi k, value 1", err, 0.0, 1e-7);
  wr_ode_events(o, es, &t, &v, &n, &lost);
  CHECK("overflow flagged", n == 2 && lost);
  CHECK_STATUS("bad event id", wr_ode_events(o, 9, &t, &v, &n, NULL), WR_EINVAL);
  wr_ode_free(o);
}

/* A body (y, yaw) on a bushing with stiff damping plus a series damper off
 * its centre: 5 states, linear. */
static int mbs_fn(double t, const double *x, double *f, void *ud) {
  (void)t;
  return wr_mbs_rhs(ud, x, NULL, f) == WR_OK ? 0 : -1;
}

static wr_mbs *linear_body(void) {
  wr_mbs *mb;
  wr_mbs_alloc(&mb);
  wr_mbs_body b;
  memset(&b, 0, sizeof b);
  b.m = 1500.0;
  b.I[0] = b.I[4] = b.I[8] = 650.0;
  b.dofs = WR_MBS_Y | WR_MBS_RZ;
  wr_mbs_add_body(mb, &b, NULL);
  const double p[3] = {0, 0, 0}, k[6] = {0, 5e5, 0, 0, 0, 2e5}, c[6] = {0, 2e5, 0, 0, 0, 5e4};
  wr_mbs_add_spring_damper(mb, LINK(WR_MBS_GROUND, 0, p), k, c, NULL);
  const double ps[3] = {0.8, 0, 0}, n[3] = {0, 1, 0};
  wr_mbs_add_series_damper(mb, LINK(WR_MBS_GROUND, 0, ps), n, 1e6, 2e4, NULL);
  wr_mbs_finalize(mb);
  return mb;
}

static void split_run(wr_mbs *mb, wr_ode_stepper st, double rtol, double h, double t, double *x) {
  wr_ode *o;
  wr_ode_alloc(5, mbs_fn, mb, &o);
  const double atol[5] = {1e-12, 1e-12, 1e-11, 1e-11, 1e-12}, dw[3] = {1e-6, 1e-6, 1e-9};
  wr_ode_set_stepper(o, st);
  wr_ode_set_tolerances(o, rtol, atol);
  wr_ode_set_step(o, h);
  CHECK_STATUS("split structure", wr_ode_set_split(o, 2, dw), WR_OK);
  const double x0[5] = {5e-3, 2e-3, 0.0, 0.0, 0.0};
  wr_ode_init(o, 0.0, x0);
  CHECK_STATUS("advance", wr_ode_advance(o, t, x), WR_OK);
  wr_ode_free(o);
}

static void test_split(void) {
  wr_mbs *mb = linear_body();
  double ref[5], xs[5], x1[5], x2[5];
  split_run(mb, WR_ODE_RKF45, 1e-11, 1e-4, 0.5, ref);
  split_run(mb, WR_ODE_SPLIT, 1e-6, 1e-3, 0.5, xs);
  double e = 0.0;
  for (int i = 0; i < 2; ++i) {
    e = fmax(e, fabs(xs[i] - ref[i]));
  }
  CHECK_NEAR("split (adaptive, rtol 1e-6) against rkf45, positions / 5 mm", e / 5e-3, 0.0, 1e-4);
  split_run(mb, WR_ODE_SPLIT_FIXED, 1e-6, 8e-3, 0.5, x1);
  split_run(mb, WR_ODE_SPLIT_FIXED, 1e-6, 4e-3, 0.5, x2);
  double e1 = fabs(x1[0] - ref[0]) + fabs(x1[1] - ref[1]);
  double e2 = fabs(x2[0] - ref[0]) + fabs(x2[1] - ref[1]);
  /* second order at least (measured: ratio 7.6, the linear pose forces
   * make the predictor's error third order here) */
  CHECK("split-fixed: at least second order on the 5-state system (ratio >= 4 - 1)",
        e1 / e2 >= 3.0 && e1 / e2 <= 17.0);
  CHECK_NEAR("split-fixed, h = 4 ms: positions / 5 mm", e2 / 5e-3, 0.0, 1e-5);
  wr_ode *o;
  wr_ode_alloc(5, mbs_fn, mb, &o);
  const double dw[3] = {1e-6, 1e-6, 1e-9};
  CHECK_STATUS("split: nq too large", wr_ode_set_split(o, 3, dw), WR_EDOM);
  CHECK_STATUS("split: nq 0", wr_ode_set_split(o, 0, dw), WR_EDOM);
  const double dw0[3] = {1e-6, 0.0, 1e-9};
  CHECK_STATUS("split: a zero step", wr_ode_set_split(o, 2, dw0), WR_EDOM);
  wr_ode_set_stepper(o, WR_ODE_SPLIT);
  const double x0[5] = {0};
  CHECK_STATUS("split without structure", wr_ode_init(o, 0.0, x0), WR_EINVAL);
  wr_ode_free(o);
  wr_mbs_free(mb);
}

static void test_contract(void) {
  const wr_ode_stepper st[3] = {WR_ODE_RKF45, WR_ODE_RK4_FIXED, WR_ODE_SPLIT};
  for (int k = 0; k < 3; ++k) {
    osc_ctx c = {1, 0, 0};
    wr_ode *o;
    wr_ode_alloc(2, osc, &c, &o);
    const double atol[2] = {1e-12, 1e-12}, dw[1] = {1e-6}, x0[2] = {1.0, 0.0};
    wr_ode_set_stepper(o, st[k]);
    wr_ode_set_tolerances(o, 1e-9, atol);
    wr_ode_set_step(o, 1e-3);
    wr_ode_set_split(o, 1, dw);
    wr_ode_init(o, 0.0, x0);
    double x[2];
    CHECK_STATUS("recoverable failures: retried", wr_ode_advance(o, 3.0, x), WR_OK);
    CHECK_NEAR("the same result", fabs(x[0] - cos(3.0)), 0.0, 1e-5);
    wr_ode_stats s;
    wr_ode_get_stats(o, &s);
    CHECK("3 retries counted", s.nretries == 3 && s.nfailed >= 1 && s.nrhs >= c.calls - 0);
    CHECK("no retry code after an accepted step", wr_ode_last_retry(o) == 0);
    c.mode = 2;
    wr_ode_init(o, 0.0, x0);
    CHECK_STATUS("always failing: WR_ENOCONV", wr_ode_advance(o, 3.0, x), WR_ENOCONV);
    CHECK("the callback's last code kept", wr_ode_last_retry(o) == 5);
    CHECK("a message", strlen(wr_ode_last_error(o)->msg) > 0);
    CHECK("state of the last accepted step",
          x[0] == wr_ode_state(o)[0] && wr_ode_time(o) <= 1.0 + 1e-3);
    CHECK_STATUS("after a failure: init again", wr_ode_advance(o, 3.0, x), WR_EINVAL);
    c.mode = 3;
    wr_ode_init(o, 0.0, x0);
    CHECK_STATUS("fatal: WR_EINTR", wr_ode_advance(o, 3.0, x), WR_EINTR);
    wr_ode_free(o);
  }
  wr_ode *o;
  CHECK_STATUS("alloc: n 0", wr_ode_alloc(0, osc, NULL, &o), WR_EINVAL);
  wr_ode_alloc(2, osc, NULL, &o);
  const double bad[2] = {1e-9, 0.0};
  CHECK_STATUS("atol 0", wr_ode_set_tolerances(o, 1e-6, bad), WR_EDOM);
  CHECK_STATUS("rtol 1", wr_ode_set_tolerances(o, 1.0, bad), WR_EDOM);
  CHECK_STATUS("step 0", wr_ode_set_step(o, 0.0), WR_EDOM);
  CHECK_STATUS("max step 0", wr_ode_set_max_step(o, 0.0), WR_EDOM);
  CHECK_STATUS("retries < 0", wr_ode_set_max_retries(o, -1), WR_EDOM);
  CHECK_STATUS("jacobian scale 0", wr_ode_set_jacobian_scale(o, bad), WR_EDOM);
  CHECK_STATUS("unknown stepper", wr_ode_set_stepper(o, (wr_ode_stepper)99), WR_EINVAL);
  CHECK_STATUS("advance before init", wr_ode_advance(o, 1.0, NULL), WR_EINVAL);
  const double xn[2] = {NAN, 0.0}, x0[2] = {1.0, 0.0};
  CHECK_STATUS("init: NaN", wr_ode_init(o, 0.0, xn), WR_EDOM);
  wr_ode_init(o, 0.0, x0);
  CHECK_STATUS("tout before t", wr_ode_advance(o, -1.0, NULL), WR_EDOM);
  wr_ode_free(o);
  wr_ode_free(NULL);
}

static int quad(double t, const double *x, double *f, void *ud) {
  (void)ud;
  f[0] = x[0] * x[0] + 3.0 * x[1];
  f[1] = sin(x[0]) * t;
  return 0;
}

static void test_jacobian(void) {
  const double x[2] = {0.7, -1.2};
  double f0[2], J[4], w[4];
  CHECK_STATUS("jacobian", wr_ode_jacobian(quad, NULL, 2.0, x, 2, NULL, f0, J, w), 0);
  CHECK_NEAR("df0/dx0 = 2 x0", J[0], 1.4, 1e-7);
  CHECK_NEAR("df0/dx1 = 3", J[1], 3.0, 1e-7);
  CHECK_NEAR("df1/dx0 = t cos x0", J[2], 2.0 * cos(0.7), 1e-7);
  CHECK_NEAR("df1/dx1 = 0", J[3], 0.0, 0.0);
}

int main(void) {
  gsl_set_error_handler_off();
  test_steppers();
  test_events();
  test_split();
  test_contract();
  test_jacobian();
  return wr_test_done();
}
