/* test_hunting_split.c -- the split steppers (one pose per step) and the
 * profile provider's reuse of the loaded wheelset (wheelrail/hunting.h).
 *
 *  - split and split-fixed against the exact linear solution x(t) = expm(A t)
 *    x0 (gsl_linalg_exponential_ss), linear conical provider, model B at
 *    50 m/s; split-fixed converges at second order (error ratio ~4 per
 *    halving of h);
 *  - stiffness: at 5 m/s the fastest creep relaxation eigenvalue is -2800 1/s,
 *    where rk4-fixed needs h < 2.8 / 2800 = 1 ms; split-fixed at h = 10 ms (h |eig| ~ 20)
 *    stays within 2e-4 of y0 of the exact solution, and is not worse than at
 *    5 ms by more than second order says;
 *  - the limit cycle of model C (flanged provider) at 306 km/h with split at
 *    the default tolerance against rkf45: amplitude within 1 %, flange force
 *    within 3 % (docs/hunting.md: 7.92 mm, 13.4 kN);
 *  - the profile provider at an unchanged pose: the same forces without a new
 *    solve, and at the same pose with other velocities the forces of a fresh
 *    provider (the reuse is exact); the split steppers' calls of a step share
 *    one solve (3 calls at the start, then 4 per accepted step at its end pose,
 *    1 per rejected step);
 *  - FASTSIM's options of the profile provider (set, bad values, defaults);
 *  - the profile provider's spin: Omega = V / r_roll with r_roll the free
 *    rolling radius of the centred wheelset, against wr_rolling_solve on a
 *    loaded wheelset of its own (to 1e-12 m); kin->omega (V / the model's r0)
 *    is not used; at the centre the tread creepage is that of the two-point
 *    contact (< 5e-4), not the -7.3e-3 that V / r0 with model C's r0 gave;
 *  - flange climb and derailment: y_steep is the rigid contact's steepest
 *    angle (against a finer scan written here), the angle falls past it, the
 *    derailment limit is where it has halved; a call beyond it (either side)
 *    is WR_HUNTING_DERAIL, a run started beyond it stops with WR_EDERAIL and says so;
 *    a wheel without a flange has no limit;
 *  - S1002 / UIC60-MB in the time domain: a critical speed
 *    between a decaying motion at 15 m/s and a growing one at 30 m/s (22.98
 *    m/s in the reference run, rkf45 1e-6 on FASTSIM 40 x 40: within 1 %); a
 *    tread limit cycle at 30 m/s; at 60 m/s a limit cycle bounded by the
 *    flange (beyond the flange's steepest point, short of derailment) whose
 *    lateral wheel force is many times the tread cycle's; quasi-statically the
 *    lateral stiffness rises abruptly when the flange gap closes, and the
 *    flanging wheel's lateral force reaches Q tan(delta) of the flange's
 *    steepest point with Q = W/2 (equal wheel loads);
 *  - names, and the callback contract: recoverable failures of the provider
 *    (every 11th call) are retried with a smaller step, same answer. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "testutil.h"
#include "wheelrail/fastsim.h"
#include "wheelrail/hunting.h"
#include "wheelrail/profile.h"
#include "wheelrail/rolling.h"

static double run_to(wr_hunting_sim *s, double V, const double x0[4], double T, double x[4],
                     wr_hunting_stats *ss) {
  wr_hunting_sim_init(s, V, x0);
  wr_status st = wr_hunting_sim_advance(s, T, x);
  wr_hunting_sim_get_stats(s, ss);
  return st;
}

static void test_linear(void) {
  wr_hunting_model m;
  wr_hunting_model_builtin("B", &m);
  const double x0[4] = {1e-3, 0.0, 0.0, 0.0};
  double xe[4], x[4];
  wr_hunting_stats ss;
  wr_hunting_sim *s;
  CHECK_STATUS("create", wr_hunting_sim_create(&m, wr_hunting_contact_linear, NULL, &s), WR_OK);
  CHECK_STATUS("split", wr_hunting_sim_set_stepper(s, WR_HUNTING_SPLIT), WR_OK);
  CHECK_STATUS("tolerances", wr_hunting_sim_set_tolerances(s, 1e-6, 1e-9, 1e-8), WR_OK);
  wr_test_hunting_linear_exact(&m, 50.0, x0, 1.0, xe);
  CHECK_STATUS("split: advance", run_to(s, 50.0, x0, 1.0, x, &ss), WR_OK);
  printf("split (rtol 1e-6) at 50 m/s: error y %.2e of y0, %ld steps, %ld rejected, %ld calls\n",
         (x[0] - xe[0]) / x0[0], ss.nsteps, ss.nfailed, ss.nrhs);
  /* the same bound as the other steppers in test_hunting_sim.c (measured 1.0e-4) */
  CHECK_NEAR("split: y(1 s) = expm(A t) x0 to 2e-4 of y0 (rtol 1e-6)", x[0], xe[0], 2e-7);
  CHECK_NEAR("split: psi(1 s)", x[1], xe[1], 2e-7);
  CHECK("split: 3 calls at the start, 4 per accepted step, 1 per rejected one",
        ss.nrhs == 3 + 4 * ss.nsteps + ss.nfailed);

  CHECK_STATUS("split-fixed", wr_hunting_sim_set_stepper(s, WR_HUNTING_SPLIT_FIXED), WR_OK);
  double e[3];
  const double hs[3] = {0.5e-3, 0.25e-3, 0.125e-3}; /* the asymptotic range */
  for (int i = 0; i < 3; ++i) {
    wr_hunting_sim_set_step(s, hs[i]);
    CHECK_STATUS("split-fixed: advance", run_to(s, 50.0, x0, 1.0, x, &ss), WR_OK);
    e[i] = fabs(x[0] - xe[0]);
  }
  printf("split-fixed at 50 m/s: error y %.2e, %.2e, %.2e of y0 at h = 0.5, 0.25, 0.125 ms\n",
         e[0] / x0[0], e[1] / x0[0], e[2] / x0[0]);
  CHECK_NEAR("split-fixed h = 0.125 ms: y(1 s) to 2e-4 of y0", x[0], xe[0], 2e-7);
  CHECK("split-fixed: second order (error ratio 3 .. 5.5 per halving)",
        e[0] / e[1] > 3.0 && e[0] / e[1] < 5.5 && e[1] / e[2] > 3.0 && e[1] / e[2] < 5.5);

  /* stiff: 5 m/s */
  wr_hunting_modes md;
  wr_hunting_linear_modes(&m, 5.0, &md);
  double eigmin = 0.0;
  for (int i = 0; i < 4; ++i) {
    eigmin = fmin(eigmin, md.eig_re[i]);
  }
  wr_test_hunting_linear_exact(&m, 5.0, x0, 1.0, xe);
  wr_hunting_sim_set_step(s, 10e-3);
  CHECK_STATUS("split-fixed, 5 m/s, h = 10 ms: advance", run_to(s, 5.0, x0, 1.0, x, &ss), WR_OK);
  double e10 = fabs(x[0] - xe[0]);
  wr_hunting_sim_set_step(s, 5e-3);
  run_to(s, 5.0, x0, 1.0, x, &ss);
  double e5 = fabs(x[0] - xe[0]);
  printf(
      "split-fixed at 5 m/s (fastest eigenvalue %.0f 1/s): error y %.2e / %.2e of y0 at "
      "h = 10 / 5 ms\n",
      eigmin, e10 / x0[0], e5 / x0[0]);
  CHECK("5 m/s is stiff for explicit steps: h |eig| > 10 at 10 ms", -eigmin * 10e-3 > 10.0);
  CHECK("split-fixed, stiff, h = 10 ms: y(1 s) to 2e-4 of y0", e10 < 2e-4 * x0[0]);
  CHECK("split-fixed, stiff: no worse than second order between 5 and 10 ms", e10 < 5.5 * e5);
  wr_hunting_sim_free(s);

  wr_hunting_stepper k;
  CHECK_STATUS("parse split", wr_hunting_stepper_parse("split", &k), WR_OK);
  CHECK("split parsed", k == WR_HUNTING_SPLIT);
  CHECK_STATUS("parse split-fixed", wr_hunting_stepper_parse("split-fixed", &k), WR_OK);
  CHECK("split-fixed parsed", k == WR_HUNTING_SPLIT_FIXED);
  CHECK("name", strcmp(wr_hunting_stepper_name(WR_HUNTING_SPLIT_FIXED), "split-fixed") == 0);
}

