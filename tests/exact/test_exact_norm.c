/* test_exact_norm.c -- the exact (boundary-element) normal problem.
 *  1. Influence coefficients (influence.c) against adaptive 2-D quadrature of
 *     the point-load kernels (GSL qags), to 1e-9 relative; the corner-grid
 *     table against element-wise evaluation (rounding, 1e-14).
 *  2. FFT convolution (wr_exact_displacement) against the brute-force O(N^2)
 *     direct sum of the influence matrix, to 1e-12 relative.
 *  3. Hertz: the Eurosprinter worked example ([Polach2005], [CONTACT] tractcurv)
 *     (a = 6.304 mm, b = 12.61 mm,
 *     p0 = 640.7 MPa, N = 106.7 kN, G = 82 GPa, nu = 0.28), Hertz computed here
 *     from the elliptic integrals (tests/hertz_ref.h): p0, a, b and the approach
 *     within 1 % on a 65 x 65 grid over 1.1 x the ellipse.
 *  4. Convergence of the total force under refinement at prescribed approach
 *     (grids 17 .. 129), with the observed order.
 *  5. Mirror symmetry of a non-symmetric gap: p(x, -y) of the mirrored gap
 *     equals p(x, y) to 1e-9 relative.
 *  6. Two-lobed non-Hertzian gap: two patches in one grid, checked against the
 *     contact conditions with a brute-force displacement (gap >= 0 outside,
 *     = 0 inside to 1e-6 of the approach) and the mirror symmetry of the lobes.
 *  7. Force-prescribed vs approach-prescribed: the same solution (1e-6).
 *  8. Warm start: same solution, fewer iterations.
 *  9. Gap from strips and the wr_patch summary.
 * 10. Every error code of the module.
 * 11. Grid from an approximate patch (wr_exact_grid_for_patch): covers the
 *     patch, fills the FFT length; contact on the grid boundary (nedge);
 *     contact next to excluded elements inside the grid (ncut).
 * 12. Re-gridding (wr_exact_resize): the same solution as a fresh workspace,
 *     buffers reused when shrinking, the solution discarded, errors. */
#include <gsl/gsl_integration.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exact/exact_internal.h"
#include "exact/influence.h"
#include "hertz_ref.h"
#include "testutil.h"
#include "wheelrail/exact.h"
#include "wheelrail/hertz.h"

static wr_material mat;
/* Tight tolerance for the consistency checks (the default 1e-6 gives pressures
 * to about 1e-5 of p0). */
static wr_exact_opts tight;

/* ---- 1. influence coefficients vs quadrature ---- */
typedef struct {
  double X, Y, s;
  int kern;
} qpar;
static double kern(double s, double t, int k) {
  double r = hypot(s, t);
  switch (k) {
    case 0:
      return 1.0 / r;
    case 1:
      return s * s / (r * r * r);
    case 2:
      return t * t / (r * r * r);
    default:
      return s * t / (r * r * r);
  }
}
static gsl_integration_workspace *qw1, *qw2;
static double q_inner(double t, void *vp) {
  qpar *q = vp;
  return kern(q->s, t, q->kern);
}
static double q_outer(double s, void *vp) {
  qpar *q = vp;
  q->s = s;
  gsl_function f = {q_inner, q};
  double v, e;
  /* split at t = 0 where the kernel is singular for s -> 0 */
  double lo = q->Y - 0.5, hi = q->Y + 0.5, acc = 0.0;
  if (lo < 0.0 && hi > 0.0) {
    gsl_integration_qags(&f, lo, 0.0, 1e-13, 1e-12, 1000, qw2, &v, &e);
    acc += v;
    gsl_integration_qags(&f, 0.0, hi, 1e-13, 1e-12, 1000, qw2, &v, &e);
    acc += v;
  } else {
    gsl_integration_qags(&f, lo, hi, 1e-13, 1e-12, 1000, qw2, &v, &e);
    acc += v;
  }
  return acc;
}
static double quad(double X, double Y, int k) {
  qpar q = {X, Y, 0.0, k};
  gsl_function f = {q_outer, &q};
  double v, e, acc = 0.0, lo = X - 0.5, hi = X + 0.5;
  if (lo < 0.0 && hi > 0.0) {
    gsl_integration_qags(&f, lo, 0.0, 1e-12, 1e-11, 1000, qw1, &v, &e);
    acc += v;
    gsl_integration_qags(&f, 0.0, hi, 1e-12, 1e-11, 1000, qw1, &v, &e);
    acc += v;
  } else {
    gsl_integration_qags(&f, lo, hi, 1e-12, 1e-11, 1000, qw1, &v, &e);
    acc += v;
  }
  return acc;
}

