/* test_readers.c -- profile readers and writers.
 *
 *  - Raw SIMPACK/MiniProf files of ../shared/data/profiles/raw against the
 *    plain tables made from them (SOURCES.md gives each conversion), point for
 *    point (same decimal strings, so to 1e-15 m = rounding of the unit
 *    conversion):
 *      MBench_S1002_v3.prw (mirror.y = 1, inversion = 1)  = S1002.txt
 *      MBench_UIC60_v3.prr                               = UIC60.txt
 *      MBench_UIC60_v3.ban (X = -y, '"' markers)          = UIC60.txt
 *      worn_high_mileage.prw (short header), y - 70 mm    = worn_wheel_NA_heavyhaul.txt
 *      site_b_hr.prr                                     = worn_rail_NA_heavyhaul_high.txt
 *    and the kind each file declares (header type, extension).
 *  - Each SIMPACK processing flag on a small synthetic file whose result is
 *    known by hand: shift, rotate (pi/2: +y -> +z), bounds, mirror, inversion,
 *    units.len.f / units.ang.f, point.dist.min, the weight column; header
 *    "type" against the spline block's "type".
 *  - Text robustness: CRLF, UTF-8 BOM, a 200 000-character line, tabs, commas,
 *    '#' comments after the numbers.
 *  - Every parse error: status, wr_error.file and .line, and the
 *    "file:line: message" of wr_error_format.
 *  - Writers: plain, .prw, .prr, .ban, .whl round trips (write -> read gives
 *    the same points to the printed precision, 10 significant digits, and a
 *    second write is byte-identical), kind/extension mismatch, and atomic
 *    output: a failed write (missing directory, parent not a directory, file
 *    size limit mid-write) leaves no temporary and the previous file intact. */
#include <dirent.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include "testutil.h"
#include "wheelrail/profile.h"

static const char *tmp_path(const char *name) {
  static char buf[8][1024];
  static int k = 0;
  k = (k + 1) % 8;
  snprintf(buf[k], sizeof buf[k], "%s/%s", wr_test_tmpdir(), name);
  return buf[k];
}

static const char *write_text(const char *name, const char *text) {
  const char *path = tmp_path(name);
  FILE *fp = fopen(path, "wb");
  if (fp == NULL) {
    printf("cannot write %s\n", path);
    return path;
  }
  fputs(text, fp);
  fclose(fp);
  return path;
}

static char *slurp(const char *path, size_t *len) {
  FILE *fp = fopen(path, "rb");
  if (fp == NULL) {
    return NULL;
  }
  fseek(fp, 0, SEEK_END);
  long n = ftell(fp);
  fseek(fp, 0, SEEK_SET);
  char *b = malloc((size_t)n + 1);
  size_t got = fread(b, 1, (size_t)n, fp);
  b[got] = '\0';
  fclose(fp);
  if (len) {
    *len = got;
  }
  return b;
}

/* Same points, point for point: max |difference| [m] (INFINITY if the counts differ). */
static double max_point_diff(const wr_profile *a, const wr_profile *b, double dy) {
  size_t n = wr_profile_npoints(a);
  if (n != wr_profile_npoints(b)) {
    printf("     point counts differ: %zu vs %zu\n", n, wr_profile_npoints(b));
    return INFINITY;
  }
  const double *ay = wr_profile_ydata(a), *az = wr_profile_zdata(a);
  const double *by = wr_profile_ydata(b), *bz = wr_profile_zdata(b);
  double d = 0.0;
  for (size_t i = 0; i < n; ++i) {
    d = fmax(d, fmax(fabs(ay[i] + dy - by[i]), fabs(az[i] - bz[i])));
  }
  return d;
}

static void compare_shared(const char *raw, const char *txt, double dy_mm,
                           wr_profile_kind want_kind) {
  char rawname[256];
  snprintf(rawname, sizeof rawname, "raw/eve70a_CONTACT/%s", raw);
  const char *f = wr_test_shared_profile(rawname);
  if (f == NULL) {
    return;
  }
  char rawpath[1024];
  snprintf(rawpath, sizeof rawpath, "%s", f);
  const char *g = wr_test_shared_profile(txt);
  if (g == NULL) {
    return;
  }
  wr_profile *a = NULL, *b = NULL;
  wr_error err;
  char what[256];
  snprintf(what, sizeof what, "read %s (kind from the file)", raw);
  if (!CHECK_STATUS(what, wr_profile_read(rawpath, WR_PROFILE_UNKNOWN, NULL, &a, &err), WR_OK)) {
    char buf[1200];
    wr_error_format(&err, buf, sizeof buf);
    printf("     %s\n", buf);
  }
  snprintf(what, sizeof what, "read %s", txt);
  CHECK_STATUS(what, wr_profile_read(g, WR_PROFILE_UNKNOWN, NULL, &b, &err), WR_OK);
  if (a && b) {
    snprintf(what, sizeof what, "%s kind (%s)", raw,
             want_kind == WR_PROFILE_WHEEL ? "wheel" : "rail");
    CHECK(what, wr_profile_get_kind(a) == want_kind);
    snprintf(what, sizeof what, "%s%s = %s point for point [m]", raw,
             dy_mm != 0.0 ? " shifted by y - 70 mm" : "", txt);
    CHECK_NEAR(what, max_point_diff(a, b, dy_mm * 1e-3), 0.0, 1e-15);
  }
  wr_profile_free(a);
  wr_profile_free(b);
}

