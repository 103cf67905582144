/* test_load_exact.c -- the loaded wheelset with Kalker's exact normal model
 * (wr_load with WR_NORMAL_EXACT: boundary elements per patch, load sharing
 * between the wheels and the contact points of each wheel; load.c).
 * S1002 / UIC60-MB generated, benchmark wheelset, 20 kN at the axle centre.
 *
 * Checked:
 *  - equilibrium: W + sum N n_z (recomputed from the patches and the state's
 *    normals) and the reported residuals <= 1e-6 W, the roll moment
 *    <= 1e-6 W x 1 m, on A1.1 / A1.2 positions incl. two-point contact;
 *  - the workspace's pressure integrates to the patch force (the summary is
 *    the grid's own);
 *  - consistency with the semi-Hertzian model (same strips, same load
 *    sharing): wheel loads within 3 %, the area of single tread patches
 *    within 10 %;
 *  - convergence under grid refinement (0.4, 0.2, 0.1 mm): the area converges
 *    (differences shrink); area and p0 (the largest element pressure, not
 *    monotone in the element size) at 0.2 mm within 3 % of 0.1 mm;
 *  - mirror symmetry (y, yaw) -> (-y, -yaw): the wheels swap;
 *  - wr_load_exact on a non-exact model's patch (after the explicit set-up
 *    wr_load_exact_prepare; before it WR_EINVAL): its pressure sampled on the
 *    grid integrates to the patch force within 1 %. */
#include <math.h>
#include <stdio.h>

#include "testutil.h"
#include "wheelrail/exact.h"
#include "wheelrail/load.h"
#include "wheelrail/manchester.h"

static wr_geom *g;
static wr_material mat;

static wr_load *make(wr_normal_model m, double element) {
  wr_load_options o;
  wr_load_options_default(&o);
  o.model = m;
  o.exact_element = element;
  wr_load *L = NULL;
  if (wr_load_alloc(g, &mat, &o, &L) != WR_OK) {
    return NULL;
  }
  return L;
}

static double wheel_load(const wr_load *L, int side) {
  double s = 0.0;
  for (int j = 0; j < wr_load_count(L, side); ++j) {
    s += wr_load_patch(L, side, j)->fn;
  }
  return s;
}

/* sum of p dA over the exact workspace of contact (side, j) */
static double grid_force(wr_load *L, int side, int j) {
  wr_exact *ws;
  int warm;
  if (wr_load_exact(L, side, j, &ws, &warm) != WR_OK) {
    return NAN;
  }
  int nx, ny;
  double dx, dy;
  wr_exact_grid(ws, &nx, &ny, &dx, &dy);
  const double *p = wr_exact_pressure(ws);
  double f = 0.0;
  for (int e = 0; e < nx * ny; ++e) {
    f += p[e] * dx * dy;
  }
  return f;
}

