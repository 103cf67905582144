/* wheelrail/manchester.h -- the Manchester contact benchmark, case A
 * ([MCB-Spec] sec. 6; [ShackletonIwnicki2008]).
 *
 * Case A-1 (normal contact, static wheelset): A1.1 lateral displacement
 * y = 0 ... 10 mm in 0.5 mm steps; A1.2 the same with yaw 0 ... -24 mrad in
 * -1.2 mrad steps (table 6.2: all negative).  Case A-2 (tangential contact)
 * rolls the same wheelset at 2 m/s.  Benchmark wheelset and track: tape
 * circle radius 460 mm at 70 mm from the flange back, flange-back spacing
 * 1360 mm, gauge 1435 mm at 14 mm, axle load 20 kN at the axle centre,
 * E = 2.1e11 Pa, nu = 0.28, mu = 0.3; rigid wheelset and track, elastic
 * contact.
 *
 * The driver writes, into a directory:
 *   <case>_<model>.csv          case A-1: one row per contact patch
 *   <case>_<model>_patches.csv  the patches strip by strip (for the plots)
 *   <case>_<normal>_<tangential>.csv          case A-2: the A-1 columns plus omega_rad_s,
 *                               xi, eta, phi_1pm, fx_N, fy_N, mz_Nm, fx_track_N,
 *                               fy_track_N, fz_track_N (creep forces on the wheel)
 *   <case>_<normal>_fastsim_traction.csv  FASTSIM's tangential stress and
 *                               adhesion/slip map of every patch
 *   <case>_<normal>_exact_traction.csv    the same from Kalker's exact theory (per
 *                               boundary element)
 *   wheel.txt, rail.txt         the placed profiles (local coordinates)
 *   report.md                   every item of table 6.3 per sub-case and model,
 *                               the time of repeated runs, the computer
 *                               (as the caller describes it: wr_mb_options.machine)
 * Plots are made from these by tools/plot_manchester.py (the CLI runs it). */
#ifndef WHEELRAIL_MANCHESTER_H
#define WHEELRAIL_MANCHESTER_H

#include "wheelrail/contact.h"
#include "wheelrail/geometry.h"
#include "wheelrail/load.h"
#include "wheelrail/profile.h"
#include "wheelrail/rolling.h"
#include "wheelrail/status.h"
#include "wheelrail/tables.h"

typedef enum wr_mb_case { WR_MB_A11 = 0, WR_MB_A12, WR_MB_A21, WR_MB_A22, WR_MB_NCASES } wr_mb_case;

/* "A1.1", "A1.2", "A2.1", "A2.2" */
const char *wr_mb_case_name(wr_mb_case c);
wr_status wr_mb_case_parse(const char *name, wr_mb_case *c);

/* Position k (0 ... 20) of a sub-case: y [m], yaw [rad]. */
void wr_mb_position(wr_mb_case c, int k, double *y, double *yaw);
#define WR_MB_NPOS 21

/* Most combinations of a run: A-1 x 5 normal models + A-2 x 5 x 7 tangential
 * (two sub-cases each). */
#define WR_MB_MAX_COMBINATIONS (2 * 5 + 2 * 5 * 7)

/* A combination in which positions failed (their load or creep solve
 * returned an error: see the status columns of its CSV). */
typedef struct wr_mb_failure {
  char name[160];   /* the file name base, e.g. "A1.1_exact", "A2.1_hertz_fastsim" */
  int failed;       /* positions that failed, of WR_MB_NPOS */
  wr_status status; /* the first failure's status */
} wr_mb_failure;

/* What a run could not solve (filled by wr_mb_run when wr_mb_options.summary
 * is set; also on WR_EINTR, for what was done). */
typedef struct wr_mb_summary {
  int combinations;                             /* combinations solved */
  int nfailed;                                  /* entries of failed[] */
  wr_mb_failure failed[WR_MB_MAX_COMBINATIONS]; /* in the order of the run */
} wr_mb_summary;

typedef struct wr_mb_options {
  unsigned cases;        /* bit (1 << wr_mb_case) per sub-case; default all four */
  unsigned normal;       /* bit (1 << wr_normal_model) per model; default all: hertz,
                            multi-hertz, semi-hertz, kik-piotrowski, exact */
  unsigned tangential;   /* case A-2: bit (1 << wr_creep_model) per model; default all: linear,
                            johnson-vermeulen, shen-hedrick-elkins, polach, fastsim, table,
                            exact */
  double speed, mu;      /* case A-2: forward speed [m/s] and friction; default 2, 0.3 */
  double E, nu;          /* wheel and rail [Pa], [-]; default 2.1e11, 0.28 */
  double load;           /* axle load [N]; default 20e3 */
  int timing_runs;       /* repetitions of each sub-case for the timing; default 1000 (0: none) */
  int exact_timing_runs; /* the same for combinations with an exact model, at most timing_runs;
                            default 20 */
  double exact_element;  /* exact models: element size [m]; default 0.2e-3 */
  /* exact creep: rolling step dq [m], exact_element/10 <= dq <= exact_element; default 0:
   * the element size (wr_exact_set_rolling_step) */
  double exact_rolling_step;
  wr_wheelset_params ws;              /* default: the benchmark's */
  wr_track_params tr;                 /* default: the benchmark's */
  const char *wheel_name, *rail_name; /* for the report */
  wr_mb_summary *summary;             /* optional output (default NULL): failed positions */
  /* the computer the times are measured on, for report.md's "Computer" section:
   * Markdown list lines ("* CPU: ...\n* RAM: ...\n"), printed as given; default NULL:
   * the section says the machine was not described (the library does not read it) */
  const char *machine;
} wr_mb_options;

void wr_mb_options_default(wr_mb_options *o);

/* Run the selected sub-cases and models for the wheel and rail profiles (the
 * same on both sides) and write the outputs into dir (created).  progress may
 * be NULL; a non-zero return from it stops the run (WR_EINTR, nothing of the
 * unfinished output is left behind).  Every file is written atomically. */
wr_status wr_mb_run(const wr_profile *wheel, const wr_profile *rail, const wr_mb_options *o,
                    const char *dir, wr_progress_fn progress, void *user, wr_error *err);

#endif
