/* test_smooth.c -- P-spline smoothing of profiles (Eilers & Marx 1996).
 *  - The banded solver against a dense reference (the textbook normal
 *    equations B'B + lambda D'D built with full B-spline rows and solved by
 *    dense Cholesky, here in the test): equal to 1e-10 relative.
 *  - lambda = 0 with knots every 0.5 mm reproduces smooth data: an R13/R80
 *    blend without curvature jumps to 1e-5 mm; the analytic S1002 (which has
 *    curvature jumps at its section joins) to 2e-3 mm.
 *  - The basis: E&M's equidistant knots running past both ends, so the
 *    penalty vanishes for a straight line (with GSL's clamped knots it does
 *    not, and the fit bent near the ends): checked through the dense
 *    reference, which uses the closed-form cardinal B-spline.
 *  - Noise: S1002 + Gaussian noise (sigma 10 um, normal to the curve):
 *    the RMS distance to the clean profile drops below sigma/2 and the RMS
 *    curvature error on the tread by more than 20 times (3 mm cutoff); with
 *    a 10 mm cutoff the curvature error is below 1 1/m.
 *  - lambda -> large tends to the least-squares straight line in s: the
 *    deviation from collinearity falls like 1/lambda (1e10 ... 1e14; beyond
 *    ~1e15 the normal equations are numerically singular).
 *  - The rule for choosing lambda (docs/profiles.md, smooth.c):
 *    w_c = 2 pi h (lambda/m)^(1/4) is the wavelength passed with gain 1/2;
 *    checked on sinusoids at w_c/2, w_c and 4 w_c (gains ~0.06, 0.5, 0.996).
 *  - Cost: 200 000 points (20 m of curve, 40 000 coefficients, which the
 *    dense build could not even allocate) smooth in well under a second.
 *  - Errors: lambda < 0 or NaN, knot spacing 0, lambda = 0 with more knots
 *    than the data determine (singular) -> WR_EDOM; through
 *    wr_profile_options.smooth on a measured file the count and order are kept. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_vector.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "core/internal.h"
#include "profile/profile_internal.h"
#include "testutil.h"
#include "wheelrail/profile.h"

static unsigned long long rng = 0x9E3779B97F4A7C15ULL;
static double urand(void) {
  rng ^= rng << 13;
  rng ^= rng >> 7;
  rng ^= rng << 17;
  return ((double)(rng >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}
static double gauss(void) {
  return sqrt(-2.0 * log(urand())) * cos(2.0 * WR_PI * urand());
}

/* The cardinal cubic B-spline on [0, 4) (closed form, e.g. de Boor 1978,
 * ch. IX): independent of the recurrence used in smooth.c. */
static double cardinal(double u) {
  if (u < 0 || u >= 4) {
    return 0;
  }
  if (u < 1) {
    return u * u * u / 6;
  }
  if (u < 2) {
    return (-3 * u * u * u + 12 * u * u - 12 * u + 4) / 6;
  }
  if (u < 3) {
    return (3 * u * u * u - 24 * u * u + 60 * u - 44) / 6;
  }
  return (4 - u) * (4 - u) * (4 - u) / 6;
}

/* Dense reference: one fit built the textbook way (E&M 1996): B-splines on
 * equidistant knots t_q = (q - 3) delta extending past [0, L], full rows
 * of the design matrix, dense normal equations and dense Cholesky. */
