/* hunting_profile.c -- contact provider for the time-domain wheelset with the
 * library's full wheel-rail contact (wheelrail/hunting.h, provider (c)): the
 * hunting case's adapter of the wheel-rail force element (wheelrail/wrforce.h)
 * in its loaded mode.
 *
 * At each call: the rigid contact of the real profiles at (y, psi) with its
 * secondary points (flange, throat), the loaded wheelset under the axle load
 * (quasi-static, each wheel carrying half the axle load, any normal model but
 * the exact one: load sharing between tread and flange by elasticity,
 * wheelrail/load.h's equal_wheel_loads), the creepages of every patch from the
 * wheelset's velocities (forward V, lateral yd, yaw rate psid, spin
 * Omega = V / r_roll: the 2-DOF model has no pitch degree of freedom) and the
 * creep forces of any tangential model -- wr_wrforce_set_loaded and
 * wr_wrforce_eval.
 *
 * The spin: r_roll is the radius at which the centred wheelset (y = psi = 0)
 * on these profiles rolls freely under the axle load (zero torque of its creep
 * forces about the axle, wr_rolling_solve with the provider's tangential
 * model), found once at set-up.  The model's r0, and so kin->omega = V / r0,
 * is not used, like the model's other contact data: a wheelset spinning at
 * V / r0 with r0 != r_roll is driven or braked.  Model C's r0 = 0.4566 m on
 * S1002 / UIC60-MB (r_roll = 0.45998 m) gave a longitudinal creepage of
 * -0.73 % on both wheels at the centre, 10.7 kN forward on each: saturated
 * longitudinal creep that reversed the steering yaw moment.  The
 * resultant on the wheelset: lateral force sum (N n_y + F_y) -- the normal
 * forces' lateral components are the gravitational stiffness and, in flange
 * contact, the flange force -- and the yaw moment about the centre
 * sum ((P - C) x F)_z + M_z n_z.
 *
 * Flange climb and derailment: at set-up the rigid contact is scanned at
 * psi = 0 from y = 0 in 0.1 mm steps.  y_steep is where the flange contact
 * reaches the flange's steepest angle delta_max (S1002 / UIC60-MB: 6.4 mm,
 * 1.18 rad); beyond it the contact climbs the flange at falling angle, the
 * flange's lateral reaction ~ Q tan(delta) falls with y and the quasi-static
 * climb no longer restores itself (Nadal's argument, [Nadal1896]; Y/Q as the
 * indicator of derailment, [IwnickiAllenStow2004] sec. 2).  The wheel is
 * taken as derailed where the climbing contact's angle has fallen to
 * delta_max / 2 (tan(delta) at 28 % of its steepest value, the wheel risen
 * ~11 mm up its flange: 13.5 mm for S1002 / UIC60-MB) or the rigid search
 * loses the contact: a call with |y| beyond it returns WR_EDERAIL (the
 * solver retries smaller steps and stops with it when the motion itself gets
 * there) instead of integrating a wheelset riding on its flange tip.  Between y_steep and the
 * derailment limit the wheelset may climb and come back (dynamic flange climb).
 *
 * Reuse: the rigid contact and the loaded wheelset depend on the pose (y, psi)
 * only.  A call at exactly the pose of the last successful solve (bit for bit;
 * e.g. the split stepper's velocity iterations, or the output call at the end
 * of a step) skips the normal problem (wr_wrforce_set_loaded) and recomputes
 * only the creepages and creep forces (wr_wrforce_eval): no approximation.
 *
 * The yaw moment takes each spin moment's vertical component as -mz cos d on
 * both wheels, as this provider always has (the force element's resultant
 * has +mz cos d on the right wheel: docs/wheelset.md, "Doubtful"). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "wheelrail/fastsim.h"
#include "wheelrail/hunting.h"
#include "wheelrail/load.h"
#include "wheelrail/rolling.h"
#include "wheelrail/wrforce.h"

struct wr_hunting_profile_contact {
  wr_wrforce *F; /* the force element; its geometry and loaded wheelset */
  wr_geom *g;
  wr_load *L;
  wr_material mat;
  wr_creep_opts creep;
  wr_fastsim_opts fastsim; /* FASTSIM's grid and scheme (creep.fastsim points here) */
  double mu;
  double r_roll;            /* the centred wheelset's free-rolling radius [m]: Omega = V / r_roll */
  double y_steep, y_derail; /* flange climb starts / derailment limit of |y| [m] (header) */
  long calls, failures;
  long solves;    /* normal problems solved (the rest reused the last one) */
  long fallbacks; /* solves without equal wheel loads (the rigid roll's vertical balance) */
  /* the pose of the last successful wr_load_solve: a call at the same (y, psi),
   * bit for bit, reuses it (the normal problem depends on the pose only; the
   * velocities enter through the creepages) */
  int have_pose;
  double pose_y, pose_psi;
  wr_wrforce_result res; /* the element's last evaluation (scratch) */
};

