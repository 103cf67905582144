/* roots.c -- allocation-free driver of GSL's Brent root finder and patch
 * initialisers shared by the normal models (normal/normal_internal.h). */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <math.h>
#include <stdlib.h>

#include "normal/normal_internal.h"

typedef struct {
  wr_root_fn f;
  void *par;
  wr_status stop;
  double xlo, flo, xhi, fhi; /* the ends, already evaluated by the caller */
} root_ctx;

/* GSL calls this; once the user callback has stopped, return 0 so that GSL
 * sees a finite value and the loop below ends on ctx->stop.  The bracket ends
 * (which gsl_root_fsolver_set evaluates again) come from the caller's values. */
static double root_thunk(double x, void *p) {
  root_ctx *c = p;
  if (c->stop != WR_OK) {
    return 0.0;
  }
  if (x == c->xlo) {
    return c->flo;
  }
  if (x == c->xhi) {
    return c->fhi;
  }
  double v = c->f(x, c->par, &c->stop);
  if (c->stop != WR_OK || !isfinite(v)) {
    if (c->stop == WR_OK) {
      c->stop = WR_EDOM;
    }
    return 0.0;
  }
  return v;
}

wr_status wr_root_brent(wr_root_fn f, void *par, double lo, double hi, double flo, double fhi,
                        double xtol_abs, double xtol_rel, int max_iter, double *root) {
  *root = NAN;
  if (!(lo < hi) || !isfinite(flo) || !isfinite(fhi) || (flo > 0.0 && fhi > 0.0) ||
      (flo < 0.0 && fhi < 0.0)) {
    return WR_EDOM;
  }
  if (flo == 0.0) {
    *root = lo;
    return WR_OK;
  }
  if (fhi == 0.0) {
    *root = hi;
    return WR_OK;
  }
  root_ctx ctx = {f, par, WR_OK, lo, flo, hi, fhi};
  gsl_function gf = {root_thunk, &ctx};
  /* the state on the stack: 64 bytes in GSL 2.x; 32 doubles leave room */
  double state[32];
  gsl_root_fsolver s_local;
  gsl_root_fsolver *s = &s_local;
  const gsl_root_fsolver_type *T = gsl_root_fsolver_brent;
  int heap = 0;
  if (T->size <= sizeof state) {
    s_local.type = T;
    s_local.function = NULL;
    s_local.root = 0.0;
    s_local.x_lower = lo;
    s_local.x_upper = hi;
    s_local.state = state;
  } else {
    s = gsl_root_fsolver_alloc(T);
    if (s == NULL) {
      return WR_ENOMEM;
    }
    heap = 1;
  }
  /* gsl_root_fsolver_set evaluates f at both ends again; the bracket was
   * checked above, so GSL's error handler is never reached. */
  wr_status st = WR_ENOCONV;
  if (gsl_root_fsolver_set(s, &gf, lo, hi) != GSL_SUCCESS || ctx.stop != WR_OK) {
    st = ctx.stop != WR_OK ? ctx.stop : WR_EDOM;
  } else {
    for (int it = 0; it < max_iter; ++it) {
      gsl_root_fsolver_iterate(s);
      if (ctx.stop != WR_OK) {
        st = ctx.stop;
        break;
      }
      double x = gsl_root_fsolver_root(s);
      double a = gsl_root_fsolver_x_lower(s), b = gsl_root_fsolver_x_upper(s);
      *root = x;
      if (b - a <= xtol_abs + xtol_rel * fabs(x)) {
        st = WR_OK;
        break;
      }
    }
  }
  if (heap) {
    gsl_root_fsolver_free(s);
  }
  return st;
}

void wr_patch_set_empty(wr_patch *p, int nstrip, const double *u, double du) {
  p->fn = p->area = p->p0 = p->a = p->b = 0.0;
  p->elliptic = 0;
  p->delta = 0.0;
  p->stiffness = 0.0;
  p->u_p0 = p->x_p0 = p->u_c = p->x_c = 0.0;
  p->nstrip = nstrip;
  p->du = du;
  for (int j = 0; j < nstrip; ++j) {
    p->u[j] = u[j];
    p->xl[j] = p->xr[j] = 0.0;
    p->pm[j] = 0.0;
  }
}

void wr_patch_set_nan(wr_patch *p) {
  p->fn = p->area = p->p0 = p->a = p->b = NAN;
  p->elliptic = 0;
  p->delta = p->stiffness = NAN;
  p->u_p0 = p->x_p0 = p->u_c = p->x_c = NAN;
  p->nstrip = 0;
  p->du = NAN;
}
