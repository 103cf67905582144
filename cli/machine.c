/* machine.c -- the computer a timing was measured on (machine.h): the CPU
 * model and RAM from /proc, the cores online from sysconf, the compiler and
 * flags from the build's definitions. */
#include "machine.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#ifndef WR_COMPILER_ID
#define WR_COMPILER_ID "unknown"
#endif
#ifndef WR_COMPILE_FLAGS
#define WR_COMPILE_FLAGS ""
#endif

/* KiB in a GiB (/proc/meminfo counts kB = KiB) */
#define MACHINE_KIB_PER_GIB (1024.0 * 1024.0)

void machine_cpu_model(char *buf, size_t n) {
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

/* Total RAM [GiB], NaN when not found. */
static double machine_ram_gib(void) {
  double mem = NAN;
  FILE *fp = fopen("/proc/meminfo", "r");
  if (fp == NULL) {
    return mem;
  }
  char line[256];
  while (fgets(line, sizeof line, fp) != NULL) {
    long kb;
    if (sscanf(line, "MemTotal: %ld kB", &kb) == 1) {
      mem = (double)kb / MACHINE_KIB_PER_GIB;
      break;
    }
  }
  fclose(fp);
  return mem;
}

void machine_describe(char *buf, size_t n) {
  char cpu[256];
  machine_cpu_model(cpu, sizeof cpu);
  long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
  snprintf(buf, n,
           "* CPU: %s, %ld logical cores online; runs use one core (single thread)\n"
           "* RAM: %.1f GiB\n"
           "* program: wheelrail (C11 library and command-line tool), compiled with %s, flags "
           "\"%s\"\n",
           cpu, ncpu, machine_ram_gib(), WR_COMPILER_ID, WR_COMPILE_FLAGS);
}
