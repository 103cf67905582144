/* wheelrail/hertz.h -- Hertz theory of an elliptic contact patch.
 *
 * Two bodies whose undeformed gap near the first point of contact is
 *     h(x, u) = A x^2 + B u^2,     A, B > 0  [1/m]
 * (x rolling direction, u lateral; A, B are half the principal relative
 * curvatures) pressed together by fn touch on an ellipse with semi-axes a
 * (along x) and b (along u) under the pressure p0 sqrt(1 - x^2/a^2 - u^2/b^2).
 *
 * Ref: H. Hertz (1882); K.L. Johnson, Contact Mechanics (1985) sec. 4.2,
 * eqs (3.64), (4.37)-(4.41); the Carlson forms used here follow from
 * K - E = (e^2/3) R_D(0, 1-e^2, 1), K = R_F(0, 1-e^2, 1) (B.C. Carlson,
 * Numer. Math. 33 (1979) 1-16; DLMF 19.25.1).  With g = b/a:
 *     B/A   = R_D(0, 1, g^2) / R_D(0, g^2, 1)                (shape, solved for g)
 *     a^3   = fn R_D(0, g^2, 1) / (2 pi E* A)
 *     delta = 3 fn R_F(0, 1, g^2) / (2 pi E* a)
 *     p0    = 3 fn / (2 pi a b)
 * These are the classical elliptic-integral formulas of Johnson (4.39)-(4.41)
 * written without the 0/0 of K - E at the circle and without a table.
 * docs/normal.md derives them.  SI units.  Reentrant, no allocation.
 *
 * Usage:
 *   wr_hertz h;
 *   wr_hertz_solve(A, B, fn, mat.estar, &h);        // a, b, p0, delta, ...
 *   // many forces on the same curvatures (load iterations): solve the shape once
 *   wr_hertz_shape sh;  wr_hertz_shape_solve(A, B, &sh);
 *   wr_hertz_solve_shape(&sh, A, fn, mat.estar, &h);  // ~20 ns */
#ifndef WHEELRAIL_HERTZ_H
#define WHEELRAIL_HERTZ_H

#include "wheelrail/contact.h"
#include "wheelrail/status.h"

/* The part of a Hertz solution that depends only on the ratio B/A: the
 * eccentricity solve.  Cache it when the curvatures stay and the load changes. */
typedef struct wr_hertz_shape {
  double ratio;    /* B / A [-] */
  double g;        /* b / a [-] */
  double rd_x;     /* R_D(0, g^2, 1) */
  double rd_u;     /* R_D(0, 1, g^2) */
  double rf;       /* R_F(0, 1, g^2) */
  double lambda_x; /* A a^2 / delta [-]: longitudinal semi-axis against the rigid overlap */
  double lambda_u; /* B b^2 / delta [-]: lateral counterpart (both 1/2 for a circle) */
  double phi;      /* (p0 / a) / (E* A) = 3 / (g R_D(0, g^2, 1)) [-] (4/pi for a circle) */
  double dlambda_x, dlambda_u, dphi; /* their derivatives with respect to ratio; NaN until
                                        wr_hertz_shape_derivatives fills them */
  double dlnr_dlng; /* d ln(B/A) / d ln(g) at this shape (warm starts); NaN when unknown */
} wr_hertz_shape;

/* A Hertz solution. */
typedef struct wr_hertz {
  double A, B;      /* curvature coefficients of the gap [1/m] */
  double fn;        /* normal force [N] */
  double a, b;      /* semi-axes along x and u [m] */
  double p0;        /* maximum pressure [Pa] */
  double delta;     /* approach (interpenetration of the undeformed surfaces) [m] */
  double area;      /* pi a b [m^2] */
  double k;         /* load-approach coefficient: fn = k delta^1.5 [N/m^1.5] */
  double stiffness; /* d fn / d delta = 1.5 k delta^0.5 = 1.5 fn / delta [N/m] */
  double g;         /* b / a [-] */
  double e;         /* eccentricity sqrt(1 - (minor/major)^2) [-] */
} wr_hertz;