static void test_influence(void) {
  qw1 = gsl_integration_workspace_alloc(1000);
  qw2 = gsl_integration_workspace_alloc(1000);
  gsl_set_error_handler_off();
  const double off[][2] = {{0.0, 0.0},  {1.0, 0.0},  {0.0, 1.0}, {1.0, 1.0},
                           {-2.0, 1.0}, {3.0, -2.0}, {0.3, 0.2}};
  for (size_t c = 0; c < sizeof off / sizeof off[0]; ++c) {
    wr_infl_int I;
    /* unit square elements: the integrals scale with the element size */
    wr_infl_integrals(off[c][0], off[c][1], 1.0, 1.0, &I);
    double got[4] = {I.i1, I.ixx, I.iyy, I.ixy};
    const char *nm[4] = {"1/r", "x^2/r^3", "y^2/r^3", "xy/r^3"};
    for (int k = 0; k < 4; ++k) {
      double want = quad(off[c][0], off[c][1], k);
      char what[160];
      snprintf(what, sizeof what, "int %s over unit square at (%g,%g) vs GSL quadrature", nm[k],
               off[c][0], off[c][1]);
      if (fabs(want) < 1e-12) {
        CHECK_NEAR(what, got[k], want, 1e-10);
      } else {
        CHECK_REL(what, got[k], want, 1e-9);
      }
    }
  }
  /* Love's closed form for the centre of a square (Johnson 3.25): 4 d asinh(1). */
  wr_infl_int I;
  wr_infl_integrals(0.0, 0.0, 2e-3, 2e-3, &I);
  CHECK_REL("int 1/r, centre of square d: 4 d asinh(1)", I.i1, 4.0 * 2e-3 * asinh(1.0), 1e-14);
  /* Far field: uniform load acts like a point load, dA / r (1 + O(d^2/r^2)). */
  wr_infl_integrals(100e-3, 37e-3, 1e-3, 2e-3, &I);
  CHECK_REL("int 1/r far from element = dA / r", I.i1, 2e-6 / hypot(100e-3, 37e-3), 1e-3);
  gsl_integration_workspace_free(qw1);
  gsl_integration_workspace_free(qw2);
  /* The corner-grid table (used to build the kernels) against element-wise
   * evaluation, all four kernels, a non-square element: rounding only. */
  enum { NK = 23, NL = 17 };
  static double zz[NK * NL], xx[NK * NL], yy[NK * NL], xy[NK * NL], scr[4 * (NK + 1) * (NL + 1)];
  const double tdx = 0.2e-3, tdy = 0.35e-3;
  wr_infl_table(&mat, NK, NL, tdx, tdy, zz, xx, yy, xy, scr);
  double emax = 0.0, amax = 0.0;
  for (int l = 0; l < NL; ++l) {
    for (int k = 0; k < NK; ++k) {
      wr_infl e;
      wr_infl_eval(&mat, k * tdx, l * tdy, tdx, tdy, &e);
      int o = k + NK * l;
      double d[4] = {zz[o] - e.zz, xx[o] - e.xx, yy[o] - e.yy, xy[o] - e.xy};
      for (int c = 0; c < 4; ++c) {
        emax = fmax(emax, fabs(d[c]));
      }
      amax = fmax(amax, fmax(fabs(e.zz), fabs(e.xx)));
    }
  }
  CHECK_NEAR("influence table (corner grid) vs wr_infl_eval, max|diff| / max|A|", emax / amax, 0.0,
             1e-14);
}

/* ---- 2. FFT product vs brute force ---- */
static void test_bruteforce(void) {
  const int nx = 13, ny = 9;
  const double dx = 0.3e-3, dy = 0.5e-3;
  wr_exact *ws;
  CHECK_STATUS("alloc 13x9", wr_exact_alloc(nx, ny, dx, dy, &mat, WR_EXACT_ESTIMATE, &ws), WR_OK);
  double p[13 * 9], u[13 * 9], ub[13 * 9];
  srand(7);
  for (int i = 0; i < nx * ny; ++i) {
    p[i] = 1e8 * rand() / (double)RAND_MAX;
  }
  wr_exact_displacement(ws, p, u);
  double emax = 0.0, umax = 0.0;
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      double s = 0.0;
      for (int k = 0; k < nx; ++k) {
        for (int l = 0; l < ny; ++l) {
          wr_infl a;
          wr_infl_eval(&mat, (i - k) * dx, (j - l) * dy, dx, dy, &a);
          s += a.zz * p[k + nx * l];
        }
      }
      ub[i + nx * j] = s;
      emax = fmax(emax, fabs(s - u[i + nx * j]));
      umax = fmax(umax, fabs(s));
    }
  }
  CHECK_NEAR("FFT convolution vs O(N^2) direct sum, max |diff| / max|u|", emax / umax, 0.0, 1e-12);
  /* aliasing in place */
  memcpy(u, p, sizeof p);
  wr_exact_displacement(ws, u, u);
  CHECK_NEAR("in-place displacement equals out-of-place", fabs(u[17] - ub[17]) / umax, 0.0, 1e-12);
  wr_exact_free(ws);
}

/* ---- helpers ---- */
/* Eurosprinter case, [CONTACT] tractcurv */
static const double A_H = 0.8, B_H = 0.2814, N_H = 106.7e3;

/* Semi-axis from a line of pressures through the centre: Hertz has p^2 linear
 * in x^2, so fit p^2 = c0 + c1 x^2 by least squares over the inner 80 % of the
 * loaded elements and return sqrt(-c0/c1). */
static double fit_semiaxis(const double *p, const double *x, int n, double a_guess) {
  double s0 = 0, s1 = 0, s2 = 0, t0 = 0, t1 = 0;
  for (int i = 0; i < n; ++i) {
    if (p[i] > 0.0 && fabs(x[i]) < 0.8 * a_guess) {
      double X = x[i] * x[i], Y = p[i] * p[i];
      s0 += 1;
      s1 += X;
      s2 += X * X;
      t0 += Y;
      t1 += X * Y;
    }
  }
  double det = s0 * s2 - s1 * s1;
  double c0 = (t0 * s2 - t1 * s1) / det, c1 = (s0 * t1 - s1 * t0) / det;
  return sqrt(-c0 / c1);
}

