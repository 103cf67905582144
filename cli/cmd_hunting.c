/* cmd_hunting.c -- wheelrail hunting: stability of a suspended wheelset
 * ([MontenegroCalcada2023] sec. 4.3, [Iwnicki2003] eq. (16); docs/hunting.md). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

static const char usage[] =
    "usage: wheelrail hunting [--model A|B|C|FILE.yaml] [--speed-from KMH --speed-to KMH --step "
    "KMH]\n"
    "                         [--linear|--nonlinear] [--contact linear|flange|profile]\n"
    "                         [--stepper NAME] [--rtol X] [--no-profile-check] [--no-plot] [-o "
    "DIR]\n"
    "\n"
    "Hunting of the suspended wheelset: the linear 2-DOF model (eigenvalues, damping\n"
    "against speed, critical speed) and the nonlinear wheelset in the time domain\n"
    "(critical speed from the logarithmic decrement; limit cycles bounded by the flange).\n"
    "  --model NAME|FILE   built-in A (no suspension), B, C (B with a flange) or a YAML\n"
    "                      model file (docs/hunting.md); default B\n"
    "  --speed-from, --speed-to, --step KMH   the speed sweep, at least two speeds\n"
    "                      (at most 10000); default 50 ... 400 step 10\n"
    "  --linear, --nonlinear   only one of the two (default both)\n"
    "  --contact NAME      nonlinear contact: linear (eq. 16), flange (conical tread, flange\n"
    "                      spring, saturated creep), profile (the library's full contact of\n"
    "                      real profiles: --wheel/--rail, --normal, --tangential; each\n"
    "                      wheel carries W/2; a wheel climbing its flange past the\n"
    "                      derailment limit stops that run with a message); default\n"
    "                      flange for a model with a flange, else linear\n"
    "  --wheel, --rail     profiles for --contact profile (default S1002, UIC60-MB)\n"
    "  --no-profile-check  use profile files that do not look like a wheel or a rail\n"
    "  --normal NAME       normal model for --contact profile (default multi-hertz)\n"
    "  --tangential NAME   creep law for --contact profile (default fastsim)\n"
    "  --y0 MM             initial lateral disturbance (default 1)\n"
    "  --time S            simulated time per speed, 0.5 < S <= 10000 (default 6); the\n"
    "                      responses are written as they are computed (a row every 5 ms)\n"
    "  --stepper NAME      rkf45, rkck, rk8pd, rk4, rk4imp, msbdf or split (docs/hunting.md);\n"
    "                      default rkf45, and split for --contact profile (one contact\n"
    "                      solve per step; within 0.6 % of rkf45 1e-6, 1.4-3x faster)\n"
    "  --rtol X            relative tolerance of the adaptive stepper, 1e-12 ... 0.1\n"
    "                      (default 1e-4)\n"
    "  --no-plot           no PNG plots\n"
    "  -o DIR              output directory (default ./hunting): critical.csv\n"
    "                      (model,method,critical_speed_kmh), damping.csv, logdec.csv,\n"
    "                      response_below.csv, response_above.csv, cycles.csv and the plots\n"
    "Every option is checked before anything is written.  Speeds whose run fails are\n"
    "counted on stderr (exit 1 when none gives a decrement).  Ctrl-C or SIGTERM stops\n"
    "the run within a second (exit 130): the tables finished before it are kept,\n"
    "nothing half-written is left.\n";

/* The sweep's largest number of speeds. */
#define MAX_SPEEDS 10000
/* The simulated time per speed [s]: more than MIN_TIME (a few hunting
 * periods), at most MAX_TIME (each response table then has 2e6 rows). */
#define MIN_TIME 0.5
#define MAX_TIME 1e4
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

/* The command line, checked as a whole before anything is written. */
typedef struct {
  const char *model_arg, *dir, *contact, *wheel, *rail, *normal, *tang, *stepper;
  double v0, v1, dv, y0, tend, rtol;
  int do_lin, do_nl, no_plot;
  wr_hunting_stepper stp;
  wr_normal_model nm;
  wr_creep_model cm;
  size_t nv; /* speeds of the sweep */
} hunt_args;

