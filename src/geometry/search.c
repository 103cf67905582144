/* search.c -- the rigid contact search of a wheelset on straight track.
 *
 * Algorithm (docs/geometry.md sec. 3):
 *  1. Silhouettes of both wheels for the yaw angle (geom.c, eqs G1-G3), at the
 *     profile knots; cached while the yaw does not change (side_data.kYw).
 *  2. Discrete scan: at the current roll, the vertical gap between each knot's
 *     silhouette point and the rail's top envelope; every local minimum of the
 *     gap along the wheel is a candidate contact: tread, flange, and the
 *     concave throat between them (a concave region has a wide, flat gap whose
 *     minimum the scan finds like any other; [MontenegroCalcada2023] sec. 2.1.2 needs a
 *     separate concave search only because it works with convex surface
 *     normals).
 *  3. Refinement: each candidate's gap is minimised on the splines, i.e. the
 *     root of d gap / ds = m_rail Y'(s) - Z'(s) = 0 (equal slopes: tangency):
 *     Newton's method with the exact second derivative from the minimum of a
 *     nearby pose, else bracketed by walking along the knots and solved by the
 *     Illinois method.
 *  4. Roll: F(roll) = min gap right - min gap left is decreasing in roll; a
 *     Newton iteration with the envelope-theorem derivative d gap/d roll at the
 *     minimising material point, safeguarded by bisection on a bracket, gives
 *     F = 0 (starting from the last solve's roll, extrapolated linearly from
 *     the last two in a sweep of constant step).  The height then puts both
 *     minima at zero gap.
 *  5. Check: a final scan at the converged roll; a local minimum not yet known
 *     and lower than the contact restarts 3-4 with it (the contact jumped, e.g.
 *     from the tread to the flange).
 * Rail poses (wr_geom_set_rails; docs/geometry.md sec. 4): everything runs in
 * each rail's nominal frame, with the wheelset's pose taken relative to the
 * rail (wr_geom_pose_side); on a rolled rail the gap is not linear in the
 * height, and eval_roll takes Newton's steps on each rolled side's height so
 * that F in step 4 compares touching heights.
 * The functions do not allocate. */
#include <math.h>
#include <string.h>

#include "core/internal.h"
#include "geometry/geom_internal.h"

/* The search's limits and tolerances (lengths in metres: of the profiles'
 * arc-length parameter s, or of a gap).  The values were set when the search
 * was validated against the brute force (tests/geometry/test_search.c). */
enum {
  MAXC = 10,            /* candidate contacts per wheel */
  NEWTON_MAX = 8,       /* Newton's steps of a warm refinement */
  WALK_MAX = 64,        /* segments walked along the knots to bracket a minimum */
  ILLINOIS_MAX = 60,    /* Illinois iterations on a bracket */
  PASS_MAX = 5,         /* roll passes (tracked, then rescanning at every roll) */
  TRACKED_MAX = 16,     /* roll iterations of a tracked pass before it goes robust */
  HEIGHT_ITER_MAX = 20, /* Newton's steps on a side's height (rolled rail) */
  KNOWN_KNOTS = 2       /* a scanned minimum within this many knots of a candidate is known */
};
static const double SLOPE_TOL = 1e-12;    /* |d gap / ds| at a refined minimum (s within
                                             1e-12 m / relative curvature [1/m] of it) */
static const double STEP_TOL = 1e-14;     /* a refinement's last step or bracket in s [m] */
static const double NEWTON_REACH = 5e-3;  /* a warm Newton step longer than this has left the
                                             minimum's neighbourhood [m] */
static const double SCAN_SLACK = 1e-4;    /* margin of the scan's knot range [m] */
static const double LAZY_MARGIN = 1e-5;   /* a predicted gap this far above the lowest (plus
                                             2 |d roll| m) is not refined (refine_all) [m] */
static const double SAME_MIN = 1e-7;      /* two minima closer in s are one (s converges to
                                             << 1e-7 m) [m] */
static const double WINDOW = 3e-3;        /* candidates of a scan within this of the lowest
                                             gap (what a roll change can bring) [m] */
static const double ROLL_MAX = 0.03;      /* half width of the roll bracket [rad] */
static const double WARM_DY = 2e-3;       /* the last solve starts the next one unless y ... [m] */
static const double WARM_DYAW = 10e-3;    /* ... or the yaw jumped farther [rad] */
static const double SWEEP_RTOL = 1e-6;    /* two steps equal to this (relative): a sweep */
static const double EXTRAP_MAX = 5e-3;    /* a contact that moved farther between the last two
                                             solves is not extrapolated [m] */
static const double BRACKET_MIN = 1e-13;  /* a narrower roll bracket has collapsed [rad] */
static const double NEW_MIN_SLACK = 1e-9; /* the final scan refines minima up to max_gap + this
                                             above the contact [m] */
static const double HEIGHT_TOL = 0.25;    /* the height steps' gap tolerance, in units of opt.tol */

typedef struct cand {
  size_t seg;       /* wheel segment containing s */
  double s;         /* wheel parameter */
  double g;         /* vertical gap at the current pose */
  double droll;     /* d gap / d roll (track roll), material point fixed */
  double sr, slope; /* rail parameter and slope dz/dy there */
  int edge;         /* the minimum sits at the end of the valid data */
  int warm;         /* s is a refined minimum from an earlier pose */
  double fslope;    /* d^2 gap / ds^2 at the last refined minimum (secant estimate; NaN: none) */
  size_t rseg;      /* rail segment of sr (a hint) */
} cand;

typedef struct gp_ctx {
  const wr_geom *g;
  const side_data *sd;
  const pose *p;
  double sr;           /* last rail parameter (starting guess) */
  size_t whint, rhint; /* segment hints on wheel and rail */
  /* the last successful evaluation: wheel parameter, silhouette point, rail
   * height and slope there (the refined candidate without re-evaluating) */
  int lok;
  double ls, lY, lZ, lz, lm;
} gp_ctx;

/* Keep the successful evaluation at s (cand_from_ctx takes it from here). */
static void remember(gp_ctx *c, double s, double Y, double Z, double z, double m) {
  c->lok = 1;
  c->ls = s;
  c->lY = Y;
  c->lZ = Z;
  c->lz = z;
  c->lm = m;
}