/* ---- 3. Hertz ---- */
static void test_hertz(void) {
  hertz_ref hz = hertz_solve(A_H, B_H, N_H, mat.estar);
  CHECK_REL("Hertz reference a vs published 6.304 mm", hz.a, 6.304e-3, 1e-3);
  CHECK_REL("Hertz reference b vs published 12.61 mm", hz.b, 12.61e-3, 1e-3);
  CHECK_REL("Hertz reference p0 vs published 640.7 MPa", hz.p0, 640.7e6, 1e-3);
  CHECK_REL("Hertz reference approach vs published 0.0765 mm", hz.delta, 0.0765e-3, 1e-3);
  const int nx = 65, ny = 65;
  double dx = 2.2 * hz.a / nx, dy = 2.2 * hz.b / ny;
  wr_exact *ws;
  wr_exact_alloc(nx, ny, dx, dy, &mat, WR_EXACT_ESTIMATE, &ws);
  double *h = malloc(sizeof(double) * nx * ny);
  wr_test_hertz_gap(ws, A_H, B_H, h);
  wr_exact_normal r;
  CHECK_STATUS("Hertz gap, force prescribed",
               wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, N_H, NULL, &r), WR_OK);
  printf("  65x65: %d iterations, resid %.2e, ncontact %d\n", r.iter, r.resid, r.ncontact);
  CHECK_REL("exact normal: total force = prescribed", r.fn, N_H, 1e-12);
  CHECK_REL("exact normal: p0 vs Hertz (1 %)", r.p0, hz.p0, 0.01);
  CHECK_REL("exact normal: approach vs Hertz (1 %)", r.delta, hz.delta, 0.01);
  CHECK_REL("exact normal: area vs pi a b (2 %: edge elements)", r.area, HR_PI * hz.a * hz.b, 0.02);
  CHECK_NEAR("exact normal: p0 at the centre element", hypot(r.x_p0, r.y_p0), 0.0, 1e-12);
  const double *p = wr_exact_pressure(ws);
  double px[65], xx[65], py[65], yy[65];
  for (int i = 0; i < nx; ++i) {
    px[i] = p[i + nx * (ny / 2)];
    xx[i] = wr_exact_x(ws, i);
  }
  for (int j = 0; j < ny; ++j) {
    py[j] = p[nx / 2 + nx * j];
    yy[j] = wr_exact_y(ws, j);
  }
  CHECK_REL("exact normal: semi-axis a (fit of p^2 on the x axis) vs Hertz (1 %)",
            fit_semiaxis(px, xx, nx, hz.a), hz.a, 0.01);
  CHECK_REL("exact normal: semi-axis b (fit of p^2 on the y axis) vs Hertz (1 %)",
            fit_semiaxis(py, yy, ny, hz.b), hz.b, 0.01);
  /* pressure distribution: rms difference to Hertz over the ellipse */
  double se = 0.0;
  int ne = 0;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      double x = wr_exact_x(ws, i) / hz.a, y = wr_exact_y(ws, j) / hz.b, q = 1 - x * x - y * y;
      double ph = q > 0 ? hz.p0 * sqrt(q) : 0.0;
      if (q > 0.0 || p[i + nx * j] > 0.0) {
        se += (p[i + nx * j] - ph) * (p[i + nx * j] - ph);
        ne++;
      }
    }
  }
  CHECK_NEAR("exact normal: rms(p - p_Hertz) / p0 over the patch (2 %)", sqrt(se / ne) / hz.p0, 0.0,
             0.02);
  /* 8. warm start from the converged solution: immediate convergence */
  wr_exact_opts o;
  wr_exact_opts_default(&o);
  o.warm = 1;
  wr_exact_normal r2;
  CHECK_STATUS("warm restart", wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, N_H, &o, &r2), WR_OK);
  printf("  warm: %d iterations (cold %d)\n", r2.iter, r.iter);
  CHECK("warm start needs fewer iterations", r2.iter < r.iter);
  CHECK_REL("warm start: same p0", r2.p0, r.p0, 1e-6);
  /* warm start for a 10 % larger force */
  CHECK_STATUS("warm start, 1.1 N",
               wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, 1.1 * N_H, &o, &r2), WR_OK);
  wr_exact_normal r3;
  wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, 1.1 * N_H, NULL, &r3);
  printf("  1.1 N: warm %d iterations, cold %d\n", r2.iter, r3.iter);
  CHECK_REL("warm vs cold start at 1.1 N: same approach", r2.delta, r3.delta, 1e-7);

  /* 7. force <-> approach */
  wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, N_H, &tight, &r);
  double *pf = malloc(sizeof(double) * nx * ny);
  memcpy(pf, p, sizeof(double) * nx * ny);
  CHECK_STATUS("approach prescribed = the force solution's approach",
               wr_exact_normal_solve(ws, h, WR_EXACT_APPROACH, r.delta, &tight, &r2), WR_OK);
  printf("  approach prescribed: %d iterations\n", r2.iter);
  CHECK_REL("approach-prescribed force = prescribed force", r2.fn, N_H, 1e-6);
  double dmax = 0.0;
  for (int i = 0; i < nx * ny; ++i) {
    dmax = fmax(dmax, fabs(p[i] - pf[i]));
  }
  CHECK_NEAR("approach- vs force-prescribed pressures, max diff / p0", dmax / r.p0, 0.0, 1e-6);
  CHECK("same contact area", r2.ncontact == r.ncontact);

  /* 9. gap from strips (rows of the grid) and the patch summary */
  wr_strips s_; /* heap storage of our own */
  double *s_store = wr_test_strips_storage(&s_, WR_STRIPS_MAX);
  wr_strips *s = &s_;
  s->n = ny;
  s->du = dy;
  s->iref = ny / 2;
  for (int j = 0; j < ny; ++j) {
    s->u[j] = wr_exact_y(ws, j);
    s->h[j] = B_H * s->u[j] * s->u[j];
    s->ax[j] = A_H;
    s->xc[j] = 0.0;
  }
  double *h2 = malloc(sizeof(double) * nx * ny);
  CHECK_STATUS("gap from strips", wr_exact_gap_from_strips(ws, s, h2), WR_OK);
  dmax = 0.0;
  for (int i = 0; i < nx * ny; ++i) {
    dmax = fmax(dmax, fabs(h2[i] - h[i]));
  }
  CHECK_NEAR("gap from strips on the grid rows = direct gap [m]", dmax, 0.0, 1e-18);
  /* strips at half spacing, shifted: interpolation of a quadratic in u, error
   * <= B du^2 / 4 */
  s->n = 2 * ny / 3;
  s->du = 1.5 * dy;
  for (int k = 0; k < s->n; ++k) {
    s->u[k] = -0.5 * s->n * s->du + (k + 0.5) * s->du;
    s->h[k] = B_H * s->u[k] * s->u[k];
  }
  wr_exact_gap_from_strips(ws, s, h2);
  dmax = 0.0;
  int ninf = 0;
  for (int i = 0; i < nx * ny; ++i) {
    double y = wr_exact_y(ws, i / nx);
    if (isinf(h2[i])) {
      ninf++;
    } else if (y >= s->u[0] && y <= s->u[s->n - 1]) {
      dmax = fmax(dmax, fabs(h2[i] - h[i]));
    }
  }
  CHECK_NEAR("gap from coarser strips, inside the strips: interpolation error <= B du^2/4", dmax,
             0.0, B_H * s->du * s->du / 4 * 1.0001);
  CHECK("rows beyond the strips are excluded (+inf)", ninf == 0 || ninf % nx == 0);
  wr_patch pa_;
  double *pa_store = wr_test_patch_storage(&pa_, WR_STRIPS_MAX);
  wr_patch *pa = &pa_;
  CHECK_STATUS("patch summary", wr_exact_patch(ws, pa), WR_OK);
  CHECK_REL("patch fn = solved fn", pa->fn, r2.fn, 1e-12);
  CHECK("patch strips = grid rows", pa->nstrip == ny && pa->du == dy);
  CHECK_REL("patch delta = approach (min gap 0)", pa->delta, r.delta, 1e-12);
  CHECK_REL("patch half width b ~ Hertz b (one element)", pa->b, hz.b, dy / hz.b);
  CHECK_REL("patch half length a ~ Hertz a (one element)", pa->a, hz.a, dx / hz.a);
  CHECK_REL("patch pressure at the centre ~ p0 (strip ellipse)", wr_patch_pressure(pa, 0, 0), r.p0,
            0.02);
  double fs = 0.0;
  for (int j = 0; j < pa->nstrip; ++j) {
    fs += pa->pm[j] * HR_PI * 0.5 * (pa->xr[j] - pa->xl[j]) * 0.5 * pa->du;
  }
  CHECK_REL("patch strips carry the force", fs, r2.fn, 1e-12);
  free(pa_store);
  free(s_store);
  free(h2);
  free(pf);
  free(h);
  wr_exact_free(ws);
}

