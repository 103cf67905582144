/* exact_tang.c -- Kalker's exact steady-state rolling contact problem (TANG)
 * on the half-space, quasi-identity, Coulomb friction.
 *
 * Discretisation (Kalker 1990, sec. 5.2; Vollebregt, CONTACT user guide,
 * "steady state rolling"): traction q_J = (qx, qy) uniform on element J, the
 * tangential displacement difference u_I = sum_J A(x_I - x_J) q_J at the
 * element centres (Cerruti's point load integrated over the element,
 * influence.c), and the relative slip of the wheel over the rail in steady
 * rolling, s = w - du/dx, discretised with the upstream difference
 *     s_I = w_I + (u_I - u_I') / dx,          I' = I + (1, 0),
 * the material moving towards -x (the patch travels in the rolling direction
 * +x).  Hence s = w + B q with the Toeplitz operator
 *     B(k, l) = (A(k dx, l dy) - A((k + 1) dx, l dy)) / dx,
 * applied with zero-padded FFTs like A_zz (exact_norm.c).  Rigid slip
 * w = (xi - phi y, eta + phi x) at the element centre.  With a rolling step
 * dq < dx (CONTACT's DQ, wr_exact_set_rolling_step) the upstream displacement
 * is that of the grid shifted by dq: B(k, l) = (A(k dx, l dy) - A(k dx + dq,
 * l dy)) / dq (Kalker's transient formulation at steady state); the model
 * problem of the solver below keeps the upstream-element difference.
 *
 * Conditions per element with traction bound g_I = mu p_I > 0:
 *     |q_I| <= g_I,  s_I = 0 if |q_I| < g_I,  q_I = -g_I s_I / |s_I| if s_I != 0,
 * and q_I = 0 where p_I = 0.
 *
 * Solver.  Plain Gauss-Seidel over the elements (Vollebregt's ConvexGS,
 * J. Optim. Theory Appl. 2014) converges for the *transient* problem, whose
 * matrix A/dt is symmetric positive definite, but not for steady rolling: B is
 * antisymmetric about k = -1/2 (B(-1-k) = -B(k)), the coupling of an element
 * with its upstream neighbour is as strong as its own diagonal, and a sweep in
 * the flow direction integrates the errors of the downstream tail (measured:
 * divergent already on a 24 x 22 grid, also with the full O(N^2) updates;
 * Vollebregt's SteadyGS, which solves line by line, was not re-implemented,
 * and a march with the exact upstream couplings of each line, K-banded, was
 * not faster than the scalar model below: docs/exact.md).  We use instead a preconditioned fixed
 * point, x = G(x), on the tractions of the contact elements:
 *   1. s = w + B x with FFTs (see exact_norm.c);
 *   2. G(x) = the solution of the *model* problem s~(q) = s + P (q - x) with
 *      P = (L/dx)(I - shift), i.e. FASTSIM's discretisation with flexibility
 *      L: marching every row from the leading edge, element by element, with
 *      the exact local slip constraint (stick trial q = -s*dx/L if |q| <= g,
 *      otherwise q = -g s* / abs(s*)).  B = D_x A and P = D_x L share the
 *      difference operator D_x, so the linearised iteration error is
 *      I - A/L (up to the displacement at the leading edge of each row): the
 *      ill-conditioned derivative structure is removed exactly;
 *   3. Anderson acceleration (Walker & Ni, SIAM J. Numer. Anal. 49 (2011)
 *      1715-1735), history WR_EXACT_ANDERSON, of the map G, the accelerated
 *      iterate projected onto |q| <= g.
 * Every iterate of G satisfies the friction law exactly; at the fixed point
 * the model term vanishes, so G(x) = x solves Kalker's discrete problem.
 * L = WR_EXACT_FLEX times the displacement of a unit uniform traction on the
 * contact area (estimated from the normal kernel).  Stop when
 * max |G(x) - x| <= tol min(mu max p, max |q|).  This is our own combination
 * (in the spirit of Vollebregt's FASTSIM-preconditioned steady-state solvers
 * in CONTACT; we did not have their exact description).  Cost per iteration:
 * two forward and two inverse FFTs of the padded grid plus O(N).
 *
 * Forces on the wheel: F = sum q dA, M_z = sum (x q_y - y q_x) dA.  Linear
 * theory (Kalker): F_x = -G a b C11 xi, F_y = -G a b C22 eta - G (ab)^1.5 C23 phi. */
