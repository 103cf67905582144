/* smooth.c -- smoothing of measured profiles by penalised cubic B-splines
 * (P-splines: P.H.C. Eilers & B.D. Marx, "Flexible smoothing with B-splines
 * and penalties", Statistical Science 11 (1996) 89-121, eqs (3)-(5)).
 *
 * y(s) and z(s) are each fitted by a cubic B-spline with uniform knots on
 * [0, L] (about knot_spacing apart), minimising
 *     sum_i (v_i - f(s_i))^2 + lambda * sum_k (c_{k+1} - 2 c_k + c_{k-1})^2 ,
 * with the second-difference penalty on the coefficients c (E&M eq. (3),
 * d = 2).  lambda = 0 is plain least squares; lambda -> infinity tends to a
 * straight line f = a + b s (second differences of the coefficients vanish
 * exactly for a linear function), i.e. to the least-squares line.
 * The parameter s is the chord length of the data.  (A second pass on the
 * chord length of the first fit, to remove the stretch that noise across
 * the curve adds to each chord, was tried: it changed the RMS error of the
 * test case in test_smooth.c by < 1 %, so it is not done.)
 *
 * The normal equations (B'B + lambda D'D) c = B'v (E&M eq. (5)) are banded:
 * a cubic has only 4 non-zero B-splines at any s, so B'B has 3 sub-diagonals,
 * and D'D (second differences) has 2.  They are assembled in GSL's symmetric
 * band storage (ncoef x 4) in O(n) and solved by banded Cholesky
 * (gsl_linalg_cholesky_band_*) in O(ncoef), one factorisation for both
 * coordinates.  The dense build (ncoef x ncoef, O(n ncoef^2) with full basis
 * rows) is kept only as the reference in tests/profile/test_smooth.c.
 *
 * Choice of lambda (docs/profiles.md): with m data points per knot interval
 * of length h, the fit behaves like a smoothing spline with weight
 * lambda h^4 / m on the integral of f''^2, which passes wavelengths longer than
 *     w_c = 2 pi h (lambda / m)^(1/4)
 * and damps shorter ones (gain 1 / (1 + (w_c / w)^4), 1/2 at w = w_c).
 *
 * The smoothed curve is returned sampled at the data's parameters, so the
 * point count and order are kept. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_vector.h>
#include <math.h>
#include <stdlib.h>

#include "profile/profile_internal.h"

enum { ORDER = 4, BAND = ORDER - 1 }; /* cubic B-splines; lower bandwidth of the system */

/* Equally spaced knots t_q = (q - 3) delta, q = 0 ... nbreak + 5, that run
 * three intervals past both ends of [0, L] (E&M sec. 2 and their appendix:
 * the difference penalty needs equidistant knots *including* the boundary
 * ones).  With the multiple end knots of a clamped B-spline basis (GSL's
 * gsl_bspline_knots_uniform), the coefficients of a straight line are not
 * equally spaced near the ends, so the penalty does not vanish for it: the
 * fit then bends near the ends and large lambda does not tend to a line.
 * ncoef = nbreak + 2 basis functions, B_i supported on [t_i, t_{i+4}]. */
typedef struct basis {
  size_t nbreak, ncoef;
  double L, delta;
} basis;

static double knot(const basis *b, long q) {
  return (double)(q - (ORDER - 1)) * b->delta;
}

/* The 4 non-zero cubic B-splines at x, B_{i0} ... B_{i0+3}: the Cox-de Boor
 * recurrence (C. de Boor, A Practical Guide to Splines, 1978, ch. X,
 * BSPLVB), in O(1) because the knot interval of a uniform knot vector is
 * found by division.  (GSL 2.7's gsl_bspline module offers only clamped
 * knots, and its gsl_bspline_eval_nonzero searches the knots linearly,
 * O(nbreak) per point.)  test_smooth.c checks the values against the
 * closed form of the cardinal cubic B-spline. */
static void basis_eval(const basis *b, double x, double N[ORDER], size_t *i0) {
  double u = floor(x / b->delta);
  size_t j = u <= 0.0 ? 0 : (size_t)u;
  if (j > b->nbreak - 2) {
    j = b->nbreak - 2; /* x = L belongs to the last interval */
  }
  long mu = (long)j + ORDER - 1; /* t_mu <= x < t_{mu+1} */
  double left[ORDER], right[ORDER];
  N[0] = 1.0;
  for (int d = 1; d < ORDER; ++d) {
    left[d] = x - knot(b, mu + 1 - d);
    right[d] = knot(b, mu + d) - x;
    double saved = 0.0;
    for (int r = 0; r < d; ++r) {
      double t = N[r] / (right[r + 1] + left[d - r]);
      N[r] = saved + right[r + 1] * t;
      saved = left[d - r] * t;
    }
    N[d] = saved;
  }
  *i0 = j;
}

static void chord_length(const double *y, const double *z, size_t n, double *s) {
  s[0] = 0.0;
  for (size_t i = 1; i < n; ++i) {
    s[i] = s[i - 1] + hypot(y[i] - y[i - 1], z[i] - z[i - 1]);
  }
}