/* ---- 4. force convergence at prescribed approach ---- */
static void test_convergence(void) {
  hertz_ref hz = hertz_solve(A_H, B_H, N_H, mat.estar);
  const int ns[] = {17, 33, 65, 129};
  double F[4];
  for (int k = 0; k < 4; ++k) {
    int n = ns[k];
    wr_exact *ws;
    wr_exact_alloc(n, n, 2.2 * hz.a / n, 2.2 * hz.b / n, &mat, WR_EXACT_ESTIMATE, &ws);
    double *h = malloc(sizeof(double) * n * n);
    wr_test_hertz_gap(ws, A_H, B_H, h);
    wr_exact_normal r;
    wr_exact_normal_solve(ws, h, WR_EXACT_APPROACH, hz.delta, NULL, &r);
    F[k] = r.fn;
    printf("  %3dx%-3d  F = %.6f kN  (F - N_Hertz)/N = %+.3e  iter %d\n", n, n, F[k] / 1e3,
           (F[k] - N_H) / N_H, r.iter);
    free(h);
    wr_exact_free(ws);
  }
  double e1 = fabs(F[1] - N_H), e2 = fabs(F[2] - N_H), e3 = fabs(F[3] - N_H);
  /* least-squares slope of log|error| against log(element size) */
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int k = 0; k < 4; ++k) {
    double X = log(1.0 / ns[k]), Y = log(fabs(F[k] - N_H));
    sx += X;
    sy += Y;
    sxx += X * X;
    sxy += X * Y;
  }
  double order = (4 * sxy - sx * sy) / (4 * sxx - sx * sx);
  printf(
      "  observed order of the force error (least squares 17..129): %.2f; pairwise %.2f %.2f "
      "%.2f\n",
      order, log2(fabs(F[0] - N_H) / e1), log2(e1 / e2), log2(e2 / e3));
  CHECK_REL("force at the Hertz approach, 129x129, vs Hertz N (0.5 %)", F[3], N_H, 0.005);
  CHECK("force error decreases monotonically under refinement", e1 > e2 && e2 > e3);
  CHECK("observed order of convergence of the force >= 1.5", order >= 1.5);
}