static int dense_fit(const double *s, const double *y, const double *z, size_t n, double lambda,
                     size_t nbreak, double *yo, double *zo) {
  size_t nc = nbreak + 2;
  double delta = s[n - 1] / (double)(nbreak - 1);
  gsl_vector *ry = gsl_vector_calloc(nc), *rz = gsl_vector_calloc(nc);
  gsl_matrix *M = gsl_matrix_calloc(nc, nc);
  double *B = malloc(nc * sizeof *B);
  for (size_t i = 0; i < n; ++i) {
    for (size_t a = 0; a < nc; ++a) {
      /* B_a(x) = cardinal(x/delta - (a - 3)); the last point x = L is taken from the left */
      double u = s[i] / delta - ((double)a - 3.0);
      B[a] = i == n - 1 ? cardinal(u - 1e-12) : cardinal(u);
    }
    for (size_t a = 0; a < nc; ++a) {
      *gsl_vector_ptr(ry, a) += B[a] * y[i];
      *gsl_vector_ptr(rz, a) += B[a] * z[i];
      for (size_t b = 0; b < nc; ++b) {
        *gsl_matrix_ptr(M, a, b) += B[a] * B[b];
      }
    }
  }
  /* D: (nc-2) x nc second differences; M += lambda D'D */
  for (size_t k = 0; k + 2 < nc; ++k) {
    double w[3] = {1, -2, 1};
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        *gsl_matrix_ptr(M, k + (size_t)a, k + (size_t)b) += lambda * w[a] * w[b];
      }
    }
  }
  int ok = gsl_linalg_cholesky_decomp1(M) == 0 && gsl_linalg_cholesky_svx(M, ry) == 0 &&
           gsl_linalg_cholesky_svx(M, rz) == 0;
  for (size_t i = 0; ok && i < n; ++i) {
    double vy = 0, vz = 0;
    for (size_t a = 0; a < nc; ++a) {
      double u = s[i] / delta - ((double)a - 3.0);
      double ba = i == n - 1 ? cardinal(u - 1e-12) : cardinal(u);
      vy += ba * gsl_vector_get(ry, a);
      vz += ba * gsl_vector_get(rz, a);
    }
    yo[i] = vy;
    zo[i] = vz;
  }
  free(B);
  gsl_matrix_free(M);
  gsl_vector_free(ry);
  gsl_vector_free(rz);
  return ok;
}

static void chord(const double *y, const double *z, size_t n, double *s) {
  s[0] = 0;
  for (size_t i = 1; i < n; ++i) {
    s[i] = s[i - 1] + hypot(y[i] - y[i - 1], z[i] - z[i - 1]);
  }
}

/* The library's fit on the chord length of the data, densely. */
static int dense_smooth(const double *y, const double *z, size_t n, double lambda, double h,
                        double *yo, double *zo) {
  double *s = malloc(n * sizeof *s);
  chord(y, z, n, s);
  int ok = dense_fit(s, y, z, n, lambda, (size_t)ceil(s[n - 1] / h) + 1, yo, zo);
  free(s);
  return ok;
}

/* Normal distance from (y, z) to profile p [m], searching near knot *hint
 * (updated): nearest knot in a window, then golden section on its two segments. */
static double dist_to(const wr_profile *p, double y, double z, size_t *hint) {
  size_t n = wr_profile_npoints(p), best = *hint;
  const double *py = wr_profile_ydata(p), *pz = wr_profile_zdata(p), *ps = wr_profile_sdata(p);
  double dmin = INFINITY;
  size_t lo = *hint > 400 ? *hint - 400 : 0, hi = *hint + 400 < n ? *hint + 400 : n;
  for (size_t i = lo; i < hi; ++i) {
    double d = hypot(py[i] - y, pz[i] - z);
    if (d < dmin) {
      dmin = d;
      best = i;
    }
  }
  *hint = best;
  double a = ps[best > 0 ? best - 1 : 0], b = ps[best + 1 < n ? best + 1 : n - 1];
  wr_profile_point pt;
  for (int it = 0; it < 100 && b - a > 1e-14; ++it) {
    double c = b - 0.618 * (b - a), d = a + 0.618 * (b - a), fc, fd;
    wr_profile_eval(p, c, &pt);
    fc = hypot(pt.y - y, pt.z - z);
    wr_profile_eval(p, d, &pt);
    fd = hypot(pt.y - y, pt.z - z);
    if (fc < fd) {
      b = d;
    } else {
      a = c;
    }
  }
  wr_profile_eval(p, 0.5 * (a + b), &pt);
  return hypot(pt.y - y, pt.z - z);
}

