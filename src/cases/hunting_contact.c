/* hunting_contact.c -- the two built-in contact providers of the hunting solver
 * (wheelrail/hunting.h): (a) the linear conical contact of
 * [Iwnicki2003] eq. (16), (b) a conical tread with saturated creep and a flange spring.
 *
 * Kinematics of wheel i (side s = -1 left, +1 right, contact at y = s l0), after
 * [Iwnicki2003] eqs (10)-(11) on straight track, small angles, axle spin V/r0:
 *   rolling radius  r_i  = r0 + s lambda y
 *   longitudinal    xi_i = (V - s l0 psid - (V/r0) r_i) / V = -s (l0 psid/V + lambda y/r0)
 *   lateral         eta  = yd/V - psi                         (both wheels)
 *   spin            phi_i = psid/V - s lambda/r0              (tread contact angle +-lambda)
 * Kalker's linear law ([Kalker1990] Table E.3, [Iwnicki2003] eq. (12)):
 *   Fx = -f11 xi,  Fy = -f22 eta - f23 phi,  Mz = f23 eta - f33 phi
 * Resultants on the wheelset (yaw moment of the longitudinal forces about the
 * centre: a force Fx at y = s l0 gives -s l0 Fx):
 *   fy = sum Fy_i - kg y,   mz = sum (-s l0 Fx_i + Mz_i)
 * which for the linear law is exactly [Iwnicki2003] eq. (15) and the contact terms of
 * eq. (16) (the constant spins -s lambda/r0 cancel between the wheels).  The
 * gravitational stiffness -kg y ([Iwnicki2003] eq. (8)) is shared equally by the wheels
 * in the per-wheel output.
 *
 * Provider (b) adds, per wheel:
 *  - Johnson-Vermeulen saturation as in Shen-Hedrick-Elkins ([Iwnicki2003] eq. (13),
 *    [Shen1983]): F = |(Fx, Fy)|, F' = mu N [u - u^2/3 + u^3/27],
 *    u = F/(mu N), for u <= 3, else F' = mu N; Fx, Fy and Mz are scaled by F'/F.
 *    Normal load N = W/2 per wheel (the tread normal force is not varied).
 *    >>> LOCAL STAND-IN: replace creep_saturate() by the library's wr_creep_*
 *    >>> Johnson-Vermeulen/Shen-Hedrick-Elkins law when src/tangential/ has it.
 *  - a flange: when y > gap the right flange touches the right rail and
 *    fy_flange = -k (y - gap) acts on the right wheel; when y < -gap the left
 *    flange gives -k (y + gap).  A lateral spring with a dead band, as in
 *    Cooperrider's (1972) hunting model; the flange's own creep forces and its
 *    yaw moment (contact point lead under yaw) are not modelled.
 * Both providers ignore user_data; they neither allocate nor keep state, and
 * they trust the model (the solver checks its copy once, at create). */
#include <math.h>
#include <string.h>

#include "cases/hunting_internal.h"
#include "core/internal.h"
#include "wheelrail/hunting.h"

/* Local stand-in of the Johnson-Vermeulen / Shen-Hedrick-Elkins saturation
 * ([Iwnicki2003] eq. (13)): the factor F'/F by which the linear creep forces are scaled.
 * f: magnitude of the linear tangential force [N]; mun: mu N [N]. */
static double creep_saturate(double f, double mun) {
  if (!(mun > 0.0)) {
    return 0.0;
  }
  double u = f / mun;
  if (u < 1e-12) {
    return 1.0; /* limit of [u - u^2/3 + u^3/27] / u as u -> 0 */
  }
  if (u >= 3.0) {
    return 1.0 / u;
  }
  return 1.0 - u / 3.0 + u * u / 27.0;
}

static void wheel_nan(wr_hunting_wheel *w) {
  w->fn = w->fx = w->fy = w->mz = NAN;
  w->xi = w->eta = w->phi = w->r = NAN;
  w->fy_flange = w->fn_flange = w->fy_total = NAN;
  w->flange = 0;
}

/* Shared by (a) and (b): creep forces per wheel, optionally saturated, plus
 * the flange when model->flange and `flange` are set. */
static wr_hunting_rc conical_forces(const wr_hunting_model *m, const wr_hunting_kin *k,
                                    wr_hunting_forces *out, int saturate, int flange) {
  wr_hunting_coef c;
  if (!(k->V > 0.0)) {
    out->status = WR_EDOM;
    return WR_HUNTING_FATAL;
  }
  wr_hunting_coef_fast(m, &c); /* the solver's model copy was checked at create */
  double V = k->V;
  double eta = k->yd / V - k->psi;
  double fy = -c.kg * k->y, mz = 0.0;
  for (int i = 0; i < 2; ++i) {
    double s = i == 0 ? -1.0 : 1.0;
    double xi = -s * (m->l0 * k->psid / V + m->lambda * k->y / m->r0);
    double phi = k->psid / V - s * m->lambda / m->r0;
    double fx = -c.f11 * xi;
    double fyc = -c.f22 * eta - c.f23 * phi;
    double mzc = c.f23 * eta - c.f33 * phi;
    double fn = 0.5 * m->W;
    if (saturate) {
      double e = creep_saturate(hypot(fx, fyc), m->mu * fn);
      fx *= e;
      fyc *= e;
      mzc *= e;
    }
    double ffl = 0.0;
    int infl = 0;
    if (flange && m->flange) {
      double pen = s * k->y - m->flange_gap; /* > 0: flange of this wheel pressed */
      if (pen > 0.0) {
        ffl = -s * m->flange_k * pen;
        infl = 1;
      }
    }
    fy += fyc + ffl;
    mz += -s * m->l0 * fx + mzc;
    if (k->detail) {
      wr_hunting_wheel *w = &out->wheel[i];
      w->fn = fn;
      w->fx = fx;
      w->fy = fyc;
      w->mz = mzc;
      w->xi = xi;
      w->eta = eta;
      w->phi = phi;
      w->r = m->r0 + s * m->lambda * k->y;
      w->fy_flange = ffl;
      w->fn_flange = infl ? NAN : 0.0; /* flange normal force not modelled */
      w->fy_total = fyc + ffl - 0.5 * c.kg * k->y;
      w->flange = infl;
    }
  }
  out->fy = fy;
  out->mz = mz;
  return WR_HUNTING_OK;
}

/* The built-in providers' common entry: arguments checked, per-wheel details
 * cleared, then the conical forces (saturated creep and flange for (b)). */
static wr_hunting_rc conical_entry(const wr_hunting_model *model, const wr_hunting_kin *kin,
                                   wr_hunting_forces *out, int nonlinear) {
  if (model == NULL || kin == NULL || out == NULL) {
    return WR_HUNTING_FATAL; /* the solver's preset status: WR_EINVAL */
  }
  if (kin->detail) {
    wheel_nan(&out->wheel[0]);
    wheel_nan(&out->wheel[1]);
  }
  return conical_forces(model, kin, out, nonlinear, nonlinear);
}

wr_hunting_rc wr_hunting_contact_linear(const wr_hunting_model *model, const wr_hunting_kin *kin,
                                        wr_hunting_forces *out, void *user_data) {
  (void)user_data;
  return conical_entry(model, kin, out, 0);
}

wr_hunting_rc wr_hunting_contact_flange(const wr_hunting_model *model, const wr_hunting_kin *kin,
                                        wr_hunting_forces *out, void *user_data) {
  (void)user_data;
  return conical_entry(model, kin, out, 1);
}
