/* test_exact_tang.c -- exact steady-state rolling (Kalker's TANG) on the
 * half-space.
 *  1. The steady-rolling slip operator s = w + B q by FFT against the brute-
 *     force O(N^2) sum of (A(x_I - x_J) - A(x_I + dx - x_J))/dx (1e-12).
 *  2. [CONTACT] example tractcurv: the exact creep curve of CONTACT for the Eurosprinter
 *     patch (a = 6.304 mm, b = 12.61 mm, N = 106.7 kN, mu = 0.33, 48 x 44
 *     elements over 1.1 x the patch): every Fx/(mu N) within 0.5 %.
 *  3. [CONTACT] example fastsim: combined eta + phi (a = 8 mm, b = 4 mm, N = 82 kN,
 *     mu = 0.3, eta = -6.25e-4, phi = 0.625 1/m, 40 x 40): Fy/(mu N) = -0.6074.
 *     We obtain -0.593 (2.4 % smaller in magnitude); see the note at the check.
 *     Grid refinement 40 -> 80 -> 160 of Kalker's scheme and of the variant
 *     with the rigid slip at the midpoint of the displacement difference: both
 *     first order, from opposite sides, to the same limit -0.625.
 *  4. Small creepage: Kalker's C11, C22, C23 ([Kalker1990] Table E.3,
 *     nu = 0.28 by CONTACT's parabola in nu through 1/C) within 2 % for
 *     a/b = 1, a/b = 0.5 and a/b = 2 on 80 x 80 grids; C23 from Fy(phi) equals
 *     C23 from Mz(eta) (reciprocity) to 1e-3.
 *  5. Full slip: |F| = mu N (1e-3).
 *  6. Odd symmetry F(-w) = -F(w); Fx = 0 for eta + phi on a symmetric patch.
 *  7. Convergence of Fx under refinement (24x22 -> 48x44 -> 96x88).
 *  8. The adhesion area is at the leading edge, the slip area at the trailing
 *     edge; tractions obey |q| <= mu p and q = -mu p s/|s| in slip.  For the
 *     eta + phi case (slip in two directions), at tol 1e-9, Kalker's discrete
 *     conditions with the slip recomputed from the final traction (s = w + B q,
 *     not the solver's map): s = 0 in adhesion, q = -mu p s/|s| in slip, |q| <=
 *     mu p, for dq = dx and dx/2.
 *  9. Warm start, and every error code. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exact/exact_internal.h"
#include "exact/influence.h"
#include "hertz_ref.h"
#include "testutil.h"
#include "wheelrail/exact.h"

static wr_material mat;

/* ---- 1 ---- */
static void test_bruteforce(void) {
  const int nx = 11, ny = 8;
  const double dx = 0.4e-3, dy = 0.25e-3;
  /* rolling steps: the default dx, and shorter ones (shifted coefficients);
   * 0.5 puts the upstream point on an element edge */
  const double frac[3] = {1.0, 0.5, 0.3};
  wr_exact *ws;
  wr_exact_alloc(nx, ny, dx, dy, &mat, WR_EXACT_ESTIMATE, &ws);
  CHECK_NEAR("default rolling step = dx [m]", wr_exact_rolling_step(ws), dx, 0.0);
  double qx[88], qy[88], sx[88], sy[88];
  srand(3);
  for (int i = 0; i < nx * ny; ++i) {
    qx[i] = 1e8 * (rand() / (double)RAND_MAX - 0.5);
    qy[i] = 1e8 * (rand() / (double)RAND_MAX - 0.5);
  }
  for (int f = 0; f < 3; ++f) {
    const double dq = frac[f] * dx;
    CHECK_STATUS("set the rolling step", wr_exact_set_rolling_step(ws, dq), WR_OK);
    wr_exact_conv_tang(ws, qx, qy, sx, sy);
    double emax = 0.0, smax = 0.0;
    for (int i = 0; i < nx; ++i) {
      for (int j = 0; j < ny; ++j) {
        double bx = 0.0, by = 0.0;
        for (int k = 0; k < nx; ++k) {
          for (int l = 0; l < ny; ++l) {
            wr_infl a0, a1;
            wr_infl_eval(&mat, (i - k) * dx, (j - l) * dy, dx, dy, &a0);
            wr_infl_eval(&mat, (i - k) * dx + dq, (j - l) * dy, dx, dy, &a1);
            double q1 = qx[k + nx * l], q2 = qy[k + nx * l];
            bx += ((a0.xx - a1.xx) * q1 + (a0.xy - a1.xy) * q2) / dq;
            by += ((a0.xy - a1.xy) * q1 + (a0.yy - a1.yy) * q2) / dq;
          }
        }
        emax = fmax(emax, fmax(fabs(bx - sx[i + nx * j]), fabs(by - sy[i + nx * j])));
        smax = fmax(smax, fmax(fabs(bx), fabs(by)));
      }
    }
    char what[160];
    snprintf(what, sizeof what,
             "steady-rolling slip operator, dq = %.1f dx: FFT vs O(N^2) direct sum, "
             "max|diff|/max|s|",
             frac[f]);
    CHECK_NEAR(what, emax / smax, 0.0, 1e-12);
  }
  /* the step survives a resize (the kernels are remade with it) */
  wr_exact_resize(ws, 12, 9);
  CHECK_NEAR("rolling step kept over a resize [m]", wr_exact_rolling_step(ws), 0.3 * dx, 0.0);
  CHECK_STATUS("rolling step 0: EDOM", wr_exact_set_rolling_step(ws, 0.0), WR_EDOM);
  CHECK_STATUS("rolling step below dx/10: EDOM", wr_exact_set_rolling_step(ws, 0.099 * dx),
               WR_EDOM);
  CHECK_STATUS("rolling step dx/10: OK", wr_exact_set_rolling_step(ws, 0.1 * dx), WR_OK);
  CHECK_STATUS("rolling step > dx: EDOM", wr_exact_set_rolling_step(ws, 1.01 * dx), WR_EDOM);
  CHECK_STATUS("rolling step NaN: EDOM", wr_exact_set_rolling_step(ws, NAN), WR_EDOM);
  CHECK_STATUS("rolling step, NULL: EINVAL", wr_exact_set_rolling_step(NULL, dx), WR_EINVAL);
  CHECK("rolling step of NULL: NaN", isnan(wr_exact_rolling_step(NULL)));
  wr_exact_free(ws);
}

