/* test_spline.c -- the profile spline: wr_profile_eval, wr_profile_highest,
 * wr_profile_cross_z.
 *  - Circle arcs R13 mm (the S1002 flange root and the UIC60 gauge corner)
 *    and R300 mm sampled every ds = 0.05 ... 1 mm: position on the circle,
 *    tangent perpendicular to the radius, curvature 1/R.  The spline is a
 *    natural cubic on the chord length: its curvature error is O(ds^2/R^2)
 *    in the interior (sec. "tolerance" below) and the natural end condition
 *    (zero second derivative) disturbs the first few segments, whose effect
 *    decays by about 2 - sqrt(3) = 0.27 per knot, so the checks skip 8 knots
 *    at each end.  R13 at ds = 0.2 mm: relative curvature error <= 1e-3.
 *  - Straight lines with uneven steps: exact position and tangent, zero curvature.
 *  - Sign convention of kappa (profile.h): y-increasing rail crown > 0,
 *    convex wheel tread < 0.
 *  - Continuity at every knot of S1002.txt and UIC60.txt: position and tangent
 *    from both neighbouring segments equal to rounding, and (natural cubic
 *    spline: C2) the curvature too.
 *  - WR_EDOM and NaN outside [0, length].
 *  - wr_profile_highest and wr_profile_cross_z against brute-force dense
 *    sampling (step 1 um of arc length, then refined), on the shared files,
 *    on generated rails, and on sparse profiles where the spline bulges
 *    between knots; levels exactly at a knot's z are included. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "profile/profile_internal.h"
#include "testutil.h"
#include "wheelrail/profile.h"

static wr_profile *from_mm(const double *y, const double *z, size_t n, wr_profile_kind kind) {
  double *ym = malloc(n * sizeof *ym), *zm = malloc(n * sizeof *zm);
  for (size_t i = 0; i < n; ++i) {
    ym[i] = y[i] * 1e-3;
    zm[i] = z[i] * 1e-3;
  }
  wr_profile *p = NULL;
  wr_error err;
  wr_profile_options opt;
  wr_profile_options_default(&opt);
  opt.min_points = 4;
  if (wr_profile_from_points(kind, ym, zm, n, &opt, NULL, NULL, &p, &err) != WR_OK) {
    printf("     from_points failed: %s\n", err.msg);
  }
  free(ym);
  free(zm);
  return p;
}

/* An arc of radius R [mm], centre (cy, cz), from angle a0 to a1, sampled at
 * equal arc steps <= ds.  Checks the interior of the spline. */
static void circle_case(double R, double ds, double a0, double a1, double tol_pos, double tol_tan,
                        double tol_kappa_rel) {
  double cy = 3.0, cz = -R + 1.0;
  size_t n = (size_t)ceil(R * (a1 - a0) / ds) + 1;
  double *y = calloc(n, sizeof *y), *z = calloc(n, sizeof *z);
  for (size_t i = 0; i < n; ++i) {
    double a = a0 + (a1 - a0) * (double)i / (double)(n - 1);
    y[i] = cy + R * cos(a);
    z[i] = cz + R * sin(a);
  }
  wr_profile *p = from_mm(y, z, n, WR_PROFILE_RAIL);
  if (p == NULL) {
    free(y);
    free(z);
    return;
  }
  /* the stored orientation is y increasing: the arc may have been reversed */
  const double *s = wr_profile_sdata(p);
  double epos = 0, etan = 0, ekap = 0;
  const size_t skip = 16;
  for (size_t i = skip; i + skip < n; ++i) {
    for (int k = 0; k < 8; ++k) {
      double si = s[i] + (s[i + 1] - s[i]) * k / 8.0;
      wr_profile_point pt;
      wr_profile_eval(p, si, &pt);
      double ry = pt.y * 1e3 - cy, rz = pt.z * 1e3 - cz, r = hypot(ry, rz);
      epos = fmax(epos, fabs(r - R));
      etan = fmax(etan, fabs(pt.ty * ry + pt.tz * rz) / r);
      ekap = fmax(ekap, fabs(fabs(pt.kappa) * R * 1e-3 - 1.0));
    }
  }
  char what[200];
  snprintf(what, sizeof what, "R%g at ds = %g mm: |distance to centre - R| [mm]", R, ds);
  CHECK_NEAR(what, epos, 0.0, tol_pos);
  snprintf(what, sizeof what, "R%g at ds = %g mm: tangent . radius / R", R, ds);
  CHECK_NEAR(what, etan, 0.0, tol_tan);
  snprintf(what, sizeof what, "R%g at ds = %g mm: max relative curvature error", R, ds);
  CHECK_NEAR(what, ekap, 0.0, tol_kappa_rel);
  wr_profile_free(p);
  free(y);
  free(z);
}

