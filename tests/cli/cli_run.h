/* cli_run.h -- what the CLI tests share: running the wheelrail binary
 * ($WHEELRAIL_BIN, set by CTest), interrupting it, and small file helpers.  Included by each
 * tests/cli/test_*.c (static: one copy per test program). */
#ifndef WR_TESTS_CLI_RUN_H
#define WR_TESTS_CLI_RUN_H

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "testutil.h"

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

static int exists(const char *path) {
  return access(path, F_OK) == 0;
}

static void write_file(const char *path, const char *text) {
  FILE *fp = fopen(path, "w");
  if (fp) {
    fputs(text, fp);
    fclose(fp);
  }
}

/* Entries of dir other than . and .. */
static inline int dir_entries(const char *dir) {
  DIR *d = opendir(dir);
  int n = 0;
  struct dirent *e;
  while (d && (e = readdir(d)) != NULL) {
    n += strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0;
  }
  if (d) {
    closedir(d);
  }
  return n;
}

static inline double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static inline void nap(double s) {
  struct timespec ts = {(time_t)s, (long)((s - (double)(time_t)s) * 1e9)};
  nanosleep(&ts, NULL);
}

static inline int file_has(const char *path, const char *text) {
  char *buf = wr_test_read_file(path);
  int has = buf != NULL && strstr(buf, text) != NULL;
  free(buf);
  return has;
}

/* Start wheelrail with argv (NULL-terminated, argv[0] = the subcommand) in a
 * process group of its own, stdout and stderr into log; wait until `ready`
 * appears in the log, or (ready_file) until that file exists, then `delay`
 * s more; send sig to the process (group when to_group), and wait for the
 * exit.  Returns the exit code (-1 when it did not exit by itself within
 * 20 s, -2 when it ended before the signal) and the seconds from the signal
 * to the exit in *dt. */
static inline int interrupt_when(const char *const *argv, const char *log, const char *ready,
                                 const char *ready_file, double delay, int sig, int to_group,
                                 double *dt) {
  fflush(stdout);
  pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    int fd = open(log, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) {
      _exit(126);
    }
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    const char *av[32];
    int n = 0;
    av[n++] = bin;
    for (int i = 0; argv[i] && n < 31; ++i) {
      av[n++] = argv[i];
    }
    av[n] = NULL;
    execv(bin, (char *const *)av);
    _exit(127);
  }
  *dt = -1.0;
  if (pid < 0) {
    return -1;
  }
  setpgid(pid, pid);
  int status = 0;
  double t0 = now();
  while ((ready != NULL && !file_has(log, ready)) || (ready_file != NULL && !exists(ready_file))) {
    if (now() - t0 > 60.0 || waitpid(pid, &status, WNOHANG) != 0) {
      break;
    }
    nap(0.01);
  }
  nap(delay);
  if (waitpid(pid, &status, WNOHANG) != 0) {
    printf("     the run ended before the signal\n");
    return -2;
  }
  double ts = now();
  kill(to_group ? -pid : pid, sig);
  int done = 0;
  while (now() - ts < 20.0) {
    if (waitpid(pid, &status, WNOHANG) == pid) {
      done = 1;
      break;
    }
    nap(0.01);
  }
  *dt = now() - ts;
  if (!done) {
    kill(-pid, SIGKILL); /* the group started above */
    waitpid(pid, &status, 0);
    return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/* interrupt_when without a file to wait for (ready NULL: wait delay s). */
static inline int interrupt(const char *const *argv, const char *log, const char *ready,
                            double delay, int sig, int to_group, double *dt) {
  return interrupt_when(argv, log, ready, NULL, ready ? 0.0 : delay, sig, to_group, dt);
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