static void test_vs_dense(void) {
  size_t n = 300;
  double y[300], z[300], y1[300], z1[300], y2[300], z2[300];
  for (size_t i = 0; i < n; ++i) {
    double t = (double)i / (double)(n - 1);
    y[i] = -0.03 + 0.06 * t + 2e-5 * gauss();
    z[i] = 0.004 * sin(7 * t) + 2e-5 * gauss();
  }
  const double lambdas[] = {0.0, 0.3, 10.0, 1e4};
  for (int k = 0; k < 4; ++k) {
    double *yo, *zo;
    size_t m;
    wr_status st = wr_profile_smooth_points(y, z, n, lambdas[k], 0.5e-3, &yo, &zo, &m);
    int ok = dense_smooth(y, z, n, lambdas[k], 0.5e-3, y2, z2);
    char what[160];
    snprintf(what, sizeof what, "lambda = %g: banded and dense solves both succeed", lambdas[k]);
    CHECK(what, st == WR_OK && ok && m == n);
    if (st == WR_OK && ok) {
      double d = 0;
      for (size_t i = 0; i < n; ++i) {
        y1[i] = yo[i];
        z1[i] = zo[i];
        d = fmax(d, hypot(y1[i] - y2[i], z1[i] - z2[i]));
      }
      snprintf(what, sizeof what, "lambda = %g: banded = dense reference, max |diff| / 0.06 m",
               lambdas[k]);
      CHECK_NEAR(what, d / 0.06, 0.0, 1e-10);
    }
    free(yo);
    free(zo);
  }
}

static void test_reproduce(void) {
  /* smooth data: an R80 arc blended into a gentle wave, points every 0.1 mm */
  size_t n = 800;
  double *y = malloc(n * sizeof *y), *z = malloc(n * sizeof *z);
  for (size_t i = 0; i < n; ++i) {
    double a = -0.5 + 1.0 * (double)i / (double)(n - 1); /* 80 mm arc: 80 mm */
    y[i] = 80e-3 * sin(a);
    z[i] = 80e-3 * (1 - cos(a)) + 0.2e-3 * sin(40 * a);
  }
  double *yo, *zo;
  size_t m;
  double d = INFINITY;
  if (wr_profile_smooth_points(y, z, n, 0.0, 0.5e-3, &yo, &zo, &m) == WR_OK) {
    d = 0;
    for (size_t i = 0; i < n; ++i) {
      d = fmax(d, hypot(yo[i] - y[i], zo[i] - z[i]));
    }
    free(yo);
    free(zo);
  }
  CHECK_NEAR("lambda = 0, knots 0.5 mm: smooth R80 + wave reproduced [mm]", d * 1e3, 0.0, 1e-5);
  free(y);
  free(z);
  /* the analytic S1002: curvature jumps at the joins cost a little */
  wr_profile_gen g;
  wr_profile_gen_default(&g);
  g.ds = 0.1e-3;
  wr_profile *s = NULL;
  wr_error err;
  if (wr_profile_generate("S1002", &g, &s, &err) == WR_OK) {
    n = wr_profile_npoints(s);
    if (wr_profile_smooth_points(wr_profile_ydata(s), wr_profile_zdata(s), n, 0.0, 0.5e-3, &yo, &zo,
                                 &m) == WR_OK) {
      d = 0;
      size_t hint = 0;
      for (size_t i = 0; i < n; ++i) {
        d = fmax(d, dist_to(s, yo[i], zo[i], &hint));
      }
      free(yo);
      free(zo);
      CHECK_NEAR("lambda = 0, knots 0.5 mm: S1002 reproduced (normal distance) [mm]", d * 1e3, 0.0,
                 2e-3);
    }
    wr_profile_free(s);
  }
}

