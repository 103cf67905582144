/* load.c -- the loaded wheelset: normal contact with load sharing between the
 * wheels and between the contact points of each wheel (wheelrail/load.h).
 *
 * Hertz (rigid points): one contact per wheel, the rigid contact; the normal
 * forces N_L, N_R from the statics of the rigid wheelset,
 *     N_L n_zL + N_R n_zR = -W,   N_L m_L + N_R m_R = 0,
 * with n the unit normal from rail into wheel (z down) and m the roll-moment
 * arm (Y - y) n_z - (Z - zc) n_y about the axle centre; then Hertz's ellipse
 * at each (Johnson 1985, sec. 4.2).
 *
 * Elastic load sharing (multi-Hertz: Pascal & Sauvage, VSD 22 (1993) 263-275;
 * Piotrowski & Chollet, VSD 43 (2005) 455-483; semi-Hertzian and
 * Kik-Piotrowski the same with their patches): the wheelset is lowered and
 * rolled, (zc, roll), beyond its rigid contact; every contact point of the
 * rigid search is followed to that pose (wr_geom_follow) and its
 * interpenetration gives a force -- Hertz: approach = -gap cos(angle) (the
 * normal overlap at the deepest point), N = k(A, B) approach^1.5 with
 * A = k_wheel_roll / 2, B = (k_wheel_lat + k_rail_lat) / 2; strip models: the
 * undeformed gap in the patch frame (wr_geom_strips) solved by the model.  A
 * strip patch that reaches another contact point's position takes that point
 * in (one patch, not two).  The force acts along the contact normal at the
 * patch's pressure centroid.  Newton's method on (zc, roll) with the
 * Jacobian from the patch stiffnesses dN/d(approach) and the approach rates
 * d approach / d zc = -n_z, d approach / d roll = -(n_y dY/droll + n_z dZ/droll),
 * dY/droll = -(Z - zc), dZ/droll = Y - y, halving the step while the residual
 * does not decrease.  Converged when |W + sum N n_z| <= tol W and the roll
 * moment <= tol W x 1 m. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "wheelrail/hertz.h"
#include "wheelrail/load.h"

enum { MC = WR_GEOM_MAX_CONTACTS };

struct wr_load {
  wr_geom *g;
  wr_material mat;
  wr_load_options opt;
  wr_normal_options nopt;
  wr_geom_state rigid, state, trial;
  wr_patch patch[2][MC];
  wr_strips strips[2][MC];
  wr_status pst[2][MC];
  wr_hertz_shape cache[2][MC];
  wr_load_info info;
};

void wr_load_options_default(wr_load_options *o) {
  o->model = WR_NORMAL_MULTI_HERTZ;
  o->load = 20e3;
  o->tol = 1e-9;
  o->max_iter = 40;
  o->strip_width = 0.1e-3;
  o->strip_stop = 0.5e-3;
  o->strip_half_width = 25e-3;
  o->hertz_nstrip = 48;
  o->kp_epsilon = 0.55;
}

wr_status wr_load_alloc(wr_geom *g, const wr_material *m, const wr_load_options *o, wr_load **out) {
  *out = NULL;
  if (g == NULL || m == NULL) {
    return WR_EINVAL;
  }
  wr_load_options def;
  if (o == NULL) {
    wr_load_options_default(&def);
    o = &def;
  }
  if (!(o->load > 0.0) || !isfinite(o->load) || !(o->tol > 0.0) || o->max_iter < 1 ||
      !(o->strip_width > 0.0) || !(o->strip_stop > 0.0) || !(o->strip_half_width > 0.0) ||
      o->hertz_nstrip < 1 || o->hertz_nstrip > WR_STRIPS_MAX || !(m->estar > 0.0)) {
    return WR_EDOM;
  }
  if (o->model != WR_NORMAL_HERTZ && o->model != WR_NORMAL_MULTI_HERTZ &&
      o->model != WR_NORMAL_SEMI_HERTZ && o->model != WR_NORMAL_KIK_PIOTROWSKI) {
    return WR_EUNSUP;
  }
  wr_load *L = calloc(1, sizeof *L);
  if (L == NULL) {
    return WR_ENOMEM;
  }
  L->g = g;
  L->mat = *m;
  L->opt = *o;
  wr_normal_options_default(&L->nopt);
  L->nopt.model = o->model;
  L->nopt.kp_epsilon = o->kp_epsilon;
  L->nopt.hertz_nstrip = o->hertz_nstrip;
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < MC; ++j) {
      wr_hertz_shape_invalidate(&L->cache[k][j]);
    }
  }
  *out = L;
  return WR_OK;
}

void wr_load_free(wr_load *L) { free(L); }

static void empty_patch(wr_patch *p) {
  memset(p, 0, offsetof(wr_patch, u));
  p->a = p->b = p->p0 = p->area = p->fn = p->delta = 0.0;
  p->nstrip = 0;
}

/* Hertz curvature coefficients at a contact point. */
static void hertz_AB(const wr_contact_point *c, double *A, double *B) {
  *A = 0.5 * c->k_wheel_roll;
  *B = 0.5 * (c->k_wheel_lat + c->k_rail_lat);
}

