/* test_dispatch.c -- the common model dispatch wr_creep_forces().
 *  - Names: print/parse round trip for every model; unknown name WR_EINVAL.
 *  - Each model through the dispatch = the direct call (exactly).
 *  - Every model recovers Kalker's linear law at small creepage (pure xi,
 *    pure eta, pure phi): linear exact; JV/SHE 1e-5 (x/3 at x ~ 3e-5);
 *    Polach 1e-6 (O(e^2)); FASTSIM midpoint 200 x 200 1e-4 (rim quadrature);
 *    the table (FASTSIM midpoint 100 x 100 source) 1e-3 (its source's grid).
 *  - Every model saturates at mu N for large creepage (xi = 0.1): JV, SHE
 *    exact; Polach 1e-4 (O(1/e)); FASTSIM and table 2e-3 (quadrature of the
 *    traction bound on the grid).
 *  - Non-elliptic patch: closed-form laws use the equivalent ellipse,
 *    FASTSIM goes strip-wise.
 *  - Statuses: WR_EUNSUP (exact), WR_EINVAL (NULL, unknown model, table
 *    model without table), and a model's own status passed on. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "testutil.h"
#include "wheelrail/creep.h"
#include "wheelrail/creeptable.h"
#include "wheelrail/fastsim.h"
#include "wheelrail/normal.h"

static const double PI = 3.14159265358979323846;

/* A Hertzian patch of ny <= p->cap strips. */
static void hertz_patch(double a, double b, double fn, int ny, wr_patch *p) {
  wr_patch_clear(p);
  p->fn = fn;
  p->a = a;
  p->b = b;
  p->area = PI * a * b;
  p->p0 = 1.5 * fn / p->area;
  p->elliptic = 1;
  p->nstrip = ny;
  p->du = 2 * b / ny;
  for (int j = 0; j < ny; ++j) {
    double u = -b + (j + 0.5) * p->du, w = 1 - u * u / (b * b);
    p->u[j] = u;
    p->xl[j] = -a * sqrt(w);
    p->xr[j] = a * sqrt(w);
    p->pm[j] = p->p0 * sqrt(w);
  }
}