int main(void) {
  wr_profile *w = NULL, *r = NULL;
  if (!wr_test_benchmark_profiles(&w, &r)) {
    return wr_test_done();
  }
  g = wr_test_benchmark_geom(w, r);
  wr_material_init(&mat, 2.1e11, 0.28);
  const double W = 20e3;

  /* ---- equilibrium and the grid's force, consistency with semi-Hertz ---- */
  {
    wr_load *L = make(WR_NORMAL_EXACT, 0.2e-3), *S = make(WR_NORMAL_SEMI_HERTZ, 0.2e-3);
    const struct {
      wr_mb_case c;
      int step;
    } pos[] = {{WR_MB_A11, 0},  {WR_MB_A11, 4},  {WR_MB_A11, 10}, {WR_MB_A11, 14},
               {WR_MB_A11, 16}, {WR_MB_A11, 20}, {WR_MB_A12, 10}, {WR_MB_A12, 20}};
    double wf = 0.0, wm = 0.0, wg = 0.0, wl = 0.0, wa = 0.0;
    int nok = 0, npos = (int)(sizeof pos / sizeof pos[0]);
    for (int i = 0; i < npos; ++i) {
      double y, yaw;
      wr_mb_position(pos[i].c, pos[i].step, &y, &yaw);
      wr_status st = wr_load_solve(L, y, yaw);
      wr_status ss = wr_load_solve(S, y, yaw);
      if (wr_is_error(st) || wr_is_error(ss)) {
        printf("     %s step %d: exact %d, semi-Hertz %d\n", wr_mb_case_name(pos[i].c), pos[i].step,
               st, ss);
        continue;
      }
      nok++;
      wr_load_info info;
      wr_load_get_info(L, &info);
      const wr_geom_state *s = wr_load_state(L);
      double fz = W;
      for (int k = 0; k < 2; ++k) {
        for (int j = 0; j < wr_load_count(L, k); ++j) {
          const wr_patch *p = wr_load_patch(L, k, j);
          if (!(p->fn > 0.0)) {
            continue;
          }
          fz += p->fn * s->c[k][j].nz;
          wg = fmax(wg, fabs(grid_force(L, k, j) - p->fn) / p->fn);
          /* areas of single tread patches (the models' patches agree there;
           * in flange and two-point contact the semi-Hertzian approximation
           * differs by tens of per cent, and the patches split differently) */
          if (wr_load_count(L, k) == 1 && wr_load_count(S, k) == 1 &&
              fabs(s->c[k][j].angle) < 0.2) {
            wa = fmax(wa, fabs(p->area / wr_load_patch(S, k, j)->area - 1.0));
          }
        }
        wl = fmax(wl, fabs(wheel_load(L, k) - wheel_load(S, k)) / (0.5 * W));
      }
      wf = fmax(wf, fmax(fabs(fz), fabs(info.fz_residual)) / W);
      if (info.balance == WR_LOAD_FULL) {
        wm = fmax(wm, fabs(info.mx_residual) / W);
      }
      printf("     %s step %2d: wheel loads %.1f / %.1f N (semi-Hertz %.1f / %.1f), %d outer\n",
             wr_mb_case_name(pos[i].c), pos[i].step, wheel_load(L, 0), wheel_load(L, 1),
             wheel_load(S, 0), wheel_load(S, 1), info.outer);
    }
    CHECK("exact: every position solved", nok == npos);
    CHECK_NEAR("exact: max |W + sum N n_z| / W (recomputed and reported)", wf, 0.0, 1e-6);
    CHECK_NEAR("exact: max |roll moment| / (W 1 m)", wm, 0.0, 1e-6);
    CHECK_NEAR("exact: sum p dA of the grid against the patch force (relative)", wg, 0.0, 1e-9);
    CHECK_NEAR("exact vs semi-Hertz: wheel loads (relative to W/2)", wl, 0.0, 0.03);
    CHECK_NEAR("exact vs semi-Hertz: area of single tread patches (relative)", wa, 0.0, 0.10);
    wr_load_free(L);
    wr_load_free(S);
  }

  /* ---- grid refinement at A1.1 y = 2 mm ---- */
  {
    const double el[3] = {0.4e-3, 0.2e-3, 0.1e-3};
    double area[3], p0[3], fl[3];
    int ok = 1;
    for (int i = 0; i < 3; ++i) {
      wr_load *L = make(WR_NORMAL_EXACT, el[i]);
      ok &= L != NULL && !wr_is_error(wr_load_solve(L, 2e-3, 0.0));
      area[i] = L ? wr_load_patch(L, WR_RIGHT, 0)->area : NAN;
      p0[i] = L ? wr_load_patch(L, WR_RIGHT, 0)->p0 : NAN;
      fl[i] = L ? wheel_load(L, WR_RIGHT) : NAN;
      printf("     element %.1f mm: right patch area %.3f mm2, p0 %.1f MPa, right wheel %.2f N\n",
             el[i] * 1e3, area[i] * 1e6, p0[i] * 1e-6, fl[i]);
      wr_load_free(L);
    }
    CHECK("refinement: solved on all three grids", ok);
    CHECK("refinement: area differences shrink (|A.2 - A.1| < |A.4 - A.1|)",
          fabs(area[1] - area[2]) < fabs(area[0] - area[2]));
    CHECK_REL("refinement: area at 0.2 mm against 0.1 mm", area[1], area[2], 0.03);
    CHECK_REL("refinement: p0 at 0.2 mm against 0.1 mm", p0[1], p0[2], 0.03);
    CHECK_REL("refinement: right wheel load at 0.2 mm against 0.1 mm", fl[1], fl[2], 1e-3);
  }

  /* ---- mirror symmetry ---- */
  {
    wr_load *A = make(WR_NORMAL_EXACT, 0.2e-3), *B = make(WR_NORMAL_EXACT, 0.2e-3);
    wr_status sa = wr_load_solve(A, 5e-3, -6e-3), sb = wr_load_solve(B, -5e-3, 6e-3);
    CHECK("mirror: both solved", !wr_is_error(sa) && !wr_is_error(sb));
    double d = 0.0;
    for (int k = 0; k < 2; ++k) {
      d = fmax(d, fabs(wheel_load(A, k) - wheel_load(B, 1 - k)) / W);
      d = fmax(d, fabs(wr_load_patch(A, k, 0)->area - wr_load_patch(B, 1 - k, 0)->area) /
                      wr_load_patch(A, k, 0)->area);
    }
    CHECK_NEAR("mirror: wheel loads and areas swap (relative)", d, 0.0, 1e-9);
    wr_load_free(A);
    wr_load_free(B);
  }

  /* ---- the exact workspace of a multi-Hertz patch ---- */
  {
    wr_load *L = make(WR_NORMAL_MULTI_HERTZ, 0.2e-3);
    CHECK("multi-Hertz at y = 3 mm solved", L && !wr_is_error(wr_load_solve(L, 3e-3, 0.0)));
    wr_exact *ws;
    int warm;
    /* set-up is an explicit step: before it the workspace is not there */
    CHECK_STATUS("wr_load_exact before wr_load_exact_prepare -> WR_EINVAL",
                 wr_load_exact(L, WR_RIGHT, 0, &ws, &warm), WR_EINVAL);
    CHECK("wr_load_exact_solution before any tangential solve: NULL",
          wr_load_exact_solution(L, WR_RIGHT, 0) == NULL);
    CHECK_STATUS("wr_load_exact_prepare(NULL) -> WR_EINVAL", wr_load_exact_prepare(NULL),
                 WR_EINVAL);
    CHECK_STATUS("wr_load_exact_prepare", wr_load_exact_prepare(L), WR_OK);
    double d = 0.0;
    for (int k = 0; k < 2; ++k) {
      const wr_patch *p = wr_load_patch(L, k, 0);
      d = fmax(d, fabs(grid_force(L, k, 0) - p->fn) / p->fn);
    }
    CHECK_NEAR("multi-Hertz patch sampled on the exact grid: sum p dA against fn (relative)", d,
               0.0, 0.01);
    CHECK_STATUS("wr_load_exact: side out of range -> WR_EDOM", wr_load_exact(L, 2, 0, &ws, &warm),
                 WR_EDOM);
    /* a new solve needs a new preparation */
    CHECK("multi-Hertz at y = 2 mm solved", !wr_is_error(wr_load_solve(L, 2e-3, 0.0)));
    CHECK_STATUS("wr_load_exact after a new solve, not prepared -> WR_EINVAL",
                 wr_load_exact(L, WR_LEFT, 0, &ws, &warm), WR_EINVAL);
    wr_load_free(L);
  }

  wr_geom_free(g);
  wr_profile_free(w);
  wr_profile_free(r);
  return wr_test_done();
}
