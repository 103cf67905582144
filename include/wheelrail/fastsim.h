/* wheelrail/fastsim.h -- Kalker's FASTSIM: the simplified theory of rolling
 * contact on elliptic patches and, strip by strip, on non-elliptic patches.
 *
 * Ref: J.J. Kalker, "A fast algorithm for the simplified theory of rolling
 * contact", VSD 11 (1982) 1-13.  Flexibilities from Kalker's coefficients
 * (wr_kalker_coef_eval) so that the linear limit equals the linear theory:
 *     L1 = 8a/(3 C11 G),  L2 = 8a/(3 C22 G),  L3 = pi a sqrt(a/b)/(4 C23 G);
 * one-flexibility variant (weighted, Kalker 1982):
 *     L = (L1 |xi| + L2 |eta| + L3 |phi| sqrt(ab)) / |(xi, eta, sqrt(ab) phi)|.
 * The elastic displacement difference is u = L p (p the traction on the
 * wheel).  Along each strip (constant u), from the leading edge backwards:
 *     p(x - dx) = p(x) - dx (xi/L1 - phi u/L3, eta/L2 + phi x/L3),
 * limited by the traction bound g = mu p_n (Coulomb): where |p| > g the
 * element slips and p is scaled to g.  Sign conventions: wheelrail/creep.h.
 *
 * Discretisation: ny strips across the patch, nx elements per strip.  The
 * traction of element i (counted from the front) is the previous one plus the
 * rigid-slip increment over one element, bounded at the element centre --
 * Kalker's first-order scheme ("original FASTSIM"; Vollebregt & Wilders,
 * Comput. Mech. 47 (2011) 105-116).  The midpoint scheme adds half an
 * element at the first one, so the traction sits at the element centres and
 * the linear limit is exact along the strip.
 *
 * Setup once, solve often: the solve allocates nothing and is reentrant.  The
 * traction map (optional) lives in a wr_fastsim_map, either allocated once by
 * wr_fastsim_map_alloc() or filled in by the caller with its own buffers.
 *
 *   wr_fastsim_opts o; wr_fastsim_opts_init(&o);   // 20 x 20, 3 flexibilities
 *   wr_fastsim_map *map; wr_fastsim_map_alloc(o.nx, o.ny, &map);
 *   wr_fastsim_solve(&o, a, b, fn, &mat, mu, &creep, map, &force);
 *   ... map->px[j * map->nx + i] ...
 *   wr_fastsim_map_free(map);
 */
#ifndef WHEELRAIL_FASTSIM_H
#define WHEELRAIL_FASTSIM_H

#include "wheelrail/contact.h"
#include "wheelrail/creep.h"
#include "wheelrail/status.h"

typedef enum wr_fastsim_flex {
  WR_FASTSIM_FLEX3 = 0, /* three flexibilities L1, L2, L3 */
  WR_FASTSIM_FLEX1      /* one weighted flexibility */
} wr_fastsim_flex;

typedef enum wr_fastsim_bound {
  WR_FASTSIM_PARABOLIC = 0, /* g = mu 2N/(pi ab) (1 - x^2/a^2 - u^2/b^2) (Kalker 1982) */
  WR_FASTSIM_ELLIPTIC       /* g = mu 3N/(2 pi ab) sqrt(1 - x^2/a^2 - u^2/b^2) (Hertz) */
} wr_fastsim_bound;

typedef enum wr_fastsim_layout {
  WR_FASTSIM_STRIPS = 0, /* ny strips of equal width across [-b, b]; each strip
                            has nx equal elements between its edges (Kalker 1982) */
  WR_FASTSIM_RECT        /* a rectangular nx x ny grid over the potential contact
                            area pot*[-a, a] x pot*[-b, b]; elements whose centre
                            is inside the ellipse are in contact (as CONTACT) */
} wr_fastsim_layout;

typedef enum wr_fastsim_scheme {
  WR_FASTSIM_ORIGINAL = 0, /* first order: a full element increment per element */
  WR_FASTSIM_MIDPOINT      /* traction at element centres (half increment first) */
} wr_fastsim_scheme;

