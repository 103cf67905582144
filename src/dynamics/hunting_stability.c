/* hunting_stability.c -- stability of the wheelset from time-domain responses:
 * logarithmic decrement of successive peaks, critical speed from its zero
 * crossing, and limit cycles above the critical speed (wheelrail/hunting.h).
 *
 * Logarithmic decrement (seed document 000 sec. 4.3.4: the critical speed of the
 * nonlinear model is where the decrement of the free response vanishes):
 * for successive positive maxima p_k of y(t), delta = ln(p_k / p_{k+1}); we take
 * minus the least-squares slope of ln p_k against k over the peaks used, which
 * is the same for an exact exponential and averages out small peak errors.  For
 * a linear mode with eigenvalue sigma +- i omega, delta = -2 pi sigma / omega =
 * 2 pi zeta / sqrt(1 - zeta^2): delta = 0 exactly where sigma = 0, so the zero
 * crossing of delta(V) is the linear critical speed when the provider is linear.
 *
 * Zero crossing: a sweep over the given speeds brackets the first change from
 * decaying (delta > 0) to growing; linear interpolation, then the Illinois
 * variant of regula falsi (Dowell & Jarratt 1971) with one simulation per
 * iteration until successive estimates differ by less than v_tol.
 *
 * Limit cycle: free response from x0 for t_settle, then the maxima of |y|,
 * |psi| and of the wheels' lateral forces over t_measure, sampled every
 * dt_check (forces) and at the Hermite-located peaks (y). */
#include <math.h>
#include <string.h>

#include "core/internal.h"
#include "wheelrail/hunting.h"

void wr_hunting_decay_opts_default(wr_hunting_decay_opts *o) {
  if (o == NULL) {
    return;
  }
  o->y0 = 1e-3;
  o->t_end = 6.0;
  o->skip = 2;
  o->max_peaks = 8;
  o->p_floor = 1e-6; /* 10 x the default absolute tolerance on y */
  o->v_tol = 0.01;
}

wr_status wr_hunting_logdec(const double *p, size_t n, size_t skip, double *delta) {
  if (delta == NULL) {
    return WR_EINVAL;
  }
  *delta = NAN;
  if (p == NULL || n < skip + 2) {
    return WR_EDOM;
  }
  double sk = 0.0, sl = 0.0, skk = 0.0, skl = 0.0;
  double m = (double)(n - skip);
  for (size_t i = skip; i < n; ++i) {
    if (!(p[i] > 0.0) || !isfinite(p[i])) {
      return WR_EDOM;
    }
    double k = (double)(i - skip), l = log(p[i]);
    sk += k;
    sl += l;
    skk += k * k;
    skl += k * l;
  }
  double den = m * skk - sk * sk;
  *delta = -(m * skl - sk * sl) / den;
  return WR_OK;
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
  return wr_hunting_logdec(py, end, o->skip, delta);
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
  for (size_t i = 1; i < n; ++i) {
    if (!(V[i] > V[i - 1])) {
      return WR_EDOM;
    }
  }
  /* Sweep; a speed without enough peaks (NaN) is skipped in the bracketing. */
  double va = NAN, da = NAN, vb = NAN, db = NAN;
  for (size_t i = 0; i < n; ++i) {
    double d;
    wr_status st = wr_hunting_logdec_at(s, V[i], o, &d);
    if (st != WR_OK && st != WR_ERANGE) {
      return st;
    }
    if (delta != NULL) {
      delta[i] = d;
    }
    if (!isfinite(d) || isfinite(vb)) {
      continue;
    }
    if (d > 0.0) {
      va = V[i];
      da = d;
    } else if (isfinite(va)) {
      vb = V[i];
      db = d;
    }
  }
  if (!isfinite(va) || !isfinite(vb)) {
    return WR_ERANGE;
  }
  /* Linear interpolation, then Illinois iterations. */
  double c = va + da * (vb - va) / (da - db);
  int side = 0;
  for (int it = 0; it < 30 && o->v_tol > 0.0; ++it) {
    double dc;
    wr_status st = wr_hunting_logdec_at(s, c, o, &dc);
    if (st != WR_OK) {
      return st == WR_ERANGE ? WR_ENOCONV : st;
    }
    if (dc > 0.0) {
      va = c;
      da = dc;
      if (side == -1) {
        db *= 0.5;
      }
      side = -1;
    } else {
      vb = c;
      db = dc;
      if (side == 1) {
        da *= 0.5;
      }
      side = 1;
    }
    double cn = va + da * (vb - va) / (da - db);
    double dv = fabs(cn - c);
    c = cn;
    if (dv < o->v_tol || vb - va < o->v_tol) {
      break;
    }
  }
  *vc = c;
  return WR_OK;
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
  const double xdef[4] = {1e-3, 0.0, 0.0, 0.0};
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
  for (size_t i = np0; i < np; ++i) {
    out->y_amp = fmax(out->y_amp, py[i]);
  }
  if (np >= np0 + 2) {
    out->freq = (double)(np - np0 - 1) / (pt[np - 1] - pt[np0]);
  }
  memcpy(out->x_end, x, sizeof x);
  return WR_OK;
}