/* every `every`-th call fails (recoverable) */
typedef struct fault {
  long calls, every;
} fault;

static wr_hunting_rc faulty(const wr_hunting_model *m, const wr_hunting_kin *k,
                            wr_hunting_forces *f, void *ud) {
  fault *q = ud;
  if (++q->calls % q->every == 0) {
    return WR_HUNTING_RETRY;
  }
  return wr_hunting_contact_linear(m, k, f, NULL);
}

static void test_faults(void) {
  wr_hunting_model m;
  wr_hunting_model_builtin("B", &m);
  const double x0[4] = {1e-3, 0.0, 0.0, 0.0};
  double xe[4], x[4];
  wr_test_hunting_linear_exact(&m, 50.0, x0, 1.0, xe);
  for (int k = 0; k < 2; ++k) {
    /* every 11th call: a step takes 4 calls, so that with period 7 more than
     * half of the retries would fail again and the step would shrink without
     * end (a real provider's failures depend on the state, not on the count;
     * test_hunting_sim.c does the same for rk4-fixed) */
    fault q = {0, 11};
    wr_hunting_sim *s;
    wr_hunting_sim_create(&m, faulty, &q, &s);
    wr_hunting_sim_set_stepper(s, k == 0 ? WR_HUNTING_SPLIT : WR_HUNTING_SPLIT_FIXED);
    wr_hunting_sim_set_tolerances(s, 1e-6, 1e-9, 1e-8);
    wr_hunting_sim_set_step(s, 0.25e-3);
    wr_hunting_stats ss;
    CHECK_STATUS("recoverable failures: advance succeeds", run_to(s, 50.0, x0, 1.0, x, &ss), WR_OK);
    printf("%s with every 11th call failing: %ld retries, %ld rejected steps\n",
           wr_hunting_stepper_name(k == 0 ? WR_HUNTING_SPLIT : WR_HUNTING_SPLIT_FIXED), ss.nretries,
           ss.nfailed);
    CHECK("recoverable failures were retried", ss.nretries > 10);
    CHECK_NEAR("recoverable failures: y(1 s) still to 2e-4 of y0", x[0], xe[0], 2e-7);
    wr_hunting_sim_free(s);
  }
}

