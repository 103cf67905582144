/* wheelset/load_internal.h -- the loaded wheelset's state (private to the
 * wr_load sources of src/wheelset/: load.c the handle and its dispatch,
 * load_contacts.c the contact forces at a pose, load_statics.c the rigid
 * statics of the Hertz model, load_newton.c the equilibrium by Newton's
 * method, load_wheels.c the equal wheel loads' search and blend,
 * load_exact.c Kalker's exact patches and workspaces).
 *
 * One wr_load_slot per contact (side k, index j of the rigid search's
 * contact points): everything the solve keeps about that contact.  A solve
 * stage (wr_load_stage) says which normal model and equilibrium tolerance
 * the iterations use: the exact model's first stage is the semi-Hertzian one
 * with the options' tolerance, its second the exact one with a tolerance
 * no tighter than its iterative solutions; the options stay as given. */
#ifndef WR_WHEELSET_LOAD_INTERNAL_H
#define WR_WHEELSET_LOAD_INTERNAL_H

#include "wheelrail/exact.h"
#include "wheelrail/hertz.h"
#include "wheelrail/load.h"
#include "wheelrail/normal.h"

/* ---- named limits of the algorithms (docs/manchester.md, load.h) ---- */

/* strips: resampled when the pose moved more than this from their sampling
 * pose [m, rad], and at the solution when more than WR_LOAD_RESAMPLE_FINAL
 * (moved strips are then exact to 0.5 kappa d^2 < 1e-9 m) */
#define WR_LOAD_RESAMPLE 30e-6
#define WR_LOAD_RESAMPLE_FINAL 5e-6
/* strips reach where the gap is this many expected Hertz approaches; the
 * factor grows by itself while a patch reaches the end of its strips, at
 * most WR_LOAD_STRIP_WIDENINGS times */
#define WR_LOAD_STOP_FACTOR 2.5
#define WR_LOAD_STRIP_WIDENINGS 3
/* strip width: the Hertz half-width b over this, at least WR_LOAD_STRIP_MIN_WIDTH
 * [m]; the stop at least WR_LOAD_STRIP_MIN_STOP [m]; coarser by
 * WR_LOAD_STRIP_COARSEN at most WR_LOAD_STRIP_COARSENINGS times when more than
 * WR_STRIPS_MAX strips would be needed */
#define WR_LOAD_STRIPS_PER_B 15.0
#define WR_LOAD_STRIP_MIN_WIDTH 0.01e-3
#define WR_LOAD_STRIP_MIN_STOP 0.02e-3
#define WR_LOAD_STRIP_COARSEN 1.5
#define WR_LOAD_STRIP_COARSENINGS 8
/* the contact angle's cosine in the expected approach, at least this (steep
 * flanges) */
#define WR_LOAD_MIN_COS 0.2
/* Hertz shapes kept while B/A is within this of the cached shape's (the shape
 * is then exact to ~1e-11: its sensitivity to the ratio is below 1) */
#define WR_LOAD_SHAPE_RTOL 1e-10
/* two points followed onto the same minimum: arc lengths within this [m] */
#define WR_LOAD_SAME_POINT 1e-7
/* the starting approach when no contact gives one [m] */
#define WR_LOAD_START_DZ 5e-5
/* Newton: the roll step toward an unloaded wheel is the starting approach
 * over this lever [m]; at most WR_LOAD_LINE_SEARCH step halvings; a wheel
 * unloaded for more than WR_LOAD_UNLOADED_ITERS iterations ends full
 * balance; at most WR_LOAD_OUTER re-linearisations and WR_LOAD_FINAL_RESAMPLES
 * resamplings at the solution */
#define WR_LOAD_ROLL_LEVER 0.75
#define WR_LOAD_LINE_SEARCH 30
#define WR_LOAD_UNLOADED_ITERS 4
#define WR_LOAD_OUTER 12
#define WR_LOAD_FINAL_RESAMPLES 6
/* lever of the equal-wheel-loads residual (left minus right load) [m] */
#define WR_LOAD_WHEELS_LEVER 1.0

/* the workspaces of the exact model and of exact creep: grid margins (first
 * stage's patch; a patch that reached the grid boundary: margin * 2 + 0.3;
 * another model's patch for exact creep), padding elements, at most
 * WR_LOAD_EXACT_WIDENINGS wider grids, the equilibrium tolerance of the
 * exact stage at least WR_LOAD_EXACT_TOL, the normal solves' tolerance
 * ladder along a position's iterations, the approach change below which the
 * secant stiffness is kept [m] */