/* RMS of the curvature difference between q and the clean profile c over
 * the points of q with y in [ya, yb] [1/m]. */
static double kappa_rms(const wr_profile *q, const wr_profile *c, double ya, double yb) {
  size_t n = wr_profile_npoints(q), cnt = 0, hint = 0;
  double sum = 0;
  const double *s = wr_profile_sdata(q);
  for (size_t i = 0; i + 1 < n; ++i) {
    double sm = 0.5 * (s[i] + s[i + 1]);
    wr_profile_point a, b;
    wr_profile_eval(q, sm, &a);
    dist_to(c, a.y, a.z, &hint); /* every point: the hint follows the curve */
    if (a.y < ya || a.y > yb) {
      continue;
    }
    wr_profile_eval(c, wr_profile_sdata(c)[hint], &b);
    sum += (a.kappa - b.kappa) * (a.kappa - b.kappa);
    cnt++;
  }
  return sqrt(sum / (double)cnt);
}

static void test_noise(void) {
  wr_profile_gen g;
  wr_profile_gen_default(&g);
  g.ds = 0.1e-3;
  wr_profile *clean = NULL;
  wr_error err;
  if (wr_profile_generate("S1002", &g, &clean, &err) != WR_OK) {
    CHECK("generate S1002", 0);
    return;
  }
  size_t n = wr_profile_npoints(clean);
  const double sigma = 10e-6;
  double *y = malloc(n * sizeof *y), *z = malloc(n * sizeof *z);
  for (size_t i = 0; i < n; ++i) {
    wr_profile_point pt;
    wr_profile_eval(clean, wr_profile_sdata(clean)[i], &pt);
    double e = sigma * gauss();
    y[i] = pt.y - e * pt.tz; /* along the normal (-tz, ty) */
    z[i] = pt.z + e * pt.ty;
  }
  wr_profile_options opt;
  wr_profile_options_default(&opt);
  wr_profile *noisy = NULL, *smooth = NULL;
  CHECK_STATUS("noisy S1002 interpolated",
               wr_profile_from_points(WR_PROFILE_WHEEL, y, z, n, &opt, NULL, NULL, &noisy, &err),
               WR_OK);
  /* lambda from the rule: cutoff wavelength 3 mm, h = 0.5 mm, m = 5 points per knot */
  double h = 0.5e-3, m = h / g.ds, wc = 3e-3;
  opt.smooth = m * pow(wc / (2 * WR_PI * h), 4);
  printf("     lambda for a 3 mm cutoff: %.4g\n", opt.smooth);
  CHECK_STATUS("noisy S1002 smoothed",
               wr_profile_from_points(WR_PROFILE_WHEEL, y, z, n, &opt, NULL, NULL, &smooth, &err),
               WR_OK);
  if (noisy && smooth) {
    double e0 = 0, e1 = 0;
    size_t hint0 = 0, hint1 = 0;
    for (size_t i = 0; i < n; ++i) {
      double d0 = dist_to(clean, wr_profile_ydata(noisy)[i], wr_profile_zdata(noisy)[i], &hint0);
      double d1 = dist_to(clean, wr_profile_ydata(smooth)[i], wr_profile_zdata(smooth)[i], &hint1);
      e0 += d0 * d0;
      e1 += d1 * d1;
    }
    e0 = sqrt(e0 / (double)n);
    e1 = sqrt(e1 / (double)n);
    CHECK_NEAR("noisy points: RMS distance to the clean S1002 = sigma [um]", e0 * 1e6, 10.0, 1.0);
    CHECK("smoothed: RMS distance < sigma / 2", e1 < 0.5 * e0);
    printf("     RMS distance: noisy %.3g um, smoothed %.3g um\n", e0 * 1e6, e1 * 1e6);
    /* curvature on the tread, y in [-15, 25] mm: inside one smooth section (B), away from the joins
     */
    double k0 = kappa_rms(noisy, clean, -15e-3, 25e-3),
           k1 = kappa_rms(smooth, clean, -15e-3, 25e-3);
    printf("     RMS curvature error on the tread: noisy %.4g 1/m, smoothed %.4g 1/m\n", k0, k1);
    CHECK("smoothed: RMS curvature error on the tread 20 times smaller", k1 < k0 / 20);
    /* a longer cutoff for curvature: noise in kappa ~ sigma (2 pi / w_c)^2 sqrt(ds / w_c) */
    wr_profile *s10 = NULL;
    opt.smooth = m * pow(10e-3 / (2 * WR_PI * h), 4);
    if (CHECK_STATUS(
            "noisy S1002 smoothed with a 10 mm cutoff",
            wr_profile_from_points(WR_PROFILE_WHEEL, y, z, n, &opt, NULL, NULL, &s10, &err),
            WR_OK)) {
      double k2 = kappa_rms(s10, clean, -15e-3, 25e-3);
      printf("     10 mm cutoff (lambda %.4g): RMS curvature error on the tread %.4g 1/m\n",
             opt.smooth, k2);
      CHECK("  below 1 1/m (tread radii >= 0.3 m: kappa <= 3.3 1/m)", k2 < 1.0);
      wr_profile_free(s10);
    }
    CHECK("smoothing keeps the point count", wr_profile_npoints(smooth) == n);
  }
  wr_profile_free(noisy);
  wr_profile_free(smooth);
  free(y);
  free(z);
  wr_profile_free(clean);
}

