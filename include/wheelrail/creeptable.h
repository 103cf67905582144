/* wheelrail/creeptable.h -- precomputed creep-force tables (the idea of
 * Kalker's USETAB / DUVOROL tables: sample a slow model once, interpolate).
 *
 * Ref: J.J. Kalker, "Book of tables for the Hertzian creep-force law" ([Kalker1996])
 * and the USETAB program; the normalisation below is Kalker's ([Kalker1990]
 * Table E.3 coefficients).
 *
 * What is tabulated.  For an ellipse a x b, normal force N, friction mu, the
 * creepages are normalised with Kalker's coefficients C11, C22, C23(a/b, nu):
 *     xn = G a b C11 xi/(3 mu N),  en = G a b C22 eta/(3 mu N),
 *     sn = kappa G (ab)^1.5 C23 phi/(3 mu N),  kappa = sqrt(1 + (b/a)^2),
 * so that the linear law reads (fx, fy)/(mu N) = -3 (xn, en + sn/kappa).
 * kappa weighs in the longitudinal slip -phi u of spin, which grows like b/a
 * relative to the lateral part phi x (in FASTSIM's normalised equations);
 * without it the forces of narrow patches (a/b ~ 0.1) change over a small
 * fraction of the spin axis and interpolate badly.  For
 * FASTSIM (three flexibilities) the normalised forces
 *     (fx/(mu N), fy/(mu N), mz/(mu N sqrt(ab)))
 * depend only on a/b and (xn, en, sn) -- not on nu, N, mu, size -- and nearly
 * so for the exact theory.  The table axes are
 *     t = ln(a/b)                      uniform in [ln rmin, ln rmax]
 *     r = rho/(1 + rho), rho = |(xn, en, sn)|    uniform in [0, 1]
 *     alpha = atan2(en, xn) in [0, pi/2], beta = asin(sn/rho) in [-pi/2, pi/2]
 * and the tabulated value is T = F_normalised/w(r), w = 1 - (1 - r)^3 (~ 3 rho
 * at small creepage: T(r = 0) is the linear law's direction; flat at r = 1,
 * w' = w'' = 0: saturated forces, constant in r, interpolate almost exactly).  Creepages
 * with xn < 0 or en < 0 follow from the symmetries of a symmetric ellipse
 * (xi -> -xi flips fx; (eta, phi) -> -(eta, phi) flips fy, mz).
 * Interpolation: multilinear in (t, r, alpha, beta) (16 nodes).
 *
 * File format (text, one table, version 1), lines:
 *     wheelrail-creeptable 1
 *     source <name>            free text, the model that was sampled
 *     nu <nu>                  Poisson's ratio of the source
 *     nu_tol <tol>             |nu - nu_table| allowed at lookup
 *     rho_inf <rho>            normalised creepage used for r = 1
 *     ratio <n> <rmin> <rmax>  a/b axis, log-spaced
 *     r <n>
 *     alpha <n>
 *     beta <n>
 *     data <count>             count = n_ratio n_r n_alpha n_beta
 *     <Tx> <Ty> <Tm>           count lines, beta fastest, then alpha, r, ratio
 *                              (T of fx, fy and mz)
 *     end
 * Lines starting with '#' and blank lines are ignored anywhere; numbers are
 * written with 17 significant digits, so save + load is exact.  The reader
 * reports the file and line of the first problem in the wr_error.
 *
 * Usage:
 *   wr_creeptable_spec sp; wr_creeptable_spec_init(&sp, 0.28);
 *   wr_creeptable *t;
 *   wr_creeptable_build(&sp, my_source, &my_opts, &t, &err);
 *   wr_creeptable_save(t, "fastsim.tab", &err);
 *   wr_creeptable_eval(t, a, b, fn, &mat, mu, &creep, &force);   // fast
 *   wr_creeptable_free(t);
 */
#ifndef WHEELRAIL_CREEPTABLE_H
#define WHEELRAIL_CREEPTABLE_H

#include "wheelrail/contact.h"
#include "wheelrail/creep.h"
#include "wheelrail/status.h"

typedef struct wr_creeptable wr_creeptable;

