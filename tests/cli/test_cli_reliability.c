/* test_cli_reliability.c -- the wheelrail command against bad inputs ("nothing
 * a user feeds in crashes, hangs, lies or destroys"), run as a program
 * ($WHEELRAIL_BIN, set by CTest), each with the command that showed the defect:
 *
 *  outputs -o a FIFO or a directory is refused with a message and left as it
 *          was; -o a symbolic link writes the file it names, the link stays;
 *  cuts    conicity --amplitudes 1:0.001:6 writes all 5001 rows (was 256); a
 *          514-character list is read whole (was cut at 511 characters); a
 *          manchester --normal list longer than 256 characters likewise;
 *  signals SIGINT / SIGTERM during geometry, conicity and manchester's
 *          timing loop, and while a plotting script runs (to wheelrail alone
 *          and to the whole process group, as Ctrl-C does): exit 130 within
 *          a second, no Python traceback, no output or temporary left;
 *  bounds  geometry with 1e7 positions is refused naming --step (it asked
 *          for 20 GB); a /dev/zero profile is refused as such, not "empty";
 *  failure geometry --y-from 1000 --y-to 1001 --step 1 and --yaw -300 are
 *          refused naming the option; a range where no position touches
 *          exits 1 saying so; manchester --element 0.001 exits 1 and counts
 *          the failed positions on stderr;
 *  checks  a wheel in metres, an upside-down wheel, a SIMPACK wheel with
 *          units.len.f = 1 and a wheel file given as --rail are refused
 *          (exit 1) saying what looks wrong and naming --no-profile-check,
 *          which lets them through;
 *  other   the plotting Python is checked without a shell: a
 *          WHEELRAIL_PYTHON with shell syntax runs nothing; profile check
 *          warns about an unknown SIMPACK key; profile generate --step 0.002
 *          writes points 0.002 mm apart (not 0.004). */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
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

static int count_lines(const char *path) {
  FILE *fp = fopen(path, "r");
  int n = 0, c;
  while (fp && (c = fgetc(fp)) != EOF) {
    n += c == '\n';
  }
  if (fp) {
    fclose(fp);
  }
  return n;
}

static int lstat_is(const char *path, char type) {
  struct stat st;
  if (lstat(path, &st) != 0) {
    return 0;
  }
  return type == 'l'   ? S_ISLNK(st.st_mode)
         : type == 'p' ? S_ISFIFO(st.st_mode)
         : type == 'd' ? S_ISDIR(st.st_mode)
                       : S_ISREG(st.st_mode);
}