/* Read a synthetic file that must succeed; returns the profile or NULL. */
static wr_profile *read_ok(const char *what, const char *path, wr_profile_kind kind) {
  wr_profile *p = NULL;
  wr_error err;
  wr_error_clear(&err);
  if (!CHECK_STATUS(what, wr_profile_read(path, kind, NULL, &p, &err), WR_OK)) {
    char buf[1200];
    wr_error_format(&err, buf, sizeof buf);
    printf("     %s\n", buf);
  }
  return p;
}

/* A read that must fail with `want` at `line` of that file; checks the
 * formatted message too. */
static void read_fails(const char *what, const char *path, wr_status want, long line) {
  wr_profile *p = (wr_profile *)&p; /* must come back NULL */
  wr_error err;
  wr_error_clear(&err);
  wr_status st = wr_profile_read(path, WR_PROFILE_UNKNOWN, NULL, &p, &err);
  char buf[1200], head[1100], label[300];
  wr_error_format(&err, buf, sizeof buf);
  snprintf(label, sizeof label, "%s: status", what);
  CHECK_STATUS(label, st, want);
  snprintf(label, sizeof label, "%s: output NULL", what);
  CHECK(label, p == NULL);
  snprintf(label, sizeof label, "%s: err.status, .file, .line = %ld", what, line);
  CHECK(label, err.status == want && strcmp(err.file, path) == 0 && err.line == line);
  if (line > 0) {
    snprintf(head, sizeof head, "%s:%ld: ", path, line);
  } else {
    snprintf(head, sizeof head, "%s: ", path);
  }
  snprintf(label, sizeof label, "%s: message starts with \"file:line: \"", what);
  CHECK(label, strncmp(buf, head, strlen(head)) == 0 && strlen(buf) > strlen(head));
  printf("     message: %s\n", buf);
}

/* n points of a smooth convex arc (rail-like crown) z = y^2/512 as "y z" lines,
 * in mm (for n = 21 every value has an exact short decimal form). */
static void arc_lines(char *buf, size_t cap, int n, const char *fmt) {
  size_t k = strlen(buf);
  for (int i = 0; i < n; ++i) {
    double y = -20.0 + 40.0 * i / (n - 1);
    k += (size_t)snprintf(buf + k, cap - k, fmt, y, y * y / 512.0);
  }
}

static void test_shared(void) {
  compare_shared("MBench_S1002_v3.prw", "S1002.txt", 0.0, WR_PROFILE_WHEEL);
  compare_shared("MBench_UIC60_v3.prr", "UIC60.txt", 0.0, WR_PROFILE_RAIL);
  compare_shared("MBench_UIC60_v3.ban", "UIC60.txt", 0.0, WR_PROFILE_RAIL);
  compare_shared("worn_high_mileage.prw", "worn_wheel_NA_heavyhaul.txt", -70.0, WR_PROFILE_WHEEL);
  compare_shared("site_b_hr.prr", "worn_rail_NA_heavyhaul_high.txt", 0.0, WR_PROFILE_RAIL);
  /* An explicit kind that contradicts the SIMPACK header is an error. */
  const char *f = wr_test_shared_profile("raw/eve70a_CONTACT/MBench_S1002_v3.prw");
  if (f) {
    wr_profile *p = NULL;
    wr_error err;
    CHECK_STATUS("MBench_S1002_v3.prw read as a rail: header says wheel -> WR_EINVAL",
                 wr_profile_read(f, WR_PROFILE_RAIL, NULL, &p, &err), WR_EINVAL);
    CHECK("  ... and nothing returned", p == NULL);
  }
}

static const char *SP_HEAD = "header.begin\n  version = 1\n  type = 0\nheader.end\nspline.begin\n";

/* A synthetic SIMPACK file: header, flags, points (mm) of the arc in file order. */
static const char *simpack_file(const char *name, const char *flags, int n) {
  static char buf[65536];
  snprintf(buf, sizeof buf, "%s%s  point.begin\n", SP_HEAD, flags);
  arc_lines(buf, sizeof buf, n, "    %.10g %.10g\n");
  strcat(buf, "  point.end\nspline.end\n");
  return write_text(name, buf);
}

/* The arc's point i as read without flags [m]. */
static void arc_point(int i, int n, double *y, double *z) {
  double ymm = -20.0 + 40.0 * i / (n - 1);
  *y = ymm * 1e-3;
  *z = ymm * ymm / 512.0 * 1e-3;
}

