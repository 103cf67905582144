/* hunting_sim.c -- time-domain solver of the suspended wheelset on straight
 * track (wheelrail/hunting.h): GSL odeiv2 around a contact-provider callback.
 *
 * Equations of motion (state x = (y, psi, yd, psid)):
 *   m  ydd   = fy(x, V) - ky y - cy yd
 *   Iz psidd = mz(x, V) - kpsi psi - cpsi psid
 * fy, mz: all wheel-rail forces, from the provider; ky = 2 k1y, kpsi =
 * 2 k1x (l/2)^2 etc. (hunting_model.c).  With wr_hunting_contact_linear this is
 * Iwnicki (2003, seed 002) eq. (16).
 *
 * Integration: a gsl_odeiv2_driver holds the stepper, a scaled error control
 * (absolute tolerance atol_pos on y, psi and atol_vel on yd, psid, relative
 * rtol on all) and the evolve object; we call gsl_odeiv2_evolve_apply ourselves
 * to see every accepted step (peak detection) and to count.  The fixed-step RK4
 * is written out (4 right-hand sides per step).  Implicit steppers get a
 * finite-difference Jacobian (4 extra right-hand sides; dfdt = 0 since the
 * straight-track problem is autonomous).  The stepper choice is measured in
 * bench/hunting.c and discussed in docs/hunting.md.
 *
 * Callback contract: a provider's > 0 return becomes a non-success GSL status,
 * on which gsl_odeiv2_evolve_apply restores the state and halves the step; we
 * allow WR_HUNTING_MAX_RETRIES such halvings in a row before giving up with
 * WR_ENOCONV.  A < 0 return becomes GSL_EBADFUNC, which GSL passes straight up;
 * the provider's code is returned.
 *
 * Peaks: after each accepted step [t0, t1], if yd changes sign from + to -, the
 * maximum of the cubic Hermite interpolant of y (from y and yd at both ends,
 * O(h^4)) is located by bisection on its derivative; positive maxima are
 * stored in a buffer allocated at create.  No allocation after create. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "dynamics/hunting_internal.h"
#include "wheelrail/hunting.h"

/* The kick of an accepted split step: midpoint time, acceleration a(qm, v0),
 * its velocity Jacobian, the start velocities (for the error estimate of the
 * next step). */
typedef struct split_kick {
  double tm, a[2], J[4], v[2];
} split_kick;

struct wr_hunting_sim {
  wr_hunting_model m;
  wr_hunting_coef c;
  wr_hunting_contact_fn fn;
  void *ud;
  wr_hunting_stepper stepper;
  double rtol, atol_pos, atol_vel, h0;
  int dirty; /* options changed: the driver must be rebuilt */
  gsl_odeiv2_system sys;
  gsl_odeiv2_driver *drv;
  /* integration state */
  int ready;
  double V, t, h;
  double x[4];
  /* peaks */
  double *pk_t, *pk_y;
  size_t npk, cappk;
  int lost;
  /* adaptive split stepper: the last accepted kick and the pose-force rate */
  int have_kick, have_rate;
  split_kick kick;
  double rate[2], rate_tau;
  /* counters */
  long nrhs, nsteps, nfailed, nretries;
  int retry_run;
  int fatal; /* wr_status to return after GSL_EBADFUNC */
  wr_error err;
};

static const char *const stepper_names[] = {"rkf45",  "rkck",  "rk8pd", "rk4", "rk4-fixed",
                                            "rk4imp", "msbdf", "split", "split-fixed"};

const char *wr_hunting_stepper_name(wr_hunting_stepper s) {
  if ((int)s < 0 || (size_t)s >= sizeof stepper_names / sizeof stepper_names[0]) {
    return "unknown";
  }
  return stepper_names[s];
}

wr_status wr_hunting_stepper_parse(const char *name, wr_hunting_stepper *s) {
  if (name == NULL || s == NULL) {
    return WR_EINVAL;
  }
  for (size_t i = 0; i < sizeof stepper_names / sizeof stepper_names[0]; ++i) {
    if (strcmp(name, stepper_names[i]) == 0) {
      *s = (wr_hunting_stepper)i;
      return WR_OK;
    }
  }
  return WR_EINVAL;
}