static void test_circles(void) {
  /* Tolerance ladder.  In the interior, a natural cubic spline on the chord
   * length through points of a circle spaced h has (measured here, and the
   * orders of cubic interpolation, de Boor, A Practical Guide to Splines,
   * ch. IV): position error ~ h^4 / (384 R^3), tangent angle ~ (h/R)^3 / 128,
   * relative curvature error ~ (h/R)^2 / 12.  The checks allow twice these
   * plus a rounding floor: the curvature is a second difference of
   * coordinates of size ~R over steps h, so rounding (1.1e-16) is amplified
   * by ~(R/h)^2, and by ~100 more in the spline's solve (1e-14 (R/h)^2:
   * 4e-7 for R300 at 0.05 mm, nothing for R13).  R13 at ds = 0.2 mm:
   * curvature 2e-5 << 1e-3. */
  const double hs[] = {0.05, 0.2, 0.5, 1.0};
  for (int k = 0; k < 4; ++k) {
    double h = hs[k];
    /* R13 over 1.8 pi (long enough for an interior at h = 1 mm); R300 over 0.3 rad */
    double q = h / 13.0;
    circle_case(13.0, h, -0.9 * WR_PI, 0.9 * WR_PI, 2 * pow(h, 4) / (384 * pow(13.0, 3)) + 1e-11,
                2 * q * q * q / 128 + 1e-11, 2 * q * q / 12 + 1e-14 / (q * q) + 1e-9);
    q = h / 300.0;
    circle_case(300.0, h, -1.72, -1.42, 2 * pow(h, 4) / (384 * pow(300.0, 3)) + 1e-11,
                2 * q * q * q / 128 + 1e-11, 2 * q * q / 12 + 1e-14 / (q * q) + 1e-9);
  }
  /* The natural end condition forces kappa = 0 at the ends: the first
   * segment's curvature is far off, which is why the interior checks skip
   * 16 knots (the disturbance decays by ~0.27 per knot: 0.27^16 ~ 1e-9). */
  {
    size_t n = 60;
    double y[60], z[60];
    for (size_t i = 0; i < n; ++i) {
      double a = -2.6 + 2.1 * (double)i / (double)(n - 1);
      y[i] = 13.0 * cos(a);
      z[i] = 13.0 * sin(a);
    }
    wr_profile *p = from_mm(y, z, n, WR_PROFILE_RAIL);
    if (p) {
      wr_profile_point pt;
      wr_profile_eval(p, 0.0, &pt);
      CHECK_NEAR("R13: kappa at the first point is 0 (natural end condition) [1/m]", pt.kappa, 0.0,
                 1e-9);
      wr_profile_free(p);
    }
  }
}

/* Sign of kappa: rail crown z = y^2/(2R) (z down, highest at y = 0) with y
 * increasing: kappa = +1/R; a convex wheel tread (z toward the flange tip,
 * radius grows with z, tread surface bulging toward -z) z = -y^2/(2R): -1/R. */
static void test_sign(void) {
  double y[101], z[101];
  const double R = 300.0;
  for (int i = 0; i <= 100; ++i) {
    y[i] = -25.0 + 0.5 * i;
    z[i] = y[i] * y[i] / (2 * R);
  }
  wr_profile *p = from_mm(y, z, 101, WR_PROFILE_RAIL);
  wr_profile_point pt;
  if (p) {
    wr_profile_eval(p, 0.5 * wr_profile_length(p), &pt);
    CHECK_REL("rail crown z = y^2/2R, R300: kappa at the top = +1/R [1/m]", pt.kappa, 1.0 / 0.3,
              1e-4);
    wr_profile_free(p);
  }
  for (int i = 0; i <= 100; ++i) {
    z[i] = -z[i];
  }
  p = from_mm(y, z, 101, WR_PROFILE_WHEEL);
  if (p) {
    wr_profile_eval(p, 0.5 * wr_profile_length(p), &pt);
    CHECK_REL("convex wheel tread z = -y^2/2R: kappa = -1/R [1/m]", pt.kappa, -1.0 / 0.3, 1e-4);
    wr_profile_free(p);
  }
  /* the same rail crown given in decreasing y: stored reversed, same sign */
  for (int i = 0; i <= 100; ++i) {
    y[i] = 25.0 - 0.5 * i;
    z[i] = y[i] * y[i] / (2 * R);
  }
  p = from_mm(y, z, 101, WR_PROFILE_RAIL);
  if (p) {
    wr_profile_eval(p, 0.5 * wr_profile_length(p), &pt);
    CHECK_REL("rail crown given with y decreasing: still kappa = +1/R", pt.kappa, 1.0 / 0.3, 1e-4);
    CHECK("  tangent points to +y", pt.ty > 0.999);
    wr_profile_free(p);
  }
}

