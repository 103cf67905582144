/* integrate/ode_internal.h -- the driver's data, shared by its sources (not public). */
#ifndef WR_INTEGRATE_ODE_INTERNAL_H
#define WR_INTEGRATE_ODE_INTERNAL_H

#include <gsl/gsl_odeiv2.h>

#include "wheelrail/integrate.h"

/* One recorded event kind. */
typedef struct ode_event {
  int peak; /* 1: maximum of x[i] (rate x[di]); 0: zero of g */
  size_t i, di;
  double floor;
  wr_ode_event_fn g;
  void *ud;
  int dir;
  double g0; /* g at the start of the current step */
  double *t, *val;
  size_t n, cap;
  int lost;
} ode_event;

/* The split steppers' workspace (nw = n - nq). */
typedef struct ode_split {
  size_t nq, nw;
  double *dw;           /* forward-difference steps of w */
  int ready, have_r;    /* a, J valid at the current state; r valid */
  double hlast;         /* the last accepted step */
  double *a, *J, *r;    /* a(q, w), d a / d w, rate of the pose part */
  double *P;            /* phi_1 .. phi_4 of h J, 4 nw^2 */
  double *mat;          /* matrix scratch, 9 nw^2 (phi, hJ, error matrices, new J) */
  double *vec;          /* vector scratch, 11 nw */
  double *x1, *f0, *f1; /* state scratch, n each */
} ode_split;

struct wr_ode {
  size_t n;
  wr_ode_fn f;
  void *ud;
  wr_ode_stepper stepper;
  double rtol, h0, hmax;
  double *atol, *scale_abs, *jscale;
  int autonomous, max_retries;
  wr_ode_cancel_fn cancel; /* asked before each step (NULL: none) */
  void *cancel_ud;
  gsl_odeiv2_system sys;
  gsl_odeiv2_driver *drv;
  /* integration state */
  int ready;
  double t, h;
  double *x, *x0, *work; /* state, state at the step's start, scratch (3 n) */
  ode_split sp;
  ode_event *ev;
  size_t nev;
  /* counters and failure */
  long nrhs, nsteps, nfailed, nretries;
  int retry_run, retry_code;
  wr_status fatal; /* status to return after GSL_EBADFUNC */
  wr_error err;
};

/* The user's right-hand side under the callback contract, as a GSL system
 * function: GSL_SUCCESS, GSL_FAILURE (recoverable: smaller step) or
 * GSL_EBADFUNC (give up: o->fatal and o->err set). */
int wr_ode_call(double t, const double *x, double *dxdt, void *o);

/* One adaptive split step towards tout (accepted; o->t, o->x updated), or a
 * GSL code. */
int wr_ode_split_apply(wr_ode *o, double tout);
/* One fixed split step of size h from (t, x), x updated on success. */
int wr_ode_split_fixed(wr_ode *o, double t, double h, double *x);
/* Events of the step just accepted, from (t0, x0) to the current state (events.c). */
void wr_ode_step_events(wr_ode *o, double t0, const double *x0);

/* Forget the split stepper's data (at _init). */
void wr_ode_split_reset(wr_ode *o);

#endif