typedef struct wr_fastsim_opts {
  int nx, ny; /* elements along x per strip, strips across u (>= 1) */
  wr_fastsim_flex flex;
  wr_fastsim_bound bound;   /* elliptic patches; strips use the patch's pressure */
  wr_fastsim_layout layout; /* elliptic patches; wr_fastsim_strips uses the patch's strips */
  wr_fastsim_scheme scheme;
  double pot; /* WR_FASTSIM_RECT: potential area factor, >= 1 */
} wr_fastsim_opts;

/* Defaults: nx = ny = 20, FLEX3, PARABOLIC, STRIPS, ORIGINAL, pot = 1.1. */
void wr_fastsim_opts_init(wr_fastsim_opts *o);

/* Element states in the map. */
enum { WR_FASTSIM_EXTERIOR = 0, WR_FASTSIM_ADHESION = 1, WR_FASTSIM_SLIP = 2 };

/* Traction map: element (i, j) at index j * nx + i, i along x (i = 0 at the
 * rear, i = nx - 1 at the front), j along u (increasing u).  All arrays have
 * nx * ny entries.  Positions in the patch frame (origin: the ellipse centre
 * for wr_fastsim_solve, the patch origin for wr_fastsim_strips). */
typedef struct wr_fastsim_map {
  int nx, ny;           /* dimensions; must match the solve's grid */
  double *x, *u;        /* element centre [m] */
  double *da;           /* element area [m^2] (0 outside the contact) */
  double *pn;           /* pressure at the element centre [Pa] */
  double *px, *py;      /* tangential traction on the wheel [Pa] */
  unsigned char *state; /* WR_FASTSIM_EXTERIOR / _ADHESION / _SLIP */
  int nadh, nslip;      /* number of adhesion / slip elements (set by the solve) */
} wr_fastsim_map;

/* Allocate a map of nx * ny elements (1 <= nx, ny; nx * ny <= 2^24): WR_EDOM
 * for bad sizes, WR_ENOMEM, WR_EINVAL for out == NULL.  The arrays are owned
 * by the map and freed with it. */
wr_status wr_fastsim_map_alloc(int nx, int ny, wr_fastsim_map **out);
void wr_fastsim_map_free(wr_fastsim_map *m); /* NULL: no-op */

/* FASTSIM on the Hertzian ellipse with semi-axes a (along x), b [m], normal
 * force fn >= 0 [N], friction mu >= 0, creepages c at the ellipse centre.
 * map: NULL, or a map with map->nx == o->nx and map->ny == o->ny (else
 * WR_EINVAL).  o == NULL: defaults.  Returns WR_EINVAL (NULL pointers, bad
 * option values), WR_EDOM (numbers), WR_ERANGE (nu outside Kalker's table).
 * Allocates nothing. */
wr_status wr_fastsim_solve(const wr_fastsim_opts *o, double a, double b, double fn,
                           const wr_material *m, double mu, const wr_creepage *c,
                           wr_fastsim_map *map, wr_creep_force *out);

/* Strip-wise FASTSIM on a patch from a normal model (wheelrail/contact.h):
 * strip j keeps its own position u[j], width du and extent [xl[j], xr[j]];
 * its o->nx elements march from the front xr[j] to the rear xl[j], with the
 * traction bound mu pm[j] sqrt(1 - ((x - xm)/l)^2) of the strip's
 * semi-elliptic pressure.  Flexibilities: Kalker's, for the equivalent
 * ellipse of the patch (same area, a/b of the bounding box: Kik &
 * Piotrowski 2008; wr_patch_equivalent_ellipse), constant over the patch; for a
 * Hertzian patch this is FASTSIM with the elliptic bound.  The rigid slip
 * uses the creepages at the patch origin and the absolute (x, u); mz is about
 * the origin.  Friction bound and area come from the strips (patch->fn is not
 * used).  o->ny, o->bound and o->layout are ignored; map->ny must equal
 * patch->nstrip.  Errors as wr_fastsim_solve, and WR_EDOM for a malformed
 * patch (nstrip outside 1..patch->cap, du <= 0, xl > xr, pm < 0,
 * non-finite numbers, empty area). */
wr_status wr_fastsim_strips(const wr_fastsim_opts *o, const wr_patch *patch, const wr_material *m,
                            double mu, const wr_creepage *c, wr_fastsim_map *map,
                            wr_creep_force *out);

#endif
