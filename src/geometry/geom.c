/* geom.c -- the wheelset on the track: placing wheels and rails, the rails'
 * top envelopes, and the wheel silhouette (the contact locus under yaw).
 *
 * Placement (Manchester benchmark, [MCB-Spec] sec. 6.1, figs 6.1-6.2): the wheel's
 * local origin (tape circle) lies tape_offset from the flange back, the flange
 * backs flange_back_spacing apart, so in the wheelset frame the right wheel's
 * profile point (y_w, z_w) is the circle of axial position q = B/2 + d + y_w and
 * radius r = r0 + z_w.  Each rail is moved so that its highest point is its
 * local origin (the benchmark's rail system) and placed on the plane z = 0 with
 * its gauge point -- the gauge-side crossing of the level gauge_depth below the
 * top -- at y = gauge/2.
 *
 * Silhouette (docs/geometry.md, eqs G1-G4): a wheel point on the circle of
 * profile point s at angle theta from the bottom has, after the yaw psi about z,
 * the outward normal N_q e_y' + N_r (sin theta e_x' + cos theta e_z) with
 * (N_q, N_r) = (-t_r, t_q) from the profile tangent.  A rail is a prism along
 * x, so a contact needs n_x = 0:
 *     sin theta = tan psi * N_q / N_r                              (G1)
 *     x = -q sin psi + r sin theta cos psi                         (G2)
 *     y =  q cos psi + r sin theta sin psi,   z = r cos theta      (G3)
 * and the roll about x turns (y, z) rigidly.  (G1) has no solution where the
 * profile is vertical (N_r <= 0) or |tan psi N_q / N_r| >= 1. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "geometry/geom_internal.h"

/* The rail's top envelope and the lookup of the rail at a lateral position */
enum {
  RAIL_NEWTON_MAX = 30, /* Newton's steps of wr_geom_rail_at */
  ENV_NEWTON_MAX = 20,  /* Newton's steps for the envelope's exact parameters */
  GAUGE_CROSS_MAX = 64  /* crossings of the gauge level looked at */
};
static const double RAIL_Y_TOL = 1e-13;   /* wr_geom_rail_at: |y(s) - yr| [m] */
static const double ENV_Y_TOL = 1e-15;    /* the envelope's exact parameters: |y(s) - y_k| [m] */
static const double ENV_DY_MIN = 1e-3;    /* |dy/ds| below which the rail is too steep for them */
static const double ENV_JUMP = 4.0;       /* a parameter change over one envelope step of more
                                             than this many steps: a jump between branches */
static const double ENV_BRACKET = 2.0;    /* wr_geom_rail_at's bracket beyond the envelope's
                                             parameters, in envelope steps */
static const double ENV_SUBSTEP = 0.25;   /* spline sampling for the envelope, in envelope steps */
static const double TIP_ANGLE_FRAC = 0.5; /* the flange tip: inclined less than this fraction of
                                             the flank's steepest angle (wr_flange_zone) */

/* The largest envelope step wr_geom_alloc accepts (the other ranges: WR_GEOM_* in geometry.h) */
static const double ENV_STEP_MAX = 1e-3; /* [m] */

void wr_wheelset_params_default(wr_wheelset_params *w) {
  w->flange_back_spacing = 1.360;
  w->tape_radius = 0.460;
  w->tape_offset = 0.070;
}

void wr_track_params_default(wr_track_params *t) {
  t->gauge = 1.435;
  t->gauge_depth = 0.014;
  t->rail_rotation = 0.0;
}

void wr_geom_options_default(wr_geom_options *o) {
  o->max_gap = 0.0;
  o->env_step = 0.02e-3;
  o->tol = 1e-11;
  o->max_iter = 50;
}

void wr_geom_pose_init(pose *p, double sign, double y, double yaw, double zc, double roll) {
  p->yl = sign * y;
  p->zc = zc;
  p->cr = cos(sign * roll);
  p->sr = sin(sign * roll);
  p->cy = cos(sign * yaw);
  p->sy = sin(sign * yaw);
  p->ty = tan(sign * yaw);
}

void wr_geom_rail_tf(rail_tf *t, double sign, const wr_rail_pose *rp) {
  t->dy = sign * rp->y;
  t->dz = rp->z;
  t->phi = sign * rp->roll;
  t->rolled = t->phi != 0.0;
  t->moved = t->rolled || t->dy != 0.0 || t->dz != 0.0;
  t->c = t->rolled ? cos(t->phi) : 1.0;
  t->s = t->rolled ? sin(t->phi) : 0.0;
}

