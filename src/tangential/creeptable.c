/* creeptable.c -- precomputed, normalised creep-force tables: build from any
 * model (a callback), save / load a versioned text file, interpolate, and
 * measure the interpolation error against the source.
 *
 * Ref: Kalker's USETAB / DUVOROL idea (tables of the exact theory, [Kalker1990]
 * and "Book of tables for the Hertzian creep-force law", [Kalker1996]).  The
 * normalisation, axes, symmetries and file format are described in
 * wheelrail/creeptable.h; docs/tangential.md explains the choice of
 * T = F/w(r), w = 1 - (1 - r)^3, r = rho/(1 + rho): w ~ 3 r = 3 rho at small
 * creepage (T = the linear law's direction) and w is flat at r = 1 (w' = w'' =
 * 0), so that saturated forces, constant in r, are interpolated almost
 * exactly.
 *
 * Invariant: at grid nodes the table reproduces the source exactly (up to the
 * r = 0 node, which holds the linear limit, and r = 1, which holds rho_inf). */
#include "wheelrail/creeptable.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "tangential/tangential_internal.h"
#include "wheelrail/fastsim.h"
#include "wheelrail/io.h"

#define FORMAT_MAGIC "wheelrail-creeptable"
#define FORMAT_VERSION 1
#define RHO0 1e-6        /* normalised creepage standing for the r = 0 node */
#define NSTRIP_SOURCE 64 /* strips of the Hertzian patch handed to a source */
#define NMAX_AXIS 4096   /* sanity bound of an axis */

struct wr_creeptable {
  wr_creeptable_spec spec;
  double t0, dt; /* ln(a/b) axis */
  size_t n;      /* nodes */
  double *val;   /* 3 n values T = (Tx, Ty, Tm) */
};

/* Reference state of the samples: the normalised forces do not depend on
 * these (for FASTSIM exactly), but a source needs dimensional input. */
#define REF_SIZE 5e-3 /* sqrt(ab) [m] */
#define REF_FN 1e4    /* [N] */
#define REF_MU 0.3
#define REF_E 2.1e11

void wr_creeptable_spec_init(wr_creeptable_spec *s, double nu) {
  s->n_ratio = 21;
  s->ratio_min = 0.1;
  s->ratio_max = 10.0;
  s->n_r = 17;
  s->n_alpha = 13;
  s->n_beta = 33;
  s->rho_inf = 1e4;
  s->nu = nu;
  s->nu_tol = 1e-6;
  snprintf(s->source, sizeof s->source, "unnamed");
}

const wr_creeptable_spec *wr_creeptable_get_spec(const wr_creeptable *t) {
  return t == NULL ? NULL : &t->spec;
}

void wr_creeptable_free(wr_creeptable *t) {
  if (t == NULL) {
    return;
  }
  free(t->val);
  free(t);
}

static const char *spec_problem(const wr_creeptable_spec *s) {
  int ok_axis = s->n_ratio >= 2 && s->n_r >= 2 && s->n_alpha >= 2 && s->n_beta >= 2 &&
                s->n_ratio <= NMAX_AXIS && s->n_r <= NMAX_AXIS && s->n_alpha <= NMAX_AXIS &&
                s->n_beta <= NMAX_AXIS;
  if (!ok_axis) {
    return "axis sizes must be 2 .. 4096";
  }
  if (!(s->ratio_min > 0.0) || !(s->ratio_max > s->ratio_min) || !isfinite(s->ratio_max)) {
    return "need 0 < ratio_min < ratio_max";
  }
  if (!(s->rho_inf >= 10.0) || !isfinite(s->rho_inf)) {
    return "rho_inf must be >= 10";
  }
  if (!(s->nu >= 0.0 && s->nu <= 0.5)) {
    return "nu must be in [0, 0.5]";
  }
  if (!(s->nu_tol >= 0.0) || !isfinite(s->nu_tol)) {
    return "nu_tol must be >= 0";
  }
  if (memchr(s->source, '\0', sizeof s->source) == NULL || strchr(s->source, '\n') != NULL) {
    return "source name must be a terminated single line";
  }
  return NULL;
}

