/* hertz_ref.h -- Hertz's solution for the exact-contact tests, computed from
 * the elliptic integrals (GSL, Carlson forms), independently of the library.
 *
 * Pressure p = p0 sqrt(1 - x^2/a^2 - y^2/b^2) on the ellipse produces the
 * combined displacement ([Johnson1985] sec. 3.6, with 1/E* = 2(1-nu^2)/E)
 *   u_z = (p0 a b / (2 E*)) int_0^inf [1 - x^2/(a^2+w) - y^2/(b^2+w)]
 *                                    dw / sqrt(w (a^2+w) (b^2+w)),
 * so the gap h = A x^2 + B y^2 is closed by an approach delta when
 *   A = 3N Ia / (4 pi E*),  B = 3N Ib / (4 pi E*),  delta = 3N I0 / (4 pi E*),
 *   Ia = (2/3) R_D(0, b^2, a^2),  Ib = (2/3) R_D(0, a^2, b^2),  I0 = 2 R_F(0, a^2, b^2),
 *   p0 = 3N / (2 pi a b). */
#ifndef WR_TEST_HERTZ_REF_H
#define WR_TEST_HERTZ_REF_H

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_sf_ellint.h>
#include <math.h>

#define HR_PI 3.14159265358979323846

typedef struct hertz_ref {
  double a, b, p0, delta;
} hertz_ref;

static double hr_ia(double a, double b) {
  return (2.0 / 3.0) * gsl_sf_ellint_RD(0.0, b * b, a * a, GSL_PREC_DOUBLE);
}
static double hr_i0(double a, double b) {
  return 2.0 * gsl_sf_ellint_RF(0.0, a * a, b * b, GSL_PREC_DOUBLE);
}

/* A/B as a function of log(a/b) minus the target ratio. */
static double hr_ratio(double lk, void *par) {
  double k = exp(lk), target = *(const double *)par;
  return hr_ia(k, 1.0) / hr_ia(1.0, k) - target;
}

/* Semi-axes etc. for the gap A x^2 + B y^2 [1/m], force N [N], modulus estar. */
static inline hertz_ref hertz_solve(double A, double B, double N, double estar) {
  double target = A / B;
  gsl_function F = {hr_ratio, &target};
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  gsl_root_fsolver_set(s, &F, -8.0, 8.0);
  double lk = 0.0;
  for (int it = 0; it < 200; ++it) {
    gsl_root_fsolver_iterate(s);
    lk = gsl_root_fsolver_root(s);
    if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 1e-15,
                               1e-15) == GSL_SUCCESS) {
      break;
    }
  }
  gsl_root_fsolver_free(s);
  double k = exp(lk);
  /* Ia(k s, s) = Ia(k, 1) / s^3 */
  double sc = cbrt(3.0 * N * hr_ia(k, 1.0) / (4.0 * HR_PI * estar * A));
  hertz_ref h;
  h.a = k * sc;
  h.b = sc;
  h.p0 = 3.0 * N / (2.0 * HR_PI * h.a * h.b);
  h.delta = 3.0 * N * hr_i0(h.a, h.b) / (4.0 * HR_PI * estar);
  return h;
}

/* Gap coefficients for given semi-axes a, b and force N (the inverse problem). */
static inline void hertz_curvatures(double a, double b, double N, double estar, double *A,
                                    double *B) {
  *A = 3.0 * N * hr_ia(a, b) / (4.0 * HR_PI * estar);
  *B = 3.0 * N * hr_ia(b, a) / (4.0 * HR_PI * estar);
}

#endif
