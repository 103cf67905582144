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
 * moment <= tol W x 1 m.  The linear model is re-made at the result (an exact
 * reference: the contacts followed to that pose) until the reference itself
 * is in equilibrium; Broyden's rank-one corrections of the model from the
 * references' residuals make those outer iterations superlinear (newton()).
 *
 * Equal wheel loads (option equal_wheel_loads, the wheelset of a vehicle
 * model whose suspension takes the roll moment, e.g. the 2-DOF dynamics
 * wheelset, seed 002 eq. 16 with N = W/2 per wheel): the second equation is
 * sum_left N n_z - sum_right N n_z = 0 instead of the roll moment -- each
 * wheel carries W/2 vertically, the split between its tread and flange by
 * elasticity; the same Newton iterations on (zc, roll). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "wheelrail/exact.h"
#include "wheelrail/hertz.h"
#include "wheelrail/load.h"
#include "wheelrail/normal.h"

enum { MC = WR_GEOM_MAX_CONTACTS };

/* Kalker's exact theory per patch (wheelrail/exact.h): one workspace per
 * contact, gridded once per position from the semi-Hertzian patch. */
typedef struct exact_set {
  wr_exact *ws[2][MC];
  double *h;                   /* gap grid buffer */
  size_t hcap;
  unsigned long grid[2][MC];   /* solve_id of the grid (0: none) */
  unsigned long normal[2][MC]; /* solve_id of the pressure in the workspace */
  unsigned long tang[2][MC];   /* solve_id of a tangential solution on it */
  double margin[2][MC];        /* grid margin (widened when the patch reaches the edge) */
  int nedge[2][MC];            /* last exact solve: contact elements on the grid boundary */
  /* the secant stiffness: last exact force sN at pose sq, centroid (sY, sZ) */
  unsigned long sec_id[2][MC];
  double sN[2][MC], sq[2][MC][2], sY[2][MC], sZ[2][MC], sk[2][MC];
  double Nsemi[2][MC], ksemi[2][MC]; /* the first stage's force and stiffness */
  int neval[2][MC];                  /* exact solves of the position so far */
  /* wr_load_exact_prepare: the solve_id it prepared, and each contact's status */
  unsigned long prep_id;
  wr_status prep[2][MC];
} exact_set;

static int is_strips_model(wr_normal_model m) {
  return m == WR_NORMAL_SEMI_HERTZ || m == WR_NORMAL_KIK_PIOTROWSKI || m == WR_NORMAL_EXACT;
}

struct wr_load {
  wr_geom *g;
  wr_material mat;
  wr_load_options opt;
  wr_normal_options nopt;
  wr_geom_state rigid, state, trial;
  wr_patch patch[2][MC];
  wr_strips strips[2][MC];
  wr_status pst[2][MC];
  wr_hertz_shape cache[2][MC];  /* Hertz shapes of the contact points' curvatures */
  /* the linear model about the reference pose qref (exact geometry there) */
  double qref[2];
  int active[2][MC];            /* contact carries a patch (not merged, valid) */
  wr_strips strips0[2][MC];     /* strips at the pose qs (strip models) */
  double qs[2];                 /* pose of strips0 */
  int have_strips;              /* strips0 valid for this position */
  double resample_dz, resample_dr; /* resample the strips beyond this pose change */
  double stop_factor;           /* strips reach where the gap is this many Hertz approaches */
  /* strip models' surrogate for the Newton iterations, per patch: the force
   * N0, stiffness k0 at the pose qref, the centroid point (track) */
  double N0[2][MC], k0[2][MC], cY[2][MC], cZ[2][MC], patch_uc[2][MC];
  struct exact_set *ex; /* the exact model's workspaces (also lent to exact creep) */
  unsigned long solve_id; /* counts the solves (validity of the workspaces' contents) */
  int have_prev;   /* the last solve's elastic offsets from the rigid pose: warm start */
  double prev_dz, prev_droll;
  double dz0; /* start_dz() of this solve (NaN: not yet) */
  unsigned long trial_id; /* solve_id of the followed contacts in trial (0: none) */
  double dscale[2]; /* Hertz approach factor per wheel: 1, except while blending the two
                       sides of a contact jump (solve_wheels_split) */
  double cang[2][MC], sang[2][MC]; /* cos, sin of trial's contact angles (reference()) */
  /* strips0's sampling (counts the resamplings) and the sampling whose
   * invariant arrays strips[k][j] holds (move_strips) */
  unsigned long strips_gen, moved_gen[2][MC];
  wr_load_info info;
  wr_hertz_shape scache[2][MC]; /* semi-Hertzian patches' shapes (warm across solves) */
  double d1[2][MC]; /* multi-Hertz: a contact's approach at 1 N for its shape (0: not yet) */
  /* Broyden's correction of the linear model's Jacobian (newton()): the
   * inner residual is R_model(q) + bE (q - qref) */
  double bE[2][2];
  int bE_on;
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
  o->exact_element = 0.2e-3;
  o->exact_rolling_step = 0.0;
  o->vertical_only = 0;
  o->equal_wheel_loads = 0;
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
      o->hertz_nstrip < 1 || o->hertz_nstrip > WR_STRIPS_MAX || !(m->estar > 0.0) ||
      !(o->kp_epsilon > 0.0 && o->kp_epsilon <= 1.0) ||
      (o->vertical_only != 0 && o->equal_wheel_loads != 0) ||
      (o->model == WR_NORMAL_EXACT && !(o->exact_element >= 1e-6 && o->exact_element <= 0.01)) ||
      !(o->exact_rolling_step >= 0.0) ||
      (o->exact_rolling_step > 0.0 && !(o->exact_rolling_step <= o->exact_element &&
                                        o->exact_rolling_step >= WR_EXACT_MIN_STEP * o->exact_element))) {
    return WR_EDOM;
  }
  if (o->model != WR_NORMAL_HERTZ && o->model != WR_NORMAL_MULTI_HERTZ &&
      o->model != WR_NORMAL_SEMI_HERTZ && o->model != WR_NORMAL_KIK_PIOTROWSKI &&
      o->model != WR_NORMAL_EXACT) {
    return WR_EUNSUP;
  }
  wr_load *L = calloc(1, sizeof *L);
  exact_set *ex = calloc(1, sizeof *ex);
  if (L == NULL || ex == NULL) {
    free(L);
    free(ex);
    return WR_ENOMEM;
  }
  L->ex = ex;
  L->g = g;
  L->mat = *m;
  L->opt = *o;
  wr_normal_options_default(&L->nopt);
  L->nopt.model = o->model == WR_NORMAL_EXACT ? WR_NORMAL_SEMI_HERTZ : o->model; /* exact: first stage */
  L->nopt.kp_epsilon = o->kp_epsilon;
  L->nopt.hertz_nstrip = o->hertz_nstrip;
  L->resample_dz = L->resample_dr = 30e-6;
  L->stop_factor = 2.5;
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < MC; ++j) {
      wr_hertz_shape_invalidate(&L->cache[k][j]);
      wr_hertz_shape_invalidate(&L->scache[k][j]);
    }
  }
  *out = L;
  return WR_OK;
}

void wr_load_free(wr_load *L) {
  if (L == NULL) {
    return;
  }
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < MC; ++j) {
      wr_exact_free(L->ex->ws[k][j]);
    }
  }
  free(L->ex->h);
  free(L->ex);
  free(L);
}

