/* wheelrail/creep.h -- tangential contact: creepages, creep forces, Kalker's
 * linear theory, the heuristic saturation laws and the common model dispatch.
 *
 * Refs:
 *   [Kalker1990] Table E.3 and sec. 1.4 (linear theory), as embedded in
 *     [CONTACT] (routine linrol); asymptotic expressions of [Kalker1967].
 *   [VermeulenJohnson1964] (P.J. Vermeulen, K.L. Johnson).
 *   [Shen1983], as quoted in [Iwnicki2003] eqs (12)-(13).
 *   [Polach1999]; [Polach2005].
 * Theory, equations and sign conventions: docs/tangential.md.
 *
 * Conventions (all functions of the tangential layer):
 *  - Patch frame (x, u, n) right-handed: x in the rolling direction, u lateral
 *    in the tangent plane, n = x cross u the normal (wheelrail/contact.h).
 *  - Creepages: (velocity of the wheel material point - velocity of the rail
 *    material point) / V at the patch origin: xi along x, eta along u [-], and
 *    the spin phi = (omega_wheel - omega_rail) . n / V [1/m].  The rigid slip
 *    at (x, u) is then (xi - phi u, eta + phi x).
 *  - Forces fx, fy [N] and the spin moment mz [N m] (about n through the patch
 *    origin) act ON THE WHEEL.  Kalker's linear law with these signs:
 *        fx = -G a b C11 xi
 *        fy = -G a b C22 eta - G (ab)^1.5 C23 phi
 *        mz =  G (ab)^1.5 C23 eta - G (ab)^2 C33 phi
 *  - a is the semi-axis along x (rolling), b along u.  SI units.
 *
 * Every function here is reentrant, allocates nothing and returns a status:
 * WR_EINVAL for NULL pointers, WR_EDOM for non-finite or out-of-range
 * numbers, WR_ERANGE when nu is outside Kalker's table (0 <= nu <= 0.5).  On
 * error the outputs are NaN.
 *
 * Example:
 *   wr_material m; wr_material_init(&m, 2.1e11, 0.28);
 *   wr_creepage c = {.xi = 1e-3, .eta = 0.0, .phi = 0.0, .v = 2.0};
 *   wr_creep_force f;
 *   wr_creep_she(6e-3, 5e-3, 1e4, &m, 0.3, &c, &f);   // f.fx < 0
 */
#ifndef WHEELRAIL_CREEP_H
#define WHEELRAIL_CREEP_H

#include "wheelrail/contact.h"
#include "wheelrail/normal.h"
#include "wheelrail/status.h"

/* Creepages at the patch origin. */
typedef struct wr_creepage {
  double xi;  /* longitudinal creepage [-] */
  double eta; /* lateral creepage [-] */
  double phi; /* spin creepage [1/m] */
  double v;   /* rolling speed [m/s] (>= 0); only velocity-dependent friction
                 (Polach 2005 falling law) uses it, others ignore it */
} wr_creepage;

/* Creep forces on the wheel in the patch frame. */
typedef struct wr_creep_force {
  double fx; /* longitudinal force [N] */
  double fy; /* lateral force [N] */
  double mz; /* spin moment about n through the patch origin [N m] */
} wr_creep_force;

/* Kalker's creep coefficients [-] (Kalker 1990, Table E.3). */
typedef struct wr_kalker_coef {
  double c11, c22, c23, c33;
} wr_kalker_coef;

/* ---------------------------------------------------------------- linear -- */

/* Kalker's coefficients for semi-axes a (rolling), b (lateral) [m] and
 * Poisson's ratio nu.  Table E.3 is interpolated linearly in g (g = a/b for
 * a <= b, g = b/a for a > b) and, in nu, by the parabola through the three
 * values of 1/C at nu = 0, 0.25, 0.5 (as CONTACT's linrol does).  Below
 * g = 0.1 Kalker's asymptotic expressions are used with a bridge factor that
 * makes the coefficient continuous at g = 0.1 and tends to 1 as g -> 0
 * (C33 for a > b: linear extrapolation in g, see docs/tangential.md).
 * a, b > 0 finite (WR_EDOM); 0 <= nu <= 0.5 (WR_ERANGE). */
