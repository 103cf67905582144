/* test_cli.c -- the wheelrail command (cli/), run as a program: the binary is
 * $WHEELRAIL_BIN (CTest sets it), output captured with 2>&1.
 *
 * Checks (STYLE.md rule 12: usage on bad arguments, a one-line error naming
 * the file and line on bad input, status mapped to the exit code, atomic
 * output):
 *  - every subcommand's --help exits 0 and names each of its options;
 *  - bad usage exits 2 with one message line (plus the "(see: ... --help)"
 *    pointer), which names the offending argument;
 *  - a malformed profile exits 1 naming file and line; a missing file exits 1
 *    naming it;
 *  - profile generate writes files (plain and SIMPACK) that profile check
 *    accepts, with the generated number of points;
 *  - geometry writes the documented columns (wheelrail/tables.h), and its
 *    numbers are the library's (wr_geom_solve) to the printed precision;
 *  - conicity on EN 15302 wheel A / rail A (case E1, shared files; skipped
 *    when absent) writes amplitude_mm,tan_gamma_e within the standard's
 *    tolerance of the published values and equal to the library's result;
 *  - manchester --case A1.1 --normal hertz --runs 0 --no-plot -o DIR writes
 *    A1.1_hertz.csv and report.md (and nothing of other cases or models);
 *  - outputs in a non-existent directory, over a directory, under a file
 *    fail with exit 1 and leave no file (nor temporary) behind; a failed run
 *    leaves an earlier result untouched;
 *  - SIGINT during a long manchester run: exit 130, no report.md, no temporary;
 *  - hunting: --help names its options; bad usage exits 2; an unknown model
 *    file exits 1 naming it; --linear on model B writes critical.csv with
 *    B,linear-eigenvalue at the eigenvalue critical speed (234.956 km/h,
 *    tests/dynamics/test_hunting_linear.c); the profile contact at 290 and
 *    300 km/h, above the derailment speed of S1002 / UIC60-MB, exits 0 with
 *    the tables and says "derailment", with time and position, per speed. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "cli_run.h"
#include "testutil.h"
#include "wheelrail/geometry.h"
#include "wheelrail/profile.h"

static int lines(const char *s) {
  int n = 0;
  for (; *s; ++s) {
    n += *s == '\n';
  }
  return n;
}

static long file_size(const char *path) {
  struct stat st;
  return stat(path, &st) == 0 ? (long)st.st_size : -1;
}

/* first line of a file into buf */
static int first_line(const char *path, char *buf, size_t n) {
  FILE *fp = fopen(path, "r");
  if (fp == NULL) {
    return 0;
  }
  int ok = fgets(buf, (int)n, fp) != NULL;
  fclose(fp);
  buf[strcspn(buf, "\r\n")] = '\0';
  return ok;
}

/* the usage-error shape: one message line "wheelrail ..." naming `token`,
 * then optionally the pointer line "(see: wheelrail <cmd> --help)" */
static void check_usage_error(const char *args, const char *token) {
  char what[1200];
  int rc = run("%s", args);
  char first[1024];
  snprintf(first, sizeof first, "%.*s", (int)strcspn(out, "\n"), out);
  const char *second = strchr(out, '\n');
  int shape = strncmp(first, "wheelrail", 9) == 0 &&
              (lines(out) == 1 ||
               (lines(out) == 2 && second && strncmp(second + 1, "(see: wheelrail", 15) == 0));
  snprintf(what, sizeof what, "\"wheelrail %s\": exit 2, one message line naming \"%s\" [%.300s]",
           args, token, first);
  CHECK(what, rc == 2 && shape && strstr(first, token) != NULL);
}

static void check_help(const char *args, const char *const *opts) {
  int rc = run("%s", args);
  char what[1200], missing[512] = "";
  for (int i = 0; opts[i]; ++i) {
    char pat[64];
    snprintf(pat, sizeof pat, "%s", opts[i]);
    if (strstr(out, pat) == NULL) {
      strncat(missing, " ", sizeof missing - strlen(missing) - 1);
      strncat(missing, opts[i], sizeof missing - strlen(missing) - 1);
    }
  }
  snprintf(what, sizeof what, "\"wheelrail %s\": exit 0, names every option (missing:%s)", args,
           missing[0] ? missing : " none");
  CHECK(what, rc == 0 && missing[0] == '\0');
}

