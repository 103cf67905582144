/* hunting_sim.c -- time-domain solver of the suspended wheelset on straight
 * track (wheelrail/hunting.h): the wheelset as a body of the multibody layer
 * (wheelrail/mbs.h), integrated by the integrator driver
 * (wheelrail/integrate.h), with the wheel-rail forces from a contact
 * provider callback.
 *
 * Equations of motion (state x = (y, psi, yd, psid)):
 *   m  ydd   = fy(x, V) - ky y - cy yd
 *   Iz psidd = mz(x, V) - kpsi psi - cpsi psid
 * fy, mz: all wheel-rail forces, from the provider, as the external force
 * and moment on the body; ky = 2 k1y, kpsi = 2 k1x (l/2)^2 etc.
 * (hunting_model.c) as one linear spring-damper to the track at the
 * wheelset centre, in y and about z.  The body moves in y and yaw only.  With
 * wr_hunting_contact_linear this is [Iwnicki2003] eq. (16).  The
 * multibody layer sums the forces in this order (mbs.h), so the
 * accelerations are those of the formula above to the last bit.
 *
 * Integration: the driver's steppers (integrate.h): GSL's adaptive ones with
 * a scaled error control (absolute tolerance atol_pos on y, psi and atol_vel
 * on yd, psid, relative rtol on all), the written-out fixed RK4, and the
 * split steppers (one new pose per step: the velocities' response to the
 * pose-dependent forces exact, for the profile provider; the fast part's
 * Jacobian by forward differences of creepage size, SPLIT_DCREEP).  The
 * implicit steppers' Jacobian by forward differences with the scales
 * JAC_SCALE_POS, JAC_SCALE_VEL; the problem is autonomous.  The stepper
 * choice is measured in bench/hunting.c and discussed in docs/hunting.md.
 *
 * Callback contract (wr_hunting_rc): WR_HUNTING_RETRY is recoverable (the
 * driver halves the step, at most WR_HUNTING_MAX_RETRIES times in a row);
 * WR_HUNTING_DERAIL too, at a trial state, and when the driver gives up after
 * it the run stops with WR_EDERAIL; WR_HUNTING_FATAL stops the run with the
 * provider's out->status.  Non-finite forces are recoverable.
 *
 * Peaks: the driver's peak event on y (rate yd), positive maxima only,
 * located on the cubic Hermite interpolant within the step.  All allocation
 * in _create and _set_max_peaks. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cases/hunting_internal.h"
#include "core/internal.h"
#include "wheelrail/hunting.h"
#include "wheelrail/integrate.h"
#include "wheelrail/mbs.h"

/* Default tolerances and steps (docs/hunting.md, bench/hunting.c): rkf45 at
 * rtol 1e-4 is within 0.3 um of the reference in flange contact, and below
 * flange contact the step is limited by stability, not accuracy. */
#define HUNT_RTOL 1e-4
#define HUNT_ATOL_POS 1e-7 /* [m, rad] */
#define HUNT_ATOL_VEL 1e-6 /* [m/s, rad/s] */
#define HUNT_H0 1e-3       /* [s] */
#define HUNT_MAX_PEAKS 4096
/* Largest step of the adaptive split stepper [s]: at least ~30 steps per
 * hunting period (0.15 .. 0.5 s here). */
#define SPLIT_H_MAX 10e-3
/* Velocity steps of the split steppers' Jacobian: a creepage change of this
 * size (lateral yd / V, longitudinal l0 psid / V). */
#define SPLIT_DCREEP 1e-6
/* Typical magnitudes of |y|, |psi| [m, rad] and |yd|, |psid| for the
 * implicit steppers' finite-difference Jacobian. */
#define JAC_SCALE_POS 1e-3
#define JAC_SCALE_VEL 1e-1
/* Output times within this fraction of dt_out of t_end count as t_end. */
#define RUN_END_RTOL 1e-9
/* The provider's recoverable codes as the driver sees them. */
#define HUNT_RETRY WR_ODE_RETRY
#define HUNT_RETRY_DERAIL 2

