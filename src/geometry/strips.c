/* strips.c -- the undeformed normal gap around a contact point, strip by
 * strip in the contact-patch frame (wheelrail/contact.h), for the
 * non-Hertzian and exact normal-contact models.
 *
 * The patch frame of contact k: origin at the rail contact point P, u along the
 * rail's unit tangent t (pointing to the field side), n = (t_z, -t_y) from rail
 * into wheel.  For each strip position u the line P + u t + zeta n meets the
 * rail at zeta_r and the wheel silhouette (at the current pose) at zeta_w;
 * the normal gap is h = zeta_w - zeta_r.  Both intersections are found by
 * Newton's method on the spline parameter, continued from the previous strip.
 * Longitudinally the gap is the parabola of the wheel's circumferential
 * curvature cos(gamma)/r (the rail is straight): ax = cos(gamma) / (2 r). */
#include <math.h>

#include "core/internal.h"
#include "geometry/geom_internal.h"

enum { CROSS_ITER_MAX = 40 };               /* Newton's steps of a crossing */
static const double CROSS_TOL = 1e-13;      /* a crossing's distance from the strip's line [m] */
static const double CROSS_SLOPE_MIN = 1e-6; /* |d distance / ds| below which the line is (nearly)
                                              tangent to the curve: no crossing */

/* The next strip's starting parameter from the last nh (0..4) converged ones
 * of the march, latest first: their cubic (quadratic, linear) extrapolation,
 * which often meets the crossing's test at once and otherwise takes a
 * Newton step or two less than the last strip's parameter. */
static double extrapolate(const double *h, int nh, double s0) {
  if (nh >= 4) {
    return 4.0 * (h[0] + h[2]) - 6.0 * h[1] - h[3];
  }
  if (nh == 3) {
    return 3.0 * (h[0] - h[1]) + h[2];
  }
  return nh == 2 ? 2.0 * h[0] - h[1] : nh == 1 ? h[0] : s0;
}

/* Push the rail and wheel parameters of a converged strip. */
static void push(double *hr, double *hw, int *nh, double sr, double sw) {
  for (int i = 3; i > 0; --i) {
    hr[i] = hr[i - 1];
    hw[i] = hw[i - 1];
  }
  hr[0] = sr;
  hw[0] = sw;
  *nh = *nh < 4 ? *nh + 1 : 4;
}

/* Solve (R(s) - Q) . t = 0 on the rail near s; returns zeta = (R - Q) . n. */
static int rail_cross(const side_data *sd, double Qy, double Qz, double ty, double tz, double *s,
                      size_t *hint, double *zeta, double *ang) {
  const wr_profile *r = sd->rail;
  double L = r->s[r->n - 1], ss = *s;
  double y, z, y1, z1;
  size_t i = *hint;
  for (int it = 0; it < CROSS_ITER_MAX; ++it) {
    i = wr_profile_segment_near(r, ss, i);
    wr_profile_eval_seg1(r, i, ss, &y, &z, &y1, &z1); /* no second derivatives needed */
    double f = (y + sd->yr0 - Qy) * ty + (z - Qz) * tz;
    if (fabs(f) < CROSS_TOL) {
      break; /* on the line */
    }
    double fp = y1 * ty + z1 * tz;
    if (!(fabs(fp) > CROSS_SLOPE_MIN)) {
      return -1;
    }
    double sn = ss - f / fp;
    if (sn < 0.0 || sn > L) {
      return -1;
    }
    ss = sn;
  }
  *s = ss;
  *hint = i;
  *zeta = (y + sd->yr0 - Qy) * tz - (z - Qz) * ty;
  /* the strip's surface angle (an output only): atan of the slope where the
   * surface rises along y, as atan2 there but cheaper */
  *ang = y1 > 0.0 ? -atan(z1 / y1) : -atan2(z1, y1);
  return 0;
}

/* Solve (W(s) - Q) . t = 0 on the wheel silhouette near s. */
static int wheel_cross(const wr_geom *g, const side_data *sd, const pose *p, double Qy, double Qz,
                       double ty, double tz, double *s, size_t *hint, double *zeta, sil_point *sp) {
  const wr_profile *w = sd->wheel;
  double L = w->s[w->n - 1], ss = *s;
  for (int it = 0; it < CROSS_ITER_MAX; ++it) {
    wr_geom_sil_cross(g, sd, p, ss, hint, sp);
    if (!sp->ok) {
      return -1;
    }
    double f = (sp->Y - Qy) * ty + (sp->Z - Qz) * tz;
    if (fabs(f) < CROSS_TOL) {
      break;
    }
    double fp = sp->dY * ty + sp->dZ * tz;
    if (!(fabs(fp) > CROSS_SLOPE_MIN)) {
      return -1;
    }
    double sn = ss - f / fp;
    if (sn < 0.0 || sn > L) {
      return -1;
    }
    ss = sn;
  }
  *s = ss;
  *zeta = (sp->Y - Qy) * tz - (sp->Z - Qz) * ty;
  return 0;
}

