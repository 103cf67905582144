/* semi_hertz.c -- the semi-Hertzian strip method (STRIPES family) on a strip
 * gap (wheelrail/normal.h: wr_normal_semi_hertz).
 *
 * Refs: J.B. Ayasse, H. Chollet, "Determination of the wheel rail contact patch
 * in semi-Hertzian conditions", Vehicle System Dynamics 43(3) (2005) 161-172;
 * B. Quost, M. Sebes, A. Eddhahak, J.B. Ayasse, H. Chollet, P.-E. Gautier,
 * F. Thouverez, "Assessment of a semi-Hertzian method for determination of
 * wheel-rail contact patch", VSD 44(10) (2006) 789-814.
 *
 * What is taken from the method: the patch is cut into longitudinal strips;
 * along x each strip is Hertzian, with its own longitudinal curvature and a
 * semi-elliptic pressure; the lateral extent comes from the interpenetration
 * of the undeformed surfaces with a virtual-penetration correction fixed by
 * Hertz theory at the point of maximum penetration, so that a quadratic gap
 * gives the Hertz patch exactly.  The paper's own equations were not at hand
 * when this was written: the formulas below are a reconstruction with these
 * properties, not a transcription (docs/normal.md, "STRIPES").
 *
 * Equations (gap g_j = h_j - shift, A_j = ax_j):
 *  (1) maximum penetration delta = -min g (parabola vertex, strips.c), at u0;
 *  (2) equivalent curvatures there: A0 = A_{j0}, B0 = delta / w^2 with
 *      2 w = width of {g < 0} (exact for g = -delta + B u^2, robust when the
 *      local lateral curvature is small or negative, e.g. conformal contact);
 *  (3) Hertz shape of (A0, B0) (hertz.h): lambda_x = A a^2/delta,
 *      lambda_u = B b^2/delta and phi = (p0/a)/(E* A);
 *  (4) virtual penetration of strip j: d_j = lambda_u delta - (g_j + delta)
 *      (the overlap reduced laterally as Hertz reduces b against sqrt(delta/B));
 *  (5) half length  l_j = sqrt((lambda_x/lambda_u) d_j / A_j)    (d_j > 0);
 *  (6) maximum      pm_j = E* phi A_j l_j   (Hertz's p0/a = E* phi A along x);
 *  (7) fn = sum_j (pi/2) pm_j l_j du = (pi/2) E* phi (lambda_x/lambda_u) du sum d_j.
 * On g = -delta + B u^2 with A_j = A: d = lambda_u delta (1 - u^2/b^2),
 * l = a sqrt(1 - u^2/b^2), pm = p0 sqrt(1 - u^2/b^2): Hertz.
 * Stiffness: d fn/d shift of (7), including the change of the shape factors
 * through B0(shift) (derivative of the width at the overlap's ends; the shape
 * factors' ratio derivatives kept in the shape), with the strip count of sum d_j' replaced by
 * the interpolated contact width 2b so that it is smooth in the shift.  On a
 * quadratic gap the shape is constant and k = (pi/2) E* phi lambda_x 2b =
 * 1.5 fn/delta of Hertz exactly. */
#include <math.h>

#include "core/internal.h"
#include "normal/normal_internal.h"
#include "wheelrail/hertz.h"
#include "wheelrail/normal.h"

wr_status wr_normal_semi_hertz(const wr_strips *s, double shift, double estar,
                               wr_hertz_shape *cache, wr_patch *out) {
  wr_status st = wr_strips_check(s);
  if (st != WR_OK) {
    wr_patch_set_nan(out);
    return st;
  }
  return wr_normal_semi_hertz_trusted(s, shift, estar, cache, out);
}