static void test_simpack_flags(void) {
  const int n = 21;
  double y0, z0, y1, z1;
  wr_profile *p;
  /* no flags: points as they are, kind rail from the header */
  p = read_ok("SIMPACK no flags", simpack_file("plain.prr", "", n), WR_PROFILE_UNKNOWN);
  if (p) {
    arc_point(0, n, &y0, &z0);
    CHECK_NEAR("  first point y [m]", wr_profile_ydata(p)[0], y0, 1e-15);
    CHECK("  kind rail (header type = 0)", wr_profile_get_kind(p) == WR_PROFILE_RAIL);
    wr_profile_free(p);
  }
  /* header type wins over the spline block's "type" (original data file type) */
  {
    char buf[4096] = "header.begin\n type = 1\nheader.end\nspline.begin\n type = 0\n point.begin\n";
    arc_lines(buf, sizeof buf, n, "%.10g %.10g\n");
    strcat(buf, " point.end\nspline.end\n");
    p = read_ok("SIMPACK header type = 1, spline type = 0", write_text("types.prr", buf),
                WR_PROFILE_UNKNOWN);
    if (p) {
      CHECK("  kind wheel (the header's type, not the spline block's)",
            wr_profile_get_kind(p) == WR_PROFILE_WHEEL);
      wr_profile_free(p);
    }
  }
  /* shift (applied before the unit conversion, in user units) */
  p = read_ok("SIMPACK shift.y = 5, shift.z = -2",
              simpack_file("shift.prr", "  shift.y = 5\n  shift.z = -2\n", n), WR_PROFILE_UNKNOWN);
  if (p) {
    arc_point(0, n, &y0, &z0);
    CHECK_NEAR("  y[0] = y + 5 mm", wr_profile_ydata(p)[0], y0 + 5e-3, 1e-15);
    CHECK_NEAR("  z[0] = z - 2 mm", wr_profile_zdata(p)[0], z0 - 2e-3, 1e-15);
    wr_profile_free(p);
  }
  /* rotate by pi/2 (rad): (y, z) -> (-z, y); shift first, then rotate */
  p = read_ok("SIMPACK shift.y = 1, rotate = pi/2",
              simpack_file("rot.prr", "  shift.y = 1\n  rotate = 1.5707963267948966\n", n),
              WR_PROFILE_UNKNOWN);
  if (p) {
    /* after rotation y' = -z <= 0 ... the profile is stored y-increasing */
    size_t m = wr_profile_npoints(p);
    const double *py = wr_profile_ydata(p), *pz = wr_profile_zdata(p);
    double worst = 0.0;
    for (size_t i = 0; i < m; ++i) {
      /* every point must be the image of an arc point: z' = y + 1 mm, y' = -z */
      double yy = pz[i] - 1e-3; /* original y [m] */
      double zz = (yy * 1e3) * (yy * 1e3) / 512.0 * 1e-3;
      worst = fmax(worst, fabs(-zz - py[i]));
    }
    CHECK_NEAR("  every point is (y, z) -> (-z, y + 1 mm) of the arc [m]", worst, 0.0, 1e-15);
    wr_profile_free(p);
  }
  /* rotate in degrees through units.ang.f = 180/pi */
  p = read_ok("SIMPACK rotate = 90 with units.ang.f = 57.29577951308232",
              simpack_file("rotdeg.prr", "  rotate = 90\n  units.ang.f = 57.29577951308232\n", n),
              WR_PROFILE_UNKNOWN);
  if (p) {
    arc_point(0, n, &y0, &z0);
    /* the point (y0, z0) goes to (-z0, y0); find it */
    double best = INFINITY;
    for (size_t i = 0; i < wr_profile_npoints(p); ++i) {
      best = fmin(best, hypot(wr_profile_ydata(p)[i] + z0, wr_profile_zdata(p)[i] - y0));
    }
    CHECK_NEAR("  (y0, z0) -> (-z0, y0) in degrees [m]", best, 0.0, 1e-15);
    wr_profile_free(p);
  }
  /* bounds: keep -10 <= y <= 10 (after shift and rotation) */
  p = read_ok("SIMPACK bound.y.min = -10, bound.y.max = 10",
              simpack_file("bound.prr", "  bound.y.min = -10\n  bound.y.max = 10\n", n),
              WR_PROFILE_UNKNOWN);
  if (p) {
    CHECK("  11 of 21 points kept (y = -10, -8, ..., 10)", wr_profile_npoints(p) == 11);
    CHECK_NEAR("  first kept y [m]", wr_profile_ydata(p)[0], -10e-3, 1e-15);
    wr_profile_free(p);
  }
  p = read_ok(
      "SIMPACK bound.z.min = 0, bound.z.max = 0.3 (inactive y bound: min > max)",
      simpack_file("boundz.prr",
                   "  bound.y.min = 1\n  bound.y.max = 0\n  bound.z.min = 0\n  bound.z.max = 0.3\n",
                   n),
      WR_PROFILE_UNKNOWN);
  if (p) {
    /* z = y^2/512 <= 0.3 for |y| <= 12.4: y = -12 ... 12 step 2 */
    CHECK("  13 points with z <= 0.3 mm kept", wr_profile_npoints(p) == 13);
    wr_profile_free(p);
  }
  /* mirror.y, mirror.z and inversion */
  p = read_ok("SIMPACK mirror.y = 1, mirror.z = 1, inversion = 1",
              simpack_file("mirror.prr", "  mirror.y = 1\n  mirror.z = 1\n  inversion = 1\n", n),
              WR_PROFILE_UNKNOWN);
  if (p) {
    arc_point(n - 1, n, &y1, &z1);
    /* mirrored y of the last file point (y = 20) is -20: stored first */
    CHECK_NEAR("  y[0] = -y of the last file point [m]", wr_profile_ydata(p)[0], -y1, 1e-15);
    CHECK_NEAR("  z[0] = -z of that point [m]", wr_profile_zdata(p)[0], -z1, 1e-15);
    wr_profile_free(p);
  }
  /* units: metres in the file */
  {
    char buf[4096];
    snprintf(buf, sizeof buf, "%s  units.len.f = 1\n  point.begin\n", SP_HEAD);
    arc_lines(buf, sizeof buf, n, "    %.10g %.10g\n");
    strcat(buf, "  point.end\nspline.end\n");
    /* the numbers are the mm values: read as metres they are 1000 times larger */
    p = read_ok("SIMPACK units.len.f = 1 (metres)", write_text("metres.prr", buf),
                WR_PROFILE_UNKNOWN);
    if (p) {
      arc_point(0, n, &y0, &z0);
      CHECK_NEAR("  y[0] = value in metres", wr_profile_ydata(p)[0], y0 * 1e3, 1e-12);
      wr_profile_free(p);
    }
  }
  /* point.dist.min: the arc has 2 mm spacing; 3 mm keeps every other point */
  p = read_ok("SIMPACK point.dist.min = 3", simpack_file("dist.prr", "  point.dist.min = 3\n", n),
              WR_PROFILE_UNKNOWN);
  if (p) {
    CHECK("  11 of 21 points kept", wr_profile_npoints(p) == 11);
    wr_profile_free(p);
  }
  /* weight column and an inline comment */
  {
    char buf[4096];
    snprintf(buf, sizeof buf, "%s  point.begin\n", SP_HEAD);
    arc_lines(buf, sizeof buf, n, "    %.10g %.10g 1.0 ! weight\n");
    strcat(buf, "  point.end\nspline.end\n");
    p = read_ok("SIMPACK with a weight column and '!' comments", write_text("weight.prr", buf),
                WR_PROFILE_UNKNOWN);
    if (p) {
      CHECK("  21 points", wr_profile_npoints(p) == 21);
      wr_profile_free(p);
    }
  }
}

