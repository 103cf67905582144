/* rolling.c -- creep forces and free rolling of the loaded wheelset
 * (wheelrail/rolling.h); the creepages from the rigid-body kinematics are in
 * creepage.c.
 *
 * Free rolling: T(Omega) = sum over patches of u_a . ((P - C) x F) + mz n . u_a
 * with F = fx e_x + fy u the creep force on the wheel.  In every side's
 * mirrored frame this is the real moment about the real axle (the reflections
 * of the pseudovector and of the axle cancel), and it increases with Omega.
 * The root is found by secant steps from V / r0, safeguarded by the bracket
 * the evaluations build up (bisection when a step leaves it or stalls), to
 * |T| <= tol mu W r0.
 *
 * Exact creep (Kalker's TANG, wheelrail/exact.h) on the workspace of each
 * patch that wr_load_exact lends once wr_load_exact_prepare has set them up
 * (the exact model's pressure, or the patch's pressure on a grid; no
 * allocation here): free rolling starts from FASTSIM's solution and its torque
 * slope, then secant steps on the exact torque (each solve warm-started from
 * the last), to |T| <= max(tol, 1e-6) mu W r0 -- two to four exact solves per
 * patch. */
#include "wheelrail/rolling.h"

#include <math.h>
#include <string.h>

#include "core/internal.h"
#include "wheelrail/exact.h"
#include "wheelrail/fastsim.h"
#include "wheelset/rolling_internal.h"

void wr_rolling_options_default(wr_rolling_options *o) {
  o->speed = 2.0;
  o->mu = 0.3;
  wr_creep_opts_init(&o->creep, WR_CREEP_FASTSIM);
  o->free_rolling = 1;
  o->omega = NAN;
  o->tol = 1e-10;
  o->max_iter = 60;
}

/* Kalker's exact steady rolling on the patch's boundary-element workspace. */
static wr_status exact_forces(wr_load *L, const wr_rolling_options *o, int side, int k,
                              const wr_creepage *c, wr_creep_force *f) {
  f->fx = f->fy = f->mz = NAN;
  wr_exact *ws;
  int warm;
  wr_status st = wr_load_exact(L, side, k, &ws, &warm);
  if (st != WR_OK) {
    return st;
  }
  if (!(o->mu > 0.0)) {
    f->fx = f->fy = f->mz = 0.0; /* no friction: no traction */
    return WR_OK;
  }
  wr_exact_opts eo;
  wr_exact_opts_default(&eo);
  eo.tol_tang = 1e-7;
  eo.warm = warm;
  wr_exact_tang tr;
  st = wr_exact_tang_solve(ws, c->xi, c->eta, c->phi, o->mu, &eo, &tr);
  if (wr_is_error(st)) {
    return st;
  }
  f->fx = tr.fx;
  f->fy = tr.fy;
  f->mz = tr.mz;
  return WR_OK;
}

/* pre: the contact's kinematics when known (the free-rolling iterations
 * compute them once), else NULL. */
static wr_status patch_forces(wr_load *L, const wr_material *m, const wr_rolling_options *o,
                              int side, int k, double Omega, const wr_rolling_kin *pre,
                              wr_rolling_contact *rc, double *torque) {
  const wr_geom_state *s = wr_load_state(L);
  const wr_patch *p = wr_load_patch(L, side, k);
  memset(rc, 0, sizeof *rc);
  rc->status = WR_NOCONTACT;
  if (p == NULL || !(p->fn > 0.0)) {
    return WR_NOCONTACT;
  }
  wr_rolling_kin q;
  if (pre != NULL) {
    q = *pre;
  } else {
    wr_rolling_kinematics(s, side, k, &q);
  }
  wr_rolling_creepage_of(&q, o->speed, Omega, 0.0, 0.0, &rc->creep);
  wr_status st;
  if (o->creep.model == WR_CREEP_EXACT) {
    st = exact_forces(L, o, side, k, &rc->creep, &rc->f);
  } else {
    st = wr_creep_forces(&o->creep, p, m, o->mu, &rc->creep, &rc->f);
  }
  rc->status = st;
  if (wr_is_error(st)) {
    return st;
  }
  /* the creep force in the mirrored frame, then in the track system */
  double F[3];
  for (int i = 0; i < 3; ++i) {
    F[i] = (i == 0 ? rc->f.fx : 0.0) + rc->f.fy * q.eu[i];
  }
  double sg = side == WR_RIGHT ? 1.0 : -1.0;
  rc->f_track[0] = F[0];
  rc->f_track[1] = sg * F[1];
  rc->f_track[2] = F[2];
  if (torque) {
    double rxF[3];
    wr_rolling_cross(q.r, F, rxF);
    *torque += wr_rolling_dot(q.ua, rxF) + rc->f.mz * wr_rolling_dot(q.en, q.ua);
  }
  return st;
}

