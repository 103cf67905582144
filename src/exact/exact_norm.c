/* exact_norm.c -- the exact (boundary-element) normal contact problem of two
 * elastic half-spaces, Kalker's NORM, and the wr_exact workspace.
 *
 * Discretisation (Kalker 1990, sec. 5.1): uniform pressure p_J on each
 * rectangular element J; the combined normal displacement at the centre of
 * element I is u_I = sum_J A(x_I - x_J) p_J with Love's coefficients
 * (influence.c).  A depends only on the index offset, so u = A p is a 2-D
 * linear (Toeplitz) convolution, evaluated exactly with FFTs after zero padding
 * to an lx x ly grid, lx >= 2 nx - 1 ([LiuWangLiu2000], "DC-FFT"; not
 * [PolonskyKeer1999], which accelerates by multi-level multi-summation): one r2c transform, a
 * pointwise product with the precomputed kernel spectrum, one c2r transform.  No aliasing occurs
 * because all offsets -(n-1) .. n-1 have distinct residues modulo l.
 *
 * Solver: [PolonskyKeer1999] sec. 2, the constrained
 * conjugate-gradient method for min 1/2 p'Ap + (h - delta)'p, p >= 0:
 * CG on the current contact set I_c = {p > 0}, negative pressures set to 0,
 * elements outside I_c with negative gap (overlap) re-entered with a steepest-
 * descent step (and the CG direction restarted), and -- when the force is
 * prescribed -- the gap's mean over I_c removed (the approach is the Lagrange
 * multiplier of the force constraint) and p rescaled to the force after every
 * step.  Stop when sum|p_k - p_{k-1}| <= tol sum p_k.
 * Cost per iteration: the product r = A t is an FFT convolution; u = A p is
 * updated as u - tau r plus the effect of the few elements that the
 * projection changed (direct sums over the grid when there are few, another
 * FFT otherwise), so most iterations need one convolution instead of two.
 * u is recomputed from p at the end.
 *
 * FFTW plans are made once in wr_exact_alloc with FFTW_MEASURE (or ESTIMATE on
 * request, see exact.h) and executed on the workspace's own aligned buffers
 * with the new-array execute functions: the solves do not allocate. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "exact/exact_internal.h"
#include "exact/influence.h"

/* Smallest even l >= n whose prime factors are 2, 3, 5, 7 (fast FFTW sizes;
 * r2c transforms are markedly faster for an even last dimension). */
static int nice_size(int n) {
  for (int l = n > 2 ? n + (n % 2) : 2;; l += 2) {
    int m = l;
    const int f[4] = {2, 3, 5, 7};
    for (int k = 0; k < 4; ++k) {
      while (m % f[k] == 0) {
        m /= f[k];
      }
    }
    if (m == 1) {
      return l;
    }
  }
}

/* The same for the y length, without powers of two from 128 on: the batched
 * length-2^k column transforms of the transposed layout run at half speed
 * there (measured with FFTW 3.3.10: 112 x 256 twice the time of 112 x 240). */
static int nice_size_y(int n) {
  int l = nice_size(n);
  while (l >= 128 && (l & (l - 1)) == 0) {
    l = nice_size(l + 1);
  }
  return l;
}

void wr_exact_opts_default(wr_exact_opts *o) {
  o->tol_normal = 1e-6;
  o->maxit_normal = 500;
  o->tol_tang = 1e-5;
  o->maxit_tang = 500;
  o->warm = 0;
}

static void free_plans(wr_exact *ws) {
  fftw_plan *plans[5] = {&ws->fx, &ws->fxall, &ws->fy, &ws->iy, &ws->ix};
  for (int k = 0; k < 5; ++k) {
    if (*plans[k] != NULL) {
      fftw_destroy_plan(*plans[k]);
      *plans[k] = NULL;
    }
  }
}

/* The grid-sized arrays (n elements) and the FFT buffers (nr real, nc complex). */
static void free_buffers(wr_exact *ws) {
  for (int k = 0; k < 2; ++k) {
    fftw_free(ws->rin[k]);
    fftw_free(ws->rout[k]);
    fftw_free(ws->c[k]);
    ws->rin[k] = ws->rout[k] = NULL;
    ws->c[k] = NULL;
  }
  fftw_complex **cx[] = {&ws->kzz, &ws->kbxx, &ws->kbxy, &ws->kbyy};
  for (size_t k = 0; k < sizeof cx / sizeof cx[0]; ++k) {
    fftw_free(*cx[k]);
    *cx[k] = NULL;
  }
  double **d[] = {&ws->azz,  &ws->p,  &ws->u,  &ws->g,  &ws->t,   &ws->r,   &ws->pold,
                  &ws->cval, &ws->qx, &ws->qy, &ws->sx, &ws->sy,  &ws->gs,  &ws->adf,
                  &ws->adg,  &ws->af, &ws->ag, &ws->aq, &ws->sbx, &ws->sby, &ws->tab};
  for (size_t k = 0; k < sizeof d / sizeof d[0]; ++k) {
    free(*d[k]);
    *d[k] = NULL;
  }
  free(ws->corr);
  free(ws->cmap);
  free(ws->state);
  ws->corr = ws->cmap = NULL;
  ws->state = NULL;
  ws->ncap = ws->nrcap = ws->nccap = ws->tabcap = 0;
}

void wr_exact_free(wr_exact *ws) {
  if (ws == NULL) {
    return;
  }
  free_plans(ws);
  free_buffers(ws);
  free(ws);
}

/* Influence tables of one quadrant, offsets 0 <= k <= nx, 0 <= l < ny (the
 * steady-rolling kernel needs A at k + 1), and the kernels over all offsets by
 * symmetry (wr_infl_table): zz, xx, yy even in k and l, xy odd in both. */
