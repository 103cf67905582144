/* exact.c -- benchmark of the exact half-space contact solver (wr_exact) on one
 * core, CPU time (benchutil.h), medians of repetitions.
 *
 *   build/bench/exact [reps] [-v]   (default 21 repetitions; -v: every patch of the
 *                                   first sweep)
 *
 * 1. Per patch: Hertzian patches of the sizes met in a wheelset sweep at
 *    0.2 mm elements -- tread patches (semi-axes 6 x 5 mm and 3 x 2.5 mm) and
 *    narrow, long flange patches (10 x 1.5 mm, 6 x 1 mm) -- and the 12 mm
 *    circle of earlier versions; grid from wr_exact_grid_for_patch (1.1 x the
 *    patch + 2 elements, filling the FFT length).  G = 82 GPa, nu = 0.28,
 *    xi = 1e-3, eta = 5e-4, phi = 0.2 1/m, mu = 0.3 (partial slip).  Columns:
 *    setup (wr_exact_alloc with FFTW wisdom present), normal and tangential
 *    solve (cold), and "warm": both solves again from the previous solution
 *    after perturbing the force by 1 % and the creepages by 5 %.
 * 1b. The rolling step (wr_exact_set_rolling_step, CONTACT's DQ) on the
 *    6 x 5 mm tread patch of 1.: the time of switching the step (the shifted
 *    influence table and three kernel spectra) and of the tangential solve
 *    (cold) at dq = dx, dx/2, dx/4.
 * 1c. Cost against the number of elements: the 6 mm circle (p0 1 GPa) of 1.
 *    on n x n grids over 1.1 x the patch, n = 16 ... 256 (the element size
 *    shrinks with n), same creepages; normal and tangential solve (cold),
 *    iterations, and the time per element and iteration.
 * 2. A Manchester A-2.2-like sweep: S1002 wheels on UIC60 rails (the default
 *    profiles of bench/geometry), y = 0 ... 10 mm in 0.5 mm steps, no yaw,
 *    54.5 kN per wheel ([Iwnicki1999] vehicle 1: 44.5 t on 8 wheels), both
 *    wheels, every contact: rigid contact search, strips (0.2 mm), vertical
 *    load shared between the contacts of a wheel with the semi-Hertzian model,
 *    then per patch the grid from the semi-Hertzian patch and the exact normal
 *    (force prescribed) and steady-rolling tangential solves, creepages from
 *    the rolling-radius difference and the contact angle (xi = (r0 - r)/r0,
 *    eta = 0, phi = -+sin(gamma)/r0), mu = 0.3.  A workspace per contact slot
 *    (side, index) keeps its grid while that covers the patch and is at most
 *    15 % larger per direction (warm start), else is re-gridded with
 *    wr_exact_resize; the grid is widened once when the exact patch reaches its
 *    boundary.  Twice: with FFTW_ESTIMATE plans (instant planning: the cost
 *    of a single run of the case) and with FFTW_MEASURE plans (the first sweep
 *    pays the planning of each new size, the later ones reuse the wisdom).
 *    Per position: the median over the sweeps of the CPU time from the
 *    contact search to the tangential solution of every patch. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_ellint.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "benchutil.h"
#include "wheelrail/wheelrail.h"

#define PI 3.14159265358979323846

/* Gap coefficients A, B of the Hertz contact with semi-axes a, b [m] under
 * force fn (Johnson 1985 sec. 3.6 in Carlson's form, as tests/hertz_ref.h). */
static void hertz_curv(double a, double b, double fn, double estar, double *A, double *B) {
  *A = 3.0 * fn * (2.0 / 3.0) * gsl_sf_ellint_RD(0.0, b * b, a * a, GSL_PREC_DOUBLE) /
       (4.0 * PI * estar);
  *B = 3.0 * fn * (2.0 / 3.0) * gsl_sf_ellint_RD(0.0, a * a, b * b, GSL_PREC_DOUBLE) /
       (4.0 * PI * estar);
}