static wr_creeptable *table_new(const wr_creeptable_spec *s) {
  wr_creeptable *t = calloc(1, sizeof *t);
  if (t == NULL) {
    return NULL;
  }
  t->spec = *s;
  t->n = (size_t)s->n_ratio * (size_t)s->n_r * (size_t)s->n_alpha * (size_t)s->n_beta;
  t->t0 = log(s->ratio_min);
  t->dt = (log(s->ratio_max) - t->t0) / (s->n_ratio - 1);
  t->val = malloc(3 * t->n * sizeof *t->val);
  if (t->val == NULL) {
    free(t);
    return NULL;
  }
  return t;
}

/* The patch handed to a source, with its storage (2 kB: on the stack). */
typedef struct source_patch {
  wr_patch p;
  double buf[WR_PATCH_BUFLEN(NSTRIP_SOURCE)];
} source_patch;

/* A Hertzian patch a x b with normal force fn, strips filled (p's storage
 * holds NSTRIP_SOURCE strips). */
static void hertz_patch(double a, double b, double fn, wr_patch *p) {
  p->delta = p->stiffness = 0.0;
  p->u_p0 = p->x_p0 = p->u_c = p->x_c = 0.0;
  p->fn = fn;
  p->a = a;
  p->b = b;
  p->area = WR_PI * a * b;
  p->p0 = 1.5 * fn / p->area;
  p->elliptic = 1;
  p->nstrip = NSTRIP_SOURCE;
  p->du = 2.0 * b / NSTRIP_SOURCE;
  for (int j = 0; j < NSTRIP_SOURCE; ++j) {
    double u = -b + (j + 0.5) * p->du, w = 1.0 - (u / b) * (u / b);
    p->u[j] = u;
    p->xl[j] = -a * sqrt(w);
    p->xr[j] = a * sqrt(w);
    p->pm[j] = p->p0 * sqrt(w);
  }
}

/* Normalisation factors: creepage = factor * normalised creepage. */
typedef struct norm {
  double kx, ke, ks; /* xi = kx xn, eta = ke en, phi = ks sn */
  double fm, mm;     /* mu N, mu N sqrt(ab) */
} norm;

static wr_status make_norm(double a, double b, double fn, const wr_material *m, double mu,
                           norm *nr) {
  wr_kalker_coef k;
  wr_status st = wr_kalker_coef_eval(a, b, m->nu, &k);
  if (st != WR_OK) {
    return st;
  }
  double gab = m->G * a * b, f3 = 3.0 * mu * fn;
  double kappa = sqrt(1.0 + (b / a) * (b / a)); /* weight of spin's longitudinal slip */
  nr->kx = f3 / (gab * k.c11);
  nr->ke = f3 / (gab * k.c22);
  nr->ks = f3 / (gab * sqrt(a * b) * k.c23 * kappa);
  nr->fm = mu * fn;
  nr->mm = mu * fn * sqrt(a * b);
  return WR_OK;
}

/* The factor between normalised force and tabulated value: w(r) = 1 - (1-r)^3. */
static double weight(double r) {
  double s = 1.0 - r;
  return 1.0 - s * s * s;
}

/* Normalised creepages of table coordinates (r, alpha, beta), with the rho
 * the nodes r = 0 and r = 1 stand for. */
static void coords_to_creep(const wr_creeptable_spec *s, double r, double al, double be,
                            double cn[3], double *rr) {
  double rho;
  if (r <= 0.0) {
    rho = RHO0;
  } else if (r >= 1.0) {
    rho = s->rho_inf;
  } else {
    rho = r / (1.0 - r);
  }
  *rr = rho / (1.0 + rho);
  cn[0] = rho * cos(be) * cos(al);
  cn[1] = rho * cos(be) * sin(al);
  cn[2] = rho * sin(be);
}

