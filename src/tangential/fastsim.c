/* fastsim.c -- Kalker's FASTSIM on Hertzian ellipses and, strip by strip, on
 * the non-elliptic patches of the semi-Hertzian and Kik-Piotrowski models.
 *
 * Ref: J.J. Kalker, "A fast algorithm for the simplified theory of rolling
 * contact", VSD 11 (1982) 1-13 (algorithm, flexibilities L1, L2, L3 and the
 * weighted single flexibility); E.A.H. Vollebregt, P. Wilders, "FASTSIM2",
 * Comput. Mech. 47 (2011) 105-116 (first-order nature of the original scheme);
 * J. Piotrowski, W. Kik, VSD 46 (2008) 27-48 (FASTSIM on non-elliptic patches
 * with the flexibilities of an equivalent ellipse).  Equations and the
 * discretisation: wheelrail/fastsim.h and docs/tangential.md.
 *
 * One routine, march(), does the work of a strip: the traction bound along a
 * strip is written as a quadratic in x, q(x) = q0 + q2 (x - xq)^2, that gives
 * the pressure itself (parabolic bound) or its square (elliptic bound, the
 * strips' semi-elliptic pressure), so that the adhesion test |p|^2 <= g^2
 * needs no square root; only slipping elements take one.  The solve
 * allocates nothing: the map, if any, belongs to the caller.
 *
 * Invariants: |p| <= mu pn in every element; an element is in adhesion iff the
 * unbounded update stayed within the bound; with zero creepage all tractions
 * vanish.  Odd in the creepages: p(-c) = -p(c) exactly. */
#include "wheelrail/fastsim.h"

#include <math.h>
#include <stdlib.h>

#include "core/internal.h"
#include "tangential/tangential_internal.h"
#include "wheelrail/normal.h"

#define NMAX 1000000 /* largest nx or ny: a sanity bound, not a memory one */

void wr_fastsim_opts_init(wr_fastsim_opts *o) {
  o->nx = 20;
  o->ny = 20;
  o->flex = WR_FASTSIM_FLEX3;
  o->bound = WR_FASTSIM_PARABOLIC;
  o->layout = WR_FASTSIM_STRIPS;
  o->scheme = WR_FASTSIM_ORIGINAL;
  o->pot = 1.1;
}

wr_status wr_fastsim_map_alloc(int nx, int ny, wr_fastsim_map **out) {
  if (out == NULL) {
    return WR_EINVAL;
  }
  *out = NULL;
  if (nx < 1 || ny < 1 || (long)nx * (long)ny > (1L << 24)) {
    return WR_EDOM;
  }
  size_t n = (size_t)nx * (size_t)ny;
  wr_fastsim_map *m = calloc(1, sizeof *m);
  if (m == NULL) {
    return WR_ENOMEM;
  }
  /* one block for the six double arrays */
  double *blk = malloc(6 * n * sizeof *blk);
  m->state = malloc(n);
  if (blk == NULL || m->state == NULL) {
    free(blk);
    free(m->state);
    free(m);
    return WR_ENOMEM;
  }
  m->nx = nx;
  m->ny = ny;
  m->x = blk;
  m->u = blk + n;
  m->da = blk + 2 * n;
  m->pn = blk + 3 * n;
  m->px = blk + 4 * n;
  m->py = blk + 5 * n;
  *out = m;
  return WR_OK;
}

void wr_fastsim_map_free(wr_fastsim_map *m) {
  if (m == NULL) {
    return;
  }
  free(m->x); /* the block */
  free(m->state);
  free(m);
}

/* Slip per unit length along a strip, divided by the flexibility:
 * dpx/dx = sx (constant on a strip), dpy/dx = sy0 + ky x. */
typedef struct slope {
  double kx0, kxu; /* sx = kx0 - kxu u */
  double sy0, ky;
} slope;

/* Sums over a strip (without the element area). */
typedef struct sums {
  double px, py, xpy;
  int nadh, nslip;
} sums;

/* One strip of the march: front xf, n elements of length dx, at u.  Bound
 * mu * p with p = q (squared == 0) or p^2 = q (squared == 1), q = q0 + q2
 * (x - xq)^2.  Element k from the front goes to map index idx0 - k. */
typedef struct lane {
  double u, xf, dx, q0, q2, xq, da;
  int idx0;
} lane;

#define NLANE 4

/* March nl <= NLANE strips of n elements each side by side.  The strips are
 * independent; interleaving them hides the latency of the slip update (a
 * division and a square root on the recurrence) -- the reason FASTSIM on a
 * 20 x 20 grid runs in about a microsecond.  The adhesion/slip choice is a
 * select, not a branch.  half: the first increment covers half an element
 * (midpoint scheme).  Called with nl = NLANE or 1 (constant after inlining). */
