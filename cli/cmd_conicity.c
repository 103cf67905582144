/* cmd_conicity.c -- wheelrail conicity: equivalent conicity (EN 15302) from the
 * rolling radius difference of the rigid wheelset without yaw. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

/* Most amplitudes of one run (a list or from:step:to beyond is refused). */
#define CONICITY_MAX_AMPLITUDES 100000
/* Most positions of the delta_r table (2 (amax + margin) / dy). */
#define CONICITY_MAX_POSITIONS 1000000.0
/* The table reaches this far beyond the largest amplitude [mm]: room for
 * asymmetric turning points. */
#define CONICITY_MARGIN_MM 3.0
/* The contact search's domain of y [mm] (wheelrail/geometry.h). */
#define CONICITY_MAX_Y_MM 200.0
/* Amplitudes per call of wr_conicity between two looks at an interrupt. */
#define CONICITY_CHUNK 64

/* wr_conicity over the amplitudes in chunks, so that Ctrl-C is seen; the
 * amplitudes are independent, so the results are those of one call. */
static wr_status conicity_chunked(wr_conicity_method method, const double *y, const double *dr,
                                  size_t n, const double *amp, size_t namp, double *tg) {
  wr_status st = WR_OK;
  for (size_t k = 0; k < namp && st == WR_OK; k += CONICITY_CHUNK) {
    size_t m = namp - k < CONICITY_CHUNK ? namp - k : CONICITY_CHUNK;
    st = wr_conicity(method, y, dr, n, amp + k, m, tg + k);
    if (st == WR_OK && cli_interrupted) {
      st = WR_EINTR;
    }
  }
  return st;
}

/* Write the two-column table (x, y) with the given formats, atomically. */
static int write_pairs(const char *path, const char *header, const double *x, double xs,
                       const char *xfmt, const double *y, double ys, const char *yfmt, size_t n) {
  wr_error err;
  wr_error_clear(&err);
  wr_afile *af;
  FILE *fp;
  if (wr_afile_open(path, &af, &fp, &err) != WR_OK) {
    return cli_fail("conicity", &err);
  }
  fprintf(fp, "%s\n", header);
  for (size_t k = 0; k < n; ++k) {
    fprintf(fp, xfmt, x[k] * xs);
    fputc(',', fp);
    fprintf(fp, yfmt, y[k] * ys);
    fputc('\n', fp);
  }
  if (wr_afile_commit(af, &err) != WR_OK) {
    return cli_fail("conicity", &err);
  }
  return EXIT_OK;
}

static const char usage[] =
    "usage: wheelrail conicity [options] -o FILE.csv\n"
    "\n"
    "Equivalent conicity tan(gamma_e) against the amplitude of the kinematic\n"
    "oscillation (EN 15302:2008+A1:2010), from delta_r(y) of the rigid wheelset.\n"
    "  --amplitudes LIST     amplitudes in mm: from:to (step 1), from:step:to or a\n"
    "                        comma list; default 1:6\n"
    "  --method NAME         wavelength (default: the standard's definition, the\n"
    "                        exact period of the nonlinear Klingel equation) or\n"
    "                        regression (the standard's linear regression of delta_r)\n"
    "  --dy MM               resolution of the delta_r table (default 0.01)\n"
    "  --table FILE.csv      also write the delta_r table (y_mm,delta_r_mm)\n"
    "  -o FILE.csv           columns amplitude_mm,tan_gamma_e\n"
    "%s";

static int conicity_run(const cli_geom_args *ga, wr_conicity_method method, double dy,
                        const double *amp, size_t namp, const char *out, const char *table);

int cmd_conicity(int argc, char **argv) {
  cli_geom_args ga;
  cli_geom_args_default(&ga);
  static const double amp_default[] = {1, 2, 3, 4, 5, 6};
  double *amp = NULL;
  size_t namp = 0;
  double dy = 0.01;
  const char *out = NULL, *table = NULL;
  wr_conicity_method method = WR_CONICITY_WAVELENGTH;
  int rc = -1;
  for (int i = 1; i < argc && rc < 0; ++i) {
    const char *v;
    int r;
    if (cli_flag(argv, i, "--help") || cli_flag(argv, i, "-h")) {
      printf(usage, cli_geom_usage);
      rc = EXIT_OK;
    } else if ((r = cli_geom_option("conicity", argc, argv, &i, &ga))) {
      if (r < 0) {
        rc = EXIT_USAGE;
      }
    } else if ((r = cli_opt(argc, argv, &i, "--amplitudes", &v))) {
      free(amp);
      if (r < 0 || cli_list("conicity", "--amplitudes", v, &amp, CONICITY_MAX_AMPLITUDES, &namp)) {
        rc = EXIT_USAGE;
      }
    } else if ((r = cli_opt(argc, argv, &i, "--method", &v))) {
      if (r < 0) {
        rc = EXIT_USAGE;
      } else if (strcmp(v, "wavelength") == 0) {
        method = WR_CONICITY_WAVELENGTH;
      } else if (strcmp(v, "regression") == 0) {
        method = WR_CONICITY_REGRESSION;
      } else {
        rc = cli_usage_error("conicity", "--method: wavelength or regression, not \"%s\"", v);
      }
    } else if ((r = cli_opt(argc, argv, &i, "--dy", &v))) {
      if (r < 0 || cli_number("conicity", "--dy", v, &dy)) {
        rc = EXIT_USAGE;
      }
    } else if ((r = cli_opt(argc, argv, &i, "--table", &v))) {
      if (r < 0) {
        rc = EXIT_USAGE;
      }
      table = v;
    } else if ((r = cli_opt(argc, argv, &i, "-o", &v)) || (r = cli_opt(argc, argv, &i, "--output", &v))) {
      if (r < 0) {
        rc = EXIT_USAGE;
      }
      out = v;
    } else {
      rc = cli_usage_error("conicity", "unknown option or argument \"%s\"", argv[i]);
    }
  }
  if (rc < 0 && out == NULL) {
    rc = cli_usage_error("conicity", "missing -o FILE.csv");
  }
  if (rc < 0) {
    rc = conicity_run(&ga, method, dy, amp ? amp : amp_default,
                      amp ? namp : sizeof amp_default / sizeof amp_default[0], out, table);
  }
  free(amp);
  return rc;
}

