/* load_exact.c -- the loaded wheelset with Kalker's exact patches, and the
 * exact workspaces it lends to exact creep (wheelrail/load.h, exact.h).
 *
 * One boundary-element workspace per contact slot, gridded from the first
 * stage's (semi-Hertzian) patch by wr_exact_grid_for_patch once per position
 * and kept through its iterations; each normal solve takes the moved strips'
 * gap (wr_exact_gap_from_strips) with the approach prescribed, warm-started,
 * its tolerance tightened along the iterations.  The patch's stiffness for
 * the Newton steps is the secant through the last two exact solutions
 * (docs/exact.md, "In the library chain").  For exact creep on the other
 * models' patches, wr_load_exact_prepare samples the patch pressure on a grid
 * of its own: the allocation and FFT planning happen there, never in the
 * getters or in the rolling solve. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "wheelset/load_internal.h"

/* Grid the workspace of contact (k, j) for the approximate patch ap (dx the
 * element size), allocating or resizing it; the gap buffer grows with it. */
static wr_status exact_grid(wr_load *L, int k, int j, const wr_patch *ap) {
  wr_load_exact_slot *x = &L->slot[k][j].ex;
  double dx = L->opt.exact_element, xc, yc;
  int nx, ny;
  wr_status st =
      wr_exact_grid_for_patch(ap, dx, dx, x->margin, WR_LOAD_EXACT_PAD, &nx, &ny, &xc, &yc);
  if (st != WR_OK) {
    return st;
  }
  if (ny > L->slot[k][j].patch.cap) {
    return WR_ERANGE;
  }
  if (x->ws == NULL) {
    st = wr_exact_alloc(nx, ny, dx, dx, &L->mat, WR_EXACT_ESTIMATE, &x->ws);
  } else {
    st = wr_exact_resize(x->ws, nx, ny);
  }
  if (st == WR_OK && L->opt.exact_rolling_step > 0.0) {
    /* on every grid (a no-op when set): a failed set (ENOMEM) is retried next time */
    st = wr_exact_set_rolling_step(x->ws, L->opt.exact_rolling_step);
  }
  if (st != WR_OK) {
    return st;
  }
  size_t need = (size_t)nx * (size_t)ny;
  if (need > L->gapcap) {
    double *h = realloc(L->gap, need * sizeof *h);
    if (h == NULL) {
      return WR_ENOMEM;
    }
    L->gap = h;
    L->gapcap = need;
  }
  wr_exact_set_centre(x->ws, xc, yc);
  x->grid = L->solve_id;
  x->normal = x->tang = 0;
  return WR_OK;
}

/* The exact normal problem of contact (k, j) on the strips sp: gridded from
 * the semi-Hertzian patch of the strips at the first call of a position, the
 * approach is in the gaps (prescribed), warm-started on the same grid. */
wr_status wr_load_exact_normal(wr_load *L, int k, int j, const wr_strips *sp, wr_patch *p) {
  wr_load_exact_slot *x = &L->slot[k][j].ex;
  wr_status st;
  if (x->grid != L->solve_id) {
    st = wr_normal_semi_hertz(sp, 0.0, L->mat.estar, NULL, p);
    if (st == WR_NOCONTACT || wr_is_error(st)) {
      return st;
    }
    st = exact_grid(L, k, j, p);
    if (st != WR_OK) {
      return st;
    }
  }
  wr_exact *ws = x->ws;
  st = wr_exact_gap_from_strips(ws, sp, L->gap);
  if (st != WR_OK) {
    return st;
  }
  wr_exact_opts eo;
  wr_exact_opts_default(&eo);
  /* tolerance tightened along the Newton iterations of a position (each
   * solve warm-started from the last): 1e-5, 1e-7, then 1e-9 -- the force to
   * ~1e-9 at the end, below the equilibrium tolerance */
  eo.warm = x->normal == L->solve_id;
  int nev = eo.warm ? ++x->neval : (x->neval = 0);
  eo.tol_normal = nev == 0   ? WR_LOAD_EXACT_TOL_FIRST
                  : nev == 1 ? WR_LOAD_EXACT_TOL_SECOND
                             : WR_LOAD_EXACT_TOL_LAST;
  wr_exact_normal nr;
  st = wr_exact_normal_solve(ws, L->gap, WR_EXACT_APPROACH, 0.0, &eo, &nr);
  if (st == WR_NOCONTACT) {
    x->normal = 0;
    return st;
  }
  if (wr_is_error(st)) {
    return st;
  }
  x->normal = L->solve_id;
  x->tang = 0;
  x->nedge = nr.nedge;
  st = wr_exact_patch(ws, p);
  if (st != WR_OK) {
    return st;
  }
  /* at the grid boundary (widened by the caller) or cut where the strips end
   * (sampled wider by the caller; reported as WR_EDGE if it stays cut) */
  return nr.nedge > 0 || nr.ncut > 0 ? WR_EDGE : WR_OK;
}

