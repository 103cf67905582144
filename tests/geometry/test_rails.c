/* test_rails.c -- the rail poses of wr_geom_set_rails (each rail displaced
 * and rolled relative to its nominal placement), checked against
 * equivalent problems the solver already handles (docs/geometry.md sec. 7):
 *  - both rails displaced laterally by d: the wheelset displaced by -d;
 *  - both rails displaced vertically by h: the centre height shifts by h;
 *  - both rails rolled by a about the track centre: the wheelset turned by
 *    -a about it (exact at a prescribed pose; to solver tolerance in a solve);
 *  - one rail displaced laterally: a wr_geom allocated with the gauge
 *    changed by that amount, the wheelset shifted by half of it;
 *  - rolled rails: a wr_geom allocated with the rail profiles rotated
 *    (wr_track_params.rail_rotation), contacts and strips;
 *  - mirror symmetry; warm start along moving rails = fresh solves;
 *    follow and strips use the state's rails; the error paths.
 * S1002 / UIC60-MB generated, benchmark placement, max_gap 1 mm. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "testutil.h"
#include "wheelrail/geometry.h"

static wr_profile *w, *r;

static wr_geom *make(const wr_track_params *tr) {
  wr_geom_options go;
  wr_geom_options_default(&go);
  go.max_gap = 1e-3;
  wr_geom *g = NULL;
  wr_error err;
  if (wr_geom_alloc(w, w, r, r, NULL, tr, &go, &g, &err) != WR_OK) {
    return NULL;
  }
  return g;
}

static wr_geom *make_posed(const wr_rail_pose p[2]) {
  wr_geom *g = make(NULL);
  if (g != NULL && wr_geom_set_rails(g, p) != WR_OK) {
    wr_geom_free(g);
    return NULL;
  }
  return g;
}

/* The test positions: (y, yaw) on tread and flange, with and without yaw. */
enum { NPOS = 6 };
static const double pos_y[NPOS] = {0.0, 2.0e-3, -3.5e-3, 5.5e-3, 7.0e-3, -8.0e-3};
static const double pos_yaw[NPOS] = {0.0, 0.0, 4.0e-3, -6.0e-3, 0.0, 9.0e-3};

enum { CD_ALL = 0, CD_PRIMARY = 1, CD_NO_RAIL_LOCAL = 2 };

/* Largest difference between the contacts of a and b (flags CD_*: only the
 * primary ones, without the rail's local coordinates): wheel and rail
 * points, angles, radii, leads, and the track points after subtracting
 * (dy, dz) and angle after subtracting dangle; all: the counts and gaps too. */
static double contacts_diff(const wr_geom_state *a, const wr_geom_state *b, const double dy[2],
                            const double dz[2], const double dangle[2], int flags) {
  int primary = flags & CD_PRIMARY;
  double d = 0.0;
  for (int k = 0; k < 2; ++k) {
    int n = primary ? 1 : a->n[k];
    if (!primary && a->n[k] != b->n[k]) {
      return INFINITY;
    }
    for (int j = 0; j < n; ++j) {
      const wr_contact_point *p = &a->c[k][j], *q = &b->c[k][j];
      d = fmax(d, fabs(p->y_wheel - q->y_wheel));
      d = fmax(d, fabs(p->z_wheel - q->z_wheel));
      if (!(flags & CD_NO_RAIL_LOCAL)) {
        d = fmax(d, fabs(p->y_rail - q->y_rail));
        d = fmax(d, fabs(p->z_rail - q->z_rail));
      }
      d = fmax(d, fabs(p->rolling_radius - q->rolling_radius));
      d = fmax(d, fabs(p->x - q->x));
      d = fmax(d, fabs(p->y_track - q->y_track - dy[k]));
      d = fmax(d, fabs(p->z_track - q->z_track - dz[k]));
      d = fmax(d, 1e-3 * fabs(p->angle - q->angle - dangle[k]));
      if (!primary) {
        d = fmax(d, fabs(p->gap - q->gap));
      }
    }
  }
  return d;
}

