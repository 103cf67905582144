/* test_hunting_linear.c -- the linear suspended wheelset (wheelrail/hunting.h).
 *
 * Against closed forms:
 *  - Kalker coefficients f11 = G a b c11, f22 = G a b c22 ([Iwnicki2003] eq. (14));
 *  - the critical speed from the Hurwitz condition of the quartic
 *    characteristic polynomial (no damping, no spin), derived below;
 *  - Klingel's kinematic frequency w = V sqrt(lambda / (r0 l0)) ([Iwnicki2003] eq. (3))
 *    and mode shape psi/y = w/V at low speed, where creep forces dominate.
 * Published case: models A, B, C of [MontenegroCalcada2023] sec. 4.3 (the table of sec. 4.3.2);
 * model A (no suspension) must be unstable at every speed.
 * Properties: the state matrix equals the linear contact provider plus the
 * suspension; the damping ratio of the least-damped mode changes sign at vc. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "testutil.h"
#include "wheelrail/hunting.h"

/* Hurwitz: det(M s^2 + C s + K) = a4 s^4 + a3 s^3 + a2 s^2 + a1 s + a0 with
 *   a4 = m Iz, a3 = al/V, a2 = ga + de/V^2, a1 = be/V, a0 = ky' kpsi + 4 f11 f22 l0 lambda/r0
 *   al = 2 m f11 l0^2 + 2 Iz f22, be = 2 f22 kpsi + 2 f11 l0^2 ky', ga = m kpsi + Iz ky',
 *   de = 4 f11 f22 l0^2, ky' = ky + kg.
 * Stability boundary a3 a2 a1 = a1^2 a4 + a3^2 a0 (all a_i > 0):
 *   V^2 = al be de / (be^2 a4 + al^2 a0 - al be ga). */
static double hurwitz_vc(const wr_hunting_model *m) {
  wr_hunting_coef c;
  wr_hunting_model_coef(m, &c);
  double ky = c.ky + c.kg, kp = c.kpsi, l0 = m->l0;
  double a4 = m->m * m->iz;
  double al = 2.0 * m->m * c.f11 * l0 * l0 + 2.0 * m->iz * c.f22;
  double be = 2.0 * c.f22 * kp + 2.0 * c.f11 * l0 * l0 * ky;
  double ga = m->m * kp + m->iz * ky;
  double de = 4.0 * c.f11 * c.f22 * l0 * l0;
  double a0 = ky * kp + 4.0 * c.f11 * c.f22 * l0 * m->lambda / m->r0;
  return sqrt(al * be * de / (be * be * a4 + al * al * a0 - al * be * ga));
}

static void test_coefficients(void) {
  wr_hunting_model m;
  CHECK_STATUS("builtin B", wr_hunting_model_builtin("B", &m), WR_OK);
  wr_hunting_coef c;
  CHECK_STATUS("coef B", wr_hunting_model_coef(&m, &c), WR_OK);
  double G = 2.1e11 / (2.0 * 1.28), ab = 5.667e-3 * 4.284e-3;
  CHECK_REL("G = E / 2(1+nu) [Pa]", c.G, G, 1e-14);
  CHECK_REL("f11 = G a b c11 ([Iwnicki2003] eq. (14)) [N]", c.f11, G * ab * 4.523, 1e-14);
  CHECK_REL("f22 = G a b c22 [N]", c.f22, G * ab * 4.121, 1e-14);
  CHECK_REL("f11 by hand: 9.0076e6 N", c.f11, 9.0076e6, 1e-4);
  CHECK_REL("kpsi = 2 k1x (l/2)^2 = 218.7 kN m/rad", c.kpsi, 2.0 * 135e3 * 0.81, 1e-14);
  CHECK_REL("ky = 2 k1y = 500 kN/m", c.ky, 500e3, 1e-14);
  CHECK_NEAR("gravity off: kg = 0", c.kg, 0.0, 0.0);
  CHECK_NEAR("spin off: f23 = 0", c.f23, 0.0, 0.0);
  m.gravity = 1;
  m.spin = 1;
  wr_hunting_model_coef(&m, &c);
  CHECK_REL("kg = W lambda / l0 ([Iwnicki2003] eq. (8)) [N/m]", c.kg, 98915.0 * 0.025 / 0.7175,
            1e-14);
  CHECK_REL("f23 = G (ab)^1.5 c23 [N m]", c.f23, G * pow(ab, 1.5) * 1.861, 1e-13);
  CHECK_REL("f33 = G (ab)^2 c33 [N m^2]", c.f33, G * ab * ab * 0.996, 1e-13);
}

