/* test_validate.c -- validation of profile points (wr_profile_validate_points
 * through wr_profile_from_points and wr_profile_read).
 *  - Every profile file in ../shared/data/profiles (standard, analytic,
 *    EN 15302, measured worn) and the raw SIMPACK files pass with the default
 *    options, and come out oriented with y increasing: a file in descending
 *    order (worn_wheel_NA_heavyhaul.txt) is reversed, and S1002 written in
 *    reverse order reads back equal to the original.
 *  - Each geometric error is provoked, in a file so that the message names
 *    the file and the line: too few points, duplicate consecutive points, a
 *    reversed segment (two points swapped), a figure-eight, a closed loop, a
 *    vertex touching another segment, an exact fold-back with
 *    reversal_angle = pi; non-finite input through the API; bad options.
 *  - No false positive on a vertical or near-vertical flange back (many
 *    points at the same y), nor on a hairpin (two close, parallel,
 *    non-touching runs).
 *  - The sweep for self-intersections against a brute-force O(n^2)
 *    reference on 3000 random polylines: random walks with real coordinates
 *    and walks on an integer grid (exact arithmetic: many collinear overlaps
 *    and touching vertices), in wide and in tall shapes.  The verdict and the
 *    reported segment pair must be identical. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "profile/profile_internal.h"
#include "testutil.h"
#include "wheelrail/profile.h"

static const char *tmp_path(const char *name) {
  static char buf[4][1024];
  static int k = 0;
  k = (k + 1) % 4;
  snprintf(buf[k], sizeof buf[k], "%s/%s", wr_test_tmpdir(), name);
  return buf[k];
}

/* Write n points (mm) as a plain table with a one-line comment header, so
 * point i is on line i + 2. */
static const char *write_points(const char *name, const double *y, const double *z, size_t n) {
  const char *path = tmp_path(name);
  FILE *fp = fopen(path, "w");
  fprintf(fp, "# test profile %s\n", name);
  for (size_t i = 0; i < n; ++i) {
    fprintf(fp, "%.10g %.10g\n", y[i], z[i]);
  }
  fclose(fp);
  return path;
}

static void expect_error(const char *what, const char *path, wr_status want, long line,
                         const wr_profile_options *opt) {
  wr_profile *p = NULL;
  wr_error err;
  wr_error_clear(&err);
  wr_status st = wr_profile_read(path, WR_PROFILE_UNKNOWN, opt, &p, &err);
  char buf[1200], head[1100], label[300];
  wr_error_format(&err, buf, sizeof buf);
  snprintf(label, sizeof label, "%s: status", what);
  CHECK_STATUS(label, st, want);
  snprintf(label, sizeof label, "%s: file and line %ld in err and in the message", what, line);
  snprintf(head, sizeof head, "%s:%ld: ", path, line);
  CHECK(label,
        strcmp(err.file, path) == 0 && err.line == line && strncmp(buf, head, strlen(head)) == 0);
  printf("     message: %s\n", buf);
  wr_profile_free(p);
}

