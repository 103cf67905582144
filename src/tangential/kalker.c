/* kalker.c -- Kalker's linear theory of rolling contact: the creep
 * coefficients C11, C22, C23, C33 and the linear creep-force law.
 *
 * Ref: [Kalker1990] Table E.3 (values as embedded in CONTACT's routine linrol:
 * [CONTACT]), and for g < 0.1 the asymptotic expressions of
 * Kalker's thesis ([Kalker1967]), with Lambda = ln(16/g^2):
 *
 *   a << b (g = a/b):  C11 = pi^2/(4(1-nu)),  C22 = pi^2/4,
 *                      C23 = pi sqrt(g)/(3(1-nu)) [1 + nu(Lambda/2 + ln 4 - 5)],
 *                      C33 = pi^2/(16(1-nu) g);
 *   a >> b (g = b/a):  C11 = 2pi/((Lambda - 2nu) g) [1 + (3 - ln 4)/(Lambda - 2nu)],
 *                      C22 = 2pi/(D g) [1 + (1-nu)(3 - ln 4)/D],  D = (1-nu)Lambda + 2nu,
 *                      C23 = 2pi/(3 g^1.5 ((1-nu)Lambda - 2 + 4nu)).
 *
 * The leading terms of C11, C22, C33 (a << b) and of C23 (a >> b) follow from
 * strip / slender-body arguments (docs/tangential.md); at g = 0.1 the
 * expressions are within 0.5-6 % of the table.  For C33 with a >> b no
 * asymptotic expression is used: it tends to a finite limit, and we
 * extrapolate the table linearly in g from g = 0.2 and 0.1.
 *
 * Interpolation (as linrol): linear in g within the table at each of the three
 * tabulated nu, then the parabola through the three values of 1/C at
 * nu = 0, 0.25, 0.5.  Below g = 0.1:  C(g) = C_as(g) [1 + (r - 1) g/0.1],
 * r = C_tab(0.1)/C_as(0.1): continuous at g = 0.1 and asymptotically exact.
 *
 * Invariants: the coefficients are positive; at table points (nu = 0, 0.25,
 * 0.5, tabulated g) they equal the table exactly. */
#include <math.h>
#include <stddef.h>

#include "core/internal.h"
#include "tangential/tangential_internal.h"
#include "wheelrail/creep.h"

#define NG 10
#define GMIN 0.1

/* tab[side][k][ig][inu]: side 0 a <= b (g = a/b), side 1 a > b (g = b/a);
 * k = C11, C22, C23, C33; ig: g = 0.1 (ig = 0) .. 1.0 (ig = 9). */