static void test_text_robustness(void) {
  const int n = 21;
  char buf[8192];
  wr_profile *p;
  /* CRLF line endings, BOM, tabs, commas, trailing comments */
  strcpy(buf, "\xEF\xBB\xBF# profile with a BOM and CRLF\r\n");
  arc_lines(buf, sizeof buf, n, "%.10g,\t%.10g  # comment\r\n");
  p = read_ok("plain table with BOM, CRLF, comma + tab, trailing comments",
              write_text("crlf.txt", buf), WR_PROFILE_RAIL);
  if (p) {
    CHECK("  21 points", wr_profile_npoints(p) == 21);
    wr_profile_free(p);
  }
  /* BOM directly before a number */
  strcpy(buf, "\xEF\xBB\xBF");
  arc_lines(buf, sizeof buf, n, "%.10g %.10g\n");
  p = read_ok("plain table starting with BOM + number", write_text("bomnum.txt", buf),
              WR_PROFILE_RAIL);
  wr_profile_free(p);
  /* A very long comment line and a long blank run before a number */
  {
    size_t L = 200000;
    char *big = malloc(L + 8192);
    memset(big, ' ', L);
    big[0] = '#';
    big[L] = '\n';
    big[L + 1] = '\0';
    char tail[8192] = "";
    arc_lines(tail, sizeof tail, n, "%.10g %.10g\n");
    strcat(big, tail);
    p = read_ok("plain table with a 200000-character comment line", write_text("long.txt", big),
                WR_PROFILE_RAIL);
    wr_profile_free(p);
    free(big);
  }
  /* MiniProf with CRLF and '"' markers */
  strcpy(buf, "Filename=x.ban\r\nXYPoints=21\r\nXOffset=0.0000\r\nTilt=\r\nColumnDef=X,Y\r\n\r\n");
  arc_lines(buf, sizeof buf, n, "\" %.7E\t%.7E\r\n");
  p = read_ok("MiniProf .ban with CRLF and '\"' markers", write_text("m.ban", buf),
              WR_PROFILE_UNKNOWN);
  if (p) {
    CHECK("  kind rail (.ban)", wr_profile_get_kind(p) == WR_PROFILE_RAIL);
    /* X = -y: the file's X runs -20 ... 20, so y runs 20 ... -20 and is stored reversed */
    CHECK_NEAR("  y[0] = -X of the last point [m]", wr_profile_ydata(p)[0], -20e-3, 1e-12);
    wr_profile_free(p);
  }
}

