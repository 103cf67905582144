/* wheelrail/hunting.h -- hunting stability of a suspended wheelset on straight track.
 *
 * The two-degree-of-freedom wheelset (lateral displacement y, yaw psi) of
 * Iwnicki (2003), "Simulation of wheel-rail contact forces", Fatigue Fract.
 * Engng Mater. Struct. 26, 887-900 ([Iwnicki2003]), eq. (16):
 *
 *   m ydd  + 2 f22 (yd/V - psi) + 2 f23 psid/V + W lambda y / l0 + Fsusp_y = 0
 *   Iz psidd - 2 f23 (yd/V - psi) + 2 f33 psid/V + 2 f11 l0^2 psid/V
 *            + 2 f11 l0 lambda y / r0 + Msusp_z = 0
 *
 * with f11 = G a b c11, f22 = G a b c22, f23 = G (ab)^1.5 c23, f33 = G (ab)^2 c33
 * (Kalker's linear theory, [Iwnicki2003] eqs (12), (14)), the gravitational stiffness
 * W lambda / l0 ([Iwnicki2003] eqs (4)-(8)) and a primary suspension of two
 * axleboxes at lateral semi-spacing l/2, each with longitudinal stiffness k1x,
 * damping c1x and lateral stiffness k1y, damping c1y:
 *   Fsusp_y = 2 k1y y + 2 c1y yd,   Msusp_z = 2 (l/2)^2 (k1x psi + c1x psid).
 * The validation case is the suspended wheelset of [MontenegroCalcada2023] sec.
 * 4.3 (models A, B, C; parameters in its sec. 4.3.2; see docs/hunting.md).
 *
 * Three things are offered:
 *  - the linear model: state matrix, eigenvalues (GSL), damping ratio of each
 *    mode against speed, critical speed (real part of the least-damped
 *    eigenvalue crossing zero, bracketed root on speed);
 *  - a time-domain solver (GSL odeiv2 and own steppers) for the nonlinear wheelset, whose
 *    wheel-rail forces come from a CONTACT PROVIDER callback, with two built-in
 *    providers (linear conical; conical tread + flange spring + saturated creep);
 *  - stability post-processing: logarithmic decrement of successive peaks of
 *    y(t), critical speed from the decrement's zero crossing, limit cycles.
 *
 * Conventions (DESIGN.md): track axes x forward, y to the right, z down; psi > 0
 * turns the wheelset's nose to the right (clockwise seen from above).  Wheel 0 is
 * the left wheel (at y = -l0), wheel 1 the right wheel (at y = +l0).  The state
 * vector is x = (y [m], psi [rad], yd [m/s], psid [rad/s]).  SI units throughout.
 *
 * Lifecycle of the time-domain solver (as SUNDIALS' CVODE):
 *
 *   wr_hunting_model m;  wr_hunting_model_builtin("C", &m);
 *   wr_hunting_sim *s;   wr_hunting_sim_create(&m, wr_hunting_contact_flange, NULL, &s);
 *   wr_hunting_sim_set_stepper(s, WR_HUNTING_RKF45);     // optional settings
 *   double x0[4] = {2e-3, 0, 0, 0};
 *   wr_hunting_sim_init(s, 70.0, x0);                    // speed [m/s], state at t = 0
 *   wr_hunting_sim_run(s, 5.0, 1e-3, samples, cap, &n);  // or _advance() step by step
 *   wr_hunting_sim_free(s);
 *
 * All allocation happens in _create (and _set_max_peaks); _init, _advance and
 * _run do not allocate.  A solver handle is used by one thread at a time; there
 * are no globals, so threads or MPI ranks can each own one.
 *
 * Built on the dynamics layers (sources in src/cases/hunting_*.c): the
 * wheelset is a body of wheelrail/mbs.h moving in y and yaw with its
 * suspension as a spring-damper to the track, integrated by
 * wheelrail/integrate.h (its steppers and peak events), analysed by
 * wheelrail/analysis.h (eigenvalues, critical speed, logarithmic decrement).
 * GSL's error handler is the application's: call gsl_set_error_handler_off()
 * once at start (the CLI does), or GSL aborts on errors these functions
 * report as a status. */
#ifndef WHEELRAIL_HUNTING_H
#define WHEELRAIL_HUNTING_H

#include <stddef.h>
#include <stdio.h>

#include "wheelrail/creep.h"
#include "wheelrail/geometry.h"
#include "wheelrail/status.h"