struct wr_hunting_sim {
  wr_hunting_model m;
  wr_hunting_coef c;
  wr_hunting_contact_fn fn;
  void *ud;
  wr_hunting_stepper stepper;
  double rtol, atol_pos, atol_vel, h0;
  size_t cappk;
  wr_mbs *mbs; /* the wheelset: one body (y, yaw), its suspension */
  wr_ode *ode; /* the integrator, with the peak event peak_id */
  int peak_id;
  int ready;
  double V;
  long nforces;                /* provider calls of _forces since _init */
  wr_hunting_rc last_rc;       /* the provider's last recoverable code */
  wr_status fatal;             /* the provider's fatal code */
  wr_hunting_cancel_fn cancel; /* the caller's cancel request (NULL: none) */
  void *cancel_ud;
  /* the last refused call said WR_EDERAIL, at (derail_t, derail_x) */
  double derail_t, derail_x[2];
  wr_error err;
};
static const char *const stepper_names[] = {"rkf45",  "rkck",  "rk8pd", "rk4",        "rk4-fixed",
                                            "rk4imp", "msbdf", "split", "split-fixed"};
#define NSTEPPERS (sizeof stepper_names / sizeof stepper_names[0])

const char *wr_hunting_stepper_name(wr_hunting_stepper s) {
  if ((int)s < 0 || (size_t)s >= NSTEPPERS) {
    return "unknown";
  }
  return stepper_names[s];
}

wr_status wr_hunting_stepper_parse(const char *name, wr_hunting_stepper *s) {
  if (name == NULL || s == NULL) {
    return WR_EINVAL;
  }
  for (size_t i = 0; i < NSTEPPERS; ++i) {
    if (strcmp(name, stepper_names[i]) == 0) {
      *s = (wr_hunting_stepper)i;
      return WR_OK;
    }
  }
  return WR_EINVAL;
}

/* The driver's stepper of each of ours (the same list). */
static int ode_stepper(wr_hunting_stepper s, wr_ode_stepper *o) {
  static const wr_ode_stepper map[] = {WR_ODE_RKF45, WR_ODE_RKCK,      WR_ODE_RK8PD,
                                       WR_ODE_RK4,   WR_ODE_RK4_FIXED, WR_ODE_RK4IMP,
                                       WR_ODE_MSBDF, WR_ODE_SPLIT,     WR_ODE_SPLIT_FIXED};
  if ((int)s < 0 || (size_t)s >= sizeof map / sizeof map[0]) {
    return 0;
  }
  *o = map[s];
  return 1;
}

/* The provider under the driver's callback contract: wheel-rail forces as
 * the external force and moment on the wheelset body. */
static int rhs(double t, const double *x, double *dxdt, void *p) {
  wr_hunting_sim *s = p;
  wr_hunting_kin k = {t, s->V, s->V / s->m.r0, x[0], x[1], x[2], x[3], 0};
  wr_hunting_forces f;
  f.fy = f.mz = NAN;
  f.status = WR_EINVAL;
  wr_hunting_rc rc = s->fn(&s->m, &k, &f, s->ud);
  if (rc == WR_HUNTING_OK && (!isfinite(f.fy) || !isfinite(f.mz))) {
    rc = WR_HUNTING_RETRY; /* non-finite forces at a trial state: try a smaller step */
  }
  if (rc == WR_HUNTING_DERAIL) {
    /* beyond the derailment limit: a trial step may overshoot it; only
     * when the motion itself gets there (no smaller step helps) is it one */
    s->derail_t = t;
    s->derail_x[0] = x[0];
    s->derail_x[1] = x[1];
    s->last_rc = rc;
    return HUNT_RETRY_DERAIL;
  }
  if (rc == WR_HUNTING_RETRY) {
    s->last_rc = rc;
    return HUNT_RETRY;
  }
  if (rc != WR_HUNTING_OK) {
    s->fatal = wr_is_error(f.status) ? f.status : WR_EINVAL;
    wr_error_set(&s->err, s->fatal, NULL, 0,
                 "contact provider failed (%s) at t = %.9g s, y = %.6g m, psi = %.6g rad",
                 wr_strerror(s->fatal), t, x[0], x[1]);
    return WR_ODE_FATAL;
  }
  const double ext[WR_MBS_NCOORD] = {0.0, f.fy, 0.0, 0.0, 0.0, f.mz};
  return wr_mbs_rhs(s->mbs, x, ext, dxdt) == WR_OK ? WR_ODE_OK : WR_ODE_FATAL;
}

/* The wheelset as a body moving in y and yaw, its primary suspension one
 * spring-damper to the track at its centre. */
