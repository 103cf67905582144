/* mbs.c -- assembly of rigid bodies and force elements into one first-order
 * system (wheelrail/mbs.h): bodies, the state layout, the right-hand side and
 * the energies.
 *
 * Algorithm: the state is [q | v | z] (mbs.h).  The right-hand side copies v
 * into dq/dt, accumulates the generalised forces Q of every selected DOF in
 * the velocity half of dx/dt (external forces first, then each element in
 * the order added, mbs_elem.c), and turns them into accelerations with the
 * reduced mass matrix of each body: translations and uncoupled rotations
 * divide by their mass or principal inertia; rotations whose selected inertia
 * block has products of inertia multiply by that block's inverse (computed at
 * _finalize by Gauss-Jordan elimination with partial pivoting, at most 3x3).
 * Linearised Newton-Euler equations about the nominal state, small rotations
 * (Shabana, Dynamics of Multibody Systems, 3rd ed. 2005, sec. 3.4 and 5.3,
 * with the quadratic velocity terms dropped).
 *
 * Invariants: after _finalize the model is read-only; _rhs does not allocate
 * and keeps no state, so one model may serve several threads. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mbs/mbs_internal.h"

/* Products of inertia below this fraction of the larger of the two principal
 * inertias count as zero (symmetry check and coupling test). */
#define MBS_SYM_RTOL 1e-12

void *wr_mbs_grow(void *arr, size_t *cap, size_t n, size_t size) {
  if (n < *cap) {
    return arr;
  }
  size_t nc = *cap ? 2 * *cap : MBS_CAP0;
  void *p = realloc(arr, nc * size);
  if (p != NULL) {
    *cap = nc;
  }
  return p;
}

wr_status wr_mbs_alloc(wr_mbs **out) {
  if (out == NULL) {
    return WR_EINVAL;
  }
  *out = calloc(1, sizeof **out);
  return *out != NULL ? WR_OK : WR_ENOMEM;
}

void wr_mbs_free(wr_mbs *m) {
  if (m == NULL) {
    return;
  }
  for (size_t i = 0; i < m->ne; ++i) {
    free(m->el[i].d);
    free(m->el[i].g);
  }
  free(m->el);
  free(m->body);
  free(m->qext);
  free(m->qdiv);
  free(m);
}

wr_status wr_mbs_add_body(wr_mbs *m, const wr_mbs_body *b, int *id) {
  if (m == NULL || b == NULL || m->final) {
    return WR_EINVAL;
  }
  if (!(b->m > 0.0) || !isfinite(b->m) || b->dofs == 0 || (b->dofs & ~(unsigned)WR_MBS_ALL)) {
    return WR_EDOM;
  }
  for (int i = 0; i < 9; ++i) {
    if (!isfinite(b->I[i])) {
      return WR_EDOM;
    }
  }
  for (int i = 0; i < 3; ++i) {
    if (!isfinite(b->pos[i])) {
      return WR_EDOM;
    }
    for (int j = i + 1; j < 3; ++j) {
      double sc = fmax(fabs(b->I[i * 3 + i]), fabs(b->I[j * 3 + j]));
      if (fabs(b->I[i * 3 + j] - b->I[j * 3 + i]) > MBS_SYM_RTOL * sc) {
        return WR_EDOM;
      }
    }
  }
  mbs_body *nb = wr_mbs_grow(m->body, &m->capb, m->nb, sizeof *m->body);
  if (nb == NULL) {
    return WR_ENOMEM;
  }
  m->body = nb;
  mbs_body *mb = &m->body[m->nb];
  memset(mb, 0, sizeof *mb);
  mb->p = *b;
  if (id != NULL) {
    *id = (int)m->nb;
  }
  m->nb++;
  return WR_OK;
}

/* Inverse of the n x n matrix A (row-major) by Gauss-Jordan elimination with
 * partial pivoting; 0 when it is singular or not positive on its diagonal. */