static int conicity_run(const cli_geom_args *ga, wr_conicity_method method, double dy,
                        const double *amp, size_t namp, const char *out, const char *table) {
  double amax = 0.0;
  for (size_t k = 0; k < namp; ++k) {
    if (!(amp[k] > 0.0)) {
      return cli_usage_error("conicity", "amplitudes must be > 0");
    }
    amax = fmax(amax, amp[k]);
  }
  if (!(dy > 0.0 && dy <= 0.5)) {
    return cli_usage_error("conicity", "--dy must be in (0, 0.5] mm");
  }
  if (!(amax + CONICITY_MARGIN_MM < CONICITY_MAX_Y_MM)) {
    return cli_usage_error("conicity", "--amplitudes: %g mm is beyond the contact search's "
                           "domain (|y| < %g mm, less %g mm margin)", amax, CONICITY_MAX_Y_MM,
                           CONICITY_MARGIN_MM);
  }
  double npos = 2.0 * (amax + CONICITY_MARGIN_MM) / dy;
  if (!(npos <= CONICITY_MAX_POSITIONS)) {
    return cli_usage_error("conicity", "--dy: %.4g positions of the delta_r table over +-%g mm, "
                           "at most %.0f (use a larger --dy or smaller --amplitudes)",
                           npos, amax + CONICITY_MARGIN_MM, CONICITY_MAX_POSITIONS);
  }
  wr_geom *g = cli_geom_build(ga);
  if (g == NULL) {
    return EXIT_FAIL;
  }
  /* delta_r table over +-(amax + 3 mm): room for asymmetric turning points */
  double ymax = (amax + CONICITY_MARGIN_MM) * 1e-3;
  wr_geom_table t;
  wr_status st = wr_geom_table_compute(g, -ymax, ymax, dy * 1e-3, 0.0, cli_progress,
                                       (void *)"conicity", &t);
  cli_progress_end();
  wr_geom_free(g);
  if (st != WR_OK) {
    wr_geom_table_free(&t);
    if (st == WR_EINTR) {
      fprintf(stderr, "wheelrail: interrupted; nothing written\n");
      return EXIT_INTERRUPTED;
    }
    return st == WR_ENOMEM ? cli_failf("conicity: out of memory for the delta_r table (--dy)")
                           : cli_failf("conicity: %s", wr_strerror(st));
  }
  double *y = malloc(t.n * sizeof *y), *dr = malloc(t.n * sizeof *dr);
  double *tg = malloc(namp * sizeof *tg), *ampm = malloc(namp * sizeof *ampm);
  int rc = EXIT_OK;
  size_t n = 0;
  if (y == NULL || dr == NULL || tg == NULL || ampm == NULL) {
    rc = cli_failf("conicity: out of memory");
  } else {
    for (size_t k = 0; k < t.n; ++k) {
      if (t.status[k] == WR_OK || t.status[k] == WR_EDGE) {
        y[n] = t.st[k].y;
        dr[n] = t.st[k].delta_r;
        ++n;
      }
    }
    for (size_t k = 0; k < namp; ++k) {
      ampm[k] = amp[k] * 1e-3;
    }
    if (n < t.n) {
      fprintf(stderr, "wheelrail: conicity: %zu of %zu positions had no valid contact\n", t.n - n,
              t.n);
    }
    st = conicity_chunked(method, y, dr, n, ampm, namp, tg);
    if (st == WR_EINTR) {
      fprintf(stderr, "wheelrail: interrupted; nothing written\n");
      rc = EXIT_INTERRUPTED;
    } else if (st != WR_OK) {
      rc = cli_failf("conicity: %s%s", wr_strerror(st),
                     st == WR_ERANGE ? " (amplitude beyond the delta_r table: flange climbing?)" : "");
    }
  }
  if (rc == EXIT_OK && table) {
    rc = write_pairs(table, "y_mm,delta_r_mm", y, 1e3, "%.9g", dr, 1e3, "%.9g", n);
  }
  if (rc == EXIT_OK) {
    rc = write_pairs(out, "amplitude_mm,tan_gamma_e", amp, 1.0, "%.9g", tg, 1.0, "%.6f", namp);
  }
  free(y);
  free(dr);
  free(tg);
  free(ampm);
  wr_geom_table_free(&t);
  return rc;
}
