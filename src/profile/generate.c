/* generate.c -- standard wheel and rail profiles from their published
 * definitions (coefficients quoted in ../shared/data/profiles/SOURCES.md and
 * docs/profiles.md).
 *
 * S1002 wheel (EN 13715, UIC 510-2).  For h = 28 mm, e = 32.5 mm the
 * piecewise definition "courtesy Dr. H. Netter, DLR" (sections A-H: lines,
 * circular arcs and the polynomials B, C) is used verbatim.  For other flange
 * heights h (28...32 mm) and thicknesses e (28.5...32.5 mm) the EN 13715
 * parametric flange is built by tangency: the back arc R20.5 and the tip arc
 * RI = 12 rise by h - 28; the outer tip arc RE = 12 moves by d = 32.5 - e
 * toward the back; the flange-face arc Rfa = 20 + 0.75 (h - 28) is tangent to
 * RE and to the 70-degree flange line, which with the root arc R13 and the
 * running surface (polynomial C and the flange side of B) moves by -d; a
 * straight line closes the running surface from (-0.5 - d) to the tape circle.
 *
 * Rails (EN 13674-1, upright, z down, origin at the top of the R300 crown):
 * 60E1 = UIC60: R300 to y = +-10.228, R80, R13, 1:20 side lines; 54E1: R300 to
 * +-10.012, R80, R13, 1:20 sides; UIC60-MB, the Manchester benchmark variant:
 * R300 to +-10.5 with R80 and R13 re-derived by tangency to the same side line.
 * A rail is then rotated by atan(inclination) toward the gauge side and moved
 * so that its highest point is the origin.
 *
 * Each analytic piece is sampled at a uniform step along the curve (ds) with
 * the piece ends as points, so the spline through the points has the pieces'
 * joins as knots. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "profile/profile_internal.h"

void wr_profile_gen_default(wr_profile_gen *g) {
  g->flange_height = 0.028;
  g->flange_thickness = 0.0325;
  g->inclination = 1.0 / 40.0;
  g->ds = 0.2e-3;
}

/* --- sampling of pieces (all lengths in mm here, converted at the end) ---- */

/* The first point of a piece closer than this to the end of the previous one
 * is the shared end point [mm] ... */
#define WR_GEN_JOIN_TOL 2e-3
/* ... but never more than this fraction of the sampling step, so that a fine
 * step keeps its points (--step 0.002 gave 0.004 mm spacing) */
#define WR_GEN_JOIN_FRAC 0.25
/* Rounding allowed at the ends of the flange ranges (the mm values are scaled from metres) [mm] */
#define WR_GEN_RANGE_TOL 1e-9

typedef struct sampler {
  double *y, *z;
  size_t n, cap;
  int oom;
  double join; /* join tolerance [mm] */
} sampler;

static void put(sampler *s, double y, double z) {
  if (s->oom) {
    return;
  }
  if (s->n > 0 && hypot(y - s->y[s->n - 1], z - s->z[s->n - 1]) < s->join) {
    /* the shared end point of two pieces (mm).  Netter's sections meet to
     * ~1e-4 mm (D/C at y = -35: 1.2e-4 mm); keeping both points would make a
     * micro-segment and a spline wiggle, so the first point of a piece is
     * dropped when it is this close to the end of the previous one. */
    return;
  }
  if (s->n == s->cap) {
    size_t cap = s->cap ? 2 * s->cap : 1024;
    double *ny = realloc(s->y, cap * sizeof *ny);
    double *nz = ny ? realloc(s->z, cap * sizeof *nz) : NULL;
    if (ny == NULL || nz == NULL) {
      if (ny) {
        s->y = ny;
      }
      s->oom = 1;
      return;
    }
    s->y = ny;
    s->z = nz;
    s->cap = cap;
  }
  s->y[s->n] = y;
  s->z[s->n] = z;
  s->n++;
}

static size_t steps(double len, double ds) {
  double k = ceil(len / ds - 1e-9);
  return k < 1 ? 1 : (size_t)k;
}

/* Arc of centre (cy, cz), radius r, from angle a0 to a1 (y = cy + r cos a, z = cz + r sin a). */
static void arc(sampler *s, double cy, double cz, double r, double a0, double a1, double ds) {
  size_t k = steps(fabs(a1 - a0) * r, ds);
  for (size_t i = 0; i <= k; ++i) {
    double a = a0 + (a1 - a0) * (double)i / (double)k;
    put(s, cy + r * cos(a), cz + r * sin(a));
  }
}

