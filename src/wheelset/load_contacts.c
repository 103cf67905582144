/* load_contacts.c -- the loaded wheelset's contact forces at a pose
 * (wheelrail/load.h; the algorithm in load.c's comment).
 *
 * wr_load_reference makes the exact geometry at a reference pose: every
 * contact of the rigid search followed there (wr_geom_follow), for Hertz the
 * shape of its curvatures, for the strip models their strips (sampled once
 * per position, then moved with the wheel).  wr_load_forces evaluates the
 * linear model about that reference at a nearby pose: the Hertz points' gaps
 * moved by their rates, the strips' gaps moved rigidly, each patch solved by
 * its model (or the strip models' power-law surrogate inside Newton's inner
 * iterations), the residuals of the equilibrium and their Jacobian from the
 * patch stiffnesses. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "wheelset/load_internal.h"

void wr_load_empty_patch(wr_patch *p) {
  wr_patch_clear(p);
}

/* Hertz curvature coefficients at a contact point. */
void wr_load_hertz_AB(const wr_contact_point *c, double *A, double *B) {
  *A = 0.5 * c->k_wheel_roll;
  *B = 0.5 * (c->k_wheel_lat + c->k_rail_lat);
}

/* Hertz force for approach delta > 0 with the contact's (current) shape. */
static wr_status hertz_force(wr_load *L, int k, int j, double A, double delta, int fill) {
  wr_hertz h;
  wr_status st = WR_OK;
  if (!(L->slot[k][j].d1 > 0.0)) { /* the approach at 1 N, once per reference */
    st = wr_hertz_solve_shape(&L->slot[k][j].cache, A, 1.0, L->mat.estar, &h);
    if (st != WR_OK) {
      return st;
    }
    L->slot[k][j].d1 = h.delta;
  }
  double x = delta / L->slot[k][j].d1;
  double fn = x * sqrt(x); /* fn = k delta^1.5, k = 1 / delta(1 N)^1.5 */
  wr_patch *p = &L->slot[k][j].patch;
  if (fill) {
    st = wr_hertz_solve_shape(&L->slot[k][j].cache, A, fn, L->mat.estar, &h);
    if (st == WR_OK) {
      st = wr_hertz_fill_patch(&h, L->opt.hertz_nstrip, 0.0, 0.0, p);
    }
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

/* The reference of Hertz contact (k, j) of the followed state: the shape of
 * its curvatures; a point followed onto another's minimum is not active.  An
 * error where a loaded point allows no Hertz ellipse. */
static wr_status reference_hertz(wr_load *L, int k, int j) {
  const wr_geom_state *s = &L->trial;
  const wr_contact_point *c = &s->c[k][j];
  double A, B;
  wr_load_hertz_AB(c, &A, &B);
  L->slot[k][j].d1 = 0.0; /* the curvatures of this reference */
  /* a B/A within 1e-10 of the cached shape's: the shape is exact to
   * ~1e-11 (its sensitivity to the ratio is below 1) */
  wr_hertz_shape *sh = &L->slot[k][j].cache;
  wr_status st = WR_OK;
  if (!(fabs(B / (A * sh->ratio) - 1.0) < WR_LOAD_SHAPE_RTOL)) {
    st = wr_hertz_shape_update(A, B, sh);
  }
  if (st != WR_OK) {
    L->slot[k][j].pst = st;
    if (-c->gap > 0.0) {
      return st; /* a loaded point where Hertz does not apply */
    }
    return WR_OK;
  }
  /* two points followed onto the same minimum are one contact (not
   * two Hertz forces from the same approach) */
  int same = 0;
  for (int i = 0; i < j && !same; ++i) {
    same = L->slot[k][i].active && fabs(s->c[k][i].s_wheel - c->s_wheel) < WR_LOAD_SAME_POINT &&
           fabs(s->c[k][i].s_rail - c->s_rail) < WR_LOAD_SAME_POINT;
  }
  L->slot[k][j].active = !same;
  return WR_OK;
}

/* The reference of strip contact (k, j): its strips, sampled at the pose of
 * the followed state; a point inside an earlier patch's strips is merged into
 * it (not active).  An error of the strips' sampling. */
static wr_status reference_strips(wr_load *L, int k, int j) {
  const wr_geom_state *s = &L->trial;
  const wr_contact_point *c = &s->c[k][j];
  double sgn = k == WR_RIGHT ? 1.0 : -1.0;
  /* a point inside an earlier patch's strips belongs to that patch */
  int merged = 0;
  for (int i = 0; i < j && !merged; ++i) {
    if (!L->slot[k][i].active) {
      continue;
    }
    const wr_contact_point *ci = &s->c[k][i];
    const wr_strips *si = &L->slot[k][i].strips0;
    double ty = cos(ci->angle), tz = -sin(ci->angle); /* side-local tangent */
    double u = sgn * (c->y_track - ci->y_track) * ty + (c->z_track - ci->z_track) * tz;
    merged = u >= si->u[0] - si->du && u <= si->u[si->n - 1] + si->du;
  }
  if (merged) {
    return WR_OK;
  }
  wr_strips *sp = &L->slot[k][j].strips0;
  /* strip width about a tenth of the Hertz half-width b of the point
   * (narrow flange patches), within the option; strips as far as the
   * gap stays below a few times the expected approach */
  double du = L->opt.strip_width, stop = L->opt.strip_stop;
  {
    double A, B;
    wr_load_hertz_AB(c, &A, &B);
    wr_hertz h;
    double cz = fmax(cos(c->angle), WR_LOAD_MIN_COS);
    if (wr_hertz_shape_update(A, B, &L->slot[k][j].cache) == WR_OK &&
        wr_hertz_solve_shape(&L->slot[k][j].cache, A, L->opt.load * 0.5 / cz, L->mat.estar, &h) ==
            WR_OK &&
        h.b > 0.0) {
      du = fmin(du, fmax(h.b / WR_LOAD_STRIPS_PER_B, WR_LOAD_STRIP_MIN_WIDTH));
      stop = fmin(stop, fmax(L->stop_factor * h.delta, WR_LOAD_STRIP_MIN_STOP));
    }
  }
  wr_status st = wr_geom_strips(L->g, s, k, j, du, stop, L->opt.strip_half_width, sp);
  for (int wider = 0; st == WR_ERANGE && wider < WR_LOAD_STRIP_COARSENINGS &&
                      2.0 * floor(L->opt.strip_half_width / du) + 1.0 > sp->cap;
       ++wider) {
    /* more than the capacity's strips would be needed: coarser strips
     * rather than a patch cut at the last one */
    du *= WR_LOAD_STRIP_COARSEN;
    st = wr_geom_strips(L->g, s, k, j, du, stop, L->opt.strip_half_width, sp);
  }
  /* WR_ERANGE left: the strips reach strip_half_width (a patch there
   * reports WR_EDGE) */
  if (wr_is_error(st) && st != WR_ERANGE) {
    return st;
  }
  if (sp->n < 3) {
    return WR_OK;
  }
  L->slot[k][j].active = 1;
  return WR_OK;
}

/* Exact geometry at the pose q (the reference of the linear model below):
 * every contact followed to q; for the strip models its strips (resampled
 * when q is more than resample [m, rad] from their sampling pose); for Hertz
 * the shape of its curvatures.  Also marks contacts merged into another
 * patch. */
wr_status wr_load_reference(wr_load *L, const wr_load_stage *sg, const double q[2],
                            double resample) {
  /* the contacts followed on from the last reference of this solve (closer
   * than the rigid points: fewer refinement steps) */
  const wr_geom_state *from = L->trial_id == L->solve_id ? &L->trial : &L->rigid;
  wr_status gst = wr_geom_follow(L->g, from, q[0], q[1], &L->trial);
  L->trial_id = wr_is_error(gst) ? 0 : L->solve_id;
  if (wr_is_error(gst)) {
    return gst;
  }
  L->qref[0] = q[0];
  L->qref[1] = q[1];
  const wr_geom_state *s = &L->trial;
  int strips_model = wr_load_strips_model(sg->model);
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < s->n[k]; ++j) { /* the contact angles' cosines and sines, once */
      L->slot[k][j].cang = cos(s->c[k][j].angle);
      L->slot[k][j].sang = sin(s->c[k][j].angle);
    }
  }
  /* The strips are sampled once per position and then moved with the wheel:
   * their gaps change by the rigid motion of the wheel point on each strip,
   * n . d - wslope (t . d), first-order exact; resampled when the pose has
   * moved far (30 um, 30 urad), and at the solution when that is more than
   * 5 um, 5 urad from the sampling pose (moved strips are then exact to
   * 0.5 kappa d_t^2 < 1e-9 m). */
  int sample = strips_model && (!L->have_strips || fabs(q[0] - L->qs[0]) > resample ||
                                fabs(q[1] - L->qs[1]) > resample);
  if (sample) {
    L->qs[0] = q[0];
    L->qs[1] = q[1];
    L->have_strips = 1;
    L->strips_gen++;
  }
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < s->n[k]; ++j) {
      if (!sample && strips_model) {
        continue; /* keep the strips and the merging decisions */
      }
      L->slot[k][j].active = 0;
      if (!isfinite(s->c[k][j].gap)) {
        continue;
      }
      wr_status st = strips_model ? reference_strips(L, k, j) : reference_hertz(L, k, j);
      if (st != WR_OK) {
        return st;
      }
    }
  }
  return gst;
}