static inline void march(const slope *sl, double mu, int squared, int half, int n, const lane *ln,
                         int nl, sums *s, wr_fastsim_map *map) {
  double px[NLANE], py[NLANE], sx[NLANE], spx[NLANE], spy[NLANE], sxpy[NLANE];
  int nslip[NLANE];
  double mu2 = mu * mu;
  /* The increment of element k integrates the rigid slip (linear in x) over
   * [x_k - dx/2, x_k + dx/2] with x_k = xc - 0.5 dx in the original scheme
   * (the element) and x_k = xc + 0.5 dx in the midpoint scheme (from the
   * previous centre to this one); the midpoint scheme's first increment
   * covers only [xc, xf].  sh is that shift of x_k from the centre xc. */
  double sh = half ? 0.5 : 0.0;
  for (int l = 0; l < nl; ++l) {
    double dx = ln[l].dx, h = half ? 0.5 * dx : dx, xs = ln[l].xf - 0.5 * h;
    sx[l] = sl->kx0 - sl->kxu * ln[l].u;
    /* pre-load the difference between the true first increment and the
     * regular one of the loop body, so that the body is uniform */
    px[l] = -sx[l] * (h - dx);
    py[l] = -(sl->sy0 + sl->ky * xs) * h + (sl->sy0 + sl->ky * (ln[l].xf + (sh - 0.5) * dx)) * dx;
    spx[l] = spy[l] = sxpy[l] = 0.0;
    nslip[l] = 0;
  }
  for (int k = 0; k < n; ++k) {
    for (int l = 0; l < nl; ++l) {
      double xc = ln[l].xf - (k + 0.5) * ln[l].dx;
      double pxl = px[l] - sx[l] * ln[l].dx;
      double pyl = py[l] - (sl->sy0 + sl->ky * (xc + sh * ln[l].dx)) * ln[l].dx;
      double t = xc - ln[l].xq, q = ln[l].q0 + ln[l].q2 * t * t;
      q = q > 0.0 ? q : 0.0;
      double g2 = squared ? mu2 * q : mu2 * q * q;
      double p2 = pxl * pxl + pyl * pyl;
      int slip = p2 > g2;
      double f = slip ? sqrt(g2 / (slip ? p2 : 1.0)) : 1.0;
      pxl *= f;
      pyl *= f;
      px[l] = pxl;
      py[l] = pyl;
      nslip[l] += slip;
      spx[l] += pxl;
      spy[l] += pyl;
      sxpy[l] += xc * pyl;
      if (map != NULL) {
        int id = ln[l].idx0 - k;
        map->x[id] = xc;
        map->u[id] = ln[l].u;
        map->da[id] = ln[l].da;
        map->pn[id] = squared ? sqrt(q) : q;
        map->px[id] = pxl;
        map->py[id] = pyl;
        map->state[id] = slip ? WR_FASTSIM_SLIP : WR_FASTSIM_ADHESION;
      }
    }
  }
  for (int l = 0; l < nl; ++l) {
    s[l].px = spx[l];
    s[l].py = spy[l];
    s[l].xpy = sxpy[l];
    s[l].nslip = nslip[l];
    s[l].nadh = n - nslip[l];
  }
}

/* Accumulator of the forces over strips, fed in groups of up to NLANE. */
typedef struct accum {
  lane ln[NLANE];
  int nl;
  double fx, fy, mz;
  int nadh, nslip;
} accum;

/* March the pending strips (nl of them) with n elements each. */
static void flush(accum *ac, const slope *sl, double mu, int squared, int half, int n,
                  wr_fastsim_map *map) {
  sums s[NLANE];
  int nl = ac->nl;
  if (nl == NLANE) {
    march(sl, mu, squared, half, n, ac->ln, NLANE, s, map);
  } else {
    for (int l = 0; l < nl; ++l) {
      march(sl, mu, squared, half, n, ac->ln + l, 1, s + l, map);
    }
  }
  for (int l = 0; l < nl; ++l) {
    const lane *q = ac->ln + l;
    ac->fx += s[l].px * q->da;
    ac->fy += s[l].py * q->da;
    ac->mz += (s[l].xpy - q->u * s[l].px) * q->da;
    ac->nadh += s[l].nadh;
    ac->nslip += s[l].nslip;
  }
  ac->nl = 0;
}

static void map_exterior(wr_fastsim_map *map, int id, double x, double u) {
  map->x[id] = x;
  map->u[id] = u;
  map->da[id] = 0.0;
  map->pn[id] = 0.0;
  map->px[id] = 0.0;
  map->py[id] = 0.0;
  map->state[id] = WR_FASTSIM_EXTERIOR;
}