/* The free-rolling radius of the centred wheelset: the rigid contact at
 * y = psi = 0 under the load, then Omega for zero torque about the axle at
 * V = 1 m/s (creepages scale with Omega r / V: the radius does not depend on
 * V).  Without friction (mu = 0) there is no creep force to balance: the mean
 * rolling radius of the loaded contacts. */
static wr_status centre_rolling_radius(wr_hunting_profile_contact *c, double *r) {
  *r = NAN;
  wr_status st = wr_load_solve(c->L, 0.0, 0.0);
  if (wr_is_error(st) || st == WR_NOCONTACT) {
    return st == WR_NOCONTACT ? WR_ENOCONV : st;
  }
  if (!(c->mu > 0.0)) {
    const wr_geom_state *s = wr_load_state(c->L);
    double sum = 0.0;
    int n = 0;
    for (int side = 0; side < 2; ++side) {
      for (int k = 0; k < wr_load_count(c->L, side); ++k) {
        if (wr_load_patch(c->L, side, k)->fn > 0.0) {
          sum += s->c[side][k].rolling_radius;
          n++;
        }
      }
    }
    *r = n > 0 ? sum / n : NAN;
    return n > 0 ? WR_OK : WR_ENOCONV;
  }
  wr_rolling_options ro;
  wr_rolling_options_default(&ro);
  ro.speed = 1.0;
  ro.mu = c->mu;
  ro.creep = c->creep;
  wr_rolling_result rr;
  st = wr_rolling_solve(c->L, &c->mat, &ro, &rr);
  if (st != WR_OK || !(rr.omega > 0.0)) {
    return wr_is_error(st) ? st : WR_ENOCONV;
  }
  *r = ro.speed / rr.omega;
  return WR_OK;
}

/* The provider's FASTSIM default: 12 x 12 midpoint scheme (docs/hunting.md
 * section 6: limit cycles within 1.3 % of the converged FASTSIM's, the
 * library's 20 x 20 original grid 1.9 %, at about half its cost per patch). */
static void provider_fastsim_default(wr_fastsim_opts *o) {
  wr_fastsim_opts_init(o);
  o->nx = o->ny = 12;
  o->scheme = WR_FASTSIM_MIDPOINT;
}

/* The flange-climb limits (header comment): scan the rigid contact at psi = 0
 * outwards.  The steepest angle counts once it is a flange's (above 0.5 rad,
 * the provider's flange classification); from then on a climbing angle below
 * half of it, or the contact lost, is the derailment limit.  No flange contact
 * in the scan (e.g. flat or worn profiles that never reach 0.5 rad within
 * 100 mm): no limit (y_steep NaN, y_derail infinite).  WR_EDGE (a contact on
 * the last segment of the data) is a usable result.  Returns 0, or -1 when no
 * position of the scan has a rigid contact at all. */
static int flange_limits(wr_geom *g, double *y_steep, double *y_derail) {
  const double dy = 1e-4, ymax = 0.1, flange = 0.5;
  double amax = 0.0;
  int any = 0;
  *y_steep = NAN;
  *y_derail = INFINITY;
  wr_geom_state gs;
  for (int i = 0; i * dy <= ymax; ++i) {
    double y = i * dy;
    wr_status st = wr_geom_solve(g, y, 0.0, &gs);
    if (st != WR_OK && st != WR_EDGE) {
      if (isfinite(*y_steep)) {
        *y_derail = y; /* the contact lost beyond the flange's steepest point */
        return 0;
      }
      continue;
    }
    any = 1;
    double a = 0.0;
    for (int side = 0; side < 2; ++side) {
      for (int k = 0; k < gs.n[side]; ++k) {
        a = fmax(a, gs.c[side][k].angle);
      }
    }
    if (a > amax) {
      amax = a;
      if (amax > flange) {
        *y_steep = y;
      }
    } else if (isfinite(*y_steep) && a < 0.5 * amax) {
      *y_derail = y;
      return 0;
    }
  }
  return any ? 0 : -1;
}