static void test_critical_B(void) {
  wr_hunting_model m;
  wr_hunting_model_builtin("B", &m);
  double vc, f;
  CHECK_STATUS("critical B", wr_hunting_linear_critical(&m, 1.0, 150.0, 150, &vc, &f), WR_OK);
  double vh = hurwitz_vc(&m);
  printf("model B: linear critical speed %.6f m/s = %.4f km/h, %.4f Hz (Hurwitz %.6f m/s)\n", vc,
         vc * 3.6, f, vh);
  CHECK_REL("B: eigenvalue critical speed = Hurwitz closed form", vc, vh, 1e-8);
  CHECK_NEAR("B: critical speed 234.96 km/h (this model; stated to 0.01 km/h)", vc * 3.6, 234.956,
             0.01);
  CHECK_NEAR("B: growth rate at vc is 0", wr_hunting_linear_growth(&m, vc), 0.0, 1e-7);
  /* C differs from B only by the flange, which the linear model does not see. */
  wr_hunting_model mc;
  wr_hunting_model_builtin("C", &mc);
  double vcc;
  wr_hunting_linear_critical(&mc, 1.0, 150.0, 150, &vcc, NULL);
  CHECK_NEAR("C: same linear critical speed as B", vcc, vc, 1e-9);
  /* Damping ratio of the least-damped mode changes sign at vc. */
  double V[2] = {0.99 * vc, 1.01 * vc};
  wr_hunting_modes md[2];
  CHECK_STATUS("damping table", wr_hunting_damping_table(&m, V, 2, md), WR_OK);
  CHECK("zeta > 0 just below vc", md[0].zeta[0] > 0.0);
  CHECK("zeta < 0 just above vc", md[1].zeta[0] < 0.0);
  CHECK_NEAR("crossing mode is the hunting mode: psi/y ~ sqrt(lambda/(r0 l0))", md[0].psi_y[0],
             sqrt(0.025 / (0.4566 * 0.7175)), 2e-3);
  /* Gravitational stiffness kg = 3.45 kN/m against ky = 500 kN/m: a small effect. */
  m.gravity = 1;
  double vg;
  wr_hunting_linear_critical(&m, 1.0, 150.0, 150, &vg, NULL);
  CHECK_REL("B + gravity: Hurwitz closed form with ky + kg", vg, hurwitz_vc(&m), 1e-8);
  printf("model B with gravitational stiffness: %.4f km/h\n", vg * 3.6);
  CHECK("B + gravity: higher by less than 1 %", vg > vc && vg < 1.01 * vc);
  /* Spin terms: no closed form here; report and check it is a small change. */
  m.gravity = 0;
  m.spin = 1;
  double vs;
  CHECK_STATUS("B + spin", wr_hunting_linear_critical(&m, 1.0, 150.0, 150, &vs, NULL), WR_OK);
  printf("model B with spin terms f23, f33: %.4f km/h\n", vs * 3.6);
  CHECK("B + spin: within 10 % of B", fabs(vs / vc - 1.0) < 0.1);
}