/* A run: the model, its contact and solver, the sweep and what is done. */
typedef struct {
  const hunt_args *a;
  wr_hunting_model m;
  const char *contact;
  wr_hunting_contact_fn fn;
  wr_hunting_profile_contact *pc;
  wr_hunting_sim *sim;
  double *V;
  wr_hunting_critical_row rows[4];
  size_t nrows;
  double vc_lin, vc_nl;
  char done[160]; /* the tables written so far, for an interrupt's message */
  wr_error err;
  char *path; /* room for "<dir>/<longest output name>" (any length of -o) */
  size_t npath;
} hunt_run;

/* The longest output file name ("response_below.csv"), with room to spare. */
#define HUNT_NAME_ROOM 64

/* h->path = "<-o>/<name>" (name shorter than HUNT_NAME_ROOM). */
static const char *out_path(hunt_run *h, const char *name) {
  snprintf(h->path, h->npath, "%s/%s", h->a->dir, name);
  return h->path;
}

/* The solver's cancel request: SIGINT or SIGTERM came (checked every step). */
static int cancel_requested(void *ud) {
  (void)ud;
  return cli_interrupted != 0;
}

static void mark_done(hunt_run *h, const char *name) {
  size_t len = strlen(h->done);
  snprintf(h->done + len, sizeof h->done - len, "%s%s", len ? ", " : "", name);
}

/* An interrupt: say which tables are complete; EXIT_INTERRUPTED. */
static int interrupted(const hunt_run *h) {
  if (h->done[0]) {
    fprintf(stderr, "wheelrail: hunting: interrupted; %s in %s %s complete\n", h->done, h->a->dir,
            strchr(h->done, ',') ? "are" : "is");
  } else {
    fprintf(stderr, "wheelrail: hunting: interrupted; nothing written\n");
  }
  return EXIT_INTERRUPTED;
}

/* Options into *a: -1 to go on, else the exit code (--help, usage error). */
static int parse_args(int argc, char **argv, hunt_args *a) {
  for (int i = 1; i < argc; ++i) {
    const char *v;
    int r;
    if (cli_flag(argv, i, "--help") || cli_flag(argv, i, "-h")) {
      fputs(usage, stdout);
      return EXIT_OK;
    }
    struct {
      const char *name;
      const char **dst;
    } str[] = {{"--model", &a->model_arg},
               {"--contact", &a->contact},
               {"--wheel", &a->wheel},
               {"--rail", &a->rail},
               {"--normal", &a->normal},
               {"--tangential", &a->tang},
               {"-o", &a->dir},
               {"--output", &a->dir},
               {"--stepper", &a->stepper}};
    struct {
      const char *name;
      double *dst;
    } num[] = {{"--speed-from", &a->v0}, {"--speed-to", &a->v1}, {"--step", &a->dv},
               {"--y0", &a->y0},         {"--time", &a->tend},   {"--rtol", &a->rtol}};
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
      a->do_nl = 0;
      a->do_lin = 1;
    } else if (cli_flag(argv, i, "--nonlinear")) {
      a->do_lin = 0;
      a->do_nl = 1;
    } else if (cli_flag(argv, i, "--no-plot")) {
      a->no_plot = 1;
    } else if (cli_flag(argv, i, "--no-profile-check")) {
      cli_profile_unchecked = 1;
    } else {
      return cli_usage_error("hunting", "unknown option or argument \"%s\"", argv[i]);
    }
  }
  return -1;
}