wr_status wr_hunting_profile_contact_alloc(const wr_profile *wheel, const wr_profile *rail,
                                           const wr_wheelset_params *ws, const wr_track_params *tr,
                                           wr_normal_model normal, wr_creep_model tangential,
                                           double load, double E, double nu, double mu,
                                           wr_hunting_profile_contact **out, wr_error *err) {
  *out = NULL;
  wr_hunting_profile_contact *c = calloc(1, sizeof *c);
  if (c == NULL) {
    return wr_error_set(err, WR_ENOMEM, NULL, 0, "out of memory");
  }
  wr_status st = wr_material_init(&c->mat, E, nu);
  if (st != WR_OK || !(mu >= 0.0) || !(load > 0.0)) {
    free(c);
    return wr_error_set(err, WR_EDOM, NULL, 0, "material, friction or load out of range");
  }
  if (normal == WR_NORMAL_EXACT || tangential == WR_CREEP_TABLE || tangential == WR_CREEP_EXACT) {
    free(c);
    return wr_error_set(err, WR_EUNSUP, NULL, 0,
                        "the time-domain provider takes the closed-form "
                        "laws and FASTSIM, and no exact normal model");
  }
  provider_fastsim_default(&c->fastsim);
  wr_creep_opts_init(&c->creep, tangential);
  c->creep.fastsim = &c->fastsim;
  wr_wrforce_options o;
  wr_wrforce_options_default(&o);
  o.max_gap = 1e-3;
  o.normal.model = normal;
  o.normal.load = load;
  o.normal.tol = 1e-8;
  /* the 2-DOF wheelset: each wheel carries half the axle load (the model's
   * suspension takes the roll moment, as the flanged provider's N = W/2);
   * height and roll follow from it, the split between a wheel's tread and
   * flange by elasticity (wheelrail/load.h, equal_wheel_loads).  Not the
   * Manchester set-up's roll-moment balance about the axle centre (none
   * exists in steep flange contact), nor the rigid contact's roll, whose
   * vertical-only balance unloads the flanging wheel (5.6 kN vertical
   * against 93.4 kN on the other at y = 6.4 mm) */
  o.normal.equal_wheel_loads = 1;
  o.creep = c->creep;
  o.mu = mu;
  st = wr_wrforce_alloc(wheel, wheel, rail, rail, ws, tr, &c->mat, &o, &c->F, err);
  if (st != WR_OK) {
    free(c);
    return st;
  }
  c->g = wr_wrforce_geom(c->F);
  c->L = wr_wrforce_load(c->F);
  c->mu = mu;
  if (flange_limits(c->g, &c->y_steep, &c->y_derail) != 0) {
    wr_hunting_profile_contact_free(c);
    return wr_error_set(err, WR_ENOCONV, NULL, 0,
                        "no rigid contact of the wheelset between y = 0 and 100 mm");
  }
  st = centre_rolling_radius(c, &c->r_roll);
  if (st != WR_OK) {
    wr_hunting_profile_contact_free(c);
    return wr_error_set(err, st, NULL, 0, "no free rolling of the centred wheelset");
  }
  *out = c;
  return WR_OK;
}

wr_status wr_hunting_profile_contact_flange_limits(const wr_hunting_profile_contact *c,
                                                   double *y_steep, double *y_derail) {
  if (c == NULL || y_steep == NULL || y_derail == NULL) {
    return WR_EINVAL;
  }
  *y_steep = c->y_steep;
  *y_derail = c->y_derail;
  return WR_OK;
}

double wr_hunting_profile_contact_rolling_radius(const wr_hunting_profile_contact *c) {
  return c != NULL ? c->r_roll : NAN;
}

void wr_hunting_profile_contact_free(wr_hunting_profile_contact *c) {
  if (c == NULL) {
    return;
  }
  wr_wrforce_free(c->F);
  free(c);
}

void wr_hunting_profile_contact_stats(const wr_hunting_profile_contact *c, long *calls,
                                      long *failures) {
  *calls = c->calls;
  *failures = c->failures;
}

wr_status wr_hunting_profile_contact_set_fastsim(wr_hunting_profile_contact *c,
                                                 const wr_fastsim_opts *o) {
  if (c == NULL) {
    return WR_EINVAL;
  }
  wr_fastsim_opts def;
  if (o == NULL) {
    provider_fastsim_default(&def);
    o = &def;
  }
  if (o->nx < 1 || o->ny < 1 || o->nx > 1000 || o->ny > 1000 || (int)o->flex < 0 ||
      o->flex > WR_FASTSIM_FLEX1 || (int)o->bound < 0 || o->bound > WR_FASTSIM_ELLIPTIC ||
      (int)o->layout < 0 || o->layout > WR_FASTSIM_RECT || (int)o->scheme < 0 ||
      o->scheme > WR_FASTSIM_MIDPOINT || !(o->pot >= 1.0) || !isfinite(o->pot)) {
    return WR_EDOM;
  }
  c->fastsim = *o;
  return WR_OK;
}