static void test_model_A(void) {
  wr_hunting_model m;
  wr_hunting_model_builtin("A", &m);
  /* Unstable at every speed: the s^1 coefficient a1 = (2 f22 kpsi + 2 f11 l0^2 ky)/V
   * vanishes without suspension, so the quartic cannot be Hurwitz; numerically
   * the growth rate is > 0 over the whole scan (1 .. 600 km/h).  Below ~1 km/h
   * it falls (as V^2) towards the rounding level of the eigenvalues, ~1e-16
   * times the largest matrix entry 2 f22/(m V), so the scan starts at 1 km/h. */
  int all = 1;
  double gmin = INFINITY;
  for (int i = 1; i <= 600; ++i) {
    double V = i / 3.6;
    double g = wr_hunting_linear_growth(&m, V);
    all &= g > 0.0;
    gmin = fmin(gmin, g);
  }
  printf("model A: smallest growth rate on 1..600 km/h: %.3g 1/s\n", gmin);
  CHECK("A: unstable (growth > 0) at every speed 1 .. 600 km/h", all);
  CHECK("A: growth at 1 km/h far above eigenvalue rounding (1e-10 1/s)", gmin > 1e-8);
  double vc = 0.0;
  CHECK_STATUS("A: no critical speed (unstable at vmin)",
               wr_hunting_linear_critical(&m, 1.0 / 3.6, 600.0 / 3.6, 100, &vc, NULL), WR_ERANGE);
  CHECK("A: vc is NaN", isnan(vc));
  /* Klingel's kinematic frequency at low speed ([Iwnicki2003] eq. (3)). */
  wr_hunting_modes md;
  wr_hunting_linear_modes(&m, 5.0, &md);
  double kin = sqrt(0.025 / (0.4566 * 0.7175));
  CHECK_REL("A at 5 m/s: frequency = Klingel V sqrt(lambda/(r0 l0))", md.im[0], 5.0 * kin, 1e-4);
  CHECK_REL("A at 5 m/s: mode shape psi/y = w/V", md.psi_y[0], kin, 1e-4);
  CHECK_NEAR("A at 5 m/s: yaw leads y by 90 deg", fabs(md.phase[0]), 0.5 * 3.14159265358979, 1e-3);
  /* With the lateral gravitational stiffness (and no gravitational yaw stiffness,
   * as in eq. 16) the free wheelset becomes stable below a few km/h. */
  m.gravity = 1;
  CHECK_STATUS("A + gravity: critical speed exists",
               wr_hunting_linear_critical(&m, 0.1 / 3.6, 600.0 / 3.6, 600, &vc, NULL), WR_OK);
  printf("model A with gravitational stiffness: stable below %.3f km/h\n", vc * 3.6);
  CHECK_REL("A + gravity: Hurwitz closed form", vc, hurwitz_vc(&m), 1e-8);
}

/* The state matrix against the linear provider + suspension at a random state. */
static void test_matrix_vs_provider(void) {
  wr_hunting_model m;
  wr_hunting_model_builtin("B", &m);
  m.gravity = 1;
  m.spin = 1;
  m.c1x = 3e3;
  m.c1y = 5e3;
  double V = 40.0, A[16];
  CHECK_STATUS("matrix", wr_hunting_linear_matrix(&m, V, A), WR_OK);
  wr_hunting_coef c;
  wr_hunting_model_coef(&m, &c);
  const double x[4] = {1.3e-3, -0.7e-3, 0.021, -0.013};
  wr_hunting_kin k = {0.0, V, V / m.r0, x[0], x[1], x[2], x[3], 1};
  wr_hunting_forces f;
  CHECK_STATUS("linear provider", wr_hunting_contact_linear(&m, &k, &f, NULL), 0);
  double acc[2] = {(f.fy - c.ky * x[0] - c.cy * x[2]) / m.m,
                   (f.mz - c.kpsi * x[1] - c.cpsi * x[3]) / m.iz};
  for (int i = 0; i < 2; ++i) {
    double ax = 0.0;
    for (int j = 0; j < 4; ++j) {
      ax += A[(2 + i) * 4 + j] * x[j];
    }
    CHECK_REL(i == 0 ? "A x = provider ydd" : "A x = provider psidd", ax, acc[i], 1e-12);
  }
  CHECK_REL("per-wheel lateral forces add up to fy", f.wheel[0].fy_total + f.wheel[1].fy_total,
            f.fy, 1e-12);
  CHECK_NEAR("left/right longitudinal creep forces opposite", f.wheel[0].fx + f.wheel[1].fx, 0.0,
             1e-9);
  /* Mirror symmetry: (y, psi, yd, psid) -> -(...) reverses the forces. */
  wr_hunting_kin km = {0.0, V, V / m.r0, -x[0], -x[1], -x[2], -x[3], 0};
  wr_hunting_forces fm;
  wr_hunting_contact_linear(&m, &km, &fm, NULL);
  CHECK_REL("mirror: fy(-x) = -fy(x)", fm.fy, -f.fy, 1e-12);
  CHECK_REL("mirror: mz(-x) = -mz(x)", fm.mz, -f.mz, 1e-12);
}

