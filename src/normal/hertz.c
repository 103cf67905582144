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
 * Algorithm: the shape equation ln rho(s) = ln(B/A), rho = R_D(0,1,g^2) /
 * R_D(0,g^2,1), s = ln g, is solved by Halley's method (Newton's near the
 * circle) with the exact derivatives, safeguarded by the bracket that the monotone residual keeps
 * (rho decreases with g), from the classical approximation b/a ~ (A/B)^(2/3)
 * or, for a warm update, from the previous solution (whose integrals give the
 * first step without a new evaluation).  The derivatives need no further
 * integral: with y = g^2, the Euler-Poisson-Darboux equation of Carlson's R
 * functions (B.C. Carlson, Special Functions of Applied Mathematics (1977)
 * ch. 5; (z_i - z_j) d^2R/dz_i dz_j = b_j dR/dz_i - b_i dR/dz_j, here for
 * R_F, whose z-derivative is -R_D/6) and Euler's relation for R_D (homogeneous
 * of degree -3/2) give
 *     d R_D(0,y,1)/dy = (R_D(0,y,1) - R_D(0,1,y)) / (2 (1 - y))  =: q,
 *     d R_D(0,1,y)/dy = (-1.5 R_D(0,1,y) - q) / y,
 * with the circle's limits -9 pi/32 and -27 pi/32 at y = 1; and
 *     R_F(0,1,y) = (R_D(0,y,1) + y R_D(0,1,y)) / 3
 * (from the Legendre forms, both terms positive), so a shape costs two R_D
 * per Newton step and nothing else.  The last step (|ds| <= 1e-6) is taken
 * without evaluating: to second order, with the residual's curvature and the
 * integrals moved along their first and second derivatives (error ~ds^3
 * <= 1e-18; near the circle, where the second derivatives are 0/0, to first
 * order for |ds| <= 1e-9).
 * A == B is the circle g = 1 exactly.  Integrals from GSL (gsl_sf_ellint_RD).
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

/* The two integrals at y = g^2. */
static void rd_pair(double y, double *rdx, double *rdu) {
  *rdx = gsl_sf_ellint_RD(0.0, y, 1.0, GSL_PREC_DOUBLE);
  *rdu = gsl_sf_ellint_RD(0.0, 1.0, y, GSL_PREC_DOUBLE);
}

/* d/dy of rdx = R_D(0,y,1) and rdu = R_D(0,1,y) (file comment). */
static void rd_dy(double y, double rdx, double rdu, double *drdx, double *drdu) {
  double e = 1.0 - y;
  if (!(fabs(e) >= 1e-8)) { /* the circle's limits (the divided difference is 0/0) */
    *drdx = -9.0 * WR_PI / 32.0;
    *drdu = -27.0 * WR_PI / 32.0;
    return;
  }
  double q = (rdx - rdu) / (2.0 * e);
  *drdx = q;
  *drdu = (-1.5 * rdu - q) / y;
}

/* Second derivatives d^2/dy^2 of rdx and rdu from the first ones (by
 * differentiating rd_dy): rdx'' = (3 q - rdu') / (2 (1 - y)) with q = rdx',
 * rdu'' = (-2.5 rdu' - rdx'') / y.  Not near the circle (0/0 there). */
static void rd_dy2(double y, double rdx, double rdu, double drdx, double drdu, double *d2x,
                   double *d2u) {
  (void)rdx;
  (void)rdu;
  *d2x = (3.0 * drdx - drdu) / (2.0 * (1.0 - y));
  *d2u = (-2.5 * drdu - *d2x) / y;
}

static void shape_core(wr_hertz_shape *s, double ratio, double g, double rdx, double rdu) {
  double g2 = g * g;
  s->ratio = ratio;
  s->g = g;
  s->rd_x = rdx;
  s->rd_u = rdu;
  s->rf = (rdx + g2 * rdu) / 3.0; /* R_F(0,1,g^2) (file comment) */
  /* lambda_x = A a^2/delta = R_D(0,g^2,1) / (3 R_F); lambda_u = g^2 R_D(0,1,g^2) / (3 R_F) */
  s->lambda_x = s->rd_x / (3.0 * s->rf);
  s->lambda_u = g2 * s->rd_u / (3.0 * s->rf);
  s->phi = 3.0 / (g * s->rd_x);
}

/* The shape at g with its integrals; the ratio derivatives are filled on
 * request (wr_hertz_shape_derivatives). */
