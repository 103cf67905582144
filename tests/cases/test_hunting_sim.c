/* test_hunting_sim.c -- the time-domain wheelset solver and the stability
 * post-processing (wheelrail/hunting.h).
 *
 *  - every stepper against the exact linear solution x(t) = expm(A t) x0
 *    (gsl_linalg_exponential_ss), linear conical provider;
 *  - logarithmic decrement of the simulated peaks against the eigenvalue:
 *    delta = -2 pi Re / Im (closed form for a linear mode);
 *  - critical speed by the decrement's zero crossing against the linear
 *    eigenvalue critical speed: within 2 % (the requirement for this comparison;
 *    [MontenegroCalcada2023] sec. 4.3.5), for the linear provider and for the
 *    saturated flanged one at small amplitude, conicity 0.025 (model B / C);
 *  - limit cycles of model C above the critical speed: amplitude just above
 *    the flange play, rising with speed, flange force appearing abruptly;
 *  - the callback contract: recoverable failures (retry, same answer), fatal
 *    failures (code passed up), persistent failures (WR_ENOCONV);
 *  - bad arguments. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "testutil.h"
#include "wheelrail/hunting.h"

static void test_steppers(void) {
  wr_hunting_model m;
  wr_hunting_model_builtin("B", &m);
  const double V = 50.0, x0[4] = {1e-3, 0.0, 0.0, 0.0}, T = 1.0;
  double xe[4];
  wr_test_hunting_linear_exact(&m, V, x0, T, xe);
  wr_hunting_sim *s;
  CHECK_STATUS("create", wr_hunting_sim_create(&m, wr_hunting_contact_linear, NULL, &s), WR_OK);
  CHECK_STATUS("tolerances", wr_hunting_sim_set_tolerances(s, 1e-6, 1e-9, 1e-8), WR_OK);
  for (int k = WR_HUNTING_RKF45; k <= WR_HUNTING_MSBDF; ++k) {
    CHECK_STATUS("set stepper", wr_hunting_sim_set_stepper(s, (wr_hunting_stepper)k), WR_OK);
    if (k == WR_HUNTING_RK4_FIXED) {
      wr_hunting_sim_set_step(s, 2e-3);
    } else {
      wr_hunting_sim_set_step(s, 1e-3);
    }
    double x[4];
    wr_hunting_sim_init(s, V, x0);
    wr_status st = wr_hunting_sim_advance(s, T, x);
    wr_hunting_stats ss;
    wr_hunting_sim_get_stats(s, &ss);
    char what[128];
    /* Global error after ~3 periods at local tolerance 1e-6: the explicit RK
     * pairs stay below 1e-4 of y0; BDF's variable-order error control is looser
     * (1.6e-4 of y0 measured), hence 2e-4 of y0 for all. */
    snprintf(what, sizeof what, "%s: y(1 s) = expm(A t) x0 to 2e-4 of y0 (rtol 1e-6) [%ld rhs]",
             wr_hunting_stepper_name((wr_hunting_stepper)k), ss.nrhs);
    CHECK_STATUS("advance", st, WR_OK);
    CHECK_NEAR(what, x[0], xe[0], 2e-7);
    snprintf(what, sizeof what, "%s: psi(1 s)", wr_hunting_stepper_name((wr_hunting_stepper)k));
    CHECK_NEAR(what, x[1], xe[1], 2e-7);
  }
  wr_hunting_sim_free(s);
}

static void test_logdec_vs_eigen(void) {
  wr_hunting_model m;
  wr_hunting_model_builtin("B", &m);
  wr_hunting_sim *s;
  wr_hunting_sim_create(&m, wr_hunting_contact_linear, NULL, &s);
  wr_hunting_decay_opts o;
  wr_hunting_decay_opts_default(&o);
  const double Vs[3] = {30.0, 50.0, 70.0};
  for (int i = 0; i < 3; ++i) {
    double d;
    CHECK_STATUS("logdec_at", wr_hunting_logdec_at(s, Vs[i], &o, &d), WR_OK);
    wr_hunting_modes md;
    wr_hunting_linear_modes(&m, Vs[i], &md);
    double want = -2.0 * 3.14159265358979323846 * md.re[0] / md.im[0];
    char what[96];
    snprintf(what, sizeof what, "delta at %.0f m/s = -2 pi Re/Im of the hunting mode", Vs[i]);
    CHECK_NEAR(what, d, want, 2e-4);
  }
  /* Peaks: the period between successive peaks is 2 pi / Im. */
  const double *pt, *py;
  size_t np;
  wr_hunting_sim_peaks(s, &pt, &py, &np);
  wr_hunting_modes md;
  wr_hunting_linear_modes(&m, 70.0, &md);
  CHECK("peaks recorded", np >= 8);
  if (np >= 8) {
    CHECK_REL("peak spacing = 2 pi / Im", (pt[7] - pt[3]) / 4.0, 2.0 * 3.14159265358979 / md.im[0],
              1e-4);
  }
  wr_hunting_sim_free(s);
}

