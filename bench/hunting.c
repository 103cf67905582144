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
 * repetitions; RHS evaluations per simulated second.
 *
 * Part 3, the full online contact of real profiles (S1002 / UIC60, provider
 * wr_hunting_contact_profile; aim: <= 20 ms CPU per simulated second
 * with multi-Hertz + FASTSIM): the library default (rkf45 1e-4) against the
 * split steppers and FASTSIM grids, below the critical speed (15 m/s, a
 * decaying motion), on a tread limit cycle (30 m/s) and on a flange-contact
 * one (60 m/s): provider calls, loaded-wheelset solves, steps
 * and rejected steps per simulated second, CPU (median) and the ratio to the
 * default in the same run; then the cost split into rigid search / load
 * sharing / creep by replaying one run's calls.  The accuracy of each setting
 * is in docs/hunting.md.
 *
 * Usage: hunting [repetitions]   (default 31) */
#include "wheelrail/hunting.h"

#include <gsl/gsl_errno.h>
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

/* ---- Part 3: the profile provider, with a breakdown of its cost ---- */

/* A recording wrapper around the profile provider: every call's kinematics,
 * for the replay that splits the cost into geometry / load sharing / creep. */
typedef struct recorder {
  wr_hunting_profile_contact *pc;
  wr_hunting_kin *k;
  size_t n, cap;
} recorder;

static wr_hunting_rc recording_provider(const wr_hunting_model *model, const wr_hunting_kin *kin,
                                        wr_hunting_forces *out, void *user_data) {
  recorder *r = user_data;
  if (r->n < r->cap) {
    r->k[r->n++] = *kin;
  }
  return wr_hunting_contact_profile(model, kin, out, r->pc);
}

/* One setting of part 3: stepper, tolerance or step, FASTSIM grid. */
typedef struct setting {
  const char *label;
  wr_normal_model normal;
  wr_hunting_stepper stepper;
  double rtol; /* adaptive steppers (atol = 1e-3 rtol m, 1e-2 rtol m/s as the defaults) */
  double h;    /* fixed steps [s] */
  int fs_n;    /* FASTSIM grid n x n (0: the provider's default, 12 x 12 midpoint) */
  int fs_mid;  /* FASTSIM midpoint scheme */
} setting;

static wr_hunting_profile_contact *make_provider(const setting *g, const wr_hunting_model *m,
                                                 const wr_profile *wp, const wr_profile *rp) {
  wr_error err;
  wr_hunting_profile_contact *pc = NULL;
  if (wr_hunting_profile_contact_alloc(wp, rp, NULL, NULL, g->normal, WR_CREEP_FASTSIM, m->W, m->E,
                                       m->nu, m->mu, &pc, &err) != WR_OK) {
    return NULL;
  }
  if (g->fs_n > 0) {
    wr_fastsim_opts fo;
    wr_fastsim_opts_init(&fo);
    fo.nx = fo.ny = g->fs_n;
    fo.scheme = g->fs_mid ? WR_FASTSIM_MIDPOINT : WR_FASTSIM_ORIGINAL;
    wr_hunting_profile_contact_set_fastsim(pc, &fo);
  }
  return pc;
}

static void configure(wr_hunting_sim *s, const setting *g) {
  wr_hunting_sim_set_stepper(s, g->stepper);
  if (g->stepper == WR_HUNTING_SPLIT_FIXED || g->stepper == WR_HUNTING_RK4_FIXED) {
    wr_hunting_sim_set_step(s, g->h);
  } else {
    wr_hunting_sim_set_tolerances(s, g->rtol, 1e-3 * g->rtol, 1e-2 * g->rtol);
  }
}

typedef struct breakdown {
  double geom, load, creep; /* CPU per solve / per call [s]: rigid search; loaded wheelset; creep */
  long solves, calls;       /* in the recorded run (1 s) */
} breakdown;

/* Replay the recorded calls of one run (same order, so the same warm starts),
 * in blocks: the rigid search alone (wr_geom_solve on a geometry with the
 * provider's options) and the loaded wheelset (wr_load_solve: rigid search +
 * load sharing) at every new pose, as the provider solves them; and the
 * creep part of every call, timed as a second provider call at the same pose
 * (creepages, FASTSIM, resultants).  Medians over reps. */