static void test_limit_cycle(void) {
  wr_hunting_model m;
  wr_hunting_model_builtin("C", &m);
  wr_hunting_cycle c[2];
  for (int k = 0; k < 2; ++k) {
    wr_hunting_sim *s;
    wr_hunting_sim_create(&m, wr_hunting_contact_flange, NULL, &s);
    wr_hunting_sim_set_stepper(s, k == 0 ? WR_HUNTING_RKF45 : WR_HUNTING_SPLIT);
    double x0[4] = {8e-3, 0.0, 0.0, 0.0};
    CHECK_STATUS("limit cycle", wr_hunting_limit_cycle(s, 85.0, x0, 15.0, 2.0, 1e-3, &c[k]), WR_OK);
    wr_hunting_stats ss;
    wr_hunting_sim_get_stats(s, &ss);
    printf(
        "C at 306 km/h, %s: |y| %.4f mm, %.4f Hz, flange %.3f kN (%ld calls, measuring "
        "window)\n",
        wr_hunting_stepper_name(k == 0 ? WR_HUNTING_RKF45 : WR_HUNTING_SPLIT), c[k].y_amp * 1e3,
        c[k].freq, c[k].fyflange_max * 1e-3, ss.nrhs);
    wr_hunting_sim_free(s);
  }
  CHECK_REL("split: limit-cycle amplitude as rkf45 (1 %)", c[1].y_amp, c[0].y_amp, 0.01);
  CHECK_REL("split: frequency as rkf45 (1 %)", c[1].freq, c[0].freq, 0.01);
  CHECK_REL("split: flange force as rkf45 (3 %)", c[1].fyflange_max, c[0].fyflange_max, 0.03);
}

