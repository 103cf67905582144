/* load_statics.c -- the Hertz model of the loaded wheelset: the rigid contact
 * points with the statics of the rigid wheelset (wheelrail/load.h).
 *
 *     N_L n_zL + N_R n_zR = -W,   N_L m_L + N_R m_R = 0
 * (m the roll-moment arm about the axle centre), or each wheel W/2 with equal
 * wheel loads; where a wheel would have to pull (steep flange contact) the
 * vertical balance only, the load split by the elastic approach of both
 * points at the kinematic roll.  Then Hertz's ellipse at each point (Johnson
 * 1985, sec. 4.2). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "wheelset/load_internal.h"

/* The rigid points with the statics of the rigid wheelset. */
wr_status wr_load_statics(wr_load *L) {
  const wr_geom_state *r = &L->rigid;
  L->state = *r;
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < r->n[k]; ++j) {
      L->slot[k][j].pst = WR_NOCONTACT;
      wr_load_empty_patch(&L->slot[k][j].patch);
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
  if (!(fabs(det) > 0.0) && !L->opt.equal_wheel_loads) {
    return WR_ENOCONV;
  }
  double W = L->opt.load;
  double N[2] = {-W * m[1] / det, W * m[0] / det};
  L->info.balance = WR_LOAD_FULL;
  if (L->opt.equal_wheel_loads) {
    for (int k = 0; k < 2; ++k) {
      N[k] = 0.5 * W / -nz[k];
      /* the residual: left - right load */
      m[k] = (k == WR_LEFT ? nz[k] : -nz[k]) * WR_LOAD_WHEELS_LEVER;
    }
    L->info.balance = WR_LOAD_WHEELS;
  } else if (!(N[0] > 0.0) || !(N[1] > 0.0) || L->opt.vertical_only) {
    /* A wheel would have to pull: no roll-moment equilibrium on these two
     * points (steep flange contact, see load.h).  Vertical balance only, the
     * load split by the elastic approach d of both points at the kinematic
     * roll: N_k = K_k (d cos g_k)^1.5, sum N_k cos g_k = W, so
     * d = (W / sum K_k cos^2.5 g_k)^(2/3). */
    double sumK = 0.0, K[2], cg[2];
    for (int k = 0; k < 2; ++k) {
      const wr_contact_point *c = &r->c[k][0];
      double A, B;
      wr_load_hertz_AB(c, &A, &B);
      wr_hertz h1;
      wr_status st = wr_hertz_shape_update(A, B, &L->slot[k][0].cache);
      if (st == WR_OK) {
        st = wr_hertz_solve_shape(&L->slot[k][0].cache, A, 1.0, L->mat.estar, &h1);
      }
      if (st != WR_OK) {
        L->slot[k][0].pst = st;
        return st;
      }
      cg[k] = -c->nz; /* cos of the contact angle */
      K[k] = 1.0 / pow(h1.delta, 1.5);
      sumK += K[k] * pow(cg[k], 2.5);
    }
    double d = pow(W / sumK, 2.0 / 3.0);
    for (int k = 0; k < 2; ++k) {
      N[k] = K[k] * pow(d * cg[k], 1.5);
    }
    L->info.balance = WR_LOAD_VERTICAL;
  }
  wr_status worst = WR_OK;
  for (int k = 0; k < 2; ++k) {
    const wr_contact_point *c = &r->c[k][0];
    double A, B;
    wr_load_hertz_AB(c, &A, &B);
    wr_hertz h;
    /* the shape warm from the last position (wr_hertz_shape_update) */
    wr_status st = wr_hertz_shape_update(A, B, &L->slot[k][0].cache);
    if (st == WR_OK) {
      st = wr_hertz_solve_shape(&L->slot[k][0].cache, A, N[k], L->mat.estar, &h);
    }
    if (st == WR_OK) {
      st = wr_hertz_fill_patch(&h, L->opt.hertz_nstrip, 0.0, 0.0, &L->slot[k][0].patch);
      L->slot[k][0].patch.stiffness = h.stiffness;
    }
    L->slot[k][0].pst = st;
    if (wr_is_error(st)) {
      worst = st;
      L->slot[k][0].patch.fn = N[k]; /* the force stands; only the patch is undefined */
    }
  }
  L->info.fz_residual = W + N[0] * nz[0] + N[1] * nz[1];
  L->info.mx_residual = N[0] * m[0] + N[1] * m[1];
  L->info.fy_total = N[0] * ny[0] + N[1] * ny[1];
  L->info.iterations = 0;
  return worst;
}