/* (1) both rails displaced laterally by d == the wheelset displaced by -d */
static void lateral_both(void) {
  const double d = 1.7e-3;
  wr_rail_pose p[2] = {{d, 0.0, 0.0}, {d, 0.0, 0.0}};
  wr_geom *ga = make_posed(p), *gb = make(NULL);
  if (!CHECK("geometries for the lateral shift", ga != NULL && gb != NULL)) {
    return;
  }
  double worst = 0.0, worst_pose = 0.0;
  const double dy[2] = {d, d}, dz[2] = {0.0, 0.0}, da[2] = {0.0, 0.0};
  for (int i = 0; i < NPOS; ++i) {
    wr_geom_state a, b;
    wr_status sa = wr_geom_solve(ga, pos_y[i], pos_yaw[i], &a);
    wr_status sb = wr_geom_solve(gb, pos_y[i] - d, pos_yaw[i], &b);
    CHECK_STATUS("lateral shift: same status", sa, sb);
    worst_pose =
        fmax(worst_pose, fabs(a.roll - b.roll) + fabs(a.zc - b.zc) + fabs(a.delta_r - b.delta_r));
    worst = fmax(worst, contacts_diff(&a, &b, dy, dz, da, CD_ALL));
    CHECK("lateral shift: the state records the rails", a.rails[1].y == d && b.rails[1].y == 0.0);
  }
  CHECK_NEAR("rails +d == wheelset -d: roll, zc, delta_r (same arithmetic)", worst_pose, 0.0,
             1e-14);
  CHECK_NEAR("rails +d == wheelset -d: contacts, track points shifted by d [m]", worst, 0.0, 1e-14);
  wr_geom_free(ga);
  wr_geom_free(gb);
}

/* (2) both rails displaced vertically by h: zc shifts by h */
static void vertical_both(void) {
  const double h = 2.3e-3;
  wr_rail_pose p[2] = {{0.0, h, 0.0}, {0.0, h, 0.0}};
  wr_geom *ga = make_posed(p), *gb = make(NULL);
  if (!CHECK("geometries for the vertical shift", ga != NULL && gb != NULL)) {
    return;
  }
  double worst = 0.0, worst_roll = 0.0, worst_zc = 0.0;
  const double dy[2] = {0.0, 0.0}, dz[2] = {h, h}, da[2] = {0.0, 0.0};
  for (int i = 0; i < NPOS; ++i) {
    wr_geom_state a, b;
    wr_geom_solve(ga, pos_y[i], pos_yaw[i], &a);
    wr_geom_solve(gb, pos_y[i], pos_yaw[i], &b);
    worst_roll = fmax(worst_roll, fabs(a.roll - b.roll));
    worst_zc = fmax(worst_zc, fabs(a.zc - b.zc - h));
    worst = fmax(worst, contacts_diff(&a, &b, dy, dz, da, CD_ALL));
  }
  /* the same problem up to the rounding of gaps shifted by h (1e-15 m) */
  CHECK_NEAR("rails lowered by h: roll unchanged [rad]", worst_roll, 0.0, 1e-11);
  CHECK_NEAR("rails lowered by h: zc - zc_nominal - h [m]", worst_zc, 0.0, 1e-12);
  CHECK_NEAR("rails lowered by h: contacts, track z shifted by h [m]", worst, 0.0, 1e-9);
  wr_geom_free(ga);
  wr_geom_free(gb);
}

/* The rail poses of the track turned by a about its centre line (y = z = 0). */
static void track_turned(const wr_geom *g, double a, wr_rail_pose p[2]) {
  for (int k = 0; k < 2; ++k) {
    double yo = wr_geom_rail_origin(g, k); /* the origin at (yo, 0) goes to rot(a) (yo, 0) */
    p[k].y = yo * cos(a) - yo;
    p[k].z = yo * sin(a);
    p[k].roll = a;
  }
}