/* The wheelset maps its points w to rot(rho) w + (yl, zc) (side-local), the
 * rail its nominal points p to rot(phi) (p - o) + o + d; so relative to the
 * rail's nominal frame the wheelset is at roll rho - phi and centre
 * rot(-phi) ((yl, zc) - o - d) + o.  Without roll that is a shift by -d. */
void wr_geom_pose_side(pose *p, const side_data *sd, const rail_tf *t, double y, double yaw,
                       double zc, double roll) {
  wr_geom_pose_init(p, sd->sign, y, yaw, zc, roll);
  if (!t->moved) {
    return;
  }
  if (!t->rolled) {
    p->yl -= t->dy;
    p->zc -= t->dz;
    return;
  }
  double rl = sd->sign * roll - t->phi;
  p->cr = cos(rl);
  p->sr = sin(rl);
  double vy = p->yl - sd->yr0 - t->dy, vz = zc - t->dz;
  p->yl = t->c * vy + t->s * vz + sd->yr0;
  p->zc = -t->s * vy + t->c * vz;
}

/* s clamped to the wheel profile's range and its segment (hint updated). */
static inline size_t wheel_segment(const side_data *sd, double *s, size_t *hint) {
  const wr_profile *w = sd->wheel;
  double L = w->s[w->n - 1];
  if (*s < 0.0) {
    *s = 0.0;
  } else if (*s > L) {
    *s = L;
  }
  size_t i = wr_profile_segment_near(w, *s, *hint);
  *hint = i;
  return i;
}

/* The silhouette angle theta of the wheel circle through the profile point
 * with derivatives (y1, z1), (y2, z2) (needs y1 > 0): sin theta = S, cos theta
 * = C and their derivatives along s.  0 when the yaw leaves no silhouette
 * (|S| >= 1).  No yaw: the same numbers (sin theta = +-0 with the sign the
 * general formulas give, cos theta = 1) without the divisions and the root. */
static inline int sil_angle(const pose *p, double y1, double z1, double y2, double z2, double *S,
                            double *dS, double *C, double *dC) {
  if (p->ty == 0.0) {
    *S = p->ty * -z1;
    *dS = p->ty * -(y1 * z2 - z1 * y2);
    *C = 1.0;
    *dC = -*S * *dS;
    return 1;
  }
  double u = -z1 / y1;                          /* N_q / N_r */
  double du = -(y1 * z2 - z1 * y2) / (y1 * y1); /* d u / ds */
  *S = p->ty * u;
  *dS = p->ty * du;
  if (!(fabs(*S) < 1.0)) {
    return 0;
  }
  *C = sqrt(1.0 - *S * *S);
  *dC = -*S * *dS / *C;
  return 1;
}

/* The silhouette point (axial q, radius r, profile derivative y1, z1, angle
 * S, dS, C, dC) in the wheelset frame (Yw, Zw) and in the side-local track
 * frame with its derivative along s. */
typedef struct sil_track {
  double Yw, Zw, Y, Z, dY, dZ;
} sil_track;

static inline sil_track sil_to_track(const pose *p, double q, double r, double y1, double z1,
                                     double S, double dS, double C, double dC) {
  sil_track t;
  t.Yw = q * p->cy + r * S * p->sy;
  t.Zw = r * C;
  double dYw = y1 * p->cy + (z1 * S + r * dS) * p->sy;
  double dZw = z1 * C + r * dC;
  t.Y = t.Yw * p->cr - t.Zw * p->sr + p->yl;
  t.Z = t.Yw * p->sr + t.Zw * p->cr + p->zc;
  t.dY = dYw * p->cr - dZw * p->sr;
  t.dZ = dYw * p->sr + dZw * p->cr;
  return t;
}

void wr_geom_sil_eval(const struct wr_geom *g, const side_data *sd, const pose *p, double s,
                      size_t *hint, sil_point *o) {
  const wr_profile *w = sd->wheel;
  size_t i = wheel_segment(sd, &s, hint);
  double y, z, y1, z1, y2, z2;
  wr_profile_eval_seg(w, i, s, &y, &z, &y1, &z1, &y2, &z2);
  double sp = sqrt(y1 * y1 + z1 * z1);
  o->pp.s = s;
  o->pp.y = y;
  o->pp.z = z;
  o->pp.ty = y1 / sp;
  o->pp.tz = z1 / sp;
  o->pp.kappa = (y1 * z2 - z1 * y2) / (sp * sp * sp);
  double q = sd->q0 + y, r = g->r0 + z;
  o->q = q;
  o->r = r;
  double S, dS, C, dC;
  /* N_r = t_q <= 0: vertical or overhanging meridian */
  if (!(y1 > 0.0) || !sil_angle(p, y1, z1, y2, z2, &S, &dS, &C, &dC)) {
    o->ok = 0;
    return;
  }
  sil_track t = sil_to_track(p, q, r, y1, z1, S, dS, C, dC);
  o->ok = 1;
  o->sin_theta = S;
  o->Yw = t.Yw;
  o->Zw = t.Zw;
  o->lead = r * S * p->cy;
  o->xt = -q * p->sy + r * S * p->cy;
  o->Y = t.Y;
  o->Z = t.Z;
  o->dY = t.dY;
  o->dZ = t.dZ;
}

