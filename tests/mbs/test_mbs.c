/* test_mbs.c -- the multibody layer (wheelrail/mbs.h).
 *
 *  - a single-DOF spring-mass-damper against its closed form x(t) =
 *    e^(-zeta w t) (cos wd t + zeta w / wd sin wd t) (any vibrations text,
 *    e.g. Meirovitch, Fundamentals of Vibrations, 2001, sec. 2.4): the
 *    right-hand side exactly, and the response integrated with rk8pd at
 *    rtol 1e-10 to 1e-7; its eigenvalues (linearisation + eigen solver) give
 *    the damped frequency and the decay rate to 1e-6;
 *  - energy conservation of an undamped two-body system with 6-DOF bodies,
 *    springs at points off the centres of mass (one between two different
 *    points of the bodies), a bump stop, and a non-diagonal inertia
 *    tensor: kinetic + potential energy constant to 1e-8 over many periods;
 *  - a body's free 6-DOF motion under a constant force and moment: x0 + v0 t
 *    + a t^2 / 2 with a = F / m, alpha = I^-1 M (solved here by Cramer's rule);
 *  - a bump stop: zero force in the clearance, continuous at it, k (d - gap)
 *    beyond, its potential 1/2 k (d - gap)^2;
 *  - a damper with series stiffness driven by d = D sin(w t): the steady
 *    force against the closed-form dynamic stiffness ks i w c / (ks + i w c)
 *    to 1e-6 of its amplitude;
 *  - a spinning rotor's gyroscopic whirl frequencies against the closed
 *    form to 1e-7 and its energy conserved to 1e-9;
 *  - a preloaded spring carrying a static weight;
 *  - the state layout (indices), the error paths. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <string.h>

#include "testutil.h"
#include "wheelrail/analysis.h"
#include "wheelrail/integrate.h"
#include "wheelrail/mbs.h"

/* An element link at one point p on both bodies. */
#define LINK(a, b, p) (&(wr_mbs_link){(a), {(p)[0], (p)[1], (p)[2]}, (b), {(p)[0], (p)[1], (p)[2]}})

static int mbs_fn(double t, const double *x, double *dxdt, void *ud) {
  (void)t;
  return wr_mbs_rhs(ud, x, NULL, dxdt) == WR_OK ? 0 : -1;
}

static wr_mbs_body point_body(double m, unsigned dofs) {
  wr_mbs_body b;
  memset(&b, 0, sizeof b);
  b.m = m;
  b.I[0] = b.I[4] = b.I[8] = 1.0;
  b.dofs = dofs;
  return b;
}

