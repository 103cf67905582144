/* conicity.c -- equivalent conicity from a rolling-radius-difference table,
 * by the definition of EN 15302:2008+A1:2010 ([EN15302] sec. 3 and 6): the conicity of
 * the coned wheelset whose kinematic (Klingel) oscillation has the same
 * wavelength as that of the real wheelset at the same amplitude.
 *
 * The kinematic oscillation of a free wheelset ([Klingel1883]; [Iwnicki2003] eq. (3))
 * with the lateral position y as a function of the distance x travelled obeys
 *     y'' = -f(y) / (2 r0 e0),     f = r_right - r_left = -delta_r     (C1)
 * (e0 half the distance between the contact points).  For a cone
 * f = 2 tan(gamma) y and the wavelength is lambda = 2 pi sqrt(r0 e0 / tan gamma),
 * so a wheelset oscillating with wavelength lambda has
 *     tan gamma_e = (2 pi)^2 r0 e0 / lambda^2 ;                        (C2)
 * r0 e0 cancels between (C1) and (C2), so it is set to 1/2 here.
 * (C1) is conservative with potential V(y) = int_0^y f; between the turning
 * points y1 < 0 < y2 (V(y1) = V(y2), amplitude (y2 - y1)/2) the half period is
 *     lambda/2 = int_{y1}^{y2} dy / sqrt(2 (V(y2) - V(y)))                (C3)
 * whose end singularities the substitution y = m + A sin(t) removes
 * (m = (y1 + y2)/2, A = (y2 - y1)/2): the integrand becomes bounded and is
 * integrated by GSL's adaptive Gauss-Kronrod (QAG).  f is the table's
 * piecewise-linear interpolation, so V is piecewise quadratic and exact.
 *
 * The linear regression method (EN 15302 sec. 6, the standard's simpler
 * alternative) fits delta_r = c0 + c1 y by least squares over [-amp, amp]:
 *     tan gamma_e = -c1 / 2,  c1 = int y (-f) dy / int y^2 dy            (C4)
 * (the symmetric interval makes y and 1 orthogonal).  Weighting the fit by the
 * dwell density of a sinusoid, 1/sqrt(amp^2 - y^2), would instead give the
 * harmonic linearisation, which is close to (C3). */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <math.h>
#include <stdlib.h>

#include "core/internal.h"
#include "wheelrail/geometry.h"

/* GSL's error handler is the application's (geometry.h): this file checks
 * GSL's return codes and never swaps the process-wide handler. */
enum {
  QAG_LIMIT = 1000, /* subintervals of the adaptive Gauss-Kronrod integration */
  BISECT_MAX = 200  /* bisection steps for a turning point */
};
static const double QAG_EPSREL = 1e-10; /* relative accuracy of the half period */
static const double BISECT_TOL = 1e-15; /* width of a turning point's bracket [m] */
static const double AMP_TOL = 1e-9;     /* the amplitude reached by the turning points [m] */

typedef struct table {
  const double *y, *f; /* f = -delta_r */
  double *V;           /* V at the knots, V(0) = 0 */
  size_t n;
} table;