static const gsl_odeiv2_step_type *step_type(wr_hunting_stepper s) {
  switch (s) {
    case WR_HUNTING_RKF45:
      return gsl_odeiv2_step_rkf45;
    case WR_HUNTING_RKCK:
      return gsl_odeiv2_step_rkck;
    case WR_HUNTING_RK8PD:
      return gsl_odeiv2_step_rk8pd;
    case WR_HUNTING_RK4:
      return gsl_odeiv2_step_rk4;
    case WR_HUNTING_RK4_FIXED:
      return gsl_odeiv2_step_rk4;
    case WR_HUNTING_RK4IMP:
      return gsl_odeiv2_step_rk4imp;
    case WR_HUNTING_MSBDF:
      return gsl_odeiv2_step_msbdf;
    case WR_HUNTING_SPLIT:
    case WR_HUNTING_SPLIT_FIXED:
      return gsl_odeiv2_step_rk4; /* not used: the step is written out below */
  }
  return NULL;
}

/* Provider call in the integrator: accelerations from the forces. */
static int rhs(double t, const double x[], double dxdt[], void *p) {
  wr_hunting_sim *s = p;
  wr_hunting_kin k = {t, s->V, s->V / s->m.r0, x[0], x[1], x[2], x[3], 0};
  wr_hunting_forces f;
  f.fy = f.mz = NAN;
  s->nrhs++;
  int rc = s->fn(&s->m, &k, &f, s->ud);
  if (rc == 0 && (!isfinite(f.fy) || !isfinite(f.mz))) {
    rc = 1; /* non-finite forces at a trial state: try a smaller step */
  }
  if (rc > 0) {
    s->nretries++;
    if (++s->retry_run > WR_HUNTING_MAX_RETRIES) {
      s->fatal = WR_ENOCONV;
      wr_error_set(&s->err, WR_ENOCONV, NULL, 0,
                   "contact provider failed %d times in a row (code %d) at t = %.9g s, "
                   "y = %.6g m, psi = %.6g rad",
                   s->retry_run, rc, t, x[0], x[1]);
      return GSL_EBADFUNC;
    }
    return GSL_FAILURE;
  }
  if (rc < 0) {
    s->fatal = rc >= WR_EINTR ? (wr_status)rc : WR_EINVAL;
    wr_error_set(&s->err, s->fatal, NULL, 0,
                 "contact provider failed (code %d) at t = %.9g s, y = %.6g m, psi = %.6g rad", rc,
                 t, x[0], x[1]);
    return GSL_EBADFUNC;
  }
  dxdt[0] = x[2];
  dxdt[1] = x[3];
  dxdt[2] = (f.fy - s->c.ky * x[0] - s->c.cy * x[2]) / s->m.m;
  dxdt[3] = (f.mz - s->c.kpsi * x[1] - s->c.cpsi * x[3]) / s->m.iz;
  return GSL_SUCCESS;
}

/* Finite-difference Jacobian for the implicit steppers.  Step per component:
 * sqrt(machine epsilon) times the component's scale (|x| or its tolerance
 * scale), the usual forward-difference choice. */
static int jac(double t, const double x[], double *dfdy, double dfdt[], void *p) {
  wr_hunting_sim *s = p;
  double f0[4], f1[4], xp[4];
  int rc = rhs(t, x, f0, p);
  if (rc != GSL_SUCCESS) {
    return rc;
  }
  for (int j = 0; j < 4; ++j) {
    memcpy(xp, x, sizeof xp);
    double scale = j < 2 ? 1e-3 : 1e-1; /* typical |y|, |psi| [m, rad]; |yd|, |psid| */
    double dx = 1.4901161193847656e-08 * fmax(fabs(x[j]), scale);
    xp[j] += dx;
    rc = rhs(t, xp, f1, p);
    if (rc != GSL_SUCCESS) {
      return rc;
    }
    for (int i = 0; i < 4; ++i) {
      dfdy[i * 4 + j] = (f1[i] - f0[i]) / dx;
    }
  }
  (void)s;
  for (int i = 0; i < 4; ++i) {
    dfdt[i] = 0.0;
  }
  return GSL_SUCCESS;
}

