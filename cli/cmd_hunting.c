/* cmd_hunting.c -- wheelrail hunting: stability of a suspended wheelset
 * (seed 000 sec. 4.3, seed 002 eq. 16; docs/hunting.md). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

static const char usage[] =
    "usage: wheelrail hunting [--model A|B|C|FILE.yaml] [--speed-from KMH --speed-to KMH --step KMH]\n"
    "                         [--linear|--nonlinear] [--contact linear|flange|profile]\n"
    "                         [--stepper NAME] [--rtol X] [-o DIR]\n"
    "\n"
    "Hunting of the suspended wheelset: the linear 2-DOF model (eigenvalues, damping\n"
    "against speed, critical speed) and the nonlinear wheelset in the time domain\n"
    "(critical speed from the logarithmic decrement; limit cycles bounded by the flange).\n"
    "  --model NAME|FILE   built-in A (no suspension), B, C (B with a flange) or a YAML\n"
    "                      model file (docs/hunting.md); default B\n"
    "  --speed-from, --speed-to, --step KMH   the speed sweep; default 50 ... 400 step 10\n"
    "  --linear, --nonlinear   only one of the two (default both)\n"
    "  --contact NAME      nonlinear contact: linear (eq. 16), flange (conical tread, flange\n"
    "                      spring, saturated creep), profile (the library's full contact of\n"
    "                      real profiles: --wheel/--rail, --normal, --tangential; each\n"
    "                      wheel carries W/2; a wheel climbing its flange past the\n"
    "                      derailment limit stops that run with a message); default\n"
    "                      flange for a model with a flange, else linear\n"
    "  --wheel, --rail     profiles for --contact profile (default S1002, UIC60-MB)\n"
    "  --normal NAME       normal model for --contact profile (default multi-hertz)\n"
    "  --tangential NAME   creep law for --contact profile (default fastsim)\n"
    "  --y0 MM             initial lateral disturbance (default 1)\n"
    "  --time S            simulated time per speed (default 6)\n"
    "  --stepper NAME      rkf45, rkck, rk8pd, rk4, rk4imp, msbdf or split (docs/hunting.md);\n"
    "                      default rkf45, and split for --contact profile (one contact\n"
    "                      solve per step; within 0.6 % of rkf45 1e-6, 1.4-3x faster)\n"
    "  --rtol X            relative tolerance of the adaptive stepper (default 1e-4)\n"
    "  --no-plot           no PNG plots\n"
    "  -o DIR              output directory (default ./hunting): critical.csv\n"
    "                      (model,method,critical_speed_kmh), damping.csv, logdec.csv,\n"
    "                      response_below.csv, response_above.csv, cycles.csv and the plots\n";

/* The sweep's largest number of speeds. */
#define MAX_SPEEDS 10000
/* A speed count within this fraction of a step of an integer is that integer. */
#define SPEED_COUNT_TOL 1e-9
/* Absolute tolerances of the solver [m, rad] and [m/s, rad/s] (its defaults). */
#define ATOL_POS 1e-7
#define ATOL_VEL 1e-6
/* The responses below and above the critical speed: at these fractions of
 * it, sampled every RESPONSE_DT [s]. */
#define RESPONSE_BELOW 0.8
#define RESPONSE_ABOVE 1.2
#define RESPONSE_DT 5e-3
/* Limit cycles: at most MAX_CYCLES speeds; settle for CYCLE_SETTLE of the
 * time, measure over the rest, forces checked every CYCLE_DT [s] (the flange
 * force's peak in a 5 Hz cycle). */
#define MAX_CYCLES 64
#define CYCLE_SETTLE 0.6
#define CYCLE_MEASURE 0.4
#define CYCLE_DT 2e-3

static int path_join(char *buf, size_t n, const char *dir, const char *name) {
  return snprintf(buf, n, "%s/%s", dir, name) >= (int)n ? -1 : 0;
}

/* The decrement at each speed of the sweep, for wr_logdec_critical: a speed
 * that fails (derailment, no convergence, too few peaks) has no decrement
 * (NaN, with a message for the first two); progress on a terminal; an
 * interrupt stops the sweep (WR_EINTR). */