static void line(sampler *s, double y0, double z0, double y1, double z1, double ds) {
  size_t k = steps(hypot(y1 - y0, z1 - z0), ds);
  for (size_t i = 0; i <= k; ++i) {
    double t = (double)i / (double)k;
    put(s, y0 + (y1 - y0) * t, z0 + (z1 - z0) * t);
  }
}

/* z = f(y + shift) for y in [y0, y1], at a uniform step along the curve: the
 * arc length is accumulated on a fine polyline and inverted by interpolation. */
static void func(sampler *s, double (*f)(double), double shift, double y0, double y1, double ds) {
  enum { FINE = 4096 };
  double cum[FINE + 1];
  cum[0] = 0.0;
  double py = y0, pz = f(y0 + shift);
  for (int i = 1; i <= FINE; ++i) {
    double y = y0 + (y1 - y0) * i / (double)FINE, z = f(y + shift);
    cum[i] = cum[i - 1] + hypot(y - py, z - pz);
    py = y;
    pz = z;
  }
  size_t k = steps(cum[FINE], ds);
  int j = 0;
  for (size_t i = 0; i <= k; ++i) {
    double target = cum[FINE] * (double)i / (double)k;
    while (j < FINE - 1 && cum[j + 1] < target) {
      ++j;
    }
    double t = (target - cum[j]) / (cum[j + 1] - cum[j]);
    double y = i == k ? y1 : y0 + (y1 - y0) * (j + t) / (double)FINE;
    put(s, y, f(y + shift));
  }
}

/* --- S1002 (Netter's sections; y, z in mm, z toward the flange tip) --------- */

static double s1002_B(double y) {
  const double AB = 0.0, BB = 3.358537058e-02, CB = 1.565681624e-03, DB = 2.810427944e-05,
               EB = 5.844240864e-08, FB = 1.562379023e-08, GB = 5.309217349e-15,
               HB = 5.957839843e-12, IB = 2.646656573e-13;
  return AB - BB * y + CB * pow(y, 2) - DB * pow(y, 3) + EB * pow(y, 4) - FB * pow(y, 5) +
         GB * pow(y, 6) - HB * pow(y, 7) + IB * pow(y, 8);
}

static double s1002_C(double y) {
  const double AC = 4.320221063e+03, BC = 1.038384026e+03, CC = 1.065501873e+02, DC = 6.051367875,
               EC = 2.054332446e-01, FC = 4.169739389e-03, GC = 4.687195829e-05,
               HC = 2.252755540e-07;
  return -AC - BC * y - CC * pow(y, 2) - DC * pow(y, 3) - EC * pow(y, 4) - FC * pow(y, 5) -
         GC * pow(y, 6) - HC * pow(y, 7);
}

static double s1002_A(double y) {
  return 1.364323640 - 0.066666667 * y;
}

/* Netter's constants of the circular and straight flange sections. */
static const double AH = 9.519259302, CH = 49.5, BH = 20.5;
static const double AG = 16.0, CG = 55.0, BG = 12.0;
static const double AF = 8.834924130, CF = 58.558326413, BF = 20.0;
static const double AE = 93.576667419, BE = 2.747477419;
static const double AD = 16.446, CD = 26.210665, BD = 13.0;
static const double Y_HG = -62.764705882, Y_GF = -49.662510381, Y_FE = -39.764473993,
                    Y_ED = -38.426669071, Y_DC = -35.0, Y_CB = -26.0, Y_BA = 32.15796;

static double ang(double cy, double cz, double y, double z) {
  return atan2(z - cz, y - cy);
}