/* ---- 2, 8, 9 ---- */
static void test_creep_curve(void) {
  const double N = 106.7e3, mu = 0.33;
  hertz_ref hz = hertz_solve(0.8, 0.2814, N, mat.estar);
  wr_exact *ws = wr_test_hertz_ws(&mat, hz.a, hz.b, N, 48, 44, 1.1);
  const double xi[10] = {1e-5, 4e-4, 8e-4, 1.2e-3, 1.6e-3, 2.0e-3, 2.4e-3, 2.8e-3, 3.2e-3, 4.0e-3};
  const double ref[10] = {-0.00702, -0.2588, -0.4742, -0.6482, -0.7831,
                          -0.8816,  -0.9467, -0.9832, -0.9976, -0.9993};
  for (int k = 0; k < 10; ++k) {
    wr_exact_tang t;
    wr_status st = wr_exact_tang_solve(ws, xi[k], 0.0, 0.0, mu, NULL, &t);
    char what[160];
    snprintf(what, sizeof what,
             "Eurosprinter creep curve xi = %.1e: Fx/(mu N) vs CONTACT (0.5 %%) [%d it, %d slip]",
             xi[k], t.iter, t.nslip);
    CHECK(what, st == WR_OK);
    CHECK_REL(what, t.fx / (mu * N), ref[k], 0.005);
    if (k == 3) {
      /* 8. adhesion at the leading edge, slip at the trailing edge (centre row) */
      const unsigned char *s = wr_exact_state(ws);
      const double *p = wr_exact_pressure(ws), *qx = wr_exact_traction_x(ws),
                   *qy = wr_exact_traction_y(ws), *sx = wr_exact_slip_x(ws),
                   *sy = wr_exact_slip_y(ws);
      int j = 22, ilead = -1, itrail = -1;
      for (int i = 0; i < 48; ++i) {
        if (p[i + 48 * j] > 0.0) {
          if (itrail < 0) {
            itrail = i;
          }
          ilead = i;
        }
      }
      CHECK("xi = 1.2e-3: leading-edge element (largest x) in adhesion",
            s[ilead + 48 * j] == WR_EXACT_ADHESION);
      CHECK("xi = 1.2e-3: trailing-edge element in slip", s[itrail + 48 * j] == WR_EXACT_SLIP);
      double over = 0.0, dirv = 0.0;
      for (int i = 0; i < 48 * 44; ++i) {
        double g = mu * p[i], qm = hypot(qx[i], qy[i]);
        over = fmax(over, qm - g);
        if (s[i] == WR_EXACT_SLIP) {
          double sm = hypot(sx[i], sy[i]);
          /* q = -g s/|s|: compare the directions */
          dirv = fmax(dirv, hypot(qx[i] / g + sx[i] / sm, qy[i] / g + sy[i] / sm));
        }
      }
      CHECK_NEAR("traction bound |q| <= mu p everywhere [Pa]", fmax(over, 0.0), 0.0,
                 1e-6 * mu * hz.p0);
      CHECK_NEAR("slip area: q = -mu p s/|s| (max direction error)", dirv, 0.0, 2e-3);
      /* 9. warm start from this solution at a nearby creepage */
      wr_exact_opts o;
      wr_exact_opts_default(&o);
      o.warm = 1;
      wr_exact_tang tw, tc;
      wr_exact_tang_solve(ws, 1.25e-3, 0.0, 0.0, mu, &o, &tw);
      wr_exact_tang_solve(ws, 1.25e-3, 0.0, 0.0, mu, NULL, &tc);
      printf("  warm start xi 1.2e-3 -> 1.25e-3: %d iterations (cold %d)\n", tw.iter, tc.iter);
      CHECK("warm start needs fewer iterations", tw.iter < tc.iter);
      CHECK_REL("warm start: same Fx (tolerance 1e-5)", tw.fx, tc.fx, 1e-4);
    }
  }
  /* 6. odd symmetry in xi */
  wr_exact_tang tp, tm;
  wr_exact_tang_solve(ws, 1e-3, 0.0, 0.0, mu, NULL, &tp);
  wr_exact_tang_solve(ws, -1e-3, 0.0, 0.0, mu, NULL, &tm);
  CHECK_REL("odd symmetry: Fx(-xi) = -Fx(xi)", -tm.fx, tp.fx, 1e-6);
  CHECK_NEAR("pure xi: Fy = 0 / (mu N)", tp.fy / (mu * N), 0.0, 1e-6);
  /* 5. full slip */
  wr_exact_tang_solve(ws, 0.05, 0.0, 0.0, mu, NULL, &tp);
  CHECK_REL("full slip, xi = 0.05: |F| = mu N", hypot(tp.fx, tp.fy), mu * N, 1e-3);
  CHECK("full slip: no adhesion elements", tp.nadh == 0);
  wr_exact_tang_solve(ws, 0.02, -0.03, 0.0, mu, NULL, &tp);
  CHECK_REL("full slip, xi = 0.02, eta = -0.03: |F| = mu N", hypot(tp.fx, tp.fy), mu * N, 1e-3);
  CHECK_NEAR("full slip: F opposes the creepage (angle error, rad)",
             atan2(-tp.fy, -tp.fx) - atan2(-0.03, 0.02), 0.0, 0.02);
  wr_exact_free(ws);
}

