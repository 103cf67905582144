/* hunting_linear.c -- the linear two-degree-of-freedom wheelset of
 * [Iwnicki2003] eq. (16) with a primary suspension: state matrix,
 * eigenvalues, damping of each mode against speed, and the critical speed.
 *
 * Eq. (16) plus suspension, written M q'' + C q' + K q = 0 with q = (y, psi):
 *   M = diag(m, Iz)
 *   C = [ 2 f22/V + cy        2 f23/V                       ]
 *       [ -2 f23/V            2 (f33 + f11 l0^2)/V + cpsi   ]
 *   K = [ ky + kg             -2 f22                        ]
 *       [ 2 f11 l0 lambda/r0  kpsi + 2 f23                  ]
 * (the 2 f23 psi term comes from -2 f23 (yd/V - psi) in the yaw equation).
 * State x = (y, psi, yd, psid):  A = [0 I; -M^-1 K, -M^-1 C].
 *
 * Eigenvalues, eigenvectors and modes: the analysis layer
 * (wheelrail/analysis.h: gsl_eigen_nonsymmv, modes least damped first).
 * Critical speed: g(V) = max Re(eig A(V)) by the analysis layer's scan and
 * Brent refinement (wr_critical_speed) to a bracket of CRIT_VTOL_REL vmax.
 *
 * Closed form used by the tests: with no damping and no spin the characteristic
 * polynomial is a4 s^4 + a3 s^3 + a2 s^2 + a1 s + a0 with a3, a1 ~ 1/V and
 * a2 = g + d/V^2, and the Hurwitz condition a3 a2 a1 = a1^2 a4 + a3^2 a0 gives
 * V^2 = al be de / (be^2 a4 + al^2 a0 - al be ga) (see test_hunting_linear.c). */
#include <math.h>
#include <string.h>

#include "core/internal.h"
#include "wheelrail/analysis.h"
#include "wheelrail/hunting.h"

/* Bracket of the linear critical speed, relative to the scan's top speed. */
#define CRIT_VTOL_REL 1e-9

wr_status wr_hunting_linear_matrix(const wr_hunting_model *m, double V, double A[16]) {
  if (A == NULL) {
    return WR_EINVAL;
  }
  for (int i = 0; i < 16; ++i) {
    A[i] = NAN;
  }
  wr_hunting_coef c;
  wr_status st = wr_hunting_model_coef(m, &c);
  if (st != WR_OK) {
    return st;
  }
  if (!(V > 0.0) || !isfinite(V)) {
    return WR_EDOM;
  }
  double K[2][2] = {{c.ky + c.kg, -2.0 * c.f22},
                    {2.0 * c.f11 * m->l0 * m->lambda / m->r0, c.kpsi + 2.0 * c.f23}};
  double C[2][2] = {{2.0 * c.f22 / V + c.cy, 2.0 * c.f23 / V},
                    {-2.0 * c.f23 / V, 2.0 * (c.f33 + c.f11 * m->l0 * m->l0) / V + c.cpsi}};
  double minv[2] = {1.0 / m->m, 1.0 / m->iz};
  memset(A, 0, 16 * sizeof A[0]);
  A[0 * 4 + 2] = 1.0;
  A[1 * 4 + 3] = 1.0;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      A[(2 + i) * 4 + j] = -minv[i] * K[i][j];
      A[(2 + i) * 4 + 2 + j] = -minv[i] * C[i][j];
    }
  }
  return WR_OK;
}

static void modes_nan(wr_hunting_modes *out, double V) {
  out->V = V;
  out->n = 0;
  for (int i = 0; i < 4; ++i) {
    out->re[i] = out->im[i] = out->freq[i] = out->zeta[i] = NAN;
    out->psi_y[i] = out->phase[i] = out->eig_re[i] = out->eig_im[i] = NAN;
  }
}