static int invert_small(int n, const double *A, double *inv) {
  double w[MBS_NROT][2 * MBS_NROT];
  for (int i = 0; i < n; ++i) {
    if (!(A[i * n + i] > 0.0)) {
      return 0;
    }
    for (int j = 0; j < n; ++j) {
      w[i][j] = A[i * n + j];
      w[i][n + j] = i == j ? 1.0 : 0.0;
    }
  }
  for (int col = 0; col < n; ++col) {
    int piv = col;
    for (int r = col + 1; r < n; ++r) {
      if (fabs(w[r][col]) > fabs(w[piv][col])) {
        piv = r;
      }
    }
    if (!(fabs(w[piv][col]) > 0.0)) {
      return 0;
    }
    for (int j = 0; j < 2 * n; ++j) {
      double t = w[col][j];
      w[col][j] = w[piv][j];
      w[piv][j] = t;
    }
    double d = w[col][col];
    for (int j = 0; j < 2 * n; ++j) {
      w[col][j] /= d;
    }
    for (int r = 0; r < n; ++r) {
      if (r != col) {
        double f = w[r][col];
        for (int j = 0; j < 2 * n; ++j) {
          w[r][j] -= f * w[col][j];
        }
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      inv[i * n + j] = w[i][n + j];
    }
  }
  return 1;
}

/* The body's selected rotations: coupled (products of inertia between them)
 * or not; the inverse of the coupled block. */
static wr_status body_mass(mbs_body *b) {
  const double *I = b->p.I;
  int rot[MBS_NROT], nr = 0, coupled = 0;
  for (int c = 3; c < WR_MBS_NCOORD; ++c) {
    if (b->q[c] >= 0) {
      rot[nr++] = c - 3;
      if (!(I[(c - 3) * 4] > 0.0)) {
        return WR_EDOM;
      }
    }
  }
  for (int i = 0; i < nr; ++i) {
    for (int j = i + 1; j < nr; ++j) {
      double sc = fmax(I[rot[i] * 4], I[rot[j] * 4]);
      if (fabs(I[rot[i] * 3 + rot[j]]) > MBS_SYM_RTOL * sc) {
        coupled = 1;
      }
    }
  }
  b->nrc = 0;
  if (!coupled) {
    return WR_OK;
  }
  double blk[MBS_NROT * MBS_NROT];
  for (int i = 0; i < nr; ++i) {
    b->rc[i] = 3 + rot[i];
    for (int j = 0; j < nr; ++j) {
      blk[i * nr + j] = I[rot[i] * 3 + rot[j]];
    }
  }
  if (!invert_small(nr, blk, b->rinv)) {
    return WR_EDOM;
  }
  b->nrc = nr;
  return WR_OK;
}

wr_status wr_mbs_finalize(wr_mbs *m) {
  if (m == NULL || m->final || m->nb == 0) {
    return WR_EINVAL;
  }
  size_t nq = 0;
  for (size_t i = 0; i < m->nb; ++i) {
    for (int c = 0; c < WR_MBS_NCOORD; ++c) {
      m->body[i].q[c] = (m->body[i].p.dofs & (1u << c)) ? (long)nq++ : -1;
    }
  }
  m->nq = nq;
  for (size_t i = 0; i < m->nb; ++i) {
    wr_status st = body_mass(&m->body[i]);
    if (st != WR_OK) {
      return st;
    }
  }
  m->qext = malloc((nq ? nq : 1) * sizeof *m->qext);
  m->qdiv = malloc((nq ? nq : 1) * sizeof *m->qdiv);
  if (m->qext == NULL || m->qdiv == NULL) {
    return WR_ENOMEM;
  }
  for (size_t i = 0; i < m->nb; ++i) {
    const mbs_body *b = &m->body[i];
    for (int c = 0; c < WR_MBS_NCOORD; ++c) {
      if (b->q[c] >= 0) {
        m->qext[b->q[c]] = i * WR_MBS_NCOORD + (size_t)c;
        m->qdiv[b->q[c]] = c < 3 ? b->p.m : (b->nrc == 0 ? b->p.I[(c - 3) * 4] : 0.0);
      }
    }
  }
  size_t nz = 0;
  for (size_t e = 0; e < m->ne; ++e) {
    mbs_elem *el = &m->el[e];
    el->z = el->kind == MBS_SERIES ? (long)(2 * nq + nz++) : -1;
    el->centred = 1;
    for (int c = 0; c < WR_MBS_NCOORD; ++c) {
      el->qa[c] = el->a == WR_MBS_GROUND ? -1 : m->body[el->a].q[c];
      el->qb[c] = el->b == WR_MBS_GROUND ? -1 : m->body[el->b].q[c];
    }
    for (int i = 0; i < 3; ++i) {
      el->centred &= el->ra[i] == 0.0 && el->rb[i] == 0.0;
    }
  }
  m->nz = nz;
  m->final = 1;
  return WR_OK;
}

size_t wr_mbs_dim(const wr_mbs *m) {
  return m != NULL && m->final ? 2 * m->nq + m->nz : 0;
}
size_t wr_mbs_nq(const wr_mbs *m) {
  return m != NULL && m->final ? m->nq : 0;
}
size_t wr_mbs_nz(const wr_mbs *m) {
  return m != NULL && m->final ? m->nz : 0;
}
size_t wr_mbs_nbodies(const wr_mbs *m) {
  return m != NULL ? m->nb : 0;
}

long wr_mbs_qindex(const wr_mbs *m, int body, int c) {
  if (m == NULL || !m->final || body < 0 || (size_t)body >= m->nb || c < 0 || c >= WR_MBS_NCOORD) {
    return -1;
  }
  return m->body[body].q[c];
}

long wr_mbs_zindex(const wr_mbs *m, int element) {
  if (m == NULL || !m->final || element < 0 || (size_t)element >= m->ne) {
    return -1;
  }
  return m->el[element].z;
}

/* All six coordinates and rates of body b (unselected ones zero). */
static void body_uv(const wr_mbs *m, int body, const double *x, double u[6], double v[6]) {
  const mbs_body *b = &m->body[body];
  for (int c = 0; c < WR_MBS_NCOORD; ++c) {
    long i = b->q[c];
    u[c] = i >= 0 ? x[i] : 0.0;
    v[c] = i >= 0 ? x[(size_t)i + m->nq] : 0.0;
  }
}

wr_status wr_mbs_body_state(const wr_mbs *m, const double *x, int body, double u[6], double v[6]) {
  if (m == NULL || !m->final || x == NULL || body < 0 || (size_t)body >= m->nb) {
    return WR_EINVAL;
  }
  double uu[6], vv[6];
  body_uv(m, body, x, uu, vv);
  if (u != NULL) {
    memcpy(u, uu, sizeof uu);
  }
  if (v != NULL) {
    memcpy(v, vv, sizeof vv);
  }
  return WR_OK;
}

void wr_mbs_body_uv(const wr_mbs *m, int b, const double *x, double u[6], double v[6]) {
  if (b == WR_MBS_GROUND) {
    for (int i = 0; i < WR_MBS_NCOORD; ++i) {
      u[i] = v[i] = 0.0;
    }
    return;
  }
  body_uv(m, b, x, u, v);
}

void wr_mbs_point(const double u[6], const double v[6], const double r[3], double u_p[3],
                  double v_p[3]) {
  /* u + theta x r, v + omega x r */
  u_p[0] = u[0] + (u[4] * r[2] - u[5] * r[1]);
  u_p[1] = u[1] + (u[5] * r[0] - u[3] * r[2]);
  u_p[2] = u[2] + (u[3] * r[1] - u[4] * r[0]);
  v_p[0] = v[0] + (v[4] * r[2] - v[5] * r[1]);
  v_p[1] = v[1] + (v[5] * r[0] - v[3] * r[2]);
  v_p[2] = v[2] + (v[3] * r[1] - v[4] * r[0]);
}

void wr_mbs_apply(const wr_mbs *m, int b, const double r[3], const double f[3], const double mom[3],
                  double sign, double *Q) {
  if (b == WR_MBS_GROUND) {
    return;
  }
  const long *q = m->body[b].q;
  if (f != NULL) {
    for (int i = 0; i < 3; ++i) {
      if (q[i] >= 0) {
        Q[q[i]] += sign * f[i];
      }
    }
    if (r[0] != 0.0 || r[1] != 0.0 || r[2] != 0.0) {
      const double rf[3] = {r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2],
                            r[0] * f[1] - r[1] * f[0]};
      for (int i = 0; i < 3; ++i) {
        if (q[3 + i] >= 0) {
          Q[q[3 + i]] += sign * rf[i];
        }
      }
    }
  }
  if (mom != NULL) {
    for (int i = 0; i < 3; ++i) {
      if (q[3 + i] >= 0) {
        Q[q[3 + i]] += sign * mom[i];
      }
    }
  }
}

