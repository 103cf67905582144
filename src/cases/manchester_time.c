/* manchester_time.c -- the Manchester benchmark's timing (wheelrail/manchester.h):
 * CPU time of the process, for the "computational time for 1000 runs". */
#include <time.h>

#include "cases/manchester_internal.h"

double mb_cpu_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