/* Source at (ratio, normalised creepages): normalised forces. */
static wr_status sample(wr_creep_source src, void *user, double ratio, double nu,
                        const double cn[3], double fnrm[3], wr_patch *patch) {
  wr_material m;
  wr_status st = wr_material_init(&m, REF_E, nu);
  if (st != WR_OK) {
    return st;
  }
  double sq = sqrt(ratio), a = REF_SIZE * sq, b = REF_SIZE / sq;
  norm nr;
  st = make_norm(a, b, REF_FN, &m, REF_MU, &nr);
  if (st != WR_OK) {
    return st;
  }
  hertz_patch(a, b, REF_FN, patch);
  wr_creepage c = {nr.kx * cn[0], nr.ke * cn[1], nr.ks * cn[2], 1.0};
  wr_creep_force f;
  st = src(patch, &m, REF_MU, &c, &f, user);
  if (st != WR_OK) {
    return st;
  }
  fnrm[0] = f.fx / nr.fm;
  fnrm[1] = f.fy / nr.fm;
  fnrm[2] = f.mz / nr.mm;
  return WR_OK;
}

static double axis_value(int i, int n, double lo, double hi) {
  return lo + (hi - lo) * i / (n - 1);
}

wr_status wr_creeptable_build(const wr_creeptable_spec *spec, wr_creep_source src, void *user,
                              wr_creeptable **out, wr_error *err) {
  if (out == NULL) {
    return wr_error_set(err, WR_EINVAL, NULL, 0, "creep table: NULL output");
  }
  *out = NULL;
  if (spec == NULL || src == NULL) {
    return wr_error_set(err, WR_EINVAL, NULL, 0, "creep table: NULL spec or source");
  }
  const char *why = spec_problem(spec);
  if (why != NULL) {
    return wr_error_set(err, WR_EDOM, NULL, 0, "creep table spec: %s", why);
  }
  wr_creeptable *t = table_new(spec);
  source_patch sp;
  wr_patch *patch = &sp.p;
  wr_patch_init(patch, NSTRIP_SOURCE, sp.buf);
  if (t == NULL) {
    return wr_error_set(err, WR_ENOMEM, NULL, 0, "creep table: out of memory");
  }
  const wr_creeptable_spec *s = &t->spec;
  size_t id = 0;
  for (int it = 0; it < s->n_ratio; ++it) {
    double ratio = exp(t->t0 + it * t->dt);
    for (int ir = 0; ir < s->n_r; ++ir) {
      double r = axis_value(ir, s->n_r, 0.0, 1.0);
      for (int ia = 0; ia < s->n_alpha; ++ia) {
        double al = axis_value(ia, s->n_alpha, 0.0, 0.5 * WR_PI);
        for (int ib = 0; ib < s->n_beta; ++ib, ++id) {
          double be = axis_value(ib, s->n_beta, -0.5 * WR_PI, 0.5 * WR_PI), cn[3], rr, f[3];
          coords_to_creep(s, r, al, be, cn, &rr);
          wr_status st = sample(src, user, ratio, s->nu, cn, f, patch);
          if (st != WR_OK) {
            wr_creeptable_free(t);
            return wr_error_set(err, st, NULL, 0,
                                "creep table: source failed (%s) at a/b %g, r %g, alpha %g, "
                                "beta %g",
                                wr_strerror(st), ratio, r, al, be);
          }
          for (int k = 0; k < 3; ++k) {
            t->val[3 * id + k] = f[k] / weight(rr);
          }
        }
      }
    }
  }
  *out = t;
  return WR_OK;
}

/* ------------------------------------------------------------ lookup -- */

/* Cell index and weight of v on a uniform axis of n nodes over [lo, hi]. */
static int cell(double v, int n, double lo, double hi, double *w) {
  double s = (v - lo) / (hi - lo) * (n - 1);
  int i = (int)floor(s);
  if (i < 0) {
    i = 0;
  }
  if (i > n - 2) {
    i = n - 2;
  }
  *w = s - i;
  return i;
}

