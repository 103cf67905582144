/* test_load_regressions.c -- defects of the loaded wheelset (wheelrail/load.h)
 * found while testing it; these checks FAIL until they are fixed.
 * S1002 / UIC60-MB generated, benchmark wheelset, 20 kN.
 *
 *  (a) kp_epsilon is not validated: wr_load_alloc checks every numeric
 *      option except kp_epsilon (normal.h: in (0, 1]), accepts 0, -1, 2 and
 *      NaN, and every later Kik-Piotrowski solve then fails with WR_ENOCONV,
 *      which tells the user the iteration failed instead of that the option
 *      is wrong (STYLE.md rule 5: validate at the boundary, WR_EDOM).  The
 *      check accepts either fix: WR_EDOM from wr_load_alloc, or WR_EDOM /
 *      WR_EINVAL from wr_load_solve -- not WR_ENOCONV.
 *  (b) one wr_load (hence one wr_geom) solving a position and then its mirror
 *      image: A1.2 step 19 (9.5 mm, -22.8 mrad) then (-9.5 mm, +22.8 mrad)
 *      fails with WR_ENOCONV for the three load-sharing models, and gives a
 *      wrong Hertz result, although each solves on a fresh wr_load.  The cause
 *      is the rigid search's warm start (tests/geometry/test_search_regressions.c). */
#include <math.h>
#include <stdio.h>

#include "testutil.h"
#include "wheelrail/load.h"