/* Every option's range and name (EXIT_OK or a usage error). */
static int check_args(hunt_args *a) {
  if (!(a->v0 > 0.0) || !(a->v1 > a->v0) || !(a->dv > 0.0) ||
      (a->v1 - a->v0) / a->dv > MAX_SPEEDS) {
    return cli_usage_error("hunting",
                           "need 0 < --speed-from < --speed-to and --step > 0, "
                           "at most %d speeds",
                           MAX_SPEEDS);
  }
  a->nv = (size_t)floor((a->v1 - a->v0) / a->dv + SPEED_COUNT_TOL) + 1;
  if (a->nv < 2) {
    return cli_usage_error("hunting",
                           "--speed-from %g --speed-to %g --step %g is one speed; a "
                           "critical speed needs two or more (--step at most %g)",
                           a->v0, a->v1, a->dv, a->v1 - a->v0);
  }
  if (!(a->y0 > 0.0)) {
    return cli_usage_error("hunting", "--y0: need > 0 mm");
  }
  if (!(a->tend > MIN_TIME && a->tend <= MAX_TIME)) {
    return cli_usage_error("hunting", "--time: need %g < S <= %g s", MIN_TIME, MAX_TIME);
  }
  if (!(a->rtol >= WR_HUNTING_RTOL_MIN && a->rtol <= WR_HUNTING_RTOL_MAX)) {
    return cli_usage_error("hunting",
                           "--rtol: a tolerance in [%g, %g] (a smaller one is below "
                           "the round-off of a step and cannot converge)",
                           WR_HUNTING_RTOL_MIN, WR_HUNTING_RTOL_MAX);
  }
  if (a->stepper != NULL && (wr_hunting_stepper_parse(a->stepper, &a->stp) != WR_OK ||
                             a->stp == WR_HUNTING_RK4_FIXED || a->stp == WR_HUNTING_SPLIT_FIXED)) {
    return cli_usage_error("hunting",
                           "--stepper: rkf45, rkck, rk8pd, rk4, rk4imp, msbdf or split, "
                           "not \"%s\"",
                           a->stepper);
  }
  if (a->contact != NULL && strcmp(a->contact, "linear") != 0 &&
      strcmp(a->contact, "flange") != 0 && strcmp(a->contact, "profile") != 0) {
    return cli_usage_error("hunting", "--contact: linear, flange or profile, not \"%s\"",
                           a->contact);
  }
  if (wr_normal_model_parse(a->normal, &a->nm) != WR_OK || a->nm == WR_NORMAL_EXACT) {
    return cli_usage_error("hunting", "--normal: hertz, multi-hertz, semi-hertz or kik-piotrowski");
  }
  if (wr_creep_model_parse(a->tang, &a->cm) != WR_OK) {
    return cli_usage_error("hunting",
                           "--tangential: linear, johnson-vermeulen, shen-hedrick-elkins, "
                           "polach or fastsim");
  }
  return EXIT_OK;
}

/* The profile contact of --contact profile (its profiles loaded and checked). */
static int setup_profile(hunt_run *h) {
  const hunt_args *a = h->a;
  wr_profile *w = NULL, *r = NULL;
  wr_status st = cli_load_profile(a->wheel, WR_PROFILE_WHEEL, 1.0 / 40.0, &w, &h->err);
  if (st == WR_OK) {
    st = cli_load_profile(a->rail, WR_PROFILE_RAIL, 1.0 / 40.0, &r, &h->err);
  }
  if (st == WR_OK) {
    st = wr_hunting_profile_contact_alloc(w, r, NULL, NULL, a->nm, a->cm, h->m.W, h->m.E, h->m.nu,
                                          h->m.mu, &h->pc, &h->err);
  }
  wr_profile_free(w);
  wr_profile_free(r);
  return st == WR_OK ? EXIT_OK : cli_fail("hunting contact", &h->err);
}

/* Model, contact provider and solver: everything that can fail on the
 * inputs, before any output. */
