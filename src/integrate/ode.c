/* ode.c -- the integrator driver (wheelrail/integrate.h): options, the
 * callback contract, GSL odeiv2 steppers, a written-out fixed-step RK4, and
 * the step loop with its events.
 *
 * GSL steppers: a gsl_odeiv2_driver holds the stepper, GSL's scaled error
 * control (eps_abs = atol[0], scale_abs[i] = atol[i] / atol[0], eps_rel =
 * rtol, a_y = 1, a_dydt = 0) and the evolve object; we call
 * gsl_odeiv2_evolve_apply ourselves to see every accepted step (events) and
 * to count.  Implicit steppers get a forward-difference Jacobian
 * (wr_ode_jacobian; df/dt by a forward difference too unless autonomous).
 * The fixed-step RK4 is written out (4 calls per step): GSL's rk4 stepper
 * estimates its error by step doubling, which triples the cost.
 *
 * Callback contract: a recoverable (> 0) return becomes GSL_FAILURE, on
 * which gsl_odeiv2_evolve_apply restores the state and halves the step (the
 * fixed steppers halve themselves); max_retries such failures in a row give
 * up with WR_ENOCONV.  A fatal (< 0) return becomes GSL_EBADFUNC, which GSL
 * passes straight up: _advance returns WR_EINTR.  A cancel request
 * (wr_ode_set_cancel) is asked before each step: WR_EINTR too.
 *
 * GSL's error handler is the application's (integrate.h); every GSL return
 * code is checked. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_machine.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "integrate/ode_internal.h"

/* Defaults (integrate.h). */
#define ODE_RTOL_DEFAULT 1e-6
#define ODE_ATOL_DEFAULT 1e-9
#define ODE_H0_DEFAULT 1e-3
/* Largest relative tolerance accepted. */
#define ODE_RTOL_MAX 0.1
/* A fixed step stretches to tout when the rest would be below this fraction
 * of a step (no sliver of a last step). */
#define ODE_FIXED_SLIVER 1e-9
/* Scratch of the driver: 5 n (RK4), n (split x1), 3 n (Jacobian), 3 n (events). */
#define ODE_WORK_N 12

int wr_ode_call(double t, const double *x, double *dxdt, void *p) {
  wr_ode *o = p;
  o->nrhs++;
  int rc = o->f(t, x, dxdt, o->ud);
  if (rc > 0) {
    o->retry_code = rc;
    o->nretries++;
    if (++o->retry_run > o->max_retries) {
      o->fatal = wr_error_set(&o->err, WR_ENOCONV, NULL, 0,
                              "right-hand side failed %d times in a row (code %d) at t = %.9g",
                              o->retry_run, rc, t);
      return GSL_EBADFUNC;
    }
    return GSL_FAILURE;
  }
  if (rc < 0) {
    o->fatal = wr_error_set(&o->err, WR_EINTR, NULL, 0,
                            "right-hand side stopped the integration (code %d) at t = %.9g", rc, t);
    return GSL_EBADFUNC;
  }
  return GSL_SUCCESS;
}

int wr_ode_jacobian(wr_ode_fn f, void *user_data, double t, const double *x, size_t n,
                    const double *scale, double *f0, double *J, double *work) {
  double *xp = work, *f1 = work + n;
  int rc = f(t, x, f0, user_data);
  if (rc != 0) {
    return rc;
  }
  for (size_t j = 0; j < n; ++j) {
    memcpy(xp, x, n * sizeof *xp);
    double dx = GSL_SQRT_DBL_EPSILON * fmax(fabs(x[j]), scale != NULL ? scale[j] : 1.0);
    xp[j] += dx;
    rc = f(t, xp, f1, user_data);
    if (rc != 0) {
      return rc;
    }
    for (size_t i = 0; i < n; ++i) {
      J[i * n + j] = (f1[i] - f0[i]) / dx;
    }
  }
  return 0;
}

