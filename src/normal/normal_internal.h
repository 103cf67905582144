/* normal/normal_internal.h -- helpers shared by the normal-contact models
 * (not public).
 *
 * wr_root_brent: GSL's Brent solver (gsl_root_fsolver_brent) without heap
 * allocation.  gsl_root_fsolver_alloc() mallocs the solver state, which the
 * hot paths (Hertz eccentricity, prescribed-force solve) must not do; the
 * solver struct and the size of its state are public in gsl_roots.h, so the
 * state lives in a stack buffer here.  Should a future GSL need a larger state
 * than the buffer, the routine falls back to gsl_root_fsolver_alloc.
 *
 * The callback must return a finite value; it reports a failure of its own by
 * setting *stop (the iteration then ends with that status). */
#ifndef WR_NORMAL_INTERNAL_H
#define WR_NORMAL_INTERNAL_H

#include "wheelrail/contact.h"
#include "wheelrail/normal.h"
#include "wheelrail/status.h"

typedef double (*wr_root_fn)(double x, void *par, wr_status *stop);

/* Root of f in [lo, hi]; flo = f(lo), fhi = f(hi) must have opposite signs or
 * be zero (the caller has evaluated them).  Stops when the bracket is narrower
 * than xtol_abs + xtol_rel |x|.  Returns WR_OK, WR_ENOCONV after
 * max_iter iterations (root = best estimate), WR_EDOM for a bad bracket, or
 * the callback's stop status. */
wr_status wr_root_brent(wr_root_fn f, void *par, double lo, double hi, double flo, double fhi,
                        double xtol_abs, double xtol_rel, int max_iter, double *root);

/* Set every field of a patch to an empty (fn = 0) or all-NaN state.  Only the
 * first `nstrip` strips are written. */
void wr_patch_set_empty(wr_patch *p, int nstrip, const double *u, double du);
void wr_patch_set_nan(wr_patch *p);

#endif

/* ---- the models on strips the library made itself ---- */

/* wr_normal_semi_hertz and wr_normal_kik_piotrowski without wr_strips_check
 * (the strips of wr_geom_strips, moved by the load solver: valid by
 * construction; the check costs ~10 % of a solve); wr_normal_solve_trusted
 * (wheelrail/normal.h) dispatches to them. */
wr_status wr_normal_semi_hertz_trusted(const wr_strips *s, double shift, double estar,
                                       wr_hertz_shape *cache, wr_patch *out);
wr_status wr_normal_kik_piotrowski_trusted(const wr_strips *s, double shift, double estar,
                                           double eps, wr_patch *out);

/* ---- strip gap helpers (strips.c) ---- */

/* Validate a gap description: 1 <= n <= cap, du > 0 finite, 0 <= iref
 * < n, u, h, ax, xc finite, u uniformly spaced by du (to 1e-6 du).  WR_EDOM. */
wr_status wr_strips_check(const wr_strips *s);

/* Minimum of the gap h[j] - shift: strip index *j, and the vertex of the
 * parabola through the strip and its neighbours (value *hmin <= h[j] - shift,
 * position *u0 within du/2 of u[j]); the strip values themselves at the ends
 * or where the neighbours do not bracket a minimum. */
void wr_gap_min(const wr_strips *s, double shift, int *j, double *hmin, double *u0);

/* Measure of {u : h(u) - shift < level} [m], h interpolated by parabolas
 * through three strips at each crossing (exact for a quadratic gap) and the
 * set cut at the outer strip edges u[0] - du/2, u[n-1] + du/2; *edge is set to
 * 1 when the set reaches an outer edge (left unchanged otherwise).  *dwidth
 * (may be NULL) gets d width / d level = sum over the crossings of 1/|h'|. */
double wr_gap_width(const wr_strips *s, double shift, double level, int *edge, double *dwidth);

/* Fill the patch from strip half lengths l[j] >= 0 (0 outside), given in
 * p->xr[j], and maxima pm[j], given in p->pm[j], about xc[j] (s->n <=
 * p->cap): strips, fn = sum (pi/2) pm l du, area = sum 2 l du, p0 and u_p0 (vertex of the parabola
 * through pm^2 of the largest strip and its neighbours: exact for Hertz), x_p0, centroid, a (half
 * length of the bounding box, the largest l refined like p0).  b, delta, stiffness and elliptic are
 * left to the caller (set 0 here). */
void wr_patch_from_strips(const wr_strips *s, wr_patch *p);
