/* cmd_geometry.c -- wheelrail geometry: the contact geometry table of a
 * wheelset over a range of lateral displacements, as CSV and a PNG plot. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"

/* The domain of wr_geom_solve (wheelrail/geometry.h: WR_EDOM outside it). */
#define GEOM_MAX_Y_MM (WR_GEOM_MAX_Y * 1e3)       /* wr_geom_solve's bound, in mm */
#define GEOM_MAX_YAW_MRAD (WR_GEOM_MAX_YAW * 1e3) /* in mrad */
/* Most positions of one table: the CSV is streamed, but 1e6 positions are
 * already ~0.5 GB of rows and minutes of solving; beyond is a mistake of
 * --step (1e7 positions used to ask for 20 GB of memory). */
#define GEOM_MAX_POSITIONS 1000000.0
/* Failed positions named one by one on stderr before the count. */
#define GEOM_FAILURES_SHOWN 5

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
    "%s"
    "The status column is the solve's status (0 = valid geometry); the flange column\n"
    "says where each wheel's primary contact lies on its flange: none, climb (past\n"
    "the flank's steepest point: beyond the geometric derailment limit), tip (on the\n"
    "flange tip) or over (beyond its apex).  Such positions are kept in the table and\n"
    "counted on stderr; exit 1 when every position is on a flange tip (or beyond) or\n"
    "has no valid contact.\n";

/* What a sweep found: the positions without a valid contact (the first
 * status), and the valid ones by the higher flange zone of their wheels. */
typedef struct geom_counts {
  size_t bad;
  wr_status first_bad;
  size_t zone[WR_FLANGE_OVER + 1];
} geom_counts;

/* Solve the n positions y_from + i step at yaw [m, rad] and stream their
 * rows into the table `out` (atomic; nothing is kept in memory), counting
 * them in *cnt (the first few failures named on stderr).  EXIT_OK,
 * EXIT_FAIL (message printed) or EXIT_INTERRUPTED (nothing written). */
static int cli_geom_stream(wr_geom *g, double y_from, double step, double yaw, size_t n,
                           const char *out, geom_counts *cnt, wr_error *err) {
  wr_afile *af;
  FILE *fp;
  if (wr_afile_open(out, &af, &fp, err) != WR_OK) {
    return cli_fail("geometry", err);
  }
  wr_geom_csv_header(fp);
  fputc('\n', fp);
  for (size_t i = 0; i < n; ++i) {
    double y = y_from + (double)i * step; /* as wr_geom_table_compute */
    wr_geom_state st;
    wr_status s = wr_geom_solve(g, y, yaw, &st);
    wr_geom_csv_rows(fp, &st, s);
    if (s != WR_OK) {
      if (cnt->bad++ == 0) {
        cnt->first_bad = s;
      }
      if (cnt->bad <= GEOM_FAILURES_SHOWN) {
        fprintf(stderr, "wheelrail: geometry: y = %.4g mm: %s\n", y * 1e3, wr_strerror(s));
      }
    } else {
      cnt->zone[wr_geom_flange_worst(&st)]++;
    }
    if (cli_progress((void *)"geometry", i + 1, n)) {
      cli_progress_end();
      wr_afile_abort(af);
      fprintf(stderr, "wheelrail: interrupted; nothing written\n");
      return EXIT_INTERRUPTED;
    }
  }
  cli_progress_end();
  if (wr_afile_commit(af, err) != WR_OK) {
    return cli_fail("geometry", err);
  }
  return EXIT_OK;
}

/* The flange zones of a sweep on stderr (nothing when no wheel is past its
 * flank's steepest point): the rows are all in the table, marked. */
static void geometry_report_flange(const geom_counts *cnt, size_t n) {
  const size_t *z = cnt->zone;
  if (z[WR_FLANGE_CLIMB] + z[WR_FLANGE_TIP] + z[WR_FLANGE_OVER] == 0) {
    return;
  }
  fprintf(stderr,
          "wheelrail: geometry: of %zu position(s), %zu beyond the derailment limit "
          "(flange climb), %zu on the flange tip",
          n, z[WR_FLANGE_CLIMB], z[WR_FLANGE_TIP]);
  if (z[WR_FLANGE_OVER]) {
    fprintf(stderr, ", %zu beyond the flange apex", z[WR_FLANGE_OVER]);
  }
  fputs(
      " (flange column: climb, tip, over; their rows are kept, status 0: the geometry is "
      "valid)\n",
      stderr);
}

/* The PNG of the table `out` (default: out with .png), from the placed
 * profiles written into a temporary directory that is removed afterwards. */
