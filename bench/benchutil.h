/* benchutil.h -- timing helpers shared by the benchmark programs: CPU time,
 * medians, and the machine description printed with every result (the CPU
 * model read by cli/machine.c, which every benchmark compiles). */
#ifndef WR_BENCHUTIL_H
#define WR_BENCHUTIL_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/utsname.h>
#include <time.h>

#include "machine.h"

static inline double bench_cpu_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static inline int bench_cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* Median of n values (sorts them). */
static inline double bench_median(double *v, size_t n) {
  qsort(v, n, sizeof *v, bench_cmp);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* The CPU model name (cli/machine.c, shared with the CLI). */
static inline void bench_cpu_model(char *buf, size_t n) {
  machine_cpu_model(buf, n);
}

/* "# machine: <cpu>, <kernel>, compiler <id>" */
static inline void bench_print_machine(FILE *fp) {
  char cpu[256];
  bench_cpu_model(cpu, sizeof cpu);
  struct utsname u;
  uname(&u);
  fprintf(fp, "# machine: %s; %s %s; compiler %s %s\n", cpu, u.sysname, u.release,
#if defined(__clang__)
          "clang", __clang_version__
#elif defined(__GNUC__)
          "gcc", __VERSION__
#else
          "cc", ""
#endif
  );
}

#endif
