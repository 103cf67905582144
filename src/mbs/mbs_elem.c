/* mbs_elem.c -- force elements of the multibody layer (wheelrail/mbs.h):
 * linear spring-dampers in three axes ("bushings"), dampers with series
 * stiffness, piecewise-linear springs and bump stops with clearance.
 *
 * Each element acts between a point of body a and a point of body b; d is
 * the relative displacement of b's point from a's (linear kinematics), dv
 * its rate.  The force on b is
 *   bushing         f_i = -k_i d_i - c_i dv_i, moments -k_{3+i} dth_i - c_{3+i} dw_i
 *   series damper   -ks (e - s) n, e = n . d, ds/dt = ks (e - s) / c
 *                   (spring and dashpot in series: Maxwell; the internal
 *                   state s is the dashpot's elongation)
 *   pwl spring      -g(e) n, g piecewise linear in e = n . d
 * and a gets the reaction.  A bump stop is the pwl spring 0 on [-gap, gap],
 * k (e - gap) beyond gap and k (e + gap) below -gap: continuous at the
 * clearance, its slope jumps from 0 to k there.
 * Potential energies: 1/2 k d^2 per bushing axis, 1/2 ks (e - s)^2, and the
 * integral of g from 0 to e (exact trapezoids on the linear segments). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mbs/mbs_internal.h"

static int body_ok(const wr_mbs *m, int b) {
  return b == WR_MBS_GROUND || (b >= 0 && (size_t)b < m->nb);
}

static int vec_ok(const double *v, int n) {
  if (v == NULL) {
    return 0;
  }
  for (int i = 0; i < n; ++i) {
    if (!isfinite(v[i])) {
      return 0;
    }
  }
  return 1;
}

/* A new element on the link l (offsets from the centres of mass filled), or
 * NULL with *st set. */
static mbs_elem *elem_new(wr_mbs *m, const wr_mbs_link *l, wr_status *st) {
  *st = WR_EINVAL;
  if (m == NULL || l == NULL || m->final || !body_ok(m, l->a) || !body_ok(m, l->b) ||
      l->a == l->b) {
    return NULL;
  }
  *st = WR_EDOM;
  if (!vec_ok(l->pa, 3) || !vec_ok(l->pb, 3)) {
    return NULL;
  }
  int a = l->a, b = l->b;
  mbs_elem *ne = wr_mbs_grow(m->el, &m->cape, m->ne, sizeof *m->el);
  if (ne == NULL) {
    *st = WR_ENOMEM;
    return NULL;
  }
  m->el = ne;
  mbs_elem *e = &m->el[m->ne];
  memset(e, 0, sizeof *e);
  e->a = a;
  e->b = b;
  e->z = -1;
  for (int i = 0; i < 3; ++i) {
    e->ra[i] = a == WR_MBS_GROUND ? 0.0 : l->pa[i] - m->body[a].p.pos[i];
    e->rb[i] = b == WR_MBS_GROUND ? 0.0 : l->pb[i] - m->body[b].p.pos[i];
  }
  *st = WR_OK;
  return e;
}

static wr_status elem_done(wr_mbs *m, int *id) {
  if (id != NULL) {
    *id = (int)m->ne;
  }
  m->ne++;
  return WR_OK;
}

/* n normalised into out; 0 for a zero or non-finite vector. */
static int unit(const double n[3], double out[3]) {
  if (!vec_ok(n, 3)) {
    return 0;
  }
  double l = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(l > 0.0)) {
    return 0;
  }
  for (int i = 0; i < 3; ++i) {
    out[i] = n[i] / l;
  }
  return 1;
}

wr_status wr_mbs_add_spring_damper(wr_mbs *m, const wr_mbs_link *l, const double k[6],
                                   const double c[6], int *id) {
  if (k == NULL || c == NULL) {
    return WR_EINVAL;
  }
  for (int i = 0; i < 6; ++i) {
    if (!(k[i] >= 0.0) || !(c[i] >= 0.0) || !isfinite(k[i]) || !isfinite(c[i])) {
      return WR_EDOM;
    }
  }
  wr_status st;
  mbs_elem *e = elem_new(m, l, &st);
  if (e == NULL) {
    return st;
  }
  e->kind = MBS_BUSHING;
  memcpy(e->k, k, sizeof e->k);
  memcpy(e->c, c, sizeof e->c);
  return elem_done(m, id);
}