/* (3) both rails rolled by a about the track centre == the wheelset turned by -a */
static void roll_both(void) {
  const double a =
      25.0e-3; /* beyond the roll bracket of the nominal track (30 mrad) with the wheelset roll */
  wr_geom *gb = make(NULL);
  if (!CHECK("geometry for the track roll", gb != NULL)) {
    return;
  }
  wr_rail_pose p[2];
  track_turned(gb, a, p);
  wr_geom *ga = make_posed(p);
  if (!CHECK("track roll: rails set", ga != NULL)) {
    wr_geom_free(gb);
    return;
  }
  /* at a prescribed pose: the wheelset's centre and roll turned back by -a */
  double worst_at = 0.0;
  const double zc0 = wr_geom_zc0(gb);
  for (int i = 0; i < NPOS; ++i) {
    double y = pos_y[i], zc = zc0 - 0.1e-3, roll = a - 1e-3 * pos_y[i] / 8e-3;
    wr_geom_state s1, s2;
    wr_geom_at_pose(ga, y, pos_yaw[i], zc, roll, 1e-3, &s1);
    double yb = y * cos(a) + zc * sin(a), zb = -y * sin(a) + zc * cos(a);
    wr_geom_at_pose(gb, yb, pos_yaw[i], zb, roll - a, 1e-3, &s2);
    /* track points: rot(a) of the nominal ones; angles: each rail's angle
     * changes by -roll on the right, +roll on the left (the side-local roll) */
    double dy[2], dz[2], da[2] = {a, -a};
    for (int k = 0; k < 2; ++k) {
      dy[k] = 0.0;
      dz[k] = 0.0;
      if (s1.n[k] > 0 && s2.n[k] > 0) {
        double yt = s2.c[k][0].y_track, zt = s2.c[k][0].z_track;
        dy[k] = yt * cos(a) - zt * sin(a) - yt;
        dz[k] = yt * sin(a) + zt * cos(a) - zt;
      }
    }
    worst_at = fmax(worst_at, contacts_diff(&s1, &s2, dy, dz, da, CD_PRIMARY));
    for (int k = 0; k < 2; ++k) {
      if (s1.n[k] > 0) {
        worst_at = fmax(worst_at, fabs(s1.c[k][0].gap - s2.c[k][0].gap));
        worst_at = fmax(worst_at, fabs(s1.c[k][0].dgap_droll - s2.c[k][0].dgap_droll));
      }
    }
  }
  CHECK_NEAR("track turned by a, wheelset at a pose == wheelset turned by -a (rounding) [m]",
             worst_at, 0.0, 1e-12);
  /* in a solve: the wheelset's y is prescribed in the track frame, so the
   * equivalent nominal solve is at y' = (rot(-a) (y, zc))_y, found from the
   * solved height; roll and height then agree to the solver's tolerance */
  double worst_roll = 0.0, worst_zc = 0.0, worst_c = 0.0;
  for (int i = 0; i < NPOS; ++i) {
    wr_geom_state s1, s2;
    if (wr_geom_solve(ga, pos_y[i], pos_yaw[i], &s1) > WR_EDGE) {
      CHECK("track roll: solve", 0);
      continue;
    }
    double yb = pos_y[i] * cos(a) + s1.zc * sin(a), zb = -pos_y[i] * sin(a) + s1.zc * cos(a);
    wr_geom_solve(gb, yb, pos_yaw[i], &s2);
    worst_roll = fmax(worst_roll, fabs(s1.roll - a - s2.roll));
    worst_zc = fmax(worst_zc, fabs(zb - s2.zc));
    for (int k = 0; k < 2; ++k) {
      worst_c = fmax(worst_c, fabs(s1.c[k][0].y_wheel - s2.c[k][0].y_wheel));
      worst_c = fmax(worst_c, fabs(s1.c[k][0].y_rail - s2.c[k][0].y_rail));
    }
  }
  CHECK_NEAR("track turned by a: solved roll - a == nominal roll [rad]", worst_roll, 0.0, 1e-9);
  CHECK_NEAR("track turned by a: solved height turned back == nominal height [m]", worst_zc, 0.0,
             1e-10);
  CHECK_NEAR("track turned by a: contact points on wheel and rail [m]", worst_c, 0.0, 1e-9);
  wr_geom_free(ga);
  wr_geom_free(gb);
}

/* (4) one rail displaced laterally by e: a geometry with gauge + e and the
 * wheelset shifted by e / 2 toward that rail */