/* Malformed inputs: each error with its file and line. */
static void test_parse_errors(void) {
  char buf[8192];
  read_fails("missing file", tmp_path("no_such_file.txt"), WR_EIO, 0);
  read_fails("a directory", wr_test_tmpdir(), WR_EIO, 1);
  read_fails("empty file (0 bytes)", write_text("empty.txt", ""), WR_EPROFILE, 0);
  read_fails("only comments", write_text("comments.txt", "# a\n# b\n\n"), WR_EPROFILE, 3);
  read_fails("non-numeric text", write_text("text.txt", "# y z\n1 2\n3 4\nfoo bar\n"), WR_EPARSE,
             4);
  read_fails("uncommented header line", write_text("hdr.txt", "y_mm z_mm\n1 2\n"), WR_EPARSE, 1);
  read_fails("one number only", write_text("one.txt", "1 2\n3\n"), WR_EPARSE, 2);
  read_fails("trailing garbage", write_text("trail.txt", "1 2\n3 4 xyz\n"), WR_EPARSE, 2);
  read_fails("a third number", write_text("three.txt", "1 2\n3 4 5\n"), WR_EPARSE, 2);
  read_fails("numbers not separated", write_text("glued.txt", "1 2\n3.5-4\n"), WR_EPARSE, 2);
  read_fails("nan", write_text("nan.txt", "1 2\n3 nan\n"), WR_EDOM, 2);
  read_fails("inf", write_text("inf.txt", "1 2\n-inf 4\n"), WR_EDOM, 2);
  read_fails("overflow 1e999", write_text("ovf.txt", "1 2\n1e999 4\n"), WR_EDOM, 2);
  read_fails("hexadecimal number", write_text("hex.txt", "1 2\n0x10 4\n"), WR_EPARSE, 2);
  {
    static const char nul[] = "1 2\n3 4\0 5\n";
    const char *path = tmp_path("nul.txt");
    FILE *fp = fopen(path, "wb");
    fwrite(nul, 1, sizeof nul - 1, fp);
    fclose(fp);
    read_fails("NUL byte (binary file)", path, WR_EPARSE, 2);
  }
  read_fails("bare CR line endings", write_text("cr.txt", "1 2\r3 4\r5 6\r"), WR_EPARSE, 1);
  /* SIMPACK */
  read_fails(
      "SIMPACK without point.begin",
      write_text("nopts.prr", "header.begin\n type = 0\nheader.end\nspline.begin\nspline.end\n"),
      WR_EPARSE, 5);
  snprintf(buf, sizeof buf, "%s point.begin\n", SP_HEAD);
  arc_lines(buf, sizeof buf, 12, "%.10g %.10g\n");
  read_fails("SIMPACK without point.end (truncated)", write_text("noend.prr", buf), WR_EPARSE, 18);
  snprintf(buf, sizeof buf, "%s point.begin\n", SP_HEAD);
  arc_lines(buf, sizeof buf, 12, "%.10g %.10g\n");
  strcat(buf, " point.end\n point.begin\n 1 2\n point.end\nspline.end\n");
  read_fails("SIMPACK second point block", write_text("two.prr", buf), WR_EPARSE, 20);
  read_fails("SIMPACK bad header value (mirror.y = yes)",
             write_text("badval.prr",
                        "header.begin\n type = 0\nheader.end\nspline.begin\n"
                        " mirror.y = yes\n point.begin\n 1 2\n point.end\nspline.end\n"),
             WR_EPARSE, 5);
  read_fails(
      "SIMPACK mirror.y = 2",
      write_text("badflag.prr", "spline.begin\n mirror.y = 2\n point.begin\n 1 2\n point.end\n"),
      WR_EPARSE, 2);
  read_fails("SIMPACK type = 3 in the header",
             write_text("badtype.prr", "header.begin\n type = 3\nheader.end\n"), WR_EPARSE, 2);
  read_fails("SIMPACK shift.y = 1.0mm",
             write_text("badshift.prr",
                        "spline.begin\n shift.y = 1.0mm\n point.begin\n 1 2\n point.end\n"),
             WR_EPARSE, 2);
  read_fails(
      "SIMPACK units.len.f = 0",
      write_text("badunit.prr", "spline.begin\n units.len.f = 0\n point.begin\n 1 2\n point.end\n"),
      WR_EPARSE, 2);
  read_fails("SIMPACK stray line in the header",
             write_text("stray.prr", "header.begin\n type = 0\n hello world\nheader.end\n"),
             WR_EPARSE, 3);
  read_fails("SIMPACK non-numeric point",
             write_text("badpt.prr", "spline.begin\n point.begin\n 1 2\n 3 four\n point.end\n"),
             WR_EPARSE, 4);
  read_fails("SIMPACK nan point",
             write_text("nanpt.prr", "spline.begin\n point.begin\n 1 2\n 3 NaN\n point.end\n"),
             WR_EDOM, 4);
  read_fails(
      "SIMPACK point block of too few points",
      write_text("few.prr", "spline.begin\n point.begin\n 1 2\n 3 4\n point.end\nspline.end\n"),
      WR_EPROFILE, 4);
  /* MiniProf */
  read_fails("MiniProf without ColumnDef", write_text("nocd.ban", "Filename=a\nXYPoints=3\n"),
             WR_EPARSE, 2);
  read_fails("MiniProf unsupported ColumnDef",
             write_text("cd.ban", "Filename=a\nColumnDef=X,Y,Z\n1 2 3\n"), WR_EUNSUP, 2);
  read_fails("MiniProf header line without '='",
             write_text("hdr.ban", "Filename=a\nsomething\nColumnDef=X,Y\n"), WR_EPARSE, 2);
  strcpy(buf, "XYPoints=30\nColumnDef=X,Y\n");
  arc_lines(buf, sizeof buf, 21, "%.7E\t%.7E\n");
  read_fails("MiniProf XYPoints count mismatch", write_text("count.ban", buf), WR_EPARSE, 1);
  strcpy(buf, "XYPoints=21\nColumnDef=X,Y\n");
  arc_lines(buf, sizeof buf, 21, "%.7E\t%.7E\n");
  strcat(buf, "End=1\n");
  read_fails("MiniProf text after the data", write_text("after.ban", buf), WR_EPARSE, 24);
  read_fails("MiniProf bad XYPoints", write_text("xyp.ban", "XYPoints=many\nColumnDef=X,Y\n"),
             WR_EPARSE, 1);
  /* regression: a count beyond long was converted with (long)x (undefined,
   * on x86 LONG_MIN, i.e. "no count given") and accepted */
  strcpy(buf, "XYPoints=1e300\nColumnDef=X,Y\n");
  arc_lines(buf, sizeof buf, 21, "%.7E\t%.7E\n");
  read_fails("MiniProf XYPoints=1e300", write_text("xyp300.ban", buf), WR_EPARSE, 1);
  strcpy(buf, "XYPoints=1e19\nColumnDef=X,Y\n");
  arc_lines(buf, sizeof buf, 21, "%.7E\t%.7E\n");
  read_fails("MiniProf XYPoints=1e19 (beyond long)", write_text("xyp19.ban", buf), WR_EPARSE, 1);
  strcpy(buf, "XYPoints=2e6\nColumnDef=X,Y\n");
  arc_lines(buf, sizeof buf, 21, "%.7E\t%.7E\n");
  read_fails("MiniProf XYPoints=2e6 (beyond the readers' point limit)",
             write_text("xyp2e6.ban", buf), WR_EPARSE, 1);
  /* regression: an endless line grew memory without bound (then "empty
   * file"); a file of more points than the readers take */
  read_fails("/dev/zero (an endless line of NUL bytes)", "/dev/zero", WR_EPARSE, 1);
  {
    const char *big = tmp_path("million.txt");
    FILE *fp = fopen(big, "w");
    for (long i = 0; fp && i <= 1000000; ++i) {
      fputs("0 0\n", fp);
    }
    if (fp) {
      fclose(fp);
    }
    read_fails("a plain table of 1000001 points (beyond the readers' limit)", big, WR_ERANGE,
               1000001);
  }
  read_fails("MiniProf non-zero XOffset", write_text("xoff.ban", "XOffset=1.5\nColumnDef=X,Y\n"),
             WR_EUNSUP, 1);
  read_fails("MiniProf non-zero Tilt", write_text("tilt.ban", "Tilt=0.025\nColumnDef=X,Y\n"),
             WR_EUNSUP, 1);
  read_fails("MiniProf one number", write_text("one.ban", "ColumnDef=X,Y\n1\t2\n3\n"), WR_EPARSE,
             3);
  /* .whl: a wheel whose flange comes out at y > 0 (file in another convention) */
  strcpy(buf, "ColumnDef=X,Y\n");
  for (int i = 0; i <= 20; ++i) {
    double X = -60.0 + 6.0 * i;        /* file column X; y = -X */
    double Y = X < -40.0 ? 20.0 : 0.0; /* a "flange" at X < -40, i.e. at y > 40 */
    size_t k = strlen(buf);
    snprintf(buf + k, sizeof buf - k, "%.4f\t%.4f\n", X, Y);
  }
  read_fails("MiniProf .whl with the flange on the y > 0 side", write_text("mirrored.whl", buf),
             WR_EUNSUP, 2);
}

