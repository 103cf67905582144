/* geometry_table.c -- contact geometry over a range of wheelset positions, and
 * its CSV form (wheelrail/tables.h; text fields through wheelrail/csv.h).  The sweep runs in order
 * of y so that each solve starts from the previous one (the geometry's warm start). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "core/internal.h"
#include "wheelrail/csv.h"
#include "wheelrail/io.h"
#include "wheelrail/tables.h"

void wr_geom_table_free(wr_geom_table *t) {
  if (t == NULL) {
    return;
  }
  free(t->st);
  free(t->status);
  t->st = NULL;
  t->status = NULL;
  t->n = 0;
}

wr_status wr_geom_table_compute_list(wr_geom *g, const double *y, const double *yaw, size_t n,
                                     wr_progress_fn progress, void *user, wr_geom_table *out) {
  out->n = 0;
  out->st = calloc(n ? n : 1, sizeof *out->st);
  out->status = calloc(n ? n : 1, sizeof *out->status);
  if (out->st == NULL || out->status == NULL) {
    wr_geom_table_free(out);
    return WR_ENOMEM;
  }
  out->n = n;
  for (size_t i = 0; i < n; ++i) {
    out->status[i] = wr_geom_solve(g, y[i], yaw[i], &out->st[i]);
    if (progress && progress(user, i + 1, n)) {
      return WR_EINTR;
    }
  }
  return WR_OK;
}

wr_status wr_geom_table_compute(wr_geom *g, double y_from, double y_to, double step, double yaw,
                                wr_progress_fn progress, void *user, wr_geom_table *out) {
  out->n = 0;
  out->st = NULL;
  out->status = NULL;
  if (!isfinite(y_from) || !isfinite(y_to) || !isfinite(yaw) || !(step > 0.0) ||
      !(y_to >= y_from) || (y_to - y_from) / step > 1e7) {
    return WR_EDOM;
  }
  size_t n = (size_t)floor((y_to - y_from) / step * (1.0 + 1e-12) + 1e-6) + 1;
  double *y = malloc(n * sizeof *y), *w = malloc(n * sizeof *w);
  if (y == NULL || w == NULL) {
    free(y);
    free(w);
    return WR_ENOMEM;
  }
  for (size_t i = 0; i < n; ++i) {
    y[i] = y_from + (double)i * step;
    w[i] = yaw;
  }
  wr_status st = wr_geom_table_compute_list(g, y, w, n, progress, user, out);
  free(y);
  free(w);
  return st;
}

const char *wr_flange_zone_name(int zone) {
  static const char *const name[] = {"none", "climb", "tip", "over"};
  return zone >= WR_FLANGE_NONE && zone <= WR_FLANGE_OVER ? name[zone] : "?";
}

wr_flange_zone wr_geom_flange_worst(const wr_geom_state *st) {
  int z = st->flange[WR_LEFT] > st->flange[WR_RIGHT] ? st->flange[WR_LEFT] : st->flange[WR_RIGHT];
  return (wr_flange_zone)z;
}

void wr_geom_csv_header(FILE *fp) {
  fputs(
      "y_mm,yaw_mrad,side,contact,roll_mrad,dz_mm,x_mm,y_wheel_mm,z_wheel_mm,y_rail_mm,"
      "z_rail_mm,angle_mrad,rolling_radius_mm,delta_r_mm,gap_mm,x_track_mm,y_track_mm,"
      "z_track_mm,theta_mrad,k_wheel_lat_1pm,k_wheel_roll_1pm,k_rail_lat_1pm,status,flange",
      fp);
}

void wr_geom_csv_rows(FILE *fp, const wr_geom_state *st, wr_status status) {
  static const char *const side_name[2] = {"left", "right"};
  if (wr_is_error(status) || status == WR_NOCONTACT || st->n[0] + st->n[1] == 0) {
    fprintf(fp, "%.9g,%.9g,,0,,,,,,,,,,,,,,,,,,,%d,\n", st->y * 1e3, st->yaw * 1e3, (int)status);
    return;
  }
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < st->n[k]; ++j) {
      const wr_contact_point *c = &st->c[k][j];
      fprintf(fp, "%.9g,%.9g,", st->y * 1e3, st->yaw * 1e3);
      wr_csv_field(fp, 0, side_name[k]);
      fprintf(fp,
              ",%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,"
              "%.9g,%.9g,%.9g,%.9g,%.9g,%d",
              j + 1, st->roll * 1e3, st->dz * 1e3, c->x * 1e3 + 0.0, c->y_wheel * 1e3,
              c->z_wheel * 1e3, c->y_rail * 1e3, c->z_rail * 1e3, c->angle * 1e3,
              c->rolling_radius * 1e3, st->delta_r * 1e3, c->gap * 1e3, c->x_track * 1e3 + 0.0,
              c->y_track * 1e3, c->z_track * 1e3, c->theta * 1e3 + 0.0, c->k_wheel_lat,
              c->k_wheel_roll, c->k_rail_lat, (int)status);
      wr_csv_field(fp, 1, wr_flange_zone_name(st->flange[k]));
      fputc('\n', fp);
    }
  }
}

wr_status wr_geom_table_write_csv(const wr_geom_table *t, const char *path, wr_error *err) {
  wr_afile *af;
  FILE *fp;
  wr_status st = wr_afile_open(path, &af, &fp, err);
  if (st != WR_OK) {
    return st;
  }
  wr_geom_csv_header(fp);
  fputc('\n', fp);
  for (size_t i = 0; i < t->n; ++i) {
    wr_geom_csv_rows(fp, &t->st[i], t->status[i]);
  }
  return wr_afile_commit(af, err);
}