/* The Hertzian gap A x^2 + B y^2 at the element centres of ws into h. */
static void hertz_gap(const wr_exact *ws, double A, double B, double *h) {
  int nx, ny;
  wr_exact_grid(ws, &nx, &ny, NULL, NULL);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      double x = wr_exact_x(ws, i), y = wr_exact_y(ws, j);
      h[i + nx * j] = A * x * x + B * y * y;
    }
  }
}

static double med(double *v, int n) {
  return bench_median(v, (size_t)n) * 1e3;
}

/* ---- 1. per patch ---------------------------------------------------------- */

static void per_patch(int reps, const wr_material *mat) {
  const struct {
    const char *name;
    double a, b, fn;
  } cs[] = {{"tread 6 x 5 mm", 6e-3, 5e-3, 55e3},
            {"tread 3 x 2.5 mm", 3e-3, 2.5e-3, 10e3},
            {"flange 10 x 1.5 mm", 10e-3, 1.5e-3, 25e3},
            {"flange 6 x 1 mm", 6e-3, 1e-3, 10e3},
            {"circle 6 mm (p0 1 GPa)", 6e-3, 6e-3, 2.0 / 3.0 * PI * 36e-6 * 1e9}};
  const double dx = 0.2e-3, mu = 0.3;
  printf(
      "# 1. per patch: 0.2 mm elements, grid 1.1 x patch + 2 elements (FFT-filling), times "
      "in ms (median of %d), it = iterations\n",
      reps);
  printf("%-24s %9s %6s %6s %8s %8s %4s %8s %4s %8s %8s\n", "case", "grid", "elems", "patch",
         "setup", "normal", "it", "tang", "it", "total", "warm");
  double *ts = malloc(sizeof(double) * (size_t)reps), *tn = malloc(sizeof(double) * (size_t)reps);
  double *tt = malloc(sizeof(double) * (size_t)reps), *tw = malloc(sizeof(double) * (size_t)reps);
  for (size_t c = 0; c < sizeof cs / sizeof cs[0]; ++c) {
    wr_hertz hz;
    double A, B;
    hertz_curv(cs[c].a, cs[c].b, cs[c].fn, mat->estar, &A, &B);
    wr_hertz_solve(A, B, cs[c].fn, mat->estar, &hz);
    double pab[WR_PATCH_BUFLEN(64)]; /* the patch's storage */
    wr_patch pa;
    wr_patch_init(&pa, 64, pab);
    wr_hertz_fill_patch(&hz, 64, 0.0, 0.0, &pa);
    int nx, ny;
    double xc, yc;
    wr_exact_grid_for_patch(&pa, dx, dx, 0.1, 2, &nx, &ny, &xc, &yc);
    wr_exact *ws = NULL;
    /* planning once (FFTW wisdom), then the set-up time as in a sweep */
    wr_exact_alloc(nx, ny, dx, dx, mat, 0, &ws);
    wr_exact_free(ws);
    for (int r = 0; r < reps; ++r) {
      double t0 = bench_cpu_now();
      wr_exact_alloc(nx, ny, dx, dx, mat, 0, &ws);
      ts[r] = bench_cpu_now() - t0;
      if (r + 1 < reps) {
        wr_exact_free(ws);
      }
    }
    wr_exact_set_centre(ws, xc, yc);
    double *h = malloc(sizeof(double) * (size_t)(nx * ny));
    hertz_gap(ws, A, B, h);
    wr_exact_normal rn;
    wr_exact_tang rt;
    wr_exact_opts warm;
    wr_exact_opts_default(&warm);
    warm.warm = 1;
    int itn = 0, itt = 0;
    for (int r = 0; r < reps; ++r) {
      double t0 = bench_cpu_now();
      wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, cs[c].fn, NULL, &rn);
      double t1 = bench_cpu_now();
      wr_exact_tang_solve(ws, 1e-3, 5e-4, 0.2, mu, NULL, &rt);
      double t2 = bench_cpu_now();
      tn[r] = t1 - t0;
      tt[r] = t2 - t1;
      itn = rn.iter;
      itt = rt.iter;
      double f = 1.0 + 0.01 * ((r % 2) ? 1 : -1);
      t0 = bench_cpu_now();
      wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, cs[c].fn * f, &warm, &rn);
      wr_exact_tang_solve(ws, 1e-3 * (2.0 - pow(f, 5.0)), 5e-4 * f, 0.2, mu, &warm, &rt);
      tw[r] = bench_cpu_now() - t0;
    }
    double mn = med(tn, reps), mt = med(tt, reps);
    char grid[32];
    snprintf(grid, sizeof grid, "%dx%d", nx, ny);
    printf("%-24s %9s %6d %6d %8.2f %8.2f %4d %8.2f %4d %8.2f %8.2f\n", cs[c].name, grid, nx * ny,
           rn.ncontact, med(ts, reps), mn, itn, mt, itt, mn + mt, med(tw, reps));
    free(h);
    wr_exact_free(ws);
  }
  free(ts);
  free(tn);
  free(tt);
  free(tw);
}