static void test_sdof(void) {
  const double m = 2.0, k = 800.0, c = 4.0;
  const double w = sqrt(k / m), zeta = c / (2.0 * sqrt(k * m)), wd = w * sqrt(1.0 - zeta * zeta);
  wr_mbs *mb;
  CHECK_STATUS("alloc", wr_mbs_alloc(&mb), WR_OK);
  wr_mbs_body b = point_body(m, WR_MBS_Y);
  int id = -1;
  CHECK_STATUS("body", wr_mbs_add_body(mb, &b, &id), WR_OK);
  const double p[3] = {0, 0, 0}, kk[6] = {0, k, 0, 0, 0, 0}, cc[6] = {0, c, 0, 0, 0, 0};
  CHECK_STATUS("spring-damper",
               wr_mbs_add_spring_damper(mb, LINK(WR_MBS_GROUND, id, p), kk, cc, NULL), WR_OK);
  CHECK_STATUS("finalize", wr_mbs_finalize(mb), WR_OK);
  CHECK("dim 2", wr_mbs_dim(mb) == 2 && wr_mbs_nq(mb) == 1 && wr_mbs_nz(mb) == 0);
  CHECK("y is q[0]", wr_mbs_qindex(mb, id, 1) == 0 && wr_mbs_qindex(mb, id, 0) == -1);
  double x[2] = {0.01, -0.3}, f[2];
  wr_mbs_rhs(mb, x, NULL, f);
  CHECK_NEAR("rate = v", f[0], -0.3, 0.0);
  CHECK_NEAR("a = -(k y + c v) / m", f[1], (-k * 0.01 + c * 0.3) / m, 1e-14);
  double ext[6] = {0, 5.0, 0, 0, 0, 0};
  wr_mbs_rhs(mb, x, ext, f);
  CHECK_NEAR("external force", f[1], (5.0 - k * 0.01 + c * 0.3) / m, 1e-14);
  /* response */
  wr_ode *o;
  CHECK_STATUS("ode", wr_ode_alloc(2, mbs_fn, mb, &o), WR_OK);
  const double atol[2] = {1e-12, 1e-12};
  wr_ode_set_stepper(o, WR_ODE_RK8PD);
  wr_ode_set_tolerances(o, 1e-10, atol);
  double x0[2] = {1.0, 0.0};
  wr_ode_init(o, 0.0, x0);
  double err = 0.0;
  for (int i = 1; i <= 40; ++i) {
    double t = 0.05 * i, xt[2];
    wr_ode_advance(o, t, xt);
    double ex = exp(-zeta * w * t) * (cos(wd * t) + zeta * w / wd * sin(wd * t));
    err = fmax(err, fabs(xt[0] - ex));
  }
  CHECK_NEAR("x(t) against the closed form, 2 s", err, 0.0, 1e-7);
  wr_ode_free(o);
  /* eigenvalues of the linearisation */
  double J[4], work[6];
  const double xz[2] = {0, 0};
  CHECK_STATUS("linearise", wr_linearise(mbs_fn, mb, 0.0, xz, 2, NULL, J, work), 0);
  wr_eigen *e;
  wr_eigen_alloc(2, &e);
  double re[2], im[2];
  CHECK_STATUS("eigen", wr_eigen_solve(e, J, re, im, NULL, NULL), WR_OK);
  wr_mode md[2];
  size_t nm;
  wr_modes_sort(2, re, im, md, &nm);
  CHECK("one mode", nm == 1);
  CHECK_REL("damped frequency wd", md[0].im, wd, 1e-6);
  CHECK_REL("decay rate zeta w", -md[0].re, zeta * w, 1e-6);
  CHECK_REL("damping ratio", md[0].zeta, zeta, 1e-6);
  wr_eigen_free(e);
  wr_mbs_free(mb);
}