/* GSL's Jacobian callback for the implicit steppers. */
static int ode_jac(double t, const double x[], double *dfdy, double dfdt[], void *p) {
  wr_ode *o = p;
  size_t n = o->n;
  double *f0 = o->work + 6 * n, *w = o->work + 7 * n;
  int gs = wr_ode_jacobian(wr_ode_call, o, t, x, n, o->jscale, f0, dfdy, w);
  if (gs != GSL_SUCCESS) {
    return gs;
  }
  if (o->autonomous) {
    for (size_t i = 0; i < n; ++i) {
      dfdt[i] = 0.0;
    }
    return GSL_SUCCESS;
  }
  double dt = GSL_SQRT_DBL_EPSILON * fmax(fabs(t), 1.0);
  gs = wr_ode_call(t + dt, x, dfdt, o);
  if (gs != GSL_SUCCESS) {
    return gs;
  }
  for (size_t i = 0; i < n; ++i) {
    dfdt[i] = (dfdt[i] - f0[i]) / dt;
  }
  return GSL_SUCCESS;
}

static const gsl_odeiv2_step_type *step_type(wr_ode_stepper s) {
  switch (s) {
    case WR_ODE_RKF45:
      return gsl_odeiv2_step_rkf45;
    case WR_ODE_RKCK:
      return gsl_odeiv2_step_rkck;
    case WR_ODE_RK8PD:
      return gsl_odeiv2_step_rk8pd;
    case WR_ODE_RK4:
    case WR_ODE_RK4_FIXED:
      return gsl_odeiv2_step_rk4;
    case WR_ODE_RK4IMP:
      return gsl_odeiv2_step_rk4imp;
    case WR_ODE_MSBDF:
      return gsl_odeiv2_step_msbdf;
    case WR_ODE_SPLIT:
    case WR_ODE_SPLIT_FIXED:
      return gsl_odeiv2_step_rk4; /* not used: the step is written out (split.c) */
  }
  return NULL;
}

static wr_status rebuild(wr_ode *o) {
  if (o->drv != NULL) {
    gsl_odeiv2_driver_free(o->drv);
    o->drv = NULL;
  }
  for (size_t i = 0; i < o->n; ++i) {
    o->scale_abs[i] = o->atol[i] / o->atol[0];
  }
  o->drv = gsl_odeiv2_driver_alloc_scaled_new(&o->sys, step_type(o->stepper), o->h0, o->atol[0],
                                              o->rtol, 1.0, 0.0, o->scale_abs);
  return o->drv != NULL ? WR_OK : WR_ENOMEM;
}

wr_status wr_ode_alloc(size_t n, wr_ode_fn f, void *user_data, wr_ode **out) {
  if (out == NULL) {
    return WR_EINVAL;
  }
  *out = NULL;
  if (f == NULL || n == 0) {
    return WR_EINVAL;
  }
  wr_ode *o = calloc(1, sizeof *o);
  if (o == NULL) {
    return WR_ENOMEM;
  }
  o->n = n;
  o->f = f;
  o->ud = user_data;
  o->stepper = WR_ODE_RKF45;
  o->rtol = ODE_RTOL_DEFAULT;
  o->h0 = ODE_H0_DEFAULT;
  o->hmax = INFINITY;
  o->max_retries = WR_ODE_MAX_RETRIES;
  o->atol = malloc(n * sizeof *o->atol);
  o->scale_abs = malloc(n * sizeof *o->scale_abs);
  o->jscale = malloc(n * sizeof *o->jscale);
  o->x = malloc(n * sizeof *o->x);
  o->x0 = malloc(n * sizeof *o->x0);
  o->work = malloc(ODE_WORK_N * n * sizeof *o->work);
  if (o->atol == NULL || o->scale_abs == NULL || o->jscale == NULL || o->x == NULL ||
      o->x0 == NULL || o->work == NULL) {
    wr_ode_free(o);
    return WR_ENOMEM;
  }
  for (size_t i = 0; i < n; ++i) {
    o->atol[i] = ODE_ATOL_DEFAULT;
    o->jscale[i] = 1.0;
    o->x[i] = 0.0;
  }
  o->sys.function = wr_ode_call;
  o->sys.jacobian = ode_jac;
  o->sys.dimension = n;
  o->sys.params = o;
  if (rebuild(o) != WR_OK) {
    wr_ode_free(o);
    return WR_ENOMEM;
  }
  wr_error_clear(&o->err);
  *out = o;
  return WR_OK;
}