static void test_profile_reuse(void) {
  wr_error err;
  wr_profile *wp = NULL, *rp = NULL;
  CHECK_STATUS("S1002", wr_profile_generate("S1002", NULL, &wp, &err), WR_OK);
  CHECK_STATUS("UIC60-MB", wr_profile_generate("UIC60-MB", NULL, &rp, &err), WR_OK);
  wr_hunting_model m;
  wr_hunting_model_builtin("C", &m);
  wr_hunting_profile_contact *pc = NULL, *fresh = NULL;
  CHECK_STATUS("provider",
               wr_hunting_profile_contact_alloc(wp, rp, NULL, NULL, WR_NORMAL_MULTI_HERTZ,
                                                WR_CREEP_FASTSIM, m.W, m.E, m.nu, m.mu, &pc, &err),
               WR_OK);
  wr_hunting_kin k = {0.0, 20.0, 20.0 / m.r0, 3e-3, 1e-3, 0.02, -0.05, 1};
  wr_hunting_forces f1, f2, f3, f4;
  CHECK("first call", wr_hunting_contact_profile(&m, &k, &f1, pc) == 0);
  long n1 = wr_hunting_profile_contact_solves(pc);
  CHECK("second call at the same state", wr_hunting_contact_profile(&m, &k, &f2, pc) == 0);
  CHECK("same pose: no new solve", wr_hunting_profile_contact_solves(pc) == n1);
  CHECK("same state: identical forces",
        f1.fy == f2.fy && f1.mz == f2.mz && f1.wheel[1].fn == f2.wheel[1].fn);
  k.yd = -0.01;
  k.psid = 0.08;
  CHECK("other velocities", wr_hunting_contact_profile(&m, &k, &f3, pc) == 0);
  CHECK("same pose, other velocities: no new solve", wr_hunting_profile_contact_solves(pc) == n1);
  CHECK_STATUS(
      "fresh provider",
      wr_hunting_profile_contact_alloc(wp, rp, NULL, NULL, WR_NORMAL_MULTI_HERTZ, WR_CREEP_FASTSIM,
                                       m.W, m.E, m.nu, m.mu, &fresh, &err),
      WR_OK);
  CHECK("fresh provider call", wr_hunting_contact_profile(&m, &k, &f4, fresh) == 0);
  /* a fresh solve starts elsewhere and stops at the load tolerance 1e-8 W */
  CHECK_NEAR("reused pose: fy as a fresh solve (1e-2 N)", f3.fy, f4.fy, 1e-2);
  CHECK_NEAR("reused pose: mz as a fresh solve (1e-2 N m)", f3.mz, f4.mz, 1e-2);
  CHECK("the velocities matter", fabs(f3.fy - f1.fy) > 100.0);
  k.y += 1e-9;
  wr_hunting_contact_profile(&m, &k, &f3, pc);
  CHECK("a new pose: a new solve", wr_hunting_profile_contact_solves(pc) == n1 + 1);

  /* FASTSIM's options: the library's 20 x 20 original grid against the
   * provider's default 12 x 12 midpoint one at the same pose -- within the
   * discretisation error (a few % of the creep force, docs/hunting.md), no
   * new solve */
  wr_fastsim_opts fo;
  wr_fastsim_opts_init(&fo);
  fo.nx = 0;
  CHECK_STATUS("set_fastsim: nx = 0", wr_hunting_profile_contact_set_fastsim(pc, &fo), WR_EDOM);
  CHECK_STATUS("set_fastsim: NULL handle", wr_hunting_profile_contact_set_fastsim(NULL, &fo),
               WR_EINVAL);
  fo.nx = fo.ny = 20;
  fo.scheme = WR_FASTSIM_ORIGINAL;
  CHECK_STATUS("set_fastsim: 20 x 20 original", wr_hunting_profile_contact_set_fastsim(pc, &fo),
               WR_OK);
  long n2 = wr_hunting_profile_contact_solves(pc);
  wr_hunting_forces f5;
  wr_hunting_contact_profile(&m, &k, &f5, pc);
  CHECK("set_fastsim: same pose, no new solve", wr_hunting_profile_contact_solves(pc) == n2);
  printf("fy: 12 x 12 midpoint (default) %.1f N, 20 x 20 original %.1f N\n", f3.fy, f5.fy);
  CHECK("set_fastsim: the grid is used", f5.fy != f3.fy);
  CHECK_REL("set_fastsim: fy within 10 % of the default grid's", f5.fy, f3.fy, 0.1);
  CHECK_STATUS("set_fastsim: back to the defaults",
               wr_hunting_profile_contact_set_fastsim(pc, NULL), WR_OK);
  wr_hunting_contact_profile(&m, &k, &f5, pc);
  CHECK("set_fastsim(NULL): the default grid again", f5.fy == f3.fy);

  /* split: three calls per step, one pose */
  wr_hunting_sim *s;
  wr_hunting_sim_create(&m, wr_hunting_contact_profile, pc, &s);
  wr_hunting_sim_set_stepper(s, WR_HUNTING_SPLIT_FIXED);
  wr_hunting_sim_set_step(s, 2e-3);
  long n0 = wr_hunting_profile_contact_solves(pc);
  const double x0[4] = {1e-3, 0.0, 0.0, 0.0};
  double x[4];
  wr_hunting_stats ss;
  CHECK_STATUS("split-fixed with the profile provider", run_to(s, 15.0, x0, 0.1, x, &ss), WR_OK);
  long ns = wr_hunting_profile_contact_solves(pc) - n0;
  printf("profile provider, split-fixed 2 ms, 0.1 s: %ld steps, %ld calls, %ld solves\n", ss.nsteps,
         ss.nrhs, ns);
  CHECK("split-fixed: 50 steps", ss.nsteps == 50);
  CHECK("split-fixed: 3 + 4 calls per step, one solve per step (and the start)",
        ss.nrhs == 203 && ns == 51);
  wr_hunting_sim_free(s);
  wr_hunting_profile_contact_free(pc);
  wr_hunting_profile_contact_free(fresh);
  wr_profile_free(wp);
  wr_profile_free(rp);
}

