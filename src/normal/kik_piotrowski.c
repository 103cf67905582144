/* kik_piotrowski.c -- the Kik-Piotrowski non-Hertzian normal contact on a
 * strip gap (wheelrail/normal.h: wr_normal_kik_piotrowski).
 *
 * Refs: W. Kik, J. Piotrowski, "A fast, approximate method to calculate normal
 * load at contact between wheel and rail and creep forces during rolling",
 * 2nd Mini-Conference on Contact Mechanics and Wear of Rail/Wheel Systems,
 * Budapest (1996); J. Piotrowski, W. Kik, "A simplified model of wheel/rail
 * contact mechanics for non-Hertzian problems and its application in rail
 * vehicle dynamic simulations", VSD 46(1-2) (2008) 27-48.
 *
 * Equations (gap g_j = h_j - shift, A_j = ax_j):
 *  (1) approach delta = -min g at (x0, u0) = (xc_{j0}, parabola vertex);
 *  (2) virtual penetration: the area is the overlap of the surfaces brought
 *      together by eps delta only, eps = 0.55 (2008 paper):
 *      d_j = eps delta - (g_j + delta),  l_j = sqrt(d_j / A_j)   (d_j > 0);
 *  (3) pressure p(x, u) = C sqrt(l_j^2 - (x - xc_j)^2) on strip j (semi-elliptic
 *      along x, pm_j = C l_j), p0 = C l(u0);
 *  (4) C from the elastic condition at the point of maximum penetration: the
 *      Boussinesq displacement there equals the approach,
 *      (1/(pi E*)) int int p / r dA = delta  ->  C = pi E* delta / I,
 *      I = int int sqrt(l(u)^2 - (x - xc)^2) / sqrt((x - x0)^2 + (u - u0)^2) dA;
 *  (5) fn = (pi/2) C sum_j l_j^2 du.
 * On a circular quadratic gap with eps = 1/2 this is Hertz exactly (area a^2 =
 * R delta, p = (p0/a) sqrt(a^2 - r^2), w(0) = pi p0 a /(2 E*) = delta); for
 * eps = 0.55 and elliptic gaps it approximates Hertz (tests: area within a few
 * per cent for a/b in 0.3 .. 3).
 *
 * The integral I (the costly part) is summed strip by strip, W_j over
 * u in [u_j - du/2, u_j + du/2], t = x - xc_j in [-l_j, l_j], X_j = xc_j - x0:
 *  - far strips (|u_j - u0| >= 2.5 du and 3 l_j < 125 |u_j - u0|): midpoint
 *    in u with its second-order correction (du^2/24) d^2/du^2 (1/r),
 *    Gauss-Chebyshev of the second kind in t with N = 3 + 3 l/|u_j - u0| nodes
 *    (4 .. 128): the kernel's complex singularity lies |u_j - u0| from the
 *    real axis, the error falls like exp(-2 N |u_j - u0| / l);
 *  - middle strips (far, but 3 l_j > 36 |u_j - u0|: long strips close to u0,
 *    where Gauss-Chebyshev would need many nodes): midpoint in u with its
 *    correction as above, and in x the splitting of the near strips below with
 *    int dt / r = asinh((X + l)/|v|) - asinh((X - l)/|v|) exactly;
 *  - near strips (including the one at u0, where 1/r is singular): the density
 *    value c = sqrt(l^2 - X^2) at the closest x is integrated exactly over the
 *    strip's rectangle (int int dx du / r = x asinh(u/|x|) + u asinh(x/|u|) at
 *    the corners), and the bounded rest (sqrt(l^2 - t^2) - c)/r by Gauss-Legendre
 *    (24 in t = l sin(theta), 4 in u on each side of u0).
 * The tests compare I with a brute-force adaptive integration (1e-4).
 *
 * Stiffness: fn = pi E* delta S / I with S = (pi/2) sum l_j^2 du, so
 * d fn/d shift = fn (1/delta + S'/S - I'/I) with dl_j/d shift = eps/(2 A_j l_j)
 * and dW_j/dl_j by differentiating the same quadratures: the derivative of
 * the discrete model at a fixed set of strips in contact. */
#include <math.h>

#include "core/internal.h"
#include "normal/gauss_tables.h"
#include "normal/normal_internal.h"
#include "wheelrail/normal.h"

