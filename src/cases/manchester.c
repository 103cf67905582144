/* manchester.c -- the Manchester contact benchmark, case A: A-1 normal
 * contact, A-2 tangential contact at 2 m/s (seed 001 sec. 6.1-6.2, tables
 * 6.2-6.4; wheelrail/manchester.h).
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

#include "core/internal.h"
#include "wheelrail/io.h"
#include "wheelrail/creeptable.h"
#include "wheelrail/exact.h"
#include "cases/manchester_internal.h"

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
  o->cases = (1u << WR_MB_A11) | (1u << WR_MB_A12) | (1u << WR_MB_A21) | (1u << WR_MB_A22);
  o->tangential = (1u << WR_CREEP_LINEAR) | (1u << WR_CREEP_JOHNSON_VERMEULEN) |
                  (1u << WR_CREEP_SHEN_HEDRICK_ELKINS) | (1u << WR_CREEP_POLACH) |
                  (1u << WR_CREEP_FASTSIM) | (1u << WR_CREEP_TABLE) | (1u << WR_CREEP_EXACT);
  o->speed = 2.0;
  o->mu = 0.3;
  o->normal = (1u << WR_NORMAL_HERTZ) | (1u << WR_NORMAL_MULTI_HERTZ) |
              (1u << WR_NORMAL_SEMI_HERTZ) | (1u << WR_NORMAL_KIK_PIOTROWSKI) |
              (1u << WR_NORMAL_EXACT);
  o->E = 2.1e11;
  o->nu = 0.28;
  o->load = 20e3;
  o->timing_runs = 1000;
  o->exact_timing_runs = 20;
  o->exact_element = 0.2e-3;
  o->exact_rolling_step = 0.0;
  wr_wheelset_params_default(&o->ws);
  wr_track_params_default(&o->tr);
  o->wheel_name = "S1002";
  o->rail_name = "UIC60-MB";
  o->summary = NULL;
}

/* Note the failed positions of the combination `base` in the summary (may be NULL). */
static void summary_add(wr_mb_summary *sum, const char *base, int failed, wr_status first) {
  if (sum == NULL) {
    return;
  }
  sum->combinations++;
  if (failed > 0 && sum->nfailed < WR_MB_MAX_COMBINATIONS) {
    wr_mb_failure *f = &sum->failed[sum->nfailed++];
    snprintf(f->name, sizeof f->name, "%s", base);
    f->failed = failed;
    f->status = first;
  }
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

/* Samples of the creep table's source between two looks at the progress
 * callback (its cancel request): the table build takes ~0.6 s of FASTSIM. */
#define MB_TABLE_TICK 64

typedef struct table_src {
  run_ctx *rc;
  long calls;
} table_src;

/* FASTSIM as the creep table's source, stopping with WR_EINTR when the
 * progress callback asks to (the build and the check pass it on). */
static wr_status table_source(const wr_patch *patch, const wr_material *m, double mu,
                              const wr_creepage *c, wr_creep_force *out, void *user) {
  table_src *ts = user;
  if (++ts->calls % MB_TABLE_TICK == 0 && tick(ts->rc, 0)) {
    return WR_EINTR;
  }
  return wr_creeptable_fastsim_source(patch, m, mu, c, out, NULL);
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

static wr_status open_in(const char *dir, const char *name, wr_afile **af, FILE **fp,
                         wr_error *err) {
  *af = NULL;
  char *path = join_path(dir, name);
  if (path == NULL) {
    return wr_error_set(err, WR_ENOMEM, dir, 0, "out of memory");
  }
  wr_status st = wr_afile_open(path, af, fp, err);
  free(path);
  return st;
}

/* Write profile p as dir/name (plain table). */
static wr_status write_in(const wr_profile *p, const char *dir, const char *name, wr_error *err) {
  char *path = join_path(dir, name);
  if (path == NULL) {
    return wr_error_set(err, WR_ENOMEM, dir, 0, "out of memory");
  }
  wr_status st = wr_profile_write(p, path, err);
  free(path);
  return st;
}

/* Timing repetitions of a combination: fewer for the exact models. */
static int runs_of(const wr_mb_options *o, int m, int t) {
  int exact = m == WR_NORMAL_EXACT || t == WR_CREEP_EXACT;
  return exact && o->exact_timing_runs < o->timing_runs ? o->exact_timing_runs : o->timing_runs;
}

wr_status wr_mb_run(const wr_profile *wheel, const wr_profile *rail, const wr_mb_options *o,
                    const char *dir, wr_progress_fn progress, void *user, wr_error *err) {
  wr_mb_options def;
  if (o == NULL) {
    wr_mb_options_default(&def);
    o = &def;
  }
  wr_material mat;
  if (wr_material_init(&mat, o->E, o->nu) != WR_OK || !(o->load > 0.0) || o->timing_runs < 0 ||
      o->exact_timing_runs < 0 || !(o->speed > 0.0) || !(o->mu >= 0.0)) {
    return wr_error_set(err, WR_EDOM, NULL, 0, "material, load, speed, friction or run count out of range");
  }
  if (!(o->exact_element >= 1e-6 && o->exact_element <= 1e-2)) {
    return wr_error_set(err, WR_EDOM, NULL, 0, "exact element size %g m out of range (1e-6 ... 1e-2)",
                        o->exact_element);
  }
  if (!(o->exact_rolling_step == 0.0 || (o->exact_rolling_step >= WR_EXACT_MIN_STEP * o->exact_element &&
                                          o->exact_rolling_step <= o->exact_element))) {
    return wr_error_set(err, WR_EDOM, NULL, 0,
                        "exact rolling step %g m out of range (0 = the element size, else a tenth "
                        "of the element size %g m up to the element size)",
                        o->exact_rolling_step, o->exact_element);
  }
  if (o->summary != NULL) {
    memset(o->summary, 0, sizeof *o->summary);
  }
  wr_status st = wr_mkdir_p(dir, err);
  if (st != WR_OK) {
    return st;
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
  st = write_in(wr_geom_wheel(g, WR_RIGHT), dir, "wheel.txt", err);
  if (st == WR_OK) {
    st = write_in(wr_geom_rail(g, WR_RIGHT), dir, "rail.txt", err);
  }
  if (st != WR_OK) {
    wr_geom_free(g);
    return st;
  }
  /* the combinations: A-1 cases x normal models, A-2 cases x normal x tangential */
  size_t nwork = 0; /* positions to solve, timing runs included */
  for (int c = 0; c < WR_MB_NCASES; ++c) {
    if (!((o->cases >> c) & 1u)) {
      continue;
    }
    int a2 = c == WR_MB_A21 || c == WR_MB_A22;
    for (int m = 0; m <= WR_NORMAL_EXACT; ++m) {
      for (int t = a2 ? 0 : -1; t <= (a2 ? WR_CREEP_EXACT : -1); ++t) {
        if (((o->normal >> m) & 1u) && (t < 0 || ((o->tangential >> t) & 1u))) {
          nwork += WR_MB_NPOS * (size_t)(1 + runs_of(o, m, t));
        }
      }
    }
  }
  run_ctx rc = {progress, user, 0, nwork};
  wr_afile *raf = NULL;
  FILE *rp = NULL;
  st = open_in(dir, "report.md", &raf, &rp, err);
  if (st != WR_OK) {
    wr_geom_free(g);
    return st;
  }
  /* the creep table (USETAB / DUVOROL idea): built once from FASTSIM over the
   * ellipse ratios the benchmark's patches need, and checked against it */
  wr_creeptable *table = NULL;
  wr_creeptable_errstat terr;
  memset(&terr, 0, sizeof terr);
  int want_a2 = ((o->cases >> WR_MB_A21) & 1u) || ((o->cases >> WR_MB_A22) & 1u);
  if (want_a2 && ((o->tangential >> WR_CREEP_TABLE) & 1u)) {
    wr_creeptable_spec spec;
    wr_creeptable_spec_init(&spec, o->nu);
    spec.n_ratio = 31;
    spec.ratio_min = 0.04;
    spec.ratio_max = 25.0;
    snprintf(spec.source, sizeof spec.source, "fastsim 20x20");
    table_src ts = {&rc, 0};
    st = wr_creeptable_build(&spec, table_source, &ts, &table, err);
    if (st == WR_OK) {
      st = wr_creeptable_check(table, table_source, &ts, 2000, 12345ul, &terr);
    }
    if (st != WR_OK) {
      wr_afile_abort(raf);
      wr_geom_free(g);
      wr_creeptable_free(table);
      return st == WR_EINTR ? wr_error_set(err, st, NULL, 0, "interrupted")
                            : wr_error_set(err, st, NULL, 0, "cannot build the creep table: %s",
                                           wr_strerror(st));
    }
  }
  fprintf(rp, "# Manchester contact benchmark, case A\n\n");
  fprintf(rp, "Wheel **%s**, rail **%s** (both sides); tape circle radius %.1f mm at %.1f mm from the "
              "flange back; flange-back spacing %.1f mm; gauge %.2f mm at %.1f mm below the top; "
              "axle load %.0f N at the axle centre; E = %.3g Pa, nu = %.3g; rigid wheelset and track, "
              "elastic contact. Case A-2: forward speed %.3g m/s, lateral and yaw velocities zero, "
              "free rolling, mu = %.3g.\n\n",
          o->wheel_name ? o->wheel_name : wr_profile_name(wheel),
          o->rail_name ? o->rail_name : wr_profile_name(rail), o->ws.tape_radius * 1e3,
          o->ws.tape_offset * 1e3, o->ws.flange_back_spacing * 1e3, o->tr.gauge * 1e3,
          o->tr.gauge_depth * 1e3, o->load, o->E, o->nu, o->speed, o->mu);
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
              "(non-elliptic patches; plots `<case>_<model>_<side>_patches.png`); the exact model "
              "(Kalker's boundary elements on the half-space, uniform grid of square elements) "
              "solves the pressure element by element from the profiles' gap, with the same load "
              "sharing (its patches are summarised row by row: a, b are half the extent of the "
              "contact area). Case A-2: "
              "creepages xi, eta, phi [1/m] at the contact point in the patch system; creep forces "
              "Fx, Fy [N] and spin moment Mz [N m] on the wheel in the patch system, and Fx, Fy "
              "resolved in the track system; the tangential stress distribution with adhesion and "
              "slip areas is computed by FASTSIM (`<case>_<normal>_fastsim_traction.csv`, plots) and "
              "by the exact theory (`<case>_<normal>_exact_traction.csv`: Kalker's steady rolling "
              "on the patch's pressure, for the non-exact normal models their pressure sampled on "
              "the grid); the closed-form laws give forces only.\n\n");
  if (table) {
    fprintf(rp, "Creep table (USETAB/DUVOROL idea): built from FASTSIM 20×20 over a/b = %.2g ... "
                "%.3g; interpolation error against FASTSIM on %d off-grid points: max %.4f, rms "
                "%.4f of mu N (force), max %.4f of mu N sqrt(ab) (spin moment).\n\n",
            0.04, 25.0, terr.npts, terr.max_f, terr.rms_f, terr.max_m);
  }
  double timings[WR_MB_NCASES][8][WR_CREEP_NMODELS + 1];
  for (int c = 0; c < WR_MB_NCASES; ++c) {
    for (int m = 0; m < 8; ++m) {
      for (int t = 0; t <= WR_CREEP_NMODELS; ++t) {
        timings[c][m][t] = NAN;
      }
    }
  }
  for (int c = 0; c < WR_MB_NCASES && st == WR_OK; ++c) {
    if (!((o->cases >> c) & 1u)) {
      continue;
    }
    int a2 = c == WR_MB_A21 || c == WR_MB_A22;
    for (int m = 0; m <= WR_NORMAL_EXACT && st == WR_OK; ++m) {
      if (!((o->normal >> m) & 1u)) {
        continue;
      }
      for (int t = a2 ? 0 : -1; t <= (a2 ? WR_CREEP_EXACT : -1) && st == WR_OK; ++t) {
        if (t >= 0 && !((o->tangential >> t) & 1u)) {
          continue;
        }
        wr_load_options lo;
        wr_load_options_default(&lo);
        lo.model = (wr_normal_model)m;
        lo.load = o->load;
        lo.exact_element = o->exact_element;
        lo.exact_rolling_step = o->exact_rolling_step;
        wr_load *L = NULL;
        st = wr_load_alloc(g, &mat, &lo, &L);
        if (st != WR_OK) {
          wr_error_set(err, st, NULL, 0, "cannot set up the %s model", wr_normal_model_name(lo.model));
          break;
        }
        wr_rolling_options ro;
        wr_rolling_options_default(&ro);
        ro.speed = o->speed;
        ro.mu = o->mu;
        if (t >= 0) {
          wr_creep_opts_init(&ro.creep, (wr_creep_model)t);
          ro.creep.table = table;
        }
        char base[160], name[200];
        if (t >= 0) {
          snprintf(base, sizeof base, "%s_%s_%s", case_names[c], wr_normal_model_name(lo.model),
                   wr_creep_model_name((wr_creep_model)t));
        } else {
          snprintf(base, sizeof base, "%s_%s", case_names[c], wr_normal_model_name(lo.model));
        }
        wr_afile *caf = NULL, *paf = NULL, *taf = NULL;
        FILE *cp = NULL, *pp = NULL, *tp = NULL;
        snprintf(name, sizeof name, "%s.csv", base);
        st = open_in(dir, name, &caf, &cp, err);
        if (st == WR_OK && t < 0) {
          snprintf(name, sizeof name, "%s_patches.csv", base);
          st = open_in(dir, name, &paf, &pp, err);
        }
        if (st == WR_OK && (t == WR_CREEP_FASTSIM || t == WR_CREEP_EXACT)) {
          snprintf(name, sizeof name, "%s_%s_%s_traction.csv", case_names[c],
                   wr_normal_model_name(lo.model), wr_creep_model_name((wr_creep_model)t));
          st = open_in(dir, name, &taf, &tp, err);
        }
        if (st != WR_OK) {
          wr_afile_abort(caf);
          wr_afile_abort(paf);
          wr_load_free(L);
          break;
        }
        mb_csv_header(cp, t >= 0);
        if (pp) {
          fputs("case,model,step,side,contact,u_mm,du_mm,xl_mm,xr_mm,pmax_MPa\n", pp);
        }
        if (tp) {
          fputs("case,model,tangential,step,side,contact,x_mm,u_mm,p_MPa,px_MPa,py_MPa,state\n", tp);
        }
        if (t < 0) {
          fprintf(rp, "## %s, %s\n\n", case_names[c], wr_normal_model_name(lo.model));
          fprintf(rp, "| step | y [mm] | yaw [mrad] | roll [mrad] | dz [mm] | Δr [mm] | left wheel | right wheel | balance |\n");
          fprintf(rp, "|---|---|---|---|---|---|---|---|---|\n");
        } else {
          fprintf(rp, "## %s, %s + %s\n\n", case_names[c], wr_normal_model_name(lo.model),
                  wr_creep_model_name((wr_creep_model)t));
          fprintf(rp, "| step | y [mm] | yaw [mrad] | Omega [rad/s] | left wheel | right wheel |\n");
          fprintf(rp, "|---|---|---|---|---|---|\n");
        }
        int failures = 0;
        wr_status first_failure = WR_OK;
        for (int k = 0; k < WR_MB_NPOS; ++k) {
          double y, yaw;
          wr_mb_position((wr_mb_case)c, k, &y, &yaw);
          wr_status ls = wr_load_solve(L, y, yaw);
          wr_rolling_result rr;
          wr_status rs = WR_OK;
          memset(&rr, 0, sizeof rr);
          if (t >= 0 && !wr_is_error(ls)) {
            /* exact creep: its workspaces set up first (wheelrail/load.h) */
            rs = t == WR_CREEP_EXACT ? wr_load_exact_prepare(L) : WR_OK;
            rs = wr_is_error(rs) ? rs : wr_rolling_solve(L, &mat, &ro, &rr);
          }
          if ((wr_is_error(ls) || wr_is_error(rs)) && failures++ == 0) {
            first_failure = wr_is_error(ls) ? ls : rs;
          }
          mb_csv_rows(cp, (wr_mb_case)c, lo.model, k, L, ls, t, &rr, rs);
          if (pp) {
            mb_patch_rows(pp, (wr_mb_case)c, lo.model, k, L);
          }
          if (tp && !wr_is_error(rs)) {
            if (t == WR_CREEP_EXACT) {
              mb_exact_traction_rows(tp, (wr_mb_case)c, lo.model, k, L);
            } else {
              mb_traction_rows(tp, (wr_mb_case)c, lo.model, k, L, &mat, &ro, &rr);
            }
          }
          if (t < 0) {
            mb_report_rows(rp, L, k, ls, lo.model);
          } else {
            mb_report_rows_a2(rp, L, k, ls, &rr, rs);
          }
          if (tick(&rc, 1)) {
            st = WR_EINTR;
            break;
          }
        }
        fputc('\n', rp);
        if (failures) {
          fprintf(rp, "%d position(s) failed (status columns of the CSV).\n\n", failures);
        }
        if (st == WR_OK) {
          summary_add(o->summary, base, failures, first_failure);
        }
        /* timing: the whole sub-case, repeated */
        int nruns = runs_of(o, m, t);
        if (st == WR_OK && nruns > 0) {
          double t0 = mb_cpu_seconds();
          for (int r = 0; r < nruns && st == WR_OK; ++r) {
            for (int k = 0; k < WR_MB_NPOS && st == WR_OK; ++k) {
              double y, yaw;
              wr_mb_position((wr_mb_case)c, k, &y, &yaw);
              wr_status ls = wr_load_solve(L, y, yaw);
              if (t >= 0 && !wr_is_error(ls)) {
                wr_rolling_result rr;
                if (t != WR_CREEP_EXACT || !wr_is_error(wr_load_exact_prepare(L))) {
                  wr_rolling_solve(L, &mat, &ro, &rr);
                }
              }
              if (tick(&rc, 1)) { /* each position: an interrupt is seen within one solve */
                st = WR_EINTR;
              }
            }
          }
          double dt = mb_cpu_seconds() - t0;
          timings[c][m][t + 1] = st == WR_OK ? dt * 1000.0 / nruns : NAN;
        }
        wr_load_free(L);
        if (st == WR_OK) {
          st = wr_afile_commit(caf, err);
          caf = NULL;
        }
        if (st == WR_OK && paf) {
          st = wr_afile_commit(paf, err);
          paf = NULL;
        }
        if (st == WR_OK && taf) {
          st = wr_afile_commit(taf, err);
          taf = NULL;
        }
        wr_afile_abort(caf);
        wr_afile_abort(paf);
        wr_afile_abort(taf);
      }
    }
  }
  if (st == WR_OK) {
    fprintf(rp, "## Computational time for 1000 runs\n\n");
    if (o->timing_runs == 0) {
      fprintf(rp, "Not timed (timing runs 0: `--runs 0`).\n");
    } else {
      fprintf(rp, "Each run solves the sub-case's 21 positions in order (rigid contact search, then the "
                  "loaded wheelset with the model); measured over %d runs and scaled to 1000 "
                  "(combinations with an exact model: over %d runs; element size %.3g mm, rolling "
                  "step %.3g mm).\n\n",
              o->timing_runs, o->exact_timing_runs < o->timing_runs ? o->exact_timing_runs : o->timing_runs,
              o->exact_element * 1e3,
              (o->exact_rolling_step > 0.0 ? o->exact_rolling_step : o->exact_element) * 1e3);
      fprintf(rp, "| sub-case | normal model | tangential model | time for 1000 runs [s] | per position [us] |\n|---|---|---|---|---|\n");
      for (int c = 0; c < WR_MB_NCASES; ++c) {
        for (int m = 0; m <= WR_NORMAL_EXACT; ++m) {
          for (int t = 0; t <= WR_CREEP_NMODELS; ++t) {
            if (isfinite(timings[c][m][t])) {
              fprintf(rp, "| %s | %s | %s | %.3f | %.1f |\n", case_names[c],
                      wr_normal_model_name((wr_normal_model)m),
                      t == 0 ? "—" : wr_creep_model_name((wr_creep_model)(t - 1)), timings[c][m][t],
                      timings[c][m][t] / (1000.0 * WR_MB_NPOS) * 1e6);
            }
          }
        }
      }
    }
    fputc('\n', rp);
    mb_computer(rp);
    st = wr_afile_commit(raf, err);
  } else {
    wr_afile_abort(raf);
  }
  wr_geom_free(g);
  wr_creeptable_free(table);
  if (st == WR_EINTR) {
    wr_error_set(err, WR_EINTR, NULL, 0, "interrupted");
  }
  return st;
}