/* Generated S1002 / UIC60-MB, model C, and the profile provider on them
 * (multi-Hertz + FASTSIM, its defaults). */
static wr_hunting_profile_contact *profile_provider(wr_hunting_model *m, wr_profile **wp,
                                                    wr_profile **rp) {
  wr_error err;
  *wp = *rp = NULL;
  CHECK_STATUS("S1002", wr_profile_generate("S1002", NULL, wp, &err), WR_OK);
  CHECK_STATUS("UIC60-MB", wr_profile_generate("UIC60-MB", NULL, rp, &err), WR_OK);
  wr_hunting_model_builtin("C", m);
  wr_hunting_profile_contact *pc = NULL;
  CHECK_STATUS(
      "provider",
      wr_hunting_profile_contact_alloc(*wp, *rp, NULL, NULL, WR_NORMAL_MULTI_HERTZ,
                                       WR_CREEP_FASTSIM, m->W, m->E, m->nu, m->mu, &pc, &err),
      WR_OK);
  return pc;
}

static void test_profile_spin(void) {
  wr_error err;
  wr_profile *wp = NULL, *rp = NULL;
  wr_hunting_model m;
  wr_hunting_profile_contact *pc = profile_provider(&m, &wp, &rp);
  double rr = wr_hunting_profile_contact_rolling_radius(pc);
  CHECK("rolling radius of a NULL provider is NaN",
        isnan(wr_hunting_profile_contact_rolling_radius(NULL)));
  /* the reference: the same loaded wheelset (as the provider sets it up:
   * contacts within 1 mm, multi-Hertz, equal wheel loads, tolerance 1e-8 W),
   * free rolling with the provider's FASTSIM grid (12 x 12 midpoint) */
  wr_geom_options go;
  wr_geom_options_default(&go);
  go.max_gap = 1e-3;
  wr_geom *g = NULL;
  CHECK_STATUS("geometry", wr_geom_alloc(wp, wp, rp, rp, NULL, NULL, &go, &g, &err), WR_OK);
  wr_material mat;
  wr_material_init(&mat, m.E, m.nu);
  wr_load_options lo;
  wr_load_options_default(&lo);
  lo.model = WR_NORMAL_MULTI_HERTZ;
  lo.load = m.W;
  lo.tol = 1e-8;
  lo.vertical_only = 1;
  wr_load *L = NULL;
  CHECK_STATUS("load", wr_load_alloc(g, &mat, &lo, &L), WR_OK);
  CHECK_STATUS("centred", wr_load_solve(L, 0.0, 0.0), WR_OK);
  wr_rolling_options ro;
  wr_rolling_options_default(&ro);
  ro.speed = 1.0;
  ro.mu = m.mu;
  wr_creep_opts_init(&ro.creep, WR_CREEP_FASTSIM);
  wr_fastsim_opts fo; /* the provider's default grid */
  wr_fastsim_opts_init(&fo);
  fo.nx = fo.ny = 12;
  fo.scheme = WR_FASTSIM_MIDPOINT;
  ro.creep.fastsim = &fo;
  wr_rolling_result res;
  CHECK_STATUS("free rolling", wr_rolling_solve(L, &mat, &ro, &res), WR_OK);
  printf(
      "profile provider: r_roll %.6f m (free rolling of the centred wheelset; model r0 %.4f, "
      "tape circle 0.46)\n",
      rr, m.r0);
  CHECK_NEAR("r_roll = V / Omega of the centred wheelset's free rolling", rr, 1.0 / res.omega,
             1e-12);
  CHECK("r_roll within 0.1 mm of the tape circle (S1002 / UIC60-MB, centred)",
        fabs(rr - 0.46) < 1e-4);
  /* kin->omega is not used: the same forces at any omega */
  wr_hunting_kin k = {0.0, 30.0, 30.0 / m.r0, 0.0, 0.0, 0.0, 0.0, 1};
  wr_hunting_forces f1, f2;
  CHECK("centred call", wr_hunting_contact_profile(&m, &k, &f1, pc) == 0);
  k.omega = 30.0 / 0.5;
  CHECK("centred call, other omega", wr_hunting_contact_profile(&m, &k, &f2, pc) == 0);
  CHECK("kin->omega is not used",
        f1.fy == f2.fy && f1.mz == f2.mz && f1.wheel[0].fx == f2.wheel[0].fx);
  printf("centred: tread creepage xi %.2e / %.2e, fx %.0f / %.0f N (left / right)\n",
         f1.wheel[0].xi, f1.wheel[1].xi, f1.wheel[0].fx, f1.wheel[1].fx);
  CHECK("centred: tread creepage of the two-point contact only (|xi| < 5e-4)",
        fabs(f1.wheel[0].xi) < 5e-4 && fabs(f1.wheel[1].xi) < 5e-4);
  CHECK_NEAR("centred: mirror symmetry, xi left = right", f1.wheel[0].xi, f1.wheel[1].xi, 1e-9);
  wr_load_free(L);
  wr_geom_free(g);
  wr_hunting_profile_contact_free(pc);
  wr_profile_free(wp);
  wr_profile_free(rp);
}

