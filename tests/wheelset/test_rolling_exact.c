/* test_rolling_exact.c -- the rolling wheelset with Kalker's exact
 * tangential theory per patch (wr_rolling_solve with WR_CREEP_EXACT on the
 * workspaces of wr_load_exact; rolling.c).  S1002 / UIC60-MB generated,
 * benchmark wheelset, 20 kN, 2 m/s, mu 0.3.
 *
 * Checked:
 *  - free rolling: the reported torque within the exact tolerance
 *    (1e-6 mu W r0), and the torque re-evaluated at the reported Omega (a
 *    fresh load, prescribed Omega) agrees;
 *  - small-creepage limit on Hertz patches (the multi-Hertz pressure sampled
 *    on the exact grid by wr_load_exact, xi or eta = 1e-6): Kalker's linear
 *    theory within 3 % (the discretisation of a 0.2 mm grid on patches of
 *    a few mm);
 *  - saturation: A2.2 at y = 10 mm (large creepages) |F| <= mu N on every
 *    patch, and within 1 % of mu N on the flange;
 *  - consistency with FASTSIM on the same exact patches: within 0.15 mu N
 *    (FASTSIM's approximation), printed;
 *  - mirror symmetry (y, yaw) -> (-y, -yaw): longitudinal force and spin
 *    moment swap, the lateral force swaps with its sign (mirrored frames). */
#include <math.h>
#include <stdio.h>

#include "testutil.h"
#include "wheelrail/exact.h"
#include "wheelrail/load.h"
#include "wheelrail/manchester.h"
#include "wheelrail/rolling.h"

static wr_geom *g;
static wr_material mat;

static wr_load *make(wr_normal_model m) {
  wr_load_options o;
  wr_load_options_default(&o);
  o.model = m;
  wr_load *L = NULL;
  return wr_load_alloc(g, &mat, &o, &L) == WR_OK ? L : NULL;
}

static void opts(wr_rolling_options *ro, wr_creep_model t) {
  wr_rolling_options_default(ro);
  wr_creep_opts_init(&ro->creep, t);
}

