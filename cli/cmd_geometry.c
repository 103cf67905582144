/* cmd_geometry.c -- wheelrail geometry: the contact geometry table of a
 * wheelset over a range of lateral displacements, as CSV and a PNG plot. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"

static const char usage[] =
    "usage: wheelrail geometry [options] --y-from MM --y-to MM --step MM -o FILE.csv\n"
    "\n"
    "Rigid contact of the wheelset at each lateral displacement y (and yaw): roll,\n"
    "height, every contact point on each wheel (primary = 1, secondary = 2, ...),\n"
    "in the Manchester benchmark's coordinate systems (docs/conventions.md).\n"
    "  --y-from MM, --y-to MM, --step MM   lateral displacements (> 0 to the right)\n"
    "  --yaw MRAD            yaw angle (positive: nose to the right); default 0\n"
    "  -o FILE.csv           the table: one row per contact point\n"
    "  --plot FILE.png       the plot (default: FILE.png next to the table)\n"
    "  --no-plot             no plot\n"
    "%s";

int cmd_geometry(int argc, char **argv) {
  cli_geom_args ga;
  cli_geom_args_default(&ga);
  double y_from = NAN, y_to = NAN, step = NAN, yaw = 0.0;
  const char *out = NULL, *plot = NULL;
  int no_plot = 0;
  for (int i = 1; i < argc; ++i) {
    const char *v;
    int r;
    if (cli_flag(argv, i, "--help") || cli_flag(argv, i, "-h")) {
      printf(usage, cli_geom_usage);
      return EXIT_OK;
    }
    if ((r = cli_geom_option("geometry", argc, argv, &i, &ga))) {
      if (r < 0) {
        return EXIT_USAGE;
      }
      continue;
    }
    struct { const char *name; double *dst; } num[] = {
        {"--y-from", &y_from}, {"--y-to", &y_to}, {"--step", &step}, {"--yaw", &yaw}};
    int done = 0;
    for (size_t k = 0; k < sizeof num / sizeof num[0] && !done; ++k) {
      if ((r = cli_opt(argc, argv, &i, num[k].name, &v))) {
        if (r < 0 || cli_number("geometry", num[k].name, v, num[k].dst)) {
          return EXIT_USAGE;
        }
        done = 1;
      }
    }
    if (done) {
      continue;
    }
    if ((r = cli_opt(argc, argv, &i, "-o", &v)) || (r = cli_opt(argc, argv, &i, "--output", &v))) {
      if (r < 0) {
        return EXIT_USAGE;
      }
      out = v;
    } else if ((r = cli_opt(argc, argv, &i, "--plot", &v))) {
      if (r < 0) {
        return EXIT_USAGE;
      }
      plot = v;
    } else if (cli_flag(argv, i, "--no-plot")) {
      no_plot = 1;
    } else {
      return cli_usage_error("geometry", "unknown option or argument \"%s\"", argv[i]);
    }
  }
  if (isnan(y_from) || isnan(y_to) || isnan(step)) {
    return cli_usage_error("geometry", "--y-from, --y-to and --step are required");
  }
  if (!(step > 0.0) || y_to < y_from) {
    return cli_usage_error("geometry", "need --step > 0 and --y-to >= --y-from");
  }
  if (out == NULL) {
    return cli_usage_error("geometry", "missing -o FILE.csv");
  }
  wr_geom *g = cli_geom_build(&ga);
  if (g == NULL) {
    return EXIT_FAIL;
  }
  wr_geom_table t;
  wr_status st = wr_geom_table_compute(g, y_from * 1e-3, y_to * 1e-3, step * 1e-3, yaw * 1e-3,
                                       cli_progress, (void *)"geometry", &t);
  cli_progress_end();
  wr_error err;
  wr_error_clear(&err);
  if (st != WR_OK) {
    wr_geom_table_free(&t);
    wr_geom_free(g);
    if (st == WR_EINTR) {
      fprintf(stderr, "wheelrail: interrupted; nothing written\n");
      return EXIT_INTERRUPTED;
    }
    return cli_failf("geometry: %s", wr_strerror(st));
  }
  size_t bad = 0;
  for (size_t k = 0; k < t.n; ++k) {
    if (t.status[k] != WR_OK) {
      if (bad++ < 5) {
        fprintf(stderr, "wheelrail: geometry: y = %.4g mm: %s\n", t.st[k].y * 1e3,
                wr_strerror(t.status[k]));
      }
    }
  }
  st = wr_geom_table_write_csv(&t, out, &err);
  wr_geom_table_free(&t);
  int rc = EXIT_OK;
  if (st != WR_OK) {
    rc = cli_fail("geometry", &err);
  } else if (!no_plot) {
    char png[1024], dir[1024];
    if (plot == NULL) {
      snprintf(png, sizeof png, "%s", out);
      char *dot = strrchr(png, '.');
      char *slash = strrchr(png, '/');
      if (dot && (!slash || dot > slash)) {
        *dot = '\0';
      }
      strncat(png, ".png", sizeof png - strlen(png) - 1);
      plot = png;
    }
    /* the placed profiles for the plot, in a temporary directory */
    snprintf(dir, sizeof dir, "%s/wheelrail-plot-XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
    if (mkdtemp(dir) == NULL) {
      rc = cli_failf("geometry: cannot create a temporary directory for the plot");
    } else {
      char wf[1100], rf[1100];
      snprintf(wf, sizeof wf, "%s/wheel.txt", dir);
      snprintf(rf, sizeof rf, "%s/rail.txt", dir);
      if (wr_profile_write(wr_geom_wheel(g, WR_RIGHT), wf, &err) != WR_OK ||
          wr_profile_write(wr_geom_rail(g, WR_RIGHT), rf, &err) != WR_OK) {
        rc = cli_fail("geometry plot", &err);
      } else {
        const char *args[] = {out, wf, rf, plot, NULL};
        if (cli_run_python("plot_geometry.py", args) != 0) {
          rc = cli_failf("geometry: the plot %s was not made (the table %s is complete)", plot, out);
        }
      }
      unlink(wf);
      unlink(rf);
      rmdir(dir);
    }
  }
  wr_geom_free(g);
  if (rc == EXIT_OK && bad) {
    fprintf(stderr, "wheelrail: geometry: %zu position(s) without a valid contact (status column)\n", bad);
  }
  return rc;
}