/* Two 6-DOF bodies, springs at offset points, coupled inertia. */
static void test_energy(void) {
  wr_mbs *mb;
  wr_mbs_alloc(&mb);
  wr_mbs_body b1 = point_body(3.0, WR_MBS_ALL), b2 = point_body(1.5, WR_MBS_ALL);
  const double I1[9] = {2.0, 0.3, -0.1, 0.3, 1.5, 0.2, -0.1, 0.2, 1.0};
  memcpy(b1.I, I1, sizeof I1);
  b2.pos[0] = 1.0;
  b2.pos[2] = -0.2;
  int i1, i2;
  wr_mbs_add_body(mb, &b1, &i1);
  wr_mbs_add_body(mb, &b2, &i2);
  const double k[6] = {1e3, 2e3, 1.5e3, 50, 80, 60}, c0[6] = {0};
  const double pa[3] = {0.3, -0.4, 0.1}, pb[3] = {0.6, 0.25, -0.1}, pc[3] = {1.2, 0.1, 0.3};
  CHECK_STATUS("spring ground-1",
               wr_mbs_add_spring_damper(mb, LINK(WR_MBS_GROUND, i1, pa), k, c0, NULL), WR_OK);
  /* between two different points of the bodies */
  const wr_mbs_link l12 = {i1, {0.6, 0.25, -0.1}, i2, {0.9, -0.3, 0.2}};
  CHECK_STATUS("spring 1-2", wr_mbs_add_spring_damper(mb, &l12, k, c0, NULL), WR_OK);
  wr_mbs_add_spring_damper(mb, LINK(WR_MBS_GROUND, i2, pc), k, c0, NULL);
  const double n[3] = {0.0, 1.0, 1.0};
  wr_mbs_add_bump_stop(mb, LINK(i1, i2, pb), n, 0.01, 4e3, NULL);
  CHECK_STATUS("finalize", wr_mbs_finalize(mb), WR_OK);
  size_t dim = wr_mbs_dim(mb);
  CHECK("dim 24", dim == 24);
  double x[24] = {0};
  x[0] = 0.01;
  x[1] = -0.02;
  x[5] = 0.03;
  x[9] = 0.02;
  x[10] = 0.05;
  x[12 + 3] = 0.2;
  x[12 + 8] = -0.1;
  double ek0, ep0;
  wr_mbs_energy(mb, x, &ek0, &ep0);
  CHECK("energy positive", ek0 > 0.0 && ep0 > 0.0);
  wr_ode *o;
  wr_ode_alloc(dim, mbs_fn, mb, &o);
  double atol[24];
  for (int i = 0; i < 24; ++i) {
    atol[i] = 1e-13;
  }
  wr_ode_set_stepper(o, WR_ODE_RK8PD);
  wr_ode_set_tolerances(o, 1e-12, atol);
  wr_ode_init(o, 0.0, x);
  double drift = 0.0;
  for (int i = 1; i <= 20; ++i) {
    wr_ode_advance(o, 0.25 * i, x);
    double ek, ep;
    wr_mbs_energy(mb, x, &ek, &ep);
    drift = fmax(drift, fabs(ek + ep - ek0 - ep0) / (ek0 + ep0));
  }
  CHECK_NEAR("energy conserved (relative), 5 s", drift, 0.0, 1e-8);
  wr_ode_free(o);
  wr_mbs_free(mb);
}

typedef struct {
  wr_mbs *m;
  const double *e;
} ext_ctx;

static int ext_fn(double t, const double *x, double *dxdt, void *ud) {
  const ext_ctx *c = ud;
  (void)t;
  return wr_mbs_rhs(c->m, x, c->e, dxdt) == WR_OK ? 0 : -1;
}

static double det3(const double *A) {
  return A[0] * (A[4] * A[8] - A[5] * A[7]) - A[1] * (A[3] * A[8] - A[5] * A[6]) +
         A[2] * (A[3] * A[7] - A[4] * A[6]);
}

static void test_free_body(void) {
  wr_mbs *mb;
  wr_mbs_alloc(&mb);
  wr_mbs_body b = point_body(4.0, WR_MBS_ALL);
  const double I[9] = {3.0, -0.4, 0.2, -0.4, 2.0, 0.1, 0.2, 0.1, 1.0};
  memcpy(b.I, I, sizeof I);
  wr_mbs_add_body(mb, &b, NULL);
  wr_mbs_finalize(mb);
  const double ext[6] = {2.0, -1.0, 0.5, 0.3, -0.2, 0.7};
  double x0[12] = {0.1, 0.2, 0.3, 0.01, 0.02, 0.03, 1.0, -1.0, 0.5, 0.1, 0.2, -0.3};
  double f[12];
  wr_mbs_rhs(mb, x0, ext, f);
  /* alpha = I^-1 M by Cramer's rule */
  double D = det3(I), al[3];
  for (int j = 0; j < 3; ++j) {
    double A[9];
    memcpy(A, I, sizeof A);
    for (int i = 0; i < 3; ++i) {
      A[i * 3 + j] = ext[3 + i];
    }
    al[j] = det3(A) / D;
  }
  for (int i = 0; i < 3; ++i) {
    CHECK_NEAR("a = F / m", f[6 + i], ext[i] / 4.0, 1e-15);
    CHECK_NEAR("alpha = I^-1 M", f[9 + i], al[i], 1e-14);
  }
  /* constant acceleration: x0 + v0 t + a t^2 / 2, integrated by fixed RK4 (exact) */
  wr_ode *o = NULL;
  CHECK_STATUS("ode needs f", wr_ode_alloc(12, NULL, NULL, &o), WR_EINVAL);
  ext_ctx ctx = {mb, ext};
  wr_ode_alloc(12, ext_fn, &ctx, &o);
  wr_ode_set_stepper(o, WR_ODE_RK4_FIXED);
  wr_ode_set_step(o, 0.1);
  wr_ode_init(o, 0.0, x0);
  double x[12], t = 1.5;
  CHECK_STATUS("advance", wr_ode_advance(o, t, x), WR_OK);
  double err = 0.0;
  for (int i = 0; i < 6; ++i) {
    double a = f[6 + i];
    err = fmax(err, fabs(x[i] - (x0[i] + x0[6 + i] * t + 0.5 * a * t * t)));
    err = fmax(err, fabs(x[6 + i] - (x0[6 + i] + a * t)));
  }
  CHECK_NEAR("free 6-DOF motion: x0 + v0 t + a t^2 / 2", err, 0.0, 1e-13);
  wr_ode_free(o);
  wr_mbs_free(mb);
}

