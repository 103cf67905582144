/* manchester_internal.h -- what the files of the Manchester benchmark share
 * (private to src/cases/): the driver (manchester.c) calls the CSV writers
 * (manchester_csv.c), the report (manchester_report.c) and the timing
 * (manchester_time.c).  Units of the rows: wheelrail/manchester.h. */
#ifndef WR_CASES_MANCHESTER_INTERNAL_H
#define WR_CASES_MANCHESTER_INTERNAL_H

#include <stdio.h>

#include "wheelrail/manchester.h"

/* manchester_csv.c */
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
void mb_exact_traction_rows(FILE *fp, wr_mb_case c, wr_normal_model m, int step,
                            const wr_load *L);
/* The loaded patches strip by strip (case A-1). */
void mb_patch_rows(FILE *fp, wr_mb_case c, wr_normal_model m, int step, const wr_load *L);

/* manchester_report.c */
/* The row of position step of case A-1 (load solve status st, model m). */
void mb_report_rows(FILE *rp, const wr_load *L, int step, wr_status st, wr_normal_model m);
/* The row of position step of case A-2 (load status ls, creep result rr, status rs). */
void mb_report_rows_a2(FILE *rp, const wr_load *L, int step, wr_status ls,
                       const wr_rolling_result *rr, wr_status rs);
/* The "Computer" section. */
void mb_computer(FILE *rp);

/* manchester_time.c */
/* CPU time of the process [s]. */
double mb_cpu_seconds(void);

#endif
