/* profile.c -- the profile object: construction, validation, cubic spline on
 * the chord-length parameter, evaluation, highest point and level crossings.
 *
 * Spline: GSL's natural cubic spline (gsl_interp_cspline) through (s_i, y_i)
 * and (s_i, z_i), with s the cumulative chord length.  The derivatives at the
 * knots are stored, and evaluation uses the cubic Hermite form on a segment,
 * which reproduces the spline exactly (a cubic is fixed by its end values and
 * end slopes) without GSL's mutable accelerator: evaluation is reentrant.
 *
 * Validation (wr_profile_validate_points): enough points, finite values, no
 * duplicate consecutive points, no turn between consecutive segments sharper
 * than opt->reversal_angle (a reversed segment: points out of order), and no
 * self-intersection: no two non-adjacent segments that cross or touch, no
 * segment folding back exactly onto its predecessor.  The intersection test
 * is a sweep over the segments sorted along the profile's wider axis, tested
 * in tests/profile/test_validate.c against an O(n^2) brute force.
 *
 * Queries (wr_profile_highest, wr_profile_cross_z) split each segment's cubic
 * at its critical points into monotone pieces, so they are exact for any
 * spline, not only near the knots. */
#include <float.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_poly.h>
#include <gsl/gsl_spline.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "profile/profile_internal.h"

/* A cubic needs 4 points; opt->min_points can only raise this. */
#define WR_PROFILE_MIN_POINTS 4

void wr_profile_options_default(wr_profile_options *opt) {
  opt->min_points = 10;
  opt->duplicate_tol = 1e-9;
  opt->reversal_angle = 0.75 * WR_PI;
  opt->smooth = 0.0;
  opt->smooth_knot_spacing = 0.5e-3;
}

wr_profile *wr_profile_new(size_t n) {
  wr_profile *p = calloc(1, sizeof *p);
  if (p == NULL) {
    return NULL;
  }
  double *blk = calloc(5 * n, sizeof *blk);
  if (blk == NULL) {
    free(p);
    return NULL;
  }
  p->n = n;
  p->y = blk;
  p->z = blk + n;
  p->s = blk + 2 * n;
  p->dy = blk + 3 * n;
  p->dz = blk + 4 * n;
  return p;
}

void wr_profile_free(wr_profile *p) {
  if (p == NULL) {
    return;
  }
  free(p->y); /* one block holds all arrays */
  for (size_t i = 0; i < p->nwarnings; ++i) {
    free(p->warnings[i]);
  }
  free(p->warnings);
  free(p);
}

size_t wr_profile_warning_count(const wr_profile *p) {
  return p ? p->nwarnings : 0;
}

const char *wr_profile_warning(const wr_profile *p, size_t i) {
  return p && i < p->nwarnings ? p->warnings[i] : NULL;
}

static long line_of(const long *lines, size_t i) {
  return lines ? lines[i] : 0;
}

/* Error about point i: names the file line when known, else the point number. */
static wr_status point_error(wr_error *err, wr_status s, const char *file, const long *lines,
                             size_t i, const char *what, double y, double z) {
  if (lines) {
    return wr_error_set(err, s, file, lines[i], "%s (point y=%.6g mm, z=%.6g mm)", what, y * 1e3,
                        z * 1e3);
  }
  return wr_error_set(err, s, file, 0, "%s at point %zu (y=%.6g mm, z=%.6g mm)", what, i + 1,
                      y * 1e3, z * 1e3);
}

/* Orientation of the triangle (a, b, c): > 0 counter-clockwise in (y, z). */
static double orient(double ay, double az, double by, double bz, double cy, double cz) {
  return (by - ay) * (cz - az) - (bz - az) * (cy - ay);
}

/* Is p, known to be collinear with [a, b], inside the segment's bounding box? */
static int on_segment(double ay, double az, double by, double bz, double py, double pz) {
  return fmin(ay, by) <= py && py <= fmax(ay, by) && fmin(az, bz) <= pz && pz <= fmax(az, bz);
}