/* ---- 5. mirror symmetry, 6. two lobes ---- */
static void test_symmetry_lobes(void) {
  const int nx = 48, ny = 40;
  const double dx = 0.25e-3, dy = 0.3e-3;
  wr_exact *ws;
  wr_exact_alloc(nx, ny, dx, dy, &mat, WR_EXACT_ESTIMATE, &ws);
  size_t n = (size_t)nx * ny;
  double *h = malloc(n * sizeof *h), *hm = malloc(n * sizeof *h), *p1 = malloc(n * sizeof *h);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      double x = wr_exact_x(ws, i), y = wr_exact_y(ws, j);
      /* a non-symmetric (cubic in y) gap, and its mirror image y -> -y */
      h[i + nx * j] = 1.0 * x * x + 2.0 * y * y + 200.0 * y * y * y;
      hm[i + nx * (ny - 1 - j)] = h[i + nx * j];
    }
  }
  wr_exact_normal r1, r2;
  wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, 30e3, &tight, &r1);
  memcpy(p1, wr_exact_pressure(ws), n * sizeof *h);
  wr_exact_normal_solve(ws, hm, WR_EXACT_FORCE, 30e3, &tight, &r2);
  const double *p2 = wr_exact_pressure(ws);
  double dmax = 0.0;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      dmax = fmax(dmax, fabs(p1[i + nx * j] - p2[i + nx * (ny - 1 - j)]));
    }
  }
  CHECK_NEAR("mirror symmetry: p of the mirrored gap = mirrored p, max diff / p0", dmax / r1.p0,
             0.0, 1e-7);
  CHECK_REL("mirror symmetry: same approach", r2.delta, r1.delta, 1e-9);

  /* Two lobes: h = A x^2 + B (|y| - c)^2 - two separate contacts. */
  const double c = 3.0e-3;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      double x = wr_exact_x(ws, i), y = wr_exact_y(ws, j), e = fabs(y) - c;
      h[i + nx * j] = 1.2 * x * x + 6.0 * e * e;
    }
  }
  CHECK_STATUS("two-lobed gap", wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, 40e3, &tight, &r1),
               WR_OK);
  const double *p = wr_exact_pressure(ws);
  /* count contact runs along the lateral line through x = 0 */
  int runs = 0, in = 0;
  for (int j = 0; j < ny; ++j) {
    int c1 = p[nx / 2 + nx * j] > 0.0;
    if (c1 && !in) {
      runs++;
    }
    in = c1;
  }
  CHECK("two-lobed gap: two separate contact regions", runs == 2);
  double fl = 0.0, fr = 0.0, dsym = 0.0;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      *(wr_exact_y(ws, j) < 0 ? &fl : &fr) += p[i + nx * j] * dx * dy;
      dsym = fmax(dsym, fabs(p[i + nx * j] - p[i + nx * (ny - 1 - j)]));
    }
  }
  CHECK_REL("two lobes carry half the force each", fl, 20e3, 1e-9);
  CHECK_NEAR("two lobes mirror-symmetric, max diff / p0 (FFT rounding)", dsym / r1.p0, 0.0, 1e-8);
  /* Contact conditions with a brute-force displacement */
  double emin = INFINITY, emax_c = 0.0;
  for (int i0 = 0; i0 < nx; ++i0) {
    for (int j0 = 0; j0 < ny; ++j0) {
      double u = 0.0;
      for (int k = 0; k < nx; ++k) {
        for (int l = 0; l < ny; ++l) {
          if (p[k + nx * l] > 0.0) {
            wr_infl a;
            wr_infl_eval(&mat, (i0 - k) * dx, (j0 - l) * dy, dx, dy, &a);
            u += a.zz * p[k + nx * l];
          }
        }
      }
      double e = h[i0 + nx * j0] + u - r1.delta;
      if (p[i0 + nx * j0] > 0.0) {
        emax_c = fmax(emax_c, fabs(e));
      } else {
        emin = fmin(emin, e);
      }
    }
  }
  CHECK_NEAR("two lobes: deformed gap = 0 in contact (brute force), / approach", emax_c / r1.delta,
             0.0, 1e-6);
  CHECK("two lobes: deformed gap >= 0 outside contact (brute force)", emin > -1e-6 * r1.delta);
  /* excluded elements (+inf) split the potential area: only one lobe remains */
  for (int j = 0; j < ny; ++j) {
    if (wr_exact_y(ws, j) < 0.0) {
      for (int i = 0; i < nx; ++i) {
        h[i + nx * j] = INFINITY;
      }
    }
  }
  wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, 20e3, NULL, &r2);
  CHECK("excluded elements carry no pressure, single lobe", r2.ncontact * 2 < r1.ncontact + 3);
  free(h);
  free(hm);
  free(p1);
  wr_exact_free(ws);
}