/* The flange and running surface for flange height h, thickness e [mm]. */
static void s1002_build(sampler *s, double h, double e, double ds) {
  double dh = h - 28.0, d = 32.5 - e;
  int netter = fabs(dh) < 1e-12 && fabs(d) < 1e-12;
  /* H: back arc R20.5 from the vertical back face at y = -70 */
  double hy = -CH, hz = AH + dh;
  double gy = -CG, gz = AG + dh;     /* RI: tip arc on the back side */
  double ry = -CG - d, rz = AG + dh; /* RE: tip arc on the face side */
  /* H1: tangency of R20.5 and RI */
  double dy = gy - hy, dz = gz - hz, dl = hypot(dy, dz);
  double h1y = netter ? Y_HG : hy + BH * dy / dl, h1z = hz + BH * dz / dl;
  if (netter) {
    h1z = AH + sqrt(BH * BH - (Y_HG + CH) * (Y_HG + CH));
  }
  arc(s, hy, hz, BH, WR_PI, ang(hy, hz, h1y, h1z), ds);
  /* flange-face arc Rfa centre by tangency to RE and to the flange line E */
  double rfa = 20.0 + 0.75 * dh;
  double fy, fz;
  /* line E: z = -AE - BE (y + d)  <=>  BE y + z + AE + BE d = 0 */
  double nrm = sqrt(1.0 + BE * BE);
  if (netter) {
    fy = -CF;
    fz = AF;
  } else {
    /* Fm on the offset line BE y + z + AE + BE d = -rfa nrm, at distance rfa-12 from RE */
    double c0 = -(AE + BE * d) - rfa * nrm; /* z = c0 - BE y */
    /* |(y, c0 - BE y) - (ry, rz)| = rfa - 12 */
    double A = 1.0 + BE * BE, B = -2.0 * ry + 2.0 * BE * (rz - c0) * 1.0,
           C = ry * ry + (c0 - rz) * (c0 - rz) - (rfa - 12.0) * (rfa - 12.0);
    /* (y-ry)^2 + (c0 - BE y - rz)^2 = R^2 -> A y^2 + B y + C = 0 with B as above */
    B = -2.0 * ry - 2.0 * BE * (c0 - rz);
    double disc = sqrt(fmax(B * B - 4.0 * A * C, 0.0));
    double y1 = (-B - disc) / (2.0 * A), y2 = (-B + disc) / (2.0 * A);
    fy = fabs(y1 + CF + d) < fabs(y2 + CF + d) ? y1 : y2;
    fz = c0 - BE * fy;
  }
  /* G1 on Rfa toward RE; F1 the foot of Fm on line E */
  double vy = ry - fy, vz = rz - fz, vl = hypot(vy, vz);
  double g1y = fy + rfa * vy / vl, g1z = fz + rfa * vz / vl;
  double f1y, f1z;
  if (netter) {
    g1y = Y_GF;
    g1z = AF + sqrt(BF * BF - (Y_GF + CF) * (Y_GF + CF));
    f1y = Y_FE;
    f1z = -AE - BE * Y_FE;
  } else {
    double t = (BE * fy + fz + AE + BE * d) / (nrm * nrm);
    f1y = fy - BE * t;
    f1z = fz - t;
  }
  if (d > 0.0) {
    double sy = -CG - 0.5 * d, sz = gz + sqrt(BG * BG - 0.25 * d * d);
    arc(s, gy, gz, BG, ang(gy, gz, h1y, h1z), ang(gy, gz, sy, sz), ds);
    arc(s, ry, rz, BG, ang(ry, rz, sy, sz), ang(ry, rz, g1y, g1z), ds);
  } else {
    arc(s, gy, gz, BG, ang(gy, gz, h1y, h1z), ang(gy, gz, g1y, g1z), ds);
  }
  arc(s, fy, fz, rfa, ang(fy, fz, g1y, g1z), ang(fy, fz, f1y, f1z), ds);
  /* E: the flange line, to the root arc R13 */
  double e1y = Y_ED - d, e1z = -AE - BE * Y_ED;
  line(s, f1y, f1z, e1y, e1z, ds);
  double dmy = -CD - d, dmz = AD;
  double d1y = Y_DC - d, d1z = AD - sqrt(BD * BD - (Y_DC + CD) * (Y_DC + CD));
  arc(s, dmy, dmz, BD, ang(dmy, dmz, e1y, e1z), ang(dmy, dmz, d1y, d1z), ds);
  func(s, s1002_C, d, Y_DC - d, Y_CB - d, ds);
  if (d > 0.0) {
    func(s, s1002_B, d, Y_CB - d, -0.5 - d, ds);
    line(s, -0.5 - d, s1002_B(-0.5), 0.0, 0.0, ds);
    func(s, s1002_B, 0.0, 0.0, Y_BA, ds);
  } else {
    func(s, s1002_B, 0.0, Y_CB, Y_BA, ds);
  }
  func(s, s1002_A, 0.0, Y_BA, 60.0, ds);
}

/* --- rails (upright, y and z down in mm, origin at the crown top) ---------- */

typedef struct rail_def {
  double y300;       /* end of the R300 crown (> 0) */
  double c80y, c80z; /* R80 centre (gauge side, y < 0; z down) */
  double c13y, c13z; /* R13 centre */
  double side_depth; /* side line down to this depth */
} rail_def;

/* Side line of EN 13674-1 heads: slope 1:20, unit direction downward (gauge side). */
static const double SIDE_DY = -0.0499376, SIDE_DZ = 0.9987523;