/* The linearised gyroscopic moments Iyy omega0 (wz, 0, -wx) of spinning
 * bodies (mbs.h). */
static void gyroscopic(const wr_mbs *m, const double *x, double *Q) {
  for (size_t i = 0; i < m->nb; ++i) {
    const mbs_body *b = &m->body[i];
    if (b->spin == 0.0) {
      continue;
    }
    double h = b->p.I[4] * b->spin;
    double wx = b->q[3] >= 0 ? x[(size_t)b->q[3] + m->nq] : 0.0;
    double wz = b->q[5] >= 0 ? x[(size_t)b->q[5] + m->nq] : 0.0;
    if (b->q[3] >= 0) {
      Q[b->q[3]] += h * wz;
    }
    if (b->q[5] >= 0) {
      Q[b->q[5]] -= h * wx;
    }
  }
}

wr_status wr_mbs_set_spin(wr_mbs *m, int body, double omega0) {
  if (m == NULL || body < 0 || (size_t)body >= m->nb) {
    return WR_EINVAL;
  }
  if (!isfinite(omega0)) {
    return WR_EDOM;
  }
  m->body[body].spin = omega0;
  return WR_OK;
}

/* Accelerations from the generalised forces (in place, the velocity half):
 * divided by the mass or principal inertia, or (coupled rotations) times the
 * inverse of the inertia block. */