/* Do the segments [P_i, P_i+1] and [P_j, P_j+1] (non-adjacent) intersect or
 * touch?  The classic orientation test (Cormen et al., Introduction to
 * Algorithms, sec. 33.1): a proper crossing has the end points of each
 * segment strictly on both sides of the other; a zero orientation is a touch
 * when the point lies on the other segment.  The orientations are exact in
 * sign for the collinear points that matter here (equal y on a vertical
 * flange back gives an exact 0 and the bounding-box test then decides). */
static int segments_intersect(const double *y, const double *z, size_t i, size_t j) {
  double o1 = orient(y[i], z[i], y[i + 1], z[i + 1], y[j], z[j]);
  double o2 = orient(y[i], z[i], y[i + 1], z[i + 1], y[j + 1], z[j + 1]);
  double o3 = orient(y[j], z[j], y[j + 1], z[j + 1], y[i], z[i]);
  double o4 = orient(y[j], z[j], y[j + 1], z[j + 1], y[i + 1], z[i + 1]);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) {
    return 1;
  }
  if (o1 == 0 && on_segment(y[i], z[i], y[i + 1], z[i + 1], y[j], z[j])) {
    return 1;
  }
  if (o2 == 0 && on_segment(y[i], z[i], y[i + 1], z[i + 1], y[j + 1], z[j + 1])) {
    return 1;
  }
  if (o3 == 0 && on_segment(y[j], z[j], y[j + 1], z[j + 1], y[i], z[i])) {
    return 1;
  }
  if (o4 == 0 && on_segment(y[j], z[j], y[j + 1], z[j + 1], y[i + 1], z[i + 1])) {
    return 1;
  }
  return 0;
}

/* Adjacent segments [P_i, P_i+1], [P_i+1, P_i+2] share P_i+1; they overlap
 * beyond it only when they fold back exactly onto each other (collinear and
 * opposite).  The reversal-angle test catches this for any reversal_angle < pi. */
static int adjacent_overlap(const double *y, const double *z, size_t i) {
  double o = orient(y[i], z[i], y[i + 1], z[i + 1], y[i + 2], z[i + 2]);
  double dot =
      (y[i + 1] - y[i]) * (y[i + 2] - y[i + 1]) + (z[i + 1] - z[i]) * (z[i + 2] - z[i + 1]);
  return o == 0 && dot < 0;
}

typedef struct seg_key {
  double lo, hi; /* extent of the segment along the sweep axis */
  size_t i;
} seg_key;

static int cmp_seg(const void *a, const void *b) {
  const seg_key *x = a, *y = b;
  if (x->lo != y->lo) {
    return (x->lo > y->lo) - (x->lo < y->lo);
  }
  return (x->i > y->i) - (x->i < y->i); /* deterministic order for equal keys */
}

/* First self-intersection of the polyline: the pair (i, j), i < j, of
 * intersecting segments with the smallest j (then i), found by a sweep:
 * the segments are sorted by the lower end of their extent along the axis in
 * which the polyline is widest, and only pairs whose extents overlap are
 * tested.  Returns 1 and the pair when there is an intersection, 0 if none,
 * -1 when out of memory.  The cost is O(n log n + k), k the number of pairs
 * with overlapping extents (a few per segment for a profile). */
static int find_self_intersection(const double *y, const double *z, size_t n, size_t *pi,
                                  size_t *pj) {
  size_t m = n - 1;
  int found = 0;
  size_t bi = 0, bj = 0;
  for (size_t i = 0; i + 2 < n; ++i) {
    if (adjacent_overlap(y, z, i)) {
      found = 1;
      bi = i;
      bj = i + 1;
      break;
    }
  }
  double ylo = y[0], yhi = y[0], zlo = z[0], zhi = z[0];
  for (size_t i = 1; i < n; ++i) {
    ylo = fmin(ylo, y[i]);
    yhi = fmax(yhi, y[i]);
    zlo = fmin(zlo, z[i]);
    zhi = fmax(zhi, z[i]);
  }
  const double *ax = (yhi - ylo >= zhi - zlo) ? y : z;
  seg_key *keys = malloc(m * sizeof *keys);
  if (keys == NULL) {
    return -1;
  }
  for (size_t i = 0; i < m; ++i) {
    keys[i].lo = fmin(ax[i], ax[i + 1]);
    keys[i].hi = fmax(ax[i], ax[i + 1]);
    keys[i].i = i;
  }
  qsort(keys, m, sizeof *keys, cmp_seg);
  for (size_t a = 0; a < m; ++a) {
    for (size_t b = a + 1; b < m && keys[b].lo <= keys[a].hi; ++b) {
      size_t i = keys[a].i, j = keys[b].i;
      if (i > j) {
        size_t t = i;
        i = j;
        j = t;
      }
      if (j == i + 1) {
        continue; /* adjacent segments share a point: handled above */
      }
      if (segments_intersect(y, z, i, j) && (!found || j < bj || (j == bj && i < bi))) {
        found = 1;
        bi = i;
        bj = j;
      }
    }
  }
  free(keys);
  *pi = bi;
  *pj = bj;
  return found;
}