static breakdown replay(const recorder *r, const setting *g, const wr_hunting_model *m,
                        const wr_profile *wp, const wr_profile *rp, int reps) {
  breakdown b = {NAN, NAN, NAN, 0, (long)r->n};
  wr_error err;
  wr_geom_options go;
  wr_geom_options_default(&go);
  go.max_gap = 1e-3; /* as hunting_profile.c */
  wr_geom *geo = NULL;
  wr_material mat;
  wr_material_init(&mat, m->E, m->nu);
  wr_load_options lo;
  wr_load_options_default(&lo);
  lo.model = g->normal;
  lo.load = m->W;
  lo.tol = 1e-8;            /* as hunting_profile.c */
  lo.equal_wheel_loads = 1; /* as hunting_profile.c */
  wr_load *L = NULL;
  wr_hunting_profile_contact *pc = make_provider(g, m, wp, rp);
  double *tg = malloc((size_t)reps * sizeof *tg), *tl = malloc((size_t)reps * sizeof *tl);
  double *tc = malloc((size_t)reps * sizeof *tc);
  if (r->n == 0 || pc == NULL ||
      wr_geom_alloc(wp, wp, rp, rp, NULL, NULL, &go, &geo, &err) != WR_OK ||
      wr_load_alloc(geo, &mat, &lo, &L) != WR_OK) {
    goto done;
  }
  for (size_t i = 0; i < r->n; ++i) {
    b.solves += i == 0 || r->k[i].y != r->k[i - 1].y || r->k[i].psi != r->k[i - 1].psi;
  }
  wr_geom_state gs;
  wr_hunting_forces f;
  for (int k = 0; k < reps; ++k) {
    double c0 = bench_cpu_now();
    for (size_t i = 0; i < r->n; ++i) {
      if (i == 0 || r->k[i].y != r->k[i - 1].y || r->k[i].psi != r->k[i - 1].psi) {
        wr_geom_solve(geo, r->k[i].y, r->k[i].psi, &gs);
      }
    }
    double c1 = bench_cpu_now();
    for (size_t i = 0; i < r->n; ++i) {
      if (i == 0 || r->k[i].y != r->k[i - 1].y || r->k[i].psi != r->k[i - 1].psi) {
        wr_load_solve(L, r->k[i].y, r->k[i].psi);
      }
    }
    double c2 = bench_cpu_now(), sc = 0.0;
    for (size_t i = 0; i < r->n; ++i) {
      wr_hunting_contact_profile(m, &r->k[i], &f, pc);
      double c3 = bench_cpu_now();
      wr_hunting_contact_profile(m, &r->k[i], &f, pc); /* same pose: creep only */
      sc += bench_cpu_now() - c3;
    }
    tg[k] = (c1 - c0) / (double)b.solves;
    tl[k] = (c2 - c1) / (double)b.solves;
    tc[k] = sc / (double)r->n;
  }
  b.geom = bench_median(tg, (size_t)reps);
  b.load = bench_median(tl, (size_t)reps);
  b.creep = bench_median(tc, (size_t)reps);
done:
  free(tg);
  free(tl);
  free(tc);
  wr_hunting_profile_contact_free(pc);
  wr_load_free(L);
  wr_geom_free(geo);
  return b;
}