/* ------------------------------------------------------------------------- */
/* Model parameters                                                           */

#define WR_HUNTING_NAME_MAX 64

typedef struct wr_hunting_model {
  char name[WR_HUNTING_NAME_MAX]; /* label used in output tables ("B") */
  /* wheelset */
  double m;  /* wheelset mass [kg] (> 0) */
  double iz; /* yaw moment of inertia [kg m^2] (> 0) */
  double r0; /* rolling radius in the central position [m] (> 0) */
  double l0; /* half the lateral distance between the contact points [m] (> 0) */
  double W;  /* axle load: vertical force of the wheelset on the rails [N] (>= 0) */
  /* contact (the tread contact in the central position) */
  double lambda;             /* conicity [-] (>= 0) */
  double a, b;               /* contact ellipse semi-axes, a along rolling, b lateral [m] (> 0) */
  double c11, c22, c23, c33; /* Kalker's coefficients [-] (c23, c33 used when spin = 1) */
  double E, nu;              /* Young's modulus [Pa], Poisson's ratio [-] -> G = E / (2 (1 + nu)) */
  double mu;                 /* friction coefficient for creep saturation [-] (> 0) */
  /* primary suspension, per side (two axleboxes) */
  double l;        /* distance between the two longitudinal suspensions [m] (>= 0) */
  double k1x, c1x; /* longitudinal stiffness [N/m] and damping [N s/m] per side */
  double k1y, c1y; /* lateral stiffness [N/m] and damping [N s/m] per side */
  /* flange (used by wr_hunting_contact_flange) */
  int flange;        /* 1: a flange limits the lateral play; 0: conical tread only */
  double flange_gap; /* lateral play before flange contact, each side [m] (> 0) */
  double flange_k;   /* lateral stiffness of the flange contact + rail [N/m] (> 0) */
  /* options of the linear model (and of the built-in providers) */
  int gravity; /* 1: include the gravitational stiffness W lambda / l0 */
  int spin;    /* 1: include the spin coefficients f23, f33 */
} wr_hunting_model;

/* Coefficients derived from a model (what eq. 16 actually uses). */
typedef struct wr_hunting_coef {
  double G;          /* shear modulus [Pa] */
  double f11, f22;   /* G a b c11, G a b c22 [N] */
  double f23;        /* G (ab)^1.5 c23 [N m] (0 when spin = 0) */
  double f33;        /* G (ab)^2 c33 [N m^2] (0 when spin = 0) */
  double ky, cy;     /* lateral suspension stiffness 2 k1y [N/m], damping 2 c1y [N s/m] */
  double kpsi, cpsi; /* yaw suspension stiffness 2 k1x (l/2)^2 [N m/rad], damping [N m s/rad] */
  double kg;         /* gravitational stiffness W lambda / l0 [N/m] (0 when gravity = 0) */
} wr_hunting_coef;

/* Fill *m with a built-in model: "A", "B" or "C" of [MontenegroCalcada2023] sec. 4.3
 * (A: no suspension; B: suspended, conical tread; C: as B with a flange, for
 * the flange-contact study), with the parameters of [MontenegroCalcada2023] sec. 4.3.2 and the
 * defaults documented in docs/hunting.md.  WR_EINVAL for an unknown name. */
wr_status wr_hunting_model_builtin(const char *name, wr_hunting_model *m);

/* Check every field (finite, in range).  WR_EDOM with err naming the field. */
wr_status wr_hunting_model_check(const wr_hunting_model *m, wr_error *err);

/* Derived coefficients of a checked model.  WR_EDOM when the model is invalid. */
wr_status wr_hunting_model_coef(const wr_hunting_model *m, wr_hunting_coef *c);

/* Read a model from a YAML file (format in docs/hunting.md).  The file goes
 * through the library's checked YAML path (at most 1 MiB of UTF-8 text, one
 * document, no anchors or tags; numbers decimal only).  Malformed YAML,
 * unknown keys, missing required keys, non-numeric values and out-of-range
 * values give WR_EPARSE or WR_EDOM with err naming the file and the line; a
 * file that cannot be opened or read gives WR_EIO.  On error every number of
 * *m is NaN. */
wr_status wr_hunting_model_read(const char *path, wr_hunting_model *m, wr_error *err);

/* The same for n bytes of YAML text at buf (need not be NUL-terminated);
 * name (may be NULL) stands for the file name in err. */