/* Hertz patch for approach delta > 0 at contact c, with the shape cache. */
static wr_status hertz_patch(wr_load *L, int k, int j, const wr_contact_point *c, double delta,
                             int fill) {
  double A, B;
  hertz_AB(c, &A, &B);
  wr_status st = wr_hertz_shape_update(A, B, &L->cache[k][j]);
  if (st != WR_OK) {
    return st;
  }
  wr_hertz h1, h;
  st = wr_hertz_solve_shape(&L->cache[k][j], A, 1.0, L->mat.estar, &h1);
  if (st != WR_OK) {
    return st;
  }
  double fn = pow(delta / h1.delta, 1.5); /* fn = k delta^1.5, k = 1 / delta(1 N)^1.5 */
  wr_patch *p = &L->patch[k][j];
  if (fill) {
    st = wr_hertz_solve_shape(&L->cache[k][j], A, fn, L->mat.estar, &h);
    if (st != WR_OK) {
      return st;
    }
    st = wr_hertz_fill_patch(&h, L->opt.hertz_nstrip, 0.0, 0.0, p);
    if (st != WR_OK) {
      return st;
    }
  } else {
    p->fn = fn;
    p->u_c = p->x_c = 0.0;
  }
  p->delta = delta;
  p->stiffness = 1.5 * fn / delta;
  return WR_OK;
}

typedef struct eval_out {
  double R[2];    /* residuals: vertical force [N], roll moment [N m] */
  double J[2][2]; /* d R / d (zc, roll) */
  double fy;
  int loaded[2];  /* loaded patches per side */
} eval_out;

/* Contact forces at the pose (zc, roll): fills L->trial, the patches and the
 * residuals.  fill: complete patches (pressure strips), for the final state. */
static wr_status evaluate(wr_load *L, double zc, double roll, int fill, eval_out *e) {
  wr_status gst = wr_geom_follow(L->g, &L->rigid, zc, roll, &L->trial);
  if (wr_is_error(gst)) {
    return gst;
  }
  const wr_geom_state *s = &L->trial;
  memset(e, 0, sizeof *e);
  e->R[0] = L->opt.load;
  int strips_model = L->opt.model == WR_NORMAL_SEMI_HERTZ || L->opt.model == WR_NORMAL_KIK_PIOTROWSKI;
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < s->n[k]; ++j) {
      const wr_contact_point *c = &s->c[k][j];
      wr_patch *p = &L->patch[k][j];
      L->pst[k][j] = WR_NOCONTACT;
      empty_patch(p);
      if (!isfinite(c->gap)) {
        continue;
      }
      wr_status st;
      if (!strips_model) {
        double delta = -c->gap * cos(c->angle);
        if (!(delta > 0.0)) {
          continue;
        }
        st = hertz_patch(L, k, j, c, delta, fill);
      } else {
        /* a point inside an earlier patch's strips belongs to that patch */
        int merged = 0;
        for (int i = 0; i < j && !merged; ++i) {
          if (L->pst[k][i] != WR_OK && L->pst[k][i] != WR_EDGE) {
            continue;
          }
          const wr_contact_point *ci = &s->c[k][i];
          const wr_strips *si = &L->strips[k][i];
          double ty = cos(ci->angle), tz = -sin(ci->angle); /* side-local tangent */
          double sgn = k == WR_RIGHT ? 1.0 : -1.0;
          double u = sgn * (c->y_track - ci->y_track) * ty + (c->z_track - ci->z_track) * tz;
          merged = si->n > 0 && u >= si->u[0] - si->du && u <= si->u[si->n - 1] + si->du;
        }
        if (merged) {
          continue;
        }
        wr_strips *sp = &L->strips[k][j];
        st = wr_geom_strips(L->g, s, k, j, L->opt.strip_width, L->opt.strip_stop,
                            L->opt.strip_half_width, sp);
        if (wr_is_error(st) && st != WR_ERANGE) {
          return st;
        }
        if (sp->n < 3) {
          continue;
        }
        st = wr_normal_solve(sp, &L->mat, &L->nopt, p);
      }
      if (st == WR_NOCONTACT) {
        continue;
      }
      if (wr_is_error(st)) {
        L->pst[k][j] = st;
        return st;
      }
      L->pst[k][j] = st;
      double N = p->fn;
      if (!(N > 0.0)) {
        continue;
      }
      e->loaded[k]++;
      /* force along the normal at the pressure centroid (the patch's u axis
       * is the rail tangent, pointing to the field side) */
      double sgn = k == WR_RIGHT ? 1.0 : -1.0;
      double ty = cos(c->angle), tz = -sin(c->angle);
      double Y = c->y_track + sgn * p->u_c * ty, Z = c->z_track + p->u_c * tz;
      double ny = c->ny, nz = c->nz;
      double arm = (Y - s->y) * nz - (Z - zc) * ny;
      e->R[0] += N * nz;
      e->R[1] += N * arm;
      e->fy += N * ny;
      /* Jacobian: d N = stiffness * d approach */
      double da_dz = -nz;
      double da_dr = -(ny * (-(Z - zc)) + nz * (Y - s->y));
      double kN = p->stiffness;
      e->J[0][0] += kN * da_dz * nz;
      e->J[0][1] += kN * da_dr * nz;
      e->J[1][0] += kN * da_dz * arm;
      e->J[1][1] += kN * da_dr * arm;
    }
  }
  return gst;
}

