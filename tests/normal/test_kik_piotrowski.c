/* test_kik_piotrowski.c -- the Kik-Piotrowski model (wr_normal_kik_piotrowski).
 *  - brute force: the Boussinesq displacement of the returned strip pressure at
 *    the point of maximum penetration, integrated with GSL's adaptive QAGS
 *    (nested, strip by strip), equals the approach delta -- the model's defining
 *    elastic condition (Piotrowski & Kik 2008) -- to 2e-4 (accuracy of the fast
 *    quadrature in src/normal/kik_piotrowski.c), also with yawed strips.
 *  - Hertz limit: with eps = 1/2 on a circular quadratic gap the model is Hertz
 *    exactly (area R delta, p0 a/R...); to the strip discretisation, 2e-3.
 *  - wheel-rail ellipse ratios a/b = 0.3 .. 3 with eps = 0.55, same fn as Hertz:
 *    the model's own approximation.  Measured here: area +6.6 % (circle) to
 *    +12.2 % (a/b = 0.3), p0 -6 % to -11 %, approach -2 % to -3 %.  Piotrowski &
 *    Kik chose eps = 0.55 as a compromise over the ellipse ratios; the checks
 *    bound the deviation at area +14 %, p0 -13 %, approach -4 % and require the
 *    signs (area over-, p0 under-estimated).
 *  - convergence under strip refinement, stiffness vs a central difference,
 *    mirror symmetry, a non-Hertzian (quartic) gap, status codes. */
#include <gsl/gsl_integration.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "gaps.h"
#include "testutil.h"
#include "wheelrail/hertz.h"
#include "wheelrail/normal.h"

typedef struct {
  double l, X, v;
  gsl_integration_workspace *wi;
} bf_par;

static double bf_inner(double t, void *vp) {
  bf_par *b = vp;
  double xi = t + b->X;
  return sqrt(fmax(0.0, (b->l - t) * (b->l + t))) / sqrt(xi * xi + b->v * b->v);
}

static double bf_outer(double v, void *vp) {
  bf_par *b = vp;
  b->v = v;
  gsl_function f = {bf_inner, b};
  double r, e;
  gsl_integration_qags(&f, -b->l, b->l, 0.0, 1e-10, 1000, b->wi, &r, &e);
  return r;
}

/* (1/(pi E*)) int p / r dA at (x0, u0) for the strip pressure of patch pt over gap g. */
static double brute_w(const wr_strips *g, const wr_patch *pt, double estar, double x0, double u0) {
  gsl_integration_workspace *wo = gsl_integration_workspace_alloc(1000);
  bf_par b = {0, 0, 0, gsl_integration_workspace_alloc(1000)};
  double sum = 0.0;
  for (int j = 0; j < g->n; ++j) {
    double l = 0.5 * (pt->xr[j] - pt->xl[j]);
    if (!(l > 0.0)) {
      continue;
    }
    double C = pt->pm[j] / l;
    b.l = l;
    b.X = g->xc[j] - x0;
    double v1 = g->u[j] - 0.5 * g->du - u0, v2 = v1 + g->du, r, e, tot = 0.0;
    gsl_function f = {bf_outer, &b};
    if (v1 < 0.0 && v2 > 0.0) {
      gsl_integration_qags(&f, v1, 0.0, 0.0, 1e-9, 1000, wo, &r, &e);
      tot += r;
      gsl_integration_qags(&f, 0.0, v2, 0.0, 1e-9, 1000, wo, &r, &e);
      tot += r;
    } else {
      gsl_integration_qags(&f, v1, v2, 0.0, 1e-9, 1000, wo, &r, &e);
      tot += r;
    }
    sum += C * tot;
  }
  gsl_integration_workspace_free(wo);
  gsl_integration_workspace_free(b.wi);
  return sum / (3.14159265358979323846 * estar);
}

/* the point of maximum penetration as the model defines it: vertex of the
 * parabola through the smallest gap and its neighbours */