/* ---- 1b. rolling step ------------------------------------------------------- */

static void rolling_step(int reps, const wr_material *mat) {
  const double a = 6e-3, b = 5e-3, fn = 55e3, dx = 0.2e-3, mu = 0.3;
  const double frac[3] = {1.0, 0.5, 0.25};
  wr_hertz hz;
  double A, B;
  hertz_curv(a, b, fn, mat->estar, &A, &B);
  wr_hertz_solve(A, B, fn, mat->estar, &hz);
  double pab[WR_PATCH_BUFLEN(64)]; /* the patch's storage */
  wr_patch pa;
  wr_patch_init(&pa, 64, pab);
  wr_hertz_fill_patch(&hz, 64, 0.0, 0.0, &pa);
  int nx, ny;
  double xc, yc;
  wr_exact_grid_for_patch(&pa, dx, dx, 0.1, 2, &nx, &ny, &xc, &yc);
  wr_exact *ws = NULL;
  wr_exact_alloc(nx, ny, dx, dx, mat, 0, &ws);
  wr_exact_set_centre(ws, xc, yc);
  double *h = malloc(sizeof(double) * (size_t)(nx * ny));
  double *tset = malloc(sizeof(double) * (size_t)reps), *tt = malloc(sizeof(double) * (size_t)reps);
  hertz_gap(ws, A, B, h);
  wr_exact_normal rn;
  wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, fn, NULL, &rn);
  printf("# 1b. rolling step dq on the tread 6 x 5 mm patch (%dx%d grid), ms (median of %d)\n", nx,
         ny, reps);
  printf("%-10s %10s %10s %4s %10s\n", "dq", "set step", "tang", "it", "Fx/(mu N)");
  for (int f = 0; f < 3; ++f) {
    wr_exact_tang rt;
    for (int r = 0; r < reps; ++r) {
      /* switch away and back, timing the switch to this step */
      wr_exact_set_rolling_step(ws, frac[(f + 1) % 3] * dx);
      double t0 = bench_cpu_now();
      wr_exact_set_rolling_step(ws, frac[f] * dx);
      double t1 = bench_cpu_now();
      wr_exact_tang_solve(ws, 1e-3, 5e-4, 0.2, mu, NULL, &rt);
      double t2 = bench_cpu_now();
      tset[r] = t1 - t0;
      tt[r] = t2 - t1;
    }
    char name[16];
    snprintf(name, sizeof name, "%.2f dx", frac[f]);
    printf("%-10s %10.3f %10.2f %4d %10.5f\n", name, med(tset, reps), med(tt, reps), rt.iter,
           rt.fx / (mu * fn));
  }
  free(h);
  free(tset);
  free(tt);
  wr_exact_free(ws);
}

/* ---- 1c. cost against the number of elements -------------------------------- */