/* Model A in the time domain: the decrement is negative at low and high speed. */
static void test_model_A_time_domain(void) {
  wr_hunting_model m;
  wr_hunting_model_builtin("A", &m);
  wr_hunting_sim *s;
  wr_hunting_sim_create(&m, wr_hunting_contact_linear, NULL, &s);
  wr_hunting_decay_opts o;
  wr_hunting_decay_opts_default(&o);
  o.t_end = 12.0;
  const double Vs[2] = {10.0, 40.0};
  for (int i = 0; i < 2; ++i) {
    double d;
    wr_hunting_logdec_at(s, Vs[i], &o, &d);
    wr_hunting_modes md;
    wr_hunting_linear_modes(&m, Vs[i], &md);
    printf("model A at %.0f m/s: log decrement %.5f (eigenvalue: %.5f)\n", Vs[i], d,
           -2.0 * 3.14159265358979323846 * md.re[0] / md.im[0]);
    CHECK("model A: growing oscillation in the time domain (delta < 0)", d < 0.0);
    CHECK_NEAR("model A: delta = -2 pi Re/Im", d,
               -2.0 * 3.14159265358979323846 * md.re[0] / md.im[0], 2e-4);
  }
  wr_hunting_sim_free(s);
}

static void test_critical_agreement(void) {
  const double V[9] = {50, 55, 60, 62, 64, 66, 68, 70, 75};
  wr_hunting_decay_opts o;
  wr_hunting_decay_opts_default(&o);
  struct {
    const char *model;
    wr_hunting_contact_fn fn;
    const char *name;
    double y0;
  } cases[3] = {{"B", wr_hunting_contact_linear, "B, linear conical provider", 1e-3},
                {"B", wr_hunting_contact_flange, "B, saturated creep provider", 1e-3},
                {"C", wr_hunting_contact_flange, "C, flanged provider, 1 mm", 1e-3}};
  for (int c = 0; c < 3; ++c) {
    wr_hunting_model m;
    wr_hunting_model_builtin(cases[c].model, &m);
    double vl;
    wr_hunting_linear_critical(&m, 1.0, 150.0, 150, &vl, NULL);
    wr_hunting_sim *s;
    wr_hunting_sim_create(&m, cases[c].fn, NULL, &s);
    o.y0 = cases[c].y0;
    double d[9], vc;
    CHECK_STATUS("logdec critical", wr_hunting_logdec_critical(s, V, 9, &o, d, &vc), WR_OK);
    printf("%s: log-decrement critical speed %.4f km/h, linear %.4f km/h (%.2e rel)\n",
           cases[c].name, vc * 3.6, vl * 3.6, vc / vl - 1.0);
    char what[128];
    snprintf(what, sizeof what, "%s: logdec vs eigenvalue critical speed within 2 %%",
             cases[c].name);
    CHECK_REL(what, vc, vl, 0.02);
    snprintf(what, sizeof what, "%s: in fact within 0.1 %%", cases[c].name);
    CHECK_REL(what, vc, vl, 1e-3);
    CHECK("decrement positive at 50 m/s, negative at 75 m/s", d[0] > 0.0 && d[8] < 0.0);
    wr_hunting_sim_free(s);
  }
}

