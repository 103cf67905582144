/* test_load.c -- the loaded wheelset (wheelrail/load.h) on the Manchester
 * benchmark wheelset: S1002 / UIC60-MB generated, benchmark placement (tape
 * circle 460 mm at 70 mm, flange backs 1360 mm, gauge 1435 mm at 14 mm), axle
 * load W = 20 kN, E = 2.1e11 Pa, nu = 0.28 ([MCB-Spec] sec. 6.1, 6.4), at the
 * 42 positions of cases A1.1 and A1.2 (tables 6.2).
 *
 * Checks (what against what):
 *  - equilibrium, recomputed here from the patches (not read from
 *    wr_load_get_info): the force of each loaded patch along its contact
 *    normal (ny, nz of wr_load_state), applied at its pressure centroid, u_c
 *    along the rail tangent from the contact point.  For the strip models the
 *    force and centroid are integrated from the patch's strips
 *    (p = pm sqrt(1 - (x - xm)^2 / l^2): force pi/2 pm l du per strip), for
 *    Hertz patches fn and u_c are taken.  Full balance: |W + sum N nz| <= 1e-6 W,
 *    |roll moment about the axle centre| <= 1e-6 W x 1 m; vertical-only: the
 *    force to 1e-6 W and the roll kept at the rigid contact's.  (The solver's
 *    own tolerance is 1e-9 W: 1e-6 W leaves room for the rounding of the
 *    strip integration and shows any inconsistency between the patches and
 *    the equilibrium the solver believes in.)
 *  - Hertz statics against a closed form derived here: vertical force and the
 *    moment about the LEFT contact point, with the lateral constraint force at
 *    the axle centre (the library takes moments about the axle centre, where
 *    that force has no arm, and solves by Cramer's rule), normals from the
 *    contact angle;
 *    the patches against Hertz's solution from the elliptic integrals
 *    (tests/hertz_ref.h); the vertical-only split N_k = K_k (d cos g_k)^1.5,
 *    sum N_k cos g_k = W with K_k from hertz_ref; vertical-only exactly where
 *    the closed form needs a pulling wheel (N <= 0).
 *  - mirror symmetry (y, yaw) -> (-y, -yaw): the wheels swap forces, areas,
 *    semi-axes, pressures and contact positions; roll and delta_r change sign.
 *  - the centred wheelset: vertical load W/2 on each wheel, for every model.
 *  - consistency between models where the patches are Hertzian-like (one
 *    loaded patch per wheel, Hertz a/b within [1/5, 5]): per-wheel force of
 *    semi-Hertz and Kik-Piotrowski = multi-Hertz within 1 %, delta_r within
 *    1e-3 mm (reasons at the check).
 *  - convergence of the semi-Hertzian patches under strip refinement.
 *  - the statics are linear in W (Hertz), equilibrium at 2 kN and 100 kN.
 *  - status codes: WR_EINVAL, WR_EDOM, WR_EUNSUP (alloc), WR_EDOM, WR_NOCONTACT,
 *    WR_ENOCONV, WR_EDGE (solve), accessors out of range.
 * Not provoked: WR_ENOTHERTZ (a rigid contact point is a gap minimum, so
 * B >= 0, and A = cos(g)/2r > 0: only an exactly conformal contact gives
 * B = 0) and WR_ENOMEM. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hertz_ref.h"
#include "testutil.h"
#include "wheelrail/geometry.h"
#include "wheelrail/load.h"
#include "wheelrail/manchester.h"

#define W_AXLE 20e3
#define NMODEL 4 /* hertz, multi-hertz, semi-hertz, kik-piotrowski */

static wr_material mat;
static wr_profile *wheel, *rail;

static wr_geom *new_geom(const wr_profile *w) {
  wr_geom_options go;
  wr_geom_options_default(&go);
  go.max_gap = 1e-3; /* load.h: candidates for the elastic approach */
  wr_geom *g = NULL;
  wr_error err;
  if (wr_geom_alloc(w, w, rail, rail, NULL, NULL, &go, &g, &err) != WR_OK) {
    printf("FAIL geometry set-up: %s\n", err.msg);
    exit(1);
  }
  return g;
}

static wr_load *new_load(wr_geom *g, wr_normal_model m, double load, double strip_width) {
  wr_load_options o;
  wr_load_options_default(&o);
  o.model = m;
  o.load = load;
  if (strip_width > 0.0) {
    o.strip_width = strip_width;
  }
  wr_load *L = NULL;
  if (wr_load_alloc(g, &mat, &o, &L) != WR_OK) {
    printf("FAIL wr_load_alloc\n");
    exit(1);
  }
  return L;
}

/* Sign of the side: the right side's local y is the track's y, the left's is mirrored. */
static double side_sign(int k) {
  return k == WR_RIGHT ? 1.0 : -1.0;
}

/* Resultants recomputed from the patches of the last solve. */
typedef struct resultant {
  double fz;       /* W + sum N n_z [N] */
  double mx;       /* sum N ((Y - y) n_z - (Z - zc) n_y) about the axle centre [N m] */
  double vert[2];  /* vertical load carried per wheel, -sum N n_z [N] */
  double force[2]; /* sum of the normal forces per wheel [N] */
  double uc[2];    /* centroid offset of the (first) loaded patch [m] */
  int loaded[2];   /* loaded patches per wheel */
  double worst_fn; /* max |strip integral - patch fn| / fn (strip models) */
} resultant;

