/* hunting_linear.c -- the linear two-degree-of-freedom wheelset of Iwnicki
 * (2003, seed 002) eq. (16) with a primary suspension: state matrix,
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
 * Eigenvalues and vectors: gsl_eigen_nonsymmv (Francis QR on the Hessenberg
 * form).  Critical speed: g(V) = max Re(eig A(V)) is scanned on a grid for the
 * first change from < 0 to >= 0 and refined by Brent's method
 * (gsl_root_fsolver_brent); g is continuous in V (eigenvalues are continuous
 * functions of the matrix entries) though not smooth where the maximising
 * eigenvalue changes, which Brent's bracketing tolerates.
 *
 * Closed form used by the tests: with no damping and no spin the characteristic
 * polynomial is a4 s^4 + a3 s^3 + a2 s^2 + a1 s + a0 with a3, a1 ~ 1/V and
 * a2 = g + d/V^2, and the Hurwitz condition a3 a2 a1 = a1^2 a4 + a3^2 a0 gives
 * V^2 = al be de / (be^2 a4 + al^2 a0 - al be ga) (see test_hunting_linear.c). */
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_roots.h>
#include <math.h>
#include <string.h>

#include "core/internal.h"
#include "wheelrail/hunting.h"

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
  gsl_matrix_view Av = gsl_matrix_view_array(A, 4, 4);
  gsl_vector_complex *eval = gsl_vector_complex_alloc(4);
  gsl_matrix_complex *evec = gsl_matrix_complex_alloc(4, 4);
  gsl_eigen_nonsymmv_workspace *w = gsl_eigen_nonsymmv_alloc(4);
  if (eval == NULL || evec == NULL || w == NULL) {
    gsl_vector_complex_free(eval);
    gsl_matrix_complex_free(evec);
    gsl_eigen_nonsymmv_free(w);
    return WR_ENOMEM;
  }
  gsl_error_handler_t *old = gsl_set_error_handler_off();
  int gs = gsl_eigen_nonsymmv(&Av.matrix, eval, evec, w);
  gsl_set_error_handler(old);
  if (gs != GSL_SUCCESS) {
    st = WR_ENOCONV;
  } else {
    int n = 0;
    int idx[4];
    for (int i = 0; i < 4; ++i) {
      gsl_complex z = gsl_vector_complex_get(eval, (size_t)i);
      out->eig_re[i] = GSL_REAL(z);
      out->eig_im[i] = GSL_IMAG(z);
      if (GSL_IMAG(z) >= 0.0) {
        idx[n++] = i;
      }
    }
    /* Sort the modes least damped first (largest real part first). */
    for (int i = 1; i < n; ++i) {
      for (int j = i; j > 0 && out->eig_re[idx[j]] > out->eig_re[idx[j - 1]]; --j) {
        int t = idx[j];
        idx[j] = idx[j - 1];
        idx[j - 1] = t;
      }
    }
    out->n = n;
    for (int k = 0; k < n; ++k) {
      int i = idx[k];
      double re = out->eig_re[i], im = out->eig_im[i];
      double mag = hypot(re, im);
      out->re[k] = re;
      out->im[k] = im;
      out->freq[k] = im / (2.0 * WR_PI);
      out->zeta[k] = mag > 0.0 ? -re / mag : 0.0;
      gsl_complex vy = gsl_matrix_complex_get(evec, 0, (size_t)i);
      gsl_complex vp = gsl_matrix_complex_get(evec, 1, (size_t)i);
      double ay = hypot(GSL_REAL(vy), GSL_IMAG(vy));
      double ap = hypot(GSL_REAL(vp), GSL_IMAG(vp));
      out->psi_y[k] = ay > 0.0 ? ap / ay : INFINITY;
      out->phase[k] = atan2(GSL_IMAG(vp), GSL_REAL(vp)) - atan2(GSL_IMAG(vy), GSL_REAL(vy));
      out->phase[k] = remainder(out->phase[k], 2.0 * WR_PI);
    }
  }
  gsl_vector_complex_free(eval);
  gsl_matrix_complex_free(evec);
  gsl_eigen_nonsymmv_free(w);
  return st;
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
  double v0 = vmin;
  double g0 = wr_hunting_linear_growth(m, v0);
  if (!isfinite(g0)) {
    return WR_ENOCONV;
  }
  if (g0 >= 0.0) {
    return WR_ERANGE; /* unstable already at vmin */
  }
  double v1 = NAN;
  for (int i = 1; i < nscan; ++i) {
    double v = vmin + (vmax - vmin) * i / (nscan - 1);
    double g = wr_hunting_linear_growth(m, v);
    if (!isfinite(g)) {
      return WR_ENOCONV;
    }
    if (g >= 0.0) {
      v1 = v;
      break;
    }
    v0 = v;
  }
  if (!isfinite(v1)) {
    return WR_ERANGE; /* stable up to vmax */
  }
  growth_ctx ctx = {m};
  gsl_function F = {growth_fn, &ctx};
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (s == NULL) {
    return WR_ENOMEM;
  }
  gsl_error_handler_t *old = gsl_set_error_handler_off();
  int gs = gsl_root_fsolver_set(s, &F, v0, v1);
  double root = NAN;
  for (int it = 0; gs == GSL_SUCCESS && it < 200; ++it) {
    gs = gsl_root_fsolver_iterate(s);
    if (gs != GSL_SUCCESS) {
      break;
    }
    root = gsl_root_fsolver_root(s);
    double lo = gsl_root_fsolver_x_lower(s), hi = gsl_root_fsolver_x_upper(s);
    if (gsl_root_test_interval(lo, hi, 1e-9 * vmax, 0.0) == GSL_SUCCESS) {
      break;
    }
  }
  gsl_set_error_handler(old);
  gsl_root_fsolver_free(s);
  if (gs != GSL_SUCCESS || !isfinite(root)) {
    return WR_ENOCONV;
  }
  *vc = root;
  if (freq != NULL) {
    wr_hunting_modes md;
    if (wr_hunting_linear_modes(m, root, &md) == WR_OK) {
      *freq = md.freq[0];
    }
  }
  return WR_OK;
}