static void test_lines(void) {
  /* a 1:20 line (the rail's side) with uneven steps */
  double y[30], z[30], t = 0;
  for (int i = 0; i < 30; ++i) {
    y[i] = -40.0 + t;
    z[i] = 10.0 - t / 20.0;
    t += 0.1 + 0.9 * ((i * 7) % 5) / 4.0;
  }
  wr_profile *p = from_mm(y, z, 30, WR_PROFILE_RAIL);
  if (p == NULL) {
    return;
  }
  double epos = 0, etan = 0, ekap = 0, L = wr_profile_length(p);
  double ty = 1.0 / hypot(1.0, 0.05), tz = -0.05 / hypot(1.0, 0.05);
  for (int k = 0; k <= 1000; ++k) {
    wr_profile_point pt;
    wr_profile_eval(p, L * k / 1000.0, &pt);
    /* distance from the line z = 10 - (y + 40)/20 [mm] */
    epos = fmax(epos, fabs(pt.z * 1e3 - (10.0 - (pt.y * 1e3 + 40.0) / 20.0)));
    etan = fmax(etan, hypot(pt.ty - ty, pt.tz - tz));
    ekap = fmax(ekap, fabs(pt.kappa));
  }
  CHECK_NEAR("line with uneven steps: distance from the line [mm]", epos, 0.0, 1e-12);
  CHECK_NEAR("  tangent = line direction", etan, 0.0, 1e-12);
  CHECK_NEAR("  curvature [1/m]", ekap, 0.0, 1e-8);
  /* arc length = parameter: for a line, s is the true distance */
  CHECK_NEAR("  length = distance between the end points [m]", L,
             hypot(y[29] - y[0], z[29] - z[0]) * 1e-3, 1e-15);
  wr_profile_point pt;
  CHECK_STATUS("eval at s = -1e-9 -> WR_EDOM", wr_profile_eval(p, -1e-9, &pt), WR_EDOM);
  CHECK("  fields NaN", isnan(pt.y) && isnan(pt.z) && isnan(pt.kappa) && isnan(pt.ty));
  CHECK_STATUS("eval at s = length * (1 + 1e-12) -> WR_EDOM",
               wr_profile_eval(p, L * (1 + 1e-12), &pt), WR_EDOM);
  CHECK_STATUS("eval at s = NaN -> WR_EDOM", wr_profile_eval(p, NAN, &pt), WR_EDOM);
  CHECK_STATUS("eval at s = 0 and s = length -> WR_OK",
               wr_profile_eval(p, 0.0, &pt) | wr_profile_eval(p, L, &pt), WR_OK);
  CHECK_NEAR("  eval at length gives the last point [m]", pt.y, y[29] * 1e-3, 1e-15);
  wr_profile_free(p);
}

static void continuity(const char *name, const wr_profile *p) {
  size_t n = wr_profile_npoints(p);
  const double *s = wr_profile_sdata(p);
  double ep = 0, et = 0, ek = 0, kmax = 0;
  for (size_t i = 1; i + 1 < n; ++i) {
    double ya, za, y1a, z1a, y2a, z2a, yb, zb, y1b, z1b, y2b, z2b;
    wr_profile_eval_seg(p, i - 1, s[i], &ya, &za, &y1a, &z1a, &y2a, &z2a);
    wr_profile_eval_seg(p, i, s[i], &yb, &zb, &y1b, &z1b, &y2b, &z2b);
    ep = fmax(ep, hypot(ya - yb, za - zb));
    et = fmax(et, hypot(y1a - y1b, z1a - z1b));
    double ka = (y1a * z2a - z1a * y2a) / pow(hypot(y1a, z1a), 3);
    double kb = (y1b * z2b - z1b * y2b) / pow(hypot(y1b, z1b), 3);
    ek = fmax(ek, fabs(ka - kb));
    kmax = fmax(kmax, fabs(ka));
  }
  char what[200];
  snprintf(what, sizeof what, "%s: position jump at the knots [m]", name);
  CHECK_NEAR(what, ep, 0.0, 1e-15);
  snprintf(what, sizeof what, "%s: tangent (dr/ds) jump at the knots", name);
  CHECK_NEAR(what, et, 0.0, 1e-9);
  snprintf(what, sizeof what, "%s: curvature jump / max |kappa| (C2 spline)", name);
  CHECK_NEAR(what, ek / kmax, 0.0, 1e-6);
}