/* The force on b of element 0 at elongation d along its axis. */
static double axial_force(wr_mbs *mb, double d) {
  double x[2] = {d, 0.0}, f[3];
  wr_mbs_element_force(mb, 0, x, f, NULL);
  return f[0];
}

static void test_bump_stop(void) {
  wr_mbs *mb;
  wr_mbs_alloc(&mb);
  wr_mbs_body b = point_body(1.0, WR_MBS_X);
  wr_mbs_add_body(mb, &b, NULL);
  const double p[3] = {0, 0, 0}, n[3] = {2.0, 0, 0};
  const double gap = 0.02, k = 5e5;
  CHECK_STATUS("bump stop", wr_mbs_add_bump_stop(mb, LINK(WR_MBS_GROUND, 0, p), n, gap, k, NULL),
               WR_OK);
  CHECK_STATUS("bad gap", wr_mbs_add_bump_stop(mb, LINK(WR_MBS_GROUND, 0, p), n, -1.0, k, NULL),
               WR_EDOM);
  CHECK_STATUS(
      "zero direction",
      wr_mbs_add_bump_stop(mb, LINK(WR_MBS_GROUND, 0, p), (double[3]){0, 0, 0}, gap, k, NULL),
      WR_EDOM);
  wr_mbs_finalize(mb);
  CHECK_NEAR("no force inside the clearance", axial_force(mb, 0.5 * gap), 0.0, 0.0);
  CHECK_NEAR("no force inside the clearance (-)", axial_force(mb, -0.9 * gap), 0.0, 0.0);
  const double eps = 1e-9;
  CHECK_NEAR("continuous at +gap", axial_force(mb, gap + eps) - axial_force(mb, gap - eps), 0.0,
             2.0 * k * eps);
  CHECK_NEAR("continuous at -gap", axial_force(mb, -gap + eps) - axial_force(mb, -gap - eps), 0.0,
             2.0 * k * eps);
  CHECK_NEAR("k (d - gap) beyond", axial_force(mb, gap + 0.01), -k * 0.01, 1e-6);
  CHECK_NEAR("k (d + gap) below", axial_force(mb, -gap - 0.03), k * 0.03, 1e-6);
  double ep, x[2] = {gap + 0.01, 0.0};
  wr_mbs_energy(mb, x, NULL, &ep);
  CHECK_REL("potential 1/2 k (d - gap)^2", ep, 0.5 * k * 0.01 * 0.01, 1e-12);
  x[0] = -gap - 0.03;
  wr_mbs_energy(mb, x, NULL, &ep);
  CHECK_REL("potential below", ep, 0.5 * k * 0.03 * 0.03, 1e-12);
  wr_mbs_free(mb);
}

/* Series damper driven by d = D sin(w t): the internal state integrated. */
typedef struct {
  wr_mbs *mb;
  double D, w;
} drive;

static void drive_state(const drive *dr, double t, double s, double x[3]) {
  x[0] = dr->D * sin(dr->w * t);
  x[1] = dr->D * dr->w * cos(dr->w * t);
  x[2] = s;
}