wr_status wr_profile_validate_points(const double *y, const double *z, size_t n,
                                     const wr_profile_options *opt, const char *file,
                                     const long *lines, wr_error *err) {
  wr_profile_options def;
  if (opt == NULL) {
    wr_profile_options_default(&def);
    opt = &def;
  }
  if (!(opt->duplicate_tol >= 0.0) || !isfinite(opt->duplicate_tol)) {
    return wr_error_set(err, WR_EDOM, file, 0, "duplicate_tol must be finite and >= 0");
  }
  if (!(opt->reversal_angle > 0.0 && opt->reversal_angle <= WR_PI)) {
    return wr_error_set(err, WR_EDOM, file, 0, "reversal_angle must be in (0, pi]");
  }
  size_t need = opt->min_points < WR_PROFILE_MIN_POINTS ? WR_PROFILE_MIN_POINTS : opt->min_points;
  if (n < need) {
    return wr_error_set(err, WR_EPROFILE, file, n > 0 ? line_of(lines, n - 1) : 0,
                        "too few points: %zu (need at least %zu)", n, need);
  }
  for (size_t i = 0; i < n; ++i) {
    if (!isfinite(y[i]) || !isfinite(z[i])) {
      return point_error(err, WR_EDOM, file, lines, i, "non-finite coordinate", y[i], z[i]);
    }
  }
  for (size_t i = 0; i + 1 < n; ++i) {
    if (hypot(y[i + 1] - y[i], z[i + 1] - z[i]) <= opt->duplicate_tol) {
      return point_error(err, WR_EPROFILE, file, lines, i + 1,
                         "duplicate point (same as the previous one)", y[i + 1], z[i + 1]);
    }
  }
  /* A turn sharper than reversal_angle between consecutive segments: the
   * outline goes back on itself (points out of order).  Measured as the angle
   * between the segment directions, cos = a.b / (|a||b|); segments of zero
   * length (possible only with duplicate_tol = 0) are skipped. */
  double cmax = cos(opt->reversal_angle);
  for (size_t i = 0; i + 2 < n; ++i) {
    double ay = y[i + 1] - y[i], az = z[i + 1] - z[i];
    double by = y[i + 2] - y[i + 1], bz = z[i + 2] - z[i + 1];
    double la = hypot(ay, az), lb = hypot(by, bz);
    if (la == 0.0 || lb == 0.0) {
      continue;
    }
    double c = (ay * by + az * bz) / (la * lb);
    if (c < cmax) {
      return point_error(
          err, WR_EPROFILE, file, lines, i + 1,
          "reversed segment: the outline turns back on itself (points out of order?)", y[i + 1],
          z[i + 1]);
    }
  }
  size_t i, j;
  int r = find_self_intersection(y, z, n, &i, &j);
  if (r < 0) {
    return wr_error_set(err, WR_ENOMEM, file, 0, "out of memory");
  }
  if (r > 0) {
    char what[160];
    if (lines) {
      snprintf(what, sizeof what,
               "self-intersecting profile: the segment from line %ld to %ld crosses or touches "
               "the one from line %ld to %ld",
               lines[j], lines[j + 1], lines[i], lines[i + 1]);
    } else {
      snprintf(what, sizeof what,
               "self-intersecting profile: segment %zu-%zu crosses or touches segment %zu-%zu",
               j + 1, j + 2, i + 1, i + 2);
    }
    return point_error(err, WR_EPROFILE, file, lines, j, what, y[j], z[j]);
  }
  return WR_OK;
}

