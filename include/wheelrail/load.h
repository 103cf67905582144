/* wheelrail/load.h -- the loaded wheelset: normal contact of a wheelset under
 * its axle load, with the load shared between the wheels and between the
 * contact points of each wheel.
 *
 * Models (wr_normal_model):
 *   hertz           the rigid contact points, one per wheel (the initial contact
 *                   points); the two normal forces from the statics of the rigid
 *                   wheelset (vertical force and roll moment about the axle
 *                   centre); a Hertz ellipse at each.
 *   multi-hertz     every contact point whose gap the elastic approach closes
 *                   gets its own Hertz ellipse, with its own approach; the
 *                   wheelset's height and roll are solved so that the contact
 *                   forces carry the load in vertical-force and roll-moment
 *                   equilibrium (Pascal & Sauvage 1993; Piotrowski & Chollet 2005).
 *   semi-hertz, kik-piotrowski
 *                   the same load sharing with non-elliptic patches from the
 *                   undeformed gap, strip by strip (wheelrail/normal.h).
 * Equilibrium: the axle load W acts vertically at the axle centre; the
 * lateral displacement and yaw are prescribed (the forces holding them are
 * not balanced).  Residuals: W + sum N n_z and sum N ((Y - y) n_z - (Z - zc) n_y)
 * (the roll moment about the centre); Newton's method on (zc, roll) with the
 * patches' stiffnesses dN/d(approach), line search, to |residual| <= tol W.
 * Roll-moment equilibrium has no solution when a wheel touches only on a
 * steep flange (contact angle above ~60 deg for S1002/UIC60): the flange
 * force's line of action passes the axle centre on the side that rolls the
 * flanging wheel down, and only a tread contact on that same wheel could
 * balance it -- the wheelset held at y by a force at the axle centre would
 * roll over.  There (WR_LOAD_VERTICAL) the roll is kept at the rigid
 * contact's and only the vertical force is balanced: the kinematic
 * constraint that holds y takes the roll moment, reported as mx_residual.
 *
 *   wr_load *L;
 *   wr_load_alloc(g, &mat, &opt, &L);       // g: wr_geom with max_gap >= 1 mm
 *   wr_load_solve(L, y, yaw);
 *   for each side, k < wr_load_count(L, side): wr_load_patch(L, side, k) ...
 *   wr_load_free(L);
 * A wr_load owns scratch of about 1 MB and is not reentrant: one per thread. */
#ifndef WHEELRAIL_LOAD_H
#define WHEELRAIL_LOAD_H

#include "wheelrail/contact.h"
#include "wheelrail/geometry.h"
#include "wheelrail/normal.h"
#include "wheelrail/status.h"

typedef struct wr_load_options {
  wr_normal_model model; /* default WR_NORMAL_MULTI_HERTZ */
  double load;           /* vertical axle load at the axle centre [N]; default 20e3 */
  double tol;            /* equilibrium: |residuals| <= tol * load (moment: * 1 m); default 1e-9 */
  int max_iter;          /* Newton iterations; default 40 */
  double strip_width;    /* strips of the non-Hertzian models [m]; default 0.1e-3 */
  double strip_stop;     /* strips end where the gap exceeds this [m]; default 0.5e-3 */
  double strip_half_width; /* and at most this far from the contact point [m]; default 25e-3 */
  int hertz_nstrip;        /* strips across a Hertz ellipse in its patch; default 48 */
  double kp_epsilon;       /* Kik-Piotrowski penetration reduction; default 0.55 */
  double exact_element;    /* exact model (and exact creep on any model's patch): element
                              size of the uniform grid [m], 1e-6 .. 1e-2; default 0.2e-3 */
  int vertical_only;       /* 1: balance the vertical force only, the roll that of the rigid
                              contact (a wheelset whose roll is kinematic, as in the 2-DOF
                              dynamics model); default 0: vertical force and roll moment, and
                              vertical only where no roll-moment equilibrium exists (steep
                              flange contact; docs/manchester.md) */
  int equal_wheel_loads;   /* 1: each wheel carries half the load vertically, height and roll
                              solved for it (the suspension of a vehicle model takes the roll
                              moment: the 2-DOF dynamics wheelset); the split between a
                              wheel's tread and flange by elasticity; not with vertical_only
                              (WR_EDOM); default 0 */
  /* exact creep: rolling step dq of the steady-rolling slip (wr_exact_set_rolling_step),
   * exact_element/10 <= dq <= exact_element [m]; default 0: the element size (Kalker's
   * scheme) */
  double exact_rolling_step;
} wr_load_options;

void wr_load_options_default(wr_load_options *o);

typedef struct wr_load wr_load;

/* g must outlive L and have max_gap >= the largest elastic approach (1 mm is
 * ample): the rigid solve's secondary points are the candidates that the
 * approach can close.  m: wheel and rail material.  WR_EINVAL, WR_EDOM (an option out of
 * range), WR_EUNSUP (unknown model), WR_ENOMEM. */
wr_status wr_load_alloc(wr_geom *g, const wr_material *m, const wr_load_options *o, wr_load **out);
void wr_load_free(wr_load *L); /* NULL is a no-op */