/* Largest |ln(b/a)| solved: beyond this the ellipse ratio exceeds 1e17 and
 * wr_hertz_shape_solve returns WR_ERANGE. */
#define WR_HERTZ_MAX_LOG_RATIO 40.0

/* The shape (b/a and the integrals) for curvature coefficients A, B [1/m].
 * A == B gives the circle exactly (g = 1, no 0/0).  Returns WR_EDOM for
 * non-finite input, WR_ENOTHERTZ when A <= 0 or B <= 0, WR_ERANGE when the
 * ratio is beyond WR_HERTZ_MAX_LOG_RATIO; fields NaN on error. */
wr_status wr_hertz_shape_solve(double A, double B, wr_hertz_shape *s);

/* Warm start: *s holds a previous shape (or NaN fields after
 * wr_hertz_shape_invalidate); it is replaced by the shape of B/A.  The same
 * ratio (to 1e-13 relative) returns at once (a hit); a nearby ratio starts the solve
 * from the previous b/a and its integrals (a change below ~1e-6 costs no integral).
 * Agrees with a fresh wr_hertz_shape_solve to ~1e-14.  Errors as wr_hertz_shape_solve. */
wr_status wr_hertz_shape_update(double A, double B, wr_hertz_shape *s);

/* Mark a shape as empty (all NaN) so that wr_hertz_shape_update solves afresh. */
void wr_hertz_shape_invalidate(wr_hertz_shape *s);

/* Fill the derivatives of lambda_x, lambda_u, phi with respect to B/A (exact,
 * from the shape's integrals: no further integral; kept once filled).  WR_EDOM
 * for an empty shape. */
wr_status wr_hertz_shape_derivatives(wr_hertz_shape *s);

/* The shape of a given ratio g = b/a > 0 directly (no root solve; ratio is
 * then the B/A that g belongs to).  WR_EDOM unless exp(-MAX) <= g <= exp(MAX). */
wr_status wr_hertz_shape_g(double g, wr_hertz_shape *s);

/* Hertz patch for curvatures A, B [1/m], force fn >= 0 [N] and contact modulus
 * estar > 0 [Pa] (wr_material.estar).  fn == 0 gives a = b = p0 = delta = 0
 * with k and g valid.  Errors as wr_hertz_shape_solve, plus WR_EDOM for fn < 0
 * or estar <= 0; all fields NaN on error. */
wr_status wr_hertz_solve(double A, double B, double fn, double estar, wr_hertz *out);

/* The same with a precomputed shape s (from wr_hertz_shape_solve on the same
 * ratio B/A; B is taken as A * s->ratio). */
wr_status wr_hertz_solve_shape(const wr_hertz_shape *s, double A, double fn, double estar,
                               wr_hertz *out);

/* The inverse problem: approach delta >= 0 [m] prescribed, fn = k delta^1.5. */
wr_status wr_hertz_solve_approach(double A, double B, double delta, double estar, wr_hertz *out);

/* The classical coefficients: major semi-axis m c, minor n c with
 * c = [3 fn / (4 E* (A + B))]^(1/3) and cos(theta) = |B - A| / (A + B),
 * theta in (0, pi/2] [rad] (pi/2: circle, m = n = 1).  WR_EDOM (NaN) otherwise. */
wr_status wr_hertz_mn(double theta, double *m, double *n);

/* Describe a Hertz solution as a wr_patch with nstrip (1 .. p->cap)
 * strips of width 2b/nstrip across the ellipse centred at (x0, u0) [m]: strip
 * j at u_j has half length a sqrt(1 - t^2) and pm = p0 sqrt(1 - t^2),
 * t = (u_j - u0)/b.  fn, area, p0 are the exact Hertz values (not the strip
 * sums).  fn == 0 gives an empty patch (nstrip = 0).  WR_EDOM on bad input,
 * WR_ERANGE when nstrip > p->cap (patch NaN). */
wr_status wr_hertz_fill_patch(const wr_hertz *h, int nstrip, double u0, double x0, wr_patch *p);

#endif
