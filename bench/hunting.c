/* bench/hunting.c -- CPU cost of the nonlinear wheelset in the time domain
 * (wheelrail/hunting.h), and the measurement behind the stepper choice.
 *
 * Part 1, stepper comparison: model C (flanged provider: saturated creep +
 * flange spring) from y0 = 8 mm, so that the flange closes every half period,
 * at 30 m/s (stable, fast creep-damping eigenvalues ~ -470 1/s: mildly stiff)
 * and 80 m/s (limit cycle in flange contact).  Each stepper at several
 * tolerances (or fixed steps) against a reference rk8pd run at rtol 1e-12:
 * error in y at t = 1 s [um], right-hand sides per simulated second, CPU per
 * simulated second (median).
 *
 * Part 2, the headline: CPU time for 1 s of simulated time with the default
 * stepper and tolerance (the library's defaults), flanged provider, median of
 * repetitions; RHS evaluations per simulated second.  The later full online
 * contact (multi-Hertz + FASTSIM) should stay <= 20 ms CPU per simulated
 * second: divide 20 ms by the RHS count to get the budget per contact call.
 *
 * Usage: hunting [repetitions]   (default 31) */
#include "wheelrail/hunting.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "benchutil.h"
#include "wheelrail/wheelrail.h"

typedef struct run {
  double y1;  /* y at t = 1 s */
  long nrhs;  /* per simulated second */
  double cpu; /* median CPU per simulated second [s] */
  int status;
} run;

static run measure(wr_hunting_sim *s, double V, const double *x0, double T, int reps) {
  run r = {NAN, 0, NAN, 0};
  double *t = malloc((size_t)reps * sizeof *t);
  for (int k = 0; k < reps; ++k) {
    double x[4];
    double c0 = bench_cpu_now();
    wr_hunting_sim_init(s, V, x0);
    r.status = wr_hunting_sim_advance(s, T, x);
    t[k] = (bench_cpu_now() - c0) / T;
    r.y1 = x[0];
  }
  wr_hunting_stats st;
  wr_hunting_sim_get_stats(s, &st);
  r.nrhs = (long)((double)st.nrhs / T);
  qsort(t, (size_t)reps, sizeof *t, bench_cmp);
  r.cpu = t[reps / 2];
  free(t);
  return r;
}

