/* fastsim.c -- benchmark of the tangential models: FASTSIM on a 20 x 20 grid
 * (target: <= 3 us per patch on one core) and the time per call of every
 * creep law, the table lookup and the dispatch.
 *
 * Method: each timing is the median over NREP repetitions of a batch of
 * calls cycling through 16 creepage states (adhesion-dominated to full
 * slip, with and without spin), divided by the batch size.  Single thread.
 * Prints the CPU model from /proc/cpuinfo.  Usage: fastsim [nrep] */
#include "wheelrail/fastsim.h"

#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "machine.h"
#include "wheelrail/creep.h"
#include "wheelrail/creeptable.h"

#define NSTATE 16
#define MAXREP 1001

static wr_creepage states[NSTATE];
static volatile double sink;

typedef void (*work_fn)(int i, void *ctx);

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

/* Median time per call [s]. */
static double bench(work_fn fn, void *ctx, int batch, int nrep) {
  static double t[MAXREP];
  for (int i = 0; i < batch; ++i) { /* warm up */
    fn(i, ctx);
  }
  for (int r = 0; r < nrep; ++r) {
    double t0 = now();
    for (int i = 0; i < batch; ++i) {
      fn(i, ctx);
    }
    t[r] = (now() - t0) / batch;
  }
  qsort(t, (size_t)nrep, sizeof t[0], cmp);
  return t[nrep / 2];
}

typedef struct ctx {
  double a, b, fn, mu;
  wr_material m;
  wr_fastsim_opts fo;
  wr_fastsim_map *map;
  wr_polach_params pp;
  wr_creeptable *tab;
  wr_creep_opts co;
  wr_patch *patch;
} ctx;

static void run_fastsim(int i, void *p) {
  ctx *c = p;
  wr_creep_force f;
  wr_fastsim_solve(&c->fo, c->a, c->b, c->fn, &c->m, c->mu, &states[i % NSTATE], c->map, &f);
  sink += f.fx;
}
static void run_strips(int i, void *p) {
  ctx *c = p;
  wr_creep_force f;
  wr_fastsim_strips(&c->fo, c->patch, &c->m, c->mu, &states[i % NSTATE], NULL, &f);
  sink += f.fx;
}
static void run_linear(int i, void *p) {
  ctx *c = p;
  wr_creep_force f;
  wr_creep_linear(c->a, c->b, &c->m, &states[i % NSTATE], &f);
  sink += f.fx;
}
static void run_jv(int i, void *p) {
  ctx *c = p;
  wr_creep_force f;
  wr_creep_jv(c->a, c->b, c->fn, &c->m, c->mu, &states[i % NSTATE], &f);
  sink += f.fx;
}
static void run_she(int i, void *p) {
  ctx *c = p;
  wr_creep_force f;
  wr_creep_she(c->a, c->b, c->fn, &c->m, c->mu, &states[i % NSTATE], &f);
  sink += f.fx;
}
static void run_polach(int i, void *p) {
  ctx *c = p;
  wr_creep_force f;
  wr_creep_polach(c->a, c->b, c->fn, &c->m, &c->pp, c->mu, &states[i % NSTATE], &f);
  sink += f.fx;
}
static void run_table(int i, void *p) {
  ctx *c = p;
  wr_creep_force f;
  wr_creeptable_eval(c->tab, c->a, c->b, c->fn, &c->m, c->mu, &states[i % NSTATE], &f);
  sink += f.fx;
}
static void run_kalker(int i, void *p) {
  ctx *c = p;
  wr_kalker_coef k;
  wr_kalker_coef_eval(c->a * (1.0 + 1e-3 * (i % NSTATE)), c->b, c->m.nu, &k);
  sink += k.c11;
}
static void run_dispatch(int i, void *p) {
  ctx *c = p;
  wr_creep_force f;
  wr_creep_forces(&c->co, c->patch, &c->m, c->mu, &states[i % NSTATE], &f);
  sink += f.fx;
}

