/* hertz.c -- Hertz theory of the elliptic contact (wheelrail/hertz.h).
 *
 * Ref: K.L. Johnson, Contact Mechanics (1985): the displacement of the
 * ellipsoidal pressure p0 sqrt(1 - x^2/a^2 - u^2/b^2), eq. (3.64), equated to
 * delta - A x^2 - B u^2 gives (4.39)-(4.41).  In Carlson's symmetric integrals
 * (DLMF 19.25.1: K - E = (e^2/3) R_D(0, 1-e^2, 1), K = R_F(0, 1-e^2, 1)) and
 * with the homogeneity R_D(0, s^2 y, s^2 z) = s^-3 R_D(0, y, z) this is, for
 * either orientation of the ellipse,
 *     A     = fn R_D(0, b^2, a^2) / (2 pi E*)
 *     B     = fn R_D(0, a^2, b^2) / (2 pi E*)
 *     delta = 3 fn R_F(0, a^2, b^2) / (2 pi E*)
 * so with g = b/a the shape equation is B/A = R_D(0, 1, g^2)/R_D(0, g^2, 1),
 * with no cancellation anywhere (Johnson's K - E over e^2 is 0/0 at the circle).
 *
 * Algorithm: the shape equation is solved for s = ln g with GSL's Brent method
 * (allocation-free driver, normal_internal.h) in a bracket around the classical
 * approximation b/a ~ (A/B)^(2/3); by the symmetry rho(1/g) = 1/rho(g) only
 * B >= A is solved (g <= 1) and the other case is swapped.  A == B is the
 * circle g = 1 exactly.  Integrals from GSL (gsl_sf_ellint_RD/RF).
 *
 * Invariants: a, b, p0, delta scale as fn^(1/3), fn^(1/3), fn^(1/3), fn^(2/3);
 * swapping A and B swaps a and b. */
#include "wheelrail/hertz.h"

#include <gsl/gsl_sf_ellint.h>
#include <math.h>

#include "core/internal.h"
#include "normal/normal_internal.h"

static void shape_nan(wr_hertz_shape *s) {
  s->ratio = s->g = s->rd_x = s->rd_u = s->rf = NAN;
  s->lambda_x = s->lambda_u = s->phi = NAN;
  s->dlambda_x = s->dlambda_u = s->dphi = NAN;
  s->dlnr_dlng = NAN;
}

static void hertz_nan(wr_hertz *h) {
  h->A = h->B = h->fn = h->a = h->b = h->p0 = h->delta = NAN;
  h->area = h->k = h->stiffness = h->g = h->e = NAN;
}

/* ln(R_D(0,1,g^2)/R_D(0,g^2,1)) - ln(ratio) as a function of s = ln g. */
static double shape_residual(double s, void *par, wr_status *stop) {
  (void)stop;
  double lnratio = *(const double *)par;
  double g2 = exp(2.0 * s);
  double rdu = gsl_sf_ellint_RD(0.0, 1.0, g2, GSL_PREC_DOUBLE);
  double rdx = gsl_sf_ellint_RD(0.0, g2, 1.0, GSL_PREC_DOUBLE);
  return log(rdu / rdx) - lnratio;
}

static void shape_core(wr_hertz_shape *s, double ratio, double g) {
  double g2 = g * g;
  s->ratio = ratio;
  s->g = g;
  s->rd_x = gsl_sf_ellint_RD(0.0, g2, 1.0, GSL_PREC_DOUBLE);
  s->rd_u = gsl_sf_ellint_RD(0.0, 1.0, g2, GSL_PREC_DOUBLE);
  s->rf = gsl_sf_ellint_RF(0.0, 1.0, g2, GSL_PREC_DOUBLE);
  /* lambda_x = A a^2/delta = R_D(0,g^2,1) / (3 R_F); lambda_u = g^2 R_D(0,1,g^2) / (3 R_F) */
  s->lambda_x = s->rd_x / (3.0 * s->rf);
  s->lambda_u = g2 * s->rd_u / (3.0 * s->rf);
  s->phi = 3.0 / (g * s->rd_x);
}

/* The shape at g; the ratio derivatives are filled on request
 * (wr_hertz_shape_derivatives): they cost three more integrals. */
static void shape_fill(wr_hertz_shape *s, double ratio, double g) {
  shape_core(s, ratio, g);
  s->dlambda_x = s->dlambda_u = s->dphi = NAN;
  s->dlnr_dlng = NAN;
}

