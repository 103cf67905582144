/* wheelrail/integrate.h -- integrator driver over any state dimension, with
 * events: GSL odeiv2 steppers, a fixed-step RK4 and a split stepper for
 * right-hand sides whose costly part depends only on the positions.
 *
 * The system is dx/dt = f(t, x), x of dimension n, given by a callback with
 * the SUNDIALS contract and its own return codes (wr_ode_rc):
 *   WR_ODE_OK (0)     dxdt is set;
 *   > 0 (recoverable) no result at this trial state (a contact search that
 *                     did not converge, a state beyond a limit): the step is
 *                     retried smaller, at most max_retries (default
 *                     WR_ODE_MAX_RETRIES) failures in a row; the last such
 *                     code since the last accepted step is kept
 *                     (wr_ode_last_retry), so a caller can tell why the
 *                     integration gave up;
 *   < 0 (fatal)       the integration stops; _advance returns WR_EINTR and the
 *                     callback keeps its own reason.
 * The callback may be called at trial states that are later rejected, in any
 * order of time.
 *
 * Split stepper (WR_ODE_SPLIT, WR_ODE_SPLIT_FIXED): for x = (q, w), q the nq
 * positions and w = (v, ...) whose first nq entries are the positions' rates
 * (dq/dt = v; the rest may be internal states), dw/dt = a(q, w).  The costly
 * part of a is taken to vary slowly (it depends on q: the contact forces of
 * a pose), the dependence on w to be fast and linear (creep damping).  One
 * new pose per step: the pose part of a is linear in time over the step, the
 * response of w to it through a(q, w) = a(q, w0) + J (w - w0) is exact (phi
 * functions of h J; J by forward differences with the steps of
 * wr_ode_set_split at the pose already solved), the end pose comes from a
 * predictor with the last step's rate of the pose part.  Second order, no
 * stability limit from the fast linear part.  Calls: 1 + (n - nq) at the
 * start, then 1 per trial step and 1 + (n - nq) at an accepted one.
 * (Exponential integrators: Hochbruck & Ostermann, Acta Numerica 19 (2010)
 * 209-286, sec. 2.)
 *
 * Events: maxima of a state component whose rate is another component
 * (wr_ode_add_peak: located on the cubic Hermite interpolant within the
 * step, e.g. the peaks of y(t)), and zero crossings of user functions g(t, x)
 * (wr_ode_add_event: located by the Illinois method on g of the cubic
 * Hermite interpolant of the state, whose end rates cost two right-hand
 * sides per crossing found).  Both are recorded in buffers allocated when the
 * event is added; an overflow is flagged, not an error.
 *
 * GSL's error handler: the library does not change it.  An application calls
 * gsl_set_error_handler_off() once at start (the CLI does), otherwise GSL
 * aborts on errors that this driver would report as a status.
 *
 * Lifecycle: _alloc, options (_set_*; the ones that allocate say so), event
 * set-up, then _init and _advance as often as needed (they do not allocate),
 * _free.  One handle per thread. */
#ifndef WHEELRAIL_INTEGRATE_H
#define WHEELRAIL_INTEGRATE_H

#include <stddef.h>

#include "wheelrail/status.h"

/* Return codes of a right-hand side (any > 0 is recoverable, < 0 fatal). */
typedef enum wr_ode_rc {
  WR_ODE_OK = 0,
  WR_ODE_RETRY = 1, /* recoverable: try a smaller step */
  WR_ODE_FATAL = -1 /* stop the integration */
} wr_ode_rc;

/* The right-hand side: dxdt[0..n-1] = f(t, x); returns a wr_ode_rc. */
typedef int (*wr_ode_fn)(double t, const double *x, double *dxdt, void *user_data);

/* An event function g(t, x) (its zero crossings are the events). */
typedef double (*wr_ode_event_fn)(double t, const double *x, void *user_data);