int main(void) {
  char what[200];
  wr_material m;
  wr_material_init(&m, 2.1e11, 0.28);
  const double a = 6e-3, b = 4.5e-3, fn = 8e4, mu = 0.3;
  enum { NS = 40 }; /* strips of the patches (their storage: ours, on the stack) */
  double pb[WR_PATCH_BUFLEN(NS)], qb[WR_PATCH_BUFLEN(NS)], pwb[WR_PATCH_BUFLEN(NS)];
  wr_patch p, q, pw;
  wr_patch_init(&p, NS, pb);
  wr_patch_init(&q, NS, qb);
  wr_patch_init(&pw, NS, pwb);
  hertz_patch(a, b, fn, NS, &p);

  /* ---- names ---- */
  int rt = 1;
  for (int i = 0; i < WR_CREEP_NMODELS; ++i) {
    wr_creep_model mm;
    rt &=
        wr_creep_model_parse(wr_creep_model_name((wr_creep_model)i), &mm) == WR_OK && (int)mm == i;
  }
  CHECK("model names: print/parse round trip for all 7 models", rt);
  wr_creep_model mm;
  CHECK_STATUS("parse 'kalker' -> WR_EINVAL", wr_creep_model_parse("kalker", &mm), WR_EINVAL);
  CHECK_STATUS("parse NULL -> WR_EINVAL", wr_creep_model_parse(NULL, &mm), WR_EINVAL);
  CHECK("name of an unknown model is 'unknown'",
        strcmp(wr_creep_model_name((wr_creep_model)42), "unknown") == 0);
  CHECK("name of JV",
        strcmp(wr_creep_model_name(WR_CREEP_JOHNSON_VERMEULEN), "johnson-vermeulen") == 0);

  /* ---- a table for the table model ---- */
  wr_fastsim_opts fo_fine;
  wr_fastsim_opts_init(&fo_fine);
  fo_fine.scheme = WR_FASTSIM_MIDPOINT;
  fo_fine.nx = fo_fine.ny = 100;
  wr_creeptable_spec sp;
  wr_creeptable_spec_init(&sp, m.nu);
  sp.n_ratio = 5;
  sp.ratio_min = 1.0;
  sp.ratio_max = 1.6;
  sp.n_r = 9;
  sp.n_alpha = 5;
  sp.n_beta = 9;
  wr_creeptable *tab = NULL;
  CHECK_STATUS("build a small table (a/b 1 .. 1.6, FASTSIM 100 x 100 midpoint)",
               wr_creeptable_build(&sp, wr_creeptable_fastsim_source, &fo_fine, &tab, NULL), WR_OK);

  /* ---- dispatch = direct call ---- */
  wr_creepage c = {4e-4, -2e-4, 0.6, 2.0};
  wr_creep_opts o;
  wr_creep_force f, g;
  int same = 1;
  for (int i = 0; i < WR_CREEP_NMODELS - 1; ++i) {
    wr_creep_opts_init(&o, (wr_creep_model)i);
    o.table = tab;
    wr_creep_forces(&o, &p, &m, mu, &c, &f);
    switch (i) {
      case WR_CREEP_LINEAR:
        wr_creep_linear(a, b, &m, &c, &g);
        break;
      case WR_CREEP_JOHNSON_VERMEULEN:
        wr_creep_jv(a, b, fn, &m, mu, &c, &g);
        break;
      case WR_CREEP_SHEN_HEDRICK_ELKINS:
        wr_creep_she(a, b, fn, &m, mu, &c, &g);
        break;
      case WR_CREEP_POLACH:
        wr_creep_polach(a, b, fn, &m, &o.polach, mu, &c, &g);
        break;
      case WR_CREEP_FASTSIM:
        wr_fastsim_solve(NULL, a, b, fn, &m, mu, &c, NULL, &g);
        break;
      default:
        wr_creeptable_eval(tab, a, b, fn, &m, mu, &c, &g);
        break;
    }
    same &= f.fx == g.fx && f.fy == g.fy && f.mz == g.mz;
  }
  CHECK("dispatch = direct call, every model (elliptic patch), exactly", same);

  /* ---- small creepage: linear law; large creepage: mu N ---- */
  const double tol_lin[6] = {0, 1e-5, 1e-5, 1e-6, 1e-4, 1e-3};
  const double tol_sat[6] = {0, 1e-12, 1e-12, 1e-4, 2e-3, 2e-3};
  wr_creepage small[3] = {{1e-8, 0, 0, 2}, {0, 1e-8, 0, 2}, {0, 0, 1e-6, 2}};
  const char *sn[3] = {"xi", "eta", "phi"};
  wr_fastsim_opts fo_lin = fo_fine;
  fo_lin.nx = fo_lin.ny = 200;
  for (int i = 0; i < 6; ++i) {
    wr_creep_opts_init(&o, (wr_creep_model)i);
    o.table = tab;
    o.fastsim = &fo_lin;
    for (int s = 0; s < 3; ++s) {
      if (i == WR_CREEP_JOHNSON_VERMEULEN && s == 2) {
        continue; /* no spin in JV */
      }
      wr_creep_forces(&o, &p, &m, mu, &small[s], &f);
      wr_creep_linear(a, b, &m, &small[s], &g);
      snprintf(what, sizeof what, "%s, small pure %s: = Kalker's linear law (tol %.0e)",
               wr_creep_model_name((wr_creep_model)i), sn[s], tol_lin[i]);
      CHECK_REL(what, s == 0 ? f.fx : f.fy, s == 0 ? g.fx : g.fy, tol_lin[i] + 1e-15);
    }
    if (i == WR_CREEP_LINEAR) {
      continue;
    }
    o.fastsim = &fo_fine;
    wr_creepage big = {0.1, 0, 0, 2};
    wr_creep_forces(&o, &p, &m, mu, &big, &f);
    snprintf(what, sizeof what, "%s, xi = 0.1: |F| = mu N (tol %.0e)",
             wr_creep_model_name((wr_creep_model)i), tol_sat[i]);
    CHECK_NEAR(what, hypot(f.fx, f.fy) / (mu * fn), 1.0, tol_sat[i]);
  }

  /* ---- non-elliptic patch ---- */
  {
    CHECK_STATUS("wr_patch_copy: a patch of its own", wr_patch_copy(&q, &p), WR_OK);
    q.elliptic = 0;
    for (int j = 0; j < q.nstrip; ++j) { /* skew the strips: a non-elliptic patch */
      double sh = 0.3e-3 * q.u[j] / b;
      q.xl[j] += sh;
      q.xr[j] += sh;
    }
    wr_creep_opts_init(&o, WR_CREEP_FASTSIM);
    wr_creep_forces(&o, &q, &m, mu, &c, &f);
    wr_fastsim_strips(NULL, &q, &m, mu, &c, NULL, &g);
    CHECK("non-elliptic patch: FASTSIM goes strip-wise",
          f.fx == g.fx && f.fy == g.fy && f.mz == g.mz);
    q.area = 0.8 * p.area;
    double ae, be;
    CHECK_STATUS("equivalent ellipse", wr_patch_equivalent_ellipse(&q, &ae, &be), WR_OK);
    CHECK_NEAR("equivalent ellipse: same area", PI * ae * be, q.area, 1e-12 * q.area);
    CHECK_NEAR("equivalent ellipse: ratio of the bounding box", ae / be, q.a / q.b, 1e-12);
    wr_creep_opts_init(&o, WR_CREEP_SHEN_HEDRICK_ELKINS);
    wr_creep_forces(&o, &q, &m, mu, &c, &f);
    wr_creep_she(ae, be, q.fn, &m, mu, &c, &g);
    CHECK("non-elliptic patch: SHE on the equivalent ellipse", f.fx == g.fx && f.fy == g.fy);
    wr_patch_equivalent_ellipse(&p, &ae, &be);
    CHECK_NEAR("equivalent ellipse of an ellipse is itself", ae, a, 1e-15);
    CHECK("wr_patch_copy is deep: p's strips unskewed", p.xl[0] == -p.xr[0] && q.xl[0] != p.xl[0]);
    q.area = -1;
    CHECK_STATUS("equivalent ellipse: area < 0 -> WR_EDOM",
                 wr_patch_equivalent_ellipse(&q, &ae, &be), WR_EDOM);
    CHECK_STATUS("dispatch passes the equivalent ellipse's WR_EDOM on",
                 wr_creep_forces(&o, &q, &m, mu, &c, &f), WR_EDOM);
    CHECK_STATUS("equivalent ellipse: NULL -> WR_EINVAL",
                 wr_patch_equivalent_ellipse(NULL, &ae, &be), WR_EINVAL);
  }

  /* ---- statuses ---- */
  wr_creep_opts_init(&o, WR_CREEP_EXACT);
  CHECK_STATUS("exact: WR_EUNSUP for now", wr_creep_forces(&o, &p, &m, mu, &c, &f), WR_EUNSUP);
  CHECK("exact: NaN outputs", isnan(f.fx) && isnan(f.fy) && isnan(f.mz));
  wr_creep_opts_init(&o, WR_CREEP_TABLE);
  CHECK_STATUS("table model without a table -> WR_EINVAL", wr_creep_forces(&o, &p, &m, mu, &c, &f),
               WR_EINVAL);
  o.table = tab;
  hertz_patch(a, 2 * a, fn, NS, &pw); /* a/b = 0.5, outside this table */
  CHECK_STATUS("table model passes the table's WR_ERANGE on",
               wr_creep_forces(&o, &pw, &m, mu, &c, &f), WR_ERANGE);
  wr_creep_opts_init(&o, (wr_creep_model)99);
  CHECK_STATUS("unknown model -> WR_EINVAL", wr_creep_forces(&o, &p, &m, mu, &c, &f), WR_EINVAL);
  wr_creep_opts_init(&o, WR_CREEP_LINEAR);
  CHECK_STATUS("NULL patch -> WR_EINVAL", wr_creep_forces(&o, NULL, &m, mu, &c, &f), WR_EINVAL);
  CHECK_STATUS("NULL opts -> WR_EINVAL", wr_creep_forces(NULL, &p, &m, mu, &c, &f), WR_EINVAL);
  CHECK_STATUS("NULL out -> WR_EINVAL", wr_creep_forces(&o, &p, &m, mu, &c, NULL), WR_EINVAL);
  wr_creep_opts_init(&o, WR_CREEP_POLACH);
  CHECK_STATUS("Polach through the dispatch: mu < 0 -> WR_EDOM",
               wr_creep_forces(&o, &p, &m, -1, &c, &f), WR_EDOM);
  wr_creeptable_free(tab);
  return wr_test_done();
}