/* strips closer than this many du to u0 take the near-field quadrature */
#define KP_NEAR 2.5
#define KP_FAR_MAXNODES 128
/* beyond ~this many Gauss-Chebyshev nodes the middle-field rule is cheaper */
#define KP_MID_NODES 36

/* int_0^x int_0^y dx dy / sqrt(x^2 + y^2) = x asinh(y/|x|) + y asinh(x/|y|)
 * (odd in x and in y; 0 on the axes) */
static double rect_corner(double x, double y) {
  double f = 0.0;
  if (x != 0.0) {
    f += x * asinh(y / fabs(x));
  }
  if (y != 0.0) {
    f += y * asinh(x / fabs(y));
  }
  return f;
}

/* int_{x1}^{x2} int_{y1}^{y2} dx dy / sqrt(x^2 + y^2) */
static double rect_integral(double x1, double x2, double y1, double y2) {
  return rect_corner(x2, y2) - rect_corner(x1, y2) - rect_corner(x2, y1) + rect_corner(x1, y1);
}

/* Near-field W for a strip of half length l at offset X over v in [v1, v2],
 * and dW/dl by differentiating the same quadrature. */
static double w_near(double l, double X, double v1, double v2, double *dwdl) {
  double c = 0.0, dc = 0.0;
  if (fabs(X) < l) {
    c = sqrt((l - X) * (l + X));
    dc = l / c;
  }
  double x1 = X - l, x2 = X + l;
  double rect = rect_integral(x1, x2, v1, v2);
  double w = c * rect;
  /* d/dl of the rectangle = int dv / r at x2 and at x1 */
  double drect = 0.0;
  if (x2 != 0.0) {
    drect += asinh(v2 / fabs(x2)) - asinh(v1 / fabs(x2));
  }
  if (x1 != 0.0) {
    drect += asinh(v2 / fabs(x1)) - asinh(v1 / fabs(x1));
  }
  double dw = dc * rect + c * drect;
  /* the rest over v: split at 0 (the kernel's kink) when the strip straddles it;
   * for X == 0 the t-integrand is even: half the (symmetric) nodes, twice */
  const int nit = X == 0.0 ? 12 : 24;
  const double fac = X == 0.0 ? 2.0 : 1.0;
  double cuts[3] = {v1, v2, v2};
  int nseg = 1;
  if (v1 < 0.0 && v2 > 0.0) {
    cuts[1] = 0.0;
    nseg = 2;
  }
  for (int sgm = 0; sgm < nseg; ++sgm) {
    double a = cuts[sgm], b = cuts[sgm + 1];
    double hm = 0.5 * (b - a), vm = 0.5 * (a + b);
    for (int iv = 0; iv < 4; ++iv) {
      double v = vm + hm * wr_gl4_x[iv];
      double acc = 0.0, dacc = 0.0;
      for (int it = 0; it < nit; ++it) {
        /* theta = (pi/2) x_it, t = l sin(theta) */
        double ct = wr_gl24_cos[it], st = wr_gl24_sin[it];
        double xi = l * st + X;
        double ir = 1.0 / sqrt(xi * xi + v * v);
        double num = l * l * ct * ct - c * l * ct;
        double dnum = 2.0 * l * ct * ct - (dc * l + c) * ct;
        acc += wr_gl24_w[it] * num * ir;
        dacc += wr_gl24_w[it] * (dnum * ir - num * xi * st * ir * ir * ir);
      }
      w += hm * wr_gl4_w[iv] * acc * fac * 0.5 * WR_PI;
      dw += hm * wr_gl4_w[iv] * dacc * fac * 0.5 * WR_PI;
    }
  }
  *dwdl = dw;
  return w;
}

/* d^2/dv^2 asinh(a/v) for v > 0 (odd in a) */
static double asinh_d2(double a, double v) {
  double q = v * v + a * a;
  return a * (2.0 * v * v + a * a) / (v * v * q * sqrt(q));
}

/* Middle field W: midpoint in v at vc (|vc| > du/2) with its second-order
 * correction, and in x the near-field splitting: the density's value c at the
 * closest x times int dt / r exactly (asinh), the rest by 24-point
 * Gauss-Legendre in t = l sin(theta).  For long strips close to u0, where the
 * Gauss-Chebyshev rule of w_far would need many nodes. */