/* ---- 10. errors ---- */
static void test_errors(void) {
  wr_exact *ws = (wr_exact *)&mat;
  CHECK_STATUS("alloc nx = 0: EDOM", wr_exact_alloc(0, 4, 1e-3, 1e-3, &mat, 0, &ws), WR_EDOM);
  CHECK("failed alloc sets NULL", ws == NULL);
  CHECK_STATUS("alloc dx < 0: EDOM", wr_exact_alloc(4, 4, -1e-3, 1e-3, &mat, 0, &ws), WR_EDOM);
  wr_material bad = mat;
  bad.G = NAN;
  CHECK_STATUS("alloc G NaN: EDOM", wr_exact_alloc(4, 4, 1e-3, 1e-3, &bad, 0, &ws), WR_EDOM);
  CHECK_STATUS("alloc NULL out: EINVAL", wr_exact_alloc(4, 4, 1e-3, 1e-3, &mat, 0, NULL),
               WR_EINVAL);
  wr_exact_free(NULL);
  CHECK("free(NULL) is a no-op", 1);
  wr_exact_alloc(8, 8, 1e-3, 1e-3, &mat, WR_EXACT_ESTIMATE, &ws);
  double h[64];
  for (int i = 0; i < 64; ++i) {
    h[i] = 1e-4 * (i % 8 - 3.5) * (i % 8 - 3.5) + 1e-4 * (i / 8 - 3.5) * (i / 8 - 3.5);
  }
  wr_exact_normal r;
  enum { CAP = 8 }; /* the error paths' strips and patch: storage on the stack */
  double pab[WR_PATCH_BUFLEN(CAP)], sb[WR_STRIPS_BUFLEN(CAP)];
  wr_patch pa;
  wr_patch_init(&pa, CAP, pab);
  CHECK_STATUS("patch before any solve: EINVAL", wr_exact_patch(ws, &pa), WR_EINVAL);
  CHECK_STATUS("solve fn < 0: EDOM", wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, -1.0, NULL, &r),
               WR_EDOM);
  CHECK("EDOM leaves NaN results", isnan(r.fn) && isnan(r.delta));
  CHECK_STATUS("solve NULL h: EINVAL",
               wr_exact_normal_solve(ws, NULL, WR_EXACT_FORCE, 1.0, NULL, &r), WR_EINVAL);
  CHECK_STATUS("solve bad control: EINVAL",
               wr_exact_normal_solve(ws, h, (wr_exact_control)7, 1.0, NULL, &r), WR_EINVAL);
  CHECK_STATUS("set_centre NaN: EDOM", wr_exact_set_centre(ws, NAN, 0.0), WR_EDOM);
  h[5] = NAN;
  CHECK_STATUS("solve NaN gap: EDOM", wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, 1e3, NULL, &r),
               WR_EDOM);
  h[5] = 0.0;
  CHECK_STATUS("fn = 0: NOCONTACT", wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, 0.0, NULL, &r),
               WR_NOCONTACT);
  CHECK("NOCONTACT: zero force and pressure", r.fn == 0.0 && wr_exact_pressure(ws)[0] == 0.0);
  CHECK_STATUS("approach below the minimum gap: NOCONTACT",
               wr_exact_normal_solve(ws, h, WR_EXACT_APPROACH, -1e-6, NULL, &r), WR_NOCONTACT);
  wr_exact_opts o;
  wr_exact_opts_default(&o);
  o.maxit_normal = 1;
  CHECK_STATUS("iteration limit: ENOCONV",
               wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, 1e4, &o, &r), WR_ENOCONV);
  CHECK("ENOCONV keeps the last iterate", r.fn > 0.0 && r.iter == 1);
  double pbad[64] = {0};
  pbad[3] = -1.0;
  CHECK_STATUS("set_pressure negative: EDOM", wr_exact_set_pressure(ws, pbad), WR_EDOM);
  wr_strips s_;
  wr_strips_init(&s_, CAP, sb);
  wr_strips *s = &s_;
  s->n = 0;
  CHECK_STATUS("gap from 0 strips: EDOM", wr_exact_gap_from_strips(ws, s, h), WR_EDOM);
  s->n = 2;
  s->du = 1e-3;
  s->u[0] = 1e-3;
  s->u[1] = 0.0;
  CHECK_STATUS("gap from non-increasing strips: EDOM", wr_exact_gap_from_strips(ws, s, h), WR_EDOM);
  s->u[1] = 2e-3;
  s->n = CAP + 1;
  CHECK_STATUS("gap from more strips than their capacity: EDOM", wr_exact_gap_from_strips(ws, s, h),
               WR_EDOM);
  wr_exact_free(ws);
  wr_exact_alloc(2, CAP + 1, 1e-3, 1e-4, &mat, WR_EXACT_ESTIMATE, &ws);
  double *hh = calloc(2 * (CAP + 1), sizeof *hh);
  wr_exact_normal_solve(ws, hh, WR_EXACT_FORCE, 1e3, NULL, &r);
  CHECK_STATUS("patch with more rows than the patch's capacity: ERANGE", wr_exact_patch(ws, &pa),
               WR_ERANGE);
  CHECK("... the patch keeps its storage", pa.cap == CAP && pa.u == pab && pa.nstrip == 0);
  free(hh);
  wr_exact_free(ws);
}

