/* testutil.c -- see testutil.h. */
#include "testutil.h"

#include <dirent.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "hertz_ref.h"

int wr_test_failures = 0;
int wr_test_checks = 0;

static void report(int ok, const char *file, int line, const char *fmt_what, const char *detail) {
  wr_test_checks++;
  if (!ok) {
    wr_test_failures++;
  }
  printf("%s %s -- %s (%s:%d)\n", ok ? "ok  " : "FAIL", fmt_what, detail, file, line);
}

int wr_check_near(const char *what, double got, double want, double tol, const char *file,
                  int line) {
  char buf[256];
  int ok = isfinite(got) && fabs(got - want) <= tol;
  snprintf(buf, sizeof buf, "got %.10g, want %.10g, |diff| %.3g <= %.3g", got, want,
           fabs(got - want), tol);
  report(ok, file, line, what, buf);
  return ok;
}

int wr_check_rel(const char *what, double got, double want, double rtol, const char *file,
                 int line) {
  char buf[256];
  double rel = fabs(got - want) / fabs(want);
  int ok = isfinite(got) && rel <= rtol;
  snprintf(buf, sizeof buf, "got %.10g, want %.10g, rel diff %.3g <= %.3g", got, want, rel, rtol);
  report(ok, file, line, what, buf);
  return ok;
}

int wr_check_true(const char *what, int cond, const char *file, int line) {
  report(cond != 0, file, line, what, cond ? "true" : "false");
  return cond != 0;
}

int wr_check_status(const char *what, int got, int want, const char *file, int line) {
  char buf[128];
  snprintf(buf, sizeof buf, "status %d, want %d", got, want);
  report(got == want, file, line, what, buf);
  return got == want;
}

const char *wr_test_shared_profile(const char *name) {
  static char path[1024];
  snprintf(path, sizeof path, "%s/data/profiles/%s", WR_SHARED_DIR, name);
  if (access(path, R_OK) != 0) {
    printf("skip: shared profile %s not present (../shared absent)\n", path);
    return NULL;
  }
  return path;
}

const char *wr_test_tmpdir(void) {
  static char dir[1024];
  if (dir[0] == '\0') {
    snprintf(dir, sizeof dir, "%s/test_tmp_%ld", WR_BINARY_DIR, (long)getpid());
    mkdir(dir, 0777);
  }
  return dir;
}

int wr_test_done(void) {
  printf("%d checks, %d failed\n", wr_test_checks, wr_test_failures);
  if (wr_test_checks == 0) {
    return 77;
  }
  return wr_test_failures ? 1 : 0;
}

int wr_test_benchmark_profiles(wr_profile **wheel, wr_profile **rail) {
  wr_error err;
  *wheel = *rail = NULL;
  return CHECK_STATUS("generate S1002", wr_profile_generate("S1002", NULL, wheel, &err), WR_OK) &&
         CHECK_STATUS("generate UIC60-MB", wr_profile_generate("UIC60-MB", NULL, rail, &err),
                      WR_OK);
}

wr_geom *wr_test_benchmark_geom(const wr_profile *wheel, const wr_profile *rail) {
  wr_geom_options go;
  wr_geom_options_default(&go);
  go.max_gap = 1e-3;
  wr_geom *g = NULL;
  wr_error err;
  CHECK_STATUS("benchmark wheelset and track",
               wr_geom_alloc(wheel, wheel, rail, rail, NULL, NULL, &go, &g, &err), WR_OK);
  return g;
}

void wr_test_hunting_linear_exact(const wr_hunting_model *m, double V, const double x0[4], double t,
                                  double x[4]) {
  double A[16], E[16];
  wr_hunting_linear_matrix(m, V, A);
  for (int i = 0; i < 16; ++i) {
    A[i] *= t;
  }
  gsl_matrix_view Av = gsl_matrix_view_array(A, 4, 4), Ev = gsl_matrix_view_array(E, 4, 4);
  gsl_linalg_exponential_ss(&Av.matrix, &Ev.matrix, GSL_PREC_DOUBLE);
  for (int i = 0; i < 4; ++i) {
    x[i] = 0.0;
    for (int j = 0; j < 4; ++j) {
      x[i] += E[i * 4 + j] * x0[j];
    }
  }
}

char *wr_test_read_file(const char *path) {
  FILE *fp = fopen(path, "rb");
  if (fp == NULL) {
    return NULL;
  }
  size_t n = 0, cap = 4096;
  char *buf = malloc(cap);
  while (buf != NULL) {
    n += fread(buf + n, 1, cap - 1 - n, fp);
    if (n < cap - 1) {
      break; /* end of file (or an error: checked below) */
    }
    char *grown = realloc(buf, 2 * cap);
    if (grown == NULL) {
      free(buf);
    }
    buf = grown;
    cap *= 2;
  }
  if (buf != NULL && ferror(fp)) {
    free(buf);
    buf = NULL;
  }
  fclose(fp);
  if (buf != NULL) {
    buf[n] = '\0';
  }
  return buf;
}

int wr_test_count_tmp(const char *dir) {
  DIR *d = opendir(dir);
  int n = 0;
  if (d == NULL) {
    return 0;
  }
  struct dirent *e;
  while ((e = readdir(d)) != NULL) {
    n += strstr(e->d_name, ".tmp.") != NULL;
  }
  closedir(d);
  return n;
}

void wr_test_hertz_gap(const wr_exact *ws, double A, double B, double *h) {
  int nx, ny;
  wr_exact_grid(ws, &nx, &ny, NULL, NULL);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      double x = wr_exact_x(ws, i), y = wr_exact_y(ws, j);
      h[i + nx * j] = A * x * x + B * y * y;
    }
  }
}

wr_exact *wr_test_hertz_ws(const wr_material *m, double a, double b, double N, int nx, int ny,
                           double fac) {
  double A, B;
  hertz_curvatures(a, b, N, m->estar, &A, &B);
  wr_exact *ws = NULL;
  CHECK_STATUS(
      "Hertz workspace: alloc",
      wr_exact_alloc(nx, ny, 2.0 * fac * a / nx, 2.0 * fac * b / ny, m, WR_EXACT_ESTIMATE, &ws),
      WR_OK);
  if (ws == NULL) {
    return NULL;
  }
  double *h = malloc(sizeof(double) * (size_t)nx * (size_t)ny);
  if (!CHECK("Hertz workspace: gap buffer", h != NULL)) {
    wr_exact_free(ws);
    return NULL;
  }
  wr_test_hertz_gap(ws, A, B, h);
  wr_exact_normal r;
  CHECK_STATUS("Hertz workspace: exact normal solve",
               wr_exact_normal_solve(ws, h, WR_EXACT_FORCE, N, NULL, &r), WR_OK);
  free(h);
  return ws;
}

double *wr_test_strips_storage(wr_strips *s, int cap) {
  double *b = calloc(WR_STRIPS_BUFLEN(cap), sizeof *b);
  if (b == NULL || wr_strips_init(s, cap, b) != WR_OK) {
    CHECK("test storage: strips allocated", 0); /* (a check only when it fails) */
    free(b);
    return NULL;
  }
  return b;
}

double *wr_test_patch_storage(wr_patch *p, int cap) {
  double *b = calloc(WR_PATCH_BUFLEN(cap), sizeof *b);
  if (b == NULL || wr_patch_init(p, cap, b) != WR_OK) {
    CHECK("test storage: patch allocated", 0);
    free(b);
    return NULL;
  }
  return b;
}