static void one_rail_gauge(void) {
  const double e = 2.0e-3;
  wr_track_params tr;
  wr_track_params_default(&tr);
  tr.gauge += e;
  wr_geom *gw = make(&tr);
  if (!CHECK("geometry with the gauge widened", gw != NULL)) {
    return;
  }
  double worst_roll = 0.0, worst_zc = 0.0, worst_c = 0.0;
  for (int side = 0; side < 2; ++side) {
    double s = side == WR_RIGHT ? 1.0 : -1.0; /* the rail moves outward */
    wr_rail_pose p[2] = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
    p[side].y = s * e;
    wr_geom *ga = make_posed(p);
    if (!CHECK("one rail displaced", ga != NULL)) {
      continue;
    }
    const double dy[2] = {0.5 * s * e, 0.5 * s * e}, dz[2] = {0.0, 0.0}, da[2] = {0.0, 0.0};
    for (int i = 0; i < NPOS; ++i) {
      wr_geom_state a, b;
      wr_geom_solve(ga, pos_y[i], pos_yaw[i], &a);
      wr_geom_solve(gw, pos_y[i] - 0.5 * s * e, pos_yaw[i], &b);
      worst_roll = fmax(worst_roll, fabs(a.roll - b.roll));
      worst_zc = fmax(worst_zc, fabs(a.zc - b.zc));
      worst_c = fmax(worst_c, contacts_diff(&a, &b, dy, dz, da, CD_PRIMARY));
    }
    wr_geom_free(ga);
  }
  CHECK_NEAR("one rail out by e == gauge + e (roll, solver tolerance) [rad]", worst_roll, 0.0,
             1e-10);
  CHECK_NEAR("one rail out by e == gauge + e (height) [m]", worst_zc, 0.0, 1e-11);
  CHECK_NEAR("one rail out by e == gauge + e (contacts; track y by e/2) [m]", worst_c, 0.0, 1e-9);
  wr_geom_free(gw);
}

/* The rail poses that put a nominal geometry's rails where a geometry
 * allocated with rail_rotation = rot puts them: the rotation (side-local
 * roll -rot, i.e. track roll -rot on the right, +rot on the left), then the
 * shift of the rotated rail's highest point to its origin and of the gauge
 * point to gauge / 2. */
static int rotation_poses(const wr_geom *gn, const wr_geom *gr, double rot, wr_rail_pose p[2]) {
  for (int k = 0; k < 2; ++k) {
    double sign = k == WR_RIGHT ? 1.0 : -1.0;
    wr_profile *t;
    wr_error err;
    if (wr_profile_transform(wr_geom_rail(gn, k), rot, 0.0, 0.0, &t, &err) != WR_OK) {
      return -1;
    }
    double hy, hz;
    wr_profile_highest(t, NULL, &hy, &hz);
    wr_profile_free(t);
    double yr0 = sign * wr_geom_rail_origin(gn, k), yr0r = sign * wr_geom_rail_origin(gr, k);
    p[k].y = sign * (yr0r - hy - yr0);
    p[k].z = -hz;
    p[k].roll = -sign * rot;
  }
  return 0;
}