static void test_real_profiles(void) {
  static const char *files[] = {"S1002.txt",
                                "S1002_analytic.txt",
                                "UIC60.txt",
                                "60E1_head_analytic.txt",
                                "60E1_head_analytic_cant1in40.txt",
                                "EN15302_WheelA.txt",
                                "EN15302_WheelB.txt",
                                "EN15302_WheelH.txt",
                                "EN15302_WheelI.txt",
                                "EN15302_RailA.txt",
                                "worn_wheel_NA_heavyhaul.txt",
                                "worn_rail_NA_heavyhaul_high.txt",
                                "raw/eve70a_CONTACT/worn_high_mileage.prw",
                                "raw/eve70a_CONTACT/site_b_hr.prr",
                                "raw/eve70a_CONTACT/MBench_S1002_v3.prw",
                                "raw/eve70a_CONTACT/MBench_UIC60_v3.prr",
                                "raw/eve70a_CONTACT/MBench_UIC60_v3.ban"};
  for (size_t k = 0; k < sizeof files / sizeof files[0]; ++k) {
    const char *f = wr_test_shared_profile(files[k]);
    if (f == NULL) {
      continue;
    }
    wr_profile *p = NULL;
    wr_error err;
    char what[300];
    snprintf(what, sizeof what, "%s passes validation (default options)", files[k]);
    if (!CHECK_STATUS(what, wr_profile_read(f, WR_PROFILE_UNKNOWN, NULL, &p, &err), WR_OK)) {
      char buf[1200];
      wr_error_format(&err, buf, sizeof buf);
      printf("     %s\n", buf);
      continue;
    }
    size_t n = wr_profile_npoints(p);
    snprintf(what, sizeof what, "%s stored with y increasing (first y < last y)", files[k]);
    CHECK(what, wr_profile_ydata(p)[0] < wr_profile_ydata(p)[n - 1]);
    wr_profile_free(p);
  }
  /* worn_wheel_NA_heavyhaul.txt is in descending y: the first stored point is the file's last */
  const char *f = wr_test_shared_profile("worn_wheel_NA_heavyhaul.txt");
  if (f) {
    wr_profile *p = NULL;
    wr_error err;
    if (wr_profile_read(f, WR_PROFILE_WHEEL, NULL, &p, &err) == WR_OK) {
      size_t n = wr_profile_npoints(p);
      CHECK_NEAR("worn wheel: first stored point = last line of the file (y = -66.065864 mm)",
                 wr_profile_ydata(p)[0] * 1e3, -66.065864, 1e-9);
      CHECK_NEAR("worn wheel: last stored point = first line (y = 73.44084 mm)",
                 wr_profile_ydata(p)[n - 1] * 1e3, 73.44084, 1e-9);
      wr_profile_free(p);
    }
  }
  /* S1002 in reverse order reads back as the original */
  wr_profile_gen g;
  wr_profile_gen_default(&g);
  wr_profile *s = NULL;
  wr_error err;
  if (wr_profile_generate("S1002", &g, &s, &err) == WR_OK) {
    size_t n = wr_profile_npoints(s);
    double *y = calloc(n, sizeof *y), *z = calloc(n, sizeof *z);
    for (size_t i = 0; i < n; ++i) {
      y[i] = wr_profile_ydata(s)[n - 1 - i] * 1e3;
      z[i] = wr_profile_zdata(s)[n - 1 - i] * 1e3;
    }
    wr_profile *r = NULL;
    if (CHECK_STATUS(
            "S1002 in reverse order: read",
            wr_profile_read(write_points("rev.txt", y, z, n), WR_PROFILE_WHEEL, NULL, &r, &err),
            WR_OK)) {
      double d = 0.0;
      for (size_t i = 0; i < n; ++i) {
        d = fmax(d, fabs(wr_profile_ydata(r)[i] - wr_profile_ydata(s)[i]));
        d = fmax(d, fabs(wr_profile_zdata(r)[i] - wr_profile_zdata(s)[i]));
      }
      /* 10 significant digits of <= 70 mm: rounding <= 5e-10 * 0.07 m = 3.5e-11 m */
      CHECK_NEAR("  equals the original point for point (10-digit file) [m]", d, 0.0, 3.5e-11);
      CHECK_NEAR("  same spline length [m]", wr_profile_length(r), wr_profile_length(s), 1e-11);
      wr_profile_free(r);
    }
    free(y);
    free(z);
    wr_profile_free(s);
  }
}

/* An arc z = y^2/100 mm for y = -10 ... 10 (n points). */
static void arc(double *y, double *z, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    y[i] = -10.0 + 20.0 * (double)i / (double)(n - 1);
    z[i] = y[i] * y[i] / 100.0;
  }
}