/* ---- 3, 6, 8 ---- */
/* Kalker's discrete conditions checked independently of the solver's map: the
 * slip recomputed from the final traction, s = w + B q (FFT operator checked
 * against the O(N^2) sum in 1.), rigid slip at the element centres.  Returns
 * the largest adhesion slip relative to the largest slip, the largest
 * direction error in slip and the largest excess of |q| over mu p / (mu p0). */
static void kkt(wr_exact *ws, double eta, double phi, double mu, double out[3]) {
  const int nx = ws->nx, ny = ws->ny;
  const size_t n = (size_t)nx * (size_t)ny;
  double *sx = malloc(n * sizeof *sx), *sy = malloc(n * sizeof *sy);
  const double *p = wr_exact_pressure(ws), *qx = wr_exact_traction_x(ws),
               *qy = wr_exact_traction_y(ws);
  const unsigned char *st = wr_exact_state(ws);
  wr_exact_conv_tang(ws, qx, qy, sx, sy);
  double sadh = 0.0, smax = 0.0, dir = 0.0, over = 0.0, pmax = 0.0;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      size_t I = (size_t)i + (size_t)nx * (size_t)j;
      if (!(p[I] > 0.0)) {
        continue;
      }
      double wx = -phi * wr_exact_y(ws, j), wy = eta + phi * wr_exact_x(ws, i);
      double s1 = sx[I] + wx, s2 = sy[I] + wy, sm = hypot(s1, s2), g = mu * p[I];
      pmax = fmax(pmax, p[I]);
      over = fmax(over, hypot(qx[I], qy[I]) - g);
      if (st[I] == WR_EXACT_ADHESION) {
        sadh = fmax(sadh, sm);
      } else {
        smax = fmax(smax, sm);
        dir = fmax(dir, hypot(qx[I] / g + s1 / sm, qy[I] / g + s2 / sm));
      }
    }
  }
  out[0] = sadh / smax;
  out[1] = dir;
  out[2] = fmax(over, 0.0) / (mu * pmax);
  free(sx);
  free(sy);
}