/* The gaps of a contact's strips at the pose q, moved from the pose qs. */
static void move_strips(wr_load *L, int k, int j, const double q[2], wr_strips *sp) {
  const wr_contact_point *c = &L->trial.c[k][j];
  const wr_strips *s0 = &L->slot[k][j].strips0;
  /* copy the used part only (the arrays hold WR_STRIPS_MAX); all but the
   * gaps are the sampled strips' and stay from the last move of the same
   * sampling */
  if (L->slot[k][j].moved_gen != L->strips_gen) {
    (void)wr_strips_copy(sp, s0); /* the same capacity */
    L->slot[k][j].moved_gen = L->strips_gen;
  } else {
    memcpy(sp->h, s0->h, (size_t)s0->n * sizeof(double));
  }
  double sgn = k == WR_RIGHT ? 1.0 : -1.0;
  double ty = L->slot[k][j].cang, tz = -L->slot[k][j].sang; /* side-local tangent */
  double Ty = sgn * ty, Tz = tz, ny = c->ny, nz = c->nz;    /* track frame */
  double dz = q[0] - L->qs[0], dr = q[1] - L->qs[1];
  for (int m = 0; m < sp->n; ++m) {
    double Y = c->y_track + sgn * sp->u[m] * ty, Z = c->z_track + sp->u[m] * tz;
    double dY = -(Z - L->qs[0]) * dr, dZ = dz + (Y - L->trial.y) * dr;
    sp->h[m] += ny * dY + nz * dZ - sp->wslope[m] * (Ty * dY + Tz * dZ);
  }
}

