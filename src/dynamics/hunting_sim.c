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
 * Split steppers (split, split-fixed; written out here): for providers whose
 * cost is in the pose (y, psi) -- the profile provider's rigid contact search
 * and load sharing -- while the velocities enter only through the creepages.
 * One new pose per step, at the step's end: the pose-dependent part of the
 * acceleration is taken as linear in time between the two ends, the
 * velocities' response to it through the linearisation a(q, v) = a(q, v0) +
 * J (v - v0) is solved exactly (phi functions of h J, J = d a / d v by
 * finite differences at the pose already solved), the end pose comes from a
 * predictor with the last step's rate of the pose part.  Exact for the fast
 * relaxation of the creep forces (eigenvalues ~ -2 f22 / (m V), far beyond
 * 1/h at low speed: no stability limit on h there), second order with and
 * without it (split_trial).  Calls: 3 at the start, then 1 per trial step
 * (the new pose) and 3 more at the pose of an accepted step.  The error
 * control looks forward (the new pose's acceleration against the
 * extrapolation), so a kink or jump of the contact force rejects the step
 * that crosses it.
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
  /* split steppers: at the current state, the acceleration sp_a = a(q, v) and
   * its velocity Jacobian sp_J (valid when sp_ready); the rate of the pose's
   * part of the acceleration over the last step, sp_r (when sp_have_r), and
   * that step's size */
  int sp_ready, sp_have_r;
  double sp_a[2], sp_J[4], sp_r[2], sp_hlast;
  /* counters */
  long nrhs, nsteps, nfailed, nretries;
  int retry_run;
  int fatal; /* wr_status to return after GSL_EBADFUNC */
  /* the last refused provider call was WR_EDERAIL (a trial state beyond the
   * derailment limit), at (derail_t, derail_x): a smaller step is tried; if
   * the integration gives up there, it is a derailment */
  int derail;
  double derail_t, derail_x[2];
  wr_error err;
};

/* The integration gives up: a derailment when the last refused call said so
 * (returns 1 with the error set), else 0. */
static int give_up_derail(wr_hunting_sim *s) {
  if (!s->derail) {
    return 0;
  }
  s->fatal = wr_error_set(&s->err, WR_EDERAIL, NULL, 0,
                          "derailment: a wheel climbed its flange at t = %.9g s, y = %.6g mm, "
                          "psi = %.6g mrad (beyond the provider's limit)",
                          s->derail_t, s->derail_x[0] * 1e3, s->derail_x[1] * 1e3);
  return 1;
}

