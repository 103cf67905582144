/* manchester.c -- the Manchester contact benchmark, case A-1 (normal contact)
 * (seed 001 sec. 6.1, tables 6.2 and 6.3; wheelrail/manchester.h).
 *
 * For each selected sub-case and normal model the 21 positions are solved in
 * order (each from the last, as the benchmark's sweep), written one row per
 * contact patch, and then the whole sub-case is repeated timing_runs times
 * for the benchmark's "computational time for 1000 runs", measured as CPU
 * time of this process.  The report collects every output of table 6.3. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "core/internal.h"
#include "wheelrail/io.h"
#include "wheelrail/manchester.h"

static const char *const case_names[WR_MB_NCASES] = {"A1.1", "A1.2", "A2.1", "A2.2"};

const char *wr_mb_case_name(wr_mb_case c) {
  return (int)c >= 0 && c < WR_MB_NCASES ? case_names[c] : "unknown";
}

wr_status wr_mb_case_parse(const char *name, wr_mb_case *c) {
  for (int k = 0; k < WR_MB_NCASES; ++k) {
    if (strcmp(name, case_names[k]) == 0) {
      *c = (wr_mb_case)k;
      return WR_OK;
    }
  }
  return WR_EINVAL;
}

void wr_mb_position(wr_mb_case c, int k, double *y, double *yaw) {
  *y = 0.5e-3 * k;
  *yaw = (c == WR_MB_A12 || c == WR_MB_A22) ? -1.2e-3 * k : 0.0;
}

void wr_mb_options_default(wr_mb_options *o) {
  o->cases = (1u << WR_MB_A11) | (1u << WR_MB_A12);
  o->normal = (1u << WR_NORMAL_HERTZ) | (1u << WR_NORMAL_MULTI_HERTZ) |
              (1u << WR_NORMAL_SEMI_HERTZ) | (1u << WR_NORMAL_KIK_PIOTROWSKI);
  o->E = 2.1e11;
  o->nu = 0.28;
  o->load = 20e3;
  o->timing_runs = 1000;
  wr_wheelset_params_default(&o->ws);
  wr_track_params_default(&o->tr);
  o->wheel_name = "S1002";
  o->rail_name = "UIC60-MB";
}

static double cpu_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* "%.9g" or empty for NaN */
static void num(FILE *fp, double v) {
  if (isfinite(v)) {
    fprintf(fp, ",%.9g", v);
  } else {
    fputc(',', fp);
  }
}

static void csv_header(FILE *fp) {
  fputs("case,model,step,y_mm,yaw_mrad,side,contact,roll_mrad,dz_mm,x_mm,y_wheel_mm,z_wheel_mm,"
        "y_rail_mm,z_rail_mm,angle_mrad,rolling_radius_mm,delta_r_mm,fn_N,area_mm2,a_mm,b_mm,"
        "a_over_b,p0_MPa,elliptic,approach_mm,x_p0_mm,u_p0_mm,balance,status\n",
        fp);
}

typedef struct run_ctx {
  wr_progress_fn progress;
  void *user;
  size_t done, total;
} run_ctx;

static int tick(run_ctx *r, size_t n) {
  r->done += n;
  return r->progress ? r->progress(r->user, r->done, r->total) : 0;
}

/* One row per loaded patch of the current solution. */
static void csv_rows(FILE *fp, wr_mb_case c, wr_normal_model m, int step, const wr_load *L,
                     wr_status st) {
  static const char *const side_name[2] = {"left", "right"};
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
      fprintf(fp, "%s,%s,%d", wr_mb_case_name(c), wr_normal_model_name(m), step);
      num(fp, s->y * 1e3);
      num(fp, s->yaw * 1e3);
      fprintf(fp, ",%s,%d", side_name[k], j + 1);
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
      fprintf(fp, ",%s,%d\n", info.balance == WR_LOAD_FULL ? (m == WR_NORMAL_HERTZ ? "statics" : "full")
                                                             : "vertical",
              (int)(wr_is_error(st) ? st : wr_load_patch_status(L, k, j)));
      rows++;
    }
  }
  if (rows == 0) {
    fprintf(fp, "%s,%s,%d", wr_mb_case_name(c), wr_normal_model_name(m), step);
    num(fp, s->y * 1e3);
    num(fp, s->yaw * 1e3);
    fprintf(fp, ",,0,,,,,,,,,,,,,,,,,,,,,,,%d\n", (int)st);
  }
}

