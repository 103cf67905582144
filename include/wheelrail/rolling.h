/* wheelrail/rolling.h -- the rolling wheelset: creepages of every contact
 * patch from the exact rigid-body velocities of wheel and rail, creep forces
 * by a tangential model, and free rolling (Manchester benchmark case A-2,
 * [MCB-Spec] sec. 6.2).
 *
 * Kinematics (docs/rolling.md): the wheelset centre moves along the track at
 * the speed V; lateral and yaw velocities are zero; it turns about its axle a
 * (the yawed and rolled y axis) with angular velocity -Omega a (forward
 * rolling).  The wheel's material velocity at the contact point P is
 *     v = V e_x + omega x (P - C),   omega = -Omega a,
 * the rail's is zero, and in the contact-patch frame (x along the rail, u the
 * rail's tangent toward the field side, n = x cross u) the creepages are
 *     xi = v . e_x / V,   eta = v . u / V,   phi = omega . n / V .
 * Each side is computed in its mirrored frame (the benchmark's left-handed
 * left systems): the same formulas give the left wheel's creepages in its own
 * patch system.  To first order in the angles this is Wickens' ([Wickens2003]) /
 * [Iwnicki2003] eqs (9)-(11): xi = 1 - Omega r / V, eta = -yaw cos(delta), phi = -sin(delta) / r.
 *
 * Free rolling: Omega such that the moment about the axle of all creep forces
 * and spin moments vanishes (secant steps from V/r0 safeguarded by a bracket;
 * docs/rolling.md).
 *
 *   wr_rolling_options ro;  wr_rolling_options_default(&ro);   // V = 2 m/s, mu = 0.3
 *   wr_creep_opts_init(&ro.creep, WR_CREEP_FASTSIM);
 *   wr_load_solve(L, y, yaw);                                 // the normal problem first
 *   wr_rolling_result rr;  wr_rolling_solve(L, &mat, &ro, &rr);
 */
#ifndef WHEELRAIL_ROLLING_H
#define WHEELRAIL_ROLLING_H

#include "wheelrail/creep.h"
#include "wheelrail/geometry.h"
#include "wheelrail/load.h"
#include "wheelrail/status.h"

typedef struct wr_rolling_options {
  double speed;        /* forward speed V [m/s] (> 0); default 2 (benchmark case A-2) */
  double mu;           /* coefficient of friction; default 0.3 */
  wr_creep_opts creep; /* tangential model and its options; default FASTSIM */
  int free_rolling;    /* 1 (default): solve Omega for zero torque; 0: use omega */
  double omega;        /* prescribed Omega [rad/s] when free_rolling == 0 */
  double tol;          /* free rolling: |torque| <= tol * mu * load * r0; default 1e-10 */
  int max_iter;        /* default 60 */
} wr_rolling_options;

void wr_rolling_options_default(wr_rolling_options *o);

/* Creepages of contact k on side of the state s (contact point, contact
 * angle) for speed V > 0 and angular velocity Omega [rad/s] about the axle. */
wr_status wr_rolling_creepage(const wr_geom_state *s, int side, int k, double V, double Omega,
                              wr_creepage *out);

/* The same for a wheelset that also moves laterally at yd [m/s] and yaws at
 * psid [rad/s] (time-domain dynamics): centre velocity (V, yd, 0), angular
 * velocity -Omega u_a + psid e_z. */
wr_status wr_rolling_creepage_vel(const wr_geom_state *s, int side, int k, double V, double Omega,
                                  double yd, double psid, wr_creepage *out);

typedef struct wr_rolling_contact {
  wr_creepage creep; /* creepages at the patch origin */
  wr_creep_force f;  /* creep forces on the wheel, patch frame [N], [N m] */
  double f_track[3]; /* the creep force (fx, fy) resolved in the track system [N] */
  wr_status status;  /* WR_NOCONTACT: not loaded */
} wr_rolling_contact;

typedef struct wr_rolling_result {
  double omega;     /* angular velocity of the wheelset about its axle [rad/s] */
  double torque;    /* moment of the creep forces about the axle [N m] */
  double ref_omega; /* V / r0 for comparison [rad/s] */
  int iterations;
  int n[2];
  wr_rolling_contact c[2][WR_GEOM_MAX_CONTACTS];
} wr_rolling_result;

/* Creep forces of the loaded wheelset L (after wr_load_solve) rolling at
 * o->speed; free rolling unless o->free_rolling == 0.  Returns WR_OK, the
 * worst status of a patch's creep law, WR_ENOCONV (free rolling not found),
 * WR_EDOM.  A FASTSIM traction map in o->creep.map is the last patch's; use
 * wr_rolling_patch_forces for the maps of each patch.  Exact creep
 * (WR_CREEP_EXACT) solves in L's exact workspaces, which wr_load_exact_prepare
 * must have set up for this solve (else the patches' WR_EINVAL): the solve does
 * not allocate. */
wr_status wr_rolling_solve(wr_load *L, const wr_material *m, const wr_rolling_options *o,
                           wr_rolling_result *out);

/* Creep forces of one patch of L at angular velocity Omega (for traction maps
 * of single patches after the solve). */
wr_status wr_rolling_patch_forces(wr_load *L, const wr_material *m, const wr_rolling_options *o,
                                  int side, int k, double Omega, wr_rolling_contact *out);

#endif