wr_status wr_mbs_set_preload(wr_mbs *m, int ei, const double f0[6]) {
  if (m == NULL || f0 == NULL || ei < 0 || (size_t)ei >= m->ne || m->el[ei].kind != MBS_BUSHING) {
    return WR_EINVAL;
  }
  if (!vec_ok(f0, 6)) {
    return WR_EDOM;
  }
  memcpy(m->el[ei].f0, f0, sizeof m->el[ei].f0);
  m->el[ei].preload = 1;
  return WR_OK;
}

wr_status wr_mbs_add_series_damper(wr_mbs *m, const wr_mbs_link *l, const double n[3], double ks,
                                   double c, int *id) {
  double u[3];
  if (n == NULL) {
    return WR_EINVAL;
  }
  if (!unit(n, u) || !(ks > 0.0) || !(c > 0.0) || !isfinite(ks) || !isfinite(c)) {
    return WR_EDOM;
  }
  wr_status st;
  mbs_elem *e = elem_new(m, l, &st);
  if (e == NULL) {
    return st;
  }
  e->kind = MBS_SERIES;
  memcpy(e->n, u, sizeof u);
  e->ks = ks;
  e->cd = c;
  return elem_done(m, id);
}

wr_status wr_mbs_add_pwl_spring(wr_mbs *m, const wr_mbs_link *l, const double n[3], const double *d,
                                const double *g, size_t np, int *id) {
  double u[3];
  if (n == NULL || d == NULL || g == NULL) {
    return WR_EINVAL;
  }
  if (!unit(n, u) || np < 2 || !vec_ok(d, (int)np) || !vec_ok(g, (int)np)) {
    return WR_EDOM;
  }
  for (size_t i = 1; i < np; ++i) {
    if (!(d[i] > d[i - 1])) {
      return WR_EDOM;
    }
  }
  double *dc = malloc(np * sizeof *dc), *gc = malloc(np * sizeof *gc);
  if (dc == NULL || gc == NULL) {
    free(dc);
    free(gc);
    return WR_ENOMEM;
  }
  wr_status st;
  mbs_elem *e = elem_new(m, l, &st);
  if (e == NULL) {
    free(dc);
    free(gc);
    return st;
  }
  e->kind = MBS_PWL;
  memcpy(e->n, u, sizeof u);
  memcpy(dc, d, np * sizeof *dc);
  memcpy(gc, g, np * sizeof *gc);
  e->d = dc;
  e->g = gc;
  e->np = np;
  return elem_done(m, id);
}

wr_status wr_mbs_add_bump_stop(wr_mbs *m, const wr_mbs_link *l, const double n[3], double gap,
                               double k, int *id) {
  if (!(gap >= 0.0) || !(k > 0.0) || !isfinite(gap) || !isfinite(k)) {
    return WR_EDOM;
  }
  /* breakpoints at the clearance, a unit of elongation beyond for the slope */
  const double d[4] = {-gap - 1.0, -gap, gap, gap + 1.0};
  const double g[4] = {-k, 0.0, 0.0, k};
  if (gap == 0.0) {
    const double d0[3] = {-1.0, 0.0, 1.0}, g0[3] = {-k, 0.0, k};
    return wr_mbs_add_pwl_spring(m, l, n, d0, g0, 3, id);
  }
  return wr_mbs_add_pwl_spring(m, l, n, d, g, 4, id);
}

/* g(e) of a pwl spring and, when G != NULL, its integral from 0 to e. */
static double pwl_eval(const mbs_elem *el, double e, double *G) {
  const double *d = el->d, *g = el->g;
  size_t n = el->np, i = 0;
  while (i + 2 < n && e > d[i + 1]) {
    ++i;
  }
  double s = (g[i + 1] - g[i]) / (d[i + 1] - d[i]);
  double f = g[i] + s * (e - d[i]);
  if (G != NULL) {
    /* integral of g over [0, e] by segments, each a trapezoid */
    double lo = fmin(0.0, e), hi = fmax(0.0, e), acc = 0.0;
    for (size_t j = 0; j + 1 < n; ++j) {
      double a = j == 0 ? -INFINITY : d[j], b = j + 2 == n ? INFINITY : d[j + 1];
      double x0 = fmax(a, lo), x1 = fmin(b, hi);
      if (x1 > x0) {
        double sj = (g[j + 1] - g[j]) / (d[j + 1] - d[j]);
        double g0 = g[j] + sj * (x0 - d[j]), g1 = g[j] + sj * (x1 - d[j]);
        acc += 0.5 * (g0 + g1) * (x1 - x0);
      }
    }
    *G = e >= 0.0 ? acc : -acc;
  }
  return f;
}