static int opts_ok(const wr_fastsim_opts *o, int need_ny) {
  if (o->nx < 1 || o->nx > NMAX || (need_ny && (o->ny < 1 || o->ny > NMAX))) {
    return 0;
  }
  if ((int)o->flex < 0 || o->flex > WR_FASTSIM_FLEX1 || (int)o->bound < 0 ||
      o->bound > WR_FASTSIM_ELLIPTIC || (int)o->layout < 0 || o->layout > WR_FASTSIM_RECT ||
      (int)o->scheme < 0 || o->scheme > WR_FASTSIM_MIDPOINT) {
    return 0;
  }
  if (need_ny && o->layout == WR_FASTSIM_RECT && (!(o->pot >= 1.0) || !isfinite(o->pot))) {
    return 0;
  }
  return 1;
}

/* Slopes from the flexibilities of the ellipse (a, b). */
static wr_status make_slope(const wr_fastsim_opts *o, double a, double b, const wr_material *m,
                            const wr_creepage *c, slope *sl) {
  wr_kalker_coef k;
  wr_status st = wr_kalker_coef_eval(a, b, m->nu, &k);
  if (st != WR_OK) {
    return st;
  }
  double G = m->G;
  double l1 = 8.0 * a / (3.0 * k.c11 * G), l2 = 8.0 * a / (3.0 * k.c22 * G);
  double l3 = WR_PI * a * sqrt(a / b) / (4.0 * k.c23 * G);
  if (o->flex == WR_FASTSIM_FLEX1) {
    double c3 = sqrt(a * b) * fabs(c->phi);
    double den = sqrt(c->xi * c->xi + c->eta * c->eta + c3 * c3);
    double l = den > 0.0 ? (l1 * fabs(c->xi) + l2 * fabs(c->eta) + l3 * c3) / den : l1;
    l1 = l2 = l3 = l;
  }
  sl->kx0 = c->xi / l1;
  sl->kxu = c->phi / l3;
  sl->sy0 = c->eta / l2;
  sl->ky = c->phi / l3;
  return WR_OK;
}

static wr_status common_checks(const wr_fastsim_opts *o, const wr_material *m, double mu,
                               const wr_creepage *c, wr_creep_force *out) {
  if (out == NULL) {
    return WR_EINVAL;
  }
  wr_tang_force_nan(out);
  if (m == NULL || c == NULL || o == NULL) {
    return WR_EINVAL;
  }
  if (!(mu >= 0.0) || !isfinite(mu) || !wr_tang_creepage_ok(c) ||
      wr_tang_check_material(m) != WR_OK) {
    return WR_EDOM;
  }
  return WR_OK;
}

wr_status wr_fastsim_solve(const wr_fastsim_opts *o, double a, double b, double fn,
                           const wr_material *m, double mu, const wr_creepage *c,
                           wr_fastsim_map *map, wr_creep_force *out) {
  wr_fastsim_opts def;
  if (o == NULL) {
    wr_fastsim_opts_init(&def);
    o = &def;
  }
  wr_status st = common_checks(o, m, mu, c, out);
  if (st != WR_OK) {
    return st;
  }
  if (!opts_ok(o, 1) || (map != NULL && (map->nx != o->nx || map->ny != o->ny))) {
    return WR_EINVAL;
  }
  if (!(a > 0.0) || !(b > 0.0) || !isfinite(a) || !isfinite(b) || !(fn >= 0.0) || !isfinite(fn)) {
    return WR_EDOM;
  }
  slope sl;
  st = make_slope(o, a, b, m, c, &sl);
  if (st != WR_OK) {
    return st;
  }
  int squared = o->bound == WR_FASTSIM_ELLIPTIC;
  double p0 = squared ? 1.5 * fn / (WR_PI * a * b) : 2.0 * fn / (WR_PI * a * b);
  double pc = squared ? p0 * p0 : p0; /* coefficient of q */
  int half = o->scheme == WR_FASTSIM_MIDPOINT, nx = o->nx, ny = o->ny;
  accum ac = {0};
  if (o->layout == WR_FASTSIM_STRIPS) {
    double du = 2.0 * b / ny;
    for (int j = 0; j < ny; ++j) {
      double u = -b + (j + 0.5) * du, w = 1.0 - (u / b) * (u / b);
      double l = a * sqrt(w), dx = 2.0 * l / nx;
      lane q = {u, l, dx, pc * w, -pc / (a * a), 0.0, dx * du, j * nx + nx - 1};
      ac.ln[ac.nl++] = q;
      if (ac.nl == NLANE || j == ny - 1) {
        flush(&ac, &sl, mu, squared, half, nx, map);
      }
    }
  } else {
    double dx = 2.0 * o->pot * a / nx, dy = 2.0 * o->pot * b / ny, da = dx * dy;
    double x0 = -o->pot * a;
    for (int j = 0; j < ny; ++j) {
      double u = -o->pot * b + (j + 0.5) * dy, w = 1.0 - (u / b) * (u / b);
      int i0 = nx, i1 = -1; /* first and last element inside the ellipse */
      if (w > 0.0) {
        double l = a * sqrt(w);
        /* centres x0 + (i + 0.5) dx with |x| < l */
        i0 = (int)ceil((-l - x0) / dx - 0.5);
        i1 = (int)floor((l - x0) / dx - 0.5);
        if (i0 < 0) {
          i0 = 0;
        }
        if (i1 > nx - 1) {
          i1 = nx - 1;
        }
        while (i0 <= i1 && fabs(x0 + (i0 + 0.5) * dx) >= l) {
          ++i0;
        }
        while (i1 >= i0 && fabs(x0 + (i1 + 0.5) * dx) >= l) {
          --i1;
        }
      }
      if (map != NULL) {
        for (int i = 0; i < nx; ++i) {
          if (i < i0 || i > i1) {
            map_exterior(map, j * nx + i, x0 + (i + 0.5) * dx, u);
          }
        }
      }
      if (i1 < i0) {
        continue;
      }
      /* rows differ in length: one at a time */
      lane q = {u, x0 + (i1 + 1) * dx, dx, pc * w, -pc / (a * a), 0.0, da, j * nx + i1};
      ac.ln[0] = q;
      ac.nl = 1;
      flush(&ac, &sl, mu, squared, half, i1 - i0 + 1, map);
    }
  }
  if (map != NULL) {
    map->nadh = ac.nadh;
    map->nslip = ac.nslip;
  }
  out->fx = ac.fx;
  out->fy = ac.fy;
  out->mz = ac.mz;
  return WR_OK;
}

