/* manchester_time.c -- the Manchester benchmark's timing (wheelrail/manchester.h):
 * the benchmark's "computational time for 1000 runs", each run solving the
 * sub-case's 21 positions in order as the first pass did (without writing),
 * measured as CPU time of the process. */
#include <math.h>
#include <time.h>

#include "cases/manchester_internal.h"

double mb_cpu_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* One run: the positions of the sub-case, ticking the progress after each
 * (an interrupt is seen within one solve). */
static wr_status one_run(const mb_combo *cb, mb_progress *pr) {
  for (int k = 0; k < WR_MB_NPOS; ++k) {
    double y, yaw;
    wr_mb_position(cb->c, k, &y, &yaw);
    wr_status ls = wr_load_solve(cb->L, y, yaw);
    if (cb->t >= 0 && !wr_is_error(ls)) {
      wr_rolling_result rr;
      if (cb->t != WR_CREEP_EXACT || !wr_is_error(wr_load_exact_prepare(cb->L))) {
        wr_rolling_solve(cb->L, cb->mat, &cb->ro, &rr);
      }
    }
    if (mb_tick(pr, 1)) {
      return WR_EINTR;
    }
  }
  return WR_OK;
}

wr_status mb_time_combination(const mb_combo *cb, int nruns, mb_progress *pr, double *ms) {
  wr_status st = WR_OK;
  double t0 = mb_cpu_seconds();
  for (int r = 0; r < nruns && st == WR_OK; ++r) {
    st = one_run(cb, pr);
  }
  double dt = mb_cpu_seconds() - t0;
  *ms = st == WR_OK ? dt * 1000.0 / nruns : NAN;
  return st;
}
