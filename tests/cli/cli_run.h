/* cli_run.h -- what the CLI tests share: running the wheelrail binary
 * ($WHEELRAIL_BIN, set by CTest) and small file helpers.  Included by each
 * tests/cli/test_*.c (static: one copy per test program). */
#ifndef WR_TESTS_CLI_RUN_H
#define WR_TESTS_CLI_RUN_H

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

static const char *bin;
static char out[1 << 16]; /* output of the last run (stdout and stderr) */

/* Run "$WHEELRAIL_BIN <args> 2>&1"; returns the exit code (-1 if it did not exit). */
static int run(const char *fmt, ...) {
  static char args[8192], cmd[9000];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(args, sizeof args, fmt, ap);
  va_end(ap);
  snprintf(cmd, sizeof cmd, "'%s' %s 2>&1", bin, args);
  out[0] = '\0';
  FILE *p = popen(cmd, "r");
  if (p == NULL) {
    return -1;
  }
  size_t n = fread(out, 1, sizeof out - 1, p);
  out[n] = '\0';
  int st = pclose(p);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static int exists(const char *path) { return access(path, F_OK) == 0; }

static void write_file(const char *path, const char *text) {
  FILE *fp = fopen(path, "w");
  if (fp) {
    fputs(text, fp);
    fclose(fp);
  }
}

/* Set bin from $WHEELRAIL_BIN; 0 when it is not there (the test then skips). */
static int find_bin(void) {
  bin = getenv("WHEELRAIL_BIN");
  if (bin == NULL || access(bin, X_OK) != 0) {
    printf("skip: WHEELRAIL_BIN not set or not executable (run through ctest)\n");
    return 0;
  }
  return 1;
}

#endif
