/* test_wrforce.c -- the wheel-rail force element (wheelrail/wrforce.h) on
 * S1002 / UIC60-MB generated, benchmark wheelset and track, E = 2.1e11 Pa,
 * nu = 0.28, mu = 0.3.
 *
 *  - errors: NULL arguments (WR_EINVAL), exact models (WR_EUNSUP), options and
 *    inputs out of range (WR_EDOM), evaluation before a normal problem
 *    (WR_EINVAL), rail poses out of range (WR_EDOM);
 *  - the loaded wheelset reproduced: at the equilibrium pose of wr_load_solve
 *    (20 kN, multi-Hertz and semi-Hertz; tread, two-point and flange
 *    positions) the element's normal forces are wr_load's and their vertical
 *    components carry W (to 1e-5 W: the element samples the strips at the
 *    pose itself, wr_load moves them from within 5 um of it, 2e-6 W), and
 *    with the free-rolling spin of wr_rolling_solve (FASTSIM, 2 m/s) its creep
 *    forces are wr_rolling's (1e-5 mu W); the loaded mode gives wr_load's
 *    forces (1e-8 W: the equilibrium's warm start differs with the history);
 *  - equilibrium of the element: the forces on the wheelset equal and
 *    opposite to the sum over the rails, and the moments about the wheelset's
 *    centre balanced with the rails' moments transferred to it (1e-9 W);
 *  - mirror symmetry: (y, yaw, roll, lateral and yaw velocities) -> their
 *    negatives gives the mirrored forces (Fx, -Fy, Fz) and moments
 *    (-Mx, My, -Mz), the wheels swapped;
 *  - rails: a common offset of both rails equals the opposite offset of the
 *    wheelset (positions shifted); a rail moving laterally with the wheelset
 *    gives the creepages of both at rest;
 *  - any rail poses (multi-Hertz and semi-Hertz): both rails turned by 8 mrad
 *    about the track centre equal the wheelset turned back, every force,
 *    moment, point and normal turned (to 5e-12 W, 4e-15 m); the right rail
 *    moved out by e equals a track of gauge + e (the wheelset e / 2 to the
 *    left there); mirrored rail poses and velocities give the mirrored
 *    forces; the forces and moments on wheelset and rails balance with the
 *    rails moved and rolled; both rails moving down at vz give the creepages
 *    of the wheelset moving up at vz; the loaded mode on a rail moved out
 *    equals the wider gauge (height and roll to 1e-12);
 *  - the hunting profile provider (wr_hunting_contact_profile, 99 kN, equal
 *    wheel loads, FASTSIM 12 x 12 midpoint, 30 m/s): its lateral force
 *    reproduced to 1e-12, its yaw moment up to the right wheels' spin moments,
 *    which the provider takes with the opposite sign (docs/wheelset.md). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "testutil.h"
#include "wheelrail/fastsim.h"
#include "wheelrail/hunting.h"
#include "wheelrail/load.h"
#include "wheelrail/rolling.h"
#include "wheelrail/wrforce.h"

static wr_profile *wp, *rp;
static wr_material mat;
static const double W = 20e3, V = 2.0, MU = 0.3;

static wr_wrforce *make(wr_normal_model nm, wr_creep_model cm) {
  wr_wrforce_options o;
  wr_wrforce_options_default(&o);
  o.normal.model = nm;
  o.normal.load = W;
  o.mu = MU;
  wr_creep_opts_init(&o.creep, cm);
  wr_wrforce *F = NULL;
  wr_error err;
  wr_status st = wr_wrforce_alloc(wp, wp, rp, rp, NULL, NULL, &mat, &o, &F, &err);
  CHECK_STATUS("alloc", st, WR_OK);
  return F;
}

static double norm3(const double a[3]) {
  return sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

static void cross(const double a[3], const double b[3], double o[3]) {
  o[0] = a[1] * b[2] - a[2] * b[1];
  o[1] = a[2] * b[0] - a[0] * b[2];
  o[2] = a[0] * b[1] - a[1] * b[0];
}

/* |forces on wheelset + rails| and |moment balance about the centre|, the
 * rails' reference points moved by their poses rails (NULL: nominal) */
static void balance(const wr_wrforce *F, const wr_rail_pose *rails, const wr_wrforce_result *r,
                    double *df, double *dm) {
  const wr_ws_pose *p = wr_wrforce_pose(F);
  double f[3], m[3];
  for (int i = 0; i < 3; ++i) {
    f[i] = r->force[i] + r->rail_force[0][i] + r->rail_force[1][i];
    m[i] = r->moment[i];
  }
  for (int side = 0; side < 2; ++side) {
    /* the rail's reference point relative to the centre */
    double ry = rails != NULL ? rails[side].y : 0.0, rz = rails != NULL ? rails[side].z : 0.0;
    double d[3] = {0.0, wr_geom_rail_origin(wr_wrforce_geom((wr_wrforce *)F), side) + ry - p->y,
                   rz - p->z},
           dxF[3];
    cross(d, r->rail_force[side], dxF);
    for (int i = 0; i < 3; ++i) {
      m[i] += r->rail_moment[side][i] + dxF[i];
    }
  }
  *df = norm3(f);
  *dm = norm3(m);
}

