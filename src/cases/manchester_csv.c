/* manchester_csv.c -- the Manchester benchmark's CSV rows (wheelrail/manchester.h):
 * one row per contact patch (case A-1 columns, plus the creep columns of case
 * A-2), the patches strip by strip, and the tangential stress of every
 * element from FASTSIM and from Kalker's exact theory; the files of a
 * combination, opened and committed atomically (wheelrail/io.h).  Numbers through the
 * CSV writer (wheelrail/csv.h: NaN as an empty field, %.9g). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cases/manchester_internal.h"
#include "core/internal.h"
#include "wheelrail/csv.h"
#include "wheelrail/exact.h"
#include "wheelrail/fastsim.h"

/* The CSVs' side column, index WR_LEFT, WR_RIGHT. */
static const char *const side_name[2] = {"left", "right"};

/* ",%.9g" or "," for NaN (wheelrail/csv.h) */
static void num(FILE *fp, double v) {
  wr_csv_number(fp, 1, v, 9);
}

/* The leading key fields of a row: case, model[, tangential], step[, side,
 * contact], through the CSV writer (RFC 4180 text fields). */
static void row_keys(FILE *fp, wr_mb_case c, wr_normal_model m, const char *tang, int step,
                     const char *side, int contact) {
  wr_csv_field(fp, 0, wr_mb_case_name(c));
  wr_csv_field(fp, 1, wr_normal_model_name(m));
  if (tang != NULL) {
    wr_csv_field(fp, 1, tang);
  }
  fprintf(fp, ",%d", step);
  if (side != NULL) {
    wr_csv_field(fp, 1, side);
    fprintf(fp, ",%d", contact);
  }
}

void mb_csv_header(FILE *fp, int a2) {
  fputs(
      "case,model,step,y_mm,yaw_mrad,side,contact,roll_mrad,dz_mm,x_mm,y_wheel_mm,z_wheel_mm,"
      "y_rail_mm,z_rail_mm,angle_mrad,rolling_radius_mm,delta_r_mm,fn_N,area_mm2,a_mm,b_mm,"
      "a_over_b,p0_MPa,elliptic,approach_mm,x_p0_mm,u_p0_mm,balance,status",
      fp);
  if (a2) {
    fputs(
        ",tangential,omega_rad_s,xi,eta,phi_1pm,fx_N,fy_N,mz_Nm,fx_track_N,fy_track_N,"
        "fz_track_N,creep_status",
        fp);
  }
  fputc('\n', fp);
}

/* The creep columns of a row (case A-2): model tang's result rc of patch
 * within rr (creep solve status rst); empty where it has none. */
static void creep_columns(FILE *fp, int tang, const wr_rolling_result *rr,
                          const wr_rolling_contact *rc, wr_status rst) {
  int ok = !wr_is_error(rst) && !wr_is_error(rc->status) && rc->status != WR_NOCONTACT;
  wr_csv_field(fp, 1, wr_creep_model_name((wr_creep_model)tang));
  num(fp, ok ? rr->omega : NAN);
  num(fp, ok ? rc->creep.xi : NAN);
  num(fp, ok ? rc->creep.eta : NAN);
  num(fp, ok ? rc->creep.phi : NAN);
  num(fp, ok ? rc->f.fx : NAN);
  num(fp, ok ? rc->f.fy : NAN);
  num(fp, ok ? rc->f.mz : NAN);
  num(fp, ok ? rc->f_track[0] : NAN);
  num(fp, ok ? rc->f_track[1] : NAN);
  num(fp, ok ? rc->f_track[2] : NAN);
  fprintf(fp, ",%d", (int)(wr_is_error(rst) ? rst : rc->status));
}

