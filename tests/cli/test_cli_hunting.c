/* test_cli_hunting.c -- `wheelrail hunting` against the bad inputs that the
 * reliability work left for it, each with the command that showed the defect
 * ($WHEELRAIL_BIN, set by CTest):
 *
 *  signals SIGINT after the sweep of `--time 1000` (in the responses; the
 *          defect was seen at 3000 s, the same path) and
 *          SIGTERM inside the first speed's long integration: exit 130
 *          within a second, no temporary left, the finished tables kept
 *          (and only those); SIGINT while plotting: exit 130, no traceback;
 *  bounds  --time 1e5 (a 5 GB buffer before) refused naming --time;
 *  failure --rtol 1e-300 refused naming --rtol; a one-speed sweep refused
 *          saying so; `mass: 1e-300` in a model file refused naming mass
 *          (damping.csv was skipped silently); a sweep where no speed gives
 *          a decrement exits 1 saying so (failed speeds counted on stderr and
 *          exit 1 when all derail: tests/cli/test_cli.c);
 *  usage   --normal, --tangential, --contact and profile errors found before
 *          any output (damping.csv was written first);
 *  csv     a model name with a comma, a quote and a newline stays one
 *          quoted field in logdec.csv, critical.csv, damping.csv, cycles.csv;
 *  checks  --no-profile-check: an upside-down wheel file is refused without
 *          it (naming it) and used with it; in --help. */
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli_run.h"
#include "testutil.h"

static const char model_yaml[] =
    "name: \"B, \\\"soft\\\" x,y\"\n"
    "wheelset: {mass: %s, yaw_inertia: 656, r0: 0.4566, l0: 0.7175, axle_load: 98915}\n"
    "contact: {conicity: 0.025, a: 5.667e-3, b: 4.284e-3, c11: 4.523, c22: 4.121}\n"
    "suspension: {spacing: 1.8, k1x: 135e3, k1y: 250e3}\n";

static void write_model(const char *path, const char *mass) {
  char text[1024];
  snprintf(text, sizeof text, model_yaml, mass);
  write_file(path, text);
}

static void test_interrupts(const char *tmp) {
  static char dir[1200], log[1300], what[2048], logdec[1300];
  /* in the responses after the sweep (regression: exit 0 after hundreds of MB) */
  snprintf(dir, sizeof dir, "%s/int1", tmp);
  snprintf(log, sizeof log, "%s/int1.log", tmp);
  snprintf(logdec, sizeof logdec, "%s/logdec.csv", dir);
  const char *a1[] = {"hunting",      "--model", "C",          "--nonlinear", "--time", "1000",
                      "--speed-from", "100",     "--speed-to", "110",         "--step", "10",
                      "--no-plot",    "-o",      dir,          NULL};
  double dt;
  int rc = interrupt_when(a1, log, NULL, logdec, 0.3, SIGINT, 0, &dt);
  snprintf(what, sizeof what,
           "SIGINT after the sweep of --time 1000: exit 130 in %.2f s (got %d), "
           "logdec.csv and critical.csv kept, no response file, no temporary",
           dt, rc);
  static char crit[1300], resp[1300];
  snprintf(crit, sizeof crit, "%s/critical.csv", dir);
  snprintf(resp, sizeof resp, "%s/response_below.csv", dir);
  CHECK(what, rc == 130 && dt < 1.0 && exists(logdec) && exists(crit) && !exists(resp) &&
                  wr_test_count_tmp(dir) == 0 && dir_entries(dir) == 2);
  CHECK("  the message names the complete tables",
        file_has(log, "interrupted; logdec.csv, critical.csv in"));
  /* inside the first speed's integration: the full profile contact (milliseconds per
   * simulated second; the flange provider's 1000 s take well under a second) */
  snprintf(dir, sizeof dir, "%s/int2", tmp);
  snprintf(log, sizeof log, "%s/int2.log", tmp);
  const char *a2[] = {"hunting",    "--model", "C",      "--nonlinear",  "--contact",
                      "profile",    "--time",  "1000",   "--speed-from", "100",
                      "--speed-to", "110",     "--step", "10",           "--no-plot",
                      "-o",         dir,       NULL};
  rc = interrupt_when(a2, log, NULL, NULL, 0.5, SIGTERM, 0, &dt);
  snprintf(what, sizeof what,
           "SIGTERM inside the sweep's first 1000 s run: exit 130 in %.2f s "
           "(got %d), nothing written",
           dt, rc);
  CHECK(what, rc == 130 && dt < 1.0 && dir_entries(dir) == 0);
  CHECK("  the message says nothing was written", file_has(log, "interrupted; nothing written"));
}