/* Largest distance of the points from the straight line through the first and last [m]. */
static double line_dev(const double *y, const double *z, size_t n) {
  double dy = y[n - 1] - y[0], dz = z[n - 1] - z[0], L = hypot(dy, dz), d = 0;
  for (size_t i = 0; i < n; ++i) {
    d = fmax(d, fabs((y[i] - y[0]) * dz - (z[i] - z[0]) * dy) / L);
  }
  return d;
}

static void test_large_lambda(void) {
  wr_profile_gen g;
  wr_profile_gen_default(&g);
  wr_profile *s = NULL;
  wr_error err;
  if (wr_profile_generate("UIC60", &g, &s, &err) != WR_OK) {
    return;
  }
  size_t n = wr_profile_npoints(s);
  const double *y = wr_profile_ydata(s), *z = wr_profile_zdata(s);
  double prev = INFINITY;
  int decreasing = 1;
  const double lambdas[] = {1e10, 1e12, 1e14};
  double dev = 0;
  for (int k = 0; k < 3; ++k) {
    double *yo, *zo;
    size_t m;
    if (wr_profile_smooth_points(y, z, n, lambdas[k], 0.5e-3, &yo, &zo, &m) != WR_OK) {
      CHECK("large lambda solve", 0);
      return;
    }
    dev = line_dev(yo, zo, n);
    printf("     lambda %g: deviation from a straight line %.3g m\n", lambdas[k], dev);
    if (k > 0) {
      decreasing &= dev < prev / 50; /* ~1/lambda: 100 times per step */
    }
    prev = dev;
    if (k == 1) {
      /* the limit: least-squares line in s of the data, y = a + b s.  (At
       * lambda 1e14 the result is still a line, but the normal equations
       * have lost ~log10(16 lambda / m) digits and its position is off by
       * mm.)  At 1e12 the fit is within 10 um: (L / w_c)^4 of the sagitta
       * (w_c = 2.5 m) plus the lost digits. */
      double sy = 0, ss = 0, sss = 0, ssy = 0, *sp = malloc(n * sizeof *sp);
      sp[0] = 0;
      for (size_t i = 1; i < n; ++i) {
        sp[i] = sp[i - 1] + hypot(y[i] - y[i - 1], z[i] - z[i - 1]);
      }
      for (size_t i = 0; i < n; ++i) {
        sy += y[i];
        ss += sp[i];
        sss += sp[i] * sp[i];
        ssy += sp[i] * y[i];
      }
      double dn = (double)n, b = (dn * ssy - ss * sy) / (dn * sss - ss * ss),
             a = (sy - b * ss) / dn;
      CHECK_NEAR("lambda 1e12: first point on the least-squares line y(s) = a + b s [m]", yo[0], a,
                 1e-5);
      CHECK_NEAR("  last point [m]", yo[n - 1], a + b * sp[n - 1], 1e-5);
      free(sp);
    }
    free(yo);
    free(zo);
  }
  CHECK("deviation from a line falls ~ 1/lambda (x 1/50 per factor 100)", decreasing);
  CHECK_NEAR("lambda 1e14: a straight line to 0.1 um [m]", dev, 0.0, 1e-7);
  wr_profile_free(s);
}