wr_status wr_rolling_patch_forces(wr_load *L, const wr_material *m, const wr_rolling_options *o,
                                  int side, int k, double Omega, wr_rolling_contact *out) {
  if (L == NULL || m == NULL || o == NULL || out == NULL || !isfinite(Omega)) {
    return WR_EDOM;
  }
  return patch_forces(L, m, o, side, k, Omega, NULL, out, NULL);
}

typedef struct tctx {
  wr_load *L;
  const wr_material *m;
  const wr_rolling_options *o;
  wr_rolling_result *res;
  wr_status worst;
  int evals;
  int have_kin; /* kq filled (the state is fixed during a solve) */
  wr_rolling_kin kq[2][WR_GEOM_MAX_CONTACTS];
} tctx;

static void tctx_init(tctx *t, wr_load *L, const wr_material *m, const wr_rolling_options *o,
                      wr_rolling_result *res) {
  memset(t, 0, sizeof *t);
  t->L = L;
  t->m = m;
  t->o = o;
  t->res = res;
  t->worst = WR_OK;
}

static double torque_at(double Omega, void *vp) {
  tctx *t = vp;
  double T = 0.0;
  t->evals++;
  if (!t->have_kin) {
    const wr_geom_state *s = wr_load_state(t->L);
    for (int side = 0; side < 2; ++side) {
      for (int k = 0; k < wr_load_count(t->L, side) && k < WR_GEOM_MAX_CONTACTS; ++k) {
        wr_rolling_kinematics(s, side, k, &t->kq[side][k]);
      }
    }
    t->have_kin = 1;
  }
  for (int side = 0; side < 2; ++side) {
    int n = wr_load_count(t->L, side);
    t->res->n[side] = n;
    for (int k = 0; k < n; ++k) {
      wr_status st =
          patch_forces(t->L, t->m, t->o, side, k, Omega, &t->kq[side][k], &t->res->c[side][k], &T);
      if (wr_is_error(st)) {
        t->worst = st;
      }
    }
  }
  return T;
}

/* Free rolling with exact creep: FASTSIM's root Omega_f and slope dT/dOmega
 * there, then secant steps on the exact torque.  WR_ENOCONV when the steps do
 * not converge (the caller then brackets). */
static wr_status exact_free_rolling(wr_load *L, const wr_material *m, const wr_rolling_options *o,
                                    tctx *t, double W, double r0) {
  wr_rolling_options of = *o;
  wr_creep_opts_init(&of.creep, WR_CREEP_FASTSIM);
  of.tol = 1e-9;
  wr_rolling_result rf;
  wr_status st = wr_rolling_solve(L, m, &of, &rf);
  if (wr_is_error(st) || !isfinite(rf.omega)) {
    return WR_ENOCONV;
  }
  /* FASTSIM's slope from two evaluations about its root */
  double h = 1e-5 * rf.omega;
  tctx tf;
  tctx_init(&tf, L, m, &of, &rf);
  double s0 = (torque_at(rf.omega + h, &tf) - torque_at(rf.omega - h, &tf)) / (2.0 * h);
  if (!(s0 > 0.0)) {
    return WR_ENOCONV;
  }
  double Ttol = fmax(o->tol, 1e-6) * fmax(o->mu, 1e-3) * W * r0;
  double x0 = rf.omega, f0 = torque_at(x0, t);
  double x1 = x0 - f0 / s0, f1 = f0;
  if (!(fabs(f0) <= Ttol)) {
    for (int it = 0; it < 12; ++it) {
      f1 = torque_at(x1, t);
      if (wr_is_error(t->worst) || !isfinite(f1)) {
        return wr_is_error(t->worst) ? t->worst : WR_ENOCONV;
      }
      if (fabs(f1) <= Ttol) {
        break;
      }
      double sl = (f1 - f0) / (x1 - x0);
      if (!(sl > 0.0) || !isfinite(sl)) {
        sl = s0;
      }
      x0 = x1;
      f0 = f1;
      x1 -= f1 / sl;
    }
  } else {
    x1 = x0;
  }
  if (!(fabs(f1) <= Ttol)) {
    return WR_ENOCONV;
  }
  t->res->omega = x1;
  t->res->torque = f1; /* the contacts hold the forces at x1 (the last evaluation) */
  t->res->iterations = t->evals;
  return t->worst;
}