int wr_geom_sil_cross(const struct wr_geom *g, const side_data *sd, const pose *p, double s,
                      size_t *hint, sil_point *o) {
  const wr_profile *w = sd->wheel;
  size_t i = wheel_segment(sd, &s, hint);
  double y, z, y1, z1, y2 = 0.0, z2 = 0.0;
  if (p->ty == 0.0) {
    wr_profile_eval_seg1(w, i, s, &y, &z, &y1, &z1); /* no yaw: no second derivatives needed */
  } else {
    wr_profile_eval_seg(w, i, s, &y, &z, &y1, &z1, &y2, &z2);
  }
  /* as wr_geom_sil_eval, without the profile point's unit tangent and
   * curvature (y1, z1 kept for them) */
  o->y1 = y1;
  o->z1 = z1;
  double q = sd->q0 + y, r = g->r0 + z;
  o->q = q;
  o->r = r;
  double S, dS, C, dC;
  if (!(y1 > 0.0) || !sil_angle(p, y1, z1, y2, z2, &S, &dS, &C, &dC)) {
    o->ok = 0;
    return 0;
  }
  sil_track t = sil_to_track(p, q, r, y1, z1, S, dS, C, dC);
  o->ok = 1;
  o->lead = r * S * p->cy;
  o->Y = t.Y;
  o->Z = t.Z;
  o->dY = t.dY;
  o->dZ = t.dZ;
  return 1;
}

/* The silhouette point at s and its first derivative in the track system
 * (wr_geom_sil_pos), keeping what wr_geom_sil_pos2 needs for the second:
 * the segment, the profile derivatives, r and the silhouette angle's sine and
 * cosine with their derivatives.  0 where the profile turns back (y' <= 0)
 * or the yaw leaves no silhouette. */
typedef struct sil_first {
  size_t i;
  double y1, z1, y2, z2, r, S, dS, C, dC;
} sil_first;

static inline int sil_pos_first(const struct wr_geom *g, const side_data *sd, const pose *p,
                                double s, size_t *hint, sil_first *f, double *Y, double *Z,
                                double *dY, double *dZ) {
  const wr_profile *w = sd->wheel;
  size_t i = wheel_segment(sd, &s, hint);
  double y, z, y1, z1, y2, z2;
  wr_profile_eval_seg(w, i, s, &y, &z, &y1, &z1, &y2, &z2);
  /* as wr_geom_sil_eval, without the profile point's unit tangent and curvature */
  double S, dS, C, dC;
  if (!(y1 > 0.0) || !sil_angle(p, y1, z1, y2, z2, &S, &dS, &C, &dC)) {
    return 0;
  }
  double q = sd->q0 + y, r = g->r0 + z;
  sil_track t = sil_to_track(p, q, r, y1, z1, S, dS, C, dC);
  *Y = t.Y;
  *Z = t.Z;
  *dY = t.dY;
  *dZ = t.dZ;
  *f = (sil_first){i, y1, z1, y2, z2, r, S, dS, C, dC};
  return 1;
}

int wr_geom_sil_pos(const struct wr_geom *g, const side_data *sd, const pose *p, double s,
                    size_t *hint, double *Y, double *Z, double *dY, double *dZ) {
  sil_first f;
  return sil_pos_first(g, sd, p, s, hint, &f, Y, Z, dY, dZ);
}