static int setup(hunt_run *h) {
  const hunt_args *a = h->a;
  if (wr_hunting_model_builtin(a->model_arg, &h->m) != WR_OK &&
      wr_hunting_model_read(a->model_arg, &h->m, &h->err) != WR_OK) {
    return cli_fail("hunting model", &h->err);
  }
  h->contact = a->contact != NULL ? a->contact : h->m.flange ? "flange" : "linear";
  h->fn = strcmp(h->contact, "linear") == 0   ? wr_hunting_contact_linear
          : strcmp(h->contact, "flange") == 0 ? wr_hunting_contact_flange
                                              : wr_hunting_contact_profile;
  if (!a->do_nl) {
    return EXIT_OK;
  }
  int rc = h->fn == wr_hunting_contact_profile ? setup_profile(h) : EXIT_OK;
  if (rc != EXIT_OK) {
    return rc;
  }
  wr_status st = wr_hunting_sim_create(&h->m, h->fn, h->pc, &h->sim);
  wr_hunting_stepper stp = a->stp;
  if (a->stepper == NULL && h->fn == wr_hunting_contact_profile) {
    stp = WR_HUNTING_SPLIT; /* one loaded-wheelset solve per step */
  }
  if (st == WR_OK) {
    st = wr_hunting_sim_set_stepper(h->sim, stp);
  }
  if (st == WR_OK) {
    st = wr_hunting_sim_set_tolerances(h->sim, a->rtol, ATOL_POS, ATOL_VEL);
  }
  if (st == WR_OK) {
    st = wr_hunting_sim_set_cancel(h->sim, cancel_requested, NULL);
  }
  return st == WR_OK ? EXIT_OK : cli_failf("hunting: %s", wr_strerror(st));
}

/* The linear model: damping.csv and the linear critical speed. */
static int run_linear(hunt_run *h) {
  const hunt_args *a = h->a;
  size_t nv = a->nv;
  int rc = EXIT_OK;
  wr_hunting_modes *modes = malloc(nv * sizeof *modes);
  if (modes == NULL) {
    return cli_failf("hunting: out of memory");
  }
  wr_status st = wr_hunting_damping_table(&h->m, h->V, nv, modes);
  if (st != WR_OK) {
    rc = cli_failf("hunting: damping table of model %s: %s", h->m.name, wr_strerror(st));
  } else {
    const char *path = out_path(h, "damping.csv");
    if (wr_hunting_damping_write(path, h->m.name, modes, nv, &h->err) != WR_OK) {
      rc = cli_fail("hunting", &h->err);
    } else {
      mark_done(h, "damping.csv");
    }
  }
  free(modes);
  if (rc != EXIT_OK) {
    return rc;
  }
  double freq;
  st = wr_hunting_linear_critical(&h->m, h->V[0], h->V[nv - 1], (int)nv, &h->vc_lin, &freq);
  if (st != WR_OK && st != WR_ERANGE) {
    return cli_failf("hunting: linear critical speed: %s", wr_strerror(st));
  }
  snprintf(h->rows[h->nrows].model, sizeof h->rows[h->nrows].model, "%s", h->m.name);
  snprintf(h->rows[h->nrows].method, sizeof h->rows[h->nrows].method, "linear-eigenvalue");
  h->rows[h->nrows++].vc = h->vc_lin;
  if (st == WR_ERANGE) {
    fprintf(stderr,
            "wheelrail: hunting: model %s has no linear critical speed in %.4g ... %.4g km/h%s\n",
            h->m.name, a->v0, a->v1,
            isnan(h->vc_lin) && wr_hunting_linear_growth(&h->m, h->V[0]) > 0.0
                ? " (unstable at every speed)"
                : "");
  }
  return EXIT_OK;
}

/* The decrement at each speed of the sweep, for wr_logdec_critical: a speed
 * that fails (derailment, no convergence) has no decrement (NaN, with a
 * message, counted), nor one with too few peaks (counted); progress on a
 * terminal; an interrupt stops the sweep (WR_EINTR). */
typedef struct {
  wr_hunting_sim *sim;
  const wr_hunting_decay_opts *o;
  size_t done, n, failed, few;
} sweep_ctx;

