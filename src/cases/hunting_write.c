/* hunting_write.c -- CSV writers of the hunting results (wheelrail/hunting.h):
 * critical speeds, damping against speed, time series, limit cycles.
 *
 * Every writer goes through wr_afile_open/wr_afile_commit (wheelrail/io.h), so
 * a failed write leaves the previous file (or none), never a partial one.
 * Units in files as DESIGN.md asks: the column name carries the unit (km/h,
 * mm, mrad, kN); numbers with %.10g, NaN written "nan".  Text fields (model,
 * method, contact names) through wr_csv_field (wheelrail/csv.h, RFC 4180:
 * quoted when they hold a comma, a quote or a line break), each checked
 * before the file is opened (another control byte: WR_EINVAL, no file). */
#include <math.h>
#include <stdio.h>

#include "core/internal.h"
#include "wheelrail/csv.h"
#include "wheelrail/hunting.h"
#include "wheelrail/io.h"

static void num(FILE *fp, double v) {
  if (isnan(v)) {
    fputs("nan", fp);
  } else {
    fprintf(fp, "%.10g", v);
  }
}

/* A text field that wr_csv_field can write (WR_EINVAL naming it otherwise). */
static wr_status text_ok(const char *path, const char *what, const char *s, wr_error *err) {
  if (wr_csv_check_text(s) != WR_OK) {
    return wr_error_set(err, WR_EINVAL, path, 0, "%s: %s with a control character", what,
                        s == NULL ? "no name" : "a name");
  }
  return WR_OK;
}

/* The table's temporary file (wheelrail/io.h) with its header line (NULL: none). */
static wr_status open_table(const char *path, const char *header, wr_afile **af, FILE **fp,
                            wr_error *err) {
  wr_status st = wr_afile_open(path, af, fp, err);
  if (st == WR_OK && header != NULL) {
    fputs(header, *fp);
  }
  return st;
}

wr_status wr_hunting_critical_write(const char *path, const wr_hunting_critical_row *rows, size_t n,
                                    wr_error *err) {
  if (rows == NULL && n > 0) {
    return wr_error_set(err, WR_EINVAL, path, 0, "no rows");
  }
  for (size_t i = 0; i < n; ++i) {
    if (text_ok(path, "model", rows[i].model, err) != WR_OK ||
        text_ok(path, "method", rows[i].method, err) != WR_OK) {
      return WR_EINVAL;
    }
  }
  wr_afile *af;
  FILE *fp;
  wr_status st = open_table(path, "model,method,critical_speed_kmh\n", &af, &fp, err);
  if (st != WR_OK) {
    return st;
  }
  for (size_t i = 0; i < n; ++i) {
    wr_csv_field(fp, 0, rows[i].model);
    wr_csv_field(fp, 1, rows[i].method);
    fputc(',', fp);
    num(fp, rows[i].vc * 3.6);
    fputc('\n', fp);
  }
  return wr_afile_commit(af, err);
}

wr_status wr_hunting_damping_write(const char *path, const char *model,
                                   const wr_hunting_modes *modes, size_t n, wr_error *err) {
  if ((modes == NULL && n > 0) || model == NULL) {
    return wr_error_set(err, WR_EINVAL, path, 0, "no modes or model name");
  }
  if (text_ok(path, "model", model, err) != WR_OK) {
    return WR_EINVAL;
  }
  wr_afile *af;
  FILE *fp;
  wr_status st =
      open_table(path, "model,speed_kmh,mode,re_1ps,im_radps,freq_Hz,zeta\n", &af, &fp, err);
  if (st != WR_OK) {
    return st;
  }
  for (size_t i = 0; i < n; ++i) {
    for (int k = 0; k < modes[i].n; ++k) {
      wr_csv_field(fp, 0, model);
      fputc(',', fp);
      num(fp, modes[i].V * 3.6);
      fprintf(fp, ",%d,", k + 1);
      num(fp, modes[i].re[k]);
      fputc(',', fp);
      num(fp, modes[i].im[k]);
      fputc(',', fp);
      num(fp, modes[i].freq[k]);
      fputc(',', fp);
      num(fp, modes[i].zeta[k]);
      fputc('\n', fp);
    }
  }
  return wr_afile_commit(af, err);
}

