/* test_semi_hertz.c -- the semi-Hertzian strip model (wr_normal_semi_hertz).
 *  - Hertz limit: on a quadratic gap -delta + A x^2 + B u^2 the model is Hertz
 *    by construction (src/normal/semi_hertz.c, docs/normal.md): a, b, p0 exact
 *    (1e-9: the parabola refinements are exact for a quadratic gap), fn and area
 *    to the strip quadrature (midpoint rule: fn O(du^2), area O(du^1.5)), for
 *    Hertz ratios a/b = 0.3 .. 3 and for strips not centred on the minimum.
 *  - convergence of fn and area under strip refinement (n = 51 .. 401).
 *  - stiffness = 1.5 fn/delta (Hertz) on the quadratic gap, and against a central
 *    difference of fn(shift) on a quartic gap.
 *  - mirror symmetry u -> -u; continuity and monotonicity on non-Hertzian gaps
 *    (quartic, two-lobed, conformal); status codes. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "gaps.h"
#include "testutil.h"
#include "wheelrail/hertz.h"
#include "wheelrail/normal.h"

int main(void) {
  /* the strips and patches, with heap storage of their own */
  wr_strips s, s2;
  wr_patch p, q;
  double *store[] = {
      wr_test_strips_storage(&s, WR_STRIPS_MAX), wr_test_strips_storage(&s2, WR_STRIPS_MAX),
      wr_test_patch_storage(&p, WR_STRIPS_MAX), wr_test_patch_storage(&q, WR_STRIPS_MAX)};
  wr_material mat;
  wr_material_init(&mat, 2.1e11, 0.28);
  const double A = 0.5 / 0.46, delta = 1e-4;
  wr_hertz h;

  /* --- Hertz limit for wheel-rail ellipse ratios --- */
  const double ratios[5] = {0.3, 0.5, 1.0, 2.0, 3.0};
  for (int r = 0; r < 5; ++r) {
    double B = gap_B_for_ratio(A, ratios[r]);
    wr_hertz_solve_approach(A, B, delta, mat.estar, &h);
    for (int off = 0; off < 2; ++off) {
      int n = 101;
      double du = gap_du(n, delta, B, 1.2);
      gap_poly(&s, n, du, off ? 0.37 * du : 0.0, delta, A, B, 0.0);
      char what[200];
      CHECK_STATUS("semi-hertz on a quadratic gap",
                   wr_normal_semi_hertz(&s, 0.0, mat.estar, NULL, &p), WR_OK);
      snprintf(what, sizeof what, "a/b=%.1f%s: a = Hertz a (exact by construction)", ratios[r],
               off ? " (strips off-centre)" : "");
      CHECK_REL(what, p.a, h.a, 1e-9);
      snprintf(what, sizeof what, "a/b=%.1f%s: b = Hertz b", ratios[r], off ? " (off-centre)" : "");
      CHECK_REL(what, p.b, h.b, 1e-9);
      snprintf(what, sizeof what, "a/b=%.1f%s: p0 = Hertz p0", ratios[r],
               off ? " (off-centre)" : "");
      CHECK_REL(what, p.p0, h.p0, 1e-9);
      snprintf(what, sizeof what, "a/b=%.1f%s: delta = Hertz delta", ratios[r],
               off ? " (off-centre)" : "");
      CHECK_REL(what, p.delta, h.delta, 1e-12);
      snprintf(what, sizeof what, "a/b=%.1f%s: fn = Hertz fn (midpoint rule, 101 strips: 1e-3)",
               ratios[r], off ? " (off-centre)" : "");
      CHECK_REL(what, p.fn, h.fn, 1e-3);
      snprintf(what, sizeof what, "a/b=%.1f%s: area = pi a b (midpoint rule on sqrt edges: 4e-3)",
               ratios[r], off ? " (off-centre)" : "");
      CHECK_REL(what, p.area, h.area, 4e-3);
      snprintf(what, sizeof what, "a/b=%.1f: stiffness = 1.5 fn_Hertz/delta", ratios[r]);
      CHECK_REL(what, p.stiffness, h.stiffness, 1e-9);
      CHECK("strip description: pm_j = p0 sqrt(1 - (u_j/b)^2) at the middle strip",
            fabs(p.pm[n / 2] - h.p0 * sqrt(1.0 - pow((s.u[n / 2]) / h.b, 2))) <= 1e-9 * h.p0);
    }
  }

  /* --- convergence under strip refinement (a/b = 0.5) --- */
  {
    double B = gap_B_for_ratio(A, 0.5);
    wr_hertz_solve_approach(A, B, delta, mat.estar, &h);
    double ef[4], ea[4];
    int ns[4] = {51, 101, 201, 401};
    for (int k = 0; k < 4; ++k) {
      gap_poly(&s, ns[k], gap_du(ns[k], delta, B, 1.2), 0.0, delta, A, B, 0.0);
      wr_normal_semi_hertz(&s, 0.0, mat.estar, NULL, &p);
      ef[k] = fabs(p.fn / h.fn - 1.0);
      ea[k] = fabs(p.area / h.area - 1.0);
      printf("   n = %d: |fn/fn_H - 1| = %.2e, |area/area_H - 1| = %.2e\n", ns[k], ef[k], ea[k]);
    }
    CHECK("fn error at 401 strips <= 1e-5 (O(du^2))", ef[3] <= 1e-5);
    CHECK("fn error falls with refinement (401 vs 51 strips: >= 30x)", ef[3] * 30.0 <= ef[0]);
    CHECK("area error at 401 strips <= 2e-4 (O(du^1.5))", ea[3] <= 2e-4);
    CHECK("area error falls with refinement (401 vs 51: >= 8x)", ea[3] * 8.0 <= ea[0]);
  }

  /* --- non-Hertzian gaps --- */
  {
    /* quartic (flat-bottomed) gap: h = -delta + 1e3 u^4 (B = 0: Hertz does not apply) */
    int n = 151;
    double C4 = 2e4, du = 2.0 * 1.2 * pow(delta / C4, 0.25) / n;
    gap_poly(&s, n, du, 0.0, delta, A, 0.0, C4);
    CHECK_STATUS("quartic gap", wr_normal_semi_hertz(&s, 0.0, mat.estar, NULL, &p), WR_OK);
    CHECK("quartic gap: finite positive fn, area, p0",
          p.fn > 0.0 && p.area > 0.0 && p.p0 > 0.0 && isfinite(p.stiffness));
    /* stiffness vs central difference (the shape changes with the approach: the
     * frozen-shape derivative is an approximation; measured ~2 %) */
    double ds = 1e-3 * delta;
    wr_normal_semi_hertz(&s, ds, mat.estar, NULL, &q);
    double fp = q.fn;
    wr_normal_semi_hertz(&s, -ds, mat.estar, NULL, &q);
    double fd = (fp - q.fn) / (2.0 * ds);
    printf("   quartic gap: stiffness %.6g, central difference %.6g\n", p.stiffness, fd);
    CHECK_REL("quartic gap: stiffness vs central difference (strip-count vs width: 1 %)",
              p.stiffness, fd, 0.01);
    /* monotone, continuous fn(shift) over a sweep */
    double prev = 0.0, maxjump = 0.0;
    int mono = 1;
    for (int k = 0; k <= 200; ++k) {
      double sh = -0.9 * delta + k * 0.01 * delta;
      wr_normal_semi_hertz(&s, sh, mat.estar, NULL, &q);
      if (q.fn < prev) {
        mono = 0;
      }
      if (k > 0) {
        maxjump = fmax(maxjump, (q.fn - prev) / p.fn);
      }
      prev = q.fn;
    }
    CHECK("quartic gap: fn(shift) non-decreasing over a sweep", mono);
    CHECK("quartic gap: no jump above 5 % of fn per 1 % of delta", maxjump < 0.05);

    /* two-lobed gap: h = -delta + C4 (u^2 - u1^2)^2: two patches in one strip set */
    double u1 = 4e-3;
    for (int j = 0; j < n; ++j) {
      double u = (j - 0.5 * (n - 1)) * (4.0 * u1 / n);
      s.u[j] = u;
      s.h[j] = -delta + 3e5 * (u * u - u1 * u1) * (u * u - u1 * u1);
    }
    s.du = 4.0 * u1 / n;
    CHECK_STATUS("two-lobed gap", wr_normal_semi_hertz(&s, 0.0, mat.estar, NULL, &p), WR_OK);
    CHECK("two-lobed gap: two separate loaded regions, none at u = 0",
          p.pm[n / 2] == 0.0 && p.pm[n / 4] > 0.0 && p.pm[3 * n / 4] > 0.0);
    CHECK_NEAR("two-lobed gap: symmetric, centroid at u = 0 (/du)", p.u_c / s.du, 0.0, 1e-9);

    /* conformal gap (flange root): slightly negative curvature at the minimum,
     * h = -delta - 0.05 u^2 + C4 u^4 plus a tilt */
    double du2 = 30e-3 / n;
    for (int j = 0; j < n; ++j) {
      double u = (j - 0.5 * (n - 1)) * du2;
      s.u[j] = u;
      s.h[j] = 1e-5 - 0.05 * u * u + 3e3 * u * u * u * u + 1e-3 * u;
    }
    s.du = du2;
    CHECK_STATUS("conformal gap", wr_normal_semi_hertz(&s, 6e-5, mat.estar, NULL, &p), WR_OK);
    printf("   conformal gap: fn %.4g N, a %.3f mm, b %.3f mm, p0 %.1f MPa\n", p.fn, p.a * 1e3,
           p.b * 1e3, p.p0 * 1e-6);
    CHECK("conformal gap: wide patch (b > 2 a; Hertz would need B > 0)",
          p.b > 2.0 * p.a && p.fn > 0.0);
  }

  /* --- mirror symmetry u -> -u --- */
  {
    int n = 121;
    double B = gap_B_for_ratio(A, 0.7), du = gap_du(n, delta, B, 1.3);
    gap_poly(&s, n, du, 0.21 * du, delta, A, B, 3e4);
    for (int j = 0; j < n; ++j) {
      s.h[j] += 2e-3 * s.u[j] * s.u[j] * s.u[j] * 1e3; /* asymmetric cubic term */
      s.ax[j] = A * (1.0 + 20.0 * s.u[j]);
    }
    gap_mirror(&s, &s2);
    wr_normal_semi_hertz(&s, 0.0, mat.estar, NULL, &p);
    wr_normal_semi_hertz(&s2, 0.0, mat.estar, NULL, &q);
    CHECK_REL("mirror: same fn", q.fn, p.fn, 1e-13);
    CHECK_REL("mirror: same area", q.area, p.area, 1e-13);
    CHECK_REL("mirror: same p0", q.p0, p.p0, 1e-13);
    CHECK_NEAR("mirror: u_c -> -u_c (/du)", (q.u_c + p.u_c) / du, 0.0, 1e-10);
    CHECK_NEAR("mirror: u_p0 -> -u_p0 (/du)", (q.u_p0 + p.u_p0) / du, 0.0, 1e-10);
  }

  /* --- status codes --- */
  {
    double B = gap_B_for_ratio(A, 1.0);
    gap_poly(&s, 51, gap_du(51, delta, B, 1.2), 0.0, delta, A, B, 0.0);
    CHECK_STATUS("gap nowhere negative -> WR_NOCONTACT",
                 wr_normal_semi_hertz(&s, -2.0 * delta, mat.estar, NULL, &p), WR_NOCONTACT);
    CHECK("... fn = 0, empty strips", p.fn == 0.0 && p.nstrip == 51 && p.pm[25] == 0.0);
    gap_poly(&s, 51, gap_du(51, delta, B, 0.8), 0.0, delta, A, B, 0.0);
    CHECK_STATUS("strips narrower than the patch -> WR_EDGE",
                 wr_normal_semi_hertz(&s, 0.0, mat.estar, NULL, &p), WR_EDGE);
    CHECK("... result still valid", p.fn > 0.0);
    gap_poly(&s, 51, gap_du(51, delta, B, 1.2), 0.0, delta, A, B, 0.0);
    s.ax[20] = 0.0;
    CHECK_STATUS("ax = 0 in contact -> WR_ENOTHERTZ",
                 wr_normal_semi_hertz(&s, 0.0, mat.estar, NULL, &p), WR_ENOTHERTZ);
    CHECK("... patch NaN", isnan(p.fn) && isnan(p.p0));
    s.ax[20] = A;
    s.h[3] = NAN;
    CHECK_STATUS("NaN gap -> WR_EDOM", wr_normal_semi_hertz(&s, 0.0, mat.estar, NULL, &p), WR_EDOM);
    s.h[3] = 0.0;
    s.n = 0;
    CHECK_STATUS("n = 0 -> WR_EDOM", wr_normal_semi_hertz(&s, 0.0, mat.estar, NULL, &p), WR_EDOM);
    s.n = 51;
    s.u[10] += 0.3 * s.du;
    CHECK_STATUS("non-uniform u -> WR_EDOM", wr_normal_semi_hertz(&s, 0.0, mat.estar, NULL, &p),
                 WR_EDOM);
  }
  for (size_t i = 0; i < sizeof store / sizeof store[0]; ++i) {
    free(store[i]);
  }
  return wr_test_done();
}
