/* test_search.c -- the rigid contact search against a brute-force reference
 * written here, and its physical properties.
 *
 * Brute force: the wheel surfaces are sampled directly in 3-D (profile
 * parameter s x angle theta on the wheel circle), rotated by the full
 * R_x(roll) R_z(yaw) in the track frame for both wheels (no silhouette, no
 * mirror trick, no tangency condition); the gap to the rail is the vertical
 * distance to the rail's top, the rail sampled densely and looked up by
 * bisection.  The roll solves min gap right = min gap left by bisection.  Grid:
 * 0.5 mm x 2 mrad coarse, then 2 um x 10 urad around the coarse minimum, so
 * the gap is exact to ~1e-10 m and the contact position to ~0.02 mm (the gap
 * is flat at its minimum).  Checks (docs/geometry.md sec. 5):
 *  - fast vs brute force at random (y, yaw): roll, height, contact points, x, delta_r;
 *  - mirror symmetry: (y, yaw) -> (-y, -yaw) swaps the wheels;
 *  - the gauge points lie `gauge` apart, the centred wheelset is symmetric;
 *  - continuity in y, jumps located consistently (two-point contact there). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "testutil.h"
#include "wheelrail/geometry.h"

typedef struct rail_table {
  double *y, *z;
  size_t n;
} rail_table;

static rail_table rail_dense(const wr_profile *r) {
  rail_table t;
  double L = wr_profile_length(r), ds = 2e-6;
  t.n = (size_t)(L / ds) + 1;
  t.y = malloc(t.n * sizeof *t.y);
  t.z = malloc(t.n * sizeof *t.z);
  for (size_t i = 0; i < t.n; ++i) {
    wr_profile_point pt;
    wr_profile_eval(r, fmin((double)i * ds, L), &pt);
    t.y[i] = pt.y;
    t.z[i] = pt.z;
  }
  return t;
}

/* top of the rail at local y (the head region where y increases with s) */
static double rail_top(const rail_table *t, double y) {
  if (y <= t->y[0] || y >= t->y[t->n - 1]) {
    return INFINITY;
  }
  size_t lo = 0, hi = t->n - 1;
  while (hi - lo > 1) {
    size_t m = (lo + hi) / 2;
    if (t->y[m] <= y) {
      lo = m;
    } else {
      hi = m;
    }
  }
  double f = (y - t->y[lo]) / (t->y[hi] - t->y[lo]);
  return t->z[lo] + f * (t->z[hi] - t->z[lo]);
}

typedef struct bf_ctx {
  const wr_profile *wheel;
  rail_table rail;
  double q0, r0, yr0[2];
  double zc;                 /* wheelset centre height (0: the gap is the touching height) */
  const wr_rail_pose *rails; /* NULL: the nominal rails */
} bf_ctx;

typedef struct bf_min {
  double g, s, theta, yw, zw, x;
} bf_min;

/* gap at one wheel surface point (s, theta) of side k (0 left, 1 right) */
static double bf_gap(const bf_ctx *c, int k, double y, double yaw, double roll, double s,
                     double theta, double *yw, double *zw, double *xl) {
  wr_profile_point pt;
  wr_profile_eval(c->wheel, s, &pt);
  double q = c->q0 + pt.y, r = c->r0 + pt.z;
  double sign = k == 1 ? 1.0 : -1.0;
  double xb = r * sin(theta), yb = sign * q, zb = r * cos(theta);
  double x1 = xb * cos(yaw) - yb * sin(yaw), y1 = xb * sin(yaw) + yb * cos(yaw), z1 = zb;
  double Y = y1 * cos(roll) - z1 * sin(roll) + y, Z = y1 * sin(roll) + z1 * cos(roll) + c->zc;
  if (c->rails != NULL) {
    /* into the rail's nominal frame: undo its displacement, then its roll
     * about its origin (track frame, no mirror trick) */
    const wr_rail_pose *rp = &c->rails[k];
    double oy = sign * c->yr0[k]; /* the rail origin's nominal track position */
    double vy = Y - oy - rp->y, vz = Z - rp->z;
    Y = vy * cos(rp->roll) + vz * sin(rp->roll) + oy;
    Z = -vy * sin(rp->roll) + vz * cos(rp->roll);
  }
  double yr = sign * Y - c->yr0[k];
  if (yw) {
    *yw = pt.y;
    *zw = pt.z;
    /* lead relative to the wheel centre (the centre sits at x = -yb sin yaw) */
    *xl = x1 + yb * sin(yaw);
  }
  return rail_top(&c->rail, yr) - Z;
}