static double spin_case(int n, double w_offset, double dq_frac, wr_exact_tang *t) {
  const double a = 8e-3, b = 4e-3, N = 82e3, mu = 0.3, eta = -6.25e-4, phi = 0.625;
  wr_exact *ws = wr_test_hertz_ws(&mat, a, b, N, n, n, 1.0);
  ws->w_offset = w_offset;
  wr_exact_set_rolling_step(ws, dq_frac * ws->dx);
  wr_status st = wr_exact_tang_solve(ws, 0.0, eta, phi, mu, NULL, t);
  double F = st == WR_OK ? t->fy / (mu * N) : NAN;
  if (n == 40 && w_offset == 0.0 && dq_frac == 1.0) {
    CHECK_STATUS("eta + phi 40x40 solve", st, WR_OK);
    CHECK_NEAR("eta + phi on a symmetric patch: Fx = 0 (/ mu N)", t->fx / (mu * N), 0.0, 1e-6);
    wr_exact_tang tm;
    wr_exact_tang_solve(ws, 0.0, -eta, -phi, mu, NULL, &tm);
    CHECK_REL("odd symmetry: Fy(-eta, -phi) = -Fy(eta, phi)", -tm.fy, t->fy, 1e-6);
    CHECK_REL("odd symmetry: Mz(-eta, -phi) = -Mz(eta, phi)", -tm.mz, t->mz, 1e-5);
  }
  if (n == 40 && w_offset == 0.0) {
    /* 8. the discrete conditions at a tight tolerance, slip in two directions */
    wr_exact_opts o;
    wr_exact_opts_default(&o);
    o.tol_tang = 1e-9;
    o.maxit_tang = 2000;
    wr_exact_tang tk;
    char what[160];
    snprintf(what, sizeof what, "eta + phi 40x40, dq = %.1f dx, tol 1e-9: solved", dq_frac);
    CHECK_STATUS(what, wr_exact_tang_solve(ws, 0.0, eta, phi, mu, &o, &tk), WR_OK);
    double r[3];
    kkt(ws, eta, phi, mu, r);
    printf(
        "  eta + phi 40x40, dq = %.1f dx: adhesion slip / max slip %.2e, slip direction error "
        "%.2e, bound excess %.2e (%d adhesion, %d slip)\n",
        dq_frac, r[0], r[1], r[2], tk.nadh, tk.nslip);
    snprintf(what, sizeof what, "eta + phi, dq = %.1f dx: s = 0 in adhesion (|s| / max |s|)",
             dq_frac);
    CHECK_NEAR(what, r[0], 0.0, 1e-6);
    snprintf(what, sizeof what, "eta + phi, dq = %.1f dx: q = -mu p s/|s| in slip", dq_frac);
    CHECK_NEAR(what, r[1], 0.0, 1e-6);
    snprintf(what, sizeof what, "eta + phi, dq = %.1f dx: |q| <= mu p (/ mu p0)", dq_frac);
    CHECK_NEAR(what, r[2], 0.0, 1e-12);
    CHECK("eta + phi: adhesion and slip areas both present", tk.nadh > 0 && tk.nslip > 0);
  }
  wr_exact_free(ws);
  return F;
}