static void test_errors(void) {
  double y[400], z[400];
  wr_profile_options opt;
  /* too few points: default 10 */
  arc(y, z, 5);
  expect_error("5 points (min_points 10)", write_points("five.txt", y, z, 5), WR_EPROFILE, 6, NULL);
  wr_profile_options_default(&opt);
  opt.min_points = 30;
  arc(y, z, 20);
  expect_error("20 points with min_points = 30", write_points("twenty.txt", y, z, 20), WR_EPROFILE,
               21, &opt);
  /* duplicate consecutive points: point 7 (line 8) repeats point 6 */
  arc(y, z, 21);
  y[6] = y[5];
  z[6] = z[5];
  expect_error("duplicate consecutive point", write_points("dup.txt", y, z, 21), WR_EPROFILE, 8,
               NULL);
  /* a duplicate below duplicate_tol = 1 nm: 0.5 nm apart */
  arc(y, z, 21);
  y[6] = y[5] + 0.5e-6;
  z[6] = z[5];
  expect_error("points 0.5 nm apart (duplicate_tol 1 nm)", write_points("dup2.txt", y, z, 21),
               WR_EPROFILE, 8, NULL);
  /* reversed segment: points 10 and 11 swapped; the turn at the new point 10 (line 11) is ~180 deg
   */
  arc(y, z, 21);
  double ty = y[9], tz = z[9];
  y[9] = y[10];
  z[9] = z[10];
  y[10] = ty;
  z[10] = tz;
  expect_error("reversed segment (two points swapped)", write_points("swap.txt", y, z, 21),
               WR_EPROFILE, 11, NULL);
  /* figure-eight (lemniscate of Gerono, y = sin 2t, z = sin t), no sharp turn:
   * the two passes through the origin (t = pi, 2 pi) cross; the message names
   * the line of the later segment's first point (brute force below) */
  {
    size_t n = 200;
    for (size_t i = 0; i < n; ++i) {
      double t = 0.3 + 2.0 * WR_PI * 0.97 * (double)i / (double)(n - 1);
      y[i] = 10.0 * sin(2 * t);
      z[i] = 10.0 * sin(t);
    }
    /* brute force: the first (by later segment) crossing pair */
    long want = 0;
    for (size_t j = 2; j + 1 < n && want == 0; ++j) {
      for (size_t i = 0; i + 1 < j; ++i) {
        double o1 = (y[i + 1] - y[i]) * (z[j] - z[i]) - (z[i + 1] - z[i]) * (y[j] - y[i]);
        double o2 = (y[i + 1] - y[i]) * (z[j + 1] - z[i]) - (z[i + 1] - z[i]) * (y[j + 1] - y[i]);
        double o3 = (y[j + 1] - y[j]) * (z[i] - z[j]) - (z[j + 1] - z[j]) * (y[i] - y[j]);
        double o4 = (y[j + 1] - y[j]) * (z[i + 1] - z[j]) - (z[j + 1] - z[j]) * (y[i + 1] - y[j]);
        if (o1 * o2 < 0 && o3 * o4 < 0) {
          want = (long)j + 2;
          break;
        }
      }
    }
    CHECK("figure-eight: the brute force finds a crossing", want > 0);
    const char *path = write_points("eight.txt", y, z, n);
    expect_error("figure-eight", path, WR_EPROFILE, want, NULL);
  }
  /* closed loop: a circle whose last point is the first */
  {
    size_t n = 40;
    for (size_t i = 0; i < n; ++i) {
      double t = 2.0 * WR_PI * (double)i / (double)(n - 1);
      y[i] = 10.0 * cos(t);
      z[i] = 10.0 * sin(t);
    }
    y[n - 1] = y[0];
    z[n - 1] = z[0];
    expect_error("closed loop (last point = first)", write_points("loop.txt", y, z, n), WR_EPROFILE,
                 40, NULL);
  }
  /* a vertex exactly on another segment (touching, not crossing): a "U" whose
   * right arm comes back to touch the bottom.  Points (mm): */
  {
    double uy[] = {0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 3, 2, 2};
    double uz[] = {3, 2, 1, 0, 0, 0, 0, 0, 1, 2, 2, 2, 0};
    size_t n = sizeof uy / sizeof uy[0];
    /* point 13 (line 14) ends on the bottom segment (2,0): the segment from line 13 to 14 touches
     * it */
    expect_error("vertex touching another segment", write_points("touch.txt", uy, uz, n),
                 WR_EPROFILE, 13, NULL);
  }
  /* exact fold-back with reversal_angle = pi (the turn test is off): the
   * straight run y = 0 ... 10 mm, z = 0, and then back to y = 9.5: the
   * adjacent-overlap test catches it at point 11 (line 12) */
  {
    for (int i = 0; i <= 10; ++i) {
      y[i] = i;
      z[i] = 0.0;
    }
    y[11] = 9.5;
    z[11] = 0.0;
    wr_profile_options_default(&opt);
    opt.reversal_angle = WR_PI;
    expect_error("exact fold-back with reversal_angle = pi", write_points("fold.txt", y, z, 12),
                 WR_EPROFILE, 12, &opt);
    expect_error("the same fold-back with the default reversal_angle", tmp_path("fold.txt"),
                 WR_EPROFILE, 12, NULL);
  }
  /* non-finite values through the API (the readers refuse them earlier) */
  {
    arc(y, z, 21);
    y[4] = NAN;
    long lines[21];
    for (int i = 0; i < 21; ++i) {
      lines[i] = 100 + i;
    }
    wr_profile *p = NULL;
    wr_error err;
    CHECK_STATUS("NaN coordinate -> WR_EDOM",
                 wr_profile_from_points(WR_PROFILE_RAIL, y, z, 21, NULL, "api", lines, &p, &err),
                 WR_EDOM);
    CHECK("  names the point's line (104)",
          err.line == 104 && strcmp(err.file, "api") == 0 && p == NULL);
    z[4] = INFINITY;
    y[4] = 0;
    CHECK_STATUS("inf coordinate, no lines -> WR_EDOM",
                 wr_profile_from_points(WR_PROFILE_RAIL, y, z, 21, NULL, NULL, NULL, &p, &err),
                 WR_EDOM);
    char buf[600];
    wr_error_format(&err, buf, sizeof buf);
    CHECK("  names the point number (5)", strstr(buf, "point 5") != NULL);
    printf("     message: %s\n", buf);
  }
  /* bad options */
  {
    arc(y, z, 21);
    for (int i = 0; i < 21; ++i) {
      y[i] *= 1e-3;
      z[i] *= 1e-3;
    }
    wr_profile *p = NULL;
    wr_error err;
    wr_profile_options_default(&opt);
    opt.duplicate_tol = -1;
    CHECK_STATUS("duplicate_tol < 0 -> WR_EDOM",
                 wr_profile_from_points(WR_PROFILE_RAIL, y, z, 21, &opt, NULL, NULL, &p, &err),
                 WR_EDOM);
    wr_profile_options_default(&opt);
    opt.reversal_angle = 0;
    CHECK_STATUS("reversal_angle = 0 -> WR_EDOM",
                 wr_profile_from_points(WR_PROFILE_RAIL, y, z, 21, &opt, NULL, NULL, &p, &err),
                 WR_EDOM);
    opt.reversal_angle = 4;
    CHECK_STATUS("reversal_angle > pi -> WR_EDOM",
                 wr_profile_from_points(WR_PROFILE_RAIL, y, z, 21, &opt, NULL, NULL, &p, &err),
                 WR_EDOM);
    wr_profile_options_default(&opt);
    opt.smooth = NAN;
    CHECK_STATUS("smooth = NaN -> WR_EDOM",
                 wr_profile_from_points(WR_PROFILE_RAIL, y, z, 21, &opt, NULL, NULL, &p, &err),
                 WR_EDOM);
    wr_profile_options_default(&opt);
    opt.smooth = 1.0;
    opt.smooth_knot_spacing = 0.0;
    CHECK_STATUS("smooth_knot_spacing = 0 -> WR_EDOM",
                 wr_profile_from_points(WR_PROFILE_RAIL, y, z, 21, &opt, NULL, NULL, &p, &err),
                 WR_EDOM);
    CHECK("  nothing returned", p == NULL);
  }
}