static int no_temporaries(const char *dir, const char *prefix) {
  DIR *d = opendir(dir);
  if (d == NULL) {
    return 1;
  }
  int ok = 1;
  struct dirent *e;
  size_t n = strlen(prefix);
  while ((e = readdir(d)) != NULL) {
    if (strncmp(e->d_name, prefix, n) == 0 && strstr(e->d_name, ".tmp.") != NULL) {
      printf("     left behind: %s\n", e->d_name);
      ok = 0;
    }
  }
  closedir(d);
  return ok;
}

static void round_trip(const wr_profile *p, const char *name) {
  const char *path = tmp_path(name);
  wr_error err;
  char what[256];
  snprintf(what, sizeof what, "write_as %s", name);
  if (!CHECK_STATUS(what, wr_profile_write_as(p, path, &err), WR_OK)) {
    return;
  }
  wr_profile *q = NULL;
  /* the plain format does not record the kind: give it; the others must restore it */
  int plain = strstr(name, ".txt") != NULL;
  snprintf(what, sizeof what, "read back %s%s", name, plain ? "" : " (kind from the file)");
  if (!CHECK_STATUS(what,
                    wr_profile_read(path, plain ? wr_profile_get_kind(p) : WR_PROFILE_UNKNOWN, NULL,
                                    &q, &err),
                    WR_OK)) {
    char buf[1200];
    wr_error_format(&err, buf, sizeof buf);
    printf("     %s\n", buf);
    return;
  }
  /* 10 significant digits of a value in mm: |error| <= 5e-10 |v| */
  size_t n = wr_profile_npoints(p);
  int same_n = n == wr_profile_npoints(q);
  snprintf(what, sizeof what, "%s: same number of points", name);
  CHECK(what, same_n);
  if (same_n) {
    double worst = 0.0;
    for (size_t i = 0; i < n; ++i) {
      double ey = fabs(wr_profile_ydata(p)[i] - wr_profile_ydata(q)[i]);
      double ez = fabs(wr_profile_zdata(p)[i] - wr_profile_zdata(q)[i]);
      double tol_y = 5e-10 * fabs(wr_profile_ydata(p)[i]) + 1e-18;
      double tol_z = 5e-10 * fabs(wr_profile_zdata(p)[i]) + 1e-18;
      worst = fmax(worst, fmax(ey / tol_y, ez / tol_z));
    }
    snprintf(what, sizeof what, "%s: points equal to the printed precision (error / tolerance)",
             name);
    CHECK_NEAR(what, worst, 0.0, 1.0 + 1e-6);
  }
  snprintf(what, sizeof what, "%s: kind kept", name);
  CHECK(what, wr_profile_get_kind(q) == wr_profile_get_kind(p));
  /* a second write of the read-back profile is byte-identical (stable format) */
  char name2[300];
  snprintf(name2, sizeof name2, "again_%s", name);
  const char *path2 = tmp_path(name2);
  wr_profile_set_name(q, wr_profile_name(p));
  if (wr_profile_write_as(q, path2, &err) == WR_OK) {
    size_t la, lb;
    char *a = slurp(path, &la), *b = slurp(path2, &lb);
    snprintf(what, sizeof what, "%s: write(read(write(p))) is byte-identical", name);
    CHECK(what, a && b && la == lb && memcmp(a, b, la) == 0);
    free(a);
    free(b);
  }
  wr_profile_free(q);
}

