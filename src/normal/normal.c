/* normal.c -- the single entry point of the normal models on a strip gap
 * (wheelrail/normal.h): dispatch, Hertz at the reference strip, the
 * prescribed-force solve, and the equivalent ellipse.
 *
 * Prescribed force: fn(shift) is continuous and non-decreasing in the uniform
 * approach shift (each strip's virtual penetration grows with it); it is 0 up
 * to the first touch s0 = min h and grows like (shift - s0)^1.5 for smooth
 * gaps, so Brent's method (GSL, allocation-free driver) is run on
 * fn^(2/3) - target^(2/3), which is close to linear, in a narrow bracket
 * around the prediction of that linear law from one trial approach (exact for
 * a quadratic gap), widened until it holds.  The residual is set to exactly 0
 * once |fn - target| <= force_rtol target, which ends the iteration there. */
#include "wheelrail/normal.h"

#include <math.h>

#include "core/internal.h"
#include "normal/normal_internal.h"
#include "wheelrail/hertz.h"

void wr_normal_options_default(wr_normal_options *opt) {
  opt->model = WR_NORMAL_SEMI_HERTZ;
  opt->kp_epsilon = 0.55;
  opt->hertz_nstrip = 64;
  opt->force_rtol = 1e-10;
  opt->max_iter = 100;
  opt->cache = NULL;
}

static wr_status check_options(const wr_normal_options *o) {
  if (!(o->kp_epsilon > 0.0 && o->kp_epsilon <= 1.0) || o->hertz_nstrip < 1 ||
      !(o->force_rtol > 0.0 && o->force_rtol < 1.0) || o->max_iter < 1) {
    return WR_EINVAL;
  }
  return WR_OK;
}

/* Curvatures at the reference strip: A = ax[i], B = half the second
 * difference of h (one-sided at the ends). */
static wr_status hertz_curvatures(const wr_strips *s, double *A, double *B) {
  if (s->n < 3) {
    return WR_EDOM;
  }
  int i = s->iref;
  int c = i < 1 ? 1 : (i > s->n - 2 ? s->n - 2 : i);
  *A = s->ax[i];
  *B = (s->h[c + 1] - 2.0 * s->h[c] + s->h[c - 1]) / (2.0 * s->du * s->du);
  if (!(*A > 0.0) || !(*B > 0.0)) {
    return WR_ENOTHERTZ;
  }
  return WR_OK;
}

wr_status wr_normal_hertz(const wr_strips *s, double shift, double estar, int nstrip,
                          wr_hertz_shape *cache, wr_patch *out) {
  wr_status st = wr_strips_check(s);
  if (st != WR_OK || !isfinite(shift) || !(estar > 0.0) || !isfinite(estar) || nstrip < 1) {
    wr_patch_set_nan(out);
    return st != WR_OK ? st : WR_EDOM;
  }
  if (s->n > out->cap || nstrip > out->cap) {
    wr_patch_set_nan(out);
    return WR_ERANGE;
  }
  double A, B;
  if ((st = hertz_curvatures(s, &A, &B)) != WR_OK) {
    wr_patch_set_nan(out);
    return st;
  }
  const int i = s->iref;
  double delta = -(s->h[i] - shift);
  if (!(delta > 0.0)) {
    wr_patch_set_empty(out, s->n, s->u, s->du);
    out->elliptic = 1;
    out->u_p0 = out->u_c = s->u[i];
    out->x_p0 = out->x_c = s->xc[i];
    return WR_NOCONTACT;
  }
  wr_hertz h;
  wr_hertz_shape local, *sh = cache != NULL ? cache : &local;
  if (cache == NULL) {
    st = wr_hertz_shape_solve(A, B, sh);
  } else {
    st = wr_hertz_shape_update(A, B, sh);
  }
  if (st == WR_OK) {
    st = wr_hertz_solve_shape(sh, A, 0.0, estar, &h); /* k */
  }
  if (st == WR_OK) {
    st = wr_hertz_solve_shape(sh, A, h.k * delta * sqrt(delta), estar, &h);
  }
  if (st != WR_OK) {
    wr_patch_set_nan(out);
    return st;
  }
  return wr_hertz_fill_patch(&h, nstrip, s->u[i], s->xc[i], out);
}