int main(void) {
  if (!find_bin()) {
    return 77;
  }
  const char *tmp = wr_test_tmpdir();
  static char p1[1200], p2[1300], p3[4000], what[4096];

  /* ---- what -o may replace ---- */
  {
    snprintf(p1, sizeof p1, "%s/out.fifo", tmp);
    mkfifo(p1, 0600);
    int rc = run("geometry --y-from 0 --y-to 1 --step 0.5 --no-plot -o '%s'", p1);
    snprintf(what, sizeof what,
             "geometry -o FIFO: exit 1, \"FIFO ... refusing\", the FIFO stays [%.300s]", out);
    CHECK(what, rc == 1 && strstr(out, "FIFO") && strstr(out, "refusing") && lstat_is(p1, 'p'));
    snprintf(p2, sizeof p2, "%s/outdir", tmp);
    mkdir(p2, 0777);
    rc = run("conicity -o '%s'", p2);
    snprintf(what, sizeof what, "conicity -o DIRECTORY: exit 1, \"a directory\", it stays [%.300s]",
             out);
    CHECK(what, rc == 1 && strstr(out, "a directory") && lstat_is(p2, 'd') && dir_entries(p2) == 0);
    snprintf(p2, sizeof p2, "%s/profile.fifo", tmp);
    mkfifo(p2, 0600);
    rc = run("profile generate S1002 -o '%s'", p2);
    CHECK("profile generate -o FIFO: exit 1, the FIFO stays", rc == 1 && lstat_is(p2, 'p'));
    snprintf(p1, sizeof p1, "%s/real.csv", tmp);
    write_file(p1, "old\n");
    snprintf(p2, sizeof p2, "%s/link.csv", tmp);
    symlink("real.csv", p2);
    rc = run("geometry --y-from 0 --y-to 1 --step 0.5 --no-plot -o '%s'", p2);
    CHECK("geometry -o SYMLINK: exit 0, the link stays a link, the file it names has the table",
          rc == 0 && lstat_is(p2, 'l') && lstat_is(p1, 'f') && file_has(p1, "y_mm,yaw_mrad") &&
              wr_test_count_tmp(tmp) == 0);
  }

  /* ---- no silent truncation ---- */
  {
    snprintf(p1, sizeof p1, "%s/c5001.csv", tmp);
    int rc = run("conicity --amplitudes 1:0.001:6 -o '%s'", p1);
    snprintf(what, sizeof what,
             "conicity --amplitudes 1:0.001:6: exit 0, 5001 rows + header (got %d lines)",
             count_lines(p1));
    CHECK(what, rc == 0 && count_lines(p1) == 5002);
    /* 514 characters: "1,2,...": 257 values */
    char list[1024] = "";
    for (int k = 0; strlen(list) < 512; ++k) {
      strcat(list, k ? ",1" : "1");
    }
    strcat(list, ",2");
    snprintf(p1, sizeof p1, "%s/c514.csv", tmp);
    rc = run("conicity --method regression --amplitudes %s -o '%s'", list, p1);
    snprintf(what, sizeof what,
             "conicity --amplitudes <%zu characters>: exit 0, every value, the last "
             "(2) too (%d lines)",
             strlen(list), count_lines(p1));
    CHECK(what,
          rc == 0 && count_lines(p1) == (int)(strlen(list) + 1) / 2 + 1 && file_has(p1, "\n2,"));
    char models[1024] = "";
    while (strlen(models) < 300) {
      strcat(models, "hertz,");
    }
    strcat(models, "bogus");
    rc = run("manchester --normal %s --runs 0 --no-plot -o '%s/mlong'", models, tmp);
    CHECK(
        "manchester --normal <300+ characters ending in bogus>: the end is read (exit 2 naming "
        "bogus)",
        rc == 2 && strstr(out, "bogus") != NULL);
  }

  /* ---- bounds and failures ---- */
  {
    snprintf(p1, sizeof p1, "%s/g.csv", tmp);
    int rc = run("geometry --y-from -100 --y-to 100 --step 0.00002 --no-plot -o '%s'", p1);
    snprintf(what, sizeof what,
             "geometry with 1e7 positions: exit 2 naming --step, nothing written [%.200s]", out);
    CHECK(what, rc == 2 && strstr(out, "--step") && !exists(p1));
    rc = run("geometry --y-from 1000 --y-to 1001 --step 1 --no-plot -o '%s'", p1);
    snprintf(what, sizeof what,
             "geometry --y-from 1000 --y-to 1001 --step 1: exit 2 naming --y-from [%.200s]", out);
    CHECK(what, rc == 2 && strstr(out, "--y-from") && !exists(p1));
    rc = run("geometry --y-from -2 --y-to 2 --step 1 --yaw -300 --no-plot -o '%s'", p1);
    snprintf(what, sizeof what, "geometry --yaw -300: exit 2 naming --yaw [%.200s]", out);
    CHECK(what, rc == 2 && strstr(out, "--yaw") && !exists(p1));
    rc = run("geometry --y-from 100 --y-to 101 --step 1 --no-plot -o '%s'", p1);
    snprintf(what, sizeof what,
             "geometry where no position touches: exit 1, \"none of the 2\" [%.300s]", out);
    CHECK(what, rc == 1 && strstr(out, "none of the 2") != NULL);
    snprintf(p2, sizeof p2, "%s/mb_elem", tmp);
    rc =
        run("manchester --case A1.1 --normal exact --element 0.001 --runs 0 --no-plot -o '%s'", p2);
    snprintf(what, sizeof what,
             "manchester --element 0.001: exit 1, \"A1.1_exact: 21 of 21 positions "
             "failed\" on stderr [%.300s]",
             out);
    CHECK(what, rc == 1 && strstr(out, "A1.1_exact: 21 of 21 positions failed") != NULL);
    rc = run("profile check /dev/zero");
    snprintf(what, sizeof what,
             "profile check /dev/zero: exit 1, a long line, not \"empty\" [%.200s]", out);
    CHECK(what, rc == 1 && strstr(out, "line longer than") != NULL && strstr(out, "empty") == NULL);
  }

  /* ---- implausible profiles ---- */
  {
    snprintf(p1, sizeof p1, "%s/w.txt", tmp);
    run("profile generate S1002 -o '%s'", p1);
    snprintf(p2, sizeof p2, "%s/w_m.txt", tmp);
    snprintf(p3, sizeof p3,
             "awk '!/^#/{printf \"%%.12g %%.12g\\n\", $1/1000, $2/1000}' '%s' > '%s'", p1, p2);
    CHECK("a wheel in metres made (awk)", system(p3) == 0);
    int rc = run("conicity --wheel '%s' -o '%s/c_m.csv'", p2, tmp);
    snprintf(what, sizeof what,
             "conicity with a wheel in metres: exit 1, \"metres\" and "
             "\"--no-profile-check\" [%.300s]",
             out);
    CHECK(what, rc == 1 && strstr(out, "metres") && strstr(out, "--no-profile-check"));
    snprintf(p2, sizeof p2, "%s/w_ud.txt", tmp);
    snprintf(p3, sizeof p3, "awk '!/^#/{print $1, -$2}' '%s' > '%s'", p1, p2);
    system(p3);
    rc = run("geometry --wheel '%s' --y-from 0 --y-to 0 --step 1 --no-plot -o '%s/g_ud.csv'", p2,
             tmp);
    snprintf(what, sizeof what,
             "geometry with an upside-down wheel: exit 1, \"upside down\" [%.300s]", out);
    CHECK(what, rc == 1 && strstr(out, "upside down"));
    rc =
        run("geometry --wheel '%s' --no-profile-check --y-from 0 --y-to 0 --step 1 --no-plot -o "
            "'%s/g_ud.csv'",
            p2, tmp);
    CHECK("  with --no-profile-check it is used (no plausibility message)",
          strstr(out, "implausible") == NULL && rc != 2);
    rc = run("geometry --rail '%s' --y-from 0 --y-to 0 --step 1 --no-plot -o '%s/g_wr.csv'", p1,
             tmp);
    snprintf(what, sizeof what, "geometry --rail WHEEL-FILE: exit 1, \"a wheel profile\" [%.300s]",
             out);
    CHECK(what, rc == 1 && strstr(out, "a wheel profile"));
    snprintf(p2, sizeof p2, "%s/w_lenf1.prw", tmp);
    snprintf(p3, sizeof p3,
             "(printf 'header.begin\\n type = 1\\nheader.end\\nspline.begin\\n units.len.f = 1\\n"
             " point.begin\\n'; grep -v '^#' '%s'; printf ' point.end\\nspline.end\\n') > '%s'",
             p1, p2);
    system(p3);
    rc = run("profile check '%s'", p2);
    snprintf(what, sizeof what,
             "profile check of a SIMPACK wheel with units.len.f = 1: exit 1, "
             "\"units.len.f = 1\" [%.300s]",
             out);
    CHECK(what, rc == 1 && strstr(out, "units.len.f = 1"));
    rc = run("profile check --no-profile-check '%s'", p2);
    CHECK("  profile check --no-profile-check: exit 0", rc == 0);
  }

  /* ---- warnings, generate step ---- */
  {
    snprintf(p1, sizeof p1, "%s/w.txt", tmp);
    snprintf(p2, sizeof p2, "%s/w_key.prw", tmp);
    snprintf(p3, sizeof p3,
             "(printf 'header.begin\\n type = 1\\nheader.end\\nspline.begin\\n mirror.q = 1\\n"
             " point.begin\\n'; grep -v '^#' '%s'; printf ' point.end\\nspline.end\\n') > '%s'",
             p1, p2);
    system(p3);
    int rc = run("profile check '%s'", p2);
    snprintf(what, sizeof what,
             "profile check with an unknown SIMPACK key: exit 0, a warning naming "
             "it and its line [%.300s]",
             out);
    CHECK(what, rc == 0 && strstr(out, "warning:") &&
                    strstr(out, ":5: unknown SIMPACK key \"mirror.q\""));
    snprintf(p2, sizeof p2, "%s/fine.txt", tmp);
    rc = run("profile generate S1002 --step 0.002 -o '%s'", p2);
    FILE *fp = fopen(p2, "r");
    char line[256];
    double y0 = NAN, z0 = NAN, dmax = 0.0;
    int n = 0;
    while (fp && fgets(line, sizeof line, fp)) {
      double y, z;
      if (line[0] != '#' && sscanf(line, "%lf %lf", &y, &z) == 2) {
        if (n++ > 0) {
          dmax = fmax(dmax, hypot(y - y0, z - z0));
        }
        y0 = y;
        z0 = z;
      }
    }
    if (fp) {
      fclose(fp);
    }
    snprintf(what, sizeof what,
             "profile generate S1002 --step 0.002: exit 0, points at most 0.0021 mm "
             "apart (got %.6g mm, %d points)",
             dmax, n);
    CHECK(what, rc == 0 && n > 50000 && dmax < 0.0021);
  }

  /* ---- interrupts within a second ---- */
  {
    double dt;
    snprintf(p1, sizeof p1, "%s/int_geom.csv", tmp);
    snprintf(p2, sizeof p2, "%s/int.log", tmp);
    const char *ga[] = {"geometry", "--y-from",  "-20", "--y-to", "20", "--step",
                        "0.00005",  "--no-plot", "-o",  p1,       NULL};
    int rc = interrupt(ga, p2, NULL, 1.0, SIGINT, 0, &dt);
    snprintf(what, sizeof what,
             "SIGINT during geometry (8e5 positions): exit 130 in %.2f s, nothing "
             "written, no temporary",
             dt);
    CHECK(what, rc == 130 && dt < 1.0 && !exists(p1) && wr_test_count_tmp(tmp) == 0);
    snprintf(p1, sizeof p1, "%s/int_con.csv", tmp);
    const char *ca[] = {"conicity", "--amplitudes", "1:0.001:6", "-o", p1, NULL};
    rc = interrupt(ca, p2, NULL, 1.0, SIGTERM, 0, &dt);
    snprintf(what, sizeof what, "SIGTERM during conicity: exit 130 in %.2f s, nothing written", dt);
    CHECK(what, rc == 130 && dt < 1.0 && !exists(p1) && wr_test_count_tmp(tmp) == 0);
    snprintf(p1, sizeof p1, "%s/int_mb", tmp);
    /* the timing loop (1e6 runs of the 21 positions: it is there after 2 s); a single exact
     * solve is not interruptible and takes over a second under ASan, so Hertz + FASTSIM */
    const char *ma[] = {"manchester",   "--case",  "A2.1",   "--normal", "hertz",
                        "--tangential", "fastsim", "--runs", "1000000",  "--no-plot",
                        "-o",           p1,        NULL};
    rc = interrupt(ma, p2, NULL, 2.0, SIGTERM, 0, &dt);
    snprintf(p3, sizeof p3, "%s/report.md", p1);
    snprintf(what, sizeof what,
             "SIGTERM in manchester's timing loop: exit 130 in %.2f s, no "
             "report.md, no temporary",
             dt);
    CHECK(what, rc == 130 && dt < 1.0 && !exists(p3) && wr_test_count_tmp(p1) == 0);
  }

  /* ---- the plotting Python ---- */
  {
    int have_py = system("/usr/bin/python3 -c 'import matplotlib, numpy' >/dev/null 2>&1") == 0;
    if (!have_py) {
      printf("skip: no /usr/bin/python3 with matplotlib: the plotting checks\n");
    } else {
      /* a plotting script that takes its time, cleaning up like tools/wrplot.py */
      snprintf(p1, sizeof p1, "%s/tools", tmp);
      mkdir(p1, 0777);
      snprintf(p2, sizeof p2, "%s/plot_geometry.py", p1);
      write_file(
          p2,
          "import os, sys, tempfile, time\n"
          "out = sys.argv[4]\n"
          "fd, tmp = tempfile.mkstemp(suffix='.png', dir=os.path.dirname(os.path.abspath(out)))\n"
          "os.close(fd)\n"
          "try:\n"
          "    print('plotting', flush=True)\n"
          "    time.sleep(30)\n"
          "    os.replace(tmp, out)\n"
          "except BaseException:\n"
          "    os.unlink(tmp)\n"
          "    raise\n");
      setenv("WHEELRAIL_TOOLS", p1, 1);
      for (int group = 0; group <= 1; ++group) {
        snprintf(p3, sizeof p3, "%s/plot%d", tmp, group);
        mkdir(p3, 0777);
        char csv[4100], log[4100];
        snprintf(csv, sizeof csv, "%s/g.csv", p3);
        snprintf(log, sizeof log, "%s/plot%d.log", tmp, group);
        const char *pa[] = {"geometry", "--y-from", "0",  "--y-to", "1",
                            "--step",   "0.5",      "-o", csv,      NULL};
        double dt;
        int rc = interrupt(pa, log, "plotting", 0.0, SIGINT, group, &dt);
        snprintf(what, sizeof what,
                 "SIGINT while plotting (%s): exit 130 in %.2f s, no traceback, the "
                 "table kept, no temporary PNG",
                 group ? "to the process group, as Ctrl-C" : "to wheelrail", dt);
        CHECK(what, rc == 130 && dt < 1.0 && !file_has(log, "Traceback") && exists(csv) &&
                        dir_entries(p3) == 1);
      }
      unsetenv("WHEELRAIL_TOOLS");
      /* no shell around the Python check */
      snprintf(p1, sizeof p1, "%s/injected", tmp);
      snprintf(p2, sizeof p2, "x'; touch '%s'; echo '", p1);
      setenv("WHEELRAIL_PYTHON", p2, 1);
      snprintf(p3, sizeof p3, "%s/inj.csv", tmp);
      run("geometry --y-from 0 --y-to 1 --step 0.5 -o '%s'", p3);
      unsetenv("WHEELRAIL_PYTHON");
      CHECK("WHEELRAIL_PYTHON with shell syntax: nothing of it is run (no file \"injected\")",
            !exists(p1));
    }
  }
  return wr_test_done();
}