int main(int argc, char **argv) {
  gsl_set_error_handler_off(); /* the application's choice (wheelrail/status.h) */
  int nrep = argc > 1 ? atoi(argv[1]) : 201;
  if (nrep < 1 || nrep > MAXREP) {
    fprintf(stderr, "usage: fastsim [nrep 1..%d]\n", MAXREP);
    return 2;
  }
  char cpu[256];
  machine_cpu_model(cpu, sizeof cpu); /* cli/machine.c */
  printf("CPU: %s\n", cpu);
  printf("median of %d repetitions, single thread; 16 creepage states cycled\n\n", nrep);

  static ctx c;
  c.a = 6e-3;
  c.b = 5e-3;
  c.fn = 1e5;
  c.mu = 0.3;
  wr_material_init(&c.m, 2.1e11, 0.28);
  for (int s = 0; s < NSTATE; ++s) { /* from nearly full adhesion to full slip */
    double f = 1e-4 * (1 << (s % 8)), sg = s % 2 ? -1.0 : 1.0;
    states[s].xi = sg * f;
    states[s].eta = -0.5 * f;
    states[s].phi = s < 8 ? 0.0 : 200.0 * f;
    states[s].v = 20.0;
  }
  wr_fastsim_opts_init(&c.fo);

  printf("%-52s %10s\n", "model", "us/call");
  double t = bench(run_fastsim, &c, 2000, nrep);
  printf("%-52s %10.3f   (target <= 3 us)\n", "FASTSIM 20x20 strips, parabolic, FLEX3", 1e6 * t);
  c.fo.bound = WR_FASTSIM_ELLIPTIC;
  printf("%-52s %10.3f\n", "FASTSIM 20x20 strips, elliptic",
         1e6 * bench(run_fastsim, &c, 2000, nrep));
  c.fo.bound = WR_FASTSIM_PARABOLIC;
  c.fo.flex = WR_FASTSIM_FLEX1;
  printf("%-52s %10.3f\n", "FASTSIM 20x20 strips, one flexibility",
         1e6 * bench(run_fastsim, &c, 2000, nrep));
  c.fo.flex = WR_FASTSIM_FLEX3;
  wr_fastsim_map_alloc(20, 20, &c.map);
  printf("%-52s %10.3f\n", "FASTSIM 20x20 strips, with traction map",
         1e6 * bench(run_fastsim, &c, 2000, nrep));
  wr_fastsim_map_free(c.map);
  c.map = NULL;
  c.fo.nx = c.fo.ny = 40;
  printf("%-52s %10.3f\n", "FASTSIM 40x40 strips", 1e6 * bench(run_fastsim, &c, 500, nrep));
  c.fo.layout = WR_FASTSIM_RECT;
  c.fo.nx = 48;
  c.fo.ny = 44;
  printf("%-52s %10.3f\n", "FASTSIM 48x44 rectangular grid (CONTACT's setup)",
         1e6 * bench(run_fastsim, &c, 500, nrep));
  wr_fastsim_opts_init(&c.fo);

  /* a 40-strip Hertzian patch for the strip-wise solve and the dispatch */
  wr_patch patch;
  double pbuf[WR_PATCH_BUFLEN(40)]; /* the patch's storage */
  wr_patch_init(&patch, 40, pbuf);
  c.patch = &patch;
  {
    wr_patch *p = c.patch;
    p->fn = c.fn;
    p->a = c.a;
    p->b = c.b;
    p->area = 3.14159265358979 * c.a * c.b;
    p->p0 = 1.5 * c.fn / p->area;
    p->elliptic = 1;
    p->nstrip = 40;
    p->du = 2 * c.b / 40;
    for (int j = 0; j < 40; ++j) {
      double u = -c.b + (j + 0.5) * p->du, w = 1 - u * u / (c.b * c.b), q = w > 0 ? w : 0;
      p->u[j] = u;
      p->xl[j] = -c.a * sqrt(q);
      p->xr[j] = -p->xl[j];
      p->pm[j] = p->p0 * sqrt(q);
    }
  }
  printf("%-52s %10.3f\n", "FASTSIM strip-wise, 40 strips x 20 elements",
         1e6 * bench(run_strips, &c, 1000, nrep));

  printf("%-52s %10.3f\n", "Kalker coefficients (table + nu parabola)",
         1e6 * bench(run_kalker, &c, 20000, nrep));
  printf("%-52s %10.3f\n", "linear (Kalker)", 1e6 * bench(run_linear, &c, 20000, nrep));
  printf("%-52s %10.3f\n", "Johnson-Vermeulen", 1e6 * bench(run_jv, &c, 20000, nrep));
  printf("%-52s %10.3f\n", "Shen-Hedrick-Elkins", 1e6 * bench(run_she, &c, 20000, nrep));
  c.pp = wr_polach_params_1999();
  printf("%-52s %10.3f\n", "Polach 1999 (with spin)", 1e6 * bench(run_polach, &c, 20000, nrep));
  c.pp = wr_polach_params_2005_dry();
  printf("%-52s %10.3f\n", "Polach 2005 dry (falling friction)",
         1e6 * bench(run_polach, &c, 20000, nrep));

  wr_creeptable_spec sp;
  wr_creeptable_spec_init(&sp, c.m.nu);
  double tb0 = now();
  if (wr_creeptable_build(&sp, wr_creeptable_fastsim_source, NULL, &c.tab, NULL) == WR_OK) {
    printf("%-52s %10.3f s\n", "  (build the default FASTSIM table, once)", now() - tb0);
    printf("%-52s %10.3f\n", "table lookup (4-D multilinear)",
           1e6 * bench(run_table, &c, 20000, nrep));
  }
  wr_creep_opts_init(&c.co, WR_CREEP_SHEN_HEDRICK_ELKINS);
  printf("%-52s %10.3f\n", "dispatch -> SHE", 1e6 * bench(run_dispatch, &c, 20000, nrep));
  wr_creep_opts_init(&c.co, WR_CREEP_FASTSIM);
  printf("%-52s %10.3f\n", "dispatch -> FASTSIM 20x20", 1e6 * bench(run_dispatch, &c, 2000, nrep));
  wr_creeptable_free(c.tab);
  printf("\n(checksum %g)\n", sink);
  return 0;
}