static void expect_ok(const char *what, const double *y, const double *z, size_t n,
                      const wr_profile_options *opt) {
  wr_profile *p = NULL;
  wr_error err;
  double *ym = malloc(n * sizeof *ym), *zm = malloc(n * sizeof *zm);
  for (size_t i = 0; i < n; ++i) {
    ym[i] = y[i] * 1e-3;
    zm[i] = z[i] * 1e-3;
  }
  if (!CHECK_STATUS(what,
                    wr_profile_from_points(WR_PROFILE_WHEEL, ym, zm, n, opt, NULL, NULL, &p, &err),
                    WR_OK)) {
    char buf[600];
    wr_error_format(&err, buf, sizeof buf);
    printf("     %s\n", buf);
  }
  wr_profile_free(p);
  free(ym);
  free(zm);
}

static void test_no_false_positives(void) {
  double y[600], z[600];
  /* vertical flange back: 50 points at exactly y = -70, then a quarter circle and a tread */
  size_t n = 0;
  for (int i = 0; i < 50; ++i, ++n) {
    y[n] = -70.0;
    z[n] = 30.0 - 0.4 * i;
  }
  for (int i = 1; i <= 40; ++i, ++n) { /* quarter circle R10 from (-70, 10.4) to (-60, 0.4) */
    double t = WR_PI * (1.0 + 0.5 * i / 40.0);
    y[n] = -60.0 + 10.0 * cos(t);
    z[n] = 10.4 + 10.0 * sin(t);
  }
  for (int i = 1; i <= 50; ++i, ++n) {
    y[n] = -60.0 + 2.0 * i;
    z[n] = z[89] - 0.01 * i;
  }
  expect_ok("vertical flange back (50 points at the same y)", y, z, n, NULL);
  /* near-vertical: y wobbles by 1e-9 mm */
  for (int i = 0; i < 50; ++i) {
    y[i] = -70.0 + ((i % 2) ? 1e-9 : -1e-9);
  }
  expect_ok("near-vertical flange back (y wobbling by 1e-9 mm)", y, z, n, NULL);
  /* the same profile with the flange back overhanging slightly (y decreasing upward) */
  for (int i = 0; i < 50; ++i) {
    y[i] = -70.0 - 0.001 * (49 - i);
  }
  expect_ok("slightly overhanging flange back", y, z, n, NULL);
  /* hairpin: up one side of a thin flange and down the other, 1 um apart */
  n = 0;
  for (int i = 0; i < 100; ++i, ++n) {
    y[n] = -0.0005;
    z[n] = (double)i * 0.3;
  }
  for (int i = 99; i >= 0; --i, ++n) {
    y[n] = 0.0005;
    z[n] = (double)i * 0.3;
  }
  expect_ok("hairpin: two parallel runs 1 um apart", y, z, n, NULL);
  /* generated profiles at fine steps */
  wr_profile_gen g;
  wr_profile_gen_default(&g);
  g.ds = 0.01e-3;
  static const char *names[] = {"S1002", "UIC60", "UIC60-MB", "54E1"};
  for (int k = 0; k < 4; ++k) {
    wr_profile *p = NULL;
    wr_error err;
    char what[200];
    snprintf(what, sizeof what, "generated %s at ds = 0.01 mm validates", names[k]);
    CHECK_STATUS(what, wr_profile_generate(names[k], &g, &p, &err), WR_OK);
    wr_profile_free(p);
  }
}

