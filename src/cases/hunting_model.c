/* hunting_model.c -- parameters of the suspended-wheelset hunting model: the
 * built-in models A, B, C of [MontenegroCalcada2023] sec. 4.3, validation, and the
 * coefficients of [Iwnicki2003] eq. (16).
 *
 * Derived coefficients ([Iwnicki2003] eqs (12), (14), with G in place of E as in
 * Kalker's linear theory, [Kalker1990] Table E.3):
 *   f11 = G a b c11, f22 = G a b c22, f23 = G (ab)^1.5 c23, f33 = G (ab)^2 c33,
 *   kg = W lambda / l0 ([Iwnicki2003] eq. (8)),
 *   ky = 2 k1y, kpsi = 2 k1x (l/2)^2 (two axleboxes at lateral semi-spacing l/2).
 *
 * Built-in values not in the table of [MontenegroCalcada2023] sec. 4.3.2
 * (docs/hunting.md explains each):
 *   W = 98.92 kN: the Hertz load that gives the table's ellipse (a = 5.667 mm,
 *     b = 4.284 mm) between a wheel of radius r0 and a rail crown of 300 mm
 *     (49.46 kN per wheel; the back-calculation gives R_rail = 300.0 mm exactly);
 *   c23 = 1.861, c33 = 0.996: Kalker's table at b/a = 0.756, nu = 0.28,
 *     interpolated as CONTACT does (the same scheme gives c11 = 4.544,
 *     c22 = 4.134 against the table's 4.523, 4.121);
 *   mu = 0.3; flange play 7 mm, flange stiffness 14.6 MN/m (model C only). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cases/hunting_internal.h"
#include "core/internal.h"
#include "wheelrail/hunting.h"

static void model_base(wr_hunting_model *m) {
  memset(m, 0, sizeof *m);
  m->m = 1568.0;
  m->iz = 656.0;
  m->r0 = 0.4566;
  m->l0 = 0.5 * 1.435;
  m->W = 98915.0;
  m->lambda = 0.025;
  m->a = 5.667e-3;
  m->b = 4.284e-3;
  m->c11 = 4.523;
  m->c22 = 4.121;
  m->c23 = 1.861;
  m->c33 = 0.996;
  m->E = 2.1e11;
  m->nu = 0.28;
  m->mu = 0.3;
  m->l = 1.8;
  m->flange = 0;
  m->flange_gap = 7.0e-3;
  m->flange_k = 14.6e6;
  m->gravity = 0;
  m->spin = 0;
}

wr_status wr_hunting_model_builtin(const char *name, wr_hunting_model *m) {
  if (name == NULL || m == NULL) {
    return WR_EINVAL;
  }
  if (strcmp(name, "A") != 0 && strcmp(name, "B") != 0 && strcmp(name, "C") != 0) {
    return WR_EINVAL;
  }
  model_base(m);
  snprintf(m->name, sizeof m->name, "%s", name);
  if (name[0] != 'A') {
    m->k1x = 135e3;
    m->k1y = 250e3;
  }
  if (name[0] == 'C') {
    m->flange = 1;
  }
  return WR_OK;
}

/* One range rule: the value must be finite and satisfy lo < v (or lo <= v when
 * closed) and v < hi. */
static int bad(double v, double lo, int closed, double hi) {
  if (!isfinite(v)) {
    return 1;
  }
  if (closed ? !(v >= lo) : !(v > lo)) {
    return 1;
  }
  return !(v < hi);
}