static double rnorm(const wr_load *L, const eval_out *e) {
  double a = fabs(e->R[0]) / L->opt.load, b = fabs(e->R[1]) / L->opt.load;
  return a > b ? a : b;
}

/* The rigid points with the statics of the rigid wheelset. */
static wr_status solve_hertz(wr_load *L) {
  const wr_geom_state *r = &L->rigid;
  L->state = *r;
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < r->n[k]; ++j) {
      L->pst[k][j] = WR_NOCONTACT;
      empty_patch(&L->patch[k][j]);
    }
  }
  if (r->n[0] < 1 || r->n[1] < 1) {
    return WR_NOCONTACT;
  }
  double nz[2], m[2], ny[2];
  for (int k = 0; k < 2; ++k) {
    const wr_contact_point *c = &r->c[k][0];
    nz[k] = c->nz;
    ny[k] = c->ny;
    m[k] = (c->y_track - r->y) * c->nz - (c->z_track - r->zc) * c->ny;
  }
  double det = nz[0] * m[1] - nz[1] * m[0];
  if (!(fabs(det) > 0.0)) {
    return WR_ENOCONV;
  }
  double W = L->opt.load;
  double N[2] = {-W * m[1] / det, W * m[0] / det};
  if (!(N[0] > 0.0) || !(N[1] > 0.0)) {
    return WR_NOCONTACT; /* a wheel would have to pull: it lifts */
  }
  wr_status worst = WR_OK;
  for (int k = 0; k < 2; ++k) {
    const wr_contact_point *c = &r->c[k][0];
    double A, B;
    hertz_AB(c, &A, &B);
    wr_hertz h;
    wr_status st = wr_hertz_solve(A, B, N[k], L->mat.estar, &h);
    if (st == WR_OK) {
      st = wr_hertz_fill_patch(&h, L->opt.hertz_nstrip, 0.0, 0.0, &L->patch[k][0]);
      L->patch[k][0].stiffness = h.stiffness;
    }
    L->pst[k][0] = st;
    if (wr_is_error(st)) {
      worst = st;
      L->patch[k][0].fn = N[k]; /* the force stands; only the patch is undefined */
    }
  }
  L->info.fz_residual = W + N[0] * nz[0] + N[1] * nz[1];
  L->info.mx_residual = N[0] * m[0] + N[1] * m[1];
  L->info.fy_total = N[0] * ny[0] + N[1] * ny[1];
  L->info.iterations = 0;
  return worst;
}

/* Newton's method on (zc, roll) -- or zc alone for WR_LOAD_VERTICAL -- from
 * the rigid pose lowered by dz0; the final state with complete patches. */
