/* test_hertz.c -- Hertz theory (wheelrail/hertz.h) against published values,
 * closed forms, a brute-force Boussinesq integration and its own properties.
 *  - the worked example of Polach's Eurosprinter case ([Polach2005], [CONTACT]
 *    `tractcurv`): A = 0.8 1/m, a/b = 0.5 -> B = 0.2814 1/m, N = 106.7 kN,
 *    G = 82 GPa, nu = 0.28 -> a = 6.304 mm, b = 12.61 mm, p0 = 640.7 MPa,
 *    approach 0.0765 mm.  Published to 4 digits: tolerance half a unit of the
 *    last digit plus the effect of B's own rounding (rel 1e-4 -> a, b ~7e-5).
 *  - the classical table of m, n (3 decimals: tolerance 6e-4), with the
 *    classical rounding at 20 deg (exact 3.816/0.412, table 3.778/0.408); the
 *    table is also off at 10 deg (n 0.319, exact 0.3110) and 70 deg (1.284/0.802,
 *    exact 1.2851/0.7999): all angles are checked to 1e-9 against an independent
 *    bisection on Johnson's Legendre form with GSL's K(e), E(e).
 *  - circle A = B = 1/(2R): a^3 = 3 fn R/(4 E*), delta = a^2/R (Johnson 4.22), 1e-12.
 *  - brute force: the Boussinesq displacement of the Hertz pressure,
 *    (1/(pi E*)) int p/r dA by polar quadrature about the field point, equals
 *    delta - A x^2 - B u^2 inside the ellipse (quadrature converged to ~1e-10).
 *  - properties: fn(delta(fn)) = fn, stiffness = central difference,
 *    A <-> B swaps a <-> b, continuity at A -> B, very elongated ellipses. */
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_ellint.h>
#include <math.h>
#include <stdio.h>

#include "testutil.h"
#include "wheelrail/hertz.h"

static const double PI = 3.14159265358979323846;

/* (1/(pi E*)) int p / |r - r0| dA for the Hertz pressure of h, in polar
 * coordinates about r0 = (x0, u0): along a ray rho the ellipse factor is
 * alpha (R - rho)(rho + R'); rho = R (1 - tau^2) removes the square root. */
static double boussinesq(const wr_hertz *h, double estar, double x0, double u0) {
  gsl_integration_glfixed_table *gl = gsl_integration_glfixed_table_alloc(40);
  const int nth = 800;
  double sum = 0.0;
  for (int i = 0; i < nth; ++i) {
    double th = 2.0 * PI * (i + 0.5) / nth, c = cos(th), s = sin(th);
    /* q(rho) = (x0 + rho c)^2/a^2 + (u0 + rho s)^2/b^2 = 1: alpha rho^2 + beta rho + gamma = 0 */
    double al = c * c / (h->a * h->a) + s * s / (h->b * h->b);
    double be = 2.0 * (x0 * c / (h->a * h->a) + u0 * s / (h->b * h->b));
    double ga = x0 * x0 / (h->a * h->a) + u0 * u0 / (h->b * h->b) - 1.0;
    double disc = sqrt(be * be - 4.0 * al * ga);
    double R = (-be + disc) / (2.0 * al), Rm = (be + disc) / (2.0 * al);
    double inner = 0.0;
    for (size_t k = 0; k < 40; ++k) {
      double tk, wk;
      gsl_integration_glfixed_point(0.0, 1.0, k, &tk, &wk, gl);
      double rho = R * (1.0 - tk * tk);
      /* p = p0 sqrt(alpha (R - rho)(rho + Rm)), d rho = 2 R tau d tau */
      inner += wk * h->p0 * sqrt(al * R * (rho + Rm)) * tk * 2.0 * R * tk;
    }
    sum += inner;
  }
  gsl_integration_glfixed_table_free(gl);
  return sum * (2.0 * PI / nth) / (PI * estar);
}

/* m, n from Johnson's Legendre form (4.39)-(4.41), independent of the Carlson
 * form in hertz.c: e by bisection on B/A = [(1/g^2) E(e) - K(e)] / [K(e) - E(e)]
 * (g^2 = 1 - e^2), then a^3 = 3 fn (K - E) / (2 pi e^2 E* A) with fn = E* = 1. */
