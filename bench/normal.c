/* normal.c -- per-call time of the normal-contact models (bench, not a test).
 *
 * Prints the CPU model (/proc/cpuinfo) and, for each case, the median over 41
 * batches of the time per call (a batch is many calls, long enough to time).
 * Cases: Hertz (eccentricity solved each call; shape cached), and on strip
 * gaps of 100 and 200 strips spanning 1.3x the overlap of a quadratic gap with
 * a wheel-rail ellipse ratio a/b = 0.6 (S1002/UIC60 tread-like): Hertz via
 * strips, the semi-Hertzian STRIPES and Kik-Piotrowski at a given approach,
 * and with the force prescribed (Brent on fn^(2/3)).
 * Budget (Manchester A1.1, 1000 runs x 21 positions x 2 wheels x ~5 evaluations
 * in <= 3 s): <= 14 us per evaluation all included; this module's target is
 * well under 5 us per STRIPES/KP evaluation and under 0.5 us per Hertz solve.
 *
 * Usage: build/bench/normal [repetition factor, default 1] */
#include "wheelrail/normal.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_ellint.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "wheelrail/hertz.h"

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t); /* CPU time: robust on a shared machine */
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static void cpu_model(char *buf, size_t n) {
  FILE *f = fopen("/proc/cpuinfo", "r");
  snprintf(buf, n, "unknown");
  if (f == NULL) {
    return;
  }
  char line[512];
  while (fgets(line, sizeof line, f)) {
    if (strncmp(line, "model name", 10) == 0) {
      char *c = strchr(line, ':');
      if (c != NULL) {
        snprintf(buf, n, "%s", c + 2);
        buf[strcspn(buf, "\n")] = '\0';
      }
      break;
    }
  }
  fclose(f);
}

/* the gap and the patch the models are timed on (their storage: the heap, set
 * up in main) */
static struct {
  wr_strips s;
  wr_patch p;
} g_bench;
static wr_material g_m;
static wr_normal_options g_o;
static volatile double g_sink;

typedef void (*bench_fn)(int k);

static void b_hertz(int k) {
  wr_hertz h;
  wr_hertz_solve(1.087, 0.3 + 1e-9 * k, 5e4, g_m.estar, &h);
  g_sink += h.a;
}
static wr_hertz_shape g_sh;
static void b_hertz_cached(int k) {
  wr_hertz h;
  wr_hertz_solve_shape(&g_sh, 1.087, 5e4 + k, g_m.estar, &h);
  g_sink += h.a;
}
static void b_model(int k) {
  (void)k;
  wr_normal_solve(&g_bench.s, &g_m, &g_o, &g_bench.p);
  g_sink += g_bench.p.fn;
}
static wr_hertz_shape g_cache;
static void b_model_cached(int k) {
  (void)k;
  wr_normal_options o = g_o;
  o.cache = &g_cache;
  wr_normal_solve(&g_bench.s, &g_m, &o, &g_bench.p);
  g_sink += g_bench.p.fn;
}
static void b_force(int k) {
  double sh;
  wr_normal_solve_force(&g_bench.s, &g_m, &g_o, 4e4 + k, &g_bench.p, &sh);
  g_sink += g_bench.p.fn;
}

/* median time per call [s] over 41 batches of `per` calls */
static double bench(bench_fn f, int per) {
  double t[41];
  for (int r = 0; r < 41; ++r) {
    double t0 = now();
    for (int k = 0; k < per; ++k) {
      f(k);
    }
    t[r] = (now() - t0) / per;
  }
  qsort(t, 41, sizeof t[0], cmp);
  return t[20];
}

static void make_gap(int n, double ab) {
  const double A = 0.5 / 0.46, delta = 1e-4;
  double g = 1.0 / ab;
  double B = A * gsl_sf_ellint_RD(0, 1, g * g, GSL_PREC_DOUBLE) /
             gsl_sf_ellint_RD(0, g * g, 1, GSL_PREC_DOUBLE);
  double du = 2.0 * 1.3 * sqrt(delta / B) / n;
  g_bench.s.n = n;
  g_bench.s.du = du;
  g_bench.s.iref = n / 2;
  for (int j = 0; j < n; ++j) {
    double u = (j - 0.5 * (n - 1)) * du;
    g_bench.s.u[j] = u;
    g_bench.s.h[j] = -delta + B * u * u;
    g_bench.s.ax[j] = A;
    g_bench.s.xc[j] = 0.0;
    g_bench.s.r[j] = 0.46;
    g_bench.s.ang[j] = 0.0;
  }
}