static int drive_fn(double t, const double *s, double *ds, void *ud) {
  const drive *dr = ud;
  double x[3], f[3];
  drive_state(dr, t, s[0], x);
  wr_mbs_rhs(dr->mb, x, NULL, f);
  ds[0] = f[2];
  return 0;
}

static void test_series(void) {
  const double ks = 2e6, c = 4e4, D = 1e-3;
  wr_mbs *mb;
  wr_mbs_alloc(&mb);
  wr_mbs_body b = point_body(10.0, WR_MBS_X);
  wr_mbs_add_body(mb, &b, NULL);
  const double p[3] = {0, 0, 0}, n[3] = {1, 0, 0};
  int id;
  CHECK_STATUS("series damper",
               wr_mbs_add_series_damper(mb, LINK(WR_MBS_GROUND, 0, p), n, ks, c, &id), WR_OK);
  CHECK_STATUS("bad ks", wr_mbs_add_series_damper(mb, LINK(WR_MBS_GROUND, 0, p), n, 0.0, c, NULL),
               WR_EDOM);
  wr_mbs_finalize(mb);
  CHECK("one internal state at index 2", wr_mbs_nz(mb) == 1 && wr_mbs_zindex(mb, id) == 2);
  const double freqs[3] = {5.0, 50.0, 500.0};
  for (int k = 0; k < 3; ++k) {
    drive dr = {mb, D, 2.0 * 3.14159265358979323846 * freqs[k]};
    wr_ode *o;
    wr_ode_alloc(1, drive_fn, &dr, &o);
    const double atol[1] = {1e-14};
    wr_ode_set_stepper(o, WR_ODE_RK8PD);
    wr_ode_set_tolerances(o, 1e-11, atol);
    double s = 0.0, tau = c / ks, T = 2.0 * 3.14159265358979323846 / dr.w;
    wr_ode_init(o, 0.0, &s);
    double t = 40.0 * tau + 5.0 * T;
    wr_ode_advance(o, t, &s);
    /* K* = ks i w c / (ks + i w c); force of the element on b: -Re(K* D e^(i w t)) */
    double wc = dr.w * c, den = ks * ks + wc * wc;
    double kre = ks * wc * wc / den, kim = ks * ks * wc / den;
    double err = 0.0;
    for (int j = 0; j < 16; ++j) {
      double tj = t + T * j / 16.0, x[3], f[3];
      wr_ode_advance(o, tj, &s);
      drive_state(&dr, tj, s, x);
      wr_mbs_element_force(mb, id, x, f, NULL);
      double want = -(kre * D * sin(dr.w * tj) + kim * D * cos(dr.w * tj));
      err = fmax(err, fabs(f[0] - want));
    }
    CHECK_NEAR("series damper: steady force = -Re(K* D e^(iwt))", err / (hypot(kre, kim) * D), 0.0,
               1e-6);
    wr_ode_free(o);
  }
  wr_mbs_free(mb);
}

/* A rotor on roll and yaw springs k, spinning at W about y: whirl frequencies
 * (sqrt((Iy W)^2 + 4 Ix k) +- Iy W) / (2 Ix) from Ix w^2 +- Iy W w - k = 0
 * (e.g. Genta, Dynamics of Rotating Systems, 2005, sec. 3.4); kinetic +
 * potential energy constant (gyroscopic moments do no work). */
