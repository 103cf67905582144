/* strips.c -- analysis of a strip gap shared by the semi-Hertzian and
 * Kik-Piotrowski models: validation, the refined minimum (point of maximum
 * interpenetration), the width of a level set, and the patch from per-strip
 * semi-ellipses (normal/normal_internal.h).
 *
 * The refinements use the parabola through three neighbouring strips, which
 * reproduces a quadratic gap exactly: the Hertz limits of both models then do
 * not depend on where the strips fall relative to the minimum. */
#include <math.h>

#include "core/internal.h"
#include "normal/normal_internal.h"

wr_status wr_strips_check(const wr_strips *s) {
  if (s->n < 1 || s->n > s->cap || !(s->du > 0.0) || !isfinite(s->du) || s->iref < 0 ||
      s->iref >= s->n) {
    return WR_EDOM;
  }
  for (int j = 0; j < s->n; ++j) {
    if (!isfinite(s->u[j]) || !isfinite(s->h[j]) || !isfinite(s->ax[j]) || !isfinite(s->xc[j])) {
      return WR_EDOM;
    }
    if (j > 0 && fabs(s->u[j] - s->u[j - 1] - s->du) > 1e-6 * s->du) {
      return WR_EDOM;
    }
  }
  return WR_OK;
}

void wr_gap_min(const wr_strips *s, double shift, int *jout, double *hmin, double *u0) {
  int j = 0;
  for (int i = 1; i < s->n; ++i) {
    if (s->h[i] < s->h[j]) {
      j = i;
    }
  }
  *jout = j;
  *hmin = s->h[j] - shift;
  *u0 = s->u[j];
  if (j > 0 && j < s->n - 1) {
    double fm = s->h[j - 1], f0 = s->h[j], fp = s->h[j + 1];
    double c2 = fp - 2.0 * f0 + fm; /* > 0 at a strict discrete minimum */
    if (c2 > 0.0) {
      double t = -0.5 * (fp - fm) / c2; /* |t| <= 1/2 since f0 is the smallest */
      *hmin = f0 - 0.125 * (fp - fm) * (fp - fm) / c2 - shift;
      *u0 = s->u[j] + t * s->du;
    }
  }
}

/* Root t in [t0, t0 + 1] of the parabola q(t) = f0 + t (fp - fm)/2 + t^2 (fp - 2 f0 + fm)/2
 * (nodes at t = -1, 0, 1), given q(t0), q(t0 + 1) of opposite signs; linear
 * interpolation when the parabola has no root there. */
static double cross_t(double fm, double f0, double fp, double t0, double qa, double qb) {
  double c1 = 0.5 * (fp - fm), c2 = 0.5 * (fp - 2.0 * f0 + fm);
  double tl = t0 + qa / (qa - qb);
  if (fabs(c2) > 1e-12 * (fabs(c1) + fabs(f0))) {
    double disc = c1 * c1 - 4.0 * c2 * f0;
    if (disc >= 0.0) {
      double sq = sqrt(disc);
      double qq = -0.5 * (c1 + (c1 >= 0.0 ? sq : -sq));
      double r1 = qq / c2, r2 = qq != 0.0 ? f0 / qq : r1;
      if (r1 >= t0 && r1 <= t0 + 1.0) {
        return r1;
      }
      if (r2 >= t0 && r2 <= t0 + 1.0) {
        return r2;
      }
    }
    return tl;
  }
  if (c1 != 0.0) {
    double r = -f0 / c1;
    if (r >= t0 && r <= t0 + 1.0) {
      return r;
    }
  }
  return tl;
}

double wr_gap_width(const wr_strips *s, double shift, double level, int *edge, double *dwidth) {
  const int n = s->n;
  const double c = shift + level; /* set: h[j] < c */
  double w = 0.0, dw = 0.0;
  if (dwidth != NULL) {
    *dwidth = 0.0;
  }
  if (n == 1) {
    if (s->h[0] < c) {
      *edge = 1;
      return s->du;
    }
    return 0.0;
  }
  if (s->h[0] < c || s->h[n - 1] < c) {
    *edge = 1;
  }
  /* position of each crossing, in strip units from u[0]; the set starts at the
   * outer edge -1/2 when h[0] < c */
  double start = s->h[0] < c ? -0.5 : 0.0;
  int inside = s->h[0] < c;
  for (int j = 0; j + 1 < n; ++j) {
    int in1 = s->h[j + 1] < c;
    if (in1 == inside) {
      continue;
    }
    /* the parabola through the inside strip and its neighbours (the same
     * choice for a left and a right crossing: mirror symmetric) */
    int m = in1 ? j + 1 : j;
    m = m < 1 ? 1 : (m > n - 2 ? n - 2 : m);
    double t, slope;
    if (n >= 3) {
      double fm = s->h[m - 1] - c, f0 = s->h[m] - c, fp = s->h[m + 1] - c;
      double tl = cross_t(fm, f0, fp, (double)(j - m), s->h[j] - c, s->h[j + 1] - c);
      slope = 0.5 * (fp - fm) + (fp - 2.0 * f0 + fm) * tl; /* dh/dt at the crossing */
      t = tl + m;
    } else { /* n == 2: linear */
      t = j + (s->h[j] - c) / ((s->h[j] - c) - (s->h[j + 1] - c));
      slope = s->h[j + 1] - s->h[j];
    }
    if (slope != 0.0) {
      dw += 1.0 / fabs(slope);
    }
    if (in1) {
      start = t;
    } else {
      w += t - start;
    }
    inside = in1;
  }
  if (inside) {
    w += (n - 0.5) - start;
  }
  if (dwidth != NULL) {
    *dwidth = dw * s->du; /* d(t du)/dc = du / |dh/dt| per crossing */
  }
  return w * s->du;
}

