/* eigen.c -- linearisation, eigenvalues and modes (wheelrail/analysis.h).
 *
 * Linearisation: central differences, error O(dx^2) with dx ~ eps^(1/3)
 * times the component's scale, the step that balances truncation and
 * rounding (Press et al., Numerical Recipes, 3rd ed. 2007, sec. 5.7).
 * Eigenvalues and vectors: gsl_eigen_nonsymmv (balancing, Hessenberg
 * reduction, Francis double-shift QR), into a workspace allocated once.
 * Modes: the eigenvalues with im >= 0 (a complex pair counts once), sorted by
 * insertion, least damped first; damping ratio -re / |lambda|. */
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_machine.h>
#include <gsl/gsl_matrix.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "wheelrail/analysis.h"

int wr_linearise(wr_ode_fn f, void *user_data, double t, const double *x, size_t n,
                 const double *scale, double *J, double *work) {
  double *xp = work, *fp = work + n, *fm = work + 2 * n;
  for (size_t j = 0; j < n; ++j) {
    double dx = GSL_ROOT3_DBL_EPSILON * fmax(fabs(x[j]), scale != NULL ? scale[j] : 1.0);
    memcpy(xp, x, n * sizeof *xp);
    xp[j] = x[j] + dx;
    int rc = f(t, xp, fp, user_data);
    if (rc != 0) {
      return rc;
    }
    xp[j] = x[j] - dx;
    rc = f(t, xp, fm, user_data);
    if (rc != 0) {
      return rc;
    }
    for (size_t i = 0; i < n; ++i) {
      J[i * n + j] = (fp[i] - fm[i]) / (2.0 * dx);
    }
  }
  return 0;
}

struct wr_eigen {
  size_t n;
  gsl_matrix *A;
  gsl_vector_complex *eval;
  gsl_matrix_complex *evec;
  gsl_eigen_nonsymmv_workspace *w;
};

void wr_eigen_free(wr_eigen *e) {
  if (e == NULL) {
    return;
  }
  gsl_matrix_free(e->A);
  gsl_vector_complex_free(e->eval);
  gsl_matrix_complex_free(e->evec);
  gsl_eigen_nonsymmv_free(e->w);
  free(e);
}

wr_status wr_eigen_alloc(size_t n, wr_eigen **out) {
  if (out == NULL) {
    return WR_EINVAL;
  }
  *out = NULL;
  if (n == 0) {
    return WR_EINVAL;
  }
  wr_eigen *e = calloc(1, sizeof *e);
  if (e == NULL) {
    return WR_ENOMEM;
  }
  e->n = n;
  e->A = gsl_matrix_alloc(n, n);
  e->eval = gsl_vector_complex_alloc(n);
  e->evec = gsl_matrix_complex_alloc(n, n);
  e->w = gsl_eigen_nonsymmv_alloc(n);
  if (e->A == NULL || e->eval == NULL || e->evec == NULL || e->w == NULL) {
    wr_eigen_free(e);
    return WR_ENOMEM;
  }
  *out = e;
  return WR_OK;
}

wr_status wr_eigen_solve(wr_eigen *e, const double *A, double *re, double *im, double *vre,
                         double *vim) {
  if (e == NULL || A == NULL || re == NULL || im == NULL) {
    return WR_EINVAL;
  }
  size_t n = e->n;
  for (size_t i = 0; i < n; ++i) {
    re[i] = im[i] = NAN;
    for (size_t j = 0; j < n; ++j) {
      gsl_matrix_set(e->A, i, j, A[i * n + j]);
    }
  }
  if (gsl_eigen_nonsymmv(e->A, e->eval, e->evec, e->w) != GSL_SUCCESS) {
    return WR_ENOCONV;
  }
  for (size_t k = 0; k < n; ++k) {
    gsl_complex z = gsl_vector_complex_get(e->eval, k);
    re[k] = GSL_REAL(z);
    im[k] = GSL_IMAG(z);
    for (size_t i = 0; i < n && (vre != NULL || vim != NULL); ++i) {
      gsl_complex v = gsl_matrix_complex_get(e->evec, i, k);
      if (vre != NULL) {
        vre[i * n + k] = GSL_REAL(v);
      }
      if (vim != NULL) {
        vim[i * n + k] = GSL_IMAG(v);
      }
    }
  }
  return WR_OK;
}

wr_status wr_modes_sort(size_t n, const double *re, const double *im, wr_mode *out, size_t *nm) {
  if (re == NULL || im == NULL || out == NULL || nm == NULL) {
    return WR_EINVAL;
  }
  size_t m = 0;
  for (size_t k = 0; k < n; ++k) {
    if (im[k] >= 0.0) {
      out[m++].k = k;
    }
  }
  /* insertion sort, largest real part first (stable: GSL's order on ties) */
  for (size_t i = 1; i < m; ++i) {
    for (size_t j = i; j > 0 && re[out[j].k] > re[out[j - 1].k]; --j) {
      size_t t = out[j].k;
      out[j].k = out[j - 1].k;
      out[j - 1].k = t;
    }
  }
  for (size_t i = 0; i < m; ++i) {
    double r = re[out[i].k], w = im[out[i].k], mag = hypot(r, w);
    out[i].re = r;
    out[i].im = w;
    out[i].freq = w / (2.0 * WR_PI);
    out[i].zeta = mag > 0.0 ? -r / mag : 0.0;
  }
  *nm = m;
  return WR_OK;
}
