/* mbs/mbs_internal.h -- the model's data, shared by the mbs sources (not public). */
#ifndef WR_MBS_INTERNAL_H
#define WR_MBS_INTERNAL_H

#include "wheelrail/mbs.h"

/* Largest number of rotations whose reduced inertia may be coupled. */
#define MBS_NROT 3

typedef struct mbs_body {
  wr_mbs_body p;
  double spin;           /* nominal spin about y [rad/s] (wr_mbs_set_spin) */
  long q[WR_MBS_NCOORD]; /* index of each coordinate in q, -1: not selected */
  /* selected rotations whose inertia block has off-diagonal terms: their
   * coordinates (3 .. 5) and the inverse of that block (row-major) */
  int nrc;
  int rc[MBS_NROT];
  double rinv[MBS_NROT * MBS_NROT];
} mbs_body;

typedef enum mbs_kind { MBS_BUSHING, MBS_SERIES, MBS_PWL } mbs_kind;

typedef struct mbs_elem {
  mbs_kind kind;
  int a, b;            /* bodies (WR_MBS_GROUND allowed) */
  double ra[3], rb[3]; /* the point's offset from a's and b's centre of mass [m] */
  double k[6], c[6];   /* bushing */
  double f0[6];        /* bushing preload (wr_mbs_set_preload) */
  int preload;         /* 1 when f0 is set */
  double n[3];         /* unit direction (series damper, pwl spring) */
  double ks, cd;       /* series damper */
  long z;              /* internal state index in x, -1: none */
  long qa[6], qb[6];   /* the bodies' coordinate indices in q (-1: none), at _finalize */
  int centred;         /* both points at the centres of mass (no moment arms) */
  double *d, *g;       /* pwl breakpoints (owned) */
  size_t np;
} mbs_elem;

struct wr_mbs {
  mbs_body *body;
  size_t nb, capb;
  mbs_elem *el;
  size_t ne, cape;
  int final;
  size_t nq, nz;
  /* at _finalize: for each position index, its entry in the external
   * forces (body * 6 + coordinate) and the divisor of its acceleration (the
   * mass or principal inertia; 0 for a coupled rotation) */
  size_t *qext;
  double *qdiv;
};

/* First capacity of the body and element arrays (doubled when full). */
#define MBS_CAP0 8

/* The array arr of *cap entries of size bytes with room for entry n (realloc,
 * doubling; *cap updated); NULL when out of memory (arr still valid). */
void *wr_mbs_grow(void *arr, size_t *cap, size_t n, size_t size);

/* All six coordinates u and rates v of body b in the state x (the
 * unselected ones, and all of the ground's, zero). */
void wr_mbs_body_uv(const wr_mbs *m, int b, const double *x, double u[6], double v[6]);

/* Displacement u_p[3] and velocity v_p[3] of the point at offset r of a body
 * with coordinates u, rates v (linear kinematics). */
void wr_mbs_point(const double u[6], const double v[6], const double r[3], double u_p[3],
                  double v_p[3]);

/* Add the force f[3] (and moment mom[3], may be NULL) at offset r of body b
 * to the generalised forces Q (indexed like the velocities, nq entries);
 * nothing for the ground or unselected DOFs.  sign: +1 or -1 (reaction). */
void wr_mbs_apply(const wr_mbs *m, int b, const double r[3], const double f[3], const double mom[3],
                  double sign, double *Q);

/* The element's contribution to Q and to the internal states' rates zdot
 * (indexed as x); its potential energy into *pot when pot != NULL. */
void wr_mbs_elem_eval(const wr_mbs *m, const mbs_elem *e, const double *x, double *Q, double *zdot,
                      double *pot);

#endif
