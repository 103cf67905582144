/* wheelrail/geometry.h -- rigid contact geometry of a wheelset on straight track.
 *
 * Given the wheelset's lateral displacement y and yaw angle psi (and each
 * rail's pose, wr_geom_set_rails), find the roll
 * angle and height at which both wheels touch their rails without penetration,
 * and every contact point on each wheel (tread, flange, concave throat,
 * two-point contact), in the Manchester benchmark's coordinate systems
 * ([MCB-Spec] sec. 6.3; docs/conventions.md).
 *
 * Method (docs/geometry.md): the wheel is a body of revolution and the rail a
 * prism along x, so at a contact point the wheel's surface normal has no x
 * component.  For each meridian point of the wheel profile that condition
 * fixes the angle theta on the wheel circle (sin theta = tan psi * N_q / N_r),
 * giving the wheel's "silhouette" seen along x: a plane curve with the lead or
 * lag x of each point (the contact locus; cf. [MontenegroCalcada2023] sec. 2.1).  The yaw is
 * exact in 3-D; the roll is a rotation about x, under which the silhouette is
 * rigid.  The rigid contact is the minimum of the vertical gap between the
 * silhouette and the rail's top envelope: a discrete scan at the profile knots
 * finds every local minimum (convex tread, flange, and the concave throat
 * between them alike), each is refined on the splines to the exact tangency
 * condition, and the roll is iterated (safeguarded Newton) until both wheels
 * touch.  Every local minimum whose gap is within max_gap is reported.
 *
 * Conventions (SI, radians):
 *   track: x in the direction of rolling, y to the right, z down; y = 0 on the
 *          track centre line, z = 0 on the plane resting on both rails.
 *   y      lateral displacement of the wheelset centre (> 0 to the right).
 *   yaw    rotation about z, positive clockwise seen from above (nose to the right).
 *   roll   rotation about x, positive clockwise looking forward (right side down).
 *   zc     height of the wheelset centre (z down); dz = zc - zc(y = 0, yaw = 0).
 *   local wheel/rail systems: right side right-handed, left side mirrored
 *          (y positive toward the field side on both): see wheelrail/profile.h.
 *   angle  contact angle: inclination of the tangent plane to the track plane,
 *          positive when the contact normal leans toward the track centre
 *          (coned tread on an inclined rail ~ +0.025, flange ~ +1.2 rad on
 *          either side).
 *   x      lead (> 0, ahead) of the contact point relative to the wheel centre.
 *   delta_r = r_left - r_right of the primary contacts.
 *
 * Lifecycle (FFTW-like: set up once, solve many times):
 *   wr_geom *g;
 *   wr_geom_alloc(wl, wr, rl, rr, NULL, NULL, NULL, &g, &err);
 *   wr_geom_state st;
 *   wr_geom_solve(g, 0.004, 0.0, &st);        // y = 4 mm, no yaw
 *   wr_geom_free(g);
 * A wr_geom caches the silhouette of the last yaw angle: one wr_geom per
 * thread.  The solve functions do not allocate. */
#ifndef WHEELRAIL_GEOMETRY_H
#define WHEELRAIL_GEOMETRY_H

#include "wheelrail/contact.h"
#include "wheelrail/profile.h"
#include "wheelrail/status.h"

enum { WR_LEFT = 0, WR_RIGHT = 1 };

typedef struct wr_wheelset_params {
  double flange_back_spacing; /* distance between the wheels' flange backs [m]; default 1.360 */
  double tape_radius;         /* rolling radius at the tape circle r0 [m]; default 0.460 */
  double tape_offset;         /* tape circle distance from the flange back [m]; default 0.070 */
} wr_wheelset_params;

typedef struct wr_track_params {
  double gauge;       /* distance between the gauge points [m]; default 1.435 */
  double gauge_depth; /* depth of the gauge points below the top of the rails [m]; default 0.014 */
  double rail_rotation; /* rotation applied to both rail profiles before placing
                           them [rad] (wr_profile_transform sense: > 0 cants the
                           head toward the track centre); default 0: rail files
                           are taken as already inclined, like the benchmark's */
} wr_track_params;

typedef struct wr_geom_options {
  double max_gap;  /* report secondary contacts whose vertical gap is <= max_gap [m]; default 0 */
  double env_step; /* grid of the rail's top envelope used by the scan [m]; default 0.02e-3 */
  double tol; /* tolerance of the contact conditions (gap equality, tangency) [m]; default 1e-11 */
  int max_iter; /* roll iterations; default 50 */
} wr_geom_options;