/* Multilinear interpolation of T at table coordinates. */
static void interp(const wr_creeptable *t, double tt, double r, double al, double be, double T[3]) {
  const wr_creeptable_spec *s = &t->spec;
  double w[4];
  int i[4];
  i[0] = cell(tt, s->n_ratio, t->t0, t->t0 + t->dt * (s->n_ratio - 1), &w[0]);
  i[1] = cell(r, s->n_r, 0.0, 1.0, &w[1]);
  i[2] = cell(al, s->n_alpha, 0.0, 0.5 * WR_PI, &w[2]);
  i[3] = cell(be, s->n_beta, -0.5 * WR_PI, 0.5 * WR_PI, &w[3]);
  size_t st3 = 1, st2 = (size_t)s->n_beta, st1 = st2 * (size_t)s->n_alpha,
         st0 = st1 * (size_t)s->n_r;
  size_t base = i[0] * st0 + i[1] * st1 + i[2] * st2 + i[3] * st3;
  size_t stride[4] = {st0, st1, st2, st3};
  T[0] = T[1] = T[2] = 0.0;
  for (int corner = 0; corner < 16; ++corner) {
    double wt = 1.0;
    size_t id = base;
    for (int d = 0; d < 4; ++d) {
      if (corner & (1 << d)) {
        wt *= w[d];
        id += stride[d];
      } else {
        wt *= 1.0 - w[d];
      }
    }
    if (wt != 0.0) {
      for (int k = 0; k < 3; ++k) {
        T[k] += wt * t->val[3 * id + k];
      }
    }
  }
}

wr_status wr_creeptable_eval(const wr_creeptable *t, double a, double b, double fn,
                             const wr_material *m, double mu, const wr_creepage *c,
                             wr_creep_force *out) {
  if (out == NULL) {
    return WR_EINVAL;
  }
  wr_tang_force_nan(out);
  if (t == NULL || m == NULL || c == NULL) {
    return WR_EINVAL;
  }
  if (!(a > 0.0) || !(b > 0.0) || !isfinite(a) || !isfinite(b) || !(fn >= 0.0) || !isfinite(fn) ||
      !(mu >= 0.0) || !isfinite(mu) || !wr_tang_creepage_ok(c) ||
      wr_tang_check_material(m) != WR_OK) {
    return WR_EDOM;
  }
  const wr_creeptable_spec *s = &t->spec;
  double ratio = a / b;
  if (ratio < s->ratio_min * (1.0 - 1e-12) || ratio > s->ratio_max * (1.0 + 1e-12) ||
      !(fabs(m->nu - s->nu) <= s->nu_tol)) {
    return WR_ERANGE;
  }
  if (fn == 0.0 || mu == 0.0) {
    out->fx = out->fy = out->mz = 0.0;
    return WR_OK;
  }
  norm nr;
  wr_status st = make_norm(a, b, fn, m, mu, &nr);
  if (st != WR_OK) {
    return st;
  }
  double xn = c->xi / nr.kx, en = c->eta / nr.ke, sn = c->phi / nr.ks;
  double sgx = 1.0, sgy = 1.0;
  if (xn < 0.0) { /* xi -> -xi flips fx */
    xn = -xn;
    sgx = -1.0;
  }
  if (en < 0.0) { /* (eta, phi) -> -(eta, phi) flips fy and mz */
    en = -en;
    sn = -sn;
    sgy = -1.0;
  }
  double rho = sqrt(xn * xn + en * en + sn * sn);
  if (!(rho > 0.0)) {
    out->fx = out->fy = out->mz = 0.0;
    return WR_OK;
  }
  double r = rho / (1.0 + rho), al = atan2(en, xn), be = asin(fmax(-1.0, fmin(1.0, sn / rho))),
         T[3];
  interp(t, log(ratio), r, al, be, T);
  double w = weight(r);
  out->fx = sgx * w * T[0] * nr.fm;
  out->fy = sgy * w * T[1] * nr.fm;
  out->mz = sgy * w * T[2] * nr.mm;
  return WR_OK;
}