/* Grid the workspace of contact (k, j) for the approximate patch ap (dx the
 * element size), allocating or resizing it; the gap buffer grows with it. */
static wr_status exact_grid(wr_load *L, int k, int j, const wr_patch *ap) {
  exact_set *ex = L->ex;
  double dx = L->opt.exact_element, xc, yc;
  int nx, ny;
  wr_status st = wr_exact_grid_for_patch(ap, dx, dx, ex->margin[k][j], 3, &nx, &ny, &xc, &yc);
  if (st != WR_OK) {
    return st;
  }
  if (ny > WR_STRIPS_MAX) {
    return WR_ERANGE;
  }
  if (ex->ws[k][j] == NULL) {
    st = wr_exact_alloc(nx, ny, dx, dx, &L->mat, WR_EXACT_ESTIMATE, &ex->ws[k][j]);
  } else {
    st = wr_exact_resize(ex->ws[k][j], nx, ny);
  }
  if (st == WR_OK && L->opt.exact_rolling_step > 0.0) {
    /* on every grid (a no-op when set): a failed set (ENOMEM) is retried next time */
    st = wr_exact_set_rolling_step(ex->ws[k][j], L->opt.exact_rolling_step);
  }
  if (st != WR_OK) {
    return st;
  }
  size_t need = (size_t)nx * (size_t)ny;
  if (need > ex->hcap) {
    double *h = realloc(ex->h, need * sizeof *h);
    if (h == NULL) {
      return WR_ENOMEM;
    }
    ex->h = h;
    ex->hcap = need;
  }
  wr_exact_set_centre(ex->ws[k][j], xc, yc);
  ex->grid[k][j] = L->solve_id;
  ex->normal[k][j] = ex->tang[k][j] = 0;
  return WR_OK;
}

/* The exact normal problem of contact (k, j) on the strips sp: gridded from
 * the semi-Hertzian patch of the strips at the first call of a position, the
 * approach is in the gaps (prescribed), warm-started on the same grid. */
static wr_status exact_solve(wr_load *L, int k, int j, const wr_strips *sp, wr_patch *p) {
  exact_set *ex = L->ex;
  wr_status st;
  if (ex->grid[k][j] != L->solve_id) {
    st = wr_normal_semi_hertz(sp, 0.0, L->mat.estar, NULL, p);
    if (st == WR_NOCONTACT || wr_is_error(st)) {
      return st;
    }
    st = exact_grid(L, k, j, p);
    if (st != WR_OK) {
      return st;
    }
  }
  wr_exact *ws = ex->ws[k][j];
  st = wr_exact_gap_from_strips(ws, sp, ex->h);
  if (st != WR_OK) {
    return st;
  }
  wr_exact_opts eo;
  wr_exact_opts_default(&eo);
  /* tolerance tightened along the Newton iterations of a position (each
   * solve warm-started from the last): 1e-5, 1e-7, then 1e-9 -- the force to
   * ~1e-9 at the end, below the equilibrium tolerance */
  eo.warm = ex->normal[k][j] == L->solve_id;
  int nev = eo.warm ? ++ex->neval[k][j] : (ex->neval[k][j] = 0);
  eo.tol_normal = nev == 0 ? 1e-5 : nev == 1 ? 1e-7 : 1e-9;
  wr_exact_normal nr;
  st = wr_exact_normal_solve(ws, ex->h, WR_EXACT_APPROACH, 0.0, &eo, &nr);
  if (st == WR_NOCONTACT) {
    ex->normal[k][j] = 0;
    return st;
  }
  if (wr_is_error(st)) {
    return st;
  }
  ex->normal[k][j] = L->solve_id;
  ex->tang[k][j] = 0;
  ex->nedge[k][j] = nr.nedge;
  st = wr_exact_patch(ws, p);
  if (st != WR_OK) {
    return st;
  }
  /* at the grid boundary (widened by the caller) or cut where the strips end
   * (sampled wider by the caller; reported as WR_EDGE if it stays cut) */
  return nr.nedge > 0 || nr.ncut > 0 ? WR_EDGE : WR_OK;
}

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

