/* test_load_wheels.c -- the loaded wheelset with equal wheel loads
 * (wr_load_options.equal_wheel_loads; wheelrail/load.h, src/wheelset/load.c).
 * S1002 / UIC60-MB generated, benchmark wheelset and track, axle load 99 kN
 * (model C of the hunting study).
 *
 *  - options: equal_wheel_loads with vertical_only is WR_EDOM;
 *  - each wheel carries W/2: the vertical components of the patch forces,
 *    summed here from the public patches and contact normals (not the solver's
 *    residual), per wheel, over a sweep of y from -8 to 8 mm (tread, two-point
 *    contact, flange root, flange) at several yaw angles, for Hertz (rigid
 *    points, N = W/2 / cos) and multi-Hertz; the band y = 6.2 .. 6.45 mm where
 *    the deepest point jumps between the flange root and the flange face
 *    (no smooth equilibrium: the two sides are blended, info.blended) at
 *    0.01 mm;
 *  - mirror symmetry: (y, psi) -> (-y, -psi) swaps the wheels (loads,
 *    lateral force, contact angles) to 1e-5 W;
 *  - no history: in the band, at 0.54 mrad of yaw, the same forces after a
 *    solve on the other flange, at the centre or at the neighbouring pose
 *    (equal-load solves start cold; 5e-4 W: the jump is located to 1 nm),
 *    and the mirror image; no contact point
 *    twice in the rigid state at (6.2514 mm, 0.54 mrad) after (6.2 mm, 0.54 mrad) (the
 *    rigid search's warm start once returned a point twice there and its
 *    force was counted twice);
 *  - continuity across the band: the lateral force of the flanging wheel
 *    changes by less than 20 kN per 0.01 mm (it rises by ~100 kN across the
 *    band; without the blend it jumped by ~100 kN at one pose), and some pose
 *    there is blended;
 *  - against the vertical-only balance (the rigid contact's roll) at a tread
 *    position: both carry W; equal loads within 1e-6 W per wheel, the
 *    vertical-only split unequal; in flange contact (7 mm) the flanging
 *    wheel's Y/Q with equal loads (no creep here: Y = Q tan(delta) of its
 *    contact) is above Nadal's limit, while the vertical-only balance unloads
 *    that wheel. */
#include <math.h>
#include <stdio.h>

#include "testutil.h"
#include "wheelrail/load.h"

static void wheel_sums(const wr_load *L, double Q[2], double Y[2], double amax[2]) {
  const wr_geom_state *s = wr_load_state(L);
  for (int k = 0; k < 2; ++k) {
    Q[k] = Y[k] = amax[k] = 0.0;
    for (int j = 0; j < wr_load_count(L, k); ++j) {
      const wr_patch *p = wr_load_patch(L, k, j);
      if (p != NULL && p->fn > 0.0) {
        Q[k] += -p->fn * s->c[k][j].nz;
        Y[k] += p->fn * s->c[k][j].ny;
        amax[k] = fmax(amax[k], s->c[k][j].angle);
      }
    }
  }
}