static void split_free(ode_split *sp) {
  free(sp->dw);
  free(sp->a);
  free(sp->J);
  free(sp->r);
  free(sp->P);
  free(sp->mat);
  free(sp->vec);
  free(sp->x1);
  free(sp->f0);
  free(sp->f1);
  memset(sp, 0, sizeof *sp);
}

void wr_ode_free(wr_ode *o) {
  if (o == NULL) {
    return;
  }
  if (o->drv != NULL) {
    gsl_odeiv2_driver_free(o->drv);
  }
  for (size_t i = 0; i < o->nev; ++i) {
    free(o->ev[i].t);
    free(o->ev[i].val);
  }
  free(o->ev);
  split_free(&o->sp);
  free(o->atol);
  free(o->scale_abs);
  free(o->jscale);
  free(o->x);
  free(o->x0);
  free(o->work);
  free(o);
}

wr_status wr_ode_set_stepper(wr_ode *o, wr_ode_stepper st) {
  if (o == NULL || step_type(st) == NULL) {
    return WR_EINVAL;
  }
  o->stepper = st;
  o->ready = 0;
  return rebuild(o);
}

wr_status wr_ode_set_tolerances(wr_ode *o, double rtol, const double *atol) {
  if (o == NULL || atol == NULL) {
    return WR_EINVAL;
  }
  if (!(rtol > 0.0 && rtol <= ODE_RTOL_MAX)) {
    return WR_EDOM;
  }
  for (size_t i = 0; i < o->n; ++i) {
    if (!(atol[i] > 0.0) || !isfinite(atol[i])) {
      return WR_EDOM;
    }
  }
  o->rtol = rtol;
  memcpy(o->atol, atol, o->n * sizeof *atol);
  o->ready = 0;
  return rebuild(o);
}

wr_status wr_ode_set_step(wr_ode *o, double h) {
  if (o == NULL) {
    return WR_EINVAL;
  }
  if (!(h > 0.0) || !isfinite(h)) {
    return WR_EDOM;
  }
  o->h0 = h;
  o->ready = 0;
  return WR_OK;
}

wr_status wr_ode_set_max_step(wr_ode *o, double hmax) {
  if (o == NULL) {
    return WR_EINVAL;
  }
  if (!(hmax > 0.0)) {
    return WR_EDOM;
  }
  o->hmax = hmax;
  return WR_OK;
}

wr_status wr_ode_set_cancel(wr_ode *o, wr_ode_cancel_fn fn, void *user_data) {
  if (o == NULL) {
    return WR_EINVAL;
  }
  o->cancel = fn;
  o->cancel_ud = user_data;
  return WR_OK;
}

wr_status wr_ode_set_max_retries(wr_ode *o, int n) {
  if (o == NULL) {
    return WR_EINVAL;
  }
  if (n < 0) {
    return WR_EDOM;
  }
  o->max_retries = n;
  return WR_OK;
}

wr_status wr_ode_set_autonomous(wr_ode *o, int autonomous) {
  if (o == NULL) {
    return WR_EINVAL;
  }
  o->autonomous = autonomous != 0;
  return WR_OK;
}

wr_status wr_ode_set_jacobian_scale(wr_ode *o, const double *scale) {
  if (o == NULL || scale == NULL) {
    return WR_EINVAL;
  }
  for (size_t i = 0; i < o->n; ++i) {
    if (!(scale[i] > 0.0) || !isfinite(scale[i])) {
      return WR_EDOM;
    }
  }
  memcpy(o->jscale, scale, o->n * sizeof *scale);
  return WR_OK;
}

