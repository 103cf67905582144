/* wrforce.c -- the wheel-rail force element of one wheelset
 * (wheelrail/wrforce.h).
 *
 * Normal problem: the loaded wheelset's patches at the given pose
 * (wr_load_at_pose, load_pose.c) or at its equilibrium under the axle load
 * (wr_load_solve), with the rails placed on the element's geometry first
 * (wr_geom_set_rails: any lateral and vertical offset and roll of each rail).
 * The geometry reports contact points, normals and angles in the track
 * system, rolled rails included (docs/geometry.md, sec. 4), so everything
 * below is in the track system.
 *
 * Creepages (creepage.c, wr_rolling_creepage_motion): the wheel material's
 * velocity at the contact point P, v + (w - spin u_a) x (P - C), minus the
 * rail material's, v_r + w_r x (P - R) with w_r = roll_rate e_x about the
 * rail's reference point R (its profile origin moved by the rail's pose),
 * over the rolling speed v[0]; the spin creepage
 * from the relative angular velocity along the patch normal (Kalker 1990,
 * sec. 1.3).
 *
 * Resultants in the track frame: on the wheel of side s at contact k the
 * force fn n + fx e_x + fy e_u (n the unit normal from rail into wheel,
 * e_u = (0, s cos d, -sin d) the patch's lateral axis, s = +1 right, -1 left,
 * d the contact angle), the spin moment mz (0, sin d, s cos d) (the left patch
 * frame is the mirror image of the right one: its moments flip their x and z
 * components), and the moment of the normal force about P of its pressure
 * centroid (x_c e_x + u_c e_u) x fn n.  The rail takes the opposite force and
 * moments. */
#include "wheelrail/wrforce.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "wheelset/load_internal.h"
#include "wheelset/rolling_internal.h"

struct wr_wrforce {
  wr_geom *g;
  wr_load *L;
  wr_material mat;
  wr_creep_opts creep;
  double mu;
  int have;        /* a normal problem is set */
  wr_status nst;   /* its status (a signal: WR_OK, WR_EDGE, WR_NOCONTACT) */
  wr_ws_pose pose; /* of the normal problem */
};

void wr_wrforce_options_default(wr_wrforce_options *o) {
  wr_load_options_default(&o->normal);
  wr_creep_opts_init(&o->creep, WR_CREEP_FASTSIM);
  o->mu = 0.3;
  o->max_gap = 1e-3;
}

wr_status wr_wrforce_alloc(const wr_profile *wheel_left, const wr_profile *wheel_right,
                           const wr_profile *rail_left, const wr_profile *rail_right,
                           const wr_wheelset_params *ws, const wr_track_params *tr,
                           const wr_material *mat, const wr_wrforce_options *o, wr_wrforce **out,
                           wr_error *err) {
  if (out == NULL) {
    return wr_error_set(err, WR_EINVAL, NULL, 0, "no output handle");
  }
  *out = NULL;
  if (wheel_left == NULL || wheel_right == NULL || rail_left == NULL || rail_right == NULL ||
      mat == NULL) {
    return wr_error_set(err, WR_EINVAL, NULL, 0, "NULL profile or material");
  }
  wr_wrforce_options def;
  if (o == NULL) {
    wr_wrforce_options_default(&def);
    o = &def;
  }
  if (!(o->mu >= 0.0) || !isfinite(o->mu) || !(o->max_gap > 0.0) || !isfinite(o->max_gap)) {
    return wr_error_set(err, WR_EDOM, NULL, 0, "friction or max_gap out of range");
  }
  if (o->normal.model == WR_NORMAL_EXACT || o->creep.model == WR_CREEP_EXACT) {
    /* TODO(exact): a workspace of bounded capacity prepared at set-up */
    return wr_error_set(err, WR_EUNSUP, NULL, 0,
                        "the force element takes no exact model (set-up inside the solve)");
  }
  wr_wrforce *F = calloc(1, sizeof *F);
  if (F == NULL) {
    return wr_error_set(err, WR_ENOMEM, NULL, 0, "out of memory");
  }
  F->mat = *mat;
  F->creep = o->creep;
  F->mu = o->mu;
  wr_geom_options go;
  wr_geom_options_default(&go);
  go.max_gap = o->max_gap;
  wr_status st =
      wr_geom_alloc(wheel_left, wheel_right, rail_left, rail_right, ws, tr, &go, &F->g, err);
  if (st == WR_OK) {
    st = wr_load_alloc(F->g, mat, &o->normal, &F->L);
    if (st != WR_OK) {
      wr_error_set(err, st, NULL, 0, "cannot set up the normal model");
    }
  }
  if (st != WR_OK) {
    wr_wrforce_free(F);
    return st;
  }
  *out = F;
  return WR_OK;
}

void wr_wrforce_free(wr_wrforce *F) {
  if (F == NULL) {
    return;
  }
  wr_load_free(F->L);
  wr_geom_free(F->g);
  free(F);
}