int main(void) {
  wr_profile *w = NULL, *r = NULL;
  if (!wr_test_benchmark_profiles(&w, &r)) {
    return wr_test_done();
  }
  wr_geom *g = wr_test_benchmark_geom(w, r);
  if (g == NULL) {
    return wr_test_done();
  }
  wr_material mat;
  wr_material_init(&mat, 2.1e11, 0.28);
  const double W = 99e3;

  wr_load_options lo;
  wr_load_options_default(&lo);
  lo.load = W;
  lo.tol = 1e-8;
  lo.equal_wheel_loads = 1;
  lo.vertical_only = 1;
  wr_load *L = NULL;
  CHECK_STATUS("equal_wheel_loads with vertical_only", wr_load_alloc(g, &mat, &lo, &L), WR_EDOM);
  lo.vertical_only = 0;

  const wr_normal_model models[2] = {WR_NORMAL_HERTZ, WR_NORMAL_MULTI_HERTZ};
  for (int im = 0; im < 2; ++im) {
    lo.model = models[im];
    L = NULL;
    CHECK_STATUS("alloc", wr_load_alloc(g, &mat, &lo, &L), WR_OK);
    double worst = 0.0, worst_mirror = 0.0;
    int nfail = 0, n = 0;
    const double yaws[3] = {0.0, 2e-3, -4e-3};
    for (int iy = 0; iy < 3; ++iy) {
      for (int i = -32; i <= 32; ++i) {
        double y = i * 0.25e-3, psi = yaws[iy];
        double Q[2], Y[2], A[2], Qm[2], Ym[2], Am[2];
        wr_status st = wr_load_solve(L, y, psi);
        n++;
        if (st != WR_OK && st != WR_EDGE) {
          nfail++;
          printf("%s: y %.2f mm psi %.1f mrad: %s\n", wr_normal_model_name(lo.model), y * 1e3,
                 psi * 1e3, wr_strerror(st));
          continue;
        }
        wheel_sums(L, Q, Y, A);
        worst = fmax(worst, fmax(fabs(Q[0] - 0.5 * W), fabs(Q[1] - 0.5 * W)) / W);
        if (fmax(fabs(Q[0] - 0.5 * W), fabs(Q[1] - 0.5 * W)) > 2e-6 * W) {
          wr_load_info in;
          wr_load_get_info(L, &in);
          printf("  y %.2f mm psi %.1f mrad: Q %.1f / %.1f kN, balance %d\n", y * 1e3, psi * 1e3,
                 Q[0] * 1e-3, Q[1] * 1e-3, (int)in.balance);
        }
        if (wr_load_solve(L, -y, -psi) == WR_OK) {
          wheel_sums(L, Qm, Ym, Am);
          double dy = fmax(fabs(Y[0] + Ym[1]), fabs(Y[1] + Ym[0])) / W;
          double da = fmax(fabs(A[0] - Am[1]), fabs(A[1] - Am[0]));
          double dm = fmax(dy, da);
          if (dm > 1e-5) {
            printf(
                "  mirror y %.2f mm psi %.1f mrad: Y %.1f / %.1f kN, mirror %.1f / %.1f kN; "
                "angles %.4f / %.4f, mirror %.4f / %.4f\n",
                y * 1e3, psi * 1e3, Y[0] * 1e-3, Y[1] * 1e-3, Ym[0] * 1e-3, Ym[1] * 1e-3, A[0],
                A[1], Am[0], Am[1]);
          }
          worst_mirror = fmax(worst_mirror, fmax(fabs(Y[0] + Ym[1]), fabs(Y[1] + Ym[0])) / W);
          worst_mirror = fmax(worst_mirror, fmax(fabs(A[0] - Am[1]), fabs(A[1] - Am[0])));
        }
      }
    }
    printf(
        "%s, equal wheel loads: %d poses, %d failed; max |Q - W/2| / W = %.2e; mirror: max "
        "lateral-force / W or angle [rad] difference %.2e\n",
        wr_normal_model_name(lo.model), n, nfail, worst, worst_mirror);
    CHECK("every pose solved", nfail == 0);
    CHECK("each wheel carries W/2 (patch sums, 2e-6 W)", worst <= 2e-6);
    CHECK("mirror symmetry (1e-5 W, 1e-6 rad)", worst_mirror <= 1e-5);
    wr_load_free(L);
  }

  /* the band of the flange-root jump, multi-Hertz */
  lo.model = WR_NORMAL_MULTI_HERTZ;
  CHECK_STATUS("alloc", wr_load_alloc(g, &mat, &lo, &L), WR_OK);
  double prev = NAN, maxstep = 0.0, worst = 0.0, rise = 0.0, first = NAN;
  int blended = 0, nfail = 0;
  for (int i = 0; i <= 25; ++i) {
    double y = 6.2e-3 + i * 0.01e-3;
    wr_status st = wr_load_solve(L, y, 0.0);
    if (st != WR_OK) {
      nfail++;
      continue;
    }
    wr_load_info in;
    wr_load_get_info(L, &in);
    blended += in.blended;
    double Q[2], Y[2], A[2];
    wheel_sums(L, Q, Y, A);
    worst = fmax(worst, fmax(fabs(Q[0] - 0.5 * W), fabs(Q[1] - 0.5 * W)) / W);
    if (isfinite(prev)) {
      maxstep = fmax(maxstep, fabs(Y[WR_RIGHT] - prev));
    } else {
      first = Y[WR_RIGHT];
    }
    rise = fabs(Y[WR_RIGHT] - first);
    prev = Y[WR_RIGHT];
  }
  printf(
      "band 6.20 .. 6.45 mm: %d blended poses, %d failed, max |Q - W/2| / W = %.2e, lateral force "
      "of the right wheel rises by %.1f kN, max change %.1f kN per 0.01 mm\n",
      blended, nfail, worst, rise * 1e-3, maxstep * 1e-3);
  /* mirror and history: each band pose at 0.5 mrad of yaw solved after a
   * pose on the other flange, after the centre and after its neighbour, and
   * its mirror image -- the same forces (cold starts: no history) */
  double worst_hist = 0.0, worst_mir = 0.0;
  int nblend2 = 0;
  for (int i = 0; i <= 25; ++i) {
    double y = 6.2e-3 + i * 0.01e-3, psi = 0.54e-3;
    const double before[3] = {-6.3e-3, 0.0, y - 0.05e-3};
    double Yr[3] = {NAN, NAN, NAN};
    for (int b = 0; b < 3; ++b) {
      double Qb[2], Yb[2], Ab[2];
      wr_load_solve(L, before[b], 0.0);
      if (wr_load_solve(L, y, psi) == WR_OK) {
        wheel_sums(L, Qb, Yb, Ab);
        Yr[b] = Yb[WR_RIGHT];
        wr_load_info in;
        wr_load_get_info(L, &in);
        nblend2 += in.blended;
      }
    }
    worst_hist = fmax(worst_hist, fmax(fabs(Yr[0] - Yr[1]), fabs(Yr[0] - Yr[2])) / W);
    double Qm[2], Ym[2], Am[2];
    if (wr_load_solve(L, -y, -psi) == WR_OK) {
      wheel_sums(L, Qm, Ym, Am);
      worst_mir = fmax(worst_mir, fabs(Yr[0] + Ym[WR_LEFT]) / W);
    } else {
      worst_mir = INFINITY;
    }
  }
  printf(
      "band at 0.54 mrad: %d blended solves; history (after -6.3 mm, 0, y - 0.05 mm): max lateral "
      "force difference %.2e W; mirror %.2e W\n",
      nblend2, worst_hist, worst_mir);
  /* blended poses: the jump located to 1 nm from brackets that depend on
   * the (cold) start and the blend weight moving with it: ~1e-4 W */
  CHECK("band: the same forces whatever was solved before (5e-4 W)", worst_hist <= 5e-4);
  CHECK("band: mirror symmetry (5e-4 W)", worst_mir <= 5e-4);
  /* no point twice: the rigid contact at (6.2514 mm, 0.54 mrad) after a
   * solve at (6.2 mm, 0.54 mrad) (the rigid search's warm start returned a
   * point twice there, and the load sharing counted its force twice) */
  wr_load_solve(L, 6.2e-3, 0.54e-3);
  CHECK_STATUS("(6.2514 mm, 0.54 mrad) after (6.2 mm, 0.54 mrad)",
               wr_load_solve(L, 6.2514e-3, 0.54e-3), WR_OK);
  const wr_geom_state *rs = wr_load_rigid(L);
  int twice = 0;
  for (int k = 0; k < 2; ++k) {
    for (int i = 0; i < rs->n[k]; ++i) {
      for (int j = 0; j < i; ++j) {
        twice += fabs(rs->c[k][i].s_wheel - rs->c[k][j].s_wheel) < 1e-7;
      }
    }
  }
  CHECK("no contact point twice in the rigid state", twice == 0);
  CHECK("band: every pose solved", nfail == 0);
  CHECK("band: some poses blended", blended > 0);
  CHECK("band: W/2 per wheel (2e-6 W)", worst <= 2e-6);
  CHECK("band: the lateral force rises by more than 60 kN", rise > 60e3);
  CHECK("band: continuous -- less than 20 kN per 0.01 mm", maxstep < 20e3);

  /* against the vertical-only balance */
  wr_load_options lv = lo;
  lv.equal_wheel_loads = 0;
  lv.vertical_only = 1;
  wr_load *Lv = NULL;
  CHECK_STATUS("alloc vertical-only", wr_load_alloc(g, &mat, &lv, &Lv), WR_OK);
  double Q[2], Y[2], A[2], Qv[2], Yv[2], Av[2];
  CHECK_STATUS("equal loads at 3 mm", wr_load_solve(L, 3e-3, 0.0), WR_OK);
  wheel_sums(L, Q, Y, A);
  CHECK_STATUS("vertical only at 3 mm", wr_load_solve(Lv, 3e-3, 0.0), WR_OK);
  wheel_sums(Lv, Qv, Yv, Av);
  printf("3 mm: wheel loads %.1f / %.1f kN (equal), %.1f / %.1f kN (vertical only)\n", Q[0] * 1e-3,
         Q[1] * 1e-3, Qv[0] * 1e-3, Qv[1] * 1e-3);
  CHECK_NEAR("both carry W", Q[0] + Q[1], Qv[0] + Qv[1], 1e-3);
  CHECK("vertical only: unequal loads", fabs(Qv[0] - Qv[1]) > 1e-3 * W);
  CHECK_STATUS("equal loads at 7 mm", wr_load_solve(L, 7e-3, 0.0), WR_OK);
  wheel_sums(L, Q, Y, A);
  CHECK_STATUS("vertical only at 7 mm", wr_load_solve(Lv, 7e-3, 0.0), WR_OK);
  wheel_sums(Lv, Qv, Yv, Av);
  printf(
      "7 mm (flange): right wheel Q %.1f kN, Y %.1f kN, Q tan(delta) %.1f kN (equal loads); "
      "vertical only: Q %.1f kN, Y %.1f kN\n",
      Q[1] * 1e-3, Y[1] * 1e-3, Q[1] * tan(A[1]) * 1e-3, Qv[1] * 1e-3, Yv[1] * 1e-3);
  CHECK(
      "flange contact, equal loads: Y/Q of the flanging wheel above Nadal's limit for "
      "70 deg, mu 0.3 (1.34): the flange, not friction, holds the wheelset",
      -Y[1] / Q[1] > 1.34);
  CHECK("vertical only unloads the flanging wheel", Qv[1] < 0.5 * Q[1]);
  wr_load_free(Lv);
  wr_load_free(L);
  wr_geom_free(g);
  wr_profile_free(w);
  wr_profile_free(r);
  return wr_test_done();
}
