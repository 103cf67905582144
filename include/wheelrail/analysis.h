/* wheelrail/analysis.h -- stability analysis of dynamic systems of any
 * dimension: linearisation, eigenvalues and modes, critical speed by a
 * bracketed root, logarithmic decrement of peaks and the critical speed from
 * it, limit-cycle measures.
 *
 * Linear stability: the linearised system dx/dt = A x is asymptotically
 * stable when every eigenvalue of A has a negative real part; the critical
 * speed is where the largest real part crosses zero as the speed grows.
 * Nonlinear stability from the time domain: the logarithmic decrement of
 * successive maxima p_k of a free response, delta = ln(p_k / p_{k+1})
 * (= 2 pi zeta / sqrt(1 - zeta^2) for a linear mode of damping ratio zeta),
 * whose zero crossing against speed is the critical speed (True, Vehicle
 * System Dynamics 23 (1994) 521-540; Knothe & Stichel, Rail Vehicle
 * Dynamics (2017) sec. 9).
 *
 * GSL's error handler is the application's (wheelrail/integrate.h): call
 * gsl_set_error_handler_off() once.  SI units where physical. */
#ifndef WHEELRAIL_ANALYSIS_H
#define WHEELRAIL_ANALYSIS_H

#include <stddef.h>

#include "wheelrail/integrate.h"
#include "wheelrail/status.h"

/* Linearisation: the Jacobian J (row-major n x n) of f at (t, x) by central
 * differences, column j with the step GSL_ROOT3_DBL_EPSILON max(|x_j|,
 * scale[j]) (scale NULL: 1); work: 3 n scratch.  Returns f's first non-zero
 * code (J undefined then) or 0. */
int wr_linearise(wr_ode_fn f, void *user_data, double t, const double *x, size_t n,
                 const double *scale, double *J, double *work);

/* Eigenvalues and eigenvectors of real n x n matrices (GSL's
 * gsl_eigen_nonsymmv: Francis QR on the Hessenberg form).  The workspace
 * holds all memory; _solve does not allocate. */
typedef struct wr_eigen wr_eigen;
wr_status wr_eigen_alloc(size_t n, wr_eigen **out); /* WR_EINVAL (n 0), WR_ENOMEM */
void wr_eigen_free(wr_eigen *w);                    /* NULL is a no-op */
/* Eigenvalues re[k] + i im[k] of A (row-major, not modified) in GSL's order;
 * vre, vim (n x n, may be NULL): eigenvector k in column k (unit norm).
 * WR_ENOCONV when QR does not converge, WR_EINVAL for NULL. */
wr_status wr_eigen_solve(wr_eigen *w, const double *A, double *re, double *im, double *vre,
                         double *vim);

/* A mode: one complex pair (listed once, im > 0) or one real eigenvalue. */
typedef struct wr_mode {
  double re, im; /* eigenvalue [1/s], im >= 0 [rad/s] */
  double freq;   /* damped frequency im / (2 pi) [Hz] */
  double zeta;   /* damping ratio -re / |eig| (< 0 unstable; +-1 real; 0 for a zero eigenvalue) */
  size_t k;      /* index of the eigenvalue in the solver's order */
} wr_mode;

/* The modes of n eigenvalues (re, im), least damped (largest real part)
 * first; *nm (<= n) modes into out (n entries).  WR_EINVAL for NULL. */
wr_status wr_modes_sort(size_t n, const double *re, const double *im, wr_mode *out, size_t *nm);

/* Critical speed by a bracketed root of a growth rate g(V) (largest real part
 * of the eigenvalues at speed V, NaN on failure): g is scanned at nscan (>= 2)
 * uniform speeds of [vmin, vmax] (0 < vmin < vmax) for the first change from
 * < 0 to >= 0, then refined by Brent's method (gsl_root_fsolver_brent) to a
 * bracket below vtol (> 0).  g need be continuous, not smooth (the least
 * damped eigenvalue may change).  WR_ERANGE with *vc = NaN when g >= 0 at
 * vmin or g < 0 up to vmax; WR_ENOCONV when g is NaN or Brent fails. */
wr_status wr_critical_speed(double (*g)(double V, void *user_data), void *user_data, double vmin,
                            double vmax, int nscan, double vtol, double *vc);

/* Logarithmic decrement per period of the peaks p[0..n-1] (positive maxima)
 * ignoring the first skip: minus the least-squares slope of ln p against the
 * peak index.  Needs n - skip >= 2 and every used p > 0: WR_EDOM otherwise.
 * delta > 0 decays. */
wr_status wr_logdec(const double *p, size_t n, size_t skip, double *delta);

/* The decrement at one speed, from the caller: WR_OK with *delta (NaN: no
 * result at this speed, e.g. too few peaks -- skipped in the bracketing);
 * any other status stops the search and is returned. */
typedef wr_status (*wr_decay_fn)(double V, double *delta, void *user_data);

/* Critical speed from the decrement: delta at each speed V[0..n-1] (n >= 2,
 * increasing) into delta[] (caller-owned, may be NULL); the first change from
 * decaying (> 0) to growing (<= 0) among the finite values, linear
 * interpolation, then regula falsi (Illinois) on further calls of fn until
 * successive estimates or the bracket differ by less than v_tol (0: the
 * interpolation only).  *vc; WR_ERANGE with *vc = NaN when there is no sign
 * change; WR_ENOCONV when a refining call gives NaN. */
wr_status wr_logdec_critical(wr_decay_fn fn, void *user_data, const double *V, size_t n,
                             double v_tol, double *delta, double *vc);

/* Limit cycle from its peaks (times t[], values p[], n of them): *amp the
 * largest peak, *freq (n - 1) / (t[n-1] - t[0]) [1/time] (NaN with n < 2;
 * *amp -Inf with n 0).  Either output may be NULL. */
wr_status wr_cycle_from_peaks(const double *t, const double *p, size_t n, double *amp,
                              double *freq);

#endif