#include <math.h>
#include <string.h>

#include "exact/exact_internal.h"

/* Model flexibility L of the preconditioner relative to the estimated largest
 * tangential compliance of the contact area.  Measured (Eurosprinter creep
 * curve, grids 24x22 .. 96x88): 0.1 minimises the iteration count, 0.05-0.2 are
 * within 30 %; 1.0 is 3-8 times slower.  See docs/exact.md. */
#define WR_EXACT_FLEX 0.1

static void tang_nan(wr_exact_tang *res) {
  res->fx = res->fy = res->mz = res->resid = NAN;
  res->nadh = res->nslip = res->iter = 0;
}

typedef struct tang_ctx {
  wr_exact *ws;
  double xi, eta, phi;
  double d; /* diagonal L/dx of the FASTSIM-like model [1/Pa] */
} tang_ctx;

/* s = w + B q for q = (qx, qy) (FFT). */
static void slip_of(const tang_ctx *c, const double *qx, const double *qy, double *sx, double *sy) {
  wr_exact *ws = c->ws;
  wr_exact_conv_tang(ws, qx, qy, sx, sy);
  const double x0 = wr_exact_x(ws, 0) + ws->w_offset * ws->dx;
  for (int j = 0; j < ws->ny; ++j) {
    const double wx = c->xi - c->phi * wr_exact_y(ws, j);
    double *rx = sx + (size_t)ws->nx * (size_t)j, *ry = sy + (size_t)ws->nx * (size_t)j;
    for (int i = 0; i < ws->nx; ++i) {
      rx[i] += wx;
      ry[i] += c->eta + c->phi * (x0 + i * ws->dx);
    }
  }
}

/* The preconditioned map G: given q (2n: qx | qy) with slip s = w + B q,
 * solve the model problem s~(g) = s + P (g - q), P = (L/dx)(I - shift), by
 * marching from the leading edge of every row (exactly as FASTSIM does), and
 * return g (2n).  Element problem: s~ = ss + d g with ss known; stick when
 * |ss| <= d bound, else g = -bound ss/|ss| (local_solve, isotropic case,
 * inlined: the march is a serial recurrence and dominates the O(N) work). */
static void march(const tang_ctx *c, const double *qx, const double *qy, const double *sx,
                  const double *sy, double *g, int nc) {
  wr_exact *ws = c->ws;
  const int nx = ws->nx, ny = ws->ny;
  const double d = c->d, id = 1.0 / c->d;
  for (int j = 0; j < ny; ++j) {
    double upx = 0.0, upy = 0.0; /* g - q of the upstream element */
    const size_t r = (size_t)nx * (size_t)j;
    for (int i = nx - 1; i >= 0; --i) {
      size_t I = (size_t)i + r;
      int k = ws->cmap[I];
      if (k < 0) {
        upx = upy = 0.0; /* q = g = 0 outside the contact */
        continue;
      }
      double ssx = sx[I] - d * (qx[I] + upx), ssy = sy[I] - d * (qy[I] + upy);
      double b = ws->gs[I], s2 = ssx * ssx + ssy * ssy, gx, gy;
      if (s2 * id * id <= b * b) {
        gx = -ssx * id;
        gy = -ssy * id;
        ws->state[I] = WR_EXACT_ADHESION;
      } else {
        double m = b / sqrt(s2);
        gx = -m * ssx;
        gy = -m * ssy;
        ws->state[I] = WR_EXACT_SLIP;
      }
      g[k] = gx;
      g[nc + k] = gy;
      upx = gx - qx[I];
      upy = gy - qy[I];
    }
  }
}