/* Brute force: dense sampling at step h [m], then golden refinement. */
static double brute_highest(const wr_profile *p, double *s_best) {
  double L = wr_profile_length(p), h = 1e-6, zb = INFINITY, sb = 0;
  wr_profile_point pt;
  for (double s = 0; s <= L; s += h) {
    wr_profile_eval(p, s, &pt);
    if (pt.z < zb) {
      zb = pt.z;
      sb = s;
    }
  }
  wr_profile_eval(p, L, &pt);
  if (pt.z < zb) {
    zb = pt.z;
    sb = L;
  }
  double a = fmax(0, sb - h), b = fmin(L, sb + h);
  for (int it = 0; it < 100; ++it) {
    double c = a + 0.382 * (b - a), d = a + 0.618 * (b - a);
    wr_profile_point pc, pd;
    wr_profile_eval(p, c, &pc);
    wr_profile_eval(p, d, &pd);
    if (pc.z < pd.z) {
      b = d;
    } else {
      a = c;
    }
  }
  wr_profile_eval(p, 0.5 * (a + b), &pt);
  if (pt.z < zb) {
    zb = pt.z;
    sb = 0.5 * (a + b);
  }
  *s_best = sb;
  return zb;
}

static void highest_case(const char *name, const wr_profile *p) {
  double s, y, z, sb;
  CHECK_STATUS("wr_profile_highest", wr_profile_highest(p, &s, &y, &z), WR_OK);
  double zb = brute_highest(p, &sb);
  char what[200];
  snprintf(what, sizeof what, "%s: highest z vs dense sampling [m]", name);
  CHECK_NEAR(what, z, zb, 1e-12);
  /* the position of a flat minimum is ill-conditioned: compare s only to
   * sqrt(2 dz / kappa) with dz ~ 1e-15 m, kappa ~ 3 1/m -> ~1e-7 m */
  snprintf(what, sizeof what, "%s: its parameter s vs dense sampling [m]", name);
  CHECK_NEAR(what, s, sb, 2e-6);
}

/* Brute-force crossings: sign changes of z(s) - zc at step h, each refined by bisection. */
static size_t brute_cross(const wr_profile *p, double zc, double *out, size_t max) {
  double L = wr_profile_length(p), h = 1e-6;
  size_t n = 0;
  wr_profile_point pt;
  wr_profile_eval(p, 0, &pt);
  double sp = 0, fp = pt.z - zc;
  if (fp == 0 && n < max) {
    out[n++] = 0;
  }
  for (double s = h; sp < L; s += h) {
    if (s > L) {
      s = L;
    }
    wr_profile_eval(p, s, &pt);
    double f = pt.z - zc;
    if (f == 0) {
      if (n < max) {
        out[n++] = s;
      }
    } else if (fp != 0 && (f > 0) != (fp > 0)) {
      double a = sp, b = s;
      for (int it = 0; it < 60; ++it) {
        double m = 0.5 * (a + b);
        wr_profile_point pm;
        wr_profile_eval(p, m, &pm);
        if ((pm.z - zc > 0) == (fp > 0)) {
          a = m;
        } else {
          b = m;
        }
      }
      if (n < max) {
        out[n++] = 0.5 * (a + b);
      }
    }
    sp = s;
    fp = f;
  }
  return n;
}

static void cross_case(const char *name, const wr_profile *p, double zc) {
  double s[64], sb[64];
  size_t n, nb;
  wr_profile_cross_z(p, zc, s, 64, &n);
  nb = brute_cross(p, zc, sb, 64);
  char what[240];
  snprintf(what, sizeof what, "%s, z = %.6g mm: %zu crossings (brute force %zu)", name, zc * 1e3, n,
           nb);
  int same = n == nb;
  CHECK(what, same);
  if (same) {
    double d = 0;
    for (size_t i = 0; i < n; ++i) {
      d = fmax(d, fabs(s[i] - sb[i]));
    }
    snprintf(what, sizeof what, "%s, z = %.6g mm: crossing parameters vs brute force [m]", name,
             zc * 1e3);
    CHECK_NEAR(what, d, 0.0, 1e-9);
    int inc = 1;
    for (size_t i = 1; i < n; ++i) {
      inc &= s[i] > s[i - 1];
    }
    snprintf(what, sizeof what, "%s, z = %.6g mm: in increasing s", name, zc * 1e3);
    CHECK(what, inc);
  }
}