static wr_status sweep_decay(double V, double *delta, void *ud) {
  sweep_ctx *c = ud;
  wr_status ls = wr_hunting_logdec_at(c->sim, V, c->o, delta);
  if (ls == WR_EINTR) {
    return WR_EINTR;
  }
  if (ls != WR_OK) {
    *delta = NAN;
    if (ls == WR_ERANGE) {
      c->few++;
    } else {
      c->failed++;
      fprintf(stderr, "wheelrail: hunting: decay at %.4g km/h: %s\n", V * 3.6,
              ls == WR_EDERAIL || ls == WR_ENOCONV ? wr_hunting_sim_last_error(c->sim)->msg
                                                   : wr_strerror(ls));
    }
  }
  c->done++;
  return cli_progress((void *)"hunting", c->done, c->n) ? WR_EINTR : WR_OK;
}

/* The nonlinear sweep: logdec.csv and the critical speed from the decrement. */
static int run_sweep(hunt_run *h) {
  const hunt_args *a = h->a;
  size_t nv = a->nv;
  wr_hunting_decay_opts dop;
  wr_hunting_decay_opts_default(&dop);
  dop.y0 = a->y0 * 1e-3;
  dop.t_end = a->tend;
  double *delta = malloc(nv * sizeof *delta);
  if (delta == NULL) {
    return cli_failf("hunting: out of memory");
  }
  /* the first change from decaying to growing, interpolated (no refining runs) */
  sweep_ctx sw = {h->sim, &dop, 0, nv, 0, 0};
  wr_status lc = wr_logdec_critical(sweep_decay, &sw, h->V, nv, 0.0, delta, &h->vc_nl);
  cli_progress_end();
  int rc = EXIT_OK;
  if (lc == WR_EINTR) {
    rc = interrupted(h);
  } else if (lc != WR_OK && lc != WR_ERANGE) {
    rc = cli_failf("hunting: nonlinear critical speed: %s", wr_strerror(lc));
  }
  if (rc == EXIT_OK && sw.failed > 0) {
    fprintf(stderr, "wheelrail: hunting: %zu of %zu speeds failed (nan in logdec.csv)\n", sw.failed,
            nv);
  }
  size_t first = 0; /* the first speed with a decrement */
  while (first < nv && isnan(delta[first])) {
    ++first;
  }
  if (rc == EXIT_OK && first < nv && !(delta[first] > 0.0) && isnan(h->vc_nl)) {
    fprintf(stderr, "wheelrail: hunting: the nonlinear wheelset does not decay at %.4g km/h\n",
            h->V[first] * 3.6);
  }
  const char *path = out_path(h, "logdec.csv");
  if (rc == EXIT_OK) {
    if (wr_hunting_logdec_write(path, h->m.name, h->contact, h->V, delta, nv, &h->err) != WR_OK) {
      rc = cli_fail("hunting", &h->err);
    } else {
      mark_done(h, "logdec.csv");
    }
  }
  free(delta);
  if (rc == EXIT_OK && first == nv) {
    return cli_failf(
        "hunting: no speed gave a decrement (%zu failed, %zu with fewer than %zu "
        "peaks above %g mm within --time %g s)",
        sw.failed, sw.few, dop.skip + 2, dop.p_floor * 1e3, a->tend);
  }
  snprintf(h->rows[h->nrows].model, sizeof h->rows[h->nrows].model, "%s", h->m.name);
  snprintf(h->rows[h->nrows].method, sizeof h->rows[h->nrows].method, "logdec-%s", h->contact);
  h->rows[h->nrows++].vc = h->vc_nl;
  return rc;
}

static int write_critical(hunt_run *h) {
  const char *path = out_path(h, "critical.csv");
  if (wr_hunting_critical_write(path, h->rows, h->nrows, &h->err) != WR_OK) {
    return cli_fail("hunting", &h->err);
  }
  mark_done(h, "critical.csv");
  return EXIT_OK;
}