/* (y, z) of a turned by phi about x: the track's rotation of a roll phi */
static void rot_x(double phi, const double a[3], double out[3]) {
  double c = cos(phi), s = sin(phi), y = a[1], z = a[2];
  out[0] = a[0];
  out[1] = c * y - s * z;
  out[2] = s * y + c * z;
}

/* max of |a - rot(phi) b| / W over the resultants (on the wheelset and on
 * each rail), of the normal forces' differences / W and of the creepages'
 * (spin times 0.46 m); the contact counts checked */
static double rot_diff(const wr_wrforce_result *a, const wr_wrforce_result *b, double phi) {
  const double *va[6] = {a->force,         a->moment,         a->rail_force[0],
                         a->rail_force[1], a->rail_moment[0], a->rail_moment[1]};
  const double *vb[6] = {b->force,         b->moment,         b->rail_force[0],
                         b->rail_force[1], b->rail_moment[0], b->rail_moment[1]};
  double d = 0.0;
  for (int i = 0; i < 6; ++i) {
    double r[3];
    rot_x(phi, vb[i], r);
    for (int m = 0; m < 3; ++m) {
      d = fmax(d, fabs(va[i][m] - r[m]) / W);
    }
  }
  for (int side = 0; side < 2; ++side) {
    CHECK("the same contacts", a->n[side] == b->n[side] && a->loaded[side] == b->loaded[side]);
    for (int k = 0; k < a->n[side] && k < b->n[side]; ++k) {
      const wr_wrforce_contact *x = &a->c[side][k], *y = &b->c[side][k];
      d = fmax(d, fabs(x->fn - y->fn) / W);
      d = fmax(d, fabs(x->creep.xi - y->creep.xi) + fabs(x->creep.eta - y->creep.eta) +
                      fabs(x->creep.phi - y->creep.phi) * 0.46);
    }
  }
  return d;
}

