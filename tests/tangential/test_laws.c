/* test_laws.c -- the saturation laws: Johnson-Vermeulen, Shen-Hedrick-Elkins
 * and Polach (1999, 2005).
 *  - Small creepage recovers Kalker's linear law (wr_creep_linear): JV and SHE
 *    deviate by x/3 relative (x = F/(mu N)), so at x ~ 1e-5 the tolerance is
 *    1e-5; Polach deviates by O(e^2) (tolerance 1e-6 at e ~ 1e-4) for pure
 *    xi, pure eta and pure spin (Kalker's C23 term, Polach 1999).
 *  - Polach 2005: initial slope (kA + kS)/2 of Kalker's (1e-6).
 *  - Saturation: JV and SHE give |F| = mu N exactly once F_lin >= 3 mu N;
 *    the cubic at x = 1.5 against its closed form; Polach -> Q mu as e -> inf
 *    (1e-4; F = Q mu (1 - O(1/e)), e >= 250 here); with falling friction the
 *    limit is Q mu0 A (2005, eq. for mu(w)); the dry 2005 curve has a maximum
 *    and falls beyond it (the adhesion limit the paper is about).
 *  - Properties: odd symmetry F(-c) = -F(c) exactly; mirror (xi, -eta, -phi)
 *    -> (fx, -fy, -mz) exactly; JV ignores spin; SHE = JV without spin;
 *    |F| <= mu N for JV/SHE; Polach's force follows the creepage direction.
 *  - Every status of each law. */
#include <math.h>
#include <stdio.h>

#include "testutil.h"
#include "wheelrail/creep.h"

typedef wr_status (*law_fn)(double, double, double, const wr_material *, double,
                            const wr_creepage *, wr_creep_force *);

static wr_polach_params g_pp;
static wr_status polach_law(double a, double b, double fn, const wr_material *m, double mu,
                            const wr_creepage *c, wr_creep_force *f) {
  return wr_creep_polach(a, b, fn, m, &g_pp, mu, c, f);
}