/* Hertz force for approach delta > 0 with the contact's (current) shape. */
static wr_status hertz_force(wr_load *L, int k, int j, double A, double delta, int fill) {
  wr_hertz h;
  wr_status st = WR_OK;
  if (!(L->d1[k][j] > 0.0)) { /* the approach at 1 N, once per reference */
    st = wr_hertz_solve_shape(&L->cache[k][j], A, 1.0, L->mat.estar, &h);
    if (st != WR_OK) {
      return st;
    }
    L->d1[k][j] = h.delta;
  }
  double x = delta / L->d1[k][j];
  double fn = x * sqrt(x); /* fn = k delta^1.5, k = 1 / delta(1 N)^1.5 */
  wr_patch *p = &L->patch[k][j];
  if (fill) {
    st = wr_hertz_solve_shape(&L->cache[k][j], A, fn, L->mat.estar, &h);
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

typedef struct eval_out {
  double R[2];    /* residuals: vertical force [N], roll moment [N m] */
  double J[2][2]; /* d R / d (zc, roll) */
  double fy;
  int loaded[2];  /* loaded patches per side */
} eval_out;

/* Exact geometry at the pose q (the reference of the linear model below):
 * every contact followed to q; for the strip models its strips; for Hertz the
 * shape of its curvatures.  Also marks contacts merged into another patch. */
static wr_status reference(wr_load *L, const double q[2]) {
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
  int strips_model = is_strips_model(L->opt.model);
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < s->n[k]; ++j) { /* the contact angles' cosines and sines, once */
      L->cang[k][j] = cos(s->c[k][j].angle);
      L->sang[k][j] = sin(s->c[k][j].angle);
    }
  }
  /* The strips are sampled once per position and then moved with the wheel:
   * their gaps change by the rigid motion of the wheel point on each strip,
   * n . d - wslope (t . d), first-order exact; resampled when the pose has
   * moved far (30 um, 30 urad), and at the solution when that is more than
   * 5 um, 5 urad from the sampling pose (moved strips are then exact to
   * 0.5 kappa d_t^2 < 1e-9 m). */
  int resample = strips_model && (!L->have_strips || fabs(q[0] - L->qs[0]) > L->resample_dz ||
                                  fabs(q[1] - L->qs[1]) > L->resample_dr);
  if (resample) {
    L->qs[0] = q[0];
    L->qs[1] = q[1];
    L->have_strips = 1;
    L->strips_gen++;
  }
  for (int k = 0; k < 2; ++k) {
    double sgn = k == WR_RIGHT ? 1.0 : -1.0;
    for (int j = 0; j < s->n[k]; ++j) {
      const wr_contact_point *c = &s->c[k][j];
      if (!resample && strips_model) {
        continue; /* keep the strips and the merging decisions */
      }
      L->active[k][j] = 0;
      if (!isfinite(c->gap)) {
        continue;
      }
      if (!strips_model) {
        double A, B;
        hertz_AB(c, &A, &B);
        L->d1[k][j] = 0.0; /* the curvatures of this reference */
        /* a B/A within 1e-10 of the cached shape's: the shape is exact to
         * ~1e-11 (its sensitivity to the ratio is below 1) */
        wr_hertz_shape *sh = &L->cache[k][j];
        wr_status st = WR_OK;
        if (!(fabs(B / (A * sh->ratio) - 1.0) < 1e-10)) {
          st = wr_hertz_shape_update(A, B, sh);
        }
        if (st != WR_OK) {
          L->pst[k][j] = st;
          if (-c->gap > 0.0) {
            return st; /* a loaded point where Hertz does not apply */
          }
          continue;
        }
        /* two points followed onto the same minimum are one contact (not
         * two Hertz forces from the same approach) */
        int same = 0;
        for (int i = 0; i < j && !same; ++i) {
          same = L->active[k][i] && fabs(s->c[k][i].s_wheel - c->s_wheel) < 1e-7 &&
                 fabs(s->c[k][i].s_rail - c->s_rail) < 1e-7;
        }
        L->active[k][j] = !same;
        continue;
      }
      /* a point inside an earlier patch's strips belongs to that patch */
      int merged = 0;
      for (int i = 0; i < j && !merged; ++i) {
        if (!L->active[k][i]) {
          continue;
        }
        const wr_contact_point *ci = &s->c[k][i];
        const wr_strips *si = &L->strips0[k][i];
        double ty = cos(ci->angle), tz = -sin(ci->angle); /* side-local tangent */
        double u = sgn * (c->y_track - ci->y_track) * ty + (c->z_track - ci->z_track) * tz;
        merged = u >= si->u[0] - si->du && u <= si->u[si->n - 1] + si->du;
      }
      if (merged) {
        continue;
      }
      wr_strips *sp = &L->strips0[k][j];
      /* strip width about a tenth of the Hertz half-width b of the point
       * (narrow flange patches), within the option; strips as far as the
       * gap stays below a few times the expected approach */
      double du = L->opt.strip_width, stop = L->opt.strip_stop;
      {
        double A, B;
        hertz_AB(c, &A, &B);
        wr_hertz h;
        double cz = fmax(cos(c->angle), 0.2);
        if (wr_hertz_shape_update(A, B, &L->cache[k][j]) == WR_OK &&
            wr_hertz_solve_shape(&L->cache[k][j], A, L->opt.load * 0.5 / cz, L->mat.estar, &h) ==
                WR_OK &&
            h.b > 0.0) {
          du = fmin(du, fmax(h.b / 15.0, 0.01e-3));
          stop = fmin(stop, fmax(L->stop_factor * h.delta, 0.02e-3));
        }
      }
      wr_status st = wr_geom_strips(L->g, s, k, j, du, stop, L->opt.strip_half_width, sp);
      for (int wider = 0; st == WR_ERANGE && wider < 8 &&
                          2.0 * floor(L->opt.strip_half_width / du) + 1.0 > WR_STRIPS_MAX;
           ++wider) {
        /* more than WR_STRIPS_MAX strips would be needed: coarser strips
         * rather than a patch cut at the last one */
        du *= 1.5;
        st = wr_geom_strips(L->g, s, k, j, du, stop, L->opt.strip_half_width, sp);
      }
      /* WR_ERANGE left: the strips reach strip_half_width (a patch there
       * reports WR_EDGE) */
      if (wr_is_error(st) && st != WR_ERANGE) {
        return st;
      }
      if (sp->n < 3) {
        continue;
      }
      L->active[k][j] = 1;
    }
  }
  return gst;
}

/* The gaps of a contact's strips at the pose q, moved from the pose qs. */
static void move_strips(wr_load *L, int k, int j, const double q[2], wr_strips *sp) {
  const wr_contact_point *c = &L->trial.c[k][j];
  const wr_strips *s0 = &L->strips0[k][j];
  /* copy the used part only (the arrays are WR_STRIPS_MAX long); all but the
   * gaps are the sampled strips' and stay from the last move of the same
   * sampling */
  size_t nb = (size_t)s0->n * sizeof(double);
  memcpy(sp->h, s0->h, nb);
  if (L->moved_gen[k][j] != L->strips_gen) {
    sp->n = s0->n;
    sp->du = s0->du;
    sp->iref = s0->iref;
    memcpy(sp->u, s0->u, nb);
    memcpy(sp->ax, s0->ax, nb);
    memcpy(sp->xc, s0->xc, nb);
    memcpy(sp->r, s0->r, nb);
    memcpy(sp->ang, s0->ang, nb);
    memcpy(sp->wslope, s0->wslope, nb);
    L->moved_gen[k][j] = L->strips_gen;
  }
  double sgn = k == WR_RIGHT ? 1.0 : -1.0;
  double ty = L->cang[k][j], tz = -L->sang[k][j]; /* side-local tangent */
  double Ty = sgn * ty, Tz = tz, ny = c->ny, nz = c->nz; /* track frame */
  double dz = q[0] - L->qs[0], dr = q[1] - L->qs[1];
  for (int m = 0; m < sp->n; ++m) {
    double Y = c->y_track + sgn * sp->u[m] * ty, Z = c->z_track + sp->u[m] * tz;
    double dY = -(Z - L->qs[0]) * dr, dZ = dz + (Y - L->trial.y) * dr;
    sp->h[m] += ny * dY + nz * dZ - sp->wslope[m] * (Ty * dY + Tz * dZ);
  }
}

/* The exact patch's stiffness dN/d(approach) for the Newton iterations: the
 * secant through the last two exact solutions of the position (the patch's
 * own estimate 1.5 N / delta is Hertz's, off by the non-Hertzian shape);
 * kept from the last secant while the approach barely changed. */
static void exact_secant(wr_load *L, int k, int j, const double q[2], double Y, double Z,
                         wr_patch *p) {
  exact_set *ex = L->ex;
  if (ex->sec_id[k][j] == L->solve_id) {
    const wr_contact_point *c = &L->trial.c[k][j];
    double ddz = q[0] - ex->sq[k][j][0], ddr = q[1] - ex->sq[k][j][1];
    double da = -(c->ny * (-(ex->sZ[k][j] - ex->sq[k][j][0]) * ddr) +
                  c->nz * (ddz + (ex->sY[k][j] - L->trial.y) * ddr));
    double ks = (p->fn - ex->sN[k][j]) / da;
    if (fabs(da) > 1e-8 && ks > 0.0 && isfinite(ks)) {
      ex->sk[k][j] = ks;
    }
    if (ex->sk[k][j] > 0.0) {
      p->stiffness = ex->sk[k][j];
    }
  } else {
    /* the first exact solution of the position: the semi-Hertzian patch's
     * stiffness, for the exact force at the same pose (k ~ N^(1/3) on a
     * Hertz-like law N ~ delta^1.5) */
    ex->sk[k][j] = 0.0;
    if (ex->Nsemi[k][j] > 0.0 && ex->ksemi[k][j] > 0.0) {
      p->stiffness = ex->ksemi[k][j] * cbrt(p->fn / ex->Nsemi[k][j]);
    }
  }
  ex->sec_id[k][j] = L->solve_id;
  ex->sN[k][j] = p->fn;
  ex->sq[k][j][0] = q[0];
  ex->sq[k][j][1] = q[1];
  ex->sY[k][j] = Y;
  ex->sZ[k][j] = Z;
}

