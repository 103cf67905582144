/* exact.c -- benchmark of the exact half-space contact solver (wr_exact):
 * time per patch (normal + steady-rolling tangential) against the number of
 * elements, median of repetitions, on one core.
 *
 * Case: a circular Hertzian patch (semi-axes a = b) on an n x n grid of
 * 0.2 mm elements covering 1.1 x the patch, maximum pressure 1000 MPa,
 * G = 82 GPa, nu = 0.28; creepages xi = 1e-3, eta = 5e-4, phi = 0.2 1/m,
 * mu = 0.3 (partial slip).  "cold" starts from zero; "warm" re-solves from the
 * previous solution after perturbing the force by 1 % and the creepages by 5 %
 * (as between neighbouring wheelset positions of a sweep).
 * Usage: exact [reps]   (default 21 repetitions per size) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "wheelrail/exact.h"

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static double median(double *v, int n) {
  qsort(v, (size_t)n, sizeof *v, cmp);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static void cpu_model(char *buf, size_t n) {
  snprintf(buf, n, "unknown");
  FILE *f = fopen("/proc/cpuinfo", "r");
  if (f == NULL) {
    return;
  }
  char line[512];
  while (fgets(line, sizeof line, f) != NULL) {
    if (strncmp(line, "model name", 10) == 0) {
      char *c = strchr(line, ':');
      if (c != NULL) {
        c += 2;
        c[strcspn(c, "\n")] = '\0';
        snprintf(buf, n, "%s", c);
      }
      break;
    }
  }
  fclose(f);
}

int main(int argc, char **argv) {
  int reps = argc > 1 ? atoi(argv[1]) : 21;
  if (reps < 1 || reps > 1000) {
    fprintf(stderr, "usage: exact [reps 1..1000]\n");
    return 2;
  }
  char cpu[256];
  cpu_model(cpu, sizeof cpu);
  printf("# wr_exact benchmark: CPU %s, one thread, FFTW_MEASURE plans, %d repetitions\n", cpu,
         reps);
  printf("# circular Hertz patch, 0.2 mm elements, grid 1.1 x patch, p0 1000 MPa, mu 0.3,\n");
  printf("# xi 1e-3, eta 5e-4, phi 0.2 1/m; times are medians in ms\n");
  printf("%5s %7s %7s %8s %8s %8s %6s %6s %8s %8s %7s\n", "n", "elems", "patch", "alloc_ms",
         "norm_ms", "tang_ms", "it_n", "it_t", "total_ms", "warm_ms", "Fx/muN");
  wr_material mat;
  wr_material_init(&mat, 2.0 * 82e9 * 1.28, 0.28);
  const int sizes[] = {20, 32, 48, 66, 80, 96, 128};
  const double dx = 0.2e-3, p0 = 1000e6, mu = 0.3;
  double *tn = malloc(sizeof(double) * (size_t)reps), *tt = malloc(sizeof(double) * (size_t)reps);
  double *tw = malloc(sizeof(double) * (size_t)reps);
  for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; ++s) {
    int n = sizes[s];
    double a = n * dx / 2.2;
    double fn = 2.0 / 3.0 * 3.14159265358979323846 * a * a * p0;
    /* Hertz (circle): p0 = 2 E* a / (pi R), gap r^2 / (2R) */
    double R = 2.0 * mat.estar * a / (3.14159265358979323846 * p0);
    double t0 = now();
    wr_exact *ws;
    if (wr_exact_alloc(n, n, dx, dx, &mat, 0, &ws) != WR_OK) {
      fprintf(stderr, "alloc failed\n");
      return 1;
    }
    double talloc = now() - t0;
    double *h = malloc(sizeof(double) * (size_t)(n * n));
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        double x = wr_exact_x(ws, i), y = wr_exact_y(ws, j);
        h[i + n * j] = (x * x + y * y) / (2.0 * R);
      }
    }
    wr_exact_normal rn;
    wr_exact_tang rt;
    wr_exact_opts warm;
    wr_exact_opts_default(&warm);
    warm.warm = 1;
    for (int r = 0; r < reps; ++r) {
      t0 = now();
      wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, fn, NULL, &rn);
      double t1 = now();
      wr_exact_tang_solve(ws, 1e-3, 5e-4, 0.2, mu, NULL, &rt);
      double t2 = now();
      tn[r] = t1 - t0;
      tt[r] = t2 - t1;
      /* warm: perturbed neighbour state from the converged one */
      double f = 1.0 + 0.01 * ((r % 2) ? 1 : -1);
      t0 = now();
      wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, fn * f, &warm, &rn);
      wr_exact_tang_solve(ws, 1e-3 * (2.0 - f * f * f * f * f), 5e-4 * f, 0.2, mu, &warm, &rt);
      tw[r] = now() - t0;
    }
    wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, fn, NULL, &rn);
    wr_exact_tang_solve(ws, 1e-3, 5e-4, 0.2, mu, NULL, &rt);
    double mn = median(tn, reps) * 1e3, mt = median(tt, reps) * 1e3;
    printf("%5d %7d %7d %8.1f %8.3f %8.3f %6d %6d %8.3f %8.3f %7.4f\n", n, n * n, rn.ncontact,
           talloc * 1e3, mn, mt, rn.iter, rt.iter, mn + mt, median(tw, reps) * 1e3,
           rt.fx / (mu * rn.fn));
    free(h);
    wr_exact_free(ws);
  }
  free(tn);
  free(tt);
  free(tw);
  return 0;
}