/* Vertex value of the parabola through q[k-1], q[k], q[k+1] (nodes -1, 0, 1)
 * when it is a maximum within half a strip; q[k] otherwise.  *t its position. */
static double vertex_max(double qm, double q0, double qp, double *t) {
  double c2 = qp - 2.0 * q0 + qm;
  *t = 0.0;
  if (c2 < 0.0) {
    double tt = -0.5 * (qp - qm) / c2;
    if (fabs(tt) <= 0.5) {
      *t = tt;
      return q0 - 0.125 * (qp - qm) * (qp - qm) / c2;
    }
  }
  return q0;
}

void wr_patch_from_strips(const wr_strips *s, wr_patch *p) {
  const int n = s->n;
  const double du = s->du;
  /* on entry the half lengths l[j] in p->xr and the maxima in p->pm (the
   * patch's own storage as scratch: no arrays on the stack), turned into the
   * extent [xl, xr] in the same pass; the l the refinements of p0 and a need
   * (the largest strips' neighbours) are kept on the way */
  double *xl = p->xl, *xr = p->xr, *pm = p->pm;
  double fn = 0.0, area = 0.0, fu = 0.0, fx = 0.0;
  double xmin = INFINITY, xmax = -INFINITY;
  int kp = -1, kl = -1;
  double lprev = 0.0, lkl = 0.0, kp_lm = 0.0, kp_lp = 0.0, kl_lm = 0.0, kl_lp = 0.0;
  for (int j = 0; j < n; ++j) {
    const double lj = xr[j];
    if (j == kp + 1) {
      kp_lp = lj;
    }
    if (j == kl + 1) {
      kl_lp = lj;
    }
    p->u[j] = s->u[j];
    if (lj > 0.0) {
      double f = 0.5 * WR_PI * pm[j] * lj * du;
      xl[j] = s->xc[j] - lj;
      xr[j] = s->xc[j] + lj;
      fn += f;
      area += 2.0 * lj * du;
      fu += f * s->u[j];
      fx += f * s->xc[j];
      /* (finite values: plain comparisons, not the libm calls of fmin/fmax) */
      xmin = xl[j] < xmin ? xl[j] : xmin;
      xmax = xr[j] > xmax ? xr[j] : xmax;
      if (kp < 0 || pm[j] > pm[kp]) {
        kp = j;
        kp_lm = lprev;
      }
      if (kl < 0 || lj > lkl) {
        kl = j;
        lkl = lj;
        kl_lm = lprev;
      }
    } else {
      xl[j] = xr[j] = s->xc[j];
      pm[j] = 0.0;
    }
    lprev = lj;
  }
  p->nstrip = n;
  p->du = du;
  p->fn = fn;
  p->area = area;
  p->elliptic = 0;
  p->b = p->delta = p->stiffness = 0.0;
  if (kp < 0) {
    p->p0 = p->a = 0.0;
    p->u_p0 = p->u_c = s->u[s->iref];
    p->x_p0 = p->x_c = s->xc[s->iref];
    return;
  }
  double t = 0.0;
  p->p0 = pm[kp];
  if (kp > 0 && kp < n - 1 && kp_lm > 0.0 && kp_lp > 0.0) {
    p->p0 = sqrt(vertex_max(pm[kp - 1] * pm[kp - 1], pm[kp] * pm[kp], pm[kp + 1] * pm[kp + 1], &t));
  }
  p->u_p0 = s->u[kp] + t * du;
  p->x_p0 = s->xc[kp];
  p->u_c = fu / fn;
  p->x_c = fx / fn;
  double lmax = lkl;
  if (kl > 0 && kl < n - 1 && kl_lm > 0.0 && kl_lp > 0.0) {
    lmax = sqrt(vertex_max(kl_lm * kl_lm, lkl * lkl, kl_lp * kl_lp, &t));
  }
  p->a = fmax(0.5 * (xmax - xmin), lmax);
}