wr_status wr_kalker_coef_eval(double a, double b, double nu, wr_kalker_coef *out);

/* Kalker's linear law (equations above).  m: G > 0 and nu as for
 * wr_kalker_coef_eval.  Creepages finite. */
wr_status wr_creep_linear(double a, double b, const wr_material *m, const wr_creepage *c,
                          wr_creep_force *out);

/* ----------------------------------------------------- saturation laws -- */

/* Johnson & Vermeulen (1964), as commonly implemented: the cubic
 *     F/(mu N) = 1 - (1 - tau)^3  (tau < 1),  1 (tau >= 1),
 * on the combined normalised creepage tau = |(C11 xi, C22 eta)| G a b/(3 mu fn),
 * i.e. the cubic F' = F - F^2/(3 mu N) + F^3/(27 mu^2 N^2) of the linear force
 * F = |(fx, fy)| WITHOUT spin, the force along the linear force.  JV's theory
 * has no spin and no spin moment: phi is ignored, mz = 0.  The creep
 * coefficients are Kalker's (the 1964 paper derives its own from Johnson's
 * approximate theory; see docs/tangential.md).  fn >= 0 [N], mu >= 0. */
wr_status wr_creep_jv(double a, double b, double fn, const wr_material *m, double mu,
                      const wr_creepage *c, wr_creep_force *out);

/* Shen, Hedrick & Elkins (1983): Kalker's linear forces INCLUDING the spin
 * term of fy, F = |(fx, fy)|, F' = mu N [F/muN - (F/muN)^2/3 + (F/muN)^3/27]
 * for F <= 3 mu N, else mu N; fx, fy and mz scaled by F'/F ([Iwnicki2003] eq. (13);
 * scaling mz by the same factor is the usual practice, the paper states
 * only fx, fy). */
wr_status wr_creep_she(double a, double b, double fn, const wr_material *m, double mu,
                       const wr_creepage *c, wr_creep_force *out);

/* ------------------------------------------------------------- Polach -- */

/* Parameters of Polach's law.  Polach (1999) is kA = kS = 1, no falling
 * friction.  Polach (2005) reduces the initial slope with kA (adhesion area)
 * and kS (slip area), 0 < kS <= kA <= 1, and lets friction fall with the slip
 * velocity w = V |(xi, eta)|:  mu(w) = mu0 [(1 - A) exp(-B w) + A]. */
typedef struct wr_polach_params {
  double kA;   /* reduction factor in the area of adhesion, (0, 1] */
  double kS;   /* reduction factor in the area of slip, (0, kA] */
  int falling; /* 1: mu(w) = mu0 [(1 - A) e^{-B w} + A] with mu0 = the mu argument */
  double A;    /* ratio of limit friction at infinite slip velocity to mu0, [0, 1] */
  double B;    /* exponential friction decrease rate [s/m], >= 0 */
  double mu0;  /* suggested mu0 of a preset (informative; the mu argument is used) */
} wr_polach_params;

/* Presets: Polach 1999 (kA = kS = 1, constant friction), and the Polach 2005
 * dry / wet parameters as commonly quoted (not checked against [Polach2005]):
 * dry kA 1.00, kS 0.40, mu0 0.55, A 0.40, B 0.60 s/m; wet kA 0.30, kS 0.10,
 * mu0 0.30, A 0.40, B 0.20 s/m. */
wr_polach_params wr_polach_params_1999(void);
wr_polach_params wr_polach_params_2005_dry(void);
wr_polach_params wr_polach_params_2005_wet(void);