static wr_status dispatch(const wr_strips *s, double shift, const wr_material *m,
                          const wr_normal_options *o, wr_patch *out) {
  switch (o->model) {
    case WR_NORMAL_HERTZ:
      return wr_normal_hertz(s, shift, m->estar, o->hertz_nstrip, o->cache, out);
    case WR_NORMAL_SEMI_HERTZ:
      return wr_normal_semi_hertz(s, shift, m->estar, o->cache, out);
    case WR_NORMAL_KIK_PIOTROWSKI:
      return wr_normal_kik_piotrowski(s, shift, m->estar, o->kp_epsilon, out);
    case WR_NORMAL_MULTI_HERTZ:
    case WR_NORMAL_EXACT:
      wr_patch_set_nan(out);
      return WR_EUNSUP;
  }
  wr_patch_set_nan(out);
  return WR_EINVAL;
}

wr_status wr_normal_solve(const wr_strips *s, const wr_material *m, const wr_normal_options *opt,
                          wr_patch *out) {
  wr_normal_options def;
  if (opt == NULL) {
    wr_normal_options_default(&def);
    opt = &def;
  }
  if (s == NULL || m == NULL || out == NULL) {
    if (out != NULL) {
      wr_patch_set_nan(out);
    }
    return WR_EINVAL;
  }
  wr_status st = check_options(opt);
  if (st != WR_OK) {
    wr_patch_set_nan(out);
    return st;
  }
  return dispatch(s, 0.0, m, opt, out);
}

wr_status wr_normal_solve_trusted(const wr_strips *s, const wr_material *m,
                                  const wr_normal_options *opt, wr_patch *out) {
  switch (opt->model) {
    case WR_NORMAL_SEMI_HERTZ:
      return wr_normal_semi_hertz_trusted(s, 0.0, m->estar, opt->cache, out);
    case WR_NORMAL_KIK_PIOTROWSKI:
      return wr_normal_kik_piotrowski_trusted(s, 0.0, m->estar, opt->kp_epsilon, out);
    default:
      return wr_normal_solve(s, m, opt, out);
  }
}

typedef struct {
  const wr_strips *s;
  const wr_material *m;
  const wr_normal_options *o;
  wr_patch *out;
  double target, target23; /* target force and its 2/3 power */
  double last_shift;       /* shift of the evaluation held in *out */
  wr_status last;          /* its status (WR_OK, WR_EDGE, WR_NOCONTACT) */
} force_ctx;

/* fn^(2/3) - target^(2/3); exactly 0 once |fn - target| <= rtol target, which
 * ends GSL's Brent iteration at that point. */
static double force_residual(double shift, void *par, wr_status *stop) {
  force_ctx *c = par;
  wr_status st = dispatch(c->s, shift, c->m, c->o, c->out);
  c->last_shift = shift;
  if (wr_is_error(st)) {
    *stop = st;
    return 0.0;
  }
  c->last = st;
  if (fabs(c->out->fn - c->target) <= c->o->force_rtol * c->target) {
    return 0.0;
  }
  return cbrt(c->out->fn * c->out->fn) - c->target23;
}