typedef struct ktab {
  int nk;
  const double *zz, *xx, *yy, *xy;
  /* rolling step dq != dx only: the coefficients at the shifted offsets
   * (k dx + dq, l dy), k = -k0 .. k0, l >= 0, rows of 2 k0 + 1 */
  const double *sxx, *syy, *sxy;
  int k0;
} ktab;

typedef double (*kernel_fn)(const ktab *t, int k, int l);

static double k_zz(const ktab *t, int k, int l) {
  return t->zz[(size_t)abs(k) + (size_t)t->nk * (size_t)abs(l)];
}
static double a_xx(const ktab *t, int k, int l) {
  return t->xx[(size_t)abs(k) + (size_t)t->nk * (size_t)abs(l)];
}
static double a_yy(const ktab *t, int k, int l) {
  return t->yy[(size_t)abs(k) + (size_t)t->nk * (size_t)abs(l)];
}
static double a_xy(const ktab *t, int k, int l) {
  double v = t->xy[(size_t)abs(k) + (size_t)t->nk * (size_t)abs(l)];
  return ((k < 0) != (l < 0)) ? -v : v;
}

/* Steady rolling: s_I = w_I + (u(x_I) - u'(x_I)) / dq with u' the displacement
 * of the same tractions on the grid shifted upstream by dq, so the slip kernel
 * at offset k is B(k) = (A(k dx) - A(k dx + dq)) / dq; the 1/dq is applied with
 * the spectrum scaling.  dq = dx (the default): A at k + 1 from the table. */
static double k_bxx(const ktab *t, int k, int l) {
  return a_xx(t, k, l) - a_xx(t, k + 1, l);
}
static double k_bxy(const ktab *t, int k, int l) {
  return a_xy(t, k, l) - a_xy(t, k + 1, l);
}
static double k_byy(const ktab *t, int k, int l) {
  return a_yy(t, k, l) - a_yy(t, k + 1, l);
}
/* dq != dx: A(k dx + dq, l dy) from the shifted table (even in l for xx and
 * yy, odd for xy). */
static size_t s_at(const ktab *t, int k, int l) {
  return (size_t)(k + t->k0) + (size_t)(2 * t->k0 + 1) * (size_t)abs(l);
}
static double k_sxx(const ktab *t, int k, int l) {
  return a_xx(t, k, l) - t->sxx[s_at(t, k, l)];
}
static double k_sxy(const ktab *t, int k, int l) {
  double v = t->sxy[s_at(t, k, l)];
  return a_xy(t, k, l) - (l < 0 ? -v : v);
}
static double k_syy(const ktab *t, int k, int l) {
  return a_yy(t, k, l) - t->syy[s_at(t, k, l)];
}

/* Doubles of ws->tab for an nx x ny grid: the quadrant tables zz, xx, yy, xy
 * (nx + 1) x ny and their corner scratch, then for a rolling step dq != dx the
 * shifted tables xx, yy, xy (2 nx - 1) x ny and their corner scratch. */
static size_t tab_shifted_offset(int nx, int ny) {
  const size_t nt = (size_t)(nx + 1) * (size_t)ny, ncor = (size_t)(nx + 2) * (size_t)(ny + 1);
  return 4 * nt + 4 * ncor;
}
static size_t tab_size(int nx, int ny, int shifted) {
  const size_t ns = (size_t)(2 * nx - 1) * (size_t)ny, nsc = (size_t)(2 * nx) * (size_t)(ny + 1);
  return tab_shifted_offset(nx, ny) + (shifted ? 3 * ns + 4 * nsc : 0);
}

/* Spectrum, scaled by s/(lx ly), of a kernel given at offsets
 * k in [-(nx-1), nx-1], l in [-(ny-1), ny-1] by f(k, l). */
static void kernel_spectrum(wr_exact *ws, const ktab *t, kernel_fn f, double scale,
                            fftw_complex *out) {
  double *r = ws->rin[0];
  memset(r, 0, ws->nr * sizeof *r);
  for (int l = -(ws->ny - 1); l <= ws->ny - 1; ++l) {
    int jl = l < 0 ? l + ws->ly : l;
    for (int k = -(ws->nx - 1); k <= ws->nx - 1; ++k) {
      int ik = k < 0 ? k + ws->lx : k;
      r[(size_t)ik + (size_t)ws->lx * (size_t)jl] = f(t, k, l);
    }
  }
  fftw_execute_dft_r2c(ws->fxall, r, out);
  const size_t hx = (size_t)(ws->lx / 2 + 1), ly = (size_t)ws->ly;
  for (size_t k = 0; k < hx; ++k) {
    out[k * (ly + 2) + ly][0] = out[k * (ly + 2) + ly][1] = 0.0; /* unused */
    out[k * (ly + 2) + ly + 1][0] = out[k * (ly + 2) + ly + 1][1] = 0.0;
  }
  fftw_execute_dft(ws->fy, out, out);
  double s = scale / (double)ws->nr;
  for (size_t i = 0; i < ws->nc; ++i) {
    out[i][0] *= s;
    out[i][1] *= s;
  }
  memset(r, 0, ws->nr * sizeof *r);
}

/* The three steady-rolling slip kernels for the workspace's rolling step, from
 * the quadrant tables at the start of ws->tab (and, dq != dx, the shifted
 * tables made here after them; tab_size). */