wr_status wr_ode_set_split(wr_ode *o, size_t nq, const double *dw) {
  if (o == NULL || dw == NULL) {
    return WR_EINVAL;
  }
  if (nq < 1 || 2 * nq > o->n) {
    return WR_EDOM;
  }
  size_t nw = o->n - nq;
  for (size_t i = 0; i < nw; ++i) {
    if (!(dw[i] > 0.0) || !isfinite(dw[i])) {
      return WR_EDOM;
    }
  }
  ode_split *sp = &o->sp;
  if (sp->nq != nq) {
    split_free(sp);
    sp->dw = malloc(nw * sizeof *sp->dw);
    sp->a = malloc(nw * sizeof *sp->a);
    sp->r = malloc(nw * sizeof *sp->r);
    sp->J = malloc(nw * nw * sizeof *sp->J);
    sp->P = malloc(4 * nw * nw * sizeof *sp->P);
    sp->mat = malloc(9 * nw * nw * sizeof *sp->mat);
    sp->vec = malloc(11 * nw * sizeof *sp->vec);
    sp->x1 = malloc(o->n * sizeof *sp->x1);
    sp->f0 = malloc(o->n * sizeof *sp->f0);
    sp->f1 = malloc(o->n * sizeof *sp->f1);
    if (sp->dw == NULL || sp->a == NULL || sp->r == NULL || sp->J == NULL || sp->P == NULL ||
        sp->mat == NULL || sp->vec == NULL || sp->x1 == NULL || sp->f0 == NULL || sp->f1 == NULL) {
      split_free(sp);
      return WR_ENOMEM;
    }
    sp->nq = nq;
    sp->nw = nw;
  }
  memcpy(sp->dw, dw, nw * sizeof *dw);
  wr_ode_split_reset(o);
  return WR_OK;
}

wr_status wr_ode_init(wr_ode *o, double t0, const double *x0) {
  if (o == NULL || x0 == NULL) {
    return WR_EINVAL;
  }
  o->ready = 0;
  if (!isfinite(t0)) {
    return WR_EDOM;
  }
  for (size_t i = 0; i < o->n; ++i) {
    if (!isfinite(x0[i])) {
      return WR_EDOM;
    }
  }
  if ((o->stepper == WR_ODE_SPLIT || o->stepper == WR_ODE_SPLIT_FIXED) && o->sp.nq == 0) {
    return WR_EINVAL; /* the split structure was not given */
  }
  o->t = t0;
  o->h = o->h0;
  memcpy(o->x, x0, o->n * sizeof *x0);
  wr_ode_split_reset(o);
  o->nrhs = o->nsteps = o->nfailed = o->nretries = 0;
  o->retry_run = o->retry_code = 0;
  o->fatal = WR_OK;
  wr_error_clear(&o->err);
  for (size_t i = 0; i < o->nev; ++i) {
    ode_event *e = &o->ev[i];
    e->n = 0;
    e->lost = 0;
    e->g0 = e->peak ? 0.0 : e->g(t0, x0, e->ud);
  }
  if (gsl_odeiv2_driver_reset_hstart(o->drv, o->h0) != GSL_SUCCESS) {
    return wr_error_set(&o->err, WR_EDOM, NULL, 0, "GSL refused the initial step %g", o->h0);
  }
  o->ready = 1;
  return WR_OK;
}