/* Warm update by the chord method: from the previous solution s_p = ln g_p
 * with the stored slope d ln(rho)/d ln g, Newton-like steps
 * s <- s - (ln rho(s) - ln ratio) / slope, the slope refreshed by the secant
 * of the iterates; converges in 2-3 steps for the small ratio changes of
 * load iterations (each step: two integrals, against ~20 for the bracketed
 * solve).  Returns 0 with *s_out, or -1 to fall back to the bracketed solve. */
static int chord_update(const wr_hertz_shape *prev, double ratio, double *s_out, double *slope_out) {
  if (!isfinite(prev->dlnr_dlng) || !(fabs(prev->dlnr_dlng) > 0.0) || !isfinite(prev->g)) {
    return -1;
  }
  double lnr = log(ratio);
  double s = log(prev->g), f = log(prev->ratio) - lnr, slope = prev->dlnr_dlng;
  if (!(fabs(f) < 0.05)) {
    return -1; /* far: the bracketed solve is safer */
  }
  for (int it = 0; it < 8; ++it) {
    double sn = s - f / slope;
    if (!(fabs(sn) < WR_HERTZ_MAX_LOG_RATIO)) {
      return -1;
    }
    double g2 = exp(2.0 * sn);
    double fn = log(gsl_sf_ellint_RD(0.0, 1.0, g2, GSL_PREC_DOUBLE) /
                    gsl_sf_ellint_RD(0.0, g2, 1.0, GSL_PREC_DOUBLE)) - lnr;
    if (sn != s && fn != f) {
      slope = (fn - f) / (sn - s);
    }
    double ds = fabs(sn - s);
    s = sn;
    f = fn;
    if (fabs(f) < 1e-14 || ds < 1e-14) {
      *s_out = s;
      *slope_out = slope;
      return 0;
    }
  }
  return -1;
}

wr_status wr_hertz_shape_derivatives(wr_hertz_shape *s) {
  if (!isfinite(s->g) || !(s->g > 0.0) || !(fabs(log(s->g)) < WR_HERTZ_MAX_LOG_RATIO)) {
    return WR_EDOM;
  }
  if (isfinite(s->dphi)) {
    return WR_OK;
  }
  wr_hertz_shape t;
  shape_core(&t, s->ratio, s->g * (1.0 + 1e-6));
  double dr = t.rd_u / t.rd_x - s->rd_u / s->rd_x;
  s->dlambda_x = (t.lambda_x - s->lambda_x) / dr;
  s->dlambda_u = (t.lambda_u - s->lambda_u) / dr;
  s->dphi = (t.phi - s->phi) / dr;
  return WR_OK;
}

/* Solve the shape equation for lnr = |ln(B/A)| > 0 (g <= 1, s = ln g <= 0)
 * from the guess s0 with the bracket half-width w, expanded as needed. */
static wr_status solve_s(double lnr, double s0, double w, double *sr) {
  const double smin = -WR_HERTZ_MAX_LOG_RATIO;
  s0 = fmin(0.0, fmax(smin, s0)); /* keep the GSL arguments in range */
  double lo = fmax(smin, s0 - w), hi = fmin(0.0, s0 + w);
  if (!(lo < hi)) {
    lo = smin;
    hi = 0.0;
  }
  double flo = shape_residual(lo, &lnr, NULL), fhi = shape_residual(hi, &lnr, NULL);
  /* the residual decreases with s: f(lo) >= 0 >= f(hi) brackets the root */
  while (flo < 0.0) {
    if (lo == smin) {
      return WR_ERANGE; /* rho(g) at the largest elongation is still below the ratio */
    }
    hi = lo;
    fhi = flo;
    lo = fmax(smin, lo - 2.0 * w);
    w *= 2.0;
    flo = shape_residual(lo, &lnr, NULL);
  }
  while (fhi > 0.0 && hi < 0.0) { /* f(0) = -lnr < 0 ends this */
    lo = hi;
    flo = fhi;
    hi = fmin(0.0, hi + 2.0 * w);
    w *= 2.0;
    fhi = shape_residual(hi, &lnr, NULL);
  }
  return wr_root_brent(shape_residual, &lnr, lo, hi, flo, fhi, 1e-14, 0.0, 100, sr);
}