int wr_geom_sil_pos2(const struct wr_geom *g, const side_data *sd, const pose *p, double s,
                     size_t *hint, double *Y, double *Z, double *dY, double *dZ, double *d2Y,
                     double *d2Z) {
  sil_first f;
  if (!sil_pos_first(g, sd, p, s, hint, &f, Y, Z, dY, dZ)) {
    return 0;
  }
  /* the second derivatives: the cubic segment's third derivative is constant */
  double d2Yw, d2Zw;
  if (p->ty == 0.0) { /* no yaw: S = 0, C = 1 */
    d2Yw = f.y2 * p->cy;
    d2Zw = f.z2;
  } else {
    const wr_profile *w = sd->wheel;
    size_t i = f.i;
    double y1 = f.y1, z1 = f.z1, y2 = f.y2, z2 = f.z2, S = f.S, dS = f.dS, C = f.C;
    double h = w->s[i + 1] - w->s[i], h3 = h * h * h;
    double y3 = 6.0 * (2.0 * (w->y[i] - w->y[i + 1]) + h * (w->dy[i] + w->dy[i + 1])) / h3;
    double z3 = 6.0 * (2.0 * (w->z[i] - w->z[i + 1]) + h * (w->dz[i] + w->dz[i + 1])) / h3;
    double d2u = -(y1 * z3 - z1 * y3) / (y1 * y1) + 2.0 * y2 * (y1 * z2 - z1 * y2) / (y1 * y1 * y1);
    double d2S = p->ty * d2u;
    double d2C = -(dS * dS + S * d2S) / C - (S * dS) * (S * dS) / (C * C * C);
    d2Yw = y2 * p->cy + (z2 * S + 2.0 * z1 * dS + f.r * d2S) * p->sy;
    d2Zw = z2 * C + 2.0 * z1 * f.dC + f.r * d2C;
  }
  *d2Y = d2Yw * p->cr - d2Zw * p->sr;
  *d2Z = d2Yw * p->sr + d2Zw * p->cr;
  return 1;
}

int wr_geom_rail_at(const side_data *sd, double yr, double *s, size_t *hint, double *z,
                    double *slope, double *dslope) {
  double t = (yr - sd->e_y0) / sd->e_h;
  if (!(t >= 0.0) || t > (double)(sd->ne - 1)) {
    return -1;
  }
  size_t k = (size_t)(long)t; /* t >= 0: the signed conversion is the cheap one */
  if (k >= sd->ne - 1) {
    k = sd->ne - 2;
  }
  if (!isfinite(sd->e_z[k]) || !isfinite(sd->e_z[k + 1])) {
    return -1;
  }
  const wr_profile *r = sd->rail;
  double sa = sd->e_s[k], sb = sd->e_s[k + 1], u = t - (double)k;
  double s0 = sa + u * (sb - sa);
  if (fabs(sb - sa) > ENV_JUMP * sd->e_h) { /* the envelope jumps between branches here */
    s0 = u < 0.5 ? sa : sb;
  } else if (isfinite(sd->e_sp[k]) && isfinite(sd->e_sp[k + 1])) {
    /* cubic Hermite in u through the exact parameters and slopes */
    double pa = sd->e_sx[k], pb = sd->e_sx[k + 1], ma = sd->e_h * sd->e_sp[k],
           mb = sd->e_h * sd->e_sp[k + 1], dp = pb - pa;
    s0 = pa + u * (ma + u * ((3.0 * dp - 2.0 * ma - mb) + u * (-2.0 * dp + ma + mb)));
  }
  size_t i = *hint;
  /* Newton on y(s) = yr from the envelope's interpolated parameter (already
   * within ~1e-8 m), safeguarded by the bracket around it */
  double lo = (sa < sb ? sa : sb) - ENV_BRACKET * sd->e_h;
  double hi = (sa < sb ? sb : sa) + ENV_BRACKET * sd->e_h;
  double L = r->s[r->n - 1];
  if (lo < 0.0) {
    lo = 0.0;
  }
  if (hi > L) {
    hi = L;
  }
  double ss = s0, yv, zv, y1, z1;
  i = wr_profile_segment_near(r, ss, i);
  wr_profile_eval_seg1(r, i, ss, &yv, &zv, &y1, &z1);
  for (int it = 0; it < RAIL_NEWTON_MAX; ++it) {
    double f = yv - yr;
    if (fabs(f) < RAIL_Y_TOL) {
      break;
    }
    double sn = ss - f / y1;
    if (!(sn > lo && sn < hi)) {
      sn = 0.5 * (ss + (f > 0 ? (y1 > 0 ? lo : hi) : (y1 > 0 ? hi : lo)));
    }
    ss = sn;
    i = wr_profile_segment_near(r, ss, i);
    wr_profile_eval_seg1(r, i, ss, &yv, &zv, &y1, &z1);
  }
  *hint = i;
  *s = ss;
  *z = zv;
  *slope = z1 / y1;
  if (dslope != NULL) { /* d slope / dy = (y1 z2 - z1 y2) / y1^3 on the same cubic */
    const double h = r->s[i + 1] - r->s[i], tt = (ss - r->s[i]) / h;
    const double ma = h * r->dy[i], mb = h * r->dy[i + 1], na = h * r->dz[i], nb = h * r->dz[i + 1];
    const double dyv = r->y[i + 1] - r->y[i], dzv = r->z[i + 1] - r->z[i];
    const double ay2 = 3.0 * dyv - 2.0 * ma - mb, ay3 = -2.0 * dyv + ma + mb;
    const double az2 = 3.0 * dzv - 2.0 * na - nb, az3 = -2.0 * dzv + na + nb;
    double y2 = (2.0 * ay2 + 6.0 * tt * ay3) / (h * h), z2 = (2.0 * az2 + 6.0 * tt * az3) / (h * h);
    *dslope = (y1 * z2 - z1 * y2) / (y1 * y1 * y1);
  }
  return 0;
}