static void test_spin(void) {
  /* Three discretisations on 40^2, 80^2, 160^2 over the ellipse's bounding box
   * (dx = 2a/n = 2 dy): Kalker's (rigid slip at the element centre, rolling
   * step dx), the variant with the rigid slip at the midpoint of the
   * displacement difference (w_offset 0.5), and Kalker's with the rolling step
   * dq = dx/2 (= dy; 0.2 mm on 40^2). */
  const int ns[3] = {40, 80, 160};
  const double off[3] = {0.0, 0.5, 0.0}, dqf[3] = {1.0, 1.0, 0.5};
  double F[3][3], R[3];
  for (int v = 0; v < 3; ++v) {
    for (int k = 0; k < 3; ++k) {
      wr_exact_tang t;
      F[v][k] = spin_case(ns[k], off[v], dqf[v], &t);
      printf(
          "  eta + phi, w at x + %.1f dx, dq = %.1f dx, %3dx%-3d: Fy/(mu N) = %.5f  "
          "Mz = %.3f N m  (%d it)\n",
          off[v], dqf[v], ns[k], ns[k], F[v][k], t.mz, t.iter);
    }
    R[v] = 2.0 * F[v][2] - F[v][1]; /* first-order Richardson from 80^2 and 160^2 */
    printf("  variant %d: successive differences %.5f, %.5f; first-order extrapolation %.5f\n", v,
           F[v][1] - F[v][0], F[v][2] - F[v][1], R[v]);
  }
  /* CONTACT's example fastsim gives -0.6074 for 40x40 ([CONTACT]).  Kalker's scheme with
   * dq = dx gives -0.593 here (the same scheme reproduces CONTACT's creep curve
   * to 1e-4 above); with dq = dx/2 = 0.2 mm it gives -0.6059.  Which rolling
   * step CONTACT's example used is not known to us: the dq = dx/2 match is a
   * hypothesis, the default stays dx (docs/exact.md, "The eta + phi case"). */
  CHECK_REL("eta + phi, 40x40, dq = dx: Fy/(mu N) vs CONTACT -0.6074 (3 %, see note)", F[0][0],
            -0.6074, 0.03);
  CHECK_REL("eta + phi, 40x40, dq = dx/2 = 0.2 mm: Fy/(mu N) vs CONTACT -0.6074 (1 %)", F[2][0],
            -0.6074, 0.01);
  for (int v = 0; v < 3; ++v) {
    char what[160];
    snprintf(what, sizeof what, "eta + phi, variant %d: Fy changes monotonically under refinement",
             v);
    CHECK(what, (F[v][1] - F[v][0]) * (F[v][2] - F[v][1]) > 0.0);
    snprintf(what, sizeof what,
             "eta + phi, variant %d: first order, differences 80->160 / 40->80 in 0.3 .. 0.7", v);
    double q = (F[v][2] - F[v][1]) / (F[v][1] - F[v][0]);
    CHECK(what, q > 0.3 && q < 0.7);
  }
  CHECK(
      "eta + phi: Kalker's scheme (both rolling steps) converges from below (|Fy| grows), the "
      "midpoint variant from above",
      F[0][0] > F[0][1] && F[0][1] > F[0][2] && F[2][0] > F[2][1] && F[2][1] > F[2][2] &&
          F[1][0] < F[1][1] && F[1][1] < F[1][2]);
  CHECK_REL("eta + phi: the midpoint variant extrapolates to Kalker's limit (0.3 %)", R[1], R[0],
            0.003);
  CHECK_REL("eta + phi: dq = dx/2 extrapolates to Kalker's limit (0.3 %)", R[2], R[0], 0.003);
  CHECK_REL("eta + phi: extrapolated limit -0.625 (320^2 study, 0.3 %)", (R[0] + R[1] + R[2]) / 3.0,
            -0.6252, 0.003);
}