static double max_angle(wr_geom *g, double y) {
  wr_geom_state gs;
  if (wr_geom_solve(g, y, 0.0, &gs) != WR_OK) {
    return NAN;
  }
  double a = 0.0;
  for (int side = 0; side < 2; ++side) {
    for (int k = 0; k < gs.n[side]; ++k) {
      a = fmax(a, gs.c[side][k].angle);
    }
  }
  return a;
}

static void test_profile_derail(void) {
  wr_error err;
  wr_profile *wp = NULL, *rp = NULL;
  wr_hunting_model m;
  wr_hunting_profile_contact *pc = profile_provider(&m, &wp, &rp);
  double ys = NAN, yd = NAN;
  CHECK_STATUS("flange limits", wr_hunting_profile_contact_flange_limits(pc, &ys, &yd), WR_OK);
  CHECK_STATUS("flange limits of NULL", wr_hunting_profile_contact_flange_limits(NULL, &ys, &yd),
               WR_EINVAL);
  printf("flange climb from |y| = %.2f mm, derailment beyond %.2f mm\n", ys * 1e3, yd * 1e3);
  /* the reference: a scan at 0.02 mm of the rigid contact, written here */
  wr_geom_options go;
  wr_geom_options_default(&go);
  go.max_gap = 1e-3;
  wr_geom *g = NULL;
  CHECK_STATUS("geometry", wr_geom_alloc(wp, wp, rp, rp, NULL, NULL, &go, &g, &err), WR_OK);
  double amax = 0.0, yref = NAN;
  for (int i = 0; i <= 1000; ++i) {
    double a = max_angle(g, i * 2e-5);
    if (a > amax) {
      amax = a;
      yref = i * 2e-5;
    }
  }
  CHECK_NEAR("y_steep at the steepest angle of a 0.02 mm scan (to the 0.1 mm step)", ys, yref,
             1.01e-4);
  CHECK("beyond y_steep the angle falls", max_angle(g, ys + 1e-3) < max_angle(g, ys) &&
                                              max_angle(g, ys + 3e-3) < max_angle(g, ys + 1e-3));
  CHECK("the derailment limit: the angle has halved there, not 0.1 mm before",
        max_angle(g, yd) < 0.5 * amax + 1e-3 && max_angle(g, yd - 1e-4) >= 0.5 * amax - 1e-3);
  CHECK("flange climb of S1002 / UIC60-MB between 6 and 7 mm, derailment between 10 and 20 mm",
        ys > 6e-3 && ys < 7e-3 && yd > 10e-3 && yd < 20e-3);
  wr_hunting_kin k = {0.0, 30.0, 30.0 / m.r0, yd - 1e-4, 0.0, 0.0, 0.0, 0};
  wr_hunting_forces f;
  CHECK("climbing, before the limit: forces",
        wr_hunting_contact_profile(&m, &k, &f, pc) == 0 && isfinite(f.fy) && f.fy < 0.0);
  k.y = yd + 1e-4;
  CHECK("beyond the limit: WR_HUNTING_DERAIL",
        wr_hunting_contact_profile(&m, &k, &f, pc) == WR_HUNTING_DERAIL);
  k.y = -(yd + 1e-4);
  CHECK("beyond the limit, other side: WR_HUNTING_DERAIL",
        wr_hunting_contact_profile(&m, &k, &f, pc) == WR_HUNTING_DERAIL);
  wr_hunting_sim *s = NULL;
  CHECK_STATUS("sim", wr_hunting_sim_create(&m, wr_hunting_contact_profile, pc, &s), WR_OK);
  wr_hunting_sim_set_stepper(s, WR_HUNTING_SPLIT);
  double x0[4] = {yd + 1e-3, 0.0, 0.0, 0.0}, x[4];
  wr_status st = wr_hunting_sim_init(s, 30.0, x0);
  if (st == WR_OK) {
    st = wr_hunting_sim_advance(s, 0.1, x);
  }
  CHECK_STATUS("a run from beyond the limit stops: WR_EDERAIL", st, WR_EDERAIL);
  printf("%s\n", wr_hunting_sim_last_error(s)->msg);
  CHECK("the message says derailment",
        strstr(wr_hunting_sim_last_error(s)->msg, "derailment") != NULL);
  CHECK("wr_strerror(WR_EDERAIL) names it", strstr(wr_strerror(WR_EDERAIL), "derail") != NULL);
  wr_hunting_sim_free(s);
  wr_geom_free(g);
  wr_hunting_profile_contact_free(pc);

  /* a wheel without a flange (S1002's tread alone, y > -20 mm): no flange
   * contact, so no flange climb and no derailment limit */
  size_t n = wr_profile_npoints(wp), nt = 0;
  const double *py = wr_profile_ydata(wp), *pz = wr_profile_zdata(wp);
  double ty[4096], tz[4096];
  for (size_t i = 0; i < n && nt < 4096; ++i) {
    if (py[i] > -20e-3) {
      ty[nt] = py[i];
      tz[nt++] = pz[i];
    }
  }
  wr_profile *tread = NULL;
  CHECK_STATUS("tread-only wheel",
               wr_profile_from_points(WR_PROFILE_WHEEL, ty, tz, nt, NULL, NULL, NULL, &tread, &err),
               WR_OK);
  wr_hunting_profile_contact *pt = NULL;
  CHECK_STATUS("provider on the tread-only wheel",
               wr_hunting_profile_contact_alloc(tread, rp, NULL, NULL, WR_NORMAL_MULTI_HERTZ,
                                                WR_CREEP_FASTSIM, m.W, m.E, m.nu, m.mu, &pt, &err),
               WR_OK);
  CHECK_STATUS("its flange limits", wr_hunting_profile_contact_flange_limits(pt, &ys, &yd), WR_OK);
  printf("tread-only wheel: y_steep %g, y_derail %g\n", ys, yd);
  CHECK("no flange: no flange climb (NaN) and no derailment limit (inf)", isnan(ys) && isinf(yd));
  wr_hunting_kin kt = {0.0, 30.0, 30.0 / m.r0, 15e-3, 0.0, 0.0, 0.0, 0};
  CHECK("no flange: no WR_HUNTING_DERAIL at 15 mm",
        wr_hunting_contact_profile(&m, &kt, &f, pt) != WR_HUNTING_DERAIL);
  wr_hunting_profile_contact_free(pt);
  wr_profile_free(tread);
  wr_profile_free(wp);
  wr_profile_free(rp);
}

