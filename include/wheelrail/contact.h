/* wheelrail/contact.h -- types shared by the normal and tangential contact
 * models: materials, the undeformed gap around a contact point (strips), and
 * the contact patch that a normal model returns.
 *
 * The contact-patch frame (Manchester benchmark, seed 001 sec. 6.3): x along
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

#define WR_STRIPS_MAX 512

typedef struct wr_strips {
  int n;        /* number of strips, 1 .. WR_STRIPS_MAX */
  double du;    /* strip width (uniform spacing of u) [m] */
  int iref;     /* index of the reference strip (initial contact point) */
  double u[WR_STRIPS_MAX];  /* lateral coordinate, increasing [m] */
  double h[WR_STRIPS_MAX];  /* normal gap at x = xc [m]; < 0 is interpenetration */
  double ax[WR_STRIPS_MAX]; /* longitudinal gap coefficient (half the relative curvature) [1/m] */
  double xc[WR_STRIPS_MAX]; /* longitudinal position of the strip's minimum gap [m] */
  double r[WR_STRIPS_MAX];  /* wheel rolling radius at the strip [m] */
  double ang[WR_STRIPS_MAX]; /* contact angle of the strip's surface [rad] (for resolving forces) */
  double wslope[WR_STRIPS_MAX]; /* slope d zeta / du of the wheel surface against the patch plane
                                   (a rigid shift of the wheel by d_u along u changes h by
                                   -wslope d_u) [-]; 0 where unknown */
} wr_strips;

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
  double fn;      /* normal force [N] */
  double area;    /* contact area [m^2] */
  double p0;      /* maximum pressure [Pa] */
  double a, b;    /* semi-axes along x and u [m]; for non-elliptic patches the
                     half length and half width of the area's bounding box */
  int elliptic;   /* 1: Hertzian ellipsoidal pressure; 0: not elliptic */
  double delta;   /* approach (maximum interpenetration of the undeformed surfaces) [m] */
  double stiffness; /* d fn / d delta at this state [N/m] (for load-sharing Newton iterations) */
  double u_p0, x_p0; /* position of the maximum pressure [m] */
  double u_c, x_c;   /* centroid of the pressure [m] */
  int nstrip;
  double du;
  double u[WR_STRIPS_MAX];
  double xl[WR_STRIPS_MAX], xr[WR_STRIPS_MAX];
  double pm[WR_STRIPS_MAX];
} wr_patch;

/* Pressure of a patch at (x, u) from its strip description [Pa]. */
double wr_patch_pressure(const wr_patch *p, double x, double u);

#endif