/* (5) rolled rails == a geometry allocated with the rail profiles rotated */
static void roll_vs_rotation(void) {
  wr_strips sa_, sb_; /* heap storage of our own, WR_STRIPS_MAX strips */
  double *sab = wr_test_strips_storage(&sa_, WR_STRIPS_MAX);
  double *sbb = wr_test_strips_storage(&sb_, WR_STRIPS_MAX);
  const double rot = 20.0e-3;
  wr_track_params tr;
  wr_track_params_default(&tr);
  tr.rail_rotation = rot;
  wr_geom *gr = make(&tr), *gn = make(NULL);
  wr_rail_pose p[2];
  if (!CHECK("geometry with rotated rails", gr != NULL && gn != NULL) ||
      !CHECK("rail poses of the rotation", rotation_poses(gn, gr, rot, p) == 0) ||
      !CHECK_STATUS("set the rails", wr_geom_set_rails(gn, p), WR_OK)) {
    wr_geom_free(gr);
    wr_geom_free(gn);
    free(sab);
    free(sbb);
    return;
  }
  printf("     rail poses: right y %.6f mm z %.6f mm roll %.3f mrad\n", p[1].y * 1e3, p[1].z * 1e3,
         p[1].roll * 1e3);
  double worst_roll = 0.0, worst_zc = 0.0, worst_c = 0.0, worst_strip = 0.0;
  int nstrips = 0;
  for (int i = 0; i < NPOS; ++i) {
    wr_geom_state a, b;
    wr_status sa = wr_geom_solve(gn, pos_y[i], pos_yaw[i], &a);
    wr_status sb = wr_geom_solve(gr, pos_y[i], pos_yaw[i], &b);
    CHECK_STATUS("rolled rails vs rotated profiles: same status", sa, sb);
    worst_roll = fmax(worst_roll, fabs(a.roll - b.roll));
    worst_zc = fmax(worst_zc, fabs(a.zc - b.zc));
    const double dy[2] = {0.0, 0.0}, dz[2] = {0.0, 0.0}, da[2] = {0.0, 0.0};
    /* the rail points in their local systems differ by the placement; on the track they agree */
    worst_c = fmax(worst_c, contacts_diff(&a, &b, dy, dz, da, CD_PRIMARY | CD_NO_RAIL_LOCAL));
    for (int k = 0; k < 2; ++k) {
      if (wr_geom_strips(gn, &a, k, 0, 0.1e-3, 1e-4, 0.03, &sa_) == WR_OK &&
          wr_geom_strips(gr, &b, k, 0, 0.1e-3, 1e-4, 0.03, &sb_) == WR_OK) {
        int n = sa_.n < sb_.n ? sa_.n : sb_.n;
        for (int m = 0; m < n; ++m) {
          int mb = m - sa_.iref + sb_.iref;
          if (mb < 0 || mb >= sb_.n) {
            continue;
          }
          worst_strip = fmax(worst_strip, fabs(sa_.h[m] - sb_.h[mb]));
          worst_strip = fmax(worst_strip, 1e-3 * fabs(sa_.ang[m] - sb_.ang[mb]));
          worst_strip = fmax(worst_strip, fabs(sa_.u[m] - sb_.u[mb]));
          nstrips++;
        }
      }
    }
  }
  CHECK_NEAR("rolled rails == rotated rail profiles: roll [rad]", worst_roll, 0.0, 1e-10);
  CHECK_NEAR("rolled rails == rotated rail profiles: height [m]", worst_zc, 0.0, 1e-11);
  CHECK_NEAR("rolled rails == rotated rail profiles: primary contacts on wheel, track, angle [m]",
             worst_c, 0.0, 1e-9);
  CHECK("strips compared", nstrips > 100);
  CHECK_NEAR("rolled rails == rotated rail profiles: strips' gap, angle, u [m]", worst_strip, 0.0,
             1e-9);
  wr_geom_free(gr);
  wr_geom_free(gn);
  free(sab);
  free(sbb);
}

/* (6) mirror symmetry: rails and wheelset mirrored swap the sides */
static void mirror(void) {
  wr_rail_pose p[2] = {{0.8e-3, 1.1e-3, 3.0e-3}, {-0.4e-3, -0.6e-3, -5.0e-3}};
  wr_rail_pose q[2] = {{-p[1].y, p[1].z, -p[1].roll}, {-p[0].y, p[0].z, -p[0].roll}};
  wr_geom *ga = make_posed(p), *gb = make_posed(q);
  if (!CHECK("mirrored rail poses set", ga != NULL && gb != NULL)) {
    wr_geom_free(ga);
    wr_geom_free(gb);
    return;
  }
  double worst = 0.0;
  for (int i = 0; i < NPOS; ++i) {
    wr_geom_state a, b;
    wr_geom_solve(ga, pos_y[i], pos_yaw[i], &a);
    wr_geom_solve(gb, -pos_y[i], -pos_yaw[i], &b);
    double d = fabs(a.roll + b.roll) + fabs(a.zc - b.zc) + fabs(a.delta_r + b.delta_r);
    for (int k = 0; k < 2; ++k) {
      const wr_contact_point *x = &a.c[k][0], *y = &b.c[1 - k][0];
      d += fabs(x->y_wheel - y->y_wheel) + fabs(x->y_rail - y->y_rail) +
           fabs(x->y_track + y->y_track) + fabs(x->z_track - y->z_track) +
           1e-3 * fabs(x->angle - y->angle) + fabs(x->x - y->x);
    }
    worst = fmax(worst, d);
  }
  CHECK_NEAR("mirror symmetry with rail poses: sum of differences", worst, 0.0, 1e-9);
  wr_geom_free(ga);
  wr_geom_free(gb);
}

/* (7) a time integration: the rails move under the wheelset at every step;
 * the warm-started solves equal fresh ones */