wr_status wr_hunting_model_read_mem(const char *name, const char *buf, size_t n,
                                    wr_hunting_model *m, wr_error *err);

/* ------------------------------------------------------------------------- */
/* Linear model                                                               */

/* State matrix A (row-major 4x4) of xdot = A x at speed V [m/s] (> 0). */
wr_status wr_hunting_linear_matrix(const wr_hunting_model *m, double V, double A[16]);

/* The modes at one speed.  A complex pair is one mode (listed once, im > 0);
 * a real eigenvalue is a mode of its own.  Modes are sorted least damped first. */
typedef struct wr_hunting_modes {
  double V;        /* speed [m/s] */
  int n;           /* number of modes, 2 .. 4 */
  double re[4];    /* real part of the eigenvalue [1/s] */
  double im[4];    /* imaginary part (>= 0) [rad/s] */
  double freq[4];  /* damped frequency im / (2 pi) [Hz] */
  double zeta[4];  /* damping ratio -re / |eig| [-]: < 0 unstable; +-1 for a real eigenvalue */
  double psi_y[4]; /* mode shape: |psi| / |y| of the eigenvector [rad/m] (Inf: pure yaw) */
  double phase[4]; /* phase of psi relative to y in the eigenvector [rad] */
  double eig_re[4], eig_im[4]; /* all four eigenvalues as GSL returned them */
} wr_hunting_modes;

/* Eigenvalues and eigenvectors of A(V) by gsl_eigen_nonsymmv, as modes. */
wr_status wr_hunting_linear_modes(const wr_hunting_model *m, double V, wr_hunting_modes *out);

/* Damping table: modes at each of the n speeds V[i] [m/s] into out[i] (caller-owned). */
wr_status wr_hunting_damping_table(const wr_hunting_model *m, const double *V, size_t n,
                                   wr_hunting_modes *out);

/* Largest real part of the eigenvalues at speed V [1/s] (> 0: unstable); NaN on error. */
double wr_hunting_linear_growth(const wr_hunting_model *m, double V);

/* Linear critical speed: scans [vmin, vmax] (0 < vmin < vmax, [m/s]) on nscan (>= 2)
 * uniform speeds for the first change from stable to unstable, then refines with
 * Brent's method to |dV| <= 1e-9 vmax.  *vc [m/s] and *freq [Hz] (frequency of the
 * eigenvalue that crosses; NULL allowed).  Returns WR_ERANGE with *vc = NaN when
 * the wheelset is already unstable at vmin (model A: unstable at every speed) or
 * still stable at vmax. */
wr_status wr_hunting_linear_critical(const wr_hunting_model *m, double vmin, double vmax, int nscan,
                                     double *vc, double *freq);

/* ------------------------------------------------------------------------- */
/* Contact provider: the wheel-rail forces of the time-domain model            */

/* What the provider is given: the wheelset's kinematics on straight track. */
typedef struct wr_hunting_kin {
  double t;        /* time [s] */
  double V;        /* forward speed [m/s] (> 0) */
  double omega;    /* axle spin speed [rad/s] (= V / r0 in the 2-DOF model) */
  double y, psi;   /* lateral displacement [m], yaw angle [rad] */
  double yd, psid; /* their rates [m/s], [rad/s] */
  int detail;      /* non-zero: fill wr_hunting_forces.wheel[] (output points);
                      zero: only fy, mz are needed (inside the integrator) */
} wr_hunting_kin;

/* One wheel's contact, for output.  Track axes; NaN where a provider does not
 * model a quantity. */
typedef struct wr_hunting_wheel {
  double fn;           /* normal force of the tread contact [N] */
  double fx, fy;       /* creep forces of the tread contact on the wheel [N] */
  double mz;           /* spin moment of the tread contact [N m] */
  double xi, eta, phi; /* longitudinal, lateral [-] and spin [1/m] creepages */
  double r;            /* rolling radius [m] */
  double fy_flange;    /* lateral force of the flange contact on the wheel [N] (0: none) */
  double fn_flange;    /* normal force of the flange contact [N] (0: none; NaN: not modelled) */
  double fy_total;     /* all lateral wheel-rail force on this wheel [N] (creep,
                          flange, lateral components of the normal forces) */
  int flange;          /* 1 while the flange is in contact */
} wr_hunting_wheel;

