/* test_fastsim.c -- FASTSIM on ellipses and strip-wise on patches.
 *  - [CONTACT] example tractcurv, pure xi (Eurosprinter patch, mu = 0.33): CONTACT's
 *    "original FASTSIM" column on its 48 x 44 grid over 1.1x the patch
 *    (our WR_FASTSIM_RECT, pot = 1.1, parabolic bound): within 2 % of every
 *    figure (the acceptance tolerance against CONTACT's figures; the gap is
 *    printed), gap to the exact
 *    figures printed.
 *  - [CONTACT] example fastsim, eta + phi (a = 8, b = 4 mm): Fy/(mu N) = -0.6118
 *    (parabolic) and -0.6016 (elliptic) at 40 x 40: within 2 % (CONTACT's grid
 *    for this example is not documented; we use Kalker's strips); gap to the
 *    exact -0.6074 and the convergence to 640 x 640 printed.
 *  - Linear limit = Kalker's linear theory (C11, C22, C23 by construction of
 *    the flexibilities): midpoint scheme, 400 x 400 strips: 5e-5 (exact
 *    along x; the strip quadrature across the rim is O(n^-1.5), 3e-6 seen); the error of the
 * original scheme falls at least like 1/n (ratio <= 0.6 per halving; spin: 1/n^2).
 *  - Full slip: |F| = sum of mu pn da over the map (1e-12) and -> mu N.
 *  - A brute-force FASTSIM written here independently (per element, with
 *    branches) against the library, all options: 1e-12 of mu N.
 *  - Strip-wise on a Hertzian patch = elliptic FASTSIM with elliptic bound
 *    (1e-10); on a non-elliptic patch, linear limit against the closed form
 *    of the simplified theory (1e-12), and invariance under a shift of the
 *    origin without spin, mz transported (1e-9).
 *  - Odd symmetry (exact), mirror symmetry (1e-12), map consistency.
 *  - Every status the FASTSIM functions return (WR_ENOMEM not provoked). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "testutil.h"
#include "wheelrail/creep.h"
#include "wheelrail/fastsim.h"

static const double PI = 3.14159265358979323846;

/* ----- brute-force reference: a direct transcription of the algorithm ----- */
static void ref_fastsim(const wr_fastsim_opts *o, double a, double b, double fn,
                        const wr_material *m, double mu, const wr_creepage *c,
                        wr_creep_force *out) {
  wr_kalker_coef k;
  wr_kalker_coef_eval(a, b, m->nu, &k);
  double L1 = 8 * a / (3 * k.c11 * m->G), L2 = 8 * a / (3 * k.c22 * m->G);
  double L3 = PI * a * sqrt(a / b) / (4 * k.c23 * m->G);
  if (o->flex == WR_FASTSIM_FLEX1) {
    double s = sqrt(c->xi * c->xi + c->eta * c->eta + a * b * c->phi * c->phi);
    double L = (L1 * fabs(c->xi) + L2 * fabs(c->eta) + L3 * sqrt(a * b) * fabs(c->phi)) / s;
    L1 = L2 = L3 = L;
  }
  out->fx = out->fy = out->mz = 0;
  for (int j = 0; j < o->ny; ++j) {
    double y, lead, dx, dA;
    int n;
    if (o->layout == WR_FASTSIM_STRIPS) {
      double dy = 2 * b / o->ny;
      y = -b + (j + 0.5) * dy;
      lead = a * sqrt(1 - y * y / (b * b));
      dx = 2 * lead / o->nx;
      n = o->nx;
      dA = dx * dy;
    } else {
      double dy = 2 * o->pot * b / o->ny;
      dx = 2 * o->pot * a / o->nx;
      y = -o->pot * b + (j + 0.5) * dy;
      dA = dx * dy;
      /* elements inside: centre strictly inside the ellipse */
      int first = -1, last = -1;
      for (int i = 0; i < o->nx; ++i) {
        double x = -o->pot * a + (i + 0.5) * dx;
        if (x * x / (a * a) + y * y / (b * b) < 1) {
          if (first < 0) {
            first = i;
          }
          last = i;
        }
      }
      if (first < 0) {
        continue;
      }
      lead = -o->pot * a + (last + 1) * dx;
      n = last - first + 1;
    }
    double px = 0, py = 0;
    for (int i = 0; i < n; ++i) {
      /* slip integrated over the element (original), or from the previous
       * centre to this one (midpoint; the first from the leading edge) */
      double x = lead - (i + 0.5) * dx, h = dx, xs = x;
      if (o->scheme == WR_FASTSIM_MIDPOINT) {
        xs = x + dx / 2;
        if (i == 0) {
          h = dx / 2;
          xs = lead - dx / 4;
        }
      }
      px -= (c->xi / L1 - c->phi * y / L3) * h;
      py -= (c->eta / L2 + c->phi * xs / L3) * h;
      double r2 = x * x / (a * a) + y * y / (b * b), g;
      if (o->bound == WR_FASTSIM_PARABOLIC) {
        g = mu * 2 * fn / (PI * a * b) * (1 - r2);
      } else {
        g = mu * 1.5 * fn / (PI * a * b) * sqrt(1 - r2);
      }
      double p = hypot(px, py);
      if (p > g) {
        px *= g / p;
        py *= g / p;
      }
      out->fx += px * dA;
      out->fy += py * dA;
      out->mz += (x * py - y * px) * dA;
    }
  }
}