static void tang_spectra(wr_exact *ws) {
  const int nx = ws->nx, ny = ws->ny, nk = nx + 1;
  const size_t nt = (size_t)nk * (size_t)ny;
  const double *tab = ws->tab;
  ktab t = {nk, tab, tab + nt, tab + 2 * nt, tab + 3 * nt, NULL, NULL, NULL, nx - 1};
  if (ws->dq == ws->dx) {
    kernel_spectrum(ws, &t, k_bxx, 1.0 / ws->dx, ws->kbxx);
    kernel_spectrum(ws, &t, k_bxy, 1.0 / ws->dx, ws->kbxy);
    kernel_spectrum(ws, &t, k_byy, 1.0 / ws->dx, ws->kbyy);
    return;
  }
  const size_t ns = (size_t)(2 * nx - 1) * (size_t)ny;
  double *s = ws->tab + tab_shifted_offset(nx, ny);
  wr_infl_table_x(&ws->mat, -(nx - 1) * ws->dx + ws->dq, 2 * nx - 1, ny, ws->dx, ws->dy, NULL, s,
                  s + ns, s + 2 * ns, s + 3 * ns);
  t.sxx = s;
  t.syy = s + ns;
  t.sxy = s + 2 * ns;
  kernel_spectrum(ws, &t, k_sxx, 1.0 / ws->dq, ws->kbxx);
  kernel_spectrum(ws, &t, k_sxy, 1.0 / ws->dq, ws->kbxy);
  kernel_spectrum(ws, &t, k_syy, 1.0 / ws->dq, ws->kbyy);
}

/* Make the workspace an nx x ny grid: buffers grown when too small (kept
 * otherwise: no page faults in a sweep), FFT plans remade when the padded
 * lengths or ny change, kernels recomputed.  On failure the workspace holds no
 * grid (nx = ny = 0; solves return WR_EINVAL). */
static wr_status setup(wr_exact *ws, int nx, int ny) {
  const int lx = nice_size(2 * nx - 1), ly = nice_size_y(2 * ny - 1), ldy = ly + 2;
  const size_t n = (size_t)nx * (size_t)ny, nr = (size_t)lx * (size_t)ly,
               nc = (size_t)ldy * (size_t)(lx / 2 + 1);
  const int nk = nx + 1;
  const size_t nt = (size_t)nk * (size_t)ny;
  const size_t ntab = tab_size(nx, ny, ws->dq != ws->dx);
  ws->have_p = ws->have_q = 0;
  int replan = ws->fx == NULL || lx != ws->lx || ly != ws->ly || ny != ws->ny;
  ws->nx = ws->ny = 0;
  if (n > ws->ncap || nr > ws->nrcap || nc > ws->nccap || ntab > ws->tabcap) {
    free_plans(ws);
    free_buffers(ws);
    replan = 1;
    int ok = 1;
    for (int k = 0; k < 2; ++k) {
      ok &= (ws->rin[k] = fftw_alloc_real(nr)) != NULL;
      ok &= (ws->rout[k] = fftw_alloc_real(nr)) != NULL;
      ok &= (ws->c[k] = fftw_alloc_complex(nc)) != NULL;
    }
    ok = ok && (ws->kzz = fftw_alloc_complex(nc)) != NULL &&
         (ws->kbxx = fftw_alloc_complex(nc)) != NULL &&
         (ws->kbxy = fftw_alloc_complex(nc)) != NULL && (ws->kbyy = fftw_alloc_complex(nc)) != NULL;
    struct {
      double **a;
      size_t len;
    } d[] = {{&ws->azz, n},
             {&ws->p, n},
             {&ws->u, n},
             {&ws->g, n},
             {&ws->t, n},
             {&ws->r, n},
             {&ws->pold, n},
             {&ws->cval, n},
             {&ws->qx, n},
             {&ws->qy, n},
             {&ws->sx, n},
             {&ws->sy, n},
             {&ws->gs, n},
             {&ws->sbx, n},
             {&ws->sby, n},
             {&ws->adf, 2 * n * (size_t)WR_EXACT_ANDERSON},
             {&ws->adg, 2 * n * (size_t)WR_EXACT_ANDERSON},
             {&ws->af, 4 * n},
             {&ws->ag, 4 * n},
             {&ws->aq, 2 * n},
             {&ws->tab, ntab}};
    for (size_t k = 0; ok && k < sizeof d / sizeof d[0]; ++k) {
      ok = (*d[k].a = calloc(d[k].len, sizeof(double))) != NULL;
    }
    ok = ok && (ws->corr = calloc(n, sizeof(int))) != NULL &&
         (ws->cmap = calloc(n, sizeof(int))) != NULL && (ws->state = calloc(n, 1)) != NULL;
    if (!ok) {
      free_buffers(ws);
      return WR_ENOMEM;
    }
    ws->ncap = n;
    ws->nrcap = nr;
    ws->nccap = nc;
    ws->tabcap = ntab;
  }
  ws->lx = lx;
  ws->ly = ly;
  ws->nr = nr;
  ws->nc = nc;
  ws->am = WR_EXACT_ANDERSON;
  if (replan) {
    free_plans(ws);
    unsigned pf = (ws->flags & WR_EXACT_ESTIMATE) ? FFTW_ESTIMATE : FFTW_MEASURE;
    /* Pruned transforms (exact_internal.h): the x passes run over the ny data
     * rows only, which saves about a quarter of a 2-D transform. */
    const int hx = lx / 2 + 1, nlx[1] = {lx}, nly[1] = {ly};
    ws->fx =
        fftw_plan_many_dft_r2c(1, nlx, ny, ws->rin[0], NULL, 1, lx, ws->c[0], NULL, ldy, 1, pf);
    ws->fxall =
        fftw_plan_many_dft_r2c(1, nlx, ly, ws->rin[0], NULL, 1, lx, ws->c[0], NULL, ldy, 1, pf);
    ws->fy = fftw_plan_many_dft(1, nly, hx, ws->c[0], NULL, 1, ldy, ws->c[0], NULL, 1, ldy,
                                FFTW_FORWARD, pf);
    ws->iy = fftw_plan_many_dft(1, nly, hx, ws->c[0], NULL, 1, ldy, ws->c[0], NULL, 1, ldy,
                                FFTW_BACKWARD, pf);
    ws->ix =
        fftw_plan_many_dft_c2r(1, nlx, ny, ws->c[0], NULL, ldy, 1, ws->rout[0], NULL, 1, lx, pf);
    if (ws->fx == NULL || ws->fxall == NULL || ws->fy == NULL || ws->iy == NULL || ws->ix == NULL) {
      free_plans(ws);
      return WR_ENOMEM;
    }
  }
  ws->nx = nx;
  ws->ny = ny;
  /* The padding of the real input buffers must be zero (planning with MEASURE
   * scribbles on them, and a larger grid used them before). */
  for (int k = 0; k < 2; ++k) {
    memset(ws->rin[k], 0, nr * sizeof(double));
  }
  /* Influence tables of one quadrant (k <= nx for the steady-rolling
   * difference), then the four kernel spectra. */
  double *tab = ws->tab;
  wr_infl_table(&ws->mat, nk, ny, ws->dx, ws->dy, tab, tab + nt, tab + 2 * nt, tab + 3 * nt,
                tab + 4 * nt);
  const ktab t = {nk, tab, tab + nt, tab + 2 * nt, tab + 3 * nt, NULL, NULL, NULL, 0};
  kernel_spectrum(ws, &t, k_zz, 1.0, ws->kzz);
  tang_spectra(ws);
  for (int l = 0; l < ny; ++l) {
    for (int k = 0; k < nx; ++k) {
      ws->azz[(size_t)k + (size_t)nx * (size_t)l] = k_zz(&t, k, l);
    }
  }
  return WR_OK;
}