static void part3(const wr_hunting_model *m, int reps) {
  wr_error err;
  wr_profile *wp = NULL, *rp = NULL;
  if (wr_profile_generate("S1002", NULL, &wp, &err) != WR_OK ||
      wr_profile_generate("UIC60-MB", NULL, &rp, &err) != WR_OK) {
    printf("profiles: %s\n", err.msg);
    wr_profile_free(wp);
    return;
  }
  int rr = reps < 5 ? reps : 5;
  const setting set[] = {
      {"before: rkf45 1e-4, FASTSIM 20 orig", WR_NORMAL_MULTI_HERTZ, WR_HUNTING_RKF45, 1e-4, 0, 20,
       0},
      {"split 1e-4, FASTSIM 20 orig", WR_NORMAL_MULTI_HERTZ, WR_HUNTING_SPLIT, 1e-4, 0, 20, 0},
      {"split 1e-4, FASTSIM 12 mid (CLI default)", WR_NORMAL_MULTI_HERTZ, WR_HUNTING_SPLIT, 1e-4, 0,
       0, 0},
      {"split 1e-3, FASTSIM 12 mid", WR_NORMAL_MULTI_HERTZ, WR_HUNTING_SPLIT, 1e-3, 0, 0, 0},
      {"split-fixed 2 ms, FASTSIM 12 mid", WR_NORMAL_MULTI_HERTZ, WR_HUNTING_SPLIT_FIXED, 0, 2e-3,
       0, 0},
      {"before: rkf45 1e-4, FASTSIM 20 orig", WR_NORMAL_HERTZ, WR_HUNTING_RKF45, 1e-4, 0, 20, 0},
      {"split 1e-3, FASTSIM 12 mid", WR_NORMAL_HERTZ, WR_HUNTING_SPLIT, 1e-3, 0, 0, 0},
  };
  const int nset = (int)(sizeof set / sizeof set[0]);
  enum { NV = 3 };
  const double vv[NV] = {15.0, 30.0, 60.0}, yy[NV] = {3e-3, 3e-3, 6e-3};
  printf(
      "\n## Full online contact: S1002 / UIC60-MB, rigid search + load sharing + FASTSIM, "
      "model C's wheelset and suspension, 1 s from (y0, 0, 0, 0)\n\n");
  printf(
      "Critical speed 23.0 m/s (82.6 km/h).  15 m/s, y0 = 3 mm: the motion decays; 30 m/s, "
      "y0 = 3 mm: a tread limit cycle (|y| 3.3 mm); 60 m/s, y0 = 6 mm: a flange-contact "
      "limit cycle (|y| 6.6 mm, lateral wheel force 132 kN at the flange).  The accuracy "
      "of each setting: docs/hunting.md.  Median of %d runs, all in this run.\n\n",
      rr);
  printf(
      "| normal | setting | V [m/s] | calls per s | solves per s | steps per s | rejected "
      "per s | CPU per simulated s [ms] | vs before |\n");
  printf("|---|---|---|---|---|---|---|---|---|\n");
  breakdown *bd = calloc((size_t)nset * NV, sizeof *bd);
  double before[NV] = {NAN, NAN, NAN};
  for (int a = 0; a < nset; ++a) {
    const setting *g = &set[a];
    wr_hunting_profile_contact *pc = make_provider(g, m, wp, rp);
    if (pc == NULL) {
      printf("| %s | %s | set-up failed | | | | | | |\n", wr_normal_model_name(g->normal),
             g->label);
      continue;
    }
    wr_hunting_sim *s;
    wr_hunting_sim_create(m, wr_hunting_contact_profile, pc, &s);
    configure(s, g);
    if (a > 0 && g->stepper == WR_HUNTING_RKF45) {
      before[0] = before[1] = before[2] = NAN; /* a new "before" for the next normal model */
    }
    for (int k = 0; k < NV; ++k) {
      double x1[4] = {yy[k], 0.0, 0.0, 0.0};
      long s0 = wr_hunting_profile_contact_solves(pc);
      run q = measure(s, vv[k], x1, 1.0, rr);
      long ns = (wr_hunting_profile_contact_solves(pc) - s0) / rr;
      wr_hunting_stats st;
      wr_hunting_sim_get_stats(s, &st);
      if (g->stepper == WR_HUNTING_RKF45) {
        before[k] = q.cpu;
      }
      printf("| %s | %s | %g | %ld | %ld | %ld | %ld | %.1f | %.2f |\n",
             wr_normal_model_name(g->normal), g->label, vv[k], q.nrhs, ns, st.nsteps, st.nfailed,
             q.cpu * 1e3, before[k] / q.cpu);
      /* one more run through the recorder for the breakdown below */
      recorder r = {pc, NULL, 0, (size_t)q.nrhs + 1000};
      r.k = malloc(r.cap * sizeof *r.k);
      wr_hunting_sim *sr;
      wr_hunting_sim_create(m, recording_provider, &r, &sr);
      configure(sr, g);
      double x[4];
      wr_hunting_sim_init(sr, vv[k], x1);
      wr_hunting_sim_advance(sr, 1.0, x);
      wr_hunting_sim_free(sr);
      bd[NV * a + k] = replay(&r, g, m, wp, rp, rr);
      free(r.k);
    }
    wr_hunting_sim_free(s);
    wr_hunting_profile_contact_free(pc);
  }
  printf(
      "\nCost split by replaying the recorded calls of one run in order (same warm starts): "
      "rigid search = wr_geom_solve and load sharing = wr_load_solve minus it, at each new "
      "pose (solve); creep = a second provider call at the same pose (creepages, FASTSIM, "
      "resultants), at every call.  Per simulated second: solves x (search + sharing) + "
      "calls x creep.\n\n");
  printf(
      "| normal | setting | V [m/s] | solves | calls | search [us/solve] | sharing [us/solve] | "
      "creep [us/call] | search [ms/s] | sharing [ms/s] | creep [ms/s] | sum [ms/s] |\n");
  printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int a = 0; a < nset; ++a) {
    for (int k = 0; k < NV; ++k) {
      const breakdown *b = &bd[NV * a + k];
      double g = b->geom * (double)b->solves, l = (b->load - b->geom) * (double)b->solves;
      double c = b->creep * (double)b->calls;
      printf("| %s | %s | %g | %ld | %ld | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |\n",
             wr_normal_model_name(set[a].normal), set[a].label, vv[k], b->solves, b->calls,
             b->geom * 1e6, (b->load - b->geom) * 1e6, b->creep * 1e6, g * 1e3, l * 1e3, c * 1e3,
             (g + l + c) * 1e3);
    }
  }
  free(bd);
  wr_profile_free(wp);
  wr_profile_free(rp);
  printf("\nAim: <= 20 ms CPU per simulated second with multi-Hertz + FASTSIM.\n");
}

int main(int argc, char **argv) {
  gsl_set_error_handler_off(); /* the application's choice (wheelrail/integrate.h) */
  int reps = argc > 1 ? atoi(argv[1]) : 31;
  if (reps < 1) {
    reps = 1;
  }
  char cpu[256];
  bench_cpu_model(cpu, sizeof cpu);
  printf("# bench/hunting: suspended wheelset, model C, flanged provider\n");
  bench_print_machine(stdout);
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

  /* Part 3: the full online contact of real profiles (aim: <= 20 ms
   * CPU per simulated second with multi-Hertz + FASTSIM) */
  part3(&m, reps);
  return 0;
}
