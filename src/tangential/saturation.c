/* saturation.c -- the cubic saturation laws of Johnson & Vermeulen ([VermeulenJohnson1964])
 * and Shen, Hedrick & Elkins ([Shen1983]) on Kalker's linear creep forces.
 *
 * Refs: P.J. Vermeulen, K.L. Johnson, "Contact of nonspherical elastic bodies
 * transmitting tangential forces", J. Appl. Mech. 31 (1964) 338-340 ([VermeulenJohnson1964]);
 * Z.Y. Shen, J.K. Hedrick, J.A. Elkins, "A comparison of alternative creep
 * force models for rail vehicle dynamic analysis", 8th IAVSD Symposium (1983), VSD 12
 * Suppl. (1984) 591-605 ([Shen1983]); [Iwnicki2003] eqs (12)-(13).
 *
 * Both use the same cubic.  JV's theory (an elliptic adhesion area touching
 * the leading edge) gives F/(mu N) = 1 - (1 - tau)^3 for a normalised combined
 * creepage tau < 1; with the linear force F = 3 tau mu N this is
 *     F'/(mu N) = x - x^2/3 + x^3/27,  x = F/(mu N) <= 3;  F' = mu N beyond.
 * What differs, as the two are commonly implemented:
 *  - JV: the combined creepage (xi, eta) only; no spin term and no spin
 *    moment (mz = 0); the force along (C11 xi, C22 eta).
 *  - SHE: Kalker's linear fx, fy INCLUDING the spin term -G(ab)^1.5 C23 phi
 *    of fy, then F = |(fx, fy)| into the cubic, and fx, fy (and here mz) scaled
 *    by F'/F.  SHE proposed this to make JV usable with large spin.
 * Invariant: |(fx, fy)| <= mu N, and the result equals the linear law to
 * O(x^2) relative. */
#include <math.h>
#include <stddef.h>

#include "tangential/tangential_internal.h"

wr_status wr_tang_law_setup(double a, double b, double fn, const wr_material *m, double mu,
                            const wr_creepage *c, wr_creep_force *out, wr_kalker_coef *k) {
  if (out == NULL) {
    return WR_EINVAL;
  }
  wr_tang_force_nan(out);
  if (m == NULL || c == NULL) {
    return WR_EINVAL;
  }
  if (!(fn >= 0.0) || !isfinite(fn) || !(mu >= 0.0) || !isfinite(mu) || !wr_tang_creepage_ok(c) ||
      wr_tang_check_material(m) != WR_OK) {
    return WR_EDOM;
  }
  return wr_kalker_coef_eval(a, b, m->nu, k);
}

/* F'/F of the cubic for x = F/(mu N) >= 0. */
static double cubic_factor(double x) {
  if (x >= 3.0) {
    return 1.0 / x;
  }
  return 1.0 - x / 3.0 + x * x / 27.0;
}

static void saturate(double fn, double mu, wr_creep_force *f, int scale_mz) {
  double fmax = mu * fn, fr = hypot(f->fx, f->fy);
  if (!(fmax > 0.0)) {
    f->fx = f->fy = f->mz = 0.0;
    return;
  }
  double eps = fr > 0.0 ? cubic_factor(fr / fmax) : 1.0;
  f->fx *= eps;
  f->fy *= eps;
  if (scale_mz) {
    f->mz *= eps;
  }
}

wr_status wr_creep_jv(double a, double b, double fn, const wr_material *m, double mu,
                      const wr_creepage *c, wr_creep_force *out) {
  wr_kalker_coef k;
  wr_status s = wr_tang_law_setup(a, b, fn, m, mu, c, out, &k);
  if (s != WR_OK) {
    return s;
  }
  wr_creepage nospin = *c;
  nospin.phi = 0.0;
  wr_tang_linear_eval(a, b, m->G, &k, &nospin, out);
  out->mz = 0.0;
  saturate(fn, mu, out, 0);
  return WR_OK;
}

wr_status wr_creep_she(double a, double b, double fn, const wr_material *m, double mu,
                       const wr_creepage *c, wr_creep_force *out) {
  wr_kalker_coef k;
  wr_status s = wr_tang_law_setup(a, b, fn, m, mu, c, out, &k);
  if (s != WR_OK) {
    return s;
  }
  wr_tang_linear_eval(a, b, m->G, &k, c, out);
  saturate(fn, mu, out, 1);
  return WR_OK;
}