static int patch_ok(const wr_patch *p) {
  if (p->nstrip < 1 || p->nstrip > p->cap || !(p->du > 0.0) || !isfinite(p->du)) {
    return 0;
  }
  for (int j = 0; j < p->nstrip; ++j) {
    if (!isfinite(p->u[j]) || !isfinite(p->xl[j]) || !isfinite(p->xr[j]) || !isfinite(p->pm[j]) ||
        p->xl[j] > p->xr[j] || p->pm[j] < 0.0) {
      return 0;
    }
  }
  return 1;
}

wr_status wr_fastsim_strips(const wr_fastsim_opts *o, const wr_patch *patch, const wr_material *m,
                            double mu, const wr_creepage *c, wr_fastsim_map *map,
                            wr_creep_force *out) {
  wr_fastsim_opts def;
  if (o == NULL) {
    wr_fastsim_opts_init(&def);
    o = &def;
  }
  wr_status st = common_checks(o, m, mu, c, out);
  if (st != WR_OK) {
    return st;
  }
  if (patch == NULL) {
    return WR_EINVAL;
  }
  if (!opts_ok(o, 0)) {
    return WR_EINVAL;
  }
  if (!patch_ok(patch)) {
    return WR_EDOM;
  }
  if (map != NULL && (map->nx != o->nx || map->ny != patch->nstrip)) {
    return WR_EINVAL;
  }
  double ae, be;
  st = wr_patch_equivalent_ellipse(patch, &ae, &be);
  if (st != WR_OK) {
    return st;
  }
  slope sl;
  st = make_slope(o, ae, be, m, c, &sl);
  if (st != WR_OK) {
    return st;
  }
  int half = o->scheme == WR_FASTSIM_MIDPOINT, nx = o->nx;
  double du = patch->du;
  accum ac = {0};
  for (int j = 0; j < patch->nstrip; ++j) {
    double u = patch->u[j], xl = patch->xl[j], xr = patch->xr[j], pm = patch->pm[j];
    double l = 0.5 * (xr - xl), xm = 0.5 * (xr + xl);
    if (!(l > 0.0) || !(pm > 0.0)) {
      if (map != NULL) {
        for (int i = 0; i < nx; ++i) {
          map_exterior(map, j * nx + i, xm, u);
        }
      }
    } else {
      double dx = 2.0 * l / nx, q0 = pm * pm;
      lane q = {u, xr, dx, q0, -q0 / (l * l), xm, dx * du, j * nx + nx - 1};
      ac.ln[ac.nl++] = q;
    }
    if (ac.nl == NLANE || (j == patch->nstrip - 1 && ac.nl > 0)) {
      flush(&ac, &sl, mu, 1, half, nx, map);
    }
  }
  if (map != NULL) {
    map->nadh = ac.nadh;
    map->nslip = ac.nslip;
  }
  out->fx = ac.fx;
  out->fy = ac.fy;
  out->mz = ac.mz;
  return WR_OK;
}
