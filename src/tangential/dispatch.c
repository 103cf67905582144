/* dispatch.c -- the common entry to the tangential models (wheelrail/creep.h):
 * model names and wr_creep_forces(), which takes a patch from any normal model
 * and hands it to the chosen law, FASTSIM (elliptic or strip-wise) or a table.
 * Non-elliptic patches go to the closed-form laws and tables through their
 * equivalent ellipse (same area, bounding-box ratio; [Piotrowski2008]). */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "core/internal.h"
#include "tangential/tangential_internal.h"
#include "wheelrail/creeptable.h"
#include "wheelrail/fastsim.h"
#include "wheelrail/normal.h"

static const char *const model_names[WR_CREEP_NMODELS] = {
    "linear", "johnson-vermeulen", "shen-hedrick-elkins", "polach", "fastsim", "table", "exact"};

const char *wr_creep_model_name(wr_creep_model m) {
  if ((int)m < 0 || (int)m >= WR_CREEP_NMODELS) {
    return "unknown";
  }
  return model_names[m];
}

wr_status wr_creep_model_parse(const char *name, wr_creep_model *m) {
  if (name == NULL || m == NULL) {
    return WR_EINVAL;
  }
  for (int i = 0; i < WR_CREEP_NMODELS; ++i) {
    if (strcmp(name, model_names[i]) == 0) {
      *m = (wr_creep_model)i;
      return WR_OK;
    }
  }
  return WR_EINVAL;
}

void wr_creep_opts_init(wr_creep_opts *o, wr_creep_model model) {
  o->model = model;
  o->polach = wr_polach_params_1999();
  o->fastsim = NULL;
  o->map = NULL;
  o->table = NULL;
}

wr_status wr_creep_forces(const wr_creep_opts *o, const wr_patch *patch, const wr_material *m,
                          double mu, const wr_creepage *c, wr_creep_force *out) {
  if (out == NULL) {
    return WR_EINVAL;
  }
  wr_tang_force_nan(out);
  if (o == NULL || patch == NULL || m == NULL || c == NULL) {
    return WR_EINVAL;
  }
  if ((int)o->model < 0 || (int)o->model >= WR_CREEP_NMODELS) {
    return WR_EINVAL;
  }
  if (o->model == WR_CREEP_EXACT) {
    return WR_EUNSUP;
  }
  if (o->model == WR_CREEP_TABLE && o->table == NULL) {
    return WR_EINVAL;
  }
  if (o->model == WR_CREEP_FASTSIM && !patch->elliptic) {
    return wr_fastsim_strips(o->fastsim, patch, m, mu, c, o->map, out);
  }
  double a = patch->a, b = patch->b, fn = patch->fn;
  if (!patch->elliptic) {
    wr_status st = wr_patch_equivalent_ellipse(patch, &a, &b);
    if (st != WR_OK) {
      return st;
    }
  }
  switch (o->model) {
    case WR_CREEP_LINEAR:
      return wr_creep_linear(a, b, m, c, out);
    case WR_CREEP_JOHNSON_VERMEULEN:
      return wr_creep_jv(a, b, fn, m, mu, c, out);
    case WR_CREEP_SHEN_HEDRICK_ELKINS:
      return wr_creep_she(a, b, fn, m, mu, c, out);
    case WR_CREEP_POLACH:
      return wr_creep_polach(a, b, fn, m, &o->polach, mu, c, out);
    case WR_CREEP_FASTSIM:
      return wr_fastsim_solve(o->fastsim, a, b, fn, m, mu, c, o->map, out);
    case WR_CREEP_TABLE:
      return wr_creeptable_eval(o->table, a, b, fn, m, mu, c, out);
    default:
      return WR_EINVAL;
  }
}
