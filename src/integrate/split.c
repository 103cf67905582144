/* split.c -- the split stepper of the integrator driver (wheelrail/integrate.h)
 * for x = (q, w), dq/dt = the first nq entries of w, dw/dt = a(q, w), whose
 * costly part depends on the pose q only (contact forces) while w enters
 * fast and linearly (the creep forces' damping).
 *
 * One new pose per step, at the step's end: the pose-dependent part of a is
 * taken as linear in time between the two ends, the response of w to it
 * through the linearisation a(q, w) = a(q, w0) + J (w - w0) is solved exactly
 * (phi functions of h J, J = d a / d w by forward differences at the pose
 * already solved), the end pose comes from a predictor with the last step's
 * rate of the pose part.  With a0 = a(q0, w0), r that rate (0 on the first
 * step) and P the selection of the first nq rows:
 *     q1 = q0 + h v0 + P (h^2 phi2(hJ) a0 + h^3 phi3(hJ) r)        (predictor)
 *     ae = a(q1, w0)                          (the one new pose of the step)
 *     w1 = w0 + h phi1(hJ) a0 + h phi2(hJ) (ae - a0).
 * Without stiffness this is velocity Verlet with a second-order position
 * predictor; in the stiff limit (h |J| >> 1) w follows its quasi-static value
 * and q the two-step Adams-Bashforth rule of that motion: second order both
 * ways.  Local errors, from the deviation d = ae - a0 - h r of the new pose's
 * acceleration from the extrapolation (d = a'' h (h + hl) / 2 for a smooth
 * a(t), hl the last step):
 *     q: h^4 (hl/2 phi3 + h phi4) a'',   w: h^3 (phi3 - phi2/2) a'';
 * on the first step d = a' h and the q error is h^2 phi3 d.  They are scaled
 * by atol_i + rtol |x_i| (GSL's standard control); the step is accepted when
 * the largest is <= 1, the next is h SPLIT_SAFETY err^(-1/3) within
 * [SPLIT_SHRINK_MIN h, SPLIT_GROW_MAX h] and the largest step.  The estimate
 * looks forward, so a kink or jump of the force within the step (a contact
 * point jump, a flange) rejects it.  A recoverable failure halves the step.
 *
 * phi_k(Z) = sum_j Z^j / (j + k)!, k = 1 .. 4, by scaling and squaring (the
 * series of W = Z / 2^m with |W| <= 1/2, then m doublings
 *     phi4(2W) = ((e^W + I) phi4 + phi3 + phi2 / 2 + phi1 / 6) / 16,
 *     phi3(2W) = ((e^W + I) phi3 + phi2 + phi1 / 2) / 8,
 *     phi2(2W) = ((e^W + I) phi2 + phi1) / 4,
 *     phi1(2W) = (e^W + I) phi1 / 2,   e^(2W) = (e^W)^2,
 * from h^k phi_k(h Z) = int_0^h e^((h - t) Z) t^(k-1) / (k-1)! dt; defined
 * by the series, so also for a singular Z).  Hochbruck & Ostermann (2010),
 * Acta Numerica 19, 209-286, sec. 2.  The sums run in index order, so the
 * results do not depend on the dimension's loop structure. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <string.h>

#include "integrate/ode_internal.h"

/* Infinity norm below which the phi series is summed directly. */
#define PHI_NORM_MAX 0.5
/* Largest number of squarings (a norm up to 2^60 PHI_NORM_MAX). */
#define PHI_MAX_SQUARINGS 60
/* Terms of the series: |W| <= 1/2 leaves a remainder below 1e-19. */
#define PHI_TERMS 16
/* Safety factor of the step-size choice. */
#define SPLIT_SAFETY 0.9
/* Error exponent: the local error is third order in h. */
#define SPLIT_ERR_EXP (-1.0 / 3.0)
/* Bounds of the step-size change per step. */
#define SPLIT_SHRINK_MIN 0.2
#define SPLIT_GROW_MAX 5.0
/* Smallest step before giving up. */
#define SPLIT_H_MIN 1e-9
/* tout counts as reached within this fraction of a step. */
#define SPLIT_REACH_RTOL 1e-9