int main(void) {
  wr_profile *w = NULL, *r = NULL;
  if (!wr_test_benchmark_profiles(&w, &r)) {
    return wr_test_done();
  }
  g = wr_test_benchmark_geom(w, r);
  wr_material_init(&mat, 2.1e11, 0.28);
  const double W = 20e3, mu = 0.3;

  /* ---- free rolling, saturation, FASTSIM ---- */
  {
    wr_load *L = make(WR_NORMAL_EXACT), *L2 = make(WR_NORMAL_EXACT);
    const int steps[] = {4, 10, 16, 20};
    double wt = 0.0, wt2 = 0.0, wsat = 0.0, wfl = 0.0, wfs = 0.0;
    int nok = 0;
    for (int i = 0; i < 4; ++i) {
      double y, yaw;
      wr_mb_position(WR_MB_A22, steps[i], &y, &yaw);
      wr_rolling_options ro, rf;
      opts(&ro, WR_CREEP_EXACT);
      opts(&rf, WR_CREEP_FASTSIM);
      wr_rolling_result rr, rfs;
      if (wr_is_error(wr_load_solve(L, y, yaw)) ||
          wr_is_error(wr_rolling_solve(L, &mat, &ro, &rr))) {
        printf("     step %d: not solved\n", steps[i]);
        continue;
      }
      nok++;
      double r0 = 0.5 * (wr_load_state(L)->c[0][0].rolling_radius +
                         wr_load_state(L)->c[1][0].rolling_radius);
      wt = fmax(wt, fabs(rr.torque) / (mu * W * r0));
      /* the torque at the reported Omega from a fresh load and workspaces */
      wr_load_solve(L2, y, yaw);
      wr_rolling_options rp = ro;
      rp.free_rolling = 0;
      rp.omega = rr.omega;
      wr_rolling_result r2;
      wr_rolling_solve(L2, &mat, &rp, &r2);
      wt2 = fmax(wt2, fabs(r2.torque) / (mu * W * r0));
      /* FASTSIM on the same (exact) patches */
      wr_rolling_solve(L, &mat, &rf, &rfs);
      for (int k = 0; k < 2; ++k) {
        for (int j = 0; j < rr.n[k]; ++j) {
          const wr_patch *p = wr_load_patch(L, k, j);
          if (!(p->fn > 0.0)) {
            continue;
          }
          double F = hypot(rr.c[k][j].f.fx, rr.c[k][j].f.fy);
          wsat = fmax(wsat, F / (mu * p->fn) - 1.0);
          if (steps[i] == 20 && fabs(wr_load_state(L)->c[k][j].angle) > 0.5) {
            wfl = fmax(wfl, fabs(F / (mu * p->fn) - 1.0));
          }
          double d = hypot(rr.c[k][j].f.fx - rfs.c[k][j].f.fx, rr.c[k][j].f.fy - rfs.c[k][j].f.fy) /
                     (mu * p->fn);
          wfs = fmax(wfs, d);
          printf(
              "     step %2d %s %d: exact fx %8.1f fy %8.1f  FASTSIM fx %8.1f fy %8.1f N  "
              "(mu N %.0f)\n",
              steps[i], k ? "right" : "left", j + 1, rr.c[k][j].f.fx, rr.c[k][j].f.fy,
              rfs.c[k][j].f.fx, rfs.c[k][j].f.fy, mu * p->fn);
        }
      }
    }
    CHECK("A2.2 exact + exact: all four positions solved", nok == 4);
    CHECK_NEAR("free rolling: |torque| / (mu W r0) (exact tolerance 1e-6)", wt, 0.0, 1e-6);
    CHECK_NEAR("free rolling: torque at that Omega, fresh workspaces", wt2, 0.0, 1e-5);
    CHECK("saturation: |F| <= mu N on every patch (1e-6)", wsat <= 1e-6);
    CHECK_NEAR("saturation: the flange patch at y = 10 mm at mu N", wfl, 0.0, 0.01);
    CHECK_NEAR("exact vs FASTSIM on the same patches (|dF| / mu N)", wfs, 0.0, 0.15);
    wr_load_free(L);
    wr_load_free(L2);
  }

  /* ---- small-creepage limit on Hertz patches ---- */
  {
    /* the multi-Hertz patches' pressure sampled on the exact grid
     * (wr_load_exact), pure creepages of 1e-6: Kalker's linear theory */
    wr_load *L = make(WR_NORMAL_MULTI_HERTZ);
    const double ys[2] = {0.0, 3e-3};
    for (int i = 0; i < 2; ++i) {
      CHECK("multi-Hertz solved", L && !wr_is_error(wr_load_solve(L, ys[i], 0.0)));
      if (i == 0) {
        /* exact creep on a non-exact model's patches needs the set-up first */
        wr_rolling_options ro;
        opts(&ro, WR_CREEP_EXACT);
        wr_rolling_result rr;
        CHECK_STATUS("exact creep before wr_load_exact_prepare -> WR_EINVAL",
                     wr_rolling_solve(L, &mat, &ro, &rr), WR_EINVAL);
        CHECK_STATUS("wr_load_exact_prepare", wr_load_exact_prepare(L), WR_OK);
        CHECK_STATUS("exact creep once prepared", wr_rolling_solve(L, &mat, &ro, &rr), WR_OK);
        CHECK("wr_load_exact_solution: the tangential solution of each wheel's patch",
              wr_load_exact_solution(L, WR_LEFT, 0) != NULL &&
                  wr_load_exact_solution(L, WR_RIGHT, 0) != NULL);
        CHECK("wr_load_exact_solution out of range: NULL", wr_load_exact_solution(L, 2, 0) == NULL);
      }
      CHECK_STATUS("wr_load_exact_prepare", wr_load_exact_prepare(L), WR_OK);
      for (int k = 0; k < 2; ++k) {
        const wr_patch *p = wr_load_patch(L, k, 0);
        wr_exact *ws;
        int warm;
        wr_exact_tang tx, ty;
        wr_exact_opts eo;
        wr_exact_opts_default(&eo);
        eo.tol_tang = 1e-9;
        int ok = wr_load_exact(L, k, 0, &ws, &warm) == WR_OK &&
                 wr_exact_tang_solve(ws, 1e-6, 0.0, 0.0, mu, &eo, &tx) == WR_OK &&
                 wr_exact_tang_solve(ws, 0.0, 1e-6, 0.0, mu, &eo, &ty) == WR_OK;
        wr_creepage cx = {1e-6, 0.0, 0.0, 2.0}, cy = {0.0, 1e-6, 0.0, 2.0};
        wr_creep_force lx, ly;
        wr_creep_linear(p->a, p->b, &mat, &cx, &lx);
        wr_creep_linear(p->a, p->b, &mat, &cy, &ly);
        char what[200];
        snprintf(what, sizeof what,
                 "y = %.0f mm, %s wheel (a/b = %.3f): fx(xi = 1e-6) against "
                 "-G a b C11 xi",
                 ys[i] * 1e3, k ? "right" : "left", p->a / p->b);
        CHECK_REL(what, ok ? tx.fx : NAN, lx.fx, 0.03);
        snprintf(what, sizeof what, "y = %.0f mm, %s wheel: fy(eta = 1e-6) against -G a b C22 eta",
                 ys[i] * 1e3, k ? "right" : "left");
        CHECK_REL(what, ok ? ty.fy : NAN, ly.fy, 0.03);
      }
    }
    wr_load_free(L);
  }

  /* ---- mirror symmetry ---- */
  {
    wr_load *A = make(WR_NORMAL_EXACT), *B = make(WR_NORMAL_EXACT);
    wr_rolling_options ro;
    opts(&ro, WR_CREEP_EXACT);
    wr_rolling_result ra, rb;
    int ok = !wr_is_error(wr_load_solve(A, 4e-3, -4.8e-3)) &&
             !wr_is_error(wr_load_solve(B, -4e-3, 4.8e-3)) &&
             !wr_is_error(wr_rolling_solve(A, &mat, &ro, &ra)) &&
             !wr_is_error(wr_rolling_solve(B, &mat, &ro, &rb));
    CHECK("mirror: both solved", ok);
    double d = 0.0;
    for (int k = 0; k < 2; ++k) {
      const wr_creep_force *fa = &ra.c[k][0].f, *fb = &rb.c[1 - k][0].f;
      d = fmax(d, fabs(fa->fx - fb->fx) + fabs(fa->fy - fb->fy) + fabs(fa->mz - fb->mz));
    }
    CHECK_NEAR("mirror: patch-frame forces of the wheels swap [N]", d, 0.0, 1e-4);
    CHECK_REL("mirror: the same Omega", ra.omega, rb.omega, 1e-9);
    wr_load_free(A);
    wr_load_free(B);
  }

  /* ---- the rolling step option reaches every workspace ---- */
  {
    wr_load_options o;
    wr_load_options_default(&o);
    o.model = WR_NORMAL_EXACT;
    o.exact_rolling_step = 0.1e-3;
    wr_load *L = NULL;
    CHECK_STATUS("load with a rolling step of 0.1 mm", wr_load_alloc(g, &mat, &o, &L), WR_OK);
    double y, yaw;
    wr_mb_position(WR_MB_A22, 16, &y, &yaw);
    wr_rolling_options ro;
    opts(&ro, WR_CREEP_EXACT);
    wr_rolling_result rr;
    int solved = L && !wr_is_error(wr_load_solve(L, y, yaw)) &&
                 !wr_is_error(wr_rolling_solve(L, &mat, &ro, &rr));
    CHECK("rolling step 0.1 mm: A2.2 step 16 solved", solved);
    double dqmin = INFINITY, dqmax = 0.0, sat = 0.0;
    for (int k = 0; solved && k < 2; ++k) {
      for (int j = 0; j < wr_load_count(L, k); ++j) {
        wr_exact *ws;
        int warm;
        const wr_patch *p = wr_load_patch(L, k, j);
        if (p->fn > 0.0 && wr_load_exact(L, k, j, &ws, &warm) == WR_OK) {
          dqmin = fmin(dqmin, wr_exact_rolling_step(ws));
          dqmax = fmax(dqmax, wr_exact_rolling_step(ws));
          sat = fmax(sat, hypot(rr.c[k][j].f.fx, rr.c[k][j].f.fy) / (mu * p->fn) - 1.0);
        }
      }
    }
    CHECK("rolling step 0.1 mm on every workspace", dqmin == 0.1e-3 && dqmax == 0.1e-3);
    CHECK("rolling step 0.1 mm: |F| <= mu N on every patch (1e-6)", solved && sat <= 1e-6);
    wr_load_free(L);
    o.exact_rolling_step = 0.25e-3; /* beyond the 0.2 mm element */
    CHECK_STATUS("rolling step above the element size: EDOM", wr_load_alloc(g, &mat, &o, &L),
                 WR_EDOM);
    o.exact_rolling_step = 0.01e-3; /* below a tenth of the element */
    CHECK_STATUS("rolling step below a tenth of the element size: EDOM",
                 wr_load_alloc(g, &mat, &o, &L), WR_EDOM);
    o.exact_rolling_step = -1e-4;
    CHECK_STATUS("negative rolling step: EDOM", wr_load_alloc(g, &mat, &o, &L), WR_EDOM);
  }

  wr_geom_free(g);
  wr_profile_free(w);
  wr_profile_free(r);
  return wr_test_done();
}