wr_status wr_geom_strips(const wr_geom *g, const wr_geom_state *st, int side, int k, double du,
                         double h_stop, double half_width, wr_strips *out) {
  if (g == NULL || st == NULL || out == NULL) {
    return WR_EINVAL;
  }
  out->n = 0;
  if (out->cap < 1) {
    return WR_ERANGE; /* no storage (wr_strips_init) */
  }
  if ((side != WR_LEFT && side != WR_RIGHT) || k < 0 || k >= st->n[side] || !(du > 0.0) ||
      !(h_stop > 0.0) || !(half_width > 0.0)) {
    return WR_EDOM;
  }
  const side_data *sd = &g->sd[side];
  const wr_contact_point *c = &st->c[side][k];
  /* in the rail's nominal frame (geom_internal.h, rail_tf): the surface
   * angles are turned back to the track's at the end */
  rail_tf rt;
  wr_geom_rail_tf(&rt, sd->sign, &st->rails[side]);
  pose p;
  wr_geom_pose_side(&p, sd, &rt, st->y, st->yaw, st->zc, st->roll);
  wr_profile_point rp;
  wr_profile_eval(sd->rail, c->s_rail, &rp);
  double Py = rp.y + sd->yr0, Pz = rp.z, ty = rp.ty, tz = rp.tz;
  sil_point sp0;
  size_t h0 = wr_profile_segment(sd->wheel, c->s_wheel);
  wr_geom_sil_eval(g, sd, &p, c->s_wheel, &h0, &sp0);
  /* march from the reference point to each side, straight into out: the
   * left march's strips first (outward, reversed at the end), then the right
   * one's (at most kmax + (kmax + 1) <= cap strips) */
  static const int dirs[2] = {-1, 1};
  int cnt[2] = {0, 0};
  int kmax = (int)floor(half_width / du);
  if (2 * kmax + 1 > out->cap) {
    kmax = (out->cap - 1) / 2;
  }
  int truncated = 0;
  /* each march starts its Newton iterations from the extrapolation of the
   * strips before (the one to the right from u = 0 and the left one's -du) */
  double hr[4] = {c->s_rail, NAN, NAN, NAN}, hw[4] = {c->s_wheel, NAN, NAN, NAN};
  double rm1 = NAN, wm1 = NAN;
  int nh = 1;
  size_t rh0 = wr_profile_segment(sd->rail, c->s_rail), wh0 = h0;
  for (int d = 0; d < 2; ++d) {
    double sr = c->s_rail, sw = c->s_wheel, hprev = -INFINITY;
    size_t rh = rh0, wh = wh0;
    int rising = 0;
    if (d == 1) {
      nh = 0;
    }
    for (int j = (d == 0 ? 1 : 0); j <= kmax; ++j) {
      double u = dirs[d] * j * du;
      double Qy = Py + u * ty, Qz = Pz + u * tz;
      double zr, zw, ang;
      sil_point sp;
      /* the extrapolated start; should Newton's method fail from it, the last
       * strip's parameter (the plain continuation) */
      double sr0 = nh > 0 ? hr[0] : c->s_rail, sw0 = nh > 0 ? hw[0] : c->s_wheel;
      sr = extrapolate(hr, nh, c->s_rail);
      if (rail_cross(sd, Qy, Qz, ty, tz, &sr, &rh, &zr, &ang) != 0) {
        sr = sr0;
        if (nh < 2 || rail_cross(sd, Qy, Qz, ty, tz, &sr, &rh, &zr, &ang) != 0) {
          break;
        }
      }
      sw = extrapolate(hw, nh, c->s_wheel);
      if (wheel_cross(g, sd, &p, Qy, Qz, ty, tz, &sw, &wh, &zw, &sp) != 0) {
        sw = sw0;
        if (nh < 2 || wheel_cross(g, sd, &p, Qy, Qz, ty, tz, &sw, &wh, &zw, &sp) != 0) {
          break;
        }
      }
      if (d == 1 && j == 0 && isfinite(rm1)) {
        hr[0] = rm1; /* the right march: -du, then 0 */
        hw[0] = wm1;
        nh = 1;
      }
      push(hr, hw, &nh, sr, sw);
      if (d == 0 && j == 1) {
        rm1 = sr;
        wm1 = sw;
      }
      double h = zw - zr;
      if (h > h_stop) {
        break;
      }
      /* a positive local maximum: the next contact's region starts */
      if (h < hprev) {
        if (rising && hprev > 0.0) {
          break;
        }
      } else if (j > 1) {
        rising = 1;
      }
      int m = cnt[0] * d + cnt[d]++;
      out->u[m] = u;
      out->h[m] = h;
      double pty = sp.y1 / sqrt(sp.y1 * sp.y1 + sp.z1 * sp.z1); /* the unit tangent's y */
      out->ax[m] = 0.5 * pty / sp.r;
      out->xc[m] = sp.lead - sp0.lead;
      out->r[m] = sp.r;
      out->ang[m] = ang;
      /* the wheel's slope in the patch frame: (W' . n) / (W' . t), n = (tz, -ty) */
      double wt = sp.dY * ty + sp.dZ * tz, wn = sp.dY * tz - sp.dZ * ty;
      out->wslope[m] = fabs(wt) > 0.0 ? wn / wt : 0.0;
      hprev = h;
      if (j == kmax) {
        truncated = 1;
      }
    }
  }
  /* the left march into increasing u */
  double *const arr[WR_STRIPS_NARRAYS] = {out->u,  out->r,   out->h,     out->ax,
                                          out->xc, out->ang, out->wslope};
  for (int a = 0; a < WR_STRIPS_NARRAYS; ++a) {
    for (int i = 0, m = cnt[0] - 1; i < m; ++i, --m) {
      double t = arr[a][i];
      arr[a][i] = arr[a][m];
      arr[a][m] = t;
    }
  }
  out->iref = cnt[0];
  int n = cnt[0] + cnt[1];
  if (rt.rolled) {
    for (int m = 0; m < n; ++m) {
      out->ang[m] -= rt.phi;
    }
  }
  out->n = n;
  out->du = du;
  if (n == 0) {
    return WR_NOCONTACT;
  }
  return truncated ? WR_ERANGE : WR_OK;
}