static void test_errors(void) {
  wr_wrforce_options o;
  wr_wrforce_options_default(&o);
  wr_wrforce *F = NULL;
  wr_error err;
  CHECK_STATUS("alloc: NULL profile",
               wr_wrforce_alloc(NULL, wp, rp, rp, NULL, NULL, &mat, &o, &F, &err), WR_EINVAL);
  CHECK_STATUS("alloc: NULL out",
               wr_wrforce_alloc(wp, wp, rp, rp, NULL, NULL, &mat, &o, NULL, &err), WR_EINVAL);
  o.mu = -0.1;
  CHECK_STATUS("alloc: mu < 0", wr_wrforce_alloc(wp, wp, rp, rp, NULL, NULL, &mat, &o, &F, &err),
               WR_EDOM);
  wr_wrforce_options_default(&o);
  o.max_gap = 0.0;
  CHECK_STATUS("alloc: max_gap 0", wr_wrforce_alloc(wp, wp, rp, rp, NULL, NULL, &mat, &o, &F, &err),
               WR_EDOM);
  wr_wrforce_options_default(&o);
  o.normal.model = WR_NORMAL_EXACT;
  CHECK_STATUS("alloc: exact normal",
               wr_wrforce_alloc(wp, wp, rp, rp, NULL, NULL, &mat, &o, &F, &err), WR_EUNSUP);
  wr_wrforce_options_default(&o);
  wr_creep_opts_init(&o.creep, WR_CREEP_EXACT);
  CHECK_STATUS("alloc: exact creep",
               wr_wrforce_alloc(wp, wp, rp, rp, NULL, NULL, &mat, &o, &F, &err), WR_EUNSUP);
  wr_wrforce_options_default(&o);
  o.normal.tol = 0.0;
  CHECK_STATUS("alloc: a normal option out of range",
               wr_wrforce_alloc(wp, wp, rp, rp, NULL, NULL, &mat, &o, &F, &err), WR_EDOM);
  CHECK("alloc failures leave no handle", F == NULL);
  wr_wrforce_free(NULL);

  F = make(WR_NORMAL_MULTI_HERTZ, WR_CREEP_FASTSIM);
  wr_wrforce_result r;
  wr_ws_vel v = {{V, 0.0, 0.0}, {0.0, 0.0, 0.0}, V / 0.46};
  CHECK_STATUS("eval before a normal problem", wr_wrforce_eval(F, &v, NULL, &r), WR_EINVAL);
  CHECK_STATUS("eval: NULL handle", wr_wrforce_eval(NULL, &v, NULL, &r), WR_EINVAL);
  CHECK("no pose before a normal problem",
        wr_wrforce_pose(F) == NULL && wr_wrforce_state(F) == NULL);
  double zc = wr_geom_zc0(wr_wrforce_geom(F));
  wr_ws_pose p = {0.0, 0.0, zc + 50e-6, 0.0, 0.0, 0.0};
  wr_ws_pose bad = p;
  bad.roll = NAN;
  CHECK_STATUS("set_pose: NaN roll", wr_wrforce_set_pose(F, &bad, NULL), WR_EDOM);
  CHECK_STATUS("set_pose: NULL pose", wr_wrforce_set_pose(F, NULL, NULL), WR_EINVAL);
  CHECK_STATUS("set_loaded: NaN y", wr_wrforce_set_loaded(F, NAN, 0.0, NULL), WR_EDOM);
  wr_rail_pose rails[2] = {{0.0, 0.0, 0.0}, {0.0, 0.0, 1.01 * WR_RAIL_MAX_ROLL}};
  CHECK_STATUS("set_pose: a rail rolled beyond WR_RAIL_MAX_ROLL -> WR_EDOM",
               wr_wrforce_set_pose(F, &p, rails), WR_EDOM);
  rails[1].roll = NAN;
  CHECK_STATUS("set_pose: NaN rail roll -> WR_EDOM", wr_wrforce_set_pose(F, &p, rails), WR_EDOM);
  rails[1].roll = 0.0;
  rails[0].z = 2.0 * WR_RAIL_MAX_SHIFT;
  CHECK_STATUS("set_loaded: a rail shifted beyond WR_RAIL_MAX_SHIFT -> WR_EDOM",
               wr_wrforce_set_loaded(F, 0.0, 0.0, rails), WR_EDOM);
  CHECK("no normal problem after a refused rail pose", wr_wrforce_pose(F) == NULL);
  CHECK_STATUS("set_pose", wr_wrforce_set_pose(F, &p, NULL), WR_OK);
  wr_ws_vel vb = v;
  vb.v[0] = 0.0;
  CHECK_STATUS("eval: no forward speed -> WR_EDOM", wr_wrforce_eval(F, &vb, NULL, &r), WR_EDOM);
  vb = v;
  vb.w[2] = INFINITY;
  CHECK_STATUS("eval: infinite yaw rate -> WR_EDOM", wr_wrforce_eval(F, &vb, NULL, &r), WR_EDOM);
  wr_rail_vel rvb[2] = {{0.0, 0.0, 0.0}, {NAN, 0.0, 0.0}};
  CHECK_STATUS("eval: NaN rail velocity -> WR_EDOM", wr_wrforce_eval(F, &v, rvb, &r), WR_EDOM);
  /* lifted: no load */
  p.z = zc - 1e-4;
  CHECK_STATUS("lifted 0.1 mm: solved", wr_wrforce_solve(F, &p, &v, NULL, NULL, &r), WR_OK);
  CHECK("lifted: no loaded patch, no force",
        r.loaded[0] == 0 && r.loaded[1] == 0 && norm3(r.force) == 0.0);
  wr_wrforce_free(F);
}

/* |got| <= tol, the check named after the model */
static void check_model(const char *model, const char *what, double got, double tol) {
  char name[160];
  snprintf(name, sizeof name, "%s: %s", model, what);
  CHECK_NEAR(name, got, 0.0, tol);
}

