/* load_newton.c -- the loaded wheelset's equilibrium by Newton's method on
 * the wheelset's height and roll (wheelrail/load.h; the equations in load.c's
 * comment).
 *
 * Inner iterations on the linear model about an exact reference (line search
 * by step halving), outer re-linearisations at the result until the exact
 * reference itself is in equilibrium, with Broyden's rank-one corrections of
 * the model from the references' residuals (superlinear outer iterations).
 * wr_load_solve_strips chooses the balance (full, equal wheel loads, or
 * vertical only where no roll-moment equilibrium exists) and widens the
 * strips while a patch reaches their end. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "wheelset/load_internal.h"

static double rnorm(const wr_load *L, const wr_load_eval *e) {
  double a = fabs(e->R[0]) / L->opt.load, b = fabs(e->R[1]) / L->opt.load;
  return a > b ? a : b;
}

double wr_load_resid(const wr_load *L, const wr_load_eval *e, int full) {
  return full ? rnorm(L, e) : fabs(e->R[0]) / L->opt.load;
}

/* The starting approach (when there is no previous solution to start from,
 * and the step when nothing touches): Hertz with half the load on each
 * primary point; computed on first use in a solve. */
double wr_load_start_dz(wr_load *L) {
  if (!isnan(L->dz0)) {
    return L->dz0;
  }
  double dz0 = 0.0;
  int nd = 0;
  for (int k = 0; k < 2; ++k) {
    const wr_contact_point *c = &L->rigid.c[k][0];
    double A, B;
    wr_load_hertz_AB(c, &A, &B);
    wr_hertz h;
    double cz = fmax(cos(c->angle), WR_LOAD_MIN_COS);
    /* warm from the contact's shape, which is left as it is (it may be in
     * use by the iterations) */
    wr_hertz_shape sh = L->slot[k][0].cache;
    if (wr_hertz_shape_update(A, B, &sh) == WR_OK &&
        wr_hertz_solve_shape(&sh, A, 0.5 * L->opt.load / cz, L->mat.estar, &h) == WR_OK) {
      dz0 += h.delta / cz;
      nd++;
    }
  }
  dz0 = nd ? dz0 / nd : WR_LOAD_START_DZ;
  L->dz0 = dz0;
  return dz0;
}

/* Newton's method on q = (zc, roll) -- or zc alone for WR_LOAD_VERTICAL -- on
 * the linear model about the reference pose qref; returns 0 when converged to
 * tol, -1 when a wheel stays unloaded, -2 when the line search fails. */