static void legendre_mn(double theta, double *m, double *n) {
  double c = cos(theta);
  if (theta >= 0.5 * PI - 1e-15) {
    *m = *n = 1.0;
    return;
  }
  double r = (1.0 + c) / (1.0 - c), lo = 1e-6, hi = 1.0 - 1e-15;
  for (int it = 0; it < 200; ++it) {
    double e = 0.5 * (lo + hi);
    double K = gsl_sf_ellint_Kcomp(e, GSL_PREC_DOUBLE), E = gsl_sf_ellint_Ecomp(e, GSL_PREC_DOUBLE);
    if ((E / (1.0 - e * e) - K) / (K - E) > r) {
      hi = e;
    } else {
      lo = e;
    }
  }
  double e = 0.5 * (lo + hi);
  double K = gsl_sf_ellint_Kcomp(e, GSL_PREC_DOUBLE), E = gsl_sf_ellint_Ecomp(e, GSL_PREC_DOUBLE);
  double a = cbrt(3.0 * (K - E) / (2.0 * PI * e * e * 0.5 * (1.0 - c)));
  *m = a / cbrt(0.75);
  *n = sqrt(1.0 - e * e) * a / cbrt(0.75);
}

int main(void) {
  wr_material mat;
  double G = 82e9, nu = 0.28;
  wr_material_init(&mat, 2.0 * G * (1.0 + nu), nu);
  wr_hertz h;

  /* --- worked example --- */
  {
    double A = 0.8, g = 2.0; /* b/a = 2 */
    double Bimp = A * gsl_sf_ellint_RD(0, 1, g * g, GSL_PREC_DOUBLE) /
                  gsl_sf_ellint_RD(0, g * g, 1, GSL_PREC_DOUBLE);
    CHECK_NEAR("B for a/b = 0.5 [1/m] vs published 0.2814 (4 digits)", Bimp, 0.2814, 0.5e-4);
    CHECK_STATUS("solve worked example", wr_hertz_solve(A, 0.2814, 106.7e3, mat.estar, &h), WR_OK);
    CHECK_NEAR("a [mm] vs published 6.304", h.a * 1e3, 6.304, 0.0007);
    CHECK_NEAR("b [mm] vs 12.61", h.b * 1e3, 12.61, 0.006);
    /* 640.7 MPa is CONTACT's grid peak; the analytic 3N/(2 pi a b) with the published
     * a, b is 640.9 MPa and ours 641.05: allow 0.06 % (a grid maximum lies below the peak) */
    CHECK_REL("p0 [MPa] vs 640.7 (CONTACT grid peak, 0.06 %)", h.p0 * 1e-6, 640.7, 6e-4);
    CHECK_REL("p0 = 3N/(2 pi a b) with the published a, b (half-units 8e-5 + 4e-4)", h.p0,
              3.0 * 106.7e3 / (2.0 * PI * 6.304e-3 * 12.61e-3), 5e-4);
    CHECK_NEAR("approach [mm] vs 0.0765", h.delta * 1e3, 0.0765, 0.00006);
    CHECK_REL("area = pi a b", h.area, PI * h.a * h.b, 1e-14);
    CHECK_REL("fn = k delta^1.5", h.k * pow(h.delta, 1.5), 106.7e3, 1e-13);
    printf("   worked example: a = %.5f mm, b = %.5f mm, p0 = %.3f MPa, delta = %.6f mm\n",
           h.a * 1e3, h.b * 1e3, h.p0 * 1e-6, h.delta * 1e3);
    /* with B imposed exactly from a/b = 0.5 the ratio is exact */
    wr_hertz_solve(A, Bimp, 106.7e3, mat.estar, &h);
    CHECK_NEAR("a/b with B from a/b = 0.5 exactly", h.a / h.b, 0.5, 1e-12);
  }

  /* --- m, n table --- */
  {
    const double th[9] = {10, 20, 30, 40, 50, 60, 70, 80, 90};
    const double mt[9] = {6.612, 3.778, 2.731, 2.136, 1.754, 1.486, 1.284, 1.128, 1.0};
    const double nt[9] = {0.319, 0.408, 0.493, 0.567, 0.641, 0.717, 0.802, 0.893, 1.0};
    /* Tolerances: 3 decimals -> 6e-4, except the entries where the classical table
     * itself is off: 20 deg (a known rounding of the classical table),
     * n(10 deg) = 0.319 (exact 0.3110)
     * and 70 deg (exact 1.2851/0.7999).  Those are checked against the exact values
     * from an independent Legendre-form solve (legendre_mn below) instead. */
    for (int i = 0; i < 9; ++i) {
      double m, n, ml, nl;
      char what[160];
      CHECK_STATUS("wr_hertz_mn", wr_hertz_mn(th[i] * PI / 180.0, &m, &n), WR_OK);
      legendre_mn(th[i] * PI / 180.0, &ml, &nl);
      snprintf(what, sizeof what, "m(%g deg) vs Johnson's K,E form (bisection, GSL Kcomp/Ecomp)",
               th[i]);
      CHECK_REL(what, m, ml, 1e-10);
      snprintf(what, sizeof what, "n(%g deg) vs Johnson's K,E form", th[i]);
      CHECK_REL(what, n, nl, 1e-9);
      int bad_m = th[i] == 20 || th[i] == 70, bad_n = th[i] == 10 || th[i] == 20 || th[i] == 70;
      snprintf(what, sizeof what, "m(%g deg) vs table %.3f%s", th[i], mt[i],
               bad_m ? " (table entry off: 1.2 % at 20, 0.1 % at 70 deg)" : "");
      CHECK_NEAR(what, m, mt[i], bad_m ? 0.04 : 6e-4);
      snprintf(what, sizeof what, "n(%g deg) vs table %.3f%s", th[i], nt[i],
               bad_n ? " (table entry off: 2.6 % at 10, 1 % at 20, 0.3 % at 70 deg)" : "");
      CHECK_NEAR(what, n, nt[i], bad_n ? 0.009 : 6e-4);
    }
    double m, n;
    wr_hertz_mn(20.0 * PI / 180.0, &m, &n);
    CHECK_NEAR("m(20 deg) vs exact 3.816 (classical table's rounding)", m, 3.816, 6e-4);
    CHECK_NEAR("n(20 deg) vs exact 0.412 (classical table's rounding)", n, 0.412, 6e-4);
  }

  /* --- circle closed form --- */
  {
    double R = 0.46, fn = 50e3;
    CHECK_STATUS("circle", wr_hertz_solve(0.5 / R, 0.5 / R, fn, mat.estar, &h), WR_OK);
    double a = cbrt(3.0 * fn * R / (4.0 * mat.estar));
    CHECK_REL("circle a = (3 fn R/4E*)^(1/3)", h.a, a, 1e-13);
    CHECK_REL("circle b = a", h.b, a, 1e-13);
    CHECK_REL("circle delta = a^2/R", h.delta, a * a / R, 1e-13);
    CHECK_REL("circle p0 = 3 fn/(2 pi a^2)", h.p0, 3.0 * fn / (2.0 * PI * a * a), 1e-13);
    CHECK_NEAR("circle eccentricity 0", h.e, 0.0, 0.0);
    /* A -> B continuity: no 0/0 */
    wr_hertz h2;
    wr_hertz_solve(0.5 / R, 0.5 / R * (1.0 + 1e-9), fn, mat.estar, &h2);
    CHECK_NEAR("A ~ B (rel 1e-9): b/a continuous", h2.g, 1.0, 2e-9);
    CHECK("A ~ B: b/a < 1 (B > A)", h2.g < 1.0);
    CHECK_REL("A ~ B: a continuous", h2.a, a, 1e-9);
  }

  /* --- brute-force Boussinesq check --- */
  {
    const double AB[3][2] = {{0.8, 0.2814}, {0.5 / 0.46, 1.0 / 0.3}, {1.0, 1.0}};
    const double pts[4][2] = {{0.0, 0.0}, {0.5, 0.3}, {-0.7, 0.6}, {0.1, -0.95}};
    for (int c = 0; c < 3; ++c) {
      wr_hertz_solve(AB[c][0], AB[c][1], 80e3, mat.estar, &h);
      for (int k = 0; k < 4; ++k) {
        double x = pts[k][0] * h.a, u = pts[k][1] * h.b;
        double w = boussinesq(&h, mat.estar, x, u);
        char what[160];
        snprintf(what, sizeof what,
                 "Boussinesq w(%.1fa, %.2fb) = delta - A x^2 - B u^2 (A=%.3g, B=%.3g), /delta",
                 pts[k][0], pts[k][1], AB[c][0], AB[c][1]);
        CHECK_NEAR(what, w / h.delta, 1.0 - (AB[c][0] * x * x + AB[c][1] * u * u) / h.delta, 1e-8);
      }
    }
  }

  /* --- force-approach consistency, stiffness, symmetry --- */
  {
    double A = 0.6, B = 4.0, fn = 60e3;
    wr_hertz h2, hp, hm;
    wr_hertz_solve(A, B, fn, mat.estar, &h);
    CHECK_STATUS("inverse", wr_hertz_solve_approach(A, B, h.delta, mat.estar, &h2), WR_OK);
    CHECK_REL("fn(delta(fn)) = fn", h2.fn, fn, 1e-12);
    CHECK_REL("inverse: same a", h2.a, h.a, 1e-12);
    double dd = 1e-4 * h.delta;
    wr_hertz_solve_approach(A, B, h.delta + dd, mat.estar, &hp);
    wr_hertz_solve_approach(A, B, h.delta - dd, mat.estar, &hm);
    CHECK_REL("stiffness = central difference of fn(delta) (O(1e-8))", h.stiffness,
              (hp.fn - hm.fn) / (2.0 * dd), 1e-7);
    wr_hertz_solve(B, A, fn, mat.estar, &h2);
    CHECK_REL("swap A,B: a <-> b", h2.a, h.b, 1e-12);
    CHECK_REL("swap A,B: b <-> a", h2.b, h.a, 1e-12);
    CHECK_REL("swap A,B: same delta", h2.delta, h.delta, 1e-12);
    CHECK_REL("swap A,B: same p0", h2.p0, h.p0, 1e-12);
    wr_hertz_shape sh;
    wr_hertz_shape_solve(A, B, &sh);
    wr_hertz_solve_shape(&sh, A, fn, mat.estar, &h2);
    CHECK_REL("cached shape gives the same a", h2.a, h.a, 1e-15);
    /* scaling: a ~ fn^(1/3) */
    wr_hertz_solve(A, B, 8.0 * fn, mat.estar, &h2);
    CHECK_REL("a(8 fn) = 2 a(fn)", h2.a, 2.0 * h.a, 1e-13);
    CHECK_REL("delta(8 fn) = 4 delta(fn)", h2.delta, 4.0 * h.delta, 1e-13);
    wr_hertz_solve(A, B, 0.0, mat.estar, &h2);
    CHECK("fn = 0: zero patch, k finite",
          h2.a == 0.0 && h2.delta == 0.0 && h2.stiffness == 0.0 && h2.k == h.k);
  }

  /* --- warm start / cache of the shape solve --- */
  {
    wr_hertz_shape c, cold;
    wr_hertz_shape_invalidate(&c);
    CHECK("invalidated shape is NaN", isnan(c.g) && isnan(c.ratio));
    const double seq[6] = {0.35, 0.35, 0.36, 0.5, 3.0, 0.9};
    for (int i = 0; i < 6; ++i) {
      char what[128];
      snprintf(what, sizeof what, "shape_update B/A = %.2f (warm from the previous)", seq[i]);
      CHECK_STATUS(what, wr_hertz_shape_update(1.0, seq[i], &c), WR_OK);
      wr_hertz_shape_solve(1.0, seq[i], &cold);
      snprintf(what, sizeof what, "shape_update B/A = %.2f: b/a = cold solve (1e-13)", seq[i]);
      CHECK_REL(what, c.g, cold.g, 1e-13);
    }
    /* ratio derivatives against a central difference of two full shape solves */
    wr_hertz_shape sp, sm;
    wr_hertz_shape_solve(1.0, 0.4, &c);
    CHECK("derivatives NaN until requested", isnan(c.dphi));
    CHECK_STATUS("shape_derivatives", wr_hertz_shape_derivatives(&c), WR_OK);
    wr_hertz_shape_solve(1.0, 0.4 * (1.0 + 1e-4), &sp);
    wr_hertz_shape_solve(1.0, 0.4 * (1.0 - 1e-4), &sm);
    CHECK_REL("d phi / d ratio vs central difference (1e-6 step error)", c.dphi,
              (sp.phi - sm.phi) / (0.8e-4), 1e-5);
    CHECK_REL("d lambda_u / d ratio vs central difference", c.dlambda_u,
              (sp.lambda_u - sm.lambda_u) / (0.8e-4), 1e-5);
    CHECK_REL("d lambda_x / d ratio vs central difference", c.dlambda_x,
              (sp.lambda_x - sm.lambda_x) / (0.8e-4), 1e-5);
    wr_hertz_shape_invalidate(&c);
    CHECK_STATUS("shape_derivatives of an empty shape -> WR_EDOM", wr_hertz_shape_derivatives(&c),
                 WR_EDOM);
    CHECK_STATUS("shape_update with A = 0 -> WR_ENOTHERTZ", wr_hertz_shape_update(0.0, 1.0, &c),
                 WR_ENOTHERTZ);
    CHECK_STATUS("shape_g(0) -> WR_EDOM", wr_hertz_shape_g(0.0, &c), WR_EDOM);
    CHECK_STATUS("shape_g(0.25)", wr_hertz_shape_g(0.25, &c), WR_OK);
    wr_hertz_shape_solve(1.0, c.ratio, &cold);
    CHECK_REL("shape_g(0.25): its ratio solves back to g = 0.25", cold.g, 0.25, 1e-13);
  }

  /* --- very elongated ellipses: the shape equation is still met --- */
  {
    const double ratios[4] = {1e-6, 1e-3, 1e3, 1e8};
    for (int i = 0; i < 4; ++i) {
      wr_hertz_shape sh;
      char what[128];
      snprintf(what, sizeof what, "shape for B/A = %g", ratios[i]);
      CHECK_STATUS(what, wr_hertz_shape_solve(1.0, ratios[i], &sh), WR_OK);
      snprintf(what, sizeof what, "B/A = %g: R_D(0,1,g^2)/R_D(0,g^2,1) reproduces it", ratios[i]);
      CHECK_REL(what, sh.rd_u / sh.rd_x, ratios[i], 1e-11);
      /* asymptote for b << a (Johnson 4.41 limit): B/A ~ 1/(g^2 (ln(4/g) - 1)) */
      if (ratios[i] >= 1e8) {
        CHECK_REL("B/A = 1e8: asymptote 1/(g^2 (ln(4/g) - 1)) (error O(g^2 ln g))",
                  1.0 / (sh.g * sh.g * (log(4.0 / sh.g) - 1.0)), ratios[i], 1e-6);
      }
    }
  }

  /* --- error codes --- */
  {
    double m, n;
    double pb[WR_PATCH_BUFLEN(4)]; /* a patch of 4 strips on the caller's storage */
    wr_patch p;
    wr_patch_init(&p, 4, pb);
    CHECK_STATUS("A = 0 -> WR_ENOTHERTZ", wr_hertz_solve(0.0, 1.0, 1e3, mat.estar, &h),
                 WR_ENOTHERTZ);
    CHECK("... outputs NaN", isnan(h.a) && isnan(h.p0) && isnan(h.delta));
    CHECK_STATUS("B < 0 -> WR_ENOTHERTZ", wr_hertz_solve(1.0, -1.0, 1e3, mat.estar, &h),
                 WR_ENOTHERTZ);
    CHECK_STATUS("A NaN -> WR_EDOM", wr_hertz_solve(NAN, 1.0, 1e3, mat.estar, &h), WR_EDOM);
    CHECK_STATUS("B inf -> WR_EDOM", wr_hertz_solve(1.0, INFINITY, 1e3, mat.estar, &h), WR_EDOM);
    CHECK_STATUS("fn < 0 -> WR_EDOM", wr_hertz_solve(1.0, 1.0, -1.0, mat.estar, &h), WR_EDOM);
    CHECK("... outputs NaN", isnan(h.a) && isnan(h.k));
    CHECK_STATUS("E* = 0 -> WR_EDOM", wr_hertz_solve(1.0, 1.0, 1.0, 0.0, &h), WR_EDOM);
    CHECK_STATUS("B/A = 1e300 -> WR_ERANGE", wr_hertz_solve(1e-150, 1e150, 1.0, mat.estar, &h),
                 WR_ERANGE);
    CHECK_STATUS("delta < 0 -> WR_EDOM", wr_hertz_solve_approach(1, 1, -1e-6, mat.estar, &h),
                 WR_EDOM);
    CHECK_STATUS("mn(theta = 0) -> WR_EDOM", wr_hertz_mn(0.0, &m, &n), WR_EDOM);
    CHECK("... m, n NaN", isnan(m) && isnan(n));
    CHECK_STATUS("mn(theta > pi/2) -> WR_EDOM", wr_hertz_mn(2.0, &m, &n), WR_EDOM);
    wr_hertz_solve(1.0, 2.0, 1e4, mat.estar, &h);
    CHECK_STATUS("fill_patch nstrip = 0 -> WR_EDOM", wr_hertz_fill_patch(&h, 0, 0, 0, &p), WR_EDOM);
    CHECK("... patch NaN", isnan(p.fn));
    CHECK_STATUS("fill_patch nstrip > capacity 4 -> WR_ERANGE",
                 wr_hertz_fill_patch(&h, 5, 0, 0, &p), WR_ERANGE);
    CHECK("... patch NaN, no strips", isnan(p.fn) && p.nstrip == 0);
    CHECK_STATUS("fill_patch nstrip = capacity 4 -> WR_OK", wr_hertz_fill_patch(&h, 4, 0, 0, &p),
                 WR_OK);
  }

  /* --- the strip description of a Hertz patch --- */
  {
    double pb[WR_PATCH_BUFLEN(200)]; /* the caller's storage (6.4 kB) */
    wr_patch p;
    wr_patch_init(&p, 200, pb);
    wr_hertz_solve(0.8, 0.2814, 106.7e3, mat.estar, &h);
    CHECK_STATUS("fill_patch 200 strips", wr_hertz_fill_patch(&h, 200, 1e-3, -2e-3, &p), WR_OK);
    double f = 0.0, ar = 0.0;
    for (int j = 0; j < p.nstrip; ++j) {
      f += 0.5 * PI * p.pm[j] * 0.5 * (p.xr[j] - p.xl[j]) * p.du;
      ar += (p.xr[j] - p.xl[j]) * p.du;
    }
    CHECK_REL("strip sum of pressure = fn (midpoint rule, O(n^-2) ~ 1e-5)", f, h.fn, 2e-5);
    CHECK_REL("strip sum of area = pi a b (O(n^-1.5) ~ 1e-4)", ar, h.area, 2e-4);
    /* strip k holds u0 + 0.405 b (off the strip boundaries); its centre is t_k */
    double pc = wr_patch_pressure(&p, -2e-3 + 0.3 * h.a, 1e-3 + 0.405 * h.b);
    int k = (int)floor(1.405 * h.b / p.du);
    double tk = (p.u[k] - 1e-3) / h.b;
    CHECK_REL("wr_patch_pressure inside = p0 sqrt(1 - t_k^2 - 0.3^2) (strip-centre value)", pc,
              h.p0 * sqrt(1.0 - tk * tk - 0.09), 1e-12);
    CHECK_NEAR("wr_patch_pressure outside = 0", wr_patch_pressure(&p, 0.0, 1e-3 + 1.01 * h.b), 0.0,
               0.0);
    wr_hertz_solve(0.8, 0.2814, 0.0, mat.estar, &h);
    CHECK_STATUS("fill_patch fn = 0", wr_hertz_fill_patch(&h, 20, 0, 0, &p), WR_OK);
    CHECK("fn = 0: empty patch", p.nstrip == 0 && p.fn == 0.0);
  }
  return wr_test_done();
}