/* Small dense symmetric solve (Cholesky with a relative ridge): M x = b, m <= 16. */
static int chol_solve(double *M, double *b, int m) {
  double tr = 0.0;
  for (int a = 0; a < m; ++a) {
    tr += M[a * m + a];
  }
  if (!(tr > 0.0)) {
    return -1;
  }
  for (int a = 0; a < m; ++a) {
    M[a * m + a] += 1e-13 * tr;
  }
  for (int a = 0; a < m; ++a) {
    for (int k = 0; k < a; ++k) {
      M[a * m + a] -= M[a * m + k] * M[a * m + k];
    }
    if (!(M[a * m + a] > 0.0)) {
      return -1;
    }
    M[a * m + a] = sqrt(M[a * m + a]);
    for (int r = a + 1; r < m; ++r) {
      for (int k = 0; k < a; ++k) {
        M[r * m + a] -= M[r * m + k] * M[a * m + k];
      }
      M[r * m + a] /= M[a * m + a];
    }
  }
  for (int a = 0; a < m; ++a) {
    for (int k = 0; k < a; ++k) {
      b[a] -= M[a * m + k] * b[k];
    }
    b[a] /= M[a * m + a];
  }
  for (int a = m - 1; a >= 0; --a) {
    for (int k = a + 1; k < m; ++k) {
      b[a] -= M[k * m + a] * b[k];
    }
    b[a] /= M[a * m + a];
  }
  return 0;
}

