/* manchester.c -- the Manchester contact benchmark, case A: A-1 normal
 * contact, A-2 tangential contact at 2 m/s ([MCB-Spec] sec. 6.1-6.2, tables
 * 6.2-6.4; wheelrail/manchester.h).
 *
 * For each selected sub-case and normal model the 21 positions are solved in
 * order (each from the last, as the benchmark's sweep), written one row per
 * contact patch, and then the whole sub-case is repeated timing_runs times
 * for the benchmark's "computational time for 1000 runs", measured as CPU
 * time of this process.  The report collects every output of table 6.3.
 *
 * This file is the driver: the options, the set-up (geometry, creep table),
 * and the loops over sub-cases x normal x tangential models calling
 * run_combination once per combination.  The rows are written by
 * manchester_csv.c, the report by manchester_report.c, the repeated runs
 * timed by manchester_time.c (manchester_internal.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cases/manchester_internal.h"
#include "core/internal.h"
#include "wheelrail/creeptable.h"
#include "wheelrail/exact.h"
#include "wheelrail/io.h"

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
  o->machine = NULL;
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

int mb_tick(mb_progress *r, size_t n) {
  r->done += n;
  return r->progress ? r->progress(r->user, r->done, r->total) : 0;
}

/* Samples of the creep table's source between two looks at the progress
 * callback (its cancel request): the table build takes ~0.6 s of FASTSIM. */
#define MB_TABLE_TICK 64
/* The creep table: ellipse ratios a/b sampled, off-grid points of its check
 * against FASTSIM and their random seed (the ratio range: manchester_internal.h). */
#define MB_TABLE_NRATIO 31
#define MB_TABLE_CHECK_POINTS 2000
#define MB_TABLE_CHECK_SEED 12345ul

typedef struct table_src {
  mb_progress *rc;
  long calls;
} table_src;

/* FASTSIM as the creep table's source, stopping with WR_EINTR when the
 * progress callback asks to (the build and the check pass it on). */
static wr_status table_source(const wr_patch *patch, const wr_material *m, double mu,
                              const wr_creepage *c, wr_creep_force *out, void *user) {
  table_src *ts = user;
  if (++ts->calls % MB_TABLE_TICK == 0 && mb_tick(ts->rc, 0)) {
    return WR_EINTR;
  }
  return wr_creeptable_fastsim_source(patch, m, mu, c, out, NULL);
}

/* Timing repetitions of a combination: fewer for the exact models. */
static int runs_of(const wr_mb_options *o, int m, int t) {
  int exact = m == WR_NORMAL_EXACT || t == WR_CREEP_EXACT;
  return exact && o->exact_timing_runs < o->timing_runs ? o->exact_timing_runs : o->timing_runs;
}

/* Is the combination (sub-case c, normal model m, tangential t; t < 0 for
 * case A-1) selected?  t runs over the creep models in case A-2 only. */
static int selected(const wr_mb_options *o, int c, int m, int t) {
  return ((o->cases >> c) & 1u) && ((o->normal >> m) & 1u) &&
         (t < 0 || ((o->tangential >> t) & 1u));
}

/* The tangential models of sub-case c: -1 (none) for case A-1, else all. */
static int first_tangential(int c) {
  return c == WR_MB_A21 || c == WR_MB_A22 ? 0 : -1;
}
static int last_tangential(int c) {
  return c == WR_MB_A21 || c == WR_MB_A22 ? WR_CREEP_EXACT : -1;
}

/* Positions to solve, timing runs included (for the progress). */
static size_t count_work(const wr_mb_options *o) {
  size_t nwork = 0;
  for (int c = 0; c < WR_MB_NCASES; ++c) {
    for (int m = 0; m <= WR_NORMAL_EXACT; ++m) {
      for (int t = first_tangential(c); t <= last_tangential(c); ++t) {
        if (selected(o, c, m, t)) {
          nwork += WR_MB_NPOS * (size_t)(1 + runs_of(o, m, t));
        }
      }
    }
  }
  return nwork;
}