/* wr_hunting_sim_stream's sink: one row of the series file. */
static wr_status write_sample(const wr_hunting_sample *smp, void *fp) {
  wr_hunting_series_row(fp, smp);
  return ferror((FILE *)fp) ? WR_EIO : WR_OK;
}

/* One response, streamed into its file (kept when it has rows, even if the
 * run stopped early; removed on an interrupt). */
static int run_response(hunt_run *h, double V, const char *name) {
  const char *path = out_path(h, name);
  wr_afile *af;
  FILE *fp;
  if (wr_afile_open(path, &af, &fp, &h->err) != WR_OK) {
    return cli_fail("hunting", &h->err);
  }
  wr_hunting_series_header(fp);
  double x0[4] = {h->a->y0 * 1e-3, 0, 0, 0};
  size_t n = 0;
  wr_status st = wr_hunting_sim_init(h->sim, V, x0);
  if (st == WR_OK) {
    st = wr_hunting_sim_stream(h->sim, h->a->tend, RESPONSE_DT, write_sample, fp, &n);
  }
  if (st == WR_EINTR) {
    wr_afile_abort(af);
    return interrupted(h);
  }
  if (st != WR_OK && st != WR_EIO) {
    fprintf(stderr, "wheelrail: hunting: response at %.4g km/h: %s\n", V * 3.6,
            wr_hunting_sim_last_error(h->sim)->msg);
  }
  if (n == 0 && st != WR_EIO) {
    wr_afile_abort(af);
    return EXIT_OK;
  }
  if (wr_afile_commit(af, &h->err) != WR_OK) {
    return cli_fail("hunting", &h->err);
  }
  mark_done(h, name);
  return EXIT_OK;
}

/* Limit cycles above the critical speed vc: cycles.csv. */
static int run_cycles(hunt_run *h, double vc) {
  wr_hunting_cycle cyc[MAX_CYCLES];
  size_t nc = 0;
  double x0[4] = {h->a->y0 * 1e-3, 0, 0, 0};
  double tend = h->a->tend;
  for (size_t k = 0; k < h->a->nv && nc < MAX_CYCLES; ++k) {
    if (h->V[k] <= vc) {
      continue;
    }
    wr_status cs = wr_hunting_limit_cycle(h->sim, h->V[k], x0, CYCLE_SETTLE * tend,
                                          CYCLE_MEASURE * tend, CYCLE_DT, &cyc[nc]);
    if (cs == WR_EINTR) {
      return interrupted(h);
    }
    if (cs == WR_OK) {
      nc++;
    } else {
      fprintf(stderr, "wheelrail: hunting: limit cycle at %.4g km/h: %s\n", h->V[k] * 3.6,
              wr_hunting_sim_last_error(h->sim)->msg);
    }
  }
  const char *path = out_path(h, "cycles.csv");
  if (wr_hunting_cycles_write(path, h->m.name, cyc, nc, &h->err) != WR_OK) {
    return cli_fail("hunting", &h->err);
  }
  mark_done(h, "cycles.csv");
  return EXIT_OK;
}

/* The nonlinear part: the sweep, critical.csv, the responses below and above
 * the critical speed, the limit cycles. */
static int run_nonlinear(hunt_run *h) {
  int rc = run_sweep(h);
  if (rc == EXIT_OK) {
    rc = write_critical(h);
  }
  double vc = isfinite(h->vc_nl) ? h->vc_nl : h->vc_lin;
  double vs[2] = {isfinite(vc) ? RESPONSE_BELOW * vc : h->V[0],
                  isfinite(vc) ? RESPONSE_ABOVE * vc : h->V[h->a->nv - 1]};
  const char *names[2] = {"response_below.csv", "response_above.csv"};
  for (int k = 0; k < 2 && rc == EXIT_OK; ++k) {
    rc = run_response(h, vs[k], names[k]);
  }
  if (rc == EXIT_OK && isfinite(vc)) {
    rc = run_cycles(h, vc);
  }
  return rc;
}

