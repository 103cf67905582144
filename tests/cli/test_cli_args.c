/* test_cli_args.c -- the wheelrail command's argument parsing (cli/common.c),
 * run as a program ($WHEELRAIL_BIN, set by CTest), against the defects the
 * bad-input catalogue found (tests/catalogue, "pending new"):
 *
 *  - one strict decimal parser for every numeric option: hexadecimal, inf,
 *    nan, blanks and trailing text are usage errors (exit 2) naming the
 *    option, in every command (geometry, profile generate, hunting,
 *    manchester, conicity lists);
 *  - out-of-range values are usage errors naming the option and the accepted
 *    range: profile generate's --flange-height, --flange-thickness, --step
 *    and --inclination (was exit 1), and the wheelset/track options with
 *    wr_geom_alloc's ranges (was "wheelset, track or search parameter out of
 *    range" without the option), the bounds themselves checked;
 *  - profile check with two files is a usage error (the first was ignored);
 *  - lists with an empty element ("1,,2", "1::6", "hertz,") or no element
 *    are usage errors (conicity --amplitudes, manchester --normal/--tangential);
 *  - control bytes of an argument are escaped (\xNN) in the messages. */
#include <stdio.h>
#include <string.h>

#include "cli_run.h"
#include "testutil.h"

/* Run the arguments; exit 2, stderr naming every one of the NULL-terminated texts. */
static void check_usage(const char *args, const char *const *texts) {
  int rc = run("%s", args);
  int named = 1;
  for (int k = 0; texts[k]; ++k) {
    named = named && strstr(out, texts[k]) != NULL;
  }
  char what[600];
  snprintf(what, sizeof what, "%s: exit 2 (got %d), the message names %s", args, rc, texts[0]);
  CHECK(what, rc == 2 && named);
  if (!(rc == 2 && named)) {
    printf("    output: %s\n", out);
  }
}

#define USAGE(args, ...) check_usage((args), (const char *const[]){__VA_ARGS__, NULL})

