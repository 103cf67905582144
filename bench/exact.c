/* exact.c -- benchmark of the exact half-space contact solver (wr_exact) on one
 * core, CPU time (benchutil.h), medians of repetitions.
 *
 *   build/bench/exact [reps]        (default 21)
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
 * 2. A Manchester A-2.2-like sweep: S1002 wheels on UIC60 rails (the default
 *    profiles of bench/geometry), y = 0 ... 10 mm in 0.5 mm steps, no yaw,
 *    54.5 kN per wheel (REFERENCES sec. 6 vehicle: 44.5 t on 8 wheels), both
 *    wheels, every contact: rigid contact search, strips (0.2 mm), vertical
 *    load shared between the contacts of a wheel with the semi-Hertzian model,
 *    then per patch the grid from the semi-Hertzian patch and the exact normal
 *    (force prescribed) and steady-rolling tangential solves, creepages from
 *    the rolling-radius difference and the contact angle (xi = (r0 - r)/r0,
 *    eta = 0, phi = -+sin(gamma)/r0), mu = 0.3.  A workspace per contact slot
 *    (side, index) is kept while its grid size is unchanged (warm start) and
 *    re-allocated otherwise.  The first sweep includes FFTW's planning of the
 *    new sizes (FFTW_MEASURE); the later sweeps reuse its wisdom. */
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
    static wr_patch pa;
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
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        double x = wr_exact_x(ws, i), y = wr_exact_y(ws, j);
        h[i + nx * j] = A * x * x + B * y * y;
      }
    }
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

/* ---- 2. Manchester A-2.2-like sweep ---------------------------------------- */

enum { SLOTS = WR_GEOM_MAX_CONTACTS };

typedef struct slot {
  wr_exact *ws;
  int nx, ny, used;
} slot;

typedef struct sweep_stats {
  double t_pos[21];
  int npatch, nrealloc, nedge, itn, itt;
  double fy_max; /* largest |Fy|/(mu N) seen (sanity) */
} sweep_stats;

/* Semi-Hertzian vertical load sharing on one wheel: find the vertical approach
 * dz with sum fn_k |cos gamma_k| = Q; fills the patches and normal shifts. */
static void share_load(const wr_strips *s, const double *cg, int n, double Q,
                       const wr_material *mat, wr_patch *pa, double *shift) {
  double lo = 0.0, hi = 2e-3;
  for (int it = 0; it < 60; ++it) {
    double dz = 0.5 * (lo + hi), fz = 0.0;
    for (int k = 0; k < n; ++k) {
      shift[k] = dz * cg[k];
      if (cg[k] == 0.0) {
        pa[k].fn = 0.0;
        continue;
      }
      wr_status st = wr_normal_semi_hertz(&s[k], shift[k], mat->estar, NULL, &pa[k]);
      if (st == WR_OK || st == WR_EDGE) { /* EDGE: valid, the patch reaches an end strip */
        fz += pa[k].fn * cg[k];
      } else {
        pa[k].fn = 0.0;
      }
    }
    if (fz > Q) {
      hi = dz;
    } else {
      lo = dz;
    }
    if (hi - lo < 1e-10) {
      break;
    }
  }
}

