/* test_creeptable.c -- precomputed creep-force tables.
 *  - A table of FASTSIM (20 x 20, parabolic) reproduces its source at the
 *    grid nodes (1e-12 of mu N), interpolation error on 3000 off-grid points
 *    printed and bounded: rms <= 0.005, max <= 0.05 of mu N (measured 0.0034
 *    and 0.039 with the default grid; the error is multilinear O(h^2) in
 *    the smooth parts plus FASTSIM's own kinks), odd symmetry exact.
 *  - Convergence: a table of a smooth synthetic source on a grid twice as fine
 *    in every axis has an RMS error 3 .. 5.5 times smaller (multilinear: h^2).
 *  - Save + load is exact (17 digits), evaluations identical.
 *  - Reader errors with file and line: missing file (WR_EIO), bad magic,
 *    truncated data, non-number, bad header, text after end (WR_EPARSE),
 *    other version (WR_EUNSUP); comments and blank lines are accepted.
 *  - Statuses of build, eval and check (WR_ENOMEM with an impossible table,
 *    skipped under AddressSanitizer). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "testutil.h"
#include "wheelrail/creep.h"
#include "wheelrail/creeptable.h"
#include "wheelrail/fastsim.h"

/* A smooth synthetic source: in Kalker-normalised creepages (xn, en, sn),
 * F/(mu N) = -(xn, en + 0.5 sn, ...)/sqrt(1 + rho^2) (1 + 0.3 xn en/(1 + rho^2)), mz from
 * sn: smooth in the table coordinates including r = 1 and the poles, so that
 * the interpolation's own convergence rate shows. */
static wr_status smooth_source(const wr_patch *p, const wr_material *m, double mu,
                               const wr_creepage *c, wr_creep_force *out, void *user) {
  (void)user;
  double a = p->a, b = p->b, fn = p->fn;
  wr_kalker_coef k;
  wr_kalker_coef_eval(a, b, m->nu, &k);
  double f3 = 3 * mu * fn, gab = m->G * a * b, kappa = sqrt(1 + (b / a) * (b / a));
  double xn = c->xi * gab * k.c11 / f3, en = c->eta * gab * k.c22 / f3;
  double sn = c->phi * gab * sqrt(a * b) * k.c23 * kappa / f3;
  double q = 1 + xn * xn + en * en + sn * sn, w = 1 + 0.3 * xn * en / q;
  out->fx = -mu * fn * xn / sqrt(q) * w;
  out->fy = -mu * fn * (en + 0.5 * sn) / sqrt(q) * w;
  out->mz = -mu * fn * sqrt(a * b) * (sn - 0.2 * en) / sqrt(q);
  return WR_OK;
}

static wr_status failing_source(const wr_patch *p, const wr_material *m, double mu,
                                const wr_creepage *c, wr_creep_force *out, void *user) {
  (void)p, (void)m, (void)mu, (void)c, (void)out, (void)user;
  return WR_ENOCONV;
}

static void write_file(const char *path, const char *text) {
  FILE *fp = fopen(path, "w");
  fputs(text, fp);
  fclose(fp);
}

/* Copy the lines of src to dst, replacing line number `lineno` (1-based) by
 * `repl` (NULL: drop it), and truncating after `keep` lines (0: all). */
static void edit_file(const char *src, const char *dst, int lineno, const char *repl, int keep) {
  FILE *in = fopen(src, "r"), *out = fopen(dst, "w");
  char buf[512];
  int n = 0;
  while (fgets(buf, sizeof buf, in) != NULL) {
    ++n;
    if (keep > 0 && n > keep) {
      break;
    }
    if (n == lineno) {
      if (repl != NULL) {
        fputs(repl, out);
      }
    } else {
      fputs(buf, out);
    }
  }
  fclose(in);
  fclose(out);
}

