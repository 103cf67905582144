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
/* Amplitudes named one by one in a message about the flange. */
#define CONICITY_AMPS_SHOWN 5

/* wr_conicity over the amplitudes in chunks, so that Ctrl-C is seen; a
 * chunk that fails is done again one amplitude at a time, so that each
 * amplitude has its own status in ast (the amplitudes are independent, so
 * the results are those of one call).  WR_EINTR when interrupted, WR_ENOMEM,
 * else WR_OK (the amplitudes' errors are in ast). */
static wr_status conicity_each(wr_conicity_method method, const double *y, const double *dr,
                               size_t n, const double *amp, size_t namp, double *tg,
                               wr_status *ast) {
  for (size_t k = 0; k < namp; k += CONICITY_CHUNK) {
    size_t m = namp - k < CONICITY_CHUNK ? namp - k : CONICITY_CHUNK;
    wr_status st = wr_conicity(method, y, dr, n, amp + k, m, tg + k);
    for (size_t j = k; j < k + m; ++j) {
      ast[j] = st == WR_OK ? WR_OK : wr_conicity(method, y, dr, n, amp + j, 1, tg + j);
      if (ast[j] == WR_ENOMEM) {
        return WR_ENOMEM;
      }
    }
    if (cli_interrupted) {
      return WR_EINTR;
    }
  }
  return WR_OK;
}

/* The positions lo ... hi (inclusive) of the delta_r table around y = 0
 * whose flange zone (zone[i], the higher of the two wheels) is at most
 * `level`: the range a kinematic oscillation may span without reaching
 * further up the flange.  Empty (lo > hi) when the centre itself is above. */
static void zone_range(const double *y, const int *zone, size_t n, int level, size_t *lo,
                       size_t *hi) {
  size_t i0 = 0;
  while (i0 + 1 < n && y[i0] < 0.0) {
    ++i0;
  }
  *lo = i0 + 1;
  *hi = i0;
  if (n == 0 || zone[i0] > level) {
    return;
  }
  *lo = *hi = i0;
  while (*lo > 0 && zone[*lo - 1] <= level) {
    --*lo;
  }
  while (*hi + 1 < n && zone[*hi + 1] <= level) {
    ++*hi;
  }
}

/* How far up the flange each amplitude's oscillation reaches (reach[k], a
 * wr_flange_zone): the lowest level whose range (zone_range) holds the
 * whole oscillation, i.e. where wr_conicity on that part of the table
 * succeeds; the table's highest zone when none does.  Every amplitude
 * reaches WR_FLANGE_NONE when the table has no flange zone.  tg2, ast2:
 * scratch of namp.  WR_EINTR, WR_ENOMEM or WR_OK. */
static wr_status conicity_reach(wr_conicity_method method, const double *y, const double *dr,
                                const int *zone, size_t n, const double *amp, size_t namp,
                                int *reach, double *tg2, wr_status *ast2) {
  int top = WR_FLANGE_NONE;
  for (size_t i = 0; i < n; ++i) {
    top = zone[i] > top ? zone[i] : top;
  }
  for (size_t k = 0; k < namp; ++k) {
    reach[k] = -1;
  }
  for (int level = WR_FLANGE_NONE; level < top; ++level) {
    size_t lo, hi;
    zone_range(y, zone, n, level, &lo, &hi);
    wr_status st =
        lo > hi ? WR_OK : conicity_each(method, y + lo, dr + lo, hi - lo + 1, amp, namp, tg2, ast2);
    if (st != WR_OK) {
      return st;
    }
    for (size_t k = 0; k < namp; ++k) {
      if (reach[k] < 0 && lo <= hi && ast2[k] == WR_OK) {
        reach[k] = level;
      }
    }
  }
  for (size_t k = 0; k < namp; ++k) {
    reach[k] = reach[k] < 0 ? top : reach[k];
  }
  return WR_OK;
}

/* The amplitudes whose oscillation reaches into the flange: tan_gamma_e
 * NaN and a line on stderr per zone; the count in *n_flange. */
static void conicity_report_flange(const double *amp, size_t namp, const int *reach, double *tg,
                                   const double *y, const int *zone, size_t n, size_t *n_flange) {
  static const char *const what[] = {"", "beyond the derailment limit (flange climb)",
                                     "onto the flange tip", "beyond the flange apex"};
  size_t lo, hi;
  zone_range(y, zone, n, WR_FLANGE_NONE, &lo, &hi);
  *n_flange = 0;
  for (int z = WR_FLANGE_CLIMB; z <= WR_FLANGE_OVER; ++z) {
    size_t c = 0;
    for (size_t k = 0; k < namp; ++k) {
      if (reach[k] == z) {
        tg[k] = NAN;
        if (c++ == 0) {
          fprintf(stderr, "wheelrail: conicity: amplitude(s) %g", amp[k]);
        } else if (c <= CONICITY_AMPS_SHOWN) {
          fprintf(stderr, ", %g", amp[k]);
        }
      }
    }
    if (c > CONICITY_AMPS_SHOWN) {
      fprintf(stderr, " (%zu in all)", c);
    }
    if (c > 0) {
      fprintf(stderr,
              " mm: the oscillation reaches %s; tan_gamma_e = nan (EN 15302 defines it "
              "within the running range",
              what[z]);
      if (lo <= hi) {
        fprintf(stderr, ", here y = %.4g ... %.4g mm", y[lo] * 1e3, y[hi] * 1e3);
      }
      fputs(")\n", stderr);
    }
    *n_flange += c;
  }
}

/* Write the two-column table (x, y) with the given formats, atomically; a
 * third column with the names of the flange zones zone[] unless NULL. */