/* Contact forces at the pose q from the linear model about the reference:
 * Hertz points' gaps gap + (d gap/dzc) dzc + (d gap/droll) droll, strips'
 * gaps h + rates . dq; curvatures and shapes kept.  fill: complete patches. */
static wr_status forces(wr_load *L, const double q[2], int fill, int surrogate, eval_out *e) {
  const wr_geom_state *s = &L->trial;
  memset(e, 0, sizeof *e);
  e->R[0] = L->opt.load;
  double dz = q[0] - L->qref[0], dr = q[1] - L->qref[1];
  (void)dz;
  int strips_model = is_strips_model(L->opt.model);
  for (int k = 0; k < 2; ++k) {
    double sgn = k == WR_RIGHT ? 1.0 : -1.0;
    for (int j = 0; j < s->n[k]; ++j) {
      const wr_contact_point *c = &s->c[k][j];
      wr_patch *p = &L->patch[k][j];
      empty_patch(p);
      if (!L->active[k][j]) {
        if (!(L->pst[k][j] < 0)) {
          L->pst[k][j] = WR_NOCONTACT;
        }
        continue;
      }
      L->pst[k][j] = WR_NOCONTACT;
      wr_status st;
      if (!strips_model) {
        double gap = c->gap - dz + c->dgap_droll * dr;
        double delta = -gap * L->cang[k][j] * L->dscale[k];
        if (!(delta > 0.0)) {
          continue;
        }
        double A, B;
        hertz_AB(c, &A, &B);
        st = hertz_force(L, k, j, A, delta, fill);
      } else if (!surrogate) {
        wr_strips *sp = &L->strips[k][j];
        move_strips(L, k, j, q, sp);
        L->nopt.cache = &L->scache[k][j]; /* the patch's shape, warm */
        /* the strips are wr_geom_strips', moved: valid by construction */
        st = L->opt.model == WR_NORMAL_EXACT ? exact_solve(L, k, j, sp, p)
                                             : wr_normal_solve_trusted(sp, &L->mat, &L->nopt, p);
        double ty = L->cang[k][j], tz = -L->sang[k][j];
        if (L->opt.model == WR_NORMAL_EXACT && (st == WR_OK || st == WR_EDGE)) {
          exact_secant(L, k, j, q, c->y_track + sgn * p->u_c * ty, c->z_track + p->u_c * tz, p);
        }
        L->N0[k][j] = st == WR_OK || st == WR_EDGE ? p->fn : 0.0;
        L->k0[k][j] = st == WR_OK || st == WR_EDGE ? p->stiffness : 0.0;
        L->cY[k][j] = c->y_track + sgn * p->u_c * ty;
        L->cZ[k][j] = c->z_track + p->u_c * tz;
        L->patch_uc[k][j] = p->u_c;
      } else {
        /* the surrogate: N = N0 (1 + da / d)^1.5, d = 1.5 N0 / k0 (a power
         * law with the patch's force and stiffness at qref), da the change of
         * approach of the centroid point from qref */
        st = WR_OK;
        double N0 = L->N0[k][j], kk = L->k0[k][j];
        if (!(N0 > 0.0) || !(kk > 0.0)) {
          continue;
        }
        double Y = L->cY[k][j], Z = L->cZ[k][j];
        double ddr = q[1] - L->qref[1], ddz = q[0] - L->qref[0];
        double da = -(c->ny * (-(Z - L->qref[0]) * ddr) + c->nz * (ddz + (Y - s->y) * ddr));
        double d = 1.5 * N0 / kk, x = 1.0 + da / d;
        if (!(x > 0.0)) {
          continue;
        }
        p->fn = N0 * pow(x, 1.5);
        p->stiffness = kk * sqrt(x);
        p->u_c = L->patch_uc[k][j];
      }
      if (st == WR_NOCONTACT) {
        continue;
      }
      L->pst[k][j] = st;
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
      double ty = L->cang[k][j], tz = -L->sang[k][j];
      double Y = c->y_track + sgn * p->u_c * ty, Z = c->z_track + p->u_c * tz;
      double ny = c->ny, nz = c->nz;
      double arm = L->opt.equal_wheel_loads ? (k == WR_LEFT ? nz : -nz) * 1.0 /* m */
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
static wr_status model_forces(wr_load *L, const double q[2], int surrogate, eval_out *e) {
  wr_status st = forces(L, q, 0, surrogate, e);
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
  if (!(fabs(det) > 0.0) && !L->opt.equal_wheel_loads) {
    return WR_ENOCONV;
  }
  double W = L->opt.load;
  double N[2] = {-W * m[1] / det, W * m[0] / det};
  L->info.balance = WR_LOAD_FULL;
  if (L->opt.equal_wheel_loads) {
    for (int k = 0; k < 2; ++k) {
      N[k] = 0.5 * W / -nz[k];
      m[k] = (k == WR_LEFT ? nz[k] : -nz[k]) * 1.0; /* the residual: left - right load */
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
      hertz_AB(c, &A, &B);
      wr_hertz h1;
      wr_status st = wr_hertz_shape_update(A, B, &L->cache[k][0]);
      if (st == WR_OK) {
        st = wr_hertz_solve_shape(&L->cache[k][0], A, 1.0, L->mat.estar, &h1);
      }
      if (st != WR_OK) {
        L->pst[k][0] = st;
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
    hertz_AB(c, &A, &B);
    wr_hertz h;
    /* the shape warm from the last position (wr_hertz_shape_update) */
    wr_status st = wr_hertz_shape_update(A, B, &L->cache[k][0]);
    if (st == WR_OK) {
      st = wr_hertz_solve_shape(&L->cache[k][0], A, N[k], L->mat.estar, &h);
    }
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

static double resid(const wr_load *L, const eval_out *e, int full) {
  return full ? rnorm(L, e) : fabs(e->R[0]) / L->opt.load;
}

/* The starting approach (when there is no previous solution to start from,
 * and the step when nothing touches): Hertz with half the load on each
 * primary point; computed on first use in a solve. */
static double start_dz(wr_load *L) {
  if (!isnan(L->dz0)) {
    return L->dz0;
  }
  double dz0 = 0.0;
  int nd = 0;
  for (int k = 0; k < 2; ++k) {
    const wr_contact_point *c = &L->rigid.c[k][0];
    double A, B;
    hertz_AB(c, &A, &B);
    wr_hertz h;
    double cz = fmax(cos(c->angle), 0.2);
    /* warm from the contact's shape, which is left as it is (it may be in
     * use by the iterations) */
    wr_hertz_shape sh = L->cache[k][0];
    if (wr_hertz_shape_update(A, B, &sh) == WR_OK &&
        wr_hertz_solve_shape(&sh, A, 0.5 * L->opt.load / cz, L->mat.estar, &h) == WR_OK) {
      dz0 += h.delta / cz;
      nd++;
    }
  }
  dz0 = nd ? dz0 / nd : 5e-5;
  L->dz0 = dz0;
  return dz0;
}

/* Newton's method on q = (zc, roll) -- or zc alone for WR_LOAD_VERTICAL -- on
 * the linear model about the reference pose qref; returns 0 when converged to
 * tol, -1 when a wheel stays unloaded, -2 when the line search fails. */
static int inner(wr_load *L, double q[2], wr_load_balance bal, eval_out *e, int *iters) {
  int full = bal != WR_LOAD_VERTICAL;
  int sur = is_strips_model(L->opt.model);
  if (wr_is_error(model_forces(L, q, sur, e))) {
    return -2;
  }
  double r = resid(L, e, full);
  int unloaded = 0;
  for (int it = 0; it < L->opt.max_iter; ++it, ++*iters) {
    if (!(r > L->opt.tol)) {
      return 0;
    }
    unloaded = (e->loaded[0] == 0 || e->loaded[1] == 0) ? unloaded + 1 : 0;
    if (full && unloaded > 4) {
      return -1;
    }
    double dq[2] = {0.0, 0.0};
    double det = e->J[0][0] * e->J[1][1] - e->J[0][1] * e->J[1][0];
    if (e->loaded[0] == 0 && e->loaded[1] == 0) {
      dq[0] = start_dz(L); /* nothing touches: lower the wheelset */
    } else if (!full) {
      dq[0] = fabs(e->J[0][0]) > 0.0 ? -e->R[0] / e->J[0][0] : start_dz(L);
    } else if (e->loaded[0] == 0 || e->loaded[1] == 0 || !(fabs(det) > 0.0)) {
      dq[1] = (e->loaded[0] == 0 ? -start_dz(L) : start_dz(L)) / 0.75; /* roll toward the unloaded wheel */
    } else {
      dq[0] = -(e->J[1][1] * e->R[0] - e->J[0][1] * e->R[1]) / det;
      dq[1] = -(-e->J[1][0] * e->R[0] + e->J[0][0] * e->R[1]) / det;
    }
    double t = 1.0, rn = INFINITY, qn[2];
    eval_out en;
    int ok = 0;
    for (int ls = 0; ls < 30; ++ls, t *= 0.5) {
      qn[0] = q[0] + t * dq[0];
      qn[1] = q[1] + t * dq[1];
      if (wr_is_error(model_forces(L, qn, sur, &en))) {
        continue;
      }
      rn = resid(L, &en, full);
      if (rn < r || e->loaded[0] == 0 || e->loaded[1] == 0) {
        ok = 1;
        break;
      }
    }
    if (!ok) {
      return -2;
    }
    q[0] = qn[0];
    q[1] = qn[1];
    *e = en;
    r = rn;
  }
  return r > L->opt.tol ? -2 : 0;
}

/* Broyden's update of the model correction once the exact residual e->R at
 * the new reference q is known (the last reference was qp, where the
 * corrected model was solved: it predicted zero at q, so e->R is its error):
 * bE += R dq^T / |dq|^2.  Only the vertical force in vertical balance. */
static void broyden_update(wr_load *L, const double qp[2], const double q[2], const eval_out *e,
                           int full) {
  double d0 = q[0] - qp[0], d1 = full ? q[1] - qp[1] : 0.0, n2 = d0 * d0 + d1 * d1;
  if (!(n2 > 0.0)) {
    return;
  }
  for (int i = 0; i < (full ? 2 : 1); ++i) {
    L->bE[i][0] += e->R[i] * d0 / n2;
    L->bE[i][1] += e->R[i] * d1 / n2;
  }
}

/* The equilibrium: Newton on the linear model about an exact reference,
 * re-linearised at the result until the exact geometry there is in
 * equilibrium.  The linear model keeps the contact points' positions,
 * normals and curvatures (and the strip models their patches' stiffness) of
 * the reference, so its Jacobian misses their change with the pose and the
 * re-linearisations converge linearly (error ratio ~1e-3); Broyden's rank-one
 * updates of a correction to it (broyden_update, model_forces) from the exact
 * residuals make that superlinear.  Not for the exact model (its secant
 * stiffness does the same).  Leaves the final state with complete patches. */
static wr_status newton(wr_load *L, wr_load_balance bal) {
  double q[2] = {L->rigid.zc, L->rigid.roll};
  /* every attempt follows the contacts from the rigid points (a failed
   * attempt's last reference may have lost some) */
  L->trial_id = 0;
  if (L->have_prev && bal == WR_LOAD_FULL) {
    q[0] = L->rigid.zc + L->prev_dz;
    q[1] = L->rigid.roll + L->prev_droll;
  } else if (L->have_prev && L->opt.model == WR_NORMAL_EXACT) {
    q[0] = L->rigid.zc + L->prev_dz; /* from the semi-Hertzian solution */
    if (bal == WR_LOAD_WHEELS) {
      q[1] = L->rigid.roll + L->prev_droll; /* its roll too (this very pose's) */
    }
  } else {
    q[0] = L->rigid.zc + start_dz(L);
  }
  int full = bal != WR_LOAD_VERTICAL, iters = 0, outer = 0;
  eval_out e;
  wr_status st = WR_OK;
  memset(L->bE, 0, sizeof L->bE);
  L->bE_on = L->opt.model != WR_NORMAL_EXACT;
  double qp[2] = {NAN, NAN}, rp = INFINITY; /* the last reference and its residual */
  /* fresh: the patches and e are the exact reference's at q (no step since);
   * the semi-Hertzian and Kik-Piotrowski patches need no second evaluation
   * there (the exact model's solves tighten their tolerance per call: it
   * keeps its evaluations) */
  int fresh = 0, reuse = L->opt.model == WR_NORMAL_SEMI_HERTZ ||
                         L->opt.model == WR_NORMAL_KIK_PIOTROWSKI;
  for (; outer < 12; ++outer) {
    double qs0 = L->qs[0], qs1 = L->qs[1];
    int had_strips = L->have_strips;
    st = reference(L, q);
    if (wr_is_error(st)) {
      return st;
    }
    if (wr_is_error(forces(L, q, 0, 0, &e))) {
      return WR_ENOCONV;
    }
    double rr = resid(L, &e, full);
    if (!(rr > L->opt.tol) && e.loaded[0] > 0 && e.loaded[1] > 0) {
      fresh = 1;
      break; /* the exact reference itself is in equilibrium */
    }
    if (L->bE_on) {
      /* a resampling changes the strip model itself: no update from it */
      int resampled = is_strips_model(L->opt.model) &&
                      (!had_strips || L->qs[0] != qs0 || L->qs[1] != qs1);
      if (!(rr < rp)) {
        memset(L->bE, 0, sizeof L->bE); /* no progress: drop the correction */
      } else if (!resampled) {
        broyden_update(L, qp, q, &e, full);
      }
      qp[0] = q[0];
      qp[1] = q[1];
      rp = rr;
    }
    int r = inner(L, q, bal, &e, &iters);
    if (r == -1) {
      return WR_NOCONTACT;
    }
    if (r != 0) {
      return WR_ENOCONV;
    }
  }
  if (outer >= 12) {
    return WR_ENOCONV;
  }
  if (is_strips_model(L->opt.model)) {
    /* the strips sampled at (or within 5 um, 5 urad of) the solution itself,
     * where moved strips are exact to 0.5 kappa d^2 < 1e-9 m; iterate on if
     * that moves the solution */
    int ok = 0;
    for (int extra = 0; extra < 6 && !ok; ++extra) {
      int far = fabs(q[0] - L->qs[0]) > 5e-6 || fabs(q[1] - L->qs[1]) > 5e-6;
      if (!far && fresh && reuse) {
        ok = 1; /* converged at this very reference: the same strips again */
        break;
      }
      fresh = 0;
      L->resample_dz = L->resample_dr = far ? 0.0 : INFINITY;
      st = reference(L, q);
      L->resample_dz = L->resample_dr = 30e-6;
      if (wr_is_error(st)) {
        return st;
      }
      if (wr_is_error(forces(L, q, 0, 0, &e))) {
        return WR_ENOCONV;
      }
      double rr = resid(L, &e, full);
      if (!(rr > L->opt.tol)) {
        ok = 1;
        fresh = 1;
        break;
      }
      if (L->bE_on) {
        if (far || !(rr < rp)) {
          rp = rr; /* resampled: the model changed; the next step updates */
        } else {
          broyden_update(L, qp, q, &e, full);
          rp = rr;
        }
        qp[0] = q[0];
        qp[1] = q[1];
      }
      if (inner(L, q, bal, &e, &iters) != 0) {
        return WR_ENOCONV;
      }
    }
    if (!ok) {
      return WR_ENOCONV;
    }
  }
  if (!(fresh && reuse)) {
    forces(L, q, 1, 0, &e); /* the complete patches (Hertz: fill) */
  }
  if (resid(L, &e, full) > L->opt.tol) {
    return WR_ENOCONV;
  }
  L->state = L->trial;
  L->info.fz_residual = e.R[0];
  L->info.mx_residual = e.R[1];
  L->info.fy_total = e.fy;
  L->info.iterations = iters;
  L->info.outer = outer + 1;
  L->info.balance = bal;
  L->have_prev = 1;
  L->prev_dz = q[0] - L->rigid.zc;
  L->prev_droll = q[1] - L->rigid.roll;
  if (e.loaded[0] == 0 || e.loaded[1] == 0) {
    return WR_NOCONTACT;
  }
  return st;
}

/* Equal wheel loads where Newton's method fails (steep flange contact: the
 * followed contacts' linear model is poor over the large approach there).
 * Each wheel's vertical load is monotone in its own approach
 * u_k = dz + a_k droll (a_k = -d gap / d roll of its primary rigid contact),
 * nearly independent of the other wheel's: Gauss-Seidel over the two wheels,
 * each a bracketed regula falsi (Illinois) on the exact forces. */
static int wheels_eval(wr_load *L, const double u[2], const double a[2], double q[2], double Q[2],
                       eval_out *e) {
  double dr = (u[1] - u[0]) / (a[1] - a[0]);
  q[0] = L->rigid.zc + u[0] - a[0] * dr;
  q[1] = L->rigid.roll + dr;
  L->trial_id = 0; /* followed from the rigid points: the same forces at the same u */
  if (wr_is_error(reference(L, q)) || wr_is_error(forces(L, q, 0, 0, e))) {
    return -1;
  }
  double sum = e->R[0] - L->opt.load; /* sum N n_z over both wheels */
  Q[WR_LEFT] = -0.5 * (sum + e->R[1]);
  Q[WR_RIGHT] = -0.5 * (sum - e->R[1]);
  return 0;
}

/* One wheel's approach u[k] for its load W/2 (the other's fixed): bracketed
 * Illinois regula falsi.  Returns 0 converged (|Q_k - W/2| <= tol), 1 when
 * the bracket closed on a jump of the load (lo, hi: its two sides), < 0 on
 * failure (-2: no approach carries the load). */
static int wheel_root(wr_load *L, int k, double u[2], const double a[2], double tol, double step,
                      double *lo_out, double *hi_out) {
  const double half = 0.5 * L->opt.load;
  double q[2], Q[2];
  eval_out e;
  if (wheels_eval(L, u, a, q, Q, &e) != 0) {
    return -1;
  }
  double f = Q[k] - half;
  if (fabs(f) <= tol) {
    return 0;
  }
  double lo = NAN, hi = NAN, flo = NAN, fhi = NAN;
  (f < 0.0 ? (lo = u[k], flo = f) : (hi = u[k], fhi = f));
  for (int b = 0; b < 40 && (isnan(lo) || isnan(hi)); ++b, step *= 2.0) {
    u[k] += isnan(hi) ? step : -step;
    if (wheels_eval(L, u, a, q, Q, &e) != 0) {
      return -1;
    }
    f = Q[k] - half;
    (f < 0.0 ? (lo = u[k], flo = f) : (hi = u[k], fhi = f));
  }
  if (isnan(lo) || isnan(hi)) {
    return -2;
  }
  /* Illinois on a smooth load; a jump shows as a bracket below 1 nm with
   * the loads at its ends (not the Illinois-weighted values) still more
   * than 1e-3 W apart (a Hertz contact changes by ~2 N over 1 nm) */
  double Flo = flo, Fhi = fhi;
  int side = 0;
  for (int it = 0; it < 200 && fabs(f) > tol; ++it) {
    if (hi - lo <= 1e-9 && Fhi - Flo > 1e-3 * L->opt.load) {
      *lo_out = lo;
      *hi_out = hi;
      u[k] = hi;
      return 1;
    }
    if (hi - lo <= 1e-15 * fmax(fabs(hi), 1e-3)) {
      return 0; /* converged to the resolution of u */
    }
    u[k] = (lo * fhi - hi * flo) / (fhi - flo);
    if (!(u[k] > lo && u[k] < hi)) {
      u[k] = 0.5 * (lo + hi);
    }
    if (wheels_eval(L, u, a, q, Q, &e) != 0) {
      return -1;
    }
    f = Q[k] - half;
    if (f < 0.0) {
      lo = u[k];
      flo = Flo = f;
      fhi *= side == -1 ? 0.5 : 1.0;
      side = -1;
    } else {
      hi = u[k];
      fhi = Fhi = f;
      flo *= side == 1 ? 0.5 : 1.0;
      side = 1;
    }
  }
  return 0;
}

/* The jump of wheel k's load near u[k] at the current pose of the other
 * wheel: bisection within u[k] -+ w0 until the bracket is below 1 nm.
 * 1 with the bracket (lo, hi) when it straddles W/2, 0 otherwise. */
static int wheel_jump(wr_load *L, int k, double u[2], const double a[2], double w0, double *lo,
                      double *hi) {
  const double half = 0.5 * L->opt.load;
  double q[2], Q[2], uk = u[k];
  eval_out e;
  double l = uk - w0, h = uk + w0;
  u[k] = l;
  int ok = wheels_eval(L, u, a, q, Q, &e) == 0 && Q[k] < half;
  u[k] = h;
  ok = ok && wheels_eval(L, u, a, q, Q, &e) == 0 && Q[k] > half;
  while (ok && h - l > 1e-9) {
    u[k] = 0.5 * (l + h);
    if (wheels_eval(L, u, a, q, Q, &e) != 0) {
      ok = 0;
      break;
    }
    (Q[k] < half ? (l = u[k]) : (h = u[k]));
  }
  u[k] = ok ? h : uk;
  *lo = l;
  *hi = h;
  return ok;
}

/* From the rigid contact (not the last solve's offsets): the same pose, the
 * same result. */
static wr_status solve_wheels_split(wr_load *L) {
  L->trial_id = 0;
  L->info.blended = 0;
  L->dscale[0] = L->dscale[1] = 1.0;
  const double half = 0.5 * L->opt.load, tol = 0.25 * L->opt.tol * L->opt.load;
  double a[2], u[2], q[2], Q[2];
  for (int k = 0; k < 2; ++k) {
    if (L->rigid.n[k] < 1) {
      return WR_NOCONTACT;
    }
    a[k] = -L->rigid.c[k][0].dgap_droll;
    u[k] = start_dz(L);
  }
  if (!(fabs(a[1] - a[0]) > 0.1)) {
    return WR_ENOCONV;
  }
  eval_out e;
  int jump[2] = {0, 0}, done = 0;
  double lo[2] = {NAN, NAN}, hi[2] = {NAN, NAN};
  /* each wheel at W/2 (its root, the other wheel fixed; nearly independent),
   * or -- at most one wheel -- on a jump of its load that straddles W/2:
   * then the other wheel's root at that pose and the jump located again
   * there, until neither moves */
  for (int sweep = 0; sweep < 20 && !done; ++sweep) {
    done = 1;
    for (int k = 0; k < 2; ++k) {
      if (jump[k]) {
        if (wheel_jump(L, k, u, a, 1e-8, &lo[k], &hi[k])) {
          continue;
        }
        jump[k] = 0;
      } else if (sweep > 0) {
        if (wheels_eval(L, u, a, q, Q, &e) != 0) {
          return WR_ENOCONV;
        }
        /* beside a jump (located to 1 nm, which moves this wheel's load by
         * ~0.02 N) the other wheel is balanced to 1e-6 W */
        if (fabs(Q[k] - half) <= (jump[1 - k] ? fmax(tol, 1e-6 * L->opt.load) : tol)) {
          continue;
        }
      }
      double step = fmax(0.05 * fabs(u[k]), 1e-7); /* the first bracket: 5 % of the approach */
      int r = wheel_root(L, k, u, a, tol, step, &lo[k], &hi[k]);
      if (r < 0) {
        return r == -2 ? WR_NOCONTACT : WR_ENOCONV;
      }
      jump[k] = r;
      done = 0;
    }
  }
  if (!done || (jump[0] && jump[1])) {
    return WR_ENOCONV;
  }
  int k = jump[0] ? 0 : 1, other = 1 - k;
  wr_contact_point cl[WR_GEOM_MAX_CONTACTS];
  wr_patch pl[WR_GEOM_MAX_CONTACTS];
  wr_status sl[WR_GEOM_MAX_CONTACTS];
  int nl = 0;
  if (jump[k]) {
    /* the bracket closed on a jump of the wheel's load: the deepest point
     * of a near-conformal contact (flange root against the gauge corner)
     * jumping between the flange face and the root, two states at the same
     * pose (|hi - lo| < 1e-9 m) carrying Q_lo < W/2 < Q_hi.  The wheel's
     * patches are the two states' blended, weights w and 1 - w with
     * w Q_lo + (1 - w) Q_hi = W/2 (Hertz: N ~ approach^1.5, the approaches
     * scaled by w^(2/3)): the load moving continuously from one side of the
     * jump to the other across the band of poses where it straddles W/2,
     * as in a conformal patch covering both.  The strip models have no such
     * blend: not converged (their caller falls back). */
    if (is_strips_model(L->opt.model) || L->opt.model == WR_NORMAL_EXACT) {
      return WR_ENOCONV;
    }
    double Qs[2];
    const double us[2] = {lo[k], hi[k]};
    for (int i = 0; i < 2; ++i) {
      u[k] = us[i];
      if (wheels_eval(L, u, a, q, Q, &e) != 0) {
        return WR_ENOCONV;
      }
      Qs[i] = Q[k];
    }
    double w = (Qs[1] - half) / (Qs[1] - Qs[0]);
    u[k] = lo[k];
    L->dscale[k] = pow(w, 2.0 / 3.0);
    if (wheels_eval(L, u, a, q, Q, &e) != 0) {
      return WR_ENOCONV;
    }
    forces(L, q, 1, 0, &e);
    for (int j = 0; j < L->trial.n[k]; ++j) {
      if (L->patch[k][j].fn > 0.0 && nl < WR_GEOM_MAX_CONTACTS) {
        cl[nl] = L->trial.c[k][j];
        pl[nl] = L->patch[k][j];
        sl[nl++] = L->pst[k][j];
      }
    }
    u[k] = hi[k];
    L->dscale[k] = pow(1.0 - w, 2.0 / 3.0);
  }
  (void)other;
  if (wheels_eval(L, u, a, q, Q, &e) != 0) {
    return WR_ENOCONV;
  }
  forces(L, q, 1, 0, &e); /* the complete patches (Hertz: fill) */
  if (L->trial.n[k] + nl > WR_GEOM_MAX_CONTACTS) {
    L->dscale[0] = L->dscale[1] = 1.0;
    return WR_ENOCONV; /* no room for the other side's patches */
  }
  L->state = L->trial;
  /* the other side of the jump: its patches appended to the wheel's */
  for (int i = 0; i < nl; ++i) {
    int j = L->state.n[k]++;
    L->state.c[k][j] = cl[i];
    L->patch[k][j] = pl[i];
    L->pst[k][j] = sl[i];
    e.R[0] += pl[i].fn * cl[i].nz;
    e.R[1] += pl[i].fn * (k == WR_LEFT ? cl[i].nz : -cl[i].nz);
    e.fy += pl[i].fn * cl[i].ny;
    e.loaded[k]++;
  }
  L->dscale[0] = L->dscale[1] = 1.0;
  double rtol = fmax(L->opt.tol, nl > 0 ? 2e-6 : 0.0) * L->opt.load;
  if (!(fabs(e.R[0]) <= rtol && fabs(e.R[1]) <= rtol)) {
    return WR_ENOCONV;
  }
  L->info.fz_residual = e.R[0];
  L->info.mx_residual = e.R[1];
  L->info.fy_total = e.fy;
  L->info.balance = WR_LOAD_WHEELS;
  L->info.blended = nl > 0;
  L->have_prev = 1;
  L->prev_dz = q[0] - L->rigid.zc;
  L->prev_droll = q[1] - L->rigid.roll;
  return e.loaded[0] == 0 || e.loaded[1] == 0 ? WR_NOCONTACT : WR_OK;
}

/* The strip models (and Multi-Hertz): full balance, or vertical only where
 * no roll-moment equilibrium exists; strips widened while a patch reaches
 * their end. */
static wr_status solve_strips(wr_load *L) {
  wr_status st = WR_OK;
  L->stop_factor = 2.5;
  for (int widen = 0; widen < 3; ++widen) {
    L->have_strips = 0;
    wr_load_balance bal = L->opt.equal_wheel_loads ? WR_LOAD_WHEELS : WR_LOAD_FULL;
    st = L->opt.vertical_only ? WR_ENOCONV : newton(L, bal);
    if (!L->opt.vertical_only && !L->opt.equal_wheel_loads &&
        (st == WR_ENOCONV || st == WR_NOCONTACT) && L->have_prev) {
      /* the warm start (the last position's offsets) failed: a cold start,
       * so that whether full balance exists does not depend on the history */
      L->have_prev = 0;
      L->have_strips = 0;
      st = newton(L, bal);
    }
    if (L->opt.equal_wheel_loads && (wr_is_error(st) || st == WR_NOCONTACT) &&
        st != WR_EDOM && st != WR_ENOMEM) {
      /* Newton's method (from the rigid contact) failed, e.g. at a contact
       * jump: the wheel-by-wheel search with its blend */
      L->have_strips = 0;
      st = solve_wheels_split(L);
      if (st != WR_OK && st != WR_EDGE) {
        L->dscale[0] = L->dscale[1] = 1.0; /* Newton started cold already: the fallback below */
      }
    }
    if (st == WR_ENOCONV || st == WR_NOCONTACT) {
      /* no roll-moment equilibrium (steep flange contact), or equal wheel
       * loads with a strip model at a contact jump: vertical only */
      L->have_strips = 0;
      st = newton(L, WR_LOAD_VERTICAL);
    }
    /* a strip patch that reaches the end of its strips: sample wider */
    int edge = 0;
    for (int k = 0; k < 2; ++k) {
      for (int j = 0; j < L->state.n[k]; ++j) {
        edge |= L->pst[k][j] == WR_EDGE;
      }
    }
    if (!edge || wr_is_error(st)) {
      break;
    }
    L->stop_factor *= 2.5;
  }
  return st;
}

wr_status wr_load_solve(wr_load *L, double y, double yaw) {
  L->solve_id++;
  L->dscale[0] = L->dscale[1] = 1.0;
  memset(&L->info, 0, sizeof L->info);
  L->have_strips = 0;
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
  L->dz0 = NAN; /* start_dz(): computed when first needed */
  wr_status st;
  if (L->opt.model != WR_NORMAL_EXACT) {
    st = solve_strips(L);
  } else {
    /* exact: the semi-Hertzian solution first (pose, load sharing, a grid
     * per patch from its patch), then the same Newton iterations with the
     * exact patches from there -- two or three exact solves per patch */
    L->opt.model = WR_NORMAL_SEMI_HERTZ;
    st = solve_strips(L);
    L->opt.model = WR_NORMAL_EXACT;
    if (!wr_is_error(st)) {
      wr_load_balance bal = L->info.balance;
      for (int k = 0; k < 2; ++k) {
        for (int j = 0; j < MC; ++j) {
          L->ex->margin[k][j] = 0.15;
          L->ex->Nsemi[k][j] = j < L->state.n[k] ? L->N0[k][j] : 0.0;
          L->ex->ksemi[k][j] = j < L->state.n[k] ? L->k0[k][j] : 0.0;
        }
      }
      /* the equilibrium to the accuracy of the iterative exact solutions */
      double tol = L->opt.tol;
      L->opt.tol = fmax(tol, 1e-7);
      for (int widen = 0; widen < 4; ++widen) {
        st = newton(L, bal);
        if (wr_is_error(st)) {
          break;
        }
        /* a patch that reaches its grid's boundary: a wider grid */
        int edge = 0;
        for (int k = 0; k < 2; ++k) {
          for (int j = 0; j < L->state.n[k]; ++j) {
            if (L->ex->normal[k][j] == L->solve_id && L->ex->nedge[k][j] > 0) {
              L->ex->margin[k][j] = 2.0 * L->ex->margin[k][j] + 0.3;
              L->ex->grid[k][j] = 0;
              edge = 1;
            }
          }
        }
        if (!edge) {
          break;
        }
      }
      L->opt.tol = tol;
    }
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
      !is_strips_model(L->opt.model)) {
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

/* Contact (side, k) of the last solve as an index into the loaded patches:
 * WR_OK, WR_EDOM (out of range), WR_NOCONTACT (not loaded). */
static wr_status loaded_contact(const wr_load *L, int side, int k) {
  if ((side != WR_LEFT && side != WR_RIGHT) || k < 0 || k >= L->state.n[side]) {
    return WR_EDOM;
  }
  const wr_patch *p = &L->patch[side][k];
  return !(p->fn > 0.0) || wr_is_error(L->pst[side][k]) ? WR_NOCONTACT : WR_OK;
}

/* The workspace of loaded contact (side, k) for its patch of the last solve:
 * with the exact model its own solution; else the patch's pressure sampled
 * on a grid made for it (the allocation and FFT planning of the set-up). */
static wr_status exact_prepare_contact(wr_load *L, int side, int k) {
  const wr_patch *p = &L->patch[side][k];
  exact_set *ex = L->ex;
  if (ex->normal[side][k] == L->solve_id) {
    return WR_OK; /* prepared: the exact model's solution or an earlier call's */
  }
  ex->margin[side][k] = 0.05;
  wr_status st = exact_grid(L, side, k, p);
  if (st != WR_OK) {
    return st;
  }
  wr_exact *w = ex->ws[side][k];
  int nx, ny;
  double dx, dy;
  wr_exact_grid(w, &nx, &ny, &dx, &dy);
  double f = 0.0;
  for (int jj = 0; jj < ny; ++jj) {
    double u = wr_exact_y(w, jj);
    for (int ii = 0; ii < nx; ++ii) {
      double pe = wr_patch_pressure(p, wr_exact_x(w, ii), u);
      ex->h[(size_t)ii + (size_t)nx * (size_t)jj] = pe;
      f += pe;
    }
  }
  /* the samples carry the patch's force exactly (a narrow flange patch
   * sampled at element centres is off by a few per cent otherwise) */
  f *= dx * dy;
  if (!(f > 0.0)) {
    return WR_NOCONTACT; /* narrower than the elements: no centre inside */
  }
  for (size_t e = 0; e < (size_t)nx * (size_t)ny; ++e) {
    ex->h[e] *= p->fn / f;
  }
  st = wr_exact_set_pressure(w, ex->h);
  if (st != WR_OK) {
    return st;
  }
  ex->normal[side][k] = L->solve_id;
  ex->tang[side][k] = 0;
  return WR_OK;
}

wr_status wr_load_exact_prepare(wr_load *L) {
  if (L == NULL) {
    return WR_EINVAL;
  }
  wr_status worst = WR_OK;
  for (int side = 0; side < 2; ++side) {
    for (int k = 0; k < L->state.n[side]; ++k) {
      if (loaded_contact(L, side, k) != WR_OK) {
        continue;
      }
      wr_status st = exact_prepare_contact(L, side, k);
      L->ex->prep[side][k] = st;
      if (wr_is_error(st)) {
        worst = st;
      }
    }
  }
  L->ex->prep_id = L->solve_id;
  return worst;
}

wr_status wr_load_exact(wr_load *L, int side, int k, wr_exact **ws, int *warm) {
  *ws = NULL;
  *warm = 0;
  wr_status st = loaded_contact(L, side, k);
  if (st != WR_OK) {
    return st;
  }
  exact_set *ex = L->ex;
  if (ex->normal[side][k] != L->solve_id) {
    /* not the exact model's own solution, and not prepared for this solve */
    return ex->prep_id == L->solve_id ? ex->prep[side][k] : WR_EINVAL;
  }
  *ws = ex->ws[side][k];
  *warm = ex->tang[side][k] == L->solve_id;
  ex->tang[side][k] = L->solve_id;
  return WR_OK;
}

const wr_exact *wr_load_exact_solution(const wr_load *L, int side, int k) {
  if (L == NULL || loaded_contact(L, side, k) != WR_OK ||
      L->ex->normal[side][k] != L->solve_id || L->ex->tang[side][k] != L->solve_id) {
    return NULL;
  }
  return L->ex->ws[side][k];
}
