/* manchester_internal.h -- what the files of the Manchester benchmark share
 * (private to src/cases/): the driver (manchester.c) calls the CSV writers
 * (manchester_csv.c), the report (manchester_report.c) and the timing
 * (manchester_time.c).  Units of the rows: wheelrail/manchester.h. */
#ifndef WR_CASES_MANCHESTER_INTERNAL_H
#define WR_CASES_MANCHESTER_INTERNAL_H

#include <stdio.h>

#include "wheelrail/creeptable.h"
#include "wheelrail/io.h"
#include "wheelrail/manchester.h"

/* The creep table's range of ellipse ratios a/b (built in manchester.c,
 * stated in the report). */
#define MB_TABLE_RATIO_MIN 0.04
#define MB_TABLE_RATIO_MAX 25.0

/* manchester.c: the progress of a run, positions done of total. */
typedef struct mb_progress {
  wr_progress_fn progress; /* may be NULL */
  void *user;
  size_t done, total;
} mb_progress;
/* Count n more positions done and ask the callback; non-zero: stop. */
int mb_tick(mb_progress *r, size_t n);

/* One combination being solved: sub-case, models, its loaded wheelset. */
typedef struct mb_combo {
  wr_mb_case c;
  wr_normal_model m;
  int t;      /* tangential model (wr_creep_model); -1 in case A-1 */
  wr_load *L; /* owned by the driver */
  const wr_material *mat;
  wr_rolling_options ro; /* case A-2 */
} mb_combo;

/* Times of the combinations [ms per run]: [case][normal][tangential + 1], NaN: not timed. */
typedef struct mb_timings {
  double ms[WR_MB_NCASES][WR_NORMAL_EXACT + 1][WR_CREEP_NMODELS + 1];
} mb_timings;

/* The output files of one combination (NULL: not written by it). */
typedef struct mb_files {
  wr_afile *caf, *paf, *taf; /* <base>.csv, <base>_patches.csv, the traction CSV */
  FILE *cp, *pp, *tp;
} mb_files;

/* manchester_csv.c */
/* Open dir/name atomically (wheelrail/io.h). */
wr_status mb_open_in(const char *dir, const char *name, wr_afile **af, FILE **fp, wr_error *err);
/* Write profile p as dir/name (plain table). */
wr_status mb_write_profile(const wr_profile *p, const char *dir, const char *name, wr_error *err);
/* Open the files of combination cb (file name base) and write their header
 * lines; on failure none is left open. */
wr_status mb_files_open(mb_files *f, const char *dir, const mb_combo *cb, const char *base,
                        wr_error *err);
/* Commit the files in order (the rest dropped after a failure). */
wr_status mb_files_commit(mb_files *f, wr_error *err);
/* Drop the files (NULL ones skipped). */
void mb_files_abort(mb_files *f);
/* The rows of position k into every file of the combination (load status ls,
 * creep result rr with status rs in case A-2). */
void mb_rows(const mb_files *f, const mb_combo *cb, int k, wr_status ls,
             const wr_rolling_result *rr, wr_status rs);
/* The header line of <case>_<model>.csv (a2: with the creep columns). */
void mb_csv_header(FILE *fp, int a2);
/* One row per loaded patch of the current solution st of L (tang >= 0: the
 * creep columns of model tang from rr, status rst). */
void mb_csv_rows(FILE *fp, wr_mb_case c, wr_normal_model m, int step, const wr_load *L,
                 wr_status st, int tang, const wr_rolling_result *rr, wr_status rst);
/* FASTSIM's traction map of every loaded patch (case A-2, fastsim). */
void mb_traction_rows(FILE *fp, wr_mb_case c, wr_normal_model m, int step, wr_load *L,
                      const wr_material *mat, const wr_rolling_options *ro,
                      const wr_rolling_result *rr);
/* Kalker's exact traction of every element in contact (case A-2, exact). */
void mb_exact_traction_rows(FILE *fp, wr_mb_case c, wr_normal_model m, int step, const wr_load *L);
/* The loaded patches strip by strip (case A-1). */
void mb_patch_rows(FILE *fp, wr_mb_case c, wr_normal_model m, int step, const wr_load *L);

/* manchester_report.c */
/* The row of position step of case A-1 (load solve status st, model m). */
void mb_report_rows(FILE *rp, const wr_load *L, int step, wr_status st, wr_normal_model m);
/* The row of position step of case A-2 (load status ls, creep result rr, status rs). */
void mb_report_rows_a2(FILE *rp, const wr_load *L, int step, wr_status ls,
                       const wr_rolling_result *rr, wr_status rs);
/* The title (the benchmark's data, how to read the tables) and the creep
 * table's check (table NULL: not built). */
void mb_report_header(FILE *rp, const wr_profile *wheel, const wr_profile *rail,
                      const wr_mb_options *o, const wr_creeptable *table,
                      const wr_creeptable_errstat *terr);
/* The head of a combination's section: title and table header. */
void mb_report_section(FILE *rp, const mb_combo *cb);
/* The end of a section: the count of failed positions, if any. */
void mb_report_failures(FILE *rp, int failures);
/* The "Computational time for 1000 runs" section. */
void mb_report_timing(FILE *rp, const wr_mb_options *o, const mb_timings *tm);
/* The "Computer" section: the caller's description (wr_mb_options.machine,
 * NULL: says it was not described) and how the times were measured. */
void mb_computer(FILE *rp, const char *machine);

/* manchester_time.c */
/* CPU time of the process [s]. */
double mb_cpu_seconds(void);
/* Solve the combination's positions nruns times; *ms = CPU time per run
 * [ms] (NaN when interrupted: WR_EINTR). */
wr_status mb_time_combination(const mb_combo *cb, int nruns, mb_progress *pr, double *ms);

#endif
