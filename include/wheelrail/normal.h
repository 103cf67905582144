/* wheelrail/normal.h -- the normal contact problem on a strip gap: one entry
 * point for the Hertz, semi-Hertzian (STRIPES) and Kik-Piotrowski models.
 *
 * Input is the undeformed gap of wheelrail/contact.h (wr_strips: strip j at
 * u[j] has gap h[j] + ax[j] (x - xc[j])^2, h < 0 = interpenetration at the
 * current rigid approach).  Output is a wr_patch: fn, area, p0, a, b, delta,
 * stiffness, positions, and the semi-elliptic strip description (xl, xr, pm).
 *
 *   wr_normal_options opt;  wr_normal_options_default(&opt);
 *   opt.model = WR_NORMAL_KIK_PIOTROWSKI;
 *   double pbuf[WR_PATCH_BUFLEN(128)];         // the patch's storage (the caller's)
 *   wr_patch p;  wr_patch_init(&p, 128, pbuf); // capacity >= strips.n (and hertz_nstrip)
 *   st = wr_normal_solve(&strips, &mat, &opt, &p);          // approach from the gap
 *   st = wr_normal_solve_force(&strips, &mat, &opt, 10e3, &p, &shift); // fn prescribed
 *
 * Models (docs/normal.md has the equations and their sources):
 *   WR_NORMAL_HERTZ           Hertz at the reference strip iref: A = ax[iref], B from
 *                             the second difference of h at iref, approach -h[iref];
 *                             strips of its own across the ellipse (hertz_nstrip).
 *   WR_NORMAL_SEMI_HERTZ      STRIPES after Ayasse & Chollet (2005), reconstructed:
 *                             Hertz along x per strip, lateral virtual penetration;
 *                             reproduces Hertz exactly on a quadratic gap.
 *   WR_NORMAL_KIK_PIOTROWSKI  Kik & Piotrowski (1996), Piotrowski & Kik (2008): area
 *                             from the virtual penetration eps delta, pressure
 *                             C sqrt(l^2 - x^2), C from Boussinesq at the maximum.
 * Multi-Hertz and exact are other modules (WR_EUNSUP here).
 *
 * No allocation; reentrant (no mutable globals). */
#ifndef WHEELRAIL_NORMAL_H
#define WHEELRAIL_NORMAL_H

#include "wheelrail/contact.h"
#include "wheelrail/hertz.h"
#include "wheelrail/status.h"

typedef struct wr_normal_options {
  wr_normal_model model; /* default WR_NORMAL_SEMI_HERTZ */
  double kp_epsilon;     /* Kik-Piotrowski penetration reduction factor, (0, 1]; default 0.55
                            (Piotrowski & Kik 2008) */
  int hertz_nstrip;      /* strips across a Hertz ellipse in the patch; default 64 */
  double force_rtol;     /* prescribed force: |fn - target| <= force_rtol target; default 1e-10 */
  int max_iter;          /* prescribed force: Brent iterations; default 100 */
  wr_hertz_shape *cache; /* optional, caller-owned warm start of the Hertz shape solve (Hertz and
                            semi-Hertz models; ~3 us when solved afresh, ~0 on a hit); NULL
                            (default): none.  Initialise with wr_hertz_shape_invalidate; one per
                            thread.  The prescribed-force solve uses its own when NULL. */
} wr_normal_options;

void wr_normal_options_default(wr_normal_options *opt);

/* Solve the normal problem of gap s with material m (m->estar used).  opt NULL
 * takes the defaults.
 * Returns WR_OK; WR_NOCONTACT (a signal: fn = 0, empty patch with the input's
 * strips) when the gap is nowhere negative; WR_EDGE (a signal: result valid)
 * when the contact reaches the first or last strip, so that the strips may not
 * cover the whole patch.  Errors (patch NaN): WR_EINVAL (NULL, bad options,
 * unknown model), WR_EUNSUP (multi-Hertz/exact), WR_EDOM (n out of 1 ..
 * s->cap, du <= 0, iref out of range, non-finite data, Hertz with n < 3),
 * WR_ENOTHERTZ (a strip in contact with ax <= 0; Hertz with B <= 0 at iref),
 * WR_ERANGE (the patch's capacity out->cap below the strips' n, or for Hertz
 * below hertz_nstrip; Hertz ellipse ratio beyond WR_HERTZ_MAX_LOG_RATIO). */
wr_status wr_normal_solve(const wr_strips *s, const wr_material *m, const wr_normal_options *opt,
                          wr_patch *out);

/* The same with the total force fn >= 0 [N] prescribed: finds the uniform
 * approach shift `shift` [m] (the solved gap is h[j] - shift) with
 * |fn(shift) - fn| <= force_rtol fn by Brent's method (GSL) on fn^(2/3), which
 * is nearly linear in the shift, in a narrow bracket around the prediction of
 * that law from one trial approach (3-6 evaluations).  *shift may be NULL.  fn == 0 returns
 * WR_NOCONTACT with an empty patch and *shift = min h (first touch).  Hertz is solved directly.
 * Errors as wr_normal_solve, plus WR_EDOM (fn < 0 or not finite) and
 * WR_ENOCONV (max_iter reached, or fn not reachable: with Kik-Piotrowski fn
 * rises like 1/ln(du/l) when the first strip enters, so forces below that
 * step -- E* delta du / ln, millinewtons for wheel-rail strips -- are not;
 * the patch is then the closest iterate). */
wr_status wr_normal_solve_force(const wr_strips *s, const wr_material *m,
                                const wr_normal_options *opt, double fn, wr_patch *out,
                                double *shift);

/* wr_normal_solve without its checks of the strips and the options, for a
 * caller that made the strips itself with wr_geom_strips (valid by
 * construction; the check costs ~10 % of a solve) and checked the options
 * once (the loaded wheelset, wheelrail/load.h).  Malformed strips or options
 * are undefined behaviour here. */
wr_status wr_normal_solve_trusted(const wr_strips *s, const wr_material *m,
                                  const wr_normal_options *opt, wr_patch *out);

/* The models one by one (what wr_normal_solve dispatches to); `shift` [m] is
 * subtracted from every h[j] (0 for the gap as given). */
/* cache: as wr_normal_options.cache (may be NULL). */
wr_status wr_normal_hertz(const wr_strips *s, double shift, double estar, int nstrip,
                          wr_hertz_shape *cache, wr_patch *out);
wr_status wr_normal_semi_hertz(const wr_strips *s, double shift, double estar,
                               wr_hertz_shape *cache, wr_patch *out);
wr_status wr_normal_kik_piotrowski(const wr_strips *s, double shift, double estar, double eps,
                                   wr_patch *out);

/* The equivalent ellipse of a (non-elliptic) patch, as reported by GENSYS-like
 * codes for creep-force laws: same area, same length/width ratio as the
 * patch's bounding box (a/b of the patch):  a_e = sqrt(area (a/b) / pi),
 * b_e = sqrt(area (b/a) / pi).  An elliptic patch returns its own a, b.
 * WR_EDOM (NaN) when the patch is empty or NaN. */
wr_status wr_patch_equivalent_ellipse(const wr_patch *p, double *ae, double *be);

#endif
