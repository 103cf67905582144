/* load.c -- the loaded wheelset: normal contact with load sharing between the
 * wheels and between the contact points of each wheel (wheelrail/load.h).
 * This file: the handle, its options and the dispatch of a solve by model;
 * the algorithm is split by concern (wheelset/load_internal.h lists the
 * files).
 *
 * Hertz (rigid points, load_statics.c): one contact per wheel, the rigid
 * contact; the normal forces N_L, N_R from the statics of the rigid wheelset,
 *     N_L n_zL + N_R n_zR = -W,   N_L m_L + N_R m_R = 0,
 * with n the unit normal from rail into wheel (z down) and m the roll-moment
 * arm (Y - y) n_z - (Z - zc) n_y about the axle centre; then Hertz's ellipse
 * at each ([Johnson1985] sec. 4.2).
 *
 * Elastic load sharing (multi-Hertz: [PascalSauvage1993];
 * [PiotrowskiChollet2005]; semi-Hertzian and
 * Kik-Piotrowski the same with their patches): the wheelset is lowered and
 * rolled, (zc, roll), beyond its rigid contact; every contact point of the
 * rigid search is followed to that pose (wr_geom_follow) and its
 * interpenetration gives a force (load_contacts.c) -- Hertz: approach =
 * -gap cos(angle) (the normal overlap at the deepest point), N = k(A, B)
 * approach^1.5 with A = k_wheel_roll / 2, B = (k_wheel_lat + k_rail_lat) / 2;
 * strip models: the undeformed gap in the patch frame (wr_geom_strips) solved
 * by the model.  A strip patch that reaches another contact point's position
 * takes that point in (one patch, not two).  The force acts along the contact
 * normal at the patch's pressure centroid.  Newton's method on (zc, roll)
 * (load_newton.c) with the Jacobian from the patch stiffnesses dN/d(approach)
 * and the approach rates d approach / d zc = -n_z, d approach / d roll =
 * -(n_y dY/droll + n_z dZ/droll), dY/droll = -(Z - zc), dZ/droll = Y - y,
 * halving the step while the residual does not decrease.  Converged when
 * |W + sum N n_z| <= tol W and the roll moment <= tol W x 1 m.  The linear
 * model is re-made at the result (an exact reference: the contacts followed
 * to that pose) until the reference itself is in equilibrium; Broyden's ([Broyden1965])
 * rank-one corrections of the model from the references' residuals make
 * those outer iterations superlinear (wr_load_newton).
 *
 * Equal wheel loads (option equal_wheel_loads, the wheelset of a vehicle
 * model whose suspension takes the roll moment, e.g. the 2-DOF dynamics
 * wheelset, [Iwnicki2003] eq. (16) with N = W/2 per wheel): the second equation is
 * sum_left N n_z - sum_right N n_z = 0 instead of the roll moment -- each
 * wheel carries W/2 vertically, the split between its tread and flange by
 * elasticity; the same Newton iterations on (zc, roll), and where they fail
 * a wheel-by-wheel search that blends the two sides of a contact jump
 * (load_wheels.c).
 *
 * Exact (load_exact.c): the semi-Hertzian solution first, then the same
 * iterations with Kalker's exact patches, one boundary-element workspace per
 * contact. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "wheelset/load_internal.h"

int wr_load_strips_model(wr_normal_model m) {
  return m == WR_NORMAL_SEMI_HERTZ || m == WR_NORMAL_KIK_PIOTROWSKI || m == WR_NORMAL_EXACT;
}

void wr_load_options_default(wr_load_options *o) {
  o->model = WR_NORMAL_MULTI_HERTZ;
  o->load = 20e3;
  o->tol = 1e-9;
  o->max_iter = 40;
  o->strip_width = 0.1e-3;
  o->strip_stop = 0.5e-3;
  o->strip_half_width = 25e-3;
  o->hertz_nstrip = 48;
  o->kp_epsilon = 0.55;
  o->exact_element = 0.2e-3;
  o->exact_rolling_step = 0.0;
  o->vertical_only = 0;
  o->equal_wheel_loads = 0;
}

/* The slots' patches and strips, and the blend patches, over one zeroed
 * buffer of WR_STRIPS_MAX strips each (set up once: solves do not allocate). */
static wr_status slots_storage(wr_load *L) {
  const size_t np = WR_PATCH_BUFLEN(WR_STRIPS_MAX), ns = WR_STRIPS_BUFLEN(WR_STRIPS_MAX);
  const size_t nslot = 2 * WR_GEOM_MAX_CONTACTS;
  L->store = calloc(nslot * (np + 2 * ns) + WR_GEOM_MAX_CONTACTS * np, sizeof *L->store);
  if (L->store == NULL) {
    return WR_ENOMEM;
  }
  double *b = L->store;
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < WR_GEOM_MAX_CONTACTS; ++j, b += np + 2 * ns) {
      wr_load_slot *sl = &L->slot[k][j];
      wr_patch_init(&sl->patch, WR_STRIPS_MAX, b);
      wr_strips_init(&sl->strips, WR_STRIPS_MAX, b + np);
      wr_strips_init(&sl->strips0, WR_STRIPS_MAX, b + np + ns);
    }
  }
  for (int j = 0; j < WR_GEOM_MAX_CONTACTS; ++j, b += np) {
    wr_patch_init(&L->blend[j], WR_STRIPS_MAX, b);
  }
  return WR_OK;
}