/* The loaded wheelset and the rolling wheelset reproduced at their pose. */
static void test_reproduce(wr_normal_model nm) {
  wr_geom *g = wr_test_benchmark_geom(wp, rp);
  wr_load_options lo;
  wr_load_options_default(&lo);
  lo.model = nm;
  lo.load = W;
  wr_load *L = NULL;
  CHECK_STATUS("wr_load_alloc", wr_load_alloc(g, &mat, &lo, &L), WR_OK);
  wr_wrforce *F = make(nm, WR_CREEP_FASTSIM);
  const double ys[3] = {0.0, 3e-3, 6.5e-3}, yaws[3] = {0.0, -2e-3, 1e-3};
  double dn = 0.0, dfz = 0.0, dcreep = 0.0, dexact = 0.0, dbf = 0.0, dbm = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (wr_is_error(wr_load_solve(L, ys[i], yaws[i]))) {
      CHECK("wr_load_solve", 0);
      continue;
    }
    wr_rolling_options ro;
    wr_rolling_options_default(&ro);
    ro.speed = V;
    ro.mu = MU;
    wr_rolling_result rr;
    CHECK_STATUS("wr_rolling_solve", wr_rolling_solve(L, &mat, &ro, &rr), WR_OK);
    const wr_geom_state *s = wr_load_state(L);
    wr_ws_pose p = {0.0, ys[i], s->zc, s->roll, yaws[i], 0.0};
    wr_ws_vel v = {{V, 0.0, 0.0}, {0.0, 0.0, 0.0}, rr.omega};
    wr_wrforce_result r;
    wr_status st = wr_wrforce_solve(F, &p, &v, NULL, NULL, &r);
    CHECK("element at the equilibrium pose solved", !wr_is_error(st));
    double fz = 0.0; /* the normal forces' vertical components (creep forces aside) */
    for (int side = 0; side < 2; ++side) {
      CHECK("the same contacts", r.n[side] == wr_load_count(L, side));
      for (int k = 0; k < r.n[side] && k < wr_load_count(L, side); ++k) {
        dn = fmax(dn, fabs(r.c[side][k].fn - wr_load_patch(L, side, k)->fn) / W);
        fz += r.c[side][k].fn * r.c[side][k].normal[2];
        if (r.c[side][k].fn > 0.0) {
          dcreep = fmax(dcreep, (fabs(r.c[side][k].f.fx - rr.c[side][k].f.fx) +
                                 fabs(r.c[side][k].f.fy - rr.c[side][k].f.fy)) /
                                    (MU * W));
        }
      }
    }
    dfz = fmax(dfz, fabs(fz + W) / W);
    double bf, bm;
    balance(F, NULL, &r, &bf, &bm);
    dbf = fmax(dbf, bf / W);
    dbm = fmax(dbm, bm / W);
    /* the loaded mode: wr_load's own solve */
    st = wr_wrforce_solve_loaded(F, ys[i], yaws[i], &v, NULL, NULL, &r);
    CHECK("loaded mode solved", !wr_is_error(st));
    wr_load_solve(L, ys[i], yaws[i]);
    for (int side = 0; side < 2; ++side) {
      for (int k = 0; k < r.n[side]; ++k) {
        dexact = fmax(dexact, fabs(r.c[side][k].fn - wr_load_patch(L, side, k)->fn) / W);
      }
    }
    CHECK_REL("loaded mode: the pose's height is wr_load's", wr_wrforce_pose(F)->z,
              wr_load_state(L)->zc, 1e-11);
  }
  const char *name = wr_normal_model_name(nm);
  check_model(name, "normal forces at wr_load's pose against wr_load's (/ W)", dn, 1e-5);
  check_model(name, "vertical force at wr_load's pose carries W (/ W)", dfz, 1e-5);
  check_model(name, "creep forces at wr_rolling's spin against wr_rolling's (/ mu W)", dcreep,
              1e-5);
  check_model(name, "loaded mode's normal forces are wr_load's (/ W)", dexact, 1e-8);
  CHECK_NEAR("forces on the wheelset + on the rails = 0 (/ W)", dbf, 0.0, 1e-12);
  CHECK_NEAR("moments balanced about the centre (/ W m)", dbm, 0.0, 1e-12);
  wr_wrforce_free(F);
  wr_load_free(L);
  wr_geom_free(g);
}

/* The mirror image: ra against rb with the wheels swapped, forces
 * (Fx, -Fy, Fz) and moments (-Mx, My, -Mz) (/ W, into *d); the creepages in
 * the wheels' own frames (*dc); the contact counts checked. */
static void mirror_diff(const wr_wrforce_result *ra, const wr_wrforce_result *rb, double *d,
                        double *dc) {
  const double sf[3] = {1.0, -1.0, 1.0}, sm[3] = {-1.0, 1.0, -1.0};
  *d = *dc = 0.0;
  for (int i = 0; i < 3; ++i) {
    *d = fmax(*d, fabs(ra->force[i] - sf[i] * rb->force[i]) / W);
    *d = fmax(*d, fabs(ra->moment[i] - sm[i] * rb->moment[i]) / W);
    for (int side = 0; side < 2; ++side) {
      *d = fmax(*d, fabs(ra->rail_force[side][i] - sf[i] * rb->rail_force[1 - side][i]) / W);
      *d = fmax(*d, fabs(ra->rail_moment[side][i] - sm[i] * rb->rail_moment[1 - side][i]) / W);
    }
  }
  for (int side = 0; side < 2; ++side) {
    CHECK("mirror: the wheels' contacts swap", ra->n[side] == rb->n[1 - side]);
    for (int k = 0; k < ra->n[side] && k < rb->n[1 - side]; ++k) {
      const wr_wrforce_contact *a = &ra->c[side][k], *b = &rb->c[1 - side][k];
      *dc = fmax(*dc, fabs(a->creep.xi - b->creep.xi) + fabs(a->creep.eta - b->creep.eta) +
                          fabs(a->creep.phi - b->creep.phi) * 0.46);
    }
  }
}