/* One row per loaded patch of the current solution. */
void mb_csv_rows(FILE *fp, wr_mb_case c, wr_normal_model m, int step, const wr_load *L,
                 wr_status st, int tang, const wr_rolling_result *rr, wr_status rst) {
  const wr_geom_state *s = wr_load_state(L);
  wr_load_info info;
  wr_load_get_info(L, &info);
  int rows = 0;
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < wr_load_count(L, k); ++j) {
      const wr_patch *p = wr_load_patch(L, k, j);
      if (!(p->fn > 0.0) && !(j == 0 && wr_is_error(st))) {
        continue;
      }
      const wr_contact_point *cp = &s->c[k][j];
      row_keys(fp, c, m, NULL, step, NULL, 0);
      num(fp, s->y * 1e3);
      num(fp, s->yaw * 1e3);
      wr_csv_field(fp, 1, side_name[k]);
      fprintf(fp, ",%d", j + 1);
      num(fp, s->roll * 1e3);
      num(fp, s->dz * 1e3);
      num(fp, cp->x * 1e3 + 0.0);
      num(fp, cp->y_wheel * 1e3);
      num(fp, cp->z_wheel * 1e3);
      num(fp, cp->y_rail * 1e3);
      num(fp, cp->z_rail * 1e3);
      num(fp, cp->angle * 1e3);
      num(fp, cp->rolling_radius * 1e3);
      num(fp, s->delta_r * 1e3);
      num(fp, p->fn);
      num(fp, p->area * 1e6);
      num(fp, p->a * 1e3);
      num(fp, p->b * 1e3);
      num(fp, p->elliptic ? p->a / p->b : NAN);
      num(fp, p->p0 * 1e-6);
      fprintf(fp, ",%d", p->elliptic ? 1 : 0);
      num(fp, p->delta * 1e3);
      num(fp, p->x_p0 * 1e3 + 0.0);
      num(fp, p->u_p0 * 1e3 + 0.0);
      wr_csv_field(
          fp, 1,
          info.balance == WR_LOAD_FULL ? (m == WR_NORMAL_HERTZ ? "statics" : "full") : "vertical");
      fprintf(fp, ",%d", (int)(wr_is_error(st) ? st : wr_load_patch_status(L, k, j)));
      if (tang >= 0) {
        creep_columns(fp, tang, rr, &rr->c[k][j], rst);
      }
      fputc('\n', fp);
      rows++;
    }
  }
  if (rows == 0) {
    row_keys(fp, c, m, NULL, step, NULL, 0);
    num(fp, s->y * 1e3);
    num(fp, s->yaw * 1e3);
    fprintf(fp, ",,0,,,,,,,,,,,,,,,,,,,,,,,%d", (int)st);
    if (tang >= 0) {
      wr_csv_field(fp, 1, wr_creep_model_name((wr_creep_model)tang));
      fprintf(fp, ",,,,,,,,,,,%d", (int)rst);
    }
    fputc('\n', fp);
  }
}

/* FASTSIM's traction map of every loaded patch (case A-2, fastsim). */
void mb_traction_rows(FILE *fp, wr_mb_case c, wr_normal_model m, int step, wr_load *L,
                      const wr_material *mat, const wr_rolling_options *ro,
                      const wr_rolling_result *rr) {
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < wr_load_count(L, k); ++j) {
      const wr_patch *p = wr_load_patch(L, k, j);
      if (!(p->fn > 0.0)) {
        continue;
      }
      wr_fastsim_opts fo;
      wr_fastsim_opts_init(&fo);
      if (ro->creep.fastsim) {
        fo = *ro->creep.fastsim;
      }
      int ny = p->elliptic ? fo.ny : p->nstrip;
      wr_fastsim_map *map = NULL;
      if (wr_fastsim_map_alloc(fo.nx, ny, &map) != WR_OK) {
        continue;
      }
      wr_rolling_options o = *ro;
      o.creep.map = map;
      wr_rolling_contact rc;
      if (wr_rolling_patch_forces(L, mat, &o, k, j, rr->omega, &rc) == WR_OK) {
        for (int e = 0; e < map->nx * map->ny; ++e) {
          if (map->state[e] == WR_FASTSIM_EXTERIOR || !(map->da[e] > 0.0)) {
            continue;
          }
          row_keys(fp, c, m, "fastsim", step, side_name[k], j + 1);
          fprintf(fp, ",%.6g,%.6g,%.6g,%.6g,%.6g", map->x[e] * 1e3, map->u[e] * 1e3,
                  map->pn[e] * 1e-6, map->px[e] * 1e-6, map->py[e] * 1e-6);
          wr_csv_field(fp, 1, map->state[e] == WR_FASTSIM_ADHESION ? "adhesion" : "slip");
          fputc('\n', fp);
        }
      }
      wr_fastsim_map_free(map);
    }
  }
}

/* Exact creep: the traction of every element in contact (the workspaces
 * hold the solution at the free-rolling Omega). */
void mb_exact_traction_rows(FILE *fp, wr_mb_case c, wr_normal_model m, int step, const wr_load *L) {
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < wr_load_count(L, k); ++j) {
      const wr_exact *ws = wr_load_exact_solution(L, k, j);
      if (ws == NULL) {
        continue; /* no tangential solution of this position */
      }
      int nx, ny;
      double dx, dy;
      wr_exact_grid(ws, &nx, &ny, &dx, &dy);
      const double *p = wr_exact_pressure(ws), *qx = wr_exact_traction_x(ws),
                   *qy = wr_exact_traction_y(ws);
      const unsigned char *es = wr_exact_state(ws);
      for (int jj = 0; jj < ny; ++jj) {
        for (int ii = 0; ii < nx; ++ii) {
          size_t e = (size_t)ii + (size_t)nx * (size_t)jj;
          if (es[e] == WR_EXACT_EXTERIOR || !(p[e] > 0.0)) {
            continue;
          }
          row_keys(fp, c, m, "exact", step, side_name[k], j + 1);
          fprintf(fp, ",%.6g,%.6g,%.6g,%.6g,%.6g", wr_exact_x(ws, ii) * 1e3,
                  wr_exact_y(ws, jj) * 1e3, p[e] * 1e-6, qx[e] * 1e-6, qy[e] * 1e-6);
          wr_csv_field(fp, 1, es[e] == WR_EXACT_ADHESION ? "adhesion" : "slip");
          fputc('\n', fp);
        }
      }
    }
  }
}