static void scaling(int reps, const wr_material *mat) {
  const double a = 6e-3, fn = 2.0 / 3.0 * PI * 36e-6 * 1e9, mu = 0.3;
  double A, B;
  hertz_curv(a, a, fn, mat->estar, &A, &B);
  printf(
      "# 1c. circle 6 mm on n x n grids over 1.1 x the patch, ms (median of %d; fewer for "
      "n >= 128)\n",
      reps);
  printf("%5s %8s %8s %8s %4s %8s %4s %12s %12s\n", "n", "elems", "contact", "normal", "it", "tang",
         "it", "norm ns/el/it", "tang ns/el/it");
  for (int n = 16; n <= 256; n *= 2) {
    int nr = n >= 128 ? (reps + 2) / 3 : reps;
    double d = 2.2 * a / n;
    wr_exact *ws = NULL;
    wr_exact_alloc(n, n, d, d, mat, 0, &ws);
    double *h = malloc(sizeof(double) * (size_t)(n * n));
    double *tn = malloc(sizeof(double) * (size_t)nr), *tt = malloc(sizeof(double) * (size_t)nr);
    hertz_gap(ws, A, B, h);
    wr_exact_normal rn;
    wr_exact_tang rt;
    for (int r = 0; r < nr; ++r) {
      double t0 = bench_cpu_now();
      wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, fn, NULL, &rn);
      double t1 = bench_cpu_now();
      wr_exact_tang_solve(ws, 1e-3, 5e-4, 0.2, mu, NULL, &rt);
      tt[r] = bench_cpu_now() - t1;
      tn[r] = t1 - t0;
    }
    double mn = med(tn, nr), mt = med(tt, nr), ne = (double)n * n;
    printf("%5d %8d %8d %8.2f %4d %8.2f %4d %12.1f %12.1f\n", n, n * n, rn.ncontact, mn, rn.iter,
           mt, rt.iter, mn * 1e6 / (ne * rn.iter), mt * 1e6 / (ne * rt.iter));
    free(h);
    free(tn);
    free(tt);
    wr_exact_free(ws);
  }
}

/* ---- 2. Manchester A-2.2-like sweep ---------------------------------------- */

enum { SLOTS = WR_GEOM_MAX_CONTACTS, NPOS = 21 };

/* One workspace per contact slot (side, index) of the sweep. */
typedef struct slot {
  wr_exact *ws;
  int nx, ny;
} slot;

typedef struct sweep_stats {
  double t_pos[NPOS]; /* CPU time per position [s] */
  int np[NPOS];       /* patches per position */
  int npatch, nregrid, ncut, nkept, itn, itt;
  double area_max; /* largest patch [elements in contact] */
} sweep_stats;

/* Semi-Hertzian vertical load sharing on one wheel: the vertical approach dz
 * with sum fn_k |cos gamma_k| = Q (bisection); fills the patches and the
 * normal shifts dz |cos gamma_k| of the contacts. */
static void share_load(const wr_strips *s, const double *cg, int n, double Q,
                       const wr_material *mat, wr_patch *pa, double *shift) {
  double lo = 0.0, hi = 2e-3;
  for (int it = 0; it < 60 && hi - lo > 1e-10; ++it) {
    double dz = 0.5 * (lo + hi), fz = 0.0;
    for (int k = 0; k < n; ++k) {
      shift[k] = dz * cg[k];
      pa[k].fn = 0.0;
      if (cg[k] > 0.0) {
        wr_status st = wr_normal_semi_hertz(&s[k], shift[k], mat->estar, NULL, &pa[k]);
        if (st != WR_OK && st != WR_EDGE) { /* EDGE: valid, the patch reaches an end strip */
          pa[k].fn = 0.0;
        }
        fz += pa[k].fn * cg[k];
      }
    }
    if (fz > Q) {
      hi = dz;
    } else {
      lo = dz;
    }
  }
}

