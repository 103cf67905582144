/* test_normal.c -- the entry points wr_normal_solve / wr_normal_solve_force
 * (wheelrail/normal.h) for the three strip models.
 *  - Hertz through strips: A = ax[iref], B from the second difference of h
 *    (exact for a quadratic gap), approach -h[iref]: equals wr_hertz_solve_approach
 *    to 1e-12; the patch is an ellipse of hertz_nstrip strips.
 *  - dispatch equals the direct model calls (bit for bit).
 *  - prescribed force for each model: |fn - target| <= 1e-10 target (the
 *    option's tolerance), consistent shift/approach; the Hertz model's shift
 *    gives back the Hertz approach.
 *  - a realistic conformal (flange-root-like) gap: two circular arcs of nearly
 *    equal radii, the models give a wide, continuous, non-Hertzian patch.
 *  - equivalent ellipse definition; every status code of the entry points. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gaps.h"
#include "testutil.h"
#include "wheelrail/hertz.h"
#include "wheelrail/normal.h"

/* lateral gap between a rail arc of radius Rr and a wheel arc of radius Rw > Rr
 * (conformal, flange-root-like), exact circles: h = Rw - sqrt(Rw^2 - u^2) -
 * (Rr - sqrt(Rr^2 - u^2)) < 0 curvature difference, minimum at u = 0. */
static void gap_conformal(wr_strips *g, int n, double du, double delta, double Rr, double Rw,
                          double A) {
  g->n = n;
  g->du = du;
  g->iref = n / 2;
  for (int j = 0; j < n; ++j) {
    double u = (j - 0.5 * (n - 1)) * du;
    g->u[j] = u;
    g->h[j] = -delta + (Rr - sqrt(Rr * Rr - u * u)) - (Rw - sqrt(Rw * Rw - u * u));
    g->ax[j] = A;
    g->xc[j] = 0.0;
    g->r[j] = 0.46;
    g->ang[j] = 0.0;
  }
}

/* The storage of strips and patches (wheelrail/contact.h): init, deep copy,
 * clear, and their error paths. */