typedef enum wr_ode_stepper {
  WR_ODE_RKF45 = 0,  /* adaptive Runge-Kutta-Fehlberg 4(5) */
  WR_ODE_RKCK,       /* adaptive Cash-Karp 4(5) */
  WR_ODE_RK8PD,      /* adaptive Prince-Dormand 8(9) */
  WR_ODE_RK4,        /* classical RK4, adaptive by step doubling */
  WR_ODE_RK4_FIXED,  /* classical RK4 at the fixed step of _set_step */
  WR_ODE_RK4IMP,     /* implicit Gauss 4th order (finite-difference Jacobian) */
  WR_ODE_MSBDF,      /* variable-order BDF (finite-difference Jacobian) */
  WR_ODE_SPLIT,      /* adaptive split stepper (see above; needs _set_split) */
  WR_ODE_SPLIT_FIXED /* the split stepper at the fixed step of _set_step */
} wr_ode_stepper;

/* Recoverable failures in a row before giving up (default). */
#define WR_ODE_MAX_RETRIES 30

typedef struct wr_ode wr_ode;

/* A driver for dimension n (>= 1) and right-hand side f with user_data.
 * Defaults: rkf45, rtol 1e-6, atol 1e-9 on every component, initial step
 * 1e-3, non-autonomous (the implicit steppers' df/dt by a forward
 * difference), Jacobian scales 1, no largest step.  WR_EINVAL (f or out
 * NULL, n 0), WR_ENOMEM. */
wr_status wr_ode_alloc(size_t n, wr_ode_fn f, void *user_data, wr_ode **out);
void wr_ode_free(wr_ode *o); /* NULL is a no-op */

/* Options; each takes effect at the next _init.  WR_EINVAL (o NULL, unknown
 * stepper), WR_EDOM (out of range).  _set_stepper and _set_tolerances
 * rebuild GSL's driver (allocate). */
wr_status wr_ode_set_stepper(wr_ode *o, wr_ode_stepper st);
/* rtol in (0, 0.1]; atol[0..n-1] > 0, finite (copied).  The GSL steppers use
 * GSL's scaled control with eps_abs = atol[0] and scale atol[i] / atol[0]. */
wr_status wr_ode_set_tolerances(wr_ode *o, double rtol, const double *atol);
/* Initial step (adaptive) or the step (fixed steppers) [time units], > 0. */
wr_status wr_ode_set_step(wr_ode *o, double h);
/* Largest step of the adaptive split stepper (> 0, may be INFINITY). */
wr_status wr_ode_set_max_step(wr_ode *o, double hmax);
/* A cancel request: asked before each step of _advance; a non-zero return
 * stops the integration there (WR_EINTR, "interrupted at t = ..." in
 * _last_error; the state is the last accepted step's, _init to go on).  It
 * must be cheap and must not allocate (e.g. it reads a flag set by a signal
 * handler).  fn NULL: none (the default).  Takes effect at once. */
typedef int (*wr_ode_cancel_fn)(void *user_data);
wr_status wr_ode_set_cancel(wr_ode *o, wr_ode_cancel_fn fn, void *user_data);
/* Recoverable failures in a row before giving up (>= 0). */
wr_status wr_ode_set_max_retries(wr_ode *o, int n);
/* 1: f does not depend on t (the implicit steppers' df/dt = 0, no call). */
wr_status wr_ode_set_autonomous(wr_ode *o, int autonomous);
/* Scales of the finite-difference Jacobian of the implicit steppers: the
 * step of component j is GSL_SQRT_DBL_EPSILON max(|x_j|, scale[j]) (scale[j]
 * > 0: a typical magnitude of x_j; copied). */
wr_status wr_ode_set_jacobian_scale(wr_ode *o, const double *scale);
/* The split steppers' structure: nq positions (1 <= nq, 2 nq <= n) and the
 * forward-difference steps dw[0 .. n-nq-1] (> 0) of the fast part's
 * Jacobian d a / d w (copied).  Allocates the stepper's workspace. */
wr_status wr_ode_set_split(wr_ode *o, size_t nq, const double *dw);