/* What the provider returns: the resultant of all wheel-rail forces on the
 * wheelset (the suspension is added by the solver). */
typedef struct wr_hunting_forces {
  double fy;                 /* lateral force on the wheelset [N] */
  double mz;                 /* yaw moment about the wheelset centre, positive as psi [N m] */
  wr_hunting_wheel wheel[2]; /* 0 left, 1 right; filled when kin->detail != 0 */
  wr_status status;          /* with WR_HUNTING_FATAL: why (a wr_status error; the solver
                                preset it to WR_EINVAL) */
} wr_hunting_forces;

/* What a contact provider returns (its own codes, not wr_status ranges). */
typedef enum wr_hunting_rc {
  WR_HUNTING_OK = 0,     /* out->fy and out->mz (and, if kin->detail, out->wheel[]) are set */
  WR_HUNTING_RETRY = 1,  /* recoverable at this trial state (a contact search that did not
                            converge, no contact): the integrator retries with a smaller step
                            (at most WR_HUNTING_MAX_RETRIES halvings in a row) */
  WR_HUNTING_DERAIL = 2, /* the state is beyond a derailment limit: retried with smaller steps
                            like WR_HUNTING_RETRY; the solver returns WR_EDERAIL when no
                            smaller step avoids it */
  WR_HUNTING_FATAL = -1  /* stop: the solver returns out->status */
} wr_hunting_rc;

/* The contact provider callback.  Contract (as SUNDIALS' right-hand sides):
 * it returns a wr_hunting_rc (above): WR_HUNTING_OK with the forces set,
 * WR_HUNTING_RETRY or WR_HUNTING_DERAIL at a trial state to be retried with a
 * smaller step, WR_HUNTING_FATAL with out->status set to stop the run.
 * The provider may be called at trial states that are later rejected, and in
 * any order of time; it must not keep state that assumes monotonic time unless
 * it is only a hint (e.g. a warm start).  It must not allocate if it is to be
 * used in real-time runs.  model is the solver's copy of the model; user_data
 * is the pointer given to wr_hunting_sim_create (profiles, geometry tables,
 * contact workspaces...).  Non-finite fy or mz are treated as recoverable. */
typedef wr_hunting_rc (*wr_hunting_contact_fn)(const wr_hunting_model *model,
                                               const wr_hunting_kin *kin, wr_hunting_forces *out,
                                               void *user_data);

#define WR_HUNTING_MAX_RETRIES 30

/* Built-in provider (a): the linear conical contact, exactly the wheel-rail
 * terms of eq. (16) (creep forces, spin and gravitational terms per the model's
 * options).  user_data is ignored. */
wr_hunting_rc wr_hunting_contact_linear(const wr_hunting_model *model, const wr_hunting_kin *kin,
                                        wr_hunting_forces *out, void *user_data);

/* Built-in provider (b): conical tread (rolling radii r0 +- lambda y), Kalker
 * linear creep with Johnson-Vermeulen saturation ([Iwnicki2003] eq. (13); normal load
 * W/2 per wheel, friction mu), the model's gravity and spin options, and, when
 * model->flange, a flange as a lateral spring of stiffness flange_k acting
 * beyond the play flange_gap.  user_data is ignored. */
wr_hunting_rc wr_hunting_contact_flange(const wr_hunting_model *model, const wr_hunting_kin *kin,
                                        wr_hunting_forces *out, void *user_data);

/* Built-in provider (c): the library's full wheel-rail contact of real
 * profiles -- the rigid contact search with every contact point (tread,
 * flange, two-point contact), the loaded wheelset under the axle load with a
 * normal model (load sharing by elasticity; wheelrail/load.h), creepages from
 * the wheelset's velocities (wheelrail/rolling.h) and a tangential model.  The
 * model's mass, inertia and suspension are used by the solver; its contact
 * data (lambda, a, b, c_ij, flange) and its r0 are not: they come from the
 * profiles.  The axle spins at Omega = V / r_roll, r_roll the free-rolling
 * radius of the centred wheelset on the profiles (kin->omega = V / r0 is not
 * used: a mismatch would drive or brake the wheelset; docs/hunting.md).
 * Beyond the derailment limit of |y| (wr_hunting_profile_contact_flange_limits)
 * it returns WR_HUNTING_DERAIL.  user_data: a wr_hunting_profile_contact. */
typedef struct wr_hunting_profile_contact wr_hunting_profile_contact;

