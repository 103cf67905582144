/* smooth.c -- smoothing of measured profiles by penalised cubic B-splines
 * (P-splines: P.H.C. Eilers & B.D. Marx, "Flexible smoothing with B-splines
 * and penalties", Statistical Science 11 (1996) 89-121, eqs (3)-(5)).
 *
 * y(s) and z(s), s the chord length of the measured points, are each fitted by
 * a cubic B-spline with uniform knots on [0, L] (spacing <= knot_spacing),
 * minimising
 *     sum_i (v_i - f(s_i))^2 + lambda * sum_k (c_{k+1} - 2 c_k + c_{k-1})^2 ,
 * with the second-difference penalty on the coefficients c (E&M eq. (3),
 * d = 2).  lambda = 0 is plain least squares; lambda -> infinity tends to a
 * straight line f = a + b s (second differences of the coefficients vanish
 * exactly for a linear function), i.e. to the least-squares line.
 *
 * The normal equations (B'B + lambda D'D) c = B'v (E&M eq. (5)) are banded:
 * a cubic has only 4 non-zero B-splines at any s, so B'B has 3 sub-diagonals,
 * and D'D (second differences) has 2.  They are assembled in GSL's symmetric
 * band storage (ncoef x 4) in O(n) and solved by banded Cholesky in
 * O(ncoef), with one factorisation for both coordinates.
 *
 * Choice of lambda (docs/profiles.md): with m data points per knot interval
 * of length h, the fit behaves like a smoothing spline with weight
 * lambda h^4 / m on the integral of f''^2, which passes wavelengths longer than
 *     w_c = 2 pi h (lambda / m)^(1/4)
 * and damps shorter ones (gain 1 / (1 + (w_c / w)^4), 1/2 at w = w_c).
 *
 * The smoothed curve is returned sampled at the original parameters, so the
 * point count and order are kept. */
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_bspline.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_vector.h>

#include "profile/profile_internal.h"

enum { ORDER = 4, BAND = ORDER - 1 }; /* cubic B-splines; lower bandwidth of the system */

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
  if (s == NULL) {
    return WR_ENOMEM;
  }
  s[0] = 0.0;
  for (size_t i = 1; i < n; ++i) {
    s[i] = s[i - 1] + hypot(y[i] - y[i - 1], z[i] - z[i - 1]);
  }
  double L = s[n - 1];
  if (!(L > 0.0)) {
    free(s);
    return WR_EDOM;
  }
  double nint = ceil(L / knot_spacing);
  if (nint > 1e7) { /* a knot spacing far below any measurement: refuse, do not allocate */
    free(s);
    return WR_EDOM;
  }
  size_t nbreak = (size_t)nint + 1;
  if (nbreak < 2) {
    nbreak = 2;
  }
  size_t ncoef = nbreak + ORDER - 2;
  wr_status st = WR_OK;
  gsl_error_handler_t *old = gsl_set_error_handler_off();
  gsl_bspline_workspace *bw = gsl_bspline_alloc(ORDER, nbreak);
  gsl_vector *Bk = gsl_vector_alloc(ORDER);
  gsl_matrix *M = gsl_matrix_calloc(ncoef, BAND + 1); /* M(a, d) = A(a + d, a) */
  gsl_vector *ry = gsl_vector_calloc(ncoef), *rz = gsl_vector_calloc(ncoef);
  double *yo = malloc(n * sizeof *yo), *zo = malloc(n * sizeof *zo);
  if (!bw || !Bk || !M || !ry || !rz || !yo || !zo) {
    st = WR_ENOMEM;
    goto done;
  }
  gsl_bspline_knots_uniform(0.0, L, bw);
  /* B'B and B'v: each point adds the 4x4 outer product of its non-zero basis values. */
  for (size_t i = 0; i < n; ++i) {
    size_t i0, i1;
    gsl_bspline_eval_nonzero(s[i], Bk, &i0, &i1, bw);
    for (size_t a = i0; a <= i1; ++a) {
      double ba = gsl_vector_get(Bk, a - i0);
      *gsl_vector_ptr(ry, a) += ba * y[i];
      *gsl_vector_ptr(rz, a) += ba * z[i];
      for (size_t b = a; b <= i1; ++b) {
        *gsl_matrix_ptr(M, a, b - a) += ba * gsl_vector_get(Bk, b - i0);
      }
    }
  }
  /* lambda D'D, D the second-difference operator: rows (1, -2, 1) on k-1, k, k+1. */
  for (size_t k = 1; k + 1 < ncoef; ++k) {
    const double w[3] = {1.0, -2.0, 1.0};
    for (size_t a = 0; a < 3; ++a) {
      for (size_t b = a; b < 3; ++b) {
        *gsl_matrix_ptr(M, k - 1 + a, b - a) += lambda * w[a] * w[b];
      }
    }
  }
  /* Singular only for lambda = 0 with a knot interval that holds too few
   * points (Schoenberg-Whitney): a data problem, reported as WR_EDOM. */
  if (gsl_linalg_cholesky_band_decomp(M) != GSL_SUCCESS) {
    st = WR_EDOM;
    goto done;
  }
  if (gsl_linalg_cholesky_band_svx(M, ry) != GSL_SUCCESS ||
      gsl_linalg_cholesky_band_svx(M, rz) != GSL_SUCCESS) {
    st = WR_EDOM;
    goto done;
  }
  for (size_t i = 0; i < n; ++i) {
    size_t i0, i1;
    gsl_bspline_eval_nonzero(s[i], Bk, &i0, &i1, bw);
    double vy = 0.0, vz = 0.0;
    for (size_t a = i0; a <= i1; ++a) {
      double ba = gsl_vector_get(Bk, a - i0);
      vy += ba * gsl_vector_get(ry, a);
      vz += ba * gsl_vector_get(rz, a);
    }
    if (!isfinite(vy) || !isfinite(vz)) {
      st = WR_EDOM;
      goto done;
    }
    yo[i] = vy;
    zo[i] = vz;
  }
  *y_out = yo;
  *z_out = zo;
  *n_out = n;
  yo = zo = NULL;
done:
  gsl_set_error_handler(old);
  free(yo);
  free(zo);
  gsl_vector_free(rz);
  gsl_vector_free(ry);
  gsl_matrix_free(M);
  gsl_vector_free(Bk);
  if (bw) {
    gsl_bspline_free(bw);
  }
  free(s);
  return st;
}
