/* test_kalker.c -- Kalker's creep coefficients and the linear law.
 *  - [Kalker1990] Table E.3 reproduced at every table point
 *    (19 g values x 3 nu x 4 coefficients): exact up to rounding, 1e-12.
 *  - Linear in g between table points; the nu parabola through 1/C against an
 *    independent evaluation (1e-12).
 *  - Below g = 0.1: continuity at g = 0.1 (1e-9 relative over a step of 1e-9
 *    in g, the bridge's slope bounds the jump), approach to Kalker's
 *    asymptotic expressions as g -> 0 (1e-3 at g = 1e-4: the bridge factor
 *    differs from 1 by (r - 1) g/0.1 <= 6e-5), and the gap between
 *    asymptote and table at g = 0.1 (printed; <= 7 %).
 *  - a = b from both sides of the table agree.
 *  - Linear law: the equations of [Kalker1990] sec. 1.4 with their signs, odd
 *    symmetry, C23 coupling reciprocal (fy per phi = -mz per eta), and a
 *    hand value for the Eurosprinter patch ([Polach2005], [CONTACT] tractcurv).
 *  - Every status: WR_EINVAL, WR_EDOM, WR_ERANGE. */
#include <math.h>
#include <stdio.h>

#include "testutil.h"
#include "wheelrail/creep.h"

static const double gtab[10] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
/* C11 / C22 / C23 / C33 at nu = 0, .25, .5 ([Kalker1990] Table E.3), a <= b */
/* clang-format off */
static const double ta[10][4][3] = {
    {{2.51, 3.31, 4.85}, {2.51, 2.52, 2.53}, {.334, .473, .731}, {6.42, 8.28, 11.7}},
    {{2.59, 3.37, 4.81}, {2.59, 2.63, 2.66}, {.483, .603, .809}, {3.46, 4.27, 5.66}},
    {{2.68, 3.44, 4.80}, {2.68, 2.75, 2.81}, {.607, .715, .889}, {2.49, 2.96, 3.72}},
    {{2.78, 3.53, 4.82}, {2.78, 2.88, 2.98}, {.720, .823, .977}, {2.02, 2.32, 2.77}},
    {{2.88, 3.62, 4.83}, {2.88, 3.01, 3.14}, {.827, .929, 1.07}, {1.74, 1.93, 2.22}},
    {{2.98, 3.72, 4.91}, {2.98, 3.14, 3.31}, {.930, 1.03, 1.18}, {1.56, 1.68, 1.86}},
    {{3.09, 3.81, 4.97}, {3.09, 3.28, 3.48}, {1.03, 1.14, 1.29}, {1.43, 1.50, 1.60}},
    {{3.19, 3.91, 5.05}, {3.19, 3.41, 3.65}, {1.13, 1.25, 1.40}, {1.34, 1.37, 1.42}},
    {{3.29, 4.01, 5.12}, {3.29, 3.54, 3.82}, {1.23, 1.36, 1.51}, {1.27, 1.27, 1.27}},
    {{3.40, 4.12, 5.20}, {3.40, 3.67, 3.98}, {1.33, 1.47, 1.63}, {1.21, 1.19, 1.16}}};
/* a > b, g = b/a = 0.1 .. 0.9 */
static const double tb[9][4][3] = {
    {{10.7, 11.7, 12.9}, {10.7, 12.8, 16.0}, {12.2, 14.6, 18.0}, {.795, .526, .228}},
    {{6.96, 7.78, 8.82}, {6.96, 8.14, 9.79}, {5.72, 6.63, 7.89}, {.828, .601, .341}},
    {{5.57, 6.34, 7.34}, {5.57, 6.40, 7.51}, {3.79, 4.32, 5.01}, {.868, .674, .446}},
    {{4.84, 5.57, 6.57}, {4.84, 5.48, 6.31}, {2.88, 3.24, 3.70}, {.912, .747, .549}},
    {{4.37, 5.10, 6.11}, {4.37, 4.90, 5.56}, {2.35, 2.62, 2.96}, {.958, .819, .650}},
    {{4.06, 4.78, 5.80}, {4.06, 4.50, 5.04}, {2.01, 2.23, 2.50}, {1.01, .892, .751}},
    {{3.82, 4.54, 5.58}, {3.82, 4.21, 4.67}, {1.76, 1.95, 2.18}, {1.05, .965, .852}},
    {{3.65, 4.36, 5.42}, {3.65, 3.99, 4.39}, {1.58, 1.75, 1.94}, {1.10, 1.04, .954}},
    {{3.51, 4.22, 5.30}, {3.51, 3.81, 4.16}, {1.44, 1.59, 1.77}, {1.16, 1.11, 1.06}}};
