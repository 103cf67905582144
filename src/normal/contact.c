/* contact.c -- materials, normal-model names and the patch pressure lookup
 * shared by the contact models (wheelrail/contact.h). */
#include "wheelrail/contact.h"

#include <math.h>
#include <string.h>

wr_status wr_material_init(wr_material *m, double E, double nu) {
  if (!(E > 0.0) || !isfinite(E) || !(nu > -1.0 && nu < 0.5)) {
    m->E = m->nu = m->G = m->estar = NAN;
    return WR_EDOM;
  }
  m->E = E;
  m->nu = nu;
  m->G = E / (2.0 * (1.0 + nu));
  m->estar = E / (2.0 * (1.0 - nu * nu));
  return WR_OK;
}

static const char *const normal_names[] = {"hertz", "multi-hertz", "semi-hertz",
                                           "kik-piotrowski", "exact"};

const char *wr_normal_model_name(wr_normal_model m) {
  if ((int)m < 0 || (size_t)m >= sizeof normal_names / sizeof normal_names[0]) {
    return "unknown";
  }
  return normal_names[m];
}

wr_status wr_normal_model_parse(const char *name, wr_normal_model *m) {
  for (size_t i = 0; i < sizeof normal_names / sizeof normal_names[0]; ++i) {
    if (strcmp(name, normal_names[i]) == 0) {
      *m = (wr_normal_model)i;
      return WR_OK;
    }
  }
  return WR_EINVAL;
}

double wr_patch_pressure(const wr_patch *p, double x, double u) {
  if (p->nstrip <= 0) {
    return 0.0;
  }
  double j = (u - p->u[0]) / p->du;
  long k = lround(j);
  if (k < 0 || k >= p->nstrip) {
    return 0.0;
  }
  double l = 0.5 * (p->xr[k] - p->xl[k]);
  if (!(l > 0.0)) {
    return 0.0;
  }
  double t = (x - 0.5 * (p->xl[k] + p->xr[k])) / l;
  return fabs(t) < 1.0 ? p->pm[k] * sqrt(1.0 - t * t) : 0.0;
}