/* ------------------------------------------------------------- check -- */

static double lcg_uniform(uint64_t *x) {
  *x = *x * 6364136223846793005ULL + 1442695040888963407ULL;
  return (double)(*x >> 11) * (1.0 / 9007199254740992.0);
}

wr_status wr_creeptable_check(const wr_creeptable *t, wr_creep_source src, void *user, int npts,
                              unsigned long seed, wr_creeptable_errstat *out) {
  if (t == NULL || src == NULL || out == NULL) {
    return WR_EINVAL;
  }
  memset(out, 0, sizeof *out);
  if (npts < 1) {
    return WR_EDOM;
  }
  const wr_creeptable_spec *s = &t->spec;
  source_patch sp;
  wr_patch *patch = &sp.p;
  wr_patch_init(patch, NSTRIP_SOURCE, sp.buf);
  wr_material m;
  wr_material_init(&m, REF_E, s->nu);
  uint64_t x = (uint64_t)seed * 2654435761ULL + 12345u;
  double sf = 0.0, sm = 0.0;
  for (int k = 0; k < npts; ++k) {
    double tt = t->t0 + lcg_uniform(&x) * t->dt * (s->n_ratio - 1);
    double r = lcg_uniform(&x) * 0.999; /* r < 1: finite creepage */
    double al = lcg_uniform(&x) * 0.5 * WR_PI, be = (lcg_uniform(&x) - 0.5) * WR_PI;
    double ratio = exp(tt), cn[3], rr, fref[3];
    coords_to_creep(s, r, al, be, cn, &rr);
    wr_status st = sample(src, user, ratio, s->nu, cn, fref, patch);
    if (st != WR_OK) {
      return st;
    }
    double sq = sqrt(ratio), a = REF_SIZE * sq, b = REF_SIZE / sq;
    norm nr;
    st = make_norm(a, b, REF_FN, &m, REF_MU, &nr);
    if (st != WR_OK) {
      return st;
    }
    wr_creepage c = {nr.kx * cn[0], nr.ke * cn[1], nr.ks * cn[2], 1.0};
    wr_creep_force f;
    st = wr_creeptable_eval(t, a, b, REF_FN, &m, REF_MU, &c, &f);
    if (st != WR_OK) {
      return st;
    }
    double ef = hypot(f.fx / nr.fm - fref[0], f.fy / nr.fm - fref[1]);
    double em = fabs(f.mz / nr.mm - fref[2]);
    sf += ef * ef;
    sm += em * em;
    if (ef > out->max_f) {
      out->max_f = ef;
      out->worst[0] = ratio;
      out->worst[1] = r;
      out->worst[2] = al;
      out->worst[3] = be;
    }
    if (em > out->max_m) {
      out->max_m = em;
    }
  }
  out->npts = npts;
  out->rms_f = sqrt(sf / npts);
  out->rms_m = sqrt(sm / npts);
  return WR_OK;
}

wr_status wr_creeptable_fastsim_source(const wr_patch *patch, const wr_material *m, double mu,
                                       const wr_creepage *c, wr_creep_force *out, void *user) {
  if (patch == NULL) {
    return WR_EINVAL;
  }
  return wr_fastsim_solve((const wr_fastsim_opts *)user, patch->a, patch->b, patch->fn, m, mu, c,
                          NULL, out);
}

/* -------------------------------------------------------------- files -- */

