/* test_conicity.c -- equivalent conicity (EN 15302).
 *  - closed form: a linear delta_r = -2 tan(g) y gives tan(g) at every
 *    amplitude with both methods (the Klingel oscillator is then harmonic);
 *  - a cubic delta_r: the exact period of y'' = -(k y + c y^3) (Duffing,
 *    computed here independently by a fine RK4 integration) gives the
 *    wavelength method's value;
 *  - case E1 of EN 15302 (wheel A on rail A, gauge 1435.16 mm, shared files)
 *    within the standard's tolerance +-min(0.05, 0.5 tan g) with both methods
 *    ([EN15302] Annex E);
 *  - errors: table too short (WR_ERANGE), wrong sign (WR_ENOCONV), bad input. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "testutil.h"
#include "wheelrail/geometry.h"

/* period of y'' = -f(y), f(y) = k y + c y^3, from y = A at rest, by RK4 with a fine step */
static double duffing_wavelength(double k, double c, double A) {
  double y = A, v = 0.0, t = 0.0, h = 1e-4 / sqrt(k + c * A * A);
  double prev_v = 0.0;
  for (;;) {
    double k1y = v, k1v = -(k * y + c * y * y * y);
    double y2 = y + 0.5 * h * k1y, v2 = v + 0.5 * h * k1v;
    double k2y = v2, k2v = -(k * y2 + c * y2 * y2 * y2);
    double y3 = y + 0.5 * h * k2y, v3 = v + 0.5 * h * k2v;
    double k3y = v3, k3v = -(k * y3 + c * y3 * y3 * y3);
    double y4 = y + h * k3y, v4 = v + h * k3v;
    double k4y = v4, k4v = -(k * y4 + c * y4 * y4 * y4);
    double ny = y + h / 6 * (k1y + 2 * k2y + 2 * k3y + k4y);
    double nv = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (prev_v < 0.0 && nv >= 0.0) { /* the left turning point: half a period */
      double frac = -v / (nv - v);
      return 2.0 * (t + frac * h);
    }
    prev_v = nv;
    y = ny;
    v = nv;
    t += h;
  }
}