static void test_profile_cycle(void) {
  wr_profile *wp = NULL, *rp = NULL;
  wr_hunting_model m;
  wr_hunting_profile_contact *pc = profile_provider(&m, &wp, &rp);
  double ys, yd;
  wr_hunting_profile_contact_flange_limits(pc, &ys, &yd);
  /* quasi-static: the kinematic wheelset (no velocities) pushed towards the
   * right flange; the lateral force of the right wheel at 4.0, 4.4 mm (tread)
   * and 5.9, 6.2 mm (the flange gap closing) */
  const double yq[4] = {4.0e-3, 4.4e-3, 5.9e-3, 6.2e-3};
  double fq[4];
  for (int i = 0; i < 4; ++i) {
    wr_hunting_kin k = {0.0, 30.0, 30.0 / m.r0, yq[i], 0.0, 0.0, 0.0, 1};
    wr_hunting_forces f;
    fq[i] = wr_hunting_contact_profile(&m, &k, &f, pc) == 0 ? f.wheel[WR_RIGHT].fy_total : NAN;
  }
  double k_tread = (fq[0] - fq[1]) / (yq[1] - yq[0]), k_flange = (fq[2] - fq[3]) / (yq[3] - yq[2]);
  printf(
      "quasi-static lateral stiffness of the right wheel: %.1f kN/mm on the tread (4.0-4.4 mm), "
      "%.1f kN/mm as the flange gap closes (5.9-6.2 mm; flange climb from %.2f mm)\n",
      k_tread * 1e-6, k_flange * 1e-6, ys * 1e3);
  CHECK("the flange gap closes: lateral stiffness > 5 x the tread's",
        k_flange > 5.0 * k_tread && k_tread > 0.0);
  {
    wr_hunting_kin k = {0.0, 30.0, 30.0 / m.r0, ys, 0.0, 0.0, 0.0, 1};
    wr_hunting_forces f;
    CHECK("at the steepest point", wr_hunting_contact_profile(&m, &k, &f, pc) == 0);
    double nadal = 0.5 * m.W * tan(1.18); /* the flange's steepest contact angle (rigid scan) */
    printf(
        "at y_steep %.2f mm: lateral force of the right wheel %.1f kN, (W/2) tan(1.18) = %.1f kN\n",
        ys * 1e3, f.wheel[WR_RIGHT].fy_total * 1e-3, nadal * 1e-3);
    CHECK_REL(
        "at the steepest point the flange's lateral force is about (W/2) tan(delta) of the "
        "rigid steepest angle (15 %: under load the contact sits at 1.22 rad, tan 11 % "
        "higher; the creep forces make the rest)",
        -f.wheel[WR_RIGHT].fy_total, nadal, 0.15);
  }

  wr_hunting_sim *s = NULL;
  CHECK_STATUS("sim", wr_hunting_sim_create(&m, wr_hunting_contact_profile, pc, &s), WR_OK);
  wr_hunting_sim_set_stepper(s, WR_HUNTING_SPLIT);
  wr_hunting_decay_opts o;
  wr_hunting_decay_opts_default(&o);
  o.v_tol = 0.05;
  double V[2] = {15.0, 30.0}, delta[2], vc = NAN;
  CHECK_STATUS("critical speed bracketed between 15 and 30 m/s",
               wr_hunting_logdec_critical(s, V, 2, &o, delta, &vc), WR_OK);
  printf(
      "S1002 / UIC60-MB, model C: logdec %.4f at 15 m/s, %.4f at 30 m/s; critical speed %.3f "
      "m/s (%.1f km/h)\n",
      delta[0], delta[1], vc, vc * 3.6);
  CHECK("decays at 15 m/s, grows at 30 m/s", delta[0] > 0.0 && delta[1] < 0.0);
  CHECK_REL("critical speed: the reference run's 22.98 m/s within 1 %", vc, 22.98, 0.01);
  double x3[4] = {3e-3, 0.0, 0.0, 0.0}, x6[4] = {6e-3, 0.0, 0.0, 0.0};
  wr_hunting_cycle c30, c60;
  CHECK_STATUS("tread cycle at 30 m/s", wr_hunting_limit_cycle(s, 30.0, x3, 3.0, 2.0, 1e-3, &c30),
               WR_OK);
  CHECK_STATUS("flange cycle at 60 m/s", wr_hunting_limit_cycle(s, 60.0, x6, 3.0, 2.0, 1e-3, &c60),
               WR_OK);
  printf(
      "limit cycles: 30 m/s |y| %.3f mm, %.3f Hz, max wheel lateral force %.1f kN, flange %d; "
      "60 m/s |y| %.3f mm, %.3f Hz, %.1f kN, flange %d\n",
      c30.y_amp * 1e3, c30.freq, c30.fy_max * 1e-3, c30.flange, c60.y_amp * 1e3, c60.freq,
      c60.fy_max * 1e-3, c60.flange);
  CHECK("30 m/s: a tread cycle short of the flange",
        c30.y_amp > 2e-3 && c30.y_amp < ys - 1e-3 && !c30.flange);
  CHECK("60 m/s: bounded by the flange -- past its steepest point, short of derailment",
        c60.y_amp > ys && c60.y_amp < yd && c60.flange);
  CHECK("60 m/s: the lateral wheel force of flange contact, > 5 x the tread cycle's",
        c60.fy_max > 5 * c30.fy_max);
  CHECK("the frequency rises with speed", c60.freq > c30.freq);
  wr_hunting_sim_free(s);
  wr_hunting_profile_contact_free(pc);
  wr_profile_free(wp);
  wr_profile_free(rp);
}

int main(void) {
  gsl_set_error_handler_off(); /* the application's choice (wheelrail/integrate.h) */
  test_linear();
  test_faults();
  test_limit_cycle();
  test_profile_reuse();
  test_profile_spin();
  test_profile_derail();
  test_profile_cycle();
  return wr_test_done();
}
