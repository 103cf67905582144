/* wheelrail/mbs.h -- rigid bodies, force elements and their assembly into one
 * first-order system of any dimension (the multibody layer).
 *
 * Model (what is assumed):
 *  - Every body moves by SMALL displacements and rotations relative to a
 *    reference frame (for the vehicle: the track-following frame, which moves
 *    along the track centre line; for the hunting wheelset: the track).  A
 *    body's six coordinates are the displacement (x, y, z) [m] of its
 *    reference point, which is its centre of mass, and small rotations
 *    (rx, ry, rz) [rad] about the frame's axes (track axes of DESIGN.md: x
 *    forward, y right, z down).  Kinematics are linear: a body point at
 *    offset r from the centre of mass moves by u + theta x r, with velocity
 *    v + omega x r, omega = d theta / dt.
 *  - Equations of motion (Newton-Euler, linearised about the nominal state):
 *    m a = F, I alpha = M, with the inertia tensor I about the centre of mass
 *    in frame axes, forces F and moments M about the centre of mass.  No
 *    quadratic velocity terms (second order in the small motions); a body
 *    may have a nominal spin about its y axis (a wheelset's rolling,
 *    wr_mbs_set_spin), whose linearised gyroscopic moments are included; the
 *    inertial forces of a curved, accelerating frame are the caller's
 *    external forces.
 *  - Selected degrees of freedom: each body moves only in the DOFs of its
 *    mask (the hunting wheelset: y and rz); the other coordinates stay zero
 *    (ideal constraints to the reference frame).  The reduced mass matrix of
 *    the selected DOFs must be positive definite.
 *  - The ground (WR_MBS_GROUND) is the reference frame itself, motionless.
 *
 * State vector x (dimension wr_mbs_dim):
 *    [ q (nq positions) | v (nq velocities, same order) | z (internal states) ]
 * q lists the selected DOFs of body 0 in the order x, y, z, rx, ry, rz, then
 * body 1, ...; z lists the internal states of the force elements in the order
 * they were added (one per damper with series stiffness).
 *
 * Force elements act between a point pa of body a and a point pb of body b
 * (wr_mbs_link; a or b may be the ground; the points given in the frame at
 * the nominal state, equal or not); the relative motion is that of b's point
 * minus a's point; the element's force acts on b at pb and its reaction on a
 * at pa (an axial element whose points differ should have its direction
 * along pb - pa, else the two forces form a couple):
 *  - linear spring-damper ("bushing"): stiffness and damping in the three
 *    frame axes and about them, f = -k d - c dv on b, component by component;
 *  - damper with series stiffness (a Maxwell element along a unit direction
 *    n): spring ks in series with damper c; its internal state is the
 *    damper's elongation s, ds/dt = ks (d - s) / c, force ks (d - s);
 *  - piecewise-linear spring along n: force g(d) of the elongation d along n,
 *    linear between breakpoints and extrapolated with the end slopes; a bump
 *    stop with clearance is the case g = 0 on [-gap, gap], slope k beyond.
 *
 * Operation order (relied on by the hunting case to keep its results
 * bit-identical): the generalised forces of a body start from the external
 * forces passed to wr_mbs_rhs, then each element adds its terms in the order
 * the elements were added (a spring-damper: its preload if set, the spring's
 * term, then the damper's, translations then rotations, then the moments of
 * its forces about the centre of mass), then the gyroscopic moments of a
 * spinning body; the acceleration of a DOF whose reduced mass matrix is
 * diagonal is the force divided by its mass.
 *
 * Lifecycle: _alloc, _add_body / _add_* elements, _finalize (lays out the
 * state; allocates), then _rhs as often as needed (does not allocate,
 * reentrant for a const model), _free.  SI units. */
#ifndef WHEELRAIL_MBS_H
#define WHEELRAIL_MBS_H

#include <stddef.h>

#include "wheelrail/status.h"

/* Index of the ground (the reference frame) as a body of an element. */
#define WR_MBS_GROUND (-1)

/* Degree-of-freedom mask bits of a body. */
enum {
  WR_MBS_X = 1 << 0,
  WR_MBS_Y = 1 << 1,
  WR_MBS_Z = 1 << 2,
  WR_MBS_RX = 1 << 3,
  WR_MBS_RY = 1 << 4,
  WR_MBS_RZ = 1 << 5,
  WR_MBS_ALL = (1 << 6) - 1
};

/* Number of coordinates of a rigid body. */
#define WR_MBS_NCOORD 6

typedef struct wr_mbs_body {
  double m;      /* mass [kg] (> 0) */
  double I[9];   /* inertia tensor about the centre of mass, frame axes, row-major [kg m^2]
                    (symmetric; the selected rotations' block positive definite) */
  double pos[3]; /* nominal position of the centre of mass in the frame [m] */
  unsigned dofs; /* selected DOFs, a mask of WR_MBS_X .. WR_MBS_RZ (non-zero) */
} wr_mbs_body;

typedef struct wr_mbs wr_mbs;

/* An empty model.  WR_EINVAL (out NULL), WR_ENOMEM. */
wr_status wr_mbs_alloc(wr_mbs **out);
void wr_mbs_free(wr_mbs *m); /* NULL is a no-op */

/* Add a body (copied); *id (may be NULL) receives its index (0, 1, ...).
 * WR_EDOM for a non-positive or non-finite mass, a non-finite or
 * non-symmetric inertia, an empty or invalid mask; WR_EINVAL after
 * _finalize. */
