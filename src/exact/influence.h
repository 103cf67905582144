/* exact/influence.h -- influence coefficients of uniform traction on a
 * rectangular element of the elastic half-space (private; shared by the exact
 * normal and tangential solvers).  See influence.c for the formulas. */
#ifndef WR_EXACT_INFLUENCE_H
#define WR_EXACT_INFLUENCE_H

#include "wheelrail/contact.h"

/* Integrals over the rectangle [X - dx/2, X + dx/2] x [Y - dy/2, Y + dy/2] of
 * the point-load kernels 1/r, x^2/r^3, y^2/r^3, x y/r^3 (r = |(x, y)|), i.e.
 * the response at offset (X, Y) from the centre of a loaded element [m]. */
typedef struct wr_infl_int {
  double i1, ixx, iyy, ixy;
} wr_infl_int;
void wr_infl_integrals(double X, double Y, double dx, double dy, wr_infl_int *out);

/* Combined (wheel + rail, quasi-identity) displacement difference per unit
 * uniform traction on an element centred at the origin, at offset (X, Y)
 * [m/Pa]: normal zz = I1 / (pi E*); tangential
 * xx = [(1 - nu) I1 + nu Ixx] / (pi G), yy likewise, xy = nu Ixy / (pi G). */
typedef struct wr_infl {
  double zz, xx, xy, yy;
} wr_infl;
void wr_infl_eval(const wr_material *m, double X, double Y, double dx, double dy, wr_infl *out);

/* The same coefficients for all offsets (k dx, l dy), 0 <= k < nk, 0 <= l < nl,
 * into the nk*nl tables zz, xx, yy, xy (k fastest).  Neighbouring elements share corners, so the
 * primitives are evaluated once on the (nk + 1) x (nl + 1) corner grid: a quarter of the asinh
 * calls of nk*nl calls of wr_infl_eval.  The other quadrants follow by symmetry: zz, xx, yy are
 * even in k and in l, xy is odd in each.  Equal to wr_infl_eval up to rounding (the corner
 * abscissae are formed as (c - 1/2) dx instead of k dx + dx/2).  scratch holds 4 (nk + 1) (nl + 1)
 * doubles. */
void wr_infl_table(const wr_material *m, int nk, int nl, double dx, double dy, double *zz,
                   double *xx, double *yy, double *xy, double *scratch);

/* The same at the offsets (x0 + k dx, l dy), 0 <= k < nk, 0 <= l < nl (no symmetry in k unless
 * x0 = 0: wr_infl_table is x0 = 0); zz may be NULL (not wanted).  Same scratch size. */
void wr_infl_table_x(const wr_material *m, double x0, int nk, int nl, double dx, double dy,
                     double *zz, double *xx, double *yy, double *xy, double *scratch);

#endif