/* The cosine of contact (k, j)'s angle to the direction its gap is measured
 * in: the track's vertical (the contact angle's cosine), or a rolled rail's
 * own z axis (the geometry's track angle is the rail's minus its side-local
 * roll: docs/geometry.md, sec. 4). */
static double gap_cos(const wr_load *L, int k, int j) {
  double roll = L->trial.rails[k].roll;
  if (roll == 0.0) {
    return L->slot[k][j].cang;
  }
  return cos(L->trial.c[k][j].angle + (k == WR_RIGHT ? roll : -roll));
}

/* Hertz contact (k, j) at the pose q of the linear model about qref: the
 * reference's gap moved by its rates.  WR_NOCONTACT when not touching. */
static wr_status patch_hertz(wr_load *L, int k, int j, const double q[2], int fill) {
  const wr_contact_point *c = &L->trial.c[k][j];
  double dz = q[0] - L->qref[0], dr = q[1] - L->qref[1];
  double gap = c->gap - dz + c->dgap_droll * dr;
  double delta = -gap * gap_cos(L, k, j) * L->dscale[k];
  if (!(delta > 0.0)) {
    return WR_NOCONTACT;
  }
  double A, B;
  wr_load_hertz_AB(c, &A, &B);
  return hertz_force(L, k, j, A, delta, fill);
}

/* Strip contact (k, j) at q: the strips moved there and solved by the
 * stage's model; the surrogate's force, stiffness and centroid kept. */
static wr_status patch_strips(wr_load *L, const wr_load_stage *sg, int k, int j,
                              const double q[2]) {
  const wr_contact_point *c = &L->trial.c[k][j];
  wr_load_slot *sl = &L->slot[k][j];
  wr_patch *p = &sl->patch;
  double sgn = k == WR_RIGHT ? 1.0 : -1.0;
  wr_strips *sp = &sl->strips;
  move_strips(L, k, j, q, sp);
  L->nopt.cache = &sl->scache; /* the patch's shape, warm */
  /* the strips are wr_geom_strips', moved: valid by construction */
  wr_status st = sg->model == WR_NORMAL_EXACT ? wr_load_exact_normal(L, k, j, sp, p)
                                              : wr_normal_solve_trusted(sp, &L->mat, &L->nopt, p);
  double ty = sl->cang, tz = -sl->sang;
  if (sg->model == WR_NORMAL_EXACT && (st == WR_OK || st == WR_EDGE)) {
    wr_load_exact_secant(L, k, j, q, c->y_track + sgn * p->u_c * ty, c->z_track + p->u_c * tz, p);
  }
  sl->N0 = st == WR_OK || st == WR_EDGE ? p->fn : 0.0;
  sl->k0 = st == WR_OK || st == WR_EDGE ? p->stiffness : 0.0;
  sl->cY = c->y_track + sgn * p->u_c * ty;
  sl->cZ = c->z_track + p->u_c * tz;
  sl->patch_uc = p->u_c;
  return st;
}

/* The strip models' surrogate inside the inner iterations: N = N0 (1 + da /
 * d)^1.5, d = 1.5 N0 / k0 (a power law with the patch's force and stiffness
 * at qref), da the change of approach of the centroid point from qref.
 * WR_NOCONTACT when not touching. */