/* Copy of a rail moved so its highest point is the origin, rotated first by rot. */
static wr_status place_rail(const wr_profile *rail, double rot, wr_profile **out, wr_error *err) {
  wr_profile *tmp;
  wr_status st = wr_profile_transform(rail, rot, 0.0, 0.0, &tmp, err);
  if (st != WR_OK) {
    return st;
  }
  double ty, tz;
  wr_profile_highest(tmp, NULL, &ty, &tz);
  st = wr_profile_transform(tmp, 0.0, -ty, -tz, out, err);
  wr_profile_free(tmp);
  return st;
}

/* Top envelope of the rail on a uniform y grid: for every spline sub-segment
 * the y-grid points it spans get the linearly interpolated z if lower. */
static wr_status build_envelope(side_data *sd, double h) {
  const wr_profile *r = sd->rail;
  double ymin = INFINITY, ymax = -INFINITY;
  for (size_t i = 0; i < r->n; ++i) {
    ymin = fmin(ymin, r->y[i]);
    ymax = fmax(ymax, r->y[i]);
  }
  sd->e_y0 = ymin;
  sd->e_h = h;
  sd->ne = (size_t)floor((ymax - ymin) / h) + 1;
  if (sd->ne < 2) {
    return WR_EPROFILE;
  }
  sd->e_z = malloc(sd->ne * sizeof *sd->e_z);
  sd->e_s = malloc(sd->ne * sizeof *sd->e_s);
  if (sd->e_z == NULL || sd->e_s == NULL) {
    return WR_ENOMEM;
  }
  for (size_t k = 0; k < sd->ne; ++k) {
    sd->e_z[k] = INFINITY;
    sd->e_s[k] = NAN;
  }
  for (size_t i = 0; i + 1 < r->n; ++i) {
    double seglen = r->s[i + 1] - r->s[i];
    int sub = (int)ceil(seglen / (ENV_SUBSTEP * h)) + 1;
    double y, z, y1, z1, y2, z2, py = 0, pz = 0, ps = 0;
    for (int k = 0; k <= sub; ++k) {
      double s = r->s[i] + seglen * k / sub;
      wr_profile_eval_seg(r, i, s, &y, &z, &y1, &z1, &y2, &z2);
      if (k > 0) {
        double lo = fmin(py, y), hi = fmax(py, y);
        long ka = (long)ceil((lo - sd->e_y0) / h), kb = (long)floor((hi - sd->e_y0) / h);
        for (long m = ka < 0 ? 0 : ka; m <= kb && m < (long)sd->ne; ++m) {
          double ym = sd->e_y0 + (double)m * h;
          double f = hi > lo ? (ym - py) / (y - py) : 0.0;
          double zm = pz + f * (z - pz);
          if (zm < sd->e_z[m]) {
            sd->e_z[m] = zm;
            sd->e_s[m] = ps + f * (s - ps);
          }
        }
      }
      py = y;
      pz = z;
      ps = s;
    }
  }
  sd->e_d = malloc(sd->ne * sizeof *sd->e_d);
  if (sd->e_d == NULL) {
    return WR_ENOMEM;
  }
  for (size_t k = 0; k < sd->ne; ++k) {
    double za = sd->e_z[k], zb = k + 1 < sd->ne ? sd->e_z[k + 1] : INFINITY;
    sd->e_d[k] = za != INFINITY && zb != INFINITY ? zb - za : INFINITY;
  }
  sd->e_sx = malloc(2 * sd->ne * sizeof *sd->e_sx);
  if (sd->e_sx == NULL) {
    return WR_ENOMEM;
  }
  sd->e_sp = sd->e_sx + sd->ne;
  double L = r->s[r->n - 1];
  for (size_t k = 0; k < sd->ne; ++k) {
    sd->e_sx[k] = sd->e_sp[k] = NAN;
    if (!isfinite(sd->e_s[k])) {
      continue;
    }
    /* Newton on y(s) = y_k from the interpolated parameter */
    double yk = sd->e_y0 + (double)k * h, ss = sd->e_s[k], y, z, y1, z1;
    size_t i = wr_profile_segment(r, ss);
    int ok = 0;
    for (int it = 0; it < ENV_NEWTON_MAX; ++it) {
      wr_profile_eval_seg1(r, i, ss, &y, &z, &y1, &z1);
      if (!(fabs(y1) > ENV_DY_MIN)) {
        break;
      }
      if (fabs(y - yk) < ENV_Y_TOL) {
        ok = 1;
        break;
      }
      ss -= (y - yk) / y1;
      if (!(ss >= 0.0 && ss <= L) || fabs(ss - sd->e_s[k]) > ENV_JUMP * h) {
        break;
      }
      i = wr_profile_segment_near(r, ss, i);
    }
    if (ok) {
      sd->e_sx[k] = ss;
      sd->e_sp[k] = 1.0 / y1;
    }
  }
  return WR_OK;
}