static int inner(wr_load *L, const wr_load_stage *sg, double q[2], wr_load_balance bal,
                 wr_load_eval *e, int *iters) {
  int full = bal != WR_LOAD_VERTICAL;
  int sur = wr_load_strips_model(sg->model);
  if (wr_is_error(wr_load_model_forces(L, sg, q, sur, e))) {
    return -2;
  }
  double r = wr_load_resid(L, e, full);
  int unloaded = 0;
  for (int it = 0; it < L->opt.max_iter; ++it, ++*iters) {
    if (!(r > sg->tol)) {
      return 0;
    }
    unloaded = (e->loaded[0] == 0 || e->loaded[1] == 0) ? unloaded + 1 : 0;
    if (full && unloaded > WR_LOAD_UNLOADED_ITERS) {
      return -1;
    }
    double dq[2] = {0.0, 0.0};
    double det = e->J[0][0] * e->J[1][1] - e->J[0][1] * e->J[1][0];
    if (e->loaded[0] == 0 && e->loaded[1] == 0) {
      dq[0] = wr_load_start_dz(L); /* nothing touches: lower the wheelset */
    } else if (!full) {
      dq[0] = fabs(e->J[0][0]) > 0.0 ? -e->R[0] / e->J[0][0] : wr_load_start_dz(L);
    } else if (e->loaded[0] == 0 || e->loaded[1] == 0 || !(fabs(det) > 0.0)) {
      /* roll toward the unloaded wheel */
      dq[1] = (e->loaded[0] == 0 ? -wr_load_start_dz(L) : wr_load_start_dz(L)) / WR_LOAD_ROLL_LEVER;
    } else {
      dq[0] = -(e->J[1][1] * e->R[0] - e->J[0][1] * e->R[1]) / det;
      dq[1] = -(-e->J[1][0] * e->R[0] + e->J[0][0] * e->R[1]) / det;
    }
    double t = 1.0, rn = INFINITY, qn[2];
    wr_load_eval en;
    int ok = 0;
    for (int ls = 0; ls < WR_LOAD_LINE_SEARCH; ++ls, t *= 0.5) {
      qn[0] = q[0] + t * dq[0];
      qn[1] = q[1] + t * dq[1];
      if (wr_is_error(wr_load_model_forces(L, sg, qn, sur, &en))) {
        continue;
      }
      rn = wr_load_resid(L, &en, full);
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
  return r > sg->tol ? -2 : 0;
}

/* Broyden's update of the model correction once the exact residual e->R at
 * the new reference q is known (the last reference was qp, where the
 * corrected model was solved: it predicted zero at q, so e->R is its error):
 * bE += R dq^T / |dq|^2.  Only the vertical force in vertical balance. */
static void broyden_update(wr_load *L, const double qp[2], const double q[2], const wr_load_eval *e,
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

/* One equilibrium search of wr_load_newton: the pose q, its linear model's
 * last exact reference qp and residual rp (Broyden's updates), and whether
 * the patches and e are the exact reference's at q (fresh: no step since;
 * the semi-Hertzian and Kik-Piotrowski patches then need no second
 * evaluation there, reuse -- the exact model's solves tighten their
 * tolerance per call: it keeps its evaluations). */
typedef struct newton_run {
  const wr_load_stage *sg;
  wr_load_balance bal;
  int full, iters, outer;
  double q[2], qp[2], rp;
  int fresh, reuse;
  wr_status gst; /* the last exact reference's geometry status (WR_OK, WR_EDGE) */
  wr_load_eval e;
} newton_run;

/* The starting pose: the last solve's offsets from the rigid pose when they
 * apply, else the rigid pose lowered by the starting approach. */
static void newton_start(wr_load *L, const wr_load_stage *sg, wr_load_balance bal, double q[2]) {
  q[0] = L->rigid.zc;
  q[1] = L->rigid.roll;
  if (L->have_prev && bal == WR_LOAD_FULL) {
    q[0] = L->rigid.zc + L->prev_dz;
    q[1] = L->rigid.roll + L->prev_droll;
  } else if (L->have_prev && sg->model == WR_NORMAL_EXACT) {
    q[0] = L->rigid.zc + L->prev_dz; /* from the semi-Hertzian solution */
    if (bal == WR_LOAD_WHEELS) {
      q[1] = L->rigid.roll + L->prev_droll; /* its roll too (this very pose's) */
    }
  } else {
    q[0] = L->rigid.zc + wr_load_start_dz(L);
  }
}

/* Re-linearisations until the exact reference is in equilibrium.  WR_OK,
 * WR_NOCONTACT (a wheel stays unloaded), WR_ENOCONV, the geometry's errors. */
static wr_status newton_outer(wr_load *L, newton_run *n) {
  const wr_load_stage *sg = n->sg;
  for (; n->outer < WR_LOAD_OUTER; ++n->outer) {
    double qs0 = L->qs[0], qs1 = L->qs[1];
    int had_strips = L->have_strips;
    wr_status st = wr_load_reference(L, sg, n->q, WR_LOAD_RESAMPLE);
    if (wr_is_error(st)) {
      return st;
    }
    n->gst = st;
    if (wr_is_error(wr_load_forces(L, sg, n->q, 0, 0, &n->e))) {
      return WR_ENOCONV;
    }
    double rr = wr_load_resid(L, &n->e, n->full);
    if (!(rr > sg->tol) && n->e.loaded[0] > 0 && n->e.loaded[1] > 0) {
      n->fresh = 1;
      return WR_OK; /* the exact reference itself is in equilibrium */
    }
    if (L->bE_on) {
      /* a resampling changes the strip model itself: no update from it */
      int resampled =
          wr_load_strips_model(sg->model) && (!had_strips || L->qs[0] != qs0 || L->qs[1] != qs1);
      if (!(rr < n->rp)) {
        memset(L->bE, 0, sizeof L->bE); /* no progress: drop the correction */
      } else if (!resampled) {
        broyden_update(L, n->qp, n->q, &n->e, n->full);
      }
      n->qp[0] = n->q[0];
      n->qp[1] = n->q[1];
      n->rp = rr;
    }
    int r = inner(L, sg, n->q, n->bal, &n->e, &n->iters);
    if (r == -1) {
      return WR_NOCONTACT;
    }
    if (r != 0) {
      return WR_ENOCONV;
    }
  }
  return WR_ENOCONV;
}

/* The strips sampled at (or within 5 um, 5 urad of) the solution itself,
 * where moved strips are exact to 0.5 kappa d^2 < 1e-9 m; iterate on if that
 * moves the solution.  WR_OK, WR_ENOCONV, the geometry's errors. */
static wr_status newton_resample(wr_load *L, newton_run *n) {
  const wr_load_stage *sg = n->sg;
  double *q = n->q;
  for (int extra = 0; extra < WR_LOAD_FINAL_RESAMPLES; ++extra) {
    int far = fabs(q[0] - L->qs[0]) > WR_LOAD_RESAMPLE_FINAL ||
              fabs(q[1] - L->qs[1]) > WR_LOAD_RESAMPLE_FINAL;
    if (!far && n->fresh && n->reuse) {
      return WR_OK; /* converged at this very reference: the same strips again */
    }
    n->fresh = 0;
    wr_status st = wr_load_reference(L, sg, q, far ? 0.0 : INFINITY);
    if (wr_is_error(st)) {
      return st;
    }
    n->gst = st;
    if (wr_is_error(wr_load_forces(L, sg, q, 0, 0, &n->e))) {
      return WR_ENOCONV;
    }
    double rr = wr_load_resid(L, &n->e, n->full);
    if (!(rr > sg->tol)) {
      n->fresh = 1;
      return WR_OK;
    }
    if (L->bE_on) {
      if (far || !(rr < n->rp)) {
        n->rp = rr; /* resampled: the model changed; the next step updates */
      } else {
        broyden_update(L, n->qp, q, &n->e, n->full);
        n->rp = rr;
      }
      n->qp[0] = q[0];
      n->qp[1] = q[1];
    }
    if (inner(L, sg, q, n->bal, &n->e, &n->iters) != 0) {
      return WR_ENOCONV;
    }
  }
  return WR_ENOCONV;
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
wr_status wr_load_newton(wr_load *L, const wr_load_stage *sg, wr_load_balance bal) {
  newton_run n;
  memset(&n, 0, sizeof n);
  n.sg = sg;
  n.bal = bal;
  n.full = bal != WR_LOAD_VERTICAL;
  n.qp[0] = n.qp[1] = NAN;
  n.rp = INFINITY;
  n.gst = WR_OK;
  n.reuse = sg->model == WR_NORMAL_SEMI_HERTZ || sg->model == WR_NORMAL_KIK_PIOTROWSKI;
  newton_start(L, sg, bal, n.q);
  /* every attempt follows the contacts from the rigid points (a failed
   * attempt's last reference may have lost some) */
  L->trial_id = 0;
  memset(L->bE, 0, sizeof L->bE);
  L->bE_on = sg->model != WR_NORMAL_EXACT;
  wr_status st = newton_outer(L, &n);
  if (st == WR_OK && wr_load_strips_model(sg->model)) {
    st = newton_resample(L, &n);
  }
  if (st != WR_OK) {
    return st;
  }
  if (!(n.fresh && n.reuse)) {
    wr_load_forces(L, sg, n.q, 1, 0, &n.e); /* the complete patches (Hertz: fill) */
  }
  if (wr_load_resid(L, &n.e, n.full) > sg->tol) {
    return WR_ENOCONV;
  }
  L->state = L->trial;
  L->info.fz_residual = n.e.R[0];
  L->info.mx_residual = n.e.R[1];
  L->info.fy_total = n.e.fy;
  L->info.iterations = n.iters;
  L->info.outer = n.outer + 1;
  L->info.balance = bal;
  L->have_prev = 1;
  L->prev_dz = n.q[0] - L->rigid.zc;
  L->prev_droll = n.q[1] - L->rigid.roll;
  return n.e.loaded[0] == 0 || n.e.loaded[1] == 0 ? WR_NOCONTACT : n.gst;
}

/* The strip models (and Multi-Hertz): full balance, or vertical only where
 * no roll-moment equilibrium exists; strips widened while a patch reaches
 * their end. */
wr_status wr_load_solve_strips(wr_load *L, const wr_load_stage *sg) {
  wr_status st = WR_OK;
  L->stop_factor = WR_LOAD_STOP_FACTOR;
  for (int widen = 0; widen < WR_LOAD_STRIP_WIDENINGS; ++widen) {
    L->have_strips = 0;
    wr_load_balance bal = L->opt.equal_wheel_loads ? WR_LOAD_WHEELS : WR_LOAD_FULL;
    st = L->opt.vertical_only ? WR_ENOCONV : wr_load_newton(L, sg, bal);
    if (!L->opt.vertical_only && !L->opt.equal_wheel_loads &&
        (st == WR_ENOCONV || st == WR_NOCONTACT) && L->have_prev) {
      /* the warm start (the last position's offsets) failed: a cold start,
       * so that whether full balance exists does not depend on the history */
      L->have_prev = 0;
      L->have_strips = 0;
      st = wr_load_newton(L, sg, bal);
    }
    if (L->opt.equal_wheel_loads && (wr_is_error(st) || st == WR_NOCONTACT) && st != WR_EDOM &&
        st != WR_ENOMEM) {
      /* Newton's method (from the rigid contact) failed, e.g. at a contact
       * jump: the wheel-by-wheel search with its blend */
      L->have_strips = 0;
      st = wr_load_solve_wheels(L, sg);
      if (st != WR_OK && st != WR_EDGE) {
        L->dscale[0] = L->dscale[1] = 1.0; /* Newton started cold already: the fallback below */
      }
    }
    if (st == WR_ENOCONV || st == WR_NOCONTACT) {
      /* no roll-moment equilibrium (steep flange contact), or equal wheel
       * loads with a strip model at a contact jump: vertical only */
      L->have_strips = 0;
      st = wr_load_newton(L, sg, WR_LOAD_VERTICAL);
    }
    /* a strip patch that reaches the end of its strips: sample wider */
    int edge = 0;
    for (int k = 0; k < 2; ++k) {
      for (int j = 0; j < L->state.n[k]; ++j) {
        edge |= L->slot[k][j].pst == WR_EDGE;
      }
    }
    if (!edge || wr_is_error(st)) {
      break;
    }
    L->stop_factor *= WR_LOAD_STOP_FACTOR;
  }
  return st;
}