static wr_status patch_surrogate(wr_load *L, int k, int j, const double q[2]) {
  const wr_contact_point *c = &L->trial.c[k][j];
  wr_load_slot *sl = &L->slot[k][j];
  double N0 = sl->N0, kk = sl->k0;
  if (!(N0 > 0.0) || !(kk > 0.0)) {
    return WR_NOCONTACT;
  }
  double Y = sl->cY, Z = sl->cZ;
  double ddr = q[1] - L->qref[1], ddz = q[0] - L->qref[0];
  double da = -(c->ny * (-(Z - L->qref[0]) * ddr) + c->nz * (ddz + (Y - L->trial.y) * ddr));
  double d = 1.5 * N0 / kk, x = 1.0 + da / d;
  if (!(x > 0.0)) {
    return WR_NOCONTACT;
  }
  sl->patch.fn = N0 * pow(x, 1.5);
  sl->patch.stiffness = kk * sqrt(x);
  sl->patch.u_c = sl->patch_uc;
  return WR_OK;
}

/* Contact forces at the pose q from the linear model about the reference:
 * Hertz points' gaps gap + (d gap/dzc) dzc + (d gap/droll) droll, strips'
 * gaps h + rates . dq; curvatures and shapes kept.  fill: complete patches. */
wr_status wr_load_forces(wr_load *L, const wr_load_stage *sg, const double q[2], int fill,
                         int surrogate, wr_load_eval *e) {
  const wr_geom_state *s = &L->trial;
  memset(e, 0, sizeof *e);
  e->R[0] = L->opt.load;
  int strips_model = wr_load_strips_model(sg->model);
  for (int k = 0; k < 2; ++k) {
    double sgn = k == WR_RIGHT ? 1.0 : -1.0;
    for (int j = 0; j < s->n[k]; ++j) {
      const wr_contact_point *c = &s->c[k][j];
      wr_patch *p = &L->slot[k][j].patch;
      wr_load_empty_patch(p);
      if (!L->slot[k][j].active) {
        if (!(L->slot[k][j].pst < 0)) {
          L->slot[k][j].pst = WR_NOCONTACT;
        }
        continue;
      }
      L->slot[k][j].pst = WR_NOCONTACT;
      wr_status st = !strips_model ? patch_hertz(L, k, j, q, fill)
                     : !surrogate  ? patch_strips(L, sg, k, j, q)
                                   : patch_surrogate(L, k, j, q);
      if (st == WR_NOCONTACT) {
        continue;
      }
      L->slot[k][j].pst = st;
      if (wr_is_error(st)) {
        return st;
      }
      double N = p->fn;
      if (!(N > 0.0)) {
        continue;
      }
      e->loaded[k]++;
      /* force along the normal at the pressure centroid (the patch's u axis
       * is the rail tangent, pointing to the field side) */
      double ty = L->slot[k][j].cang, tz = -L->slot[k][j].sang;
      double Y = c->y_track + sgn * p->u_c * ty, Z = c->z_track + p->u_c * tz;
      double ny = c->ny, nz = c->nz;
      double arm = L->opt.equal_wheel_loads ? (k == WR_LEFT ? nz : -nz) * WR_LOAD_WHEELS_LEVER
                                            : (Y - s->y) * nz - (Z - q[0]) * ny;
      e->R[0] += N * nz;
      e->R[1] += N * arm;
      e->fy += N * ny;
      /* Jacobian: d N = stiffness * d approach */
      double da_dz = -nz;
      double da_dr = -(ny * (-(Z - q[0])) + nz * (Y - s->y));
      double kN = p->stiffness;
      e->J[0][0] += kN * da_dz * nz;
      e->J[0][1] += kN * da_dr * nz;
      e->J[1][0] += kN * da_dz * arm;
      e->J[1][1] += kN * da_dr * arm;
    }
  }
  return WR_OK;
}

/* The inner iterations' model: the forces of the linear model about qref,
 * plus Broyden's correction bE (q - qref) of its residual and Jacobian
 * (zero at qref itself, so the exact reference's residual is untouched). */
wr_status wr_load_model_forces(wr_load *L, const wr_load_stage *sg, const double q[2],
                               int surrogate, wr_load_eval *e) {
  wr_status st = wr_load_forces(L, sg, q, 0, surrogate, e);
  if (L->bE_on && !wr_is_error(st)) {
    double d0 = q[0] - L->qref[0], d1 = q[1] - L->qref[1];
    for (int i = 0; i < 2; ++i) {
      e->R[i] += L->bE[i][0] * d0 + L->bE[i][1] * d1;
      e->J[i][0] += L->bE[i][0];
      e->J[i][1] += L->bE[i][1];
    }
  }
  return st;
}