/* The flange's landmarks on the wheel profile (wr_flange_zone), at the
 * knots: the apex is the largest z (radius); the flank facing the rail runs
 * from it toward the tape circle (y from the apex's to 0), its inclination
 * atan2(-dz, dy) with the tangent oriented to increasing y; the steepest
 * knot there, and from it toward the apex the first knot inclined less than
 * TIP_ANGLE_FRAC of that: the tip. */
static void flange_landmarks(side_data *sd) {
  const wr_profile *w = sd->wheel;
  sd->fl_steep = sd->fl_tip = sd->fl_apex = -INFINITY;
  size_t ia = 0;
  for (size_t i = 1; i < w->n; ++i) {
    if (w->z[i] > w->z[ia]) {
      ia = i;
    }
  }
  double ya = w->y[ia];
  if (!(ya < 0.0)) {
    return; /* no flange inboard of the tape circle */
  }
  double amax = -INFINITY, ys = NAN;
  for (size_t i = 0; i < w->n; ++i) {
    if (w->y[i] > ya && w->y[i] < 0.0) {
      double o = w->dy[i] < 0.0 ? -1.0 : 1.0;
      double a = atan2(-o * w->dz[i], o * w->dy[i]);
      if (a > amax) {
        amax = a;
        ys = w->y[i];
      }
    }
  }
  if (!(amax > 0.0)) {
    return;
  }
  double yt = ya; /* the knots between the steepest point and the apex, from the former */
  for (size_t i = 0; i < w->n; ++i) {
    if (w->y[i] > ya && w->y[i] < ys) {
      double o = w->dy[i] < 0.0 ? -1.0 : 1.0;
      double a = atan2(-o * w->dz[i], o * w->dy[i]);
      if (a < TIP_ANGLE_FRAC * amax && w->y[i] > yt) {
        yt = w->y[i];
      }
    }
  }
  sd->fl_steep = ys;
  sd->fl_tip = yt;
  sd->fl_apex = ya;
}

int wr_geom_flange_zone(const side_data *sd, double y_wheel) {
  if (!(y_wheel < sd->fl_steep)) {
    return WR_FLANGE_NONE;
  }
  if (y_wheel < sd->fl_apex) {
    return WR_FLANGE_OVER;
  }
  return y_wheel <= sd->fl_tip ? WR_FLANGE_TIP : WR_FLANGE_CLIMB;
}

/* Lateral position (local) of the gauge point: the gauge-side (smallest y)
 * crossing of z = depth. */
static wr_status gauge_point(const wr_profile *rail, double depth, double *yg) {
  double s[GAUGE_CROSS_MAX];
  size_t n;
  wr_profile_cross_z(rail, depth, s, GAUGE_CROSS_MAX, &n);
  if (n == 0) {
    return WR_EPROFILE;
  }
  double best = INFINITY;
  for (size_t i = 0; i < n; ++i) {
    wr_profile_point pt;
    wr_profile_eval(rail, s[i], &pt);
    best = fmin(best, pt.y);
  }
  *yg = best;
  return WR_OK;
}

static void side_free(side_data *sd) {
  wr_profile_free(sd->wheel);
  wr_profile_free(sd->rail);
  free(sd->e_z);
  free(sd->e_s);
  free(sd->e_d);
  free(sd->e_sx);
  free(sd->kq);
}