static double w_mid(double l, double X, double vc, double du, double *dwdl) {
  double c = 0.0, dc = 0.0;
  if (fabs(X) < l) {
    c = sqrt((l - X) * (l + X));
    dc = l / c;
  }
  const double av = fabs(vc), v2 = vc * vc, corr = du * du / 24.0;
  const double ap = X + l, am = X - l;
  double J0 = asinh(ap / av) - asinh(am / av);
  double J2 = asinh_d2(ap, av) - asinh_d2(am, av);
  double dJ0 = 1.0 / sqrt(ap * ap + v2) + 1.0 / sqrt(am * am + v2);
  double acc = 0.0, dacc = 0.0;
  const int nit = X == 0.0 ? 12 : 24; /* X == 0: even integrand, half the nodes twice */
  for (int it = 0; it < nit; ++it) {
    double ct = wr_gl24_cos[it], st = wr_gl24_sin[it];
    double xi = l * st + X;
    double ir = 1.0 / sqrt(xi * xi + v2), ir2 = ir * ir, ir3 = ir * ir2;
    double num = l * l * ct * ct - c * l * ct;
    double dnum = 2.0 * l * ct * ct - (dc * l + c) * ct;
    acc += wr_gl24_w[it] * num * (ir + corr * (3.0 * v2 * ir3 * ir2 - ir3));
    dacc += wr_gl24_w[it] * (dnum * ir - num * xi * st * ir3);
  }
  const double fac = X == 0.0 ? 2.0 : 1.0;
  *dwdl = du * (dc * J0 + c * dJ0 + fac * 0.5 * WR_PI * dacc);
  return du * (c * (J0 + corr * J2) + fac * 0.5 * WR_PI * acc);
}

/* Far-field W (midpoint in v at vc with its second-order correction) and dW/dl. */
static double w_far(double l, double X, double vc, double du, double *dwdl) {
  double av = fabs(vc);
  int nq = 3 + (int)ceil(3.0 * l / av);
  if (nq < 4) {
    nq = 4;
  }
  if (nq > KP_FAR_MAXNODES) {
    nq = KP_FAR_MAXNODES;
  }
  const double h = WR_PI / (nq + 1);
  /* nodes tau_k = cos(k h), k = 1..nq, symmetric (tau_{nq+1-k} = -tau_k):
   * the first half by the recurrence cos((k+4)h) = 2 cos(4h) cos(kh) -
   * cos((k-4)h) in four independent chains (the one-step recurrence is a
   * latency chain), mirrored; weights h sin^2(k h).  Then a loop without
   * loop-carried dependences (vectorised). */
  double tau[KP_FAR_MAXNODES + 4];
  const double c1 = wr_cos_pi_over[nq + 1], c2 = 2.0 * c1 * c1 - 1.0, c3 = 2.0 * c1 * c2 - c1;
  const double c4 = 2.0 * c2 * c2 - 1.0, two4 = 2.0 * c4;
  const int half = (nq + 1) / 2;
  double p0 = c3, p1 = c2, p2 = c1, p3 = 1.0; /* cos((k-4)h) for k = 1..4 */
  double q0 = c1, q1 = c2, q2 = c3, q3 = c4;  /* cos(kh) for k = 1..4 */
  for (int k = 0; k < half; k += 4) {
    tau[k] = q0;
    tau[k + 1] = q1;
    tau[k + 2] = q2;
    tau[k + 3] = q3;
    double n0 = two4 * q0 - p0, n1 = two4 * q1 - p1, n2 = two4 * q2 - p2, n3 = two4 * q3 - p3;
    p0 = q0;
    p1 = q1;
    p2 = q2;
    p3 = q3;
    q0 = n0;
    q1 = n1;
    q2 = n2;
    q3 = n3;
  }
  /* X == 0 (no lead/lag relative to the maximum): the integrand is even in t,
   * so the first half of the nodes counts twice (and the middle one once) */
  const int sym = X == 0.0;
  const int kend = sym ? nq / 2 : nq;
  if (!sym) {
    for (int k = half; k < nq; ++k) {
      tau[k] = -tau[nq - 1 - k];
    }
  }
  const double v2 = vc * vc, corr = du * du / 24.0;
  double sum = 0.0, dsum = 0.0;
  for (int k = 0; k < kend; ++k) {
    double t = tau[k];
    double wk = 1.0 - t * t;
    double xi = l * t + X;
    double ir = 1.0 / sqrt(xi * xi + v2), ir2 = ir * ir, ir3 = ir * ir2;
    sum += wk * (ir + corr * (3.0 * v2 * ir3 * ir2 - ir3));
    dsum -= wk * t * xi * ir3;
  }
  if (sym) {
    sum *= 2.0;
    dsum *= 2.0;
    if (nq & 1) { /* the middle node, tau = 0 */
      double ir = 1.0 / fabs(vc);
      sum += ir + corr * (3.0 * v2 * ir * ir * ir * ir * ir - ir * ir * ir);
    }
  }
  double w = h * du * l * l * sum;
  *dwdl = 2.0 * w / l + h * du * l * l * dsum;
  return w;
}