static size_t find(const table *t, double y) {
  size_t lo = 0, hi = t->n - 1;
  if (y <= t->y[0]) {
    return 0;
  }
  if (y >= t->y[hi]) {
    return hi - 1;
  }
  while (hi - lo > 1) {
    size_t mid = (lo + hi) / 2;
    if (t->y[mid] <= y) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo;
}

/* V(y) = int_0^y f, exact for the piecewise-linear f. */
static double potential(const table *t, double y) {
  size_t i = find(t, y);
  double h = y - t->y[i];
  double slope = (t->f[i + 1] - t->f[i]) / (t->y[i + 1] - t->y[i]);
  return t->V[i] + h * (t->f[i] + 0.5 * slope * h);
}

typedef struct qctx {
  const table *t;
  double y1, y2, m, A;
} qctx;

/* int_a^b f for a < b, exact for the piecewise-linear f, summed piece by piece
 * so that short intervals near a turning point keep their relative accuracy
 * (V(b) - V(a) would cancel to rounding noise there). */
static double integral(const table *t, double a, double b) {
  double sum = 0.0;
  size_t i = find(t, a);
  double x0 = a;
  while (x0 < b) {
    double x1 = (i + 1 < t->n - 1 && t->y[i + 1] < b) ? t->y[i + 1] : b;
    double slope = (t->f[i + 1] - t->f[i]) / (t->y[i + 1] - t->y[i]);
    double f0 = t->f[i] + slope * (x0 - t->y[i]), f1 = t->f[i] + slope * (x1 - t->y[i]);
    sum += 0.5 * (f0 + f1) * (x1 - x0);
    if (x1 >= b) {
      break;
    }
    x0 = x1;
    ++i;
  }
  return sum;
}

/* Integrand of (C3) after y = m + A sin(u): A cos u / sqrt(2 (V2 - V(y))).
 * Near the turning points the distance to them is A cos^2 u / (1 -+ sin u)
 * (no cancellation) and V2 - V(y) the integral of f from there. */
static double integrand(double u, void *vp) {
  const qctx *q = vp;
  double su = sin(u), c = cos(u);
  if (c <= 0.0) {
    c = 0.0;
  }
  double d;
  if (su >= 0.0) {
    double dist = q->A * c * c / (1.0 + su); /* y2 - y */
    d = integral(q->t, q->y2 - dist, q->y2);
  } else {
    double dist = q->A * c * c / (1.0 - su); /* y - y1 */
    d = -integral(q->t, q->y1, q->y1 + dist);
  }
  if (!(d > 0.0)) {
    /* at a turning point: the integrand's limit there is sqrt(A / |f|) */
    double fy = fabs(q->t->f[find(q->t, su >= 0.0 ? q->y2 : q->y1)]);
    return fy > 0.0 ? sqrt(q->A / fy) : 0.0;
  }
  return q->A * c / sqrt(2.0 * d);
}

/* Turning point y1 < 0 with V(y1) = V2 (V decreasing on y < 0 for a restoring f). */
static int left_turn(const table *t, double V2, double *y1) {
  double a = t->y[0], b = 0.0;
  if (potential(t, a) < V2) {
    return -1;
  }
  for (int it = 0; it < BISECT_MAX && b - a > BISECT_TOL; ++it) {
    double mid = 0.5 * (a + b);
    if (potential(t, mid) > V2) {
      a = mid;
    } else {
      b = mid;
    }
  }
  *y1 = 0.5 * (a + b);
  return 0;
}

/* int_{a}^{b} y f(y) dy for the piecewise-linear f, exact (Simpson per piece). */
static double moment(const table *t, double a, double b) {
  double sum = 0.0;
  size_t i = find(t, a);
  double x0 = a;
  while (x0 < b) {
    double x1 = i + 1 < t->n ? fmin(t->y[i + 1], b) : b;
    if (x1 <= x0) {
      ++i;
      if (i + 1 >= t->n) {
        break;
      }
      continue;
    }
    double slope = (t->f[i + 1] - t->f[i]) / (t->y[i + 1] - t->y[i]);
    double f0 = t->f[i] + slope * (x0 - t->y[i]), f1 = t->f[i] + slope * (x1 - t->y[i]);
    double xm = 0.5 * (x0 + x1), fm = 0.5 * (f0 + f1);
    sum += (x1 - x0) / 6.0 * (x0 * f0 + 4.0 * xm * fm + x1 * f1); /* exact for a quadratic */
    x0 = x1;
    ++i;
    if (i + 1 >= t->n) {
      break;
    }
  }
  return sum;
}

wr_status wr_conicity(wr_conicity_method method, const double *y, const double *dr, size_t n,
                      const double *amp, size_t namp, double *tan_gamma_e) {
  if (y == NULL || dr == NULL || (namp > 0 && (amp == NULL || tan_gamma_e == NULL))) {
    return WR_EINVAL;
  }
  for (size_t k = 0; k < namp; ++k) {
    tan_gamma_e[k] = NAN;
  }
  if (n < 3 || (method != WR_CONICITY_WAVELENGTH && method != WR_CONICITY_REGRESSION)) {
    return WR_EDOM;
  }
  for (size_t i = 0; i < n; ++i) {
    if (!isfinite(y[i]) || !isfinite(dr[i]) || (i > 0 && !(y[i] > y[i - 1]))) {
      return WR_EDOM;
    }
  }
  if (!(y[0] < 0.0 && y[n - 1] > 0.0)) {
    return WR_ERANGE;
  }
  double *f = malloc(2 * n * sizeof *f);
  if (f == NULL) {
    return WR_ENOMEM;
  }
  double *V = f + n;
  for (size_t i = 0; i < n; ++i) {
    f[i] = -dr[i];
  }
  table t = {y, f, V, n};
  /* V at the knots, from the knot at or below y = 0 */
  size_t i0 = find(&t, 0.0);
  V[i0] = 0.0;
  {
    double h = -y[i0], slope = (f[i0 + 1] - f[i0]) / (y[i0 + 1] - y[i0]);
    V[i0] = -(h * (f[i0] + 0.5 * slope * h)); /* so that V(0) = 0 */
  }
  for (size_t i = i0 + 1; i < n; ++i) {
    V[i] = V[i - 1] + 0.5 * (f[i - 1] + f[i]) * (y[i] - y[i - 1]);
  }
  for (size_t i = i0; i-- > 0;) {
    V[i] = V[i + 1] - 0.5 * (f[i] + f[i + 1]) * (y[i + 1] - y[i]);
  }
  wr_status st = WR_OK;
  gsl_integration_workspace *ws = gsl_integration_workspace_alloc(QAG_LIMIT);
  if (ws == NULL) {
    free(f);
    return WR_ENOMEM;
  }
  for (size_t k = 0; k < namp && st == WR_OK; ++k) {
    double a = amp[k];
    if (!(a > 0.0)) {
      st = WR_EDOM;
      break;
    }
    if (method == WR_CONICITY_REGRESSION) {
      if (-a < y[0] || a > y[n - 1]) {
        st = WR_ERANGE;
        break;
      }
      double c1 = moment(&t, -a, a) / (2.0 * a * a * a / 3.0); /* slope of f = -delta_r */
      tan_gamma_e[k] = 0.5 * c1;
      continue;
    }
    /* the right turning point y2 such that (y2 - y1(y2)) / 2 = a: bisection
     * on y2 (the amplitude grows with y2 when f is restoring) */
    double lo = 0.0, hi = y[n - 1], y1 = 0.0, y2 = a;
    int ok = 1;
    for (int it = 0; it < BISECT_MAX && hi - lo > BISECT_TOL; ++it) {
      y2 = 0.5 * (lo + hi);
      double V2 = potential(&t, y2);
      if (!(V2 > 0.0) || left_turn(&t, V2, &y1) != 0) {
        /* not restoring, or the table ends before the left turning point */
        if (!(V2 > 0.0)) {
          lo = y2;
          continue;
        }
        hi = y2;
        continue;
      }
      if (0.5 * (y2 - y1) < a) {
        lo = y2;
      } else {
        hi = y2;
      }
    }
    double V2 = potential(&t, y2);
    if (!(V2 > 0.0) || left_turn(&t, V2, &y1) != 0 || fabs(0.5 * (y2 - y1) - a) > AMP_TOL) {
      ok = 0;
    }
    if (!ok) {
      /* either the table is too short or the motion is not oscillatory */
      int restoring = potential(&t, 0.5 * y[n - 1]) > 0.0 && potential(&t, 0.5 * y[0]) > 0.0;
      st = restoring ? WR_ERANGE : WR_ENOCONV;
      break;
    }
    qctx q = {&t, y1, y2, 0.5 * (y1 + y2), 0.5 * (y2 - y1)};
    gsl_function F = {integrand, &q};
    double half, abserr;
    int rc = gsl_integration_qag(&F, -0.5 * WR_PI, 0.5 * WR_PI, 0.0, QAG_EPSREL, QAG_LIMIT,
                                 GSL_INTEG_GAUSS21, ws, &half, &abserr);
    /* GSL_EROUND: the requested accuracy is beyond rounding, the value is good */
    if (rc != GSL_SUCCESS && rc != GSL_EROUND) {
      st = WR_ENOCONV;
      break;
    }
    double lambda = 2.0 * half;
    /* (C2) with r0 e0 = 1/2 as in (C1) */
    tan_gamma_e[k] = 4.0 * WR_PI * WR_PI * 0.5 / (lambda * lambda);
  }
  gsl_integration_workspace_free(ws);
  free(f);
  return st;
}
