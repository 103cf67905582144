/* events.c -- events of the integrator driver (wheelrail/integrate.h): maxima
 * of a state component and zero crossings of user functions, located within
 * each accepted step.
 *
 * Peaks: over a step [t0, t1], when the rate x[di] goes from > 0 to <= 0, the
 * maximum of the cubic Hermite interpolant of x[i] (from x[i] and x[di] at
 * both ends, O(h^4)) is located by bisection on its derivative, a quadratic
 * in the step fraction.
 *
 * Zero crossings: g is evaluated at every accepted step's end; on a change of
 * sign in the requested direction the state is interpolated by the cubic
 * Hermite polynomial of both ends (their rates from two calls of the
 * right-hand side; linear interpolation if a call fails) and the crossing of
 * g along it is located by the Illinois variant of regula falsi (Dowell &
 * Jarratt, BIT 11 (1971) 168-174) to EVENT_THETA_TOL of the step. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "integrate/ode_internal.h"

/* Bisection steps of a peak's location (2^-60 of the step: below rounding). */
#define PEAK_BISECT_ITERS 60
/* Location of a zero crossing: the fraction of the step, and iterations. */
#define EVENT_THETA_TOL 1e-12
#define EVENT_MAX_ITERS 100

static wr_status event_new(wr_ode *o, size_t cap, int *id, ode_event **out) {
  if (cap < 1) {
    return WR_EDOM;
  }
  ode_event *ev = realloc(o->ev, (o->nev + 1) * sizeof *ev);
  if (ev == NULL) {
    return WR_ENOMEM;
  }
  o->ev = ev;
  ode_event *e = &ev[o->nev];
  memset(e, 0, sizeof *e);
  e->t = malloc(cap * sizeof *e->t);
  e->val = malloc(cap * sizeof *e->val);
  if (e->t == NULL || e->val == NULL) {
    free(e->t);
    free(e->val);
    return WR_ENOMEM;
  }
  e->cap = cap;
  if (id != NULL) {
    *id = (int)o->nev;
  }
  o->nev++;
  o->ready = 0;
  *out = e;
  return WR_OK;
}

wr_status wr_ode_add_peak(wr_ode *o, size_t i, size_t di, double floor, size_t cap, int *id) {
  if (o == NULL) {
    return WR_EINVAL;
  }
  if (i >= o->n || di >= o->n || i == di || isnan(floor)) {
    return WR_EDOM;
  }
  ode_event *e;
  wr_status st = event_new(o, cap, id, &e);
  if (st == WR_OK) {
    e->peak = 1;
    e->i = i;
    e->di = di;
    e->floor = floor;
  }
  return st;
}

wr_status wr_ode_add_event(wr_ode *o, wr_ode_event_fn g, void *user_data, int dir, size_t cap,
                           int *id) {
  if (o == NULL || g == NULL) {
    return WR_EINVAL;
  }
  if (dir < -1 || dir > 1) {
    return WR_EDOM;
  }
  ode_event *e;
  wr_status st = event_new(o, cap, id, &e);
  if (st == WR_OK) {
    e->g = g;
    e->ud = user_data;
    e->dir = dir;
  }
  return st;
}

wr_status wr_ode_events(const wr_ode *o, int id, const double **t, const double **val, size_t *n,
                        int *lost) {
  if (o == NULL || n == NULL || id < 0 || (size_t)id >= o->nev) {
    return WR_EINVAL;
  }
  const ode_event *e = &o->ev[id];
  if (t != NULL) {
    *t = e->t;
  }
  if (val != NULL) {
    *val = e->val;
  }
  *n = e->n;
  if (lost != NULL) {
    *lost = e->lost;
  }
  return WR_OK;
}

static void record(ode_event *e, double t, double v) {
  if (e->n >= e->cap) {
    e->lost = 1;
    return;
  }
  e->t[e->n] = t;
  e->val[e->n] = v;
  e->n++;
}