/* clang-format off */
static const double tab[2][4][NG][3] = {
    {/* a <= b */
     {{2.51, 3.31, 4.85}, {2.59, 3.37, 4.81}, {2.68, 3.44, 4.80}, {2.78, 3.53, 4.82},
      {2.88, 3.62, 4.83}, {2.98, 3.72, 4.91}, {3.09, 3.81, 4.97}, {3.19, 3.91, 5.05},
      {3.29, 4.01, 5.12}, {3.40, 4.12, 5.20}},
     {{2.51, 2.52, 2.53}, {2.59, 2.63, 2.66}, {2.68, 2.75, 2.81}, {2.78, 2.88, 2.98},
      {2.88, 3.01, 3.14}, {2.98, 3.14, 3.31}, {3.09, 3.28, 3.48}, {3.19, 3.41, 3.65},
      {3.29, 3.54, 3.82}, {3.40, 3.67, 3.98}},
     {{.334, .473, .731}, {.483, .603, .809}, {.607, .715, .889}, {.720, .823, .977},
      {.827, .929, 1.07}, {.930, 1.03, 1.18}, {1.03, 1.14, 1.29}, {1.13, 1.25, 1.40},
      {1.23, 1.36, 1.51}, {1.33, 1.47, 1.63}},
     {{6.42, 8.28, 11.7}, {3.46, 4.27, 5.66}, {2.49, 2.96, 3.72}, {2.02, 2.32, 2.77},
      {1.74, 1.93, 2.22}, {1.56, 1.68, 1.86}, {1.43, 1.50, 1.60}, {1.34, 1.37, 1.42},
      {1.27, 1.27, 1.27}, {1.21, 1.19, 1.16}}},
    {/* a > b, g = b/a = 0.1 .. 0.9, then g = 1 (same as the a <= b row) */
     {{10.7, 11.7, 12.9}, {6.96, 7.78, 8.82}, {5.57, 6.34, 7.34}, {4.84, 5.57, 6.57},
      {4.37, 5.10, 6.11}, {4.06, 4.78, 5.80}, {3.82, 4.54, 5.58}, {3.65, 4.36, 5.42},
      {3.51, 4.22, 5.30}, {3.40, 4.12, 5.20}},
     {{10.7, 12.8, 16.0}, {6.96, 8.14, 9.79}, {5.57, 6.40, 7.51}, {4.84, 5.48, 6.31},
      {4.37, 4.90, 5.56}, {4.06, 4.50, 5.04}, {3.82, 4.21, 4.67}, {3.65, 3.99, 4.39},
      {3.51, 3.81, 4.16}, {3.40, 3.67, 3.98}},
     {{12.2, 14.6, 18.0}, {5.72, 6.63, 7.89}, {3.79, 4.32, 5.01}, {2.88, 3.24, 3.70},
      {2.35, 2.62, 2.96}, {2.01, 2.23, 2.50}, {1.76, 1.95, 2.18}, {1.58, 1.75, 1.94},
      {1.44, 1.59, 1.77}, {1.33, 1.47, 1.63}},
     {{.795, .526, .228}, {.828, .601, .341}, {.868, .674, .446}, {.912, .747, .549},
      {.958, .819, .650}, {1.01, .892, .751}, {1.05, .965, .852}, {1.10, 1.04, .954},
      {1.16, 1.11, 1.06}, {1.21, 1.19, 1.16}}}};
/* clang-format on */

/* Parabola in nu through the values 1/C at nu = 0, 0.25, 0.5 (Lagrange). */
static double nu_parabola(const double c[3], double nu) {
  double l0 = (nu - 0.25) * (nu - 0.5) / 0.125;
  double l1 = -nu * (nu - 0.5) / 0.0625;
  double l2 = nu * (nu - 0.25) / 0.125;
  return 1.0 / (l0 / c[0] + l1 / c[1] + l2 / c[2]);
}

/* Table value of coefficient k on a side at g in [0.1, 1]: linear in g at
 * each tabulated nu, then the nu parabola. */
static double table_value(int side, int k, double g, double nu) {
  double t = (g - GMIN) / 0.1;
  int i = (int)floor(t);
  if (i < 0) {
    i = 0;
  }
  if (i > NG - 2) {
    i = NG - 2;
  }
  double w = t - i, c[3];
  for (int n = 0; n < 3; ++n) {
    c[n] = (1.0 - w) * tab[side][k][i][n] + w * tab[side][k][i + 1][n];
  }
  return nu_parabola(c, nu);
}

/* Kalker's asymptotic expressions (see the file comment); k = 0..3.
 * Returns NaN for C33 with a > b (no expression used there). */
static double asymptote(int side, int k, double g, double nu) {
  const double pi = WR_PI, ln4 = log(4.0), lam = log(16.0 / (g * g));
  if (side == 0) {
    switch (k) {
      case 0:
        return pi * pi / (4.0 * (1.0 - nu));
      case 1:
        return pi * pi / 4.0;
      case 2:
        return pi * sqrt(g) / (3.0 * (1.0 - nu)) * (1.0 + nu * (0.5 * lam + ln4 - 5.0));
      default:
        return pi * pi / (16.0 * (1.0 - nu) * g);
    }
  }
  switch (k) {
    case 0: {
      double d = lam - 2.0 * nu;
      return 2.0 * pi / (d * g) * (1.0 + (3.0 - ln4) / d);
    }
    case 1: {
      double d = (1.0 - nu) * lam + 2.0 * nu;
      return 2.0 * pi / (d * g) * (1.0 + (1.0 - nu) * (3.0 - ln4) / d);
    }
    case 2:
      return 2.0 * pi / (3.0 * g * sqrt(g) * ((1.0 - nu) * lam - 2.0 + 4.0 * nu));
    default:
      return NAN;
  }
}