void wr_wheelset_params_default(wr_wheelset_params *w);
void wr_track_params_default(wr_track_params *t);
void wr_geom_options_default(wr_geom_options *o);

typedef struct wr_geom wr_geom;

/* The parameter ranges wr_geom_alloc accepts (open intervals unless noted) and
 * the poses the solves accept: one definition for the library and for callers
 * that validate their input first (the CLI). */
#define WR_GEOM_SPACING_MIN 0.5       /* flange-back spacing and gauge [m] */
#define WR_GEOM_SPACING_MAX 2.5       /* [m] */
#define WR_GEOM_RADIUS_MIN 0.1        /* tape-circle radius [m] */
#define WR_GEOM_RADIUS_MAX 2.0        /* [m] */
#define WR_GEOM_TAPE_OFFSET_MAX 0.3   /* tape-circle offset, [0, max) [m] */
#define WR_GEOM_GAUGE_DEPTH_MAX 0.05  /* gauge depth, [0, max) [m] */
#define WR_GEOM_RAIL_ROTATION_MAX 0.3 /* |rail_rotation| [rad] */
#define WR_GEOM_MAX_Y 0.2             /* |y| of wr_geom_solve [m] */
#define WR_GEOM_MAX_YAW 0.3           /* |yaw| of the solves [rad] */

/* The pose of one rail relative to its nominal placement by wr_geom_alloc
 * (gauge, gauge depth, rail_rotation), in the track system: the rail's
 * local origin (its nominal highest point) moves by (y, z) and the rail
 * turns by roll about the x axis through that origin.  For irregular or
 * flexible track: the track layer gives each rail's pose per time step.
 * A rolled rail is handled exactly by expressing the wheel relative to the
 * rail (the precomputed top envelope stays valid); gaps are then measured
 * along the rail's own z axis (the track's vertical turned by roll), which
 * changes no touching contact, only the size of a non-zero gap (by a
 * factor 1 + O(roll * slope)). */
typedef struct wr_rail_pose {
  double y;    /* lateral displacement [m], > 0 to the right (|y| < WR_RAIL_MAX_SHIFT) */
  double z;    /* vertical displacement [m], > 0 down (|z| < WR_RAIL_MAX_SHIFT) */
  double roll; /* rotation about x [rad], > 0 clockwise looking forward (right side
                  down) on either rail, as the wheelset's roll (|roll| < WR_RAIL_MAX_ROLL) */
} wr_rail_pose;

#define WR_RAIL_MAX_SHIFT 0.05 /* bound of a rail's displacement [m] */
#define WR_RAIL_MAX_ROLL 0.3   /* bound of a rail's roll [rad] */

/* Set up the wheelset on the track.  Profiles are in their local conventions
 * (wheelrail/profile.h); the same profile may be passed for both sides.  The
 * rails are moved so that their highest point is the local origin (the
 * benchmark's rail system), then placed so that the gauge points are `gauge`
 * apart.  The profiles are copied: the caller may free them afterwards.
 * NULL parameter structs take the defaults (the Manchester benchmark's).
 * Accepted (the WR_GEOM_* limits below): flange_back_spacing and gauge in
 * (0.5, 2.5) m, tape_radius in (0.1, 2) m, tape_offset in [0, 0.3) m,
 * gauge_depth in [0, 0.05) m, |rail_rotation| < 0.3 rad, env_step in
 * (0, 1e-3) m, tol > 0, max_iter >= 1, max_gap >= 0.
 * Errors: WR_EINVAL (a NULL profile or out, wrong profile kinds), WR_EDOM
 * (parameters), WR_EPROFILE (no gauge point at gauge_depth), WR_ENOMEM. */
wr_status wr_geom_alloc(const wr_profile *wheel_left, const wr_profile *wheel_right,
                        const wr_profile *rail_left, const wr_profile *rail_right,
                        const wr_wheelset_params *ws, const wr_track_params *tr,
                        const wr_geom_options *opt, wr_geom **out, wr_error *err);
void wr_geom_free(wr_geom *g); /* NULL is a no-op */