long wr_hunting_profile_contact_solves(const wr_hunting_profile_contact *c) {
  return c->solves;
}

long wr_hunting_profile_contact_fallbacks(const wr_hunting_profile_contact *c) {
  return c->fallbacks;
}

wr_hunting_rc wr_hunting_contact_profile(const wr_hunting_model *model, const wr_hunting_kin *kin,
                                         wr_hunting_forces *out, void *user_data) {
  wr_hunting_profile_contact *c = user_data;
  (void)model;
  c->calls++;
  if (fabs(kin->y) > c->y_derail) {
    return WR_HUNTING_DERAIL; /* riding up the flange towards its tip: stop (header) */
  }
  if (!(c->have_pose && kin->y == c->pose_y && kin->psi == c->pose_psi)) {
    c->have_pose = 0;
    c->solves++;
    wr_status st = wr_wrforce_set_loaded(c->F, kin->y, kin->psi, NULL);
    if (wr_is_error(st) || st == WR_NOCONTACT) {
      c->failures++;
      /* a wheel lifting off or no contact at a trial state: let the integrator
       * retry with a smaller step; errors of the arguments are fatal */
      if (st == WR_EDOM || st == WR_EINVAL) {
        out->status = st;
        return WR_HUNTING_FATAL;
      }
      return WR_HUNTING_RETRY;
    }
    wr_load_info info;
    wr_load_get_info(c->L, &info);
    c->fallbacks += info.balance != WR_LOAD_WHEELS;
    c->have_pose = 1;
    c->pose_y = kin->y;
    c->pose_psi = kin->psi;
  }
  const wr_ws_vel v = {{kin->V, kin->yd, 0.0}, {0.0, 0.0, kin->psid}, kin->V / c->r_roll};
  wr_wrforce_result *res = &c->res;
  if (wr_is_error(wr_wrforce_eval(c->F, &v, NULL, res))) {
    c->failures++;
    return WR_HUNTING_RETRY;
  }
  const wr_geom_state *s = wr_load_state(c->L);
  double fy = 0.0, mz = 0.0;
  if (kin->detail) {
    memset(out->wheel, 0, sizeof out->wheel);
  }
  for (int side = 0; side < 2; ++side) {
    wr_hunting_wheel *wh = &out->wheel[side];
    double best_fn = -1.0;
    for (int k = 0; k < res->n[side]; ++k) {
      const wr_wrforce_contact *rc = &res->c[side][k];
      if (!(rc->fn > 0.0)) {
        continue;
      }
      const wr_contact_point *cp = &s->c[side][k];
      /* track frame: normal N n + creep fx e_x + fy u (u = (sg cos d, -sin d)) */
      double cd = cos(cp->angle);
      double Fx = rc->force[0], Fy = rc->force[1];
      double rx = cp->x_track, ry = cp->y_track - s->y;
      fy += Fy;
      /* yaw moment (about +z, down): (r x F)_z = rx Fy - ry Fx, plus the spin
       * moment's vertical component (taken as -mz cos d: the file comment) */
      mz += rx * Fy - ry * Fx + rc->f.mz * (-cd);
      if (kin->detail) {
        int flange = cp->angle > 0.5; /* beyond ~30 deg: the flange or its root */
        if (flange) {
          wh->fy_flange += Fy;
          wh->fn_flange += rc->fn;
          wh->flange = 1;
        }
        if (!flange && rc->fn > best_fn) {
          best_fn = rc->fn;
          wh->fn = rc->fn;
          wh->fx = rc->f.fx;
          wh->fy = rc->f.fy;
          wh->mz = rc->f.mz;
          wh->xi = rc->creep.xi;
          wh->eta = rc->creep.eta;
          wh->phi = rc->creep.phi;
          wh->r = cp->rolling_radius;
        }
        wh->fy_total += Fy;
      }
    }
    if (kin->detail && best_fn < 0.0) {
      wh->fn = wh->fx = wh->fy = wh->mz = wh->xi = wh->eta = wh->phi = wh->r = NAN;
    }
  }
  out->fy = fy;
  out->mz = mz;
  return WR_HUNTING_OK;
}
