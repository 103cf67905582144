/* test_rolling.c -- creepages of the rolling wheelset and free rolling.
 *  - small angles: the exact creepages reduce to the linearised forms of
 *    Wickens ([Wickens2003]) / [Iwnicki2003] eqs (9)-(11) with zero lateral and yaw velocity:
 *    xi = 1 - Omega r / V, eta = -yaw cos(delta), phi = -sin(delta) / r
 *    (differences of second order in the angles and in the lead x / r);
 *  - a brute-force check of the kinematics: the creepage from a finite
 *    difference of the wheel material point's position over a short time,
 *    written independently here (rotation matrices, no cross products);
 *  - free rolling: the moment of the creep forces about the axle vanishes;
 *    with one Hertz patch per wheel on the centred wheelset Omega = V / r and
 *    xi = 0; mirror symmetry (y, yaw) -> (-y, -yaw);
 *  - saturation: at the flange the longitudinal force is below mu N. */
#include <math.h>
#include <stdio.h>

#include "testutil.h"
#include "wheelrail/wheelrail.h"

/* rotation R_x(roll) R_z(yaw) applied to v */
static void rot(double yaw, double roll, const double v[3], double out[3]) {
  double x = cos(yaw) * v[0] - sin(yaw) * v[1], y = sin(yaw) * v[0] + cos(yaw) * v[1], z = v[2];
  out[0] = x;
  out[1] = cos(roll) * y - sin(roll) * z;
  out[2] = sin(roll) * y + cos(roll) * z;
}