static void test_spin(void) {
  const double Ix = 80.0, Iy = 120.0, k = 4e5, W = -60.0;
  wr_mbs *mb;
  wr_mbs_alloc(&mb);
  wr_mbs_body b = point_body(1500.0, WR_MBS_RX | WR_MBS_RZ);
  b.I[0] = b.I[8] = Ix;
  b.I[4] = Iy;
  int id;
  wr_mbs_add_body(mb, &b, &id);
  const double p[3] = {0, 0, 0}, kk[6] = {0, 0, 0, k, 0, k}, c0[6] = {0};
  wr_mbs_add_spring_damper(mb, LINK(WR_MBS_GROUND, id, p), kk, c0, NULL);
  wr_mbs_finalize(mb);
  CHECK_STATUS("spin", wr_mbs_set_spin(mb, id, W), WR_OK);
  CHECK_STATUS("spin: bad body", wr_mbs_set_spin(mb, 4, W), WR_EINVAL);
  CHECK_STATUS("spin: NaN", wr_mbs_set_spin(mb, id, NAN), WR_EDOM);
  double x[4] = {0.0, 0.0, 0.01, 0.0}, f[4];
  wr_mbs_rhs(mb, x, NULL, f);
  CHECK_NEAR("yaw moment -Iy W wx / Iz", f[3], -Iy * W * 0.01 / Ix, 1e-15);
  double J[16], w[12];
  const double xz[4] = {0};
  wr_linearise(mbs_fn, mb, 0.0, xz, 4, NULL, J, w);
  wr_eigen *e;
  wr_eigen_alloc(4, &e);
  double re[4], im[4];
  wr_eigen_solve(e, J, re, im, NULL, NULL);
  double lo = INFINITY, hi = 0.0;
  for (int i = 0; i < 4; ++i) {
    if (im[i] > 0.0) {
      lo = fmin(lo, im[i]);
      hi = fmax(hi, im[i]);
    }
  }
  double D = sqrt(Iy * W * Iy * W + 4.0 * Ix * k);
  CHECK_REL("backward whirl (D - |Iy W|) / (2 Ix)", lo, (D - fabs(Iy * W)) / (2.0 * Ix), 1e-7);
  CHECK_REL("forward whirl (D + |Iy W|) / (2 Ix)", hi, (D + fabs(Iy * W)) / (2.0 * Ix), 1e-7);
  wr_eigen_free(e);
  wr_ode *o;
  wr_ode_alloc(4, mbs_fn, mb, &o);
  const double atol[4] = {1e-13, 1e-13, 1e-13, 1e-13};
  wr_ode_set_stepper(o, WR_ODE_RK8PD);
  wr_ode_set_tolerances(o, 1e-12, atol);
  double x0[4] = {0.01, -0.02, 0.3, 0.1}, ek0, ep0, ek, ep;
  wr_mbs_energy(mb, x0, &ek0, &ep0);
  wr_ode_init(o, 0.0, x0);
  wr_ode_advance(o, 2.0, x);
  wr_mbs_energy(mb, x, &ek, &ep);
  CHECK_NEAR("spinning: energy conserved (relative)", fabs(ek + ep - ek0 - ep0) / (ek0 + ep0), 0.0,
             1e-9);
  wr_ode_free(o);
  wr_mbs_free(mb);
}

/* A preloaded spring carries a static force: a = f0 / m at zero deflection,
 * equilibrium at d = f0 / k, potential -f0 d + k d^2 / 2. */
static void test_preload(void) {
  wr_mbs *mb;
  wr_mbs_alloc(&mb);
  wr_mbs_body b = point_body(500.0, WR_MBS_Z);
  b.pos[2] = -0.5;
  wr_mbs_add_body(mb, &b, NULL);
  const double p[3] = {0, 0, 0}, k[6] = {0, 0, 1e6, 0, 0, 0}, c[6] = {0, 0, 1e3, 0, 0, 0};
  int id;
  wr_mbs_add_spring_damper(mb, LINK(WR_MBS_GROUND, 0, p), k, c, &id);
  const double f0[6] = {0, 0, -500.0 * 9.81, 0, 0, 0};
  CHECK_STATUS("preload", wr_mbs_set_preload(mb, id, f0), WR_OK);
  CHECK_STATUS("preload: not a bushing", wr_mbs_set_preload(mb, 5, f0), WR_EINVAL);
  wr_mbs_finalize(mb);
  double x[2] = {0.0, 0.0}, f[2];
  const double ext[6] = {0, 0, 500.0 * 9.81, 0, 0, 0};
  wr_mbs_rhs(mb, x, NULL, f);
  CHECK_NEAR("a = f0 / m at zero deflection (point off the centre of mass)", f[1], -9.81, 1e-12);
  wr_mbs_rhs(mb, x, ext, f);
  CHECK_NEAR("weight carried: no acceleration", f[1], 0.0, 1e-12);
  x[0] = 1e-3;
  double ep;
  wr_mbs_energy(mb, x, NULL, &ep);
  CHECK_REL("potential -f0 d + k d^2 / 2", ep, 500.0 * 9.81 * 1e-3 + 0.5 * 1e6 * 1e-6, 1e-12);
  wr_mbs_free(mb);
}

