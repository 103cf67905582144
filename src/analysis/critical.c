/* critical.c -- critical speeds and decay measures (wheelrail/analysis.h).
 *
 * Linear critical speed: the growth rate g(V) is scanned on a uniform grid
 * for the first change from < 0 to >= 0 and refined by Brent's method
 * (gsl_root_fsolver_brent; Brent, Algorithms for Minimization without
 * Derivatives, 1973, ch. 4); g is continuous in V (eigenvalues are continuous
 * in the matrix entries) though not smooth where the maximising eigenvalue
 * changes, which bracketing tolerates.
 *
 * Logarithmic decrement: minus the least-squares slope of ln p_k against k,
 * the same as ln(p_k / p_{k+1}) for an exact exponential, averaging small
 * peak errors.  Its zero crossing against speed: a sweep brackets the first
 * change from decaying to growing, linear interpolation, then the Illinois
 * variant of regula falsi (Dowell & Jarratt, BIT 11 (1971) 168-174) with one
 * call per iteration. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <math.h>

#include "wheelrail/analysis.h"

/* Iterations of Brent's method before giving up. */
#define CRIT_BRENT_MAX_ITERS 200
/* Illinois iterations on the decrement's zero crossing. */
#define LOGDEC_MAX_ITERS 30

wr_status wr_critical_speed(double (*g)(double V, void *user_data), void *user_data, double vmin,
                            double vmax, int nscan, double vtol, double *vc) {
  if (vc == NULL || g == NULL) {
    return WR_EINVAL;
  }
  *vc = NAN;
  if (!(vmin > 0.0) || !(vmax > vmin) || !isfinite(vmax) || nscan < 2 || !(vtol > 0.0)) {
    return WR_EDOM;
  }
  double v0 = vmin, g0 = g(v0, user_data);
  if (!isfinite(g0)) {
    return WR_ENOCONV;
  }
  if (g0 >= 0.0) {
    return WR_ERANGE; /* unstable already at vmin */
  }
  double v1 = NAN;
  for (int i = 1; i < nscan; ++i) {
    double v = vmin + (vmax - vmin) * i / (nscan - 1);
    double gv = g(v, user_data);
    if (!isfinite(gv)) {
      return WR_ENOCONV;
    }
    if (gv >= 0.0) {
      v1 = v;
      break;
    }
    v0 = v;
  }
  if (!isfinite(v1)) {
    return WR_ERANGE; /* stable up to vmax */
  }
  gsl_function F = {g, user_data};
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (s == NULL) {
    return WR_ENOMEM;
  }
  int gs = gsl_root_fsolver_set(s, &F, v0, v1);
  double root = NAN;
  for (int it = 0; gs == GSL_SUCCESS && it < CRIT_BRENT_MAX_ITERS; ++it) {
    gs = gsl_root_fsolver_iterate(s);
    if (gs != GSL_SUCCESS) {
      break;
    }
    root = gsl_root_fsolver_root(s);
    double lo = gsl_root_fsolver_x_lower(s), hi = gsl_root_fsolver_x_upper(s);
    if (gsl_root_test_interval(lo, hi, vtol, 0.0) == GSL_SUCCESS) {
      break;
    }
  }
  gsl_root_fsolver_free(s);
  if (gs != GSL_SUCCESS || !isfinite(root)) {
    return WR_ENOCONV;
  }
  *vc = root;
  return WR_OK;
}

wr_status wr_logdec(const double *p, size_t n, size_t skip, double *delta) {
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

wr_status wr_logdec_critical(wr_decay_fn fn, void *user_data, const double *V, size_t n,
                             double v_tol, double *delta, double *vc) {
  if (vc == NULL || fn == NULL || V == NULL) {
    return WR_EINVAL;
  }
  *vc = NAN;
  if (n < 2 || !(v_tol >= 0.0) || !isfinite(v_tol)) {
    return WR_EDOM;
  }
  for (size_t i = 1; i < n; ++i) {
    if (!(V[i] > V[i - 1])) {
      return WR_EDOM;
    }
  }
  /* Sweep; a speed without a result (NaN) is skipped in the bracketing. */
  double va = NAN, da = NAN, vb = NAN, db = NAN;
  for (size_t i = 0; i < n; ++i) {
    double d = NAN;
    wr_status st = fn(V[i], &d, user_data);
    if (st != WR_OK) {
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
  /* Linear interpolation, then Illinois iterations (da > 0 >= db: the a end
   * is the decaying one). */
  wr_illinois il = {va, da, vb, db, 0};
  double c = wr_illinois_point(&il);
  for (int it = 0; it < LOGDEC_MAX_ITERS && v_tol > 0.0; ++it) {
    double dc = NAN;
    wr_status st = fn(c, &dc, user_data);
    if (st != WR_OK) {
      return st;
    }
    if (!isfinite(dc)) {
      return WR_ENOCONV;
    }
    wr_illinois_update(&il, c, dc);
    double cn = wr_illinois_point(&il);
    double dv = fabs(cn - c);
    c = cn;
    if (dv < v_tol || il.b - il.a < v_tol) {
      break;
    }
  }
  *vc = c;
  return WR_OK;
}

wr_status wr_cycle_from_peaks(const double *t, const double *p, size_t n, double *amp,
                              double *freq) {
  if ((t == NULL || p == NULL) && n > 0) {
    return WR_EINVAL;
  }
  if (amp != NULL) {
    *amp = -INFINITY;
    for (size_t i = 0; i < n; ++i) {
      *amp = fmax(*amp, p[i]);
    }
  }
  if (freq != NULL) {
    *freq = n >= 2 ? (double)(n - 1) / (t[n - 1] - t[0]) : NAN;
  }
  return WR_OK;
}
