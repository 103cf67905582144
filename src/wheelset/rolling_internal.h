/* wheelset/rolling_internal.h -- the contact kinematics shared by the
 * creepages (creepage.c) and the creep forces and free rolling (rolling.c). */
#ifndef WR_WHEELSET_ROLLING_INTERNAL_H
#define WR_WHEELSET_ROLLING_INTERNAL_H

#include "wheelrail/creep.h"
#include "wheelrail/geometry.h"

/* The mirrored-frame geometry of a contact: P - C, u_a, e_u, n. */
typedef struct wr_rolling_kin {
  double r[3];  /* P - C */
  double ua[3]; /* outward axle */
  double eu[3]; /* patch lateral axis */
  double en[3]; /* patch normal */
} wr_rolling_kin;

/* The kinematics of contact k on side of the state s (in range). */
void wr_rolling_kinematics(const wr_geom_state *s, int side, int k, wr_rolling_kin *q);
/* Creepages at speed V, spin Omega; yd, psid: lateral and yaw velocity in
 * the side's mirrored frame. */
void wr_rolling_creepage_of(const wr_rolling_kin *q, double V, double Omega, double yd, double psid,
                            wr_creepage *out);
/* Creepages of a wheelset whose centre moves at v [m/s] and whose frame
 * turns at w [rad/s] (track frame, without the spin) and spins at spin
 * [rad/s] about its axle (forward rolling > 0), on a rail whose material at
 * the contact point moves at rv [m/s] and turns at rw [rad/s] (track frame):
 * the relative velocity of wheel and rail over the rolling speed V = v[0]
 * (> 0).  With v = (V, yd, 0), w = (0, 0, psid) and the rail at rest, the
 * creepages of wr_rolling_creepage_vel. */
void wr_rolling_creepage_motion(const wr_rolling_kin *q, int side, const double v[3],
                                const double w[3], double spin, const double rv[3],
                                const double rw[3], wr_creepage *out);
void wr_rolling_cross(const double a[3], const double b[3], double out[3]);
double wr_rolling_dot(const double a[3], const double b[3]);

#endif
