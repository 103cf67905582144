/* test_exact_transient.c -- an independent brute-force reference for the
 * steady-rolling exact tangential solver wr_exact_tang_solve: Kalker's
 * TRANSIENT rolling problem marched in time until it is steady.
 *
 * Why this is independent.  The library solves the steady-state discrete
 * problem (s_I = w_I + (u_I - u'_I)/dq, Coulomb's law per element) with a
 * FASTSIM-preconditioned, Anderson-accelerated fixed point and FFT
 * convolutions.  Here nothing of that is used.  Kalker's transient formulation
 * (Kalker 1990, Three-dimensional elastic bodies in rolling contact, sec. 5):
 * the body rolls by dq per time step; with the traction q^{n-1} of the
 * previous step known, the slip distance over the step is
 *     S_I = w_I dq + u_I(q^n) - u'_I(q^{n-1}),
 *     u_I(q) = sum_J A(x_I - x_J, y_I - y_J) q_J,
 *     u'_I(q) = sum_J A(x_I + dq - x_J, y_I - y_J) q_J
 * (material flows towards -x: the particle now at x_I was at x_I + dq), with
 * |q_I| <= mu p_I, S_I = 0 where |q_I| < mu p_I, q_I = -mu p_I S_I/|S_I| where
 * S_I != 0.  For every step this is the minimisation of the convex quadratic
 * 1/2 q.A q + c.q over the product of the discs |q_I| <= mu p_I (A symmetric
 * positive definite), solved here by plain element-by-element Gauss-Seidel
 * (Vollebregt's ConvexGS, J. Optim. Theory Appl. 2014): each element problem
 * with the others fixed is a 2-D trust-region problem (A_II is diagonal),
 * solved exactly by Newton on the secular equation.  Dense O(N^2) sums with
 * the element influence coefficients wr_infl_eval, no FFT.  Starting from
 * rest, the march is continued until q^n = q^{n-1}; then q solves exactly the
 * steady-rolling discrete problem, so the library must reproduce it.
 *
 * Checks, for spin-dominated partial slip (eta + phi, slip in two directions,
 * dq = dx and dx/2), pure longitudinal creepage (partial slip), full slip, and
 * a patch with a < b (xi + eta + phi): the forces Fx, Fy / (mu N) and
 * Mz / (mu N a) to 1e-7, every element traction to 1e-7 mu max p, and the
 * adhesion / slip states (a difference is allowed only where |q| is within
 * 1e-6 of the traction bound). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exact/exact_internal.h"
#include "exact/influence.h"
#include "testutil.h"
#include "wheelrail/exact.h"

static wr_material mat;

/* The dense transient system on the nc contact elements (p > 0). */
typedef struct ref_sys {
  int nc;
  int *grid;               /* contact element -> grid index */
  double *g;               /* traction bound mu p */
  double *a0x, *a0c, *a0y; /* A(x_I - x_J): xx, xy, yy, nc x nc, row I contiguous */
  double *a1x, *a1c, *a1y; /* A(x_I + dq - x_J), likewise */
  double *wx, *wy;         /* rigid slip at the element centres */
  double *qx, *qy, *px, *py, *cx, *cy, *ux, *uy; /* traction, previous, c0, u = A0 q */
  unsigned char *adh;                            /* 1: adhesion in the last sweep */
  double *mem;
} ref_sys;