int main(void) {
  wr_error err;
  wr_profile *w = NULL, *r = NULL;
  if (!wr_test_benchmark_profiles(&w, &r)) {
    return wr_test_done();
  }
  wr_geom_options go;
  wr_geom_options_default(&go);
  go.max_gap = 1e-3;
  wr_geom *g = NULL, *g2 = NULL;
  wr_geom_alloc(w, w, r, r, NULL, NULL, &go, &g, &err);
  wr_geom_alloc(w, w, r, r, NULL, NULL, &go, &g2, &err);
  wr_material mat;
  wr_material_init(&mat, 2.1e11, 0.28);

  /* (a) */
  const double eps[4] = {0.0, -1.0, 2.0, NAN};
  for (int i = 0; i < 4; ++i) {
    wr_load_options o;
    wr_load_options_default(&o);
    o.model = WR_NORMAL_KIK_PIOTROWSKI;
    o.kp_epsilon = eps[i];
    wr_load *L = NULL;
    wr_status sa = wr_load_alloc(g2, &mat, &o, &L), ss = WR_OK;
    if (sa == WR_OK) {
      ss = wr_load_solve(L, 1e-3, 0.0);
      wr_load_free(L);
    }
    char what[200];
    snprintf(what, sizeof what,
             "kp_epsilon = %g (outside (0, 1]): alloc %d, solve %d -- want "
             "WR_EDOM from alloc, or WR_EDOM/WR_EINVAL from solve",
             eps[i], sa, ss);
    CHECK(what, sa == WR_EDOM || (sa == WR_OK && (ss == WR_EDOM || ss == WR_EINVAL)));
  }

  /* (b) */
  for (int m = WR_NORMAL_HERTZ; m <= WR_NORMAL_KIK_PIOTROWSKI; ++m) {
    wr_load_options o;
    wr_load_options_default(&o);
    o.model = (wr_normal_model)m;
    wr_load *L = NULL, *F = NULL;
    wr_geom *gf = NULL;
    wr_geom_alloc(w, w, r, r, NULL, NULL, &go, &gf, &err);
    wr_load_alloc(g, &mat, &o, &L);
    wr_load_alloc(gf, &mat, &o, &F);
    wr_load_solve(L, 9.5e-3, -22.8e-3);
    wr_status st = wr_load_solve(L, -9.5e-3, 22.8e-3);
    wr_status sf = wr_load_solve(F, -9.5e-3, 22.8e-3);
    char what[200];
    const char *mn = wr_normal_model_name((wr_normal_model)m);
    snprintf(what, sizeof what, "%s: (-9.5 mm, +22.8 mrad) on a fresh wr_load", mn);
    CHECK_STATUS(what, sf, WR_OK);
    snprintf(what, sizeof what, "%s: the same right after its mirror image, one wr_load", mn);
    CHECK_STATUS(what, st, WR_OK);
    if (st == WR_OK && sf == WR_OK) {
      double d = 0.0;
      for (int k = 0; k < 2; ++k) {
        const wr_patch *p = wr_load_patch(L, k, 0), *q = wr_load_patch(F, k, 0);
        d = fmax(d, p && q ? fabs(p->fn - q->fn) / 20e3 : INFINITY);
      }
      snprintf(what, sizeof what, "%s:   primary forces = the fresh solve's (/ W)", mn);
      CHECK_NEAR(what, d, 0.0, 1e-6);
    }
    wr_load_free(L);
    wr_load_free(F);
    wr_geom_free(gf);
  }

  /* history: near the switch between full and vertical-only balance
   * (y = 6.25 mm, 99 kN) the result must not depend on the pose solved
   * before (a failed warm start once fell back to vertical-only balance, and
   * a retry followed the contacts of the failed attempt) */
  for (int m = WR_NORMAL_MULTI_HERTZ; m <= WR_NORMAL_SEMI_HERTZ; ++m) {
    const double prev[] = {0.0, 3e-3, 6.2e-3, 6.3e-3, 8e-3, -5e-3, -9e-3};
    wr_load_options o;
    wr_load_options_default(&o);
    o.model = (wr_normal_model)m;
    o.load = 99e3;
    wr_load *F = NULL;
    wr_load_alloc(g2, &mat, &o, &F);
    wr_load_solve(F, 6.25e-3, 0.0);
    wr_load_info ref;
    wr_load_get_info(F, &ref);
    double d = 0.0;
    int same_balance = 1;
    for (size_t i = 0; i < sizeof prev / sizeof prev[0]; ++i) {
      wr_load *L = NULL;
      wr_load_alloc(g, &mat, &o, &L);
      wr_load_solve(L, prev[i], 0.0);
      wr_load_solve(L, 6.25e-3, 0.0);
      wr_load_info in;
      wr_load_get_info(L, &in);
      same_balance &= in.balance == ref.balance;
      d = fmax(d, fabs(in.fy_total - ref.fy_total) / o.load);
      wr_load_free(L);
    }
    char what[200];
    snprintf(what, sizeof what, "%s at y = 6.25 mm after 7 other poses: the same balance (%s)",
             wr_normal_model_name((wr_normal_model)m),
             ref.balance == WR_LOAD_FULL ? "full" : "vertical");
    CHECK(what, same_balance);
    /* the strip models sample their strips within 5 um / 5 urad of the
     * solution, at a pose that depends on the iteration path: the strip
     * integral's discretisation then differs at ~1e-4 (docs/normal.md) */
    double tol = m == WR_NORMAL_MULTI_HERTZ ? 1e-6 : 2e-4;
    snprintf(what, sizeof what, "%s:   the same lateral force (/ W; %.0e: %s)",
             wr_normal_model_name((wr_normal_model)m), tol,
             m == WR_NORMAL_MULTI_HERTZ ? "solver tolerance" : "strips sampled near the solution");
    CHECK_NEAR(what, d, 0.0, tol);
    wr_load_free(F);
  }

  /* vertical_only: the roll of the rigid contact, vertical balance */
  {
    wr_load_options o;
    wr_load_options_default(&o);
    o.vertical_only = 1;
    double wr = 0.0, wf = 0.0;
    int vert = 1;
    for (int m = WR_NORMAL_HERTZ; m <= WR_NORMAL_KIK_PIOTROWSKI; ++m) {
      o.model = (wr_normal_model)m;
      wr_load *L = NULL;
      wr_load_alloc(g, &mat, &o, &L);
      for (int k = 0; k <= 20; ++k) {
        if (wr_is_error(wr_load_solve(L, k * 0.5e-3, 0.0))) {
          vert = 0;
          continue;
        }
        wr_load_info in;
        wr_load_get_info(L, &in);
        vert &= in.balance == WR_LOAD_VERTICAL;
        wr = fmax(wr, fabs(wr_load_state(L)->roll - wr_load_rigid(L)->roll));
        wf = fmax(wf, fabs(in.fz_residual) / o.load);
      }
      wr_load_free(L);
    }
    CHECK("vertical_only: every model, A1.1 positions: solved, balance vertical", vert);
    CHECK_NEAR("vertical_only: roll - rigid roll [rad]", wr, 0.0, 1e-12);
    CHECK_NEAR("vertical_only: |W + sum N n_z| / W", wf, 0.0, 1e-8);
  }

  wr_geom_free(g);
  wr_geom_free(g2);
  wr_profile_free(w);
  wr_profile_free(r);
  return wr_test_done();
}