/* The model a table samples (FASTSIM now, the exact theory later): forces on
 * the wheel for a Hertzian patch (patch->elliptic = 1, a, b, fn, p0, area and
 * the strips filled), material, friction and creepages.  Return WR_OK, or an
 * error status that aborts the build (it is passed on). */
typedef wr_status (*wr_creep_source)(const wr_patch *patch, const wr_material *m, double mu,
                                     const wr_creepage *c, wr_creep_force *out, void *user);

/* A ready-made source: FASTSIM on the ellipse; user is a const wr_fastsim_opts *
 * (NULL: defaults). */
wr_status wr_creeptable_fastsim_source(const wr_patch *patch, const wr_material *m, double mu,
                                       const wr_creepage *c, wr_creep_force *out, void *user);

typedef struct wr_creeptable_spec {
  int n_ratio;      /* nodes in a/b (>= 2) */
  double ratio_min; /* smallest a/b (> 0) */
  double ratio_max; /* largest a/b (> ratio_min) */
  int n_r;          /* nodes in r (>= 2) */
  int n_alpha;      /* nodes in alpha (>= 2) */
  int n_beta;       /* nodes in beta (>= 2) */
  double rho_inf;   /* normalised creepage standing for r = 1 (>= 10) */
  double nu;        /* Poisson's ratio of the source, 0..0.5 */
  double nu_tol;    /* |nu - nu_table| allowed at lookup (>= 0) */
  char source[64];  /* name stored in the file (no newline) */
} wr_creeptable_spec;

/* Defaults: a/b in [0.1, 10] with 21 nodes, n_r 17, n_alpha 13, n_beta 33
 * (153153 nodes, ~0.4 s of FASTSIM 20 x 20, a 9 MB file; interpolation error
 * of FASTSIM's forces rms 0.003 mu N, max 0.04 mu N), rho_inf 1e4,
 * nu_tol 1e-6, source "unnamed". */
void wr_creeptable_spec_init(wr_creeptable_spec *s, double nu);

/* Sample src on the grid of spec (n_ratio n_r n_alpha n_beta calls).
 * WR_EINVAL (NULL), WR_EDOM (bad spec, with err saying which field),
 * WR_ENOMEM, or the source's error (err names the node).  err may be NULL. */
wr_status wr_creeptable_build(const wr_creeptable_spec *spec, wr_creep_source src, void *user,
                              wr_creeptable **out, wr_error *err);

/* Save to path (atomically: temporary file + rename).  WR_EIO on failure. */
wr_status wr_creeptable_save(const wr_creeptable *t, const char *path, wr_error *err);

/* Load and validate a file: WR_EIO (cannot open/read), WR_EPARSE (format;
 * err has file and line), WR_EUNSUP (other version), WR_ENOMEM. */
wr_status wr_creeptable_load(const char *path, wr_creeptable **out, wr_error *err);

void wr_creeptable_free(wr_creeptable *t); /* NULL: no-op */

/* The spec a table was built (or loaded) with. */
const wr_creeptable_spec *wr_creeptable_get_spec(const wr_creeptable *t);

/* Interpolated forces for an ellipse a x b [m], fn [N], mu, creepages.
 * WR_EINVAL (NULL), WR_EDOM (numbers, as for the laws), WR_ERANGE when a/b is
 * outside the table or |nu - table nu| > nu_tol.  fn = 0 or mu = 0 gives zero
 * forces.  Allocates nothing; reentrant. */
wr_status wr_creeptable_eval(const wr_creeptable *t, double a, double b, double fn,
                             const wr_material *m, double mu, const wr_creepage *c,
                             wr_creep_force *out);

/* Interpolation error against the source on npts pseudo-random off-grid
 * points (uniform in the table coordinates, deterministic for a seed).
 * Errors are of the normalised forces: |(dfx, dfy)|/(mu N) and
 * |dmz|/(mu N sqrt(ab)). */
typedef struct wr_creeptable_errstat {
  int npts;
  double max_f, rms_f; /* tangential force */
  double max_m, rms_m; /* spin moment */
  double worst[4];     /* (a/b, r, alpha, beta) of max_f */
} wr_creeptable_errstat;

wr_status wr_creeptable_check(const wr_creeptable *t, wr_creep_source src, void *user, int npts,
                              unsigned long seed, wr_creeptable_errstat *out);

#endif