wr_status wr_rolling_solve(wr_load *L, const wr_material *m, const wr_rolling_options *o,
                           wr_rolling_result *out) {
  memset(out, 0, sizeof *out);
  out->omega = out->torque = NAN;
  if (L == NULL || m == NULL || o == NULL || !(o->speed > 0.0) || !isfinite(o->speed) ||
      !(o->mu >= 0.0) || !(o->tol > 0.0)) {
    return WR_EDOM;
  }
  const wr_geom_state *s = wr_load_state(L);
  /* reference: the mean rolling radius of the primary contacts */
  double r0 = 0.0;
  int nr = 0;
  double W = 0.0;
  for (int side = 0; side < 2; ++side) {
    for (int k = 0; k < wr_load_count(L, side); ++k) {
      const wr_patch *p = wr_load_patch(L, side, k);
      if (p && p->fn > 0.0) {
        r0 += s->c[side][k].rolling_radius;
        W += p->fn;
        nr++;
      }
    }
  }
  if (nr == 0) {
    return WR_NOCONTACT;
  }
  r0 /= nr;
  out->ref_omega = o->speed / r0;
  tctx t;
  tctx_init(&t, L, m, o, out);
  if (!o->free_rolling) {
    if (!isfinite(o->omega)) {
      return WR_EDOM;
    }
    out->omega = o->omega;
    out->torque = torque_at(o->omega, &t);
    out->iterations = 0;
    return t.worst;
  }
  if (o->creep.model == WR_CREEP_EXACT) {
    wr_status es = exact_free_rolling(L, m, o, &t, W, r0);
    if (es != WR_ENOCONV) {
      return es;
    }
    /* the secant from FASTSIM's root failed: bracket the exact torque */
    memset(out->c, 0, sizeof out->c);
    t.worst = WR_OK;
  }
  double Ttol =
      (o->creep.model == WR_CREEP_EXACT ? fmax(o->tol, 1e-6) : o->tol) * fmax(o->mu, 1e-3) * W * r0;
  /* T increases with Omega.  Secant steps from V/r0 and a point 1e-4 beyond
   * it toward the root, safeguarded by the bracket that the evaluations build
   * up: until both signs are seen a step goes toward the root, at most 5 %
   * of V/r0 (creepages of a few per mille saturate any law: T flattens far
   * from the root, and the secant overshoots, which brackets the root); then
   * a step out of the bracket, or after one that did not halve |T|, bisects.  The last evaluation
   * is the root's: the contacts hold its forces. */
  double Om = out->ref_omega, x0 = Om;
  if (o->creep.model == WR_CREEP_FASTSIM) {
    /* FASTSIM (a torque evaluation is a FASTSIM solve per patch) starts from
     * the free rolling of Polach's closed-form law, which saturates alike:
     * within ~1e-3 of FASTSIM's root also on the flange, where that lies ~2 %
     * from V/r0 (a seed only: the root and its test are FASTSIM's) */
    wr_rolling_options op = *o;
    wr_creep_opts_init(&op.creep, WR_CREEP_POLACH);
    op.tol = 1e-8;
    wr_rolling_result rp;
    if (wr_rolling_solve(L, m, &op, &rp) == WR_OK && isfinite(rp.omega) &&
        fabs(rp.omega / Om - 1.0) < 0.1) {
      x0 = rp.omega;
    }
  }
  double a = -INFINITY, b = INFINITY; /* T(a) < 0 < T(b) */
  double f0 = torque_at(x0, &t);
  double root = x0, froot = f0;
  if (f0 <= 0.0) {
    a = x0;
  }
  if (f0 >= 0.0) {
    b = x0;
  }
  if (fabs(f0) > Ttol && isfinite(f0)) {
    double x1 = x0 * (1.0 + (f0 > 0.0 ? -1e-4 : 1e-4)), f1;
    int secant = 0; /* x1 came from a secant step inside the bracket */
    for (int it = 0; it < o->max_iter; ++it) {
      f1 = torque_at(x1, &t);
      root = x1;
      froot = f1;
      if (!isfinite(f1) || fabs(f1) <= Ttol) {
        break;
      }
      if (f1 < 0.0) {
        a = x1;
      } else {
        b = x1;
      }
      double xs = f1 != f0 ? x1 - f1 * (x1 - x0) / (f1 - f0) : NAN;
      double next;
      if (isfinite(a) && isfinite(b)) {
        if (!(b - a > 1e-15 * Om)) {
          break; /* bracket collapsed: T jumps at the root */
        }
        /* the secant while it stays inside and its last step at least
         * halved |T|; else bisection */
        int ok = xs > a && xs < b && (!secant || fabs(f1) <= 0.5 * fabs(f0));
        next = ok ? xs : 0.5 * (a + b);
        secant = ok;
      } else {
        /* one side only: the secant toward the root, at most 5 % of V/r0
         * (a saturated, flat T overshoots: that brackets the root) */
        double dir = f1 > 0.0 ? -1.0 : 1.0, last = fabs(x1 - x0);
        double step = (xs - x1) * dir;
        if (!(step > 0.0)) {
          step = 4.0 * last;
        }
        next = x1 + dir * fmin(step, 0.05 * Om);
      }
      x0 = x1;
      f0 = f1;
      x1 = next;
    }
  }
  out->omega = root;
  out->torque = froot; /* the last evaluation: the contacts hold its forces */
  out->iterations = t.evals;
  if (wr_is_error(t.worst)) {
    return t.worst;
  }
  if (!(fabs(out->torque) <= Ttol * 10.0)) {
    return WR_ENOCONV;
  }
  return WR_OK;
}