static wr_status shape_solve(double A, double B, const wr_hertz_shape *prev, wr_hertz_shape *s) {
  if (!isfinite(A) || !isfinite(B)) {
    shape_nan(s);
    return WR_EDOM;
  }
  if (!(A > 0.0) || !(B > 0.0)) {
    shape_nan(s);
    return WR_ENOTHERTZ;
  }
  double ratio = B / A;
  if (!(ratio > 0.0) || !isfinite(ratio)) {
    shape_nan(s);
    return WR_ERANGE;
  }
  /* a hit: the same ratio to 1e-13 (the shape then differs from the exact one
   * by ~1e-13 relative, far below any use; a quadratic gap's B/A recomputed
   * from widths varies in the last bits) */
  if (prev != NULL && isfinite(prev->g) && fabs(prev->ratio - ratio) <= 1e-13 * ratio) {
    if (s != prev) {
      *s = *prev;
    }
    return WR_OK;
  }
  if (ratio == 1.0) {
    shape_fill(s, ratio, 1.0);
    return WR_OK;
  }
  if (prev != NULL) {
    double sc, slope;
    if (chord_update(prev, ratio, &sc, &slope) == 0) {
      shape_fill(s, ratio, exp(sc));
      s->dlnr_dlng = slope;
      return WR_OK;
    }
  }
  /* solve for r = max(ratio, 1/ratio) >= 1, i.e. g <= 1 */
  int swap = ratio < 1.0;
  double lnr = fabs(log(ratio));
  /* guess: b/a ~ (A/B)^(2/3), or the previous solution moved along that law;
   * bracket half-width: the guess's error (a few % of ln g; the change) */
  double s0 = -(2.0 / 3.0) * lnr, w = 0.05 * (1.0 + fabs(s0));
  if (prev != NULL && isfinite(prev->g) && isfinite(prev->ratio) && prev->ratio > 0.0 &&
      prev->ratio != 1.0 && (prev->ratio < 1.0) == swap) {
    double sp = swap ? -log(prev->g) : log(prev->g), lnp = fabs(log(prev->ratio));
    s0 = sp - (2.0 / 3.0) * (lnr - lnp);
    w = 0.05 * fabs(lnr - lnp) + 1e-12;
  }
  double sr;
  wr_status st = solve_s(lnr, s0, w, &sr);
  if (st != WR_OK) {
    shape_nan(s);
    return st;
  }
  double g = exp(sr);
  shape_fill(s, ratio, swap ? 1.0 / g : g);
  /* the slope d ln(rho) / d ln g for later warm updates (one more integral pair) */
  {
    double h = 1e-6, gg = s->g * exp(h), g2 = gg * gg;
    double lr = log(gsl_sf_ellint_RD(0.0, 1.0, g2, GSL_PREC_DOUBLE) /
                    gsl_sf_ellint_RD(0.0, g2, 1.0, GSL_PREC_DOUBLE));
    s->dlnr_dlng = (lr - log(s->rd_u / s->rd_x)) / h;
  }
  return WR_OK;
}

wr_status wr_hertz_shape_solve(double A, double B, wr_hertz_shape *s) {
  return shape_solve(A, B, NULL, s);
}

wr_status wr_hertz_shape_update(double A, double B, wr_hertz_shape *s) {
  return shape_solve(A, B, s, s);
}

void wr_hertz_shape_invalidate(wr_hertz_shape *s) {
  shape_nan(s);
}

wr_status wr_hertz_shape_g(double g, wr_hertz_shape *s) {
  if (!isfinite(g) || !(g > 0.0) || !(fabs(log(g)) <= WR_HERTZ_MAX_LOG_RATIO)) {
    shape_nan(s);
    return WR_EDOM;
  }
  shape_fill(s, 1.0, g);
  s->ratio = s->rd_u / s->rd_x;
  return WR_OK;
}