static wr_status rebuild(wr_hunting_sim *s) {
  if (s->drv != NULL) {
    gsl_odeiv2_driver_free(s->drv);
    s->drv = NULL;
  }
  const double scale[4] = {1.0, 1.0, s->atol_vel / s->atol_pos, s->atol_vel / s->atol_pos};
  s->drv = gsl_odeiv2_driver_alloc_scaled_new(&s->sys, step_type(s->stepper), s->h0, s->atol_pos,
                                              s->rtol, 1.0, 0.0, scale);
  if (s->drv == NULL) {
    return WR_ENOMEM;
  }
  s->dirty = 0;
  return WR_OK;
}

wr_status wr_hunting_sim_create(const wr_hunting_model *m, wr_hunting_contact_fn fn,
                                void *user_data, wr_hunting_sim **out) {
  if (out == NULL) {
    return WR_EINVAL;
  }
  *out = NULL;
  if (fn == NULL || m == NULL) {
    return WR_EINVAL;
  }
  wr_status st = wr_hunting_model_check(m, NULL);
  if (st != WR_OK) {
    return st;
  }
  wr_hunting_sim *s = calloc(1, sizeof *s);
  if (s == NULL) {
    return WR_ENOMEM;
  }
  s->m = *m;
  wr_hunting_coef_fast(&s->m, &s->c);
  s->fn = fn;
  s->ud = user_data;
  s->stepper = WR_HUNTING_RKF45;
  /* Defaults from the measurement in bench/hunting.c (docs/hunting.md): rkf45
   * at rtol 1e-4 is within 0.3 um of the reference in flange contact, and below
   * flange contact the step is limited by stability, not accuracy. */
  s->rtol = 1e-4;
  s->atol_pos = 1e-7;
  s->atol_vel = 1e-6;
  s->h0 = 1e-3;
  s->sys.function = rhs;
  s->sys.jacobian = jac;
  s->sys.dimension = 4;
  s->sys.params = s;
  s->cappk = 4096;
  s->pk_t = malloc(s->cappk * sizeof *s->pk_t);
  s->pk_y = malloc(s->cappk * sizeof *s->pk_y);
  if (s->pk_t == NULL || s->pk_y == NULL || rebuild(s) != WR_OK) {
    wr_hunting_sim_free(s);
    return WR_ENOMEM;
  }
  wr_error_clear(&s->err);
  *out = s;
  return WR_OK;
}

void wr_hunting_sim_free(wr_hunting_sim *s) {
  if (s == NULL) {
    return;
  }
  if (s->drv != NULL) {
    gsl_odeiv2_driver_free(s->drv);
  }
  free(s->pk_t);
  free(s->pk_y);
  free(s);
}

wr_status wr_hunting_sim_set_stepper(wr_hunting_sim *s, wr_hunting_stepper st) {
  if (s == NULL || step_type(st) == NULL) {
    return WR_EINVAL;
  }
  s->stepper = st;
  s->ready = 0;
  return rebuild(s);
}

wr_status wr_hunting_sim_set_tolerances(wr_hunting_sim *s, double rtol, double atol_pos,
                                        double atol_vel) {
  if (s == NULL) {
    return WR_EINVAL;
  }
  if (!(rtol > 0.0 && rtol <= 0.1) || !(atol_pos > 0.0) || !(atol_vel > 0.0) ||
      !isfinite(atol_pos) || !isfinite(atol_vel)) {
    return WR_EDOM;
  }
  s->rtol = rtol;
  s->atol_pos = atol_pos;
  s->atol_vel = atol_vel;
  s->ready = 0;
  return rebuild(s);
}

wr_status wr_hunting_sim_set_step(wr_hunting_sim *s, double h) {
  if (s == NULL) {
    return WR_EINVAL;
  }
  if (!(h > 0.0) || !isfinite(h)) {
    return WR_EDOM;
  }
  s->h0 = h;
  s->ready = 0;
  return WR_OK;
}

wr_status wr_hunting_sim_set_max_peaks(wr_hunting_sim *s, size_t n) {
  if (s == NULL) {
    return WR_EINVAL;
  }
  if (n < 2) {
    return WR_EDOM;
  }
  double *t = realloc(s->pk_t, n * sizeof *t);
  if (t == NULL) {
    return WR_ENOMEM;
  }
  s->pk_t = t;
  double *y = realloc(s->pk_y, n * sizeof *y);
  if (y == NULL) {
    return WR_ENOMEM;
  }
  s->pk_y = y;
  s->cappk = n;
  s->npk = 0;
  s->ready = 0;
  return WR_OK;
}

