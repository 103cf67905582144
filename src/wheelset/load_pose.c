/* load_pose.c -- the contact patches of the wheelset at a prescribed pose
 * (lateral position y, yaw, height zc, roll), without the load equilibrium:
 * the normal problem of the wheel-rail force element (wheelrail/wrforce.h).
 *
 * The rigid contact at (y, yaw) gives the candidate contact points (every
 * local minimum of the gap within the geometry's max_gap); each is followed to
 * (zc, roll) and its interpenetration loaded by the normal model, exactly as
 * one exact reference of the equilibrium iterations (load_contacts.c): Hertz
 * and multi-Hertz from the approach of the deepest point, the strip models
 * from the strips of the undeformed gap (widened while a patch reaches their
 * end).  The Hertz model takes only the primary point of each wheel. */
#include <math.h>
#include <string.h>

#include "core/internal.h"
#include "wheelset/load_internal.h"

/* Contacts beyond the primary one of each wheel dropped (the Hertz model). */
static void primary_only(wr_load *L) {
  for (int k = 0; k < 2; ++k) {
    for (int j = 1; j < L->trial.n[k]; ++j) {
      L->slot[k][j].active = 0;
    }
  }
}

static int any_edge(const wr_load *L) {
  int edge = 0;
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < L->trial.n[k]; ++j) {
      edge |= L->slot[k][j].pst == WR_EDGE;
    }
  }
  return edge;
}

wr_status wr_load_at_pose(wr_load *L, double y, double yaw, double zc, double roll) {
  L->solve_id++;
  L->dscale[0] = L->dscale[1] = 1.0;
  memset(&L->info, 0, sizeof L->info);
  L->info.fz_residual = L->info.mx_residual = NAN;
  L->have_strips = 0;
  L->trial_id = 0;
  wr_status gst = wr_geom_solve(L->g, y, yaw, &L->rigid);
  if (wr_is_error(gst) || gst == WR_NOCONTACT) {
    L->state = L->rigid;
    L->state.n[0] = L->state.n[1] = 0;
    return gst;
  }
  /* the Hertz model's patches are the multi-Hertz ones of the primary points */
  const wr_load_stage sg = {L->opt.model == WR_NORMAL_HERTZ ? WR_NORMAL_MULTI_HERTZ : L->opt.model,
                            L->opt.tol};
  const double q[2] = {zc, roll};
  wr_load_eval e;
  wr_status st = WR_OK;
  L->stop_factor = WR_LOAD_STOP_FACTOR;
  for (int widen = 0; widen < WR_LOAD_STRIP_WIDENINGS; ++widen) {
    L->have_strips = 0;
    L->trial_id = 0;
    st = wr_load_reference(L, &sg, q, WR_LOAD_RESAMPLE);
    if (wr_is_error(st)) {
      L->state = L->rigid;
      L->state.n[0] = L->state.n[1] = 0;
      return st;
    }
    if (L->opt.model == WR_NORMAL_HERTZ) {
      primary_only(L);
    }
    st = wr_load_forces(L, &sg, q, 1, 0, &e);
    if (wr_is_error(st) || !wr_load_strips_model(sg.model) || !any_edge(L)) {
      break;
    }
    L->stop_factor *= WR_LOAD_STOP_FACTOR; /* a patch at the end of its strips: wider */
  }
  L->state = L->trial;
  if (wr_is_error(st)) {
    L->state.n[0] = L->state.n[1] = 0;
    return st;
  }
  L->info.fy_total = e.fy; /* no equilibrium: the residuals stay NaN */
  L->info.balance = WR_LOAD_FULL;
  return gst;
}