#define WR_LOAD_EXACT_MARGIN 0.15
#define WR_LOAD_EXACT_WIDEN_FACTOR 2.0
#define WR_LOAD_EXACT_WIDEN_ADD 0.3
#define WR_LOAD_EXACT_CREEP_MARGIN 0.05
#define WR_LOAD_EXACT_PAD 3
#define WR_LOAD_EXACT_WIDENINGS 4
#define WR_LOAD_EXACT_TOL 1e-7
#define WR_LOAD_EXACT_TOL_FIRST 1e-5
#define WR_LOAD_EXACT_TOL_SECOND 1e-7
#define WR_LOAD_EXACT_TOL_LAST 1e-9
#define WR_LOAD_EXACT_SECANT_MIN 1e-8

/* equal wheel loads' search (load_wheels.c): the wheels' roll rates must
 * differ by this [m/rad]; the root's tolerance is this fraction of tol W;
 * a wheel beside a jump is balanced to WR_LOAD_WHEELS_BESIDE W; the first
 * bracket is WR_LOAD_WHEELS_STEP of the approach, at least
 * WR_LOAD_WHEELS_MIN_STEP [m], doubled at most WR_LOAD_WHEELS_BRACKET times;
 * at most WR_LOAD_WHEELS_ILLINOIS regula falsi steps and WR_LOAD_WHEELS_SWEEPS
 * Gauss-Seidel sweeps; a jump is a bracket below WR_LOAD_JUMP_WIDTH [m] whose
 * ends' loads differ by more than WR_LOAD_JUMP_LOAD W (a Hertz contact
 * changes by ~2 N over 1 nm), located again within +- WR_LOAD_JUMP_SEARCH
 * [m]; the approach's resolution is WR_LOAD_WHEELS_RES relative (at least
 * 1 mm); a blended solution is in equilibrium to WR_LOAD_BLEND_TOL W */
#define WR_LOAD_WHEELS_RATES 0.1
#define WR_LOAD_WHEELS_TOL 0.25
#define WR_LOAD_WHEELS_BESIDE 1e-6
#define WR_LOAD_WHEELS_STEP 0.05
#define WR_LOAD_WHEELS_MIN_STEP 1e-7
#define WR_LOAD_WHEELS_BRACKET 40
#define WR_LOAD_WHEELS_ILLINOIS 200
#define WR_LOAD_WHEELS_SWEEPS 20
#define WR_LOAD_JUMP_WIDTH 1e-9
#define WR_LOAD_JUMP_LOAD 1e-3
#define WR_LOAD_JUMP_SEARCH 1e-8
#define WR_LOAD_WHEELS_RES 1e-15
#define WR_LOAD_WHEELS_RES_MIN 1e-3
#define WR_LOAD_BLEND_TOL 2e-6

/* What one stage of a solve iterates with. */
typedef struct wr_load_stage {
  wr_normal_model model; /* the patches' model */
  double tol;            /* equilibrium: |residuals| <= tol * load */
} wr_load_stage;

/* Kalker's exact theory on one contact (wheelrail/exact.h): its workspace,
 * gridded once per position from the first stage's patch. */
typedef struct wr_load_exact_slot {
  wr_exact *ws;
  unsigned long grid;   /* solve_id of the grid (0: none) */
  unsigned long normal; /* solve_id of the pressure in the workspace */
  unsigned long tang;   /* solve_id of a tangential solution on it */
  double margin;        /* grid margin (widened when the patch reaches the edge) */
  int nedge;            /* last exact solve: contact elements on the grid boundary */
  /* the secant stiffness: last exact force sN at pose sq, centroid (sY, sZ) */
  unsigned long sec_id;
  double sN, sq[2], sY, sZ, sk;
  double Nsemi, ksemi; /* the first stage's force and stiffness */
  int neval;           /* exact solves of the position so far */
  wr_status prep;      /* wr_load_exact_prepare's status of the contact */
} wr_load_exact_slot;

/* Everything the solve keeps about one contact.  Its patch and strips hold
 * WR_STRIPS_MAX strips each, in the handle's storage (wr_load.store, set up by
 * wr_load_alloc; a copy of a slot would share it). */
typedef struct wr_load_slot {
  wr_patch patch;
  wr_strips strips;        /* the strips moved to the pose of the patch */
  wr_status pst;           /* the patch's status */
  wr_hertz_shape cache;    /* Hertz shape of the contact point's curvatures */
  wr_hertz_shape scache;   /* semi-Hertzian patch's shape (warm across solves) */
  double d1;               /* multi-Hertz: the approach at 1 N for its shape (0: not yet) */
  int active;              /* carries a patch (not merged, valid) */
  wr_strips strips0;       /* strips at the pose qs (strip models) */
  unsigned long moved_gen; /* the sampling whose invariant arrays strips holds */
  double cang, sang;       /* cos, sin of the followed contact's angle (reference) */
  /* strip models' surrogate for the Newton iterations: the force N0,
   * stiffness k0 at the pose qref, the centroid point (track), its u */
  double N0, k0, cY, cZ, patch_uc;
  wr_load_exact_slot ex; /* the exact model's workspace (also lent to exact creep) */
} wr_load_slot;

