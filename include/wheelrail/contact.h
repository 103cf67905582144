/* wheelrail/contact.h -- types shared by the normal and tangential contact
 * models: materials, the undeformed gap around a contact point (strips), and
 * the contact patch that a normal model returns.
 *
 * The contact-patch frame (Manchester benchmark, [MCB-Spec] sec. 6.3): x along
 * the rail in the direction of rolling, u (the patch y axis) in the tangent
 * plane across the rail, pointing to the field side in the side's local
 * (mirrored for the left) frame, n the normal.  Origin at the reference point
 * (the initial contact point of the rigid search).
 *
 * A gap description is sampled in strips across the patch: strip j at lateral
 * position u[j] has the undeformed normal gap
 *     gap(x, u[j]) = h[j] + ax[j] * (x - xc[j])^2
 * (profiles in the lateral direction, a parabola of the wheel's rolling-direction
 * curvature longitudinally; xc is the strip's lead/lag under yaw).  h < 0 is
 * interpenetration of the undeformed surfaces: the rigid approach is already
 * included in h.  This is what the semi-Hertzian, Kik-Piotrowski and exact
 * models take; Hertz uses only the curvatures at the reference point. */
#ifndef WHEELRAIL_CONTACT_H
#define WHEELRAIL_CONTACT_H

#include "wheelrail/status.h"

/* Elastic constants of wheel and rail (equal materials: quasi-identity). */
typedef struct wr_material {
  double E;     /* Young's modulus [Pa] */
  double nu;    /* Poisson's ratio [-] */
  double G;     /* shear modulus E / (2 (1 + nu)) [Pa] */
  double estar; /* contact modulus E* with 1/E* = 2 (1 - nu^2) / E [Pa] */
} wr_material;

/* E > 0, -1 < nu < 0.5; WR_EDOM otherwise (fields NaN). */
wr_status wr_material_init(wr_material *m, double E, double nu);

/* Storage.  A wr_strips or wr_patch holds pointers to arrays of `cap` doubles
 * in storage that the caller provides and owns: one buffer of
 * WR_STRIPS_BUFLEN(cap) (WR_PATCH_BUFLEN(cap)) doubles, handed to
 * wr_strips_init (wr_patch_init), which must outlive the struct and is never
 * freed by the library.  A producer writing more strips than the capacity
 * returns WR_ERANGE.  Copying the struct (assignment, memcpy, return by value)
 * gives a second view of the SAME arrays: use wr_strips_copy / wr_patch_copy
 * for an independent copy.  Example (a stack buffer for 64 strips, or one
 * malloc of WR_STRIPS_BUFLEN(cap) * sizeof(double) for large ones):
 *
 *   double sbuf[WR_STRIPS_BUFLEN(64)], pbuf[WR_PATCH_BUFLEN(64)];
 *   wr_strips s;  wr_patch p;
 *   wr_strips_init(&s, 64, sbuf);  wr_patch_init(&p, 64, pbuf);
 *
 * WR_STRIPS_MAX is the capacity of the strips and patches the library owns
 * itself (a loaded wheelset's contacts, wheelrail/load.h); caller-provided
 * storage may have any capacity >= 1. */
#define WR_STRIPS_MAX 512
#define WR_STRIPS_NARRAYS 7                                     /* u, h, ax, xc, r, ang, wslope */
#define WR_PATCH_NARRAYS 4                                      /* u, xl, xr, pm */
#define WR_STRIPS_BUFLEN(cap) ((size_t)(cap)*WR_STRIPS_NARRAYS) /* doubles */
#define WR_PATCH_BUFLEN(cap) ((size_t)(cap)*WR_PATCH_NARRAYS)   /* doubles */

typedef struct wr_strips {
  int cap;        /* capacity of the arrays (wr_strips_init) */
  int n;          /* number of strips, 1 .. cap */
  double du;      /* strip width (uniform spacing of u) [m] */
  int iref;       /* index of the reference strip (initial contact point) */
  double *u;      /* lateral coordinate, increasing [m] */
  double *h;      /* normal gap at x = xc [m]; < 0 is interpenetration */
  double *ax;     /* longitudinal gap coefficient (half the relative curvature) [1/m] */
  double *xc;     /* longitudinal position of the strip's minimum gap [m] */
  double *r;      /* wheel rolling radius at the strip [m] */
  double *ang;    /* contact angle of the strip's surface [rad] (for resolving forces) */
  double *wslope; /* slope d zeta / du of the wheel surface against the patch plane
                     (a rigid shift of the wheel by d_u along u changes h by
                     -wslope d_u) [-]; 0 where unknown */
} wr_strips;