/* ---- brute-force reference for self-intersection ------------------------- */

static double orient(double ay, double az, double by, double bz, double cy, double cz) {
  return (by - ay) * (cz - az) - (bz - az) * (cy - ay);
}

static int within(double a, double b, double p) {
  return fmin(a, b) <= p && p <= fmax(a, b);
}

/* Closed segments [a,b] and [c,d] share a point? */
static int closed_intersect(const double *y, const double *z, size_t a, size_t c) {
  size_t b = a + 1, d = c + 1;
  double o1 = orient(y[a], z[a], y[b], z[b], y[c], z[c]);
  double o2 = orient(y[a], z[a], y[b], z[b], y[d], z[d]);
  double o3 = orient(y[c], z[c], y[d], z[d], y[a], z[a]);
  double o4 = orient(y[c], z[c], y[d], z[d], y[b], z[b]);
  if (((o1 > 0) != (o2 > 0)) && o1 != 0 && o2 != 0 && ((o3 > 0) != (o4 > 0)) && o3 != 0 &&
      o4 != 0) {
    return 1;
  }
  if (o1 == 0 && within(y[a], y[b], y[c]) && within(z[a], z[b], z[c])) {
    return 1;
  }
  if (o2 == 0 && within(y[a], y[b], y[d]) && within(z[a], z[b], z[d])) {
    return 1;
  }
  if (o3 == 0 && within(y[c], y[d], y[a]) && within(z[c], z[d], z[a])) {
    return 1;
  }
  if (o4 == 0 && within(y[c], y[d], y[b]) && within(z[c], z[d], z[b])) {
    return 1;
  }
  return 0;
}