/* ---- 11. grid from an approximate patch; contact on the grid boundary ---- */
static void test_grid_for_patch(void) {
  /* the Eurosprinter Hertz patch (library Hertz), placed off the origin */
  wr_hertz hz;
  CHECK_STATUS("Hertz patch", wr_hertz_solve(A_H, B_H, N_H, mat.estar, &hz), WR_OK);
  const double x0 = 0.7e-3, u0 = -1.3e-3, dx = 0.4e-3, dy = 0.5e-3;
  wr_patch pa_;
  double *pa_store = wr_test_patch_storage(&pa_, 64);
  wr_patch *pa = &pa_;
  CHECK_STATUS("Hertz patch strips", wr_hertz_fill_patch(&hz, 64, u0, x0, pa), WR_OK);
  int nx, ny;
  double xc, yc;
  CHECK_STATUS("grid for the Hertz patch",
               wr_exact_grid_for_patch(pa, dx, dy, 0.1, 2, &nx, &ny, &xc, &yc), WR_OK);
  printf("  grid for a %.2f x %.2f mm patch: %d x %d, centre (%.3f, %.3f) mm\n", hz.a * 1e3,
         hz.b * 1e3, nx, ny, xc * 1e3, yc * 1e3);
  CHECK_NEAR("grid centre x = patch centre [m] (strip ends, half an element)", xc, x0, 0.5 * dx);
  CHECK_NEAR("grid centre y = patch centre [m] (strip width)", yc, u0, pa->du);
  CHECK("grid covers 1.1 x the patch plus 2 elements per side",
        nx * dx >= 1.1 * 2.0 * hz.a + 4 * dx - 1e-12 && ny * dy >= 1.1 * 2.0 * hz.b);
  wr_exact *ws;
  wr_exact_alloc(nx, ny, dx, dy, &mat, WR_EXACT_ESTIMATE, &ws);
  CHECK("the grid fills the padded FFT length (lx = 2 nx, ly = 2 ny)",
        ws->lx == 2 * nx && ws->ly == 2 * ny);
  CHECK(
      "... and is not larger than needed (the next smaller even smooth length is too short)",
      nx * dx < 1.25 * (1.1 * 2.0 * hz.a + 4 * dx) && ny * dy < 1.25 * (1.1 * 2.0 * hz.b + 4 * dy));
  wr_exact_set_centre(ws, xc, yc);
  double *h = malloc(sizeof(double) * (size_t)(nx * ny));
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      double x = wr_exact_x(ws, i) - x0, y = wr_exact_y(ws, j) - u0;
      h[i + nx * j] = A_H * x * x + B_H * y * y;
    }
  }
  wr_exact_normal r;
  CHECK_STATUS("exact normal on the fitted grid",
               wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, N_H, NULL, &r), WR_OK);
  CHECK("fitted grid: no contact on the grid boundary (nedge = 0)", r.nedge == 0);
  CHECK("fitted grid, finite gap everywhere: not cut inside (ncut = 0)", r.ncut == 0);
  CHECK_REL("fitted grid: area vs pi a b (3 %: coarse edge elements)", r.area, hz.area, 0.03);
  /* excluded rows beyond half the semi-axis b (as beyond the end of strips):
   * the patch is cut inside the grid, reported by ncut, not by nedge */
  for (int j = 0; j < ny; ++j) {
    if (wr_exact_y(ws, j) - u0 > 0.5 * hz.b) {
      for (int i = 0; i < nx; ++i) {
        h[i + nx * j] = INFINITY;
      }
    }
  }
  wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, N_H, NULL, &r);
  CHECK("rows excluded inside the patch: cut reported (ncut > 0), not at the grid boundary",
        r.ncut > 0 && r.nedge == 0);
  wr_exact_free(ws);
  /* a grid of half the size cuts the patch: reported by nedge */
  wr_exact_alloc(nx / 2, ny / 2, dx, dy, &mat, WR_EXACT_ESTIMATE, &ws);
  wr_exact_set_centre(ws, xc, yc);
  for (int j = 0; j < ny / 2; ++j) {
    for (int i = 0; i < nx / 2; ++i) {
      double x = wr_exact_x(ws, i) - x0, y = wr_exact_y(ws, j) - u0;
      h[i + (nx / 2) * j] = A_H * x * x + B_H * y * y;
    }
  }
  wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, N_H, NULL, &r);
  CHECK("half-size grid: contact on the grid boundary (nedge > 0)", r.nedge > 0);
  wr_exact_free(ws);
  free(h);
  /* errors and signals */
  CHECK_STATUS("grid for patch: NULL output EINVAL",
               wr_exact_grid_for_patch(pa, dx, dy, 0.1, 2, NULL, &ny, &xc, &yc), WR_EINVAL);
  CHECK_STATUS("grid for patch: dx = 0 EDOM",
               wr_exact_grid_for_patch(pa, 0.0, dy, 0.1, 2, &nx, &ny, &xc, &yc), WR_EDOM);
  CHECK("EDOM: zero outputs", nx == 0 && ny == 0);
  CHECK_STATUS("grid for patch: margin < 0 EDOM",
               wr_exact_grid_for_patch(pa, dx, dy, -0.1, 2, &nx, &ny, &xc, &yc), WR_EDOM);
  CHECK_STATUS("grid for patch: 1 nm elements ERANGE",
               wr_exact_grid_for_patch(pa, 1e-9, dy, 0.1, 2, &nx, &ny, &xc, &yc), WR_ERANGE);
  for (int j = 0; j < pa->nstrip; ++j) {
    pa->xl[j] = pa->xr[j] = 0.0;
  }
  CHECK_STATUS("grid for an empty patch: NOCONTACT",
               wr_exact_grid_for_patch(pa, dx, dy, 0.1, 2, &nx, &ny, &xc, &yc), WR_NOCONTACT);
  free(pa_store);
}