static void patch_rows(FILE *fp, wr_mb_case c, wr_normal_model m, int step, const wr_load *L) {
  static const char *const side_name[2] = {"left", "right"};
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
        fprintf(fp, "%s,%s,%d,%s,%d,%.6g,%.6g,%.6g,%.6g,%.6g\n", wr_mb_case_name(c),
                wr_normal_model_name(m), step, side_name[k], j + 1, p->u[i] * 1e3, p->du * 1e3,
                p->xl[i] * 1e3, p->xr[i] * 1e3, p->pm[i] * 1e-6);
      }
    }
  }
}

/* Report section of one sub-case and model. */
static void report_rows(FILE *rp, const wr_load *L, int step, wr_status st, wr_normal_model m) {
  const wr_geom_state *s = wr_load_state(L);
  wr_load_info info;
  wr_load_get_info(L, &info);
  fprintf(rp, "| %d | %.1f | %.1f | %.4f | %.4f | %.4f |", step, s->y * 1e3, s->yaw * 1e3,
          s->roll * 1e3, s->dz * 1e3, s->delta_r * 1e3);
  for (int k = 0; k < 2; ++k) {
    int any = 0;
    for (int j = 0; j < wr_load_count(L, k); ++j) {
      const wr_patch *p = wr_load_patch(L, k, j);
      if (!(p->fn > 0.0)) {
        continue;
      }
      const wr_contact_point *c = &s->c[k][j];
      fprintf(rp, "%s%d: w(%.2f, %.2f) r(%.2f, %.2f) %.0f mrad, %.0f N, %.1f mm², %s, p0 %.0f MPa",
              any ? "<br>" : " ", j + 1, c->y_wheel * 1e3, c->z_wheel * 1e3, c->y_rail * 1e3,
              c->z_rail * 1e3, c->angle * 1e3, p->fn, p->area * 1e6,
              p->elliptic ? "elliptic" : "non-elliptic", p->p0 * 1e-6);
      if (p->elliptic) {
        fprintf(rp, ", a/b %.3f", p->a / p->b);
      }
      if (c->x * 1e3 > 0.05 || c->x * 1e3 < -0.05) {
        fprintf(rp, ", x %.2f mm", c->x * 1e3);
      }
      any = 1;
    }
    fprintf(rp, "%s |", any ? "" : " —");
  }
  if (wr_is_error(st) || st == WR_NOCONTACT) {
    fprintf(rp, " %s |\n", wr_strerror(st));
  } else {
    fprintf(rp, " %s |\n", info.balance == WR_LOAD_FULL ? (m == WR_NORMAL_HERTZ ? "statics" : "full")
                                                         : "vertical only");
  }
}

static void computer(FILE *rp) {
  char cpu[256] = "unknown";
  long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
  FILE *fp = fopen("/proc/cpuinfo", "r");
  if (fp) {
    char line[512];
    while (fgets(line, sizeof line, fp)) {
      if (strncmp(line, "model name", 10) == 0) {
        char *c = strchr(line, ':');
        if (c) {
          c += 2;
          c[strcspn(c, "\n")] = '\0';
          snprintf(cpu, sizeof cpu, "%s", c);
        }
        break;
      }
    }
    fclose(fp);
  }
  double mem = NAN;
  fp = fopen("/proc/meminfo", "r");
  if (fp) {
    char line[256];
    while (fgets(line, sizeof line, fp)) {
      long kb;
      if (sscanf(line, "MemTotal: %ld kB", &kb) == 1) {
        mem = (double)kb / (1024.0 * 1024.0);
        break;
      }
    }
    fclose(fp);
  }
  fprintf(rp, "## Computer\n\n");
  fprintf(rp, "* CPU: %s, %ld logical cores online; runs use one core (single thread)\n", cpu, ncpu);
  fprintf(rp, "* RAM: %.1f GiB\n", mem);
  fprintf(rp, "* program: wheelrail (C11 library and command-line tool), compiled with %s, flags \"%s\"\n",
#ifdef WR_COMPILER_ID
          WR_COMPILER_ID,
#else
          "unknown",
#endif
#ifdef WR_COMPILE_FLAGS
          WR_COMPILE_FLAGS
#else
          ""
#endif
  );
  fprintf(rp, "* timing: CPU time of the process for the repeated runs (clock_gettime"
              "(CLOCK_PROCESS_CPUTIME_ID)), profiles and set-up excluded\n\n");
}

static wr_status open_in(const char *dir, const char *name, wr_afile **af, FILE **fp,
                         wr_error *err) {
  char path[2048];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  return wr_afile_open(path, af, fp, err);
}