/* Exact normal and tangential solve of one patch in slot q.  The grid comes
 * from the semi-Hertzian patch (margin 10 %, 2 elements); the slot's grid is
 * kept when it covers that and is at most 15 % larger per direction (no
 * set-up, warm start), else re-gridded (wr_exact_resize).  If the exact patch
 * reaches the grid boundary, the grid is extended once by a quarter on each
 * side that has contact. */
static void solve_patch(slot *q, const wr_strips *s, double shift, const wr_patch *pa,
                        const wr_contact_point *cp, int side, const wr_material *mat,
                        unsigned flags, int verbose, double y, sweep_stats *out) {
  const double r0 = 0.46, mu = 0.3, dx = 0.2e-3, keep = 1.15;
  static double h[1 << 20];
  wr_exact_opts opt;
  wr_exact_opts_default(&opt);
  int nx, ny;
  double xc, yc;
  if (wr_exact_grid_for_patch(pa, dx, dx, 0.1, 2, &nx, &ny, &xc, &yc) != WR_OK) {
    return;
  }
  wr_exact_normal rn;
  for (int attempt = 0; attempt < 2; ++attempt) {
    if ((size_t)nx * (size_t)ny > sizeof h / sizeof h[0]) {
      return;
    }
    opt.warm = q->ws != NULL && q->nx >= nx && q->ny >= ny && q->nx <= (int)(keep * nx) + 1 &&
               q->ny <= (int)(keep * ny) + 1;
    if (opt.warm) {
      out->nkept++;
      nx = q->nx;
      ny = q->ny;
    } else {
      if (q->ws == NULL) {
        wr_exact_alloc(nx, ny, dx, dx, mat, flags, &q->ws);
      } else {
        wr_exact_resize(q->ws, nx, ny);
      }
      q->nx = nx;
      q->ny = ny;
      out->nregrid++;
    }
    wr_exact_set_centre(q->ws, xc, yc);
    /* the shifted gap: a view of s with a gap array of its own (a plain
     * struct copy would share s's arrays) */
    double hk[WR_STRIPS_MAX];
    if (s->n > WR_STRIPS_MAX) {
      return;
    }
    wr_strips sk = *s;
    sk.h = hk;
    for (int j = 0; j < sk.n; ++j) {
      hk[j] = s->h[j] - shift;
    }
    wr_exact_gap_from_strips(q->ws, &sk, h);
    wr_exact_normal_solve(q->ws, h, WR_EXACT_FORCE, pa->fn, &opt, &rn);
    if (rn.nedge == 0 || attempt == 1) {
      break;
    }
    /* the exact patch reaches the grid boundary: extend the grid by a quarter
     * on each side that has contact */
    const double *p = wr_exact_pressure(q->ws);
    int cut[4] = {0, 0, 0, 0}; /* -x, +x, -y, +y */
    for (int j = 0; j < ny; ++j) {
      cut[0] |= p[(size_t)nx * (size_t)j] > 0.0;
      cut[1] |= p[(size_t)(nx - 1) + (size_t)nx * (size_t)j] > 0.0;
    }
    for (int i = 0; i < nx; ++i) {
      cut[2] |= p[i] > 0.0;
      cut[3] |= p[(size_t)i + (size_t)nx * (size_t)(ny - 1)] > 0.0;
    }
    int ex = (nx + 3) / 4, ey = (ny + 3) / 4;
    xc += 0.5 * dx * ex * (cut[1] - cut[0]);
    yc += 0.5 * dx * ey * (cut[3] - cut[2]);
    nx += ex * (cut[0] + cut[1]);
    ny += ey * (cut[2] + cut[3]);
    out->ncut++;
  }
  {
    double xi = (r0 - cp->rolling_radius) / r0;
    double phi = (side == WR_LEFT ? -1.0 : 1.0) * sin(cp->angle) / r0;
    wr_exact_tang rt;
    wr_exact_tang_solve(q->ws, xi, 0.0, phi, mu, &opt, &rt);
    out->npatch++;
    out->itn += rn.iter;
    out->itt += rt.iter;
    out->area_max = fmax(out->area_max, rn.ncontact);
    if (verbose) {
      printf(
          "  y %4.1f mm, wheel %d: grid %3dx%-3d %s, %4d in contact (%d on the boundary), "
          "semi-Hertz a %.2f b %.2f mm, it %d/%d, xi %.2e phi %.3f 1/m, Fx/muN %.3f Fy/muN "
          "%.3f\n",
          y * 1e3, side, q->nx, q->ny, opt.warm ? "kept" : "new ", rn.ncontact, rn.nedge,
          pa->a * 1e3, pa->b * 1e3, rn.iter, rt.iter, xi, phi, rt.fx / (mu * rn.fn),
          rt.fy / (mu * rn.fn));
    }
    return;
  }
}