/* d gap / ds at wheel parameter s; NaN where there is no silhouette or rail. */
static double gap_slope(double s, gp_ctx *c) {
  double Y, Z, dY, dZ;
  c->lok = 0;
  if (!wr_geom_sil_pos(c->g, c->sd, c->p, s, &c->whint, &Y, &Z, &dY, &dZ)) {
    return NAN;
  }
  double z, m;
  if (wr_geom_rail_at(c->sd, Y - c->sd->yr0, &c->sr, &c->rhint, &z, &m, NULL) != 0) {
    return NAN;
  }
  remember(c, s, Y, Z, z, m);
  return m * dY - dZ;
}

/* d gap / ds at s and, in *fp, its exact derivative d^2 gap / ds^2 =
 * m' Y'^2 + m Y'' - Z'' (m the rail's slope dz/dy, m' its derivative);
 * NaN where there is no silhouette or rail. */
static double gap_slope2(double s, gp_ctx *c, double *fp) {
  double Y, Z, dY, dZ, d2Y, d2Z;
  c->lok = 0;
  *fp = NAN;
  if (!wr_geom_sil_pos2(c->g, c->sd, c->p, s, &c->whint, &Y, &Z, &dY, &dZ, &d2Y, &d2Z)) {
    return NAN;
  }
  double z, m, dm;
  if (wr_geom_rail_at(c->sd, Y - c->sd->yr0, &c->sr, &c->rhint, &z, &m, &dm) != 0) {
    return NAN;
  }
  remember(c, s, Y, Z, z, m);
  *fp = dm * dY * dY + m * d2Y - d2Z;
  return m * dY - dZ;
}

/* The candidate's gap data from the context's last evaluation, at c->s. */
static void cand_from_ctx(const side_data *sd, const pose *p, const gp_ctx *x, cand *c) {
  c->s = x->ls;
  c->seg = x->whint;
  c->g = x->lz - x->lZ;
  c->sr = x->sr;
  c->rseg = x->rhint;
  c->slope = x->lm;
  /* as gap_at */
  c->droll = sd->sign * (-x->lm * (x->lZ - p->zc) - (x->lY - p->yl));
}

/* Gap and derivative data of the silhouette point at s. Returns 0 or -1. */
static int gap_at(const wr_geom *g, const side_data *sd, const pose *p, double s, cand *c) {
  sil_point sp;
  size_t wh = c->seg, rh = 0;
  wr_geom_sil_eval(g, sd, p, s, &wh, &sp);
  if (!sp.ok) {
    return -1;
  }
  double z, m, sr = c->sr;
  if (!isfinite(sr)) {
    sr = 0.5 * sd->rail->s[sd->rail->n - 1];
  }
  if (wr_geom_rail_at(sd, sp.Y - sd->yr0, &sr, &rh, &z, &m, NULL) != 0) {
    return -1;
  }
  c->s = s;
  c->seg = wh;
  c->g = z - sp.Z;
  c->sr = sr;
  c->rseg = rh;
  c->slope = m;
  /* d/d(local roll) of (z_rail(Y) - Z) with the material point fixed:
   * dY = -(Z - zc) droll, dZ = (Y - yl) droll; track roll = sign * local roll */
  c->droll = sd->sign * (-m * (sp.Z - p->zc) - (sp.Y - p->yl));
  return 0;
}

/* Refine a candidate: minimise the gap near c->s.  Returns 0, or -1 when the
 * candidate has no minimum nearby (it vanished or merged).  A warm candidate
 * (a minimum of a nearby pose) takes Newton's steps with the exact second
 * derivative; the others, and a warm one whose steps leave its
 * neighbourhood or meet a maximum, walk the knots to a bracket and refine it
 * by the Illinois method. */