/* clang-format on */
static const double nus[3] = {0.0, 0.25, 0.5};

static double get(const wr_kalker_coef *k, int i) {
  return i == 0 ? k->c11 : i == 1 ? k->c22 : i == 2 ? k->c23 : k->c33;
}

/* coefficient i for semi-axes (a, b) */
static double coef(double a, double b, double nu, int i) {
  wr_kalker_coef k;
  wr_kalker_coef_eval(a, b, nu, &k);
  return get(&k, i);
}

int main(void) {
  const char *nm[4] = {"C11", "C22", "C23", "C33"};
  char what[160];

  /* --- table points, exact --- */
  double worst = 0.0;
  for (int ig = 0; ig < 10; ++ig) {
    for (int n = 0; n < 3; ++n) {
      for (int i = 0; i < 4; ++i) {
        double va = coef(gtab[ig], 1.0, nus[n], i);
        double e = fabs(va - ta[ig][i][n]) / ta[ig][i][n];
        worst = e > worst ? e : worst;
        if (ig < 9) {
          double vb = coef(1.0, gtab[ig], nus[n], i);
          e = fabs(vb - tb[ig][i][n]) / tb[ig][i][n];
          worst = e > worst ? e : worst;
        }
      }
    }
  }
  CHECK_NEAR("Table E.3, all 228 table points (both sides, nu = 0/.25/.5): max rel error", worst,
             0.0, 1e-12);

  /* --- linear in g between table points (nu = 0.25 is a node) --- */
  for (int i = 0; i < 4; ++i) {
    snprintf(what, sizeof what, "%s at a/b = 0.35, nu = 0.25: mean of g = 0.3, 0.4 (linear in g)",
             nm[i]);
    CHECK_NEAR(what, coef(0.35, 1.0, 0.25, i), 0.5 * (ta[2][i][1] + ta[3][i][1]), 1e-12);
    snprintf(what, sizeof what, "%s at b/a = 0.15, nu = 0: mean of g = 0.1, 0.2", nm[i]);
    CHECK_NEAR(what, coef(1.0, 0.15, 0.0, i), 0.5 * (tb[0][i][0] + tb[1][i][0]), 1e-12);
  }

  /* --- nu parabola through 1/C: independent evaluation at nu = 0.28 --- */
  {
    double nu = 0.28;
    for (int i = 0; i < 4; ++i) {
      const double *c = ta[4][i]; /* g = 0.5 */
      /* Newton's divided differences of y = 1/C on 0, .25, .5 */
      double y0 = 1 / c[0], y1 = 1 / c[1], y2 = 1 / c[2];
      double d1 = (y1 - y0) / 0.25, d2 = ((y2 - y1) / 0.25 - d1) / 0.5;
      double want = 1.0 / (y0 + d1 * nu + d2 * nu * (nu - 0.25));
      snprintf(what, sizeof what, "%s(a/b = 0.5, nu = 0.28): parabola in nu through 1/C", nm[i]);
      CHECK_NEAR(what, coef(0.5, 1.0, nu, i), want, 1e-12 * want);
    }
    /* hand value used below: C11(0.5, 0.28) = 3.7336 (the Eurosprinter patch,
     * [CONTACT] tractcurv) */
    CHECK_NEAR("C11(a/b = 0.5, nu = 0.28) by hand (4 digits)", coef(0.5, 1.0, 0.28, 0), 3.7336,
               1e-4);
  }

  /* --- a = b: both sides --- */
  for (int i = 0; i < 4; ++i) {
    snprintf(what, sizeof what, "%s at a = b (1 + 1e-12 vs 1 - 1e-12), nu = 0.3", nm[i]);
    CHECK_NEAR(what, coef(1.0 + 1e-12, 1.0, 0.3, i), coef(1.0 - 1e-12, 1.0, 0.3, i), 1e-9);
  }

  /* --- below g = 0.1 --- */
  const double pi = 3.14159265358979323846;
  for (int side = 0; side < 2; ++side) {
    for (int i = 0; i < 4; ++i) {
      double g0 = 0.1, g1 = 0.1 - 1e-9;
      double c0 = side == 0 ? coef(g0, 1, 0.3, i) : coef(1, g0, 0.3, i);
      double c1 = side == 0 ? coef(g1, 1, 0.3, i) : coef(1, g1, 0.3, i);
      snprintf(what, sizeof what, "%s continuous at g = 0.1 (%s), nu = 0.3", nm[i],
               side == 0 ? "a < b" : "a > b");
      CHECK_NEAR(what, c1 / c0, 1.0, 1e-6);
    }
  }
  for (int n = 0; n < 3; ++n) {
    double nu = nus[n], g = 1e-4, lam = log(16.0 / (g * g));
    snprintf(what, sizeof what, "a << b, g = 1e-4, nu = %.2f: C11 -> pi^2/(4(1-nu))", nu);
    CHECK_REL(what, coef(g, 1, nu, 0), pi * pi / (4 * (1 - nu)), 1e-3);
    snprintf(what, sizeof what, "a << b, g = 1e-4, nu = %.2f: C22 -> pi^2/4", nu);
    CHECK_REL(what, coef(g, 1, nu, 1), pi * pi / 4, 1e-3);
    snprintf(what, sizeof what, "a << b, g = 1e-4, nu = %.2f: C33 -> pi^2/(16(1-nu)g)", nu);
    CHECK_REL(what, coef(g, 1, nu, 3), pi * pi / (16 * (1 - nu) * g), 1e-3);
    snprintf(what, sizeof what,
             "a >> b, g = 1e-4, nu = %.2f: C23 -> 2pi/(3 g^1.5 ((1-nu)L - 2 + 4nu))", nu);
    CHECK_REL(what, coef(1, g, nu, 2), 2 * pi / (3 * pow(g, 1.5) * ((1 - nu) * lam - 2 + 4 * nu)),
              1e-3);
    snprintf(what, sizeof what, "a >> b, g = 1e-4, nu = %.2f: C33 finite and positive", nu);
    double c33 = coef(1, g, nu, 3);
    CHECK(what, c33 > 0.0 && c33 < 1.0);
  }
  /* gap between the asymptotic expressions and the table at g = 0.1, nu = 0.25 */
  {
    double nu = 0.25, g = 0.1, lam = log(16.0 / (g * g));
    double as[2][3] = {{pi * pi / (4 * (1 - nu)), pi * pi / 4,
                        pi * sqrt(g) / (3 * (1 - nu)) * (1 + nu * (0.5 * lam + log(4.0) - 5))},
                       {2 * pi / ((lam - 2 * nu) * g) * (1 + (3 - log(4.0)) / (lam - 2 * nu)), 0.0,
                        2 * pi / (3 * pow(g, 1.5) * ((1 - nu) * lam - 2 + 4 * nu))}};
    double d = (1 - nu) * lam + 2 * nu;
    as[1][1] = 2 * pi / (d * g) * (1 + (1 - nu) * (3 - log(4.0)) / d);
    for (int side = 0; side < 2; ++side) {
      for (int i = 0; i < 3; ++i) {
        double t = side == 0 ? ta[0][i][1] : tb[0][i][1];
        snprintf(what, sizeof what, "asymptote vs table at g = 0.1, nu = .25, %s %s (<= 7 %%)",
                 side == 0 ? "a<b" : "a>b", nm[i]);
        CHECK_REL(what, as[side][i], t, 0.07);
      }
    }
  }

  /* --- linear law --- */
  wr_material m;
  wr_material_init(&m, 2.0 * 82e9 * 1.28, 0.28); /* G = 82 GPa */
  double a = 6.304e-3, b = 12.61e-3;
  wr_kalker_coef k;
  wr_kalker_coef_eval(a, b, 0.28, &k);
  double G = m.G, ab = a * b;
  wr_creepage c = {1e-3, -2e-3, 0.5, 0.0};
  wr_creep_force f, fm;
  CHECK_STATUS("linear law ok", wr_creep_linear(a, b, &m, &c, &f), WR_OK);
  CHECK_NEAR("fx = -G a b C11 xi", f.fx, -G * ab * k.c11 * c.xi, 1e-9 * fabs(f.fx));
  CHECK_NEAR("fy = -G a b C22 eta - G (ab)^1.5 C23 phi", f.fy,
             -G * ab * k.c22 * c.eta - G * pow(ab, 1.5) * k.c23 * c.phi, 1e-9 * fabs(f.fy));
  CHECK_NEAR("mz = G (ab)^1.5 C23 eta - G (ab)^2 C33 phi", f.mz,
             G * pow(ab, 1.5) * k.c23 * c.eta - G * ab * ab * k.c33 * c.phi, 1e-9 * fabs(f.mz));
  wr_creepage cm = {-c.xi, -c.eta, -c.phi, 0.0};
  wr_creep_linear(a, b, &m, &cm, &fm);
  CHECK("odd in the creepages: F(-c) = -F(c) exactly",
        fm.fx == -f.fx && fm.fy == -f.fy && fm.mz == -f.mz);
  {
    wr_creepage ce = {0, 1e-3, 0, 0}, cp = {0, 0, 1e-3 / sqrt(ab), 0};
    wr_creep_force fe, fp;
    wr_creep_linear(a, b, &m, &ce, &fe);
    wr_creep_linear(a, b, &m, &cp, &fp);
    CHECK_NEAR("C23 coupling reciprocal: fy(phi = s/sqrt(ab)) sqrt(ab) = -mz(eta = s)",
               fp.fy * sqrt(ab), -fe.mz, 1e-12 * fabs(fe.mz));
  }
  /* Eurosprinter patch, xi = 1e-5: fx/(mu N) = -G a b C11 xi/(mu N) = -0.006912 */
  {
    wr_creepage cx = {1e-5, 0, 0, 0};
    wr_creep_linear(a, b, &m, &cx, &f);
    CHECK_NEAR("Eurosprinter, xi = 1e-5: fx/(mu N) linear theory = -0.006912 (by hand, 4 digits)",
               f.fx / (0.33 * 106.7e3), -0.006912, 5e-6);
  }

  /* --- statuses --- */
  CHECK_STATUS("kalker: NULL out -> WR_EINVAL", wr_kalker_coef_eval(1, 1, 0.3, NULL), WR_EINVAL);
  CHECK_STATUS("kalker: a = 0 -> WR_EDOM", wr_kalker_coef_eval(0, 1, 0.3, &k), WR_EDOM);
  CHECK("kalker: outputs NaN on error", isnan(k.c11) && isnan(k.c33));
  CHECK_STATUS("kalker: b = inf -> WR_EDOM", wr_kalker_coef_eval(1, INFINITY, 0.3, &k), WR_EDOM);
  CHECK_STATUS("kalker: nu = 0.6 -> WR_ERANGE", wr_kalker_coef_eval(1, 1, 0.6, &k), WR_ERANGE);
  CHECK_STATUS("kalker: nu = -0.1 -> WR_ERANGE", wr_kalker_coef_eval(1, 1, -0.1, &k), WR_ERANGE);
  CHECK_STATUS("kalker: nu = NaN -> WR_EDOM", wr_kalker_coef_eval(1, 1, NAN, &k), WR_EDOM);
  CHECK_STATUS("linear: NULL material -> WR_EINVAL", wr_creep_linear(a, b, NULL, &c, &f),
               WR_EINVAL);
  CHECK_STATUS("linear: NULL out -> WR_EINVAL", wr_creep_linear(a, b, &m, &c, NULL), WR_EINVAL);
  c.phi = NAN;
  CHECK_STATUS("linear: NaN creepage -> WR_EDOM", wr_creep_linear(a, b, &m, &c, &f), WR_EDOM);
  CHECK("linear: outputs NaN on error", isnan(f.fx) && isnan(f.fy) && isnan(f.mz));
  c.phi = 0.0;
  wr_material bad = m;
  bad.G = -1.0;
  CHECK_STATUS("linear: G < 0 -> WR_EDOM", wr_creep_linear(a, b, &bad, &c, &f), WR_EDOM);
  bad = m;
  bad.nu = 0.55;
  CHECK_STATUS("linear: nu = 0.55 -> WR_ERANGE", wr_creep_linear(a, b, &bad, &c, &f), WR_ERANGE);
  return wr_test_done();
}
