/* wheelrail/wrforce.h -- the wheel-rail force element of one wheelset: given
 * the wheelset's pose and velocities and each rail's pose and velocities, the
 * contact forces and moments on the wheelset and on each rail, with every
 * contact patch and its geometry.  What a vehicle model attaches to each of
 * its wheelsets (docs/wheelset.md).
 *
 * Built from the library's pieces: the rigid contact geometry
 * (wheelrail/geometry.h) gives the candidate contact points at the lateral
 * position and yaw; the loaded wheelset's normal models (wheelrail/load.h) load
 * each point's interpenetration at the given height and roll; the creepages
 * come from the relative velocity of wheel and rail material at each contact
 * (Kalker 1990 sec. 1.3; wheelrail/rolling.h for the prescribed motion of the
 * Manchester benchmark); a creep law (wheelrail/creep.h) gives the creep
 * forces.
 *
 * Two modes share one evaluation:
 *   pose given    wr_wrforce_set_pose: the wheelset's 6 degrees of freedom as
 *                 a body model integrates them (the normal forces follow from
 *                 the interpenetration: no equilibrium is imposed);
 *   load given    wr_wrforce_set_loaded: the loaded wheelset at (y, yaw) under
 *                 the options' axle load (height and roll from its equilibrium,
 *                 wr_load_solve), e.g. the quasi-static wheelset of the hunting
 *                 studies;
 * then wr_wrforce_eval with the velocities.  The normal problem depends on the
 * pose only: a caller that changes only the velocities calls _eval alone.
 * wr_wrforce_solve and wr_wrforce_solve_loaded do both steps.
 *
 * Frames and signs (SI, radians; ../shared/DESIGN.md): the track system, x
 * along the track in the direction of travel, y to the right, z down, origin
 * on the track centre line in the plane on top of both rails.  Forces on the
 * wheelset are those of the rails on the wheels (normal force along the
 * contact normal from rail into wheel, plus the creep forces); the moment is
 * about the wheelset's centre.  The forces on a rail are the opposite ones;
 * its moment is about the rail's reference point, the origin of its profile
 * (top of the head, wr_geom_rail_origin) displaced by the rail's pose, at the
 * wheelset's x.  Each normal force acts at its patch's pressure centroid, the
 * creep forces at the patch origin with the spin moment about the patch
 * normal.
 *
 *   wr_wrforce *F;
 *   wr_wrforce_options o;  wr_wrforce_options_default(&o);  // multi-Hertz + FASTSIM
 *   wr_wrforce_alloc(wheel, wheel, rail, rail, NULL, NULL, &mat, &o, &F, &err);
 *   wr_ws_pose p = {0.0, 2e-3, zc, 0.0, 0.0, 0.0};
 *   wr_ws_vel v = {{V, 0.0, 0.0}, {0.0, 0.0, 0.0}, V / r0};
 *   wr_wrforce_result r;
 *   wr_wrforce_solve(F, &p, &v, NULL, NULL, &r);
 *   wr_wrforce_free(F);
 * Set-up (wr_wrforce_alloc) allocates; the solves do not.  A wr_wrforce owns
 * its geometry and loaded-wheelset workspaces: one per thread. */
#ifndef WHEELRAIL_WRFORCE_H
#define WHEELRAIL_WRFORCE_H

#include "wheelrail/creep.h"
#include "wheelrail/geometry.h"
#include "wheelrail/load.h"
#include "wheelrail/status.h"

/* The wheelset's pose in the track system. */
typedef struct wr_ws_pose {
  double x, y, z; /* centre [m]; z of the unloaded wheelset resting on the rails at y = 0:
                     wr_geom_zc0 (about -r0); a larger z presses the wheels into the rails */
  double roll;    /* about x [rad] (right wheel down > 0) */
  double yaw;     /* about z [rad] (nose to the right > 0) */
  double pitch;   /* rotation about the axle [rad]: the wheels are round, the contact does
                     not depend on it (kept for the body's state) */
} wr_ws_pose;

/* The wheelset's velocities in the track system. */
typedef struct wr_ws_vel {
  double v[3]; /* velocity of the centre [m/s]; v[0] > 0 is the rolling speed */
  double w[3]; /* angular velocity of the wheelset's frame without the spin [rad/s]
                  (e.g. small angles: {roll rate, 0, yaw rate}) */
  double spin; /* angular velocity about the axle [rad/s], > 0 rolling forward
                  (free rolling at about v[0] / r0) */
} wr_ws_vel;

/* A rail's pose: wr_rail_pose of wheelrail/geometry.h (offsets of its
 * reference point from its nominal position [m] and roll [rad] about it; any
 * pose within WR_RAIL_MAX_SHIFT, WR_RAIL_MAX_ROLL).  The element places the
 * rails on its geometry (wr_geom_set_rails) before each normal problem; the
 * contact points, normals and angles of the result are in the track system,
 * the rail's reference point moves with its pose. */

/* A rail's velocities: of its reference point [m/s] and its roll rate [rad/s]
 * about it (any values: the rail material's velocity enters the creepages). */
typedef struct wr_rail_vel {
  double vy, vz, roll_rate;
} wr_rail_vel;

typedef struct wr_wrforce_options {
  /* the normal model and its options (wheelrail/load.h).  Pose given: model,
   * strip and Hertz options; load sizes the strips (the nominal axle load).
   * Load given: all of them.  Not the exact model (its grids follow each
   * patch: set-up inside the solve): WR_EUNSUP */
  wr_load_options normal;
  wr_creep_opts creep; /* tangential model (not exact: WR_EUNSUP); its pointers (FASTSIM
                          options, table) must outlive the element; default FASTSIM */
  double mu;           /* coefficient of friction; default 0.3 */
  double max_gap;      /* candidate contacts: secondary points of the rigid contact within
                          this gap [m] (>= the deepest interpenetration); default 1e-3 */
} wr_wrforce_options;