int main(void) {
  wr_error err;
  wr_profile *w, *r;
  wr_profile_generate("S1002", NULL, &w, &err);
  wr_profile_generate("UIC60-MB", NULL, &r, &err);
  wr_geom_options go;
  wr_geom_options_default(&go);
  go.max_gap = 1e-3;
  wr_geom *g;
  wr_geom_alloc(w, w, r, r, NULL, NULL, &go, &g, &err);
  wr_material mat;
  wr_material_init(&mat, 2.1e11, 0.28);
  const double V = 2.0;

  /* 1. small angles: linearised creepages */
  {
    wr_geom_state st;
    double y = 0.1e-3, yaw = -0.2e-3;
    wr_geom_solve(g, y, yaw, &st);
    double worst_xi = 0, worst_eta = 0, worst_phi = 0;
    double Om = V / 0.460 * (1.0 + 3e-4);
    for (int k = 0; k < 2; ++k) {
      const wr_contact_point *c = &st.c[k][0];
      wr_creepage cr;
      wr_rolling_creepage(&st, k, 0, V, Om, &cr);
      double sg = k == WR_RIGHT ? 1.0 : -1.0;
      double xi_lin = 1.0 - Om * c->rolling_radius / V;
      double eta_lin = -(sg * yaw) * cos(c->angle);
      double phi_lin = -sin(c->angle) / c->rolling_radius;
      worst_xi = fmax(worst_xi, fabs(cr.xi - xi_lin));
      worst_eta = fmax(worst_eta, fabs(cr.eta - eta_lin));
      worst_phi = fmax(worst_phi, fabs(cr.phi - phi_lin) * c->rolling_radius);
    }
    /* second-order terms: yaw^2 ~ 4e-8, roll x angle ~ 1e-6, lead/r x angle */
    CHECK_NEAR("small angles: xi vs 1 - Omega r / V (Wickens)", worst_xi, 0.0, 1e-6);
    CHECK_NEAR("small angles: eta vs -yaw cos(delta) (Wickens)", worst_eta, 0.0, 1e-6);
    CHECK_NEAR("small angles: phi r vs -sin(delta) (Wickens)", worst_phi, 0.0, 1e-5);
  }

  /* 2. brute force: the wheel material point's velocity by finite differences
   * of its position on the moving, turning wheelset (track frame, right wheel) */
  {
    wr_geom_state st;
    double y = 3.3e-3, yaw = -8e-3;
    wr_geom_solve(g, y, yaw, &st);
    double Om = V / 0.458;
    const wr_contact_point *c = &st.c[WR_RIGHT][0];
    /* the point in the wheelset's body frame at t = 0 */
    double P[3] = {c->x_track, c->y_track - y, c->z_track - st.zc}, Pb[3];
    /* inverse rotation: R^T = R_z(-yaw) R_x(-roll) */
    {
      double ry = cos(-st.roll) * P[1] - sin(-st.roll) * P[2];
      double rz = sin(-st.roll) * P[1] + cos(-st.roll) * P[2];
      Pb[0] = cos(-yaw) * P[0] - sin(-yaw) * ry;
      Pb[1] = sin(-yaw) * P[0] + cos(-yaw) * ry;
      Pb[2] = rz;
    }
    double h = 1e-7, pos[2][3];
    for (int s = 0; s < 2; ++s) {
      double t = s ? h : -h;
      /* the wheelset turns about its body y axis by -Omega t (forward rolling) */
      double a = -Om * t;
      double q[3] = {cos(a) * Pb[0] + sin(a) * Pb[2], Pb[1], -sin(a) * Pb[0] + cos(a) * Pb[2]};
      double wq[3];
      rot(yaw, st.roll, q, wq);
      pos[s][0] = V * t + wq[0];
      pos[s][1] = y + wq[1];
      pos[s][2] = st.zc + wq[2];
    }
    double v[3];
    for (int i = 0; i < 3; ++i) {
      v[i] = (pos[1][i] - pos[0][i]) / (2 * h);
    }
    double eu[3] = {0.0, cos(c->angle), -sin(c->angle)};
    wr_creepage cr;
    wr_rolling_creepage(&st, WR_RIGHT, 0, V, Om, &cr);
    CHECK_NEAR("xi vs finite-difference material velocity (brute force)", cr.xi, v[0] / V, 1e-8);
    CHECK_NEAR("eta vs finite-difference material velocity (brute force)", cr.eta,
               (v[1] * eu[1] + v[2] * eu[2]) / V, 1e-8);
  }

  /* 3. free rolling with one Hertz patch per wheel, centred: Omega = V / r, xi = 0 */
  wr_load_options lo;
  wr_load_options_default(&lo);
  lo.model = WR_NORMAL_HERTZ;
  wr_load *L;
  wr_load_alloc(g, &mat, &lo, &L);
  wr_rolling_options ro;
  wr_rolling_options_default(&ro);
  wr_creep_opts_init(&ro.creep, WR_CREEP_LINEAR);
  {
    wr_load_solve(L, 0.0, 0.0);
    wr_rolling_result rr;
    CHECK_STATUS("free rolling, centred, hertz + linear", wr_rolling_solve(L, &mat, &ro, &rr),
                 WR_OK);
    /* closed form: per wheel the torque about the axle is r Fx + Mz sin(delta)
     * (the spin moment about the tilted normal has an axle component), with
     * the linear law Fx = -G a b C11 xi and Mz = -G (ab)^2 C33 phi (eta = 0):
     * zero torque at xi = Mz sin(delta) / (r G a b C11) */
    const wr_contact_point *c = &wr_load_state(L)->c[WR_RIGHT][0];
    const wr_patch *p = wr_load_patch(L, WR_RIGHT, 0);
    wr_kalker_coef kc;
    wr_kalker_coef_eval(p->a, p->b, mat.nu, &kc);
    double ab = p->a * p->b, phi = rr.c[WR_RIGHT][0].creep.phi;
    double Mz = -mat.G * ab * ab * kc.c33 * phi;
    double xi_want = Mz * sin(c->angle) / (c->rolling_radius * mat.G * ab * kc.c11);
    /* tolerance: the rigid contact's radii are known to ~1e-12 m (the gap
     * tolerance of the search), i.e. xi to Omega/V x 1e-12 ~ 2e-12 */
    CHECK_NEAR("centred, one patch per wheel: xi from the spin moment's axle torque (closed form)",
               rr.c[WR_RIGHT][0].creep.xi, xi_want, 1e-11);
    CHECK_NEAR("centred: Mz as the linear law", rr.c[WR_RIGHT][0].f.mz, Mz, 1e-9 * fabs(Mz));
  }
  /* 4. torque zero and mirror symmetry for several laws */
  const wr_creep_model models[] = {WR_CREEP_LINEAR, WR_CREEP_SHEN_HEDRICK_ELKINS, WR_CREEP_POLACH,
                                   WR_CREEP_FASTSIM};
  wr_load_free(L);
  lo.model = WR_NORMAL_MULTI_HERTZ;
  wr_load_alloc(g, &mat, &lo, &L);
  for (size_t mi = 0; mi < sizeof models / sizeof models[0]; ++mi) {
    wr_creep_opts_init(&ro.creep, models[mi]);
    double worst_T = 0, worst_mirror = 0, worst_sat = 0;
    for (int k = 0; k <= 20; k += 4) {
      double y = k * 0.5e-3, yaw = -k * 1.2e-3;
      wr_rolling_result a, b;
      wr_load_solve(L, y, yaw);
      wr_rolling_solve(L, &mat, &ro, &a);
      double W = 0;
      for (int s = 0; s < 2; ++s) {
        for (int j = 0; j < a.n[s]; ++j) {
          const wr_patch *p = wr_load_patch(L, s, j);
          if (p->fn > 0.0) {
            W += p->fn;
            double F = hypot(a.c[s][j].f.fx, a.c[s][j].f.fy);
            worst_sat = fmax(worst_sat, F / (ro.mu * p->fn));
          }
        }
      }
      worst_T = fmax(worst_T, fabs(a.torque) / (ro.mu * W * 0.46));
      wr_load_solve(L, -y, -yaw);
      wr_rolling_solve(L, &mat, &ro, &b);
      worst_mirror = fmax(worst_mirror, fabs(a.omega - b.omega) / a.omega);
      for (int s = 0; s < 2; ++s) {
        for (int j = 0; j < a.n[s] && j < b.n[1 - s]; ++j) {
          worst_mirror = fmax(worst_mirror, fabs(a.c[s][j].creep.xi - b.c[1 - s][j].creep.xi));
          worst_mirror = fmax(worst_mirror, fabs(a.c[s][j].creep.eta - b.c[1 - s][j].creep.eta));
          worst_mirror = fmax(worst_mirror, fabs(a.c[s][j].f.fx - b.c[1 - s][j].f.fx) * 1e-6);
          worst_mirror = fmax(worst_mirror, fabs(a.c[s][j].f.fy - b.c[1 - s][j].f.fy) * 1e-6);
        }
      }
    }
    char what[160];
    snprintf(what, sizeof what, "%s: free rolling, |torque| / (mu W r0)",
             wr_creep_model_name(models[mi]));
    CHECK_NEAR(what, worst_T, 0.0, 1e-9);
    snprintf(what, sizeof what, "%s: mirror symmetry of Omega, creepages, forces",
             wr_creep_model_name(models[mi]));
    CHECK_NEAR(what, worst_mirror, 0.0, 1e-7);
    if (models[mi] != WR_CREEP_LINEAR) {
      /* exact for SHE; Polach's spin term adds to the saturated creep force
       * ([Polach1999] eq. (12)), here by 1.7e-4; FASTSIM's bound mu p summed
       * over the 20 x 20 elements differs from mu N by the discretisation
       * of the pressure (~1e-3) */
      double allow = models[mi] == WR_CREEP_SHEN_HEDRICK_ELKINS ? 1e-12
                     : models[mi] == WR_CREEP_POLACH            ? 1e-3
                                                                : 5e-3;
      snprintf(what, sizeof what, "%s: |F| / (mu N) at every patch <= 1 + %.0e",
               wr_creep_model_name(models[mi]), allow);
      printf("     (max |F| / mu N = %.12f)\n", worst_sat);
      CHECK(what, worst_sat <= 1.0 + allow);
    }
  }
  {
    wr_geom_state st;
    wr_geom_solve(g, 0.0, 0.0, &st);
    wr_creepage cr;
    CHECK_STATUS("creepage: V <= 0 -> WR_EDOM",
                 wr_rolling_creepage(&st, WR_RIGHT, 0, 0.0, 1.0, &cr), WR_EDOM);
    CHECK_STATUS("creepage: bad contact index -> WR_EDOM",
                 wr_rolling_creepage(&st, WR_RIGHT, 9, 2.0, 1.0, &cr), WR_EDOM);
    wr_rolling_options bad = ro;
    bad.speed = -1;
    wr_rolling_result rr;
    CHECK_STATUS("solve: negative speed -> WR_EDOM", wr_rolling_solve(L, &mat, &bad, &rr), WR_EDOM);
  }
  wr_load_free(L);
  wr_geom_free(g);
  wr_profile_free(w);
  wr_profile_free(r);
  return wr_test_done();
}
