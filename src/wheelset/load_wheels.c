/* load_wheels.c -- equal wheel loads where Newton's method fails, and the
 * blend of the two sides of a contact jump (wheelrail/load.h,
 * equal_wheel_loads; docs/hunting.md).
 *
 * Each wheel's vertical load is monotone in its own approach
 * u_k = dz + a_k droll (a_k = -d gap / d roll of its primary rigid contact),
 * nearly independent of the other wheel's: Gauss-Seidel over the two wheels,
 * each a bracketed regula falsi (Illinois) on the exact forces.  A bracket
 * that closes on a jump of the load (two states at one pose straddling W/2)
 * makes the wheel's patches the two states' blended to carry W/2. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "wheelset/load_internal.h"

/* Equal wheel loads where Newton's method fails (steep flange contact: the
 * followed contacts' linear model is poor over the large approach there).
 * Each wheel's vertical load is monotone in its own approach
 * u_k = dz + a_k droll (a_k = -d gap / d roll of its primary rigid contact),
 * nearly independent of the other wheel's: Gauss-Seidel over the two wheels,
 * each a bracketed regula falsi (Illinois) on the exact forces. */
static int wheels_eval(wr_load *L, const wr_load_stage *sg, const double u[2], const double a[2],
                       double q[2], double Q[2], wr_load_eval *e) {
  double dr = (u[1] - u[0]) / (a[1] - a[0]);
  q[0] = L->rigid.zc + u[0] - a[0] * dr;
  q[1] = L->rigid.roll + dr;
  L->trial_id = 0; /* followed from the rigid points: the same forces at the same u */
  if (wr_is_error(wr_load_reference(L, sg, q, WR_LOAD_RESAMPLE)) ||
      wr_is_error(wr_load_forces(L, sg, q, 0, 0, e))) {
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
static int wheel_root(wr_load *L, const wr_load_stage *sg, int k, double u[2], const double a[2],
                      double tol, double step, double *lo_out, double *hi_out) {
  const double half = 0.5 * L->opt.load;
  double q[2], Q[2];
  wr_load_eval e;
  if (wheels_eval(L, sg, u, a, q, Q, &e) != 0) {
    return -1;
  }
  double f = Q[k] - half;
  if (fabs(f) <= tol) {
    return 0;
  }
  double lo = NAN, hi = NAN, flo = NAN, fhi = NAN;
  (f < 0.0 ? (lo = u[k], flo = f) : (hi = u[k], fhi = f));
  for (int b = 0; b < WR_LOAD_WHEELS_BRACKET && (isnan(lo) || isnan(hi)); ++b, step *= 2.0) {
    u[k] += isnan(hi) ? step : -step;
    if (wheels_eval(L, sg, u, a, q, Q, &e) != 0) {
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
  for (int it = 0; it < WR_LOAD_WHEELS_ILLINOIS && fabs(f) > tol; ++it) {
    if (hi - lo <= WR_LOAD_JUMP_WIDTH && Fhi - Flo > WR_LOAD_JUMP_LOAD * L->opt.load) {
      *lo_out = lo;
      *hi_out = hi;
      u[k] = hi;
      return 1;
    }
    if (hi - lo <= WR_LOAD_WHEELS_RES * fmax(fabs(hi), WR_LOAD_WHEELS_RES_MIN)) {
      return 0; /* converged to the resolution of u */
    }
    u[k] = (lo * fhi - hi * flo) / (fhi - flo);
    if (!(u[k] > lo && u[k] < hi)) {
      u[k] = 0.5 * (lo + hi);
    }
    if (wheels_eval(L, sg, u, a, q, Q, &e) != 0) {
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
static int wheel_jump(wr_load *L, const wr_load_stage *sg, int k, double u[2], const double a[2],
                      double w0, double *lo, double *hi) {
  const double half = 0.5 * L->opt.load;
  double q[2], Q[2], uk = u[k];
  wr_load_eval e;
  double l = uk - w0, h = uk + w0;
  u[k] = l;
  int ok = wheels_eval(L, sg, u, a, q, Q, &e) == 0 && Q[k] < half;
  u[k] = h;
  ok = ok && wheels_eval(L, sg, u, a, q, Q, &e) == 0 && Q[k] > half;
  while (ok && h - l > WR_LOAD_JUMP_WIDTH) {
    u[k] = 0.5 * (l + h);
    if (wheels_eval(L, sg, u, a, q, Q, &e) != 0) {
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

/* Each wheel at W/2 (its root, the other wheel fixed; nearly independent),
 * or -- at most one wheel -- on a jump of its load that straddles W/2: then
 * the other wheel's root at that pose and the jump located again there,
 * until neither moves.  u: the wheels' approaches (in: the start); jump[k]
 * with its bracket (lo, hi).  WR_OK, WR_NOCONTACT (no approach carries the
 * load), WR_ENOCONV. */
static wr_status wheels_sweep(wr_load *L, const wr_load_stage *sg, const double a[2], double u[2],
                              int jump[2], double lo[2], double hi[2]) {
  const double half = 0.5 * L->opt.load, tol = WR_LOAD_WHEELS_TOL * sg->tol * L->opt.load;
  double q[2], Q[2];
  wr_load_eval e;
  int done = 0;
  for (int sweep = 0; sweep < WR_LOAD_WHEELS_SWEEPS && !done; ++sweep) {
    done = 1;
    for (int k = 0; k < 2; ++k) {
      if (jump[k]) {
        if (wheel_jump(L, sg, k, u, a, WR_LOAD_JUMP_SEARCH, &lo[k], &hi[k])) {
          continue;
        }
        jump[k] = 0;
      } else if (sweep > 0) {
        if (wheels_eval(L, sg, u, a, q, Q, &e) != 0) {
          return WR_ENOCONV;
        }
        /* beside a jump (located to 1 nm, which moves this wheel's load by
         * ~0.02 N) the other wheel is balanced to 1e-6 W */
        double beside = fmax(tol, WR_LOAD_WHEELS_BESIDE * L->opt.load);
        if (fabs(Q[k] - half) <= (jump[1 - k] ? beside : tol)) {
          continue;
        }
      }
      /* the first bracket: 5 % of the approach */
      double step = fmax(WR_LOAD_WHEELS_STEP * fabs(u[k]), WR_LOAD_WHEELS_MIN_STEP);
      int r = wheel_root(L, sg, k, u, a, tol, step, &lo[k], &hi[k]);
      if (r < 0) {
        return r == -2 ? WR_NOCONTACT : WR_ENOCONV;
      }
      jump[k] = r;
      done = 0;
    }
  }
  return !done || (jump[0] && jump[1]) ? WR_ENOCONV : WR_OK;
}

/* The bracket of wheel k closed on a jump of its load: the deepest point of
 * a near-conformal contact (flange root against the gauge corner) jumping
 * between the flange face and the root, two states at the same pose
 * (|hi - lo| < 1e-9 m) carrying Q_lo < W/2 < Q_hi.  The wheel's patches are
 * the two states' blended, weights w and 1 - w with w Q_lo + (1 - w) Q_hi =
 * W/2 (Hertz: N ~ approach^1.5, the approaches scaled by w^(2/3)): the load
 * moving continuously from one side of the jump to the other across the band
 * of poses where it straddles W/2, as in a conformal patch covering both.
 * The strip models have no such blend: not converged (their caller falls
 * back).  The lo side's loaded patches go to (cl, pl, sl)[*nl]; u[k] and
 * dscale[k] are left at the hi side's for the caller's final evaluation. */
static wr_status blend_jump(wr_load *L, const wr_load_stage *sg, int k, const double a[2],
                            double u[2], const double lo[2], const double hi[2],
                            wr_contact_point *cl, wr_patch *pl, wr_status *sl, int *nl) {
  const double half = 0.5 * L->opt.load;
  double q[2], Q[2];
  wr_load_eval e;
  if (wr_load_strips_model(sg->model) || sg->model == WR_NORMAL_EXACT) {
    return WR_ENOCONV;
  }
  double Qs[2];
  const double us[2] = {lo[k], hi[k]};
  for (int i = 0; i < 2; ++i) {
    u[k] = us[i];
    if (wheels_eval(L, sg, u, a, q, Q, &e) != 0) {
      return WR_ENOCONV;
    }
    Qs[i] = Q[k];
  }
  double w = (Qs[1] - half) / (Qs[1] - Qs[0]);
  u[k] = lo[k];
  L->dscale[k] = pow(w, 2.0 / 3.0);
  if (wheels_eval(L, sg, u, a, q, Q, &e) != 0) {
    return WR_ENOCONV;
  }
  wr_load_forces(L, sg, q, 1, 0, &e);
  for (int j = 0; j < L->trial.n[k]; ++j) {
    if (L->slot[k][j].patch.fn > 0.0 && *nl < WR_GEOM_MAX_CONTACTS) {
      cl[*nl] = L->trial.c[k][j];
      (void)wr_patch_copy(&pl[*nl], &L->slot[k][j].patch); /* same capacity */
      sl[(*nl)++] = L->slot[k][j].pst;
    }
  }
  u[k] = hi[k];
  L->dscale[k] = pow(1.0 - w, 2.0 / 3.0);
  return WR_OK;
}

/* From the rigid contact (not the last solve's offsets): the same pose, the
 * same result. */
wr_status wr_load_solve_wheels(wr_load *L, const wr_load_stage *sg) {
  L->trial_id = 0;
  L->info.blended = 0;
  L->dscale[0] = L->dscale[1] = 1.0;
  double a[2], u[2], q[2], Q[2];
  for (int k = 0; k < 2; ++k) {
    if (L->rigid.n[k] < 1) {
      return WR_NOCONTACT;
    }
    a[k] = -L->rigid.c[k][0].dgap_droll;
    u[k] = wr_load_start_dz(L);
  }
  if (!(fabs(a[1] - a[0]) > WR_LOAD_WHEELS_RATES)) {
    return WR_ENOCONV;
  }
  int jump[2] = {0, 0};
  double lo[2] = {NAN, NAN}, hi[2] = {NAN, NAN};
  wr_status st = wheels_sweep(L, sg, a, u, jump, lo, hi);
  if (st != WR_OK) {
    return st;
  }
  int k = jump[0] ? 0 : 1;
  wr_contact_point cl[WR_GEOM_MAX_CONTACTS];
  wr_patch *pl = L->blend; /* the handle's (allocated with it) */
  wr_status sl[WR_GEOM_MAX_CONTACTS];
  int nl = 0;
  if (jump[k]) {
    st = blend_jump(L, sg, k, a, u, lo, hi, cl, pl, sl, &nl);
    if (st != WR_OK) {
      return st;
    }
  }
  wr_load_eval e;
  if (wheels_eval(L, sg, u, a, q, Q, &e) != 0) {
    return WR_ENOCONV;
  }
  wr_load_forces(L, sg, q, 1, 0, &e); /* the complete patches (Hertz: fill) */
  if (L->trial.n[k] + nl > WR_GEOM_MAX_CONTACTS) {
    L->dscale[0] = L->dscale[1] = 1.0;
    return WR_ENOCONV; /* no room for the other side's patches */
  }
  L->state = L->trial;
  /* the other side of the jump: its patches appended to the wheel's */
  for (int i = 0; i < nl; ++i) {
    int j = L->state.n[k]++;
    L->state.c[k][j] = cl[i];
    (void)wr_patch_copy(&L->slot[k][j].patch, &pl[i]); /* same capacity */
    L->slot[k][j].pst = sl[i];
    e.R[0] += pl[i].fn * cl[i].nz;
    e.R[1] += pl[i].fn * (k == WR_LEFT ? cl[i].nz : -cl[i].nz);
    e.fy += pl[i].fn * cl[i].ny;
    e.loaded[k]++;
  }
  L->dscale[0] = L->dscale[1] = 1.0;
  double rtol = fmax(sg->tol, nl > 0 ? WR_LOAD_BLEND_TOL : 0.0) * L->opt.load;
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