static wr_status build_mbs(wr_hunting_sim *s) {
  wr_mbs_body b;
  memset(&b, 0, sizeof b);
  b.m = s->m.m;
  /* only the yaw inertia is used (the roll and pitch axes are not DOFs) */
  b.I[0] = b.I[4] = b.I[8] = s->m.iz;
  b.dofs = WR_MBS_Y | WR_MBS_RZ;
  const double k[6] = {0.0, s->c.ky, 0.0, 0.0, 0.0, s->c.kpsi};
  const double c[6] = {0.0, s->c.cy, 0.0, 0.0, 0.0, s->c.cpsi};
  int id;
  wr_status st = wr_mbs_alloc(&s->mbs);
  if (st == WR_OK) {
    st = wr_mbs_add_body(s->mbs, &b, &id);
  }
  if (st == WR_OK) {
    const wr_mbs_link l = {WR_MBS_GROUND, {0.0, 0.0, 0.0}, id, {0.0, 0.0, 0.0}};
    st = wr_mbs_add_spring_damper(s->mbs, &l, k, c, NULL);
  }
  if (st == WR_OK) {
    st = wr_mbs_finalize(s->mbs);
  }
  return st;
}

/* The integrator with the current options (allocates; at _create and when
 * the peak capacity changes). */
static wr_status build_ode(wr_hunting_sim *s) {
  wr_ode_free(s->ode);
  s->ode = NULL;
  const double scale[4] = {JAC_SCALE_POS, JAC_SCALE_POS, JAC_SCALE_VEL, JAC_SCALE_VEL};
  const double dw[2] = {1.0, 1.0}; /* set per speed at _init */
  wr_ode_stepper os = WR_ODE_RKF45;
  ode_stepper(s->stepper, &os);
  wr_status st = wr_ode_alloc(4, rhs, s, &s->ode);
  if (st == WR_OK) {
    st = wr_ode_set_cancel(s->ode, s->cancel, s->cancel_ud);
  }
  const double atol[4] = {s->atol_pos, s->atol_pos, s->atol_vel, s->atol_vel};
  if (st == WR_OK) {
    st = wr_ode_set_tolerances(s->ode, s->rtol, atol);
  }
  if (st == WR_OK) {
    st = wr_ode_set_stepper(s->ode, os);
  }
  if (st == WR_OK) {
    st = wr_ode_set_step(s->ode, s->h0);
  }
  if (st == WR_OK) {
    st = wr_ode_set_max_step(s->ode, SPLIT_H_MAX);
  }
  if (st == WR_OK) {
    st = wr_ode_set_max_retries(s->ode, WR_HUNTING_MAX_RETRIES);
  }
  if (st == WR_OK) {
    st = wr_ode_set_autonomous(s->ode, 1);
  }
  if (st == WR_OK) {
    st = wr_ode_set_jacobian_scale(s->ode, scale);
  }
  if (st == WR_OK) {
    st = wr_ode_set_split(s->ode, 2, dw);
  }
  if (st == WR_OK) {
    st = wr_ode_add_peak(s->ode, 0, 2, 0.0, s->cappk, &s->peak_id);
  }
  return st;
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
  s->rtol = HUNT_RTOL;
  s->atol_pos = HUNT_ATOL_POS;
  s->atol_vel = HUNT_ATOL_VEL;
  s->h0 = HUNT_H0;
  s->cappk = HUNT_MAX_PEAKS;
  st = build_mbs(s);
  if (st == WR_OK) {
    st = build_ode(s);
  }
  if (st != WR_OK) {
    wr_hunting_sim_free(s);
    return st == WR_ENOMEM ? WR_ENOMEM : st;
  }
  wr_error_clear(&s->err);
  *out = s;
  return WR_OK;
}

void wr_hunting_sim_free(wr_hunting_sim *s) {
  if (s == NULL) {
    return;
  }
  wr_ode_free(s->ode);
  wr_mbs_free(s->mbs);
  free(s);
}

wr_status wr_hunting_sim_set_stepper(wr_hunting_sim *s, wr_hunting_stepper st) {
  wr_ode_stepper os;
  if (s == NULL || !ode_stepper(st, &os)) {
    return WR_EINVAL;
  }
  s->stepper = st;
  s->ready = 0;
  return wr_ode_set_stepper(s->ode, os);
}

