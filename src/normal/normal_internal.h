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
#include "wheelrail/status.h"

typedef double (*wr_root_fn)(double x, void *par, wr_status *stop);

/* Root of f in [lo, hi]; flo = f(lo), fhi = f(hi) must have opposite signs or
 * be zero (the caller has evaluated them).  Stops when the bracket is narrower
 * than xtol_abs + xtol_rel |x|.  Returns WR_OK, WR_ENOCONV after
 * max_iter iterations (root = best estimate), WR_EDOM for a bad bracket, or
 * the callback's stop status. */
wr_status wr_root_brent(wr_root_fn f, void *par, double lo, double hi, double flo, double fhi,
                        double xtol_abs, double xtol_rel, int max_iter,
                        double *root);

/* Set every field of a patch to an empty (fn = 0) or all-NaN state.  Only the
 * first `nstrip` strips are written. */
void wr_patch_set_empty(wr_patch *p, int nstrip, const double *u, double du);
void wr_patch_set_nan(wr_patch *p);

#endif