int main(void) {
  if (!find_bin()) {
    return 77;
  }
  const char *tmp = wr_test_tmpdir();
  if (chdir(tmp) !=
      0) { /* the relative outputs below (refused, or by an old binary not) go there */
    CHECK("chdir to the test's directory", 0);
    return wr_test_done();
  }
  char geo[1400], args[4000], o[1300];
  snprintf(o, sizeof o, "%s/args-out", tmp);
  remove(o);
  snprintf(geo, sizeof geo, "geometry --y-from 0 --y-to 1 --step 1 --no-plot -o '%s'", o);

  /* ---- numbers: decimal only ---- */
  USAGE("geometry --y-from 0x1 --y-to 1 --step 1 --no-plot -o x.csv", "--y-from", "0x1");
  USAGE("geometry --y-from -0X1p0 --y-to 1 --step 1 --no-plot -o x.csv", "--y-from", "-0X1p0");
  USAGE("geometry --y-from 0 --y-to inf --step 1 --no-plot -o x.csv", "--y-to", "inf");
  USAGE("geometry --y-from 0 --y-to nan --step 1 --no-plot -o x.csv", "--y-to", "nan");
  USAGE("geometry --y-from 0 --y-to 1 --step ' 1' --no-plot -o x.csv", "--step");
  USAGE("geometry --y-from 0 --y-to 1 --step 1e --no-plot -o x.csv", "--step", "1e");
  USAGE("geometry --y-from 0 --y-to 1 --step . --no-plot -o x.csv", "--step");
  USAGE("geometry --y-from 0 --y-to 1 --step 1e999 --no-plot -o x.csv", "--step", "1e999");
  USAGE("profile generate S1002 --flange-height 0x1c -o x.txt", "--flange-height", "0x1c");
  USAGE("profile generate UIC60 --inclination 0x1:40 -o x.txt", "--inclination", "0x1");
  USAGE("hunting --speed-from 0x64 --speed-to 110 --linear --no-plot -o h", "--speed-from", "0x64");
  USAGE("manchester --speed 0x10 --no-plot -o m", "--speed", "0x10");
  USAGE("conicity --amplitudes 0x1,2 -o x.csv", "--amplitudes", "0x1");
  /* what stays accepted: signs, a leading or trailing point, exponents */
  snprintf(args, sizeof args,
           "geometry --y-from -.5 --y-to +1. --step 5e-1 --yaw 0E+0 --no-plot -o '%s'", o);
  CHECK("geometry --y-from -.5 --y-to +1. --step 5e-1 --yaw 0E+0: exit 0, the CSV written",
        run("%s", args) == 0 && exists(o));
  remove(o);

  /* ---- profile generate: the generator's ranges, exit 2 ---- */
  USAGE("profile generate S1002 --flange-height 40 -o x.txt", "--flange-height", "[28, 32] mm");
  USAGE("profile generate S1002 --flange-height 27.9 -o x.txt", "--flange-height", "[28, 32] mm");
  USAGE("profile generate S1002 --flange-thickness 20 -o x.txt", "--flange-thickness",
        "[28.5, 32.5] mm");
  USAGE("profile generate S1002 --step 5.1 -o x.txt", "--step", "[0.001, 5] mm");
  USAGE("profile generate S1002 --step 0 -o x.txt", "--step", "[0.001, 5] mm");
  USAGE("profile generate UIC60 --inclination 1:2 -o x.txt", "--inclination", "[0, 0.2]");
  USAGE("profile generate UIC60 --inclination -0.01 -o x.txt", "--inclination");
  USAGE("geometry --inclination 1:4 --y-from 0 --y-to 1 --step 1 --no-plot -o x.csv",
        "--inclination", "[0, 0.2]");
  snprintf(args, sizeof args,
           "profile generate S1002 --flange-height 32 --flange-thickness 28.5 --step 5 -o '%s'", o);
  CHECK("profile generate at the ends of the ranges (32, 28.5, 5): exit 0", run("%s", args) == 0);
  remove(o);
  snprintf(args, sizeof args, "profile generate UIC60 --inclination 1:5 -o '%s'", o);
  CHECK("profile generate UIC60 --inclination 1:5 (the upper end): exit 0", run("%s", args) == 0);
  remove(o);

  /* ---- wheelset and track options: wr_geom_alloc's ranges ---- */
  struct {
    const char *opt, *value, *range;
  } bad[] = {{"--gauge", "0", "(500, 2500) mm"},
             {"--gauge", "-1435", "(500, 2500) mm"},
             {"--gauge", "2500", "(500, 2500) mm"},
             {"--flange-back", "0", "(500, 2500) mm"},
             {"--tape-radius", "0", "(100, 2000) mm"},
             {"--tape-radius", "2000", "(100, 2000) mm"},
             {"--tape-offset", "-1", "[0, 300) mm"},
             {"--tape-offset", "300", "[0, 300) mm"},
             {"--gauge-depth", "50", "[0, 50) mm"},
             {"--rail-rotation", "-300", "(-300, 300) mrad"},
             {"--max-gap", "-1", ">= 0 mm"}};
  for (size_t k = 0; k < sizeof bad / sizeof bad[0]; ++k) {
    snprintf(args, sizeof args, "%s %s %s", geo, bad[k].opt, bad[k].value);
    USAGE(args, bad[k].opt, bad[k].range);
    snprintf(args, sizeof args, "conicity --amplitudes 1 -o x.csv %s=%s", bad[k].opt, bad[k].value);
    USAGE(args, bad[k].opt, bad[k].range);
  }
  CHECK("no output written by the refused geometry runs", !exists(o));
  snprintf(args, sizeof args, "%s --tape-offset 0 --gauge-depth 0 --max-gap 0", geo);
  CHECK("geometry at the closed ends (--tape-offset 0, --gauge-depth 0, --max-gap 0): exit 0",
        run("%s", args) == 0 && exists(o));
  remove(o);

  /* ---- profile check: one file ---- */
  char w1[1300], w2[1300];
  snprintf(w1, sizeof w1, "%s/args-w.txt", tmp);
  snprintf(w2, sizeof w2, "%s/args-bad.txt", tmp);
  write_file(w2, "not a profile\n");
  snprintf(args, sizeof args, "profile generate S1002 -o '%s'", w1);
  CHECK("profile generate S1002 (for profile check)", run("%s", args) == 0);
  snprintf(args, sizeof args, "profile check '%s' '%s'", w2, w1);
  USAGE(args, "unexpected argument");
  snprintf(args, sizeof args, "profile check '%s'", w1);
  CHECK("profile check with one file: exit 0", run("%s", args) == 0);
  remove(w1);
  remove(w2);

  /* ---- lists: no empty element, no empty list ---- */
  USAGE("conicity --amplitudes 1,,2 -o x.csv", "--amplitudes", "1,,2", "empty element");
  USAGE("conicity --amplitudes 1,2, -o x.csv", "--amplitudes", "empty element");
  USAGE("conicity --amplitudes ,1 -o x.csv", "--amplitudes", "empty element");
  USAGE("conicity --amplitudes '' -o x.csv", "--amplitudes", "empty list");
  USAGE("conicity --amplitudes 1::6 -o x.csv", "--amplitudes", "1::6");
  USAGE("conicity --amplitudes 1:6: -o x.csv", "--amplitudes", "1:6:");
  USAGE("manchester --case A1.1 --normal '' --runs 0 --no-plot -o m", "--normal", "empty element");
  USAGE("manchester --case A1.1 --normal , --runs 0 --no-plot -o m", "--normal", "empty element");
  USAGE("manchester --case A1.1 --normal hertz,,hertz --runs 0 --no-plot -o m", "--normal");
  USAGE("manchester --case A1.1 --tangential fastsim, --runs 0 --no-plot -o m", "--tangential");
  CHECK("no manchester output directory left", !exists("m"));
  snprintf(args, sizeof args, "conicity --amplitudes 1,2 -o '%s'", o);
  CHECK("conicity --amplitudes 1,2: exit 0", run("%s", args) == 0 && exists(o));
  remove(o);

  /* ---- control bytes of an argument are escaped ---- */
  run("geometry --y-from '1\033[2J' --y-to 1 --step 1 --no-plot -o x.csv");
  CHECK("--y-from 1<ESC>[2J: the message shows \\x1b, not the byte",
        strstr(out, "\\x1b[2J") != NULL && strchr(out, '\033') == NULL);
  run("geometry --bogus-\033[31m");
  CHECK("an unknown option with ESC: shown as \\x1b",
        strstr(out, "\\x1b[31m") != NULL && strchr(out, '\033') == NULL);
  run("'frob\033]0;x\007'");
  CHECK("an unknown command with OSC and BEL: shown as \\x1b and \\x07",
        strstr(out, "\\x1b]0;x\\x07") != NULL && strchr(out, '\033') == NULL &&
            strchr(out, '\007') == NULL);
  run("geometry --wheel '/nonexistent/w\033[2J.txt' --y-from 0 --y-to 1 --step 1 --no-plot -o "
      "x.csv");
  CHECK("a missing --wheel file with ESC in its name: named with \\x1b",
        strstr(out, "\\x1b[2J") != NULL && strchr(out, '\033') == NULL);
  run("manchester --case 'A\tB\001' --no-plot -o m");
  CHECK("--case with TAB and \\x01: the TAB kept, \\x01 escaped",
        strstr(out, "A\tB\\x01") != NULL && strchr(out, '\001') == NULL);
  return wr_test_done();
}