wr_status wr_wrforce_set_pose(wr_wrforce *F, const wr_ws_pose *p, const wr_rail_pose *rp) {
  if (F == NULL || p == NULL) {
    return WR_EINVAL;
  }
  F->have = 0;
  if (!isfinite(p->x) || !isfinite(p->y) || !isfinite(p->z) || !isfinite(p->roll) ||
      !isfinite(p->yaw) || !isfinite(p->pitch)) {
    return WR_EDOM;
  }
  wr_status st = wr_geom_set_rails(F->g, rp); /* WR_EDOM: not finite, out of range */
  if (st != WR_OK) {
    return st;
  }
  st = wr_load_at_pose(F->L, p->y, p->yaw, p->z, p->roll);
  if (wr_is_error(st)) {
    return st;
  }
  F->pose = *p;
  F->have = 1;
  F->nst = st;
  return st;
}

wr_status wr_wrforce_set_loaded(wr_wrforce *F, double y, double yaw, const wr_rail_pose *rp) {
  if (F == NULL) {
    return WR_EINVAL;
  }
  F->have = 0;
  if (!isfinite(y) || !isfinite(yaw)) {
    return WR_EDOM;
  }
  wr_status st = wr_geom_set_rails(F->g, rp); /* WR_EDOM: not finite, out of range */
  if (st != WR_OK) {
    return st;
  }
  st = wr_load_solve(F->L, y, yaw);
  if (wr_is_error(st)) {
    return st;
  }
  const wr_geom_state *s = wr_load_state(F->L);
  F->pose.x = 0.0;
  F->pose.y = y;
  F->pose.z = s->zc;
  F->pose.roll = s->roll;
  F->pose.yaw = yaw;
  F->pose.pitch = 0.0;
  F->have = 1;
  F->nst = st;
  return st;
}

static int finite3(const double a[3]) {
  return isfinite(a[0]) && isfinite(a[1]) && isfinite(a[2]);
}

static void add3(double acc[3], const double a[3], double s) {
  for (int i = 0; i < 3; ++i) {
    acc[i] += s * a[i];
  }
}

/* The contact's geometry (every contact, loaded or not). */
static void contact_geometry(const wr_wrforce *F, const wr_contact_point *cp,
                             wr_wrforce_contact *c) {
  c->point[0] = F->pose.x + cp->x_track;
  c->point[1] = cp->y_track;
  c->point[2] = cp->z_track;
  c->normal[0] = 0.0;
  c->normal[1] = cp->ny;
  c->normal[2] = cp->nz;
  c->angle = cp->angle;
  c->rolling_radius = cp->rolling_radius;
  c->y_wheel = cp->y_wheel;
  c->y_rail = cp->y_rail;
}

/* The reference point of the rail of side in the track system, at x = 0:
 * its profile origin moved by the rail pose of the state s. */
static void rail_point(const wr_wrforce *F, const wr_geom_state *s, int side, double R[3]) {
  R[0] = 0.0;
  R[1] = wr_geom_rail_origin(F->g, side) + s->rails[side].y;
  R[2] = s->rails[side].z;
}

/* Creepages and creep forces of loaded contact k on side; its force and the
 * moments about the patch origin of its normal pressure and spin (track). */
static wr_status contact_forces(wr_wrforce *F, int side, int k, const wr_ws_vel *v,
                                const wr_rail_vel *rv, wr_wrforce_contact *c, double m0[3]) {
  const wr_geom_state *s = wr_load_state(F->L);
  const wr_contact_point *cp = &s->c[side][k];
  const wr_patch *p = wr_load_patch(F->L, side, k);
  wr_rolling_kin q;
  wr_rolling_kinematics(s, side, k, &q);
  /* the rail material at P: its reference point's velocity and roll rate
   * about it */
  double R[3];
  rail_point(F, s, side, R);
  double dY = cp->y_track - R[1], dZ = cp->z_track - R[2];
  double vr[3] = {0.0, rv->vy - rv->roll_rate * dZ, rv->vz + rv->roll_rate * dY};
  double wrl[3] = {rv->roll_rate, 0.0, 0.0};
  wr_rolling_creepage_motion(&q, side, v->v, v->w, v->spin, vr, wrl, &c->creep);
  wr_status st = wr_creep_forces(&F->creep, p, &F->mat, F->mu, &c->creep, &c->f);
  if (wr_is_error(st)) {
    return st;
  }
  double sg = side == WR_RIGHT ? 1.0 : -1.0, cd = cos(cp->angle), sd = sin(cp->angle);
  c->fn = p->fn;
  c->force[0] = c->f.fx;
  c->force[1] = p->fn * cp->ny + c->f.fy * sg * cd;
  c->force[2] = p->fn * cp->nz - c->f.fy * sd;
  c->a = p->a;
  c->b = p->b;
  c->area = p->area;
  c->p0 = p->p0;
  /* (x_c e_x + u_c e_u) x fn n, then the spin moment */
  double off[3] = {p->x_c, sg * cd * p->u_c, -sd * p->u_c};
  double fnn[3] = {0.0, p->fn * cp->ny, p->fn * cp->nz};
  wr_rolling_cross(off, fnn, m0);
  m0[1] += c->f.mz * sd;
  m0[2] += c->f.mz * sg * cd;
  return wr_load_patch_status(F->L, side, k);
}