/* Maximum of the Hermite interpolant of x[i] on [t0, t1] (file comment). */
static void detect_peak(ode_event *e, double t0, const double *x0, double t1, const double *x1) {
  size_t i = e->i, di = e->di;
  if (!(x0[di] > 0.0 && x1[di] <= 0.0)) {
    return;
  }
  double h = t1 - t0, d = x0[i] - x1[i], v0 = h * x0[di], v1 = h * x1[di];
  /* dp/dtheta = A th^2 + B th + C; C = v0 > 0, value at 1 is v1 <= 0. */
  double A = 6.0 * d + 3.0 * v0 + 3.0 * v1, B = -6.0 * d - 4.0 * v0 - 2.0 * v1, C = v0;
  double lo = 0.0, hi = 1.0;
  for (int it = 0; it < PEAK_BISECT_ITERS; ++it) {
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
  double yp = h00 * x0[i] + h10 * v0 + h01 * x1[i] + h11 * v1;
  if (!(yp > e->floor)) {
    return;
  }
  record(e, t0 + th * h, yp);
}

/* The Hermite interpolant of the state at fraction th of [t0, t0 + h] into
 * xs, from the states x0, x1 and rates f0, f1 (NULL: linear). */
static void interp(size_t n, double th, double h, const double *x0, const double *x1,
                   const double *f0, const double *f1, double *xs) {
  if (f0 == NULL) {
    for (size_t k = 0; k < n; ++k) {
      xs[k] = x0[k] + th * (x1[k] - x0[k]);
    }
    return;
  }
  double h00 = (1.0 + 2.0 * th) * (1.0 - th) * (1.0 - th), h10 = th * (1.0 - th) * (1.0 - th);
  double h01 = th * th * (3.0 - 2.0 * th), h11 = th * th * (th - 1.0);
  for (size_t k = 0; k < n; ++k) {
    xs[k] = h00 * x0[k] + h10 * h * f0[k] + h01 * x1[k] + h11 * h * f1[k];
  }
}

/* The crossing of g on [t0, t1] (g0, g1 of opposite signs), by Illinois. */
static void locate_zero(wr_ode *o, ode_event *e, double t0, const double *x0, double g0,
                        double g1) {
  size_t n = o->n;
  double t1 = o->t, h = t1 - t0;
  double *f0 = o->work + 9 * n, *f1 = f0 + n, *xs = f1 + n;
  o->nrhs += 2;
  int have = o->f(t0, x0, f0, o->ud) == 0 && o->f(t1, o->x, f1, o->ud) == 0;
  wr_illinois il = {0.0, g0, 1.0, g1, 0};
  double c = 0.0;
  for (int it = 0; it < EVENT_MAX_ITERS && il.b - il.a > EVENT_THETA_TOL; ++it) {
    c = wr_illinois_point(&il);
    interp(n, c, h, x0, o->x, have ? f0 : NULL, have ? f1 : NULL, xs);
    double gc = e->g(t0 + c * h, xs, e->ud);
    if (gc == 0.0 || !isfinite(gc)) {
      break;
    }
    wr_illinois_update(&il, c, gc);
  }
  record(e, t0 + c * h, g1 > g0 ? 1.0 : -1.0);
}

void wr_ode_step_events(wr_ode *o, double t0, const double *x0) {
  for (size_t k = 0; k < o->nev; ++k) {
    ode_event *e = &o->ev[k];
    if (e->peak) {
      detect_peak(e, t0, x0, o->t, o->x);
      continue;
    }
    double g1 = e->g(o->t, o->x, e->ud), g0 = e->g0;
    int rising = g0 < 0.0 && g1 >= 0.0, falling = g0 > 0.0 && g1 <= 0.0;
    if ((rising && e->dir >= 0) || (falling && e->dir <= 0)) {
      if (g1 == 0.0) {
        record(e, o->t, rising ? 1.0 : -1.0);
      } else {
        locate_zero(o, e, t0, x0, g0, g1);
      }
    }
    e->g0 = g1;
  }
}
