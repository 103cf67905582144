/* exact/exact_internal.h -- the wr_exact workspace (private; shared by
 * exact_norm.c and exact_tang.c) and its FFT convolutions. */
#ifndef WR_EXACT_EXACT_INTERNAL_H
#define WR_EXACT_EXACT_INTERNAL_H

#include <fftw3.h>

#include "wheelrail/exact.h"

/* History length of the Anderson acceleration of the tangential solver. */
#define WR_EXACT_ANDERSON 8

struct wr_exact {
  int nx, ny;
  double dx, dy;
  wr_material mat;
  unsigned flags; /* of wr_exact_alloc */
  /* capacities of the buffers (wr_exact_resize reuses them when large enough) */
  size_t ncap, nrcap, nccap, tabcap;
  double *tab;   /* influence tables and their corner scratch (setup only) */
  double xc, yc; /* grid centre [m] */
  /* The rigid slip of element I is evaluated at x_I + w_offset dx: 0 (the
   * element centre) is Kalker's and CONTACT's discretisation; 0.5 puts it at
   * the midpoint of the displacement difference (u_I - u_I')/dx.  Private, for
   * the discretisation study in tests/tangential (docs/exact.md). */
  double w_offset;
  /* rolling step dq of the steady-rolling difference [m] (wr_exact_set_rolling_step; dx by
   * default) */
  double dq;
  int lx, ly;    /* padded FFT grid (x fastest, ly rows of lx) */
  size_t nr, nc; /* real and complex sizes: lx*ly, (ly+2)*(lx/2+1) */
  /* Pruned 2-D transforms (the data occupy rows 0..ny-1 of the padded grid),
   * spectra stored transposed, c[kx (ly + 2) + ky] (two unused entries per
   * column against cache-set conflicts of large power-of-two strides), so that both passes are
   * batched transforms of contiguous or unit-stride data (markedly faster than FFTW's strided
   * column transforms, with FFTW_ESTIMATE plans in particular): forward = r2c along x on the ny
   * data rows (fx) or on all ly rows (fxall, kernels), written transposed, then c2c along y (fy, in
   * place); inverse = c2c along y (iy, in place), then c2r along x on the ny rows wanted (ix). */
  fftw_plan fx, fxall, fy, iy, ix;
  double *rin[2], *rout[2]; /* padded real buffers (rin padding always zero) */
  fftw_complex *c[2];       /* spectra */
  /* kernel spectra, scaled by 1/(lx ly): normal A_zz and steady-rolling B */
  fftw_complex *kzz, *kbxx, *kbxy, *kbyy;
  /* real-space tables */
  double *azz; /* A_zz(|k|, |l|), nx*ny, k fastest [m/Pa] */
  /* normal state */
  double *p, *u, *g, *t, *r, *pold;
  int *corr; /* indices of sparse corrections */
  double *cval;
  int have_p;
  double delta;
  double hmin;
  /* tangential state */
  double *qx, *qy, *sx, *sy, *gs; /* traction, slip, traction bound scratch */
  unsigned char *state;
  int have_q;
  /* Anderson acceleration of the tangential fixed-point iteration */
  int am;               /* history length */
  double *adf, *adg;    /* am columns of 2n: differences of residuals and of map values */
  double *af, *ag, *aq; /* residual, map value (current | previous, 4n), iterate (2n) */
  double *sbx, *sby;    /* slip of the current iterate */
  int *cmap;            /* grid index -> index in the contact list, or -1 */
};

/* out = A_zz * in (nx*ny grids; may alias). */
void wr_exact_conv_normal(wr_exact *ws, const double *in, double *out);

/* (ox, oy) = B (ix, iy): steady-rolling slip operator (may alias). */
void wr_exact_conv_tang(wr_exact *ws, const double *ix, const double *iy, double *ox, double *oy);

#endif
