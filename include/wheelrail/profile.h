/* wheelrail/profile.h -- wheel and rail cross-section profiles.
 *
 * A profile is a plane curve (y, z) in its local coordinate system, SI units
 * (metres), parametrised by arc length s from its first point.  It is not a
 * function z(y): the wheel's flange back and the rail's gauge face may be steep
 * or overhanging.  The curve is a cubic spline through the points (GSL, natural
 * end conditions, on the chord-length parameter), evaluated with Hermite
 * segments so that evaluation is reentrant and does not allocate.
 *
 * Local conventions (Manchester benchmark, seed 001 sec. 6.3; docs/conventions.md):
 *   wheel: y = 0 on the tape circle, flange at y < 0, wheel back at y = -70 mm
 *          (by default); z = 0 on the surface at the tape circle, z positive
 *          toward the flange tip (radius increase, i.e. downward at the contact).
 *   rail:  y = 0, z = 0 at the highest point of the (inclined) rail; gauge side
 *          at y < 0; z positive downward.
 * One file serves both sides: the left wheel and rail are mirror images.
 * Points are stored oriented so that y increases from the first to the last
 * point (flange/gauge side first); the input order is reversed if needed.
 *
 * Usage:
 *   wr_profile *w;
 *   if (wr_profile_read("S1002.txt", WR_PROFILE_WHEEL, NULL, &w, &err) != WR_OK) ...
 *   wr_profile_point pt;  wr_profile_eval(w, s, &pt);
 *   wr_profile_free(w);
 */
#ifndef WHEELRAIL_PROFILE_H
#define WHEELRAIL_PROFILE_H

#include <stddef.h>

#include "wheelrail/status.h"

typedef enum wr_profile_kind {
  WR_PROFILE_UNKNOWN = 0, /* reader decides from the file (SIMPACK type, extension) */
  WR_PROFILE_WHEEL = 1,
  WR_PROFILE_RAIL = 2
} wr_profile_kind;

typedef struct wr_profile wr_profile;

/* Options of profile construction and validation. */
typedef struct wr_profile_options {
  size_t min_points;     /* fewer points is an error; default 10 */
  double duplicate_tol;  /* consecutive points closer than this are duplicates [m]; default 1e-9 */
  double reversal_angle; /* a turn between consecutive segments larger than this
                            is a reversed segment [rad]; default 3*pi/4 (135 deg) */
  double smooth;         /* smoothing of measured profiles: 0 interpolates the
                            points; > 0 fits a penalised cubic B-spline (P-spline,
                            Eilers & Marx 1996) with this weight of the squared
                            second differences relative to the data misfit [-] */
  double smooth_knot_spacing; /* knot spacing of the smoothing spline [m]; default 0.5e-3 */
} wr_profile_options;

/* Fill the defaults listed above. */
void wr_profile_options_default(wr_profile_options *opt);

/* Build a profile from n points (y[i], z[i]) [m] in the local convention.
 * `lines` (may be NULL) gives the source line of each point and `file` (may be
 * NULL) the source name, for error messages.  Validates: n >= min_points,
 * finite values, no duplicate consecutive points, no reversed segment, no
 * self-intersection.  Returns WR_EDOM (non-finite), WR_EPROFILE (geometry) or
 * WR_ENOMEM; err names the offending point. */
wr_status wr_profile_from_points(wr_profile_kind kind, const double *y, const double *z, size_t n,
                                 const wr_profile_options *opt, const char *file,
                                 const long *lines, wr_profile **out, wr_error *err);

/* Read a profile file.  The format follows the extension: .prw/.prr SIMPACK
 * profile (header flags mirror.y/mirror.z/shift/rotate/units applied), .ban/.whl
 * MiniProf (ColumnDef X,Y; X = -y), anything else a plain table "y_mm z_mm"
 * with '#' comments.  kind WR_PROFILE_UNKNOWN takes the kind from the file
 * (SIMPACK type, .whl = wheel, .ban = rail) or leaves it unknown.  Errors name
 * the file and line (WR_EIO, WR_EPARSE, WR_EDOM, WR_EPROFILE). */
wr_status wr_profile_read(const char *path, wr_profile_kind kind, const wr_profile_options *opt,
                          wr_profile **out, wr_error *err);