static void test_errors(void) {
  wr_mbs *mb;
  CHECK_STATUS("alloc NULL", wr_mbs_alloc(NULL), WR_EINVAL);
  wr_mbs_alloc(&mb);
  wr_mbs_body b = point_body(0.0, WR_MBS_X);
  CHECK_STATUS("zero mass", wr_mbs_add_body(mb, &b, NULL), WR_EDOM);
  b = point_body(1.0, 0);
  CHECK_STATUS("no DOF", wr_mbs_add_body(mb, &b, NULL), WR_EDOM);
  b = point_body(1.0, WR_MBS_RX | WR_MBS_RY);
  b.I[1] = 0.5;
  CHECK_STATUS("non-symmetric inertia", wr_mbs_add_body(mb, &b, NULL), WR_EDOM);
  CHECK_STATUS("finalize without bodies", wr_mbs_finalize(mb), WR_EINVAL);
  b.I[3] = 0.5;
  b.I[0] = b.I[4] = 0.5; /* singular coupled block */
  wr_mbs_add_body(mb, &b, NULL);
  const double p[3] = {0, 0, 0}, k[6] = {1, 1, 1, 1, 1, 1}, kneg[6] = {-1, 0, 0, 0, 0, 0};
  CHECK_STATUS("element to itself", wr_mbs_add_spring_damper(mb, LINK(0, 0, p), k, k, NULL),
               WR_EINVAL);
  CHECK_STATUS("element to a missing body",
               wr_mbs_add_spring_damper(mb, LINK(WR_MBS_GROUND, 3, p), k, k, NULL), WR_EINVAL);
  CHECK_STATUS("negative stiffness",
               wr_mbs_add_spring_damper(mb, LINK(WR_MBS_GROUND, 0, p), kneg, k, NULL), WR_EDOM);
  const double d[2] = {1.0, 0.0}, g[2] = {0.0, 1.0};
  CHECK_STATUS(
      "pwl: decreasing breakpoints",
      wr_mbs_add_pwl_spring(mb, LINK(WR_MBS_GROUND, 0, p), (double[3]){1, 0, 0}, d, g, 2, NULL),
      WR_EDOM);
  CHECK_STATUS("singular inertia", wr_mbs_finalize(mb), WR_EDOM);
  double x[4] = {0}, f[4];
  CHECK_STATUS("rhs before finalize", wr_mbs_rhs(mb, x, NULL, f), WR_EINVAL);
  CHECK("dim 0 before finalize", wr_mbs_dim(mb) == 0);
  double u[6];
  CHECK_STATUS("body state before finalize", wr_mbs_body_state(mb, x, 0, u, NULL), WR_EINVAL);
  CHECK_STATUS("element force before finalize", wr_mbs_element_force(mb, 0, x, NULL, NULL),
               WR_EINVAL);
  CHECK_STATUS("energy before finalize", wr_mbs_energy(mb, x, NULL, NULL), WR_EINVAL);
  CHECK("no index before finalize", wr_mbs_qindex(mb, 0, 3) == -1 && wr_mbs_zindex(mb, 0) == -1);
  wr_mbs_free(mb);
  wr_mbs_free(NULL);
}

int main(void) {
  gsl_set_error_handler_off();
  test_sdof();
  test_energy();
  test_free_body();
  test_bump_stop();
  test_series();
  test_spin();
  test_preload();
  test_errors();
  return wr_test_done();
}