typedef struct {
  wr_hunting_sim *sim;
  const wr_hunting_decay_opts *o;
  size_t done, n;
} sweep_ctx;

static wr_status sweep_decay(double V, double *delta, void *ud) {
  sweep_ctx *c = ud;
  wr_status ls = wr_hunting_logdec_at(c->sim, V, c->o, delta);
  if (ls != WR_OK) {
    *delta = NAN;
    if (ls == WR_EDERAIL || ls == WR_ENOCONV) {
      fprintf(stderr, "wheelrail: hunting: decay at %.4g km/h: %s\n", V * 3.6,
              wr_hunting_sim_last_error(c->sim)->msg);
    }
  }
  c->done++;
  return cli_progress((void *)"hunting", c->done, c->n) ? WR_EINTR : WR_OK;
}

int cmd_hunting(int argc, char **argv) {
  const char *model_arg = "B", *dir = "hunting", *contact = NULL;
  const char *wheel = "S1002", *rail = "UIC60-MB", *normal = "multi-hertz", *tang = "fastsim";
  const char *stepper = NULL;
  double v0 = 50, v1 = 400, dv = 10, y0 = 1.0, tend = 6.0, rtol = 1e-4;
  int do_lin = 1, do_nl = 1, no_plot = 0;
  for (int i = 1; i < argc; ++i) {
    const char *v;
    int r;
    if (cli_flag(argv, i, "--help") || cli_flag(argv, i, "-h")) {
      fputs(usage, stdout);
      return EXIT_OK;
    }
    struct { const char *name; const char **dst; } str[] = {
        {"--model", &model_arg}, {"--contact", &contact}, {"--wheel", &wheel}, {"--rail", &rail},
        {"--normal", &normal},   {"--tangential", &tang}, {"-o", &dir},       {"--output", &dir},
        {"--stepper", &stepper}};
    struct { const char *name; double *dst; } num[] = {
        {"--speed-from", &v0}, {"--speed-to", &v1}, {"--step", &dv}, {"--y0", &y0}, {"--time", &tend},
        {"--rtol", &rtol}};
    int done = 0;
    for (size_t k = 0; k < sizeof str / sizeof str[0] && !done; ++k) {
      if ((r = cli_opt(argc, argv, &i, str[k].name, &v))) {
        if (r < 0) {
          return EXIT_USAGE;
        }
        *str[k].dst = v;
        done = 1;
      }
    }
    for (size_t k = 0; k < sizeof num / sizeof num[0] && !done; ++k) {
      if ((r = cli_opt(argc, argv, &i, num[k].name, &v))) {
        if (r < 0 || cli_number("hunting", num[k].name, v, num[k].dst)) {
          return EXIT_USAGE;
        }
        done = 1;
      }
    }
    if (done) {
      continue;
    }
    if (cli_flag(argv, i, "--linear")) {
      do_nl = 0;
      do_lin = 1;
    } else if (cli_flag(argv, i, "--nonlinear")) {
      do_lin = 0;
      do_nl = 1;
    } else if (cli_flag(argv, i, "--no-plot")) {
      no_plot = 1;
    } else {
      return cli_usage_error("hunting", "unknown option or argument \"%s\"", argv[i]);
    }
  }
  if (!(v0 > 0.0) || !(v1 > v0) || !(dv > 0.0) || (v1 - v0) / dv > MAX_SPEEDS) {
    return cli_usage_error("hunting", "need 0 < --speed-from < --speed-to and --step > 0");
  }
  if (!(y0 > 0.0) || !(tend > 0.5)) {
    return cli_usage_error("hunting", "need --y0 > 0 and --time > 0.5");
  }
  if (!(rtol > 0.0 && rtol <= 0.1)) {
    return cli_usage_error("hunting", "--rtol: a tolerance in (0, 0.1]");
  }
  wr_hunting_stepper stp = WR_HUNTING_RKF45;
  if (stepper != NULL && (wr_hunting_stepper_parse(stepper, &stp) != WR_OK ||
                          stp == WR_HUNTING_RK4_FIXED || stp == WR_HUNTING_SPLIT_FIXED)) {
    return cli_usage_error("hunting", "--stepper: rkf45, rkck, rk8pd, rk4, rk4imp, msbdf or split, "
                                      "not \"%s\"", stepper);
  }
  wr_error err;
  wr_error_clear(&err);
  wr_hunting_model m;
  if (wr_hunting_model_builtin(model_arg, &m) != WR_OK) {
    if (wr_hunting_model_read(model_arg, &m, &err) != WR_OK) {
      return cli_fail("hunting model", &err);
    }
  }
  if (contact == NULL) {
    contact = m.flange ? "flange" : "linear";
  }
  wr_hunting_contact_fn fn = NULL;
  void *ud = NULL;
  wr_hunting_profile_contact *pc = NULL;
  if (strcmp(contact, "linear") == 0) {
    fn = wr_hunting_contact_linear;
  } else if (strcmp(contact, "flange") == 0) {
    fn = wr_hunting_contact_flange;
  } else if (strcmp(contact, "profile") == 0) {
    fn = wr_hunting_contact_profile;
  } else {
    return cli_usage_error("hunting", "--contact: linear, flange or profile, not \"%s\"", contact);
  }
  if (wr_mkdir_p(dir, &err) != WR_OK) {
    return cli_fail("hunting", &err);
  }
  size_t nv = (size_t)floor((v1 - v0) / dv + SPEED_COUNT_TOL) + 1;
  double *V = malloc(nv * sizeof *V);
  if (V == NULL) {
    return cli_failf("hunting: out of memory");
  }
  for (size_t k = 0; k < nv; ++k) {
    V[k] = (v0 + (double)k * dv) / 3.6;
  }
  wr_hunting_critical_row rows[4];
  size_t nrows = 0;
  char path[2048];
  int rc = EXIT_OK;
  double vc_lin = NAN, vc_nl = NAN;
  if (do_lin) {
    wr_hunting_modes *modes = malloc(nv * sizeof *modes);
    if (modes == NULL) {
      rc = cli_failf("hunting: out of memory");
    } else if (wr_hunting_damping_table(&m, V, nv, modes) == WR_OK) {
      path_join(path, sizeof path, dir, "damping.csv");
      if (wr_hunting_damping_write(path, m.name, modes, nv, &err) != WR_OK) {
        rc = cli_fail("hunting", &err);
      }
    }
    free(modes);
    double freq;
    wr_status st = wr_hunting_linear_critical(&m, V[0], V[nv - 1], (int)nv, &vc_lin, &freq);
    if (st != WR_OK && st != WR_ERANGE) {
      rc = cli_failf("hunting: linear critical speed: %s", wr_strerror(st));
    }
    snprintf(rows[nrows].model, sizeof rows[nrows].model, "%s", m.name);
    snprintf(rows[nrows].method, sizeof rows[nrows].method, "linear-eigenvalue");
    rows[nrows++].vc = vc_lin;
    if (st == WR_ERANGE) {
      fprintf(stderr, "wheelrail: hunting: model %s has no linear critical speed in %.4g ... %.4g km/h%s\n",
              m.name, v0, v1, isnan(vc_lin) && wr_hunting_linear_growth(&m, V[0]) > 0.0 ? " (unstable at every speed)" : "");
    }
  }
  wr_hunting_sim *sim = NULL;
  if (do_nl && rc == EXIT_OK) {
    if (fn == wr_hunting_contact_profile) {
      wr_profile *w = NULL, *r = NULL;
      wr_normal_model nm;
      wr_creep_model cm;
      if (wr_normal_model_parse(normal, &nm) != WR_OK || nm == WR_NORMAL_EXACT) {
        free(V);
        return cli_usage_error("hunting", "--normal: hertz, multi-hertz, semi-hertz or kik-piotrowski");
      }
      if (wr_creep_model_parse(tang, &cm) != WR_OK) {
        free(V);
        return cli_usage_error("hunting", "--tangential: linear, johnson-vermeulen, shen-hedrick-elkins, polach or fastsim");
      }
      if (cli_load_profile(wheel, WR_PROFILE_WHEEL, 1.0 / 40.0, &w, &err) != WR_OK ||
          cli_load_profile(rail, WR_PROFILE_RAIL, 1.0 / 40.0, &r, &err) != WR_OK ||
          wr_hunting_profile_contact_alloc(w, r, NULL, NULL, nm, cm, m.W, m.E, m.nu, m.mu, &pc, &err) != WR_OK) {
        wr_profile_free(w);
        wr_profile_free(r);
        free(V);
        return cli_fail("hunting contact", &err);
      }
      wr_profile_free(w);
      wr_profile_free(r);
      ud = pc;
    }
    wr_status st = wr_hunting_sim_create(&m, fn, ud, &sim);
    if (st == WR_OK) {
      if (stepper == NULL && fn == wr_hunting_contact_profile) {
        stp = WR_HUNTING_SPLIT; /* one loaded-wheelset solve per step */
      }
      st = wr_hunting_sim_set_stepper(sim, stp);
    }
    if (st == WR_OK) {
      st = wr_hunting_sim_set_tolerances(sim, rtol, ATOL_POS, ATOL_VEL);
    }
    if (st != WR_OK) {
      rc = cli_failf("hunting: %s", wr_strerror(st));
    }
  }
  if (sim && rc == EXIT_OK) {
    wr_hunting_decay_opts dop;
    wr_hunting_decay_opts_default(&dop);
    dop.y0 = y0 * 1e-3;
    dop.t_end = tend;
    double *delta = malloc(nv * sizeof *delta);
    if (delta == NULL) {
      rc = cli_failf("hunting: out of memory");
    }
    /* the first change from decaying to growing, interpolated (no refining runs) */
    sweep_ctx sw = {sim, &dop, 0, nv};
    wr_status lc = WR_OK;
    if (rc == EXIT_OK && nv >= 2) {
      lc = wr_logdec_critical(sweep_decay, &sw, V, nv, 0.0, delta, &vc_nl);
    } else if (rc == EXIT_OK) {
      lc = sweep_decay(V[0], &delta[0], &sw); /* one speed: no crossing */
    }
    cli_progress_end();
    if (lc == WR_EINTR) {
      rc = EXIT_INTERRUPTED;
    } else if (lc != WR_OK && lc != WR_ERANGE) {
      rc = cli_failf("hunting: nonlinear critical speed: %s", wr_strerror(lc));
    }
    if (rc == EXIT_OK && !(delta[0] > 0.0) && isnan(vc_nl)) {
      fprintf(stderr, "wheelrail: hunting: the nonlinear wheelset does not decay at %.4g km/h\n", v0);
    }
    path_join(path, sizeof path, dir, "logdec.csv");
    wr_afile *af;
    FILE *fp;
    if (rc == EXIT_OK && wr_afile_open(path, &af, &fp, &err) == WR_OK) {
      fprintf(fp, "model,contact,speed_kmh,logdec\n");
      for (size_t k = 0; k < nv; ++k) {
        fprintf(fp, "%s,%s,%.6g,%.9g\n", m.name, contact, V[k] * 3.6, delta[k]);
      }
      if (wr_afile_commit(af, &err) != WR_OK) {
        rc = cli_fail("hunting", &err);
      }
    }
    free(delta);
    snprintf(rows[nrows].model, sizeof rows[nrows].model, "%s", m.name);
    snprintf(rows[nrows].method, sizeof rows[nrows].method, "logdec-%s", contact);
    rows[nrows++].vc = vc_nl;
    /* responses below and above the critical speed */
    double vc = isfinite(vc_nl) ? vc_nl : vc_lin;
    double vb = isfinite(vc) ? RESPONSE_BELOW * vc : V[0];
    double va = isfinite(vc) ? RESPONSE_ABOVE * vc : V[nv - 1];
    const char *names[2] = {"response_below.csv", "response_above.csv"};
    double vs[2] = {vb, va};
    size_t cap = (size_t)(tend / RESPONSE_DT) + 2;
    wr_hunting_sample *smp = rc == EXIT_OK ? malloc(cap * sizeof *smp) : NULL;
    if (rc == EXIT_OK && smp == NULL) {
      rc = cli_failf("hunting: out of memory");
    }
    for (int k = 0; k < 2 && rc == EXIT_OK; ++k) {
      double x0[4] = {y0 * 1e-3, 0, 0, 0};
      size_t n = 0;
      if (wr_hunting_sim_init(sim, vs[k], x0) != WR_OK ||
          wr_hunting_sim_run(sim, tend, RESPONSE_DT, smp, cap, &n) != WR_OK) {
        fprintf(stderr, "wheelrail: hunting: response at %.4g km/h: %s\n", vs[k] * 3.6,
                wr_hunting_sim_last_error(sim)->msg);
      }
      path_join(path, sizeof path, dir, names[k]);
      if (n > 0 && wr_hunting_series_write(path, smp, n, &err) != WR_OK) {
        rc = cli_fail("hunting", &err);
      }
    }
    free(smp);
    /* limit cycles above the critical speed */
    if (rc == EXIT_OK && isfinite(vc)) {
      wr_hunting_cycle cyc[MAX_CYCLES];
      size_t nc = 0;
      double x0[4] = {y0 * 1e-3, 0, 0, 0};
      for (size_t k = 0; k < nv && nc < MAX_CYCLES; ++k) {
        if (V[k] <= vc) {
          continue;
        }
        wr_status cs = wr_hunting_limit_cycle(sim, V[k], x0, CYCLE_SETTLE * tend,
                                              CYCLE_MEASURE * tend, CYCLE_DT, &cyc[nc]);
        if (cs == WR_OK) {
          nc++;
        } else {
          fprintf(stderr, "wheelrail: hunting: limit cycle at %.4g km/h: %s\n", V[k] * 3.6,
                  wr_hunting_sim_last_error(sim)->msg);
        }
      }
      path_join(path, sizeof path, dir, "cycles.csv");
      if (wr_hunting_cycles_write(path, m.name, cyc, nc, &err) != WR_OK) {
        rc = cli_fail("hunting", &err);
      }
    }
  }
  if (rc == EXIT_OK) {
    path_join(path, sizeof path, dir, "critical.csv");
    if (wr_hunting_critical_write(path, rows, nrows, &err) != WR_OK) {
      rc = cli_fail("hunting", &err);
    }
  }
  if (pc != NULL && wr_hunting_profile_contact_fallbacks(pc) > 0) {
    fprintf(stderr,
            "wheelrail: hunting: %ld of %ld loaded-wheelset solves could not give each wheel W/2 "
            "and balanced the vertical force at the rigid roll (a jump of the %s patch; "
            "docs/hunting.md section 6.5)\n",
            wr_hunting_profile_contact_fallbacks(pc), wr_hunting_profile_contact_solves(pc),
            normal);
  }
  wr_hunting_sim_free(sim);
  wr_hunting_profile_contact_free(pc);
  free(V);
  if (rc == EXIT_OK) {
    printf("model %s: critical speed", m.name);
    if (do_lin) {
      printf(" linear %.1f km/h%s", vc_lin * 3.6, do_nl ? "," : "");
    }
    if (do_nl) {
      printf(" nonlinear (%s) %.1f km/h", contact, vc_nl * 3.6);
    }
    int none = (do_lin && isnan(vc_lin)) || (do_nl && isnan(vc_nl));
    printf(" -> %s/critical.csv%s\n", dir, none ? " (nan: none in the sweep)" : "");
    if (!no_plot) {
      const char *args[] = {dir, NULL};
      if (cli_run_python("plot_hunting.py", args) != 0) {
        rc = cli_failf("hunting: the plots were not made (the tables in %s are complete)", dir);
      }
    }
  }
  return rc;
}