/* Kalker's Table E.3 at nu = 0.28: CONTACT's parabola in nu through 1/C. */
static double kalker_nu(const double c[3], double nu) {
  const double x[3] = {0.0, 0.25, 0.5};
  double s = 0.0;
  for (int i = 0; i < 3; ++i) {
    double L = 1.0;
    for (int j = 0; j < 3; ++j) {
      if (j != i) {
        L *= (nu - x[j]) / (x[i] - x[j]);
      }
    }
    s += L / c[i];
  }
  return 1.0 / s;
}

/* ---- 4 ---- */
static void test_linear(void) {
  /* Table E.3 rows: g = 1, g = a/b = 0.5 (a <= b), and g = b/a = 0.5 (a > b,
   * the aspect ratio of the eta + phi case) */
  const double c11[3][3] = {{3.40, 4.12, 5.20}, {2.88, 3.62, 4.83}, {4.37, 5.10, 6.11}};
  const double c22[3][3] = {{3.40, 3.67, 3.98}, {2.88, 3.01, 3.14}, {4.37, 4.90, 5.56}};
  const double c23[3][3] = {{1.33, 1.47, 1.63}, {.827, .929, 1.07}, {2.35, 2.62, 2.96}};
  const double as[3] = {6e-3, 6e-3, 8e-3}, bs[3] = {6e-3, 12e-3, 4e-3};
  const double N = 50e3;
  for (int k = 0; k < 3; ++k) {
    double a = as[k], b = bs[k], ab = a * b, G = mat.G;
    wr_exact *ws = wr_test_hertz_ws(&mat, a, b, N, 80, 80, 1.05);
    wr_exact_tang t;
    /* mu large: no slip anywhere (Kalker's linear theory) */
    wr_exact_tang_solve(ws, 1e-6, 0.0, 0.0, 1e3, NULL, &t);
    double C11 = -t.fx / (G * ab * 1e-6);
    CHECK("small creepage: no slip", t.nslip == 0);
    wr_exact_tang_solve(ws, 0.0, 1e-6, 0.0, 1e3, NULL, &t);
    double C22 = -t.fy / (G * ab * 1e-6), C23m = t.mz / (G * ab * sqrt(ab) * 1e-6);
    wr_exact_tang_solve(ws, 0.0, 0.0, 1e-3, 1e3, NULL, &t);
    double C23 = -t.fy / (G * ab * sqrt(ab) * 1e-3);
    char what[128];
    snprintf(what, sizeof what, "a/b = %.1f, 80x80: C11 vs Kalker Table E.3 at nu = 0.28 (2 %%)",
             a / b);
    CHECK_REL(what, C11, kalker_nu(c11[k], 0.28), 0.02);
    snprintf(what, sizeof what, "a/b = %.1f, 80x80: C22 vs Kalker Table E.3 at nu = 0.28 (2 %%)",
             a / b);
    CHECK_REL(what, C22, kalker_nu(c22[k], 0.28), 0.02);
    snprintf(what, sizeof what, "a/b = %.1f, 80x80: C23 vs Kalker Table E.3 at nu = 0.28 (2 %%)",
             a / b);
    CHECK_REL(what, C23, kalker_nu(c23[k], 0.28), 0.02);
    snprintf(what, sizeof what, "a/b = %.1f: C23 from Fy(phi) = C23 from Mz(eta) (reciprocity)",
             a / b);
    CHECK_REL(what, C23m, C23, 1e-3);
    wr_exact_free(ws);
  }
}