wr_status wr_mbs_add_body(wr_mbs *m, const wr_mbs_body *b, int *id);

/* Where an element attaches: bodies a and b (indices or WR_MBS_GROUND,
 * a != b) at the frame points pa, pb [m] (nominal state). */
typedef struct wr_mbs_link {
  int a;
  double pa[3];
  int b;
  double pb[3];
} wr_mbs_link;

/* Linear spring-damper on the link l: k[0..2] [N/m] and c[0..2] [N s/m]
 * along the frame axes x, y, z; k[3..5] [N m/rad] and c[3..5] [N m s/rad]
 * about them, on the relative rotation (zero: none).  *id (may be NULL): the
 * element's index.  WR_EDOM (negative or non-finite values), WR_EINVAL (NULL,
 * bad bodies, after _finalize), WR_ENOMEM. */
wr_status wr_mbs_add_spring_damper(wr_mbs *m, const wr_mbs_link *l, const double k[6],
                                   const double c[6], int *id);

/* Damper c [N s/m] (> 0) with series stiffness ks [N/m] (> 0) along the unit
 * vector n[3] (normalised here).  One internal state (the damper's
 * elongation; 0 is the unloaded element).  Its frequency response: force /
 * elongation = ks i w c / (ks + i w c). */
wr_status wr_mbs_add_series_damper(wr_mbs *m, const wr_mbs_link *l, const double n[3], double ks,
                                   double c, int *id);

/* Piecewise-linear spring along n[3]: force g(d) [N] against the elongation
 * d [m] along n given at np >= 2 breakpoints d[i] (strictly increasing) with
 * values g[i] (copied); the end segments are extended.  The force on b is
 * -g(d) n. */
wr_status wr_mbs_add_pwl_spring(wr_mbs *m, const wr_mbs_link *l, const double n[3], const double *d,
                                const double *g, size_t np, int *id);

/* Bump stop: a piecewise-linear spring with no force for |d| <= gap [m] (>= 0)
 * and stiffness k [N/m] (> 0) beyond. */
wr_status wr_mbs_add_bump_stop(wr_mbs *m, const wr_mbs_link *l, const double n[3], double gap,
                               double k, int *id);

/* Preload f0[6] of spring-damper e: its force and moment on b at zero
 * deflection and rate (f = f0 - k d - c dv; e.g. a suspension carrying the
 * static weight); potential -f0 . d.  Allowed after _finalize (the model is
 * then not to be shared while it changes).  WR_EINVAL (not a spring-damper),
 * WR_EDOM (not finite). */
wr_status wr_mbs_set_preload(wr_mbs *m, int e, const double f0[6]);

/* Nominal spin omega0 [rad/s] of body about the frame's y axis, for an
 * axisymmetric rotor about y (a wheelset: rolling forward at V in the track
 * axes of DESIGN.md is omega0 = -V / r0): the linearised gyroscopic moments
 * Iyy omega0 (wz, 0, -wx) (angular momentum Iyy omega0 along the tilted
 * axis; they do no work) join the body's moments.  The spin itself is not a
 * state.  0 by default; allowed after _finalize.  WR_EINVAL, WR_EDOM. */
wr_status wr_mbs_set_spin(wr_mbs *m, int body, double omega0);

/* Lay out the state and prepare the mass matrices.  WR_EINVAL (no body, or
 * twice), WR_EDOM (a reduced mass matrix not positive definite), WR_ENOMEM. */
wr_status wr_mbs_finalize(wr_mbs *m);

/* Sizes of a finalised model (0 before _finalize or for m NULL): state
 * dimension, number of position coordinates nq, internal states, bodies. */
size_t wr_mbs_dim(const wr_mbs *m);
size_t wr_mbs_nq(const wr_mbs *m);
size_t wr_mbs_nz(const wr_mbs *m);
size_t wr_mbs_nbodies(const wr_mbs *m);

/* Index in the state of body's coordinate c (0 .. 5 for x .. rz) as a
 * position; its velocity is at index + nq.  -1 when not selected (or bad
 * arguments).  The internal state of element e: wr_mbs_zindex (-1: none). */
long wr_mbs_qindex(const wr_mbs *m, int body, int c);
long wr_mbs_zindex(const wr_mbs *m, int element);

/* All six coordinates u[6] and velocities v[6] of a body in the state x (the
 * unselected ones zero; either pointer may be NULL). */
wr_status wr_mbs_body_state(const wr_mbs *m, const double *x, int body, double u[6], double v[6]);

/* The right-hand side dx/dt of the state x: positions' rates (the
 * velocities), accelerations from the external forces ext (6 per body: force
 * [N] and moment about the centre of mass [N m] in frame axes; NULL: none)
 * and the elements, and the internal states' rates.  x and dxdt must not
 * overlap.  Does not allocate.  WR_EINVAL (NULL, not finalised). */
wr_status wr_mbs_rhs(const wr_mbs *m, const double *x, const double *ext, double *dxdt);

/* Kinetic and potential energy [J] of the state x (the potential of the
 * springs, bump stops and series stiffnesses; dampers store none).  Either
 * pointer may be NULL. */
wr_status wr_mbs_energy(const wr_mbs *m, const double *x, double *kinetic, double *potential);

/* The force [N] of element e on body b at the state x (frame axes) and its
 * moment about b's centre of mass [N m] (either may be NULL). */
wr_status wr_mbs_element_force(const wr_mbs *m, int e, const double *x, double f[3], double mom[3]);

#endif