static void moving_rails(void) {
  wr_geom *g = make(NULL);
  if (!CHECK("geometry for moving rails", g != NULL)) {
    return;
  }
  double worst = 0.0;
  int steps = 0;
  for (int i = 0; i < 40; ++i) {
    double t = 0.05 * i;
    wr_rail_pose p[2] = {{0.6e-3 * sin(3.1 * t), 1.0e-3 * sin(2.3 * t), 4e-3 * sin(1.7 * t)},
                         {0.4e-3 * cos(2.7 * t), -0.8e-3 * cos(1.9 * t), -3e-3 * cos(2.9 * t)}};
    double y = 6e-3 * sin(1.3 * t), yaw = 3e-3 * cos(1.1 * t);
    wr_geom_set_rails(g, p);
    wr_geom *f = make_posed(p);
    if (f == NULL) {
      CHECK("fresh geometry", 0);
      break;
    }
    wr_geom_state a, b;
    wr_status sa = wr_geom_solve(g, y, yaw, &a), sb = wr_geom_solve(f, y, yaw, &b);
    if (sa <= WR_EDGE && sb <= WR_EDGE) {
      worst = fmax(worst, fabs(a.roll - b.roll) + fabs(a.zc - b.zc));
      for (int k = 0; k < 2; ++k) {
        worst = fmax(worst, fabs(a.c[k][0].y_wheel - b.c[k][0].y_wheel));
      }
      steps++;
    }
    wr_geom_free(f);
  }
  CHECK("moving rails: 40 steps solved", steps == 40);
  CHECK_NEAR("moving rails: warm start == fresh solve (roll, zc, contact) ", worst, 0.0, 1e-9);
  wr_geom_free(g);
}

/* (8) follow and strips take the state's rails, not the current ones */
static void state_rails(void) {
  wr_rail_pose p[2] = {{0.5e-3, 0.3e-3, 2e-3}, {-0.2e-3, 0.7e-3, -4e-3}};
  wr_geom *g = make_posed(p);
  if (!CHECK("geometry for follow", g != NULL)) {
    return;
  }
  wr_geom_state st, fo;
  wr_geom_solve(g, 3e-3, -2e-3, &st);
  wr_strips s1, s2, s3; /* heap storage of our own */
  double *b1 = wr_test_strips_storage(&s1, WR_STRIPS_MAX);
  double *b2 = wr_test_strips_storage(&s2, WR_STRIPS_MAX);
  enum { SMALL = 21 };
  double b3[WR_STRIPS_BUFLEN(SMALL)]; /* or on the stack: a small capacity */
  wr_strips_init(&s3, SMALL, b3);
  wr_status a1 = wr_geom_strips(g, &st, WR_RIGHT, 0, 0.1e-3, 1e-4, 0.03, &s1);
  wr_status a3 = wr_geom_strips(g, &st, WR_RIGHT, 0, 0.1e-3, 1e-4, 0.03, &s3);
  wr_geom_set_rails(g, NULL);
  wr_status a2 = wr_geom_strips(g, &st, WR_RIGHT, 0, 0.1e-3, 1e-4, 0.03, &s2);
  CHECK("strips: the state's rails after the rails were reset",
        a1 == a2 && s1.n == s2.n && memcmp(s1.h, s2.h, (size_t)s1.n * sizeof s1.h[0]) == 0);
  /* capacity 21: the march stops 10 strips either side of the reference
   * (WR_ERANGE), each strip the same as with room for 512 */
  int same = a3 == WR_ERANGE && s3.n == SMALL && s3.iref == SMALL / 2 && s1.iref >= SMALL / 2 &&
             s1.n - s1.iref > SMALL / 2;
  for (int m = 0; same && m < s3.n; ++m) {
    int m1 = m - s3.iref + s1.iref;
    same = s3.u[m] == s1.u[m1] && s3.h[m] == s1.h[m1] && s3.ax[m] == s1.ax[m1] &&
           s3.xc[m] == s1.xc[m1] && s3.r[m] == s1.r[m1] && s3.ang[m] == s1.ang[m1] &&
           s3.wslope[m] == s1.wslope[m1];
  }
  CHECK("strips at capacity 21: WR_ERANGE, the middle 21 of the strips of capacity 512", same);
  free(b1);
  free(b2);
  wr_geom_follow(g, &st, st.zc, st.roll, &fo);
  double d = 0.0;
  for (int k = 0; k < 2; ++k) {
    d = fmax(d, fabs(fo.c[k][0].gap));
    d = fmax(d, fabs(fo.c[k][0].y_wheel - st.c[k][0].y_wheel));
    d = fmax(d, fabs(fo.c[k][0].y_track - st.c[k][0].y_track));
  }
  CHECK_NEAR("follow at the solved pose after the rails were reset: same contacts [m]", d, 0.0,
             1e-10);
  CHECK("follow keeps the state's rails", fo.rails[1].roll == p[1].roll);
  wr_geom_free(g);
}