static void shape_fill(wr_hertz_shape *s, double ratio, double g, double rdx, double rdu) {
  shape_core(s, ratio, g, rdx, rdu);
  s->dlambda_x = s->dlambda_u = s->dphi = NAN;
  s->dlnr_dlng = NAN;
}

wr_status wr_hertz_shape_derivatives(wr_hertz_shape *s) {
  if (!isfinite(s->g) || !(s->g > 0.0) || !(fabs(log(s->g)) < WR_HERTZ_MAX_LOG_RATIO)) {
    return WR_EDOM;
  }
  if (isfinite(s->dphi)) {
    return WR_OK;
  }
  /* exact derivatives with respect to y = g^2 (file comment), then divided
   * by d rho / dy */
  double g = s->g, y = g * g, rdx = s->rd_x, rdu = s->rd_u, rf = s->rf, drdx, drdu;
  rd_dy(y, rdx, rdu, &drdx, &drdu);
  double drho = (drdu * rdx - rdu * drdx) / (rdx * rdx);
  double drf = (drdx + rdu + y * drdu) / 3.0;
  double dlx = (drdx * rf - rdx * drf) / (3.0 * rf * rf);
  double dlu = ((rdu + y * drdu) * rf - y * rdu * drf) / (3.0 * rf * rf);
  double dphi = -s->phi * (0.5 / y + drdx / rdx);
  s->dlambda_x = dlx / drho;
  s->dlambda_u = dlu / drho;
  s->dphi = dphi / drho;
  return WR_OK;
}

/* Newton's method for ln rho(s) = lnr from s (with the integrals rdx, rdu at
 * y = e^(2s) when have, else evaluated), safeguarded: the residual
 * f = ln rho - lnr decreases in s, each evaluation narrows [lo, hi], and a step
 * out of it bisects; the ends +-WR_HERTZ_MAX_LOG_RATIO are evaluated before
 * they are used (WR_ERANGE when the root lies beyond).  On return s, y and the
 * integrals at the root, *slope = d ln rho / d ln g there. */