static void sweep(wr_geom *g, const wr_material *mat, unsigned flags, slot sl[2][SLOTS],
                  int verbose, sweep_stats *out) {
  const double Q = 54.5e3, dx = 0.2e-3;
  /* the strips and patches of a wheel's contacts, on heap storage (set up
   * before the timed positions) */
  wr_strips s[SLOTS];
  wr_patch pa[SLOTS];
  const size_t ns = WR_STRIPS_BUFLEN(WR_STRIPS_MAX), np = WR_PATCH_BUFLEN(WR_STRIPS_MAX);
  double *store = malloc(SLOTS * (ns + np) * sizeof *store);
  memset(out, 0, sizeof *out);
  if (store == NULL) {
    return;
  }
  for (int k = 0; k < SLOTS; ++k) {
    wr_strips_init(&s[k], WR_STRIPS_MAX, store + k * (ns + np));
    wr_patch_init(&pa[k], WR_STRIPS_MAX, store + k * (ns + np) + ns);
  }
  for (int pos = 0; pos < NPOS; ++pos) {
    double y = pos * 0.5e-3, t0 = bench_cpu_now();
    int np0 = out->npatch;
    wr_geom_state st;
    wr_geom_solve(g, y, 0.0, &st);
    for (int side = 0; side < 2; ++side) {
      int n = st.n[side] < SLOTS ? st.n[side] : SLOTS;
      double cg[SLOTS], shift[SLOTS];
      for (int k = 0; k < n; ++k) {
        /* ERANGE: the strips stop at half_width (conformal tread), still valid */
        wr_status rs = wr_geom_strips(g, &st, side, k, dx, 0.3e-3, 25e-3, &s[k]);
        cg[k] =
            (rs == WR_OK || (rs == WR_ERANGE && s[k].n > 0)) ? fabs(cos(st.c[side][k].angle)) : 0.0;
      }
      share_load(s, cg, n, Q, mat, pa, shift);
      for (int k = 0; k < n; ++k) {
        if (pa[k].fn > 0.0) {
          solve_patch(&sl[side][k], &s[k], shift[k], &pa[k], &st.c[side][k], side, mat, flags,
                      verbose, y, out);
        }
      }
    }
    out->t_pos[pos] = bench_cpu_now() - t0;
    out->np[pos] = out->npatch - np0;
  }
  free(store);
}

/* Sweeps with workspaces made with the given FFTW flags: the first one from
 * nothing (planning included), then reps more; prints per-position medians. */