wr_status wr_normal_semi_hertz_trusted(const wr_strips *s, double shift, double estar,
                                       wr_hertz_shape *cache, wr_patch *out) {
  wr_status st;
  if (!isfinite(shift) || !(estar > 0.0) || !isfinite(estar)) {
    wr_patch_set_nan(out);
    return WR_EDOM;
  }
  if (s->n > out->cap) {
    wr_patch_set_nan(out);
    return WR_ERANGE;
  }
  const int n = s->n;
  int j0;
  double gmin, u0;
  wr_gap_min(s, shift, &j0, &gmin, &u0);
  if (!(gmin < 0.0)) {
    wr_patch_set_empty(out, n, s->u, s->du);
    out->u_p0 = out->u_c = u0;
    out->x_p0 = out->x_c = s->xc[j0];
    return WR_NOCONTACT;
  }
  double delta = -gmin;
  int edge = 0;
  double dW;
  double W = wr_gap_width(s, shift, 0.0, &edge, &dW);
  if (!(W > 0.0)) { /* overlap narrower than the strips resolve: one strip */
    W = s->du;
    dW = 0.0;
  }
  double A0 = s->ax[j0], B0 = 4.0 * delta / (W * W);
  wr_hertz_shape sh;
  if (!(A0 > 0.0)) {
    wr_patch_set_nan(out);
    return WR_ENOTHERTZ;
  }
  if (cache != NULL) {
    st = wr_hertz_shape_update(A0, B0, cache);
    if (st == WR_OK) {
      st = wr_hertz_shape_derivatives(cache); /* for the stiffness; kept in the cache */
    }
    sh = *cache;
  } else {
    st = wr_hertz_shape_solve(A0, B0, &sh);
    if (st == WR_OK) {
      st = wr_hertz_shape_derivatives(&sh);
    }
  }
  if (st != WR_OK) {
    wr_patch_set_nan(out);
    return st;
  }
  const double lu = sh.lambda_u, rlam = sh.lambda_x / sh.lambda_u;
  double *l = out->xr, *pm = out->pm; /* wr_patch_from_strips' input */
  const double phi = sh.phi;          /* (a local: the stores through l, pm might alias sh) */
  double dsum = 0.0;
  for (int j = 0; j < n; ++j) {
    double d = lu * delta - (s->h[j] - shift + delta), lj = 0.0, pmj = 0.0;
    if (d > 0.0) {
      const double ax = s->ax[j];
      dsum += d;
      if (!(ax > 0.0)) {
        wr_patch_set_nan(out);
        return WR_ENOTHERTZ;
      }
      lj = sqrt(rlam * d / ax);
      pmj = estar * phi * ax * lj;
    }
    l[j] = lj; /* (one store each: l, pm may alias the strips) */
    pm[j] = pmj;
  }
  /* no strip with d > 0: the reduced penetration lies between strips (a patch
   * narrower than one strip): fn = 0, continuous with the onset of contact */
  wr_patch_from_strips(s, out);
  int edge_b = 0;
  out->b = 0.5 * wr_gap_width(s, shift, -(1.0 - lu) * delta, &edge_b, NULL);
  out->delta = delta;
  out->elliptic = 0;
  /* stiffness: fn = (pi/2) E* F du sum d_j with F = phi lambda_x/lambda_u;
   * d/dshift: delta' = 1, d_j' = lambda_u + delta lambda_u' rho', the shape
   * factors' rho-derivatives kept in the shape (wr_hertz_shape.d*), rho' from
   * B0 = 4 delta/W^2, W' = sum 1/|h'| at the overlap's ends; the strip count
   * of sum d_j' is replaced by the interpolated contact width 2b (smooth) */
  double rp = (4.0 / (W * W) - 8.0 * delta * dW / (W * W * W)) / A0;
  double F = sh.phi * rlam;
  double dF = sh.dphi * rlam + sh.phi * (sh.dlambda_x - rlam * sh.dlambda_u) / lu,
         dlu = sh.dlambda_u;
  out->stiffness =
      0.5 * WR_PI * estar * (dF * rp * s->du * dsum + F * (lu + delta * dlu * rp) * 2.0 * out->b);
  return (edge || edge_b) ? WR_EDGE : WR_OK;
}