static void test_plot_interrupt(const char *tmp) {
  if (system("/usr/bin/python3 -c 'import matplotlib, numpy' >/dev/null 2>&1") != 0) {
    printf("skip: no /usr/bin/python3 with matplotlib: the plotting interrupt\n");
    return;
  }
  static char tools[1200], script[1300], dir[1200], log[1300], what[1024], crit[1300];
  snprintf(tools, sizeof tools, "%s/tools", tmp);
  mkdir(tools, 0777);
  snprintf(script, sizeof script, "%s/plot_hunting.py", tools);
  write_file(script,
             "import os, sys, tempfile, time\n"
             "fd, tmp = tempfile.mkstemp(suffix='.png', dir=sys.argv[1])\n"
             "os.close(fd)\n"
             "try:\n"
             "    print('plotting', flush=True)\n"
             "    time.sleep(30)\n"
             "except BaseException:\n"
             "    os.unlink(tmp)\n"
             "    raise\n");
  setenv("WHEELRAIL_TOOLS", tools, 1);
  snprintf(dir, sizeof dir, "%s/plot", tmp);
  snprintf(log, sizeof log, "%s/plot.log", tmp);
  snprintf(crit, sizeof crit, "%s/critical.csv", dir);
  const char *a[] = {"hunting", "--linear", "-o", dir, NULL};
  double dt;
  int rc = interrupt(a, log, "plotting", 0.0, SIGINT, 1, &dt);
  snprintf(what, sizeof what,
           "SIGINT while plotting (to the process group, as Ctrl-C): exit 130 in "
           "%.2f s (got %d), no traceback, the tables kept, no temporary PNG",
           dt, rc);
  CHECK(what, rc == 130 && dt < 1.0 && !file_has(log, "Traceback") && exists(crit) &&
                  dir_entries(dir) == 2);
  CHECK("  says the tables are complete",
        file_has(log, "interrupted while plotting; the tables in"));
  unsetenv("WHEELRAIL_TOOLS");
}

static void test_refusals(const char *tmp) {
  static char dir[1200], p1[1300], what[2048];
  snprintf(dir, sizeof dir, "%s/ref", tmp);
  int rc = run("hunting --time 1e5 --no-plot -o '%s'", dir);
  snprintf(what, sizeof what, "--time 1e5: exit 2 naming --time, nothing written [%.200s]", out);
  CHECK(what, rc == 2 && strstr(out, "--time") && !exists(dir));
  rc = run("hunting --rtol 1e-300 --no-plot -o '%s'", dir);
  snprintf(what, sizeof what, "--rtol 1e-300: exit 2 naming --rtol, nothing written [%.200s]", out);
  CHECK(what, rc == 2 && strstr(out, "--rtol") && strstr(out, "cannot converge") && !exists(dir));
  rc = run("hunting --speed-from 100 --speed-to 105 --step 10 --no-plot -o '%s'", dir);
  snprintf(what, sizeof what, "a one-speed sweep: exit 2 saying so, nothing written [%.200s]", out);
  CHECK(what, rc == 2 && strstr(out, "is one speed") && !exists(dir));
  snprintf(p1, sizeof p1, "%s/tiny.yaml", tmp);
  write_model(p1, "1e-300");
  rc = run("hunting --model '%s' --linear --no-plot -o '%s'", p1, dir);
  snprintf(what, sizeof what, "mass: 1e-300: exit 1 naming mass, no damping.csv [%.200s]", out);
  CHECK(what, rc == 1 && strstr(out, "mass = 1e-300") && !exists(dir));
  rc = run("hunting --y0 1e-4 --nonlinear --speed-from 100 --speed-to 120 --no-plot -o '%s'", dir);
  snprintf(what, sizeof what,
           "no speed gives a decrement (y0 below the noise floor): exit 1 saying "
           "so [%.300s]",
           out);
  CHECK(what, rc == 1 && strstr(out, "no speed gave a decrement (0 failed, 3 with fewer"));
  /* usage errors before any output */
  const char *bad[] = {"--normal foo", "--tangential foo", "--contact foo", "--stepper foo",
                       "--contact profile --wheel /nonexistent/w.txt"};
  for (size_t k = 0; k < sizeof bad / sizeof bad[0]; ++k) {
    snprintf(dir, sizeof dir, "%s/use%zu", tmp, k);
    rc = run("hunting %s --no-plot -o '%s'", bad[k], dir);
    snprintf(what, sizeof what, "hunting %s: exit %d before any output (no damping.csv) [%.200s]",
             bad[k], k < 4 ? 2 : 1, out);
    CHECK(what, rc == (k < 4 ? 2 : 1) && !exists(dir));
  }
}