/* The options' ranges; the material from E, nu. */
static wr_status check_options(const wr_mb_options *o, wr_material *mat, wr_error *err) {
  if (wr_material_init(mat, o->E, o->nu) != WR_OK || !(o->load > 0.0) || o->timing_runs < 0 ||
      o->exact_timing_runs < 0 || !(o->speed > 0.0) || !(o->mu >= 0.0)) {
    return wr_error_set(err, WR_EDOM, NULL, 0,
                        "material, load, speed, friction or run count out of range");
  }
  if (!(o->exact_element >= 1e-6 && o->exact_element <= 1e-2)) {
    return wr_error_set(err, WR_EDOM, NULL, 0,
                        "exact element size %g m out of range (1e-6 ... 1e-2)", o->exact_element);
  }
  if (!(o->exact_rolling_step == 0.0 ||
        (o->exact_rolling_step >= WR_EXACT_MIN_STEP * o->exact_element &&
         o->exact_rolling_step <= o->exact_element))) {
    return wr_error_set(err, WR_EDOM, NULL, 0,
                        "exact rolling step %g m out of range (0 = the element size, else a tenth "
                        "of the element size %g m up to the element size)",
                        o->exact_rolling_step, o->exact_element);
  }
  return WR_OK;
}

/* The benchmark's geometry (candidates for the elastic approach) and the
 * placed profiles written for the plots. */
static wr_status setup_geometry(const wr_profile *wheel, const wr_profile *rail,
                                const wr_mb_options *o, const char *dir, wr_geom **g,
                                wr_error *err) {
  wr_geom_options go;
  wr_geom_options_default(&go);
  go.max_gap = 1e-3; /* candidates for the elastic approach */
  wr_status st = wr_geom_alloc(wheel, wheel, rail, rail, &o->ws, &o->tr, &go, g, err);
  if (st != WR_OK) {
    return st;
  }
  st = mb_write_profile(wr_geom_wheel(*g, WR_RIGHT), dir, "wheel.txt", err);
  if (st == WR_OK) {
    st = mb_write_profile(wr_geom_rail(*g, WR_RIGHT), dir, "rail.txt", err);
  }
  if (st != WR_OK) {
    wr_geom_free(*g);
    *g = NULL;
  }
  return st;
}

/* The creep table (USETAB / DUVOROL idea): built once from FASTSIM over the
 * ellipse ratios the benchmark's patches need, and checked against it; NULL
 * when no table combination is selected. */
static wr_status build_table(const wr_mb_options *o, mb_progress *rc, wr_creeptable **table,
                             wr_creeptable_errstat *terr, wr_error *err) {
  *table = NULL;
  memset(terr, 0, sizeof *terr);
  int want_a2 = ((o->cases >> WR_MB_A21) & 1u) || ((o->cases >> WR_MB_A22) & 1u);
  if (!want_a2 || !((o->tangential >> WR_CREEP_TABLE) & 1u)) {
    return WR_OK;
  }
  wr_creeptable_spec spec;
  wr_creeptable_spec_init(&spec, o->nu);
  spec.n_ratio = MB_TABLE_NRATIO;
  spec.ratio_min = MB_TABLE_RATIO_MIN;
  spec.ratio_max = MB_TABLE_RATIO_MAX;
  snprintf(spec.source, sizeof spec.source, "fastsim 20x20");
  table_src ts = {rc, 0};
  wr_status st = wr_creeptable_build(&spec, table_source, &ts, table, err);
  if (st == WR_OK) {
    st = wr_creeptable_check(*table, table_source, &ts, MB_TABLE_CHECK_POINTS, MB_TABLE_CHECK_SEED,
                             terr);
  }
  if (st != WR_OK) {
    wr_creeptable_free(*table);
    *table = NULL;
    return st == WR_EINTR ? wr_error_set(err, st, NULL, 0, "interrupted")
                          : wr_error_set(err, st, NULL, 0, "cannot build the creep table: %s",
                                         wr_strerror(st));
  }
  return WR_OK;
}