/* Wheel and rail profiles (the same on both sides), wheelset and track
 * parameters (NULL: the benchmark's), normal and tangential models (FASTSIM
 * and the closed-form laws), axle load W [N], E [Pa], nu, mu.  Errors:
 * WR_EDOM, WR_EUNSUP (exact normal model, table or exact tangential), the geometry's errors. */
wr_status wr_hunting_profile_contact_alloc(const wr_profile *wheel, const wr_profile *rail,
                                           const wr_wheelset_params *ws, const wr_track_params *tr,
                                           wr_normal_model normal, wr_creep_model tangential,
                                           double load, double E, double nu, double mu,
                                           wr_hunting_profile_contact **out, wr_error *err);
void wr_hunting_profile_contact_free(wr_hunting_profile_contact *c); /* NULL: no-op */
/* Calls of the provider, and how many were refused (recoverable failures). */
void wr_hunting_profile_contact_stats(const wr_hunting_profile_contact *c, long *calls,
                                      long *failures);
struct wr_fastsim_opts;
/* FASTSIM's options for the creep forces (grid nx x ny, scheme, ...; copied;
 * NULL: the provider's default, 12 x 12 with the midpoint scheme, which it
 * starts with -- limit cycles within 1.3 % of the converged FASTSIM's (the
 * library's 20 x 20 original grid: 1.9 %) at about half its cost per patch.  The
 * accuracy and cost of the grids in the time domain: docs/hunting.md.  WR_EINVAL (c NULL), WR_EDOM
 * (an option out of range, grid above 1000). */
wr_status wr_hunting_profile_contact_set_fastsim(wr_hunting_profile_contact *c,
                                                 const struct wr_fastsim_opts *o);
/* The free-rolling radius r_roll [m] of the centred wheelset (y = psi = 0,
 * zero torque of the creep forces about the axle under the load, with the
 * tangential model given at _alloc and FASTSIM's grid of that moment; the
 * mean rolling radius of the loaded contacts when mu = 0), found at _alloc:
 * the axle spins at V / r_roll.  S1002 / UIC60-MB 1:40 at the benchmark's
 * gauge: 0.45998 m.  NaN for c NULL. */
double wr_hunting_profile_contact_rolling_radius(const wr_hunting_profile_contact *c);
/* Flange climb and derailment (found at _alloc by scanning the rigid contact
 * at psi = 0): *y_steep [m], where the flange contact reaches the flange's
 * steepest angle (beyond it the wheel climbs its flange), and *y_derail [m],
 * where the climbing contact's angle has fallen to half the steepest one (or
 * the contact is lost).  A provider call with |y| > y_derail returns
 * WR_HUNTING_DERAIL; the solver takes it at a trial state as a reason for a smaller
 * step, and when the motion itself reaches the limit stops with WR_EDERAIL
 * (wr_hunting_sim_last_error says when and where).  The steepest angle counts
 * once above 0.5 rad (a flange's); profiles whose contact angle never gets
 * there within 100 mm have no limit: *y_steep NaN, *y_derail infinite.
 * S1002 / UIC60-MB 1:40: 6.4 and 13.5 mm.  WR_EINVAL for NULL. */
wr_status wr_hunting_profile_contact_flange_limits(const wr_hunting_profile_contact *c,
                                                   double *y_steep, double *y_derail);
/* Loaded-wheelset solves (wr_load_solve) so far: a call at exactly the pose
 * (y, psi) of the last successful solve reuses it and costs only the creep
 * forces (the normal problem does not depend on the velocities). */
long wr_hunting_profile_contact_solves(const wr_hunting_profile_contact *c);
/* Loaded-wheelset solves so far that could not give each wheel W/2 and took
 * the rigid contact's roll with vertical balance instead (wheelrail/load.h:
 * the semi-Hertzian and Kik-Piotrowski models at a jump of their patch, where
 * multi-Hertz blends; or a failed solve): a force step at those poses.  The
 * CLI reports them. */
long wr_hunting_profile_contact_fallbacks(const wr_hunting_profile_contact *c);
wr_hunting_rc wr_hunting_contact_profile(const wr_hunting_model *model, const wr_hunting_kin *kin,
                                         wr_hunting_forces *out, void *user_data);

/* ------------------------------------------------------------------------- */
/* Time-domain solver                                                         */

