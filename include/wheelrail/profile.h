/* wheelrail/profile.h -- wheel and rail cross-section profiles.
 *
 * A profile is a plane curve (y, z) in its local coordinate system, SI units
 * (metres), parametrised by arc length s from its first point.  It is not a
 * function z(y): the wheel's flange back and the rail's gauge face may be steep
 * or overhanging.  The curve is a cubic spline through the points (GSL, natural
 * end conditions, on the chord-length parameter), evaluated with Hermite
 * segments so that evaluation is reentrant and does not allocate.
 *
 * Local conventions (Manchester benchmark, [MCB-Spec] sec. 6.3; docs/conventions.md):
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

/* Options of profile construction and validation (docs/profiles.md). */
typedef struct wr_profile_options {
  size_t min_points;          /* fewer points is an error; default 10 (4 at least in any case) */
  double duplicate_tol;       /* consecutive points closer than this are duplicates [m], >= 0;
                                 default 1e-9 */
  double reversal_angle;      /* a turn between consecutive segments larger than this
                                 is a reversed segment [rad], in (0, pi]; default 3*pi/4
                                 (135 deg; real profiles turn < 10 deg per point) */
  double smooth;              /* smoothing of measured profiles, lambda >= 0: 0 interpolates
                                 the points; > 0 fits a penalised cubic B-spline (P-spline,
                                 Eilers & Marx 1996) with this weight of the squared
                                 second differences of the coefficients relative to the
                                 data misfit [-].  With m points per knot interval h, the
                                 fit passes wavelengths longer than w_c = 2 pi h (lambda/m)^(1/4)
                                 (gain 1/2 at w_c): lambda = m (w_c / (2 pi h))^4.  Useful
                                 range up to ~1e6; default 0 */
  double smooth_knot_spacing; /* knot spacing h of the smoothing spline [m], > 0; default 0.5e-3 */
} wr_profile_options;

/* Fill the defaults listed above. */
void wr_profile_options_default(wr_profile_options *opt);

/* Build a profile from n points (y[i], z[i]) [m] in the local convention.
 * `lines` (may be NULL) gives the source line of each point and `file` (may be
 * NULL) the source name, for error messages.  Validates: n >= min_points,
 * finite values, no duplicate consecutive points, no reversed segment, no
 * self-intersection (crossing, touching, fold-back); smoothed points are
 * validated again.  The points may come in either y order (stored
 * y-increasing).  Returns WR_EDOM (non-finite value, option out of range, or
 * a singular smoothing fit), WR_EPROFILE (geometry) or WR_ENOMEM; err names
 * the offending point (its line when `lines` is given). */
wr_status wr_profile_from_points(wr_profile_kind kind, const double *y, const double *z, size_t n,
                                 const wr_profile_options *opt, const char *file, const long *lines,
                                 wr_profile **out, wr_error *err);

/* Read a profile file (docs/profiles.md has the exact rules).  The format
 * follows the extension: .prw/.prr SIMPACK profile (processing flags
 * point.dist.min, shift, rotate, bounds, mirror, inversion, units applied in
 * SIMPACK's numbered order; approx.smooth and weights not applied), .ban/.whl
 * MiniProf (ColumnDef=X,Y; y = -X, z = Y, checked for rails, assumed for
 * wheels; XYPoints must match; non-zero offsets refused), anything else a
 * plain table of exactly two numbers "y_mm z_mm" per line with '#' comments.
 * CRLF and a UTF-8 BOM are accepted.  The points are not moved: the file must
 * be in the local convention above.  kind WR_PROFILE_UNKNOWN takes the kind
 * from the file (SIMPACK header type, else .prw/.whl = wheel, .prr/.ban =
 * rail) or leaves it unknown; a kind that contradicts the SIMPACK header type
 * is WR_EINVAL.  Errors name the file and line: WR_EIO (cannot open/read),
 * WR_EPARSE (malformed text), WR_EDOM (non-finite number), WR_EPROFILE (no or
 * too few points, bad geometry), WR_EUNSUP (MiniProf variant not supported).
 * On error *out is NULL. */
wr_status wr_profile_read(const char *path, wr_profile_kind kind, const wr_profile_options *opt,
                          wr_profile **out, wr_error *err);

/* The same for n bytes of file content at buf (need not be NUL-terminated;
 * not modified): name (not NULL) stands for the path, its extension choosing
 * the format and the kind, and names the text in err. */