/* What every combination of a run shares. */
typedef struct mb_run {
  const wr_mb_options *o;
  const char *dir;
  wr_geom *g;
  wr_material mat;
  wr_creeptable *table;
  mb_progress rc;
  FILE *rp;           /* report.md */
  mb_timings timings; /* [case][normal][tangential + 1] ms per run, NaN: not timed */
  wr_error *err;
} mb_run;

/* The file name base of a combination: <case>_<normal>[_<tangential>]. */
static void combo_base(const mb_combo *cb, char *base, size_t n) {
  if (cb->t >= 0) {
    snprintf(base, n, "%s_%s_%s", wr_mb_case_name(cb->c), wr_normal_model_name(cb->m),
             wr_creep_model_name((wr_creep_model)cb->t));
  } else {
    snprintf(base, n, "%s_%s", wr_mb_case_name(cb->c), wr_normal_model_name(cb->m));
  }
}

/* The loaded wheelset and the rolling options of a combination. */
static wr_status combo_setup(mb_run *run, mb_combo *cb) {
  const wr_mb_options *o = run->o;
  wr_load_options lo;
  wr_load_options_default(&lo);
  lo.model = cb->m;
  lo.load = o->load;
  lo.exact_element = o->exact_element;
  lo.exact_rolling_step = o->exact_rolling_step;
  cb->L = NULL;
  cb->mat = &run->mat;
  wr_status st = wr_load_alloc(run->g, &run->mat, &lo, &cb->L);
  if (st != WR_OK) {
    return wr_error_set(run->err, st, NULL, 0, "cannot set up the %s model",
                        wr_normal_model_name(lo.model));
  }
  wr_rolling_options_default(&cb->ro);
  cb->ro.speed = o->speed;
  cb->ro.mu = o->mu;
  if (cb->t >= 0) {
    wr_creep_opts_init(&cb->ro.creep, (wr_creep_model)cb->t);
    cb->ro.creep.table = run->table;
  }
  return WR_OK;
}

/* Solve position k of the combination (the load, then in case A-2 the creep
 * forces) into *ls, *rs and rr, written to the files and the report. */
static void solve_position(mb_run *run, const mb_combo *cb, const mb_files *f, int k, wr_status *ls,
                           wr_rolling_result *rr, wr_status *rs) {
  double y, yaw;
  wr_mb_position(cb->c, k, &y, &yaw);
  *ls = wr_load_solve(cb->L, y, yaw);
  *rs = WR_OK;
  memset(rr, 0, sizeof *rr);
  if (cb->t >= 0 && !wr_is_error(*ls)) {
    /* exact creep: its workspaces set up first (wheelrail/load.h) */
    *rs = cb->t == WR_CREEP_EXACT ? wr_load_exact_prepare(cb->L) : WR_OK;
    *rs = wr_is_error(*rs) ? *rs : wr_rolling_solve(cb->L, cb->mat, &cb->ro, rr);
  }
  mb_rows(f, cb, k, *ls, rr, *rs);
  if (cb->t < 0) {
    mb_report_rows(run->rp, cb->L, k, *ls, cb->m);
  } else {
    mb_report_rows_a2(run->rp, cb->L, k, *ls, rr, *rs);
  }
}

/* The 21 positions of a combination in order, its report section, its
 * summary entry and its timing. */
static wr_status solve_positions(mb_run *run, const mb_combo *cb, const mb_files *f,
                                 const char *base) {
  wr_status st = WR_OK;
  int failures = 0;
  wr_status first_failure = WR_OK;
  mb_report_section(run->rp, cb);
  for (int k = 0; k < WR_MB_NPOS; ++k) {
    wr_status ls, rs;
    wr_rolling_result rr;
    solve_position(run, cb, f, k, &ls, &rr, &rs);
    if ((wr_is_error(ls) || wr_is_error(rs)) && failures++ == 0) {
      first_failure = wr_is_error(ls) ? ls : rs;
    }
    if (mb_tick(&run->rc, 1)) {
      st = WR_EINTR;
      break;
    }
  }
  mb_report_failures(run->rp, failures);
  if (st != WR_OK) {
    return st;
  }
  summary_add(run->o->summary, base, failures, first_failure);
  int nruns = runs_of(run->o, cb->m, cb->t);
  if (nruns > 0) {
    st = mb_time_combination(cb, nruns, &run->rc, &run->timings.ms[cb->c][cb->m][cb->t + 1]);
  }
  return st;
}