static void test_errors(void) {
  wr_hunting_model m;
  CHECK_STATUS("unknown builtin", wr_hunting_model_builtin("D", &m), WR_EINVAL);
  CHECK_STATUS("NULL builtin name", wr_hunting_model_builtin(NULL, &m), WR_EINVAL);
  wr_hunting_model_builtin("B", &m);
  double A[16], vc;
  CHECK_STATUS("V = 0", wr_hunting_linear_matrix(&m, 0.0, A), WR_EDOM);
  CHECK("V = 0: matrix NaN", isnan(A[0]) && isnan(A[15]));
  CHECK_STATUS("V = NaN", wr_hunting_linear_matrix(&m, NAN, A), WR_EDOM);
  CHECK_STATUS("vmin >= vmax", wr_hunting_linear_critical(&m, 50.0, 40.0, 10, &vc, NULL), WR_EDOM);
  CHECK_STATUS("nscan < 2", wr_hunting_linear_critical(&m, 1.0, 40.0, 1, &vc, NULL), WR_EDOM);
  CHECK_STATUS("B stable up to 50 m/s: no crossing",
               wr_hunting_linear_critical(&m, 1.0, 50.0, 10, &vc, NULL), WR_ERANGE);
  wr_hunting_modes md;
  CHECK_STATUS("modes V < 0", wr_hunting_linear_modes(&m, -1.0, &md), WR_EDOM);
  CHECK("modes V < 0: NaN, n = 0", md.n == 0 && isnan(md.re[0]));
  CHECK("growth on error is NaN", isnan(wr_hunting_linear_growth(&m, -1.0)));
  wr_error err;
  m.m = -1.0;
  CHECK_STATUS("negative mass", wr_hunting_model_check(&m, &err), WR_EDOM);
  CHECK("message names the field", strstr(err.msg, "mass") != NULL);
  CHECK_STATUS("matrix of a bad model", wr_hunting_linear_matrix(&m, 10.0, A), WR_EDOM);
  wr_hunting_model_builtin("B", &m);
  m.nu = 0.5;
  CHECK_STATUS("nu = 0.5", wr_hunting_model_check(&m, &err), WR_EDOM);
  wr_hunting_model_builtin("B", &m);
  m.spin = 2;
  CHECK_STATUS("flag not 0/1", wr_hunting_model_check(&m, &err), WR_EDOM);
  CHECK_STATUS("NULL model", wr_hunting_model_check(NULL, &err), WR_EINVAL);
  wr_hunting_coef c;
  CHECK_STATUS("coef NULL out", wr_hunting_model_coef(&m, NULL), WR_EINVAL);
  CHECK_STATUS("coef of bad model", wr_hunting_model_coef(&m, &c), WR_EDOM);
  CHECK("coef of bad model: NaN", isnan(c.f11));
}

int main(void) {
  gsl_set_error_handler_off(); /* the application's choice (wheelrail/integrate.h) */
  test_coefficients();
  test_critical_B();
  test_model_A();
  test_matrix_vs_provider();
  test_errors();
  return wr_test_done();
}