int main(int argc, char **argv) {
  gsl_set_error_handler_off(); /* the application's choice (wheelrail/status.h) */
  int rep = argc > 1 ? atoi(argv[1]) : 1;
  double *sbuf = malloc(WR_STRIPS_BUFLEN(WR_STRIPS_MAX) * sizeof *sbuf);
  double *pbuf = malloc(WR_PATCH_BUFLEN(WR_STRIPS_MAX) * sizeof *pbuf);
  if (sbuf == NULL || pbuf == NULL) {
    free(sbuf);
    free(pbuf);
    return 1;
  }
  wr_strips_init(&g_bench.s, WR_STRIPS_MAX, sbuf);
  wr_patch_init(&g_bench.p, WR_STRIPS_MAX, pbuf);
  if (rep < 1) {
    rep = 1;
  }
  char cpu[256];
  cpu_model(cpu, sizeof cpu);
  printf("# wheelrail normal-contact benchmark\n# CPU: %s\n", cpu);
  printf("# median over 41 batches of the thread CPU time per call\n");
  printf("%-52s %12s\n", "case", "median_us");
  wr_material_init(&g_m, 2.1e11, 0.28);
  wr_hertz_shape_solve(1.087, 0.3, &g_sh);
  printf("%-52s %12.4f\n", "hertz: wr_hertz_solve (eccentricity solve)",
         1e6 * bench(b_hertz, 2000 * rep));
  printf("%-52s %12.4f\n", "hertz: wr_hertz_solve_shape (cached shape)",
         1e6 * bench(b_hertz_cached, 20000 * rep));
  wr_normal_options_default(&g_o);
  const int ns[2] = {100, 200};
  const wr_normal_model models[3] = {WR_NORMAL_HERTZ, WR_NORMAL_SEMI_HERTZ,
                                     WR_NORMAL_KIK_PIOTROWSKI};
  const double ratios[2] = {0.6, 2.0};
  for (int r = 0; r < 2; ++r) {
    for (int i = 0; i < 2; ++i) {
      make_gap(ns[i], ratios[r]);
      for (int k = 0; k < 3; ++k) {
        g_o.model = models[k];
        char name[96];
        snprintf(name, sizeof name, "%s, %d strips, a/b %.1f: solve",
                 wr_normal_model_name(models[k]), ns[i], ratios[r]);
        printf("%-52s %12.4f\n", name, 1e6 * bench(b_model, 200 * rep));
        if (models[k] != WR_NORMAL_KIK_PIOTROWSKI) {
          wr_hertz_shape_invalidate(&g_cache);
          snprintf(name, sizeof name, "%s, %d strips, a/b %.1f: solve, cached",
                   wr_normal_model_name(models[k]), ns[i], ratios[r]);
          printf("%-52s %12.4f\n", name, 1e6 * bench(b_model_cached, 200 * rep));
        }
        snprintf(name, sizeof name, "%s, %d strips, a/b %.1f: force",
                 wr_normal_model_name(models[k]), ns[i], ratios[r]);
        printf("%-52s %12.4f\n", name, 1e6 * bench(b_force, 20 * rep));
      }
    }
  }
  /* yawed strips (lead/lag xc = 0.01 u): no left/right symmetry in x to exploit */
  make_gap(200, 0.6);
  for (int j = 0; j < g_bench.s.n; ++j) {
    g_bench.s.xc[j] = 0.01 * g_bench.s.u[j];
  }
  g_o.model = WR_NORMAL_KIK_PIOTROWSKI;
  printf("%-52s %12.4f\n", "kik-piotrowski, 200 strips, a/b 0.6, yawed: solve",
         1e6 * bench(b_model, 200 * rep));
  free(sbuf);
  free(pbuf);
  return g_sink == 12345.0;
}