wr_status wr_hunting_sim_set_tolerances(wr_hunting_sim *s, double rtol, double atol_pos,
                                        double atol_vel) {
  if (s == NULL) {
    return WR_EINVAL;
  }
  if (!(rtol >= WR_HUNTING_RTOL_MIN && rtol <= WR_HUNTING_RTOL_MAX) || !(atol_pos > 0.0) ||
      !(atol_vel > 0.0) || !isfinite(atol_pos) || !isfinite(atol_vel)) {
    return WR_EDOM;
  }
  s->rtol = rtol;
  s->atol_pos = atol_pos;
  s->atol_vel = atol_vel;
  s->ready = 0;
  const double atol[4] = {atol_pos, atol_pos, atol_vel, atol_vel};
  return wr_ode_set_tolerances(s->ode, rtol, atol);
}

wr_status wr_hunting_sim_set_cancel(wr_hunting_sim *s, wr_hunting_cancel_fn fn, void *user_data) {
  if (s == NULL) {
    return WR_EINVAL;
  }
  s->cancel = fn;
  s->cancel_ud = user_data;
  return wr_ode_set_cancel(s->ode, fn, user_data);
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
  return wr_ode_set_step(s->ode, h);
}

wr_status wr_hunting_sim_set_max_peaks(wr_hunting_sim *s, size_t n) {
  if (s == NULL) {
    return WR_EINVAL;
  }
  if (n < 2) {
    return WR_EDOM;
  }
  size_t old = s->cappk;
  s->cappk = n;
  s->ready = 0;
  wr_status st = build_ode(s);
  if (st != WR_OK) {
    s->cappk = old; /* keep a working solver if the old size can be had */
    if (build_ode(s) != WR_OK) {
      return WR_ENOMEM;
    }
  }
  return st;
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
  const double dw[2] = {SPLIT_DCREEP * V, SPLIT_DCREEP * V / s->m.l0};
  wr_status st = wr_ode_set_split(s->ode, 2, dw);
  if (st != WR_OK) {
    return st;
  }
  s->V = V;
  s->nforces = 0;
  s->last_rc = 0;
  s->fatal = WR_OK;
  wr_error_clear(&s->err);
  st = wr_ode_init(s->ode, 0.0, x0);
  if (st != WR_OK) {
    return st;
  }
  s->ready = 1;
  return WR_OK;
}

/* The run stopped with the driver's status st: the provider's reason, or a
 * derailment when the driver gave up after the provider said so. */
static wr_status failure(wr_hunting_sim *s, wr_status st) {
  if (st == WR_EINTR && s->fatal != WR_OK) {
    return s->fatal; /* s->err set by rhs */
  }
  if (st == WR_ENOCONV && wr_ode_last_retry(s->ode) == HUNT_RETRY_DERAIL) {
    return wr_error_set(&s->err, WR_EDERAIL, NULL, 0,
                        "derailment: a wheel climbed its flange at t = %.9g s, y = %.6g mm, "
                        "psi = %.6g mrad (beyond the provider's limit)",
                        s->derail_t, s->derail_x[0] * 1e3, s->derail_x[1] * 1e3);
  }
  const wr_error *e = wr_ode_last_error(s->ode);
  if (st == WR_ENOCONV && wr_ode_last_retry(s->ode) != 0) {
    return wr_error_set(&s->err, st, NULL, 0, "contact provider failed (%s at trial states): %s",
                        s->last_rc == WR_HUNTING_DERAIL ? "derailment" : "retry", e->msg);
  }
  return wr_error_set(&s->err, st, NULL, 0, "%s", e->msg);
}

