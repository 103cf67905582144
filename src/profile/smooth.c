/* smooth.c -- smoothing of measured profiles by penalised cubic B-splines
 * (P-splines: P.H.C. Eilers & B.D. Marx, "Flexible smoothing with B-splines
 * and penalties", Statistical Science 11 (1996) 89-121).
 *
 * y(s) and z(s), s the chord length of the measured points, are each fitted by
 * a cubic B-spline with uniform knots (spacing `knot_spacing`), minimising
 *     sum_i (v_i - f(s_i))^2 + lambda * sum_k (c_{k+1} - 2 c_k + c_{k-1})^2 ,
 * the second-difference penalty on the coefficients c.  lambda = 0 is plain
 * least squares; lambda -> infinity tends to a straight line.  The normal
 * equations (X'X + lambda D'D) c = X'v are symmetric positive definite and
 * solved by Cholesky (GSL).  The smoothed curve is returned sampled at the
 * original parameters, so the point count is kept. */
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_bspline.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_vector.h>

#include "profile/profile_internal.h"

wr_status wr_profile_smooth_points(const double *y, const double *z, size_t n, double lambda,
                                   double knot_spacing, double **y_out, double **z_out,
                                   size_t *n_out) {
  *y_out = *z_out = NULL;
  *n_out = 0;
  if (!(lambda >= 0.0) || !(knot_spacing > 0.0) || n < 4) {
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
  size_t nbreak = (size_t)ceil(L / knot_spacing) + 1;
  if (nbreak < 2) {
    nbreak = 2;
  }
  size_t ncoef = nbreak + 2;
  if (ncoef > n) { /* never more unknowns than data */
    nbreak = n > 2 ? n - 2 : 2;
    ncoef = nbreak + 2;
  }
  wr_status st = WR_OK;
  gsl_error_handler_t *old = gsl_set_error_handler_off();
  gsl_bspline_workspace *bw = gsl_bspline_alloc(4, nbreak);
  gsl_vector *B = gsl_vector_alloc(ncoef);
  gsl_matrix *M = gsl_matrix_calloc(ncoef, ncoef);
  gsl_vector *ry = gsl_vector_calloc(ncoef), *rz = gsl_vector_calloc(ncoef);
  double *yo = malloc(n * sizeof *yo), *zo = malloc(n * sizeof *zo);
  if (!bw || !B || !M || !ry || !rz || !yo || !zo) {
    st = WR_ENOMEM;
    goto done;
  }
  gsl_bspline_knots_uniform(0.0, L, bw);
  for (size_t i = 0; i < n; ++i) {
    gsl_bspline_eval(s[i], B, bw);
    for (size_t a = 0; a < ncoef; ++a) {
      double ba = gsl_vector_get(B, a);
      if (ba == 0.0) {
        continue;
      }
      ry->data[a * ry->stride] += ba * y[i];
      rz->data[a * rz->stride] += ba * z[i];
      for (size_t b = 0; b < ncoef; ++b) {
        double bb = gsl_vector_get(B, b);
        if (bb != 0.0) {
          *gsl_matrix_ptr(M, a, b) += ba * bb;
        }
      }
    }
  }
  /* penalty lambda D'D, D the second-difference operator */
  for (size_t k = 1; k + 1 < ncoef; ++k) {
    size_t idx[3] = {k - 1, k, k + 1};
    double w[3] = {1.0, -2.0, 1.0};
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        *gsl_matrix_ptr(M, idx[a], idx[b]) += lambda * w[a] * w[b];
      }
    }
  }
  if (gsl_linalg_cholesky_decomp1(M) != GSL_SUCCESS ||
      gsl_linalg_cholesky_svx(M, ry) != GSL_SUCCESS ||
      gsl_linalg_cholesky_svx(M, rz) != GSL_SUCCESS) {
    st = WR_ENOCONV;
    goto done;
  }
  for (size_t i = 0; i < n; ++i) {
    gsl_bspline_eval(s[i], B, bw);
    double vy = 0.0, vz = 0.0;
    for (size_t a = 0; a < ncoef; ++a) {
      double ba = gsl_vector_get(B, a);
      vy += ba * gsl_vector_get(ry, a);
      vz += ba * gsl_vector_get(rz, a);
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
  gsl_vector_free(B);
  if (bw) {
    gsl_bspline_free(bw);
  }
  free(s);
  return st;
}