/* The relative motion of an element: both bodies' coordinates and the
 * displacement d and velocity dv of b's point relative to a's. */
typedef struct rel_motion {
  double ua[6], va[6], ub[6], vb[6];
  double d[3], dv[3];
} rel_motion;

static void relative(const wr_mbs *m, const mbs_elem *e, const double *x, rel_motion *r) {
  double pa[3], qa[3], pb[3], qb[3];
  wr_mbs_body_uv(m, e->a, x, r->ua, r->va);
  wr_mbs_body_uv(m, e->b, x, r->ub, r->vb);
  wr_mbs_point(r->ua, r->va, e->ra, pa, qa);
  wr_mbs_point(r->ub, r->vb, e->rb, pb, qb);
  for (int i = 0; i < 3; ++i) {
    r->d[i] = pb[i] - pa[i];
    r->dv[i] = qb[i] - qa[i];
  }
}

/* The elongation along the element's axis. */
static double axial(const mbs_elem *e, const rel_motion *r) {
  return e->n[0] * r->d[0] + e->n[1] * r->d[1] + e->n[2] * r->d[2];
}

/* The two bodies get f (and mom) on b and the reaction on a. */
static void apply_pair(const wr_mbs *m, const mbs_elem *e, const double f[3], const double mom[3],
                       double *Q) {
  wr_mbs_apply(m, e->b, e->rb, f, mom, 1.0, Q);
  wr_mbs_apply(m, e->a, e->ra, f, mom, -1.0, Q);
}

static void bushing(const wr_mbs *m, const mbs_elem *e, const double *x, double *Q, double *pot,
                    double ftot[3], double mtot[3]) {
  rel_motion r;
  relative(m, e, x, &r);
  /* spring, then damper (the order of the sums, see mbs.h) */
  double fs[3], fd[3], ms[3], md[3], th[3];
  for (int i = 0; i < 3; ++i) {
    th[i] = r.ub[3 + i] - r.ua[3 + i];
    fs[i] = -(e->k[i] * r.d[i]);
    fd[i] = -(e->c[i] * r.dv[i]);
    ms[i] = -(e->k[3 + i] * th[i]);
    md[i] = -(e->c[3 + i] * (r.vb[3 + i] - r.va[3 + i]));
  }
  if (Q != NULL) {
    if (e->preload) {
      apply_pair(m, e, e->f0, e->f0 + 3, Q);
    }
    apply_pair(m, e, fs, NULL, Q);
    apply_pair(m, e, fd, NULL, Q);
    apply_pair(m, e, NULL, ms, Q);
    apply_pair(m, e, NULL, md, Q);
  }
  if (pot != NULL) {
    for (int i = 0; i < 3; ++i) {
      *pot += 0.5 * e->k[i] * r.d[i] * r.d[i] + 0.5 * e->k[3 + i] * th[i] * th[i];
      *pot -= e->f0[i] * r.d[i] + e->f0[3 + i] * th[i];
    }
  }
  for (int i = 0; i < 3; ++i) {
    ftot[i] = e->f0[i] + fs[i] + fd[i];
    mtot[i] = e->f0[3 + i] + ms[i] + md[i];
  }
}

/* Coordinate c of the body whose indices are q (0 when not a DOF). */
static double coord(const long *q, int c, const double *x) {
  return q[c] >= 0 ? x[q[c]] : 0.0;
}