/* The exact patch's stiffness dN/d(approach) for the Newton iterations: the
 * secant through the last two exact solutions of the position (the patch's
 * own estimate 1.5 N / delta is Hertz's, off by the non-Hertzian shape);
 * kept from the last secant while the approach barely changed. */
void wr_load_exact_secant(wr_load *L, int k, int j, const double q[2], double Y, double Z,
                          wr_patch *p) {
  wr_load_exact_slot *x = &L->slot[k][j].ex;
  if (x->sec_id == L->solve_id) {
    const wr_contact_point *c = &L->trial.c[k][j];
    double ddz = q[0] - x->sq[0], ddr = q[1] - x->sq[1];
    double da = -(c->ny * (-(x->sZ - x->sq[0]) * ddr) + c->nz * (ddz + (x->sY - L->trial.y) * ddr));
    double ks = (p->fn - x->sN) / da;
    if (fabs(da) > WR_LOAD_EXACT_SECANT_MIN && ks > 0.0 && isfinite(ks)) {
      x->sk = ks;
    }
    if (x->sk > 0.0) {
      p->stiffness = x->sk;
    }
  } else {
    /* the first exact solution of the position: the semi-Hertzian patch's
     * stiffness, for the exact force at the same pose (k ~ N^(1/3) on a
     * Hertz-like law N ~ delta^1.5) */
    x->sk = 0.0;
    if (x->Nsemi > 0.0 && x->ksemi > 0.0) {
      p->stiffness = x->ksemi * cbrt(p->fn / x->Nsemi);
    }
  }
  x->sec_id = L->solve_id;
  x->sN = p->fn;
  x->sq[0] = q[0];
  x->sq[1] = q[1];
  x->sY = Y;
  x->sZ = Z;
}

/* Contact (side, k) of the last solve as an index into the loaded patches:
 * WR_OK, WR_EDOM (out of range), WR_NOCONTACT (not loaded). */
static wr_status loaded_contact(const wr_load *L, int side, int k) {
  if ((side != WR_LEFT && side != WR_RIGHT) || k < 0 || k >= L->state.n[side]) {
    return WR_EDOM;
  }
  const wr_patch *p = &L->slot[side][k].patch;
  return !(p->fn > 0.0) || wr_is_error(L->slot[side][k].pst) ? WR_NOCONTACT : WR_OK;
}

/* The workspace of loaded contact (side, k) for its patch of the last solve:
 * with the exact model its own solution; else the patch's pressure sampled
 * on a grid made for it (the allocation and FFT planning of the set-up). */