struct wr_load {
  wr_geom *g;
  wr_material mat;
  wr_load_options opt; /* as given to wr_load_alloc (never changed) */
  wr_normal_options nopt;
  wr_geom_state rigid, state, trial;
  wr_load_slot slot[2][WR_GEOM_MAX_CONTACTS];
  /* the linear model about the reference pose qref (exact geometry there) */
  double qref[2];
  double qs[2];           /* pose of the slots' strips0 */
  int have_strips;        /* strips0 valid for this position */
  double stop_factor;     /* strips reach where the gap is this many Hertz approaches */
  unsigned long solve_id; /* counts the solves (validity of the workspaces' contents) */
  int have_prev;          /* the last solve's elastic offsets from the rigid pose: warm start */
  double prev_dz, prev_droll;
  double dz0;               /* wr_load_start_dz() of this solve (NaN: not yet) */
  unsigned long trial_id;   /* solve_id of the followed contacts in trial (0: none) */
  double dscale[2];         /* Hertz approach factor per wheel: 1, except while blending the two
                               sides of a contact jump (wr_load_solve_wheels) */
  unsigned long strips_gen; /* strips0's sampling (counts the resamplings) */
  wr_load_info info;
  /* Broyden's correction of the linear model's Jacobian (wr_load_newton): the
   * inner residual is R_model(q) + bE (q - qref) */
  double bE[2][2];
  int bE_on;
  /* exact: the gap (or pressure) grid buffer, and the solve_id that
   * wr_load_exact_prepare prepared */
  double *gap;
  size_t gapcap;
  unsigned long prep_id;
  /* wr_load_solve_wheels: the other side of a contact jump's patches */
  wr_patch blend[WR_GEOM_MAX_CONTACTS];
  double *store; /* the strip arrays of every slot and of blend (wr_load_alloc) */
};

/* Residuals and Jacobian of the equilibrium at a pose. */
typedef struct wr_load_eval {
  double R[2];    /* residuals: vertical force [N], roll moment [N m] */
  double J[2][2]; /* d R / d (zc, roll) */
  double fy;
  int loaded[2]; /* loaded patches per side */
} wr_load_eval;

int wr_load_strips_model(wr_normal_model m);
void wr_load_empty_patch(wr_patch *p);
/* Hertz curvature coefficients at a contact point. */
void wr_load_hertz_AB(const wr_contact_point *c, double *A, double *B);

/* load_contacts.c: the exact geometry at the reference pose q (the contacts
 * followed there; strips resampled when the pose moved more than resample
 * from their sampling pose), and the contact forces of the linear model
 * about it (fill: complete patches; surrogate: the strip models' power law). */
wr_status wr_load_reference(wr_load *L, const wr_load_stage *sg, const double q[2],
                            double resample);
wr_status wr_load_forces(wr_load *L, const wr_load_stage *sg, const double q[2], int fill,
                         int surrogate, wr_load_eval *e);
wr_status wr_load_model_forces(wr_load *L, const wr_load_stage *sg, const double q[2],
                               int surrogate, wr_load_eval *e);

/* load_statics.c: the Hertz model (rigid points, the rigid wheelset's statics). */
wr_status wr_load_statics(wr_load *L);

/* load_newton.c */
double wr_load_resid(const wr_load *L, const wr_load_eval *e, int full);
double wr_load_start_dz(wr_load *L);
wr_status wr_load_newton(wr_load *L, const wr_load_stage *sg, wr_load_balance bal);
wr_status wr_load_solve_strips(wr_load *L, const wr_load_stage *sg);

/* load_wheels.c: equal wheel loads where Newton's method fails. */
wr_status wr_load_solve_wheels(wr_load *L, const wr_load_stage *sg);

/* load_pose.c: the patches at the prescribed pose (y, yaw, zc, roll), no
 * equilibrium (wheelrail/wrforce.h).  Returns the rigid search's status
 * (WR_OK, WR_EDGE, WR_NOCONTACT: no rail under a wheel, no patches) or an
 * error of the geometry or the normal model. */
wr_status wr_load_at_pose(wr_load *L, double y, double yaw, double zc, double roll);

/* load_exact.c */
wr_status wr_load_solve_exact(wr_load *L);
wr_status wr_load_exact_normal(wr_load *L, int k, int j, const wr_strips *sp, wr_patch *p);
void wr_load_exact_secant(wr_load *L, int k, int j, const double q[2], double Y, double Z,
                          wr_patch *p);

#endif