static int write_pairs(const char *path, const char *header, const double *x, double xs,
                       const char *xfmt, const double *y, double ys, const char *yfmt,
                       const int *zone, size_t n) {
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
    if (zone != NULL) {
      wr_csv_field(fp, 1, wr_flange_zone_name(zone[k]));
    }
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
    "  --table FILE.csv      also write the delta_r table (y_mm,delta_r_mm,flange;\n"
    "                        flange: none, climb, tip or over, as in wheelrail geometry)\n"
    "  -o FILE.csv           columns amplitude_mm,tan_gamma_e\n"
    "%s"
    "An amplitude whose oscillation reaches beyond the running range, past the\n"
    "flank's steepest point (flange climb: the geometric derailment limit), onto the\n"
    "flange tip or over it, has tan_gamma_e = nan and is named on stderr; when\n"
    "every amplitude does, nothing is written and the exit code is 1.\n";

static int conicity_run(const cli_geom_args *ga, wr_conicity_method method, double dy,
                        const double *amp, size_t namp, const char *out, const char *table);
static int conicity_solve(const wr_geom_table *t, wr_conicity_method method, const double *amp,
                          size_t namp, const char *out, const char *table);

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
    } else if ((r = cli_opt(argc, argv, &i, "-o", &v)) ||
               (r = cli_opt(argc, argv, &i, "--output", &v))) {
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
    return cli_usage_error("conicity",
                           "--amplitudes: %g mm is beyond the contact search's "
                           "domain (|y| < %g mm, less %g mm margin)",
                           amax, CONICITY_MAX_Y_MM, CONICITY_MARGIN_MM);
  }
  double npos = 2.0 * (amax + CONICITY_MARGIN_MM) / dy;
  if (!(npos <= CONICITY_MAX_POSITIONS)) {
    return cli_usage_error("conicity",
                           "--dy: %.4g positions of the delta_r table over +-%g mm, "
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
  wr_status st =
      wr_geom_table_compute(g, -ymax, ymax, dy * 1e-3, 0.0, cli_progress, (void *)"conicity", &t);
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
  int rc = conicity_solve(&t, method, amp, namp, out, table);
  wr_geom_table_free(&t);
  return rc;
}

/* Conicity of each amplitude from the positions with a valid contact of t,
 * NaN for those reaching into the flange (conicity_reach), and the files. */
static int conicity_solve(const wr_geom_table *t, wr_conicity_method method, const double *amp,
                          size_t namp, const char *out, const char *table) {
  double *y = malloc(t->n * sizeof *y), *dr = malloc(t->n * sizeof *dr);
  int *zone = malloc(t->n * sizeof *zone), *reach = malloc(namp * sizeof *reach);
  double *tg = malloc(2 * namp * sizeof *tg), *ampm = malloc(namp * sizeof *ampm);
  wr_status *ast = malloc(2 * namp * sizeof *ast);
  int rc = EXIT_OK;
  size_t n = 0, n_flange = 0;
  if (y == NULL || dr == NULL || zone == NULL || reach == NULL || tg == NULL || ampm == NULL ||
      ast == NULL) {
    rc = cli_failf("conicity: out of memory");
  } else {
    for (size_t k = 0; k < t->n; ++k) {
      if (t->status[k] == WR_OK || t->status[k] == WR_EDGE) {
        y[n] = t->st[k].y;
        dr[n] = t->st[k].delta_r;
        zone[n] = (int)wr_geom_flange_worst(&t->st[k]);
        ++n;
      }
    }
    for (size_t k = 0; k < namp; ++k) {
      ampm[k] = amp[k] * 1e-3;
    }
    if (n < t->n) {
      fprintf(stderr, "wheelrail: conicity: %zu of %zu positions had no valid contact\n", t->n - n,
              t->n);
    }
    wr_status st = conicity_each(method, y, dr, n, ampm, namp, tg, ast);
    if (st == WR_OK) {
      st = conicity_reach(method, y, dr, zone, n, ampm, namp, reach, tg + namp, ast + namp);
    }
    for (size_t k = 0; k < namp && st == WR_OK; ++k) {
      st = reach[k] == WR_FLANGE_NONE ? ast[k] : WR_OK; /* in the running range: its own status */
    }
    if (st == WR_EINTR) {
      fprintf(stderr, "wheelrail: interrupted; nothing written\n");
      rc = EXIT_INTERRUPTED;
    } else if (st != WR_OK) {
      rc = cli_failf(
          "conicity: %s%s", wr_strerror(st),
          st == WR_ERANGE ? " (amplitude beyond the delta_r table: flange climbing?)" : "");
    } else {
      conicity_report_flange(amp, namp, reach, tg, y, zone, n, &n_flange);
    }
  }
  /* a failure writes nothing: when every amplitude reaches into the flange there is no
   * conicity to report, and an all-nan table would pass for a result */
  if (rc == EXIT_OK && n_flange == namp) {
    rc = cli_failf(
        "conicity: every amplitude reaches into the flange: nothing written "
        "(use smaller --amplitudes)");
  }
  if (rc == EXIT_OK && table) {
    rc = write_pairs(table, "y_mm,delta_r_mm,flange", y, 1e3, "%.9g", dr, 1e3, "%.9g", zone, n);
  }
  if (rc == EXIT_OK) {
    rc =
        write_pairs(out, "amplitude_mm,tan_gamma_e", amp, 1.0, "%.9g", tg, 1.0, "%.6f", NULL, namp);
  }
  free(y);
  free(dr);
  free(zone);
  free(reach);
  free(tg);
  free(ampm);
  free(ast);
  return rc;
}