/* Record the maxima of x[i] (x[di] its rate) whose value exceeds floor, at
 * most cap (>= 1) of them (allocates); *id (may be NULL) is the event's
 * index.  A maximum is counted when x[di] goes from > 0 to <= 0 over a step
 * and located by bisection on the derivative of the cubic Hermite
 * interpolant of x[i] (from x[i], x[di] at both ends, O(h^4)). */
wr_status wr_ode_add_peak(wr_ode *o, size_t i, size_t di, double floor, size_t cap, int *id);
/* Record the zero crossings of g (with its user_data) in the direction dir
 * (+1 rising, -1 falling, 0 both), at most cap (>= 1) (allocates). */
wr_status wr_ode_add_event(wr_ode *o, wr_ode_event_fn g, void *user_data, int dir, size_t cap,
                           int *id);
/* The events of kind id recorded since _init: times, values (the peak's value;
 * for a zero crossing the direction, +1 or -1), their number, and *lost = 1
 * when the buffer overflowed (pointers may be NULL except n).  The arrays
 * belong to the driver and stay valid until the next _init. */
wr_status wr_ode_events(const wr_ode *o, int id, const double **t, const double **val, size_t *n,
                        int *lost);

/* Start at time t0 with the state x0[0..n-1] (finite).  WR_EINVAL, WR_EDOM. */
wr_status wr_ode_init(wr_ode *o, double t0, const double *x0);

/* Integrate to tout (>= the current time; steps are clipped to it); x (may
 * be NULL) receives the state.  WR_OK; WR_ENOCONV (step size underflow, or
 * max_retries recoverable failures in a row; see _last_error and
 * _last_retry); WR_EINTR (the right-hand side returned < 0, or the cancel
 * request of _set_cancel); WR_EINVAL (not
 * initialised, or after a failure: _init again).  Does not allocate. */
wr_status wr_ode_advance(wr_ode *o, double tout, double *x);

/* Current time and state (owned by the driver; NULL for o NULL). */
double wr_ode_time(const wr_ode *o);
const double *wr_ode_state(const wr_ode *o);

/* The last recoverable code returned by the right-hand side since the last
 * accepted step (0: none). */
int wr_ode_last_retry(const wr_ode *o);

typedef struct wr_ode_stats {
  long nrhs;     /* right-hand-side calls (Jacobians and event location included) */
  long nsteps;   /* accepted steps */
  long nfailed;  /* rejected steps (error control or recoverable failures) */
  long nretries; /* recoverable failures of the right-hand side */
} wr_ode_stats;
wr_status wr_ode_get_stats(const wr_ode *o, wr_ode_stats *st);

/* Message of the last failure (never NULL). */
const wr_error *wr_ode_last_error(const wr_ode *o);

/* Forward-difference Jacobian J (row-major n x n) of f at (t, x): column j
 * from a step GSL_SQRT_DBL_EPSILON max(|x_j|, scale[j]) (scale NULL: 1).
 * f0 (n) receives f(t, x); work (n + n entries) is scratch.  Returns the
 * first non-zero code of f (J then undefined) or 0. */
int wr_ode_jacobian(wr_ode_fn f, void *user_data, double t, const double *x, size_t n,
                    const double *scale, double *f0, double *J, double *work);

/* A bracket [a, b] of a sign change of a scalar function f (fa = f(a), fb =
 * f(b) of opposite signs) for the Illinois variant of regula falsi (Dowell &
 * Jarratt, BIT 11 (1971) 168-174); side 0 to start.  Used by the events and
 * by wheelrail/analysis.h. */
typedef struct wr_illinois {
  double a, fa, b, fb;
  int side; /* which end moved last: -1 a, +1 b, 0 none */
} wr_illinois;
/* The next estimate a + fa (b - a) / (fa - fb). */
double wr_illinois_point(const wr_illinois *s);
/* The end on fc's side (the sign of fa or not) moves to (c, fc); the other
 * end's value is halved when the same end moved twice in a row. */
void wr_illinois_update(wr_illinois *s, double c, double fc);

#endif