wr_status wr_profile_build_spline(wr_profile *p) {
  size_t n = p->n;
  p->s[0] = 0.0;
  for (size_t i = 1; i < n; ++i) {
    p->s[i] = p->s[i - 1] + hypot(p->y[i] - p->y[i - 1], p->z[i] - p->z[i - 1]);
  }
  gsl_interp *iy = gsl_interp_alloc(gsl_interp_cspline, n);
  gsl_interp *iz = gsl_interp_alloc(gsl_interp_cspline, n);
  wr_status st = WR_OK;
  if (iy == NULL || iz == NULL) {
    st = WR_ENOMEM;
  } else if (gsl_interp_init(iy, p->s, p->y, n) != GSL_SUCCESS ||
             gsl_interp_init(iz, p->s, p->z, n) != GSL_SUCCESS) {
    st = WR_EPROFILE;
  } else {
    gsl_interp_accel *acc = gsl_interp_accel_alloc();
    if (acc == NULL) {
      st = WR_ENOMEM;
    } else {
      for (size_t i = 0; i < n; ++i) {
        p->dy[i] = gsl_interp_eval_deriv(iy, p->s, p->y, p->s[i], acc);
        p->dz[i] = gsl_interp_eval_deriv(iz, p->s, p->z, p->s[i], acc);
      }
      gsl_interp_accel_free(acc);
    }
  }
  gsl_interp_free(iy);
  gsl_interp_free(iz);
  return st;
}

wr_status wr_profile_from_points(wr_profile_kind kind, const double *y, const double *z, size_t n,
                                 const wr_profile_options *opt, const char *file, const long *lines,
                                 wr_profile **out, wr_error *err) {
  *out = NULL;
  wr_profile_options def;
  if (opt == NULL) {
    wr_profile_options_default(&def);
    opt = &def;
  }
  if (!(opt->smooth >= 0.0) || !isfinite(opt->smooth)) {
    return wr_error_set(err, WR_EDOM, file, 0, "smoothing parameter must be finite and >= 0");
  }
  wr_status st = wr_profile_validate_points(y, z, n, opt, file, lines, err);
  if (st != WR_OK) {
    return st;
  }
  const double *py = y, *pz = z;
  double *sy = NULL, *sz = NULL;
  size_t m = n;
  if (opt->smooth > 0.0) {
    st = wr_profile_smooth_points(y, z, n, opt->smooth, opt->smooth_knot_spacing, &sy, &sz, &m);
    if (st != WR_OK) {
      if (st == WR_EDOM) {
        return wr_error_set(err, st, file, 0,
                            "profile smoothing failed: the fit is singular or a parameter is out "
                            "of range (smooth = 0 needs data in every knot interval; "
                            "smooth_knot_spacing must be > 0)");
      }
      return wr_error_set(err, st, file, 0, "profile smoothing failed: %s", wr_strerror(st));
    }
    py = sy;
    pz = sz;
    /* The fit keeps the order of the points but can still fold a sparse or
     * very noisy outline: check the smoothed points like the input.  Their
     * lines are those of the input points. */
    st = wr_profile_validate_points(py, pz, m, opt, file, m == n ? lines : NULL, err);
    if (st != WR_OK) {
      free(sy);
      free(sz);
      return st;
    }
  }
  wr_profile *p = wr_profile_new(m);
  if (p == NULL) {
    free(sy);
    free(sz);
    return wr_error_set(err, WR_ENOMEM, file, 0, "out of memory");
  }
  p->kind = kind;
  int reverse = py[0] > py[m - 1];
  for (size_t i = 0; i < m; ++i) {
    size_t k = reverse ? m - 1 - i : i;
    p->y[i] = py[k];
    p->z[i] = pz[k];
  }
  free(sy);
  free(sz);
  st = wr_profile_build_spline(p);
  if (st != WR_OK) {
    wr_profile_free(p);
    return wr_error_set(err, st, file, 0, "cannot build the profile spline");
  }
  if (file != NULL) {
    const char *base = strrchr(file, '/');
    wr_profile_set_name(p, base ? base + 1 : file);
  }
  *out = p;
  return WR_OK;
}