static resultant recompute(const wr_load *L, double W) {
  const wr_geom_state *s = wr_load_state(L);
  resultant R;
  memset(&R, 0, sizeof R);
  R.fz = W;
  for (int k = 0; k < 2; ++k) {
    double sg = side_sign(k);
    for (int j = 0; j < wr_load_count(L, k); ++j) {
      const wr_patch *p = wr_load_patch(L, k, j);
      if (!(p->fn > 0.0)) {
        continue;
      }
      double N = p->fn, uc = p->u_c;
      if (wr_load_strips(L, k, j) != NULL) { /* strip model: integrate the pressure */
        double sf = 0.0, su = 0.0;
        for (int i = 0; i < p->nstrip; ++i) {
          double l = 0.5 * (p->xr[i] - p->xl[i]);
          double f = 0.5 * M_PI * p->pm[i] * l * p->du;
          sf += f;
          su += f * p->u[i];
        }
        R.worst_fn = fmax(R.worst_fn, fabs(sf - p->fn) / p->fn);
        N = sf;
        uc = su / sf;
      }
      const wr_contact_point *c = &s->c[k][j];
      /* the patch's u axis: the normal turned by 90 deg toward the field side */
      double ty = sg * (-c->nz), tz = sg * c->ny;
      double Y = c->y_track + uc * ty, Z = c->z_track + uc * tz;
      R.fz += N * c->nz;
      R.mx += N * ((Y - s->y) * c->nz - (Z - s->zc) * c->ny);
      R.vert[k] -= N * c->nz;
      R.force[k] += N;
      if (R.loaded[k] == 0) {
        R.uc[k] = uc;
      }
      R.loaded[k]++;
    }
  }
  return R;
}

/* Unit normal (rail into wheel, track frame, z down) from the contact angle:
 * it leans toward the track centre by the angle on either side. */
static void normal_from_angle(int k, double angle, double *ny, double *nz) {
  *ny = -side_sign(k) * sin(angle);
  *nz = -cos(angle);
}

/* Closed-form statics of the rigid wheelset on the primary points of r,
 * written independently of the library's form (which takes moments about the
 * axle centre): the forces on the wheelset are the two normal forces N_k n_k
 * at P_k, the load W e_z and the lateral constraint H e_y that holds y, both at
 * the axle centre C.  Vertical:  N_L n_zL + N_R n_zR + W = 0;  lateral:
 * H = -(N_L n_yL + N_R n_yR);  moment about the LEFT contact point P_L, with
 * (r x F)_x = r_y F_z - r_z F_y:
 *   N_R [(P_R - P_L) x n_R]_x + W (y - Y_L) - (zc - Z_L) H = 0. */
static void statics_closed_form(const wr_geom_state *r, double W, double N[2]) {
  double ny[2], nz[2];
  for (int k = 0; k < 2; ++k) {
    normal_from_angle(k, r->c[k][0].angle, &ny[k], &nz[k]);
  }
  const wr_contact_point *pl = &r->c[WR_LEFT][0], *pr = &r->c[WR_RIGHT][0];
  double arm_r = (pr->y_track - pl->y_track) * nz[1] - (pr->z_track - pl->z_track) * ny[1];
  double hz = r->zc - pl->z_track; /* lever of the lateral constraint about P_L */
  /* a11 N_L + a12 N_R = b1 (vertical), a21 N_L + a22 N_R = b2 (moment) */
  double a11 = nz[0], a12 = nz[1], b1 = -W;
  double a21 = hz * ny[0], a22 = arm_r + hz * ny[1], b2 = -W * (r->y - pl->y_track);
  N[1] = (a11 * b2 - a21 * b1) / (a11 * a22 - a21 * a12); /* eliminate N_L */
  N[0] = (b1 - a12 * N[1]) / a11;
}

static void hertz_AB(const wr_contact_point *c, double *A, double *B) {
  *A = 0.5 * c->k_wheel_roll;                  /* the rail is straight along x */
  *B = 0.5 * (c->k_wheel_lat + c->k_rail_lat); /* half the relative lateral curvature */
}

/* Results of the benchmark sweep, per model, case, step. */
typedef struct posres {
  wr_status st;
  wr_load_balance bal;
  double force[2], vert[2], uc[2], ab[2], delta_r, roll;
  int loaded[2];
} posres;
static posres res[NMODEL][2][WR_MB_NPOS];