void mb_patch_rows(FILE *fp, wr_mb_case c, wr_normal_model m, int step, const wr_load *L) {
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < wr_load_count(L, k); ++j) {
      const wr_patch *p = wr_load_patch(L, k, j);
      if (!(p->fn > 0.0)) {
        continue;
      }
      for (int i = 0; i < p->nstrip; ++i) {
        if (!(p->pm[i] > 0.0) || !(p->xr[i] > p->xl[i])) {
          continue;
        }
        row_keys(fp, c, m, NULL, step, side_name[k], j + 1);
        fprintf(fp, ",%.6g,%.6g,%.6g,%.6g,%.6g\n", p->u[i] * 1e3, p->du * 1e3, p->xl[i] * 1e3,
                p->xr[i] * 1e3, p->pm[i] * 1e-6);
      }
    }
  }
}

/* "dir/name", malloc'd (a directory of any length: no fixed buffer). */
static char *join_path(const char *dir, const char *name) {
  size_t n = strlen(dir) + strlen(name) + 2;
  char *path = malloc(n);
  if (path != NULL) {
    snprintf(path, n, "%s/%s", dir, name);
  }
  return path;
}

wr_status mb_open_in(const char *dir, const char *name, wr_afile **af, FILE **fp, wr_error *err) {
  *af = NULL;
  char *path = join_path(dir, name);
  if (path == NULL) {
    return wr_error_set(err, WR_ENOMEM, dir, 0, "out of memory");
  }
  wr_status st = wr_afile_open(path, af, fp, err);
  free(path);
  return st;
}

wr_status mb_write_profile(const wr_profile *p, const char *dir, const char *name, wr_error *err) {
  char *path = join_path(dir, name);
  if (path == NULL) {
    return wr_error_set(err, WR_ENOMEM, dir, 0, "out of memory");
  }
  wr_status st = wr_profile_write(p, path, err);
  free(path);
  return st;
}

wr_status mb_files_open(mb_files *f, const char *dir, const mb_combo *cb, const char *base,
                        wr_error *err) {
  char name[200];
  memset(f, 0, sizeof *f);
  snprintf(name, sizeof name, "%s.csv", base);
  wr_status st = mb_open_in(dir, name, &f->caf, &f->cp, err);
  if (st == WR_OK && cb->t < 0) {
    snprintf(name, sizeof name, "%s_patches.csv", base);
    st = mb_open_in(dir, name, &f->paf, &f->pp, err);
  }
  if (st == WR_OK && (cb->t == WR_CREEP_FASTSIM || cb->t == WR_CREEP_EXACT)) {
    snprintf(name, sizeof name, "%s_%s_%s_traction.csv", wr_mb_case_name(cb->c),
             wr_normal_model_name(cb->m), wr_creep_model_name((wr_creep_model)cb->t));
    st = mb_open_in(dir, name, &f->taf, &f->tp, err);
  }
  if (st != WR_OK) {
    mb_files_abort(f);
    return st;
  }
  mb_csv_header(f->cp, cb->t >= 0);
  if (f->pp) {
    fputs("case,model,step,side,contact,u_mm,du_mm,xl_mm,xr_mm,pmax_MPa\n", f->pp);
  }
  if (f->tp) {
    fputs("case,model,tangential,step,side,contact,x_mm,u_mm,p_MPa,px_MPa,py_MPa,state\n", f->tp);
  }
  return WR_OK;
}

wr_status mb_files_commit(mb_files *f, wr_error *err) {
  wr_afile **af[3] = {&f->caf, &f->paf, &f->taf};
  wr_status st = WR_OK;
  for (int i = 0; i < 3; ++i) {
    if (st == WR_OK && *af[i] != NULL) {
      st = wr_afile_commit(*af[i], err);
      *af[i] = NULL;
    }
  }
  mb_files_abort(f);
  return st;
}

void mb_files_abort(mb_files *f) {
  wr_afile_abort(f->caf);
  wr_afile_abort(f->paf);
  wr_afile_abort(f->taf);
  memset(f, 0, sizeof *f);
}

void mb_rows(const mb_files *f, const mb_combo *cb, int k, wr_status ls,
             const wr_rolling_result *rr, wr_status rs) {
  mb_csv_rows(f->cp, cb->c, cb->m, k, cb->L, ls, cb->t, rr, rs);
  if (f->pp) {
    mb_patch_rows(f->pp, cb->c, cb->m, k, cb->L);
  }
  if (f->tp && !wr_is_error(rs)) {
    if (cb->t == WR_CREEP_EXACT) {
      mb_exact_traction_rows(f->tp, cb->c, cb->m, k, cb->L);
    } else {
      mb_traction_rows(f->tp, cb->c, cb->m, k, cb->L, cb->mat, &cb->ro, rr);
    }
  }
}
