/* cmd_manchester.c -- wheelrail manchester: the Manchester contact benchmark,
 * case A ([MCB-Spec] sec. 6) on the built-in defaults or given profiles. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "machine.h"

static const char usage[] =
    "usage: wheelrail manchester [--case A1.1|A1.2|A1|A2.1|A2.2|A2|all] [--normal LIST|all]\n"
    "                            [--tangential LIST|all] [--wheel FILE|NAME --rail FILE|NAME]\n"
    "                            [--element MM] [--rolling-step MM] [--runs N] [--exact-runs N]\n"
    "                            [--no-profile-check] [--no-plot] [-o DIR]\n"
    "\n"
    "The Manchester contact benchmark, case A.  A-1 (normal contact): lateral\n"
    "displacement 0 ... 10 mm in 0.5 mm steps (A1.1), with yaw 0 ... -24 mrad (A1.2);\n"
    "axle load 20 kN at the axle centre, E = 2.1e11 Pa, nu = 0.28, the benchmark\n"
    "wheelset and track.  A-2 (tangential contact): the same positions rolling at\n"
    "2 m/s, free rolling, mu = 0.3 (A2.1, A2.2).  Without options: every sub-case\n"
    "with every model on generated S1002 / benchmark UIC60.\n"
    "  --case NAME        A1.1, A1.2, A2.1, A2.2, A1 (both A-1), A2 (both A-2) or all\n"
    "  --normal LIST      hertz, multi-hertz, semi-hertz, kik-piotrowski, exact or all\n"
    "                     (default); LIST is comma-separated\n"
    "  --tangential LIST  case A-2: linear, johnson-vermeulen, shen-hedrick-elkins, polach,\n"
    "                     fastsim, table, exact or all (default)\n"
    "  --element MM       exact models: element size of the boundary-element grid (default 0.2)\n"
    "  --rolling-step MM  exact creep: rolling step of the steady-rolling slip difference\n"
    "                     (CONTACT's DQ), a tenth of the element size up to the element size\n"
    "                     (default: the element size)\n"
    "  --speed M/S, --mu  case A-2: forward speed (default 2) and friction (default 0.3)\n"
    "  --wheel, --rail    profiles (file or standard name; default S1002 and UIC60-MB);\n"
    "                     --inclination 1:N applies to generated rails\n"
    "  --runs N           repetitions for the timing of each sub-case (default 1000; 0: none)\n"
    "  --exact-runs N     the same for combinations with an exact model (default 20, at most N)\n"
    "  --no-profile-check use profile files that do not look like a wheel or a rail\n"
    "  --no-plot          no PNG plots\n"
    "  -o DIR             output directory (default ./manchester): <case>_<model>.csv,\n"
    "                     <case>_<model>_patches.csv, report.md and the plots\n";

/* A copy of a list option to cut into tokens (any length); NULL with a message. */
static char *strdup_or_fail(const char *v) {
  size_t n = strlen(v) + 1;
  char *b = malloc(n);
  if (b == NULL) {
    cli_failf("manchester: out of memory");
    return NULL;
  }
  return memcpy(b, v, n);
}

static int parse_models(const char *v, unsigned *mask) {
  if (strcmp(v, "all") == 0) {
    *mask = (1u << WR_NORMAL_HERTZ) | (1u << WR_NORMAL_MULTI_HERTZ) | (1u << WR_NORMAL_SEMI_HERTZ) |
            (1u << WR_NORMAL_KIK_PIOTROWSKI) | (1u << WR_NORMAL_EXACT);
    return 0;
  }
  char *buf = strdup_or_fail(v);
  if (buf == NULL) {
    return -1;
  }
  *mask = 0;
  char *cur = buf;
  for (char *t; (t = cli_next_item(&cur, ',')) != NULL;) {
    wr_normal_model m;
    if (t[0] == '\0') {
      cli_usage_error("manchester", "--normal: \"%s\" has an empty element (a list is a,b,c)", v);
      free(buf);
      return -1;
    }
    if (wr_normal_model_parse(t, &m) != WR_OK) {
      cli_usage_error("manchester",
                      "--normal: unknown model \"%s\" (hertz, multi-hertz, "
                      "semi-hertz, kik-piotrowski, exact, all)",
                      t);
      free(buf);
      return -1;
    }
    *mask |= 1u << m;
  }
  free(buf);
  return 0;
}