/* Place the rails (index WR_LEFT, WR_RIGHT) for the solves that follow
 * (wr_geom_solve, wr_geom_at_pose); rails == NULL puts both back at their
 * nominal places (the state after wr_geom_alloc).  Cheap (a few cos/sin, no
 * allocation): a time integration sets the rails under each wheelset before
 * each step.  Each wr_geom_state records the rail poses it was computed for,
 * and wr_geom_follow and wr_geom_strips use those, not the current ones.
 * Errors: WR_EINVAL (g NULL), WR_EDOM (a pose not finite or out of range:
 * then the rails are left as they were). */
wr_status wr_geom_set_rails(wr_geom *g, const wr_rail_pose rails[2]);

/* The current rail poses (as set by wr_geom_set_rails); nothing when g or
 * rails is NULL. */
void wr_geom_get_rails(const wr_geom *g, wr_rail_pose rails[2]);

#define WR_GEOM_MAX_CONTACTS 6

typedef struct wr_contact_point {
  double gap;     /* vertical gap at this point [m]: 0 at rigid contact, < 0 interpenetration
                     (along the rail's own z axis when it is rolled: wr_rail_pose) */
  double gap_n;   /* the same, measured along the contact normal [m] */
  double x;       /* lead of the contact point relative to the wheel centre [m] */
  double x_track; /* x in the track system (relative to the axle centre) [m] */
  double y_track, z_track; /* contact point on the rail in the track system [m] */
  double y_wheel, z_wheel; /* contact point in the wheel's local profile coordinates [m] */
  double y_rail, z_rail;   /* contact point in the rail's local coordinates [m] */
  double s_wheel, s_rail;  /* profile parameters of the points */
  double theta;            /* angular position on the wheel circle (0 = below the centre) [rad] */
  double angle;            /* contact angle [rad] (see the conventions above) */
  double rolling_radius;   /* wheel radius at the contact point [m] */
  double k_wheel_lat;      /* wheel profile curvature, convex > 0 [1/m] */
  double k_wheel_roll;     /* wheel curvature in the rolling direction, cos(gamma)/r [1/m] */
  double k_rail_lat;       /* rail profile curvature, convex > 0 [1/m] */
  double dgap_droll;       /* d gap / d roll at this point (fixed material point) [m/rad] */
  double ny, nz;           /* unit normal from rail into wheel in the track system */
} wr_contact_point;

/* Where a wheel's primary contact lies on its flange (wr_geom_state.flange),
 * from the wheel profile's flank facing the rail: its steepest point (the
 * maximum flange angle of Nadal's derailment limit), its tip and its apex
 * (the largest radius).  The zones are ordered: a larger one is further up. */
typedef enum wr_flange_zone {
  WR_FLANGE_NONE = 0,  /* tread, throat, or the flank up to its steepest point */
  WR_FLANGE_CLIMB = 1, /* past the steepest point: the contact angle falls as the wheel
                          climbs further, beyond the geometric derailment limit (S1002 on
                          UIC60 1:40 without yaw: from y = 7 mm, where the contact jumps
                          over the flank's steepest part) */
  WR_FLANGE_TIP = 2,   /* on the flange tip: the flange's top, inclined less than half its
                          steepest angle (S1002 on UIC60 1:40: from y = 14 mm; a wheelset
                          at y = 40 mm stands on it) */
  WR_FLANGE_OVER = 3   /* beyond the apex: the flange is over the rail head */
} wr_flange_zone;

typedef struct wr_geom_state {
  double y, yaw;  /* prescribed [m], [rad] */
  double roll;    /* [rad] */
  double zc, dz;  /* centre height and its change from the centred position [m] */
  double delta_r; /* r_left - r_right of the primary contacts [m] */
  int n[2];       /* contacts per side (index WR_LEFT, WR_RIGHT), primary first */
  wr_contact_point c[2][WR_GEOM_MAX_CONTACTS];
  int iterations;        /* roll iterations used */
  wr_rail_pose rails[2]; /* the rail poses of this state (wr_geom_set_rails) */
  int flange[2];         /* wr_flange_zone of each side's primary contact (0 without contact):
                            the status of a position beyond the derailment limit, while the
                            returned wr_status says whether the geometry is valid (it is) */
} wr_geom_state;