wr_status wr_hunting_linear_modes(const wr_hunting_model *m, double V, wr_hunting_modes *out) {
  if (out == NULL) {
    return WR_EINVAL;
  }
  modes_nan(out, V);
  double A[16];
  wr_status st = wr_hunting_linear_matrix(m, V, A);
  if (st != WR_OK) {
    return st;
  }
  /* 4x4: the workspace is small; this is not a time-step routine. */
  wr_eigen *w;
  st = wr_eigen_alloc(4, &w);
  if (st != WR_OK) {
    return st;
  }
  double vre[16], vim[16];
  st = wr_eigen_solve(w, A, out->eig_re, out->eig_im, vre, vim);
  wr_eigen_free(w);
  if (st != WR_OK) {
    for (int i = 0; i < 4; ++i) {
      out->eig_re[i] = out->eig_im[i] = NAN;
    }
    return st;
  }
  wr_mode md[4];
  size_t n = 0;
  wr_modes_sort(4, out->eig_re, out->eig_im, md, &n);
  out->n = (int)n;
  for (size_t k = 0; k < n; ++k) {
    size_t i = md[k].k;
    out->re[k] = md[k].re;
    out->im[k] = md[k].im;
    out->freq[k] = md[k].freq;
    out->zeta[k] = md[k].zeta;
    /* eigenvector components of y (row 0) and psi (row 1) */
    double ay = hypot(vre[0 * 4 + i], vim[0 * 4 + i]);
    double ap = hypot(vre[1 * 4 + i], vim[1 * 4 + i]);
    out->psi_y[k] = ay > 0.0 ? ap / ay : INFINITY;
    out->phase[k] = atan2(vim[1 * 4 + i], vre[1 * 4 + i]) - atan2(vim[0 * 4 + i], vre[0 * 4 + i]);
    out->phase[k] = remainder(out->phase[k], 2.0 * WR_PI);
  }
  return WR_OK;
}

wr_status wr_hunting_damping_table(const wr_hunting_model *m, const double *V, size_t n,
                                   wr_hunting_modes *out) {
  if ((V == NULL || out == NULL) && n > 0) {
    return WR_EINVAL;
  }
  wr_status worst = WR_OK;
  for (size_t i = 0; i < n; ++i) {
    wr_status st = wr_hunting_linear_modes(m, V[i], &out[i]);
    if (st != WR_OK && worst == WR_OK) {
      worst = st;
    }
  }
  return worst;
}

double wr_hunting_linear_growth(const wr_hunting_model *m, double V) {
  wr_hunting_modes md;
  if (wr_hunting_linear_modes(m, V, &md) != WR_OK || md.n < 1) {
    return NAN;
  }
  return md.re[0];
}

typedef struct {
  const wr_hunting_model *m;
} growth_ctx;

static double growth_fn(double V, void *p) {
  const growth_ctx *g = p;
  return wr_hunting_linear_growth(g->m, V);
}

wr_status wr_hunting_linear_critical(const wr_hunting_model *m, double vmin, double vmax, int nscan,
                                     double *vc, double *freq) {
  if (vc == NULL) {
    return WR_EINVAL;
  }
  *vc = NAN;
  if (freq != NULL) {
    *freq = NAN;
  }
  wr_status st = wr_hunting_model_check(m, NULL);
  if (st != WR_OK) {
    return st;
  }
  if (!(vmin > 0.0) || !(vmax > vmin) || !isfinite(vmax) || nscan < 2) {
    return WR_EDOM;
  }
  growth_ctx ctx = {m};
  st = wr_critical_speed(growth_fn, &ctx, vmin, vmax, nscan, CRIT_VTOL_REL * vmax, vc);
  if (st != WR_OK) {
    return st;
  }
  double root = *vc;
  if (freq != NULL) {
    wr_hunting_modes md;
    if (wr_hunting_linear_modes(m, root, &md) == WR_OK) {
      *freq = md.freq[0];
    }
  }
  return WR_OK;
}
