/* test_plausible.c -- wr_profile_check_plausible (src/profile/plausible.c):
 * does a profile look like a wheel or a rail in the local convention?
 *
 *  - every real profile passes: the generated S1002, UIC60-MB, 60E1, 54E1
 *    and the files of ../shared/data/profiles (S1002, EN 15302 wheels A, B,
 *    H, I and rail A, UIC60, 60E1 heads, a worn wheel and rail), each as its
 *    own kind;
 *  - every implausible input (wrong unit, kind or side) fails with WR_EPROFILE and a
 *    message that names the problem: S1002 in metres ("metres"), S1002 read
 *    from a SIMPACK file with units.len.f = 1 ("units.len.f"), S1002 upside
 *    down (z negated) and mirrored (y negated: "upside down or mirrored"),
 *    S1002 as a rail and UIC60-MB as a wheel (the other kind), UIC60-MB
 *    upside down;
 *  - a profile of unknown kind is checked for its extent only. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "testutil.h"
#include "wheelrail/profile.h"

/* A copy of p with y, z scaled (sy, sz) [-], as kind. */
static wr_profile *scaled(const wr_profile *p, double sy, double sz, wr_profile_kind kind) {
  size_t n = wr_profile_npoints(p);
  double *y = malloc(n * sizeof *y), *z = malloc(n * sizeof *z);
  for (size_t i = 0; i < n; ++i) {
    y[i] = sy * wr_profile_ydata(p)[i];
    z[i] = sz * wr_profile_zdata(p)[i];
  }
  wr_profile_options o;
  wr_profile_options_default(&o);
  o.duplicate_tol = 0.0; /* the metre copy has points 2e-10 m apart */
  wr_profile *q = NULL;
  wr_error err;
  wr_profile_from_points(kind, y, z, n, &o, NULL, NULL, &q, &err);
  free(y);
  free(z);
  return q;
}

static void fails(const char *what, const wr_profile *p, wr_profile_kind kind, const char *word) {
  wr_error err;
  wr_error_clear(&err);
  wr_status st = wr_profile_check_plausible(p, kind, "x.txt", &err);
  char label[1200];
  snprintf(label, sizeof label, "%s: WR_EPROFILE, message with \"%s\" [%s]", what, word, err.msg);
  CHECK(label, p != NULL && st == WR_EPROFILE && strstr(err.msg, word) != NULL &&
                   strcmp(err.file, "x.txt") == 0);
}

static void passes(const char *what, const wr_profile *p, wr_profile_kind kind) {
  wr_error err;
  wr_error_clear(&err);
  wr_status st = wr_profile_check_plausible(p, kind, NULL, &err);
  char label[1200];
  snprintf(label, sizeof label, "%s: plausible [%s]", what, err.msg);
  CHECK(label, p != NULL && st == WR_OK);
}

int main(void) {
  wr_error err;
  const char *gen[] = {"S1002", "UIC60-MB", "60E1", "54E1"};
  wr_profile *s1002 = NULL, *mb = NULL;
  for (int k = 0; k < 4; ++k) {
    wr_profile *p = NULL;
    wr_profile_generate(gen[k], NULL, &p, &err);
    char what[64];
    snprintf(what, sizeof what, "generated %s", gen[k]);
    passes(what, p, wr_profile_standard_kind(gen[k]));
    if (k == 0) {
      s1002 = p;
    } else if (k == 1) {
      mb = p;
    } else {
      wr_profile_free(p);
    }
  }
  const char *files[] = {"S1002.txt",
                         "S1002_analytic.txt",
                         "EN15302_WheelA.txt",
                         "EN15302_WheelB.txt",
                         "EN15302_WheelH.txt",
                         "EN15302_WheelI.txt",
                         "worn_wheel_NA_heavyhaul.txt",
                         "EN15302_RailA.txt",
                         "UIC60.txt",
                         "60E1_head_analytic.txt",
                         "60E1_head_analytic_cant1in40.txt",
                         "worn_rail_NA_heavyhaul_high.txt"};
  for (int k = 0; k < 12; ++k) {
    const char *f = wr_test_shared_profile(files[k]);
    if (f == NULL) {
      continue;
    }
    wr_profile_kind kind = k < 7 ? WR_PROFILE_WHEEL : WR_PROFILE_RAIL;
    wr_profile *p = NULL;
    wr_profile_read(f, kind, NULL, &p, &err);
    passes(files[k], p, kind);
    wr_profile_free(p);
  }
  if (s1002 && mb) {
    wr_profile *m = scaled(s1002, 1e-3, 1e-3, WR_PROFILE_WHEEL);
    fails("S1002 in metres", m, WR_PROFILE_WHEEL, "metres");
    wr_profile_free(m);
    m = scaled(s1002, -1.0, 1.0, WR_PROFILE_WHEEL);
    fails("S1002 mirrored (y negated)", m, WR_PROFILE_WHEEL, "mirrored");
    wr_profile_free(m);
    m = scaled(s1002, 1.0, -1.0, WR_PROFILE_WHEEL);
    fails("S1002 upside down (z negated)", m, WR_PROFILE_WHEEL, "upside down");
    wr_profile_free(m);
    fails("S1002 as a rail", s1002, WR_PROFILE_RAIL, "wheel profile");
    fails("UIC60-MB as a wheel", mb, WR_PROFILE_WHEEL, "a rail profile");
    m = scaled(mb, 1.0, -1.0, WR_PROFILE_RAIL);
    fails("UIC60-MB upside down", m, WR_PROFILE_RAIL, "upside down");
    wr_profile_free(m);
    m = scaled(s1002, 1e-3, 1e-3, WR_PROFILE_UNKNOWN);
    fails("S1002 in metres, kind unknown: the extent is still checked", m, WR_PROFILE_UNKNOWN,
          "metres");
    wr_profile_free(m);
    m = scaled(s1002, 1.0, -1.0, WR_PROFILE_UNKNOWN);
    passes("S1002 upside down, kind unknown: only the extent is checked", m, WR_PROFILE_UNKNOWN);
    wr_profile_free(m);
    /* a SIMPACK wheel with mm data and units.len.f = 1 (metres): 1000 x too large */
    char path[1100];
    snprintf(path, sizeof path, "%s/lenf1.prw", wr_test_tmpdir());
    FILE *fp = fopen(path, "w");
    if (fp) {
      fprintf(
          fp,
          "header.begin\n type = 1\nheader.end\nspline.begin\n units.len.f = 1\n point.begin\n");
      for (size_t i = 0; i < wr_profile_npoints(s1002); ++i) {
        fprintf(fp, "%.10g %.10g\n", wr_profile_ydata(s1002)[i] * 1e3,
                wr_profile_zdata(s1002)[i] * 1e3);
      }
      fprintf(fp, " point.end\nspline.end\n");
      fclose(fp);
    }
    wr_profile *q = NULL;
    CHECK_STATUS("read the units.len.f = 1 file",
                 wr_profile_read(path, WR_PROFILE_WHEEL, NULL, &q, &err), WR_OK);
    fails("SIMPACK units.len.f = 1 with mm data", q, WR_PROFILE_WHEEL, "units.len.f = 1");
    wr_profile_free(q);
  }
  CHECK_STATUS("NULL profile: WR_EINVAL",
               wr_profile_check_plausible(NULL, WR_PROFILE_WHEEL, NULL, &err), WR_EINVAL);
  wr_profile_free(s1002);
  wr_profile_free(mb);
  return wr_test_done();
}