/* Gain of the smoother for a sinusoid of wavelength w on a straight line. */
static double gain(double w, double lambda, double ds, double h) {
  size_t n = (size_t)(0.4 / ds); /* 400 mm of line */
  double *y = malloc(n * sizeof *y), *z = malloc(n * sizeof *z), A = 1e-6;
  for (size_t i = 0; i < n; ++i) {
    y[i] = (double)i * ds;
    z[i] = A * sin(2 * WR_PI * y[i] / w);
  }
  double *yo, *zo, g = NAN;
  size_t m;
  if (wr_profile_smooth_points(y, z, n, lambda, h, &yo, &zo, &m) == WR_OK) {
    /* project the middle half onto sin and cos */
    double ss = 0, sc = 0, nn = 0;
    for (size_t i = n / 4; i < 3 * n / 4; ++i) {
      double ph = 2 * WR_PI * y[i] / w;
      ss += zo[i] * sin(ph);
      sc += zo[i] * cos(ph);
      nn += 1;
    }
    g = 2 * hypot(ss, sc) / nn / A;
    free(yo);
    free(zo);
  }
  free(y);
  free(z);
  return g;
}

static void test_cutoff_rule(void) {
  double ds = 0.1e-3, h = 0.5e-3, m = h / ds, wc = 4e-3;
  double lambda = m * pow(wc / (2 * WR_PI * h), 4);
  printf("     cutoff 4 mm, h 0.5 mm, m 5: lambda = %.4g\n", lambda);
  CHECK_NEAR("gain at w = w_c (rule: 1/2)", gain(wc, lambda, ds, h), 0.5, 0.08);
  CHECK_NEAR("gain at w = 4 w_c (rule: 1/(1 + 1/256) = 0.996)", gain(4 * wc, lambda, ds, h), 0.996,
             0.02);
  CHECK_NEAR("gain at w = w_c / 2 (rule: 1/17 = 0.059)", gain(0.5 * wc, lambda, ds, h), 0.059,
             0.03);
}

static void test_cost(void) {
  size_t n = 200000;
  double *y = malloc(n * sizeof *y), *z = malloc(n * sizeof *z);
  for (size_t i = 0; i < n; ++i) {
    double t = (double)i * 1e-4;
    y[i] = t;
    z[i] = 0.001 * sin(t) + 1e-5 * gauss();
  }
  double *yo, *zo;
  size_t m;
  clock_t c0 = clock();
  wr_status st = wr_profile_smooth_points(y, z, n, 1.0, 0.5e-3, &yo, &zo, &m);
  double sec = (double)(clock() - c0) / CLOCKS_PER_SEC;
  printf("     200000 points, 40000 coefficients: %.3f s\n", sec);
  CHECK_STATUS("200 000 points smoothed (banded: O(n))", st, WR_OK);
  CHECK("  in less than 2 s (a dense build needs 12.8 GB and O(n ncoef^2))", sec < 2.0);
  if (st == WR_OK) {
    free(yo);
    free(zo);
  }
  free(y);
  free(z);
}