/* Rigid contact at lateral displacement y [m] (|y| < 0.2) and yaw [rad]
 * (|yaw| < 0.3), on the rails as placed by wr_geom_set_rails.  Returns WR_OK;
 * WR_EDGE (signal) when a contact lies on the last segment of a profile's
 * data; WR_NOCONTACT when a wheel has no rail under it; WR_ENOCONV; WR_EDOM;
 * WR_EINVAL (g or out NULL; every function here returns it for a NULL
 * handle or pointer argument). */
wr_status wr_geom_solve(wr_geom *g, double y, double yaw, wr_geom_state *out);

/* Contacts at a prescribed pose (zc, roll): every local minimum of the vertical
 * gap with gap <= max_gap (may be negative: interpenetration, for the elastic
 * models).  Same returns as wr_geom_solve. */
wr_status wr_geom_at_pose(wr_geom *g, double y, double yaw, double zc, double roll, double max_gap,
                          wr_geom_state *out);

/* The contacts of ref followed to the pose (zc, roll) at ref's y and yaw: each
 * is refined from its position in ref (no scan), so the numbering is kept; a
 * contact without a minimum near its old position gets gap = +inf.  Cheap
 * (about 1 us per contact): for load iterations.  Returns WR_OK, WR_EDGE or
 * WR_EDOM. */
wr_status wr_geom_follow(wr_geom *g, const wr_geom_state *ref, double zc, double roll,
                         wr_geom_state *out);

/* Undeformed normal gap around contact k on `side` at the pose in st, in the
 * contact-patch frame of that contact (wheelrail/contact.h): strips of width
 * du [m] across the rail, extending until the gap exceeds h_stop [m], the gap
 * passes a positive local maximum (the next contact's region), or half_width
 * [m] is reached; at most out->cap strips (out's storage: wr_strips_init, no
 * allocation here).  Returns WR_OK, WR_NOCONTACT (n = 0), WR_EDOM, WR_ERANGE
 * (the strips reach half_width or the capacity out->cap: the strips valid
 * but perhaps cut; out->cap < 1: n = 0). */
wr_status wr_geom_strips(const wr_geom *g, const wr_geom_state *st, int side, int k, double du,
                         double h_stop, double half_width, wr_strips *out);

/* The centre height of the centred wheelset (y = 0, yaw = 0) [m], and the
 * lateral position of each rail's local origin in the track system [m] (at
 * the nominal placement).  A NULL g or a side other than WR_LEFT, WR_RIGHT
 * gives NaN here and NULL from the profile getters. */
double wr_geom_zc0(const wr_geom *g);
double wr_geom_rail_origin(const wr_geom *g, int side);
double wr_geom_tape_radius(const wr_geom *g);

/* Local profiles as placed (rails re-origined at their highest point). */
const wr_profile *wr_geom_wheel(const wr_geom *g, int side);
const wr_profile *wr_geom_rail(const wr_geom *g, int side);

/* Equivalent conicity (EN 15302:2008+A1:2010) from a rolling radius
 * difference table: dr[i] = delta_r at y[i] (n points, y increasing, not
 * necessarily uniform) [m]; for each amplitude amp[k] [m]:
 *  WR_CONICITY_WAVELENGTH (the standard's definition, sec. 3): the conicity of
 *    the coned wheelset whose kinematic oscillation has the same wavelength,
 *    from the exact period of the nonlinear Klingel equation
 *    y'' = -(r_right - r_left)(y) / (2 r0 e0) with peak-to-peak 2 amp;
 *  WR_CONICITY_REGRESSION: half the slope of the least-squares straight line
 *    through delta_r over [-amp, amp] (the standard's linear regression method).
 * Returns WR_ERANGE when the table does not reach an amplitude's turning
 * points, WR_ENOCONV when the motion is not oscillatory (delta_r restoring
 * the wrong way) or the integration fails, WR_EDOM for bad input, WR_EINVAL
 * for a NULL array, WR_ENOMEM.  Outputs NaN on error.
 * GSL: the library checks GSL's return codes and leaves GSL's process-wide
 * error handler alone; the application turns GSL's default handler (which
 * aborts the process on any GSL error) off once, with
 * gsl_set_error_handler_off() at start-up, as the wheelrail CLI does. */
typedef enum wr_conicity_method {
  WR_CONICITY_WAVELENGTH = 0,
  WR_CONICITY_REGRESSION = 1
} wr_conicity_method;

wr_status wr_conicity(wr_conicity_method method, const double *y, const double *dr, size_t n,
                      const double *amp, size_t namp, double *tan_gamma_e);

#endif