wr_status wr_hunting_sim_advance(wr_hunting_sim *s, double tout, double x[4]) {
  if (s == NULL || !s->ready) {
    return WR_EINVAL;
  }
  if (!isfinite(tout) || tout < wr_ode_time(s->ode)) {
    return WR_EDOM;
  }
  wr_status st = wr_ode_advance(s->ode, tout, x);
  if (st != WR_OK) {
    s->ready = 0; /* the state is that of the last accepted step; re-init to go on */
    return failure(s, st);
  }
  return WR_OK;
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
  s->nforces++;
  f->status = WR_EINVAL;
  wr_hunting_rc rc = s->fn(&s->m, &k, f, s->ud);
  if (rc == WR_HUNTING_DERAIL) {
    return wr_error_set(&s->err, WR_EDERAIL, NULL, 0,
                        "derailment: a wheel climbed its flange at t = %.9g s, y = %.6g mm, "
                        "psi = %.6g mrad (beyond the provider's limit)",
                        t, x[0] * 1e3, x[1] * 1e3);
  }
  if (rc != WR_HUNTING_OK) {
    wr_status st = rc == WR_HUNTING_FATAL && wr_is_error(f->status) ? f->status : WR_ENOCONV;
    return wr_error_set(&s->err, st, NULL, 0,
                        "contact provider failed (%s) at t = %.9g s, y = %.6g m, psi = %.6g "
                        "rad (forces at an accepted state)",
                        rc == WR_HUNTING_RETRY ? "no contact solution" : wr_strerror(st), t, x[0],
                        x[1]);
  }
  return WR_OK;
}

wr_status wr_hunting_sim_stream(wr_hunting_sim *s, double t_end, double dt_out,
                                wr_hunting_sample_fn sink, void *user_data, size_t *n) {
  if (n != NULL) {
    *n = 0;
  }
  if (s == NULL || !s->ready || sink == NULL || n == NULL) {
    return WR_EINVAL;
  }
  double tstart = wr_ode_time(s->ode);
  if (!(dt_out > 0.0) || !isfinite(t_end) || t_end < tstart) {
    return WR_EDOM;
  }
  for (size_t k = 0;; ++k) {
    double tk = tstart + (double)k * dt_out;
    if (tk > t_end + RUN_END_RTOL * dt_out) {
      break;
    }
    if (tk > t_end) {
      tk = t_end;
    }
    wr_hunting_sample o;
    wr_status st = wr_hunting_sim_advance(s, tk, o.x);
    if (st != WR_OK) {
      return st;
    }
    o.t = wr_ode_time(s->ode);
    st = wr_hunting_sim_forces(s, o.t, o.x, &o.f);
    if (st == WR_OK) {
      st = sink(&o, user_data);
    }
    if (st != WR_OK) {
      return st;
    }
    (*n)++;
  }
  return WR_OK;
}

/* wr_hunting_sim_run's sink: the samples into the caller's array. */
typedef struct {
  wr_hunting_sample *out;
  size_t cap, n;
} sample_buf;

static wr_status buffer_sample(const wr_hunting_sample *smp, void *ud) {
  sample_buf *b = ud;
  if (b->n >= b->cap) {
    return WR_ERANGE;
  }
  b->out[b->n++] = *smp;
  return WR_OK;
}

wr_status wr_hunting_sim_run(wr_hunting_sim *s, double t_end, double dt_out, wr_hunting_sample *out,
                             size_t cap, size_t *n) {
  if (n != NULL) {
    *n = 0;
  }
  if (out == NULL && cap > 0) {
    return WR_EINVAL;
  }
  sample_buf b = {out, cap, 0};
  return wr_hunting_sim_stream(s, t_end, dt_out, buffer_sample, &b, n);
}

wr_status wr_hunting_sim_peaks(const wr_hunting_sim *s, const double **t, const double **y,
                               size_t *n) {
  if (s == NULL || t == NULL || y == NULL || n == NULL) {
    return WR_EINVAL;
  }
  return wr_ode_events(s->ode, s->peak_id, t, y, n, NULL);
}

wr_status wr_hunting_sim_get_stats(const wr_hunting_sim *s, wr_hunting_stats *st) {
  if (s == NULL || st == NULL) {
    return WR_EINVAL;
  }
  wr_ode_stats os;
  wr_ode_get_stats(s->ode, &os);
  const double *t, *v;
  int lost = 0;
  st->t = wr_ode_time(s->ode);
  st->nrhs = os.nrhs + s->nforces;
  st->nsteps = os.nsteps;
  st->nfailed = os.nfailed;
  st->nretries = os.nretries;
  wr_ode_events(s->ode, s->peak_id, &t, &v, &st->npeaks, &lost);
  st->npeaks_lost = lost;
  return WR_OK;
}

const wr_error *wr_hunting_sim_last_error(const wr_hunting_sim *s) {
  static const wr_error none = {WR_EINVAL, "", 0, "no solver"};
  return s != NULL ? &s->err : &none;
}