static void storage(void) {
  enum { CAP = 6 };
  double sb[WR_STRIPS_BUFLEN(CAP)], sb2[WR_STRIPS_BUFLEN(CAP)], pb[WR_PATCH_BUFLEN(CAP)],
      pb2[WR_PATCH_BUFLEN(CAP)], small[WR_PATCH_BUFLEN(2)];
  wr_strips a, b;
  wr_patch p, q, r;
  CHECK_STATUS("strips init", wr_strips_init(&a, CAP, sb), WR_OK);
  CHECK("... arrays laid out in the buffer, n = 0",
        a.cap == CAP && a.n == 0 && a.u == sb && a.wslope == sb + 6 * CAP);
  CHECK_STATUS("strips init NULL buffer -> WR_EINVAL", wr_strips_init(&b, CAP, NULL), WR_EINVAL);
  CHECK_STATUS("strips init NULL -> WR_EINVAL", wr_strips_init(NULL, CAP, sb2), WR_EINVAL);
  CHECK_STATUS("strips init cap 0 -> WR_EDOM", wr_strips_init(&b, 0, sb2), WR_EDOM);
  CHECK("... no storage", b.cap == 0 && b.u == NULL);
  wr_strips_init(&b, CAP, sb2);
  gap_poly(&a, CAP, 1e-3, 0.0, 1e-4, 1.0, 2.0, 0.0);
  for (int j = 0; j < CAP; ++j) {
    a.wslope[j] = 0.1 * j;
  }
  CHECK_STATUS("strips copy", wr_strips_copy(&b, &a), WR_OK);
  int same = b.n == a.n && b.du == a.du && b.iref == a.iref && b.u != a.u;
  for (int j = 0; j < CAP; ++j) {
    same = same && b.u[j] == a.u[j] && b.h[j] == a.h[j] && b.ax[j] == a.ax[j] &&
           b.xc[j] == a.xc[j] && b.r[j] == a.r[j] && b.ang[j] == a.ang[j] &&
           b.wslope[j] == a.wslope[j];
  }
  b.h[0] = 1.0;
  CHECK("... deep: every field equal, own arrays (a change to the copy stays there)",
        same && a.h[0] != 1.0);
  CHECK_STATUS("strips copy onto itself", wr_strips_copy(&a, &a), WR_OK);
  CHECK_STATUS("strips copy NULL -> WR_EINVAL", wr_strips_copy(&b, NULL), WR_EINVAL);
  wr_strips c;
  wr_strips_init(&c, 2, small);
  CHECK_STATUS("strips copy into a smaller capacity -> WR_ERANGE", wr_strips_copy(&c, &a),
               WR_ERANGE);
  CHECK("... destination unchanged", c.n == 0);

  CHECK_STATUS("patch init", wr_patch_init(&p, CAP, pb), WR_OK);
  CHECK("... empty patch", p.cap == CAP && p.nstrip == 0 && p.fn == 0.0 && p.pm == pb + 3 * CAP);
  CHECK_STATUS("patch init NULL buffer -> WR_EINVAL", wr_patch_init(&q, CAP, NULL), WR_EINVAL);
  CHECK_STATUS("patch init NULL -> WR_EINVAL", wr_patch_init(NULL, CAP, pb2), WR_EINVAL);
  CHECK_STATUS("patch init cap -1 -> WR_EDOM", wr_patch_init(&q, -1, pb2), WR_EDOM);
  wr_patch_init(&q, CAP, pb2);
  wr_patch_init(&r, 2, small);
  wr_material mat;
  wr_material_init(&mat, 2.1e11, 0.28);
  CHECK_STATUS("semi-Hertz patch of 6 strips", wr_normal_semi_hertz(&a, 0.0, mat.estar, NULL, &p),
               WR_EDGE);
  CHECK_STATUS("patch copy", wr_patch_copy(&q, &p), WR_OK);
  same = q.fn == p.fn && q.a == p.a && q.stiffness == p.stiffness && q.u_c == p.u_c &&
         q.nstrip == p.nstrip && q.cap == CAP && q.u == pb2;
  for (int j = 0; j < p.nstrip; ++j) {
    same =
        same && q.u[j] == p.u[j] && q.xl[j] == p.xl[j] && q.xr[j] == p.xr[j] && q.pm[j] == p.pm[j];
  }
  CHECK("... deep: scalars and strips equal, own storage kept", same);
  CHECK_STATUS("patch copy onto itself", wr_patch_copy(&p, &p), WR_OK);
  CHECK_STATUS("patch copy NULL -> WR_EINVAL", wr_patch_copy(NULL, &p), WR_EINVAL);
  CHECK_STATUS("patch copy into capacity 2 -> WR_ERANGE", wr_patch_copy(&r, &p), WR_ERANGE);
  CHECK("... destination unchanged", r.nstrip == 0 && r.fn == 0.0);
  CHECK_STATUS("semi-Hertz into capacity 2 < 6 strips -> WR_ERANGE",
               wr_normal_semi_hertz(&a, 0.0, mat.estar, NULL, &r), WR_ERANGE);
  CHECK("... patch NaN", isnan(r.fn) && r.nstrip == 0);
  CHECK_STATUS("Kik-Piotrowski into capacity 2 -> WR_ERANGE",
               wr_normal_kik_piotrowski(&a, 0.0, mat.estar, 0.55, &r), WR_ERANGE);
  CHECK_STATUS("Hertz into capacity 2 -> WR_ERANGE",
               wr_normal_hertz(&a, 0.0, mat.estar, 2, NULL, &r), WR_ERANGE);
  wr_patch_clear(&q);
  CHECK("clear: empty, storage kept", q.nstrip == 0 && q.fn == 0.0 && q.cap == CAP && q.u == pb2);
}

