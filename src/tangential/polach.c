/* polach.c -- Polach's creep-force law with spin (1999) and with the
 * reduction factors and falling friction of 2005.
 *
 * Refs: O. Polach, "A fast wheel-rail forces calculation computer code",
 * VSD 33 Suppl. (1999) 728-739; O. Polach, "Creep forces in simulations of
 * traction vehicles running on adhesion limit", Wear 258 (2005) 992-1000.
 *
 * Translational part (1999; 2005 with kA, kS):
 *   s = |(sx, sy)|, sx = xi, sy = eta
 *   C = (3 G/(8 a)) |(C11 sx, C22 sy)|/s        (contact elasticity, from Kalker)
 *   e = (2/3) C pi a^2 b s/(Q mu) = pi G a b |(C11 sx, C22 sy)|/(4 Q mu)
 *   F = (2 Q mu/pi) [kA e/(1 + (kA e)^2) + arctan(kS e)]
 *   (Fx, Fy) = -F (sx, sy)/s                     (on the wheel: minus sign)
 * Spin (1999):
 *   syC = eta + phi a if |eta + phi a| > |eta|, else eta;  sC = |(sx, syC)|
 *   eM = (8/3) G b sqrt(ab) C23 sC/(Q mu (1 + 6.3 (1 - e^{-a/b})))
 *   delta = (eM^2 - 1)/(eM^2 + 1)
 *   KM = |eM| (delta^3/3 - delta^2/2 + 1/6) - sqrt((1 - delta^2)^3)/3
 *   FyS = (9/16) a Q mu KM (1 + 6.3 (1 - e^{-a/b})) phi/sC
 * KM < 0 and -> -(2/3) eM for small eM, so FyS -> -G (ab)^1.5 C23 phi, Kalker's
 * linear spin term with our sign (Polach writes the forces positive along the
 * creepage, hence his leading minus sign).  KM is evaluated with
 * t = 1 - delta = 2/(eM^2 + 1):  KM = |eM| t^2 (1/2 - t/3) - (t (2 - t))^1.5/3,
 * free of the cancellation of the textbook form at large eM.
 * Falling friction (2005): mu = mu0 [(1 - A) exp(-B w) + A], w = V s.
 *
 * With kA = kS = 1 the initial slope is Kalker's for pure xi and pure eta
 * (G a b C11, G a b C22); for combined creepage the force follows the
 * creepage direction, not Kalker's (C11 xi, C22 eta) -- as published. */
#include <math.h>
#include <stddef.h>

#include "core/internal.h"
#include "tangential/tangential_internal.h"

wr_polach_params wr_polach_params_1999(void) {
  wr_polach_params p = {1.0, 1.0, 0, 1.0, 0.0, NAN};
  return p;
}

wr_polach_params wr_polach_params_2005_dry(void) {
  wr_polach_params p = {1.00, 0.40, 1, 0.40, 0.60, 0.55};
  return p;
}

wr_polach_params wr_polach_params_2005_wet(void) {
  wr_polach_params p = {0.30, 0.10, 1, 0.40, 0.20, 0.30};
  return p;
}

static int params_ok(const wr_polach_params *p) {
  if (!(p->kA > 0.0 && p->kA <= 1.0) || !(p->kS > 0.0 && p->kS <= p->kA)) {
    return 0;
  }
  if (p->falling && (!(p->A >= 0.0 && p->A <= 1.0) || !(p->B >= 0.0) || !isfinite(p->B))) {
    return 0;
  }
  return 1;
}

/* Polach's K_M for eM >= 0 (see the file comment). */
static double polach_km(double em) {
  double t = 2.0 / (em * em + 1.0);
  double w = t * (2.0 - t);
  return em * t * t * (0.5 - t / 3.0) - w * sqrt(w) / 3.0;
}

wr_status wr_creep_polach(double a, double b, double fn, const wr_material *m,
                          const wr_polach_params *p, double mu, const wr_creepage *c,
                          wr_creep_force *out) {
  wr_kalker_coef k;
  wr_status s = wr_tang_law_setup(a, b, fn, m, mu, c, out, &k);
  if (s != WR_OK) {
    return s;
  }
  if (p == NULL) {
    wr_tang_force_nan(out);
    return WR_EINVAL;
  }
  if (!params_ok(p) || (p->falling && (!(c->v >= 0.0) || !isfinite(c->v)))) {
    wr_tang_force_nan(out);
    return WR_EDOM;
  }
  double sx = c->xi, sy = c->eta, sr = hypot(sx, sy);
  double mu_eff = mu;
  if (p->falling) {
    mu_eff = mu * ((1.0 - p->A) * exp(-p->B * c->v * sr) + p->A);
  }
  double qmu = fn * mu_eff;
  if (!(qmu > 0.0)) {
    out->fx = out->fy = out->mz = 0.0;
    return WR_OK;
  }
  double G = m->G, fx = 0.0, fy = 0.0;
  if (sr > 0.0) {
    double e = WR_PI * G * a * b * hypot(k.c11 * sx, k.c22 * sy) / (4.0 * qmu);
    double ka = p->kA * e;
    double f = 2.0 * qmu / WR_PI * (ka / (1.0 + ka * ka) + atan(p->kS * e));
    fx = -f * sx / sr;
    fy = -f * sy / sr;
  }
  if (c->phi != 0.0) {
    double syc = fabs(sy + c->phi * a) > fabs(sy) ? sy + c->phi * a : sy;
    double sc = hypot(sx, syc);
    double fac = 1.0 + 6.3 * (1.0 - exp(-a / b));
    if (sc > 0.0) { /* sc = 0 only when phi a underflows: the term is nil */
      double em = 8.0 / 3.0 * G * b * sqrt(a * b) * k.c23 * sc / (qmu * fac);
      fy += 9.0 / 16.0 * a * qmu * polach_km(em) * fac * c->phi / sc;
    }
  }
  wr_creep_force lin;
  wr_tang_linear_eval(a, b, G, &k, c, &lin);
  double flin = hypot(lin.fx, lin.fy);
  out->fx = fx;
  out->fy = fy;
  out->mz = flin > 0.0 ? lin.mz * hypot(fx, fy) / flin : lin.mz;
  return WR_OK;
}