void wr_wrforce_options_default(wr_wrforce_options *o);

typedef struct wr_wrforce wr_wrforce;

/* Wheel and rail profiles of each side (the same may serve both), wheelset
 * and track parameters (NULL: the benchmark's), material, options (NULL: the
 * defaults).  Errors: WR_EINVAL (NULL), WR_EDOM (an option out of range),
 * WR_EUNSUP (exact normal or tangential model), WR_ENOMEM, the geometry's
 * errors (through err). */
wr_status wr_wrforce_alloc(const wr_profile *wheel_left, const wr_profile *wheel_right,
                           const wr_profile *rail_left, const wr_profile *rail_right,
                           const wr_wheelset_params *ws, const wr_track_params *tr,
                           const wr_material *mat, const wr_wrforce_options *o, wr_wrforce **out,
                           wr_error *err);
void wr_wrforce_free(wr_wrforce *F); /* NULL is a no-op */

/* The normal problem at the wheelset's pose p with the rails at rp[WR_LEFT],
 * rp[WR_RIGHT] (NULL: both at their nominal position).  Returns WR_OK; WR_EDGE
 * (signal: a contact at the end of a profile's data); WR_NOCONTACT (signal: no
 * rail under a wheel: no patches); WR_EDOM (non-finite input, a rail pose out
 * of range: wr_geom_set_rails); the normal model's errors.
 * A wheel above its rail simply has no loaded patch. */
wr_status wr_wrforce_set_pose(wr_wrforce *F, const wr_ws_pose *p, const wr_rail_pose *rp);

/* The normal problem of the loaded wheelset at lateral position y [m] and yaw
 * [rad] (x = 0, pitch = 0; height and roll from the equilibrium under the
 * options' axle load: wr_load_solve's statuses).  rp as for _set_pose. */
wr_status wr_wrforce_set_loaded(wr_wrforce *F, double y, double yaw, const wr_rail_pose *rp);

/* One contact patch of the result. */
typedef struct wr_wrforce_contact {
  wr_status status;       /* the patch's (WR_OK, WR_EDGE); WR_NOCONTACT: not loaded (the other
                             fields 0 except the geometry); a creep law's error */
  double fn;              /* normal force [N] */
  wr_creepage creep;      /* creepages at the patch origin */
  wr_creep_force f;       /* creep forces on the wheel in the patch frame [N], [N m] */
  double force[3];        /* force of the rail on the wheel, track frame: fn n + creep [N] */
  double point[3];        /* contact point (patch origin, on the rail), track frame [m] */
  double normal[3];       /* unit normal from rail into wheel, track frame */
  double angle;           /* contact angle [rad] (wheelrail/geometry.h) */
  double a, b;            /* semi-axes (bounding box of a non-elliptic patch) [m] */
  double area, p0;        /* contact area [m^2], maximum pressure [Pa] */
  double rolling_radius;  /* wheel radius at the contact [m] */
  double y_wheel, y_rail; /* the contact's lateral position in the wheel's and the rail's
                             profile coordinates [m] */
} wr_wrforce_contact;

typedef struct wr_wrforce_result {
  double force[3];          /* on the wheelset: sum of the contact forces [N] */
  double moment[3];         /* on the wheelset about its centre [N m] */
  double rail_force[2][3];  /* on each rail [N] */
  double rail_moment[2][3]; /* on each rail about its reference point [N m] */
  int n[2];                 /* contacts per side (loaded or not) */
  int loaded[2];            /* loaded patches per side */
  wr_wrforce_contact c[2][WR_GEOM_MAX_CONTACTS];
} wr_wrforce_result;

/* Creepages, creep forces and the resultants for the wheelset's velocities v
 * and the rails' rv[WR_LEFT], rv[WR_RIGHT] (NULL: at rest) on the normal
 * problem of the last _set_pose / _set_loaded.  Returns WR_OK, WR_EDGE (from
 * the normal problem), the worst creep law error, WR_EDOM (v[0] not > 0 or
 * non-finite input), WR_EINVAL (no normal problem set). */
wr_status wr_wrforce_eval(wr_wrforce *F, const wr_ws_vel *v, const wr_rail_vel *rv,
                          wr_wrforce_result *out);

/* _set_pose then _eval; _set_loaded then _eval (the first error of either). */
wr_status wr_wrforce_solve(wr_wrforce *F, const wr_ws_pose *p, const wr_ws_vel *v,
                           const wr_rail_pose *rp, const wr_rail_vel *rv, wr_wrforce_result *out);
wr_status wr_wrforce_solve_loaded(wr_wrforce *F, double y, double yaw, const wr_ws_vel *v,
                                  const wr_rail_pose *rp, const wr_rail_vel *rv,
                                  wr_wrforce_result *out);

/* The wheelset's pose of the last normal problem (the loaded mode's height and
 * roll), its contact points (the loaded wheelset's state, track system; its
 * rails field holds the rail poses) and full patches; the loaded wheelset and
 * the geometry the element solves with (owned by F: the geometry's rails are
 * the last normal problem's). */
const wr_ws_pose *wr_wrforce_pose(const wr_wrforce *F);
const wr_geom_state *wr_wrforce_state(const wr_wrforce *F);
const wr_patch *wr_wrforce_patch(const wr_wrforce *F, int side, int k);
wr_load *wr_wrforce_load(wr_wrforce *F);
wr_geom *wr_wrforce_geom(wr_wrforce *F);

#endif