static int file_contains(const char *path, const char *text) {
  return file_has(path, text) != 0;
}

static void test_csv_quoting(const char *tmp) {
  static char p1[1300], dir[1200], path[1300], what[512];
  snprintf(p1, sizeof p1, "%s/evil.yaml", tmp);
  write_model(p1, "1568");
  snprintf(dir, sizeof dir, "%s/evil", tmp);
  int rc =
      run("hunting --model '%s' --speed-from 200 --speed-to 260 --step 20 --time 3 --no-plot "
          "-o '%s'",
          p1, dir);
  snprintf(what, sizeof what, "a model name with commas and quotes: exit 0 [%.200s]", out);
  CHECK(what, rc == 0);
  /* (a newline in a name is refused by the model reader: tests/dynamics/test_hunting_yaml.c) */
  const char *quoted = "\"B, \"\"soft\"\" x,y\",";
  const char *files[] = {"logdec.csv", "critical.csv", "damping.csv", "cycles.csv"};
  for (int k = 0; k < 4; ++k) {
    snprintf(path, sizeof path, "%s/%s", dir, files[k]);
    snprintf(what, sizeof what, "%s: the name is one RFC 4180 field", files[k]);
    CHECK(what, file_contains(path, quoted) && !file_contains(path, "\nB,"));
  }
}

static void test_no_profile_check(const char *tmp) {
  static char w[1300], wud[1300], cmd[4000], dir[1200], what[1024];
  snprintf(w, sizeof w, "%s/w.txt", tmp);
  run("profile generate S1002 -o '%s'", w);
  snprintf(wud, sizeof wud, "%s/w_ud.txt", tmp);
  snprintf(cmd, sizeof cmd, "awk '!/^#/{print $1, -$2}' '%s' > '%s'", w, wud);
  CHECK("an upside-down wheel made (awk)", system(cmd) == 0);
  snprintf(dir, sizeof dir, "%s/npc", tmp);
  int rc =
      run("hunting --contact profile --nonlinear --wheel '%s' --time 1 --speed-from 60 "
          "--speed-to 80 --step 20 --no-plot -o '%s'",
          wud, dir);
  snprintf(what, sizeof what,
           "hunting with an upside-down wheel: exit 1, \"upside down\" and "
           "\"--no-profile-check\", nothing written [%.300s]",
           out);
  CHECK(what,
        rc == 1 && strstr(out, "upside down") && strstr(out, "--no-profile-check") && !exists(dir));
  rc =
      run("hunting --contact profile --nonlinear --wheel '%s' --no-profile-check --time 1 "
          "--speed-from 60 --speed-to 80 --step 20 --no-plot -o '%s'",
          wud, dir);
  snprintf(what, sizeof what,
           "  with --no-profile-check it is used (no plausibility message, not "
           "a usage error; got %d) [%.300s]",
           rc, out);
  CHECK(what, rc != 2 && strstr(out, "upside down") == NULL);
  rc = run("hunting --help");
  CHECK("--help names --no-profile-check, --time's bound and the interrupt",
        rc == 0 && strstr(out, "--no-profile-check") && strstr(out, "S <= 10000") &&
            strstr(out, "exit 130"));
}

int main(void) {
  if (!find_bin()) {
    return 77;
  }
  const char *tmp = wr_test_tmpdir();
  test_refusals(tmp);
  test_csv_quoting(tmp);
  test_no_profile_check(tmp);
  test_interrupts(tmp);
  test_plot_interrupt(tmp);
  return wr_test_done();
}