static int parse_tangential(const char *v, unsigned *mask) {
  if (strcmp(v, "all") == 0) {
    *mask = 0;
    for (int t = 0; t <= WR_CREEP_EXACT; ++t) {
      *mask |= 1u << t;
    }
    return 0;
  }
  char *buf = strdup_or_fail(v);
  if (buf == NULL) {
    return -1;
  }
  *mask = 0;
  char *cur = buf;
  for (char *t; (t = cli_next_item(&cur, ',')) != NULL;) {
    wr_creep_model m;
    if (t[0] == '\0') {
      cli_usage_error("manchester", "--tangential: \"%s\" has an empty element (a list is a,b,c)",
                      v);
      free(buf);
      return -1;
    }
    if (wr_creep_model_parse(t, &m) != WR_OK) {
      cli_usage_error("manchester",
                      "--tangential: unknown model \"%s\" (linear, johnson-vermeulen, "
                      "shen-hedrick-elkins, polach, fastsim, table, exact, all)",
                      t);
      free(buf);
      return -1;
    }
    *mask |= 1u << m;
  }
  free(buf);
  return 0;
}

/* A repetition count: a whole number 0 ... 1e7.  0 or -1 (usage error, printed). */
static int parse_count(const char *opt, const char *v, int *out) {
  double x;
  if (cli_number("manchester", opt, v, &x)) {
    return -1;
  }
  if (!(x >= 0.0 && x <= 1e7) || x != (double)(int)x) {
    cli_usage_error("manchester", "%s: a whole number >= 0", opt);
    return -1;
  }
  *out = (int)x;
  return 0;
}

/* The combinations with failed positions, one line each on stderr; returns
 * how many solved no position at all. */
static int report_failures(const wr_mb_summary *sum) {
  int empty = 0;
  for (int i = 0; i < sum->nfailed; ++i) {
    const wr_mb_failure *f = &sum->failed[i];
    fprintf(stderr, "wheelrail: manchester: %s: %d of %d positions failed (first: %s)\n", f->name,
            f->failed, WR_MB_NPOS, wr_strerror(f->status));
    empty += f->failed == WR_MB_NPOS;
  }
  return empty;
}