static void accelerations(const wr_mbs *m, double *Q) {
  for (size_t i = 0; i < m->nq; ++i) {
    if (m->qdiv[i] > 0.0) {
      Q[i] /= m->qdiv[i];
    }
  }
  for (size_t i = 0; i < m->nb; ++i) {
    const mbs_body *b = &m->body[i];
    if (b->nrc == 0) {
      continue;
    }
    double f[MBS_NROT];
    for (int k = 0; k < b->nrc; ++k) {
      f[k] = Q[b->q[b->rc[k]]];
    }
    for (int k = 0; k < b->nrc; ++k) {
      double s = 0.0;
      for (int j = 0; j < b->nrc; ++j) {
        s += b->rinv[k * b->nrc + j] * f[j];
      }
      Q[b->q[b->rc[k]]] = s;
    }
  }
}

wr_status wr_mbs_rhs(const wr_mbs *m, const double *x, const double *ext, double *dxdt) {
  if (m == NULL || !m->final || x == NULL || dxdt == NULL) {
    return WR_EINVAL;
  }
  size_t nq = m->nq;
  memcpy(dxdt, x + nq, nq * sizeof *dxdt);
  double *Q = dxdt + nq;
  for (size_t i = 0; i < nq; ++i) {
    Q[i] = ext != NULL ? ext[m->qext[i]] : 0.0;
  }
  for (size_t e = 0; e < m->ne; ++e) {
    wr_mbs_elem_eval(m, &m->el[e], x, Q, dxdt, NULL);
  }
  gyroscopic(m, x, Q);
  accelerations(m, Q);
  return WR_OK;
}

wr_status wr_mbs_energy(const wr_mbs *m, const double *x, double *kinetic, double *potential) {
  if (m == NULL || !m->final || x == NULL) {
    return WR_EINVAL;
  }
  double ek = 0.0;
  for (size_t i = 0; i < m->nb; ++i) {
    double u[6], v[6];
    body_uv(m, (int)i, x, u, v);
    const double *I = m->body[i].p.I;
    ek += 0.5 * m->body[i].p.m * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        ek += 0.5 * v[3 + r] * I[r * 3 + c] * v[3 + c];
      }
    }
  }
  double ep = 0.0;
  for (size_t e = 0; e < m->ne; ++e) {
    wr_mbs_elem_eval(m, &m->el[e], x, NULL, NULL, &ep);
  }
  if (kinetic != NULL) {
    *kinetic = ek;
  }
  if (potential != NULL) {
    *potential = ep;
  }
  return WR_OK;
}
