/* influence.c -- influence coefficients of the half-space for piecewise
 * constant tractions on rectangular elements (Kalker 1990, sec. 5.1; Love 1929;
 * Johnson 1985, eqs (3.22)-(3.25) and (3.86)).
 *
 * A point force on the surface of the half-space (Boussinesq-Cerruti) moves the
 * surface point at offset (x, y), r = sqrt(x^2 + y^2), by
 *     normal force P:      u_z = (1 - nu^2) P / (pi E r)               (3.22)
 *     tangential force Q:  u_x = Q [(1 - nu)/r + nu x^2/r^3] / (2 pi G)
 *                          u_y = Q nu x y / r^3 / (2 pi G)              (3.86)
 * Two bodies of equal material loaded by equal and opposite tractions have
 * twice this displacement difference; with 1/E* = 2(1 - nu^2)/E the normal
 * kernel becomes 1/(pi E* r) and the tangential ones get 1/(pi G).  The
 * coupling of normal pressure and tangential displacement cancels for equal
 * materials (quasi-identity).
 *
 * Uniform traction on a rectangle: integrate the kernels over the element.
 * With the primitives F(s, t) = int_0^s int_0^t k, the integral over a
 * rectangle is a signed sum over its four corners.  For s, t > 0:
 *     1/r:      F = s asinh(t/s) + t asinh(s/t)   (Love's formula, Johnson 3.25)
 *     x^2/r^3:  F = t asinh(s/t)        (since d/dt (t/r) = s^2/r^3)
 *     y^2/r^3:  F = s asinh(t/s)
 *     x y/r^3:  F = -r                   (up to functions of s or t alone)
 * extended oddly in s and t for the even kernels (the kernels being even, the
 * primitive from 0 is odd in each variable) and evenly for x y/r^3.  Evaluated
 * this way the coefficients are exact; the corner sum loses about
 * log10(r/d) digits far from the element, which is harmless for the grids
 * (<= 4096 elements per direction) a workspace allows. */
#include "exact/influence.h"

#include <math.h>

#include "core/internal.h"

/* Odd extension of a primitive defined for s, t > 0. */
static double odd2(double s, double t, double v) {
  return ((s < 0.0) != (t < 0.0)) ? -v : v;
}

static void corner(double s, double t, double *f1, double *fxx, double *fyy, double *fxy) {
  double as = fabs(s), at = fabs(t);
  double r = hypot(s, t);
  double a = (as > 0.0 && at > 0.0) ? at * asinh(as / at) : 0.0; /* t asinh(s/t) */
  double b = (as > 0.0 && at > 0.0) ? as * asinh(at / as) : 0.0; /* s asinh(t/s) */
  *fxx = odd2(s, t, a);
  *fyy = odd2(s, t, b);
  *f1 = *fxx + *fyy;
  *fxy = -r;
}

void wr_infl_integrals(double X, double Y, double dx, double dy, wr_infl_int *out) {
  const double sx[2] = {X + 0.5 * dx, X - 0.5 * dx};
  const double sy[2] = {Y + 0.5 * dy, Y - 0.5 * dy};
  double i1 = 0.0, ixx = 0.0, iyy = 0.0, ixy = 0.0;
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) {
      double sign = (a == b) ? 1.0 : -1.0;
      double f1, fxx, fyy, fxy;
      corner(sx[a], sy[b], &f1, &fxx, &fyy, &fxy);
      i1 += sign * f1;
      ixx += sign * fxx;
      iyy += sign * fyy;
      ixy += sign * fxy;
    }
  }
  out->i1 = i1;
  out->ixx = ixx;
  out->iyy = iyy;
  out->ixy = ixy;
}

void wr_infl_eval(const wr_material *m, double X, double Y, double dx, double dy, wr_infl *out) {
  wr_infl_int I;
  wr_infl_integrals(X, Y, dx, dy, &I);
  double cz = 1.0 / (WR_PI * m->estar), ct = 1.0 / (WR_PI * m->G);
  out->zz = cz * I.i1;
  out->xx = ct * ((1.0 - m->nu) * I.i1 + m->nu * I.ixx);
  out->yy = ct * ((1.0 - m->nu) * I.i1 + m->nu * I.iyy);
  out->xy = ct * m->nu * I.ixy;
}

void wr_infl_table(const wr_material *m, int nk, int nl, double dx, double dy, double *zz,
                   double *xx, double *yy, double *xy, double *scratch) {
  wr_infl_table_x(m, 0.0, nk, nl, dx, dy, zz, xx, yy, xy, scratch);
}

void wr_infl_table_x(const wr_material *m, double x0, int nk, int nl, double dx, double dy,
                     double *zz, double *xx, double *yy, double *xy, double *scratch) {
  /* corner c, d at s = x0 + (c - 1/2) dx, t = (d - 1/2) dy; the element at
   * offset (k, l) has the corners c = k, k + 1 and d = l, l + 1. */
  const size_t w = (size_t)nk + 1, nc = w * ((size_t)nl + 1);
  double *f1 = scratch, *fxx = scratch + nc, *fyy = scratch + 2 * nc, *fxy = scratch + 3 * nc;
  for (int d = 0; d <= nl; ++d) {
    double t = (d - 0.5) * dy;
    for (int c = 0; c <= nk; ++c) {
      size_t i = (size_t)c + w * (size_t)d;
      corner(x0 + (c - 0.5) * dx, t, &f1[i], &fxx[i], &fyy[i], &fxy[i]);
    }
  }
  const double cz = 1.0 / (WR_PI * m->estar), ct = 1.0 / (WR_PI * m->G);
  for (int l = 0; l < nl; ++l) {
    for (int k = 0; k < nk; ++k) {
      /* same order of the corner sum as wr_infl_integrals: (s+, t+), (s+, t-),
       * (s-, t+), (s-, t-) with signs +, -, -, + */
      size_t pp = (size_t)(k + 1) + w * (size_t)(l + 1), pm = (size_t)(k + 1) + w * (size_t)l;
      size_t mp = (size_t)k + w * (size_t)(l + 1), mm = (size_t)k + w * (size_t)l;
      double i1 = 0.0, ixx = 0.0, iyy = 0.0, ixy = 0.0;
      i1 += f1[pp];
      i1 -= f1[pm];
      i1 -= f1[mp];
      i1 += f1[mm];
      ixx += fxx[pp];
      ixx -= fxx[pm];
      ixx -= fxx[mp];
      ixx += fxx[mm];
      iyy += fyy[pp];
      iyy -= fyy[pm];
      iyy -= fyy[mp];
      iyy += fyy[mm];
      ixy += fxy[pp];
      ixy -= fxy[pm];
      ixy -= fxy[mp];
      ixy += fxy[mm];
      size_t o = (size_t)k + (size_t)nk * (size_t)l;
      if (zz != NULL) {
        zz[o] = cz * i1;
      }
      xx[o] = ct * ((1.0 - m->nu) * i1 + m->nu * ixx);
      yy[o] = ct * ((1.0 - m->nu) * i1 + m->nu * iyy);
      xy[o] = ct * m->nu * ixy;
    }
  }
}