int cmd_manchester(int argc, char **argv) {
  cli_geom_args ga;
  cli_geom_args_default(&ga);
  wr_mb_options mo;
  wr_mb_options_default(&mo);
  const char *dir = "manchester";
  int no_plot = 0;
  for (int i = 1; i < argc; ++i) {
    const char *v;
    int r;
    if (cli_flag(argv, i, "--help") || cli_flag(argv, i, "-h")) {
      fputs(usage, stdout);
      return EXIT_OK;
    }
    if ((r = cli_geom_option("manchester", argc, argv, &i, &ga))) {
      if (r < 0) {
        return EXIT_USAGE;
      }
    } else if ((r = cli_opt(argc, argv, &i, "--case", &v))) {
      if (r < 0) {
        return EXIT_USAGE;
      }
      wr_mb_case c;
      if (strcmp(v, "all") == 0) {
        mo.cases = (1u << WR_MB_A11) | (1u << WR_MB_A12) | (1u << WR_MB_A21) | (1u << WR_MB_A22);
      } else if (strcmp(v, "A1") == 0) {
        mo.cases = (1u << WR_MB_A11) | (1u << WR_MB_A12);
      } else if (strcmp(v, "A2") == 0) {
        mo.cases = (1u << WR_MB_A21) | (1u << WR_MB_A22);
      } else if (wr_mb_case_parse(v, &c) == WR_OK) {
        mo.cases = 1u << c;
      } else {
        return cli_usage_error("manchester",
                               "--case: A1.1, A1.2, A2.1, A2.2, A1, A2 or all, not \"%s\"", v);
      }
    } else if ((r = cli_opt(argc, argv, &i, "--tangential", &v))) {
      if (r < 0 || parse_tangential(v, &mo.tangential)) {
        return EXIT_USAGE;
      }
    } else if ((r = cli_opt(argc, argv, &i, "--speed", &v))) {
      if (r < 0 || cli_number("manchester", "--speed", v, &mo.speed)) {
        return EXIT_USAGE;
      }
      if (!(mo.speed > 0.0)) {
        return cli_usage_error("manchester", "--speed must be > 0");
      }
    } else if ((r = cli_opt(argc, argv, &i, "--mu", &v))) {
      if (r < 0 || cli_number("manchester", "--mu", v, &mo.mu)) {
        return EXIT_USAGE;
      }
      if (!(mo.mu >= 0.0)) {
        return cli_usage_error("manchester", "--mu must be >= 0");
      }
    } else if ((r = cli_opt(argc, argv, &i, "--normal", &v))) {
      if (r < 0 || parse_models(v, &mo.normal)) {
        return EXIT_USAGE;
      }
    } else if ((r = cli_opt(argc, argv, &i, "--runs", &v))) {
      if (r < 0 || parse_count("--runs", v, &mo.timing_runs)) {
        return EXIT_USAGE;
      }
    } else if ((r = cli_opt(argc, argv, &i, "--exact-runs", &v))) {
      if (r < 0 || parse_count("--exact-runs", v, &mo.exact_timing_runs)) {
        return EXIT_USAGE;
      }
    } else if ((r = cli_opt(argc, argv, &i, "--element", &v))) {
      double x;
      if (r < 0 || cli_number("manchester", "--element", v, &x)) {
        return EXIT_USAGE;
      }
      if (!(x >= 0.001 && x <= 10.0)) {
        return cli_usage_error("manchester", "--element: a size in mm, 0.001 ... 10");
      }
      mo.exact_element = x * 1e-3;
    } else if ((r = cli_opt(argc, argv, &i, "--rolling-step", &v))) {
      double x;
      if (r < 0 || cli_number("manchester", "--rolling-step", v, &x)) {
        return EXIT_USAGE;
      }
      if (!(x > 0.0 && x <= 10.0)) {
        return cli_usage_error(
            "manchester", "--rolling-step: a length in mm, from a tenth of --element up to it");
      }
      mo.exact_rolling_step = x * 1e-3;
    } else if (cli_flag(argv, i, "--no-plot")) {
      no_plot = 1;
    } else if ((r = cli_opt(argc, argv, &i, "-o", &v)) ||
               (r = cli_opt(argc, argv, &i, "--output", &v))) {
      if (r < 0) {
        return EXIT_USAGE;
      }
      dir = v;
    } else {
      return cli_usage_error("manchester", "unknown option or argument \"%s\"", argv[i]);
    }
  }
  if (mo.exact_rolling_step > mo.exact_element) {
    return cli_usage_error("manchester", "--rolling-step %g mm exceeds the element size %g mm",
                           mo.exact_rolling_step * 1e3, mo.exact_element * 1e3);
  }
  if (mo.exact_rolling_step > 0.0 && mo.exact_rolling_step < WR_EXACT_MIN_STEP * mo.exact_element) {
    return cli_usage_error("manchester",
                           "--rolling-step %g mm is below a tenth of the element size %g mm",
                           mo.exact_rolling_step * 1e3, mo.exact_element * 1e3);
  }
  wr_error err;
  wr_error_clear(&err);
  wr_profile *w = NULL, *r = NULL;
  if (cli_load_profile(ga.wheel, WR_PROFILE_WHEEL, ga.inclination, &w, &err) != WR_OK) {
    return cli_fail("wheel", &err);
  }
  if (cli_load_profile(ga.rail, WR_PROFILE_RAIL, ga.inclination, &r, &err) != WR_OK) {
    wr_profile_free(w);
    return cli_fail("rail", &err);
  }
  mo.ws = ga.ws;
  mo.tr = ga.tr;
  mo.wheel_name = ga.wheel;
  mo.rail_name = ga.rail;
  static wr_mb_summary sum; /* large: not on the stack */
  mo.summary = &sum;
  char machine[1024]; /* report.md's "Computer" section: the library does not read the machine */
  machine_describe(machine, sizeof machine);
  mo.machine = machine;
  wr_status st = wr_mb_run(w, r, &mo, dir, cli_progress, (void *)"manchester", &err);
  cli_progress_end();
  wr_profile_free(w);
  wr_profile_free(r);
  if (st != WR_OK) {
    if (st == WR_EINTR) {
      fputs("wheelrail: interrupted; the finished combinations are in ", stderr);
      wr_fputs_escaped(dir, stderr);
      fputs("/, the unfinished outputs and report.md were not written\n", stderr);
      return EXIT_INTERRUPTED;
    }
    return cli_fail("manchester", &err);
  }
  int empty = report_failures(&sum);
  if (!no_plot) {
    const char *args[] = {dir, NULL};
    int pr = cli_run_python("plot_manchester.py", args);
    if (pr != 0) {
      return pr == CLI_PYTHON_INTERRUPTED
                 ? cli_interrupted_plot(dir)
                 : cli_failf(
                       "manchester: the plots were not made (the tables and report in %s "
                       "are complete)",
                       dir);
    }
  }
  printf("wheelrail: Manchester benchmark written to %s/ (report.md)\n", dir);
  if (empty) {
    return cli_failf(
        "manchester: %d of %d combination(s) solved no position (see above and "
        "the status columns): nothing of them is a result",
        empty, sum.combinations);
  }
  return EXIT_OK;
}