/* grid search of one stage around (s0, th0) */
static void bf_stage(const bf_ctx *c, int k, double y, double yaw, double roll, double s0,
                     double hs, double ds, double th0, double ht, double dt, bf_min *best) {
  double L = wr_profile_length(c->wheel);
  for (double s = s0 - hs; s <= s0 + hs; s += ds) {
    if (s < 0 || s > L) {
      continue;
    }
    for (double th = th0 - ht; th <= th0 + ht; th += dt) {
      double g = bf_gap(c, k, y, yaw, roll, s, th, NULL, NULL, NULL);
      if (g < best->g) {
        best->g = g;
        best->s = s;
        best->theta = th;
      }
    }
  }
}

static bf_min bf_side(const bf_ctx *c, int k, double y, double yaw, double roll) {
  double L = wr_profile_length(c->wheel);
  bf_min best = {INFINITY, 0, 0, 0, 0, 0};
  bf_stage(c, k, y, yaw, roll, 0.5 * L, 0.5 * L, 0.5e-3, 0.0, 0.15, 4e-3, &best);
  bf_min b1 = best;
  bf_stage(c, k, y, yaw, roll, best.s, 1.0e-3, 20e-6, best.theta, 6e-3, 1e-4, &b1);
  bf_min b2 = b1;
  bf_stage(c, k, y, yaw, roll, b1.s, 25e-6, 1e-6, b1.theta, 1.2e-4, 5e-6, &b2);
  bf_gap(c, k, y, yaw, roll, b2.s, b2.theta, &b2.yw, &b2.zw, &b2.x);
  return b2;
}