/* Polach's law (1999 eqs (4)-(12) with the spin extension; 2005 eqs (7)-(9)):
 *   F = (2 Q mu/pi) [kA e/(1 + (kA e)^2) + arctan(kS e)],
 *   e = (2/3) C pi a^2 b s/(Q mu),  C = (3 G/(8 a)) |(C11 sx, C22 sy)|/s,
 *   s = |(xi, eta)|, (fx, fy) = -F (xi, eta)/s, plus the spin term
 *   fyS = (9/16) a Q mu K_M [1 + 6.3 (1 - e^{-a/b})] phi/sC  (K_M <= 0),
 * with sC from eta + phi a when that exceeds |eta|.  mz: not part of Polach's
 * model; returned as Kalker's linear mz times |F_polach|/|F_linear| of the
 * resultant tangential force (1 when the linear resultant vanishes).  With
 * p->falling, c->v must be finite and >= 0. */
wr_status wr_creep_polach(double a, double b, double fn, const wr_material *m,
                          const wr_polach_params *p, double mu, const wr_creepage *c,
                          wr_creep_force *out);

/* ------------------------------------------------------------ dispatch -- */

/* The tangential models. */
typedef enum wr_creep_model {
  WR_CREEP_LINEAR = 0,          /* Kalker's linear theory */
  WR_CREEP_JOHNSON_VERMEULEN,   /* JV cubic, no spin */
  WR_CREEP_SHEN_HEDRICK_ELKINS, /* SHE cubic on Kalker's forces incl. spin */
  WR_CREEP_POLACH,              /* Polach 1999/2005 */
  WR_CREEP_FASTSIM,             /* Kalker's FASTSIM (strip-wise for non-elliptic patches) */
  WR_CREEP_TABLE,               /* precomputed table (wheelrail/creeptable.h) */
  WR_CREEP_EXACT                /* Kalker's exact theory (CONTACT, wheelrail/exact.h): needs
                                   a boundary-element workspace with the patch's pressure;
                                   wr_rolling_solve provides it per patch (wr_load_exact),
                                   wr_creep_forces returns WR_EUNSUP */
} wr_creep_model;

#define WR_CREEP_NMODELS 7

/* Name <-> model: "linear", "johnson-vermeulen", "shen-hedrick-elkins",
 * "polach", "fastsim", "table", "exact".  Unknown name: WR_EINVAL. */
const char *wr_creep_model_name(wr_creep_model m);
wr_status wr_creep_model_parse(const char *name, wr_creep_model *m);

struct wr_fastsim_opts;
struct wr_fastsim_map;
struct wr_creeptable;

/* Options of the dispatch.  Pointers may be NULL where unused (defaults). */
typedef struct wr_creep_opts {
  wr_creep_model model;
  wr_polach_params polach;               /* WR_CREEP_POLACH */
  const struct wr_fastsim_opts *fastsim; /* WR_CREEP_FASTSIM; NULL: defaults */
  struct wr_fastsim_map *map;            /* WR_CREEP_FASTSIM: traction map out, or NULL */
  const struct wr_creeptable *table;     /* WR_CREEP_TABLE: required */
} wr_creep_opts;

/* Defaults: the given model, Polach 1999, FASTSIM defaults, no map, no table. */
void wr_creep_opts_init(wr_creep_opts *o, wr_creep_model model);

/* Creep forces of a patch from a normal model (wheelrail/contact.h) for the
 * creepages c at the patch origin.  Elliptic patches (patch->elliptic) use
 * patch->a, patch->b; for non-elliptic ones the closed-form laws and the table
 * use the equivalent ellipse of wr_patch_equivalent_ellipse(), FASTSIM solves strip
 * by strip (wr_fastsim_strips).  The normal force is patch->fn.
 * Returns the model's status; WR_EUNSUP for WR_CREEP_EXACT; WR_EINVAL for an
 * unknown model, a table model without table, or NULL pointers. */
wr_status wr_creep_forces(const wr_creep_opts *o, const wr_patch *patch, const wr_material *m,
                          double mu, const wr_creepage *c, wr_creep_force *out);

/* The equivalent ellipse of a non-elliptic patch: wr_patch_equivalent_ellipse (wheelrail/normal.h).
 */

#endif
