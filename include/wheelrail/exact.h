/* wheelrail/exact.h -- Kalker's exact theory of 3-D elastic contact on the
 * half-space, discretised with boundary elements (what Kalker's program CONTACT
 * does, maintained by Vollebregt): the normal problem (NORM) and the
 * steady-state rolling tangential problem (TANG) on one uniform grid.
 *
 * Refs: [Kalker1990] ch. 5 (discretisation, steady rolling);
 *       [Love1929] (uniform pressure on a rectangle); [Johnson1985] sec. 3.2, 3.6;
 *       [PolonskyKeer1999] sec. 2 (constrained conjugate gradients for the normal
 *       problem); [LiuWangLiu2000] (the zero-padded FFT convolution);
 *       Vollebregt's ConvexGS (element-wise Gauss-Seidel for the frictional
 *       problem: [CONTACT]; [Vollebregt2014] is cited for it, to check);
 *       [WalkerNi2011] (Anderson acceleration).
 *       See docs/exact.md for the theory, algorithms and convergence study.
 *
 * Grid.  nx x ny rectangular elements of size dx x dy in the contact-patch plane
 * (x rolling direction, y lateral = the patch u axis of wheelrail/contact.h).
 * Element (i, j) has its centre at
 *     x_i = xc + (i - (nx - 1)/2) dx,   y_j = yc + (j - (ny - 1)/2) dy,
 * (xc, yc) = 0 unless set with wr_exact_set_centre.  Every grid array has
 * nx * ny entries, element (i, j) at index i + nx * j (x fastest).  Pressure and
 * tractions are piecewise constant on the elements; gaps, displacements and
 * slips are evaluated at the element centres (collocation).
 *
 * Materials: quasi-identity (equal elastic constants of wheel and rail), so the
 * normal and tangential problems are uncoupled and the normal problem is
 * solved first.
 *
 * Life cycle (FFTW-like): wr_exact_alloc makes the FFTW plans and the spectra
 * of the influence coefficients once; the solves do not allocate and may be
 * repeated any number of times; wr_exact_free releases everything.  A workspace
 * is used by one thread at a time; distinct workspaces are independent.  The
 * FFTW planner is not thread-safe: do not call wr_exact_alloc / wr_exact_free
 * concurrently from several threads (or call fftw_make_planner_thread_safe()).
 *
 * Usage:
 *     wr_exact *ws;
 *     wr_exact_alloc(64, 64, 2e-4, 2e-4, &mat, 0, &ws);
 *     wr_exact_gap_from_strips(ws, &strips, h);       // or fill h yourself
 *     wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, 80e3, NULL, &nr);
 *     wr_exact_tang_solve(ws, 1e-3, 0.0, 0.0, 0.3, NULL, &tr);
 *     const double *p = wr_exact_pressure(ws), *px = wr_exact_traction_x(ws);
 *     wr_exact_free(ws);
 *
 * SI units throughout. */
#ifndef WHEELRAIL_EXACT_H
#define WHEELRAIL_EXACT_H

#include "wheelrail/contact.h"
#include "wheelrail/status.h"

typedef struct wr_exact wr_exact;

/* Flags of wr_exact_alloc. */
enum {
  /* Plan the FFTs with FFTW_ESTIMATE instead of FFTW_MEASURE.  MEASURE (the
   * default) times a few algorithms once at allocation (tens to hundreds of ms
   * for the sizes of interest, less when FFTW already has wisdom for the size)
   * and gives 10-40 % faster transforms: right for a workspace reused for many
   * patches.  ESTIMATE plans instantly: right for one-off solves and tests. */
  WR_EXACT_ESTIMATE = 1u
};

/* Allocate a workspace for an nx x ny grid (1 <= nx, ny <= 4096) of dx x dy
 * elements [m] (> 0) and material mat (quasi-identity: both bodies mat).
 * Makes the FFT plans (zero-padded linear convolution on an Lx x Ly grid,
 * Lx >= 2 nx - 1 the next size with factors 2, 3, 5, 7 only) and the spectra of
 * the normal and steady-rolling tangential influence coefficients.
 * Returns WR_EDOM (bad sizes or material), WR_EINVAL (NULL), WR_ENOMEM; *out is
 * NULL on error. */
wr_status wr_exact_alloc(int nx, int ny, double dx, double dy, const wr_material *mat,
                         unsigned flags, wr_exact **out);