wr_status wr_exact_alloc(int nx, int ny, double dx, double dy, const wr_material *mat,
                         unsigned flags, wr_exact **out) {
  if (out == NULL || mat == NULL) {
    return WR_EINVAL;
  }
  *out = NULL;
  if (nx < 1 || ny < 1 || nx > 4096 || ny > 4096 || !(dx > 0.0) || !(dy > 0.0) || !isfinite(dx) ||
      !isfinite(dy) || !(mat->G > 0.0) || !(mat->estar > 0.0) || !isfinite(mat->G) ||
      !isfinite(mat->estar) || !(mat->nu > -1.0 && mat->nu < 0.5)) {
    return WR_EDOM;
  }
  wr_exact *ws = calloc(1, sizeof *ws);
  if (ws == NULL) {
    return WR_ENOMEM;
  }
  ws->dx = dx;
  ws->dy = dy;
  ws->dq = dx;
  ws->mat = *mat;
  ws->flags = flags;
  wr_status st = setup(ws, nx, ny);
  if (st != WR_OK) {
    wr_exact_free(ws);
    return st;
  }
  *out = ws;
  return WR_OK;
}

wr_status wr_exact_resize(wr_exact *ws, int nx, int ny) {
  if (ws == NULL) {
    return WR_EINVAL;
  }
  if (nx < 1 || ny < 1 || nx > 4096 || ny > 4096) {
    return WR_EDOM;
  }
  if (nx == ws->nx && ny == ws->ny) {
    return WR_OK; /* same grid: keep the solution */
  }
  return setup(ws, nx, ny);
}

wr_status wr_exact_set_rolling_step(wr_exact *ws, double dq) {
  if (ws == NULL) {
    return WR_EINVAL;
  }
  if (!(dq >= WR_EXACT_MIN_STEP * ws->dx && dq <= ws->dx)) {
    return WR_EDOM;
  }
  if (ws->nx == 0) {
    return WR_EINVAL; /* no grid (a failed resize) */
  }
  if (dq == ws->dq) {
    return WR_OK;
  }
  size_t need = tab_size(ws->nx, ws->ny, dq != ws->dx);
  if (need > ws->tabcap) {
    double *t = realloc(ws->tab, need * sizeof *t); /* keeps the quadrant tables */
    if (t == NULL) {
      return WR_ENOMEM;
    }
    ws->tab = t;
    ws->tabcap = need;
  }
  ws->dq = dq;
  ws->have_q = 0;
  tang_spectra(ws);
  return WR_OK;
}

double wr_exact_rolling_step(const wr_exact *ws) {
  return ws == NULL ? NAN : ws->dq;
}

wr_status wr_exact_grid_for_patch(const wr_patch *p, double dx, double dy, double margin, int pad,
                                  int *nx, int *ny, double *xc, double *yc) {
  if (p == NULL || nx == NULL || ny == NULL || xc == NULL || yc == NULL) {
    return WR_EINVAL;
  }
  *nx = *ny = 0;
  *xc = *yc = 0.0;
  if (!(dx > 0.0) || !(dy > 0.0) || !isfinite(dx) || !isfinite(dy) || !(margin >= 0.0) ||
      !isfinite(margin) || pad < 0 || p->nstrip < 0 || p->nstrip > p->cap || !(p->du >= 0.0)) {
    return WR_EDOM;
  }
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (int j = 0; j < p->nstrip; ++j) {
    if (!(p->xr[j] > p->xl[j])) {
      continue; /* not in contact */
    }
    if (!isfinite(p->xl[j]) || !isfinite(p->xr[j]) || !isfinite(p->u[j])) {
      return WR_EDOM;
    }
    x0 = fmin(x0, p->xl[j]);
    x1 = fmax(x1, p->xr[j]);
    y0 = fmin(y0, p->u[j] - 0.5 * p->du);
    y1 = fmax(y1, p->u[j] + 0.5 * p->du);
  }
  if (!(x1 > x0)) {
    return WR_NOCONTACT;
  }
  double wx = (1.0 + margin) * (x1 - x0) / dx + 2.0 * pad;
  double wy = (1.0 + margin) * (y1 - y0) / dy + 2.0 * pad;
  if (!(wx < 4096.0) || !(wy < 4096.0)) {
    return WR_ERANGE;
  }
  int mx = (int)ceil(wx), my = (int)ceil(wy);
  mx = nice_size(2 * (mx < 1 ? 1 : mx) - 1) / 2;
  my = nice_size_y(2 * (my < 1 ? 1 : my) - 1) / 2;
  if (mx > 4096 || my > 4096) {
    return WR_ERANGE;
  }
  *nx = mx;
  *ny = my;
  *xc = 0.5 * (x0 + x1);
  *yc = 0.5 * (y0 + y1);
  return WR_OK;
}