static void errors(void) {
  wr_geom *g = make(NULL);
  if (!CHECK("geometry for the error paths", g != NULL)) {
    return;
  }
  wr_rail_pose ok[2] = {{1e-3, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  wr_rail_pose bad[2] = {{0.0, 0.0, 0.0}, {0.0, NAN, 0.0}};
  wr_rail_pose far[2] = {{0.0, 0.0, 0.5}, {0.0, 0.0, 0.0}};
  wr_rail_pose cur[2];
  CHECK_STATUS("set rails", wr_geom_set_rails(g, ok), WR_OK);
  CHECK_STATUS("a NaN rail pose -> WR_EDOM", wr_geom_set_rails(g, bad), WR_EDOM);
  CHECK_STATUS("a rail rolled 0.5 rad -> WR_EDOM", wr_geom_set_rails(g, far), WR_EDOM);
  wr_geom_get_rails(g, cur);
  CHECK("after WR_EDOM the rails are as they were", cur[0].y == 1e-3 && cur[1].z == 0.0);
  CHECK_STATUS("set rails on NULL -> WR_EINVAL", wr_geom_set_rails(NULL, ok), WR_EINVAL);
  wr_geom_state st;
  double spb[WR_STRIPS_BUFLEN(8)];
  wr_strips sp, none = {0}; /* none: no storage */
  wr_strips_init(&sp, 8, spb);
  CHECK_STATUS("solve NULL geometry -> WR_EINVAL", wr_geom_solve(NULL, 0.0, 0.0, &st), WR_EINVAL);
  CHECK_STATUS("solve NULL state -> WR_EINVAL", wr_geom_solve(g, 0.0, 0.0, NULL), WR_EINVAL);
  CHECK_STATUS("at_pose NULL -> WR_EINVAL", wr_geom_at_pose(NULL, 0, 0, 0, 0, 0, &st), WR_EINVAL);
  CHECK_STATUS("follow NULL -> WR_EINVAL", wr_geom_follow(g, NULL, 0.0, 0.0, &st), WR_EINVAL);
  CHECK_STATUS("strips NULL -> WR_EINVAL", wr_geom_strips(g, NULL, 0, 0, 1e-4, 1e-4, 0.03, &sp),
               WR_EINVAL);
  wr_geom_solve(g, 0.0, 0.0, &st);
  CHECK_STATUS("strips without storage (capacity 0) -> WR_ERANGE, n = 0",
               wr_geom_strips(g, &st, WR_RIGHT, 0, 1e-4, 1e-4, 0.03, &none), WR_ERANGE);
  CHECK("... n = 0", none.n == 0);
  wr_geom *out;
  wr_error err;
  CHECK_STATUS("alloc with NULL out -> WR_EINVAL",
               wr_geom_alloc(w, w, r, r, NULL, NULL, NULL, NULL, &err), WR_EINVAL);
  CHECK_STATUS("alloc with a NULL profile -> WR_EINVAL",
               wr_geom_alloc(w, NULL, r, r, NULL, NULL, NULL, &out, &err), WR_EINVAL);
  CHECK("getters of a NULL geometry: NaN and NULL",
        isnan(wr_geom_zc0(NULL)) && isnan(wr_geom_rail_origin(g, 2)) &&
            wr_geom_rail(NULL, WR_LEFT) == NULL && wr_geom_wheel(g, -1) == NULL);
  wr_geom_free(g);
}

int main(void) {
  if (!wr_test_benchmark_profiles(&w, &r)) {
    return wr_test_done();
  }
  lateral_both();
  vertical_both();
  roll_both();
  one_rail_gauge();
  roll_vs_rotation();
  mirror();
  moving_rails();
  state_rails();
  errors();
  wr_profile_free(w);
  wr_profile_free(r);
  return wr_test_done();
}
