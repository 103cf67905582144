/* geometry.c -- benchmark of the rigid contact search: time per wheelset
 * position (both wheels, all contact points) on the default profiles at full
 * resolution (generated S1002 and benchmark UIC60, 0.2 mm steps: 772 and 667
 * points).
 *
 *   build/bench/geometry [reps]
 *
 * Cases: the Manchester sweeps A1.1 (y = 0 ... 10 mm in 0.5 mm steps, no yaw)
 * and A1.2 (with yaw 0 ... -24 mrad), each position solved after the previous
 * one as in a sweep or a time integration (warm start); and cold solves
 * (a fresh search at random positions, no warm start); and the A1.1 sweep with
 * the rails moved before every position as a time integration on irregular
 * track does (wr_geom_set_rails: displaced only, and displaced and rolled).
 * Prints the median over the repetitions of the CPU time per position. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "benchutil.h"
#include "wheelrail/wheelrail.h"

static double sweep(wr_geom *g, int yaw) {
  double t0 = bench_cpu_now();
  enum { REP = 50 };
  for (int r = 0; r < REP; ++r) {
    for (int k = 0; k <= 20; ++k) {
      wr_geom_state st;
      wr_geom_solve(g, k * 0.5e-3, yaw ? -k * 1.2e-3 : 0.0, &st);
    }
  }
  return (bench_cpu_now() - t0) / (REP * 21);
}

/* The A1.1 sweep with the rails set before each position: displaced by up
 * to 1 mm (rolled: and by up to 5 mrad), different per rail and step. */
static double sweep_rails(wr_geom *g, int rolled) {
  double t0 = bench_cpu_now();
  enum { REP = 50 };
  for (int r = 0; r < REP; ++r) {
    for (int k = 0; k <= 20; ++k) {
      double t = 0.1 * k;
      double roll = rolled ? 5e-3 : 0.0;
      wr_rail_pose p[2] = {{0.5e-3 * sin(t), 1e-3 * sin(1.3 * t), roll * sin(0.7 * t)},
                           {0.4e-3 * cos(t), -1e-3 * cos(1.1 * t), -0.8 * roll * cos(0.9 * t)}};
      wr_geom_set_rails(g, p);
      wr_geom_state st;
      wr_geom_solve(g, k * 0.5e-3, 0.0, &st);
    }
  }
  wr_geom_set_rails(g, NULL);
  return (bench_cpu_now() - t0) / (REP * 21);
}

int main(int argc, char **argv) {
  gsl_set_error_handler_off(); /* the application's choice (wheelrail/status.h) */
  int reps = argc > 1 ? atoi(argv[1]) : 21;
  if (reps < 1) {
    reps = 1;
  }
  wr_error err;
  wr_profile *w, *r;
  if (wr_profile_generate("S1002", NULL, &w, &err) ||
      wr_profile_generate("UIC60-MB", NULL, &r, &err)) {
    fprintf(stderr, "geometry: cannot generate the profiles\n");
    return 1;
  }
  wr_geom *g;
  if (wr_geom_alloc(w, w, r, r, NULL, NULL, NULL, &g, &err) != WR_OK) {
    fprintf(stderr, "geometry: cannot set up the wheelset\n");
    return 1;
  }
  bench_print_machine(stdout);
  printf("# profiles: S1002 %zu points, UIC60-MB %zu points; median of %d repetitions\n",
         wr_profile_npoints(w), wr_profile_npoints(r), reps);
  double *t = malloc((size_t)reps * sizeof *t);
  const char *names[2] = {"A1.1 sweep (no yaw), warm", "A1.2 sweep (yaw), warm"};
  for (int c = 0; c < 2; ++c) {
    for (int k = 0; k < reps; ++k) {
      t[k] = sweep(g, c);
    }
    printf("%-32s %8.2f us per position\n", names[c], bench_median(t, (size_t)reps) * 1e6);
  }
  const char *rnames[2] = {"A1.1 sweep, rails moved", "A1.1 sweep, rails moved+rolled"};
  for (int c = 0; c < 2; ++c) {
    for (int k = 0; k < reps; ++k) {
      t[k] = sweep_rails(g, c);
    }
    printf("%-32s %8.2f us per position\n", rnames[c], bench_median(t, (size_t)reps) * 1e6);
  }
  /* cold: a new wr_geom has no last solve; set-up cost excluded */
  unsigned seed = 1;
  for (int k = 0; k < reps; ++k) {
    double acc = 0.0;
    enum { COLD = 40 };
    for (int i = 0; i < COLD; ++i) {
      wr_geom *gc;
      wr_geom_alloc(w, w, r, r, NULL, NULL, NULL, &gc, &err);
      seed = seed * 1103515245u + 12345u;
      double y = ((double)((seed >> 8) % 2001) / 100.0 - 10.0) * 1e-3;
      seed = seed * 1103515245u + 12345u;
      double yaw = ((double)((seed >> 8) % 501) / 10.0 - 25.0) * 1e-3;
      /* the set-up solved y = 0: measure the jump to a random position */
      wr_geom_state st;
      double t0 = bench_cpu_now();
      wr_geom_solve(gc, y, yaw, &st);
      acc += bench_cpu_now() - t0;
      wr_geom_free(gc);
    }
    t[k] = acc / COLD;
  }
  printf("%-32s %8.2f us per position\n", "random positions, cold",
         bench_median(t, (size_t)reps) * 1e6);
  free(t);
  wr_geom_free(g);
  wr_profile_free(w);
  wr_profile_free(r);
  return 0;
}