void wr_geom_free(wr_geom *g) {
  if (g == NULL) {
    return;
  }
  side_free(&g->sd[0]);
  side_free(&g->sd[1]);
  free(g);
}

wr_status wr_geom_alloc(const wr_profile *wheel_left, const wr_profile *wheel_right,
                        const wr_profile *rail_left, const wr_profile *rail_right,
                        const wr_wheelset_params *ws, const wr_track_params *tr,
                        const wr_geom_options *opt, wr_geom **out, wr_error *err) {
  if (out == NULL) {
    return wr_error_set(err, WR_EINVAL, NULL, 0, "no place for the wheelset (out is NULL)");
  }
  *out = NULL;
  if (!wheel_left || !wheel_right || !rail_left || !rail_right) {
    return wr_error_set(err, WR_EINVAL, NULL, 0, "a wheel or rail profile is missing");
  }
  const wr_profile *wheels[2] = {wheel_left, wheel_right}, *rails[2] = {rail_left, rail_right};
  for (int k = 0; k < 2; ++k) {
    if (wheels[k]->kind == WR_PROFILE_RAIL) {
      return wr_error_set(err, WR_EINVAL, NULL, 0, "profile \"%s\" is a rail, given as a wheel",
                          wheels[k]->name);
    }
    if (rails[k]->kind == WR_PROFILE_WHEEL) {
      return wr_error_set(err, WR_EINVAL, NULL, 0, "profile \"%s\" is a wheel, given as a rail",
                          rails[k]->name);
    }
  }
  wr_geom *g = calloc(1, sizeof *g);
  if (g == NULL) {
    return wr_error_set(err, WR_ENOMEM, NULL, 0, "out of memory");
  }
  if (ws) {
    g->ws = *ws;
  } else {
    wr_wheelset_params_default(&g->ws);
  }
  if (tr) {
    g->tr = *tr;
  } else {
    wr_track_params_default(&g->tr);
  }
  if (opt) {
    g->opt = *opt;
  } else {
    wr_geom_options_default(&g->opt);
  }
  wr_status st = WR_OK;
  if (!(g->ws.flange_back_spacing > WR_GEOM_SPACING_MIN &&
        g->ws.flange_back_spacing < WR_GEOM_SPACING_MAX) ||
      !(g->ws.tape_radius > WR_GEOM_RADIUS_MIN && g->ws.tape_radius < WR_GEOM_RADIUS_MAX) ||
      !(g->ws.tape_offset >= 0.0 && g->ws.tape_offset < WR_GEOM_TAPE_OFFSET_MAX) ||
      !(g->tr.gauge > WR_GEOM_SPACING_MIN && g->tr.gauge < WR_GEOM_SPACING_MAX) ||
      !(g->tr.gauge_depth >= 0.0 && g->tr.gauge_depth < WR_GEOM_GAUGE_DEPTH_MAX) ||
      !(fabs(g->tr.rail_rotation) < WR_GEOM_RAIL_ROTATION_MAX) ||
      !(g->opt.env_step > 0.0 && g->opt.env_step < ENV_STEP_MAX) || !(g->opt.tol > 0.0) ||
      g->opt.max_iter < 1 || !(g->opt.max_gap >= 0.0)) {
    wr_geom_free(g);
    return wr_error_set(err, WR_EDOM, NULL, 0, "wheelset, track or search parameter out of range");
  }
  g->r0 = g->ws.tape_radius;
  for (int k = 0; k < 2 && st == WR_OK; ++k) {
    side_data *sd = &g->sd[k];
    sd->sign = k == WR_RIGHT ? 1.0 : -1.0;
    st = wr_profile_transform(wheels[k], 0.0, 0.0, 0.0, &sd->wheel, err);
    if (st != WR_OK) {
      break;
    }
    st = place_rail(rails[k], g->tr.rail_rotation, &sd->rail, err);
    if (st != WR_OK) {
      break;
    }
    double yg;
    st = gauge_point(sd->rail, g->tr.gauge_depth, &yg);
    if (st != WR_OK) {
      wr_error_set(err, st, NULL, 0, "rail \"%s\" has no gauge point %.4g mm below its top",
                   rails[k]->name, g->tr.gauge_depth * 1e3);
      break;
    }
    sd->yr0 = 0.5 * g->tr.gauge - yg;
    sd->q0 = 0.5 * g->ws.flange_back_spacing + g->ws.tape_offset;
    st = build_envelope(sd, g->opt.env_step);
    if (st != WR_OK) {
      wr_error_set(err, st, NULL, 0, "cannot build the rail envelope");
      break;
    }
    const wr_profile *w = sd->wheel;
    size_t n = w->n;
    sd->kq = malloc(7 * n * sizeof(double));
    if (sd->kq == NULL) {
      st = wr_error_set(err, WR_ENOMEM, NULL, 0, "out of memory");
      break;
    }
    sd->kr = sd->kq + n;
    sd->ku = sd->kq + 2 * n;
    sd->wt = sd->kq + 3 * n;
    sd->wz = sd->kq + 4 * n;
    sd->kYw = sd->kq + 5 * n;
    sd->kZw = sd->kq + 6 * n;
    sd->kcy = sd->ksy = NAN; /* no silhouette cached */
    sd->kc0 = sd->kc1 = 0;
    sd->krmin = INFINITY;
    sd->krmax = -INFINITY;
    for (size_t i = 0; i < n; ++i) {
      sd->kq[i] = sd->q0 + w->y[i];
      sd->kr[i] = g->r0 + w->z[i];
      sd->ku[i] = w->dy[i] > 0.0 ? -w->dz[i] / w->dy[i] : NAN;
      sd->krmin = fmin(sd->krmin, sd->kr[i]);
      sd->krmax = fmax(sd->krmax, sd->kr[i]);
    }
    /* the valid knots: one block with q increasing?  Then a scan bisects for
     * the knots over the rail instead of visiting all. */
    size_t v0 = 0, v1 = n;
    while (v0 < n && isnan(sd->ku[v0])) {
      ++v0;
    }
    while (v1 > v0 && isnan(sd->ku[v1 - 1])) {
      --v1;
    }
    int mono = v1 > v0 + 1;
    for (size_t i = v0 + 1; i < v1 && mono; ++i) {
      if (isnan(sd->ku[i]) || !(sd->kq[i] > sd->kq[i - 1])) {
        mono = 0;
      }
    }
    sd->kmono = mono;
    flange_landmarks(sd);
    sd->kv0 = v0;
    sd->kv1 = v1 > v0 ? v1 - 1 : v0;
  }
  if (st != WR_OK) {
    wr_geom_free(g);
    return st;
  }
  wr_geom_set_rails(g, NULL);
  wr_geom_state s0;
  st = wr_geom_solve(g, 0.0, 0.0, &s0);
  if (wr_is_error(st) || st == WR_NOCONTACT) {
    wr_geom_free(g);
    return wr_error_set(err, st == WR_NOCONTACT ? WR_EPROFILE : st, NULL, 0,
                        "the centred wheelset finds no contact: check the profiles' conventions");
  }
  g->zc0 = s0.zc;
  *out = g;
  return WR_OK;
}