wr_status wr_exact_set_centre(wr_exact *ws, double xc, double yc) {
  if (ws == NULL) {
    return WR_EINVAL;
  }
  if (!isfinite(xc) || !isfinite(yc)) {
    return WR_EDOM;
  }
  ws->xc = xc;
  ws->yc = yc;
  return WR_OK;
}

void wr_exact_grid(const wr_exact *ws, int *nx, int *ny, double *dx, double *dy) {
  if (nx != NULL) {
    *nx = ws->nx;
  }
  if (ny != NULL) {
    *ny = ws->ny;
  }
  if (dx != NULL) {
    *dx = ws->dx;
  }
  if (dy != NULL) {
    *dy = ws->dy;
  }
}

double wr_exact_x(const wr_exact *ws, int i) {
  return ws->xc + (i - 0.5 * (ws->nx - 1)) * ws->dx;
}
double wr_exact_y(const wr_exact *ws, int j) {
  return ws->yc + (j - 0.5 * (ws->ny - 1)) * ws->dy;
}

/* ---- convolutions ---------------------------------------------------------- */

static void load(const wr_exact *ws, const double *in, double *rin) {
  for (int j = 0; j < ws->ny; ++j) {
    memcpy(rin + (size_t)ws->lx * (size_t)j, in + (size_t)ws->nx * (size_t)j,
           (size_t)ws->nx * sizeof(double));
  }
}

static void unload(const wr_exact *ws, const double *rout, double *out) {
  for (int j = 0; j < ws->ny; ++j) {
    memcpy(out + (size_t)ws->nx * (size_t)j, rout + (size_t)ws->lx * (size_t)j,
           (size_t)ws->nx * sizeof(double));
  }
}

/* Forward transform of an nx*ny grid into the spectrum c (rin is scratch). */
static void forward(wr_exact *ws, const double *in, double *rin, fftw_complex *c) {
  load(ws, in, rin);
  const size_t hx = (size_t)(ws->lx / 2 + 1), ld = (size_t)ws->ly + 2, ny = (size_t)ws->ny;
  fftw_execute_dft_r2c(ws->fx, rin, c);
  for (size_t k = 0; k < hx; ++k) {
    /* the zero rows of the padding, and the two unused entries per column */
    memset(c + k * ld + ny, 0, (ld - ny) * sizeof *c);
  }
  fftw_execute_dft(ws->fy, c, c);
}

/* Inverse transform of the spectrum c (destroyed) onto the nx*ny grid out. */
static void inverse(wr_exact *ws, fftw_complex *c, double *rout, double *out) {
  fftw_execute_dft(ws->iy, c, c);
  fftw_execute_dft_c2r(ws->ix, c, rout);
  unload(ws, rout, out);
}

void wr_exact_conv_normal(wr_exact *ws, const double *in, double *out) {
  forward(ws, in, ws->rin[0], ws->c[0]);
  fftw_complex *c = ws->c[0];
  fftw_complex *k = ws->kzz;
  for (size_t i = 0; i < ws->nc; ++i) {
    double re = c[i][0] * k[i][0] - c[i][1] * k[i][1];
    double im = c[i][0] * k[i][1] + c[i][1] * k[i][0];
    c[i][0] = re;
    c[i][1] = im;
  }
  inverse(ws, ws->c[0], ws->rout[0], out);
}

void wr_exact_conv_tang(wr_exact *ws, const double *ix, const double *iy, double *ox, double *oy) {
  forward(ws, ix, ws->rin[0], ws->c[0]);
  forward(ws, iy, ws->rin[1], ws->c[1]);
  fftw_complex *a = ws->c[0], *b = ws->c[1];
  fftw_complex *kxx = ws->kbxx, *kxy = ws->kbxy, *kyy = ws->kbyy;
  for (size_t i = 0; i < ws->nc; ++i) {
    double ar = a[i][0], ai = a[i][1], br = b[i][0], bi = b[i][1];
    a[i][0] = kxx[i][0] * ar - kxx[i][1] * ai + kxy[i][0] * br - kxy[i][1] * bi;
    a[i][1] = kxx[i][0] * ai + kxx[i][1] * ar + kxy[i][0] * bi + kxy[i][1] * br;
    b[i][0] = kxy[i][0] * ar - kxy[i][1] * ai + kyy[i][0] * br - kyy[i][1] * bi;
    b[i][1] = kxy[i][0] * ai + kxy[i][1] * ar + kyy[i][0] * bi + kyy[i][1] * br;
  }
  inverse(ws, ws->c[0], ws->rout[0], ox);
  inverse(ws, ws->c[1], ws->rout[1], oy);
}