static void test_limit_cycles(void) {
  wr_hunting_model m;
  wr_hunting_model_builtin("C", &m);
  wr_hunting_sim *s;
  wr_hunting_sim_create(&m, wr_hunting_contact_flange, NULL, &s);
  const double V[4] = {60.0, 70.0, 85.0, 100.0};
  wr_hunting_cycle c[4];
  for (int i = 0; i < 4; ++i) {
    double x0[4] = {8e-3, 0.0, 0.0, 0.0};
    CHECK_STATUS("limit cycle", wr_hunting_limit_cycle(s, V[i], x0, 15.0, 2.0, 1e-3, &c[i]), WR_OK);
    printf(
        "C at %5.1f km/h: |y| %.3f mm, |psi| %.3f mrad, %.3f Hz, max wheel Y %.2f kN, "
        "flange %.2f kN\n",
        V[i] * 3.6, c[i].y_amp * 1e3, c[i].psi_amp * 1e3, c[i].freq, c[i].fy_max * 1e-3,
        c[i].fyflange_max * 1e-3);
  }
  CHECK("below vc (216 km/h): response decays, no flange contact",
        c[0].y_amp < 1e-3 && !c[0].flange);
  for (int i = 1; i < 4; ++i) {
    CHECK("above vc: limit cycle in flange contact", c[i].flange);
    CHECK("above vc: amplitude just beyond the 7 mm play (< 10 mm)",
          c[i].y_amp > m.flange_gap && c[i].y_amp < 10e-3);
  }
  CHECK("amplitude rises with speed", c[1].y_amp < c[2].y_amp && c[2].y_amp < c[3].y_amp);
  CHECK("flange force rises with speed",
        c[1].fyflange_max < c[2].fyflange_max && c[2].fyflange_max < c[3].fyflange_max);
  CHECK("lateral wheel force jumps when the flange closes (x 10 vs no contact)",
        c[1].fy_max > 10.0 * c[0].fy_max);
  wr_hunting_cycle cb;
  wr_hunting_cycles_write(NULL, "C", c, 0, NULL); /* NULL path: WR_EINVAL, nothing written */
  /* Without the flange the saturated creep alone lets the amplitude grow further. */
  wr_hunting_model mb;
  wr_hunting_model_builtin("B", &mb);
  wr_hunting_sim *sb;
  wr_hunting_sim_create(&mb, wr_hunting_contact_flange, NULL, &sb);
  double x0[4] = {8e-3, 0.0, 0.0, 0.0};
  wr_hunting_limit_cycle(sb, 85.0, x0, 15.0, 2.0, 1e-3, &cb);
  printf(
      "B (no flange) at 306 km/h: |y| %.1f mm after 17 s (the conical tread has no "
      "geometric limit: the amplitude grows without bound)\n",
      cb.y_amp * 1e3);
  CHECK("no flange: amplitude well beyond the flange play", cb.y_amp > 2.0 * c[2].y_amp);
  wr_hunting_sim_free(sb);
  wr_hunting_sim_free(s);
}

/* A provider wrapper for fault injection. */
typedef struct fault {
  int mode; /* 0: every `every`-th call returns 1; 1: fatal after t_fail; 2: always 1 */
  long calls;
  long every;
  double t_fail;
} fault;

static wr_hunting_rc faulty(const wr_hunting_model *m, const wr_hunting_kin *k,
                            wr_hunting_forces *f, void *ud) {
  fault *q = ud;
  q->calls++;
  if (q->mode == 0 && q->calls % q->every == 0) {
    return WR_HUNTING_RETRY;
  }
  if (q->mode == 1 && k->t > q->t_fail) {
    f->status = WR_ENOCONV;
    return WR_HUNTING_FATAL;
  }
  if (q->mode == 2) {
    return WR_HUNTING_RETRY; /* e.g. no contact at any state */
  }
  return wr_hunting_contact_linear(m, k, f, NULL);
}