void wr_hunting_series_header(FILE *fp) {
  fputs("t_s,y_mm,psi_mrad,yd_mps,psid_radps,fy_N,mz_Nm", fp);
  static const char *const side[2] = {"left", "right"};
  for (int w = 0; w < 2; ++w) {
    fprintf(fp, ",fy_total_%s_N,fy_creep_%s_N,fx_creep_%s_N,fn_%s_N,fy_flange_%s_N,flange_%s",
            side[w], side[w], side[w], side[w], side[w], side[w]);
  }
  fputc('\n', fp);
}

void wr_hunting_series_row(FILE *fp, const wr_hunting_sample *p) {
  double v[7] = {p->t, p->x[0] * 1e3, p->x[1] * 1e3, p->x[2], p->x[3], p->f.fy, p->f.mz};
  for (int j = 0; j < 7; ++j) {
    if (j) {
      fputc(',', fp);
    }
    num(fp, v[j]);
  }
  for (int w = 0; w < 2; ++w) {
    const wr_hunting_wheel *q = &p->f.wheel[w];
    double u[5] = {q->fy_total, q->fy, q->fx, q->fn, q->fy_flange};
    for (int j = 0; j < 5; ++j) {
      fputc(',', fp);
      num(fp, u[j]);
    }
    fprintf(fp, ",%d", q->flange);
  }
  fputc('\n', fp);
}

wr_status wr_hunting_series_write(const char *path, const wr_hunting_sample *s, size_t n,
                                  wr_error *err) {
  if (s == NULL && n > 0) {
    return wr_error_set(err, WR_EINVAL, path, 0, "no samples");
  }
  wr_afile *af;
  FILE *fp;
  wr_status st = open_table(path, NULL, &af, &fp, err);
  if (st != WR_OK) {
    return st;
  }
  wr_hunting_series_header(fp);
  for (size_t i = 0; i < n; ++i) {
    wr_hunting_series_row(fp, &s[i]);
  }
  return wr_afile_commit(af, err);
}

wr_status wr_hunting_logdec_write(const char *path, const char *model, const char *contact,
                                  const double *V, const double *delta, size_t n, wr_error *err) {
  if (((V == NULL || delta == NULL) && n > 0)) {
    return wr_error_set(err, WR_EINVAL, path, 0, "no speeds or decrements");
  }
  if (text_ok(path, "model", model, err) != WR_OK ||
      text_ok(path, "contact", contact, err) != WR_OK) {
    return WR_EINVAL;
  }
  wr_afile *af;
  FILE *fp;
  wr_status st = open_table(path, "model,contact,speed_kmh,logdec\n", &af, &fp, err);
  if (st != WR_OK) {
    return st;
  }
  for (size_t k = 0; k < n; ++k) {
    wr_csv_field(fp, 0, model);
    wr_csv_field(fp, 1, contact);
    fprintf(fp, ",%.6g,%.9g\n", V[k] * 3.6, delta[k]);
  }
  return wr_afile_commit(af, err);
}

wr_status wr_hunting_cycles_write(const char *path, const char *model, const wr_hunting_cycle *c,
                                  size_t n, wr_error *err) {
  if ((c == NULL && n > 0) || model == NULL) {
    return wr_error_set(err, WR_EINVAL, path, 0, "no cycles or model name");
  }
  if (text_ok(path, "model", model, err) != WR_OK) {
    return WR_EINVAL;
  }
  wr_afile *af;
  FILE *fp;
  wr_status st = open_table(
      path, "model,speed_kmh,y_amp_mm,psi_amp_mrad,freq_Hz,fy_max_kN,fy_flange_max_kN,flange\n",
      &af, &fp, err);
  if (st != WR_OK) {
    return st;
  }
  for (size_t i = 0; i < n; ++i) {
    wr_csv_field(fp, 0, model);
    double v[6] = {c[i].V * 3.6, c[i].y_amp * 1e3,   c[i].psi_amp * 1e3,
                   c[i].freq,    c[i].fy_max * 1e-3, c[i].fyflange_max * 1e-3};
    for (int j = 0; j < 6; ++j) {
      fputc(',', fp);
      num(fp, v[j]);
    }
    fprintf(fp, ",%d\n", c[i].flange);
  }
  return wr_afile_commit(af, err);
}