/* One combination: set up, open its files, solve, time, commit the files. */
static wr_status run_combination(mb_run *run, wr_mb_case c, wr_normal_model m, int t) {
  mb_combo cb = {.c = c, .m = m, .t = t};
  wr_status st = combo_setup(run, &cb);
  if (st != WR_OK) {
    return st;
  }
  char base[160];
  combo_base(&cb, base, sizeof base);
  mb_files f;
  st = mb_files_open(&f, run->dir, &cb, base, run->err);
  if (st != WR_OK) {
    wr_load_free(cb.L);
    return st;
  }
  st = solve_positions(run, &cb, &f, base);
  wr_load_free(cb.L);
  if (st == WR_OK) {
    return mb_files_commit(&f, run->err);
  }
  mb_files_abort(&f);
  return st;
}

/* The combinations: A-1 cases x normal models, A-2 cases x normal x tangential. */
static wr_status run_all(mb_run *run) {
  wr_status st = WR_OK;
  for (int c = 0; c < WR_MB_NCASES && st == WR_OK; ++c) {
    for (int m = 0; m <= WR_NORMAL_EXACT && st == WR_OK; ++m) {
      for (int t = first_tangential(c); t <= last_tangential(c) && st == WR_OK; ++t) {
        if (selected(run->o, c, m, t)) {
          st = run_combination(run, (wr_mb_case)c, (wr_normal_model)m, t);
        }
      }
    }
  }
  return st;
}

/* The run after the set-up: the report's head, every combination, the
 * timing table and the computer; report.md committed or dropped. */
static wr_status run_report(mb_run *run, wr_afile *raf, const wr_profile *wheel,
                            const wr_profile *rail, const wr_creeptable_errstat *terr) {
  mb_report_header(run->rp, wheel, rail, run->o, run->table, terr);
  for (int c = 0; c < WR_MB_NCASES; ++c) {
    for (int m = 0; m <= WR_NORMAL_EXACT; ++m) {
      for (int t = 0; t <= WR_CREEP_NMODELS; ++t) {
        run->timings.ms[c][m][t] = NAN;
      }
    }
  }
  wr_status st = run_all(run);
  if (st != WR_OK) {
    wr_afile_abort(raf);
    return st;
  }
  mb_report_timing(run->rp, run->o, &run->timings);
  mb_computer(run->rp, run->o->machine);
  return wr_afile_commit(raf, run->err);
}

wr_status wr_mb_run(const wr_profile *wheel, const wr_profile *rail, const wr_mb_options *o,
                    const char *dir, wr_progress_fn progress, void *user, wr_error *err) {
  wr_mb_options def;
  if (o == NULL) {
    wr_mb_options_default(&def);
    o = &def;
  }
  mb_run run = {.o = o, .dir = dir, .err = err, .rc = {progress, user, 0, 0}};
  wr_status st = check_options(o, &run.mat, err);
  if (st != WR_OK) {
    return st;
  }
  if (o->summary != NULL) {
    memset(o->summary, 0, sizeof *o->summary);
  }
  st = wr_mkdir_p(dir, err);
  if (st == WR_OK) {
    st = setup_geometry(wheel, rail, o, dir, &run.g, err);
  }
  if (st != WR_OK) {
    return st;
  }
  run.rc.total = count_work(o);
  wr_afile *raf = NULL;
  st = mb_open_in(dir, "report.md", &raf, &run.rp, err);
  wr_creeptable_errstat terr;
  if (st == WR_OK) {
    st = build_table(o, &run.rc, &run.table, &terr, err);
    if (st != WR_OK) {
      wr_afile_abort(raf);
    }
  }
  if (st == WR_OK) {
    st = run_report(&run, raf, wheel, rail, &terr);
  }
  wr_geom_free(run.g);
  wr_creeptable_free(run.table);
  if (st == WR_EINTR) {
    wr_error_set(err, WR_EINTR, NULL, 0, "interrupted");
  }
  return st;
}
