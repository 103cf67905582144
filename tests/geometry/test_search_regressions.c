/* test_search_regressions.c -- defects of the rigid contact search
 * (wr_geom_solve) found while testing the loaded wheelset; these checks FAIL
 * until they are fixed.  S1002 / UIC60-MB generated, benchmark placement,
 * max_gap 1 mm (as wr_load uses it).
 *
 * The contract (geometry.h, docs/geometry.md sec. 3): both wheels touch
 * their rails "without penetration"; the final scan at the converged roll
 * catches minima that the tracked candidates missed.  So
 *  (a) no contact point that wr_geom_solve reports with WR_OK may have a
 *      negative gap (beyond the tolerance 1e-11 m; 1e-9 m allowed here), and
 *      wr_geom_at_pose at the returned pose must agree;
 *  (b) the result must not depend on the previous solve (the warm start):
 *      a solve after another pose equals a solve on a fresh wr_geom.
 * Cases: a fresh solve at y = 9.068619013 mm, yaw = 0.190812349 mrad returns
 * WR_OK with a contact 7.19 mm deep (roll -0.70 instead of about -10.2 mrad);
 * A1.2 step 19 mirrored (y = -9.5 mm, yaw = +22.8 mrad) solved right after the
 * unmirrored one returns WR_OK with a contact 8.19 mm deep; a random sweep of
 * pose pairs within +-10 mm x +-25 mrad counts the same defects. */
#include <math.h>
#include <stdio.h>

#include "testutil.h"
#include "wheelrail/geometry.h"

static wr_profile *w, *r;

static wr_geom *fresh(void) {
  wr_geom_options go;
  wr_geom_options_default(&go);
  go.max_gap = 1e-3;
  wr_geom *g = NULL;
  wr_error err;
  wr_geom_alloc(w, w, r, r, NULL, NULL, &go, &g, &err);
  return g;
}

static double min_gap(const wr_geom_state *s) {
  double m = INFINITY;
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < s->n[k]; ++j) {
      m = fmin(m, s->c[k][j].gap);
    }
  }
  return m;
}

static unsigned seed = 1u;
static double urand(void) {
  seed = seed * 1103515245u + 12345u;
  return (double)((seed >> 8) & 0xffffff) / 16777216.0;
}

int main(void) {
  wr_error err;
  if (!CHECK_STATUS("generate S1002", wr_profile_generate("S1002", NULL, &w, &err), WR_OK) ||
      !CHECK_STATUS("generate UIC60-MB", wr_profile_generate("UIC60-MB", NULL, &r, &err), WR_OK)) {
    return wr_test_done();
  }

  /* (a) a fresh solve that returns a deep interpenetration */
  {
    const double y = 9.068619013e-3, yaw = 0.190812349e-3;
    wr_geom *g = fresh();
    wr_geom_state s, p;
    wr_status st = wr_geom_solve(g, y, yaw, &s);
    printf("     fresh solve y = %.9f mm, yaw = %.9f mrad: status %d, roll %.5f mrad\n", y * 1e3,
           yaw * 1e3, st, s.roll * 1e3);
    if (st == WR_OK) {
      CHECK_NEAR("fresh solve: min gap of the reported contacts [mm] (no penetration)",
                 fmin(min_gap(&s), 0.0) * 1e3, 0.0, 1e-6);
      wr_geom_at_pose(g, y, yaw, s.zc, s.roll, 1e-3, &p);
      CHECK_NEAR("fresh solve: min gap at that pose by wr_geom_at_pose [mm]",
                 fmin(min_gap(&p), 0.0) * 1e3, 0.0, 1e-6);
    }
    /* the neighbours y +- 0.05 mm are fine: the roll is continuous there */
    wr_geom_state a, b;
    wr_geom *g1 = fresh(), *g2 = fresh();
    wr_geom_solve(g1, y - 0.05e-3, yaw, &a);
    wr_geom_solve(g2, y + 0.05e-3, yaw, &b);
    CHECK_NEAR(
        "fresh solve: roll against the mean of fresh solves 0.05 mm either side [mrad] "
        "(the roll changes by ~0.13 mrad per 0.1 mm here)",
        (s.roll - 0.5 * (a.roll + b.roll)) * 1e3, 0.0, 0.05);
    wr_geom_free(g);
    wr_geom_free(g1);
    wr_geom_free(g2);
  }

  /* (b) the benchmark's A1.2 step 19 and its mirror image on one geometry */
  {
    wr_geom *g = fresh(), *f = fresh();
    wr_geom_state s, ref;
    wr_geom_solve(g, 9.5e-3, -22.8e-3, &s);
    wr_status st = wr_geom_solve(g, -9.5e-3, 22.8e-3, &s);
    wr_status sf = wr_geom_solve(f, -9.5e-3, 22.8e-3, &ref);
    CHECK_STATUS("fresh solve at y = -9.5 mm, yaw = +22.8 mrad", sf, WR_OK);
    CHECK_STATUS("the same after solving its mirror image (9.5 mm, -22.8 mrad)", st, WR_OK);
    CHECK_NEAR("  min gap of the reported contacts [mm] (no penetration)",
               fmin(min_gap(&s), 0.0) * 1e3, 0.0, 1e-6);
    CHECK_NEAR("  roll = the fresh solve's [mrad]", s.roll * 1e3, ref.roll * 1e3, 1e-6);
    wr_geom_free(g);
    wr_geom_free(f);
  }

  /* (c) random pairs of poses: warm-started solve against a fresh one */
  {
    wr_geom *g = fresh();
    int pen = 0, differ = 0, noconv = 0, n = 0;
    for (int t = 0; t < 400; ++t) {
      double y0 = (urand() * 20.0 - 10.0) * 1e-3, w0 = (urand() * 50.0 - 25.0) * 1e-3;
      double y1 = (urand() * 20.0 - 10.0) * 1e-3, w1 = (urand() * 50.0 - 25.0) * 1e-3;
      if (t % 3 == 0) { /* mirror pairs, as a symmetry test would use them */
        y1 = -y0;
        w1 = -w0;
      }
      wr_geom_state a, b;
      wr_geom *f = fresh();
      wr_status sa = wr_geom_solve(f, y1, w1, &a);
      wr_geom_free(f);
      wr_geom_solve(g, y0, w0, &b);
      wr_status sb = wr_geom_solve(g, y1, w1, &b);
      n++;
      noconv += sa == WR_ENOCONV || sb == WR_ENOCONV;
      int bad_a = sa == WR_OK && min_gap(&a) < -1e-9, bad_b = sb == WR_OK && min_gap(&b) < -1e-9;
      pen += bad_a + bad_b;
      differ += sa == WR_OK && sb == WR_OK && !bad_a && !bad_b && fabs(a.roll - b.roll) > 1e-9;
      if (bad_a || bad_b) {
        printf(
            "     penetration: prev (%.6f mm, %.6f mrad) -> (%.6f mm, %.6f mrad): fresh %.3g mm,"
            " warm %.3g mm\n",
            y0 * 1e3, w0 * 1e3, y1 * 1e3, w1 * 1e3, min_gap(&a) * 1e3, min_gap(&b) * 1e3);
      }
    }
    printf("     %d pairs: %d solves with WR_ENOCONV (allowed, but inside the working range)\n", n,
           noconv);
    CHECK("random pose pairs: no WR_OK solve with a penetrating contact (fresh or warm)", pen == 0);
    CHECK("random pose pairs: warm-started roll = fresh roll (1e-9 rad)", differ == 0);
    wr_geom_free(g);
  }

  wr_profile_free(w);
  wr_profile_free(r);
  return wr_test_done();
}