/* The first offending pair (smallest later segment j, then i), 0 if none. */
static int brute_force(const double *y, const double *z, size_t n, size_t *bi, size_t *bj) {
  for (size_t j = 1; j + 1 < n; ++j) {
    /* adjacent pair (j-1, j): overlap beyond the shared point = collinear fold-back */
    size_t i = j - 1;
    double o = orient(y[i], z[i], y[j], z[j], y[j + 1], z[j + 1]);
    double dot = (y[j] - y[i]) * (y[j + 1] - y[j]) + (z[j] - z[i]) * (z[j + 1] - z[j]);
    int adj = o == 0 && dot < 0;
    for (size_t k = 0; k + 1 < j; ++k) {
      if (closed_intersect(y, z, k, j)) {
        *bi = k;
        *bj = j;
        return 1;
      }
    }
    if (adj) {
      *bi = i;
      *bj = j;
      return 1;
    }
  }
  return 0;
}

static unsigned long long rng = 88172645463325252ULL;
static double urand(void) { /* xorshift64 */
  rng ^= rng << 13;
  rng ^= rng >> 7;
  rng ^= rng << 17;
  return (double)(rng >> 11) * (1.0 / 9007199254740992.0);
}

static void test_sweep_vs_brute_force(void) {
  wr_profile_options opt;
  wr_profile_options_default(&opt);
  opt.min_points = 4;
  opt.duplicate_tol = 0.0;    /* exact duplicates only */
  opt.reversal_angle = WR_PI; /* turn test off: only intersections remain */
  int agree = 0, trials = 0, with_x = 0, pair_ok = 0;
  double y[300], z[300];
  long lines[300];
  for (int t = 0; t < 3000; ++t) {
    size_t n = 4 + (size_t)(urand() * 120);
    int grid = t % 2;
    double sy = (t % 4) < 2 ? 1.0 : 0.2, sz = (t % 4) < 2 ? 0.2 : 1.0; /* wide or tall */
    double cy = 0, cz = 0, dir = urand() * 2 * WR_PI;
    size_t m = 0;
    for (size_t i = 0; i < n; ++i) {
      if (grid) {
        /* unit steps on a small grid, no zero step */
        int dy, dz;
        do {
          dy = (int)(urand() * 3) - 1;
          dz = (int)(urand() * 3) - 1;
        } while (dy == 0 && dz == 0);
        cy += dy;
        cz += dz;
        y[m] = cy;
        z[m] = cz;
      } else {
        dir += (urand() - 0.5) * 2.0;
        cy += sy * cos(dir);
        cz += sz * sin(dir);
        y[m] = cy * 1e-3;
        z[m] = cz * 1e-3;
      }
      lines[m] = (long)m + 1;
      ++m;
    }
    size_t bi = 0, bj = 0;
    int want = brute_force(y, z, m, &bi, &bj);
    wr_error err;
    wr_error_clear(&err);
    wr_status st = wr_profile_validate_points(y, z, m, &opt, "rand", lines, &err);
    int got = st == WR_EPROFILE;
    trials++;
    if (got == want && (st == WR_OK || st == WR_EPROFILE)) {
      agree++;
    } else if (agree + 5 > trials) {
      printf("     trial %d (%s, n=%zu): sweep %d, brute force %d (%s)\n", t,
             grid ? "grid" : "real", m, got, want, err.msg);
    }
    if (want) {
      with_x++;
      if (got && err.line == lines[bj]) {
        pair_ok++;
      }
    }
  }
  printf("     %d random polylines, %d self-intersecting\n", trials, with_x);
  CHECK("sweep = brute force on every random polyline", agree == trials);
  CHECK("  reported line = start of the first offending segment (brute force)", pair_ok == with_x);
  CHECK("  the sample has both kinds (> 20 % and < 80 % intersecting)",
        with_x > trials / 5 && with_x < 4 * trials / 5);
}

int main(void) {
  test_real_profiles();
  test_errors();
  test_no_false_positives();
  test_sweep_vs_brute_force();
  return wr_test_done();
}