static void test_mirror(void) {
  wr_wrforce *A = make(WR_NORMAL_MULTI_HERTZ, WR_CREEP_FASTSIM),
             *B = make(WR_NORMAL_MULTI_HERTZ, WR_CREEP_FASTSIM);
  /* a pose near the loaded one at y = 4 mm, pressed in a little further */
  CHECK("loaded at 4 mm", !wr_is_error(wr_wrforce_set_loaded(A, 4e-3, 2e-3, NULL)));
  wr_ws_pose p = *wr_wrforce_pose(A), m = p;
  p.z += 2e-6;
  p.x = 0.3;
  m = p;
  m.y = -p.y;
  m.yaw = -p.yaw;
  m.roll = -p.roll;
  wr_ws_vel v = {{V, 0.01, 0.002}, {0.01, 0.003, 0.02}, V / 0.455}, vm = v;
  vm.v[1] = -v.v[1];
  vm.w[0] = -v.w[0];
  vm.w[2] = -v.w[2];
  wr_wrforce_result ra, rb;
  wr_status sa = wr_wrforce_solve(A, &p, &v, NULL, NULL, &ra),
            sb = wr_wrforce_solve(B, &m, &vm, NULL, NULL, &rb);
  CHECK("mirror: both solved", !wr_is_error(sa) && !wr_is_error(sb));
  double d, dc;
  mirror_diff(&ra, &rb, &d, &dc);
  printf("     mirror: wheelset force (%.1f, %.1f, %.1f) N, moment (%.1f, %.1f, %.1f) N m\n",
         ra.force[0], ra.force[1], ra.force[2], ra.moment[0], ra.moment[1], ra.moment[2]);
  CHECK("mirror: creep forces are not all zero", fabs(ra.force[0]) > 1.0);
  CHECK_NEAR("mirror: forces (Fx, -Fy, Fz) and moments (-Mx, My, -Mz), wheels swapped (/ W)", d,
             0.0, 1e-6);
  CHECK_NEAR("mirror: creepages in the wheels' own frames equal", dc, 0.0, 1e-9);
  double bf, bm;
  balance(A, NULL, &ra, &bf, &bm);
  CHECK_NEAR("yawed, rolled, moving: forces on wheelset + rails = 0 (/ W)", bf / W, 0.0, 1e-12);
  CHECK_NEAR("yawed, rolled, moving: moments balanced (/ W m)", bm / W, 0.0, 1e-12);

  /* a common offset of both rails = the opposite offset of the wheelset */
  wr_rail_pose rails[2] = {{1e-3, 0.2e-3, 0.0}, {1e-3, 0.2e-3, 0.0}};
  wr_ws_pose q = p;
  q.y += 1e-3;
  q.z += 0.2e-3;
  wr_wrforce_result rc;
  CHECK("rails offset: solved", !wr_is_error(wr_wrforce_solve(B, &q, &v, rails, NULL, &rc)));
  double dr = rot_diff(&rc, &ra, 0.0), dp = 0.0;
  for (int k = 0; k < ra.n[WR_RIGHT] && k < rc.n[WR_RIGHT]; ++k) {
    dp = fmax(dp, fabs(rc.c[WR_RIGHT][k].point[1] - ra.c[WR_RIGHT][k].point[1] - 1e-3));
  }
  printf("     common rail offset: forces and moments to %.1e W\n", dr);
  CHECK_NEAR(
      "rails offset by (1, 0.2) mm with the wheelset: the same forces, moments, creepages "
      "(/ W)",
      dr, 0.0, 1e-6);
  CHECK_NEAR("rails offset: contact points shifted with them [m]", dp, 0.0, 1e-9);

  /* a rail moving laterally with the wheelset: the creepages of both at rest */
  wr_ws_vel v0 = v, v1 = v;
  v0.v[1] = 0.0;
  v1.v[1] = 0.05;
  wr_rail_vel rv[2] = {{0.05, 0.0, 0.0}, {0.05, 0.0, 0.0}};
  wr_wrforce_result r0, r1;
  CHECK("rail velocity: set", !wr_is_error(wr_wrforce_set_pose(A, &p, NULL)));
  wr_wrforce_eval(A, &v0, NULL, &r0);
  wr_wrforce_eval(A, &v1, rv, &r1);
  double de = 0.0;
  for (int side = 0; side < 2; ++side) {
    for (int k = 0; k < r0.n[side]; ++k) {
      de = fmax(de, fabs(r0.c[side][k].creep.eta - r1.c[side][k].creep.eta));
    }
  }
  CHECK_NEAR("wheelset and rails moving laterally together: the creepages at rest", de, 0.0, 1e-12);
  wr_wrforce_eval(A, &v1, NULL, &r1);
  CHECK("a lateral velocity of the wheelset alone changes the lateral force",
        fabs(r1.force[1] - r0.force[1]) > 100.0);
  wr_wrforce_free(A);
  wr_wrforce_free(B);
}

/* An element on a track of gauge (NULL: the benchmark's). */
static wr_wrforce *make_track(wr_normal_model nm, const wr_track_params *tr) {
  wr_wrforce_options o;
  wr_wrforce_options_default(&o);
  o.normal.model = nm;
  o.normal.load = W;
  o.mu = MU;
  wr_wrforce *F = NULL;
  wr_error err;
  CHECK_STATUS("alloc", wr_wrforce_alloc(wp, wp, rp, rp, NULL, tr, &mat, &o, &F, &err), WR_OK);
  return F;
}