/* Free a workspace; NULL is a no-op. */
void wr_exact_free(wr_exact *ws);

/* Make ws an nx x ny grid (1 <= nx, ny <= 4096) of the same element size,
 * material and flags, as wr_exact_alloc would, but reusing the workspace's
 * memory when it is large enough and its FFT plans when the padded lengths and
 * ny are unchanged; the kernel spectra are recomputed (a few FFTs).  Meant for
 * sweeps where every patch gets its own grid (wr_exact_grid_for_patch): a
 * fresh allocation costs mostly page faults.  The solution in the workspace is
 * discarded (a warm start needs the same grid), the centre is kept; the same
 * nx, ny is a no-op that keeps the solution.  Returns WR_OK; WR_EDOM (sizes);
 * WR_EINVAL (NULL); WR_ENOMEM, after which the workspace has no grid (the
 * solves return WR_EINVAL) until a successful resize. */
wr_status wr_exact_resize(wr_exact *ws, int nx, int ny);

/* Grid for an exact solve of a patch known approximately: p is a wr_patch of
 * the Hertz, semi-Hertzian or Kik-Piotrowski models (wheelrail/normal.h) or of
 * wr_exact_patch.  The bounding box of its strips in contact (x from xl to xr,
 * u +- du/2) is enlarged about its centre by the factor 1 + margin and by pad
 * elements on every side and divided into dx x dy elements [m]; nx is then
 * rounded up to fill the padded FFT length (the FFT work depends only on that
 * length, so the larger potential area is free and a sweep needs few distinct
 * workspaces), likewise ny.  Typical: margin 0.1, pad 2 (the exact patch of a
 * non-Hertzian gap differs from the approximate one by a few elements).
 * Outputs nx, ny and the grid centre (xc, yc) [m] for wr_exact_set_centre, so
 * that wr_exact_gap_from_strips of the same strips fills the grid.
 * Returns WR_OK; WR_NOCONTACT when no strip of p is in contact (outputs 0);
 * WR_EDOM (dx, dy not > 0, margin < 0, pad < 0, non-finite patch data);
 * WR_ERANGE (more than 4096 elements in a direction); WR_EINVAL (NULL). */
wr_status wr_exact_grid_for_patch(const wr_patch *p, double dx, double dy, double margin, int pad,
                                  int *nx, int *ny, double *xc, double *yc);

/* Place the grid: (xc, yc) [m] is the centre of the grid in the patch frame
 * (default 0, 0).  Affects the element coordinates (gap from strips, spin
 * creepage, moments), not the influence coefficients.  WR_EDOM if not finite. */
wr_status wr_exact_set_centre(wr_exact *ws, double xc, double yc);

/* Rolling step dq [m] of the steady-rolling slip (CONTACT's DQ), dx/10 <= dq <= dx
 * (else WR_EDOM; WR_EINVAL for NULL or a workspace without a grid).  The slip
 * is s_I = w_I + (u_I - u'_I)/dq with u' the displacement of the same tractions
 * on the grid shifted upstream by dq (Kalker's transient formulation at steady
 * state; the coefficients at the shifted offsets come from the element
 * formula).  dq = dx, the default and Kalker's choice, is the difference with
 * the upstream element; smaller steps move the difference towards the element
 * centre (and need more iterations: about 1x at dq = dx/2, 3x at dx/4, 14x at
 * dx/10 on 40 x 40, beyond the default iteration limit; below dx/10 the solver
 * stalls and the difference loses precision, hence the bound).  Kept over wr_exact_resize;
 * invalidates the tangential warm start.  See docs/exact.md, "The rolling step". */
wr_status wr_exact_set_rolling_step(wr_exact *ws, double dq);
#define WR_EXACT_MIN_STEP 0.1 /* the shortest rolling step, in element sizes dx */
double wr_exact_rolling_step(const wr_exact *ws); /* [m]; NaN for NULL */

/* Grid description. */
void wr_exact_grid(const wr_exact *ws, int *nx, int *ny, double *dx, double *dy);
double wr_exact_x(const wr_exact *ws, int i); /* centre of column i [m] */
double wr_exact_y(const wr_exact *ws, int j); /* centre of row j [m] */

/* Options of the solves; wr_exact_opts_default fills the defaults given here.
 * Passing NULL to a solve means the defaults. */