/* C = A B for n x n row-major matrices (C may alias A or B: through tmp). */
static void matmul(size_t n, const double *A, const double *B, double *C, double *tmp) {
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j) {
      double s = A[i * n] * B[j];
      for (size_t k = 1; k < n; ++k) {
        s += A[i * n + k] * B[k * n + j];
      }
      tmp[i * n + j] = s;
    }
  }
  memcpy(C, tmp, n * n * sizeof *C);
}

/* y = A x (y must not alias x). */
static void matvec(size_t n, const double *A, const double *x, double *y) {
  for (size_t i = 0; i < n; ++i) {
    double s = A[i * n] * x[0];
    for (size_t k = 1; k < n; ++k) {
      s += A[i * n + k] * x[k];
    }
    y[i] = s;
  }
}

/* phi_1 .. phi_4 of Z (n x n) into P (4 n^2); mat: 5 n^2 scratch. */
static void phi_n(size_t n, const double *Z, double *P, double *mat) {
  size_t nn = n * n;
  double *W = mat, *T = mat + nn, *E = mat + 2 * nn, *Q = mat + 3 * nn, *tmp = mat + 4 * nn;
  double nrm = 0.0;
  for (size_t i = 0; i < n; ++i) {
    double s = fabs(Z[i * n]);
    for (size_t k = 1; k < n; ++k) {
      s += fabs(Z[i * n + k]);
    }
    nrm = i == 0 ? s : fmax(nrm, s);
  }
  int m = 0;
  double sc = 1.0;
  while (nrm * sc > PHI_NORM_MAX && m < PHI_MAX_SQUARINGS) {
    sc *= 0.5;
    ++m;
  }
  for (size_t i = 0; i < nn; ++i) {
    W[i] = Z[i] * sc;
    T[i] = E[i] = (i % (n + 1) == 0) ? 1.0 : 0.0;
  }
  const double f0[4] = {1.0, 0.5, 1.0 / 6.0, 1.0 / 24.0};
  for (int k = 0; k < 4; ++k) {
    for (size_t i = 0; i < nn; ++i) {
      P[(size_t)k * nn + i] = T[i] * f0[k];
    }
  }
  for (int j = 1; j <= PHI_TERMS; ++j) {
    matmul(n, T, W, T, tmp);
    double f = 1.0;
    for (size_t i = 0; i < nn; ++i) {
      T[i] /= j; /* W^j / j! */
      E[i] += T[i];
    }
    for (int k = 0; k < 4; ++k) {
      f /= j + k + 1.0; /* j! / (j + k + 1)! */
      for (size_t i = 0; i < nn; ++i) {
        P[(size_t)k * nn + i] += T[i] * f;
      }
    }
  }
  double *P0 = P, *P1 = P + nn, *P2 = P + 2 * nn, *P3 = P + 3 * nn;
  for (; m > 0; --m) {
    double *Ep = W; /* W is no longer needed */
    for (size_t i = 0; i < nn; ++i) {
      Ep[i] = (i % (n + 1) == 0) ? E[i] + 1.0 : E[i];
    }
    matmul(n, Ep, P3, Q, tmp);
    for (size_t i = 0; i < nn; ++i) {
      P3[i] = (Q[i] + P2[i] + P1[i] / 2.0 + P0[i] / 6.0) / 16.0;
    }
    matmul(n, Ep, P2, Q, tmp);
    for (size_t i = 0; i < nn; ++i) {
      P2[i] = (Q[i] + P1[i] + P0[i] / 2.0) / 8.0;
    }
    matmul(n, Ep, P1, Q, tmp);
    for (size_t i = 0; i < nn; ++i) {
      P1[i] = (Q[i] + P0[i]) / 4.0;
    }
    matmul(n, Ep, P0, Q, tmp);
    for (size_t i = 0; i < nn; ++i) {
      P0[i] = Q[i] / 2.0;
    }
    matmul(n, E, E, E, tmp);
  }
}

/* a = the w-rates at x and J = d a / d w by forward differences: 1 + nw calls
 * at the pose of x. */