wr_status wr_creeptable_save(const wr_creeptable *t, const char *path, wr_error *err) {
  if (t == NULL || path == NULL) {
    return wr_error_set(err, WR_EINVAL, NULL, 0, "creep table: NULL table or path");
  }
  wr_afile *af;
  FILE *fp;
  wr_status st = wr_afile_open(path, &af, &fp, err);
  if (st != WR_OK) {
    return st;
  }
  const wr_creeptable_spec *s = &t->spec;
  fprintf(fp, "%s %d\n", FORMAT_MAGIC, FORMAT_VERSION);
  fprintf(fp, "# normalised creep forces T = F/(1 - (1 - r)^3); see wheelrail/creeptable.h\n");
  fprintf(fp, "source %s\n", s->source);
  fprintf(fp, "nu %.17g\nnu_tol %.17g\nrho_inf %.17g\n", s->nu, s->nu_tol, s->rho_inf);
  fprintf(fp, "ratio %d %.17g %.17g\n", s->n_ratio, s->ratio_min, s->ratio_max);
  fprintf(fp, "r %d\nalpha %d\nbeta %d\n", s->n_r, s->n_alpha, s->n_beta);
  fprintf(fp, "data %zu\n", t->n);
  for (size_t i = 0; i < t->n; ++i) {
    fprintf(fp, "%.17g %.17g %.17g\n", t->val[3 * i], t->val[3 * i + 1], t->val[3 * i + 2]);
  }
  fprintf(fp, "end\n");
  return wr_afile_commit(af, err);
}

/* Next non-blank, non-comment line, or NULL at the end. */
static char *next_line(wr_linereader *lr) {
  char *ln;
  while ((ln = wr_linereader_next(lr)) != NULL) {
    const char *p = wr_skip_blanks(ln);
    if (*p != '\0' && *p != '#') {
      return ln;
    }
  }
  return NULL;
}

/* "key <numbers...>": parse n doubles after the keyword into v. Returns 0 on
 * success. */
static int parse_keyed(const char *ln, const char *key, int n, double *v) {
  const char *p = wr_skip_blanks(ln);
  size_t k = strlen(key);
  if (strncmp(p, key, k) != 0 || (p[k] != ' ' && p[k] != '\t')) {
    return -1;
  }
  p += k;
  for (int i = 0; i < n; ++i) {
    if (wr_parse_double(&p, &v[i]) != 0) {
      return -1;
    }
  }
  return *wr_skip_blanks(p) == '\0' ? 0 : -1;
}

static int as_count(double v, int *out) {
  if (!(v >= 0.0 && v <= 2e9) || v != floor(v)) {
    return -1;
  }
  *out = (int)v;
  return 0;
}