wr_status wr_hertz_solve_shape(const wr_hertz_shape *s, double A, double fn, double estar,
                               wr_hertz *out) {
  hertz_nan(out);
  if (!isfinite(A) || !isfinite(fn) || !isfinite(estar) || !(fn >= 0.0) || !(estar > 0.0) ||
      !isfinite(s->g)) {
    return WR_EDOM;
  }
  if (!(A > 0.0)) {
    return WR_ENOTHERTZ;
  }
  double g = s->g;
  out->A = A;
  out->B = A * s->ratio;
  out->fn = fn;
  out->g = g;
  double q = g < 1.0 ? g : 1.0 / g;
  out->e = sqrt((1.0 - q) * (1.0 + q));
  /* unit-force semi-axis and approach: a1^3 = R_D(0,g^2,1) / (2 pi E* A) */
  double a1 = cbrt(s->rd_x / (2.0 * WR_PI * estar * A));
  double d1 = 3.0 * s->rf / (2.0 * WR_PI * estar * a1);
  out->k = 1.0 / (d1 * sqrt(d1));
  if (fn == 0.0) {
    out->a = out->b = out->p0 = out->delta = out->area = out->stiffness = 0.0;
    return WR_OK;
  }
  double c = cbrt(fn);
  out->a = a1 * c;
  out->b = g * out->a;
  out->delta = d1 * c * c;
  out->p0 = 3.0 * fn / (2.0 * WR_PI * out->a * out->b);
  out->area = WR_PI * out->a * out->b;
  out->stiffness = 1.5 * fn / out->delta;
  return WR_OK;
}

wr_status wr_hertz_solve(double A, double B, double fn, double estar, wr_hertz *out) {
  wr_hertz_shape s;
  wr_status st = wr_hertz_shape_solve(A, B, &s);
  if (st != WR_OK) {
    hertz_nan(out);
    return st;
  }
  return wr_hertz_solve_shape(&s, A, fn, estar, out);
}

wr_status wr_hertz_solve_approach(double A, double B, double delta, double estar, wr_hertz *out) {
  if (!isfinite(delta) || !(delta >= 0.0)) {
    hertz_nan(out);
    return WR_EDOM;
  }
  wr_hertz_shape s;
  wr_status st = wr_hertz_shape_solve(A, B, &s);
  if (st == WR_OK) {
    st = wr_hertz_solve_shape(&s, A, 0.0, estar, out); /* k only */
  }
  if (st != WR_OK) {
    hertz_nan(out);
    return st;
  }
  return wr_hertz_solve_shape(&s, A, out->k * delta * sqrt(delta), estar, out);
}

wr_status wr_hertz_mn(double theta, double *m, double *n) {
  *m = *n = NAN;
  if (!isfinite(theta) || !(theta > 0.0) || !(theta <= 0.5 * WR_PI)) {
    return WR_EDOM;
  }
  /* A + B = 1, B - A = cos(theta), fn = 1, E* = 1: c = (3/4)^(1/3) */
  double ct = cos(theta);
  if (theta == 0.5 * WR_PI) {
    ct = 0.0;
  }
  wr_hertz h;
  wr_status st = wr_hertz_solve(0.5 * (1.0 - ct), 0.5 * (1.0 + ct), 1.0, 1.0, &h);
  if (st != WR_OK) {
    return st;
  }
  double c = cbrt(0.75);
  *m = fmax(h.a, h.b) / c;
  *n = fmin(h.a, h.b) / c;
  return WR_OK;
}

wr_status wr_hertz_fill_patch(const wr_hertz *h, int nstrip, double u0, double x0, wr_patch *p) {
  if (nstrip < 1 || nstrip > WR_STRIPS_MAX || !isfinite(u0) || !isfinite(x0) || !isfinite(h->fn) ||
      !isfinite(h->a) || !isfinite(h->b) || !isfinite(h->p0)) {
    wr_patch_set_nan(p);
    return WR_EDOM;
  }
  if (h->fn == 0.0) {
    wr_patch_set_empty(p, 0, NULL, 0.0);
    p->elliptic = 1;
    p->u_p0 = p->u_c = u0;
    p->x_p0 = p->x_c = x0;
    return WR_OK;
  }
  p->fn = h->fn;
  p->area = h->area;
  p->p0 = h->p0;
  p->a = h->a;
  p->b = h->b;
  p->elliptic = 1;
  p->delta = h->delta;
  p->stiffness = h->stiffness;
  p->u_p0 = p->u_c = u0;
  p->x_p0 = p->x_c = x0;
  p->nstrip = nstrip;
  p->du = 2.0 * h->b / nstrip;
  for (int j = 0; j < nstrip; ++j) {
    double t = -1.0 + (j + 0.5) * (2.0 / nstrip);
    double f = sqrt((1.0 - t) * (1.0 + t));
    p->u[j] = u0 + t * h->b;
    p->xl[j] = x0 - h->a * f;
    p->xr[j] = x0 + h->a * f;
    p->pm[j] = h->p0 * f;
  }
  return WR_OK;
}