static int split_eval(wr_ode *o, double t, const double *x, double *a, double *J) {
  ode_split *sp = &o->sp;
  size_t n = o->n, nq = sp->nq, nw = sp->nw;
  double *f0 = sp->f0, *f1 = sp->f1, *xp = sp->x1;
  int gs = wr_ode_call(t, x, f0, o);
  if (gs != GSL_SUCCESS) {
    return gs;
  }
  for (size_t j = 0; j < nw; ++j) {
    memcpy(xp, x, n * sizeof *xp);
    xp[nq + j] += sp->dw[j];
    gs = wr_ode_call(t, xp, f1, o);
    if (gs != GSL_SUCCESS) {
      return gs;
    }
    for (size_t i = 0; i < nw; ++i) {
      J[i * nw + j] = (f1[nq + i] - f0[nq + i]) / sp->dw[j];
    }
  }
  memcpy(a, f0 + nq, nw * sizeof *a);
  return GSL_SUCCESS;
}

/* Largest of |E_i| / (atol_i + rtol |x_i|), i < m (the first one, then fmax:
 * a NaN first entry is overruled by a finite one, as fmax does). */
static double scaled_err(const wr_ode *o, const double *E, const double *x, const double *atol,
                         size_t m) {
  double e = 0.0;
  for (size_t i = 0; i < m; ++i) {
    double ei = fabs(E[i]) / (atol[i] + o->rtol * fabs(x[i]));
    e = i == 0 ? ei : fmax(e, ei);
  }
  return e;
}

/* One trial step from (t, x0) over h into x1 (see the file comment); ae: the
 * new pose's w-rates; *eq, *ev: the scaled local errors. */
static int split_trial(wr_ode *o, double t, double h, const double *x0, double *x1, double *ae,
                       double *eq, double *ev) {
  ode_split *sp = &o->sp;
  size_t nq = sp->nq, nw = sp->nw, nn = nw * nw;
  double *Z = sp->mat + 5 * nn;
  double *P = sp->P, *P0 = P, *P1 = P + nn, *P2 = P + 2 * nn, *P3 = P + 3 * nn;
  double *v = sp->vec;
  double *p2a = v, *p3r = v + nw, *p1a = v + 2 * nw, *da = v + 3 * nw, *p2d = v + 4 * nw;
  double *d = v + 5 * nw, *Eq = v + 6 * nw, *Ev = v + 7 * nw, *zero = v + 8 * nw;
  for (size_t i = 0; i < nn; ++i) {
    Z[i] = h * sp->J[i];
  }
  phi_n(nw, Z, P, sp->mat);
  for (size_t i = 0; i < nw; ++i) {
    zero[i] = 0.0;
  }
  const double *a0 = sp->a, *r = sp->have_r ? sp->r : zero;
  matvec(nw, P1, a0, p2a);
  matvec(nw, P2, r, p3r);
  matvec(nw, P0, a0, p1a);
  double h2 = h * h, h3 = h2 * h;
  for (size_t i = 0; i < nq; ++i) {
    x1[i] = x0[i] + h * x0[nq + i] + h2 * p2a[i] + h3 * p3r[i];
  }
  memcpy(x1 + nq, x0 + nq, nw * sizeof *x1);
  int gs = wr_ode_call(t + h, x1, sp->f0, o);
  if (gs != GSL_SUCCESS) {
    return gs;
  }
  memcpy(ae, sp->f0 + nq, nw * sizeof *ae);
  for (size_t i = 0; i < nw; ++i) {
    da[i] = ae[i] - a0[i];
  }
  matvec(nw, P1, da, p2d);
  for (size_t i = 0; i < nw; ++i) {
    x1[nq + i] = x0[nq + i] + h * (p1a[i] + p2d[i]);
  }
  for (size_t i = 0; i < nq + nw; ++i) {
    if (!isfinite(x1[i])) {
      return GSL_FAILURE;
    }
  }
  for (size_t i = 0; i < nw; ++i) {
    d[i] = da[i] - h * r[i];
  }
  if (sp->have_r) {
    /* a'' = 2 d / (h (h + hl)) */
    double hl = sp->hlast, c = 2.0 / (h * (h + hl));
    double *Fq = sp->mat + 6 * nn, *Fv = sp->mat + 7 * nn;
    for (size_t i = 0; i < nn; ++i) {
      Fq[i] = h3 * (0.5 * hl * P2[i] + h * P3[i]) * c;
      Fv[i] = h3 * (P2[i] - 0.5 * P1[i]) * c;
    }
    matvec(nw, Fq, d, Eq);
    matvec(nw, Fv, d, Ev);
  } else {
    matvec(nw, P2, d, Eq);
    for (size_t i = 0; i < nw; ++i) {
      Eq[i] *= h2;
      Ev[i] = 0.0;
    }
  }
  *eq = scaled_err(o, Eq, x1, o->atol, nq);
  *ev = scaled_err(o, Ev, x1 + nq, o->atol + nq, nw);
  return GSL_SUCCESS;
}

