/* manchester.c -- the Manchester benchmark's "computational time for 1000
 * runs" ([MCB-Spec] tables 6.3, 6.4) per sub-case and model combination, for the
 * project's aims: A1.1 with every normal model, A2.2 with multi-Hertz +
 * FASTSIM, and A2.2 with exact normal + exact tangential (0.2 mm elements).
 *
 * One run = the sub-case's 21 positions in order on one wr_load (rigid search,
 * loaded wheelset, and for A-2 free rolling with the creep law).  Each
 * combination is timed over `reps` repetitions of a batch of runs (one run per
 * batch for the exact models); the median time per run is scaled to 1000 runs.
 *
 * usage: manchester [reps]   (default 11) */
#include "wheelrail/manchester.h"

#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "benchutil.h"
#include "wheelrail/load.h"
#include "wheelrail/rolling.h"

static wr_status one_run(wr_load *L, const wr_material *m, wr_mb_case c,
                         const wr_rolling_options *ro) {
  wr_status worst = WR_OK;
  for (int k = 0; k < WR_MB_NPOS; ++k) {
    double y, yaw;
    wr_mb_position(c, k, &y, &yaw);
    wr_status st = wr_load_solve(L, y, yaw);
    if (wr_is_error(st)) {
      worst = st;
      continue;
    }
    if (ro != NULL) {
      wr_rolling_result rr;
      st = ro->creep.model == WR_CREEP_EXACT ? wr_load_exact_prepare(L) : WR_OK;
      st = wr_is_error(st) ? st : wr_rolling_solve(L, m, ro, &rr);
      if (wr_is_error(st)) {
        worst = st;
      }
    }
  }
  return worst;
}

static void combo(wr_geom *g, const wr_material *m, wr_mb_case c, wr_normal_model nm, int tm,
                  int batch, int reps, double aim) {
  wr_load_options lo;
  wr_load_options_default(&lo);
  lo.model = nm;
  wr_load *L = NULL;
  if (wr_load_alloc(g, m, &lo, &L) != WR_OK) {
    printf("%-5s %-15s %-9s  cannot set up\n", wr_mb_case_name(c), wr_normal_model_name(nm),
           tm < 0 ? "-" : wr_creep_model_name((wr_creep_model)tm));
    return;
  }
  wr_rolling_options ro;
  wr_rolling_options_default(&ro);
  if (tm >= 0) {
    wr_creep_opts_init(&ro.creep, (wr_creep_model)tm);
  }
  const wr_rolling_options *rop = tm >= 0 ? &ro : NULL;
  wr_status st = one_run(L, m, c, rop); /* warm-up: workspaces, FFT plans, caches */
  double *t = malloc((size_t)reps * sizeof *t);
  for (int r = 0; r < reps; ++r) {
    double t0 = bench_cpu_now();
    for (int b = 0; b < batch; ++b) {
      wr_status s = one_run(L, m, c, rop);
      if (wr_is_error(s)) {
        st = s;
      }
    }
    t[r] = (bench_cpu_now() - t0) / batch;
  }
  double med = bench_median(t, (size_t)reps);
  printf("%-5s %-15s %-9s %10.3f s %10.1f us/position   aim %6.2f s  %s%s\n", wr_mb_case_name(c),
         wr_normal_model_name(nm), tm < 0 ? "-" : wr_creep_model_name((wr_creep_model)tm),
         med * 1000.0, med / WR_MB_NPOS * 1e6, aim, med * 1000.0 <= aim ? "met" : "missed",
         wr_is_error(st) ? "  (a position failed)" : "");
  free(t);
  wr_load_free(L);
}

int main(int argc, char **argv) {
  gsl_set_error_handler_off(); /* the application's choice (wheelrail/status.h) */
  int reps = argc > 1 ? atoi(argv[1]) : 11;
  if (reps < 1) {
    reps = 1;
  }
  wr_error err;
  wr_profile *w = NULL, *r = NULL;
  if (wr_profile_generate("S1002", NULL, &w, &err) != WR_OK ||
      wr_profile_generate("UIC60-MB", NULL, &r, &err) != WR_OK) {
    fprintf(stderr, "manchester: %s\n", err.msg);
    return 1;
  }
  wr_geom_options go;
  wr_geom_options_default(&go);
  go.max_gap = 1e-3;
  wr_geom *g = NULL;
  if (wr_geom_alloc(w, w, r, r, NULL, NULL, &go, &g, &err) != WR_OK) {
    fprintf(stderr, "manchester: %s\n", err.msg);
    return 1;
  }
  wr_material m;
  wr_material_init(&m, 2.1e11, 0.28);
  bench_print_machine(stdout);
  printf(
      "# S1002 / UIC60-MB generated, benchmark wheelset and track, 20 kN, mu 0.3, 2 m/s;\n"
      "# time for 1000 runs of the sub-case (21 positions), median of %d repetitions, one core\n",
      reps);
  printf("%-5s %-15s %-9s %12s %23s\n", "case", "normal", "tangent.", "1000 runs", "");
  combo(g, &m, WR_MB_A11, WR_NORMAL_HERTZ, -1, 20, reps, 0.3);
  combo(g, &m, WR_MB_A11, WR_NORMAL_MULTI_HERTZ, -1, 10, reps, 0.3);
  combo(g, &m, WR_MB_A11, WR_NORMAL_SEMI_HERTZ, -1, 3, reps, 3.0);
  combo(g, &m, WR_MB_A11, WR_NORMAL_KIK_PIOTROWSKI, -1, 3, reps, 3.0);
  combo(g, &m, WR_MB_A22, WR_NORMAL_MULTI_HERTZ, WR_CREEP_FASTSIM, 5, reps, 1.0);
  /* CONTACT: ~70 ms per position for exact normal + tangential (as timed when
   * the aim was set);
   * the aim is 3x faster: 21 x 70 ms / 3 per run */
  combo(g, &m, WR_MB_A22, WR_NORMAL_EXACT, WR_CREEP_EXACT, 1, reps, 21 * 0.070 / 3 * 1000.0);
  wr_geom_free(g);
  wr_profile_free(w);
  wr_profile_free(r);
  return 0;
}