wr_status wr_profile_transform(const wr_profile *p, double angle, double dy, double dz,
                               wr_profile **out, wr_error *err) {
  *out = NULL;
  if (!isfinite(angle) || !isfinite(dy) || !isfinite(dz)) {
    return wr_error_set(err, WR_EDOM, NULL, 0, "non-finite transformation");
  }
  wr_profile *q = wr_profile_new(p->n);
  if (q == NULL) {
    return wr_error_set(err, WR_ENOMEM, NULL, 0, "out of memory");
  }
  double c = cos(angle), s = sin(angle);
  for (size_t i = 0; i < p->n; ++i) {
    q->y[i] = c * p->y[i] + s * p->z[i] + dy;
    q->z[i] = -s * p->y[i] + c * p->z[i] + dz;
  }
  q->kind = p->kind;
  memcpy(q->name, p->name, sizeof q->name);
  wr_status st = wr_profile_build_spline(q);
  if (st != WR_OK) {
    wr_profile_free(q);
    return wr_error_set(err, st, NULL, 0, "cannot build the profile spline");
  }
  *out = q;
  return WR_OK;
}

size_t wr_profile_npoints(const wr_profile *p) {
  return p->n;
}
const double *wr_profile_ydata(const wr_profile *p) {
  return p->y;
}
const double *wr_profile_zdata(const wr_profile *p) {
  return p->z;
}
const double *wr_profile_sdata(const wr_profile *p) {
  return p->s;
}
double wr_profile_length(const wr_profile *p) {
  return p->s[p->n - 1];
}
wr_profile_kind wr_profile_get_kind(const wr_profile *p) {
  return p->kind;
}
const char *wr_profile_name(const wr_profile *p) {
  return p->name;
}
void wr_profile_set_name(wr_profile *p, const char *name) {
  snprintf(p->name, sizeof p->name, "%s", name ? name : "");
}