static wr_status exact_prepare_contact(wr_load *L, int side, int k) {
  wr_load_exact_slot *x = &L->slot[side][k].ex;
  const wr_patch *p = &L->slot[side][k].patch;
  if (x->normal == L->solve_id) {
    return WR_OK; /* prepared: the exact model's solution or an earlier call's */
  }
  x->margin = WR_LOAD_EXACT_CREEP_MARGIN;
  wr_status st = exact_grid(L, side, k, p);
  if (st != WR_OK) {
    return st;
  }
  wr_exact *w = x->ws;
  int nx, ny;
  double dx, dy;
  wr_exact_grid(w, &nx, &ny, &dx, &dy);
  double f = 0.0;
  for (int jj = 0; jj < ny; ++jj) {
    double u = wr_exact_y(w, jj);
    for (int ii = 0; ii < nx; ++ii) {
      double pe = wr_patch_pressure(p, wr_exact_x(w, ii), u);
      L->gap[(size_t)ii + (size_t)nx * (size_t)jj] = pe;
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
    L->gap[e] *= p->fn / f;
  }
  st = wr_exact_set_pressure(w, L->gap);
  if (st != WR_OK) {
    return st;
  }
  x->normal = L->solve_id;
  x->tang = 0;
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
      L->slot[side][k].ex.prep = st;
      if (wr_is_error(st)) {
        worst = st;
      }
    }
  }
  L->prep_id = L->solve_id;
  return worst;
}

wr_status wr_load_exact(wr_load *L, int side, int k, wr_exact **ws, int *warm) {
  *ws = NULL;
  *warm = 0;
  wr_status st = loaded_contact(L, side, k);
  if (st != WR_OK) {
    return st;
  }
  wr_load_exact_slot *x = &L->slot[side][k].ex;
  if (x->normal != L->solve_id) {
    /* not the exact model's own solution, and not prepared for this solve */
    return L->prep_id == L->solve_id ? x->prep : WR_EINVAL;
  }
  *ws = x->ws;
  *warm = x->tang == L->solve_id;
  x->tang = L->solve_id;
  return WR_OK;
}

const wr_exact *wr_load_exact_solution(const wr_load *L, int side, int k) {
  if (L == NULL || loaded_contact(L, side, k) != WR_OK) {
    return NULL;
  }
  const wr_load_exact_slot *x = &L->slot[side][k].ex;
  return x->normal == L->solve_id && x->tang == L->solve_id ? x->ws : NULL;
}

/* The exact model: the semi-Hertzian solution first (pose, load sharing, a
 * grid per patch from its patch), then the same Newton iterations with the
 * exact patches from there -- two or three exact solves per patch -- to the
 * equilibrium tolerance of the iterative exact solutions; a patch that reaches
 * its grid's boundary gets a wider grid. */
wr_status wr_load_solve_exact(wr_load *L) {
  const wr_load_stage semi = {WR_NORMAL_SEMI_HERTZ, L->opt.tol};
  wr_status st = wr_load_solve_strips(L, &semi);
  if (wr_is_error(st)) {
    return st;
  }
  const wr_load_stage sg = {WR_NORMAL_EXACT, fmax(L->opt.tol, WR_LOAD_EXACT_TOL)};
  wr_load_balance bal = L->info.balance;
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < WR_GEOM_MAX_CONTACTS; ++j) {
      wr_load_slot *c = &L->slot[k][j];
      c->ex.margin = WR_LOAD_EXACT_MARGIN;
      c->ex.Nsemi = j < L->state.n[k] ? c->N0 : 0.0;
      c->ex.ksemi = j < L->state.n[k] ? c->k0 : 0.0;
    }
  }
  for (int widen = 0; widen < WR_LOAD_EXACT_WIDENINGS; ++widen) {
    st = wr_load_newton(L, &sg, bal);
    if (wr_is_error(st)) {
      break;
    }
    int edge = 0;
    for (int k = 0; k < 2; ++k) {
      for (int j = 0; j < L->state.n[k]; ++j) {
        wr_load_exact_slot *x = &L->slot[k][j].ex;
        if (x->normal == L->solve_id && x->nedge > 0) {
          x->margin = WR_LOAD_EXACT_WIDEN_FACTOR * x->margin + WR_LOAD_EXACT_WIDEN_ADD;
          x->grid = 0;
          edge = 1;
        }
      }
    }
    if (!edge) {
      break;
    }
  }
  return st;
}