/* Write the points as a plain table (columns y_mm z_mm, '#' header naming the
 * profile), atomically (temporary file, then rename). */
wr_status wr_profile_write(const wr_profile *p, const char *path, wr_error *err);

/* Write as a SIMPACK .prw/.prr (by kind) or MiniProf .ban/.whl file, chosen by
 * the extension of path like wr_profile_read; plain otherwise. */
wr_status wr_profile_write_as(const wr_profile *p, const char *path, wr_error *err);

void wr_profile_free(wr_profile *p); /* NULL is a no-op */

/* A rigidly transformed copy: rotate the points by `angle` [rad] about the
 * origin (y' = y cos a + z sin a, z' = -y sin a + z cos a: a > 0 turns the
 * upward normal (-z) toward -y, the gauge side), then translate by (dy, dz) [m]. */
wr_status wr_profile_transform(const wr_profile *p, double angle, double dy, double dz,
                               wr_profile **out, wr_error *err);

/* Accessors.  The arrays have wr_profile_npoints() entries, in metres. */
size_t wr_profile_npoints(const wr_profile *p);
const double *wr_profile_ydata(const wr_profile *p);
const double *wr_profile_zdata(const wr_profile *p);
const double *wr_profile_sdata(const wr_profile *p); /* knot parameters, s[0] = 0 */
double wr_profile_length(const wr_profile *p);      /* parameter range [m] */
wr_profile_kind wr_profile_get_kind(const wr_profile *p);
const char *wr_profile_name(const wr_profile *p);
void wr_profile_set_name(wr_profile *p, const char *name);

/* Position, unit tangent and signed curvature at parameter s in [0, length].
 * kappa = (y' z'' - z' y'') / |r'|^3 [1/m]: positive when the curve turns from
 * +y toward +z.  For the y-increasing orientation a convex rail crown has
 * kappa > 0 and a convex wheel tread kappa < 0. */
typedef struct wr_profile_point {
  double s;      /* parameter [m] */
  double y, z;   /* position [m] */
  double ty, tz; /* unit tangent (direction of increasing s) */
  double kappa;  /* signed curvature [1/m] */
} wr_profile_point;

/* Returns WR_EDOM (and NaN fields) when s is outside [0, length]. Reentrant. */
wr_status wr_profile_eval(const wr_profile *p, double s, wr_profile_point *pt);

/* Index i of the segment [s_i, s_{i+1}] containing s (clamped to the ends). */
size_t wr_profile_segment(const wr_profile *p, double s);

/* The highest point: minimum of z over the spline [m]. */
wr_status wr_profile_highest(const wr_profile *p, double *s, double *y, double *z);

/* Intersections of the spline with the horizontal line z = zc: up to `max`
 * parameters written to s_out in increasing s, count in *n. */
wr_status wr_profile_cross_z(const wr_profile *p, double zc, double *s_out, size_t max, size_t *n);

/* Standard profiles generated from their published definitions
 * (coefficients: ../shared/data/profiles/SOURCES.md; docs/profiles.md). */
typedef struct wr_profile_gen {
  double flange_height;    /* S1002 h [m]; default 0.028 (EN 13715: 0.028 ... 0.032) */
  double flange_thickness; /* S1002 e [m]; default 0.0325 (EN 13715: 0.0285 ... 0.0325) */
  double inclination;      /* rail cant as a slope (1:40 -> 0.025), >= 0; default 1/40 */
  double ds;               /* sampling step along the curve [m]; default 0.2e-3 */
} wr_profile_gen;

void wr_profile_gen_default(wr_profile_gen *g);

/* name: "S1002" (EN 13715 wheel), "60E1" or "UIC60" (EN 13674-1 rail),
 * "UIC60-MB" (the Manchester benchmark variant: R300/R80 join at +-10.5 mm),
 * "54E1" (EN 13674-1).  Rails are inclined by g->inclination and put with the
 * highest point at the origin.  WR_EINVAL for an unknown name, WR_EDOM for
 * parameters outside the standard's range. */
wr_status wr_profile_generate(const char *name, const wr_profile_gen *g, wr_profile **out,
                              wr_error *err);

/* The kind a standard name generates (WR_PROFILE_UNKNOWN if not a standard name). */
wr_profile_kind wr_profile_standard_kind(const char *name);

#endif
