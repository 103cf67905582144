/* gaps.h -- strip gaps for the normal-model tests (header-only helpers). */
#ifndef WR_TEST_GAPS_H
#define WR_TEST_GAPS_H

#include <math.h>

#include "wheelrail/contact.h"

/* n strips of width du centred at u = uoff + (j - (n-1)/2) du; gap
 * h = -delta + B u^2 (+ C4 u^4), ax = A, xc = 0; iref at the middle strip. */
static inline void gap_poly(wr_strips *s, int n, double du, double uoff, double delta, double A,
                            double B, double C4) {
  s->n = n;
  s->du = du;
  s->iref = n / 2;
  for (int j = 0; j < n; ++j) {
    double u = uoff + (j - 0.5 * (n - 1)) * du;
    s->u[j] = u;
    s->h[j] = -delta + B * u * u + C4 * u * u * u * u;
    s->ax[j] = A;
    s->xc[j] = 0.0;
    s->r[j] = 0.46;
    s->ang[j] = 0.0;
  }
}

/* Strip width so that n strips cover +-cover times the rigid overlap
 * half-width sqrt(delta/B) of a quadratic gap. */
static inline double gap_du(int n, double delta, double B, double cover) {
  return 2.0 * cover * sqrt(delta / B) / n;
}

#endif

#include <gsl/gsl_sf_ellint.h>

/* B that gives the Hertz ellipse ratio a/b = ab for curvature A (hertz.h:
 * B/A = R_D(0, 1, g^2) / R_D(0, g^2, 1), g = b/a). */
static inline double gap_B_for_ratio(double A, double ab) {
  double g = 1.0 / ab;
  return A * gsl_sf_ellint_RD(0.0, 1.0, g * g, GSL_PREC_DOUBLE) /
         gsl_sf_ellint_RD(0.0, g * g, 1.0, GSL_PREC_DOUBLE);
}

/* Mirror a gap u -> -u (strip order reversed, u negated, xc kept). */
static inline void gap_mirror(const wr_strips *s, wr_strips *m) {
  m->n = s->n; /* (m has storage of its own: not *m = *s, which would share s's) */
  m->du = s->du;
  for (int j = 0; j < s->n; ++j) {
    int k = s->n - 1 - j;
    m->u[j] = -s->u[k];
    m->h[j] = s->h[k];
    m->ax[j] = s->ax[k];
    m->xc[j] = s->xc[k];
    m->r[j] = s->r[k];
    m->ang[j] = -s->ang[k];
    m->wslope[j] = s->wslope[j];
  }
  m->iref = s->n - 1 - s->iref;
}
