/* benchutil.h -- timing helpers shared by the benchmark programs: CPU time,
 * medians, and the machine description printed with every result. */
#ifndef WR_BENCHUTIL_H
#define WR_BENCHUTIL_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/utsname.h>
#include <time.h>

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

static inline void bench_cpu_model(char *buf, size_t n) {
  snprintf(buf, n, "unknown");
  FILE *fp = fopen("/proc/cpuinfo", "r");
  if (fp == NULL) {
    return;
  }
  char line[512];
  while (fgets(line, sizeof line, fp) != NULL) {
    if (strncmp(line, "model name", 10) == 0) {
      char *c = strchr(line, ':');
      if (c != NULL) {
        c += 2;
        c[strcspn(c, "\n")] = '\0';
        snprintf(buf, n, "%s", c);
      }
      break;
    }
  }
  fclose(fp);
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