int main(void) {
  wr_error err;
  wr_material_init(&mat, 2.1e11, 0.28);
  if (!CHECK_STATUS("generate S1002", wr_profile_generate("S1002", NULL, &wheel, &err), WR_OK) ||
      !CHECK_STATUS("generate UIC60-MB", wr_profile_generate("UIC60-MB", NULL, &rail, &err),
                    WR_OK)) {
    return wr_test_done();
  }
  const double W = W_AXLE;
  wr_geom *g = new_geom(wheel);

  /* ---- the benchmark sweep for every model: equilibrium recomputed ---- */
  double worst_h_rel = 0.0, worst_hz_a = 0.0, worst_hz_p0 = 0.0, worst_vsplit = 0.0;
  double worst_nrm = 0.0;
  int statics_balance_ok = 1, nvert_hertz = 0;
  for (int m = 0; m < NMODEL; ++m) {
    wr_load *L = new_load(g, (wr_normal_model)m, W, 0.0);
    double wf_full = 0.0, wm_full = 0.0, wf_vert = 0.0, w_info = 0.0, w_roll = 0.0, w_strip = 0.0;
    int nok = 0, nfull = 0, nvert = 0;
    for (int c = 0; c < 2; ++c) {
      for (int k = 0; k < WR_MB_NPOS; ++k) {
        double y, yaw;
        wr_mb_position((wr_mb_case)c, k, &y, &yaw);
        wr_status st = wr_load_solve(L, y, yaw);
        posres *pr = &res[m][c][k];
        pr->st = st;
        if (st != WR_OK) {
          printf("     (%s %s step %d: status %d)\n", wr_normal_model_name((wr_normal_model)m),
                 wr_mb_case_name((wr_mb_case)c), k, st);
          continue;
        }
        nok++;
        wr_load_info info;
        wr_load_get_info(L, &info);
        resultant R = recompute(L, W);
        const wr_geom_state *s = wr_load_state(L), *rig = wr_load_rigid(L);
        pr->bal = info.balance;
        pr->delta_r = s->delta_r;
        pr->roll = s->roll;
        for (int sd = 0; sd < 2; ++sd) {
          pr->force[sd] = R.force[sd];
          pr->vert[sd] = R.vert[sd];
          pr->uc[sd] = R.uc[sd];
          pr->loaded[sd] = R.loaded[sd];
          const wr_patch *p0 = wr_load_patch(L, sd, 0);
          pr->ab[sd] = p0 ? p0->a / p0->b : NAN;
          for (int j = 0; j < s->n[sd]; ++j) { /* normals against the contact angle */
            double ny, nz;
            normal_from_angle(sd, s->c[sd][j].angle, &ny, &nz);
            worst_nrm = fmax(worst_nrm, fabs(ny - s->c[sd][j].ny) + fabs(nz - s->c[sd][j].nz));
          }
        }
        w_strip = fmax(w_strip, R.worst_fn);
        w_info = fmax(w_info, fabs(R.fz - info.fz_residual) / W);
        w_info = fmax(w_info, fabs(R.mx - info.mx_residual) / W);
        if (info.balance == WR_LOAD_FULL) {
          nfull++;
          wf_full = fmax(wf_full, fabs(R.fz) / W);
          wm_full = fmax(wm_full, fabs(R.mx) / W);
        } else {
          nvert++;
          wf_vert = fmax(wf_vert, fabs(R.fz) / W);
          w_roll = fmax(w_roll, fabs(s->roll - rig->roll));
        }
        /* Hertz: the closed-form statics on the rigid points */
        if (m == WR_NORMAL_HERTZ) {
          double N[2];
          statics_closed_form(rig, W, N);
          int pull = !(N[0] > 0.0) || !(N[1] > 0.0);
          statics_balance_ok &= pull == (info.balance == WR_LOAD_VERTICAL);
          if (pull) { /* the vertical-only split with Hertz's K = fn / delta^1.5 */
            nvert_hertz++;
            double K[2], cg[2], sum = 0.0;
            for (int sd = 0; sd < 2; ++sd) {
              double A, B;
              hertz_AB(&rig->c[sd][0], &A, &B);
              hertz_ref h1 = hertz_solve(A, B, 1.0, mat.estar);
              K[sd] = 1.0 / pow(h1.delta, 1.5);
              cg[sd] = cos(rig->c[sd][0].angle);
              sum += K[sd] * pow(cg[sd], 2.5);
            }
            double d = pow(W / sum, 2.0 / 3.0);
            for (int sd = 0; sd < 2; ++sd) {
              double Nv = K[sd] * pow(d * cg[sd], 1.5);
              worst_vsplit = fmax(worst_vsplit, fabs(wr_load_patch(L, sd, 0)->fn - Nv) / Nv);
            }
          } else {
            for (int sd = 0; sd < 2; ++sd) {
              worst_h_rel = fmax(worst_h_rel, fabs(wr_load_patch(L, sd, 0)->fn - N[sd]) / N[sd]);
            }
          }
          for (int sd = 0; sd < 2; ++sd) { /* the ellipse: Hertz from the elliptic integrals */
            const wr_patch *p = wr_load_patch(L, sd, 0);
            double A, B;
            hertz_AB(&rig->c[sd][0], &A, &B);
            hertz_ref h = hertz_solve(A, B, p->fn, mat.estar);
            worst_hz_a = fmax(worst_hz_a, fabs(p->a - h.a) / h.a + fabs(p->b - h.b) / h.b);
            worst_hz_p0 = fmax(worst_hz_p0, fabs(p->p0 - h.p0) / h.p0);
          }
        }
      }
    }
    char what[256];
    const char *mn = wr_normal_model_name((wr_normal_model)m);
    snprintf(what, sizeof what, "%s: all 42 A1.1/A1.2 positions solved (WR_OK)", mn);
    CHECK(what, nok == 2 * WR_MB_NPOS);
    printf("     %s: %d positions with full balance, %d vertical only\n", mn, nfull, nvert);
    snprintf(what, sizeof what, "%s, full balance: max |W + sum N nz| / W (recomputed)", mn);
    CHECK_NEAR(what, wf_full, 0.0, 1e-6);
    snprintf(what, sizeof what, "%s, full balance: max |roll moment| / (W x 1 m) (recomputed)", mn);
    CHECK_NEAR(what, wm_full, 0.0, 1e-6);
    snprintf(what, sizeof what, "%s, vertical only: max |W + sum N nz| / W (recomputed)", mn);
    CHECK_NEAR(what, wf_vert, 0.0, 1e-6);
    snprintf(what, sizeof what, "%s, vertical only: roll = the rigid contact's [rad]", mn);
    CHECK_NEAR(what, w_roll, 0.0, 1e-15);
    snprintf(what, sizeof what,
             "%s: info residuals = the recomputed ones (incl. the constraint "
             "moment of vertical-only positions) / W",
             mn);
    CHECK_NEAR(what, w_info, 0.0, 1e-6);
    if (m >= WR_NORMAL_SEMI_HERTZ) {
      snprintf(what, sizeof what, "%s: patch fn = integral of its strip pressures (rounding)", mn);
      CHECK_NEAR(what, w_strip, 0.0, 1e-12);
    }
    wr_load_free(L);
  }
  CHECK_NEAR("contact normals (ny, nz) = (-/+ sin g, -cos g) from the contact angle", worst_nrm,
             0.0, 1e-15);
  CHECK("Hertz: vertical-only exactly where the closed-form statics needs a pulling wheel",
        statics_balance_ok);
  CHECK("Hertz: some positions are vertical-only (steep flange contact, load.h)", nvert_hertz > 0);
  CHECK_NEAR(
      "Hertz statics: max |N - closed form (moments about the left contact)| / N "
      "(rounding x condition of the 2x2)",
      worst_h_rel, 0.0, 1e-10);
  CHECK_NEAR(
      "Hertz vertical-only: max |N - K (d cos g)^1.5| / N, K from the elliptic integrals "
      "(hertz_ref root solve ~1e-13)",
      worst_vsplit, 0.0, 1e-9);
  CHECK_NEAR("Hertz patches: max rel. error of a + b against hertz_ref", worst_hz_a, 0.0, 1e-9);
  CHECK_NEAR("Hertz patches: max rel. error of p0 against hertz_ref", worst_hz_p0, 0.0, 1e-9);

  /* the same vertical-only positions for every model: there the statics
   * forbid full balance whatever the patch model */
  {
    int same = 1;
    for (int m = 1; m < NMODEL; ++m) {
      for (int c = 0; c < 2; ++c) {
        for (int k = 0; k < WR_MB_NPOS; ++k) {
          same &= res[m][c][k].bal == res[WR_NORMAL_HERTZ][c][k].bal;
        }
      }
    }
    CHECK("the vertical-only positions are the same for every model", same);
    /* multi-Hertz with one point per wheel at the rigid roll is the Hertz split */
    double worst = 0.0;
    int n = 0;
    for (int c = 0; c < 2; ++c) {
      for (int k = 0; k < WR_MB_NPOS; ++k) {
        const posres *a = &res[WR_NORMAL_MULTI_HERTZ][c][k], *h = &res[WR_NORMAL_HERTZ][c][k];
        if (a->bal == WR_LOAD_VERTICAL && a->loaded[0] == 1 && a->loaded[1] == 1) {
          for (int sd = 0; sd < 2; ++sd) {
            worst = fmax(worst, fabs(a->force[sd] - h->force[sd]) / h->force[sd]);
          }
          n++;
        }
      }
    }
    CHECK("vertical-only positions with one multi-Hertz patch per wheel exist", n > 0);
    CHECK_NEAR(
        "vertical only: multi-Hertz forces = the Hertz split formula (same points, same "
        "roll; Newton to 1e-9 W)",
        worst, 0.0, 1e-6);
  }

  /* ---- the centred wheelset: W/2 per wheel ---- */
  for (int m = 0; m < NMODEL; ++m) {
    const posres *p = &res[m][WR_MB_A11][0];
    char what[200];
    const char *mn = wr_normal_model_name((wr_normal_model)m);
    snprintf(what, sizeof what,
             "%s centred: left wheel carries W/2 vertically [N] (equilibrium "
             "1e-6 W)",
             mn);
    CHECK_NEAR(what, p->vert[WR_LEFT], 0.5 * W, 1e-6 * W);
    snprintf(what, sizeof what, "%s centred: right wheel carries W/2 vertically [N]", mn);
    CHECK_NEAR(what, p->vert[WR_RIGHT], 0.5 * W, 1e-6 * W);
    snprintf(what, sizeof what, "%s centred: left - right vertical load [N] (symmetry: rounding)",
             mn);
    CHECK_NEAR(what, p->vert[WR_LEFT] - p->vert[WR_RIGHT], 0.0, 1e-9 * W);
    snprintf(what, sizeof what, "%s centred: roll [rad] and delta_r [m] vanish", mn);
    CHECK_NEAR(what, fabs(p->roll) + fabs(p->delta_r), 0.0, 1e-12);
  }

  /* ---- consistency between the models ----
   * With one loaded patch per wheel the two normal forces follow from the
   * statics (two equations, two unknowns): the patch model enters only
   * through the line of action -- the centroid u_c moves the moment arm by
   * |u_c| (<= 3 mm here against arm differences of ~1.45 m: <= 0.2 % of W) --
   * and through the slightly different loaded pose.  So the per-wheel force
   * agrees within 1 %.  delta_r is taken at the loaded pose: the models'
   * elastic approaches differ by a few um, moving the followed contact points
   * by far less than 1e-3 mm in radius. */
  for (int m = WR_NORMAL_SEMI_HERTZ; m <= WR_NORMAL_KIK_PIOTROWSKI; ++m) {
    double wforce = 0.0, wdr = 0.0;
    int n = 0;
    for (int c = 0; c < 2; ++c) {
      for (int k = 0; k < WR_MB_NPOS; ++k) {
        const posres *a = &res[m][c][k], *b = &res[WR_NORMAL_MULTI_HERTZ][c][k];
        int ok =
            a->st == WR_OK && b->st == WR_OK && a->bal == WR_LOAD_FULL && b->bal == WR_LOAD_FULL;
        for (int sd = 0; sd < 2 && ok; ++sd) {
          ok = a->loaded[sd] == 1 && b->loaded[sd] == 1 && b->ab[sd] > 0.2 && b->ab[sd] < 5.0;
        }
        if (!ok) {
          continue;
        }
        n++;
        for (int sd = 0; sd < 2; ++sd) {
          wforce = fmax(wforce, fabs(a->force[sd] - b->force[sd]) / b->force[sd]);
        }
        wdr = fmax(wdr, fabs(a->delta_r - b->delta_r));
      }
    }
    char what[200];
    const char *mn = wr_normal_model_name((wr_normal_model)m);
    printf("     %s vs multi-hertz: %d Hertzian-like positions compared\n", mn, n);
    snprintf(what, sizeof what, "%s vs multi-hertz: enough Hertzian-like positions (>= 15)", mn);
    CHECK(what, n >= 15);
    snprintf(what, sizeof what, "%s vs multi-hertz: max rel. difference of the force per wheel",
             mn);
    CHECK_NEAR(what, wforce, 0.0, 0.01);
    snprintf(what, sizeof what, "%s vs multi-hertz: max |delta_r difference| [mm]", mn);
    CHECK_NEAR(what, wdr * 1e3, 0.0, 1e-3);
  }

  /* ---- mirror symmetry (y, yaw) -> (-y, -yaw) ----
   * One geometry per direction: a wr_geom starts each search from its last
   * solve, and alternating mirrored poses on one geometry exposes a
   * warm-start defect of the rigid search (tests/geometry/test_search_regressions.c).
   * The left side is computed as the mirrored right side by the same code,
   * so the results agree to rounding; the tolerances allow the Newton
   * tolerance (1e-9 W). */
  {
    wr_geom *gp = new_geom(wheel), *gm = new_geom(wheel);
    for (int m = 0; m < NMODEL; ++m) {
      wr_load *A = new_load(gp, (wr_normal_model)m, W, 0.0);
      wr_load *B = new_load(gm, (wr_normal_model)m, W, 0.0);
      double wfn = 0.0, warea = 0.0, wab = 0.0, wp0 = 0.0, wpos = 0.0, wroll = 0.0;
      int structure = 1, n = 0;
      for (int c = 0; c < 2; ++c) {
        for (int k = 1; k < WR_MB_NPOS; ++k) {
          double y, yaw;
          wr_mb_position((wr_mb_case)c, k, &y, &yaw);
          wr_status sa = wr_load_solve(A, y, yaw), sb = wr_load_solve(B, -y, -yaw);
          structure &= sa == sb;
          if (sa != WR_OK || sb != WR_OK) {
            continue;
          }
          n++;
          const wr_geom_state *ta = wr_load_state(A), *tb = wr_load_state(B);
          wroll = fmax(wroll, fabs(ta->roll + tb->roll) + fabs(ta->delta_r + tb->delta_r) +
                                  fabs(ta->dz - tb->dz));
          for (int sd = 0; sd < 2; ++sd) {
            structure &= wr_load_count(A, sd) == wr_load_count(B, 1 - sd);
            for (int j = 0; j < wr_load_count(A, sd) && j < wr_load_count(B, 1 - sd); ++j) {
              const wr_patch *p = wr_load_patch(A, sd, j), *q = wr_load_patch(B, 1 - sd, j);
              structure &= (p->fn > 0.0) == (q->fn > 0.0);
              const wr_contact_point *ca = &ta->c[sd][j], *cb = &tb->c[1 - sd][j];
              wpos = fmax(wpos, fabs(ca->y_wheel - cb->y_wheel) + fabs(ca->z_wheel - cb->z_wheel) +
                                    fabs(ca->y_rail - cb->y_rail) + fabs(ca->z_rail - cb->z_rail) +
                                    fabs(ca->x - cb->x));
              if (!(p->fn > 0.0) || !(q->fn > 0.0)) {
                continue;
              }
              wfn = fmax(wfn, fabs(p->fn - q->fn) / W);
              warea = fmax(warea, fabs(p->area - q->area) / p->area);
              wab = fmax(wab, fabs(p->a - q->a) / p->a + fabs(p->b - q->b) / p->b);
              wp0 = fmax(wp0, fabs(p->p0 - q->p0) / p->p0);
            }
          }
        }
      }
      char what[200];
      const char *mn = wr_normal_model_name((wr_normal_model)m);
      snprintf(what, sizeof what,
               "%s mirror: same statuses, contact counts and loaded patches "
               "(%d position pairs)",
               mn, n);
      CHECK(what, structure && n == 2 * (WR_MB_NPOS - 1));
      snprintf(what, sizeof what, "%s mirror: max |fn_left(y) - fn_right(-y)| / W", mn);
      CHECK_NEAR(what, wfn, 0.0, 1e-9);
      snprintf(what, sizeof what, "%s mirror: max rel. area difference", mn);
      CHECK_NEAR(what, warea, 0.0, 1e-8);
      snprintf(what, sizeof what, "%s mirror: max rel. a, b difference", mn);
      CHECK_NEAR(what, wab, 0.0, 1e-8);
      snprintf(what, sizeof what, "%s mirror: max rel. p0 difference", mn);
      CHECK_NEAR(what, wp0, 0.0, 1e-8);
      snprintf(what, sizeof what, "%s mirror: contact positions on wheel and rail, lead x [m]", mn);
      CHECK_NEAR(what, wpos, 0.0, 1e-12);
      snprintf(what, sizeof what, "%s mirror: roll and delta_r change sign, dz equal [rad + m]",
               mn);
      CHECK_NEAR(what, wroll, 0.0, 1e-12);
      wr_load_free(A);
      wr_load_free(B);
    }
    wr_geom_free(gp);
    wr_geom_free(gm);
  }

  /* ---- semi-Hertz under strip refinement ----
   * The option is the strip width on wide patches (the library narrows the
   * strips to b/15 on narrow ones, where it has no effect).  Forces are fixed
   * by the statics: they change only with the centroid (1e-5).  Area and p0
   * are integrated strip by strip: the midpoint rule on the semi-axis
   * l(u) ~ sqrt(b - |u|) misses O(du^1.5) at the patch's lateral edges, a
   * relative error ~ (du/b)^1.5: bound the difference to the finest strips
   * by twice that of the coarser width. */
  {
    const double widths[4] = {0.2e-3, 0.1e-3, 0.05e-3, 0.025e-3};
    const int pos[3][2] = {{WR_MB_A11, 3}, {WR_MB_A11, 6}, {WR_MB_A12, 8}};
    for (int ip = 0; ip < 3; ++ip) {
      double y, yaw;
      wr_mb_position((wr_mb_case)pos[ip][0], pos[ip][1], &y, &yaw);
      double fn[4][2], area[4][2], p0[4][2], b[4][2], du[4][2];
      int valid = 1;
      for (int iw = 0; iw < 4; ++iw) {
        wr_geom *gr = new_geom(wheel);
        wr_load *L = new_load(gr, WR_NORMAL_SEMI_HERTZ, W, widths[iw]);
        valid &= wr_load_solve(L, y, yaw) == WR_OK;
        for (int sd = 0; sd < 2; ++sd) {
          const wr_patch *p = wr_load_patch(L, sd, 0);
          const wr_strips *st = wr_load_strips(L, sd, 0);
          /* a patch reaching the end of its strips (WR_EDGE) would be cut */
          valid &= p && st && wr_load_patch_status(L, sd, 0) == WR_OK && st->n < WR_STRIPS_MAX;
          fn[iw][sd] = p ? p->fn : NAN;
          area[iw][sd] = p ? p->area : NAN;
          p0[iw][sd] = p ? p->p0 : NAN;
          b[iw][sd] = p ? p->b : NAN;
          du[iw][sd] = st ? st->du : NAN;
        }
        wr_load_free(L);
        wr_geom_free(gr);
      }
      char what[200];
      snprintf(what, sizeof what,
               "refinement at y = %.1f mm, yaw = %.1f mrad: solved, patches "
               "inside their strips",
               y * 1e3, yaw * 1e3);
      CHECK(what, valid);
      for (int sd = 0; sd < 2; ++sd) {
        double wfn = 0.0, warea = 0.0, wp0 = 0.0;
        for (int iw = 0; iw < 3; ++iw) {
          double bound = 2.0 * pow(du[iw][sd] / b[3][sd], 1.5);
          wfn = fmax(wfn, fabs(fn[iw][sd] - fn[3][sd]) / fn[3][sd]);
          warea = fmax(warea, fabs(area[iw][sd] - area[3][sd]) / area[3][sd] / bound);
          wp0 = fmax(wp0, fabs(p0[iw][sd] - p0[3][sd]) / p0[3][sd] / bound);
        }
        printf("     %s wheel: du %.4f .. %.4f mm, area %.4f .. %.4f mm^2, b %.3f mm\n",
               sd ? "right" : "left", du[0][sd] * 1e3, du[3][sd] * 1e3, area[0][sd] * 1e6,
               area[3][sd] * 1e6, b[3][sd] * 1e3);
        snprintf(what, sizeof what,
                 "  %s wheel: fn converged (statics): max rel. diff to the "
                 "finest",
                 sd ? "right" : "left");
        CHECK_NEAR(what, wfn, 0.0, 1e-5);
        snprintf(what, sizeof what, "  %s wheel: area: max |diff to finest| / (2 (du/b)^1.5 A)",
                 sd ? "right" : "left");
        CHECK_NEAR(what, warea, 0.0, 1.0);
        snprintf(what, sizeof what, "  %s wheel: p0: max |diff to finest| / (2 (du/b)^1.5 p0)",
                 sd ? "right" : "left");
        CHECK_NEAR(what, wp0, 0.0, 1.0);
      }
    }
  }

  /* ---- other loads: the statics are linear in W; equilibrium holds ---- */
  {
    wr_load *L1 = new_load(g, WR_NORMAL_HERTZ, 1e3, 0.0),
            *L20 = new_load(g, WR_NORMAL_HERTZ, W, 0.0);
    double worst = 0.0;
    for (int k = 0; k < WR_MB_NPOS; ++k) {
      double y, yaw;
      wr_mb_position(WR_MB_A12, k, &y, &yaw);
      wr_load_solve(L1, y, yaw);
      wr_load_solve(L20, y, yaw);
      for (int sd = 0; sd < 2; ++sd) {
        double f20 = wr_load_patch(L20, sd, 0)->fn;
        worst = fmax(worst, fabs(20.0 * wr_load_patch(L1, sd, 0)->fn - f20) / f20);
      }
    }
    CHECK_NEAR(
        "Hertz statics: N(1 kN) x 20 = N(20 kN) (linear statics; the vertical-only split "
        "is linear too: d^1.5 ~ W; rounding of pow)",
        worst, 0.0, 1e-11);
    wr_load_free(L1);
    wr_load_free(L20);
    const double loads[2] = {2e3, 100e3};
    for (int il = 0; il < 2; ++il) {
      for (int m = WR_NORMAL_MULTI_HERTZ; m <= WR_NORMAL_SEMI_HERTZ; ++m) {
        wr_load *L = new_load(g, (wr_normal_model)m, loads[il], 0.0);
        double wf = 0.0, wm = 0.0;
        int nok = 0;
        for (int k = 0; k < WR_MB_NPOS; ++k) {
          double y, yaw;
          wr_mb_position(WR_MB_A12, k, &y, &yaw);
          if (wr_load_solve(L, y, yaw) != WR_OK) {
            continue;
          }
          nok++;
          wr_load_info info;
          wr_load_get_info(L, &info);
          resultant R = recompute(L, loads[il]);
          wf = fmax(wf, fabs(R.fz) / loads[il]);
          if (info.balance == WR_LOAD_FULL) {
            wm = fmax(wm, fabs(R.mx) / loads[il]);
          }
        }
        char what[200];
        snprintf(what, sizeof what,
                 "%s at W = %.0f kN, A1.2: solved, max |fz| / W and "
                 "|mx| / (W 1 m) <= 1e-6",
                 wr_normal_model_name((wr_normal_model)m), loads[il] * 1e-3);
        CHECK(what, nok == WR_MB_NPOS && wf <= 1e-6 && wm <= 1e-6);
        wr_load_free(L);
      }
    }
  }

  /* ---- status codes ---- */
  {
    wr_load *L = (wr_load *)&err; /* non-NULL: alloc must set it to NULL on error */
    wr_load_options o;
    wr_load_options_default(&o);
    CHECK("defaults: multi-hertz, 20 kN, tol 1e-9, strips 0.1 mm",
          o.model == WR_NORMAL_MULTI_HERTZ && o.load == 20e3 && o.tol == 1e-9 &&
              o.strip_width == 0.1e-3);
    CHECK_STATUS("alloc: no geometry -> WR_EINVAL", wr_load_alloc(NULL, &mat, &o, &L), WR_EINVAL);
    CHECK("  and *out = NULL", L == NULL);
    CHECK_STATUS("alloc: no material -> WR_EINVAL", wr_load_alloc(g, NULL, &o, &L), WR_EINVAL);
    struct {
      const char *what;
      double *field;
      double value;
    } bad[] = {{"load = 0", &o.load, 0.0},
               {"load < 0", &o.load, -1.0},
               {"load NaN", &o.load, NAN},
               {"load inf", &o.load, INFINITY},
               {"tol = 0", &o.tol, 0.0},
               {"strip_width = 0", &o.strip_width, 0.0},
               {"strip_stop < 0", &o.strip_stop, -1e-3},
               {"strip_half_width NaN", &o.strip_half_width, NAN}};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
      wr_load_options_default(&o);
      *bad[i].field = bad[i].value;
      char what[160];
      snprintf(what, sizeof what, "alloc: %s -> WR_EDOM", bad[i].what);
      CHECK_STATUS(what, wr_load_alloc(g, &mat, &o, &L), WR_EDOM);
    }
    wr_load_options_default(&o);
    o.max_iter = 0;
    CHECK_STATUS("alloc: max_iter = 0 -> WR_EDOM", wr_load_alloc(g, &mat, &o, &L), WR_EDOM);
    wr_load_options_default(&o);
    o.hertz_nstrip = 0;
    CHECK_STATUS("alloc: hertz_nstrip = 0 -> WR_EDOM", wr_load_alloc(g, &mat, &o, &L), WR_EDOM);
    o.hertz_nstrip = WR_STRIPS_MAX + 1;
    CHECK_STATUS("alloc: hertz_nstrip > WR_STRIPS_MAX -> WR_EDOM", wr_load_alloc(g, &mat, &o, &L),
                 WR_EDOM);
    wr_load_options_default(&o);
    wr_material bad_mat;
    wr_material_init(&bad_mat, -1.0, 0.28); /* NaN fields */
    CHECK_STATUS("alloc: material with NaN E* -> WR_EDOM", wr_load_alloc(g, &bad_mat, &o, &L),
                 WR_EDOM);
    o.model = WR_NORMAL_EXACT;
    o.exact_element = 0.0;
    CHECK_STATUS("alloc: exact model with element size 0 -> WR_EDOM",
                 wr_load_alloc(g, &mat, &o, &L), WR_EDOM);
    o.exact_element = NAN;
    CHECK_STATUS("alloc: exact model with element size NaN -> WR_EDOM",
                 wr_load_alloc(g, &mat, &o, &L), WR_EDOM);
    o.model = WR_NORMAL_MULTI_HERTZ;
    o.model = (wr_normal_model)42;
    CHECK_STATUS("alloc: unknown model -> WR_EUNSUP", wr_load_alloc(g, &mat, &o, &L), WR_EUNSUP);
    wr_load_free(NULL); /* no-op */

    for (int m = 0; m < NMODEL; ++m) {
      L = new_load(g, (wr_normal_model)m, W, 0.0);
      char what[200];
      const char *mn = wr_normal_model_name((wr_normal_model)m);
      snprintf(what, sizeof what, "%s: y NaN -> WR_EDOM", mn);
      CHECK_STATUS(what, wr_load_solve(L, NAN, 0.0), WR_EDOM);
      wr_load_info info;
      wr_load_get_info(L, &info);
      snprintf(what, sizeof what, "%s:   and NaN roll and residuals, no contacts, no patch", mn);
      CHECK(what, isnan(wr_load_state(L)->roll) && isnan(info.fz_residual) &&
                      wr_load_count(L, WR_LEFT) == 0 && wr_load_patch(L, WR_RIGHT, 0) == NULL);
      snprintf(what, sizeof what, "%s: yaw 0.5 rad -> WR_EDOM", mn);
      CHECK_STATUS(what, wr_load_solve(L, 0.0, 0.5), WR_EDOM);
      snprintf(what, sizeof what, "%s: wheelset 150 mm off the track centre -> WR_NOCONTACT", mn);
      CHECK_STATUS(what, wr_load_solve(L, 0.15, 0.0), WR_NOCONTACT);
      snprintf(what, sizeof what, "%s:   and no contact points", mn);
      CHECK(what, wr_load_count(L, WR_LEFT) == 0 && wr_load_count(L, WR_RIGHT) == 0);
      CHECK_STATUS("a good position again", wr_load_solve(L, 0.002, 0.0), WR_OK);
      snprintf(what, sizeof what,
               "%s: accessors out of range: NULL patch/strips, WR_EDOM status, "
               "0 contacts",
               mn);
      CHECK(what, wr_load_patch(L, 2, 0) == NULL && wr_load_patch(L, WR_LEFT, -1) == NULL &&
                      wr_load_patch(L, WR_LEFT, wr_load_count(L, WR_LEFT)) == NULL &&
                      wr_load_strips(L, -1, 0) == NULL && wr_load_count(L, 5) == 0 &&
                      wr_load_patch_status(L, 3, 0) == WR_EDOM &&
                      wr_load_patch_status(L, WR_LEFT, 99) == WR_EDOM);
      snprintf(what, sizeof what, "%s: strips only for the strip models", mn);
      CHECK(what, (wr_load_strips(L, WR_LEFT, 0) != NULL) == (m >= WR_NORMAL_SEMI_HERTZ));
      wr_load_free(L);
    }
    /* WR_ENOCONV: one Newton step cannot reach 1e-9 W */
    for (int m = WR_NORMAL_MULTI_HERTZ; m < NMODEL; ++m) {
      wr_load_options_default(&o);
      o.model = (wr_normal_model)m;
      o.max_iter = 1;
      wr_load_alloc(g, &mat, &o, &L);
      char what[160];
      snprintf(what, sizeof what, "%s: max_iter = 1 -> WR_ENOCONV",
               wr_normal_model_name((wr_normal_model)m));
      CHECK_STATUS(what, wr_load_solve(L, 0.003, 0.0), WR_ENOCONV);
      wr_load_free(L);
    }
    /* WR_EDGE: a wheel profile cut at y_w = 4 mm, contact on its last segment
     * when the wheelset is displaced to the left; the result stays valid */
    {
      size_t n = wr_profile_npoints(wheel), m = 0;
      const double *py = wr_profile_ydata(wheel), *pz = wr_profile_zdata(wheel);
      double *cy = malloc(n * sizeof *cy), *cz = malloc(n * sizeof *cz);
      for (size_t i = 0; i < n; ++i) {
        if (py[i] <= 4e-3) {
          cy[m] = py[i];
          cz[m++] = pz[i];
        }
      }
      wr_profile *cut = NULL;
      CHECK_STATUS(
          "wheel cut at y_w = 4 mm",
          wr_profile_from_points(WR_PROFILE_WHEEL, cy, cz, m, NULL, NULL, NULL, &cut, &err), WR_OK);
      free(cy);
      free(cz);
      if (cut) {
        wr_geom *gc = new_geom(cut);
        for (int mm = WR_NORMAL_HERTZ; mm <= WR_NORMAL_MULTI_HERTZ; ++mm) {
          L = new_load(gc, (wr_normal_model)mm, W, 0.0);
          char what[200];
          const char *mn = wr_normal_model_name((wr_normal_model)mm);
          snprintf(what, sizeof what, "%s, cut wheel, y = -1 mm: WR_EDGE (signal)", mn);
          CHECK_STATUS(what, wr_load_solve(L, -1e-3, 0.0), WR_EDGE);
          resultant R = recompute(L, W);
          snprintf(what, sizeof what, "%s, cut wheel:   result valid: |fz| / W, |mx| / (W 1 m)",
                   mn);
          CHECK_NEAR(what, fmax(fabs(R.fz), fabs(R.mx)) / W, 0.0, 1e-6);
          wr_load_free(L);
        }
        wr_geom_free(gc);
        wr_profile_free(cut);
      }
    }
  }

  wr_geom_free(g);
  wr_profile_free(wheel);
  wr_profile_free(rail);
  return wr_test_done();
}