wr_status wr_normal_solve_force(const wr_strips *s, const wr_material *m,
                                const wr_normal_options *opt, double fn, wr_patch *out,
                                double *shift) {
  double dummy;
  if (shift == NULL) {
    shift = &dummy;
  }
  *shift = NAN;
  wr_normal_options def;
  if (opt == NULL) {
    wr_normal_options_default(&def);
    opt = &def;
  }
  if (s == NULL || m == NULL || out == NULL) {
    if (out != NULL) {
      wr_patch_set_nan(out);
    }
    return WR_EINVAL;
  }
  wr_status st = check_options(opt);
  if (st == WR_OK) {
    st = wr_strips_check(s);
  }
  if (st == WR_OK && (!isfinite(fn) || !(fn >= 0.0) || !(m->estar > 0.0))) {
    st = WR_EDOM;
  }
  if (st != WR_OK) {
    wr_patch_set_nan(out);
    return st;
  }
  int j0;
  double s0, u0;
  wr_gap_min(s, 0.0, &j0, &s0, &u0); /* first touch at shift = s0 */
  if (fn == 0.0) {
    *shift = s0;
    st = dispatch(s, s0, m, opt, out);
    return wr_is_error(st) ? st : WR_NOCONTACT;
  }
  if (opt->model == WR_NORMAL_HERTZ) { /* direct */
    double A, B;
    wr_hertz h;
    wr_hertz_shape local, *sh = opt->cache != NULL ? opt->cache : &local;
    if ((st = hertz_curvatures(s, &A, &B)) == WR_OK) {
      st = opt->cache != NULL ? wr_hertz_shape_update(A, B, sh) : wr_hertz_shape_solve(A, B, sh);
    }
    if (st == WR_OK) {
      st = wr_hertz_solve_shape(sh, A, fn, m->estar, &h);
    }
    if (st != WR_OK) {
      wr_patch_set_nan(out);
      return st;
    }
    *shift = s->h[s->iref] + h.delta;
    return wr_hertz_fill_patch(&h, opt->hertz_nstrip, s->u[s->iref], s->xc[s->iref], out);
  }
  /* a warm-started shape across the iterations (the caller's, or our own) */
  wr_normal_options o2 = *opt;
  wr_hertz_shape local;
  if (o2.cache == NULL) {
    wr_hertz_shape_invalidate(&local);
    o2.cache = &local;
  }
  opt = &o2;
  force_ctx ctx = {s, m, opt, out, fn, cbrt(fn * fn), NAN, WR_OK};
  wr_status stop = WR_OK;
  /* 1. a trial approach d (a typical wheel-rail value, doubled while nothing is
   *    in contact), then the prediction of the fn^(2/3)-linear law through the
   *    first touch, exact for a quadratic gap;
   * 2. a bracket of 0.1 % around the prediction on the side the residual
   *    shows, widened geometrically (x4) until it holds;
   * 3. Brent (GSL) in it. */
  double d = 5e-5, f = force_residual(s0 + d, &ctx, &stop);
  for (int it = 0; it < 200 && stop == WR_OK && f < 0.0 && out->fn == 0.0; ++it) {
    d *= 2.0;
    f = force_residual(s0 + d, &ctx, &stop);
  }
  if (stop == WR_OK && f != 0.0 && out->fn > 0.0) {
    d *= ctx.target23 / cbrt(out->fn * out->fn);
    f = force_residual(s0 + d, &ctx, &stop);
  }
  double lo = s0, hi = s0, flo = -ctx.target23, fhi = 1.0, root = s0 + d;
  if (stop == WR_OK && f != 0.0) {
    double eta = 1e-3;
    if (f < 0.0) {
      lo = s0 + d;
      flo = f;
    } else {
      hi = s0 + d;
      fhi = f;
    }
    for (int it = 0; it < 60 && stop == WR_OK && (lo == s0 || hi == s0); ++it) {
      /* up by the factor 1 + eta, or down by it (stays above the first touch) */
      double x = f < 0.0 ? s0 + d * (1.0 + eta) : s0 + d / (1.0 + eta);
      double fx = force_residual(x, &ctx, &stop);
      if (fx == 0.0) {
        lo = hi = root = x;
        break;
      }
      if (fx < 0.0) {
        lo = x;
        flo = fx;
      } else {
        hi = x;
        fhi = fx;
      }
      eta *= 4.0;
    }
    if (stop == WR_OK && lo != hi) {
      if (lo == s0 || hi == s0) {
        wr_patch_set_nan(out);
        return WR_ENOCONV;
      }
      /* |d fn / fn| ~ 1.5 |d shift| / approach: the shift tolerance for force_rtol */
      wr_status bst = wr_root_brent(force_residual, &ctx, lo, hi, flo, fhi,
                                    opt->force_rtol * (hi - s0) / 3.0, 0.0, opt->max_iter, &root);
      if (wr_is_error(bst) && bst != WR_ENOCONV) {
        wr_patch_set_nan(out);
        return bst;
      }
    }
  }
  if (stop != WR_OK) {
    wr_patch_set_nan(out);
    return stop;
  }
  *shift = root;
  wr_status st2 = ctx.last;
  if (ctx.last_shift != root) { /* the patch must be the root's */
    st2 = dispatch(s, root, m, opt, out);
    if (wr_is_error(st2)) {
      return st2;
    }
  }
  if (!(fabs(out->fn - fn) <= opt->force_rtol * fn)) {
    return WR_ENOCONV;
  }
  return st2;
}

wr_status wr_patch_equivalent_ellipse(const wr_patch *p, double *ae, double *be) {
  if (p == NULL || ae == NULL || be == NULL) {
    return WR_EINVAL;
  }
  *ae = *be = NAN;
  if (!(p->area > 0.0) || !(p->a > 0.0) || !(p->b > 0.0)) {
    return WR_EDOM;
  }
  if (p->elliptic) {
    *ae = p->a;
    *be = p->b;
    return WR_OK;
  }
  *ae = sqrt(p->area * (p->a / p->b) / WR_PI);
  *be = sqrt(p->area * (p->b / p->a) / WR_PI);
  return WR_OK;
}