typedef enum wr_hunting_stepper {
  WR_HUNTING_RKF45 = 0,  /* adaptive Runge-Kutta-Fehlberg 4(5) (default; see docs) */
  WR_HUNTING_RKCK,       /* adaptive Cash-Karp 4(5) */
  WR_HUNTING_RK8PD,      /* adaptive Prince-Dormand 8(9) */
  WR_HUNTING_RK4,        /* classical RK4, adaptive by step doubling */
  WR_HUNTING_RK4_FIXED,  /* classical RK4 at the fixed step of _set_step (real time) */
  WR_HUNTING_RK4IMP,     /* implicit Gauss 4th order, adaptive (finite-difference Jacobian) */
  WR_HUNTING_MSBDF,      /* variable-order BDF (finite-difference Jacobian) */
  WR_HUNTING_SPLIT,      /* adaptive, second order, one new pose (y, psi) per step: the
                            pose-dependent forces linear in time over the step, the
                            velocities' response (the fast creep relaxation) exact; for the
                            profile provider (see docs/hunting.md); 3 calls at the start,
                            1 per trial step, 3 more at the pose of an accepted step */
  WR_HUNTING_SPLIT_FIXED /* the same at the fixed step of _set_step (real time) */
} wr_hunting_stepper;

/* "rkf45", "rkck", "rk8pd", "rk4", "rk4-fixed", "rk4imp", "msbdf", "split", "split-fixed". */
const char *wr_hunting_stepper_name(wr_hunting_stepper s);
wr_status wr_hunting_stepper_parse(const char *name, wr_hunting_stepper *s);

typedef struct wr_hunting_sim wr_hunting_sim;

/* Create a solver for model m (copied; checked) with the contact provider fn and
 * its user_data (may be NULL).  Defaults: rkf45, rtol 1e-4, atol 1e-7 m / rad on
 * positions and 1e-6 m/s, rad/s on velocities (chosen by measurement, see
 * docs/hunting.md), initial step 1e-3 s, room for 4096 peaks.  WR_EDOM (invalid model), WR_EINVAL
 * (fn NULL), WR_ENOMEM. */
wr_status wr_hunting_sim_create(const wr_hunting_model *m, wr_hunting_contact_fn fn,
                                void *user_data, wr_hunting_sim **out);
void wr_hunting_sim_free(wr_hunting_sim *s); /* NULL is a no-op */

/* Options; each takes effect at the next _init.  WR_EDOM / WR_EINVAL on bad values. */
wr_status wr_hunting_sim_set_stepper(wr_hunting_sim *s, wr_hunting_stepper st);
/* rtol in [WR_HUNTING_RTOL_MIN, WR_HUNTING_RTOL_MAX] (below the minimum the
 * relative error asked for is within the round-off of a step: the step
 * control cannot meet it); atol_pos [m or rad] > 0; atol_vel [m/s or rad/s] > 0. */
#define WR_HUNTING_RTOL_MIN 1e-12
#define WR_HUNTING_RTOL_MAX 0.1
wr_status wr_hunting_sim_set_tolerances(wr_hunting_sim *s, double rtol, double atol_pos,
                                        double atol_vel);
/* Initial step (adaptive steppers) or the step (WR_HUNTING_RK4_FIXED,
 * WR_HUNTING_SPLIT_FIXED) [s], > 0. */
wr_status wr_hunting_sim_set_step(wr_hunting_sim *s, double h);
/* A cancel request (e.g. a flag set by a SIGINT handler): asked before each
 * integration step; a non-zero return stops _advance, _run, _stream,
 * wr_hunting_logdec_at and wr_hunting_limit_cycle with WR_EINTR
 * ("interrupted at t = ..." in _last_error; _init to go on).  It must be
 * cheap and must not allocate.  fn NULL: none (the default).  Takes effect
 * at once.  WR_EINVAL for s NULL. */
typedef int (*wr_hunting_cancel_fn)(void *user_data);
wr_status wr_hunting_sim_set_cancel(wr_hunting_sim *s, wr_hunting_cancel_fn fn, void *user_data);
/* Capacity of the peak record (allocates; >= 2). */
wr_status wr_hunting_sim_set_max_peaks(wr_hunting_sim *s, size_t n);

/* Start at t = 0 with speed V [m/s] (> 0) and state x0 = (y, psi, yd, psid). */
wr_status wr_hunting_sim_init(wr_hunting_sim *s, double V, const double x0[4]);