wr_status wr_wrforce_eval(wr_wrforce *F, const wr_ws_vel *v, const wr_rail_vel *rv,
                          wr_wrforce_result *out) {
  if (F == NULL || v == NULL || out == NULL) {
    return WR_EINVAL;
  }
  memset(out, 0, sizeof *out);
  if (!F->have) {
    return WR_EINVAL;
  }
  static const wr_rail_vel rest = {0.0, 0.0, 0.0};
  if (!(v->v[0] > 0.0) || !finite3(v->v) || !finite3(v->w) || !isfinite(v->spin)) {
    return WR_EDOM;
  }
  for (int side = 0; rv != NULL && side < 2; ++side) {
    if (!isfinite(rv[side].vy) || !isfinite(rv[side].vz) || !isfinite(rv[side].roll_rate)) {
      return WR_EDOM;
    }
  }
  const wr_geom_state *s = wr_load_state(F->L);
  wr_status worst = WR_OK;
  for (int side = 0; side < 2; ++side) {
    out->n[side] = wr_load_count(F->L, side);
    /* the rail's reference point relative to the wheelset's centre */
    double rc[3];
    rail_point(F, s, side, rc);
    rc[1] -= s->y;
    rc[2] -= s->zc;
    for (int k = 0; k < out->n[side]; ++k) {
      wr_wrforce_contact *c = &out->c[side][k];
      const wr_contact_point *cp = &s->c[side][k];
      contact_geometry(F, cp, c);
      c->status = WR_NOCONTACT;
      if (!(wr_load_patch(F->L, side, k)->fn > 0.0)) {
        continue;
      }
      double m0[3];
      c->status = contact_forces(F, side, k, v, rv != NULL ? &rv[side] : &rest, c, m0);
      if (wr_is_error(c->status)) {
        worst = c->status;
        continue;
      }
      out->loaded[side]++;
      /* P - C on the wheelset, P - R on the rail */
      double r[3] = {cp->x_track, cp->y_track - s->y, cp->z_track - s->zc}, rxF[3];
      wr_rolling_cross(r, c->force, rxF);
      add3(out->force, c->force, 1.0);
      add3(out->moment, rxF, 1.0);
      add3(out->moment, m0, 1.0);
      double d[3] = {r[0] - rc[0], r[1] - rc[1], r[2] - rc[2]}, dxF[3];
      wr_rolling_cross(d, c->force, dxF);
      add3(out->rail_force[side], c->force, -1.0);
      add3(out->rail_moment[side], dxF, -1.0);
      add3(out->rail_moment[side], m0, -1.0);
    }
  }
  return wr_is_error(worst) ? worst : F->nst;
}

wr_status wr_wrforce_solve(wr_wrforce *F, const wr_ws_pose *p, const wr_ws_vel *v,
                           const wr_rail_pose *rp, const wr_rail_vel *rv, wr_wrforce_result *out) {
  wr_status st = wr_wrforce_set_pose(F, p, rp);
  if (wr_is_error(st)) {
    if (out != NULL) {
      memset(out, 0, sizeof *out);
    }
    return st;
  }
  return wr_wrforce_eval(F, v, rv, out);
}

wr_status wr_wrforce_solve_loaded(wr_wrforce *F, double y, double yaw, const wr_ws_vel *v,
                                  const wr_rail_pose *rp, const wr_rail_vel *rv,
                                  wr_wrforce_result *out) {
  wr_status st = wr_wrforce_set_loaded(F, y, yaw, rp);
  if (wr_is_error(st)) {
    if (out != NULL) {
      memset(out, 0, sizeof *out);
    }
    return st;
  }
  return wr_wrforce_eval(F, v, rv, out);
}

const wr_ws_pose *wr_wrforce_pose(const wr_wrforce *F) {
  return F != NULL && F->have ? &F->pose : NULL;
}
const wr_geom_state *wr_wrforce_state(const wr_wrforce *F) {
  return F != NULL && F->have ? wr_load_state(F->L) : NULL;
}
const wr_patch *wr_wrforce_patch(const wr_wrforce *F, int side, int k) {
  return F != NULL && F->have ? wr_load_patch(F->L, side, k) : NULL;
}
wr_load *wr_wrforce_load(wr_wrforce *F) {
  return F != NULL ? F->L : NULL;
}
wr_geom *wr_wrforce_geom(wr_wrforce *F) {
  return F != NULL ? F->g : NULL;
}