static void max_point(const wr_strips *g, double *x0, double *u0) {
  int j = 0;
  for (int i = 1; i < g->n; ++i) {
    if (g->h[i] < g->h[j]) {
      j = i;
    }
  }
  double fm = g->h[j - 1], f0 = g->h[j], fp = g->h[j + 1];
  *u0 = g->u[j] - 0.5 * (fp - fm) / (fp - 2.0 * f0 + fm) * g->du;
  *x0 = g->xc[j];
}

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
  wr_normal_options opt;
  wr_normal_options_default(&opt);
  opt.model = WR_NORMAL_KIK_PIOTROWSKI;

  /* --- brute-force elastic condition --- */
  {
    const double ratios[3] = {0.4, 1.0, 2.5};
    for (int r = 0; r < 3; ++r) {
      for (int yaw = 0; yaw < 2; ++yaw) {
        int n = 61;
        double B = gap_B_for_ratio(A, ratios[r]);
        gap_poly(&s, n, gap_du(n, delta, B, 1.15), 0.3 * gap_du(n, delta, B, 1.15), delta, A, B,
                 yaw ? 0.0 : 2e3);
        if (yaw) {
          for (int j = 0; j < n; ++j) {
            s.xc[j] = 0.05 * s.u[j]; /* strip lead/lag under yaw */
          }
        }
        CHECK_STATUS("KP solve", wr_normal_kik_piotrowski(&s, 0.0, mat.estar, 0.55, &p), WR_OK);
        double x0, u0;
        max_point(&s, &x0, &u0);
        double w = brute_w(&s, &p, mat.estar, x0, u0);
        char what[160];
        snprintf(what, sizeof what,
                 "a/b=%.1f%s: Boussinesq w at the max penetration (GSL QAGS) / delta = 1",
                 ratios[r], yaw ? ", yawed strips xc = 0.05 u" : ", quartic term");
        CHECK_NEAR(what, w / p.delta, 1.0, 2e-4);
      }
    }
  }

  /* --- Hertz limit eps = 1/2, circle --- */
  {
    double B = A;
    wr_hertz_solve_approach(A, B, delta, mat.estar, &h);
    int n = 151;
    gap_poly(&s, n, gap_du(n, delta, B, 1.2), 0.0, delta, A, B, 0.0);
    opt.kp_epsilon = 0.5;
    double shift;
    CHECK_STATUS("KP eps 1/2, prescribed Hertz force",
                 wr_normal_solve_force(&s, &mat, &opt, h.fn, &p, &shift), WR_OK);
    CHECK_REL("eps 1/2 circle: approach = Hertz (2e-3)", p.delta, h.delta, 2e-3);
    CHECK_REL("eps 1/2 circle: area = pi a^2 (2e-3)", p.area, h.area, 2e-3);
    CHECK_REL("eps 1/2 circle: p0 = Hertz p0 (2e-3)", p.p0, h.p0, 2e-3);
    CHECK_REL("eps 1/2 circle: a = Hertz a (2e-3)", p.a, h.a, 2e-3);
    CHECK_REL("eps 1/2 circle: stiffness = 1.5 fn/delta (2e-2, strip entry)", p.stiffness,
              1.5 * p.fn / p.delta, 2e-2);
    opt.kp_epsilon = 0.55;
  }

  /* --- eps = 0.55 against Hertz for wheel-rail ratios (same force) --- */
  {
    const double ratios[5] = {0.3, 0.5, 1.0, 2.0, 3.0};
    for (int r = 0; r < 5; ++r) {
      double B = gap_B_for_ratio(A, ratios[r]);
      wr_hertz_solve_approach(A, B, delta, mat.estar, &h);
      int n = 151;
      gap_poly(&s, n, gap_du(n, delta, B, 1.3), 0.0, delta, A, B, 0.0);
      double shift;
      wr_normal_solve_force(&s, &mat, &opt, h.fn, &p, &shift);
      double ea = p.area / h.area - 1.0, ep = p.p0 / h.p0 - 1.0, ed = p.delta / h.delta - 1.0;
      double ae, be;
      wr_patch_equivalent_ellipse(&p, &ae, &be);
      printf(
          "   a/b = %.1f: KP/Hertz - 1: area %+.4f, p0 %+.4f, approach %+.4f, a %+.4f, b %+.4f\n",
          ratios[r], ea, ep, ed, p.a / h.a - 1.0, p.b / h.b - 1.0);
      char what[160];
      snprintf(what, sizeof what, "a/b=%.1f: KP area over Hertz in (0, +14 %%)", ratios[r]);
      CHECK(what, ea > 0.0 && ea < 0.14);
      snprintf(what, sizeof what, "a/b=%.1f: KP p0 under Hertz in (-13 %%, 0)", ratios[r]);
      CHECK(what, ep < 0.0 && ep > -0.13);
      snprintf(what, sizeof what, "a/b=%.1f: KP approach within 4 %% of Hertz", ratios[r]);
      CHECK(what, fabs(ed) < 0.04);
      snprintf(what, sizeof what, "a/b=%.1f: equivalent ellipse pi a_e b_e = area", ratios[r]);
      CHECK_REL(what, 3.14159265358979323846 * ae * be, p.area, 1e-12);
    }
  }

  /* --- convergence under strip refinement (fixed approach, a/b = 0.5) --- */
  {
    double B = gap_B_for_ratio(A, 0.5);
    double f[5];
    int ns[5] = {51, 101, 201, 401, 501};
    for (int k = 0; k < 5; ++k) {
      gap_poly(&s, ns[k], gap_du(ns[k], delta, B, 1.2), 0.0, delta, A, B, 0.0);
      wr_normal_kik_piotrowski(&s, 0.0, mat.estar, 0.55, &p);
      f[k] = p.fn;
    }
    for (int k = 0; k < 4; ++k) {
      printf("   n = %d: fn/fn(501) - 1 = %+.2e\n", ns[k], f[k] / f[4] - 1.0);
    }
    CHECK_REL("fn(101 strips) vs fn(501) (5e-4)", f[1], f[4], 5e-4);
    /* the strip description carries the force: sum (pi/2) pm l du = fn, and the
     * pressure lookup at the maximum gives p0 (quadratic gap: exact vertex) */
    double fs = 0.0;
    for (int j = 0; j < p.nstrip; ++j) {
      fs += 0.5 * 3.14159265358979323846 * p.pm[j] * 0.5 * (p.xr[j] - p.xl[j]) * p.du;
    }
    CHECK_REL("strip description: sum of strip forces = fn", fs, p.fn, 1e-13);
    CHECK_REL("wr_patch_pressure at (x_p0, u_p0) = p0 (midpoint strip, 501 strips: 1e-5)",
              wr_patch_pressure(&p, p.x_p0, p.u_p0), p.p0, 1e-5);
    CHECK_REL("fn(401 strips) vs fn(501) (5e-5)", f[3], f[4], 5e-5);
  }

  /* --- stiffness vs central difference; quartic gap --- */
  {
    int n = 151;
    double B = gap_B_for_ratio(A, 0.6);
    gap_poly(&s, n, gap_du(n, delta, B, 1.2), 0.0, delta, A, B, 5e3);
    wr_normal_kik_piotrowski(&s, 0.0, mat.estar, 0.55, &p);
    double ds = 2e-3 * delta;
    wr_normal_kik_piotrowski(&s, ds, mat.estar, 0.55, &q);
    double fp = q.fn;
    wr_normal_kik_piotrowski(&s, -ds, mat.estar, 0.55, &q);
    double fd = (fp - q.fn) / (2.0 * ds);
    printf("   stiffness %.6g, central difference %.6g\n", p.stiffness, fd);
    CHECK_REL("stiffness vs central difference of fn(shift) (strip entry: 1 %)", p.stiffness, fd,
              0.01);
    /* flat-bottomed quartic gap, B = 0 */
    double C4 = 2e4, du = 2.0 * 1.2 * pow(delta / C4, 0.25) / n;
    gap_poly(&s, n, du, 0.0, delta, A, 0.0, C4);
    CHECK_STATUS("quartic gap", wr_normal_kik_piotrowski(&s, 0.0, mat.estar, 0.55, &p), WR_OK);
    CHECK("quartic gap: finite positive fn, area, p0, stiffness",
          p.fn > 0.0 && p.area > 0.0 && p.p0 > 0.0 && p.stiffness > 0.0);
    double prev = 0.0, maxjump = 0.0;
    int mono = 1;
    for (int k = 0; k <= 100; ++k) {
      wr_normal_kik_piotrowski(&s, -0.9 * delta + k * 0.02 * delta, mat.estar, 0.55, &q);
      if (q.fn < prev) {
        mono = 0;
      }
      maxjump = fmax(maxjump, (q.fn - prev) / p.fn);
      prev = q.fn;
    }
    CHECK("quartic gap: fn(shift) non-decreasing over a sweep", mono);
    CHECK("quartic gap: steps below 8 % of fn per 2 % of delta", maxjump < 0.08);
  }

  /* --- two-lobed gap: one strip set, two loaded regions --- */
  {
    int n = 161;
    double u1 = 4e-3;
    s.n = n;
    s.du = 4.0 * u1 / n;
    s.iref = n / 2;
    for (int j = 0; j < n; ++j) {
      double u = (j - 0.5 * (n - 1)) * s.du;
      s.u[j] = u;
      s.h[j] = -delta + 3e5 * (u * u - u1 * u1) * (u * u - u1 * u1) + 1e-3 * u;
      s.ax[j] = A;
      s.xc[j] = 0.0;
    }
    CHECK_STATUS("two-lobed gap (tilted)", wr_normal_kik_piotrowski(&s, 0.0, mat.estar, 0.55, &p),
                 WR_OK);
    CHECK("two-lobed gap: two loaded regions, none at u = 0, positive fn",
          p.pm[n / 2] == 0.0 && p.pm[n / 4] > 0.0 && p.pm[3 * n / 4] > 0.0 && p.fn > 0.0);
    CHECK("two-lobed gap: the maximum on the deeper (u < 0) lobe", p.u_p0 < 0.0);
  }

  /* --- mirror symmetry --- */
  {
    int n = 121;
    double B = gap_B_for_ratio(A, 0.7), du = gap_du(n, delta, B, 1.3);
    gap_poly(&s, n, du, 0.21 * du, delta, A, B, 3e4);
    for (int j = 0; j < n; ++j) {
      s.h[j] += 2.0 * s.u[j] * s.u[j] * s.u[j];
      s.ax[j] = A * (1.0 + 20.0 * s.u[j]);
      s.xc[j] = 0.03 * s.u[j];
    }
    gap_mirror(&s, &s2);
    wr_normal_kik_piotrowski(&s, 0.0, mat.estar, 0.55, &p);
    wr_normal_kik_piotrowski(&s2, 0.0, mat.estar, 0.55, &q);
    CHECK_REL("mirror: same fn", q.fn, p.fn, 1e-12);
    CHECK_REL("mirror: same area", q.area, p.area, 1e-12);
    CHECK_REL("mirror: same p0", q.p0, p.p0, 1e-12);
    CHECK_REL("mirror: same stiffness", q.stiffness, p.stiffness, 1e-10);
    CHECK_NEAR("mirror: u_c -> -u_c (/du)", (q.u_c + p.u_c) / du, 0.0, 1e-10);
  }

  /* --- status codes --- */
  {
    double B = A;
    gap_poly(&s, 51, gap_du(51, delta, B, 1.2), 0.0, delta, A, B, 0.0);
    CHECK_STATUS("eps = 0 -> WR_EDOM", wr_normal_kik_piotrowski(&s, 0.0, mat.estar, 0.0, &p),
                 WR_EDOM);
    CHECK("... patch NaN", isnan(p.fn));
    CHECK_STATUS("eps > 1 -> WR_EDOM", wr_normal_kik_piotrowski(&s, 0.0, mat.estar, 1.5, &p),
                 WR_EDOM);
    CHECK_STATUS("E* < 0 -> WR_EDOM", wr_normal_kik_piotrowski(&s, 0.0, -1.0, 0.55, &p), WR_EDOM);
    CHECK_STATUS("no interpenetration -> WR_NOCONTACT",
                 wr_normal_kik_piotrowski(&s, -1.5 * delta, mat.estar, 0.55, &p), WR_NOCONTACT);
    CHECK("... fn = 0", p.fn == 0.0 && p.area == 0.0);
    s.ax[25] = -1.0;
    CHECK_STATUS("ax < 0 in contact -> WR_ENOTHERTZ",
                 wr_normal_kik_piotrowski(&s, 0.0, mat.estar, 0.55, &p), WR_ENOTHERTZ);
    gap_poly(&s, 51, gap_du(51, delta, B, 0.5), 0.0, delta, A, B, 0.0);
    CHECK_STATUS("patch wider than the strips -> WR_EDGE",
                 wr_normal_kik_piotrowski(&s, 0.0, mat.estar, 0.55, &p), WR_EDGE);
    s.iref = 51;
    CHECK_STATUS("iref out of range -> WR_EDOM",
                 wr_normal_kik_piotrowski(&s, 0.0, mat.estar, 0.55, &p), WR_EDOM);
  }
  for (size_t i = 0; i < sizeof store / sizeof store[0]; ++i) {
    free(store[i]);
  }
  return wr_test_done();
}