int main(void) {
  storage();
  /* the strips and patches, with heap storage of their own */
  wr_strips s;
  wr_patch p, q;
  double *store[] = {wr_test_strips_storage(&s, WR_STRIPS_MAX),
                     wr_test_patch_storage(&p, WR_STRIPS_MAX),
                     wr_test_patch_storage(&q, WR_STRIPS_MAX)};
  wr_material mat;
  wr_material_init(&mat, 2.1e11, 0.28);
  const double A = 0.5 / 0.46, delta = 1e-4;
  wr_normal_options opt;
  wr_normal_options_default(&opt);
  CHECK("defaults: semi-hertz, eps 0.55, 64 Hertz strips",
        opt.model == WR_NORMAL_SEMI_HERTZ && opt.kp_epsilon == 0.55 && opt.hertz_nstrip == 64);

  /* --- Hertz through strips --- */
  {
    double B = gap_B_for_ratio(A, 0.6);
    gap_poly(&s, 101, gap_du(101, delta, B, 1.2), 0.0, delta, A, B, 0.0);
    opt.model = WR_NORMAL_HERTZ;
    CHECK_STATUS("hertz via wr_normal_solve", wr_normal_solve(&s, &mat, &opt, &p), WR_OK);
    wr_hertz h;
    wr_hertz_solve_approach(A, B, delta, mat.estar, &h);
    CHECK_REL("hertz via strips: fn = wr_hertz_solve_approach (B by second difference)", p.fn, h.fn,
              1e-9);
    CHECK_REL("hertz via strips: a", p.a, h.a, 1e-9);
    CHECK_REL("hertz via strips: b", p.b, h.b, 1e-9);
    CHECK("hertz via strips: elliptic, 64 strips", p.elliptic == 1 && p.nstrip == 64);
    double shift;
    CHECK_STATUS("hertz, prescribed force",
                 wr_normal_solve_force(&s, &mat, &opt, 2.0 * h.fn, &p, &shift), WR_OK);
    CHECK_REL("hertz force: fn", p.fn, 2.0 * h.fn, 1e-13);
    CHECK_REL("hertz force: shift = approach(2 fn) - delta = (2^(2/3) - 1) delta", shift,
              (pow(2.0, 2.0 / 3.0) - 1.0) * delta, 1e-10);
  }

  /* --- dispatch and prescribed force per model --- */
  {
    double B = gap_B_for_ratio(A, 1.7);
    gap_poly(&s, 151, gap_du(151, delta, B, 1.6), 0.0, delta, A, B, 1e4);
    const wr_normal_model models[3] = {WR_NORMAL_HERTZ, WR_NORMAL_SEMI_HERTZ,
                                       WR_NORMAL_KIK_PIOTROWSKI};
    for (int k = 0; k < 3; ++k) {
      opt.model = models[k];
      const char *name = wr_normal_model_name(models[k]);
      char what[160];
      wr_normal_solve(&s, &mat, &opt, &p);
      if (models[k] == WR_NORMAL_SEMI_HERTZ) {
        wr_normal_semi_hertz(&s, 0.0, mat.estar, NULL, &q);
      } else if (models[k] == WR_NORMAL_KIK_PIOTROWSKI) {
        wr_normal_kik_piotrowski(&s, 0.0, mat.estar, 0.55, &q);
      } else {
        wr_normal_hertz(&s, 0.0, mat.estar, 64, NULL, &q);
      }
      snprintf(what, sizeof what, "%s: dispatch = direct call", name);
      CHECK(what, p.fn == q.fn && p.area == q.area && memcmp(p.pm, q.pm, sizeof(double) * 64) == 0);
      const double targets[3] = {5e3, 40e3, 150e3};
      for (int t = 0; t < 3; ++t) {
        double shift;
        wr_status st = wr_normal_solve_force(&s, &mat, &opt, targets[t], &p, &shift);
        snprintf(what, sizeof what, "%s: prescribed fn = %.0f N solved", name, targets[t]);
        CHECK(what, st == WR_OK || st == WR_EDGE);
        snprintf(what, sizeof what, "%s: |fn - %.0f| <= 1e-10 fn", name, targets[t]);
        CHECK_REL(what, p.fn, targets[t], 1.01e-10);
        if (models[k] != WR_NORMAL_HERTZ) {
          snprintf(what, sizeof what, "%s: approach = shift - min h", name);
          CHECK_REL(what, p.delta, shift + delta, 1e-9);
        }
      }
    }
    /* a caller-owned shape cache changes nothing but the time */
    opt.model = WR_NORMAL_SEMI_HERTZ;
    wr_hertz_shape cache;
    wr_hertz_shape_invalidate(&cache);
    wr_normal_solve(&s, &mat, &opt, &q);
    opt.cache = &cache;
    wr_normal_solve(&s, &mat, &opt, &p);
    CHECK_REL("semi-hertz with a shape cache: same fn (1e-13)", p.fn, q.fn, 1e-13);
    wr_normal_solve(&s, &mat, &opt, &p);
    CHECK("semi-hertz, cache hit: identical fn", p.fn == q.fn || fabs(p.fn / q.fn - 1.0) < 1e-13);
    double shift;
    CHECK_STATUS("semi-hertz force with the cache",
                 wr_normal_solve_force(&s, &mat, &opt, 3e4, &p, &shift), WR_OK);
    CHECK_REL("... fn", p.fn, 3e4, 1.01e-10);
    opt.cache = NULL;
    CHECK_STATUS("fn = 0 -> WR_NOCONTACT", wr_normal_solve_force(&s, &mat, &opt, 0.0, &p, &shift),
                 WR_NOCONTACT);
    CHECK("... empty patch at the first touch", p.fn == 0.0 && fabs(shift + delta) < 1e-18);
  }

  /* --- prescribed force over ten decades, strips not centred on the minimum --- */
  {
    double B = gap_B_for_ratio(A, 0.6);
    gap_poly(&s, 150, gap_du(150, delta, B, 1.3), 0.31 * gap_du(150, delta, B, 1.3), delta, A, B,
             3e3);
    const wr_normal_model models[2] = {WR_NORMAL_SEMI_HERTZ, WR_NORMAL_KIK_PIOTROWSKI};
    for (int k = 0; k < 2; ++k) {
      opt.model = models[k];
      int ok = 1;
      /* KP: at the entry of the first strip fn rises like 1/ln(du/l) (the elastic
       * integral of a sliver of half length l vanishes like l^2 ln(du/l)), so
       * forces below that step (~5 mN here) are not reachable: WR_ENOCONV */
      double F0 = models[k] == WR_NORMAL_KIK_PIOTROWSKI ? 0.1 : 1e-3;
      for (double F = F0; F < 2e7; F *= 10.0) {
        double shift;
        wr_status st = wr_normal_solve_force(&s, &mat, &opt, F, &p, &shift);
        int good = (st == WR_OK || (st == WR_EDGE && F >= 1e6)) && fabs(p.fn - F) <= 1.01e-10 * F;
        if (!good) {
          printf("   %s: F = %g N: status %d, fn %.10g\n", wr_normal_model_name(models[k]), F, st,
                 p.fn);
        }
        ok = ok && good;
      }
      char what[160];
      snprintf(what, sizeof what,
               "%s: prescribed force %g N .. 10 MN solved to 1e-10 (WR_EDGE only above 1 MN)",
               wr_normal_model_name(models[k]), F0);
      CHECK(what, ok);
    }
    double shift;
    CHECK_STATUS("kik-piotrowski: 1 mN below the first strip's entry step -> WR_ENOCONV",
                 wr_normal_solve_force(&s, &mat, &opt, 1e-3, &p, &shift), WR_ENOCONV);
  }

  /* --- conformal, flange-root-like gap --- */
  {
    /* rail gauge corner R 13 mm against a worn wheel flange root R 14 mm */
    double Rr = 13e-3, Rw = 14e-3;
    int n = 201;
    gap_conformal(&s, n, 20e-3 / n, 0.0, Rr, Rw, A);
    const wr_normal_model models[2] = {WR_NORMAL_SEMI_HERTZ, WR_NORMAL_KIK_PIOTROWSKI};
    for (int k = 0; k < 2; ++k) {
      opt.model = models[k];
      double prev = 0.0, prevb = 0.0;
      int ok = 1;
      for (int t = 1; t <= 10; ++t) {
        double shift;
        wr_status st = wr_normal_solve_force(&s, &mat, &opt, 5e3 * t, &p, &shift);
        ok = ok && (st == WR_OK) && p.b > prevb && p.area > prev;
        prev = p.area;
        prevb = p.b;
      }
      wr_hertz h;
      /* Hertz with the local curvature difference (1/Rr - 1/Rw)/2 at 50 kN */
      wr_hertz_solve(A, 0.5 * (1.0 / Rr - 1.0 / Rw), 50e3, mat.estar, &h);
      printf(
          "   %s, conformal R13/R14 at 50 kN: area %.2f mm^2 (Hertz %.2f), a %.2f b %.2f mm (Hertz "
          "%.2f %.2f), p0 %.0f MPa (Hertz %.0f)\n",
          wr_normal_model_name(models[k]), p.area * 1e6, h.area * 1e6, p.a * 1e3, p.b * 1e3,
          h.a * 1e3, h.b * 1e3, p.p0 * 1e-6, h.p0 * 1e-6);
      char what[160];
      snprintf(what, sizeof what, "%s conformal: 5..50 kN solved, width and area grow",
               wr_normal_model_name(models[k]));
      CHECK(what, ok);
      snprintf(
          what, sizeof what,
          "%s conformal: within 15 %% of Hertz's area (the gap is nearly quadratic over the patch)",
          wr_normal_model_name(models[k]));
      CHECK_REL(what, p.area, h.area, 0.15);
    }
  }

  /* --- equivalent ellipse --- */
  {
    double ae, be;
    double B = gap_B_for_ratio(A, 0.5);
    gap_poly(&s, 101, gap_du(101, delta, B, 1.2), 0.0, delta, A, B, 0.0);
    opt.model = WR_NORMAL_HERTZ;
    wr_normal_solve(&s, &mat, &opt, &p);
    CHECK_STATUS("equivalent ellipse of a Hertz patch", wr_patch_equivalent_ellipse(&p, &ae, &be),
                 WR_OK);
    CHECK("... is the patch's a, b", ae == p.a && be == p.b);
    opt.model = WR_NORMAL_KIK_PIOTROWSKI;
    wr_normal_solve(&s, &mat, &opt, &p);
    wr_patch_equivalent_ellipse(&p, &ae, &be);
    CHECK_REL("KP equivalent ellipse: pi a_e b_e = area", 3.14159265358979323846 * ae * be, p.area,
              1e-12);
    CHECK_REL("KP equivalent ellipse: a_e/b_e = a/b", ae / be, p.a / p.b, 1e-12);
    q.area = 0.0;
    q.a = q.b = 0.0;
    CHECK_STATUS("equivalent ellipse of an empty patch -> WR_EDOM",
                 wr_patch_equivalent_ellipse(&q, &ae, &be), WR_EDOM);
  }

  /* --- status codes of the entry points --- */
  {
    double B = A, shift;
    gap_poly(&s, 51, gap_du(51, delta, B, 1.2), 0.0, delta, A, B, 0.0);
    wr_normal_options_default(&opt);
    CHECK_STATUS("NULL strips -> WR_EINVAL", wr_normal_solve(NULL, &mat, &opt, &p), WR_EINVAL);
    CHECK_STATUS("NULL material (force) -> WR_EINVAL",
                 wr_normal_solve_force(&s, NULL, &opt, 1.0, &p, NULL), WR_EINVAL);
    opt.kp_epsilon = 0.0;
    CHECK_STATUS("eps = 0 option -> WR_EINVAL", wr_normal_solve(&s, &mat, &opt, &p), WR_EINVAL);
    CHECK("... patch NaN", isnan(p.fn));
    wr_normal_options_default(&opt);
    opt.model = (wr_normal_model)99;
    CHECK_STATUS("unknown model -> WR_EINVAL", wr_normal_solve(&s, &mat, &opt, &p), WR_EINVAL);
    opt.model = WR_NORMAL_EXACT;
    CHECK_STATUS("exact model here -> WR_EUNSUP", wr_normal_solve(&s, &mat, &opt, &p), WR_EUNSUP);
    opt.model = WR_NORMAL_MULTI_HERTZ;
    CHECK_STATUS("multi-hertz here -> WR_EUNSUP", wr_normal_solve(&s, &mat, &opt, &p), WR_EUNSUP);
    wr_normal_options_default(&opt);
    CHECK_STATUS("opt NULL takes the defaults", wr_normal_solve(&s, &mat, NULL, &p), WR_OK);
    CHECK_STATUS("fn < 0 -> WR_EDOM", wr_normal_solve_force(&s, &mat, &opt, -1.0, &p, &shift),
                 WR_EDOM);
    CHECK("... shift NaN", isnan(shift));
    CHECK_STATUS("fn = inf -> WR_EDOM", wr_normal_solve_force(&s, &mat, &opt, INFINITY, &p, &shift),
                 WR_EDOM);
    opt.max_iter = 1;
    CHECK_STATUS("max_iter = 1 -> WR_ENOCONV",
                 wr_normal_solve_force(&s, &mat, &opt, 3e4, &p, &shift), WR_ENOCONV);
    wr_normal_options_default(&opt);
    s.du = -1.0;
    CHECK_STATUS("du < 0 -> WR_EDOM", wr_normal_solve(&s, &mat, &opt, &p), WR_EDOM);
    s.n = 2;
    s.du = 1e-4;
    s.iref = 1;
    opt.model = WR_NORMAL_HERTZ;
    CHECK_STATUS("hertz with 2 strips -> WR_EDOM", wr_normal_solve(&s, &mat, &opt, &p), WR_EDOM);
    gap_conformal(&s, 51, 10e-3 / 51, 1e-5, 14e-3, 13e-3,
                  A); /* rail flatter than the wheel hollow */
    CHECK_STATUS("hertz on a conformal gap (B < 0 at iref) -> WR_ENOTHERTZ",
                 wr_normal_solve(&s, &mat, &opt, &p), WR_ENOTHERTZ);
    gap_poly(&s, 51, 1e-4, 0.0, delta, 1e-150, 1e150 * 0 + 1.0, 0.0);
    CHECK_STATUS("hertz with B/A = 1e150 -> WR_ERANGE", wr_normal_solve(&s, &mat, &opt, &p),
                 WR_ERANGE);
    gap_poly(&s, 51, 1e-4, 0.0, -delta, A, B, 0.0);
    CHECK_STATUS("hertz, gap positive at iref -> WR_NOCONTACT", wr_normal_solve(&s, &mat, &opt, &p),
                 WR_NOCONTACT);
    opt.model = WR_NORMAL_KIK_PIOTROWSKI;
    CHECK_STATUS("KP, gap positive -> WR_NOCONTACT", wr_normal_solve(&s, &mat, &opt, &p),
                 WR_NOCONTACT);
    gap_poly(&s, 51, gap_du(51, delta, B, 0.5), 0.0, delta, A, B, 0.0);
    CHECK_STATUS("KP, strips too narrow -> WR_EDGE", wr_normal_solve(&s, &mat, &opt, &p), WR_EDGE);
    gap_poly(&s, 51, gap_du(51, delta, B, 1.2), 0.0, delta, A, B, 0.0);
    s.ax[25] = 0.0;
    CHECK_STATUS("KP, ax = 0 in contact -> WR_ENOTHERTZ", wr_normal_solve(&s, &mat, &opt, &p),
                 WR_ENOTHERTZ);
    CHECK_STATUS("KP force, ax = 0 in contact -> WR_ENOTHERTZ",
                 wr_normal_solve_force(&s, &mat, &opt, 1e4, &p, &shift), WR_ENOTHERTZ);
  }
  for (size_t i = 0; i < sizeof store / sizeof store[0]; ++i) {
    free(store[i]);
  }
  return wr_test_done();
}