static void rail_half(sampler *s, const rail_def *r, double ds, int gauge_side) {
  /* gauge side traced from the bottom of the side line up to the crown; the
   * field side is its mirror image traced from the crown down */
  double n_y = -SIDE_DZ, n_z = SIDE_DY; /* outward normal of the side line (toward -y) */
  double t13y = r->c13y + 13.0 * n_y, t13z = r->c13z + 13.0 * n_z;
  /* bottom of the side line */
  double L = (r->side_depth - t13z) / SIDE_DZ;
  double by = t13y + L * SIDE_DY, bz = r->side_depth;
  /* R80/R13 tangency point: on the line of centres, 80 from the R80 centre */
  double vy = r->c13y - r->c80y, vz = r->c13z - r->c80z, vl = hypot(vy, vz);
  double j13y = r->c80y + 80.0 * vy / vl, j13z = r->c80z + 80.0 * vz / vl;
  /* R300/R80 join */
  double jy = -r->y300, jz = 300.0 - sqrt(300.0 * 300.0 - r->y300 * r->y300);
  sampler tmp = {0};
  tmp.join = s->join;
  line(&tmp, by, bz, t13y, t13z, ds);
  double a0 = atan2(t13z - r->c13z, t13y - r->c13y), a1 = atan2(j13z - r->c13z, j13y - r->c13y);
  arc(&tmp, r->c13y, r->c13z, 13.0, a0, a1, ds);
  double b0 = atan2(j13z - r->c80z, j13y - r->c80y), b1 = atan2(jz - r->c80z, jy - r->c80y);
  arc(&tmp, r->c80y, r->c80z, 80.0, b0, b1, ds);
  double c0 = atan2(jz - 300.0, jy), c1 = -0.5 * WR_PI;
  arc(&tmp, 0.0, 300.0, 300.0, c0, c1, ds);
  if (gauge_side) {
    for (size_t i = 0; i < tmp.n; ++i) {
      put(s, tmp.y[i], tmp.z[i]);
    }
  } else {
    for (size_t i = tmp.n; i-- > 0;) {
      put(s, -tmp.y[i], tmp.z[i]);
    }
  }
  if (tmp.oom) {
    s->oom = 1;
  }
  free(tmp.y);
  free(tmp.z);
}

static void rail_60e1(rail_def *r) {
  r->y300 = 10.228;
  r->c80y = -7.5005366;
  r->c80z = 80.1278964;
  r->c13y = -23.0162196;
  r->c13z = 14.9491914;
  r->side_depth = 36.0297414;
}

static void rail_54e1(rail_def *r) {
  r->y300 = 10.012;
  r->c80y = -7.342133;
  r->c80z = 80.122550;
  r->c13y = -22.016278;
  r->c13z = 14.749241;
  r->side_depth = 30.0;
}

/* The benchmark variant: R300 to +-10.5, R80 tangent there, R13 tangent to R80
 * and to the 60E1 side line. */
static void rail_uic60_mb(rail_def *r) {
  rail_60e1(r);
  r->y300 = 10.5;
  double jy = -10.5, jz = 300.0 - sqrt(300.0 * 300.0 - 10.5 * 10.5);
  r->c80y = (220.0 / 300.0) * jy;
  r->c80z = 300.0 + (220.0 / 300.0) * (jz - 300.0);
  /* R13 centre: on the line through the 60E1 R13 centre parallel to the side
   * line (distance 13 from it), at distance 80 - 13 from the R80 centre */
  double qy = -23.0162196, qz = 14.9491914;
  double py = qy - r->c80y, pz = qz - r->c80z;
  double B = 2.0 * (py * SIDE_DY + pz * SIDE_DZ), C = py * py + pz * pz - 67.0 * 67.0;
  double disc = sqrt(fmax(B * B - 4.0 * C, 0.0));
  double t1 = (-B - disc) / 2.0, t2 = (-B + disc) / 2.0;
  double t = fabs(t1) < fabs(t2) ? t1 : t2;
  r->c13y = qy + t * SIDE_DY;
  r->c13z = qz + t * SIDE_DZ;
  r->side_depth = 37.5; /* the benchmark file's side lines end 37.5 mm below the crown */
}

wr_profile_kind wr_profile_standard_kind(const char *name) {
  if (strcmp(name, "S1002") == 0) {
    return WR_PROFILE_WHEEL;
  }
  if (strcmp(name, "60E1") == 0 || strcmp(name, "UIC60") == 0 || strcmp(name, "UIC60-MB") == 0 ||
      strcmp(name, "54E1") == 0) {
    return WR_PROFILE_RAIL;
  }
  return WR_PROFILE_UNKNOWN;
}