/* A Hertzian wr_patch with ny <= p->cap strips (as a normal model would
 * describe it). */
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

static wr_material g_mat;

int main(void) {
  char what[240];
  wr_material_init(&g_mat, 2.0 * 82e9 * 1.28, 0.28); /* G = 82 GPa, nu = 0.28 */
  const wr_material *m = &g_mat;
  wr_fastsim_opts o;
  wr_creep_force f, f2;

  /* ---- [CONTACT] tractcurv: pure longitudinal creepage ---- */
  {
    const double a = 6.304e-3, b = 12.61e-3, N = 106.7e3, mu = 0.33;
    const double xi[10] = {1e-5, 4e-4, 8e-4, 1.2e-3, 1.6e-3, 2.0e-3, 2.4e-3, 2.8e-3, 3.2e-3, 4e-3};
    const double ex[10] = {-0.00702, -0.2588, -0.4742, -0.6482, -0.7831,
                           -0.8816,  -0.9467, -0.9832, -0.9976, -0.9993};
    const double fs[10] = {-0.00713, -0.2577, -0.4653, -0.6281, -0.7521,
                           -0.8433,  -0.9075, -0.9505, -0.9770, -0.9978};
    wr_fastsim_opts_init(&o);
    o.layout = WR_FASTSIM_RECT;
    o.pot = 1.1;
    o.nx = 48;
    o.ny = 44;
    o.bound = WR_FASTSIM_PARABOLIC;
    double worst = 0;
    for (int k = 0; k < 10; ++k) {
      wr_creepage c = {xi[k], 0, 0, 0};
      wr_fastsim_solve(&o, a, b, N, m, mu, &c, NULL, &f);
      double v = f.fx / (mu * N);
      snprintf(what, sizeof what,
               "Eurosprinter xi = %.1e, 48x44 over 1.1x: Fx/(mu N) vs original FASTSIM (CONTACT); "
               "gap to exact %+.4f",
               xi[k], v - ex[k]);
      CHECK_REL(what, v, fs[k], 0.02);
      worst = fmax(worst, fabs(v - fs[k]) / fabs(fs[k]));
    }
    printf("info: largest gap to CONTACT's original FASTSIM: %.2e (relative)\n", worst);
  }

  /* ---- [CONTACT] example fastsim: lateral creepage + spin ---- */
  {
    const double a = 8e-3, b = 4e-3, N = 82e3, mu = 0.3;
    wr_creepage c = {0, -6.25e-4, 0.625, 0};
    const double want[2] = {-0.6118, -0.6016}, exact = -0.6074;
    const char *bn[2] = {"parabolic", "elliptic"};
    for (int bd = 0; bd < 2; ++bd) {
      wr_fastsim_opts_init(&o);
      o.nx = o.ny = 40;
      o.bound = (wr_fastsim_bound)bd;
      wr_fastsim_solve(&o, a, b, N, m, mu, &c, NULL, &f);
      double v = f.fy / (mu * N);
      snprintf(what, sizeof what,
               "eta+phi case, 40x40, %s bound: Fy/(mu N) vs CONTACT's FASTSIM; gap to exact "
               "-0.6074: %+.4f",
               bn[bd], v - exact);
      CHECK_REL(what, v, want[bd], 0.02);
      double prev = v, dprev = 0;
      int conv = 1;
      printf("info: eta+phi, %s bound, grid refinement:", bn[bd]);
      for (int n = 80; n <= 640; n *= 2) {
        o.nx = o.ny = n;
        wr_fastsim_solve(&o, a, b, N, m, mu, &c, NULL, &f2);
        double v2 = f2.fy / (mu * N), d = fabs(v2 - prev);
        printf(" %d: %.5f", n, v2);
        if (n > 80 && !(d < 0.75 * dprev)) {
          conv = 0;
        }
        dprev = d;
        prev = v2;
      }
      printf("\n");
      snprintf(what, sizeof what,
               "eta+phi, %s: successive grid differences shrink (ratio < 0.75, 80..640)", bn[bd]);
      CHECK(what, conv);
    }
  }

  /* ---- linear limit and its convergence ---- */
  {
    const double a = 6e-3, b = 4e-3, N = 5e4, mu = 0.3;
    wr_creepage cs[3] = {{1e-9, 0, 0, 0}, {0, 1e-9, 0, 0}, {0, 0, 1e-7, 0}};
    const char *cn[3] = {"xi (C11)", "eta (C22)", "phi (C23)"};
    for (int s = 0; s < 3; ++s) {
      wr_creep_linear(a, b, m, &cs[s], &f2);
      double ref = s == 0 ? f2.fx : f2.fy;
      wr_fastsim_opts_init(&o);
      o.scheme = WR_FASTSIM_MIDPOINT;
      o.nx = o.ny = 400;
      wr_fastsim_solve(&o, a, b, N, m, mu, &cs[s], NULL, &f);
      snprintf(what, sizeof what, "linear limit, pure %s, midpoint 400x400 = Kalker's linear law",
               cn[s]);
      CHECK_REL(what, s == 0 ? f.fx : f.fy, ref, 5e-5);
      /* original scheme: first-order error, halves with the grid */
      o.scheme = WR_FASTSIM_ORIGINAL;
      double e[3];
      for (int g = 0; g < 3; ++g) {
        o.nx = o.ny = 50 << g;
        wr_fastsim_solve(&o, a, b, N, m, mu, &cs[s], NULL, &f);
        e[g] = (s == 0 ? f.fx : f.fy) / ref - 1;
      }
      snprintf(what, sizeof what,
               "linear limit, pure %s, original scheme: error %.2e, %.2e, %.2e at 50/100/200: "
               "at least first order (ratio <= 0.6)",
               cn[s], e[0], e[1], e[2]);
      double r1 = e[1] / e[0], r2 = e[2] / e[1];
      CHECK(what, r1 > 0 && r1 <= 0.6 && r2 > 0 && r2 <= 0.6);
    }
  }

  /* ---- full slip, map consistency ---- */
  {
    const double a = 6e-3, b = 4e-3, N = 5e4, mu = 0.3;
    wr_fastsim_map *map;
    CHECK_STATUS("map alloc 100 x 100", wr_fastsim_map_alloc(100, 100, &map), WR_OK);
    wr_fastsim_opts_init(&o);
    o.nx = o.ny = 100;
    wr_creepage c = {0.5, 0, 0, 0};
    wr_fastsim_solve(&o, a, b, N, m, mu, &c, map, &f);
    double sg = 0;
    for (int i = 0; i < 100 * 100; ++i) {
      sg += mu * map->pn[i] * map->da[i];
    }
    CHECK_NEAR("full slip (xi = 0.5): |F| = sum mu pn da over the map", hypot(f.fx, f.fy) / sg, 1,
               1e-12);
    CHECK_NEAR("full slip: |F| -> mu N (100x100 parabolic quadrature)",
               hypot(f.fx, f.fy) / (mu * N), 1, 2e-3);
    CHECK("full slip: every element slips", map->nslip == 10000 && map->nadh == 0);

    wr_creepage cc = {1e-4, -2e-4, 0.3, 0};
    for (int bd = 0; bd < 2; ++bd) {
      o.bound = (wr_fastsim_bound)bd;
      wr_fastsim_solve(&o, a, b, N, m, mu, &cc, map, &f);
      double sx = 0, sy = 0, sm = 0, over = 0;
      int nin = 0, lead_adh = 1;
      for (int j = 0; j < 100; ++j) {
        for (int i = 0; i < 100; ++i) {
          int id = j * 100 + i;
          sx += map->px[id] * map->da[id];
          sy += map->py[id] * map->da[id];
          sm += (map->x[id] * map->py[id] - map->u[id] * map->px[id]) * map->da[id];
          over = fmax(over, hypot(map->px[id], map->py[id]) - mu * map->pn[id] * (1 + 1e-12));
          nin += map->state[id] != WR_FASTSIM_EXTERIOR;
          if (j > 10 && j < 90 && i == 99 && map->state[id] != WR_FASTSIM_ADHESION) {
            lead_adh = 0;
          }
          if (i > 0 && !(map->x[id] > map->x[id - 1])) {
            lead_adh = 0; /* x increases with i */
          }
        }
      }
      snprintf(what, sizeof what, "map (%s bound): sum px da = fx, sum py da = fy, moment = mz",
               bd ? "elliptic" : "parabolic");
      CHECK(what, fabs(sx - f.fx) <= 1e-12 * fabs(f.fx) + 1e-9 &&
                      fabs(sy - f.fy) <= 1e-12 * fabs(f.fy) + 1e-9 &&
                      fabs(sm - f.mz) <= 1e-12 * fabs(f.mz) + 1e-12);
      CHECK("map: |p| <= mu pn everywhere", over <= 0.0);
      CHECK("map: adhesion + slip = all elements of the ellipse",
            map->nadh + map->nslip == nin && nin == 10000);
      CHECK("map: leading elements adhere (interior strips), x increases with i", lead_adh);
    }
    wr_fastsim_map_free(map);
  }

  /* ---- brute-force reference, symmetries, FLEX1 ---- */
  {
    const double a = 7e-3, b = 5e-3, N = 6e4, mu = 0.25;
    wr_creepage cs[4] = {
        {2e-4, 0, 0, 0}, {1e-4, -3e-4, 0.2, 0}, {-5e-4, 1e-4, -1.0, 0}, {0, 0, 2.0, 0}};
    double worst = 0;
    int nodd = 0, nmir = 0, ncase = 0;
    for (int lay = 0; lay < 2; ++lay) {
      for (int bd = 0; bd < 2; ++bd) {
        for (int fl = 0; fl < 2; ++fl) {
          for (int sc = 0; sc < 2; ++sc) {
            wr_fastsim_opts_init(&o);
            o.nx = 23;
            o.ny = 17;
            o.layout = (wr_fastsim_layout)lay;
            o.bound = (wr_fastsim_bound)bd;
            o.flex = (wr_fastsim_flex)fl;
            o.scheme = (wr_fastsim_scheme)sc;
            for (int s = 0; s < 4; ++s) {
              wr_fastsim_solve(&o, a, b, N, m, mu, &cs[s], NULL, &f);
              ref_fastsim(&o, a, b, N, m, mu, &cs[s], &f2);
              double e = fmax(fabs(f.fx - f2.fx), fabs(f.fy - f2.fy)) / (mu * N);
              e = fmax(e, fabs(f.mz - f2.mz) / (mu * N * sqrt(a * b)));
              worst = fmax(worst, e);
              wr_creepage cm = {-cs[s].xi, -cs[s].eta, -cs[s].phi, 0};
              wr_creepage cr = {cs[s].xi, -cs[s].eta, -cs[s].phi, 0};
              wr_fastsim_solve(&o, a, b, N, m, mu, &cm, NULL, &f2);
              nodd += f2.fx == -f.fx && f2.fy == -f.fy && f2.mz == -f.mz;
              wr_fastsim_solve(&o, a, b, N, m, mu, &cr, NULL, &f2);
              double tol = 1e-12 * mu * N;
              nmir += fabs(f2.fx - f.fx) <= tol && fabs(f2.fy + f.fy) <= tol &&
                      fabs(f2.mz + f.mz) <= tol * sqrt(a * b);
              ++ncase;
            }
          }
        }
      }
    }
    CHECK_NEAR("library vs brute-force FASTSIM (64 cases: layouts, bounds, flexibilities, schemes)",
               worst, 0, 1e-12);
    CHECK("odd symmetry F(-c) = -F(c), exactly, all 64 cases", nodd == ncase);
    CHECK("mirror (xi,-eta,-phi) -> (fx,-fy,-mz), 1e-12, all 64 cases", nmir == ncase);
    wr_fastsim_opts_init(&o);
    wr_creepage c = {3e-4, 0, 0, 0};
    wr_fastsim_solve(&o, a, b, N, m, mu, &c, NULL, &f);
    o.flex = WR_FASTSIM_FLEX1;
    wr_fastsim_solve(&o, a, b, N, m, mu, &c, NULL, &f2);
    CHECK_NEAR("FLEX1 = FLEX3 for pure xi (weighted L = L1)", f2.fx / f.fx, 1, 1e-14);
  }

  /* ---- strip-wise FASTSIM ---- */
  {
    const double a = 6e-3, b = 4e-3, N = 5e4, mu = 0.3;
    enum { NQ = 40 }; /* the patches' capacity (their storage: ours, on the stack) */
    double pb[WR_PATCH_BUFLEN(NQ)], qb[WR_PATCH_BUFLEN(NQ)], qsb[WR_PATCH_BUFLEN(NQ)];
    wr_patch p, q, qs;
    wr_patch_init(&p, NQ, pb);
    wr_patch_init(&q, NQ, qb);
    wr_patch_init(&qs, NQ, qsb);
    hertz_patch(a, b, N, 30, &p);
    wr_creepage c = {2e-4, -1e-4, 0.5, 0};
    wr_fastsim_opts_init(&o);
    o.nx = 25;
    o.ny = 30;
    o.bound = WR_FASTSIM_ELLIPTIC;
    wr_fastsim_solve(&o, a, b, N, m, mu, &c, NULL, &f);
    wr_fastsim_strips(&o, &p, m, mu, &c, NULL, &f2);
    CHECK("strips on a Hertzian patch = elliptic FASTSIM with elliptic bound (1e-10)",
          fabs(f.fx - f2.fx) <= 1e-10 * mu * N && fabs(f.fy - f2.fy) <= 1e-10 * mu * N &&
              fabs(f.mz - f2.mz) <= 1e-10 * mu * N * a);

    /* non-elliptic patch: two lobes, strip lengths and centres varying */
    q.nstrip = NQ;
    q.du = 0.25e-3;
    double area = 0, amax = 0, fn = 0;
    for (int j = 0; j < q.nstrip; ++j) {
      double u = (j - 19.5) * q.du, t = u / 5e-3;
      double l = 4e-3 * (0.6 + 0.4 * cos(3 * PI * t)) * sqrt(1 - t * t);
      q.u[j] = u;
      q.xl[j] = 1e-3 * t - l;
      q.xr[j] = 1e-3 * t + l;
      q.pm[j] = 8e8 * (0.7 + 0.3 * sin(2 * PI * t));
      area += 2 * l * q.du;
      amax = fmax(amax, l);
      fn += PI / 2 * q.pm[j] * l * q.du;
    }
    q.area = area;
    q.a = amax;
    q.b = 0.5 * q.nstrip * q.du;
    q.fn = fn;
    q.elliptic = 0;
    double ae, be;
    wr_patch_equivalent_ellipse(&q, &ae, &be);
    wr_kalker_coef k;
    wr_kalker_coef_eval(ae, be, m->nu, &k);
    double L1 = 8 * ae / (3 * k.c11 * m->G);
    double s2 = 0;
    for (int j = 0; j < q.nstrip; ++j) {
      double l = 0.5 * (q.xr[j] - q.xl[j]);
      s2 += 2 * l * l * q.du; /* integral of (xr - x) over the strip */
    }
    wr_creepage cx = {1e-9, 0, 0, 0};
    o.scheme = WR_FASTSIM_MIDPOINT;
    wr_fastsim_strips(&o, &q, m, mu, &cx, NULL, &f);
    CHECK_REL("strips, non-elliptic, linear limit (midpoint): fx = -(xi/L1) sum 2 l^2 du", f.fx,
              -cx.xi / L1 * s2, 1e-12);
    /* shift of the origin by (X, U) without spin: same creepages, same
     * forces, mz transported.  (With spin the three-flexibility FASTSIM
     * depends on the reference point: xi/L1 - phi u/L3 is not invariant when
     * L1 != L3 -- a property of the method, see docs/tangential.md.) */
    CHECK_STATUS("wr_patch_copy into a patch of its own", wr_patch_copy(&qs, &q), WR_OK);
    double X = 2e-3, U = -1.5e-3;
    for (int j = 0; j < q.nstrip; ++j) {
      qs.u[j] = q.u[j] + U;
      qs.xl[j] = q.xl[j] + X;
      qs.xr[j] = q.xr[j] + X;
    }
    o.scheme = WR_FASTSIM_ORIGINAL;
    wr_creepage c1 = {3e-4, 2e-4, 0.0, 0};
    wr_fastsim_strips(&o, &q, m, mu, &c1, NULL, &f);
    wr_fastsim_strips(&o, &qs, m, mu, &c1, NULL, &f2);
    double mz_moved = f.mz + X * f.fy - U * f.fx; /* moment about the new origin */
    CHECK("strips: shifted origin, no spin: same fx, fy; mz transported (1e-9)",
          fabs(f.fx - f2.fx) <= 1e-9 * mu * fn && fabs(f.fy - f2.fy) <= 1e-9 * mu * fn &&
              fabs(mz_moved - f2.mz) <= 1e-9 * mu * fn * 5e-3);
    c1.phi = 1.5;
    wr_fastsim_map *map;
    wr_fastsim_map_alloc(o.nx, q.nstrip, &map);
    CHECK_STATUS("strips with map", wr_fastsim_strips(&o, &q, m, mu, &c1, map, &f), WR_OK);
    double sx = 0;
    for (int i = 0; i < o.nx * q.nstrip; ++i) {
      sx += map->px[i] * map->da[i];
    }
    CHECK_NEAR("strips map: sum px da = fx", sx, f.fx, 1e-12 * fabs(f.fx));
    q.xl[3] = q.xr[3]; /* a strip without contact */
    CHECK_STATUS("strips: empty strip allowed", wr_fastsim_strips(&o, &q, m, mu, &c1, map, &f),
                 WR_OK);
    CHECK("strips: empty strip is exterior in the map",
          map->state[3 * o.nx] == WR_FASTSIM_EXTERIOR && map->da[3 * o.nx] == 0);

    /* statuses of wr_fastsim_strips */
    CHECK_STATUS("strips: NULL patch -> WR_EINVAL",
                 wr_fastsim_strips(&o, NULL, m, mu, &c1, NULL, &f), WR_EINVAL);
    CHECK_STATUS("strips: map ny != nstrip -> WR_EINVAL",
                 wr_fastsim_strips(&o, &p, m, mu, &c1, map, &f), WR_EINVAL);
    q.pm[5] = -1;
    CHECK_STATUS("strips: pm < 0 -> WR_EDOM", wr_fastsim_strips(&o, &q, m, mu, &c1, NULL, &f),
                 WR_EDOM);
    q.pm[5] = 1e8;
    q.xl[6] = q.xr[6] + 1e-3;
    CHECK_STATUS("strips: xl > xr -> WR_EDOM", wr_fastsim_strips(&o, &q, m, mu, &c1, NULL, &f),
                 WR_EDOM);
    q.xl[6] = q.xr[6] - 1e-3;
    q.du = 0;
    CHECK_STATUS("strips: du = 0 -> WR_EDOM", wr_fastsim_strips(&o, &q, m, mu, &c1, NULL, &f),
                 WR_EDOM);
    q.du = 0.25e-3;
    q.nstrip = 0;
    CHECK_STATUS("strips: nstrip = 0 -> WR_EDOM", wr_fastsim_strips(&o, &q, m, mu, &c1, NULL, &f),
                 WR_EDOM);
    q.nstrip = NQ + 1;
    CHECK_STATUS("strips: nstrip > capacity -> WR_EDOM",
                 wr_fastsim_strips(&o, &q, m, mu, &c1, NULL, &f), WR_EDOM);
    q.nstrip = NQ;
    q.area = 0;
    CHECK_STATUS("strips: zero area (equivalent ellipse) -> WR_EDOM",
                 wr_fastsim_strips(&o, &q, m, mu, &c1, NULL, &f), WR_EDOM);
    q.area = area;
    wr_material bad = *m;
    bad.nu = 0.6;
    CHECK_STATUS("strips: nu = 0.6 -> WR_ERANGE",
                 wr_fastsim_strips(&o, &q, &bad, mu, &c1, NULL, &f), WR_ERANGE);
    CHECK_STATUS("strips: defaults (NULL opts)", wr_fastsim_strips(NULL, &q, m, mu, &c1, NULL, &f),
                 WR_OK);
    wr_fastsim_map_free(map);
  }

  /* ---- statuses of wr_fastsim_solve and the map ---- */
  {
    wr_fastsim_map *map = NULL;
    CHECK_STATUS("map alloc: nx = 0 -> WR_EDOM", wr_fastsim_map_alloc(0, 5, &map), WR_EDOM);
    CHECK("map alloc failure leaves NULL", map == NULL);
    CHECK_STATUS("map alloc: too large -> WR_EDOM", wr_fastsim_map_alloc(1 << 13, 1 << 12, &map),
                 WR_EDOM);
    CHECK_STATUS("map alloc: NULL out -> WR_EINVAL", wr_fastsim_map_alloc(5, 5, NULL), WR_EINVAL);
    wr_fastsim_map_free(NULL);
    wr_fastsim_map_alloc(10, 10, &map);
    wr_creepage c = {1e-4, 0, 0, 0};
    wr_fastsim_opts_init(&o);
    CHECK_STATUS("solve defaults ok", wr_fastsim_solve(NULL, 6e-3, 4e-3, 1e4, m, 0.3, &c, NULL, &f),
                 WR_OK);
    CHECK_STATUS("solve: map 10x10 for a 20x20 grid -> WR_EINVAL",
                 wr_fastsim_solve(&o, 6e-3, 4e-3, 1e4, m, 0.3, &c, map, &f), WR_EINVAL);
    CHECK_STATUS("solve: NULL out -> WR_EINVAL",
                 wr_fastsim_solve(&o, 6e-3, 4e-3, 1e4, m, 0.3, &c, NULL, NULL), WR_EINVAL);
    CHECK_STATUS("solve: NULL creepage -> WR_EINVAL",
                 wr_fastsim_solve(&o, 6e-3, 4e-3, 1e4, m, 0.3, NULL, NULL, &f), WR_EINVAL);
    o.nx = 0;
    CHECK_STATUS("solve: nx = 0 -> WR_EINVAL",
                 wr_fastsim_solve(&o, 6e-3, 4e-3, 1e4, m, 0.3, &c, NULL, &f), WR_EINVAL);
    wr_fastsim_opts_init(&o);
    o.bound = (wr_fastsim_bound)7;
    CHECK_STATUS("solve: unknown bound -> WR_EINVAL",
                 wr_fastsim_solve(&o, 6e-3, 4e-3, 1e4, m, 0.3, &c, NULL, &f), WR_EINVAL);
    wr_fastsim_opts_init(&o);
    o.layout = WR_FASTSIM_RECT;
    o.pot = 0.9;
    CHECK_STATUS("solve: RECT with pot < 1 -> WR_EINVAL",
                 wr_fastsim_solve(&o, 6e-3, 4e-3, 1e4, m, 0.3, &c, NULL, &f), WR_EINVAL);
    wr_fastsim_opts_init(&o);
    CHECK_STATUS("solve: a = 0 -> WR_EDOM",
                 wr_fastsim_solve(&o, 0, 4e-3, 1e4, m, 0.3, &c, NULL, &f), WR_EDOM);
    CHECK("solve: NaN outputs on error", isnan(f.fx) && isnan(f.fy) && isnan(f.mz));
    CHECK_STATUS("solve: fn < 0 -> WR_EDOM",
                 wr_fastsim_solve(&o, 6e-3, 4e-3, -1, m, 0.3, &c, NULL, &f), WR_EDOM);
    CHECK_STATUS("solve: mu = inf -> WR_EDOM",
                 wr_fastsim_solve(&o, 6e-3, 4e-3, 1e4, m, INFINITY, &c, NULL, &f), WR_EDOM);
    c.eta = NAN;
    CHECK_STATUS("solve: NaN creepage -> WR_EDOM",
                 wr_fastsim_solve(&o, 6e-3, 4e-3, 1e4, m, 0.3, &c, NULL, &f), WR_EDOM);
    c.eta = 0;
    wr_material bad = *m;
    bad.nu = -0.2;
    CHECK_STATUS("solve: nu = -0.2 -> WR_ERANGE",
                 wr_fastsim_solve(&o, 6e-3, 4e-3, 1e4, &bad, 0.3, &c, NULL, &f), WR_ERANGE);
    CHECK_STATUS("solve: fn = 0 ok", wr_fastsim_solve(&o, 6e-3, 4e-3, 0, m, 0.3, &c, NULL, &f),
                 WR_OK);
    CHECK("solve: fn = 0 gives zero forces", f.fx == 0 && f.fy == 0 && f.mz == 0);
    wr_fastsim_map_free(map);
  }
  return wr_test_done();
}