typedef struct wr_exact_opts {
  double tol_normal; /* stop when sum|p_k - p_{k-1}| <= tol sum p_k  (1e-6) */
  int maxit_normal;  /* iteration limit of the CG solver (500) */
  double tol_tang;   /* stop when max|q_k - q_{k-1}| <= tol min(mu max p, max|q_k|) (1e-5) */
  int maxit_tang;    /* limit on the tangential iterations (500) */
  int warm;          /* 1: start from the solution in the workspace (previous
                        solve on the same grid), 0: cold start (0) */
} wr_exact_opts;

void wr_exact_opts_default(wr_exact_opts *o);

/* ---- normal problem (Kalker's NORM) ------------------------------------- */

/* What the normal solve prescribes. */
typedef enum wr_exact_control {
  WR_EXACT_FORCE = 0,   /* total normal force fn [N] given; approach solved */
  WR_EXACT_APPROACH = 1 /* approach delta [m] given; force solved */
} wr_exact_control;

typedef struct wr_exact_normal {
  double fn;         /* total normal force [N] */
  double delta;      /* rigid approach in the deformed gap e = h + u - delta [m] */
  double area;       /* contact area: elements with p > 0 times dx dy [m^2] */
  double p0;         /* maximum element pressure [Pa] */
  double x_p0, y_p0; /* centre of the element with the maximum pressure [m] */
  int ncontact;      /* number of elements in contact */
  int nedge;         /* contact elements on the grid boundary (first or last row or
                        column): > 0 means the potential area may cut the patch */
  int ncut;          /* contact elements next to an excluded element (h = +inf, e.g.
                        beyond the strips of wr_exact_gap_from_strips): > 0 means the
                        patch is cut inside the grid */
  int iter;          /* CG iterations used */
  double resid;      /* last relative change sum|dp| / sum p */
} wr_exact_normal;

/* Solve the normal problem for the undeformed gap h [m] at the nx*ny element
 * centres: find p >= 0 with the deformed gap e = h + u(p) - delta >= 0 and
 * p e = 0 everywhere, where u(p) is the combined normal displacement of both
 * half-spaces (Love's influence coefficients, see influence.c) and delta the
 * rigid approach.  h < 0 is interpenetration at delta = 0; h = +INFINITY
 * excludes an element from the potential contact area.  Several disconnected
 * contact regions in one grid are allowed (they share the rigid approach).
 *   ctl == WR_EXACT_FORCE:    value = fn >= 0 [N], delta is solved for;
 *   ctl == WR_EXACT_APPROACH: value = delta [m], fn follows.
 * Algorithm: Polonsky & Keer (1999) constrained CG, one or two FFT
 * convolutions per iteration (see exact_norm.c).  The pressure stays in the
 * workspace (wr_exact_pressure) for the tangential solve.
 * Returns WR_OK; WR_NOCONTACT (zero pressure: fn == 0 or no interpenetration);
 * WR_ENOCONV (iteration limit: res and the pressure hold the last iterate);
 * WR_EDOM (h NaN or -inf, value out of range); WR_EINVAL (NULL).  On WR_EDOM
 * and WR_EINVAL the result fields are NaN and the pressure is zero. */
wr_status wr_exact_normal_solve(wr_exact *ws, const double *h, wr_exact_control ctl, double value,
                                const wr_exact_opts *opts, wr_exact_normal *res);

/* Undeformed gap at the element centres from a strip description
 * (wheelrail/contact.h): gap(x, u_k) = h[k] + ax[k] (x - xc[k])^2 on strip k,
 * interpolated linearly across u between the strips enclosing y_j; within half
 * a strip width beyond the first/last strip the end strip is used; farther out
 * the element is excluded (h = +INFINITY).  h has nx*ny entries.  The grid y
 * axis is the strips' u axis.  WR_EDOM when the strips are malformed (n out of
 * range, u not increasing, non-finite values). */
wr_status wr_exact_gap_from_strips(const wr_exact *ws, const wr_strips *s, double *h);

/* Summary of the last normal solution as a wr_patch (wheelrail/contact.h): the
 * strips are the grid rows j (u = y_j, du = dy); strip j spans the contact
 * elements of row j, x in [xl, xr], and pm is chosen so that the semi-elliptic
 * strip pressure carries the row's force.  delta is the maximum
 * interpenetration (approach minus the minimum gap); stiffness is the Hertzian
 * estimate 3 fn / (2 delta).  WR_ERANGE when ny > out->cap, WR_EINVAL
 * when no normal solution exists in the workspace. */