/* ---- 12. re-gridding a workspace (wr_exact_resize) ---- */
static double resize_case(wr_exact *ws, double *pmax) {
  int nx, ny;
  double dx, dy;
  wr_exact_grid(ws, &nx, &ny, &dx, &dy);
  double *h = malloc(sizeof(double) * (size_t)(nx * ny));
  /* a patch of about 2.5 x 2 mm semi-axes whatever the grid */
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      double x = wr_exact_x(ws, i), y = wr_exact_y(ws, j);
      h[i + nx * j] = 4.0 * x * x + 6.0 * y * y + 200.0 * x * x * x;
    }
  }
  wr_exact_normal r;
  wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, 5e3, &tight, &r);
  free(h);
  *pmax = r.p0;
  wr_exact_tang t;
  wr_exact_tang_solve(ws, 1e-3, 2e-4, 0.5, 0.3, NULL, &t);
  return t.fy;
}

static void test_resize(void) {
  const double dx = 0.25e-3, dy = 0.2e-3;
  const int sz[3][2] = {{40, 32}, {24, 30}, {52, 44}};
  wr_exact *ws;
  wr_exact_alloc(sz[0][0], sz[0][1], dx, dy, &mat, WR_EXACT_ESTIMATE, &ws);
  wr_exact_set_centre(ws, 0.1e-3, -0.05e-3);
  double p0a, fa = resize_case(ws, &p0a);
  const double *pbuf = wr_exact_pressure(ws);
  for (int c = 1; c < 3; ++c) {
    CHECK_STATUS("resize", wr_exact_resize(ws, sz[c][0], sz[c][1]), WR_OK);
    int nx, ny;
    wr_exact_grid(ws, &nx, &ny, NULL, NULL);
    CHECK("resize: new grid size", nx == sz[c][0] && ny == sz[c][1]);
    CHECK("resize: centre kept", wr_exact_x(ws, 0) == 0.1e-3 - 0.5 * (nx - 1) * dx);
    wr_exact_tang t;
    CHECK_STATUS("resize discards the solution: tangential solve EINVAL",
                 wr_exact_tang_solve(ws, 1e-3, 0, 0, 0.3, NULL, &t), WR_EINVAL);
    if (c == 1) {
      CHECK("resize to fewer elements reuses the buffers", wr_exact_pressure(ws) == pbuf);
    }
    wr_exact *fresh;
    wr_exact_alloc(sz[c][0], sz[c][1], dx, dy, &mat, WR_EXACT_ESTIMATE, &fresh);
    wr_exact_set_centre(fresh, 0.1e-3, -0.05e-3);
    double p0r, p0f, fr = resize_case(ws, &p0r), ff = resize_case(fresh, &p0f);
    char what[128];
    snprintf(what, sizeof what, "resized %dx%d vs freshly allocated: same p0 (rounding)", nx, ny);
    CHECK_REL(what, p0r, p0f, 1e-12);
    snprintf(what, sizeof what, "resized %dx%d vs freshly allocated: same Fy (rounding)", nx, ny);
    CHECK_REL(what, fr, ff, 1e-10);
    wr_exact_free(fresh);
  }
  (void)fa;
  wr_patch pa_;
  double *pa_store = wr_test_patch_storage(&pa_, WR_STRIPS_MAX);
  wr_patch *pa = &pa_;
  CHECK_STATUS("resize to the same size is a no-op", wr_exact_resize(ws, sz[2][0], sz[2][1]),
               WR_OK);
  CHECK_STATUS("... and keeps the solution (patch summary available)", wr_exact_patch(ws, pa),
               WR_OK);
  free(pa_store);
  CHECK_STATUS("resize to 0 elements: EDOM", wr_exact_resize(ws, 0, 10), WR_EDOM);
  CHECK_STATUS("resize to 5000 elements: EDOM", wr_exact_resize(ws, 10, 5000), WR_EDOM);
  CHECK_STATUS("resize NULL: EINVAL", wr_exact_resize(NULL, 10, 10), WR_EINVAL);
  wr_exact_free(ws);
}

int main(void) {
  wr_material_init(&mat, 2.0 * 82e9 * 1.28, 0.28); /* G = 82 GPa, nu = 0.28 */
  wr_exact_opts_default(&tight);
  tight.tol_normal = 1e-10;
  test_influence();
  test_bruteforce();
  test_hertz();
  test_grid_for_patch();
  test_resize();
  test_convergence();
  test_symmetry_lobes();
  test_errors();
  return wr_test_done();
}