wr_status wr_exact_tang_solve(wr_exact *ws, double xi, double eta, double phi, double mu,
                              const wr_exact_opts *opts, wr_exact_tang *res) {
  if (res == NULL) {
    return WR_EINVAL;
  }
  tang_nan(res);
  if (ws == NULL) {
    return WR_EINVAL;
  }
  wr_exact_opts def;
  if (opts == NULL) {
    wr_exact_opts_default(&def);
    opts = &def;
  }
  const int nx = ws->nx, ny = ws->ny;
  const size_t n = (size_t)nx * (size_t)ny;
  double *qx = ws->qx, *qy = ws->qy, *sx = ws->sx, *sy = ws->sy, *gb = ws->gs;
  int warm = opts->warm && ws->have_q;
  ws->have_q = 0;
  if (!isfinite(xi) || !isfinite(eta) || !isfinite(phi) || !(mu > 0.0) || !isfinite(mu) ||
      !(opts->tol_tang > 0.0) || opts->maxit_tang < 1) {
    return WR_EDOM;
  }
  if (!ws->have_p) {
    return WR_EINVAL;
  }
  double gmax = 0.0;
  int nc = 0;
  for (size_t i = 0; i < n; ++i) {
    gb[i] = ws->p[i] > 0.0 ? mu * ws->p[i] : 0.0;
    gmax = gb[i] > gmax ? gb[i] : gmax;
    ws->state[i] = WR_EXACT_EXTERIOR;
    if (gb[i] > 0.0) {
      ws->cmap[i] = nc;
      ws->corr[nc++] = (int)i;
    } else {
      ws->cmap[i] = -1;
    }
  }
  if (!(gmax > 0.0)) {
    memset(qx, 0, n * sizeof *qx);
    memset(qy, 0, n * sizeof *qy);
    memset(sx, 0, n * sizeof *sx);
    memset(sy, 0, n * sizeof *sy);
    res->fx = res->fy = res->mz = 0.0;
    res->resid = 0.0;
    ws->have_q = 1;
    return WR_NOCONTACT;
  }
  /* Anderson vectors live on the contact elements only: (qx | qy) of the list. */
  const size_t m2 = 2 * (size_t)nc;
  const int *clist = ws->corr;
  double *x = ws->aq, *g = ws->ag, *gprev = ws->ag + m2, *f = ws->af, *fprev = ws->af + m2;
  for (int k = 0; k < nc; ++k) {
    size_t I = (size_t)clist[k];
    double ax = 0.0, ay = 0.0;
    if (warm) {
      double m = sqrt(qx[I] * qx[I] + qy[I] * qy[I]), sc = m > gb[I] ? gb[I] / m : 1.0;
      ax = qx[I] * sc;
      ay = qy[I] * sc;
    }
    x[k] = ax;
    x[nc + k] = ay;
  }
  memset(qx, 0, n * sizeof *qx);
  memset(qy, 0, n * sizeof *qy);
  /* Flexibility of the model: the tangential displacement of a unit uniform
   * traction on the contact area, estimated from the normal one, u_t ~
   * (1 - nu/2)/(1 - nu) u_z (the mean of the xx kernel over directions). */
  for (size_t i = 0; i < n; ++i) {
    ws->sbx[i] = gb[i] > 0.0 ? 1.0 : 0.0;
  }
  wr_exact_conv_normal(ws, ws->sbx, ws->sby);
  double umax = 0.0;
  for (size_t i = 0; i < n; ++i) {
    umax = ws->sby[i] > umax ? ws->sby[i] : umax;
  }
  const double nu = ws->mat.nu;
  tang_ctx c = {ws, xi, eta, phi, WR_EXACT_FLEX * (1.0 - 0.5 * nu) / (1.0 - nu) * umax / ws->dx};

  /* Anderson acceleration (Walker & Ni, SIAM J. Numer. Anal. 49 (2011) 1715)
   * of the fixed point x = G(x), history am, Gram matrix updated by one row
   * and column per iteration. */
  const int am = ws->am;
  int hist = 0, head = 0;
  double M[WR_EXACT_ANDERSON * WR_EXACT_ANDERSON], rhs[WR_EXACT_ANDERSON];
  double gram[WR_EXACT_ANDERSON * WR_EXACT_ANDERSON];
  wr_status st = WR_ENOCONV;
  double resid = INFINITY;
  int it;
  for (it = 1; it <= opts->maxit_tang; ++it) {
    for (int k = 0; k < nc; ++k) {
      qx[clist[k]] = x[k];
      qy[clist[k]] = x[nc + k];
    }
    slip_of(&c, qx, qy, ws->sbx, ws->sby);
    march(&c, qx, qy, ws->sbx, ws->sby, g, nc);
    double dmax = 0.0, qmax = 0.0;
    for (size_t i = 0; i < m2; ++i) {
      f[i] = g[i] - x[i];
      double af = fabs(f[i]), ag = fabs(g[i]);
      dmax = af > dmax ? af : dmax;
      qmax = ag > qmax ? ag : qmax;
    }
    /* relative to the traction scale (the bound, or the traction itself when
     * it stays far below the bound as for small creepage) */
    resid = dmax > 0.0 ? dmax / (gmax < qmax ? gmax : qmax) : 0.0;
    if (resid <= opts->tol_tang) {
      memcpy(x, g, m2 * sizeof *x);
      st = WR_OK;
      break;
    }
    if (it > 1) {
      double *df = ws->adf + (size_t)head * m2, *dg = ws->adg + (size_t)head * m2;
      for (size_t i = 0; i < m2; ++i) {
        df[i] = f[i] - fprev[i];
        dg[i] = g[i] - gprev[i];
      }
      if (hist < am) {
        hist++;
      }
      head = (head + 1) % am;
    }
    memcpy(fprev, f, m2 * sizeof *f);
    memcpy(gprev, g, m2 * sizeof *g);
    int ok = 0;
    if (hist > 0) {
      /* one fused pass per history column: the new Gram entry and the
       * right-hand side, four accumulators each (reductions do not vectorise
       * otherwise) */
      int newest = (head + am - 1) % am;
      const double *dn = ws->adf + (size_t)newest * m2;
      for (int a = 0; a < hist; ++a) {
        const double *fa = ws->adf + (size_t)a * m2;
        double s0 = 0, s1 = 0, s2 = 0, s3 = 0, r0 = 0, r1 = 0, r2 = 0, r3 = 0;
        size_t i = 0;
        for (; i + 4 <= m2; i += 4) {
          s0 += fa[i] * dn[i];
          s1 += fa[i + 1] * dn[i + 1];
          s2 += fa[i + 2] * dn[i + 2];
          s3 += fa[i + 3] * dn[i + 3];
          r0 += fa[i] * f[i];
          r1 += fa[i + 1] * f[i + 1];
          r2 += fa[i + 2] * f[i + 2];
          r3 += fa[i + 3] * f[i + 3];
        }
        for (; i < m2; ++i) {
          s0 += fa[i] * dn[i];
          r0 += fa[i] * f[i];
        }
        if (it > 1) {
          gram[a * am + newest] = gram[newest * am + a] = (s0 + s1) + (s2 + s3);
        }
        rhs[a] = (r0 + r1) + (r2 + r3);
      }
      for (int a = 0; a < hist; ++a) {
        for (int b = 0; b < hist; ++b) {
          M[a * hist + b] = gram[a * am + b];
        }
      }
      ok = chol_solve(M, rhs, hist) == 0;
    }
    memcpy(x, g, m2 * sizeof *x);
    if (ok) {
      for (int a = 0; a < hist; ++a) {
        const double *ga = ws->adg + (size_t)a * m2;
        for (size_t i = 0; i < m2; ++i) {
          x[i] -= rhs[a] * ga[i];
        }
      }
      /* keep the iterate admissible: |q| <= g */
      for (int k = 0; k < nc; ++k) {
        double b = gb[clist[k]], m = x[k] * x[k] + x[nc + k] * x[nc + k];
        if (m > b * b) {
          double sc = b / sqrt(m);
          x[k] *= sc;
          x[nc + k] *= sc;
        }
      }
    }
  }
  if (it > opts->maxit_tang) {
    it = opts->maxit_tang;
  }
  for (int k = 0; k < nc; ++k) {
    qx[clist[k]] = x[k];
    qy[clist[k]] = x[nc + k];
  }
  /* final slips from the final tractions; forces */
  slip_of(&c, qx, qy, sx, sy);
  const double dA = ws->dx * ws->dy;
  double fx = 0.0, fy = 0.0, mz = 0.0;
  int nadh = 0, nslip = 0;
  for (int j = 0; j < ny; ++j) {
    double y = wr_exact_y(ws, j);
    for (int i = 0; i < nx; ++i) {
      size_t I = (size_t)i + (size_t)nx * (size_t)j;
      double xx = wr_exact_x(ws, i);
      if (gb[I] == 0.0) {
        sx[I] = sy[I] = 0.0;
        ws->state[I] = WR_EXACT_EXTERIOR;
        continue;
      }
      if (ws->state[I] == WR_EXACT_ADHESION) {
        sx[I] = sy[I] = 0.0;
        nadh++;
      } else {
        nslip++;
      }
      fx += qx[I];
      fy += qy[I];
      mz += xx * qy[I] - y * qx[I];
    }
  }
  res->fx = fx * dA;
  res->fy = fy * dA;
  res->mz = mz * dA;
  res->nadh = nadh;
  res->nslip = nslip;
  res->iter = it;
  res->resid = resid;
  ws->have_q = 1;
  return st;
}

const double *wr_exact_traction_x(const wr_exact *ws) {
  return ws->qx;
}
const double *wr_exact_traction_y(const wr_exact *ws) {
  return ws->qy;
}
const double *wr_exact_slip_x(const wr_exact *ws) {
  return ws->sx;
}
const double *wr_exact_slip_y(const wr_exact *ws) {
  return ws->sy;
}
const unsigned char *wr_exact_state(const wr_exact *ws) {
  return ws->state;
}