/* The summary line and the plots. */
static int finish(hunt_run *h) {
  const hunt_args *a = h->a;
  printf("model %s: critical speed", h->m.name);
  if (a->do_lin) {
    printf(" linear %.1f km/h%s", h->vc_lin * 3.6, a->do_nl ? "," : "");
  }
  if (a->do_nl) {
    printf(" nonlinear (%s) %.1f km/h", h->contact, h->vc_nl * 3.6);
  }
  int none = (a->do_lin && isnan(h->vc_lin)) || (a->do_nl && isnan(h->vc_nl));
  printf(" -> %s/critical.csv%s\n", a->dir, none ? " (nan: none in the sweep)" : "");
  if (a->no_plot) {
    return EXIT_OK;
  }
  const char *args[] = {a->dir, NULL};
  int pr = cli_run_python("plot_hunting.py", args);
  if (pr == CLI_PYTHON_INTERRUPTED) {
    char what[2100];
    snprintf(what, sizeof what, "the tables in %s", a->dir);
    return cli_interrupted_plot(what);
  }
  if (pr != 0) {
    return cli_failf("hunting: the plots were not made (the tables in %s are complete)", a->dir);
  }
  return EXIT_OK;
}

static int run(hunt_run *h) {
  int rc = setup(h);
  if (rc != EXIT_OK) {
    return rc;
  }
  if (wr_mkdir_p(h->a->dir, &h->err) != WR_OK) {
    return cli_fail("hunting", &h->err);
  }
  size_t nv = h->a->nv;
  h->V = malloc(nv * sizeof *h->V);
  if (h->V == NULL) {
    return cli_failf("hunting: out of memory");
  }
  for (size_t k = 0; k < nv; ++k) {
    h->V[k] = (h->a->v0 + (double)k * h->a->dv) / 3.6;
  }
  rc = h->a->do_lin ? run_linear(h) : EXIT_OK;
  if (rc == EXIT_OK) {
    rc = h->a->do_nl ? run_nonlinear(h) : write_critical(h);
  }
  if (h->pc != NULL && wr_hunting_profile_contact_fallbacks(h->pc) > 0) {
    fprintf(stderr,
            "wheelrail: hunting: %ld of %ld loaded-wheelset solves could not give each wheel W/2 "
            "and balanced the vertical force at the rigid roll (a jump of the %s patch; "
            "docs/hunting.md section 6.5)\n",
            wr_hunting_profile_contact_fallbacks(h->pc), wr_hunting_profile_contact_solves(h->pc),
            h->a->normal);
  }
  return rc == EXIT_OK ? finish(h) : rc;
}

int cmd_hunting(int argc, char **argv) {
  hunt_args a = {"B",
                 "hunting",
                 NULL,
                 "S1002",
                 "UIC60-MB",
                 "multi-hertz",
                 "fastsim",
                 NULL,
                 50,
                 400,
                 10,
                 1.0,
                 6.0,
                 1e-4,
                 1,
                 1,
                 0,
                 WR_HUNTING_RKF45,
                 WR_NORMAL_HERTZ,
                 WR_CREEP_FASTSIM,
                 0};
  int rc = parse_args(argc, argv, &a);
  if (rc >= 0) {
    return rc;
  }
  rc = check_args(&a);
  if (rc != EXIT_OK) {
    return rc;
  }
  hunt_run h;
  memset(&h, 0, sizeof h);
  h.a = &a;
  h.npath = strlen(a.dir) + HUNT_NAME_ROOM;
  h.path = malloc(h.npath);
  if (h.path == NULL) {
    return cli_failf("hunting: out of memory");
  }
  h.vc_lin = h.vc_nl = NAN;
  wr_error_clear(&h.err);
  rc = run(&h);
  wr_hunting_sim_free(h.sim);
  wr_hunting_profile_contact_free(h.pc);
  free(h.V);
  free(h.path);
  return rc;
}