static void test_errors(void) {
  double y[50], z[50], *yo, *zo;
  size_t m;
  for (int i = 0; i < 50; ++i) {
    y[i] = i * 1e-3;
    z[i] = 1e-4 * sin(i);
  }
  CHECK_STATUS("lambda < 0 -> WR_EDOM",
               wr_profile_smooth_points(y, z, 50, -1, 0.5e-3, &yo, &zo, &m), WR_EDOM);
  CHECK_STATUS("lambda NaN -> WR_EDOM",
               wr_profile_smooth_points(y, z, 50, NAN, 0.5e-3, &yo, &zo, &m), WR_EDOM);
  CHECK_STATUS("knot spacing 0 -> WR_EDOM", wr_profile_smooth_points(y, z, 50, 1, 0, &yo, &zo, &m),
               WR_EDOM);
  CHECK_STATUS("3 points -> WR_EDOM", wr_profile_smooth_points(y, z, 3, 1, 0.5e-3, &yo, &zo, &m),
               WR_EDOM);
  /* points every 1 mm, knots every 0.1 mm, lambda 0: empty knot intervals */
  CHECK_STATUS("lambda 0 with knots denser than the data -> WR_EDOM (singular)",
               wr_profile_smooth_points(y, z, 50, 0, 0.1e-3, &yo, &zo, &m), WR_EDOM);
  CHECK("  outputs NULL", yo == NULL && zo == NULL && m == 0);
  /* the same with a small lambda is fine: the penalty bridges empty intervals */
  if (CHECK_STATUS("lambda 1e-3 with knots denser than the data -> OK",
                   wr_profile_smooth_points(y, z, 50, 1e-3, 0.1e-3, &yo, &zo, &m), WR_OK)) {
    free(yo);
    free(zo);
  }
  wr_profile_options opt;
  wr_profile_options_default(&opt);
  opt.smooth_knot_spacing = 0.1e-3;
  opt.smooth = 0.0;
  wr_profile *p = NULL;
  wr_error err;
  /* smooth = 0 means "interpolate": the knot spacing is then irrelevant */
  CHECK_STATUS("from_points with smooth = 0 interpolates",
               wr_profile_from_points(WR_PROFILE_RAIL, y, z, 50, &opt, NULL, NULL, &p, &err),
               WR_OK);
  wr_profile_free(p);
  /* a measured profile read with smoothing */
  const char *f = wr_test_shared_profile("worn_rail_NA_heavyhaul_high.txt");
  if (f) {
    wr_profile *raw = NULL, *sm = NULL;
    wr_profile_options_default(&opt);
    opt.smooth = 1.0;
    CHECK_STATUS("worn rail read without smoothing",
                 wr_profile_read(f, WR_PROFILE_RAIL, NULL, &raw, &err), WR_OK);
    CHECK_STATUS("worn rail read with smooth = 1",
                 wr_profile_read(f, WR_PROFILE_RAIL, &opt, &sm, &err), WR_OK);
    if (raw && sm) {
      CHECK("  same point count", wr_profile_npoints(raw) == wr_profile_npoints(sm));
      double d = 0;
      for (size_t i = 0; i < wr_profile_npoints(raw); ++i) {
        d = fmax(d, hypot(wr_profile_ydata(raw)[i] - wr_profile_ydata(sm)[i],
                          wr_profile_zdata(raw)[i] - wr_profile_zdata(sm)[i]));
      }
      printf("     largest move of a point: %.4g mm\n", d * 1e3);
      CHECK("  points move by less than 0.03 mm (already smoothed data)", d < 0.03e-3);
    }
    wr_profile_free(raw);
    wr_profile_free(sm);
  }
}

int main(void) {
  gsl_set_error_handler_off(); /* as an application does (wheelrail/profile.h): a singular fit is a
                                  status */
  test_vs_dense();
  test_reproduce();
  test_noise();
  test_large_lambda();
  test_cutoff_rule();
  test_cost();
  test_errors();
  return wr_test_done();
}