static wr_status shape_newton(double lnr, double *sp, int have, double *yp, double *rdxp,
                              double *rdup, double *slope) {
  const double smax = WR_HERTZ_MAX_LOG_RATIO;
  double s = fmin(smax, fmax(-smax, *sp)), y = *yp, rdx = *rdxp, rdu = *rdup;
  double lo = -smax, hi = smax;
  int lo_ok = 0, hi_ok = 0; /* the residual's sign at lo (>= 0), hi (<= 0) seen */
  if (!have) {
    y = exp(2.0 * s);
    rd_pair(y, &rdx, &rdu);
  }
  for (int it = 0; it < 200; ++it) {
    double drdx, drdu;
    rd_dy(y, rdx, rdu, &drdx, &drdu);
    double f = log(rdu / rdx) - lnr;
    double fp = 2.0 * y * (drdu / rdu - drdx / rdx);
    if (!isfinite(f) || !isfinite(fp)) {
      return WR_ERANGE;
    }
    if (f >= 0.0) {
      lo = s;
      lo_ok = 1;
    }
    if (f <= 0.0) {
      hi = s;
      hi_ok = 1;
    }
    if ((s <= -smax && f < 0.0) || (s >= smax && f > 0.0)) {
      return WR_ERANGE; /* rho at the largest elongation is still short of the ratio */
    }
    double ds = fp < 0.0 ? -f / fp : (f > 0.0 ? INFINITY : -INFINITY);
    /* away from the circle the residual's curvature is at hand too: Halley's
     * step (cubic convergence), when it is a modest correction of Newton's */
    int far_circle = fabs(1.0 - y) >= 1e-4;
    double d2x = 0.0, d2u = 0.0, fpp = 0.0;
    if (far_circle && isfinite(ds)) {
      rd_dy2(y, rdx, rdu, drdx, drdu, &d2x, &d2u);
      double gu = drdu / rdu, gx = drdx / rdx;
      double dG = d2u / rdu - gu * gu - d2x / rdx + gx * gx;
      fpp = 2.0 * y * (2.0 * (gu - gx) + 2.0 * y * dG);
      double den = 1.0 + 0.5 * fpp * ds / fp;
      if (den > 0.5 && den < 2.0) {
        ds /= den;
      } else {
        far_circle = 0; /* far from the root: Newton's step (no second-order end) */
      }
    }
    if (fabs(ds) <= 1e-6 && far_circle && s + ds > lo - 1e-6 && s + ds < hi + 1e-6) {
      /* the last step, to second order (error ~ds^3 <= 1e-18): Halley's step,
       * the integrals moved along their first and second derivatives (file
       * comment) */
      double dy = y * expm1(2.0 * ds);
      rdx += (drdx + 0.5 * d2x * dy) * dy;
      rdu += (drdu + 0.5 * d2u * dy) * dy;
      y += dy;
      s += ds;
      *sp = s;
      *yp = y;
      *rdxp = rdx;
      *rdup = rdu;
      *slope = fp + fpp * ds;
      return WR_OK;
    }
    if (fabs(ds) <= 1e-9 && s + ds > lo - 1e-9 && s + ds < hi + 1e-9) {
      /* the last step near the circle: the integrals moved along their
       * derivatives (error ~ds^2 <= 1e-18) */
      double dy = y * expm1(2.0 * ds);
      rdx += drdx * dy;
      rdu += drdu * dy;
      y += dy;
      s += ds;
      *sp = s;
      *yp = y;
      *rdxp = rdx;
      *rdup = rdu;
      *slope = fp;
      return WR_OK;
    }
    double sn = s + ds;
    if (!(sn > lo && sn < hi)) {
      if (!(sn > lo)) {
        sn = lo_ok ? 0.5 * (s + lo) : -smax;
      } else {
        sn = hi_ok ? 0.5 * (s + hi) : smax;
      }
      if (lo_ok && hi_ok && !(hi - lo > 1e-15)) {
        sn = 0.5 * (lo + hi); /* a residual flat to rounding: the bracket is the root */
        *sp = sn;
        *yp = exp(2.0 * sn);
        rd_pair(*yp, rdxp, rdup);
        *slope = fp;
        return WR_OK;
      }
    }
    s = sn;
    y = exp(2.0 * s);
    rd_pair(y, &rdx, &rdu);
  }
  return WR_ENOCONV;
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
  double y, rdx, rdu;
  if (ratio == 1.0) {
    rd_pair(1.0, &rdx, &rdu);
    shape_fill(s, ratio, 1.0, rdx, rdu);
    return WR_OK;
  }
  double lnr = log(ratio), sg, slope;
  int have = 0;
  if (prev != NULL && isfinite(prev->g) && prev->g > 0.0 && isfinite(prev->rd_x) &&
      isfinite(prev->rd_u)) {
    /* warm: Newton from the previous solution, its integrals at hand */
    sg = log(prev->g);
    y = prev->g * prev->g;
    rdx = prev->rd_x;
    rdu = prev->rd_u;
    have = 1;
  } else {
    sg = -(2.0 / 3.0) * lnr; /* b/a ~ (A/B)^(2/3) */
    y = rdx = rdu = NAN;
  }
  wr_status st = shape_newton(lnr, &sg, have, &y, &rdx, &rdu, &slope);
  if (st != WR_OK) {
    shape_nan(s);
    return st;
  }
  shape_fill(s, ratio, exp(sg), rdx, rdu);
  s->dlnr_dlng = slope; /* for later warm updates */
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
  double rdx, rdu;
  rd_pair(g * g, &rdx, &rdu);
  shape_fill(s, 1.0, g, rdx, rdu);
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
  if (nstrip < 1 || !isfinite(u0) || !isfinite(x0) || !isfinite(h->fn) || !isfinite(h->a) ||
      !isfinite(h->b) || !isfinite(h->p0)) {
    wr_patch_set_nan(p);
    return WR_EDOM;
  }
  if (nstrip > p->cap) {
    wr_patch_set_nan(p);
    return WR_ERANGE;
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
  /* (locals: the stores through the patch's pointers might alias *h) */
  const double a = h->a, b = h->b, p0 = h->p0;
  double *u = p->u, *xl = p->xl, *xr = p->xr, *pm = p->pm;
  for (int j = 0; j < nstrip; ++j) {
    double t = -1.0 + (j + 0.5) * (2.0 / nstrip);
    double f = sqrt((1.0 - t) * (1.0 + t));
    u[j] = u0 + t * b;
    xl[j] = x0 - a * f;
    xr[j] = x0 + a * f;
    pm[j] = p0 * f;
  }
  return WR_OK;
}