static int ref_build(ref_sys *r, const wr_exact *ws, double mu, double dq, double xi, double eta,
                     double phi) {
  int nx, ny;
  double dx, dy;
  wr_exact_grid(ws, &nx, &ny, &dx, &dy);
  const double *p = wr_exact_pressure(ws);
  const size_t n = (size_t)nx * (size_t)ny;
  int nc = 0;
  for (size_t I = 0; I < n; ++I) {
    nc += p[I] > 0.0;
  }
  r->nc = nc;
  const size_t m = (size_t)nc, mm = m * m;
  /* influence coefficients by grid offset (k, l), |k| < nx, |l| < ny */
  const int kx = 2 * nx - 1, ky = 2 * ny - 1;
  const size_t nt = (size_t)kx * (size_t)ky;
  r->mem = malloc(sizeof(double) * (6 * mm + 11 * m + 6 * nt));
  r->grid = malloc(sizeof(int) * m);
  r->adh = malloc(m);
  if (r->mem == NULL || r->grid == NULL || r->adh == NULL) {
    return -1;
  }
  double *v = r->mem;
  r->a0x = v;
  r->a0c = v + mm;
  r->a0y = v + 2 * mm;
  r->a1x = v + 3 * mm;
  r->a1c = v + 4 * mm;
  r->a1y = v + 5 * mm;
  v += 6 * mm;
  double **vec[11] = {&r->g,  &r->wx, &r->wy, &r->qx, &r->qy, &r->px,
                      &r->py, &r->cx, &r->cy, &r->ux, &r->uy};
  for (int k = 0; k < 11; ++k) {
    *vec[k] = v;
    v += m;
  }
  double *t0x = v, *t0c = v + nt, *t0y = v + 2 * nt, *t1x = v + 3 * nt, *t1c = v + 4 * nt,
         *t1y = v + 5 * nt;
  for (int l = -(ny - 1); l < ny; ++l) {
    for (int k = -(nx - 1); k < nx; ++k) {
      size_t t = (size_t)(k + nx - 1) + (size_t)kx * (size_t)(l + ny - 1);
      wr_infl a0, a1;
      wr_infl_eval(&mat, k * dx, l * dy, dx, dy, &a0);
      wr_infl_eval(&mat, k * dx + dq, l * dy, dx, dy, &a1);
      t0x[t] = a0.xx;
      t0c[t] = a0.xy;
      t0y[t] = a0.yy;
      t1x[t] = a1.xx;
      t1c[t] = a1.xy;
      t1y[t] = a1.yy;
    }
  }
  int c = 0;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      size_t I = (size_t)i + (size_t)nx * (size_t)j;
      if (p[I] > 0.0) {
        double x = wr_exact_x(ws, i), y = wr_exact_y(ws, j);
        r->grid[c] = (int)I;
        r->g[c] = mu * p[I];
        r->wx[c] = xi - phi * y;
        r->wy[c] = eta + phi * x;
        c++;
      }
    }
  }
  for (int a = 0; a < nc; ++a) {
    int ia = r->grid[a] % nx, ja = r->grid[a] / nx;
    for (int b = 0; b < nc; ++b) {
      int k = ia - r->grid[b] % nx, l = ja - r->grid[b] / nx;
      size_t t = (size_t)(k + nx - 1) + (size_t)kx * (size_t)(l + ny - 1), e = a * m + b;
      r->a0x[e] = t0x[t];
      r->a0c[e] = t0c[t];
      r->a0y[e] = t0y[t];
      r->a1x[e] = t1x[t];
      r->a1c[e] = t1c[t];
      r->a1y[e] = t1y[t];
    }
  }
  return 0;
}

static void ref_free(ref_sys *r) {
  free(r->mem);
  free(r->grid);
  free(r->adh);
}

/* Element problem: minimise 1/2 q.D q + c.q over |q| <= g, D = diag(dxx, dyy)
 * > 0.  Adhesion (returns 1) when the unconstrained minimiser -D^-1 c is
 * admissible (then S = c + D q = 0); otherwise q = -(D + lam I)^-1 c on the
 * circle |q| = g, lam > 0 from Newton on the secular equation
 * 1/|q(lam)| = 1/g (increasing and concave in lam: monotone from lam = 0),
 * so that S = c + D q = -lam q, i.e. q = -g S/|S|. */
