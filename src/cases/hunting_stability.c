/* hunting_stability.c -- stability of the wheelset from time-domain responses:
 * logarithmic decrement of successive peaks, critical speed from its zero
 * crossing, and limit cycles above the critical speed (wheelrail/hunting.h).
 *
 * Logarithmic decrement ([MontenegroCalcada2023] sec. 4.3.4: the critical speed of the
 * nonlinear model is where the decrement of the free response vanishes) of
 * the positive maxima of y(t), and its zero crossing against speed: the
 * analysis layer (wheelrail/analysis.h: wr_logdec, wr_logdec_critical).  For
 * a linear mode with eigenvalue sigma +- i omega, delta = -2 pi sigma / omega =
 * 2 pi zeta / sqrt(1 - zeta^2): delta = 0 exactly where sigma = 0, so the zero
 * crossing of delta(V) is the linear critical speed when the provider is linear.
 *
 * Limit cycle: free response from x0 for t_settle, then the maxima of |y|,
 * |psi| and of the wheels' lateral forces over t_measure, sampled every
 * dt_check (forces) and at the Hermite-located peaks (y). */
#include <math.h>
#include <string.h>

#include "core/internal.h"
#include "wheelrail/analysis.h"
#include "wheelrail/hunting.h"

/* Defaults of wr_hunting_decay_opts (hunting.h). */
#define DECAY_Y0 1e-3   /* [m] */
#define DECAY_T_END 6.0 /* [s] */
#define DECAY_SKIP 2
#define DECAY_MAX_PEAKS 8
#define DECAY_P_FLOOR 1e-6 /* [m]: 10 x the default absolute tolerance on y */
#define DECAY_V_TOL 0.01   /* [m/s] */
/* Initial lateral displacement of a limit cycle run without x0 [m]. */
#define CYCLE_Y0 1e-3

void wr_hunting_decay_opts_default(wr_hunting_decay_opts *o) {
  if (o == NULL) {
    return;
  }
  o->y0 = DECAY_Y0;
  o->t_end = DECAY_T_END;
  o->skip = DECAY_SKIP;
  o->max_peaks = DECAY_MAX_PEAKS;
  o->p_floor = DECAY_P_FLOOR;
  o->v_tol = DECAY_V_TOL;
}

wr_status wr_hunting_logdec(const double *p, size_t n, size_t skip, double *delta) {
  return wr_logdec(p, n, skip, delta);
}

static int opts_ok(const wr_hunting_decay_opts *o) {
  return o != NULL && isfinite(o->y0) && o->y0 != 0.0 && o->t_end > 0.0 && isfinite(o->t_end) &&
         o->p_floor >= 0.0 && o->v_tol >= 0.0 && isfinite(o->v_tol);
}

wr_status wr_hunting_logdec_at(wr_hunting_sim *s, double V, const wr_hunting_decay_opts *o,
                               double *delta) {
  if (delta == NULL || s == NULL) {
    return WR_EINVAL;
  }
  *delta = NAN;
  if (!opts_ok(o)) {
    return WR_EDOM;
  }
  double x0[4] = {o->y0, 0.0, 0.0, 0.0};
  wr_status st = wr_hunting_sim_init(s, V, x0);
  if (st == WR_OK) {
    st = wr_hunting_sim_advance(s, o->t_end, NULL);
  }
  if (st != WR_OK) {
    return st;
  }
  const double *pt, *py;
  size_t np;
  wr_hunting_sim_peaks(s, &pt, &py, &np);
  size_t end = o->skip;
  while (end < np && (o->max_peaks == 0 || end - o->skip < o->max_peaks) && py[end] > o->p_floor) {
    ++end;
  }
  if (end < o->skip + 2) {
    return WR_ERANGE; /* too few peaks: overdamped, or t_end too short */
  }
  return wr_logdec(py, end, o->skip, delta);
}

/* The decrement at one speed for the analysis layer: too few peaks (WR_ERANGE)
 * is no result at that speed (NaN), other failures stop the search. */
typedef struct {
  wr_hunting_sim *s;
  const wr_hunting_decay_opts *o;
} decay_ctx;

static wr_status decay_at(double V, double *delta, void *ud) {
  const decay_ctx *c = ud;
  wr_status st = wr_hunting_logdec_at(c->s, V, c->o, delta);
  return st == WR_ERANGE ? WR_OK : st;
}

wr_status wr_hunting_logdec_critical(wr_hunting_sim *s, const double *V, size_t n,
                                     const wr_hunting_decay_opts *o, double *delta, double *vc) {
  if (vc == NULL || s == NULL || V == NULL) {
    return WR_EINVAL;
  }
  *vc = NAN;
  if (!opts_ok(o) || n < 2) {
    return WR_EDOM;
  }
  decay_ctx c = {s, o};
  return wr_logdec_critical(decay_at, &c, V, n, o->v_tol, delta, vc);
}

wr_status wr_hunting_limit_cycle(wr_hunting_sim *s, double V, const double x0[4], double t_settle,
                                 double t_measure, double dt_check, wr_hunting_cycle *out) {
  if (s == NULL || out == NULL) {
    return WR_EINVAL;
  }
  memset(out, 0, sizeof *out);
  out->V = V;
  out->freq = NAN;
  if (!(t_settle >= 0.0) || !(t_measure > 0.0) || !(dt_check > 0.0) || !isfinite(t_settle) ||
      !isfinite(t_measure)) {
    return WR_EDOM;
  }
  const double xdef[4] = {CYCLE_Y0, 0.0, 0.0, 0.0};
  wr_status st = wr_hunting_sim_init(s, V, x0 != NULL ? x0 : xdef);
  double x[4];
  if (st == WR_OK) {
    st = wr_hunting_sim_advance(s, t_settle, x);
  }
  if (st != WR_OK) {
    return st;
  }
  const double *pt, *py;
  size_t np0, np;
  wr_hunting_sim_peaks(s, &pt, &py, &np0);
  double tend = t_settle + t_measure;
  for (long k = 0;; ++k) {
    double t = t_settle + (double)k * dt_check;
    if (t > tend) {
      t = tend;
    }
    st = wr_hunting_sim_advance(s, t, x);
    if (st != WR_OK) {
      return st;
    }
    wr_hunting_forces f;
    st = wr_hunting_sim_forces(s, t, x, &f);
    if (st != WR_OK) {
      return st;
    }
    out->y_amp = fmax(out->y_amp, fabs(x[0]));
    out->psi_amp = fmax(out->psi_amp, fabs(x[1]));
    for (int w = 0; w < 2; ++w) {
      if (isfinite(f.wheel[w].fy_total)) {
        out->fy_max = fmax(out->fy_max, fabs(f.wheel[w].fy_total));
      }
      if (isfinite(f.wheel[w].fy_flange)) {
        out->fyflange_max = fmax(out->fyflange_max, fabs(f.wheel[w].fy_flange));
      }
      out->flange |= f.wheel[w].flange;
    }
    if (t >= tend) {
      break;
    }
  }
  wr_hunting_sim_peaks(s, &pt, &py, &np);
  double amp;
  wr_cycle_from_peaks(pt + np0, py + np0, np - np0, &amp, &out->freq);
  out->y_amp = fmax(out->y_amp, amp);
  memcpy(out->x_end, x, sizeof x);
  return WR_OK;
}