int main(void) {
  wr_material m;
  wr_material_init(&m, 2.1e11, 0.28);
  const double a = 6e-3, b = 4.5e-3, fn = 1e5, mu = 0.3, muN = mu * fn;
  char what[200];
  wr_creep_force f, fl, f2;

  /* --- small creepage: linear law --- */
  const char *names[3] = {"JV", "SHE", "Polach 1999"};
  law_fn laws[3] = {wr_creep_jv, wr_creep_she, polach_law};
  g_pp = wr_polach_params_1999();
  double tol[3] = {1e-5, 1e-5, 1e-6};
  wr_creepage small[3] = {{1e-9, 0, 0, 2}, {0, 1e-9, 0, 2}, {0, 0, 1e-7, 2}};
  const char *sname[3] = {"pure xi", "pure eta", "pure spin"};
  for (int l = 0; l < 3; ++l) {
    for (int s = 0; s < 3; ++s) {
      if (l == 0 && s == 2) {
        continue; /* JV has no spin */
      }
      laws[l](a, b, fn, &m, mu, &small[s], &f);
      wr_creep_linear(a, b, &m, &small[s], &fl);
      double ref = s == 0 ? fl.fx : fl.fy, got = s == 0 ? f.fx : f.fy;
      snprintf(what, sizeof what, "%s, %s (F/muN ~ %.1e): %s = linear law", names[l], sname[s],
               fabs(ref) / muN, s == 0 ? "fx" : "fy");
      CHECK_REL(what, got, ref, tol[l]);
    }
  }
  {
    wr_creepage c = {1e-9, -2e-9, 3e-7, 2};
    wr_creep_jv(a, b, fn, &m, mu, &c, &f);
    wr_creepage cn = c;
    cn.phi = 0;
    wr_creep_linear(a, b, &m, &cn, &fl);
    CHECK_REL("JV combined (xi, eta), small: fx = linear fx", f.fx, fl.fx, 1e-5);
    CHECK_REL("JV combined (xi, eta), small: fy = linear fy without spin", f.fy, fl.fy, 1e-5);
    wr_creep_she(a, b, fn, &m, mu, &c, &f);
    wr_creep_linear(a, b, &m, &c, &fl);
    CHECK_REL("SHE combined (xi, eta, phi), small: fy = linear fy with spin", f.fy, fl.fy, 1e-5);
    CHECK_REL("SHE combined, small: mz = linear mz", f.mz, fl.mz, 1e-5);
  }
  {
    wr_polach_params p = wr_polach_params_2005_dry();
    wr_creepage c = {1e-9, 0, 0, 10.0};
    wr_creep_polach(a, b, fn, &m, &p, p.mu0, &c, &f);
    wr_creep_linear(a, b, &m, &c, &fl);
    CHECK_REL("Polach 2005 dry: initial slope = (kA + kS)/2 x Kalker (0.7)", f.fx / fl.fx,
              0.5 * (p.kA + p.kS), 1e-6);
  }

  /* --- saturation --- */
  {
    wr_creepage c = {0.02, 0.01, 2.0, 2};
    wr_creep_jv(a, b, fn, &m, mu, &c, &f);
    CHECK_NEAR("JV, large creepage: |F| = mu N", hypot(f.fx, f.fy) / muN, 1.0, 1e-12);
    wr_creep_she(a, b, fn, &m, mu, &c, &f);
    CHECK_NEAR("SHE, large creepage: |F| = mu N", hypot(f.fx, f.fy) / muN, 1.0, 1e-12);
    /* cubic at x = 1.5: F'/muN = 1.5 - 0.75 + 0.125 = 0.875 */
    wr_kalker_coef k;
    wr_kalker_coef_eval(a, b, m.nu, &k);
    wr_creepage cx = {1.5 * muN / (m.G * a * b * k.c11), 0, 0, 2};
    wr_creep_she(a, b, fn, &m, mu, &cx, &f);
    CHECK_NEAR("SHE at F_lin = 1.5 mu N: F' = 0.875 mu N (x - x^2/3 + x^3/27)", -f.fx / muN, 0.875,
               1e-12);
    cx.xi *= 2.0; /* x = 3: the cubic reaches 1 with zero slope */
    wr_creep_she(a, b, fn, &m, mu, &cx, &f);
    CHECK_NEAR("SHE at F_lin = 3 mu N: F' = mu N", -f.fx / muN, 1.0, 1e-12);
  }
  {
    wr_creepage c = {1.0, 0, 0, 2};
    wr_creep_polach(a, b, fn, &m, &g_pp, mu, &c, &f);
    CHECK_NEAR("Polach 1999, xi = 1 (e ~ 1e5): |fx| -> Q mu", -f.fx / muN, 1.0, 1e-4);
    wr_polach_params p = wr_polach_params_2005_dry();
    wr_creepage ch = {100.0, 0, 0, 1.0}; /* w = 100 m/s: exp(-B w) = e^-60; e ~ 3e4 */
    wr_creep_polach(a, b, fn, &m, &p, p.mu0, &ch, &f);
    CHECK_NEAR("Polach 2005 dry, w = 100 m/s: |fx| -> Q mu0 A (falling friction; O(1/e))",
               -f.fx / (fn * p.mu0 * p.A), 1.0, 1e-4);
    /* maximum and fall of the dry curve at V = 30 m/s */
    double fmax = 0.0, smax = 0.0;
    for (int i = 1; i <= 400; ++i) {
      wr_creepage cs = {i * 5e-4, 0, 0, 30.0};
      wr_creep_polach(a, b, fn, &m, &p, p.mu0, &cs, &f);
      if (-f.fx > fmax) {
        fmax = -f.fx;
        smax = cs.xi;
      }
    }
    wr_creepage cs = {0.2, 0, 0, 30.0};
    wr_creep_polach(a, b, fn, &m, &p, p.mu0, &cs, &f);
    printf("info: Polach 2005 dry, V = 30 m/s: max F/(Q mu0) %.4f at xi %.4f; at xi 0.2: %.4f\n",
           fmax / (fn * p.mu0), smax, -f.fx / (fn * p.mu0));
    CHECK("Polach 2005 dry, V = 30 m/s: the creep curve has an interior maximum and falls",
          smax > 5e-4 && smax < 0.2 && -f.fx < 0.95 * fmax);
    wr_creepage c0 = {0.01, 0, 0, 0.0};
    wr_polach_params pn = p;
    pn.falling = 0;
    wr_creep_polach(a, b, fn, &m, &p, p.mu0, &c0, &f);
    wr_creep_polach(a, b, fn, &m, &pn, p.mu0, &c0, &f2);
    CHECK_NEAR("Polach 2005 at V = 0: falling law has no effect (mu = mu0)", f.fx, f2.fx, 1e-9);
  }
  {
    /* Polach spin: large pure spin -> lateral force decays (the whole patch
     * slides about its centre) */
    wr_creepage c1 = {0, 0, 1.0, 2}, c2 = {0, 0, 1000.0, 2};
    wr_creep_polach(a, b, fn, &m, &g_pp, mu, &c1, &f);
    wr_creep_polach(a, b, fn, &m, &g_pp, mu, &c2, &f2);
    printf("info: Polach pure spin: fy/muN %.4f at phi = 1/m, %.3g at phi = 1000/m\n", f.fy / muN,
           f2.fy / muN);
    CHECK("Polach pure spin: fy < 0 for phi > 0 (Kalker's sign) and decays at large spin",
          f.fy < 0.0 && fabs(f2.fy) < 0.1 * fabs(f.fy));
    wr_creepage c = {2e-3, 1e-3, 0, 2};
    wr_creep_polach(a, b, fn, &m, &g_pp, mu, &c, &f);
    CHECK_NEAR("Polach combined (xi, eta): force along the creepage, fy/fx = eta/xi", f.fy / f.fx,
               0.5, 1e-12);
  }

  /* --- symmetries --- */
  wr_creepage cs[3] = {{1e-3, -5e-4, 0.4, 2}, {-3e-3, 2e-3, -1.5, 2}, {2e-4, 1e-4, 3.0, 2}};
  const char *ln3[3] = {"JV", "SHE", "Polach 1999"};
  for (int l = 0; l < 3; ++l) {
    int odd = 1, mir = 1, bnd = 1;
    for (int s = 0; s < 3; ++s) {
      wr_creepage c = cs[s], cm = {-c.xi, -c.eta, -c.phi, 2}, cr = {c.xi, -c.eta, -c.phi, 2};
      laws[l](a, b, fn, &m, mu, &c, &f);
      laws[l](a, b, fn, &m, mu, &cm, &f2);
      odd &= f2.fx == -f.fx && f2.fy == -f.fy && f2.mz == -f.mz;
      laws[l](a, b, fn, &m, mu, &cr, &f2);
      mir &= f2.fx == f.fx && f2.fy == -f.fy && f2.mz == -f.mz;
      bnd &= hypot(f.fx, f.fy) <= muN * (1 + 1e-12);
    }
    snprintf(what, sizeof what, "%s: odd in the creepages, exactly", ln3[l]);
    CHECK(what, odd);
    snprintf(what, sizeof what, "%s: mirror (xi,-eta,-phi) -> (fx,-fy,-mz), exactly", ln3[l]);
    CHECK(what, mir);
    if (l < 2) {
      snprintf(what, sizeof what, "%s: |F| <= mu N", ln3[l]);
      CHECK(what, bnd);
    }
  }
  {
    wr_creepage c = cs[0], c0 = cs[0];
    c0.phi = 0;
    wr_creep_jv(a, b, fn, &m, mu, &c, &f);
    wr_creep_jv(a, b, fn, &m, mu, &c0, &f2);
    CHECK("JV ignores spin; mz = 0", f.fx == f2.fx && f.fy == f2.fy && f.mz == 0.0);
    wr_creep_she(a, b, fn, &m, mu, &c0, &f);
    CHECK("SHE without spin = JV (fx, fy)", f.fx == f2.fx && f.fy == f2.fy);
    wr_creep_she(a, b, 0.0, &m, mu, &c, &f);
    CHECK("SHE, fn = 0: zero forces", f.fx == 0 && f.fy == 0 && f.mz == 0);
    wr_creep_polach(a, b, fn, &m, &g_pp, 0.0, &c, &f);
    CHECK("Polach, mu = 0: zero forces", f.fx == 0 && f.fy == 0 && f.mz == 0);
  }

  /* --- statuses --- */
  wr_creepage c = cs[0];
  for (int l = 0; l < 3; ++l) {
    snprintf(what, sizeof what, "%s: NULL material -> WR_EINVAL", ln3[l]);
    CHECK_STATUS(what, laws[l](a, b, fn, NULL, mu, &c, &f), WR_EINVAL);
    snprintf(what, sizeof what, "%s: NULL creepage -> WR_EINVAL", ln3[l]);
    CHECK_STATUS(what, laws[l](a, b, fn, &m, mu, NULL, &f), WR_EINVAL);
    snprintf(what, sizeof what, "%s: NULL out -> WR_EINVAL", ln3[l]);
    CHECK_STATUS(what, laws[l](a, b, fn, &m, mu, &c, NULL), WR_EINVAL);
    snprintf(what, sizeof what, "%s: fn < 0 -> WR_EDOM, NaN out", ln3[l]);
    CHECK_STATUS(what, laws[l](a, b, -1.0, &m, mu, &c, &f), WR_EDOM);
    CHECK(what, isnan(f.fx) && isnan(f.fy) && isnan(f.mz));
    snprintf(what, sizeof what, "%s: mu = NaN -> WR_EDOM", ln3[l]);
    CHECK_STATUS(what, laws[l](a, b, fn, &m, NAN, &c, &f), WR_EDOM);
    snprintf(what, sizeof what, "%s: a = -1 -> WR_EDOM", ln3[l]);
    CHECK_STATUS(what, laws[l](-1.0, b, fn, &m, mu, &c, &f), WR_EDOM);
    wr_material bad = m;
    bad.nu = 0.7;
    snprintf(what, sizeof what, "%s: nu = 0.7 -> WR_ERANGE", ln3[l]);
    CHECK_STATUS(what, laws[l](a, b, fn, &bad, mu, &c, &f), WR_ERANGE);
  }
  CHECK_STATUS("Polach: NULL params -> WR_EINVAL", wr_creep_polach(a, b, fn, &m, NULL, mu, &c, &f),
               WR_EINVAL);
  wr_polach_params p = wr_polach_params_2005_wet();
  p.kS = 0.5; /* > kA */
  CHECK_STATUS("Polach: kS > kA -> WR_EDOM", wr_creep_polach(a, b, fn, &m, &p, mu, &c, &f),
               WR_EDOM);
  p = wr_polach_params_2005_wet();
  p.A = 1.5;
  CHECK_STATUS("Polach: A > 1 -> WR_EDOM", wr_creep_polach(a, b, fn, &m, &p, mu, &c, &f), WR_EDOM);
  p = wr_polach_params_2005_wet();
  c.v = -1.0;
  CHECK_STATUS("Polach falling friction: V < 0 -> WR_EDOM",
               wr_creep_polach(a, b, fn, &m, &p, mu, &c, &f), WR_EDOM);
  p.falling = 0;
  CHECK_STATUS("Polach constant friction: V ignored", wr_creep_polach(a, b, fn, &m, &p, mu, &c, &f),
               WR_OK);
  return wr_test_done();
}