static int local_solve(double dxx, double dyy, double cx, double cy, double g, double *qx,
                       double *qy) {
  double tx = -cx / dxx, ty = -cy / dyy;
  if (tx * tx + ty * ty <= g * g) {
    *qx = tx;
    *qy = ty;
    return 1;
  }
  double lam = 0.0;
  for (int it = 0; it < 100; ++it) {
    double ex = dxx + lam, ey = dyy + lam, vx = cx / ex, vy = cy / ey;
    double q2 = vx * vx + vy * vy, qn = sqrt(q2);
    double dpsi = (vx * vx / ex + vy * vy / ey) / (q2 * qn);
    double step = (1.0 / g - 1.0 / qn) / dpsi;
    lam += step;
    if (!(fabs(step) > 1e-15 * lam)) {
      break;
    }
  }
  double vx = -cx / (dxx + lam), vy = -cy / (dyy + lam), sc = g / hypot(vx, vy);
  *qx = vx * sc;
  *qy = vy * sc;
  return 0;
}

/* The transient march from rest (q^0 = 0) until max|q^n - q^{n-1}| <= 1e-10
 * mu max p; every step by Gauss-Seidel sweeps, warm-started from q^{n-1},
 * until the largest change of a sweep is <= 1e-12 mu max p.  Returns 0 when
 * steady, -1 at the step or sweep limit. */
static int ref_march(ref_sys *r, double dq, int *nstep, long *nsweep, double *last) {
  const int nc = r->nc;
  const size_t m = (size_t)nc;
  double *qx = r->qx, *qy = r->qy, *px = r->px, *py = r->py, *ux = r->ux, *uy = r->uy;
  const double *g = r->g;
  double gmax = 0.0;
  for (int a = 0; a < nc; ++a) {
    gmax = fmax(gmax, g[a]);
  }
  memset(qx, 0, m * sizeof(double));
  memset(qy, 0, m * sizeof(double));
  *nstep = 0;
  *nsweep = 0;
  *last = INFINITY;
  double ch = INFINITY;
  for (int step = 1; step <= 20000; ++step) {
    memcpy(px, qx, m * sizeof(double));
    memcpy(py, qy, m * sizeof(double));
    /* c0 = w dq - u'(q^{n-1}) and u = A q (warm start q^n = q^{n-1}), dense */
    for (int a = 0; a < nc; ++a) {
      const double *bx = r->a1x + a * m, *bc = r->a1c + a * m, *by = r->a1y + a * m;
      const double *ax = r->a0x + a * m, *ac = r->a0c + a * m, *ay = r->a0y + a * m;
      double sx = 0.0, sy = 0.0, vx = 0.0, vy = 0.0;
      for (int b = 0; b < nc; ++b) {
        sx += bx[b] * px[b] + bc[b] * py[b];
        sy += bc[b] * px[b] + by[b] * py[b];
        vx += ax[b] * qx[b] + ac[b] * qy[b];
        vy += ac[b] * qx[b] + ay[b] * qy[b];
      }
      r->cx[a] = r->wx[a] * dq - sx;
      r->cy[a] = r->wy[a] * dq - sy;
      ux[a] = vx;
      uy[a] = vy;
    }
    /* The steps far from the steady state need not be solved to the last
     * digit (they only lead the march there): the sweeps stop at 1e-3 of the
     * previous step's change, and at 1e-12 mu max p once that is smaller. */
    const double tol = fmax(1e-12 * gmax, 1e-3 * ch);
    int conv = 0;
    for (int sw = 0; sw < 100000; ++sw) {
      double dmax = 0.0;
      ++*nsweep;
      for (int a = 0; a < nc; ++a) {
        const size_t e = a * m + a;
        const double dxx = r->a0x[e], dxy = r->a0c[e], dyy = r->a0y[e];
        /* the affine slip of element a with the others fixed: S = c + D q_a */
        double cx = r->cx[a] + ux[a] - (dxx * qx[a] + dxy * qy[a]);
        double cy = r->cy[a] + uy[a] - (dxy * qx[a] + dyy * qy[a]);
        double vx, vy;
        r->adh[a] = (unsigned char)local_solve(dxx, dyy, cx, cy, g[a], &vx, &vy);
        double ddx = vx - qx[a], ddy = vy - qy[a];
        if (ddx != 0.0 || ddy != 0.0) {
          /* u += A(:, a) dq_a; A symmetric, so column a = row a */
          const double *ax = r->a0x + a * m, *ac = r->a0c + a * m, *ay = r->a0y + a * m;
          for (int b = 0; b < nc; ++b) {
            ux[b] += ax[b] * ddx + ac[b] * ddy;
            uy[b] += ac[b] * ddx + ay[b] * ddy;
          }
          qx[a] = vx;
          qy[a] = vy;
          dmax = fmax(dmax, fmax(fabs(ddx), fabs(ddy)));
        }
      }
      if (dmax <= tol) {
        conv = 1;
        break;
      }
    }
    if (!conv) {
      return -1;
    }
    ch = 0.0;
    for (int a = 0; a < nc; ++a) {
      ch = fmax(ch, fmax(fabs(qx[a] - px[a]), fabs(qy[a] - py[a])));
    }
    *nstep = step;
    *last = ch / gmax;
    if (ch <= 1e-10 * gmax && tol <= 1e-12 * gmax) {
      return 0;
    }
  }
  return -1;
}