wr_status wr_exact_patch(const wr_exact *ws, wr_patch *out);

/* Normal displacement difference u = A p [m] of the pressure grid p [Pa] at all
 * element centres (FFT convolution); p and u have nx*ny entries and may alias.
 * Does not allocate and does not touch the solution in the workspace. */
wr_status wr_exact_displacement(wr_exact *ws, const double *p, double *u);

/* Use a given pressure grid [Pa] (>= 0, nx*ny entries) for the tangential
 * problem instead of a normal solve (e.g. a Hertzian pressure). */
wr_status wr_exact_set_pressure(wr_exact *ws, const double *p);

/* ---- tangential problem, steady-state rolling (Kalker's TANG) ------------ */

typedef struct wr_exact_tang {
  double fx, fy; /* total tangential force on the wheel [N] */
  double mz;     /* spin moment on the wheel about the patch origin, sum (x qy - y qx) dA [N m] */
  int nadh;      /* elements in adhesion */
  int nslip;     /* elements in slip */
  int iter;      /* iterations (slip evaluations) used */
  double resid;  /* last max|dq| / min(mu max p, max|q|) */
} wr_exact_tang;

/* Element states in wr_exact_state(). */
enum { WR_EXACT_EXTERIOR = 0, WR_EXACT_ADHESION = 1, WR_EXACT_SLIP = 2 };

/* Steady-state rolling with creepages xi, eta [-] and spin phi [1/m] (the
 * rigid slip of the wheel relative to the rail divided by the rolling speed,
 * w = (xi - phi y, eta + phi x)) and Coulomb friction coefficient mu (> 0),
 * on the pressure in the workspace.  Unknown: the traction q = (qx, qy) [Pa]
 * that the rail exerts on the wheel.  Discrete slip (Kalker 1990, sec. 5.2):
 *     s_I = w_I + (u_I - u_I') / dx,   w_I = w at the centre of element I,
 * u the tangential displacement difference of wheel and rail, I' the element
 * upstream of I (at x + dx: material flows towards -x); with a rolling step
 * dq != dx (wr_exact_set_rolling_step) u_I' is the displacement at x_I + dq
 * and the difference is divided by dq.  Conditions on every
 * element with p > 0: |q| <= mu p;  s = 0 where |q| < mu p (adhesion);
 * q = -mu p s / |s| where |s| > 0 (slip).  Elsewhere q = 0.  Forces oppose the
 * creepage: for small xi, fx = -G a b C11 xi (Kalker's linear theory).
 * Algorithm: a FASTSIM-preconditioned fixed point on the tractions (the model
 * problem solved by marching each row from the leading edge with the exact
 * local slip constraint), Anderson-accelerated, the slip of every iterate
 * computed exactly with FFTs (see exact_tang.c: element Gauss-Seidel diverged
 * in our tests for steady rolling; CONTACT's SteadyGS was not re-implemented).
 * The scheme is first order in the element size: the eta + phi case of
 * docs/exact.md converges to -0.625 from -0.593 (40 x 40 elements).
 * Returns WR_OK; WR_NOCONTACT (no pressure: zero traction); WR_ENOCONV (iteration
 * limit; last iterate kept); WR_EDOM (non-finite creepage, mu <= 0); WR_EINVAL
 * (NULL, or no pressure in the workspace). */
wr_status wr_exact_tang_solve(wr_exact *ws, double xi, double eta, double phi, double mu,
                              const wr_exact_opts *opts, wr_exact_tang *res);

/* Results held by the workspace (nx*ny entries, valid until the next solve or
 * wr_exact_free).  Slips are the dimensionless relative slip velocities s;
 * multiply by the rolling speed for m/s. */
const double *wr_exact_pressure(const wr_exact *ws);     /* p [Pa] */
const double *wr_exact_traction_x(const wr_exact *ws);   /* qx [Pa] on the wheel */
const double *wr_exact_traction_y(const wr_exact *ws);   /* qy [Pa] on the wheel */
const double *wr_exact_slip_x(const wr_exact *ws);       /* sx [-] (0 outside the contact) */
const double *wr_exact_slip_y(const wr_exact *ws);       /* sy [-] */
const unsigned char *wr_exact_state(const wr_exact *ws); /* WR_EXACT_EXTERIOR/ADHESION/SLIP */

#endif
