/* cmd_conicity.c -- wheelrail conicity: equivalent conicity (EN 15302) from the
 * rolling radius difference of the rigid wheelset without yaw. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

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

int cmd_conicity(int argc, char **argv) {
  cli_geom_args ga;
  cli_geom_args_default(&ga);
  double amp[256];
  size_t namp = 0;
  for (int k = 1; k <= 6; ++k) {
    amp[namp++] = k;
  }
  double dy = 0.01;
  const char *out = NULL, *table = NULL;
  wr_conicity_method method = WR_CONICITY_WAVELENGTH;
  for (int i = 1; i < argc; ++i) {
    const char *v;
    int r;
    if (cli_flag(argv, i, "--help") || cli_flag(argv, i, "-h")) {
      printf(usage, cli_geom_usage);
      return EXIT_OK;
    }
    if ((r = cli_geom_option("conicity", argc, argv, &i, &ga))) {
      if (r < 0) {
        return EXIT_USAGE;
      }
    } else if ((r = cli_opt(argc, argv, &i, "--amplitudes", &v))) {
      if (r < 0 || cli_list("conicity", "--amplitudes", v, amp, 256, &namp)) {
        return EXIT_USAGE;
      }
    } else if ((r = cli_opt(argc, argv, &i, "--method", &v))) {
      if (r < 0) {
        return EXIT_USAGE;
      }
      if (strcmp(v, "wavelength") == 0) {
        method = WR_CONICITY_WAVELENGTH;
      } else if (strcmp(v, "regression") == 0) {
        method = WR_CONICITY_REGRESSION;
      } else {
        return cli_usage_error("conicity", "--method: wavelength or regression, not \"%s\"", v);
      }
    } else if ((r = cli_opt(argc, argv, &i, "--dy", &v))) {
      if (r < 0 || cli_number("conicity", "--dy", v, &dy)) {
        return EXIT_USAGE;
      }
    } else if ((r = cli_opt(argc, argv, &i, "--table", &v))) {
      if (r < 0) {
        return EXIT_USAGE;
      }
      table = v;
    } else if ((r = cli_opt(argc, argv, &i, "-o", &v)) || (r = cli_opt(argc, argv, &i, "--output", &v))) {
      if (r < 0) {
        return EXIT_USAGE;
      }
      out = v;
    } else {
      return cli_usage_error("conicity", "unknown option or argument \"%s\"", argv[i]);
    }
  }
  if (out == NULL) {
    return cli_usage_error("conicity", "missing -o FILE.csv");
  }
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
  wr_geom *g = cli_geom_build(&ga);
  if (g == NULL) {
    return EXIT_FAIL;
  }
  /* delta_r table over +-(amax + 3 mm): room for asymmetric turning points */
  double ymax = (amax + 3.0) * 1e-3;
  wr_geom_table t;
  wr_status st = wr_geom_table_compute(g, -ymax, ymax, dy * 1e-3, 0.0, cli_progress,
                                       (void *)"conicity", &t);
  cli_progress_end();
  wr_geom_free(g);
  if (st != WR_OK) {
    wr_geom_table_free(&t);
    return st == WR_EINTR ? EXIT_INTERRUPTED : cli_failf("conicity: %s", wr_strerror(st));
  }
  double *y = malloc(t.n * sizeof *y), *dr = malloc(t.n * sizeof *dr), *tg = malloc(namp * sizeof *tg);
  size_t n = 0;
  for (size_t k = 0; k < t.n; ++k) {
    if (t.status[k] == WR_OK || t.status[k] == WR_EDGE) {
      y[n] = t.st[k].y;
      dr[n] = t.st[k].delta_r;
      ++n;
    }
  }
  double *ampm = malloc(namp * sizeof *ampm);
  for (size_t k = 0; k < namp; ++k) {
    ampm[k] = amp[k] * 1e-3;
  }
  int rc = EXIT_OK;
  wr_error err;
  wr_error_clear(&err);
  if (n < t.n) {
    fprintf(stderr, "wheelrail: conicity: %zu of %zu positions had no valid contact\n", t.n - n, t.n);
  }
  st = wr_conicity(method, y, dr, n, ampm, namp, tg);
  if (st != WR_OK) {
    rc = cli_failf("conicity: %s%s", wr_strerror(st),
                   st == WR_ERANGE ? " (amplitude beyond the delta_r table: flange climbing?)" : "");
  }
  if (rc == EXIT_OK && table) {
    wr_afile *af;
    FILE *fp;
    if (wr_afile_open(table, &af, &fp, &err) != WR_OK) {
      rc = cli_fail("conicity", &err);
    } else {
      fprintf(fp, "y_mm,delta_r_mm\n");
      for (size_t k = 0; k < n; ++k) {
        fprintf(fp, "%.9g,%.9g\n", y[k] * 1e3, dr[k] * 1e3);
      }
      if (wr_afile_commit(af, &err) != WR_OK) {
        rc = cli_fail("conicity", &err);
      }
    }
  }
  if (rc == EXIT_OK) {
    wr_afile *af;
    FILE *fp;
    if (wr_afile_open(out, &af, &fp, &err) != WR_OK) {
      rc = cli_fail("conicity", &err);
    } else {
      fprintf(fp, "amplitude_mm,tan_gamma_e\n");
      for (size_t k = 0; k < namp; ++k) {
        fprintf(fp, "%.9g,%.6f\n", amp[k], tg[k]);
      }
      if (wr_afile_commit(af, &err) != WR_OK) {
        rc = cli_fail("conicity", &err);
      }
    }
  }
  free(y);
  free(dr);
  free(tg);
  free(ampm);
  wr_geom_table_free(&t);
  return rc;
}