typedef struct tcase {
  const char *name;
  double a, b, N, mu;
  int nx, ny;
  double dqf; /* rolling step / dx */
  double xi, eta, phi;
} tcase;

static void run_case(const tcase *tc) {
  wr_exact *ws = wr_test_hertz_ws(&mat, tc->a, tc->b, tc->N, tc->nx, tc->ny, 1.0);
  if (ws == NULL) {
    return;
  }
  int nx, ny;
  double dx, dy;
  wr_exact_grid(ws, &nx, &ny, &dx, &dy);
  const double dq = tc->dqf * dx, mu = tc->mu, fs = mu * tc->N, ms = mu * tc->N * tc->a;
  char what[200];

  /* the library, tightly converged */
  CHECK_STATUS("set the rolling step", wr_exact_set_rolling_step(ws, dq), WR_OK);
  wr_exact_opts o;
  wr_exact_opts_default(&o);
  o.tol_tang = 1e-10;
  o.maxit_tang = 5000;
  wr_exact_tang t;
  snprintf(what, sizeof what, "%s: wr_exact_tang_solve at tol 1e-10", tc->name);
  CHECK_STATUS(what, wr_exact_tang_solve(ws, tc->xi, tc->eta, tc->phi, mu, &o, &t), WR_OK);
  const double *qx = wr_exact_traction_x(ws), *qy = wr_exact_traction_y(ws),
               *p = wr_exact_pressure(ws);
  const unsigned char *st = wr_exact_state(ws);

  /* the reference */
  ref_sys r;
  memset(&r, 0, sizeof r);
  if (ref_build(&r, ws, mu, dq, tc->xi, tc->eta, tc->phi) != 0) {
    CHECK("reference: allocation", 0);
    ref_free(&r);
    wr_exact_free(ws);
    return;
  }
  /* the self-influence is diagonal (A_xy(0, 0) = 0) */
  snprintf(what, sizeof what, "%s: A_xy(0, 0) / A_xx(0, 0) = 0", tc->name);
  CHECK_NEAR(what, r.a0c[0] / r.a0x[0], 0.0, 1e-14);
  int nstep;
  long nsweep;
  double last;
  snprintf(what, sizeof what, "%s: transient march reaches the steady state", tc->name);
  CHECK(what, ref_march(&r, dq, &nstep, &nsweep, &last) == 0);

  double fx = 0.0, fy = 0.0, mz = 0.0, gmax = 0.0, dqmax = 0.0;
  int nadh = 0, nslip = 0, nbord = 0, nmis = 0, nouter = 0;
  for (int a = 0; a < r.nc; ++a) {
    gmax = fmax(gmax, r.g[a]);
  }
  for (int a = 0; a < r.nc; ++a) {
    int I = r.grid[a];
    double x = wr_exact_x(ws, I % nx), y = wr_exact_y(ws, I / nx);
    fx += r.qx[a];
    fy += r.qy[a];
    mz += x * r.qy[a] - y * r.qx[a];
    dqmax = fmax(dqmax, fmax(fabs(r.qx[a] - qx[I]), fabs(r.qy[a] - qy[I])));
    nadh += r.adh[a];
    nslip += !r.adh[a];
    unsigned char want = r.adh[a] ? WR_EXACT_ADHESION : WR_EXACT_SLIP;
    if (st[I] != want) {
      /* a tie: both tractions at the bound (the slipping one is on it) */
      if (fabs(r.g[a] - hypot(r.qx[a], r.qy[a])) <= 1e-6 * r.g[a] &&
          fabs(r.g[a] - hypot(qx[I], qy[I])) <= 1e-6 * r.g[a]) {
        nbord++;
      } else {
        nmis++;
      }
    }
  }
  for (int I = 0; I < nx * ny; ++I) {
    if (!(p[I] > 0.0) && (st[I] != WR_EXACT_EXTERIOR || qx[I] != 0.0 || qy[I] != 0.0)) {
      nouter++;
    }
  }
  const double dA = dx * dy;
  fx *= dA;
  fy *= dA;
  mz *= dA;
  printf(
      "  %s (%dx%d, dq = %.2f dx): reference %d time steps, %ld Gauss-Seidel sweeps, last "
      "change %.1e; library %d iterations\n"
      "    Fx/(mu N) %.10f (library %.10f), Fy/(mu N) %.10f (%.10f), Mz/(mu N a) %.10f (%.10f)\n"
      "    max|q_ref - q_lib|/(mu max p) %.2e; adhesion %d/%d, slip %d/%d (ref/lib), %d state "
      "differences at the bound\n",
      tc->name, nx, ny, tc->dqf, nstep, nsweep, last, t.iter, fx / fs, t.fx / fs, fy / fs,
      t.fy / fs, mz / ms, t.mz / ms, dqmax / gmax, nadh, t.nadh, nslip, t.nslip, nbord);
  snprintf(what, sizeof what, "%s: Fx/(mu N), library vs transient reference", tc->name);
  CHECK_NEAR(what, t.fx / fs, fx / fs, 1e-7);
  snprintf(what, sizeof what, "%s: Fy/(mu N), library vs transient reference", tc->name);
  CHECK_NEAR(what, t.fy / fs, fy / fs, 1e-7);
  snprintf(what, sizeof what, "%s: Mz/(mu N a), library vs transient reference", tc->name);
  CHECK_NEAR(what, t.mz / ms, mz / ms, 1e-7);
  snprintf(what, sizeof what, "%s: max element traction difference / (mu max p)", tc->name);
  CHECK_NEAR(what, dqmax / gmax, 0.0, 1e-7);
  snprintf(what, sizeof what,
           "%s: element states agree (except where |q| is within 1e-6 of mu p): differences",
           tc->name);
  CHECK_NEAR(what, nmis, 0, 0);
  snprintf(what, sizeof what, "%s: no traction and exterior state where p = 0", tc->name);
  CHECK_NEAR(what, nouter, 0, 0);
  ref_free(&r);
  wr_exact_free(ws);
}

int main(void) {
  wr_material_init(&mat, 2.0 * 82e9 * 1.28, 0.28); /* G = 82 GPa, nu = 0.28 */
  const tcase cases[] = {
      {"eta + phi, dq = dx", 8e-3, 4e-3, 82e3, 0.3, 16, 12, 1.0, 0.0, -6.25e-4, 0.625},
      {"eta + phi, dq = dx/2", 8e-3, 4e-3, 82e3, 0.3, 16, 12, 0.5, 0.0, -6.25e-4, 0.625},
      {"xi = 1e-3 (partial slip)", 8e-3, 4e-3, 82e3, 0.3, 16, 12, 1.0, 1e-3, 0.0, 0.0},
      {"xi = 0.02, eta = -0.03 (full slip)", 8e-3, 4e-3, 82e3, 0.3, 16, 12, 1.0, 0.02, -0.03, 0.0},
      {"a < b, xi + eta + phi", 6.304e-3, 12.61e-3, 106.7e3, 0.33, 12, 14, 1.0, 8e-4, 2e-4, 0.3},
  };
  for (size_t k = 0; k < sizeof cases / sizeof cases[0]; ++k) {
    run_case(&cases[k]);
  }
  return wr_test_done();
}