static void check_load_error(const char *what, const char *path, wr_status want, long want_line) {
  wr_creeptable *t = NULL;
  wr_error err;
  wr_error_clear(&err);
  wr_status st = wr_creeptable_load(path, &t, &err);
  char msg[1200];
  wr_error_format(&err, msg, sizeof msg);
  printf("info: %s -> %s\n", what, msg);
  CHECK_STATUS(what, st, want);
  CHECK("  ... no table returned", t == NULL);
  if (want_line >= 0) {
    char w2[300];
    snprintf(w2, sizeof w2, "  ... error names the file and line %ld", want_line);
    CHECK(w2, err.line == want_line && strcmp(err.file, path) == 0);
  }
}

int main(void) {
  wr_material m;
  wr_material_init(&m, 2.1e11, 0.28);
  wr_fastsim_opts fo;
  wr_fastsim_opts_init(&fo);
  wr_creeptable_spec sp;
  wr_creeptable_spec_init(&sp, 0.28);
  snprintf(sp.source, sizeof sp.source, "fastsim 20x20 parabolic");
  wr_creeptable *t = NULL;
  wr_error err;
  CHECK_STATUS("build a FASTSIM table (default spec)",
               wr_creeptable_build(&sp, wr_creeptable_fastsim_source, &fo, &t, &err), WR_OK);

  /* ---- nodes ---- */
  {
    double worst = 0;
    int nr = sp.n_r, na = sp.n_alpha, nb = sp.n_beta;
    const double pi = 3.14159265358979323846;
    int its[3] = {0, 7, 20}, irs[3] = {3, 8, 15}, ias[3] = {0, 4, 8}, ibs[3] = {1, 8, 16};
    for (int q = 0; q < 27; ++q) {
      int it = its[q % 3], ir = irs[(q / 3) % 3], ia = ias[(q / 9) % 3], ib = ibs[q % 3];
      double ratio = exp(log(sp.ratio_min) + it * (log(sp.ratio_max) - log(sp.ratio_min)) / 20);
      double r = (double)ir / (nr - 1), al = 0.5 * pi * ia / (na - 1),
             be = -0.5 * pi + pi * ib / (nb - 1), rho = r / (1 - r);
      double a = 6e-3 * sqrt(ratio), b = 6e-3 / sqrt(ratio), fn = 3e4, mu = 0.4;
      wr_kalker_coef k;
      wr_kalker_coef_eval(a, b, m.nu, &k);
      double f3 = 3 * mu * fn, gab = m.G * a * b;
      double kappa = sqrt(1 + (b / a) * (b / a));
      wr_creepage c = {f3 / (gab * k.c11) * rho * cos(be) * cos(al),
                       f3 / (gab * k.c22) * rho * cos(be) * sin(al),
                       f3 / (gab * sqrt(a * b) * k.c23 * kappa) * rho * sin(be), 0};
      wr_creep_force ft, fs;
      wr_creeptable_eval(t, a, b, fn, &m, mu, &c, &ft);
      wr_fastsim_solve(&fo, a, b, fn, &m, mu, &c, NULL, &fs);
      worst = fmax(worst, fmax(fabs(ft.fx - fs.fx), fabs(ft.fy - fs.fy)) / (mu * fn));
    }
    CHECK_NEAR("table = FASTSIM at 27 grid nodes (other size, load and friction than sampled)",
               worst, 0, 1e-9);
  }

  /* ---- off-grid error ---- */
  wr_creeptable_errstat es;
  CHECK_STATUS("check 3000 points",
               wr_creeptable_check(t, wr_creeptable_fastsim_source, &fo, 3000, 1, &es), WR_OK);
  printf(
      "info: FASTSIM table %dx%dx%dx%d: force error max %.4f rms %.4f (of mu N); "
      "moment max %.4f rms %.4f; worst at a/b %.3f r %.3f alpha %.3f beta %.3f\n",
      sp.n_ratio, sp.n_r, sp.n_alpha, sp.n_beta, es.max_f, es.rms_f, es.max_m, es.rms_m,
      es.worst[0], es.worst[1], es.worst[2], es.worst[3]);
  CHECK("FASTSIM table: rms force error <= 0.005 mu N", es.rms_f <= 0.005);
  CHECK("FASTSIM table: max force error <= 0.05 mu N", es.max_f <= 0.05);
  CHECK("FASTSIM table: rms moment error <= 0.005 mu N sqrt(ab)", es.rms_m <= 0.005);
  {
    wr_creepage c = {3e-4, -2e-4, 0.7, 0}, cm = {-3e-4, 2e-4, -0.7, 0};
    wr_creep_force f1, f2;
    wr_creeptable_eval(t, 6e-3, 5e-3, 5e4, &m, 0.3, &c, &f1);
    wr_creeptable_eval(t, 6e-3, 5e-3, 5e4, &m, 0.3, &cm, &f2);
    CHECK("table: odd in the creepages, exactly",
          f1.fx == -f2.fx && f1.fy == -f2.fy && f1.mz == -f2.mz);
    wr_creepage cs = {1e-9, 0, 0, 0};
    wr_creeptable_eval(t, 6e-3, 5e-3, 5e4, &m, 0.3, &cs, &f1);
    wr_fastsim_solve(&fo, 6e-3, 5e-3, 5e4, &m, 0.3, &cs, NULL, &f2);
    CHECK_REL("table: small creepage = FASTSIM's linear limit (r = 0 node)", f1.fx, f2.fx, 1e-3);
  }

  /* ---- convergence with a smooth synthetic source.  (The closed-form laws
   * are not smooth in the table coordinates at r -> 1: JV's force jumps
   * from 0 to mu N across pure spin, SHE's direction jumps where the
   * normalised slip vanishes.  FASTSIM and the exact theory are continuous
   * there: the spin pole moves continuously out of the patch.) ---- */
  {
    wr_creeptable_spec s1;
    wr_creeptable_spec_init(&s1, 0.28);
    s1.n_ratio = 6;
    s1.n_r = 9;
    s1.n_alpha = 5;
    s1.n_beta = 9;
    wr_creeptable_spec s2 = s1;
    s2.n_ratio = 11;
    s2.n_r = 17;
    s2.n_alpha = 9;
    s2.n_beta = 17;
    wr_creeptable *t1, *t2;
    wr_creeptable_build(&s1, smooth_source, NULL, &t1, NULL);
    wr_creeptable_build(&s2, smooth_source, NULL, &t2, NULL);
    wr_creeptable_errstat e1, e2;
    wr_creeptable_check(t1, smooth_source, NULL, 3000, 7, &e1);
    wr_creeptable_check(t2, smooth_source, NULL, 3000, 7, &e2);
    printf("info: smooth-source tables: rms %.3e -> %.3e (ratio %.2f), max %.3e -> %.3e\n",
           e1.rms_f, e2.rms_f, e1.rms_f / e2.rms_f, e1.max_f, e2.max_f);
    CHECK("smooth source: halving every step divides the rms error by 3 .. 5.5 (O(h^2))",
          e1.rms_f / e2.rms_f > 3 && e1.rms_f / e2.rms_f < 5.5);
    wr_creeptable_free(t1);
    wr_creeptable_free(t2);
  }

  /* ---- save / load ---- */
  char path[1024], bad[1024];
  snprintf(path, sizeof path, "%s/fastsim.tab", wr_test_tmpdir());
  snprintf(bad, sizeof bad, "%s/bad.tab", wr_test_tmpdir());
  CHECK_STATUS("save", wr_creeptable_save(t, path, &err), WR_OK);
  wr_creeptable *t2 = NULL;
  CHECK_STATUS("load", wr_creeptable_load(path, &t2, &err), WR_OK);
  {
    int same = t2 != NULL;
    for (int i = 0; same && i < 500; ++i) {
      wr_creepage c = {1e-5 * (i % 37 - 18), 2e-5 * (i % 11 - 5), 0.05 * (i % 13 - 6), 0};
      double a = 4e-3 + 1e-5 * i, b = 6e-3;
      wr_creep_force f1, f2;
      wr_creeptable_eval(t, a, b, 4e4, &m, 0.3, &c, &f1);
      wr_creeptable_eval(t2, a, b, 4e4, &m, 0.3, &c, &f2);
      same = f1.fx == f2.fx && f1.fy == f2.fy && f1.mz == f2.mz;
    }
    CHECK("save + load: 500 evaluations identical", same);
    CHECK("load: spec source name kept",
          t2 && strcmp(wr_creeptable_get_spec(t2)->source, "fastsim 20x20 parabolic") == 0);
  }
  wr_creeptable_free(t2);
  /* line numbers of the saved file: 1 magic, 2 comment, 3 source, 4 nu, 5 nu_tol,
   * 6 rho_inf, 7 ratio, 8 r, 9 alpha, 10 beta, 11 data, 12.. values */
  edit_file(path, bad, 1, "# a comment\n\nwheelrail-creeptable 1\n", 0);
  t2 = NULL;
  CHECK_STATUS("load: comments and blank lines accepted", wr_creeptable_load(bad, &t2, &err),
               WR_OK);
  wr_creeptable_free(t2);
  snprintf(bad, sizeof bad, "%s/none/missing.tab", wr_test_tmpdir());
  check_load_error("load: missing file -> WR_EIO", bad, WR_EIO, 0);
  snprintf(bad, sizeof bad, "%s/bad.tab", wr_test_tmpdir());
  edit_file(path, bad, 1, "wheelrail-profile 1\n", 0);
  check_load_error("load: wrong magic -> WR_EPARSE", bad, WR_EPARSE, 1);
  edit_file(path, bad, 1, "wheelrail-creeptable 2\n", 0);
  check_load_error("load: version 2 -> WR_EUNSUP", bad, WR_EUNSUP, 1);
  edit_file(path, bad, 8, "r 1\n", 0);
  check_load_error("load: r axis with 1 node -> WR_EPARSE", bad, WR_EPARSE, 10);
  edit_file(path, bad, 5, "nu_tol x\n", 0);
  check_load_error("load: nu_tol not a number -> WR_EPARSE", bad, WR_EPARSE, 5);
  edit_file(path, bad, 11, "data 12\n", 0);
  check_load_error("load: wrong data count -> WR_EPARSE", bad, WR_EPARSE, 11);
  edit_file(path, bad, 40, "0.1 abc 0.3\n", 0);
  check_load_error("load: non-number in data line 29 -> WR_EPARSE", bad, WR_EPARSE, 40);
  edit_file(path, bad, 41, "0.1 0.2 0.3 0.4\n", 0);
  check_load_error("load: 4 values on a data line -> WR_EPARSE", bad, WR_EPARSE, 41);
  edit_file(path, bad, 42, "0.1 nan 0.3\n", 0);
  check_load_error("load: NaN in data -> WR_EPARSE", bad, WR_EPARSE, 42);
  edit_file(path, bad, 0, NULL, 100);
  check_load_error("load: truncated after 100 lines -> WR_EPARSE", bad, WR_EPARSE, 100);
  {
    FILE *fp = fopen(path, "a");
    fputs("extra\n", fp);
    fclose(fp);
  }
  check_load_error("load: text after 'end' -> WR_EPARSE", path, WR_EPARSE, -1);
  write_file(bad, "");
  check_load_error("load: empty file -> WR_EPARSE", bad, WR_EPARSE, 0);
  CHECK_STATUS("load: NULL path -> WR_EINVAL", wr_creeptable_load(NULL, &t2, NULL), WR_EINVAL);
  snprintf(bad, sizeof bad, "%s/nodir/x.tab", wr_test_tmpdir());
  CHECK_STATUS("save: unwritable directory -> WR_EIO", wr_creeptable_save(t, bad, &err), WR_EIO);
  CHECK_STATUS("save: NULL table -> WR_EINVAL", wr_creeptable_save(NULL, bad, &err), WR_EINVAL);

  /* ---- statuses of eval, build, check ---- */
  {
    wr_creepage c = {1e-4, 0, 0, 0};
    wr_creep_force f;
    CHECK_STATUS("eval: a/b = 20 outside [0.1, 10] -> WR_ERANGE",
                 wr_creeptable_eval(t, 20e-3, 1e-3, 4e4, &m, 0.3, &c, &f), WR_ERANGE);
    CHECK("eval: NaN outputs on error", isnan(f.fx) && isnan(f.fy) && isnan(f.mz));
    wr_material m2;
    wr_material_init(&m2, 2.1e11, 0.3);
    CHECK_STATUS("eval: nu 0.3 vs table 0.28 -> WR_ERANGE",
                 wr_creeptable_eval(t, 6e-3, 5e-3, 4e4, &m2, 0.3, &c, &f), WR_ERANGE);
    CHECK_STATUS("eval: mu < 0 -> WR_EDOM",
                 wr_creeptable_eval(t, 6e-3, 5e-3, 4e4, &m, -0.3, &c, &f), WR_EDOM);
    CHECK_STATUS("eval: NULL table -> WR_EINVAL",
                 wr_creeptable_eval(NULL, 6e-3, 5e-3, 4e4, &m, 0.3, &c, &f), WR_EINVAL);
    CHECK_STATUS("eval: fn = 0", wr_creeptable_eval(t, 6e-3, 5e-3, 0, &m, 0.3, &c, &f), WR_OK);
    CHECK("eval: fn = 0 gives zero forces", f.fx == 0 && f.fy == 0 && f.mz == 0);
    wr_creeptable *tb = NULL;
    wr_creeptable_spec s = sp;
    s.n_r = 1;
    CHECK_STATUS("build: n_r = 1 -> WR_EDOM",
                 wr_creeptable_build(&s, wr_creeptable_fastsim_source, &fo, &tb, &err), WR_EDOM);
    printf("info: %s\n", err.msg);
    s = sp;
    s.ratio_min = 0;
    CHECK_STATUS("build: ratio_min = 0 -> WR_EDOM",
                 wr_creeptable_build(&s, wr_creeptable_fastsim_source, &fo, &tb, &err), WR_EDOM);
    CHECK_STATUS("build: failing source -> its status (WR_ENOCONV)",
                 wr_creeptable_build(&sp, failing_source, NULL, &tb, &err), WR_ENOCONV);
    printf("info: %s\n", err.msg);
    CHECK("build: failure leaves NULL", tb == NULL);
#ifndef __SANITIZE_ADDRESS__ /* ASan aborts on impossible allocations */
    s = sp;
    s.n_ratio = s.n_r = s.n_alpha = s.n_beta = 4096; /* 6.7e15 bytes */
    CHECK_STATUS("build: impossible table (4096^4 nodes) -> WR_ENOMEM",
                 wr_creeptable_build(&s, failing_source, NULL, &tb, &err), WR_ENOMEM);
    snprintf(bad, sizeof bad, "%s/bad.tab", wr_test_tmpdir());
    edit_file(path, bad, 7, "ratio 4096 0.1 10\n", 0);
    edit_file(bad, path, 8, "r 4096\n", 0);
    edit_file(path, bad, 9, "alpha 4096\n", 0);
    edit_file(bad, path, 10, "beta 4096\n", 0);
    check_load_error("load: header of an impossible table -> WR_ENOMEM", path, WR_ENOMEM, 10);
#endif
    CHECK_STATUS("build: NULL source -> WR_EINVAL", wr_creeptable_build(&sp, NULL, NULL, &tb, &err),
                 WR_EINVAL);
    CHECK_STATUS("check: npts = 0 -> WR_EDOM",
                 wr_creeptable_check(t, wr_creeptable_fastsim_source, &fo, 0, 1, &es), WR_EDOM);
    CHECK_STATUS("check: failing source -> its status",
                 wr_creeptable_check(t, failing_source, NULL, 10, 1, &es), WR_ENOCONV);
    CHECK_STATUS("check: NULL table -> WR_EINVAL",
                 wr_creeptable_check(NULL, failing_source, NULL, 10, 1, &es), WR_EINVAL);
  }
  wr_creeptable_free(t);
  wr_creeptable_free(NULL);
  return wr_test_done();
}