/* Integrate to time tout (> current time); x (may be NULL) receives the state.
 * Records the maxima of y(t) on the way (see _peaks).  Returns WR_OK, the
 * provider's fatal code, WR_ENOCONV (step size underflow or too many retries;
 * see _last_error) or WR_EINVAL (not initialised).  Does not allocate. */
wr_status wr_hunting_sim_advance(wr_hunting_sim *s, double tout, double x[4]);

/* One time-series sample (output point). */
typedef struct wr_hunting_sample {
  double t;            /* [s] */
  double x[4];         /* y [m], psi [rad], yd [m/s], psid [rad/s] */
  wr_hunting_forces f; /* wheel-rail forces with per-wheel details */
} wr_hunting_sample;

/* Integrate from the current time to t_end, writing samples at the current time
 * and every dt_out (> 0) after it into out[0 .. cap-1] (caller-owned); *n is the
 * number written.  Stops early with WR_ERANGE when out is full.  Samples are
 * step ends (steps are clipped to them, no interpolation), so a dt_out below the
 * natural step (~5 ms here) costs extra steps. */
wr_status wr_hunting_sim_run(wr_hunting_sim *s, double t_end, double dt_out, wr_hunting_sample *out,
                             size_t cap, size_t *n);

/* The same, each sample handed to sink (with user_data) as it is made instead
 * of stored, so a run of any length needs no buffer (e.g. written to a file
 * row by row, wr_hunting_series_row); *n is the number handed over.  A sink
 * returning other than WR_OK stops the run with that status.  Same sample
 * times as _run; does not allocate. */
typedef wr_status (*wr_hunting_sample_fn)(const wr_hunting_sample *sample, void *user_data);
wr_status wr_hunting_sim_stream(wr_hunting_sim *s, double t_end, double dt_out,
                                wr_hunting_sample_fn sink, void *user_data, size_t *n);

/* Forces at an arbitrary state (calls the provider with detail = 1). */
wr_status wr_hunting_sim_forces(wr_hunting_sim *s, double t, const double x[4],
                                wr_hunting_forces *f);

/* The positive maxima of y(t) found since _init: times [s] and values [m], each
 * located by cubic Hermite interpolation within the step (y and yd are states).
 * The arrays belong to the solver and stay valid until the next _init. */
wr_status wr_hunting_sim_peaks(const wr_hunting_sim *s, const double **t, const double **y,
                               size_t *n);

typedef struct wr_hunting_stats {
  double t;        /* current time [s] */
  long nrhs;       /* right-hand-side (provider) evaluations, incl. Jacobians */
  long nsteps;     /* accepted steps */
  long nfailed;    /* rejected steps (error control or provider retries) */
  long nretries;   /* recoverable provider failures */
  size_t npeaks;   /* peaks recorded */
  int npeaks_lost; /* 1 if the peak record overflowed */
} wr_hunting_stats;
wr_status wr_hunting_sim_get_stats(const wr_hunting_sim *s, wr_hunting_stats *st);

/* Message of the last failure of _advance/_run (never NULL). */
const wr_error *wr_hunting_sim_last_error(const wr_hunting_sim *s);

/* ------------------------------------------------------------------------- */
/* Stability from the time domain                                             */

/* Logarithmic decrement per period of the peaks p[0..n-1] (positive maxima)
 * ignoring the first `skip`: minus the least-squares slope of ln p against the
 * peak index.  Needs n - skip >= 2 and all used p > 0; WR_EDOM otherwise.
 * delta > 0 decays; delta = 2 pi zeta / sqrt(1 - zeta^2) for a linear mode. */
wr_status wr_hunting_logdec(const double *p, size_t n, size_t skip, double *delta);

typedef struct wr_hunting_decay_opts {
  double y0;        /* initial lateral displacement [m] (other states 0) */
  double t_end;     /* simulated time per speed [s] */
  size_t skip;      /* leading peaks ignored (transient of the other modes) */
  size_t max_peaks; /* peaks used after skip (0: all) */
  double p_floor;   /* peaks below p_floor [m] are not used (integration noise) */
  double v_tol;     /* refinement of the zero crossing [m/s]; 0: linear interpolation only */
} wr_hunting_decay_opts;

/* Defaults: y0 = 1 mm, t_end = 6 s, skip = 2, max_peaks = 8, p_floor = 1e-6 m,
 * v_tol = 0.01 m/s. */
void wr_hunting_decay_opts_default(wr_hunting_decay_opts *o);