/* roll with equal minimum gaps, by bisection in [lo, hi] */
static double bf_roll(const bf_ctx *c, double y, double yaw, double lo, double hi, bf_min m[2]) {
  bf_min a0 = bf_side(c, 0, y, yaw, lo), a1 = bf_side(c, 1, y, yaw, lo);
  double Flo = a1.g - a0.g;
  for (int it = 0; it < 30; ++it) {
    double mid = 0.5 * (lo + hi);
    m[0] = bf_side(c, 0, y, yaw, mid);
    m[1] = bf_side(c, 1, y, yaw, mid);
    double F = m[1].g - m[0].g;
    if ((F > 0) == (Flo > 0)) {
      lo = mid;
      Flo = F;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

static double urand(unsigned *state) {
  *state = *state * 1103515245u + 12345u;
  return (double)((*state >> 8) & 0xffffff) / 16777216.0;
}

int main(void) {
  wr_error err;
  wr_profile *w, *r;
  wr_profile_generate("S1002", NULL, &w, &err);
  wr_profile_generate("UIC60-MB", NULL, &r, &err);
  wr_geom *g;
  wr_geom_options opt;
  wr_geom_options_default(&opt);
  opt.max_gap = 1e-3;
  if (!CHECK_STATUS("alloc S1002 / UIC60-MB wheelset",
                    wr_geom_alloc(w, w, r, r, NULL, NULL, &opt, &g, &err), WR_OK)) {
    return wr_test_done();
  }

  /* placement: gauge points 1435 mm apart at 14 mm below the top */
  {
    double s[8];
    size_t n;
    const wr_profile *rr = wr_geom_rail(g, WR_RIGHT);
    wr_profile_cross_z(rr, 0.014, s, 8, &n);
    wr_profile_point pt;
    wr_profile_eval(rr, s[0], &pt);
    double yg_r = wr_geom_rail_origin(g, WR_RIGHT) + pt.y;
    double yg_l = wr_geom_rail_origin(g, WR_LEFT) - pt.y;
    CHECK_NEAR("gauge [mm] between the gauge points (definition, 1435)", (yg_r - yg_l) * 1e3,
               1435.0, 1e-9);
    double ztop;
    wr_profile_highest(rr, NULL, NULL, &ztop);
    CHECK_NEAR("placed rail's highest point at the local origin [mm]", ztop * 1e3, 0.0, 1e-9);
  }

  /* centred: symmetric, no roll, zero delta_r */
  wr_geom_state c0;
  wr_geom_solve(g, 0.0, 0.0, &c0);
  CHECK_NEAR("centred roll [rad] (symmetry)", c0.roll, 0.0, 1e-12);
  CHECK_NEAR("centred delta_r [mm] (symmetry)", c0.delta_r * 1e3, 0.0, 1e-9);
  CHECK_NEAR("centred: left and right contact on the wheel agree [mm]",
             (c0.c[0][0].y_wheel - c0.c[1][0].y_wheel) * 1e3, 0.0, 1e-6);

  /* brute force at random positions */
  bf_ctx bc;
  bc.wheel = wr_geom_wheel(g, WR_RIGHT);
  bc.rail = rail_dense(wr_geom_rail(g, WR_RIGHT));
  bc.q0 = 0.5 * 1.360 + 0.070;
  bc.r0 = 0.460;
  bc.yr0[1] = wr_geom_rail_origin(g, WR_RIGHT);
  bc.yr0[0] = -wr_geom_rail_origin(g, WR_LEFT);
  bc.zc = 0.0;
  bc.rails = NULL;
  unsigned seed = 12345u;
  int compared = 0;
  double worst_pos = 0.0, worst_roll = 0.0, worst_dz = 0.0, worst_x = 0.0, worst_dr = 0.0;
  for (int trial = 0; trial < 14; ++trial) {
    double y = (urand(&seed) * 20.0 - 10.0) * 1e-3;
    double yaw = (urand(&seed) * 50.0 - 25.0) * 1e-3;
    if (trial < 2) {
      yaw = 0.0;
    }
    wr_geom_state st;
    wr_status s = wr_geom_solve(g, y, yaw, &st);
    if (s != WR_OK) {
      printf("     (y=%.3f mm yaw=%.2f mrad: status %d, skipped)\n", y * 1e3, yaw * 1e3, s);
      continue;
    }
    /* skip near-two-point positions: the minima are equal to within the
     * brute force's resolution there */
    int near2 = 0;
    for (int k = 0; k < 2; ++k) {
      if (st.n[k] > 1 && st.c[k][1].gap < 2e-6) {
        near2 = 1;
      }
    }
    if (near2) {
      printf("     (y=%.3f mm yaw=%.2f mrad: near two-point contact, skipped)\n", y * 1e3,
             yaw * 1e3);
      continue;
    }
    bf_min m[2];
    double roll = bf_roll(&bc, y, yaw, st.roll - 2e-4, st.roll + 2e-4, m);
    double zc_bf = 0.5 * (m[0].g + m[1].g); /* lowering by this closes both gaps */
    double dzc = st.zc - zc_bf;
    worst_roll = fmax(worst_roll, fabs(roll - st.roll));
    worst_dz = fmax(worst_dz, fabs(dzc));
    for (int k = 0; k < 2; ++k) {
      worst_pos = fmax(worst_pos, fabs(m[k].yw - st.c[k][0].y_wheel));
      worst_x = fmax(worst_x, fabs(m[k].x - st.c[k][0].x));
    }
    double dr_bf = m[0].zw - m[1].zw;
    /* delta_r tolerance: the brute force's position uncertainty (2e-5 m) times the profile slope */
    double slope = fmax(fabs(tan(st.c[0][0].angle)), fabs(tan(st.c[1][0].angle)));
    double tol_dr = 2e-5 * slope + 1e-8;
    worst_dr = fmax(worst_dr, fabs(dr_bf - st.delta_r) / tol_dr);
    compared++;
  }
  CHECK("brute force compared at >= 8 random positions", compared >= 8);
  CHECK_NEAR("max |roll - brute force| [rad] (bisection to 1e-10, grid gap error 1e-10 m)",
             worst_roll, 0.0, 1e-8);
  CHECK_NEAR("max |height - brute force| [m]", worst_dz, 0.0, 1e-8);
  CHECK_NEAR("max |contact y on wheel - brute force| [mm] (grid resolution ~0.02 mm)",
             worst_pos * 1e3, 0.0, 0.05);
  CHECK_NEAR("max |lead x - brute force| [mm] (theta grid 1e-5 rad x r)", worst_x * 1e3, 0.0, 0.05);
  CHECK_NEAR("max |delta_r - brute force| / (position tolerance x slope)", worst_dr, 0.0, 1.0);

  /* rail poses (wr_geom_set_rails): the brute force turns each wheel point
   * into its rail's frame by the full rotation; at the solved pose both
   * wheels must touch (minimum gap 0 on each side: a roll error d would open
   * one side and close the other by ~0.75 m x d) at the same points */
  {
    wr_geom *gp;
    wr_geom_alloc(w, w, r, r, NULL, NULL, &opt, &gp, &err);
    int posed = 0;
    double worst_gap = 0.0, worst_pp = 0.0, worst_px = 0.0;
    for (int trial = 0; trial < 8; ++trial) {
      wr_rail_pose rp[2];
      for (int k = 0; k < 2; ++k) {
        rp[k].y = (urand(&seed) * 4.0 - 2.0) * 1e-3;
        rp[k].z = (urand(&seed) * 4.0 - 2.0) * 1e-3;
        rp[k].roll = (urand(&seed) * 20.0 - 10.0) * 1e-3;
      }
      double y = (urand(&seed) * 16.0 - 8.0) * 1e-3, yaw = (urand(&seed) * 30.0 - 15.0) * 1e-3;
      wr_geom_state st;
      wr_geom_set_rails(gp, rp);
      if (wr_geom_solve(gp, y, yaw, &st) != WR_OK || (st.n[0] > 1 && st.c[0][1].gap < 2e-6) ||
          (st.n[1] > 1 && st.c[1][1].gap < 2e-6)) {
        continue; /* near two-point contact: the minima tie within the grid's resolution */
      }
      bc.zc = st.zc;
      bc.rails = rp;
      for (int k = 0; k < 2; ++k) {
        bf_min m = bf_side(&bc, k, y, yaw, st.roll);
        worst_gap = fmax(worst_gap, fabs(m.g));
        worst_pp = fmax(worst_pp, fabs(m.yw - st.c[k][0].y_wheel));
        worst_px = fmax(worst_px, fabs(m.x - st.c[k][0].x));
      }
      posed++;
    }
    bc.zc = 0.0;
    bc.rails = NULL;
    CHECK("rail poses: brute force compared at >= 5 random poses", posed >= 5);
    CHECK_NEAR("rail poses: brute-force minimum gap at the solved pose [m] (grid error 1e-10 m)",
               worst_gap, 0.0, 1e-9);
    CHECK_NEAR("rail poses: contact y on wheel - brute force [mm] (grid ~0.02 mm)", worst_pp * 1e3,
               0.0, 0.05);
    CHECK_NEAR("rail poses: lead x - brute force [mm]", worst_px * 1e3, 0.0, 0.05);
    wr_geom_free(gp);
  }

  /* mirror symmetry */
  double worst_mirror = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    double y = (urand(&seed) * 20.0 - 10.0) * 1e-3, yaw = (urand(&seed) * 50.0 - 25.0) * 1e-3;
    wr_geom_state a, b;
    wr_geom_solve(g, y, yaw, &a);
    wr_geom_solve(g, -y, -yaw, &b);
    double d = fabs(a.roll + b.roll) + fabs(a.zc - b.zc) + fabs(a.delta_r + b.delta_r);
    for (int k = 0; k < 2; ++k) {
      d += fabs(a.c[k][0].y_wheel - b.c[1 - k][0].y_wheel) +
           fabs(a.c[k][0].y_rail - b.c[1 - k][0].y_rail) +
           fabs(a.c[k][0].angle - b.c[1 - k][0].angle) * 1e-3 + fabs(a.c[k][0].x - b.c[1 - k][0].x);
    }
    worst_mirror = fmax(worst_mirror, d);
  }
  CHECK_NEAR("mirror symmetry (y, yaw) -> (-y, -yaw): sum of differences", worst_mirror, 0.0, 1e-9);

  /* continuity in y, and the jumps: scan with two step sizes; where the
   * contact moves by > 0.5 mm in one step, bisect to the y where it changes.
   * A genuine jump (the primary switches between two separate minima: the
   * position differs across an interval of ~1e-15 m) must be a two-point
   * contact there; a fast but continuous sweep (a minimum vanishing in the
   * concave throat) is not a jump. */
  double jumps[2][16];
  int nj[2] = {0, 0};
  const double steps[2] = {0.01e-3, 0.013e-3};
  double worst_cont = 0.0, worst_twopoint = 0.0;
  int nsweeps = 0;
  for (int pass = 0; pass < 2; ++pass) {
    wr_geom_state prev;
    wr_geom_solve(g, -0.0105, 0.0, &prev);
    for (double y = -0.0105 + steps[pass]; y <= 0.0105; y += steps[pass]) {
      wr_geom_state st;
      wr_geom_solve(g, y, 0.0, &st);
      double d = fabs(st.c[1][0].y_wheel - prev.c[1][0].y_wheel);
      if (d > 0.5e-3) {
        double a = y - steps[pass], b = y;
        wr_geom_state sa = prev, sb = st;
        for (int it = 0; it < 60 && b - a > 1e-15; ++it) {
          double mid = 0.5 * (a + b);
          wr_geom_state sm;
          wr_geom_solve(g, mid, 0.0, &sm);
          if (fabs(sm.c[1][0].y_wheel - sa.c[1][0].y_wheel) <
              fabs(sm.c[1][0].y_wheel - sb.c[1][0].y_wheel)) {
            a = mid;
            sa = sm;
          } else {
            b = mid;
            sb = sm;
          }
        }
        if (fabs(sa.c[1][0].y_wheel - sb.c[1][0].y_wheel) > 0.1e-3) {
          if (nj[pass] < 16) {
            jumps[pass][nj[pass]++] = 0.5 * (a + b);
          }
          /* two-point contact: on one side of the jump the other minimum touches too */
          double gap2 = INFINITY;
          for (int j = 1; j < sb.n[1]; ++j) {
            if (fabs(sb.c[1][j].y_wheel - sa.c[1][0].y_wheel) < 0.05e-3) {
              gap2 = fmin(gap2, sb.c[1][j].gap);
            }
          }
          worst_twopoint = fmax(worst_twopoint, gap2);
        } else {
          nsweeps++;
        }
      } else {
        worst_cont = fmax(worst_cont, d / steps[pass]);
      }
      prev = st;
    }
  }
  printf("     jumps at y =");
  for (int k = 0; k < nj[0]; ++k) {
    printf(" %.6f", jumps[0][k] * 1e3);
  }
  printf(" mm (%d fast continuous sweeps)\n", nsweeps);
  CHECK("jumps found in the sweep (S1002/UIC60 has them)", nj[0] > 0);
  CHECK_NEAR("at every jump the other contact touches too (two-point contact): max gap [mm]",
             worst_twopoint * 1e3, 0.0, 1e-6);
  double worst_loc = 0.0;
  int matched = 0;
  for (int k = 0; k < nj[1]; ++k) { /* every coarse-step jump is one of the fine-step jumps */
    double best = INFINITY;
    for (int j = 0; j < nj[0]; ++j) {
      best = fmin(best, fabs(jumps[1][k] - jumps[0][j]));
    }
    worst_loc = fmax(worst_loc, best);
    matched++;
  }
  CHECK("jumps found with the coarser step", matched > 0);
  CHECK_NEAR("jumps located consistently with two step sizes [mm]", worst_loc * 1e3, 0.0, 1e-9);
  CHECK("contact position continuous between jumps: |d y_wheel / d y| < 50", worst_cont < 50.0);

  /* the pose query reproduces the solve */
  {
    wr_geom_state st, sp;
    wr_geom_solve(g, 0.0043, -0.011, &st);
    wr_geom_at_pose(g, 0.0043, -0.011, st.zc, st.roll, 1e-3, &sp);
    CHECK_NEAR("at_pose at the solved pose: right primary gap [m]", sp.c[1][0].gap, 0.0, 1e-12);
    CHECK_NEAR("at_pose at the solved pose: left primary gap [m]", sp.c[0][0].gap, 0.0, 1e-12);
    CHECK_NEAR("at_pose: same contact point [m]", sp.c[1][0].y_wheel - st.c[1][0].y_wheel, 0.0,
               1e-10);
  }
  /* errors */
  {
    wr_geom_state st;
    CHECK_STATUS("non-finite y -> WR_EDOM", wr_geom_solve(g, NAN, 0.0, &st), WR_EDOM);
    CHECK("and NaN outputs", isnan(st.roll) && isnan(st.delta_r));
    CHECK_STATUS("wheel far off the rail -> WR_NOCONTACT", wr_geom_solve(g, 0.15, 0.0, &st),
                 WR_NOCONTACT);
    wr_geom *bad;
    CHECK_STATUS("rail given as wheel -> WR_EINVAL",
                 wr_geom_alloc(r, r, r, r, NULL, NULL, NULL, &bad, &err), WR_EINVAL);
    wr_track_params tr;
    wr_track_params_default(&tr);
    tr.gauge_depth = 0.045;
    CHECK_STATUS("no gauge point at 45 mm -> WR_EPROFILE",
                 wr_geom_alloc(w, w, r, r, NULL, &tr, NULL, &bad, &err), WR_EPROFILE);
    wr_track_params_default(&tr);
    tr.gauge = -1;
    CHECK_STATUS("negative gauge -> WR_EDOM",
                 wr_geom_alloc(w, w, r, r, NULL, &tr, NULL, &bad, &err), WR_EDOM);
  }
  free(bc.rail.y);
  free(bc.rail.z);
  wr_geom_free(g);
  wr_profile_free(w);
  wr_profile_free(r);
  return wr_test_done();
}