wr_status wr_geom_set_rails(wr_geom *g, const wr_rail_pose rails[2]) {
  if (g == NULL) {
    return WR_EINVAL;
  }
  static const wr_rail_pose nominal[2] = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  if (rails == NULL) {
    rails = nominal;
  }
  for (int k = 0; k < 2; ++k) {
    const wr_rail_pose *r = &rails[k];
    if (!(fabs(r->y) < WR_RAIL_MAX_SHIFT) || !(fabs(r->z) < WR_RAIL_MAX_SHIFT) ||
        !(fabs(r->roll) < WR_RAIL_MAX_ROLL)) {
      return WR_EDOM;
    }
  }
  for (int k = 0; k < 2; ++k) {
    g->rails[k] = rails[k];
    wr_geom_rail_tf(&g->rt[k], g->sd[k].sign, &rails[k]);
  }
  return WR_OK;
}

void wr_geom_get_rails(const wr_geom *g, wr_rail_pose rails[2]) {
  if (g == NULL || rails == NULL) {
    return;
  }
  rails[0] = g->rails[0];
  rails[1] = g->rails[1];
}

static int bad_side(const wr_geom *g, int side) {
  return g == NULL || (side != WR_LEFT && side != WR_RIGHT);
}

double wr_geom_zc0(const wr_geom *g) {
  return g != NULL ? g->zc0 : NAN;
}
double wr_geom_rail_origin(const wr_geom *g, int side) {
  return bad_side(g, side) ? NAN : g->sd[side].sign * g->sd[side].yr0;
}
double wr_geom_tape_radius(const wr_geom *g) {
  return g != NULL ? g->r0 : NAN;
}
const wr_profile *wr_geom_wheel(const wr_geom *g, int side) {
  return bad_side(g, side) ? NULL : g->sd[side].wheel;
}
const wr_profile *wr_geom_rail(const wr_geom *g, int side) {
  return bad_side(g, side) ? NULL : g->sd[side].rail;
}