int main(void) {
  /* the application's duty (geometry.h): wr_conicity reports GSL's errors
   * through its status, GSL's default handler would abort instead */
  gsl_set_error_handler_off();
  enum { N = 4001 };
  static double y[N], dr[N];
  for (int i = 0; i < N; ++i) {
    y[i] = (-10.0 + 20.0 * i / (N - 1)) * 1e-3;
  }
  double amp[6] = {1e-3, 2e-3, 3e-3, 4e-3, 5e-3, 6e-3}, tg[6];
  /* linear: a cone of tan g = 0.15 */
  for (int i = 0; i < N; ++i) {
    dr[i] = -2.0 * 0.15 * y[i];
  }
  for (int m = 0; m < 2; ++m) {
    CHECK_STATUS("linear delta_r", wr_conicity((wr_conicity_method)m, y, dr, N, amp, 6, tg), WR_OK);
    double worst = 0.0;
    for (int k = 0; k < 6; ++k) {
      worst = fmax(worst, fabs(tg[k] - 0.15));
    }
    CHECK_NEAR(m == 0 ? "cone: wavelength method = tan g (exact, quadrature 1e-10)"
                      : "cone: regression method = tan g (exact)",
               worst, 0.0, 1e-8);
  }
  /* cubic: f = -dr = 2 (0.1 y + 800 y^3); oscillator y'' = -f with r0 e0 = 1/2 */
  for (int i = 0; i < N; ++i) {
    dr[i] = -2.0 * (0.1 * y[i] + 800.0 * y[i] * y[i] * y[i]);
  }
  CHECK_STATUS("cubic delta_r", wr_conicity(WR_CONICITY_WAVELENGTH, y, dr, N, amp, 6, tg), WR_OK);
  double worst = 0.0;
  for (int k = 0; k < 6; ++k) {
    double lambda = duffing_wavelength(0.2, 1600.0, amp[k]);
    const double pi = 3.14159265358979323846;
    double want = 4.0 * pi * pi * 0.5 / (lambda * lambda);
    worst = fmax(worst, fabs(tg[k] - want) / want);
  }
  /* the table is piecewise linear at 5 um: the cubic's interpolation error
   * is ~ (5e-6)^2 / 8 * f'' / f ~ 1e-7 relative */
  CHECK_NEAR("cubic: wavelength method vs independent RK4 period (relative)", worst, 0.0, 1e-5);

  /* EN 15302 case E1 */
  char wf[1024] = "", rf[1024] = "";
  const char *p1 = wr_test_shared_profile("EN15302_WheelA.txt");
  if (p1) {
    snprintf(wf, sizeof wf, "%s", p1); /* the helper returns a static buffer */
  }
  const char *p2 = wr_test_shared_profile("EN15302_RailA.txt");
  if (p2) {
    snprintf(rf, sizeof rf, "%s", p2);
  }
  if (p1 && p2) {
    wr_error err;
    wr_profile *w = NULL, *r = NULL;
    wr_profile_read(wf, WR_PROFILE_WHEEL, NULL, &w, &err);
    wr_profile_read(rf, WR_PROFILE_RAIL, NULL, &r, &err);
    wr_track_params tr;
    wr_track_params_default(&tr);
    tr.gauge = 1.43516;
    wr_geom *g = NULL;
    CHECK_STATUS("E1 wheelset", wr_geom_alloc(w, w, r, r, NULL, &tr, NULL, &g, &err), WR_OK);
    if (g) {
      enum { M = 2401 };
      static double yy[M], d[M];
      for (int i = 0; i < M; ++i) {
        yy[i] = (-12.0 + 24.0 * i / (M - 1)) * 1e-3;
        wr_geom_state st;
        wr_geom_solve(g, yy[i], 0.0, &st);
        d[i] = st.delta_r;
      }
      const double ref[6] = {0.125, 0.155, 0.188, 0.216, 0.254, 0.303};
      for (int m = 0; m < 2; ++m) {
        CHECK_STATUS("E1 conicity", wr_conicity((wr_conicity_method)m, yy, d, M, amp, 6, tg),
                     WR_OK);
        for (int k = 0; k < 6; ++k) {
          char what[160];
          snprintf(what, sizeof what, "E1 %s, amplitude %d mm, tolerance min(0.05, 0.5 tan g)",
                   m == 0 ? "wavelength" : "regression", k + 1);
          CHECK_NEAR(what, tg[k], ref[k], fmin(0.05, 0.5 * ref[k]));
        }
      }
      wr_geom_free(g);
    }
    wr_profile_free(w);
    wr_profile_free(r);
  }

  /* errors */
  for (int i = 0; i < N; ++i) {
    dr[i] = -2.0 * 0.15 * y[i];
  }
  double big = 0.02;
  CHECK_STATUS("amplitude beyond the table -> WR_ERANGE",
               wr_conicity(WR_CONICITY_WAVELENGTH, y, dr, N, &big, 1, tg), WR_ERANGE);
  CHECK("and NaN output", isnan(tg[0]));
  CHECK_STATUS("regression beyond the table -> WR_ERANGE",
               wr_conicity(WR_CONICITY_REGRESSION, y, dr, N, &big, 1, tg), WR_ERANGE);
  for (int i = 0; i < N; ++i) {
    dr[i] = 2.0 * 0.15 * y[i]; /* anti-restoring */
  }
  CHECK_STATUS("delta_r of the wrong sign -> WR_ENOCONV",
               wr_conicity(WR_CONICITY_WAVELENGTH, y, dr, N, amp, 1, tg), WR_ENOCONV);
  double yb[3] = {0.0, -1.0, 1.0}, db[3] = {0, 0, 0};
  CHECK_STATUS("y not increasing -> WR_EDOM",
               wr_conicity(WR_CONICITY_WAVELENGTH, yb, db, 3, amp, 1, tg), WR_EDOM);
  double z = 0.0;
  CHECK_STATUS("zero amplitude -> WR_EDOM",
               wr_conicity(WR_CONICITY_WAVELENGTH, y, dr, N, &z, 1, tg), WR_EDOM);
  CHECK_STATUS("NULL table -> WR_EINVAL",
               wr_conicity(WR_CONICITY_WAVELENGTH, NULL, dr, N, amp, 1, tg), WR_EINVAL);
  CHECK_STATUS("NULL output -> WR_EINVAL",
               wr_conicity(WR_CONICITY_REGRESSION, y, dr, N, amp, 1, NULL), WR_EINVAL);
  return wr_test_done();
}