wr_status wr_normal_kik_piotrowski(const wr_strips *s, double shift, double estar, double eps,
                                   wr_patch *out) {
  wr_status st = wr_strips_check(s);
  if (st != WR_OK) {
    wr_patch_set_nan(out);
    return st;
  }
  return wr_normal_kik_piotrowski_trusted(s, shift, estar, eps, out);
}

wr_status wr_normal_kik_piotrowski_trusted(const wr_strips *s, double shift, double estar,
                                           double eps, wr_patch *out) {
  if (!isfinite(shift) || !(estar > 0.0) || !isfinite(estar) || !(eps > 0.0) || !(eps <= 1.0)) {
    wr_patch_set_nan(out);
    return WR_EDOM;
  }
  if (s->n > out->cap) {
    wr_patch_set_nan(out);
    return WR_ERANGE;
  }
  const int n = s->n;
  const double du = s->du;
  int j0;
  double gmin, u0;
  wr_gap_min(s, shift, &j0, &gmin, &u0);
  if (!(gmin < 0.0)) {
    wr_patch_set_empty(out, n, s->u, du);
    out->u_p0 = out->u_c = u0;
    out->x_p0 = out->x_c = s->xc[j0];
    return WR_NOCONTACT;
  }
  const double delta = -gmin, x0 = s->xc[j0];
  double *l = out->xr, *pm = out->pm; /* wr_patch_from_strips' input */
  double I = 0.0, dI = 0.0, S = 0.0, dS = 0.0;
  for (int j = 0; j < n; ++j) {
    double d = eps * delta - (s->h[j] - shift + delta);
    l[j] = 0.0;
    if (!(d > 0.0)) {
      continue;
    }
    if (!(s->ax[j] > 0.0)) {
      wr_patch_set_nan(out);
      return WR_ENOTHERTZ;
    }
    double lj = sqrt(d / s->ax[j]);
    l[j] = lj;
    double vc = s->u[j] - u0, X = s->xc[j] - x0, wj, dwdl;
    if (fabs(vc) < KP_NEAR * du) {
      wj = w_near(lj, X, vc - 0.5 * du, vc + 0.5 * du, &dwdl);
    } else if (3.0 * lj > KP_MID_NODES * fabs(vc)) {
      wj = w_mid(lj, X, vc, du, &dwdl);
    } else {
      wj = w_far(lj, X, vc, du, &dwdl);
    }
    I += wj;
    dI += dwdl * eps / (2.0 * s->ax[j] * lj);
    S += lj * lj;
    dS += eps / s->ax[j];
  }
  if (!(S > 0.0)) {
    /* reduced penetration between strips: fn = 0, continuous with first touch */
    wr_patch_set_empty(out, n, s->u, du);
    out->delta = delta;
    out->u_p0 = out->u_c = u0;
    out->x_p0 = out->x_c = x0;
    return WR_OK;
  }
  const double C = WR_PI * estar * delta / I;
  for (int j = 0; j < n; ++j) {
    pm[j] = C * l[j];
  }
  wr_patch_from_strips(s, out);
  int edge = 0;
  out->b = 0.5 * wr_gap_width(s, shift, -(1.0 - eps) * delta, &edge, NULL);
  out->delta = delta;
  out->elliptic = 0;
  out->stiffness = out->fn * (1.0 / delta + dS / S - dI / I);
  return edge ? WR_EDGE : WR_OK;
}