/* Point s's arrays into buf (WR_STRIPS_BUFLEN(cap) doubles, caller-owned) and
 * set n = 0, du = 0, iref = 0.  WR_EINVAL for NULL s or buf, WR_EDOM for
 * cap < 1 (s then has cap 0 and NULL arrays). */
wr_status wr_strips_init(wr_strips *s, int cap, double *buf);

/* Deep copy: dst's scalars and the first src->n entries of each array from
 * src, into dst's own storage.  WR_ERANGE (dst unchanged) when src->n >
 * dst->cap, WR_EINVAL for NULL.  dst == src is a no-op. */
wr_status wr_strips_copy(wr_strips *dst, const wr_strips *src);

/* The normal-contact models (src/normal/). */
typedef enum wr_normal_model {
  WR_NORMAL_HERTZ = 0,      /* one Hertz ellipse per contact point */
  WR_NORMAL_MULTI_HERTZ,    /* Hertz per contact point with elastic load sharing */
  WR_NORMAL_SEMI_HERTZ,     /* Ayasse & Chollet (2005) STRIPES semi-Hertzian */
  WR_NORMAL_KIK_PIOTROWSKI, /* Kik & Piotrowski (1996, 2008) virtual penetration */
  WR_NORMAL_EXACT           /* Kalker's half-space boundary elements (NORM) */
} wr_normal_model;

/* Name <-> model ("hertz", "multi-hertz", "semi-hertz", "kik-piotrowski", "exact"). */
const char *wr_normal_model_name(wr_normal_model m);
wr_status wr_normal_model_parse(const char *name, wr_normal_model *m);

/* A contact patch as a normal model returns it.  Every model also describes its
 * patch strip by strip (the same strips as its input, or for Hertz strips of its
 * own across the ellipse): strip j covers u in [u[j] - du/2, u[j] + du/2] and
 * x in [xl[j], xr[j]], with the pressure p(x) = pm[j] sqrt(1 - ((x - xm)/l)^2),
 * xm = (xl + xr)/2, l = (xr - xl)/2 -- semi-elliptic along x, as in the
 * Hertzian, semi-Hertzian and Kik-Piotrowski solutions.  Strips outside the
 * patch have xl = xr and pm = 0.  The exact model fills a grid instead
 * (wheelrail/exact.h) and its strips summarise that grid. */
typedef struct wr_patch {
  double fn;         /* normal force [N] */
  double area;       /* contact area [m^2] */
  double p0;         /* maximum pressure [Pa] */
  double a, b;       /* semi-axes along x and u [m]; for non-elliptic patches the
                        half length and half width of the area's bounding box */
  int elliptic;      /* 1: Hertzian ellipsoidal pressure; 0: not elliptic */
  double delta;      /* approach (maximum interpenetration of the undeformed surfaces) [m] */
  double stiffness;  /* d fn / d delta at this state [N/m] (for load-sharing Newton iterations) */
  double u_p0, x_p0; /* position of the maximum pressure [m] */
  double u_c, x_c;   /* centroid of the pressure [m] */
  int cap;           /* capacity of the strip arrays (wr_patch_init) */
  int nstrip;        /* strips described, 0 .. cap */
  double du;         /* strip width [m] */
  double *u;         /* strip centres [m] */
  double *xl, *xr;   /* strip extent along x [m] */
  double *pm;        /* strip's pressure maximum [Pa] */
} wr_patch;

/* Point p's strip arrays into buf (WR_PATCH_BUFLEN(cap) doubles,
 * caller-owned) and zero every scalar (an empty patch, nstrip = 0).
 * WR_EINVAL for NULL p or buf, WR_EDOM for cap < 1 (p then has cap 0 and
 * NULL arrays).  Storage and copies: as for wr_strips above. */
wr_status wr_patch_init(wr_patch *p, int cap, double *buf);

/* Empty p (every scalar 0, nstrip = 0), keeping its storage.  p not NULL. */
void wr_patch_clear(wr_patch *p);

/* Deep copy: every scalar and the first src->nstrip strips, into dst's own
 * storage.  WR_ERANGE (dst unchanged) when src->nstrip > dst->cap,
 * WR_EINVAL for NULL.  dst == src is a no-op. */
wr_status wr_patch_copy(wr_patch *dst, const wr_patch *src);

/* Pressure of a patch at (x, u) from its strip description [Pa]. */
double wr_patch_pressure(const wr_patch *p, double x, double u);

#endif