wr_status wr_exact_displacement(wr_exact *ws, const double *p, double *u) {
  if (ws == NULL || p == NULL || u == NULL || ws->nx == 0) {
    return WR_EINVAL;
  }
  wr_exact_conv_normal(ws, p, u);
  return WR_OK;
}

/* u += c * A(. - (ic, jc)): the displacement of one element's pressure change,
 * summed directly. */
static void add_point(const wr_exact *ws, int e, double c, double *u) {
  int nx = ws->nx, ny = ws->ny, ic = e % nx, jc = e / nx;
  for (int j = 0; j < ny; ++j) {
    const double *row = ws->azz + (size_t)nx * (size_t)abs(j - jc);
    double *uj = u + (size_t)nx * (size_t)j;
    for (int i = 0; i < ic; ++i) {
      uj[i] += c * row[ic - i];
    }
    for (int i = ic; i < nx; ++i) {
      uj[i] += c * row[i - ic];
    }
  }
}

/* ---- normal solve ---------------------------------------------------------- */

static void normal_nan(wr_exact_normal *res) {
  res->fn = res->delta = res->area = res->p0 = res->x_p0 = res->y_p0 = NAN;
  res->resid = NAN;
  res->ncontact = 0;
  res->nedge = res->ncut = 0;
  res->iter = 0;
}

static void normal_finish(wr_exact *ws, const double *h, wr_exact_control ctl, double value,
                          wr_exact_normal *res) {
  size_t n = (size_t)ws->nx * (size_t)ws->ny;
  double dA = ws->dx * ws->dy, sp = 0.0, sg = 0.0, pmax = 0.0;
  size_t imax = 0;
  int nc = 0, ne = 0, ncut = 0;
  const size_t nx = (size_t)ws->nx;
  for (size_t i = 0; i < n; ++i) {
    if (ws->p[i] > 0.0) {
      int ix = (int)(i % nx), jy = (int)(i / nx);
      ne += ix == 0 || jy == 0 || ix == ws->nx - 1 || jy == ws->ny - 1;
      ncut += (ix > 0 && h[i - 1] == INFINITY) || (ix < ws->nx - 1 && h[i + 1] == INFINITY) ||
              (jy > 0 && h[i - nx] == INFINITY) || (jy < ws->ny - 1 && h[i + nx] == INFINITY);
      sp += ws->p[i];
      sg += h[i] + ws->u[i];
      nc++;
      if (ws->p[i] > pmax) {
        pmax = ws->p[i];
        imax = i;
      }
    }
  }
  res->fn = sp * dA;
  res->area = nc * dA;
  res->ncontact = nc;
  res->nedge = ne;
  res->ncut = ncut;
  res->p0 = pmax;
  res->x_p0 = wr_exact_x(ws, (int)(imax % (size_t)ws->nx));
  res->y_p0 = wr_exact_y(ws, (int)(imax / (size_t)ws->nx));
  if (ctl == WR_EXACT_APPROACH) {
    res->delta = value;
  } else {
    /* The approach is the mean deformed gap over the contact set (exact at
     * convergence, where h + u is constant there). */
    res->delta = nc > 0 ? sg / nc : ws->hmin;
  }
  ws->delta = res->delta;
  ws->have_p = 1;
}