/* One penalised fit of (y_i, z_i) at parameters s_i (s_0 = 0, s_{n-1} = L),
 * results sampled at s_i into yo, zo.  M, ry, rz are work space of the
 * sizes of b. */
static wr_status fit(const basis *b, const double *s, const double *y, const double *z, size_t n,
                     double lambda, gsl_matrix *M, gsl_vector *ry, gsl_vector *rz, double *yo,
                     double *zo) {
  gsl_matrix_set_zero(M); /* M(a, d) = A(a + d, a): GSL's symmetric band storage */
  gsl_vector_set_zero(ry);
  gsl_vector_set_zero(rz);
  double N[ORDER];
  size_t i0;
  /* B'B and B'v: each point adds the 4x4 outer product of its non-zero basis values. */
  for (size_t i = 0; i < n; ++i) {
    basis_eval(b, s[i], N, &i0);
    for (size_t a = 0; a < ORDER; ++a) {
      *gsl_vector_ptr(ry, i0 + a) += N[a] * y[i];
      *gsl_vector_ptr(rz, i0 + a) += N[a] * z[i];
      for (size_t c = a; c < ORDER; ++c) {
        *gsl_matrix_ptr(M, i0 + a, c - a) += N[a] * N[c];
      }
    }
  }
  /* lambda D'D, D the second-difference operator: rows (1, -2, 1) on k-1, k, k+1. */
  const double w[3] = {1.0, -2.0, 1.0};
  for (size_t k = 1; k + 1 < b->ncoef; ++k) {
    for (size_t a = 0; a < 3; ++a) {
      for (size_t c = a; c < 3; ++c) {
        *gsl_matrix_ptr(M, k - 1 + a, c - a) += lambda * w[a] * w[c];
      }
    }
  }
  /* Singular only for lambda = 0 with a knot interval that holds too few
   * points (Schoenberg-Whitney): a data problem, reported as WR_EDOM. */
  if (gsl_linalg_cholesky_band_decomp(M) != GSL_SUCCESS ||
      gsl_linalg_cholesky_band_svx(M, ry) != GSL_SUCCESS ||
      gsl_linalg_cholesky_band_svx(M, rz) != GSL_SUCCESS) {
    return WR_EDOM;
  }
  for (size_t i = 0; i < n; ++i) {
    basis_eval(b, s[i], N, &i0);
    double vy = 0.0, vz = 0.0;
    for (size_t a = 0; a < ORDER; ++a) {
      vy += N[a] * gsl_vector_get(ry, i0 + a);
      vz += N[a] * gsl_vector_get(rz, i0 + a);
    }
    if (!isfinite(vy) || !isfinite(vz)) {
      return WR_EDOM;
    }
    yo[i] = vy;
    zo[i] = vz;
  }
  return WR_OK;
}

wr_status wr_profile_smooth_points(const double *y, const double *z, size_t n, double lambda,
                                   double knot_spacing, double **y_out, double **z_out,
                                   size_t *n_out) {
  *y_out = *z_out = NULL;
  *n_out = 0;
  if (!(lambda >= 0.0) || !isfinite(lambda) || !(knot_spacing > 0.0) || !isfinite(knot_spacing) ||
      n < ORDER) {
    return WR_EDOM;
  }
  double *s = malloc(n * sizeof *s);
  double *yo = malloc(n * sizeof *yo), *zo = malloc(n * sizeof *zo);
  gsl_matrix *M = NULL;
  gsl_vector *ry = NULL, *rz = NULL;
  wr_status st = WR_OK;
  if (s == NULL || yo == NULL || zo == NULL) {
    st = WR_ENOMEM;
    goto done;
  }
  chord_length(y, z, n, s);
  basis b;
  b.L = s[n - 1];
  double nint = ceil(b.L / knot_spacing);
  if (!(b.L > 0.0) || nint > 1e7) { /* a knot spacing far below any measurement: refuse */
    st = WR_EDOM;
    goto done;
  }
  b.nbreak = nint < 1.0 ? 2 : (size_t)nint + 1;
  b.ncoef = b.nbreak + ORDER - 2;
  M = gsl_matrix_alloc(b.ncoef, BAND + 1);
  ry = gsl_vector_alloc(b.ncoef);
  rz = gsl_vector_alloc(b.ncoef);
  if (!M || !ry || !rz) {
    st = WR_ENOMEM;
    goto done;
  }
  b.delta = b.L / (double)(b.nbreak - 1);
  st = fit(&b, s, y, z, n, lambda, M, ry, rz, yo, zo);
  if (st == WR_OK) {
    *y_out = yo;
    *z_out = zo;
    *n_out = n;
    yo = zo = NULL;
  }
done:
  free(yo);
  free(zo);
  gsl_vector_free(rz);
  gsl_vector_free(ry);
  gsl_matrix_free(M);
  free(s);
  return st;
}