/* One classical RK4 step of size h from (t, x). */
static int rk4_step(wr_ode *o, double t, double h, double *x) {
  size_t n = o->n;
  double *k1 = o->work, *k2 = k1 + n, *k3 = k2 + n, *k4 = k3 + n, *xt = k4 + n;
  int gs = wr_ode_call(t, x, k1, o);
  for (size_t i = 0; gs == GSL_SUCCESS && i < n; ++i) {
    xt[i] = x[i] + 0.5 * h * k1[i];
  }
  if (gs == GSL_SUCCESS) {
    gs = wr_ode_call(t + 0.5 * h, xt, k2, o);
  }
  for (size_t i = 0; gs == GSL_SUCCESS && i < n; ++i) {
    xt[i] = x[i] + 0.5 * h * k2[i];
  }
  if (gs == GSL_SUCCESS) {
    gs = wr_ode_call(t + 0.5 * h, xt, k3, o);
  }
  for (size_t i = 0; gs == GSL_SUCCESS && i < n; ++i) {
    xt[i] = x[i] + h * k3[i];
  }
  if (gs == GSL_SUCCESS) {
    gs = wr_ode_call(t + h, xt, k4, o);
  }
  if (gs != GSL_SUCCESS) {
    return gs;
  }
  for (size_t i = 0; i < n; ++i) {
    x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
  return GSL_SUCCESS;
}

/* A fixed step (RK4 or split), halved recursively on recoverable failures. */
static int fixed_step(wr_ode *o, double t, double h, double *x, int depth) {
  int gs = o->stepper == WR_ODE_SPLIT_FIXED ? wr_ode_split_fixed(o, t, h, x) : rk4_step(o, t, h, x);
  if (gs == GSL_SUCCESS) {
    o->retry_run = 0;
    o->retry_code = 0;
    return gs;
  }
  if (gs == GSL_EBADFUNC) {
    return gs;
  }
  if (depth >= o->max_retries) {
    o->fatal = wr_error_set(&o->err, WR_ENOCONV, NULL, 0,
                            "right-hand side failed at t = %.9g down to step %.3g", t, h);
    return GSL_EBADFUNC;
  }
  o->nfailed++;
  gs = fixed_step(o, t, 0.5 * h, x, depth + 1);
  if (gs != GSL_SUCCESS) {
    return gs;
  }
  return fixed_step(o, t + 0.5 * h, 0.5 * h, x, depth + 1);
}

/* One accepted step towards tout with the chosen stepper. */
static int one_step(wr_ode *o, double tout) {
  if (o->stepper == WR_ODE_SPLIT) {
    return wr_ode_split_apply(o, tout);
  }
  if (o->stepper == WR_ODE_RK4_FIXED || o->stepper == WR_ODE_SPLIT_FIXED) {
    double t0 = o->t, h = fmin(o->h0, tout - o->t);
    if (tout - (o->t + h) < ODE_FIXED_SLIVER * o->h0) {
      h = tout - o->t;
    }
    int gs = fixed_step(o, o->t, h, o->x, 0);
    if (gs == GSL_SUCCESS) {
      o->t = (h == tout - t0) ? tout : o->t + h;
    }
    return gs;
  }
  unsigned long nf = o->drv->e->failed_steps;
  int gs =
      gsl_odeiv2_evolve_apply(o->drv->e, o->drv->c, o->drv->s, &o->sys, &o->t, tout, &o->h, o->x);
  o->nfailed += (long)(o->drv->e->failed_steps - nf);
  return gs;
}

wr_status wr_ode_advance(wr_ode *o, double tout, double *x) {
  if (o == NULL || !o->ready) {
    return WR_EINVAL;
  }
  if (!isfinite(tout) || tout < o->t) {
    return WR_EDOM;
  }
  wr_status st = WR_OK;
  while (o->t < tout) {
    if (o->cancel != NULL && o->cancel(o->cancel_ud)) {
      st = wr_error_set(&o->err, WR_EINTR, NULL, 0, "interrupted at t = %.9g", o->t);
      break;
    }
    double t0 = o->t;
    memcpy(o->x0, o->x, o->n * sizeof *o->x);
    int gs = one_step(o, tout);
    if (gs == GSL_EBADFUNC) {
      st = o->fatal != WR_OK ? o->fatal : WR_EINTR;
      break;
    }
    if (gs != GSL_SUCCESS) {
      st = wr_error_set(&o->err, WR_ENOCONV, NULL, 0,
                        "integration failed at t = %.9g (%s): step size underflow", o->t,
                        gsl_strerror(gs));
      break;
    }
    o->retry_run = 0;
    o->retry_code = 0;
    o->nsteps++;
    wr_ode_step_events(o, t0, o->x0);
  }
  if (st != WR_OK) {
    o->ready = 0; /* the state is that of the last accepted step; _init to go on */
  }
  if (x != NULL) {
    memcpy(x, o->x, o->n * sizeof *x);
  }
  return st;
}

double wr_ode_time(const wr_ode *o) {
  return o != NULL ? o->t : NAN;
}
const double *wr_ode_state(const wr_ode *o) {
  return o != NULL ? o->x : NULL;
}
int wr_ode_last_retry(const wr_ode *o) {
  return o != NULL ? o->retry_code : 0;
}

wr_status wr_ode_get_stats(const wr_ode *o, wr_ode_stats *st) {
  if (o == NULL || st == NULL) {
    return WR_EINVAL;
  }
  st->nrhs = o->nrhs;
  st->nsteps = o->nsteps;
  st->nfailed = o->nfailed;
  st->nretries = o->nretries;
  return WR_OK;
}

const wr_error *wr_ode_last_error(const wr_ode *o) {
  static const wr_error none = {WR_EINVAL, "", 0, "no integrator"};
  return o != NULL ? &o->err : &none;
}
