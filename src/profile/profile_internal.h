/* profile/profile_internal.h -- the profile object, shared with the geometry
 * layer for its hot loops (not public). */
#ifndef WR_PROFILE_INTERNAL_H
#define WR_PROFILE_INTERNAL_H

#include "wheelrail/profile.h"

struct wr_profile {
  wr_profile_kind kind;
  size_t n;
  double *y, *z;   /* knots [m], oriented with y[0] < y[n-1] */
  double *s;       /* chord-length parameter at the knots, s[0] = 0 [m] */
  double *dy, *dz; /* spline derivatives d/ds at the knots (Hermite form) */
  char name[128];
  char **warnings; /* the reader's warnings (malloc'd strings), NULL when none */
  size_t nwarnings;
};

/* Allocate the arrays for n points (fields zeroed). NULL on failure. */
wr_profile *wr_profile_new(size_t n);

/* Compute s, dy, dz from y, z (natural cubic spline, GSL).  WR_ENOMEM or
 * WR_EPROFILE when the spline cannot be built. */
wr_status wr_profile_build_spline(wr_profile *p);

/* Evaluate on a known segment i (no search): position and first derivative
 * with respect to s (the cheap form for Newton iterations). */
static inline void wr_profile_eval_seg1(const wr_profile *p, size_t i, double s, double *y,
                                        double *z, double *y1, double *z1) {
  double h = p->s[i + 1] - p->s[i];
  double t = (s - p->s[i]) / h;
  double ya = p->y[i], yb = p->y[i + 1], za = p->z[i], zb = p->z[i + 1];
  double ma = h * p->dy[i], mb = h * p->dy[i + 1], na = h * p->dz[i], nb = h * p->dz[i + 1];
  /* cubic in Hermite form as a0 + t (a1 + t (a2 + t a3)) */
  double dyv = yb - ya, dzv = zb - za;
  double ay2 = 3.0 * dyv - 2.0 * ma - mb, ay3 = -2.0 * dyv + ma + mb;
  double az2 = 3.0 * dzv - 2.0 * na - nb, az3 = -2.0 * dzv + na + nb;
  *y = ya + t * (ma + t * (ay2 + t * ay3));
  *z = za + t * (na + t * (az2 + t * az3));
  *y1 = (ma + t * (2.0 * ay2 + 3.0 * t * ay3)) / h;
  *z1 = (na + t * (2.0 * az2 + 3.0 * t * az3)) / h;
}

/* Evaluate on a known segment i (no search): position, first and second
 * derivatives with respect to s. */
static inline void wr_profile_eval_seg(const wr_profile *p, size_t i, double s, double *y,
                                       double *z, double *y1, double *z1, double *y2, double *z2) {
  double h = p->s[i + 1] - p->s[i];
  double t = (s - p->s[i]) / h;
  double t2 = t * t, t3 = t2 * t;
  double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
  double d00 = 6 * t2 - 6 * t, d10 = 3 * t2 - 4 * t + 1, d01 = -6 * t2 + 6 * t,
         d11 = 3 * t2 - 2 * t;
  double e00 = 12 * t - 6, e10 = 6 * t - 4, e01 = -12 * t + 6, e11 = 6 * t - 2;
  double ya = p->y[i], yb = p->y[i + 1], za = p->z[i], zb = p->z[i + 1];
  double ma = h * p->dy[i], mb = h * p->dy[i + 1], na = h * p->dz[i], nb = h * p->dz[i + 1];
  *y = h00 * ya + h10 * ma + h01 * yb + h11 * mb;
  *z = h00 * za + h10 * na + h01 * zb + h11 * nb;
  *y1 = (d00 * ya + d10 * ma + d01 * yb + d11 * mb) / h;
  *z1 = (d00 * za + d10 * na + d01 * zb + d11 * nb) / h;
  *y2 = (e00 * ya + e10 * ma + e01 * yb + e11 * mb) / (h * h);
  *z2 = (e00 * za + e10 * na + e01 * zb + e11 * nb) / (h * h);
}

/* Segment containing s, trying the hint and its neighbours before the binary
 * search (hot loops evaluate near the previous point). */
static inline size_t wr_profile_segment_near(const wr_profile *p, double s, size_t hint) {
  if (hint + 1 < p->n) {
    if (p->s[hint] <= s && s <= p->s[hint + 1]) {
      return hint;
    }
    if (hint + 2 < p->n && p->s[hint + 1] <= s && s <= p->s[hint + 2]) {
      return hint + 1;
    }
    if (hint > 0 && p->s[hint - 1] <= s && s <= p->s[hint]) {
      return hint - 1;
    }
  }
  return wr_profile_segment(p, s);
}

/* Validate points (finite, count, duplicates, reversals, self-intersection);
 * on failure fill err naming the point (lines[i] when given). */
wr_status wr_profile_validate_points(const double *y, const double *z, size_t n,
                                     const wr_profile_options *opt, const char *file,
                                     const long *lines, wr_error *err);

/* P-spline smoothing of the points in place (profile/smooth.c). */
wr_status wr_profile_smooth_points(const double *y, const double *z, size_t n, double lambda,
                                   double knot_spacing, double **y_out, double **z_out,
                                   size_t *n_out);

#endif