wr_status wr_hunting_model_check(const wr_hunting_model *m, wr_error *err) {
  if (m == NULL) {
    return wr_error_set(err, WR_EINVAL, NULL, 0, "no model");
  }
  /* Physically meaningful ranges, wide enough for any railway wheelset from a
   * scale model on a roller rig to a heavy-haul axle, narrow enough that the
   * eigenvalues and the integration stay within double precision (a mass of
   * 1e-300 kg gave no damping table at all; docs/hunting.md sec. 4). */
  const struct {
    const char *name, *unit;
    double v, lo;
    int closed;
    double hi;
  } r[] = {
      {"mass", "kg", m->m, 1.0, 1, 1e5},
      {"yaw_inertia", "kg m^2", m->iz, 1e-3, 1, 1e5},
      {"r0", "m", m->r0, 0.01, 1, 2.0},
      {"l0", "m", m->l0, 0.01, 1, 2.0},
      {"axle_load", "N", m->W, 0.0, 1, 1e7},
      {"conicity", "", m->lambda, 0.0, 1, 1.0},
      {"a", "m", m->a, 1e-5, 1, 0.1},
      {"b", "m", m->b, 1e-5, 1, 0.1},
      {"c11", "", m->c11, 1e-3, 1, 1e3},
      {"c22", "", m->c22, 1e-3, 1, 1e3},
      {"c23", "", m->c23, 0.0, 1, 1e3},
      {"c33", "", m->c33, 0.0, 1, 1e3},
      {"E", "Pa", m->E, 1e6, 1, 1e13},
      {"nu", "", m->nu, -1.0, 0, 0.5},
      {"mu", "", m->mu, 1e-6, 1, 10.0},
      {"spacing", "m", m->l, 0.0, 1, 10.0},
      {"k1x", "N/m", m->k1x, 0.0, 1, 1e12},
      {"c1x", "N s/m", m->c1x, 0.0, 1, 1e10},
      {"k1y", "N/m", m->k1y, 0.0, 1, 1e12},
      {"c1y", "N s/m", m->c1y, 0.0, 1, 1e10},
      {"gap", "m", m->flange_gap, 1e-6, 1, 0.1},
      {"stiffness", "N/m", m->flange_k, 1.0, 1, 1e12},
  };
  for (size_t i = 0; i < sizeof r / sizeof r[0]; ++i) {
    if (bad(r[i].v, r[i].lo, r[i].closed, r[i].hi)) {
      return wr_error_set(err, WR_EDOM, NULL, 0, "%s = %g out of range (must be in %s%g, %g)%s%s)",
                          r[i].name, r[i].v, r[i].closed ? "[" : "(", r[i].lo, r[i].hi,
                          r[i].unit[0] ? " " : "", r[i].unit);
    }
  }
  if ((m->flange != 0 && m->flange != 1) || (m->gravity != 0 && m->gravity != 1) ||
      (m->spin != 0 && m->spin != 1)) {
    return wr_error_set(err, WR_EDOM, NULL, 0, "flange, gravity and spin flags must be 0 or 1");
  }
  return WR_OK;
}

void wr_hunting_coef_fast(const wr_hunting_model *m, wr_hunting_coef *c) {
  double ab = m->a * m->b;
  c->G = m->E / (2.0 * (1.0 + m->nu));
  c->f11 = c->G * ab * m->c11;
  c->f22 = c->G * ab * m->c22;
  c->f23 = m->spin ? c->G * ab * sqrt(ab) * m->c23 : 0.0;
  c->f33 = m->spin ? c->G * ab * ab * m->c33 : 0.0;
  double hl = 0.5 * m->l;
  c->ky = 2.0 * m->k1y;
  c->cy = 2.0 * m->c1y;
  c->kpsi = 2.0 * m->k1x * hl * hl;
  c->cpsi = 2.0 * m->c1x * hl * hl;
  c->kg = m->gravity ? m->W * m->lambda / m->l0 : 0.0;
}

wr_status wr_hunting_model_coef(const wr_hunting_model *m, wr_hunting_coef *c) {
  if (c == NULL) {
    return WR_EINVAL;
  }
  wr_status st = wr_hunting_model_check(m, NULL);
  if (st != WR_OK) {
    c->G = c->f11 = c->f22 = c->f23 = c->f33 = NAN;
    c->ky = c->cy = c->kpsi = c->cpsi = c->kg = NAN;
    return st;
  }
  wr_hunting_coef_fast(m, c);
  return WR_OK;
}