static void test_shared_and_generated(void) {
  static const char *files[] = {"S1002.txt", "UIC60.txt", "worn_rail_NA_heavyhaul_high.txt",
                                "worn_wheel_NA_heavyhaul.txt"};
  for (int k = 0; k < 4; ++k) {
    const char *f = wr_test_shared_profile(files[k]);
    if (f == NULL) {
      continue;
    }
    wr_profile *p = NULL;
    wr_error err;
    if (wr_profile_read(f, WR_PROFILE_UNKNOWN, NULL, &p, &err) != WR_OK) {
      CHECK(files[k], 0);
      continue;
    }
    continuity(files[k], p);
    if (k == 1 || k == 2) {
      highest_case(files[k], p);
    }
    double zs[] = {0.0, 0.005, 0.010, 0.014, 0.020};
    for (int j = 0; j < 5; ++j) {
      cross_case(files[k], p, zs[j]);
    }
    /* a level exactly at a knot's z (counted once) */
    cross_case(files[k], p, wr_profile_zdata(p)[wr_profile_npoints(p) / 3]);
    wr_profile_free(p);
  }
  wr_profile_gen g;
  wr_profile_gen_default(&g);
  static const char *rails[] = {"60E1", "UIC60-MB", "54E1"};
  for (int k = 0; k < 3; ++k) {
    wr_profile *p = NULL;
    wr_error err;
    if (wr_profile_generate(rails[k], &g, &p, &err) == WR_OK) {
      highest_case(rails[k], p);
      cross_case(rails[k], p, 0.014);
      wr_profile_free(p);
    }
  }
  wr_profile *w = NULL;
  wr_error err;
  if (wr_profile_generate("S1002", &g, &w, &err) == WR_OK) {
    cross_case("S1002 generated", w, 0.010);
    cross_case("S1002 generated", w, 0.0);
    /* the wheel upside down: its lowest point (the flange tip) becomes the highest */
    wr_profile *t = NULL;
    if (wr_profile_transform(w, WR_PI, 0, 0, &t, &err) == WR_OK) {
      highest_case("S1002 rotated by pi", t);
      wr_profile_free(t);
    }
    wr_profile_free(w);
  }
}

/* Sparse profiles: few knots, so the cubic bulges between them and the
 * highest point is not at a knot. */
static void test_sparse(void) {
  unsigned long long r = 12345;
  for (int t = 0; t < 20; ++t) {
    double y[12], z[12];
    for (int i = 0; i < 12; ++i) {
      r = r * 6364136223846793005ULL + 1442695040888963407ULL;
      double u = (double)(r >> 11) / 9007199254740992.0;
      y[i] = -30.0 + 5.0 * i + 2.0 * u;
      z[i] = 0.02 * (y[i] - 3.0) * (y[i] - 3.0) + 3.0 * sin(0.3 * y[i] + t);
    }
    wr_profile *p = from_mm(y, z, 12, WR_PROFILE_RAIL);
    if (p == NULL) {
      continue;
    }
    char name[64];
    snprintf(name, sizeof name, "sparse wavy profile %d", t);
    highest_case(name, p);
    double zc = 0.5 * (wr_profile_zdata(p)[3] + wr_profile_zdata(p)[4]);
    cross_case(name, p, zc);
    wr_profile_free(p);
  }
}

/* A step: four knots at z = 0, then z = 5 mm.  The natural spline
 * undershoots below 0 between the third and fourth knot, away from the
 * first lowest knot (the highest point is not next to the lowest knot). */
static void test_undershoot(void) {
  double y[10], z[10];
  for (int i = 0; i < 10; ++i) {
    y[i] = (double)i;
    z[i] = i < 4 ? 0.0 : 5.0;
  }
  wr_profile *p = from_mm(y, z, 10, WR_PROFILE_RAIL);
  if (p == NULL) {
    return;
  }
  double s, yy, zz;
  wr_profile_highest(p, &s, &yy, &zz);
  CHECK("step profile: the spline undershoots below the knots (z < 0)", zz < -1e-6);
  highest_case("step profile", p);
  cross_case("step profile", p, 0.0);
  cross_case("step profile", p, -0.5 * 1e-6);
  wr_profile_free(p);
}

int main(void) {
  test_circles();
  test_undershoot();
  test_sign();
  test_lines();
  test_shared_and_generated();
  test_sparse();
  return wr_test_done();
}