wr_status wr_profile_generate(const char *name, const wr_profile_gen *g, wr_profile **out,
                              wr_error *err) {
  *out = NULL;
  wr_profile_gen def;
  if (g == NULL) {
    wr_profile_gen_default(&def);
    g = &def;
  }
  if (!(g->ds >= WR_PROFILE_GEN_STEP_MIN && g->ds <= WR_PROFILE_GEN_STEP_MAX)) {
    return wr_error_set(err, WR_EDOM, NULL, 0, "sampling step must be in [%g, %g] mm",
                        WR_PROFILE_GEN_STEP_MIN * 1e3, WR_PROFILE_GEN_STEP_MAX * 1e3);
  }
  double ds = g->ds * 1e3;
  sampler s = {0};
  s.join = fmin(WR_GEN_JOIN_TOL, WR_GEN_JOIN_FRAC * ds);
  wr_profile_kind kind = wr_profile_standard_kind(name);
  char label[128];
  if (kind == WR_PROFILE_WHEEL) {
    double h = g->flange_height * 1e3, e = g->flange_thickness * 1e3;
    const double hmin = WR_S1002_FLANGE_HEIGHT_MIN * 1e3, hmax = WR_S1002_FLANGE_HEIGHT_MAX * 1e3;
    const double emin = WR_S1002_FLANGE_THICKNESS_MIN * 1e3,
                 emax = WR_S1002_FLANGE_THICKNESS_MAX * 1e3;
    if (!(h >= hmin - WR_GEN_RANGE_TOL && h <= hmax + WR_GEN_RANGE_TOL)) {
      return wr_error_set(err, WR_EDOM, NULL, 0,
                          "S1002 flange height %.4g mm outside EN 13715's %g ... %g mm", h, hmin,
                          hmax);
    }
    if (!(e >= emin - WR_GEN_RANGE_TOL && e <= emax + WR_GEN_RANGE_TOL)) {
      return wr_error_set(err, WR_EDOM, NULL, 0,
                          "S1002 flange thickness %.4g mm outside EN 13715's %g ... %g mm", e, emin,
                          emax);
    }
    s1002_build(&s, h, e, ds);
    snprintf(label, sizeof label, "S1002 h%.4g e%.4g", h, e);
  } else if (kind == WR_PROFILE_RAIL) {
    if (!(g->inclination >= 0.0 && g->inclination <= WR_PROFILE_GEN_INCLINATION_MAX)) {
      return wr_error_set(err, WR_EDOM, NULL, 0, "rail inclination must be in [0, %g]",
                          WR_PROFILE_GEN_INCLINATION_MAX);
    }
    rail_def r;
    if (strcmp(name, "54E1") == 0) {
      rail_54e1(&r);
    } else if (strcmp(name, "UIC60-MB") == 0) {
      rail_uic60_mb(&r);
    } else {
      rail_60e1(&r);
    }
    rail_half(&s, &r, ds, 1);
    rail_half(&s, &r, ds, 0);
    if (g->inclination > 0.0) {
      snprintf(label, sizeof label, "%s 1:%.4g", name, 1.0 / g->inclination);
    } else {
      snprintf(label, sizeof label, "%s upright", name);
    }
  } else {
    return wr_error_set(err, WR_EINVAL, NULL, 0,
                        "unknown standard profile \"%s\" (S1002, UIC60, UIC60-MB, 60E1, 54E1)",
                        name);
  }
  if (s.oom) {
    free(s.y);
    free(s.z);
    return wr_error_set(err, WR_ENOMEM, NULL, 0, "out of memory");
  }
  for (size_t i = 0; i < s.n; ++i) {
    s.y[i] *= 1e-3;
    s.z[i] *= 1e-3;
  }
  wr_profile *p = NULL;
  wr_profile_options opt;
  wr_profile_options_default(&opt);
  wr_status st = wr_profile_from_points(kind, s.y, s.z, s.n, &opt, NULL, NULL, &p, err);
  free(s.y);
  free(s.z);
  if (st != WR_OK) {
    return st;
  }
  if (kind == WR_PROFILE_RAIL && g->inclination > 0.0) {
    wr_profile *q;
    st = wr_profile_transform(p, atan(g->inclination), 0.0, 0.0, &q, err);
    wr_profile_free(p);
    if (st != WR_OK) {
      return st;
    }
    double ty, tz;
    wr_profile_highest(q, NULL, &ty, &tz);
    st = wr_profile_transform(q, 0.0, -ty, -tz, &p, err);
    wr_profile_free(q);
    if (st != WR_OK) {
      return st;
    }
  }
  wr_profile_set_name(p, label);
  *out = p;
  return WR_OK;
}