static double coefficient(int side, int k, double g, double nu) {
  if (g >= GMIN) {
    return table_value(side, k, g, nu);
  }
  if (side == 1 && k == 3) {
    /* C33, a >> b: linear extrapolation from g = 0.2, 0.1 at each nu. */
    double c[3];
    for (int n = 0; n < 3; ++n) {
      double c1 = tab[1][3][0][n], c2 = tab[1][3][1][n];
      c[n] = c1 + (g - GMIN) / 0.1 * (c2 - c1);
    }
    return nu_parabola(c, nu);
  }
  double r = table_value(side, k, GMIN, nu) / asymptote(side, k, GMIN, nu);
  return asymptote(side, k, g, nu) * (1.0 + (r - 1.0) * g / GMIN);
}

wr_status wr_kalker_coef_eval(double a, double b, double nu, wr_kalker_coef *out) {
  if (out == NULL) {
    return WR_EINVAL;
  }
  out->c11 = out->c22 = out->c23 = out->c33 = NAN;
  if (!(a > 0.0) || !(b > 0.0) || !isfinite(a) || !isfinite(b) || !isfinite(nu)) {
    return WR_EDOM;
  }
  if (!(nu >= 0.0 && nu <= 0.5)) {
    return WR_ERANGE;
  }
  int side = a <= b ? 0 : 1;
  double g = side == 0 ? a / b : b / a;
  out->c11 = coefficient(side, 0, g, nu);
  out->c22 = coefficient(side, 1, g, nu);
  out->c23 = coefficient(side, 2, g, nu);
  out->c33 = coefficient(side, 3, g, nu);
  return WR_OK;
}

wr_status wr_tang_check_material(const wr_material *m) {
  if (!(m->G > 0.0) || !isfinite(m->G) || !isfinite(m->nu)) {
    return WR_EDOM;
  }
  return WR_OK;
}

int wr_tang_creepage_ok(const wr_creepage *c) {
  return isfinite(c->xi) && isfinite(c->eta) && isfinite(c->phi);
}

void wr_tang_force_nan(wr_creep_force *out) {
  if (out != NULL) {
    out->fx = out->fy = out->mz = NAN;
  }
}

void wr_tang_linear_eval(double a, double b, double G, const wr_kalker_coef *k,
                         const wr_creepage *c, wr_creep_force *out) {
  double ab = a * b, gab = G * ab, gab15 = gab * sqrt(ab), gab2 = gab * ab;
  out->fx = -gab * k->c11 * c->xi;
  out->fy = -gab * k->c22 * c->eta - gab15 * k->c23 * c->phi;
  out->mz = gab15 * k->c23 * c->eta - gab2 * k->c33 * c->phi;
}

wr_status wr_creep_linear(double a, double b, const wr_material *m, const wr_creepage *c,
                          wr_creep_force *out) {
  if (out == NULL) {
    return WR_EINVAL;
  }
  wr_tang_force_nan(out);
  if (m == NULL || c == NULL) {
    return WR_EINVAL;
  }
  wr_status s = wr_tang_check_material(m);
  if (s != WR_OK || !wr_tang_creepage_ok(c)) {
    return WR_EDOM;
  }
  wr_kalker_coef k;
  s = wr_kalker_coef_eval(a, b, m->nu, &k);
  if (s != WR_OK) {
    return s;
  }
  wr_tang_linear_eval(a, b, m->G, &k, c, out);
  return WR_OK;
}