wr_status wr_exact_normal_solve(wr_exact *ws, const double *h, wr_exact_control ctl, double value,
                                const wr_exact_opts *opts, wr_exact_normal *res) {
  if (res == NULL) {
    return WR_EINVAL;
  }
  normal_nan(res);
  if (ws == NULL || h == NULL || ws->nx == 0 ||
      (ctl != WR_EXACT_FORCE && ctl != WR_EXACT_APPROACH)) {
    return WR_EINVAL;
  }
  wr_exact_opts def;
  if (opts == NULL) {
    wr_exact_opts_default(&def);
    opts = &def;
  }
  size_t n = (size_t)ws->nx * (size_t)ws->ny;
  double *p = ws->p, *u = ws->u, *g = ws->g, *t = ws->t, *r = ws->r, *pold = ws->pold;
  int warm = opts->warm && ws->have_p;
  ws->have_p = 0;
  ws->have_q = 0;
  if (!isfinite(value) || (ctl == WR_EXACT_FORCE && value < 0.0) || !(opts->tol_normal > 0.0) ||
      opts->maxit_normal < 1) {
    memset(p, 0, n * sizeof *p);
    return WR_EDOM;
  }
  /* Potential contact area: finite h.  NaN and -inf are errors. */
  double hmin = INFINITY;
  size_t npot = 0;
  for (size_t i = 0; i < n; ++i) {
    if (isnan(h[i]) || h[i] == -INFINITY) {
      memset(p, 0, n * sizeof *p);
      return WR_EDOM;
    }
    if (isfinite(h[i])) {
      npot++;
      if (h[i] < hmin) {
        hmin = h[i];
      }
    }
  }
  ws->hmin = hmin;
  const double dA = ws->dx * ws->dy, a0 = ws->azz[0];
  const int force = ctl == WR_EXACT_FORCE;
  const double W = value, d0 = force ? 0.0 : value; /* prescribed force or approach */

  /* Start: the previous pressure, or a Winkler-like guess p = (delta - h)/A_00. */
  double sp = 0.0;
  if (warm) {
    for (size_t i = 0; i < n; ++i) {
      if (!isfinite(h[i])) {
        p[i] = 0.0;
      }
      sp += p[i];
    }
  }
  if (!warm || !(sp > 0.0)) {
    /* force prescribed: approach guess such that the overlap region is about a
     * quarter of the potential area is not known a priori; use the elements
     * within half the gap range of the minimum instead. */
    double hr = 0.0;
    if (force) {
      double hmax = hmin;
      for (size_t i = 0; i < n; ++i) {
        if (isfinite(h[i]) && h[i] > hmax) {
          hmax = h[i];
        }
      }
      hr = hmin + 0.25 * (hmax - hmin);
      if (!(hr > hmin)) {
        hr = hmin + 1.0; /* flat gap: everything in contact */
      }
    } else {
      hr = d0;
    }
    sp = 0.0;
    for (size_t i = 0; i < n; ++i) {
      p[i] = (isfinite(h[i]) && h[i] < hr) ? (hr - h[i]) / a0 : 0.0;
      sp += p[i];
    }
  }
  if ((force && W == 0.0) || npot == 0 || !(sp > 0.0)) {
    memset(p, 0, n * sizeof *p);
    memset(u, 0, n * sizeof *u);
    normal_finish(ws, h, ctl, value, res);
    res->delta = force ? hmin : value;
    res->iter = 0;
    res->resid = 0.0;
    return WR_NOCONTACT;
  }
  if (force) {
    double s = W / (sp * dA);
    for (size_t i = 0; i < n; ++i) {
      p[i] *= s;
    }
  }
  wr_exact_conv_normal(ws, p, u);

  /* Few corrections are cheaper as direct sums than as another convolution. */
  const int ncmax = 2 + (int)(0.5 * log2((double)ws->nr) * (double)ws->nr / (double)n);
  double gold = 1.0, eps = INFINITY;
  int restart = 1, it = 0;
  wr_status st = WR_ENOCONV;
  for (it = 1; it <= opts->maxit_normal; ++it) {
    /* Gap on the potential area; with the force prescribed remove its mean over
     * the contact set (P&K eq. (14)-(15)). */
    double gsum = 0.0;
    int nc = 0;
    for (size_t i = 0; i < n; ++i) {
      if (isfinite(h[i])) {
        g[i] = h[i] + u[i] - d0;
        if (p[i] > 0.0) {
          gsum += g[i];
          nc++;
        }
      } else {
        g[i] = 0.0;
      }
    }
    if (force && nc > 0) {
      double gbar = gsum / nc;
      for (size_t i = 0; i < n; ++i) {
        if (isfinite(h[i])) {
          g[i] -= gbar;
        }
      }
    }
    double G = 0.0;
    for (size_t i = 0; i < n; ++i) {
      if (p[i] > 0.0) {
        G += g[i] * g[i];
      }
    }
    double beta = restart ? 0.0 : G / gold;
    for (size_t i = 0; i < n; ++i) {
      t[i] = p[i] > 0.0 ? g[i] + beta * t[i] : 0.0;
    }
    gold = G;
    if (!(G > 0.0)) {
      eps = 0.0;
      st = WR_OK;
      break;
    }
    wr_exact_conv_normal(ws, t, r);
    double rbar = 0.0;
    if (force) {
      for (size_t i = 0; i < n; ++i) {
        if (p[i] > 0.0) {
          rbar += r[i];
        }
      }
      rbar /= nc;
    }
    double gt = 0.0, rt = 0.0;
    for (size_t i = 0; i < n; ++i) {
      if (p[i] > 0.0) {
        gt += g[i] * t[i];
        rt += (r[i] - rbar) * t[i];
      }
    }
    if (!(rt > 0.0)) {
      eps = 0.0;
      st = WR_OK;
      break;
    }
    double tau = gt / rt;
    /* Step, projection onto p >= 0, re-entry of overlapping elements. */
    int ncorr = 0, nol = 0;
    double sum = 0.0;
    for (size_t i = 0; i < n; ++i) {
      pold[i] = p[i];
      if (!isfinite(h[i])) {
        continue;
      }
      double lin = p[i] - tau * t[i], pn = lin;
      if (pn < 0.0) {
        pn = 0.0;
      }
      if (pn == 0.0 && g[i] < 0.0) {
        pn = -tau * g[i];
        nol++;
      }
      if (pn != lin) {
        ws->corr[ncorr] = (int)i;
        ws->cval[ncorr] = pn - lin;
        ncorr++;
      }
      p[i] = pn;
      sum += pn;
    }
    restart = nol > 0;
    double sc = 1.0;
    if (force) {
      sc = W / (sum * dA);
      for (size_t i = 0; i < n; ++i) {
        p[i] *= sc;
      }
    }
    double dsum = 0.0, psum = 0.0;
    for (size_t i = 0; i < n; ++i) {
      dsum += fabs(p[i] - pold[i]);
      psum += p[i];
    }
    eps = psum > 0.0 ? dsum / psum : 0.0;
    if (!(psum > 0.0)) {
      /* approach prescribed and everything left contact */
      memset(u, 0, n * sizeof *u);
      st = WR_OK;
      break;
    }
    /* u = A p by linearity: u_new = sc (u - tau r + A c). */
    if (ncorr <= ncmax) {
      for (size_t i = 0; i < n; ++i) {
        u[i] -= tau * r[i];
      }
      for (int k = 0; k < ncorr; ++k) {
        add_point(ws, ws->corr[k], ws->cval[k], u);
      }
      if (sc != 1.0) {
        for (size_t i = 0; i < n; ++i) {
          u[i] *= sc;
        }
      }
    } else {
      wr_exact_conv_normal(ws, p, u);
    }
    if (eps <= opts->tol_normal) {
      st = WR_OK;
      break;
    }
  }
  if (it > opts->maxit_normal) {
    it = opts->maxit_normal;
  }
  wr_exact_conv_normal(ws, p, u);
  normal_finish(ws, h, ctl, value, res);
  res->iter = it;
  res->resid = eps;
  if (st == WR_OK && res->ncontact == 0) {
    st = WR_NOCONTACT;
  }
  return st;
}

