/* test_flange.c -- the flange zone of each wheel's contact
 * (wr_geom_state.flange, wr_flange_zone): a wheelset on its flange tip or
 * beyond the derailment limit is reported, the centred and tread positions
 * are not.  S1002 / UIC60-MB generated, benchmark placement.
 *
 * Reference written here: the S1002 flank's steepest point from a fine
 * sampling of the wheel profile (0.01 mm, not the knots), whose angle is
 * the standard's 70 degree flange angle (EN 13715: the flank is a 70 degree
 * line between its roundings); a contact on the wheel beyond it (toward the
 * apex) must be at least WR_FLANGE_CLIMB, one short of it WR_FLANGE_NONE. */
#include <math.h>
#include <stdio.h>

#include "testutil.h"
#include "wheelrail/geometry.h"

#define DEG 3.14159265358979323846 /* pi: [rad] * 180 / DEG = [deg] */

/* The steepest point of the flank (y between the apex and 0) by fine sampling:
 * wheel-local y [m] and its inclination [rad]; the apex's y in *ya. */
static double steepest(const wr_profile *w, double *angle, double *ya) {
  double L = wr_profile_length(w), zmax = -INFINITY;
  *ya = NAN;
  for (double s = 0.0; s <= L; s += 1e-5) {
    wr_profile_point p;
    wr_profile_eval(w, s, &p);
    if (p.z > zmax) {
      zmax = p.z;
      *ya = p.y;
    }
  }
  double amax = -INFINITY, ys = NAN;
  for (double s = 0.0; s <= L; s += 1e-5) {
    wr_profile_point p;
    wr_profile_eval(w, s, &p);
    if (p.y > *ya && p.y < 0.0) {
      double o = p.ty < 0.0 ? -1.0 : 1.0;
      double a = atan2(-o * p.tz, o * p.ty);
      if (a > amax) {
        amax = a;
        ys = p.y;
      }
    }
  }
  *angle = amax;
  return ys;
}

int main(void) {
  wr_profile *w, *r;
  if (!wr_test_benchmark_profiles(&w, &r)) {
    return wr_test_done();
  }
  wr_geom *g = wr_test_benchmark_geom(w, r);
  if (!CHECK("geometry", g != NULL)) {
    return wr_test_done();
  }
  double a_steep, y_apex, y_steep = steepest(w, &a_steep, &y_apex);
  printf("     S1002 flank: steepest at y_w = %.3f mm, %.3f deg; apex at %.3f mm\n", y_steep * 1e3,
         a_steep * 180.0 / DEG, y_apex * 1e3);
  CHECK_NEAR("S1002 flange angle [deg] (EN 13715: 70)", a_steep * 180.0 / DEG, 70.0, 0.05);

  /* the lateral sweep 0 ... 60 mm: zones in order, each against the reference */
  int last = 0, ordered = 1, agree = 1, n_climb = 0, n_tip = 0, n_over = 0;
  for (int i = 0; i <= 60; ++i) {
    double y = i * 1e-3;
    wr_geom_state st;
    wr_status s = wr_geom_solve(g, y, 0.0, &st);
    if (wr_is_error(s) || st.n[WR_RIGHT] == 0) {
      continue;
    }
    int z = st.flange[WR_RIGHT];
    ordered = ordered && z >= last && st.flange[WR_LEFT] == WR_FLANGE_NONE;
    last = z;
    /* the reference: beyond the steepest point by 0.2 mm (a knot step) or more */
    double yw = st.c[WR_RIGHT][0].y_wheel;
    if (yw < y_steep - 0.2e-3) {
      agree = agree && z >= WR_FLANGE_CLIMB;
    } else if (yw > y_steep + 0.2e-3) {
      agree = agree && z == WR_FLANGE_NONE;
    }
    if (z >= WR_FLANGE_TIP) { /* the tip: inclined less than half the flange angle */
      double o = 0.0;
      wr_profile_point p;
      wr_profile_eval(w, st.c[WR_RIGHT][0].s_wheel, &p);
      o = p.ty < 0.0 ? -1.0 : 1.0;
      agree = agree && atan2(-o * p.tz, o * p.ty) < 0.5 * a_steep + 0.01;
    }
    if (z == WR_FLANGE_OVER) {
      agree = agree && yw < y_apex + 0.2e-3;
    }
    n_climb += z == WR_FLANGE_CLIMB;
    n_tip += z == WR_FLANGE_TIP;
    n_over += z == WR_FLANGE_OVER;
  }
  CHECK("zones rise monotonically with y (the left wheel stays on its tread)", ordered);
  CHECK("zones agree with the fine-sampled flank (steepest point, half angle, apex)", agree);
  CHECK("the sweep meets climbing, tip and over-the-apex positions",
        n_climb > 0 && n_tip > 0 && n_over > 0);

  /* the positions of the regression (tip, climb) */
  wr_geom_state st;
  wr_geom_solve(g, 0.0, 0.0, &st);
  CHECK("centred: no flange zone on either side",
        st.flange[0] == WR_FLANGE_NONE && st.flange[1] == WR_FLANGE_NONE);
  wr_geom_solve(g, 5e-3, -5e-3, &st);
  CHECK("y = 5 mm: flange root, not beyond the limit", st.flange[WR_RIGHT] == WR_FLANGE_NONE);
  wr_geom_solve(g, 9e-3, 0.0, &st);
  CHECK("y = 9 mm: past the flank's steepest point (climbing)",
        st.flange[WR_RIGHT] == WR_FLANGE_CLIMB);
  wr_status s40 = wr_geom_solve(g, 40e-3, 0.0, &st);
  CHECK("y = 40 mm: the geometry is valid (status WR_OK)", s40 == WR_OK);
  CHECK("y = 40 mm: the right wheel stands on its flange tip",
        st.flange[WR_RIGHT] == WR_FLANGE_TIP);
  wr_geom_solve(g, -40e-3, 0.0, &st);
  CHECK("y = -40 mm (mirror): the left wheel on its flange tip, the right on its tread",
        st.flange[WR_LEFT] == WR_FLANGE_TIP && st.flange[WR_RIGHT] == WR_FLANGE_NONE);
  wr_geom_solve(g, 40e-3, 10e-3, &st);
  CHECK("y = 40 mm, yaw 10 mrad: on the flange tip", st.flange[WR_RIGHT] == WR_FLANGE_TIP);
  wr_geom_state f;
  wr_geom_follow(g, &st, st.zc, st.roll, &f);
  CHECK("follow reports the zone too", f.flange[WR_RIGHT] == WR_FLANGE_TIP);
  wr_geom_at_pose(g, 40e-3, 10e-3, st.zc, st.roll, 1e-6, &f);
  CHECK("at_pose reports the zone too", f.flange[WR_RIGHT] == WR_FLANGE_TIP);
  wr_status sf = wr_geom_solve(g, 0.15, 0.0, &st);
  CHECK("wheel off the rail: WR_NOCONTACT and zone 0",
        sf == WR_NOCONTACT && st.flange[WR_LEFT] == 0 && st.flange[WR_RIGHT] == 0);

  wr_geom_free(g);
  wr_profile_free(w);
  wr_profile_free(r);
  return wr_test_done();
}