wr_status wr_hunting_sim_init(wr_hunting_sim *s, double V, const double x0[4]) {
  if (s == NULL || x0 == NULL) {
    return WR_EINVAL;
  }
  s->ready = 0;
  if (!(V > 0.0) || !isfinite(V)) {
    return WR_EDOM;
  }
  for (int i = 0; i < 4; ++i) {
    if (!isfinite(x0[i])) {
      return WR_EDOM;
    }
  }
  s->V = V;
  s->t = 0.0;
  s->h = s->h0;
  memcpy(s->x, x0, sizeof s->x);
  s->npk = 0;
  s->lost = 0;
  s->have_kick = s->have_rate = 0;
  s->nrhs = s->nsteps = s->nfailed = s->nretries = 0;
  s->retry_run = 0;
  s->fatal = WR_OK;
  wr_error_clear(&s->err);
  gsl_odeiv2_driver_reset_hstart(s->drv, s->h0);
  s->ready = 1;
  return WR_OK;
}

/* Maximum of the cubic Hermite interpolant of y on [t0, t0 + h] when yd goes
 * from > 0 to <= 0 (see the file comment). */
static void detect_peak(wr_hunting_sim *s, double t0, const double *x0, double t1,
                        const double *x1) {
  if (!(x0[2] > 0.0 && x1[2] <= 0.0)) {
    return;
  }
  double h = t1 - t0, d = x0[0] - x1[0], v0 = h * x0[2], v1 = h * x1[2];
  /* dp/dtheta = A th^2 + B th + C; C = v0 > 0, value at 1 is v1 <= 0. */
  double A = 6.0 * d + 3.0 * v0 + 3.0 * v1, B = -6.0 * d - 4.0 * v0 - 2.0 * v1, C = v0;
  double lo = 0.0, hi = 1.0;
  for (int it = 0; it < 60; ++it) {
    double mid = 0.5 * (lo + hi);
    if ((A * mid + B) * mid + C > 0.0) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  double th = 0.5 * (lo + hi);
  double h00 = (1.0 + 2.0 * th) * (1.0 - th) * (1.0 - th), h10 = th * (1.0 - th) * (1.0 - th);
  double h01 = th * th * (3.0 - 2.0 * th), h11 = th * th * (th - 1.0);
  double yp = h00 * x0[0] + h10 * v0 + h01 * x1[0] + h11 * v1;
  if (!(yp > 0.0)) {
    return;
  }
  if (s->npk >= s->cappk) {
    s->lost = 1;
    return;
  }
  s->pk_t[s->npk] = t0 + th * h;
  s->pk_y[s->npk] = yp;
  s->npk++;
}

/* One classical RK4 step (4 right-hand sides) of size h from (t, x), halving on
 * recoverable provider failures.  Written out here because GSL's rk4 stepper
 * estimates its error by step doubling, which triples the cost of a fixed step. */
static int rk4_step(wr_hunting_sim *s, double t, double h, double *x) {
  double k1[4], k2[4], k3[4], k4[4], xt[4];
  int gs = rhs(t, x, k1, s);
  for (int i = 0; gs == GSL_SUCCESS && i < 4; ++i) {
    xt[i] = x[i] + 0.5 * h * k1[i];
  }
  if (gs == GSL_SUCCESS) {
    gs = rhs(t + 0.5 * h, xt, k2, s);
  }
  for (int i = 0; gs == GSL_SUCCESS && i < 4; ++i) {
    xt[i] = x[i] + 0.5 * h * k2[i];
  }
  if (gs == GSL_SUCCESS) {
    gs = rhs(t + 0.5 * h, xt, k3, s);
  }
  for (int i = 0; gs == GSL_SUCCESS && i < 4; ++i) {
    xt[i] = x[i] + h * k3[i];
  }
  if (gs == GSL_SUCCESS) {
    gs = rhs(t + h, xt, k4, s);
  }
  if (gs != GSL_SUCCESS) {
    return gs;
  }
  for (int i = 0; i < 4; ++i) {
    x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
  return GSL_SUCCESS;
}

/* 2x2 matrices, row-major: C = A B */
static void mul2(const double A[4], const double B[4], double C[4]) {
  double c0 = A[0] * B[0] + A[1] * B[2], c1 = A[0] * B[1] + A[1] * B[3];
  double c2 = A[2] * B[0] + A[3] * B[2], c3 = A[2] * B[1] + A[3] * B[3];
  C[0] = c0;
  C[1] = c1;
  C[2] = c2;
  C[3] = c3;
}

/* phi1(Z) = Z^-1 (e^Z - I) and phi2(Z) = Z^-2 (e^Z - I - Z) of a 2x2 matrix Z
 * (defined by their series, so also for a singular Z) by scaling and
 * squaring: the series sum_j W^j / (j + k)! of W = Z / 2^m with |W| <= 1/2,
 * then m doublings
 *     phi2(2W) = ((e^W + I) phi2(W) + phi1(W)) / 4,
 *     phi1(2W) = (e^W + I) phi1(W) / 2,   e^(2W) = (e^W)^2
 * (from phi_k(Z) = int_0^1 e^((1 - s) Z) s^(k-1) / (k-1)! ds). */
static void phi12_2x2(const double Z[4], double P1[4], double P2[4]) {
  double nrm = fmax(fabs(Z[0]) + fabs(Z[1]), fabs(Z[2]) + fabs(Z[3])); /* infinity norm */
  int m = 0;
  double sc = 1.0;
  while (nrm * sc > 0.5 && m < 60) {
    sc *= 0.5;
    ++m;
  }
  const double W[4] = {Z[0] * sc, Z[1] * sc, Z[2] * sc, Z[3] * sc};
  /* 16 terms: |W| <= 1/2 leaves a remainder below 1e-19 */
  double T[4] = {1.0, 0.0, 0.0, 1.0}, E[4] = {1.0, 0.0, 0.0, 1.0};
  double f1 = 1.0, f2 = 0.5; /* 1 / (j + 1)!, 1 / (j + 2)! at j = 0 */
  for (int i = 0; i < 4; ++i) {
    P1[i] = T[i] * f1;
    P2[i] = T[i] * f2;
  }
  for (int j = 1; j <= 16; ++j) {
    mul2(T, W, T);
    for (int i = 0; i < 4; ++i) {
      T[i] /= j; /* W^j / j! */
    }
    f1 = 1.0 / (j + 1.0);
    f2 = 1.0 / ((j + 1.0) * (j + 2.0));
    for (int i = 0; i < 4; ++i) {
      E[i] += T[i];
      P1[i] += T[i] * f1;
      P2[i] += T[i] * f2;
    }
  }
  for (; m > 0; --m) {
    double Ep[4] = {E[0] + 1.0, E[1], E[2], E[3] + 1.0}, Q[4];
    mul2(Ep, P2, Q);
    for (int i = 0; i < 4; ++i) {
      P2[i] = 0.25 * (Q[i] + P1[i]);
    }
    mul2(Ep, P1, Q);
    for (int i = 0; i < 4; ++i) {
      P1[i] = 0.5 * Q[i];
    }
    mul2(E, E, E);
  }
}

/* One step of the split stepper (see the file comment).  The pose-dependent
 * forces are taken at the midpoint pose qm = q0 + h/2 v0, frozen over the
 * step; the velocity dependence is linearised, a(qm, v) = a0 + J (v - v0)
 * with a0 = a(qm, v0), J = d a / d v (qm, v0), and the linear system
 * q' = v, v' = a0 + J (v - v0) is solved exactly over the step:
 *     v1 = v0 + h phi1(h J) a0,   q1 = q0 + h v0 + h^2 phi2(h J) a0.
 * Without stiffness this is q1 = q0 + h v0 + h^2/2 a(qm, v0) + O(h^3) and
 * v1 = v0 + h a(qm, v0) + h^2/2 J a0 + O(h^3): second order.  With the fast
 * relaxation of the creep forces (eigenvalues of J ~ -2 f22 / (m V), -2 f11
 * l0^2 / (Iz V), far beyond 1/h at low speed) the velocity relaxes within the
 * step to its kinematic value at qm and q1 = q0 + h v*(qm): the midpoint rule
 * of the kinematic (Klingel) motion, second order again, where a step with
 * the end velocity would lag by h/2.  The price of the frozen pose: the
 * velocity at the end of a step is relaxed to qm, not q1 (in the stiff limit
 * an O(h) lag of the velocities, not of the positions).  J by forward
 * differences in yd and psid (steps of a creepage change of about 1e-6:
 * lateral yd / V, longitudinal l0 psid / V).  All three calls of a step are
 * at the pose qm: a provider that keeps its pose-dependent work (the profile
 * provider's loaded wheelset) pays for one pose per step. */
static int split_step(wr_hunting_sim *s, double t, double h, double *x, split_kick *k) {
  double tm = t + 0.5 * h, xm[4], a0[4], ad[4];
  xm[0] = x[0] + 0.5 * h * x[2];
  xm[1] = x[1] + 0.5 * h * x[3];
  xm[2] = x[2];
  xm[3] = x[3];
  int gs = rhs(tm, xm, a0, s);
  if (gs != GSL_SUCCESS) {
    return gs;
  }
  double Z[4], dv[2] = {1e-6 * s->V, 1e-6 * s->V / s->m.l0};
  for (int j = 0; j < 2; ++j) {
    double xp[4] = {xm[0], xm[1], xm[2], xm[3]};
    xp[2 + j] += dv[j];
    gs = rhs(tm, xp, ad, s);
    if (gs != GSL_SUCCESS) {
      return gs;
    }
    for (int i = 0; i < 2; ++i) {
      Z[2 * i + j] = h * (ad[2 + i] - a0[2 + i]) / dv[j];
    }
  }
  double P1[4], P2[4];
  phi12_2x2(Z, P1, P2);
  if (k != NULL) {
    k->tm = tm;
    k->a[0] = a0[2];
    k->a[1] = a0[3];
    for (int i = 0; i < 4; ++i) {
      k->J[i] = Z[i] / h;
    }
    k->v[0] = x[2];
    k->v[1] = x[3];
  }
  double a = a0[2], b = a0[3];
  double v0 = x[2] + h * (P1[0] * a + P1[1] * b), v1 = x[3] + h * (P1[2] * a + P1[3] * b);
  double q0 = x[0] + h * x[2] + h * h * (P2[0] * a + P2[1] * b);
  double q1 = x[1] + h * x[3] + h * h * (P2[2] * a + P2[3] * b);
  if (!isfinite(v0) || !isfinite(v1) || !isfinite(q0) || !isfinite(q1)) {
    return GSL_FAILURE;
  }
  x[0] = q0;
  x[1] = q1;
  x[2] = v0;
  x[3] = v1;
  return GSL_SUCCESS;
}

static int fixed_step(wr_hunting_sim *s, double t, double h, double *x, int depth) {
  int gs = s->stepper == WR_HUNTING_SPLIT_FIXED ? split_step(s, t, h, x, NULL)
                                                 : rk4_step(s, t, h, x);
  if (gs == GSL_SUCCESS) {
    s->retry_run = 0;
    return gs;
  }
  if (gs == GSL_EBADFUNC) {
    return gs;
  }
  if (depth >= WR_HUNTING_MAX_RETRIES) {
    s->fatal = wr_error_set(&s->err, WR_ENOCONV, NULL, 0,
                            "contact provider failed at t = %.9g s down to step %.3g s", t, h);
    return GSL_EBADFUNC;
  }
  s->nfailed++;
  gs = fixed_step(s, t, 0.5 * h, x, depth + 1);
  if (gs != GSL_SUCCESS) {
    return gs;
  }
  return fixed_step(s, t + 0.5 * h, 0.5 * h, x, depth + 1);
}

/* Largest step of the adaptive split stepper [s]: at least ~30 steps per
 * hunting period (0.15 .. 0.5 s here), so that the backward-looking error
 * estimate below samples every cycle. */
#define SPLIT_H_MAX 10e-3
/* Smallest step before giving up [s]. */
#define SPLIT_H_MIN 1e-9

/* One accepted step of the adaptive split stepper, towards tout.  The step's
 * error comes from the variation of the pose-dependent force that the
 * frozen midpoint pose ignores: with a(t) = am + a' (t - tm) + a'' (t - tm)^2
 * / 2 over the step, freezing it at am leaves the local errors
 *     q: h^3 |a'| / 12,   v: h^3 |a''| / 24
 * (the integrals of (h - t) (t - h/2) and (t - h/2)^2 / 2 over the step).  a'
 * is the difference between this kick's acceleration and the last accepted
 * one, carried to this kick's velocities by the last Jacobian (so that only
 * the pose's part remains), over the time between the two midpoints; a'' is
 * the difference of two such rates.  Scaled by atol + rtol |x| as GSL's
 * standard control; accepted when the largest is <= 1; the next step is
 * h 0.9 err^(-1/3), within [h / 5, 5 h] and SPLIT_H_MAX.  The estimate looks
 * back one step: a kink of the force (a contact point jump) is seen in the
 * step after the one that crossed it, which is then repeated with smaller
 * steps.  A recoverable provider failure halves the step. */
static int split_apply(wr_hunting_sim *s, double tout) {
  for (;;) {
    double h = fmin(s->h, tout - s->t);
    int last = 0;
    if (tout - (s->t + h) <= 1e-9 * h) {
      h = tout - s->t;
      last = 1;
    }
    double x1[4];
    memcpy(x1, s->x, sizeof x1);
    split_kick k;
    int gs = split_step(s, s->t, h, x1, &k);
    if (gs == GSL_EBADFUNC) {
      return gs;
    }
    if (gs != GSL_SUCCESS) {
      s->nfailed++;
      s->h = 0.5 * h;
      if (s->h < SPLIT_H_MIN) {
        return GSL_FAILURE;
      }
      continue;
    }
    double err = 0.0, rate[2] = {0.0, 0.0}, tau = 0.0;
    int have_rate = 0;
    if (s->have_kick) {
      const split_kick *p = &s->kick;
      tau = k.tm - p->tm;
      for (int i = 0; i < 2; ++i) {
        double pred = p->a[i] + p->J[2 * i] * (k.v[0] - p->v[0]) + p->J[2 * i + 1] * (k.v[1] - p->v[1]);
        rate[i] = (k.a[i] - pred) / tau;
        double dq = s->atol_pos + s->rtol * fabs(x1[i]);
        err = fmax(err, h * h * h / 12.0 * fabs(rate[i]) / dq);
        if (s->have_rate) {
          double a2 = (rate[i] - s->rate[i]) / (0.5 * (tau + s->rate_tau));
          double dv = s->atol_vel + s->rtol * fabs(x1[2 + i]);
          err = fmax(err, h * h * h / 24.0 * fabs(a2) / dv);
        }
      }
      have_rate = 1;
    }
    if (!(err <= 1.0)) {
      s->nfailed++;
      s->h = h * (isfinite(err) ? fmax(0.2, 0.9 * pow(err, -1.0 / 3.0)) : 0.2);
      if (s->h < SPLIT_H_MIN) {
        return GSL_FAILURE;
      }
      continue;
    }
    s->t = last ? tout : s->t + h;
    memcpy(s->x, x1, sizeof x1);
    s->kick = k;
    s->have_kick = 1;
    if (have_rate) {
      s->rate[0] = rate[0];
      s->rate[1] = rate[1];
      s->rate_tau = tau;
      s->have_rate = 1;
    }
    /* a step cut short by tout does not shrink the next one */
    double base = last ? fmax(h, s->h) : h;
    double grow = err > 0.0 ? fmin(5.0, 0.9 * pow(err, -1.0 / 3.0)) : 5.0;
    s->h = fmin(SPLIT_H_MAX, base * (last ? fmax(grow, 1.0) : grow));
    return GSL_SUCCESS;
  }
}

wr_status wr_hunting_sim_advance(wr_hunting_sim *s, double tout, double x[4]) {
  if (s == NULL || !s->ready) {
    return WR_EINVAL;
  }
  if (!isfinite(tout) || tout < s->t) {
    return WR_EDOM;
  }
  gsl_error_handler_t *old = gsl_set_error_handler_off();
  wr_status st = WR_OK;
  while (s->t < tout) {
    double t0 = s->t, x0[4];
    memcpy(x0, s->x, sizeof x0);
    int gs;
    if (s->stepper == WR_HUNTING_SPLIT) {
      gs = split_apply(s, tout);
    } else if (s->stepper == WR_HUNTING_RK4_FIXED || s->stepper == WR_HUNTING_SPLIT_FIXED) {
      double h = fmin(s->h0, tout - s->t);
      /* avoid a sliver of a last step: stretch the step instead */
      if (tout - (s->t + h) < 1e-9 * s->h0) {
        h = tout - s->t;
      }
      gs = fixed_step(s, s->t, h, s->x, 0);
      if (gs == GSL_SUCCESS) {
        s->t = (h == tout - t0) ? tout : s->t + h;
      }
    } else {
      unsigned long nf = s->drv->e->failed_steps;
      gs = gsl_odeiv2_evolve_apply(s->drv->e, s->drv->c, s->drv->s, &s->sys, &s->t, tout, &s->h,
                                   s->x);
      s->nfailed += (long)(s->drv->e->failed_steps - nf);
    }
    if (gs == GSL_EBADFUNC) {
      st = s->fatal != WR_OK ? (wr_status)s->fatal : WR_EINVAL;
      break;
    }
    if (gs != GSL_SUCCESS) {
      st = wr_error_set(&s->err, WR_ENOCONV, NULL, 0,
                        "integration failed at t = %.9g s (%s): step size underflow", s->t,
                        gsl_strerror(gs));
      break;
    }
    s->retry_run = 0;
    s->nsteps++;
    detect_peak(s, t0, x0, s->t, s->x);
  }
  gsl_set_error_handler(old);
  if (st != WR_OK) {
    s->ready = 0; /* the state is that of the last accepted step; re-init to go on */
  }
  if (x != NULL) {
    memcpy(x, s->x, sizeof s->x);
  }
  return st;
}

wr_status wr_hunting_sim_forces(wr_hunting_sim *s, double t, const double x[4],
                                wr_hunting_forces *f) {
  if (s == NULL || x == NULL || f == NULL) {
    return WR_EINVAL;
  }
  double V = s->ready ? s->V : NAN;
  if (!(V > 0.0)) {
    return WR_EINVAL;
  }
  wr_hunting_kin k = {t, V, V / s->m.r0, x[0], x[1], x[2], x[3], 1};
  s->nrhs++;
  int rc = s->fn(&s->m, &k, f, s->ud);
  if (rc != 0) {
    return rc < 0 && rc >= WR_EINTR ? (wr_status)rc : WR_ENOCONV;
  }
  return WR_OK;
}

wr_status wr_hunting_sim_run(wr_hunting_sim *s, double t_end, double dt_out, wr_hunting_sample *out,
                             size_t cap, size_t *n) {
  if (n != NULL) {
    *n = 0;
  }
  if (s == NULL || !s->ready || (out == NULL && cap > 0) || n == NULL) {
    return WR_EINVAL;
  }
  if (!(dt_out > 0.0) || !isfinite(t_end) || t_end < s->t) {
    return WR_EDOM;
  }
  double tstart = s->t;
  for (size_t k = 0;; ++k) {
    double tk = tstart + (double)k * dt_out;
    if (tk > t_end + 1e-9 * dt_out) {
      break;
    }
    if (tk > t_end) {
      tk = t_end;
    }
    if (*n >= cap) {
      return WR_ERANGE;
    }
    wr_status st = wr_hunting_sim_advance(s, tk, NULL);
    if (st != WR_OK) {
      return st;
    }
    wr_hunting_sample *o = &out[*n];
    o->t = s->t;
    memcpy(o->x, s->x, sizeof o->x);
    st = wr_hunting_sim_forces(s, s->t, s->x, &o->f);
    if (st != WR_OK) {
      return st;
    }
    (*n)++;
  }
  return WR_OK;
}

wr_status wr_hunting_sim_peaks(const wr_hunting_sim *s, const double **t, const double **y,
                               size_t *n) {
  if (s == NULL || t == NULL || y == NULL || n == NULL) {
    return WR_EINVAL;
  }
  *t = s->pk_t;
  *y = s->pk_y;
  *n = s->npk;
  return WR_OK;
}

wr_status wr_hunting_sim_get_stats(const wr_hunting_sim *s, wr_hunting_stats *st) {
  if (s == NULL || st == NULL) {
    return WR_EINVAL;
  }
  st->t = s->t;
  st->nrhs = s->nrhs;
  st->nsteps = s->nsteps;
  st->nfailed = s->nfailed;
  st->nretries = s->nretries;
  st->npeaks = s->npk;
  st->npeaks_lost = s->lost;
  return WR_OK;
}

const wr_error *wr_hunting_sim_last_error(const wr_hunting_sim *s) {
  static const wr_error none = {WR_EINVAL, "", 0, "no solver"};
  return s != NULL ? &s->err : &none;
}