size_t wr_profile_segment(const wr_profile *p, double s) {
  size_t lo = 0, hi = p->n - 1;
  if (!(s > p->s[0])) {
    return 0;
  }
  if (s >= p->s[hi]) {
    return hi - 1;
  }
  while (hi - lo > 1) {
    size_t mid = (lo + hi) / 2;
    if (p->s[mid] <= s) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo;
}

wr_status wr_profile_eval(const wr_profile *p, double s, wr_profile_point *pt) {
  if (!(s >= 0.0 && s <= p->s[p->n - 1])) {
    pt->s = pt->y = pt->z = pt->ty = pt->tz = pt->kappa = NAN;
    return WR_EDOM;
  }
  size_t i = wr_profile_segment(p, s);
  double y, z, y1, z1, y2, z2;
  wr_profile_eval_seg(p, i, s, &y, &z, &y1, &z1, &y2, &z2);
  double sp = hypot(y1, z1);
  pt->s = s;
  pt->y = y;
  pt->z = z;
  pt->ty = y1 / sp;
  pt->tz = z1 / sp;
  pt->kappa = (y1 * z2 - z1 * y2) / (sp * sp * sp);
  return WR_OK;
}

/* z on segment i is a cubic in t = (s - s_i)/h.  Its critical points split
 * [0, 1] into pieces on which z is monotone: a root of z - zc is bracketed by
 * the ends of exactly one piece, and the minimum of z is at a piece end.  So
 * both queries are exact (up to the bisection tolerance) for any spline,
 * including a level that grazes the curve between two knots. */
static size_t seg_pieces(const wr_profile *p, size_t i, double t[4]) {
  double h = p->s[i + 1] - p->s[i];
  double z0 = p->z[i], z1 = p->z[i + 1], m0 = h * p->dz[i], m1 = h * p->dz[i + 1];
  double c1 = m0, c2 = 3 * (z1 - z0) - 2 * m0 - m1, c3 = 2 * (z0 - z1) + m0 + m1;
  double r0, r1;
  int nr = gsl_poly_solve_quadratic(3 * c3, 2 * c2, c1, &r0, &r1); /* z'(t) = 0, r0 <= r1 */
  size_t k = 0;
  t[k++] = 0.0;
  if (nr > 0 && r0 > 0.0 && r0 < 1.0) {
    t[k++] = r0;
  }
  if (nr > 1 && r1 > r0 && r1 > 0.0 && r1 < 1.0) {
    t[k++] = r1;
  }
  t[k++] = 1.0;
  return k;
}

static double seg_z(const wr_profile *p, size_t i, double s) {
  double y, z, y1, z1, y2, z2;
  wr_profile_eval_seg(p, i, s, &y, &z, &y1, &z1, &y2, &z2);
  return z;
}

/* Parameter of piece end t of segment i (the knots exactly). */
static double seg_s(const wr_profile *p, size_t i, double t) {
  return t == 0.0 ? p->s[i] : t == 1.0 ? p->s[i + 1] : p->s[i] + t * (p->s[i + 1] - p->s[i]);
}

/* Roots of z - zc on segment i, appended to s_out in increasing s.  A root at
 * a knot is counted once: by the segment that ends there (or, for s = 0, by
 * the first segment). */
static size_t seg_roots(const wr_profile *p, size_t i, double zc, double *s_out, size_t max,
                        size_t n) {
  double t[4];
  size_t k = seg_pieces(p, i, t);
  double sa = p->s[i], fa = seg_z(p, i, sa) - zc;
  if (fa == 0.0 && i == 0 && n < max) {
    s_out[n++] = sa;
  }
  for (size_t j = 1; j < k; ++j) {
    double sb = seg_s(p, i, t[j]), fb = seg_z(p, i, sb) - zc;
    if (fb == 0.0) {
      if (n < max) {
        s_out[n++] = sb;
      }
    } else if (fa != 0.0 && (fa > 0) != (fb > 0)) {
      double lo = sa, hi = sb, flo = fa;
      for (int it = 0; it < 200 && hi - lo > 1e-15 * (1.0 + fabs(hi)); ++it) {
        double m = 0.5 * (lo + hi);
        if (m <= lo || m >= hi) {
          break;
        }
        double fm = seg_z(p, i, m) - zc;
        if (fm == 0.0) {
          lo = hi = m;
          break;
        }
        if ((fm > 0) == (flo > 0)) {
          lo = m;
          flo = fm;
        } else {
          hi = m;
        }
      }
      if (n < max) {
        s_out[n++] = 0.5 * (lo + hi);
      }
    }
    sa = sb;
    fa = fb;
  }
  return n;
}

wr_status wr_profile_cross_z(const wr_profile *p, double zc, double *s_out, size_t max, size_t *n) {
  *n = 0;
  if (!isfinite(zc)) {
    return WR_EDOM;
  }
  size_t k = 0;
  for (size_t i = 0; i + 1 < p->n; ++i) {
    k = seg_roots(p, i, zc, s_out, max, k);
  }
  *n = k;
  return WR_OK;
}

wr_status wr_profile_highest(const wr_profile *p, double *s_best, double *y_best, double *z_best) {
  /* The minimum of z over each segment is at a knot or at a critical point of
   * its cubic: all of them are visited, O(n). */
  double best_s = p->s[0], best_z = p->z[0];
  for (size_t i = 0; i + 1 < p->n; ++i) {
    double t[4];
    size_t k = seg_pieces(p, i, t);
    for (size_t j = 1; j < k; ++j) {
      double sj = seg_s(p, i, t[j]), zj = seg_z(p, i, sj);
      if (zj < best_z) {
        best_z = zj;
        best_s = sj;
      }
    }
  }
  wr_profile_point pt;
  wr_profile_eval(p, best_s, &pt);
  if (s_best) {
    *s_best = best_s;
  }
  if (y_best) {
    *y_best = pt.y;
  }
  if (z_best) {
    *z_best = pt.z;
  }
  return WR_OK;
}