static void test_writers(void) {
  wr_profile_gen g;
  wr_profile_gen_default(&g);
  wr_profile *w = NULL, *r = NULL;
  wr_error err;
  CHECK_STATUS("generate S1002", wr_profile_generate("S1002", &g, &w, &err), WR_OK);
  CHECK_STATUS("generate UIC60", wr_profile_generate("UIC60", &g, &r, &err), WR_OK);
  if (!w || !r) {
    return;
  }
  round_trip(w, "w.txt");
  round_trip(w, "w.prw");
  round_trip(w, "w.whl");
  round_trip(r, "r.txt");
  round_trip(r, "r.prr");
  round_trip(r, "r.ban");
  const char *f = wr_test_shared_profile("worn_wheel_NA_heavyhaul.txt");
  if (f) {
    wr_profile *m = NULL;
    if (wr_profile_read(f, WR_PROFILE_WHEEL, NULL, &m, &err) == WR_OK) {
      round_trip(m, "worn.prw");
      round_trip(m, "worn.txt");
      wr_profile_free(m);
    }
  }
  /* the plain writer's header names the profile and the columns */
  if (wr_profile_write(w, tmp_path("hdr.txt"), &err) == WR_OK) {
    char *t = slurp(tmp_path("hdr.txt"), NULL);
    CHECK("plain header: wheel, name, columns y_mm z_mm",
          t && strstr(t, "# wheel profile: S1002") && strstr(t, "# columns: y_mm z_mm"));
    free(t);
  }
  /* kind and extension must agree */
  CHECK_STATUS("write a wheel as .prr -> WR_EINVAL",
               wr_profile_write_as(w, tmp_path("x.prr"), &err), WR_EINVAL);
  CHECK_STATUS("write a rail as .whl -> WR_EINVAL", wr_profile_write_as(r, tmp_path("x.whl"), &err),
               WR_EINVAL);
  CHECK("  ... nothing written",
        access(tmp_path("x.prr"), F_OK) != 0 && access(tmp_path("x.whl"), F_OK) != 0);

  /* atomic output: a missing directory */
  const char *nodir = tmp_path("no_such_dir/out.txt");
  wr_error_clear(&err);
  CHECK_STATUS("write into a missing directory -> WR_EIO", wr_profile_write(w, nodir, &err),
               WR_EIO);
  CHECK("  err names the output file", strcmp(err.file, nodir) == 0);
  CHECK("  no file and no directory created", access(tmp_path("no_such_dir"), F_OK) != 0);
  /* the parent is a regular file */
  write_text("plainfile", "x\n");
  CHECK_STATUS("write below a regular file -> WR_EIO",
               wr_profile_write_as(w, tmp_path("plainfile/out.prw"), &err), WR_EIO);
  /* an unwritable directory (not testable as root: permissions do not apply) */
  if (geteuid() != 0) {
    const char *ro = tmp_path("readonly");
    mkdir(ro, 0555);
    char out[1100];
    snprintf(out, sizeof out, "%s/out.txt", ro);
    CHECK_STATUS("write into a read-only directory -> WR_EIO", wr_profile_write(w, out, &err),
                 WR_EIO);
    CHECK("  nothing left there", access(out, F_OK) != 0 && no_temporaries(ro, "out"));
    chmod(ro, 0755);
  } else {
    printf(
        "     (running as root: the read-only directory case is skipped; "
        "the file-size limit below makes the write fail instead)\n");
  }
  /* a write that fails in the middle (file size limit) leaves the old file */
  const char *target = write_text("keep.txt", "# the previous results\n1 2\n");
  struct rlimit old, lim;
  getrlimit(RLIMIT_FSIZE, &old);
  lim = old;
  lim.rlim_cur = 1000; /* bytes: the profile needs far more */
  void (*oldsig)(int) = signal(SIGXFSZ, SIG_IGN);
  int set = setrlimit(RLIMIT_FSIZE, &lim) == 0;
  wr_status st = wr_profile_write(w, target, &err);
  if (set) {
    setrlimit(RLIMIT_FSIZE, &old);
  }
  signal(SIGXFSZ, oldsig);
  if (set) {
    CHECK_STATUS("write beyond the file-size limit -> WR_EIO", st, WR_EIO);
    char *t = slurp(target, NULL);
    CHECK("  the previous file is untouched", t && strcmp(t, "# the previous results\n1 2\n") == 0);
    free(t);
    CHECK("  no temporary left behind", no_temporaries(wr_test_tmpdir(), "keep.txt"));
  } else {
    printf("     (setrlimit failed: mid-write failure not tested)\n");
  }
  CHECK("no temporaries anywhere in the test directory", no_temporaries(wr_test_tmpdir(), ""));
  wr_profile_free(w);
  wr_profile_free(r);
}