/* Rigid contact at (y, yaw), then the loaded wheelset.  Returns WR_OK, WR_EDGE
 * (signal: a contact at the end of a profile's data), WR_NOCONTACT (a wheel
 * lifts: the load cannot be carried), WR_ENOCONV, WR_ENOTHERTZ (hertz and
 * multi-hertz where the curvatures allow no Hertz ellipse), WR_EDOM. */
wr_status wr_load_solve(wr_load *L, double y, double yaw);

/* The rigid contact (initial contact points) of the last solve. */
const wr_geom_state *wr_load_rigid(const wr_load *L);
/* The contact points at the loaded pose: index k matches the rigid state's
 * contact k; zc, roll, dz are the loaded wheelset's. */
const wr_geom_state *wr_load_state(const wr_load *L);
/* Number of contact points on a side (patches may be empty: fn = 0). */
int wr_load_count(const wr_load *L, int side);
/* Patch of contact k on side (in its contact-patch frame); NULL if out of range.
 * Its arrays are L's own (capacity WR_STRIPS_MAX, allocated by wr_load_alloc),
 * valid until the next solve or wr_load_free: keep one with wr_patch_copy
 * into storage of your own, not by copying the struct. */
const wr_patch *wr_load_patch(const wr_load *L, int side, int k);
/* The strips the non-Hertzian patch was computed from (NULL for Hertz); L's
 * storage, as for wr_load_patch (wr_strips_copy for a copy of your own). */
const wr_strips *wr_load_strips(const wr_load *L, int side, int k);
struct wr_exact;
/* Exact creep (wheelrail/exact.h) on the patches of the last solve is set up
 * in an explicit step, after wr_load_solve and before wr_rolling_solve with
 * WR_CREEP_EXACT: wr_load_exact_prepare gives every loaded contact its
 * boundary-element workspace holding the contact's normal pressure -- with the
 * exact model its own solution (already there); with the other models the
 * patch's pressure distribution (wr_patch_pressure) sampled at the element
 * centres of a grid of exact_element from wr_exact_grid_for_patch and scaled
 * to carry the patch's force exactly.  This is where the workspaces are
 * allocated or resized and their FFT plans made (reused from solve to solve
 * when the grid sizes repeat); with the exact model wr_load_solve itself
 * grids each patch's workspace from its first-stage patch.  Returns WR_OK,
 * or the worst error of a contact (WR_ENOMEM, the exact module's errors;
 * that contact's wr_load_exact returns it); WR_EINVAL (L NULL). */
wr_status wr_load_exact_prepare(wr_load *L);
/* The prepared workspace of contact k on side, for the exact tangential
 * problem (wr_exact_tang_solve): *warm is set to 1 when a tangential solution
 * of this solve is already in the workspace (a warm start), and marked for
 * the next call.  Does not allocate.  Returns WR_OK; WR_NOCONTACT (no loaded
 * patch, or a patch narrower than the elements); WR_EDOM (out of range);
 * WR_EINVAL (a loaded patch whose workspace wr_load_exact_prepare has not
 * prepared for this solve); the preparation's error of that contact.  The
 * workspace belongs to L. */
wr_status wr_load_exact(wr_load *L, int side, int k, struct wr_exact **ws, int *warm);
/* The workspace of contact k on side holding a tangential solution of the
 * last solve (wr_rolling_solve with exact creep), for reading its tractions;
 * NULL when there is none (or out of range). */
const struct wr_exact *wr_load_exact_solution(const wr_load *L, int side, int k);

/* Status of patch k (WR_OK, WR_NOCONTACT = not loaded, merged into another
 * patch or not touching, an error of the normal model). */
wr_status wr_load_patch_status(const wr_load *L, int side, int k);

typedef enum wr_load_balance {
  WR_LOAD_FULL = 0,     /* vertical force and roll moment balanced */
  WR_LOAD_VERTICAL = 1, /* vertical force only; roll from the rigid contact */
  WR_LOAD_WHEELS = 2    /* equal vertical wheel loads (equal_wheel_loads) */
} wr_load_balance;

typedef struct wr_load_info {
  double fz_residual;      /* W + sum of the vertical contact forces [N] */
  double mx_residual;      /* roll moment about the axle centre [N m]; WR_LOAD_WHEELS: right minus
                              left vertical wheel load [N] */
  int iterations;          /* Newton iterations on the linearised geometry */
  int outer;               /* exact geometry evaluations (re-linearisations) */
  double fy_total;         /* lateral force of the rails on the wheelset [N] */
  wr_load_balance balance; /* which equilibrium the solution satisfies */
  int blended;             /* WR_LOAD_WHEELS, Hertz patches: 1 if a wheel's load jumps over W/2
                              at a contact jump (the deepest point of a near-conformal flange
                              root contact jumping between root and flange face) and the
                              wheel's patches are the two sides' blended to carry W/2; its
                              count then includes the other side's patches (beyond the rigid
                              state's contacts) */
} wr_load_info;
void wr_load_get_info(const wr_load *L, wr_load_info *info);

#endif