int main(void) {
  gsl_set_error_handler_off(); /* as the CLI does: wr_conicity below reports GSL's errors */
  if (!find_bin()) {
    return 77;
  }
  const char *tmp = wr_test_tmpdir();
  char p1[1200], p2[2048], p3[2048], what[2600];

  /* ---- help ---- */
  {
    const char *top[] = {"manchester", "geometry", "conicity", "profile",
                         "hunting",    "--help",   NULL};
    check_help("--help", top);
    const char *geo[] = {"--wheel",
                         "--rail",
                         "--wheel-left",
                         "--rail-left",
                         "--inclination",
                         "--rail-rotation",
                         "--gauge",
                         "--gauge-depth",
                         "--flange-back",
                         "--tape-radius",
                         "--tape-offset",
                         "--max-gap",
                         NULL};
    const char *geom[] = {"--y-from", "--y-to", "--step",    "--yaw",
                          "-o",       "--plot", "--no-plot", NULL};
    check_help("geometry --help", geom);
    check_help("geometry --help", geo);
    const char *con[] = {"--amplitudes", "--method", "wavelength", "regression",
                         "--dy",         "--table",  "-o",         NULL};
    check_help("conicity --help", con);
    check_help("conicity --help", geo);
    const char *man[] = {"--case",      "A1.1",       "A1.2",           "--normal", "hertz",
                         "multi-hertz", "semi-hertz", "kik-piotrowski", "exact",    "--tangential",
                         "fastsim",     "--element",  "--exact-runs",   "--speed",  "--mu",
                         "--wheel",     "--rail",     "--inclination",  "--runs",   "--no-plot",
                         "-o",          NULL};
    check_help("manchester --help", man);
    const char *pro[] = {"generate",
                         "check",
                         "--inclination",
                         "--flange-height",
                         "--flange-thickness",
                         "--step",
                         "-o",
                         "--kind",
                         NULL};
    check_help("profile --help", pro);
    check_help("profile generate --help", pro);
    check_help("profile check --help", pro);
    CHECK("\"wheelrail --version\": exit 0, prints the version",
          run("--version") == 0 && strncmp(out, "wheelrail ", 10) == 0);
    CHECK("\"wheelrail\" without a command: exit 2 and the usage",
          run("") == 2 && strstr(out, "usage:") != NULL);
  }

  /* ---- bad usage: exit 2 ---- */
  {
    CHECK("unknown command: exit 2, names it, then the usage",
          run("bogus") == 2 && strstr(out, "\"bogus\"") != NULL && strstr(out, "usage:") != NULL);
    check_usage_error("geometry --bogus", "--bogus");
    check_usage_error("geometry -o x.csv", "--y-from");
    check_usage_error("geometry --y-from abc --y-to 1 --step 1 -o x.csv", "abc");
    check_usage_error("geometry --y-from 1 --y-to 0 --step 1 -o x.csv", "--step");
    check_usage_error("geometry --y-from 0 --y-to 1 --step 1", "-o");
    check_usage_error("geometry --yaw", "--yaw");
    check_usage_error("geometry --y-from 0 --y-to 1 --step 1 --gauge x -o x.csv", "--gauge");
    check_usage_error("conicity --method foo -o x.csv", "foo");
    check_usage_error("conicity --amplitudes 0 -o x.csv", "amplitudes");
    check_usage_error("conicity --amplitudes 3:1 -o x.csv", "3:1");
    check_usage_error("conicity --dy 0 -o x.csv", "--dy");
    check_usage_error("conicity", "-o");
    check_usage_error("manchester --case B1", "B1");
    check_usage_error("manchester --normal exakt", "exakt");
    check_usage_error("manchester --element 0", "--element");
    check_usage_error("manchester --rolling-step 0", "--rolling-step");
    check_usage_error("manchester --rolling-step 0.3", "exceeds the element size");
    check_usage_error("manchester --rolling-step 0.01", "below a tenth");
    check_usage_error("manchester --exact-runs -1", "--exact-runs");
    check_usage_error("manchester --runs 1.5", "--runs");
    check_usage_error("manchester --frob", "--frob");
    check_usage_error("profile frob", "frob");
    check_usage_error("profile generate", "which profile");
    check_usage_error("profile generate S1002", "-o");
    check_usage_error("profile generate S1002 --flange-height x -o y.txt", "--flange-height");
    check_usage_error("profile generate XYZ -o y.txt", "XYZ");
    check_usage_error("profile check", "which file");
    check_usage_error("profile check --kind x f.txt", "--kind");
    CHECK("no output written by the failed invocations", !exists("x.csv") && !exists("y.txt"));
  }

  /* ---- bad input: exit 1, file and line ---- */
  {
    snprintf(p1, sizeof p1, "%s/bad_profile.txt", tmp);
    write_file(p1, "# y_mm z_mm\n-70 10\n-60 5\n-50 abc\n-40 2\n");
    int rc = run("profile check '%s'", p1);
    char loc[2100];
    snprintf(loc, sizeof loc, "%s:4:", p1);
    snprintf(what, sizeof what, "malformed profile: exit 1, one line \"<file>:4: ...\" [%.*s]",
             (int)strcspn(out, "\n"), out);
    CHECK(what, rc == 1 && lines(out) == 1 && strstr(out, loc) != NULL);
    snprintf(p3, sizeof p3, "%s/g_bad.csv", tmp);
    rc = run("geometry --wheel '%s' --y-from 0 --y-to 1 --step 1 --no-plot -o '%s'", p1, p3);
    CHECK("geometry with the malformed wheel: exit 1, names file and line, no output",
          rc == 1 && lines(out) == 1 && strstr(out, loc) != NULL && !exists(p3));
    snprintf(p2, sizeof p2, "%s/short_profile.txt", tmp);
    write_file(p2, "1 2\n");
    rc = run("profile check '%s'", p2);
    snprintf(loc, sizeof loc, "%s:1:", p2);
    CHECK("a one-point profile: exit 1, names file and line", rc == 1 && strstr(out, loc) != NULL);
    snprintf(p3, sizeof p3, "%s/no_such_profile.txt", tmp);
    rc = run("profile check '%s'", p3);
    CHECK("missing file: exit 1, one line naming it",
          rc == 1 && lines(out) == 1 && strstr(out, "no_such_profile.txt") != NULL);
    rc = run("manchester --rail '%s' --runs 0 --no-plot -o '%s/m_missing'", p3, tmp);
    snprintf(p1, sizeof p1, "%s/m_missing/report.md", tmp);
    CHECK("manchester with a missing rail file: exit 1, names it, no report",
          rc == 1 && strstr(out, "no_such_profile.txt") != NULL && !exists(p1));
  }

  /* ---- profile generate -> profile check ---- */
  {
    wr_error err;
    wr_profile *g = NULL;
    wr_profile_generate("S1002", NULL, &g, &err);
    size_t np = g ? wr_profile_npoints(g) : 0;
    wr_profile_free(g);
    snprintf(p1, sizeof p1, "%s/s1002.txt", tmp);
    CHECK("profile generate S1002 -o s1002.txt: exit 0",
          run("profile generate S1002 -o '%s'", p1) == 0);
    char pts[128];
    snprintf(pts, sizeof pts, "wheel profile, %zu points, valid", np);
    int rc = run("profile check '%s' --kind wheel", p1);
    snprintf(what, sizeof what, "profile check --kind wheel accepts it: \"%s\"", pts);
    CHECK(what, rc == 0 && strstr(out, pts) != NULL);
    CHECK("profile check without --kind accepts it too",
          run("profile check '%s'", p1) == 0 && strstr(out, "valid") != NULL);
    snprintf(p2, sizeof p2, "%s/uic60mb.prr", tmp);
    CHECK("profile generate UIC60-MB -o uic60mb.prr (SIMPACK): exit 0",
          run("profile generate UIC60-MB -o '%s'", p2) == 0);
    rc = run("profile check '%s'", p2);
    CHECK("profile check reads it as a rail, with the width 14 mm below the top",
          rc == 0 && strstr(out, "rail profile") != NULL &&
              strstr(out, "14 mm below the top") != NULL);
    CHECK("the generated wheel serves as --wheel input of geometry",
          run("geometry --wheel '%s' --y-from 0 --y-to 0 --step 1 --no-plot -o '%s/g_own.csv'", p1,
              tmp) == 0);
  }

  /* ---- geometry: documented columns, the library's numbers ---- */
  {
    snprintf(p1, sizeof p1, "%s/geometry.csv", tmp);
    int rc = run("geometry --y-from -2 --y-to 2 --step 0.5 --yaw -3 --no-plot -o '%s'", p1);
    CHECK("geometry --y-from -2 --y-to 2 --step 0.5 --yaw -3: exit 0", rc == 0);
    char hdr[2048];
    first_line(p1, hdr, sizeof hdr);
    CHECK("geometry CSV header = the columns documented in wheelrail/tables.h",
          strcmp(hdr,
                 "y_mm,yaw_mrad,side,contact,roll_mrad,dz_mm,x_mm,y_wheel_mm,z_wheel_mm,"
                 "y_rail_mm,z_rail_mm,angle_mrad,rolling_radius_mm,delta_r_mm,gap_mm,"
                 "x_track_mm,y_track_mm,z_track_mm,theta_mrad,k_wheel_lat_1pm,"
                 "k_wheel_roll_1pm,k_rail_lat_1pm,status,flange") == 0);
    /* the library at y = 1.5 mm, yaw = -3 mrad (defaults: S1002, UIC60-MB 1:40) */
    wr_error err;
    wr_profile *w = NULL, *r = NULL;
    wr_profile_generate("S1002", NULL, &w, &err);
    wr_profile_generate("UIC60-MB", NULL, &r, &err);
    wr_geom *g = NULL;
    wr_geom_alloc(w, w, r, r, NULL, NULL, NULL, &g, &err);
    wr_geom_state s;
    wr_geom_solve(g, 1.5e-3, -3e-3, &s);
    FILE *fp = fopen(p1, "r");
    char line[4096];
    int rows = 0, found = 0;
    double worst = 0.0;
    while (fp && fgets(line, sizeof line, fp)) {
      if (rows++ == 0) {
        continue;
      }
      double y, yaw, roll, dz, x, yw, zw, yr, zr, ang, rr, dr;
      char side[16];
      int contact;
      if (sscanf(line, "%lf,%lf,%15[a-z],%d,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &y, &yaw,
                 side, &contact, &roll, &dz, &x, &yw, &zw, &yr, &zr, &ang, &rr, &dr) == 14 &&
          fabs(y - 1.5) < 1e-9 && contact == 1) {
        int k = strcmp(side, "right") == 0 ? WR_RIGHT : WR_LEFT;
        const wr_contact_point *c = &s.c[k][0];
        double d[9] = {roll - s.roll * 1e3,   dz - s.dz * 1e3,
                       x - c->x * 1e3,        yw - c->y_wheel * 1e3,
                       zw - c->z_wheel * 1e3, yr - c->y_rail * 1e3,
                       ang - c->angle * 1e3,  rr - c->rolling_radius * 1e3,
                       dr - s.delta_r * 1e3};
        for (int i = 0; i < 9; ++i) {
          worst = fmax(worst, fabs(d[i]));
        }
        found++;
      }
    }
    if (fp) {
      fclose(fp);
    }
    CHECK("geometry CSV: 9 positions x 2 wheels (+ header)", rows >= 19);
    CHECK("geometry CSV: the y = 1.5 mm rows of both wheels found", found == 2);
    CHECK_NEAR(
        "geometry CSV = wr_geom_solve at y = 1.5 mm, yaw = -3 mrad (roll, dz, x, contact "
        "points, angle, radius, delta_r; 9 printed digits) [mm, mrad]",
        worst, 0.0, 1e-6);
    wr_geom_free(g);
    wr_profile_free(w);
    wr_profile_free(r);
  }

  /* ---- conicity, EN 15302 case E1 ---- */
  {
    char wa[1100] = "", ra[1100] = "";
    const char *q = wr_test_shared_profile("EN15302_WheelA.txt");
    if (q) {
      snprintf(wa, sizeof wa, "%s", q);
    }
    q = wr_test_shared_profile("EN15302_RailA.txt");
    if (q) {
      snprintf(ra, sizeof ra, "%s", q);
    }
    if (wa[0] && ra[0]) {
      snprintf(p1, sizeof p1, "%s/conicity.csv", tmp);
      snprintf(p2, sizeof p2, "%s/conicity_dr.csv", tmp);
      int rc = run("conicity --wheel '%s' --rail '%s' --gauge 1435.16 --table '%s' -o '%s'", wa, ra,
                   p2, p1);
      CHECK("conicity, EN 15302 wheel A / rail A, gauge 1435.16 mm: exit 0", rc == 0);
      char hdr[256];
      first_line(p1, hdr, sizeof hdr);
      CHECK("conicity CSV header amplitude_mm,tan_gamma_e",
            strcmp(hdr, "amplitude_mm,tan_gamma_e") == 0);
      first_line(p2, hdr, sizeof hdr);
      CHECK("--table CSV header y_mm,delta_r_mm,flange",
            strcmp(hdr, "y_mm,delta_r_mm,flange") == 0);
      /* the library on the same table: delta_r every 0.01 mm over +-9 mm */
      wr_error err;
      wr_profile *w = NULL, *r = NULL;
      wr_profile_read(wa, WR_PROFILE_WHEEL, NULL, &w, &err);
      wr_profile_read(ra, WR_PROFILE_RAIL, NULL, &r, &err);
      wr_track_params tr;
      wr_track_params_default(&tr);
      tr.gauge = 1.43516;
      wr_geom *g = NULL;
      wr_geom_alloc(w, w, r, r, NULL, &tr, NULL, &g, &err);
      enum { M = 1801 };
      static double yy[M], dd[M];
      for (int i = 0; i < M; ++i) {
        yy[i] = (-9.0 + 0.01 * i) * 1e-3;
        wr_geom_state s;
        wr_geom_solve(g, yy[i], 0.0, &s);
        dd[i] = s.delta_r;
      }
      double amp[6] = {1e-3, 2e-3, 3e-3, 4e-3, 5e-3, 6e-3}, tg[6];
      wr_conicity(WR_CONICITY_WAVELENGTH, yy, dd, M, amp, 6, tg);
      const double e1[6] = {0.125, 0.155, 0.188, 0.216, 0.254, 0.303}; /* EN 15302 case E1 */
      FILE *fp = fopen(p1, "r");
      char line[256];
      int n = 0;
      double wlib = 0.0, wstd = 0.0;
      while (fp && fgets(line, sizeof line, fp)) {
        double a, t;
        if (sscanf(line, "%lf,%lf", &a, &t) == 2 && n < 6) {
          wlib = fmax(wlib, fabs(t - tg[n]) + fabs(a - (n + 1)));
          wstd = fmax(wstd, fabs(t - e1[n]) / fmin(0.05, 0.5 * e1[n]));
          n++;
        }
      }
      if (fp) {
        fclose(fp);
      }
      CHECK("conicity CSV: amplitudes 1 .. 6 mm (the default)", n == 6);
      CHECK_NEAR(
          "conicity CSV = wr_conicity on the library's delta_r table (printed to 6 "
          "decimals)",
          wlib, 0.0, 1e-6);
      CHECK_NEAR(
          "conicity CSV vs EN 15302 case E1: max |diff| / min(0.05, 0.5 tan g) (the "
          "standard's tolerance)",
          wstd, 0.0, 1.0);
      wr_geom_free(g);
      wr_profile_free(w);
      wr_profile_free(r);
    }
  }

  /* ---- manchester A1.1 hertz ---- */
  {
    snprintf(p1, sizeof p1, "%s/mb", tmp);
    int rc = run("manchester --case A1.1 --normal hertz --runs 0 --no-plot -o '%s'", p1);
    CHECK("manchester --case A1.1 --normal hertz --runs 0 --no-plot: exit 0, says where",
          rc == 0 && strstr(out, p1) != NULL);
    snprintf(p2, sizeof p2, "%s/A1.1_hertz.csv", p1);
    snprintf(p3, sizeof p3, "%s/report.md", p1);
    CHECK("  A1.1_hertz.csv and report.md written", exists(p2) && exists(p3));
    char hdr[1024];
    first_line(p2, hdr, sizeof hdr);
    CHECK("  the CSV has the benchmark columns",
          strncmp(hdr, "case,model,step,y_mm,yaw_mrad,side", 34) == 0);
    snprintf(p2, sizeof p2, "%s/A1.2_hertz.csv", p1);
    snprintf(p3, sizeof p3, "%s/A1.1_multi-hertz.csv", p1);
    CHECK("  nothing of A1.2 or other models", !exists(p2) && !exists(p3));
    CHECK("  no temporary left", wr_test_count_tmp(p1) == 0);
  }

  /* ---- output failures leave nothing behind ---- */
  {
    snprintf(p1, sizeof p1, "%s/nodir/sub/g.csv", tmp);
    int rc = run("geometry --y-from 0 --y-to 1 --step 0.5 --no-plot -o '%s'", p1);
    snprintf(p2, sizeof p2, "%s/nodir", tmp);
    CHECK("geometry -o into a non-existent directory: exit 1, names the path, nothing created",
          rc == 1 && lines(out) == 1 && strstr(out, "nodir/sub/g.csv") != NULL && !exists(p2));
    snprintf(p1, sizeof p1, "%s/nodir/c.csv", tmp);
    rc = run("conicity -o '%s'", p1);
    CHECK("conicity -o into a non-existent directory: exit 1, nothing created",
          rc == 1 && !exists(p2));
    snprintf(p1, sizeof p1, "%s/nodir/s.txt", tmp);
    rc = run("profile generate S1002 -o '%s'", p1);
    CHECK("profile generate -o into a non-existent directory: exit 1, nothing created",
          rc == 1 && !exists(p2));
    snprintf(p1, sizeof p1, "%s/adir", tmp);
    mkdir(p1, 0777);
    rc = run("geometry --y-from 0 --y-to 1 --step 0.5 --no-plot -o '%s'", p1);
    CHECK("geometry -o over a directory: exit 1, no temporary left next to it",
          rc == 1 && wr_test_count_tmp(tmp) == 0);
    snprintf(p1, sizeof p1, "%s/afile", tmp);
    write_file(p1, "keep\n");
    rc = run("manchester --case A1.1 --normal hertz --runs 0 --no-plot -o '%s/out'", p1);
    CHECK("manchester -o under a file: exit 1, names the path",
          rc == 1 && strstr(out, "afile") != NULL);
    CHECK("  the file is untouched", file_size(p1) == 5);
    /* a failed run does not clobber an earlier result */
    snprintf(p1, sizeof p1, "%s/keep.csv", tmp);
    run("geometry --y-from 0 --y-to 1 --step 0.5 --no-plot -o '%s'", p1);
    long before = file_size(p1);
    snprintf(p2, sizeof p2, "%s/bad_profile.txt", tmp);
    rc = run("geometry --wheel '%s' --y-from 0 --y-to 5 --step 0.5 --no-plot -o '%s'", p2, p1);
    CHECK("a failed run leaves the earlier output as it was",
          rc == 1 && before > 0 && file_size(p1) == before);
  }

  /* ---- interrupt: SIGINT during a long run (all models, 1000 timing runs:
   * tens of seconds) ---- */
  {
    snprintf(p1, sizeof p1, "%s/mb_int", tmp);
    fflush(stdout);
    pid_t pid = fork();
    if (pid == 0) {
      if (freopen("/dev/null", "w", stdout) == NULL || freopen("/dev/null", "w", stderr) == NULL) {
        _exit(126);
      }
      execl(bin, bin, "manchester", "--runs", "1000", "--no-plot", "-o", p1, (char *)NULL);
      _exit(127);
    }
    struct timespec ts = {0, 500000000L}; /* 0.5 s: well inside the run */
    nanosleep(&ts, NULL);
    int status = 0, running = pid > 0 && waitpid(pid, &status, WNOHANG) == 0;
    CHECK("the long run is still going after 0.5 s", running);
    int code = -1;
    if (running) {
      kill(pid, SIGINT);
      struct timespec step = {0, 20000000L};
      for (int i = 0; i < 1000 && waitpid(pid, &status, WNOHANG) == 0; ++i) { /* <= 20 s */
        nanosleep(&step, NULL);
      }
      if (kill(pid, 0) == 0 && waitpid(pid, &status, WNOHANG) == 0) {
        kill(pid, SIGKILL); /* the child started above; should not be needed */
        waitpid(pid, &status, 0);
      }
      code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    snprintf(p2, sizeof p2, "%s/report.md", p1);
    snprintf(what, sizeof what, "SIGINT: exit code 130 (got %d)", code);
    CHECK(what, code == 130);
    CHECK("SIGINT: no report.md, no temporary left", !exists(p2) && wr_test_count_tmp(p1) == 0);
  }

  /* ---- hunting ---- */
  {
    const char *hun[] = {"--model",      "--speed-from", "--speed-to", "--step",    "--linear",
                         "--nonlinear",  "--contact",    "--wheel",    "--rail",    "--normal",
                         "--tangential", "--y0",         "--time",     "--stepper", "--rtol",
                         "--no-plot",    "-o",           NULL};
    check_help("hunting --help", hun);
    check_usage_error("hunting --contact foo", "--contact");
    check_usage_error("hunting --speed-from 100 --speed-to 50", "--speed-from");
    snprintf(p1, sizeof p1, "%s/no-such-model.yaml", tmp);
    snprintf(p2, sizeof p2, "%s/hunting-bad", tmp);
    int rc = run("hunting --model '%s' -o '%s'", p1, p2);
    CHECK("hunting --model MISSING.yaml: exit 1, names the file",
          rc == 1 && strstr(out, "no-such-model.yaml") != NULL);
    snprintf(p2, sizeof p2, "%s/hunting-B", tmp);
    rc = run(
        "hunting --model B --linear --speed-from 200 --speed-to 260 --step 10 --no-plot -o '%s'",
        p2);
    char p4[2100];
    snprintf(p4, sizeof p4, "%s/critical.csv", p2);
    char line[256] = "";
    FILE *fp = fopen(p4, "r");
    double vc = NAN;
    if (fp != NULL) {
      if (fgets(line, sizeof line, fp) != NULL &&
          strncmp(line, "model,method,critical_speed_kmh", 31) == 0 &&
          fgets(line, sizeof line, fp) != NULL) {
        sscanf(line, "B,linear-eigenvalue,%lf", &vc);
      }
      fclose(fp);
    }
    snprintf(what, sizeof what,
             "hunting --model B --linear: exit 0, critical.csv row "
             "B,linear-eigenvalue,234.956 (got %.6g)",
             vc);
    CHECK(what, rc == 0 && fabs(vc - 234.956) < 1e-3);
    snprintf(p2, sizeof p2, "%s/hunting-derail", tmp);
    rc =
        run("hunting --model C --nonlinear --contact profile --speed-from 290 --speed-to 300 "
            "--step 10 --time 1 --no-plot -o '%s'",
            p2);
    snprintf(p4, sizeof p4, "%s/logdec.csv", p2);
    const char *d1 =
        strstr(out, "decay at 290 km/h: derailment: a wheel climbed its flange at t = ");
    const char *d2 = strstr(out, "decay at 300 km/h: derailment");
    snprintf(what, sizeof what,
             "hunting C --contact profile at 290, 300 km/h: logdec.csv, a "
             "derailment message per speed naming t and y, \"2 of 2 speeds failed\", exit 1 (no "
             "speed succeeded) [%.200s]",
             out);
    CHECK(what, rc == 1 && exists(p4) && d1 != NULL && d2 != NULL && strstr(d1, "y = ") != NULL &&
                    strstr(out, "2 of 2 speeds failed") != NULL);
  }

  return wr_test_done();
}