/* max |point and normal of a - rot(phi) (those of b + (0, dy, 0))| [m] */
static double point_diff(const wr_wrforce_result *a, const wr_wrforce_result *b, double phi,
                         double dy) {
  double d = 0.0;
  for (int side = 0; side < 2; ++side) {
    for (int k = 0; k < a->n[side] && k < b->n[side]; ++k) {
      const wr_wrforce_contact *x = &a->c[side][k], *y = &b->c[side][k];
      double pb[3] = {y->point[0], y->point[1] + dy, y->point[2]}, pr[3], nr[3];
      rot_x(phi, pb, pr);
      rot_x(phi, y->normal, nr);
      for (int m = 0; m < 3; ++m) {
        d = fmax(d, fmax(fabs(x->point[m] - pr[m]), fabs(x->normal[m] - nr[m])));
      }
    }
  }
  return d;
}

/* Any rail poses: both rails turned by phi about the track centre against
 * the wheelset turned back (every vector turned by phi), one rail moved out
 * against a wider gauge, the mirror image with mirrored rails, equilibrium,
 * and a rail's vertical velocity against the wheelset's. */
static void test_rails(wr_normal_model nm) {
  const char *name = wr_normal_model_name(nm);
  wr_wrforce *A = make_track(nm, NULL), *B = make_track(nm, NULL);
  CHECK("loaded at 3 mm", !wr_is_error(wr_wrforce_set_loaded(B, 3e-3, 1e-3, NULL)));
  wr_ws_pose p = *wr_wrforce_pose(B);
  p.z += 2e-6;
  p.x = 0.1;
  wr_ws_vel v = {{V, 0.01, 0.002}, {0.01, 0.003, 0.02}, V / 0.457};
  wr_rail_vel rv[2] = {{0.01, -0.02, 0.03}, {-0.01, 0.005, -0.02}};
  wr_wrforce_result ra, rb;
  char what[200];

  /* (1) both rails turned by phi about the track centre: each rolled by phi
   * about its reference point, which moves to rot(phi) of its place */
  const double phi = 8e-3;
  wr_rail_pose turned[2];
  wr_rail_vel rvt[2];
  for (int side = 0; side < 2; ++side) {
    double yo = wr_geom_rail_origin(wr_wrforce_geom(A), side);
    turned[side].y = yo * (cos(phi) - 1.0);
    turned[side].z = yo * sin(phi);
    turned[side].roll = phi;
    double a[3] = {0.0, rv[side].vy, rv[side].vz}, b[3];
    rot_x(phi, a, b);
    rvt[side].vy = b[1];
    rvt[side].vz = b[2];
    rvt[side].roll_rate = rv[side].roll_rate;
  }
  wr_ws_pose pa = p;
  {
    double c[3] = {p.x, p.y, p.z}, d[3];
    rot_x(phi, c, d);
    pa.y = d[1];
    pa.z = d[2];
    pa.roll = p.roll + phi;
  }
  wr_ws_vel va = v;
  rot_x(phi, v.v, va.v);
  rot_x(phi, v.w, va.w);
  wr_status sa = wr_wrforce_solve(A, &pa, &va, turned, rvt, &ra),
            sb = wr_wrforce_solve(B, &p, &v, NULL, rv, &rb);
  CHECK("turned rails: both solved", !wr_is_error(sa) && !wr_is_error(sb));
  CHECK("turned rails: loaded", ra.loaded[0] > 0 && ra.loaded[1] > 0 && fabs(ra.force[1]) > 10.0);
  double d = rot_diff(&ra, &rb, phi), dp = point_diff(&ra, &rb, phi, 0.0);
  printf("     %s: rails turned by %g rad: forces, moments, creepages to %.1e W, points %.1e m\n",
         name, phi, d, dp);
  snprintf(what, sizeof what,
           "%s: rails turned by phi == the wheelset turned by -phi, "
           "every vector turned (/ W)",
           name);
  CHECK_NEAR(what, d, 0.0, 1e-9);
  snprintf(what, sizeof what, "%s: turned rails: contact points and normals turned [m]", name);
  CHECK_NEAR(what, dp, 0.0, 1e-10);
  double bf, bm;
  balance(A, turned, &ra, &bf, &bm);
  snprintf(what, sizeof what, "%s: rolled rails: forces on wheelset + rails = 0 (/ W)", name);
  CHECK_NEAR(what, bf / W, 0.0, 1e-12);
  snprintf(what, sizeof what, "%s: rolled rails: moments balanced (/ W m)", name);
  CHECK_NEAR(what, bm / W, 0.0, 1e-12);

  /* (2) the right rail moved out by e: a track of gauge + e, the wheelset
   * e / 2 further left on it */
  const double e = 1.5e-3;
  wr_track_params tr;
  wr_track_params_default(&tr);
  tr.gauge += e;
  wr_wrforce *G = make_track(nm, &tr);
  wr_rail_pose out[2] = {{0.0, 0.0, 0.0}, {e, 0.0, 0.0}};
  wr_ws_pose pg = p;
  pg.y -= 0.5 * e;
  sa = wr_wrforce_solve(A, &p, &v, out, rv, &ra);
  sb = wr_wrforce_solve(G, &pg, &v, NULL, rv, &rb);
  CHECK("one rail out: both solved", !wr_is_error(sa) && !wr_is_error(sb));
  d = rot_diff(&ra, &rb, 0.0);
  dp = point_diff(&ra, &rb, 0.0, 0.5 * e);
  printf("     %s: right rail out by %g m: to %.1e W, points %.1e m\n", name, e, d, dp);
  snprintf(what, sizeof what, "%s: one rail out by e == gauge + e (/ W)", name);
  CHECK_NEAR(what, d, 0.0, 1e-9);
  snprintf(what, sizeof what, "%s: one rail out: contact points shifted by e / 2 [m]", name);
  CHECK_NEAR(what, dp, 0.0, 1e-10);

  /* the same in the loaded mode (the loaded wheelset solves on the rails) */
  sa = wr_wrforce_solve_loaded(A, 2e-3, 1e-3, &v, out, rv, &ra);
  sb = wr_wrforce_solve_loaded(G, 2e-3 - 0.5 * e, 1e-3, &v, NULL, rv, &rb);
  CHECK("one rail out, loaded mode: both solved", !wr_is_error(sa) && !wr_is_error(sb));
  d = rot_diff(&ra, &rb, 0.0);
  printf("     %s: loaded mode, right rail out: to %.1e W, height %.1e m\n", name, d,
         wr_wrforce_pose(A)->z - wr_wrforce_pose(G)->z);
  snprintf(what, sizeof what, "%s: loaded mode: one rail out by e == gauge + e (/ W)", name);
  CHECK_NEAR(what, d, 0.0, 1e-8);
  snprintf(what, sizeof what, "%s: loaded mode: the same height and roll [m, rad]", name);
  CHECK_NEAR(what,
             fmax(fabs(wr_wrforce_pose(A)->z - wr_wrforce_pose(G)->z),
                  fabs(wr_wrforce_pose(A)->roll - wr_wrforce_pose(G)->roll)),
             0.0, 1e-12);
  CHECK("loaded mode: the state records the rails", wr_wrforce_state(A)->rails[WR_RIGHT].y == e);

  /* (3) the mirror image with mirrored rail poses and velocities */
  wr_rail_pose ar[2] = {{0.4e-3, -0.1e-3, 3e-3}, {-0.2e-3, 0.3e-3, -5e-3}}, mr[2];
  wr_rail_vel mrv[2];
  for (int side = 0; side < 2; ++side) {
    mr[1 - side].y = -ar[side].y;
    mr[1 - side].z = ar[side].z;
    mr[1 - side].roll = -ar[side].roll;
    mrv[1 - side].vy = -rv[side].vy;
    mrv[1 - side].vz = rv[side].vz;
    mrv[1 - side].roll_rate = -rv[side].roll_rate;
  }
  wr_ws_pose m = p;
  m.y = -p.y;
  m.yaw = -p.yaw;
  m.roll = -p.roll;
  wr_ws_vel vm = v;
  vm.v[1] = -v.v[1];
  vm.w[0] = -v.w[0];
  vm.w[2] = -v.w[2];
  sa = wr_wrforce_solve(A, &p, &v, ar, rv, &ra);
  sb = wr_wrforce_solve(B, &m, &vm, mr, mrv, &rb);
  CHECK("mirrored rails: both solved", !wr_is_error(sa) && !wr_is_error(sb));
  double dc;
  mirror_diff(&ra, &rb, &d, &dc);
  printf("     %s: mirrored rail poses: to %.1e W, creepages %.1e\n", name, d, dc);
  snprintf(what, sizeof what, "%s: mirrored rail poses: the mirrored forces and moments (/ W)",
           name);
  CHECK_NEAR(what, d, 0.0, 1e-9);
  snprintf(what, sizeof what, "%s: mirrored rail poses: the creepages", name);
  CHECK_NEAR(what, dc, 0.0, 1e-12);
  balance(A, ar, &ra, &bf, &bm);
  snprintf(what, sizeof what, "%s: rails moved and rolled apart: equilibrium (/ W, / W m)", name);
  CHECK_NEAR(what, fmax(bf, bm) / W, 0.0, 1e-12);

  /* (4) both rails moving down at vz: the creepages of the wheelset moving
   * up at vz (on the same normal problem) */
  const double vz = 0.03;
  wr_rail_vel down[2] = {{0.0, vz, 0.0}, {0.0, vz, 0.0}};
  wr_ws_vel vu = v;
  vu.v[2] -= vz;
  wr_wrforce_eval(A, &v, down, &ra);
  wr_wrforce_eval(A, &vu, NULL, &rb);
  d = rot_diff(&ra, &rb, 0.0);
  wr_wrforce_eval(A, &v, NULL, &rb);
  snprintf(what, sizeof what, "%s: rails moving at vz == the wheelset at -vz (/ W)", name);
  CHECK_NEAR(what, d, 0.0, 1e-13);
  CHECK("the rails' vertical velocity changes the creep forces", rot_diff(&ra, &rb, 0.0) > 1e-6);
  wr_wrforce_free(A);
  wr_wrforce_free(B);
  wr_wrforce_free(G);
}

