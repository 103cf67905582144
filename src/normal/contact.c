/* contact.c -- materials, normal-model names, the storage of strips and
 * patches (caller-provided arrays: init and deep copy) and the patch pressure
 * lookup shared by the contact models (wheelrail/contact.h). */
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

static const char *const normal_names[] = {"hertz", "multi-hertz", "semi-hertz", "kik-piotrowski",
                                           "exact"};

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

wr_status wr_strips_init(wr_strips *s, int cap, double *buf) {
  if (s == NULL || buf == NULL) {
    return WR_EINVAL;
  }
  memset(s, 0, sizeof *s);
  if (cap < 1) {
    return WR_EDOM;
  }
  const size_t c = (size_t)cap;
  s->cap = cap;
  s->u = buf;
  s->h = buf + c;
  s->ax = buf + 2 * c;
  s->xc = buf + 3 * c;
  s->r = buf + 4 * c;
  s->ang = buf + 5 * c;
  s->wslope = buf + 6 * c;
  return WR_OK;
}

wr_status wr_strips_copy(wr_strips *dst, const wr_strips *src) {
  if (dst == NULL || src == NULL) {
    return WR_EINVAL;
  }
  if (dst == src) {
    return WR_OK;
  }
  if (src->n > dst->cap) {
    return WR_ERANGE;
  }
  dst->n = src->n;
  dst->du = src->du;
  dst->iref = src->iref;
  const size_t nb = src->n > 0 ? (size_t)src->n * sizeof(double) : 0;
  if (nb > 0) {
    memcpy(dst->u, src->u, nb);
    memcpy(dst->h, src->h, nb);
    memcpy(dst->ax, src->ax, nb);
    memcpy(dst->xc, src->xc, nb);
    memcpy(dst->r, src->r, nb);
    memcpy(dst->ang, src->ang, nb);
    memcpy(dst->wslope, src->wslope, nb);
  }
  return WR_OK;
}

wr_status wr_patch_init(wr_patch *p, int cap, double *buf) {
  if (p == NULL || buf == NULL) {
    return WR_EINVAL;
  }
  memset(p, 0, sizeof *p);
  if (cap < 1) {
    return WR_EDOM;
  }
  const size_t c = (size_t)cap;
  p->cap = cap;
  p->u = buf;
  p->xl = buf + c;
  p->xr = buf + 2 * c;
  p->pm = buf + 3 * c;
  return WR_OK;
}

void wr_patch_clear(wr_patch *p) {
  const int cap = p->cap;
  double *u = p->u, *xl = p->xl, *xr = p->xr, *pm = p->pm;
  memset(p, 0, sizeof *p);
  p->cap = cap;
  p->u = u;
  p->xl = xl;
  p->xr = xr;
  p->pm = pm;
}

wr_status wr_patch_copy(wr_patch *dst, const wr_patch *src) {
  if (dst == NULL || src == NULL) {
    return WR_EINVAL;
  }
  if (dst == src) {
    return WR_OK;
  }
  if (src->nstrip > dst->cap) {
    return WR_ERANGE;
  }
  /* the scalars by assignment, then dst's own storage restored */
  const int cap = dst->cap;
  double *u = dst->u, *xl = dst->xl, *xr = dst->xr, *pm = dst->pm;
  *dst = *src;
  dst->cap = cap;
  dst->u = u;
  dst->xl = xl;
  dst->xr = xr;
  dst->pm = pm;
  const size_t nb = src->nstrip > 0 ? (size_t)src->nstrip * sizeof(double) : 0;
  if (nb > 0) {
    memcpy(dst->u, src->u, nb);
    memcpy(dst->xl, src->xl, nb);
    memcpy(dst->xr, src->xr, nb);
    memcpy(dst->pm, src->pm, nb);
  }
  return WR_OK;
}