static void sweep(wr_geom *g, const wr_material *mat, slot sl[2][SLOTS], double keep,
                  sweep_stats *out) {
  const double Q = 54.5e3, r0 = 0.46, mu = 0.3, dx = 0.2e-3;
  static wr_strips s[SLOTS];
  static wr_patch pa[SLOTS];
  static double h[4096 * 64];
  memset(out, 0, sizeof *out);
  wr_exact_opts warm;
  wr_exact_opts_default(&warm);
  for (int pos = 0; pos <= 20; ++pos) {
    double t0 = bench_cpu_now();
    wr_geom_state st;
    wr_geom_solve(g, pos * 0.5e-3, 0.0, &st);
    for (int side = 0; side < 2; ++side) {
      int n = st.n[side] < SLOTS ? st.n[side] : SLOTS;
      double cg[SLOTS], shift[SLOTS];
      for (int k = 0; k < n; ++k) {
        /* ERANGE: the strips stop at half_width (a conformal tread), still valid */
        wr_status rs = wr_geom_strips(g, &st, side, k, dx, 0.3e-3, 25e-3, &s[k]);
        cg[k] =
            (rs == WR_OK || (rs == WR_ERANGE && s[k].n > 0)) ? fabs(cos(st.c[side][k].angle)) : 0.0;
      }
      share_load(s, cg, n, Q, mat, pa, shift);
      for (int k = 0; k < n; ++k) {
        if (!(pa[k].fn > 0.0)) {
          continue;
        }
        slot *q = &sl[side][k];
        double margin = 0.1;
        for (int attempt = 0; attempt < 3; ++attempt) {
          int nx, ny;
          double xc, yc;
          if (wr_exact_grid_for_patch(&pa[k], dx, dx, margin, 2, &nx, &ny, &xc, &yc) != WR_OK ||
              (size_t)nx * (size_t)ny > sizeof h / sizeof h[0]) {
            break;
          }
          /* keep the slot's grid when it covers the patch and is at most `keep`
           * larger per direction (warm start, no set-up); else re-grid it */
          warm.warm = q->ws != NULL && q->nx >= nx && q->ny >= ny &&
                      q->nx <= (int)(keep * nx) + 1 && q->ny <= (int)(keep * ny) + 1;
          if (warm.warm) {
            nx = q->nx;
            ny = q->ny;
          } else {
            if (q->ws == NULL) {
              wr_exact_alloc(nx, ny, dx, dx, mat, 0, &q->ws);
            } else {
              wr_exact_resize(q->ws, nx, ny);
            }
            q->nx = nx;
            q->ny = ny;
            out->nrealloc++;
          }
          wr_exact_set_centre(q->ws, xc, yc);
          wr_strips sk = s[k];
          for (int j = 0; j < sk.n; ++j) {
            sk.h[j] -= shift[k];
          }
          wr_exact_gap_from_strips(q->ws, &sk, h);
          wr_exact_normal rn;
          wr_exact_normal_solve(q->ws, h, WR_EXACT_FORCE, pa[k].fn, &warm, &rn);
          if (rn.nedge > 0) {
            if (getenv("WR_BENCH_VERBOSE") != NULL) {
              printf("  y %4.1f side %d: grid %dx%d cut the patch (%d edge elements), SH a %.2f b %.2f\n",
                     pos * 0.5, side, nx, ny, rn.nedge, pa[k].a * 1e3, pa[k].b * 1e3);
            }
            margin = 2.0 * margin + 0.2; /* the exact patch is larger: widen the grid */
            out->nedge++;
            continue;
          }
          const wr_contact_point *cp = &st.c[side][k];
          double xi = (r0 - cp->rolling_radius) / r0;
          double phi = (side == WR_LEFT ? -1.0 : 1.0) * sin(cp->angle) / r0;
          wr_exact_tang rt;
          wr_exact_tang_solve(q->ws, xi, 0.0, phi, mu, &warm, &rt);
          out->npatch++;
          out->itn += rn.iter;
          out->itt += rt.iter;
          out->fy_max = fmax(out->fy_max, fabs(rt.fy) / (mu * rn.fn));
          if (getenv("WR_BENCH_VERBOSE") != NULL) {
            printf(
                "  y %4.1f mm side %d k %d: grid %dx%d (%s) contact %d, a %.2f b %.2f mm, it "
                "%d/%d, "
                "xi %.2e phi %.3f, Fx %.3f Fy %.3f\n",
                pos * 0.5, side, k, nx, ny, warm.warm ? "warm" : "new", rn.ncontact, pa[k].a * 1e3,
                pa[k].b * 1e3, rn.iter, rt.iter, xi, phi, rt.fx / (mu * rn.fn),
                rt.fy / (mu * rn.fn));
          }
          break;
        }
      }
    }
    out->t_pos[pos] = bench_cpu_now() - t0;
    if (getenv("WR_BENCH_VERBOSE") != NULL) {
      printf("  y %4.1f mm: %.2f ms\n", pos * 0.5, out->t_pos[pos] * 1e3);
    }
  }
}

static void manchester(int reps, const wr_material *mat, double keep) {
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
  static slot sl[2][SLOTS];
  memset(sl, 0, sizeof sl);
  sweep_stats s;
  int sw = reps < 5 ? 5 : reps;
  double *tp = malloc(sizeof(double) * 21 * (size_t)sw), first = 0.0, fmax_pos = 0.0;
  printf(
      "# 2. Manchester A-2.2-like sweep (S1002/UIC60, y 0..10 mm, 54.5 kN per wheel, both "
      "wheels, all contacts, 0.2 mm elements)\n");
  for (int k = 0; k <= sw; ++k) {
    sweep(g, mat, sl, keep, &s);
    double tot = 0.0;
    for (int p = 0; p < 21; ++p) {
      tot += s.t_pos[p];
      if (k > 0) {
        tp[(k - 1) * 21 + p] = s.t_pos[p];
        fmax_pos = fmax(fmax_pos, s.t_pos[p]);
      }
    }
    if (k == 0) {
      first = tot / 21.0;
      printf(
          "first sweep (FFTW planning of %d grid sizes): %.1f ms per position; %d patches, %d "
          "regrids for a patch cut by the grid\n",
          s.nrealloc, first * 1e3, s.npatch, s.nedge);
    }
  }
  double mean = 0.0;
  for (int i = 0; i < 21 * sw; ++i) {
    mean += tp[i];
  }
  mean /= 21.0 * sw;
  printf(
      "later sweeps (%d): per position median %.2f ms, mean %.2f ms, max %.2f ms; %.1f patches "
      "per position; mean iterations normal %.1f, tangential %.1f; workspaces re-allocated "
      "%d per sweep; max |Fy|/(mu N) %.3f\n",
      sw, bench_median(tp, (size_t)(21 * sw)) * 1e3, mean * 1e3, fmax_pos * 1e3, s.npatch / 21.0,
      (double)s.itn / s.npatch, (double)s.itt / s.npatch, s.nrealloc, s.fy_max);
  for (int side = 0; side < 2; ++side) {
    for (int k = 0; k < SLOTS; ++k) {
      wr_exact_free(sl[side][k].ws);
    }
  }
  free(tp);
  wr_geom_free(g);
  wr_profile_free(w);
  wr_profile_free(r);
}

int main(int argc, char **argv) {
  int reps = argc > 1 ? atoi(argv[1]) : 21;
  if (reps < 1 || reps > 1000) {
    fprintf(stderr, "usage: exact [reps 1..1000]\n");
    return 2;
  }
  bench_print_machine(stdout);
  printf("# wr_exact: one thread, CPU time, FFTW_MEASURE plans\n");
  wr_material mat;
  wr_material_init(&mat, 2.0 * 82e9 * 1.28, 0.28);
  per_patch(reps, &mat);
  double keep = getenv("KEEP") ? atof(getenv("KEEP")) : 1.15;
  manchester(reps, &mat, keep);
  return 0;
}