int main(int argc, char **argv) {
  int reps = argc > 1 ? atoi(argv[1]) : 31;
  if (reps < 1) {
    reps = 1;
  }
  char cpu[256];
  bench_cpu_model(cpu, sizeof cpu);
  printf("# bench/hunting: suspended wheelset, model C, flanged provider\n");
  printf("# CPU: %s; median of %d repetitions\n\n", cpu, reps);

  wr_hunting_model m;
  wr_hunting_model_builtin("C", &m);
  wr_hunting_sim *s;
  if (wr_hunting_sim_create(&m, wr_hunting_contact_flange, NULL, &s) != WR_OK) {
    return 1;
  }
  const double x0[4] = {8e-3, 0.0, 0.0, 0.0};
  const double speeds[2] = {30.0, 80.0};
  printf("## Stepper comparison (1 s from y0 = 8 mm; error against rk8pd at rtol 1e-12)\n\n");
  printf("| V [m/s] | stepper | rtol or step | error y(1 s) [um] | RHS per s | CPU per s [us] |\n");
  printf("|---|---|---|---|---|---|\n");
  for (int iv = 0; iv < 2; ++iv) {
    double V = speeds[iv];
    wr_hunting_sim_set_stepper(s, WR_HUNTING_RK8PD);
    wr_hunting_sim_set_tolerances(s, 1e-12, 1e-15, 1e-14);
    run ref = measure(s, V, x0, 1.0, 1);
    const double tols[3] = {1e-4, 1e-6, 1e-8};
    for (int k = WR_HUNTING_RKF45; k <= WR_HUNTING_MSBDF; ++k) {
      wr_hunting_sim_set_stepper(s, (wr_hunting_stepper)k);
      for (int j = 0; j < 3; ++j) {
        char label[32];
        if (k == WR_HUNTING_RK4_FIXED) {
          const double hs[3] = {10e-3, 5e-3, 1e-3};
          wr_hunting_sim_set_step(s, hs[j]);
          snprintf(label, sizeof label, "h = %g ms", hs[j] * 1e3);
        } else {
          wr_hunting_sim_set_step(s, 1e-3);
          wr_hunting_sim_set_tolerances(s, tols[j], tols[j] * 1e-3, tols[j] * 1e-2);
          snprintf(label, sizeof label, "%g", tols[j]);
        }
        run r = measure(s, V, x0, 1.0, reps);
        if (r.status != WR_OK) {
          printf("| %g | %s | %s | failed (%d) | | |\n", V,
                 wr_hunting_stepper_name((wr_hunting_stepper)k), label, r.status);
          continue;
        }
        printf("| %g | %s | %s | %.3g | %ld | %.1f |\n", V,
               wr_hunting_stepper_name((wr_hunting_stepper)k), label, fabs(r.y1 - ref.y1) * 1e6,
               r.nrhs, r.cpu * 1e6);
      }
    }
  }

  /* Part 2: library defaults. */
  wr_hunting_sim_free(s);
  wr_hunting_sim_create(&m, wr_hunting_contact_flange, NULL, &s);
  printf("\n## Headline: library defaults (%s, rtol 1e-4), 1 s simulated\n\n",
         wr_hunting_stepper_name(WR_HUNTING_RKF45));
  printf("| case | RHS per s | CPU per simulated s [us] |\n|---|---|---|\n");
  for (int iv = 0; iv < 2; ++iv) {
    /* 10 s so that the clock resolution does not matter; reported per second. */
    run r = measure(s, speeds[iv], x0, 10.0, reps);
    printf("| C, flanged provider, %g m/s, y0 = 8 mm | %ld | %.1f |\n", speeds[iv], r.nrhs,
           r.cpu * 1e6);
  }
  wr_hunting_sim_set_stepper(s, WR_HUNTING_RK4_FIXED);
  wr_hunting_sim_set_step(s, 5e-3);
  run r = measure(s, 80.0, x0, 10.0, reps);
  printf("| C, flanged provider, 80 m/s, rk4-fixed h = 5 ms | %ld | %.1f |\n", r.nrhs, r.cpu * 1e6);
  wr_hunting_sim_free(s);

  /* Part 3: the full online contact of real profiles (issue target <= 20 ms
   * CPU per simulated second with multi-Hertz + FASTSIM) */
  wr_error err;
  wr_profile *wp, *rp;
  wr_profile_generate("S1002", NULL, &wp, &err);
  wr_profile_generate("UIC60-MB", NULL, &rp, &err);
  printf("\n## Full online contact: S1002 / UIC60-MB, rigid search + load sharing + creep law, "
         "model C's wheelset and suspension, rkf45 rtol 1e-4\n\n");
  printf("| normal + tangential | V [m/s] | y0 [mm] | RHS per s | CPU per simulated s [ms] | CPU per RHS [us] |\n");
  printf("|---|---|---|---|---|---|\n");
  const wr_normal_model nms[2] = {WR_NORMAL_MULTI_HERTZ, WR_NORMAL_HERTZ};
  const double vv[2] = {15.0, 30.0}, yy[2] = {0.5e-3, 3e-3};
  for (int a = 0; a < 2; ++a) {
    wr_hunting_profile_contact *pc;
    if (wr_hunting_profile_contact_alloc(wp, rp, NULL, NULL, nms[a], WR_CREEP_FASTSIM, m.W, m.E, m.nu,
                                         m.mu, &pc, &err) != WR_OK) {
      printf("| %s + fastsim | set-up failed | | | | |\n", wr_normal_model_name(nms[a]));
      continue;
    }
    wr_hunting_sim_create(&m, wr_hunting_contact_profile, pc, &s);
    for (int k = 0; k < 2; ++k) {
      double x1[4] = {yy[k], 0.0, 0.0, 0.0};
      int rr = reps < 5 ? reps : 5;
      run q = measure(s, vv[k], x1, 1.0, rr);
      printf("| %s + fastsim | %g | %g | %ld | %.1f | %.1f |\n", wr_normal_model_name(nms[a]), vv[k],
             yy[k] * 1e3, q.nrhs, q.cpu * 1e3, q.nrhs > 0 ? q.cpu / (double)q.nrhs * 1e6 : NAN);
    }
    wr_hunting_sim_free(s);
    wr_hunting_profile_contact_free(pc);
  }
  wr_profile_free(wp);
  wr_profile_free(rp);
  printf("\nBudget for the full online contact at <= 20 ms CPU per simulated second:\n");
  printf("  20 ms / RHS-per-second = per-call budget of the contact provider (both wheels).\n");
  return 0;
}