wr_status wr_load_alloc(wr_geom *g, const wr_material *m, const wr_load_options *o, wr_load **out) {
  *out = NULL;
  if (g == NULL || m == NULL) {
    return WR_EINVAL;
  }
  wr_load_options def;
  if (o == NULL) {
    wr_load_options_default(&def);
    o = &def;
  }
  if (!(o->load > 0.0) || !isfinite(o->load) || !(o->tol > 0.0) || o->max_iter < 1 ||
      !(o->strip_width > 0.0) || !(o->strip_stop > 0.0) || !(o->strip_half_width > 0.0) ||
      o->hertz_nstrip < 1 || o->hertz_nstrip > WR_STRIPS_MAX || !(m->estar > 0.0) ||
      !(o->kp_epsilon > 0.0 && o->kp_epsilon <= 1.0) ||
      (o->vertical_only != 0 && o->equal_wheel_loads != 0) ||
      (o->model == WR_NORMAL_EXACT && !(o->exact_element >= 1e-6 && o->exact_element <= 0.01)) ||
      !(o->exact_rolling_step >= 0.0) ||
      (o->exact_rolling_step > 0.0 &&
       !(o->exact_rolling_step <= o->exact_element &&
         o->exact_rolling_step >= WR_EXACT_MIN_STEP * o->exact_element))) {
    return WR_EDOM;
  }
  if (o->model != WR_NORMAL_HERTZ && o->model != WR_NORMAL_MULTI_HERTZ &&
      o->model != WR_NORMAL_SEMI_HERTZ && o->model != WR_NORMAL_KIK_PIOTROWSKI &&
      o->model != WR_NORMAL_EXACT) {
    return WR_EUNSUP;
  }
  wr_load *L = calloc(1, sizeof *L);
  if (L == NULL) {
    return WR_ENOMEM;
  }
  L->g = g;
  L->mat = *m;
  L->opt = *o;
  wr_normal_options_default(&L->nopt);
  L->nopt.model =
      o->model == WR_NORMAL_EXACT ? WR_NORMAL_SEMI_HERTZ : o->model; /* exact: first stage */
  L->nopt.kp_epsilon = o->kp_epsilon;
  L->nopt.hertz_nstrip = o->hertz_nstrip;
  L->stop_factor = WR_LOAD_STOP_FACTOR;
  if (slots_storage(L) != WR_OK) {
    wr_load_free(L);
    return WR_ENOMEM;
  }
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < WR_GEOM_MAX_CONTACTS; ++j) {
      wr_hertz_shape_invalidate(&L->slot[k][j].cache);
      wr_hertz_shape_invalidate(&L->slot[k][j].scache);
    }
  }
  *out = L;
  return WR_OK;
}

void wr_load_free(wr_load *L) {
  if (L == NULL) {
    return;
  }
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < WR_GEOM_MAX_CONTACTS; ++j) {
      wr_exact_free(L->slot[k][j].ex.ws);
    }
  }
  free(L->gap);
  free(L->store);
  free(L);
}

wr_status wr_load_solve(wr_load *L, double y, double yaw) {
  L->solve_id++;
  L->dscale[0] = L->dscale[1] = 1.0;
  memset(&L->info, 0, sizeof L->info);
  L->have_strips = 0;
  L->info.fz_residual = L->info.mx_residual = NAN;
  wr_status gst = wr_geom_solve(L->g, y, yaw, &L->rigid);
  if (wr_is_error(gst) || gst == WR_NOCONTACT) {
    L->state = L->rigid;
    return gst;
  }
  if (L->opt.model == WR_NORMAL_HERTZ) {
    wr_status st = wr_load_statics(L);
    return st == WR_OK ? gst : st;
  }
  L->dz0 = NAN; /* wr_load_start_dz(): computed when first needed */
  wr_status st;
  if (L->opt.model == WR_NORMAL_EXACT) {
    st = wr_load_solve_exact(L);
  } else {
    const wr_load_stage sg = {L->opt.model, L->opt.tol};
    st = wr_load_solve_strips(L, &sg);
  }
  if (wr_is_error(st)) {
    return st;
  }
  return st == WR_OK ? gst : st;
}

const wr_geom_state *wr_load_rigid(const wr_load *L) {
  return &L->rigid;
}
const wr_geom_state *wr_load_state(const wr_load *L) {
  return &L->state;
}
int wr_load_count(const wr_load *L, int side) {
  return side == WR_LEFT || side == WR_RIGHT ? L->state.n[side] : 0;
}
const wr_patch *wr_load_patch(const wr_load *L, int side, int k) {
  if ((side != WR_LEFT && side != WR_RIGHT) || k < 0 || k >= L->state.n[side]) {
    return NULL;
  }
  return &L->slot[side][k].patch;
}
const wr_strips *wr_load_strips(const wr_load *L, int side, int k) {
  if ((side != WR_LEFT && side != WR_RIGHT) || k < 0 || k >= L->state.n[side] ||
      !wr_load_strips_model(L->opt.model)) {
    return NULL;
  }
  return &L->slot[side][k].strips;
}
wr_status wr_load_patch_status(const wr_load *L, int side, int k) {
  if ((side != WR_LEFT && side != WR_RIGHT) || k < 0 || k >= L->state.n[side]) {
    return WR_EDOM;
  }
  return L->slot[side][k].pst;
}
void wr_load_get_info(const wr_load *L, wr_load_info *info) {
  *info = L->info;
}