/* Logarithmic decrement at speed V [m/s] from a free response. */
wr_status wr_hunting_logdec_at(wr_hunting_sim *s, double V, const wr_hunting_decay_opts *o,
                               double *delta);

/* Critical speed from the decrement: delta at each speed V[0..n-1] (increasing)
 * into delta[] (caller-owned, may be NULL), first change of sign from decaying to
 * growing, linear interpolation, then regula falsi (Illinois) on further runs
 * until the bracket is below o->v_tol.  *vc [m/s]; WR_ERANGE with *vc = NaN
 * when there is no sign change in the sweep. */
wr_status wr_hunting_logdec_critical(wr_hunting_sim *s, const double *V, size_t n,
                                     const wr_hunting_decay_opts *o, double *delta, double *vc);

/* A limit cycle (or a decayed response) at one speed. */
typedef struct wr_hunting_cycle {
  double V;            /* speed [m/s] */
  double y_amp;        /* max |y| over the measuring window [m] */
  double psi_amp;      /* max |psi| [rad] */
  double freq;         /* frequency from the peak times [Hz] (NaN with < 2 peaks) */
  double fy_max;       /* max |fy_total| of either wheel [N] */
  double fyflange_max; /* max |fy_flange| of either wheel [N] */
  int flange;          /* 1 if the flange was in contact during the window */
  double x_end[4];     /* final state (start of the next speed in a continuation) */
} wr_hunting_cycle;

/* Run from x0 (NULL: y = 1 mm, rest 0) at speed V for t_settle [s] (>= 0), then
 * measure over t_measure [s] (> 0), checking the forces every dt_check [s] (> 0). */
wr_status wr_hunting_limit_cycle(wr_hunting_sim *s, double V, const double x0[4], double t_settle,
                                 double t_measure, double dt_check, wr_hunting_cycle *out);

/* ------------------------------------------------------------------------- */
/* Writers (atomic, through wheelrail/io.h)                                   */

/* Text fields (model and method names, the contact's name) are written as
 * RFC 4180 fields (wheelrail/csv.h: quoted when they hold a comma, a quote
 * or a line break); a name with another control byte is refused (WR_EINVAL,
 * nothing written). */

/* One row of critical.csv. */
typedef struct wr_hunting_critical_row {
  char model[WR_HUNTING_NAME_MAX]; /* model name */
  char method[32];                 /* "linear-eigenvalue", "logdec-nonlinear", ... */
  double vc;                       /* critical speed [m/s] (NaN: none in range) */
} wr_hunting_critical_row;

/* critical.csv: columns model,method,critical_speed_kmh (NaN written as "nan"). */
wr_status wr_hunting_critical_write(const char *path, const wr_hunting_critical_row *rows, size_t n,
                                    wr_error *err);

/* Damping table: model,speed_kmh,mode,re_1ps,im_radps,freq_Hz,zeta. */
wr_status wr_hunting_damping_write(const char *path, const char *model,
                                   const wr_hunting_modes *modes, size_t n, wr_error *err);

/* Decrement against speed (logdec.csv): model,contact,speed_kmh,logdec, the
 * speeds V[i] [m/s] with 6 significant digits, the decrements with 9
 * (NaN: "nan", no decrement at that speed). */
wr_status wr_hunting_logdec_write(const char *path, const char *model, const char *contact,
                                  const double *V, const double *delta, size_t n, wr_error *err);

/* Time series: t_s,y_mm,psi_mrad,yd_mps,psid_radps,fy_N,mz_Nm, then per wheel
 * (left, right) fy_total_N, fy_creep_N, fx_creep_N, fn_N, fy_flange_N, flange. */
wr_status wr_hunting_series_write(const char *path, const wr_hunting_sample *s, size_t n,
                                  wr_error *err);
/* The same table written as it is made (a run of any length through
 * wr_hunting_sim_stream into a wr_afile): its header line, then one line
 * per sample. */
void wr_hunting_series_header(FILE *fp);
void wr_hunting_series_row(FILE *fp, const wr_hunting_sample *s);

/* Limit cycles: model,speed_kmh,y_amp_mm,psi_amp_mrad,freq_Hz,fy_max_kN,fy_flange_max_kN,flange. */
wr_status wr_hunting_cycles_write(const char *path, const char *model, const wr_hunting_cycle *c,
                                  size_t n, wr_error *err);

#endif