static void sweeps(wr_geom *g, const wr_material *mat, unsigned flags, int reps, int verbose,
                   int table) {
  static slot sl[2][SLOTS];
  memset(sl, 0, sizeof sl);
  sweep_stats s;
  const char *name = (flags & WR_EXACT_ESTIMATE) ? "FFTW_ESTIMATE" : "FFTW_MEASURE";
  sweep(g, mat, flags, sl, verbose, &s);
  double first = 0.0;
  for (int p = 0; p < NPOS; ++p) {
    first += s.t_pos[p];
  }
  printf("%s, first sweep (from nothing, planning included): %.1f ms = %.2f ms per position\n",
         name, first * 1e3, first / NPOS * 1e3);
  double *tp = malloc(sizeof(double) * NPOS * (size_t)reps);
  double *col = malloc(sizeof(double) * (size_t)reps), med_pos[NPOS];
  for (int k = 0; k < reps; ++k) {
    sweep(g, mat, flags, sl, 0, &s);
    for (int p = 0; p < NPOS; ++p) {
      tp[k * NPOS + p] = s.t_pos[p];
    }
  }
  double tot = 0.0, tmax = 0.0;
  for (int p = 0; p < NPOS; ++p) {
    for (int k = 0; k < reps; ++k) {
      col[k] = tp[k * NPOS + p];
    }
    med_pos[p] = bench_median(col, (size_t)reps);
    tot += med_pos[p];
    tmax = fmax(tmax, med_pos[p]);
  }
  if (table) {
    printf("%6s %8s %10s\n", "y_mm", "patches", "median_ms");
    for (int p = 0; p < NPOS; ++p) {
      printf("%6.1f %8d %10.2f\n", p * 0.5, s.np[p], med_pos[p] * 1e3);
    }
  }
  printf(
      "%s, later sweeps: %.1f ms = %.2f ms per position (per-position medians of %d "
      "sweeps, summed); slowest position %.2f ms\n",
      name, tot * 1e3, tot / NPOS * 1e3, reps, tmax * 1e3);
  printf(
      "per sweep: %d patches (largest %.0f elements in contact), mean iterations normal %.1f, "
      "tangential %.1f; grid kept %d, re-gridded %d, extended after a cut %d\n",
      s.npatch, s.area_max, (double)s.itn / s.npatch, (double)s.itt / s.npatch, s.nkept, s.nregrid,
      s.ncut);
  for (int side = 0; side < 2; ++side) {
    for (int k = 0; k < SLOTS; ++k) {
      wr_exact_free(sl[side][k].ws);
    }
  }
  free(tp);
  free(col);
}

static void manchester(int reps, const wr_material *mat, int verbose) {
  wr_error err;
  wr_profile *w, *r;
  if (wr_profile_generate("S1002", NULL, &w, &err) ||
      wr_profile_generate("UIC60-MB", NULL, &r, &err)) {
    fprintf(stderr, "exact: cannot generate the profiles\n");
    return;
  }
  wr_geom *g;
  if (wr_geom_alloc(w, w, r, r, NULL, NULL, NULL, &g, &err) != WR_OK) {
    fprintf(stderr, "exact: cannot set up the wheelset\n");
    return;
  }
  printf(
      "# 2. Manchester A-2.2-like sweep: S1002/UIC60, y 0..10 mm (0.5 mm), 54.5 kN per wheel, "
      "both wheels, all contacts, 0.2 mm elements, mu 0.3\n");
  sweeps(g, mat, WR_EXACT_ESTIMATE, reps, 0, 0);
  sweeps(g, mat, 0u, reps, verbose, 1);
  wr_geom_free(g);
  wr_profile_free(w);
  wr_profile_free(r);
}

int main(int argc, char **argv) {
  gsl_set_error_handler_off(); /* the application's choice (wheelrail/status.h) */
  int reps = 21, verbose = 0;
  for (int k = 1; k < argc; ++k) {
    if (strcmp(argv[k], "-v") == 0) {
      verbose = 1;
    } else {
      reps = atoi(argv[k]);
    }
  }
  if (reps < 1 || reps > 1000) {
    fprintf(stderr, "usage: exact [reps 1..1000] [-v]\n");
    return 2;
  }
  bench_print_machine(stdout);
  printf("# wr_exact: one thread, CPU time, FFTW_MEASURE plans\n");
  wr_material mat;
  wr_material_init(&mat, 2.0 * 82e9 * 1.28, 0.28);
  per_patch(reps, &mat);
  rolling_step(reps, &mat);
  scaling(reps, &mat);
  manchester(reps, &mat, verbose);
  return 0;
}