static const char *const stepper_names[] = {"rkf45",  "rkck",  "rk8pd", "rk4",        "rk4-fixed",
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
  if (rc == WR_EDERAIL) {
    /* beyond the derailment limit: a trial step may overshoot it; only
     * when the motion itself gets there (no smaller step helps) is it one */
    s->derail = 1;
    s->derail_t = t;
    s->derail_x[0] = x[0];
    s->derail_x[1] = x[1];
    rc = 1;
  } else if (rc > 0) {
    s->derail = 0;
  }
  if (rc > 0) {
    s->nretries++;
    if (++s->retry_run > WR_HUNTING_MAX_RETRIES) {
      if (give_up_derail(s)) {
        return GSL_EBADFUNC;
      }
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
    s->fatal = rc >= WR_EDERAIL ? (wr_status)rc : WR_EINVAL;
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
  s->sp_ready = s->sp_have_r = 0;
  s->nrhs = s->nsteps = s->nfailed = s->nretries = 0;
  s->retry_run = 0;
  s->fatal = WR_OK;
  s->derail = 0;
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

/* 2x2 matrices, row-major: C = A B (C may alias A or B). */
static void mul2(const double A[4], const double B[4], double C[4]) {
  double c0 = A[0] * B[0] + A[1] * B[2], c1 = A[0] * B[1] + A[1] * B[3];
  double c2 = A[2] * B[0] + A[3] * B[2], c3 = A[2] * B[1] + A[3] * B[3];
  C[0] = c0;
  C[1] = c1;
  C[2] = c2;
  C[3] = c3;
}

/* y = A x for a 2x2 A. */
static void mv2(const double A[4], const double x[2], double y[2]) {
  double y0 = A[0] * x[0] + A[1] * x[1], y1 = A[2] * x[0] + A[3] * x[1];
  y[0] = y0;
  y[1] = y1;
}

/* phi_k(Z), k = 1 .. 4, of a 2x2 matrix Z: phi_k(Z) = sum_j Z^j / (j + k)!
 * (phi1 = Z^-1 (e^Z - I), phi2 = Z^-2 (e^Z - I - Z), ...; defined by the
 * series, so also for a singular Z, e.g. no creep), by scaling and squaring:
 * the series of W = Z / 2^m with |W| <= 1/2, then m doublings
 *     phi4(2W) = ((e^W + I) phi4 + phi3 + phi2 / 2 + phi1 / 6) / 16,
 *     phi3(2W) = ((e^W + I) phi3 + phi2 + phi1 / 2) / 8,
 *     phi2(2W) = ((e^W + I) phi2 + phi1) / 4,
 *     phi1(2W) = (e^W + I) phi1 / 2,   e^(2W) = (e^W)^2
 * (all of W on the right; from h^k phi_k(h Z) = int_0^h e^((h - t) Z)
 * t^(k-1) / (k-1)! dt).  P[k-1] receives phi_k. */
static void phi_2x2(const double Z[4], double P[4][4]) {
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
  const double f0[4] = {1.0, 0.5, 1.0 / 6.0, 1.0 / 24.0};
  for (int k = 0; k < 4; ++k) {
    for (int i = 0; i < 4; ++i) {
      P[k][i] = T[i] * f0[k];
    }
  }
  for (int j = 1; j <= 16; ++j) {
    mul2(T, W, T);
    double f = 1.0;
    for (int i = 0; i < 4; ++i) {
      T[i] /= j; /* W^j / j! */
      E[i] += T[i];
    }
    for (int k = 0; k < 4; ++k) {
      f /= j + k + 1.0; /* j! / (j + k + 1)! */
      for (int i = 0; i < 4; ++i) {
        P[k][i] += T[i] * f;
      }
    }
  }
  for (; m > 0; --m) {
    double Ep[4] = {E[0] + 1.0, E[1], E[2], E[3] + 1.0}, Q[4];
    mul2(Ep, P[3], Q);
    for (int i = 0; i < 4; ++i) {
      P[3][i] = (Q[i] + P[2][i] + P[1][i] / 2.0 + P[0][i] / 6.0) / 16.0;
    }
    mul2(Ep, P[2], Q);
    for (int i = 0; i < 4; ++i) {
      P[2][i] = (Q[i] + P[1][i] + P[0][i] / 2.0) / 8.0;
    }
    mul2(Ep, P[1], Q);
    for (int i = 0; i < 4; ++i) {
      P[1][i] = (Q[i] + P[0][i]) / 4.0;
    }
    mul2(Ep, P[0], Q);
    for (int i = 0; i < 4; ++i) {
      P[0][i] = Q[i] / 2.0;
    }
    mul2(E, E, E);
  }
}

/* The acceleration a = (ydd, psidd) at the state x and its Jacobian d a / d v
 * by forward differences in yd and psid (steps of a creepage change of about
 * 1e-6: lateral yd / V, longitudinal l0 psid / V); three provider calls at
 * the pose of x. */
static int split_eval(wr_hunting_sim *s, double t, const double *x, double a[2], double J[4]) {
  double f0[4], f1[4];
  int gs = rhs(t, x, f0, s);
  if (gs != GSL_SUCCESS) {
    return gs;
  }
  const double dv[2] = {1e-6 * s->V, 1e-6 * s->V / s->m.l0};
  for (int j = 0; j < 2; ++j) {
    double xp[4] = {x[0], x[1], x[2], x[3]};
    xp[2 + j] += dv[j];
    gs = rhs(t, xp, f1, s);
    if (gs != GSL_SUCCESS) {
      return gs;
    }
    J[j] = (f1[2] - f0[2]) / dv[j];
    J[2 + j] = (f1[3] - f0[3]) / dv[j];
  }
  a[0] = f0[2];
  a[1] = f0[3];
  return GSL_SUCCESS;
}

/* One trial step of the split steppers from (t, x) over h (see the file
 * comment): the pose-dependent part of the acceleration is taken as linear in
 * time over the step, from its value at the start to that at the end pose;
 * the velocities' response to it through a(q, v) = a(q, v0) + J (v - v0) is
 * exact.  With a0 = a(q0, v0), J = d a / d v there, r the rate of the pose
 * part over the last step (0 on the first):
 *     q1 = q0 + h v0 + h^2 phi2(hJ) a0 + h^3 phi3(hJ) r            (predictor)
 *     ae = a(q1, v0)                         (the one new pose of the step)
 *     v1 = v0 + h phi1(hJ) a0 + h phi2(hJ) (ae - a0).
 * The pose part of a over the step is then a0 + r t in the predictor and
 * a0 + (ae - a0) t / h in the velocity update, ae - a0 being the pose's part
 * exactly (both at v0).  Without stiffness: q1 = q0 + h v0 + h^2/2 a0 +
 * h^3/6 r, v1 = v0 + h (a0 + ae)/2 + O(h^3): velocity Verlet with a
 * second-order position predictor.  In the stiff limit (the fast creep
 * relaxation, h |J| >> 1) the velocities are their kinematic values v*(q)
 * at each end and q1 = q0 + h (3 v*(q0) - v*(q_-1))/2: the two-step
 * Adams-Bashforth rule of the kinematic (Klingel) motion -- second order
 * both ways.  The local errors, from the deviation d = ae - a0 - h r of the
 * new pose's acceleration from the extrapolation (d = a'' h (h + hl) / 2 for
 * a smooth a(t), hl the last step):
 *     q: h^4 (hl/2 phi3 + h phi4) a'',   v: h^3 (phi3 - phi2/2) a''
 * (the forcings a'' hl/2 t + a'' t^2/2 and a'' (t^2 - h t)/2 left out,
 * through e^((h - t) J)); on the first step (no r) d = a' h and the q error
 * is h^2 phi3 d.  *eq, *ev: those errors scaled by atol + rtol |x|, the
 * larger component of each. */
static int split_trial(wr_hunting_sim *s, double t, double h, const double *x0, double *x1,
                       double ae[2], double *eq, double *ev) {
  double Z[4], P[4][4];
  for (int i = 0; i < 4; ++i) {
    Z[i] = h * s->sp_J[i];
  }
  phi_2x2(Z, P);
  const double *a0 = s->sp_a, zero[2] = {0.0, 0.0};
  const double *r = s->sp_have_r ? s->sp_r : zero;
  double p2a[2], p3r[2], p1a[2];
  mv2(P[1], a0, p2a);
  mv2(P[2], r, p3r);
  mv2(P[0], a0, p1a);
  double h2 = h * h, h3 = h2 * h;
  x1[0] = x0[0] + h * x0[2] + h2 * p2a[0] + h3 * p3r[0];
  x1[1] = x0[1] + h * x0[3] + h2 * p2a[1] + h3 * p3r[1];
  x1[2] = x0[2];
  x1[3] = x0[3];
  double f[4];
  int gs = rhs(t + h, x1, f, s);
  if (gs != GSL_SUCCESS) {
    return gs;
  }
  ae[0] = f[2];
  ae[1] = f[3];
  double da[2] = {ae[0] - a0[0], ae[1] - a0[1]}, p2d[2];
  mv2(P[1], da, p2d);
  x1[2] = x0[2] + h * (p1a[0] + p2d[0]);
  x1[3] = x0[3] + h * (p1a[1] + p2d[1]);
  if (!isfinite(x1[0]) || !isfinite(x1[1]) || !isfinite(x1[2]) || !isfinite(x1[3])) {
    return GSL_FAILURE;
  }
  double d[2] = {da[0] - h * r[0], da[1] - h * r[1]}, Eq[2], Ev[2];
  if (s->sp_have_r) {
    /* a'' = 2 d / (h (h + hl)) */
    double hl = s->sp_hlast, c = 2.0 / (h * (h + hl)), Fq[4], Fv[4];
    for (int i = 0; i < 4; ++i) {
      Fq[i] = h3 * (0.5 * hl * P[2][i] + h * P[3][i]) * c;
      Fv[i] = h3 * (P[2][i] - 0.5 * P[1][i]) * c;
    }
    mv2(Fq, d, Eq);
    mv2(Fv, d, Ev);
  } else {
    mv2(P[2], d, Eq);
    Eq[0] *= h2;
    Eq[1] *= h2;
    Ev[0] = Ev[1] = 0.0;
  }
  *eq = fmax(fabs(Eq[0]) / (s->atol_pos + s->rtol * fabs(x1[0])),
             fabs(Eq[1]) / (s->atol_pos + s->rtol * fabs(x1[1])));
  *ev = fmax(fabs(Ev[0]) / (s->atol_vel + s->rtol * fabs(x1[2])),
             fabs(Ev[1]) / (s->atol_vel + s->rtol * fabs(x1[3])));
  return GSL_SUCCESS;
}

/* Accept the trial step x0 -> x1 over h: the rate of the pose part, and the
 * acceleration and Jacobian at the new state (three calls, at the pose just
 * solved).  On a provider failure the state is left at x0 (the caller
 * retries with a smaller step). */
static int split_accept(wr_hunting_sim *s, double t1, double h, const double *x1,
                        const double ae[2]) {
  double a[2], J[4];
  int gs = split_eval(s, t1, x1, a, J);
  if (gs != GSL_SUCCESS) {
    return gs;
  }
  s->sp_r[0] = (ae[0] - s->sp_a[0]) / h;
  s->sp_r[1] = (ae[1] - s->sp_a[1]) / h;
  s->sp_have_r = 1;
  s->sp_hlast = h;
  memcpy(s->sp_a, a, sizeof a);
  memcpy(s->sp_J, J, sizeof J);
  return GSL_SUCCESS;
}

/* The split steppers' data at the current state, once after _init. */
static int split_start(wr_hunting_sim *s) {
  if (s->sp_ready) {
    return GSL_SUCCESS;
  }
  int gs = split_eval(s, s->t, s->x, s->sp_a, s->sp_J);
  if (gs == GSL_SUCCESS) {
    s->sp_ready = 1;
    s->sp_have_r = 0;
  }
  return gs;
}

/* A fixed split step (no error control), x updated on success. */
static int split_fixed(wr_hunting_sim *s, double t, double h, double *x) {
  double x1[4], ae[2], eq, ev;
  int gs = split_start(s);
  if (gs == GSL_SUCCESS) {
    gs = split_trial(s, t, h, x, x1, ae, &eq, &ev);
  }
  if (gs == GSL_SUCCESS) {
    gs = split_accept(s, t + h, h, x1, ae);
  }
  if (gs == GSL_SUCCESS) {
    memcpy(x, x1, sizeof x1);
  }
  return gs;
}

static int fixed_step(wr_hunting_sim *s, double t, double h, double *x, int depth) {
  int gs = s->stepper == WR_HUNTING_SPLIT_FIXED ? split_fixed(s, t, h, x) : rk4_step(s, t, h, x);
  if (gs == GSL_SUCCESS) {
    s->retry_run = 0;
    s->derail = 0;
    return gs;
  }
  if (gs == GSL_EBADFUNC) {
    return gs;
  }
  if (depth >= WR_HUNTING_MAX_RETRIES) {
    if (give_up_derail(s)) {
      return GSL_EBADFUNC;
    }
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
 * hunting period (0.15 .. 0.5 s here). */
#define SPLIT_H_MAX 10e-3
/* Smallest step before giving up [s]. */
#define SPLIT_H_MIN 1e-9
/* Safety factor of the step-size choice. */
#define SPLIT_SAFETY 0.9

/* One accepted step of the adaptive split stepper, towards tout.  Error
 * control on the local errors of split_trial, scaled as GSL's standard
 * control (atol + rtol |x|, positions and velocities apart): accepted when
 * the larger is <= 1; the next step is h SPLIT_SAFETY err^(-1/3), within
 * [h / 5, 5 h] and SPLIT_H_MAX.  The estimate looks forward: the new pose's
 * acceleration against the extrapolation, so a kink or a jump of the force
 * within the step (a contact point jump, the flange) rejects it.  A rejected
 * step costs one provider call (its pose); an accepted one four.  A
 * recoverable provider failure halves the step. */
static int split_apply(wr_hunting_sim *s, double tout) {
  int gs = split_start(s);
  if (gs != GSL_SUCCESS) {
    return gs;
  }
  for (;;) {
    /* to tout in one step if it is within reach, in two equal ones if within
     * two: no sliver of a step before an output time */
    double rest = tout - s->t, h = s->h;
    int last = 0;
    if (rest <= h * (1.0 + 1e-9)) {
      h = rest;
      last = 1;
    } else if (rest < 2.0 * h) {
      h = 0.5 * rest;
    }
    double x1[4], ae[2], eq = 0.0, ev = 0.0;
    gs = split_trial(s, s->t, h, s->x, x1, ae, &eq, &ev);
    double err = fmax(eq, ev);
    if (gs == GSL_SUCCESS && err <= 1.0) {
      gs = split_accept(s, last ? tout : s->t + h, h, x1, ae);
    }
    if (gs == GSL_EBADFUNC) {
      return gs;
    }
    if (gs != GSL_SUCCESS || !(err <= 1.0)) {
      s->nfailed++;
      s->h = gs != GSL_SUCCESS || !isfinite(err)
                 ? 0.5 * h
                 : h * fmax(0.2, SPLIT_SAFETY * pow(err, -1.0 / 3.0));
      if (s->h < SPLIT_H_MIN) {
        return GSL_FAILURE;
      }
      continue;
    }
    s->t = last ? tout : s->t + h;
    memcpy(s->x, x1, sizeof x1);
    /* a step cut short by tout leaves the step size as it was */
    if (!last || h > s->h) {
      double grow = err > 0.0 ? fmin(5.0, SPLIT_SAFETY * pow(err, -1.0 / 3.0)) : 5.0;
      s->h = fmin(SPLIT_H_MAX, h * grow);
    }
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
      st = give_up_derail(s) ? WR_EDERAIL
                             : wr_error_set(&s->err, WR_ENOCONV, NULL, 0,
                                            "integration failed at t = %.9g s (%s): step size "
                                            "underflow",
                                            s->t, gsl_strerror(gs));
      break;
    }
    s->retry_run = 0;
    s->derail = 0;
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
  if (rc == WR_EDERAIL) {
    return wr_error_set(&s->err, WR_EDERAIL, NULL, 0,
                        "derailment: a wheel climbed its flange at t = %.9g s, y = %.6g mm, "
                        "psi = %.6g mrad (beyond the provider's limit)",
                        t, x[0] * 1e3, x[1] * 1e3);
  }
  if (rc != 0) {
    wr_status st = rc < 0 && rc >= WR_EDERAIL ? (wr_status)rc : WR_ENOCONV;
    return wr_error_set(&s->err, st, NULL, 0,
                        "contact provider failed (code %d) at t = %.9g s, y = %.6g m, psi = %.6g "
                        "rad (forces at an accepted state)",
                        rc, t, x[0], x[1]);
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