static int refine(wr_geom *g, const side_data *sd, const pose *p, cand *c) {
  const wr_profile *w = sd->wheel;
  gp_ctx ctx = {g, sd, p, c->sr, c->seg, 0, 0, NAN, NAN, NAN, NAN, NAN};
  if (!isfinite(ctx.sr)) {
    ctx.sr = 0.5 * sd->rail->s[sd->rail->n - 1];
  }
  long i = (long)c->seg;
  long last = (long)w->n - 2;
  double a, b, fa, fb;
  int edge = 0;
  double fslope = NAN;
  if (c->warm) {
    /* a refined minimum from a nearby pose: Newton's steps on d gap/ds from
     * it with the exact second derivative converge in one to three steps;
     * they must stay nearby with a positive slope (a minimum), else the
     * bracketing walk below takes over from where they got to */
    const double L = w->s[w->n - 1];
    double x1 = fmin(fmax(c->s, 0.0), L), sl, f1 = gap_slope2(x1, &ctx, &sl);
    int conv = !isnan(f1) && fabs(f1) < SLOPE_TOL;
    /* Newton's steps with the exact d^2 gap / ds^2 */
    for (int it = 0; it < NEWTON_MAX && !conv && !isnan(f1) && sl > 0.0; ++it) {
      double x2 = x1 - f1 / sl;
      if (!(x2 >= 0.0 && x2 <= L) || fabs(x2 - x1) > NEWTON_REACH) {
        break;
      }
      double sl2, f2 = gap_slope2(x2, &ctx, &sl2);
      if (isnan(f2)) {
        break;
      }
      conv = fabs(f2) < SLOPE_TOL || fabs(x2 - x1) < STEP_TOL;
      x1 = x2;
      f1 = f2;
      sl = sl2;
    }
    if (conv && sl > 0.0 && ctx.lok && ctx.ls == x1) {
      cand_from_ctx(sd, p, &ctx, c);
      c->edge = 0;
      c->warm = 1;
      c->fslope = sl;
      return 0;
    }
    i = (long)wr_profile_segment(w, fmin(fmax(x1, 0.0), L));
    if (i > last) {
      i = last;
    }
  }
  a = w->s[i];
  b = w->s[i + 1];
  fa = gap_slope(a, &ctx);
  fb = gap_slope(b, &ctx);
  for (int walk = 0; walk < WALK_MAX; ++walk) {
    if (isnan(fa) && isnan(fb)) {
      return -1;
    }
    if (!isnan(fa) && fa > 0.0) { /* gap still decreasing to the left */
      if (i == 0) {
        edge = 1;
        break;
      }
      --i;
      b = a;
      fb = fa;
      a = w->s[i];
      fa = gap_slope(a, &ctx);
      if (isnan(fa)) {
        edge = 1; /* minimum at the start of the valid data */
        break;
      }
      continue;
    }
    if (!isnan(fb) && fb < 0.0) {
      if (i == last) {
        edge = 2;
        break;
      }
      ++i;
      a = b;
      fa = fb;
      b = w->s[i + 1];
      fb = gap_slope(b, &ctx);
      if (isnan(fb)) {
        edge = 2;
        break;
      }
      continue;
    }
    if (isnan(fa)) {
      edge = 1;
      break;
    }
    if (isnan(fb)) {
      edge = 2;
      break;
    }
    break; /* fa <= 0 <= fb: bracketed */
  }
  double s;
  if (edge == 1) {
    s = isnan(fa) ? b : a;
  } else if (edge == 2) {
    s = isnan(fb) ? a : b;
  } else if (fa == 0.0) {
    s = a;
  } else if (fb == 0.0) {
    s = b;
  } else {
    /* Illinois (modified regula falsi): keeps the bracket and converges
     * superlinearly; d gap/ds is nearly linear over one segment, so the first
     * secant step is already close.  Hand-written rather than GSL's Brent to
     * keep the hot path free of indirect calls and segment re-searches. */
    double x0 = a, f0 = fa, x1 = b, f1 = fb;
    double xp = b, fpv = fb; /* the last true evaluation (Illinois halves f0, f1) */
    int side = 0;
    s = a - fa * (b - a) / (fb - fa);
    for (int it = 0; it < ILLINOIS_MAX; ++it) {
      double x = (f0 * x1 - f1 * x0) / (f0 - f1);
      double fx = gap_slope(x, &ctx);
      if (isnan(fx)) {
        break;
      }
      s = x;
      if (x != xp) {
        fslope = (fx - fpv) / (x - xp);
      }
      xp = x;
      fpv = fx;
      /* |d gap/ds| < SLOPE_TOL puts s within 1e-12 m / (relative curvature
       * in 1/m) of the minimum, and the gap within ~1e-24 m of it */
      if (fabs(fx) < SLOPE_TOL || x1 - x0 < STEP_TOL) {
        break;
      }
      if ((fx > 0.0) == (f1 > 0.0)) {
        x1 = x;
        f1 = fx;
        if (side == 1) {
          f0 *= 0.5;
        }
        side = 1;
      } else {
        x0 = x;
        f0 = fx;
        if (side == -1) {
          f1 *= 0.5;
        }
        side = -1;
      }
    }
  }
  if (ctx.lok && ctx.ls == s) {
    cand_from_ctx(sd, p, &ctx, c); /* s is the last point evaluated */
  } else {
    c->sr = ctx.sr;
    c->seg = ctx.whint;
    if (gap_at(g, sd, p, s, c) != 0) {
      return -1;
    }
  }
  c->edge = edge != 0;
  c->warm = 1;
  c->fslope = fslope > 0.0 ? fslope : NAN;
  return 0;
}