wr_status wr_creeptable_load(const char *path, wr_creeptable **out, wr_error *err) {
  if (out == NULL || path == NULL) {
    return wr_error_set(err, WR_EINVAL, NULL, 0, "creep table: NULL path or output");
  }
  *out = NULL;
  FILE *fp = fopen(path, "r");
  if (fp == NULL) {
    return wr_error_set(err, WR_EIO, path, 0, "cannot open: %s", strerror(errno));
  }
  wr_linereader lr;
  wr_linereader_init(&lr, fp);
  wr_status st = WR_OK;
  wr_creeptable *t = NULL;
  wr_creeptable_spec s;
  wr_creeptable_spec_init(&s, 0.0);
  char *ln;
  double v[3];
  int ver = 0;

#define FAIL(code, ...)                                           \
  do {                                                            \
    st = wr_error_set(err, (code), path, lr.lineno, __VA_ARGS__); \
    goto done;                                                    \
  } while (0)

  ln = next_line(&lr);
  if (ln == NULL) {
    FAIL(WR_EPARSE, "empty file: expected '%s %d'", FORMAT_MAGIC, FORMAT_VERSION);
  }
  if (parse_keyed(ln, FORMAT_MAGIC, 1, v) != 0 || as_count(v[0], &ver) != 0) {
    FAIL(WR_EPARSE, "not a creep table: expected '%s <version>'", FORMAT_MAGIC);
  }
  if (ver != FORMAT_VERSION) {
    FAIL(WR_EUNSUP, "creep table version %d, this library reads version %d", ver, FORMAT_VERSION);
  }
  ln = next_line(&lr);
  {
    const char *p = ln ? wr_skip_blanks(ln) : "";
    if (strncmp(p, "source", 6) != 0 || (p[6] != ' ' && p[6] != '\t')) {
      FAIL(WR_EPARSE, "expected 'source <name>'");
    }
    p = wr_skip_blanks(p + 6);
    if (strlen(p) >= sizeof s.source) {
      FAIL(WR_EPARSE, "source name longer than %zu characters", sizeof s.source - 1);
    }
    snprintf(s.source, sizeof s.source, "%s", p);
  }
  static const char *const keys1[] = {"nu", "nu_tol", "rho_inf"};
  double *dst1[] = {&s.nu, &s.nu_tol, &s.rho_inf};
  for (int i = 0; i < 3; ++i) {
    ln = next_line(&lr);
    if (ln == NULL || parse_keyed(ln, keys1[i], 1, dst1[i]) != 0) {
      FAIL(WR_EPARSE, "expected '%s <number>'", keys1[i]);
    }
  }
  ln = next_line(&lr);
  if (ln == NULL || parse_keyed(ln, "ratio", 3, v) != 0 || as_count(v[0], &s.n_ratio) != 0) {
    FAIL(WR_EPARSE, "expected 'ratio <n> <min> <max>'");
  }
  s.ratio_min = v[1];
  s.ratio_max = v[2];
  static const char *const keys2[] = {"r", "alpha", "beta"};
  int *dst2[] = {&s.n_r, &s.n_alpha, &s.n_beta};
  for (int i = 0; i < 3; ++i) {
    ln = next_line(&lr);
    if (ln == NULL || parse_keyed(ln, keys2[i], 1, v) != 0 || as_count(v[0], dst2[i]) != 0) {
      FAIL(WR_EPARSE, "expected '%s <n>'", keys2[i]);
    }
  }
  const char *why = spec_problem(&s);
  if (why != NULL) {
    FAIL(WR_EPARSE, "invalid header: %s", why);
  }
  t = table_new(&s);
  if (t == NULL) {
    FAIL(WR_ENOMEM, "out of memory");
  }
  ln = next_line(&lr);
  if (ln == NULL || parse_keyed(ln, "data", 1, v) != 0 || v[0] != (double)t->n) {
    FAIL(WR_EPARSE, "expected 'data %zu' (product of the axis sizes)", t->n);
  }
  for (size_t i = 0; i < t->n; ++i) {
    ln = next_line(&lr);
    if (ln == NULL) {
      FAIL(WR_EPARSE, "file ends after %zu of %zu data lines", i, t->n);
    }
    const char *p = ln;
    for (int k = 0; k < 3; ++k) {
      int r = wr_parse_double(&p, &t->val[3 * i + k]);
      if (r != 0) {
        FAIL(WR_EPARSE, "data line %zu: value %d is %s", i + 1, k + 1,
             r == -2 ? "not finite" : "missing or not a number");
      }
    }
    if (*wr_skip_blanks(p) != '\0') {
      FAIL(WR_EPARSE, "data line %zu: more than 3 values", i + 1);
    }
  }
  ln = next_line(&lr);
  if (ln == NULL || strcmp(wr_skip_blanks(ln), "end") != 0) {
    FAIL(WR_EPARSE, "expected 'end' after %zu data lines", t->n);
  }
  if (next_line(&lr) != NULL) {
    FAIL(WR_EPARSE, "text after 'end'");
  }
  if (ferror(fp)) {
    FAIL(WR_EIO, "read error");
  }
#undef FAIL
done:
  wr_linereader_free(&lr);
  fclose(fp);
  if (st != WR_OK) {
    wr_creeptable_free(t);
    return st;
  }
  *out = t;
  return WR_OK;
}