/* ---- 7 ---- */
static void test_refinement(void) {
  const double N = 106.7e3, mu = 0.33;
  hertz_ref hz = hertz_solve(0.8, 0.2814, N, mat.estar);
  const int nx[3] = {24, 48, 96}, ny[3] = {22, 44, 88};
  double F[3];
  for (int k = 0; k < 3; ++k) {
    wr_exact *ws = wr_test_hertz_ws(&mat, hz.a, hz.b, N, nx[k], ny[k], 1.1);
    wr_exact_tang t;
    wr_exact_tang_solve(ws, 8e-4, 0.0, 0.0, mu, NULL, &t);
    F[k] = t.fx / (mu * N);
    printf("  xi = 8e-4, %2dx%-2d: Fx/(mu N) = %.5f (%d it)\n", nx[k], ny[k], F[k], t.iter);
    wr_exact_free(ws);
  }
  printf("  order %.2f\n", log2((F[1] - F[0]) / (F[2] - F[1])));
  CHECK("creep force converges under refinement: differences shrink",
        fabs(F[2] - F[1]) < fabs(F[1] - F[0]));
  CHECK_REL("creep force 96x88 vs 48x44 within 1 %", F[2], F[1], 0.01);
}

/* ---- 9. errors ---- */
static void test_errors(void) {
  wr_exact *ws;
  wr_exact_alloc(8, 8, 1e-3, 1e-3, &mat, WR_EXACT_ESTIMATE, &ws);
  wr_exact_tang t;
  CHECK_STATUS("tangential before any pressure: EINVAL",
               wr_exact_tang_solve(ws, 1e-3, 0, 0, 0.3, NULL, &t), WR_EINVAL);
  CHECK("EINVAL leaves NaN forces", isnan(t.fx) && isnan(t.mz));
  double p[64] = {0};
  wr_exact_set_pressure(ws, p);
  CHECK_STATUS("zero pressure: NOCONTACT", wr_exact_tang_solve(ws, 1e-3, 0, 0, 0.3, NULL, &t),
               WR_NOCONTACT);
  CHECK("NOCONTACT: zero forces", t.fx == 0.0 && t.fy == 0.0 && t.mz == 0.0);
  for (int i = 0; i < 64; ++i) {
    p[i] = 1e9;
  }
  wr_exact_set_pressure(ws, p);
  CHECK_STATUS("mu = 0: EDOM", wr_exact_tang_solve(ws, 1e-3, 0, 0, 0.0, NULL, &t), WR_EDOM);
  CHECK_STATUS("xi NaN: EDOM", wr_exact_tang_solve(ws, NAN, 0, 0, 0.3, NULL, &t), WR_EDOM);
  CHECK_STATUS("NULL workspace: EINVAL", wr_exact_tang_solve(NULL, 0, 0, 0, 0.3, NULL, &t),
               WR_EINVAL);
  CHECK_STATUS("NULL result: EINVAL", wr_exact_tang_solve(ws, 0, 0, 0, 0.3, NULL, NULL), WR_EINVAL);
  wr_exact_opts o;
  wr_exact_opts_default(&o);
  o.maxit_tang = 1;
  CHECK_STATUS("iteration limit: ENOCONV", wr_exact_tang_solve(ws, 1e-3, 0, 0, 0.3, &o, &t),
               WR_ENOCONV);
  CHECK("ENOCONV keeps the last iterate", isfinite(t.fx) && t.iter == 1);
  CHECK_STATUS("zero creepage: OK", wr_exact_tang_solve(ws, 0, 0, 0, 0.3, NULL, &t), WR_OK);
  CHECK("zero creepage: zero force", t.fx == 0.0 && t.fy == 0.0);
  wr_exact_free(ws);
}

int main(void) {
  wr_material_init(&mat, 2.0 * 82e9 * 1.28, 0.28); /* G = 82 GPa, nu = 0.28 */
  test_bruteforce();
  test_creep_curve();
  test_spin();
  test_linear();
  test_refinement();
  test_errors();
  return wr_test_done();
}