/* Q[qb] += t, Q[qa] -= t for the coordinates c0 .. c0 + 2. */
static void add_pair(const mbs_elem *e, int c0, const double t[3], double *Q) {
  for (int i = 0; i < 3; ++i) {
    if (e->qb[c0 + i] >= 0) {
      Q[e->qb[c0 + i]] += t[i];
    }
    if (e->qa[c0 + i] >= 0) {
      Q[e->qa[c0 + i]] -= t[i];
    }
  }
}

/* A bushing whose points are the centres of mass (the hunting wheelset's
 * suspension): no moment arms, d = u_b - u_a; the same sums as bushing()
 * term by term (a - b is a + (-b) in IEEE arithmetic). */
static void bushing_centred(const wr_mbs *m, const mbs_elem *e, const double *x, double *Q) {
  size_t nq = m->nq;
  double fs[3], fd[3], ms[3], md[3];
  for (int i = 0; i < 3; ++i) {
    double d = coord(e->qb, i, x) - coord(e->qa, i, x);
    double dv = coord(e->qb, i, x + nq) - coord(e->qa, i, x + nq);
    double th = coord(e->qb, 3 + i, x) - coord(e->qa, 3 + i, x);
    double w = coord(e->qb, 3 + i, x + nq) - coord(e->qa, 3 + i, x + nq);
    fs[i] = -(e->k[i] * d);
    fd[i] = -(e->c[i] * dv);
    ms[i] = -(e->k[3 + i] * th);
    md[i] = -(e->c[3 + i] * w);
  }
  if (e->preload) {
    add_pair(e, 0, e->f0, Q);
    add_pair(e, 3, e->f0 + 3, Q);
  }
  add_pair(e, 0, fs, Q);
  add_pair(e, 0, fd, Q);
  add_pair(e, 3, ms, Q);
  add_pair(e, 3, md, Q);
}

void wr_mbs_elem_eval(const wr_mbs *m, const mbs_elem *e, const double *x, double *Q, double *zdot,
                      double *pot) {
  double f[3], mom[3] = {0.0, 0.0, 0.0};
  if (e->kind == MBS_BUSHING && e->centred && Q != NULL && pot == NULL) {
    bushing_centred(m, e, x, Q);
    return;
  }
  if (e->kind == MBS_BUSHING) {
    bushing(m, e, x, Q, pot, f, mom);
    return;
  }
  rel_motion r;
  relative(m, e, x, &r);
  double el = axial(e, &r), g;
  if (e->kind == MBS_SERIES) {
    double s = x[e->z];
    g = e->ks * (el - s);
    if (zdot != NULL) {
      zdot[e->z] = g / e->cd;
    }
    if (pot != NULL) {
      *pot += 0.5 * e->ks * (el - s) * (el - s);
    }
  } else {
    double G;
    g = pwl_eval(e, el, pot != NULL ? &G : NULL);
    if (pot != NULL) {
      *pot += G;
    }
  }
  for (int i = 0; i < 3; ++i) {
    f[i] = -g * e->n[i];
  }
  if (Q != NULL) {
    apply_pair(m, e, f, NULL, Q);
  }
}

wr_status wr_mbs_element_force(const wr_mbs *m, int ei, const double *x, double f[3],
                               double mom[3]) {
  if (m == NULL || !m->final || x == NULL || ei < 0 || (size_t)ei >= m->ne) {
    return WR_EINVAL;
  }
  const mbs_elem *e = &m->el[ei];
  double ft[3], mt[3] = {0.0, 0.0, 0.0};
  if (e->kind == MBS_BUSHING) {
    bushing(m, e, x, NULL, NULL, ft, mt);
  } else {
    rel_motion r;
    relative(m, e, x, &r);
    double el = axial(e, &r);
    double g = e->kind == MBS_SERIES ? e->ks * (el - x[e->z]) : pwl_eval(e, el, NULL);
    for (int i = 0; i < 3; ++i) {
      ft[i] = -g * e->n[i];
    }
  }
  const double *r = e->rb;
  if (f != NULL) {
    memcpy(f, ft, sizeof ft);
  }
  if (mom != NULL) {
    mom[0] = r[1] * ft[2] - r[2] * ft[1] + mt[0];
    mom[1] = r[2] * ft[0] - r[0] * ft[2] + mt[1];
    mom[2] = r[0] * ft[1] - r[1] * ft[0] + mt[2];
  }
  return WR_OK;
}