wr_status wr_profile_read_mem(const char *name, const void *buf, size_t n, wr_profile_kind kind,
                              const wr_profile_options *opt, wr_profile **out, wr_error *err);

/* Does p look like a `kind` profile (WR_PROFILE_UNKNOWN: p's own kind; only
 * the extent is checked when that is unknown too) in the local convention?
 * Extent 20 ... 400 mm in y (a file in metres, or SIMPACK units.len.f = 1
 * with mm data, fails); a wheel's flange tip (largest z) inside the data and
 * at y < 0 (an upside-down or mirrored wheel, or a rail, fails); a rail's
 * highest point (smallest z) inside the data and within 25 mm of the origin
 * (a wheel given as a rail, an upside-down rail fails).  WR_OK, or
 * WR_EPROFILE with err (file = `file`, may be NULL) saying what looks wrong;
 * WR_EINVAL for NULL.  Readers do not call it: programs decide (the CLI
 * checks every profile file and has an option to skip it). */
wr_status wr_profile_check_plausible(const wr_profile *p, wr_profile_kind kind, const char *file,
                                     wr_error *err);

/* Write the points as a plain table (columns y_mm z_mm, 10 significant
 * digits, '#' header naming the kind and the profile), atomically (temporary
 * file, then rename): on failure (WR_EIO) the previous file is untouched and
 * no temporary is left.  Reading the file back gives the same points to the
 * printed precision. */
wr_status wr_profile_write(const wr_profile *p, const char *path, wr_error *err);

/* Write as a SIMPACK .prw/.prr (neutral flags, header type from the kind) or
 * MiniProf .ban/.whl file (X = -y), chosen by the extension of path like
 * wr_profile_read; plain otherwise.  The extension must fit the kind (.prw,
 * .whl wheel; .prr, .ban rail): WR_EINVAL otherwise; a profile of unknown
 * kind takes the extension's.  Atomic like wr_profile_write. */
wr_status wr_profile_write_as(const wr_profile *p, const char *path, wr_error *err);

void wr_profile_free(wr_profile *p); /* NULL is a no-op */

/* What the reader noticed but accepted, e.g. a SIMPACK key it does not know
 * (ignored): each warning is "file:line: text", i < wr_profile_warning_count
 * (at most WR_PROFILE_MAX_WARNINGS, the last one then says how many more).
 * The library never prints: a program shows them.  Profiles that were not
 * read from a file (generated, transformed) have none; NULL for i out of
 * range. */
#define WR_PROFILE_MAX_WARNINGS 20
size_t wr_profile_warning_count(const wr_profile *p);
const char *wr_profile_warning(const wr_profile *p, size_t i);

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
double wr_profile_length(const wr_profile *p);       /* parameter range [m] */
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

/* The highest point: minimum of z over the spline [m] (exact: each segment's
 * cubic is examined at its critical points).  Any output may be NULL. */
wr_status wr_profile_highest(const wr_profile *p, double *s, double *y, double *z);

/* Intersections of the spline with the horizontal line z = zc: up to `max`
 * parameters written to s_out in increasing s, count in *n (each segment's
 * cubic is split into monotone pieces, so a level grazing the curve between
 * knots is found; a crossing at a knot is counted once).  WR_EDOM for a
 * non-finite zc. */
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

/* The values wr_profile_generate accepts (closed intervals): one definition for
 * the library and for callers that validate their input first (the CLI). */
#define WR_S1002_FLANGE_HEIGHT_MIN 0.028     /* EN 13715 [m] */
#define WR_S1002_FLANGE_HEIGHT_MAX 0.032     /* [m] */
#define WR_S1002_FLANGE_THICKNESS_MIN 0.0285 /* EN 13715 [m] */
#define WR_S1002_FLANGE_THICKNESS_MAX 0.0325 /* [m] */
/* the smallest sampling step [m]: a quarter of it (the generator's join tolerance) stays above
 * the 1.2e-4 mm mismatch of Netter's sections */
#define WR_PROFILE_GEN_STEP_MIN 1e-6
#define WR_PROFILE_GEN_STEP_MAX 5e-3       /* [m] */
#define WR_PROFILE_GEN_INCLINATION_MAX 0.2 /* rail cant, from 0 (upright) [-] */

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