/* First knot index in [kv0, kv1] with q >= v (q increasing there). */
static size_t lower_knot(const side_data *sd, double v) {
  size_t lo = sd->kv0, hi = sd->kv1;
  if (sd->kq[lo] >= v) {
    return lo;
  }
  if (sd->kq[hi] < v) {
    return hi;
  }
  while (hi - lo > 1) {
    size_t mid = (lo + hi) / 2;
    if (sd->kq[mid] < v) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return hi;
}

/* Insert (i, gi) into the list sorted by gap, keeping the `max` lowest. */
static void insert_min(size_t *idx, double *gap, int *m, int max, size_t i, double gi) {
  int pos = *m < max ? *m : max;
  while (pos > 0 && gap[pos - 1] > gi) {
    if (pos < max) {
      gap[pos] = gap[pos - 1];
      idx[pos] = idx[pos - 1];
    }
    --pos;
  }
  if (pos < max) {
    gap[pos] = gi;
    idx[pos] = i;
    if (*m < max) {
      ++*m;
    }
  }
}

/* The silhouette at knots [i0, i1) before roll and translation (eqs G1, G3),
 * into the side's cache; branch-free, NaN where there is no silhouette point. */
static void sil_knots(side_data *sd, const pose *p, size_t i0, size_t i1) {
  const double *restrict q = sd->kq, *restrict r = sd->kr, *restrict u = sd->ku;
  const double ty = p->ty, cy = p->cy, sy = p->sy;
  double *restrict Yw = sd->kYw, *restrict Zw = sd->kZw;
  for (size_t i = i0; i < i1; ++i) {
    double S = ty * u[i];
    double C = sqrt(1.0 - S * S);
    Yw[i] = q[i] * cy + r[i] * S * sy;
    Zw[i] = r[i] * C;
  }
}

/* Discrete scan: the vertical gap between each knot's silhouette point (eqs
 * G1, G3 at the knot) and the rail's top envelope (linear between its grid
 * points); local minima along the wheel (knot index, gap), sorted by gap. */
static int scan(side_data *sd, const pose *p, size_t *idx, double *gap, int max) {
  size_t n = sd->wheel->n;
  size_t i0 = 0, i1 = n; /* knots that can lie over the rail */
  double ymin = sd->yr0 + sd->e_y0, ymax = ymin + sd->e_h * (double)(sd->ne - 1);
  if (sd->kmono) {
    /* Y = (q cy + r S sy) cr - r C sr + yl: bound q with |r S sy| <= r |sy|
     * and r in [krmin, krmax] */
    double rs_lo = fmin(sd->krmin * p->sr, sd->krmax * p->sr);
    double rs_hi = fmax(sd->krmin * p->sr, sd->krmax * p->sr);
    double slack = sd->krmax * fabs(p->sy) + SCAN_SLACK;
    double c = p->cr * p->cy;
    i0 = lower_knot(sd, (ymin - p->yl + rs_lo) / c - slack);
    i0 = i0 > 0 ? i0 - 1 : 0;
    i1 = lower_knot(sd, (ymax - p->yl + rs_hi) / c + slack) + 2;
    if (i1 > n) {
      i1 = n;
    }
  }
  const double *ez = sd->e_z, *ed = sd->e_d;
  double *wt = sd->wt, *wz = sd->wz;
  double inv_h = 1.0 / sd->e_h, off = sd->yr0 + sd->e_y0, tmax = (double)(sd->ne - 1);
  const double cr = p->cr, sr = p->sr, yl = p->yl, zc = p->zc;
  /* pass 1, branch-free (vectorisable): the silhouette at the knots before
   * roll and translation, cached while the yaw stays (NaN propagates where
   * there is no silhouette point), then rolled and translated into the
   * envelope coordinate */
  if (!(p->cy == sd->kcy && p->sy == sd->ksy)) {
    sil_knots(sd, p, i0, i1);
    sd->kcy = p->cy;
    sd->ksy = p->sy;
    sd->kc0 = i0;
    sd->kc1 = i1;
  } else if (!(i0 >= sd->kc0 && i1 <= sd->kc1)) {
    /* another scan at this yaw over more knots: extend the cached range */
    size_t lo = i0 < sd->kc0 ? i0 : sd->kc0, hi = i1 > sd->kc1 ? i1 : sd->kc1;
    sil_knots(sd, p, lo, sd->kc0);
    sil_knots(sd, p, sd->kc1, hi);
    sd->kc0 = lo;
    sd->kc1 = hi;
  }
  {
    const double *restrict Yw = sd->kYw, *restrict Zw = sd->kZw;
    double *restrict wtr = wt, *restrict wzr = wz;
    for (size_t i = i0; i < i1; ++i) {
      wtr[i] = ((Yw[i] * cr - Zw[i] * sr + yl) - off) * inv_h;
      wzr[i] = Yw[i] * sr + Zw[i] * cr + zc;
    }
  }
  /* pass 2: envelope lookup and local minima */
  int m = 0;
  double g2 = INFINITY, g1 = INFINITY; /* gaps at knots i-2 and i-1 */
  for (size_t i = i0; i < i1; ++i) {
    double gi = INFINITY, t = wt[i];
    if (t >= 0.0 && t < tmax) { /* false for NaN */
      long k = (long)t;         /* signed: one instruction (unsigned is a branchy sequence) */
      double dz = ed[k];        /* ez[k + 1] - ez[k], INFINITY where either is */
      if (dz != INFINITY) {
        gi = ez[k] + (t - (double)k) * dz - wz[i];
      }
    }
    if (g1 != INFINITY && g1 <= g2 && g1 < gi) {
      insert_min(idx, gap, &m, max, i - 1, g1);
    }
    g2 = g1;
    g1 = gi;
  }
  if (g1 != INFINITY && g1 <= g2) {
    insert_min(idx, gap, &m, max, i1 - 1, g1);
  }
  return m;
}

/* Candidate from knot i: start in the segment to the right of the knot, or the
 * left one for the last knot. */
static void cand_init(const side_data *sd, size_t i, cand *c) {
  size_t n = sd->wheel->n;
  c->seg = i + 1 < n ? i : n - 2;
  c->s = sd->wheel->s[i];
  c->sr = NAN;
  c->g = INFINITY;
  c->edge = 0;
  c->warm = 0;
  c->fslope = NAN;
  c->rseg = 0;
}

static int known(const cand *c, int nc, size_t knot) {
  for (int k = 0; k < nc; ++k) {
    long d = (long)c[k].seg - (long)knot;
    if (d >= -KNOWN_KNOTS && d <= KNOWN_KNOTS) {
      return 1;
    }
  }
  return 0;
}

/* Refine the candidates, drop vanished ones and duplicates; index of the
 * lowest.  lazy: a refined candidate that the roll step `droll` cannot make
 * the lowest only gets its gap predicted, g + (dg/droll) droll: within one
 * wheel, gaps move relative to each other by at most ~1.5 m x droll (the
 * lever arm of the points' lateral shift times the rail slope difference). */
static int refine_all(wr_geom *g, const side_data *sd, const pose *p, cand *c, int *nc, int lazy,
                      double droll) {
  /* lazy == 2: confirm at an unchanged pose, refining only predicted ones */
  double gmin_pred = INFINITY;
  if (lazy == 1) {
    for (int k = 0; k < *nc; ++k) {
      if (c[k].warm && isfinite(c[k].g)) {
        gmin_pred = fmin(gmin_pred, c[k].g + c[k].droll * droll);
      }
    }
  }
  double margin = LAZY_MARGIN + 2.0 * fabs(droll);
  int m = 0;
  for (int k = 0; k < *nc; ++k) {
    cand t = c[k];
    if (lazy == 2 && t.warm == 1) {
      c[m++] = t; /* refined at this very pose already */
      continue;
    }
    if (lazy == 1 && t.warm && isfinite(t.g) && t.g + t.droll * droll > gmin_pred + margin) {
      t.g += t.droll * droll;
      t.warm = 2; /* predicted, not refined at this pose */
      c[m++] = t;
      continue;
    }
    if (refine(g, sd, p, &t) != 0) {
      continue;
    }
    int dup = 0;
    for (int j = 0; j < m; ++j) {
      if (fabs(c[j].s - t.s) < SAME_MIN) { /* the same minimum */
        dup = 1;
        break;
      }
    }
    if (!dup) {
      c[m++] = t;
    }
  }
  *nc = m; /* warm and predicted candidates may repeat a minimum: finish() reports it once */
  int best = -1;
  for (int k = 0; k < m; ++k) {
    if (best < 0 || c[k].g < c[best].g) {
      best = k;
    }
  }
  return best;
}

static void sort_cands(cand *c, int n) {
  for (int i = 1; i < n; ++i) {
    cand t = c[i];
    int j = i;
    while (j > 0 && c[j - 1].g > t.g) {
      c[j] = c[j - 1];
      --j;
    }
    c[j] = t;
  }
}

/* The rail point, contact angle and normal of o from the rail's nominal
 * frame to the track system, for a rail placed by t (moved). */
static void rail_to_track(const side_data *sd, const rail_tf *t, const wr_profile_point *rp,
                          wr_contact_point *o) {
  double Y = t->c * rp->y - t->s * rp->z + sd->yr0 + t->dy;
  double ty = t->c * rp->ty - t->s * rp->tz, tz = t->s * rp->ty + t->c * rp->tz;
  o->y_track = sd->sign * Y;
  o->z_track = t->s * rp->y + t->c * rp->z + t->dz;
  o->angle -= t->phi;
  o->ny = sd->sign * tz;
  o->nz = -ty;
}

/* Fill the output contact from a refined candidate (rail placed by t). */
static void fill_contact(const wr_geom *g, const side_data *sd, const rail_tf *t, const pose *p,
                         const cand *c, wr_contact_point *o) {
  sil_point sp;
  size_t hint = c->seg;
  wr_geom_sil_eval(g, sd, p, c->s, &hint, &sp);
  wr_profile_point rp;
  const wr_profile *r = sd->rail;
  if (c->sr >= 0.0 && c->sr <= r->s[r->n - 1]) {
    /* wr_profile_eval from the segment hint (no binary search, no hypot) */
    size_t i = c->rseg + 1 < r->n ? wr_profile_segment_near(r, c->sr, c->rseg)
                                  : wr_profile_segment(r, c->sr);
    double y, z, y1, z1, y2, z2;
    wr_profile_eval_seg(r, i, c->sr, &y, &z, &y1, &z1, &y2, &z2);
    double spd = sqrt(y1 * y1 + z1 * z1);
    rp.s = c->sr;
    rp.y = y;
    rp.z = z;
    rp.ty = y1 / spd;
    rp.tz = z1 / spd;
    rp.kappa = (y1 * z2 - z1 * y2) / (spd * spd * spd);
  } else {
    wr_profile_eval(r, c->sr, &rp);
  }
  o->gap = c->g;
  o->angle = -atan2(rp.tz, rp.ty);
  o->gap_n = c->g * rp.ty; /* cos(angle): the unit tangent's y */
  o->x = sp.lead;
  o->x_track = sp.xt;
  o->y_track = sd->sign * (rp.y + sd->yr0);
  o->z_track = rp.z;
  o->y_wheel = sp.pp.y;
  o->z_wheel = sp.pp.z;
  o->y_rail = rp.y;
  o->z_rail = rp.z;
  o->s_wheel = c->s;
  o->s_rail = c->sr;
  o->theta = asin(sp.sin_theta);
  o->rolling_radius = sp.r;
  o->k_wheel_lat = -sp.pp.kappa;
  o->k_wheel_roll = sp.pp.ty / sp.r;
  o->k_rail_lat = rp.kappa;
  o->dgap_droll = c->droll;
  o->ny = sd->sign * rp.tz;
  o->nz = -rp.ty;
  if (t->moved) {
    rail_to_track(sd, t, &rp, o);
  }
}

static int is_edge(const side_data *sd, const cand *c) {
  const wr_profile *w = sd->wheel, *r = sd->rail;
  if (c->edge) {
    return 1;
  }
  if (c->s <= w->s[1] || c->s >= w->s[w->n - 2]) {
    return 1;
  }
  return c->sr <= r->s[1] || c->sr >= r->s[r->n - 2];
}

/* Contacts at a pose: scan, refine, report those with gap <= gmax (absolute),
 * or, when rel is set, gap <= min gap + gmax. */
static wr_status collect(wr_geom *g, int k, const pose *p, cand *c, int *nc, double window) {
  side_data *sd = &g->sd[k];
  size_t idx[MAXC];
  double gd[MAXC];
  int m = scan(sd, p, idx, gd, MAXC);
  if (m == 0) {
    *nc = 0;
    return WR_NOCONTACT;
  }
  int n = 0;
  for (int j = 0; j < m; ++j) {
    if (gd[j] <= gd[0] + window) {
      cand_init(sd, idx[j], &c[n++]);
    }
  }
  *nc = n;
  return WR_OK;
}

static void finish(wr_geom *g, const pose pz[2], cand c[2][MAXC], const int nc[2], double y,
                   double yaw, double zc, double roll, double gmax, int rel, wr_geom_state *out,
                   wr_status *st) {
  out->y = y;
  out->yaw = yaw;
  out->roll = roll;
  out->zc = zc;
  out->dz = zc - g->zc0;
  out->rails[0] = g->rails[0];
  out->rails[1] = g->rails[1];
  for (int k = 0; k < 2; ++k) {
    sort_cands(c[k], nc[k]);
    double ref = rel && nc[k] > 0 ? c[k][0].g : 0.0;
    int n = 0;
    for (int j = 0; j < nc[k] && n < WR_GEOM_MAX_CONTACTS; ++j) {
      if (j > 0 && c[k][j].g > ref + gmax) {
        break;
      }
      if (j == 0 && !rel && c[k][j].g > gmax) {
        break;
      }
      /* one minimum reached from two candidates is one contact (sorted:
       * the lower gap was kept) */
      int dup = 0;
      for (int i = 0; i < j && !dup; ++i) {
        dup = fabs(c[k][i].s - c[k][j].s) < SAME_MIN;
      }
      if (dup) {
        continue;
      }
      fill_contact(g, &g->sd[k], &g->rt[k], &pz[k], &c[k][j], &out->c[k][n]);
      if (is_edge(&g->sd[k], &c[k][j]) && *st == WR_OK) {
        *st = WR_EDGE;
      }
      ++n;
    }
    out->n[k] = n;
    out->flange[k] = n > 0 ? wr_geom_flange_zone(&g->sd[k], out->c[k][0].y_wheel) : 0;
  }
  if (out->n[0] > 0 && out->n[1] > 0) {
    out->delta_r = out->c[0][0].rolling_radius - out->c[1][0].rolling_radius;
  } else {
    out->delta_r = NAN;
  }
}

static void state_nan(wr_geom_state *out, const wr_rail_pose rails[2], double y, double yaw) {
  memset(out, 0, sizeof *out);
  out->y = y;
  out->yaw = yaw;
  out->roll = out->zc = out->dz = out->delta_r = NAN;
  out->rails[0] = rails[0];
  out->rails[1] = rails[1];
}

wr_status wr_geom_at_pose(wr_geom *g, double y, double yaw, double zc, double roll, double max_gap,
                          wr_geom_state *out) {
  if (g == NULL || out == NULL) {
    return WR_EINVAL;
  }
  if (!isfinite(y) || !isfinite(yaw) || !isfinite(zc) || !isfinite(roll) ||
      !(fabs(yaw) < WR_GEOM_MAX_YAW) || !(fabs(roll) < WR_GEOM_MAX_ROLL) || isnan(max_gap)) {
    state_nan(out, g->rails, y, yaw);
    return WR_EDOM;
  }
  pose pz[2];
  cand c[2][MAXC];
  int nc[2];
  wr_status st = WR_OK;
  for (int k = 0; k < 2; ++k) {
    wr_geom_pose_side(&pz[k], &g->sd[k], &g->rt[k], y, yaw, zc, roll);
    if (collect(g, k, &pz[k], c[k], &nc[k], INFINITY) == WR_NOCONTACT) {
      st = WR_NOCONTACT;
    }
    refine_all(g, &g->sd[k], &pz[k], c[k], &nc[k], 0, 0.0);
  }
  finish(g, pz, c, nc, y, yaw, zc, roll, max_gap, 0, out, &st);
  out->iterations = 0;
  return st;
}

/* The candidates of side k refined at pose p (lazy, droll: see refine_all);
 * all vanished: a rescan.  Index of the lowest, or -1 when there is no contact. */
static int side_refine(wr_geom *g, int k, const pose *p, int fresh, int lazy, double droll,
                       double window, cand *c, int *nc) {
  int best = -1;
  if (!fresh) {
    best = refine_all(g, &g->sd[k], p, c, nc, lazy, droll);
  }
  if (best < 0) {
    collect(g, k, p, c, nc, window);
    best = refine_all(g, &g->sd[k], p, c, nc, 0, 0.0);
  }
  return best;
}

/* -d gap / d zc at a candidate on a rolled rail (the wheelset's descent seen
 * in the rail's frame: rot(-phi) (0, 1)); 1 on an unrolled one. */
static double height_slope(const rail_tf *t, const cand *c) {
  return t->c - c->slope * t->s;
}

/* The lowest candidate of each side at roll, after refining (lazy: see
 * refine_all) or, with fresh set, after a new scan, at the wheelset heights
 * zk[k].  On a rolled rail the gap is not linear in the height: Newton's
 * steps on that side's height put its lowest candidate at zero gap (zk
 * updated), so that the solve's F compares touching heights.  Returns 0, or
 * -1 when a side has no contact at this roll. */
/* The wheelset height at which the candidate c of side k touches, from its
 * gap at the height zk[k]: exact on an unrolled rail (the gap is linear in
 * the height), a Newton step on a rolled one. */
static double touch_height(const wr_geom *g, int k, const double zk[2], const cand *c) {
  return zk[k] + c->g / height_slope(&g->rt[k], c);
}

/* The roll of the line through the rails' origins (> 0 right rail lower). */
static double rails_roll(const wr_geom *g) {
  const side_data *l = &g->sd[WR_LEFT], *r = &g->sd[WR_RIGHT];
  double yl = -(l->yr0 + g->rt[WR_LEFT].dy), yr = r->yr0 + g->rt[WR_RIGHT].dy;
  return atan2(g->rt[WR_RIGHT].dz - g->rt[WR_LEFT].dz, yr - yl);
}

static int eval_roll(wr_geom *g, double y, double yaw, double roll, double prev_roll, int lazy,
                     int fresh, double window, double zk[2], pose pz[2], cand c[2][MAXC], int nc[2],
                     int best[2]) {
  for (int k = 0; k < 2; ++k) {
    wr_geom_pose_side(&pz[k], &g->sd[k], &g->rt[k], y, yaw, zk[k], roll);
    best[k] = side_refine(g, k, &pz[k], fresh, lazy, roll - prev_roll, window, c[k], &nc[k]);
    for (int it = 0; it < HEIGHT_ITER_MAX && best[k] >= 0 && g->rt[k].rolled &&
                     !(fabs(c[k][best[k]].g) <= HEIGHT_TOL * g->opt.tol);
         ++it) {
      zk[k] += c[k][best[k]].g / height_slope(&g->rt[k], &c[k][best[k]]);
      wr_geom_pose_side(&pz[k], &g->sd[k], &g->rt[k], y, yaw, zk[k], roll);
      best[k] = side_refine(g, k, &pz[k], 0, 0, 0.0, window, c[k], &nc[k]);
    }
    if (best[k] < 0) {
      return -1;
    }
  }
  return 0;
}

wr_status wr_geom_solve(wr_geom *g, double y, double yaw, wr_geom_state *out) {
  if (g == NULL || out == NULL) {
    return WR_EINVAL;
  }
  if (!isfinite(y) || !isfinite(yaw) || !(fabs(yaw) < WR_GEOM_MAX_YAW) ||
      !(fabs(y) < WR_GEOM_MAX_Y)) {
    state_nan(out, g->rails, y, yaw);
    return WR_EDOM;
  }
  /* Candidates: window wide enough for what a roll change can bring.  The roll
   * of a wheelset on rails stays within +-30 mrad (flange climbing at 10 mm
   * lateral displacement needs ~11 mrad): that is the bracket. */
  const double window = WINDOW, roll_max = ROLL_MAX;
  /* displaced rails: the bracket centred on the roll of the line through the
   * rails' origins (a cross level); rolled rails: Newton's steps on each
   * side's height (eval_roll) from the last solve's height */
  const int moved = g->rt[0].moved || g->rt[1].moved, rolled = g->rt[0].rolled || g->rt[1].rolled;
  const double roll_c = moved ? rails_roll(g) : 0.0;
  /* warm from the last solve unless the position jumped (a new sweep: the
   * last contacts would be walked to across the profile; a scan is cheaper) */
  int warm = g->have_last && fabs(y - g->last_y) <= WARM_DY && fabs(yaw - g->last_yaw) <= WARM_DYAW;
  double roll = warm ? g->last_roll : roll_c;
  double zk[2] = {0.0, 0.0};
  if (rolled) {
    zk[0] = zk[1] = warm ? g->last_zc : g->zc0;
  }
  int sweep = 0; /* a constant step: extrapolate from the last two solves */
  if (warm && g->have_last2) {
    /* a sweep with a constant step (y, yaw): start from the roll extrapolated
     * linearly from the last two solves (the Newton iteration below keeps its
     * bracket, so a poor start costs iterations only) */
    double dy0 = g->last_y - g->last2_y, dw0 = g->last_yaw - g->last2_yaw;
    double dy1 = y - g->last_y, dw1 = yaw - g->last_yaw, sc = fabs(dy0) + fabs(dw0);
    if (sc > 0.0 && fabs(dy1 - dy0) <= SWEEP_RTOL * sc && fabs(dw1 - dw0) <= SWEEP_RTOL * sc) {
      roll = fmin(fmax(2.0 * g->last_roll - g->last2_roll, roll_c - roll_max), roll_c + roll_max);
      sweep = 1;
    }
  }
  pose pz[2];
  cand c[2][MAXC];
  int nc[2];
  for (int k = 0; k < 2; ++k) {
    wr_geom_pose_side(&pz[k], &g->sd[k], &g->rt[k], y, yaw, zk[k], roll);
    if (warm && g->prev_n[k] > 0) {
      /* warm start: the last solve's contacts; the final scan adds what's new */
      nc[k] = g->prev_n[k];
      /* in a sweep each contact starts where the last two put it (the same
       * number of contacts, each within 5 mm of its place before) */
      int ext = sweep && g->prev2_n[k] == g->prev_n[k];
      for (int j = 0; j < nc[k] && ext; ++j) {
        ext = fabs(g->prev_s[k][j] - g->prev2_s[k][j]) < EXTRAP_MAX;
      }
      const double Lw = g->sd[k].wheel->s[g->sd[k].wheel->n - 1];
      for (int j = 0; j < nc[k]; ++j) {
        double sj = g->prev_s[k][j];
        if (ext) {
          sj = fmin(fmax(2.0 * sj - g->prev2_s[k][j], 0.0), Lw);
        }
        cand_init(&g->sd[k], wr_profile_segment(g->sd[k].wheel, sj), &c[k][j]);
        c[k][j].s = sj;
        c[k][j].fslope = g->prev_fs[k][j];
        c[k][j].warm = 1;
      }
    } else if (collect(g, k, &pz[k], c[k], &nc[k], window) == WR_NOCONTACT) {
      state_nan(out, g->rails, y, yaw);
      return WR_NOCONTACT;
    }
  }
  int iter = 0, converged = 0;
  int best[2] = {-1, -1};
  double F = NAN;
  /* Pass 0 tracks the candidates (fast).  A jump of the contact found by the
   * final scan adds the new candidate for another tracked pass; if the tracked
   * F is discontinuous (the bracket collapses without a root) or the contact
   * jumps again, the later passes rescan at every roll, where F is continuous. */
  int robust = 0;
  for (int pass = 0; pass < PASS_MAX && !converged; ++pass) {
    double lo = roll_c - roll_max, hi = roll_c + roll_max, prev_roll = roll;
    int lazy = 0, pass_ok = 0;
    /* each pass has its own budget; a tracked pass that has not converged
     * after TRACKED_MAX iterations is chasing a discontinuity of the tracked
     * F (a candidate jumping between minima): go robust */
    for (int it = 0; it < g->opt.max_iter && (robust || it < TRACKED_MAX); ++it, ++iter) {
      int fresh = robust;
      if (eval_roll(g, y, yaw, roll, prev_roll, lazy, fresh, robust ? INFINITY : window, zk, pz, c,
                    nc, best) != 0) {
        /* a wheel has no rail under it at this roll: treat its gap as +inf */
        int right_missing = best[1] < 0;
        F = right_missing ? INFINITY : -INFINITY;
      } else if (rolled) {
        F = touch_height(g, 1, zk, &c[1][best[1]]) - touch_height(g, 0, zk, &c[0][best[0]]);
      } else {
        F = c[1][best[1]].g - c[0][best[0]].g;
      }
      if (fabs(F) <= g->opt.tol) {
        if (lazy != 1) {
          pass_ok = 1;
          break;
        }
        /* converged on partly predicted gaps: confirm with all refined */
        lazy = 2;
        prev_roll = roll;
        continue;
      }
      if (F > 0.0) {
        lo = roll;
      } else {
        hi = roll;
      }
      double next = NAN;
      if (isfinite(F)) {
        double dF = c[1][best[1]].droll - c[0][best[0]].droll;
        if (rolled) { /* d touching height / d roll = (d gap / d roll) / (-d gap / d zc) */
          dF = c[1][best[1]].droll / height_slope(&g->rt[1], &c[1][best[1]]) -
               c[0][best[0]].droll / height_slope(&g->rt[0], &c[0][best[0]]);
        }
        next = dF < 0.0 ? roll - F / dF : NAN;
      }
      if (!(next > lo && next < hi)) {
        next = 0.5 * (lo + hi);
      }
      if (hi - lo < BRACKET_MIN) {
        break; /* the bracket collapsed without a root: F is discontinuous */
      }
      prev_roll = roll;
      roll = next;
      lazy = !rolled; /* a prediction along the roll alone misses the height steps */
    }
    if (!pass_ok) {
      if (robust) {
        break; /* no root even with F continuous */
      }
      robust = 1; /* the tracked F was discontinuous: rescan at every roll */
      continue;
    }
    /* check for minima the candidates missed */
    converged = 1;
    for (int k = 0; k < 2; ++k) {
      size_t idx[MAXC];
      double gd[MAXC];
      int m = scan(&g->sd[k], &pz[k], idx, gd, MAXC);
      double gmin = c[k][best[k]].g;
      for (int j = 0; j < m; ++j) {
        if (known(c[k], nc[k], idx[j])) {
          continue;
        }
        if (gd[j] > gmin + g->opt.max_gap + NEW_MIN_SLACK) {
          break; /* sorted: the rest are higher */
        }
        if (nc[k] < MAXC) {
          cand t;
          cand_init(&g->sd[k], idx[j], &t);
          if (refine(g, &g->sd[k], &pz[k], &t) == 0) {
            if (t.g < gmin - g->opt.tol) {
              /* the contact jumped: iterate the roll again with the new
               * candidate (tracked; a second jump goes robust) */
              robust = robust || pass > 0;
              converged = 0;
            }
            c[k][nc[k]++] = t;
          }
        }
      }
    }
  }
  if (!converged) {
    state_nan(out, g->rails, y, yaw);
    g->have_last = g->have_last2 = 0;
    g->prev2_n[0] = g->prev2_n[1] = 0;
    return isfinite(F) ? WR_ENOCONV : WR_NOCONTACT;
  }
  /* height: both minima to zero gap (gap = z_rail - Z decreases as zc grows) */
  double m;
  if (rolled) {
    m = 0.5 * (touch_height(g, 0, zk, &c[0][best[0]]) + touch_height(g, 1, zk, &c[1][best[1]]));
    for (int k = 0; k < 2; ++k) { /* the gaps at that height (not linear in it) */
      wr_geom_pose_side(&pz[k], &g->sd[k], &g->rt[k], y, yaw, m, roll);
      best[k] = side_refine(g, k, &pz[k], 0, 0, 0.0, window, c[k], &nc[k]);
    }
  } else {
    m = 0.5 * (c[0][best[0]].g + c[1][best[1]].g);
    for (int k = 0; k < 2; ++k) {
      pz[k].zc = g->rt[k].moved ? m - g->rt[k].dz : m;
      for (int j = 0; j < nc[k]; ++j) {
        c[k][j].g -= m;
      }
    }
  }
  wr_status st = WR_OK;
  finish(g, pz, c, nc, y, yaw, m, roll, g->opt.max_gap, 1, out, &st);
  out->iterations = iter;
  g->have_last2 = g->have_last;
  g->last2_roll = g->last_roll;
  g->last2_y = g->last_y;
  g->last2_yaw = g->last_yaw;
  g->last_roll = roll;
  g->last_y = y;
  g->last_yaw = yaw;
  g->last_zc = m;
  g->have_last = 1;
  for (int k = 0; k < 2; ++k) {
    g->prev2_n[k] = g->prev_n[k];
    memcpy(g->prev2_s[k], g->prev_s[k], sizeof g->prev2_s[k]);
    g->prev_n[k] = nc[k] < WR_GEOM_PREV ? nc[k] : WR_GEOM_PREV;
    for (int j = 0; j < g->prev_n[k]; ++j) {
      g->prev_s[k][j] = c[k][j].s;
      g->prev_fs[k][j] = c[k][j].fslope;
    }
    /* the contacts as reported (sorted, duplicates skipped as in finish())
     * are where a follow starts next */
    for (int j = 0, n = 0; j < nc[k] && n < WR_GEOM_PREV; ++j) {
      int dup = 0;
      for (int i = 0; i < j && !dup; ++i) {
        dup = fabs(c[k][i].s - c[k][j].s) < SAME_MIN;
      }
      if (!dup) {
        g->fol_s[k][n] = c[k][j].s;
        g->fol_fs[k][n++] = c[k][j].fslope;
      }
    }
  }
  return st;
}

wr_status wr_geom_follow(wr_geom *g, const wr_geom_state *ref, double zc, double roll,
                         wr_geom_state *out) {
  if (g == NULL || ref == NULL || out == NULL) {
    return WR_EINVAL;
  }
  if (!isfinite(zc) || !isfinite(roll) || !(fabs(roll) < WR_GEOM_MAX_ROLL)) {
    state_nan(out, ref->rails, ref->y, ref->yaw);
    return WR_EDOM;
  }
  wr_status st = WR_OK;
  wr_geom_state tmp = *ref; /* ref and out may be the same */
  out->y = tmp.y;
  out->yaw = tmp.yaw;
  out->roll = roll;
  out->zc = zc;
  out->dz = zc - g->zc0;
  out->iterations = 0;
  out->rails[0] = tmp.rails[0];
  out->rails[1] = tmp.rails[1];
  for (int k = 0; k < 2; ++k) {
    side_data *sd = &g->sd[k];
    rail_tf rt;
    wr_geom_rail_tf(&rt, sd->sign, &tmp.rails[k]);
    pose p;
    wr_geom_pose_side(&p, sd, &rt, tmp.y, tmp.yaw, zc, roll);
    out->n[k] = tmp.n[k];
    for (int j = 0; j < tmp.n[k]; ++j) {
      cand c;
      c.s = tmp.c[k][j].s_wheel;
      c.seg = wr_profile_segment(sd->wheel, c.s);
      c.sr = tmp.c[k][j].s_rail;
      c.g = INFINITY;
      c.edge = 0;
      c.warm = 1;
      c.rseg = 0;
      /* following on from the last follow's point: its d^2 gap / ds^2 */
      c.fslope = j < WR_GEOM_PREV && g->fol_s[k][j] == c.s ? g->fol_fs[k][j] : NAN;
      if (refine(g, sd, &p, &c) != 0) {
        out->c[k][j] = tmp.c[k][j];
        out->c[k][j].gap = out->c[k][j].gap_n = INFINITY;
        continue;
      }
      if (j < WR_GEOM_PREV) {
        g->fol_s[k][j] = c.s;
        g->fol_fs[k][j] = c.fslope;
      }
      fill_contact(g, sd, &rt, &p, &c, &out->c[k][j]);
      if (is_edge(sd, &c) && st == WR_OK) {
        st = WR_EDGE;
      }
    }
    out->flange[k] = out->n[k] > 0 ? wr_geom_flange_zone(sd, out->c[k][0].y_wheel) : 0;
  }
  out->delta_r = out->n[0] > 0 && out->n[1] > 0
                     ? out->c[0][0].rolling_radius - out->c[1][0].rolling_radius
                     : NAN;
  return st;
}