static void test_callback_contract(void) {
  wr_hunting_model m;
  wr_hunting_model_builtin("B", &m);
  const double x0[4] = {1e-3, 0.0, 0.0, 0.0};
  double xe[4], x[4];
  wr_test_hunting_linear_exact(&m, 50.0, x0, 1.0, xe);
  for (int k = 0; k < 2; ++k) {
    wr_hunting_stepper stp = k == 0 ? WR_HUNTING_RKF45 : WR_HUNTING_RK4_FIXED;
    /* A call-periodic failure: every 7th call for rkf45; every 11th for the fixed
     * RK4, because with period 7 = 4 + 3 every second half-step would fail again
     * and the halving would recurse without end (a real provider's failures
     * depend on the state, not on the call count). */
    fault q = {0, 0, k == 0 ? 7 : 11, 0.0};
    wr_hunting_sim *s;
    wr_hunting_sim_create(&m, faulty, &q, &s);
    wr_hunting_sim_set_tolerances(s, 1e-6, 1e-9, 1e-8);
    wr_hunting_sim_set_stepper(s, stp);
    wr_hunting_sim_set_step(s, 2e-3);
    wr_hunting_sim_init(s, 50.0, x0);
    CHECK_STATUS("recoverable failures: advance succeeds", wr_hunting_sim_advance(s, 1.0, x),
                 WR_OK);
    wr_hunting_stats ss;
    wr_hunting_sim_get_stats(s, &ss);
    printf("%s with every %ldth call failing: %ld retries, %ld rejected steps\n",
           wr_hunting_stepper_name(stp), q.every, ss.nretries, ss.nfailed);
    CHECK("recoverable failures were retried", ss.nretries > 10);
    CHECK_NEAR("recoverable failures: same answer as the exact solution", x[0], xe[0], 1e-7);
    q.mode = 1;
    q.t_fail = 0.5;
    wr_hunting_sim_init(s, 50.0, x0);
    CHECK_STATUS("fatal failure: provider's code returned", wr_hunting_sim_advance(s, 1.0, x),
                 WR_ENOCONV);
    const wr_error *e = wr_hunting_sim_last_error(s);
    CHECK("fatal failure: message says where", strstr(e->msg, "t = ") != NULL);
    CHECK_STATUS("after a failure the solver needs _init", wr_hunting_sim_advance(s, 1.0, x),
                 WR_EINVAL);
    q.mode = 2;
    wr_hunting_sim_init(s, 50.0, x0);
    CHECK_STATUS("persistent recoverable failure: WR_ENOCONV", wr_hunting_sim_advance(s, 1.0, x),
                 WR_ENOCONV);
    wr_hunting_sim_free(s);
  }
}