static int geometry_plot(wr_geom *g, const char *out, const char *plot) {
  char *png = NULL;
  if (plot == NULL) {
    size_t n = strlen(out);
    const char *dot = strrchr(out, '.'), *slash = strrchr(out, '/');
    if (dot != NULL && (slash == NULL || dot > slash)) {
      n = (size_t)(dot - out);
    }
    png = malloc(n + 5);
    if (png == NULL) {
      return cli_failf("geometry: out of memory");
    }
    memcpy(png, out, n);
    memcpy(png + n, ".png", 5);
    plot = png;
  }
  int rc = EXIT_OK;
  char *dir = cli_temp_dir("wheelrail-plot");
  if (dir == NULL) {
    rc = cli_failf("geometry: cannot create a temporary directory for the plot");
  } else {
    char *wf = cli_path_join(dir, "wheel.txt"), *rf = cli_path_join(dir, "rail.txt");
    wr_error err;
    wr_error_clear(&err);
    if (wf == NULL || rf == NULL) {
      rc = cli_failf("geometry: out of memory");
    } else if (wr_profile_write(wr_geom_wheel(g, WR_RIGHT), wf, &err) != WR_OK ||
               wr_profile_write(wr_geom_rail(g, WR_RIGHT), rf, &err) != WR_OK) {
      rc = cli_fail("geometry plot", &err);
    } else {
      const char *args[] = {out, wf, rf, plot, NULL};
      int pr = cli_run_python("plot_geometry.py", args);
      if (pr == CLI_PYTHON_INTERRUPTED) {
        rc = cli_interrupted_plot("the table");
      } else if (pr != 0) {
        rc = cli_failf("geometry: the plot %s was not made (the table %s is complete)", plot, out);
      }
    }
    if (wf) {
      unlink(wf);
    }
    if (rf) {
      unlink(rf);
    }
    rmdir(dir);
    free(wf);
    free(rf);
    free(dir);
  }
  free(png);
  return rc;
}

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
    struct {
      const char *name;
      double *dst;
    } num[] = {{"--y-from", &y_from}, {"--y-to", &y_to}, {"--step", &step}, {"--yaw", &yaw}};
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
  if (!(fabs(y_from) < GEOM_MAX_Y_MM && fabs(y_to) < GEOM_MAX_Y_MM)) {
    return cli_usage_error("geometry",
                           "--y-from, --y-to: |y| must be below %g mm (the contact "
                           "search's domain; the flanges touch within about 10 mm)",
                           GEOM_MAX_Y_MM);
  }
  if (!(fabs(yaw) < GEOM_MAX_YAW_MRAD)) {
    return cli_usage_error("geometry",
                           "--yaw: |yaw| must be below %g mrad (the contact search's "
                           "domain)",
                           GEOM_MAX_YAW_MRAD);
  }
  /* the count of wr_geom_table_compute, in metres like it */
  double count = floor((y_to * 1e-3 - y_from * 1e-3) / (step * 1e-3) * (1.0 + 1e-12) + 1e-6) + 1.0;
  if (!(count <= GEOM_MAX_POSITIONS)) {
    return cli_usage_error("geometry",
                           "--step: %.4g positions from --y-from to --y-to, at most "
                           "%.0f (use a larger --step)",
                           count, GEOM_MAX_POSITIONS);
  }
  if (out == NULL) {
    return cli_usage_error("geometry", "missing -o FILE.csv");
  }
  wr_geom *g = cli_geom_build(&ga);
  if (g == NULL) {
    return EXIT_FAIL;
  }
  size_t n = (size_t)count;
  geom_counts cnt = {0, WR_OK, {0}};
  wr_error err;
  wr_error_clear(&err);
  int rc = cli_geom_stream(g, y_from * 1e-3, step * 1e-3, yaw * 1e-3, n, out, &cnt, &err);
  if (rc != EXIT_OK) {
    wr_geom_free(g);
    return rc;
  }
  size_t bad = cnt.bad;
  if (bad == n) {
    wr_geom_free(g);
    return cli_failf(
        "geometry: none of the %zu position(s) has a valid contact (first: %s); "
        "the table %s has their status",
        n, wr_strerror(cnt.first_bad), out);
  }
  geometry_report_flange(&cnt, n);
  if (bad + cnt.zone[WR_FLANGE_TIP] + cnt.zone[WR_FLANGE_OVER] == n) {
    /* a wheelset standing on its flange tip is derailed: no position is a running one */
    wr_geom_free(g);
    return cli_failf(
        "geometry: every position has a wheel on its flange tip or beyond (derailed) "
        "or no valid contact; the table %s has them (flange column)",
        out);
  }
  if (!no_plot) {
    rc = geometry_plot(g, out, plot);
  }
  wr_geom_free(g);
  if (rc == EXIT_OK && bad) {
    fprintf(stderr,
            "wheelrail: geometry: %zu of %zu position(s) without a valid contact (status "
            "column)\n",
            bad, n);
  }
  return rc;
}