/* Accept the trial step over h ending at (t1, x1): the rate of the pose part,
 * and a, J at the new state.  On a failure nothing changes. */
static int split_accept(wr_ode *o, double t1, double h, const double *x1, const double *ae) {
  ode_split *sp = &o->sp;
  size_t nw = sp->nw;
  double *a = sp->vec + 9 * nw, *J = sp->mat + 8 * nw * nw;
  int gs = split_eval(o, t1, x1, a, J);
  if (gs != GSL_SUCCESS) {
    return gs;
  }
  for (size_t i = 0; i < nw; ++i) {
    sp->r[i] = (ae[i] - sp->a[i]) / h;
  }
  sp->have_r = 1;
  sp->hlast = h;
  memcpy(sp->a, a, nw * sizeof *a);
  memcpy(sp->J, J, nw * nw * sizeof *J);
  return GSL_SUCCESS;
}

static int split_start(wr_ode *o) {
  ode_split *sp = &o->sp;
  if (sp->ready) {
    return GSL_SUCCESS;
  }
  int gs = split_eval(o, o->t, o->x, sp->a, sp->J);
  if (gs == GSL_SUCCESS) {
    sp->ready = 1;
    sp->have_r = 0;
  }
  return gs;
}

void wr_ode_split_reset(wr_ode *o) {
  o->sp.ready = o->sp.have_r = 0;
}

int wr_ode_split_fixed(wr_ode *o, double t, double h, double *x) {
  ode_split *sp = &o->sp;
  double *ae = sp->vec + 10 * sp->nw, eq, ev;
  double *x1 = o->work + 2 * o->n;
  int gs = split_start(o);
  if (gs == GSL_SUCCESS) {
    gs = split_trial(o, t, h, x, x1, ae, &eq, &ev);
  }
  if (gs == GSL_SUCCESS) {
    gs = split_accept(o, t + h, h, x1, ae);
  }
  if (gs == GSL_SUCCESS) {
    memcpy(x, x1, o->n * sizeof *x);
  }
  return gs;
}

int wr_ode_split_apply(wr_ode *o, double tout) {
  int gs = split_start(o);
  if (gs != GSL_SUCCESS) {
    return gs;
  }
  double *ae = o->sp.vec + 10 * o->sp.nw, *x1 = o->work + 2 * o->n;
  for (;;) {
    /* to tout in one step if it is within reach, in two equal ones if within
     * two: no sliver of a step before an output time */
    double rest = tout - o->t, h = o->h;
    int last = 0;
    if (rest <= h * (1.0 + SPLIT_REACH_RTOL)) {
      h = rest;
      last = 1;
    } else if (rest < 2.0 * h) {
      h = 0.5 * rest;
    }
    double eq = 0.0, ev = 0.0;
    gs = split_trial(o, o->t, h, o->x, x1, ae, &eq, &ev);
    double err = fmax(eq, ev);
    if (gs == GSL_SUCCESS && err <= 1.0) {
      gs = split_accept(o, last ? tout : o->t + h, h, x1, ae);
    }
    if (gs == GSL_EBADFUNC) {
      return gs;
    }
    if (gs != GSL_SUCCESS || !(err <= 1.0)) {
      o->nfailed++;
      o->h = gs != GSL_SUCCESS || !isfinite(err)
                 ? 0.5 * h
                 : h * fmax(SPLIT_SHRINK_MIN, SPLIT_SAFETY * pow(err, SPLIT_ERR_EXP));
      if (o->h < SPLIT_H_MIN) {
        return GSL_FAILURE;
      }
      continue;
    }
    o->t = last ? tout : o->t + h;
    memcpy(o->x, x1, o->n * sizeof *x1);
    /* a step cut short by tout leaves the step size as it was */
    if (!last || h > o->h) {
      double grow =
          err > 0.0 ? fmin(SPLIT_GROW_MAX, SPLIT_SAFETY * pow(err, SPLIT_ERR_EXP)) : SPLIT_GROW_MAX;
      o->h = fmin(o->hmax, h * grow);
    }
    return GSL_SUCCESS;
  }
}