static void test_run_and_errors(void) {
  wr_hunting_model m;
  wr_hunting_model_builtin("C", &m);
  wr_hunting_sim *s = NULL;
  CHECK_STATUS("create: NULL provider", wr_hunting_sim_create(&m, NULL, NULL, &s), WR_EINVAL);
  CHECK("create failure leaves NULL", s == NULL);
  wr_hunting_model bad = m;
  bad.iz = 0.0;
  CHECK_STATUS("create: bad model",
               wr_hunting_sim_create(&bad, wr_hunting_contact_flange, NULL, &s), WR_EDOM);
  CHECK_STATUS("create", wr_hunting_sim_create(&m, wr_hunting_contact_flange, NULL, &s), WR_OK);
  double x0[4] = {8e-3, 0.0, 0.0, 0.0}, x[4];
  CHECK_STATUS("advance before init", wr_hunting_sim_advance(s, 1.0, x), WR_EINVAL);
  CHECK_STATUS("init V = 0", wr_hunting_sim_init(s, 0.0, x0), WR_EDOM);
  double xn[4] = {NAN, 0, 0, 0};
  CHECK_STATUS("init NaN state", wr_hunting_sim_init(s, 50.0, xn), WR_EDOM);
  CHECK_STATUS("rtol 0", wr_hunting_sim_set_tolerances(s, 0.0, 1e-9, 1e-8), WR_EDOM);
  CHECK_STATUS("step < 0", wr_hunting_sim_set_step(s, -1.0), WR_EDOM);
  CHECK_STATUS("max peaks 1", wr_hunting_sim_set_max_peaks(s, 1), WR_EDOM);
  CHECK_STATUS("bad stepper", wr_hunting_sim_set_stepper(s, (wr_hunting_stepper)99), WR_EINVAL);
  wr_hunting_stepper stp;
  CHECK_STATUS("parse stepper rk8pd", wr_hunting_stepper_parse("rk8pd", &stp), WR_OK);
  CHECK("parse stepper rk8pd value", stp == WR_HUNTING_RK8PD);
  CHECK_STATUS("parse unknown stepper", wr_hunting_stepper_parse("euler", &stp), WR_EINVAL);
  CHECK_STATUS("init", wr_hunting_sim_init(s, 80.0, x0), WR_OK);
  CHECK_STATUS("advance backwards", wr_hunting_sim_advance(s, -1.0, x), WR_EDOM);
  static wr_hunting_sample buf[1001];
  size_t n = 0;
  CHECK_STATUS("run 1 s at 1 ms", wr_hunting_sim_run(s, 1.0, 1e-3, buf, 1001, &n), WR_OK);
  CHECK("run: 1001 samples", n == 1001);
  CHECK_NEAR("run: last sample at t = 1 s", buf[n - 1].t, 1.0, 1e-12);
  CHECK_NEAR("run: first sample is the initial state", buf[0].x[0], 8e-3, 0.0);
  CHECK_NEAR("run: tread normal force W/2", buf[0].f.wheel[1].fn, 0.5 * m.W, 1e-9);
  CHECK("run: 8 mm > 7 mm play: right flange in contact at t = 0",
        buf[0].f.wheel[1].flange == 1 && buf[0].f.wheel[0].flange == 0);
  CHECK_NEAR("run: flange force -k (y - gap)", buf[0].f.wheel[1].fy_flange, -14.6e6 * 1e-3, 1e-6);
  CHECK_STATUS("run: buffer too small", wr_hunting_sim_run(s, 2.0, 1e-3, buf, 10, &n), WR_ERANGE);
  CHECK("run: full buffer written", n == 10);
  CHECK_STATUS("run: dt_out 0", wr_hunting_sim_run(s, 2.0, 0.0, buf, 10, &n), WR_EDOM);
  const char *path = "hunting_series_test.csv";
  char full[1200];
  snprintf(full, sizeof full, "%s/%s", wr_test_tmpdir(), path);
  wr_error err;
  CHECK_STATUS("series write", wr_hunting_series_write(full, buf, n, &err), WR_OK);
  FILE *fp = fopen(full, "r");
  char line[1024] = "";
  if (fp != NULL) {
    if (fgets(line, sizeof line, fp) == NULL) {
      line[0] = '\0';
    }
    fclose(fp);
  }
  CHECK("series header starts t_s,y_mm,psi_mrad", strncmp(line, "t_s,y_mm,psi_mrad,", 18) == 0);
  double d;
  double p[3] = {1.0, 0.5, 0.25};
  CHECK_STATUS("logdec of halving peaks", wr_hunting_logdec(p, 3, 0, &d), WR_OK);
  CHECK_NEAR("logdec of halving peaks = ln 2", d, log(2.0), 1e-14);
  CHECK_STATUS("logdec too few peaks", wr_hunting_logdec(p, 3, 2, &d), WR_EDOM);
  p[1] = -1.0;
  CHECK_STATUS("logdec negative peak", wr_hunting_logdec(p, 3, 0, &d), WR_EDOM);
  wr_hunting_decay_opts o;
  wr_hunting_decay_opts_default(&o);
  o.t_end = -1.0;
  CHECK_STATUS("logdec_at bad opts", wr_hunting_logdec_at(s, 50.0, &o, &d), WR_EDOM);
  wr_hunting_decay_opts_default(&o);
  double Vd[2] = {70.0, 60.0}, vc;
  CHECK_STATUS("logdec_critical decreasing speeds",
               wr_hunting_logdec_critical(s, Vd, 2, &o, NULL, &vc), WR_EDOM);
  double Vn[2] = {30.0, 40.0};
  CHECK_STATUS("logdec_critical without a crossing",
               wr_hunting_logdec_critical(s, Vn, 2, &o, NULL, &vc), WR_ERANGE);
  CHECK("no crossing: vc NaN", isnan(vc));
  wr_hunting_cycle cy;
  CHECK_STATUS("limit cycle bad window", wr_hunting_limit_cycle(s, 80.0, NULL, 1.0, 0.0, 1e-3, &cy),
               WR_EDOM);
  wr_hunting_sim_free(s);
  wr_hunting_sim_free(NULL);
}

int main(void) {
  gsl_set_error_handler_off(); /* the application's choice (wheelrail/integrate.h) */
  test_steppers();
  test_logdec_vs_eigen();
  test_model_A_time_domain();
  test_critical_agreement();
  test_limit_cycles();
  test_callback_contract();
  test_run_and_errors();
  return wr_test_done();
}