/* The hunting study's full-contact provider reproduced. */
static void test_hunting(void) {
  const double Wh = 99e3;
  wr_hunting_profile_contact *pc = NULL;
  wr_error err;
  CHECK_STATUS("hunting provider",
               wr_hunting_profile_contact_alloc(wp, rp, NULL, NULL, WR_NORMAL_MULTI_HERTZ,
                                                WR_CREEP_FASTSIM, Wh, 2.1e11, 0.28, MU, &pc, &err),
               WR_OK);
  wr_hunting_profile_contact *px = NULL;
  CHECK_STATUS("hunting provider: no exact normal model (set-up inside the solve)",
               wr_hunting_profile_contact_alloc(wp, rp, NULL, NULL, WR_NORMAL_EXACT,
                                                WR_CREEP_FASTSIM, Wh, 2.1e11, 0.28, MU, &px, &err),
               WR_EUNSUP);
  CHECK("no provider on error", px == NULL);
  wr_fastsim_opts fo;
  wr_fastsim_opts_init(&fo);
  fo.nx = fo.ny = 12;
  fo.scheme = WR_FASTSIM_MIDPOINT;
  wr_wrforce_options o;
  wr_wrforce_options_default(&o);
  o.normal.load = Wh;
  o.normal.tol = 1e-8;
  o.normal.equal_wheel_loads = 1;
  o.mu = MU;
  o.creep.fastsim = &fo;
  wr_wrforce *F = NULL;
  CHECK_STATUS("element", wr_wrforce_alloc(wp, wp, rp, rp, NULL, NULL, &mat, &o, &F, &err), WR_OK);
  wr_hunting_model model;
  wr_hunting_model_builtin("C", &model);
  double r_roll = wr_hunting_profile_contact_rolling_radius(pc);
  const double ys[3] = {0.0, 3e-3, 7e-3};
  double dfy = 0.0, dmz = 0.0;
  for (int i = 0; i < 3; ++i) {
    wr_hunting_kin kin = {0.0, 30.0, 30.0 / 0.46, ys[i], 1e-3, 0.02, 0.01, 0};
    wr_hunting_forces hf;
    memset(&hf, 0, sizeof hf);
    CHECK_STATUS("provider call", wr_hunting_contact_profile(&model, &kin, &hf, pc), 0);
    wr_ws_vel v = {{kin.V, kin.yd, 0.0}, {0.0, 0.0, kin.psid}, kin.V / r_roll};
    wr_wrforce_result r;
    CHECK("element, loaded mode",
          !wr_is_error(wr_wrforce_solve_loaded(F, kin.y, kin.psi, &v, NULL, NULL, &r)));
    /* the provider's yaw moment takes the right wheels' spin moments with the
     * sign of the left's: its -cos d against +cos d here */
    double spin_r = 0.0;
    for (int k = 0; k < r.n[WR_RIGHT]; ++k) {
      spin_r += r.c[WR_RIGHT][k].f.mz * cos(r.c[WR_RIGHT][k].angle);
    }
    dfy = fmax(dfy, fabs(r.force[1] - hf.fy) / Wh);
    dmz = fmax(dmz, fabs(r.moment[2] - 2.0 * spin_r - hf.mz) / Wh);
  }
  CHECK_NEAR("hunting provider's lateral force (/ W)", dfy, 0.0, 1e-12);
  CHECK_NEAR("hunting provider's yaw moment, its spin sign aside (/ W m)", dmz, 0.0, 1e-12);
  wr_wrforce_free(F);
  wr_hunting_profile_contact_free(pc);
}

int main(void) {
  if (!wr_test_benchmark_profiles(&wp, &rp)) {
    return wr_test_done();
  }
  wr_material_init(&mat, 2.1e11, 0.28);
  test_errors();
  test_reproduce(WR_NORMAL_MULTI_HERTZ);
  test_reproduce(WR_NORMAL_SEMI_HERTZ);
  test_mirror();
  test_rails(WR_NORMAL_MULTI_HERTZ);
  test_rails(WR_NORMAL_SEMI_HERTZ);
  test_hunting();
  wr_profile_free(wp);
  wr_profile_free(rp);
  return wr_test_done();
}