wr_status wr_mb_run(const wr_profile *wheel, const wr_profile *rail, const wr_mb_options *o,
                    const char *dir, wr_progress_fn progress, void *user, wr_error *err) {
  wr_mb_options def;
  if (o == NULL) {
    wr_mb_options_default(&def);
    o = &def;
  }
  wr_status st = wr_mkdir_p(dir, err);
  if (st != WR_OK) {
    return st;
  }
  wr_material mat;
  if (wr_material_init(&mat, o->E, o->nu) != WR_OK || !(o->load > 0.0) || o->timing_runs < 0) {
    return wr_error_set(err, WR_EDOM, NULL, 0, "material, load or run count out of range");
  }
  wr_geom_options go;
  wr_geom_options_default(&go);
  go.max_gap = 1e-3; /* candidates for the elastic approach */
  wr_geom *g = NULL;
  st = wr_geom_alloc(wheel, wheel, rail, rail, &o->ws, &o->tr, &go, &g, err);
  if (st != WR_OK) {
    return st;
  }
  /* the placed profiles, for the plots */
  char path[2048];
  snprintf(path, sizeof path, "%s/wheel.txt", dir);
  st = wr_profile_write(wr_geom_wheel(g, WR_RIGHT), path, err);
  if (st == WR_OK) {
    snprintf(path, sizeof path, "%s/rail.txt", dir);
    st = wr_profile_write(wr_geom_rail(g, WR_RIGHT), path, err);
  }
  if (st != WR_OK) {
    wr_geom_free(g);
    return st;
  }
  int ncase = 0, nmodel = 0;
  for (int c = 0; c < WR_MB_NCASES; ++c) {
    ncase += (o->cases >> c) & 1u && (c == WR_MB_A11 || c == WR_MB_A12);
  }
  for (int m = 0; m <= WR_NORMAL_KIK_PIOTROWSKI; ++m) {
    nmodel += (o->normal >> m) & 1u;
  }
  run_ctx rc = {progress, user, 0, (size_t)ncase * (size_t)nmodel * WR_MB_NPOS * (size_t)(1 + o->timing_runs)};
  wr_afile *raf = NULL;
  FILE *rp = NULL;
  st = open_in(dir, "report.md", &raf, &rp, err);
  if (st != WR_OK) {
    wr_geom_free(g);
    return st;
  }
  fprintf(rp, "# Manchester contact benchmark, case A-1 (normal contact)\n\n");
  fprintf(rp, "Wheel **%s**, rail **%s** (both sides); tape circle radius %.1f mm at %.1f mm from the "
              "flange back; flange-back spacing %.1f mm; gauge %.2f mm at %.1f mm below the top; "
              "axle load %.0f N at the axle centre; E = %.3g Pa, nu = %.3g; rigid wheelset and track, "
              "elastic contact.\n\n",
          o->wheel_name ? o->wheel_name : wr_profile_name(wheel),
          o->rail_name ? o->rail_name : wr_profile_name(rail), o->ws.tape_radius * 1e3,
          o->ws.tape_offset * 1e3, o->ws.flange_back_spacing * 1e3, o->tr.gauge * 1e3,
          o->tr.gauge_depth * 1e3, o->load, o->E, o->nu);
  fprintf(rp, "Coordinate systems and signs: docs/conventions.md. Positions w(y, z) on the wheel and "
              "r(y, z) on the rail are the contact points in the benchmark's local systems (mm); the "
              "contact angle is positive when the normal leans toward the track centre; "
              "x is the lead of the contact point relative to the wheel centre. Contact 1 is the "
              "initial (rigid) contact point of that wheel, higher numbers secondary points; a "
              "non-Hertzian patch that reaches another point takes it in. Balance: *full* = vertical "
              "force and roll moment about the axle centre in equilibrium, *vertical only* = no "
              "roll-moment equilibrium exists (steep flange contact: see docs/manchester.md), roll "
              "from the rigid contact; *statics* = the rigid points' forces from the statics of the "
              "rigid wheelset. Hertz and multi-Hertz pressures are ellipsoidal (elliptic patches); "
              "the semi-Hertzian and Kik–Piotrowski pressures are semi-elliptic strip by strip "
              "(non-elliptic patches; plots `<case>_<model>_patches.png`).\n\n");
  double timings[WR_MB_NCASES][8];
  for (int c = 0; c < WR_MB_NCASES; ++c) {
    for (int m = 0; m < 8; ++m) {
      timings[c][m] = NAN;
    }
  }
  for (int c = 0; c < WR_MB_NCASES && st == WR_OK; ++c) {
    if (!((o->cases >> c) & 1u) || (c != WR_MB_A11 && c != WR_MB_A12)) {
      continue;
    }
    for (int m = 0; m <= WR_NORMAL_KIK_PIOTROWSKI && st == WR_OK; ++m) {
      if (!((o->normal >> m) & 1u)) {
        continue;
      }
      wr_load_options lo;
      wr_load_options_default(&lo);
      lo.model = (wr_normal_model)m;
      lo.load = o->load;
      wr_load *L = NULL;
      st = wr_load_alloc(g, &mat, &lo, &L);
      if (st != WR_OK) {
        wr_error_set(err, st, NULL, 0, "cannot set up the %s model", wr_normal_model_name(lo.model));
        break;
      }
      char name[128];
      snprintf(name, sizeof name, "%s_%s.csv", case_names[c], wr_normal_model_name(lo.model));
      wr_afile *caf = NULL, *paf = NULL;
      FILE *cp = NULL, *pp = NULL;
      st = open_in(dir, name, &caf, &cp, err);
      if (st == WR_OK) {
        snprintf(name, sizeof name, "%s_%s_patches.csv", case_names[c], wr_normal_model_name(lo.model));
        st = open_in(dir, name, &paf, &pp, err);
      }
      if (st != WR_OK) {
        wr_afile_abort(caf);
        wr_load_free(L);
        break;
      }
      csv_header(cp);
      fputs("case,model,step,side,contact,u_mm,du_mm,xl_mm,xr_mm,pmax_MPa\n", pp);
      fprintf(rp, "## %s, %s\n\n", case_names[c], wr_normal_model_name(lo.model));
      fprintf(rp, "| step | y [mm] | yaw [mrad] | roll [mrad] | dz [mm] | Δr [mm] | left wheel | right wheel | balance |\n");
      fprintf(rp, "|---|---|---|---|---|---|---|---|---|\n");
      int failures = 0;
      for (int k = 0; k < WR_MB_NPOS; ++k) {
        double y, yaw;
        wr_mb_position((wr_mb_case)c, k, &y, &yaw);
        wr_status ls = wr_load_solve(L, y, yaw);
        failures += wr_is_error(ls);
        csv_rows(cp, (wr_mb_case)c, lo.model, k, L, ls);
        patch_rows(pp, (wr_mb_case)c, lo.model, k, L);
        report_rows(rp, L, k, ls, lo.model);
        if (tick(&rc, 1)) {
          st = WR_EINTR;
          break;
        }
      }
      fputc('\n', rp);
      if (failures) {
        fprintf(rp, "%d position(s) failed (status column of the CSV).\n\n", failures);
      }
      /* timing: the whole sub-case, repeated */
      if (st == WR_OK && o->timing_runs > 0) {
        double t0 = cpu_seconds();
        for (int r = 0; r < o->timing_runs && st == WR_OK; ++r) {
          for (int k = 0; k < WR_MB_NPOS; ++k) {
            double y, yaw;
            wr_mb_position((wr_mb_case)c, k, &y, &yaw);
            wr_load_solve(L, y, yaw);
          }
          if (tick(&rc, WR_MB_NPOS)) {
            st = WR_EINTR;
          }
        }
        double t = cpu_seconds() - t0;
        timings[c][m] = st == WR_OK ? t * 1000.0 / o->timing_runs : NAN;
      }
      wr_load_free(L);
      if (st == WR_OK) {
        st = wr_afile_commit(caf, err);
        caf = NULL;
      }
      if (st == WR_OK) {
        st = wr_afile_commit(paf, err);
        paf = NULL;
      }
      wr_afile_abort(caf);
      wr_afile_abort(paf);
    }
  }
  if (st == WR_OK) {
    fprintf(rp, "## Computational time for 1000 runs\n\n");
    fprintf(rp, "Each run solves the sub-case's 21 positions in order (rigid contact search, then the "
                "loaded wheelset with the model); measured over %d runs and scaled to 1000.\n\n",
            o->timing_runs);
    fprintf(rp, "| sub-case | model | time for 1000 runs [s] | per position [us] |\n|---|---|---|---|\n");
    for (int c = 0; c < WR_MB_NCASES; ++c) {
      for (int m = 0; m <= WR_NORMAL_KIK_PIOTROWSKI; ++m) {
        if (isfinite(timings[c][m])) {
          fprintf(rp, "| %s | %s | %.3f | %.1f |\n", case_names[c],
                  wr_normal_model_name((wr_normal_model)m), timings[c][m],
                  timings[c][m] / (1000.0 * WR_MB_NPOS) * 1e6);
        }
      }
    }
    fputc('\n', rp);
    computer(rp);
    st = wr_afile_commit(raf, err);
  } else {
    wr_afile_abort(raf);
  }
  wr_geom_free(g);
  if (st == WR_EINTR) {
    wr_error_set(err, WR_EINTR, NULL, 0, "interrupted");
  }
  return st;
}