static wr_status newton(wr_load *L, double dz0, wr_load_balance bal) {
  double q[2] = {L->rigid.zc + dz0, L->rigid.roll};
  eval_out e;
  wr_status st = evaluate(L, q[0], q[1], 0, &e);
  if (wr_is_error(st)) {
    return st;
  }
  int full = bal == WR_LOAD_FULL;
  double r = full ? rnorm(L, &e) : fabs(e.R[0]) / L->opt.load;
  int it = 0;
  for (; it < L->opt.max_iter && r > L->opt.tol; ++it) {
    double dq[2] = {0.0, 0.0};
    double det = e.J[0][0] * e.J[1][1] - e.J[0][1] * e.J[1][0];
    if (e.loaded[0] == 0 && e.loaded[1] == 0) {
      dq[0] = dz0; /* nothing touches: lower the wheelset */
    } else if (!full) {
      dq[0] = e.J[0][0] > 0.0 || e.J[0][0] < 0.0 ? -e.R[0] / e.J[0][0] : dz0;
    } else if (e.loaded[0] == 0 || e.loaded[1] == 0 || !(fabs(det) > 0.0)) {
      /* one wheel carries nothing: roll toward it */
      dq[1] = e.loaded[0] == 0 ? -dz0 / 0.75 : dz0 / 0.75;
    } else {
      dq[0] = -(e.J[1][1] * e.R[0] - e.J[0][1] * e.R[1]) / det;
      dq[1] = -(-e.J[1][0] * e.R[0] + e.J[0][0] * e.R[1]) / det;
    }
    double t = 1.0, rn = INFINITY;
    eval_out en;
    wr_status sn = WR_OK;
    int ok = 0;
    for (int ls = 0; ls < 30; ++ls, t *= 0.5) {
      sn = evaluate(L, q[0] + t * dq[0], q[1] + t * dq[1], 0, &en);
      if (wr_is_error(sn)) {
        continue;
      }
      rn = full ? rnorm(L, &en) : fabs(en.R[0]) / L->opt.load;
      if (rn < r || e.loaded[0] == 0 || e.loaded[1] == 0) {
        ok = 1;
        break;
      }
    }
    if (!ok) {
      return wr_is_error(sn) ? sn : WR_ENOCONV;
    }
    q[0] += t * dq[0];
    q[1] += t * dq[1];
    e = en;
    r = rn;
  }
  st = evaluate(L, q[0], q[1], 1, &e);
  if (wr_is_error(st)) {
    return st;
  }
  L->state = L->trial;
  L->info.fz_residual = e.R[0];
  L->info.mx_residual = e.R[1];
  L->info.fy_total = e.fy;
  L->info.iterations = it;
  L->info.balance = bal;
  if (e.loaded[0] == 0 || e.loaded[1] == 0) {
    return WR_NOCONTACT;
  }
  r = full ? rnorm(L, &e) : fabs(e.R[0]) / L->opt.load;
  if (!(r <= L->opt.tol)) {
    return WR_ENOCONV;
  }
  return st;
}

wr_status wr_load_solve(wr_load *L, double y, double yaw) {
  memset(&L->info, 0, sizeof L->info);
  L->info.fz_residual = L->info.mx_residual = NAN;
  wr_status gst = wr_geom_solve(L->g, y, yaw, &L->rigid);
  if (wr_is_error(gst) || gst == WR_NOCONTACT) {
    L->state = L->rigid;
    return gst;
  }
  if (L->opt.model == WR_NORMAL_HERTZ) {
    wr_status st = solve_hertz(L);
    return st == WR_OK ? gst : st;
  }
  /* starting approach: Hertz with half the load on each primary point */
  double dz0 = 0.0;
  int nd = 0;
  for (int k = 0; k < 2; ++k) {
    const wr_contact_point *c = &L->rigid.c[k][0];
    double A, B;
    hertz_AB(c, &A, &B);
    wr_hertz h;
    double cz = fmax(cos(c->angle), 0.2);
    if (wr_hertz_solve(A, B, 0.5 * L->opt.load / cz, L->mat.estar, &h) == WR_OK) {
      dz0 += h.delta / cz;
      nd++;
    }
  }
  dz0 = nd ? dz0 / nd : 5e-5;
  wr_status st = newton(L, dz0, WR_LOAD_FULL);
  if (st == WR_ENOCONV || st == WR_NOCONTACT) {
    /* no roll-moment equilibrium (steep flange contact): vertical only */
    st = newton(L, dz0, WR_LOAD_VERTICAL);
  }
  if (wr_is_error(st)) {
    return st;
  }
  return st == WR_OK ? gst : st;
}

const wr_geom_state *wr_load_rigid(const wr_load *L) { return &L->rigid; }
const wr_geom_state *wr_load_state(const wr_load *L) { return &L->state; }
int wr_load_count(const wr_load *L, int side) {
  return side == WR_LEFT || side == WR_RIGHT ? L->state.n[side] : 0;
}
const wr_patch *wr_load_patch(const wr_load *L, int side, int k) {
  if ((side != WR_LEFT && side != WR_RIGHT) || k < 0 || k >= L->state.n[side]) {
    return NULL;
  }
  return &L->patch[side][k];
}
const wr_strips *wr_load_strips(const wr_load *L, int side, int k) {
  if ((side != WR_LEFT && side != WR_RIGHT) || k < 0 || k >= L->state.n[side] ||
      (L->opt.model != WR_NORMAL_SEMI_HERTZ && L->opt.model != WR_NORMAL_KIK_PIOTROWSKI)) {
    return NULL;
  }
  return &L->strips[side][k];
}
wr_status wr_load_patch_status(const wr_load *L, int side, int k) {
  if ((side != WR_LEFT && side != WR_RIGHT) || k < 0 || k >= L->state.n[side]) {
    return WR_EDOM;
  }
  return L->pst[side][k];
}
void wr_load_get_info(const wr_load *L, wr_load_info *info) { *info = L->info; }
