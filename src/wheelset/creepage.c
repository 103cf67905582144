/* creepage.c -- creepages of every contact patch from the exact rigid-body
 * kinematics of the rolling wheelset (wheelrail/rolling.h).
 *
 * Kinematics: in a side's mirrored frame (the left side is computed as a
 * right side at (-y, -yaw, -roll), see geometry.h) the wheelset centre is
 * C = (0, y, zc), its outward axle u_a = R_x(roll) R_z(yaw) e_y, its angular
 * velocity omega = -Omega u_a (forward rolling: the wheel's bottom moves
 * backward relative to the centre), its translation V e_x.  The material
 * velocity of the wheel at the contact point P is v = V e_x + omega x (P - C)
 * (the rail is at rest).  In the patch frame (e_x along the rail; u the rail
 * tangent (0, cos d, -sin d) toward the field side, d the contact angle;
 * n = e_x x u = (0, sin d, cos d)):
 *     xi = v . e_x / V,  eta = v . u / V,  phi = omega . n / V.
 * (Kalker's creepages: Kalker 1990 sec. 1.3; the linearised forms are
 * Wickens' and seed 002 eqs (9)-(11).) */
#include <math.h>

#include "wheelrail/rolling.h"
#include "wheelset/rolling_internal.h"

void wr_rolling_kinematics(const wr_geom_state *s, int side, int k, wr_rolling_kin *q) {
  double sg = side == WR_RIGHT ? 1.0 : -1.0;
  const wr_contact_point *c = &s->c[side][k];
  double yaw = sg * s->yaw, roll = sg * s->roll;
  q->r[0] = c->x_track;
  q->r[1] = sg * c->y_track - sg * s->y;
  q->r[2] = c->z_track - s->zc;
  /* R_x(roll) R_z(yaw) e_y = R_x(roll) (-sin yaw, cos yaw, 0) */
  q->ua[0] = -sin(yaw);
  q->ua[1] = cos(yaw) * cos(roll);
  q->ua[2] = cos(yaw) * sin(roll);
  double cd = cos(c->angle), sd = sin(c->angle);
  q->eu[0] = 0.0;
  q->eu[1] = cd;
  q->eu[2] = -sd;
  q->en[0] = 0.0;
  q->en[1] = sd;
  q->en[2] = cd;
}

void wr_rolling_cross(const double a[3], const double b[3], double out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

double wr_rolling_dot(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

void wr_rolling_creepage_of(const wr_rolling_kin *q, double V, double Omega, double yd, double psid,
                            wr_creepage *out) {
  double w[3] = {-Omega * q->ua[0], -Omega * q->ua[1], -Omega * q->ua[2] + psid};
  double wr[3];
  wr_rolling_cross(w, q->r, wr);
  double v[3] = {V + wr[0], yd + wr[1], wr[2]};
  out->xi = v[0] / V;
  out->eta = wr_rolling_dot(v, q->eu) / V;
  out->phi = wr_rolling_dot(w, q->en) / V;
  out->v = V;
}

wr_status wr_rolling_creepage(const wr_geom_state *s, int side, int k, double V, double Omega,
                              wr_creepage *out) {
  out->xi = out->eta = out->phi = out->v = NAN;
  if ((side != WR_LEFT && side != WR_RIGHT) || k < 0 || k >= s->n[side] || !(V > 0.0) ||
      !isfinite(V) || !isfinite(Omega)) {
    return WR_EDOM;
  }
  wr_rolling_kin q;
  wr_rolling_kinematics(s, side, k, &q);
  wr_rolling_creepage_of(&q, V, Omega, 0.0, 0.0, out);
  return WR_OK;
}

wr_status wr_rolling_creepage_vel(const wr_geom_state *s, int side, int k, double V, double Omega,
                                  double yd, double psid, wr_creepage *out) {
  out->xi = out->eta = out->phi = out->v = NAN;
  if ((side != WR_LEFT && side != WR_RIGHT) || k < 0 || k >= s->n[side] || !(V > 0.0) ||
      !isfinite(V) || !isfinite(Omega) || !isfinite(yd) || !isfinite(psid)) {
    return WR_EDOM;
  }
  wr_rolling_kin q;
  wr_rolling_kinematics(s, side, k, &q);
  double sg = side == WR_RIGHT ? 1.0 : -1.0;
  /* mirrored frame: the lateral velocity and the yaw rate change sign */
  wr_rolling_creepage_of(&q, V, Omega, sg * yd, sg * psid, out);
  return WR_OK;
}

void wr_rolling_creepage_motion(const wr_rolling_kin *q, int side, const double v[3],
                                const double w[3], double spin, const double rv[3],
                                const double rw[3], wr_creepage *out) {
  double sg = side == WR_RIGHT ? 1.0 : -1.0;
  /* in the side's mirrored frame the polar vectors' y components and the
   * axial vectors' x and z components change sign */
  double wm[3] = {-spin * q->ua[0] + sg * w[0], -spin * q->ua[1] + w[1],
                  -spin * q->ua[2] + sg * w[2]};
  double wr[3];
  wr_rolling_cross(wm, q->r, wr);
  double vrel[3] = {v[0] + wr[0] - rv[0], sg * v[1] + wr[1] - sg * rv[1], v[2] + wr[2] - rv[2]};
  double wrel[3] = {wm[0] - sg * rw[0], wm[1] - rw[1], wm[2] - sg * rw[2]};
  double V = v[0];
  out->xi = vrel[0] / V;
  out->eta = wr_rolling_dot(vrel, q->eu) / V;
  out->phi = wr_rolling_dot(wrel, q->en) / V;
  out->v = V;
}