wr_status wr_exact_set_pressure(wr_exact *ws, const double *p) {
  if (ws == NULL || p == NULL || ws->nx == 0) {
    return WR_EINVAL;
  }
  size_t n = (size_t)ws->nx * (size_t)ws->ny;
  for (size_t i = 0; i < n; ++i) {
    if (!isfinite(p[i]) || p[i] < 0.0) {
      return WR_EDOM;
    }
  }
  memcpy(ws->p, p, n * sizeof *p);
  wr_exact_conv_normal(ws, ws->p, ws->u);
  ws->have_p = 1;
  ws->have_q = 0;
  ws->delta = NAN;
  ws->hmin = NAN;
  return WR_OK;
}

const double *wr_exact_pressure(const wr_exact *ws) {
  return ws->p;
}

/* ---- geometry in, patch out ---------------------------------------------- */

wr_status wr_exact_gap_from_strips(const wr_exact *ws, const wr_strips *s, double *h) {
  if (ws == NULL || s == NULL || h == NULL) {
    return WR_EINVAL;
  }
  size_t n = (size_t)ws->nx * (size_t)ws->ny;
  int ok = s->n >= 1 && s->n <= s->cap && isfinite(s->du) && s->du > 0.0;
  for (int k = 0; ok && k < s->n; ++k) {
    ok = isfinite(s->u[k]) && isfinite(s->h[k]) && isfinite(s->ax[k]) && isfinite(s->xc[k]) &&
         (k == 0 || s->u[k] > s->u[k - 1]);
  }
  if (!ok) {
    for (size_t i = 0; i < n; ++i) {
      h[i] = NAN;
    }
    return WR_EDOM;
  }
  int last = s->n - 1;
  for (int j = 0; j < ws->ny; ++j) {
    double y = wr_exact_y(ws, j);
    double *hj = h + (size_t)ws->nx * (size_t)j;
    int k0 = -1, k1 = -1;
    double w = 0.0;
    if (y < s->u[0]) {
      if (y >= s->u[0] - 0.5 * s->du) {
        k0 = k1 = 0;
      }
    } else if (y > s->u[last]) {
      if (y <= s->u[last] + 0.5 * s->du) {
        k0 = k1 = last;
      }
    } else {
      /* bisection for u[k0] <= y <= u[k0 + 1] */
      int lo = 0, hi = last;
      while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (s->u[mid] <= y) {
          lo = mid;
        } else {
          hi = mid;
        }
      }
      k0 = lo;
      k1 = last > 0 ? hi : lo;
      w = k1 > k0 ? (y - s->u[k0]) / (s->u[k1] - s->u[k0]) : 0.0;
    }
    for (int i = 0; i < ws->nx; ++i) {
      if (k0 < 0) {
        hj[i] = INFINITY;
        continue;
      }
      double x = wr_exact_x(ws, i);
      double x0 = x - s->xc[k0], x1 = x - s->xc[k1];
      double g0 = s->h[k0] + s->ax[k0] * x0 * x0, g1 = s->h[k1] + s->ax[k1] * x1 * x1;
      hj[i] = (1.0 - w) * g0 + w * g1;
    }
  }
  return WR_OK;
}

wr_status wr_exact_patch(const wr_exact *ws, wr_patch *out) {
  if (ws == NULL || out == NULL) {
    return WR_EINVAL;
  }
  wr_patch_clear(out);
  if (!ws->have_p) {
    return WR_EINVAL;
  }
  if (ws->ny > out->cap) {
    return WR_ERANGE;
  }
  const int nx = ws->nx, ny = ws->ny;
  const double dA = ws->dx * ws->dy;
  double fn = 0.0, pmax = 0.0, sx = 0.0, sy = 0.0;
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  int nc = 0;
  out->nstrip = ny;
  out->du = ws->dy;
  for (int j = 0; j < ny; ++j) {
    double y = wr_exact_y(ws, j), fj = 0.0, xl = INFINITY, xr = -INFINITY;
    for (int i = 0; i < nx; ++i) {
      double pij = ws->p[(size_t)i + (size_t)nx * (size_t)j];
      if (!(pij > 0.0)) {
        continue;
      }
      double x = wr_exact_x(ws, i);
      fj += pij * ws->dx;
      nc++;
      sx += pij * x;
      sy += pij * y;
      if (x - 0.5 * ws->dx < xl) {
        xl = x - 0.5 * ws->dx;
      }
      if (x + 0.5 * ws->dx > xr) {
        xr = x + 0.5 * ws->dx;
      }
      if (pij > pmax) {
        pmax = pij;
        out->x_p0 = x;
        out->u_p0 = y;
      }
    }
    out->u[j] = y;
    if (fj > 0.0) {
      out->xl[j] = xl;
      out->xr[j] = xr;
      out->pm[j] = 2.0 * fj / (WR_PI * 0.5 * (xr - xl));
      fn += fj * ws->dy;
      xmin = fmin(xmin, xl);
      xmax = fmax(xmax, xr);
      ymin = fmin(ymin, y - 0.5 * ws->dy);
      ymax = fmax(ymax, y + 0.5 * ws->dy);
    } else {
      out->xl[j] = out->xr[j] = wr_exact_x(ws, 0);
      out->pm[j] = 0.0;
    }
  }
  out->fn = fn;
  out->area = nc * dA;
  out->p0 = pmax;
  out->elliptic = 0;
  if (nc > 0) {
    out->a = 0.5 * (xmax - xmin);
    out->b = 0.5 * (ymax - ymin);
    out->x_c = sx * dA / fn;
    out->u_c = sy * dA / fn;
  }
  out->delta = ws->delta - ws->hmin;
  out->stiffness = out->delta > 0.0 ? 1.5 * fn / out->delta : NAN;
  return WR_OK;
}