/* Unknown SIMPACK keys are warned about (regression: they were
 * ignored silently) through the profile's warnings (the library does not
 * print); the keys of SIMPACK's own files are not; control bytes of a bad
 * line are escaped in the message. */
static void test_warnings_and_escapes(void) {
  const int n = 21;
  wr_profile *p = read_ok(
      "SIMPACK with SIMPACK's own unapplied keys (approx.smooth, comment, file)",
      simpack_file("known.prr", "  approx.smooth = 0.0\n  comment = 'x'\n  file = 'a.txt'\n", n),
      WR_PROFILE_UNKNOWN);
  if (p) {
    CHECK("  no warning", wr_profile_warning_count(p) == 0 && wr_profile_warning(p, 0) == NULL);
    wr_profile_free(p);
  }
  const char *f = simpack_file("unknown.prr", "  units.len.g = 1\n  smoth = 3\n", n);
  p = read_ok("SIMPACK with the unknown keys units.len.g (typo) and smoth", f, WR_PROFILE_UNKNOWN);
  if (p) {
    const char *w0 = wr_profile_warning(p, 0), *w1 = wr_profile_warning(p, 1);
    char head[1100], what[2400];
    snprintf(head, sizeof head, "%s:6: unknown SIMPACK key \"units.len.g\"", f);
    snprintf(what, sizeof what, "  two warnings, the first \"%s ...\" [%s]", head,
             w0 ? w0 : "none");
    CHECK(what, wr_profile_warning_count(p) == 2 && w0 && strncmp(w0, head, strlen(head)) == 0 &&
                    w1 && strstr(w1, "\"smoth\"") != NULL);
    wr_profile_free(p);
  }
  /* many unknown keys: at most WR_PROFILE_MAX_WARNINGS, the last one a count */
  {
    static char flags[8192];
    flags[0] = '\0';
    for (int k = 0; k < 30; ++k) {
      char l[64];
      snprintf(l, sizeof l, "  key%d = 1\n", k);
      strcat(flags, l);
    }
    p = read_ok("SIMPACK with 30 unknown keys", simpack_file("many.prr", flags, n),
                WR_PROFILE_UNKNOWN);
    if (p) {
      size_t c = wr_profile_warning_count(p);
      const char *last = wr_profile_warning(p, c ? c - 1 : 0);
      CHECK("  WR_PROFILE_MAX_WARNINGS warnings, the last \"11 more warning(s)\"",
            c == WR_PROFILE_MAX_WARNINGS && last && strstr(last, "11 more warning(s)") != NULL);
      wr_profile_free(p);
    }
  }
  /* a bad line with ESC [ 3 1 m (a terminal colour) and a BEL */
  const char *bad = write_text("ctrl.txt", "-10 1\n-5 \x1b[31mred\x07\n");
  wr_profile *q = NULL;
  wr_error err;
  wr_error_clear(&err);
  wr_status st = wr_profile_read(bad, WR_PROFILE_UNKNOWN, NULL, &q, &err);
  char what[1200];
  snprintf(what, sizeof what,
           "a line with ESC and BEL: WR_EPARSE, the message has \\x1b and \\x07, no "
           "raw control byte [%s]",
           err.msg);
  int raw = 0;
  for (const char *c = err.msg; *c; ++c) {
    raw |= (unsigned char)*c < 0x20 && *c != '\t';
  }
  CHECK(what, st == WR_EPARSE && strstr(err.msg, "\\x1b[31mred\\x07") != NULL && !raw);
}

int main(void) {
  test_shared();
  test_warnings_and_escapes();
  test_simpack_flags();
  test_text_robustness();
  test_parse_errors();
  test_writers();
  return wr_test_done();
}
