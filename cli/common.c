/* common.c -- option parsing, profile loading, errors, progress, interrupts
 * and the plotting scripts for the wheelrail command (cli.h). */
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"

volatile sig_atomic_t cli_interrupted = 0;

static void on_signal(int sig) {
  if (cli_interrupted) {
    /* second interrupt: give up at once (temporary files may remain) */
    signal(sig, SIG_DFL);
    raise(sig);
  }
  cli_interrupted = 1;
}

void cli_install_signals(void) {
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
}

/* A message bigger than this is formatted into a malloc'd buffer. */
#define CLI_MSG_SMALL 512

/* vfprintf(stderr, fmt, ap) through wr_fputs_escaped. */
static void veprint_escaped(const char *fmt, va_list ap) {
  char small[CLI_MSG_SMALL];
  va_list aq;
  va_copy(aq, ap);
  int n = vsnprintf(small, sizeof small, fmt, ap);
  char *msg = small;
  if (n >= (int)sizeof small) {
    msg = malloc((size_t)n + 1);
    if (msg != NULL) {
      vsnprintf(msg, (size_t)n + 1, fmt, aq);
    } else {
      msg = small; /* out of memory: the message cut off */
    }
  }
  va_end(aq);
  if (n >= 0) {
    wr_fputs_escaped(msg, stderr);
  }
  if (msg != small) {
    free(msg);
  }
}

int cli_fail(const char *what, const wr_error *err) {
  char buf[1200];
  wr_error_format(err, buf, sizeof buf);
  fputs("wheelrail: ", stderr);
  if (what && what[0]) {
    wr_fputs_escaped(what, stderr);
    fputs(": ", stderr);
  }
  wr_fputs_escaped(buf, stderr);
  fputc('\n', stderr);
  return err && err->status == WR_EINTR ? EXIT_INTERRUPTED : EXIT_FAIL;
}

int cli_failf(const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  fputs("wheelrail: ", stderr);
  veprint_escaped(fmt, ap);
  fputc('\n', stderr);
  va_end(ap);
  return EXIT_FAIL;
}

int cli_usage_error(const char *cmd, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  fprintf(stderr, "wheelrail %s: ", cmd);
  veprint_escaped(fmt, ap);
  fprintf(stderr, "\n(see: wheelrail %s --help)\n", cmd);
  va_end(ap);
  return EXIT_USAGE;
}

int cli_opt(int argc, char **argv, int *i, const char *name, const char **value) {
  size_t n = strlen(name);
  const char *a = argv[*i];
  if (strncmp(a, name, n) != 0) {
    return 0;
  }
  if (a[n] == '=') {
    *value = a + n + 1;
    return 1;
  }
  if (a[n] != '\0') {
    return 0;
  }
  if (*i + 1 >= argc) {
    fprintf(stderr, "wheelrail: option %s needs a value\n", name);
    return -1;
  }
  *value = argv[++*i];
  return 1;
}

int cli_flag(char **argv, int i, const char *name) {
  return strcmp(argv[i], name) == 0;
}

int cli_number(const char *cmd, const char *opt, const char *s, double *out) {
  wr_status st = wr_parse_decimal(s, out); /* wheelrail/io.h: no hex, inf, nan, blanks */
  if (st == WR_ERANGE) {
    cli_usage_error(cmd, "%s: \"%s\" is beyond the range of a number", opt, s);
    return -1;
  }
  if (st != WR_OK) {
    cli_usage_error(cmd, "%s: \"%s\" is not a decimal number", opt, s);
    return -1;
  }
  return 0;
}

/* "(500, 2500)", "[0, 50)", ">= 0": the accepted values of r, in buf. */
static const char *range_text(const cli_range *r, char *buf, size_t n) {
  if (isinf(r->hi)) {
    snprintf(buf, n, "%s %g", r->lo_in ? ">=" : ">", r->lo);
  } else if (isinf(r->lo)) {
    snprintf(buf, n, "%s %g", r->hi_in ? "<=" : "<", r->hi);
  } else {
    snprintf(buf, n, "%c%g, %g%c", r->lo_in ? '[' : '(', r->lo, r->hi, r->hi_in ? ']' : ')');
  }
  return buf;
}

int cli_in_range(const cli_range *r, double x) {
  return (r->lo_in ? x >= r->lo : x > r->lo) && (r->hi_in ? x <= r->hi : x < r->hi);
}

int cli_range_error(const char *cmd, const char *opt, const char *s, const cli_range *r) {
  char text[64];
  return cli_usage_error(cmd, "%s: %s is out of range: accepted %s%s%s", opt, s,
                         range_text(r, text, sizeof text), r->unit[0] ? " " : "", r->unit);
}

int cli_number_in(const char *cmd, const char *opt, const char *s, const cli_range *r,
                  double *out) {
  double x;
  if (cli_number(cmd, opt, s, &x)) {
    return -1;
  }
  if (!cli_in_range(r, x)) {
    cli_range_error(cmd, opt, s, r);
    return -1;
  }
  *out = x;
  return 0;
}

/* The rail inclination wr_profile_generate accepts, as a slope (wheelrail/profile.h). */
static const cli_range inclination_range = {0.0, WR_PROFILE_GEN_INCLINATION_MAX, 1, 1, ""};

int cli_inclination(const char *cmd, const char *s, double *out) {
  const char *sep = strpbrk(s, ":/");
  if (sep) {
    char a[64];
    size_t n = (size_t)(sep - s);
    if (n == 0 || n >= sizeof a) {
      cli_usage_error(cmd, "--inclination: \"%s\" is not 1:N", s);
      return -1;
    }
    memcpy(a, s, n);
    a[n] = '\0';
    double p, q;
    if (cli_number(cmd, "--inclination", a, &p) || cli_number(cmd, "--inclination", sep + 1, &q)) {
      return -1;
    }
    if (!(q > 0.0) || !(p >= 0.0)) {
      cli_usage_error(cmd, "--inclination: \"%s\" must be p:q with q > 0", s);
      return -1;
    }
    *out = p / q;
  } else if (cli_number(cmd, "--inclination", s, out)) {
    return -1;
  }
  if (!cli_in_range(&inclination_range, *out)) {
    char text[64];
    cli_usage_error(cmd, "--inclination: %s is out of range: accepted %s (a slope: 1:40 = 0.025)",
                    s, range_text(&inclination_range, text, sizeof text));
    return -1;
  }
  return 0;
}

char *cli_next_item(char **cursor, char sep) {
  char *item = *cursor;
  if (item == NULL) {
    return NULL;
  }
  char *end = strchr(item, sep);
  if (end != NULL) {
    *end = '\0';
    *cursor = end + 1;
  } else {
    *cursor = NULL;
  }
  return item;
}

/* "from:to" or "from:step:to" in buf (s: the option's value, for messages). */
static int list_range(const char *cmd, const char *opt, const char *s, char *buf, double **out,
                      size_t max, size_t *n) {
  double v[3];
  int k = 0;
  char *cur = buf;
  for (char *tok; (tok = cli_next_item(&cur, ':')) != NULL; ++k) {
    if (k >= 3 || tok[0] == '\0') {
      cli_usage_error(cmd, "%s: \"%s\" is not from:to or from:step:to", opt, s);
      return -1;
    }
    if (cli_number(cmd, opt, tok, &v[k])) {
      return -1;
    }
  }
  double a = v[0], step = k == 3 ? v[1] : 1.0, b = k == 3 ? v[2] : v[1];
  if (k < 2 || !(step > 0.0) || b < a) {
    cli_usage_error(cmd, "%s: \"%s\" is not from:to or from:step:to", opt, s);
    return -1;
  }
  double count = floor((b - a) / step + 1e-9) + 1.0;
  if (!(count <= (double)max)) {
    cli_usage_error(cmd, "%s: \"%s\" gives %.4g values, at most %zu", opt, s, count, max);
    return -1;
  }
  *out = malloc(((size_t)count + 1) * sizeof **out);
  if (*out == NULL) {
    cli_failf("%s: out of memory", cmd);
    return -1;
  }
  for (double x = a; x <= b + 1e-9 * step && *n < (size_t)count + 1; x += step) {
    (*out)[(*n)++] = x;
  }
  return 0;
}

/* "1,2,3.5" in buf: every element a number (none empty). */
static int list_values(const char *cmd, const char *opt, const char *s, char *buf, double **out,
                       size_t max, size_t *n) {
  size_t cap = 1;
  for (const char *c = s; *c; ++c) {
    cap += *c == ',';
  }
  if (cap > max) {
    cli_usage_error(cmd, "%s: %zu values, at most %zu", opt, cap, max);
    return -1;
  }
  *out = malloc(cap * sizeof **out);
  if (*out == NULL) {
    cli_failf("%s: out of memory", cmd);
    return -1;
  }
  char *cur = buf;
  for (char *tok; (tok = cli_next_item(&cur, ',')) != NULL; ++*n) {
    if (tok[0] == '\0') {
      cli_usage_error(cmd, "%s: \"%s\" has an empty element (a list is 1,2,3.5)", opt, s);
      return -1;
    }
    if (cli_number(cmd, opt, tok, &(*out)[*n])) {
      return -1;
    }
  }
  return 0;
}

int cli_list(const char *cmd, const char *opt, const char *s, double **out, size_t max, size_t *n) {
  *n = 0;
  *out = NULL;
  if (s[0] == '\0') {
    return cli_usage_error(cmd, "%s: empty list", opt), -1;
  }
  size_t len = strlen(s);
  char *buf = malloc(len + 1);
  if (buf == NULL) {
    cli_failf("%s: out of memory", cmd);
    return -1;
  }
  memcpy(buf, s, len + 1);
  int rc = strchr(buf, ':') ? list_range(cmd, opt, s, buf, out, max, n)
                            : list_values(cmd, opt, s, buf, out, max, n);
  free(buf);
  if (rc != 0) {
    free(*out);
    *out = NULL;
    *n = 0;
  }
  return rc;
}

wr_status cli_load_profile(const char *spec, wr_profile_kind kind, double inclination,
                           wr_profile **out, wr_error *err) {
  wr_profile_kind std = wr_profile_standard_kind(spec);
  if (std != WR_PROFILE_UNKNOWN) {
    if (std != kind) {
      return (wr_error_clear(err), err->status = WR_EINVAL,
              snprintf(err->msg, sizeof err->msg, "%s is a %s profile, not a %s", spec,
                       std == WR_PROFILE_WHEEL ? "wheel" : "rail",
                       kind == WR_PROFILE_WHEEL ? "wheel" : "rail"),
              WR_EINVAL);
    }
    wr_profile_gen g;
    wr_profile_gen_default(&g);
    g.inclination = inclination;
    return wr_profile_generate(spec, &g, out, err);
  }
  return cli_load_file(spec, kind, out, err);
}

wr_status cli_load_file(const char *path, wr_profile_kind kind, wr_profile **out, wr_error *err) {
  wr_status st = wr_profile_read(path, kind, NULL, out, err);
  if (st != WR_OK) {
    return st;
  }
  for (size_t i = 0; i < wr_profile_warning_count(*out); ++i) {
    fprintf(stderr, "wheelrail: warning: %s\n", wr_profile_warning(*out, i)); /* escaped */
  }
  if (!cli_profile_unchecked) {
    st = wr_profile_check_plausible(*out, kind, path, err);
    if (st != WR_OK) {
      wr_profile_free(*out);
      *out = NULL;
      size_t len = strlen(err->msg);
      snprintf(err->msg + len, sizeof err->msg - len, " (--no-profile-check: use it anyway)");
    }
  }
  return st;
}

int cli_profile_unchecked = 0;

const char *const cli_geom_usage =
    "  --wheel FILE|NAME     wheel profile (both sides); default S1002 (generated)\n"
    "  --rail FILE|NAME      rail profile (both sides); default UIC60-MB (generated,\n"
    "                        the Manchester benchmark's UIC60)\n"
    "  --wheel-left, --rail-left FILE|NAME   a different profile on the left side\n"
    "  --inclination 1:N     cant of generated rails, 0 ... 1:5 (default 1:40); rail\n"
    "                        files are taken as already inclined\n"
    "  --rail-rotation MRAD  extra rotation of the rails (positive cants the head\n"
    "                        toward the track centre), in (-300, 300); default 0\n"
    "  --gauge MM            track gauge, in (500, 2500) (default 1435)\n"
    "  --gauge-depth MM      depth of the gauge points below the top, in [0, 50)\n"
    "                        (default 14)\n"
    "  --flange-back MM      flange-back spacing, in (500, 2500) (default 1360)\n"
    "  --tape-radius MM      rolling radius at the tape circle, in (100, 2000)\n"
    "                        (default 460)\n"
    "  --tape-offset MM      tape circle distance from the flange back, in [0, 300)\n"
    "                        (default 70)\n"
    "  --max-gap MM          also report secondary contacts whose gap is below this,\n"
    "                        >= 0 (default 0: only touching points)\n"
    "  --no-profile-check    use profile files that do not look like a wheel or a rail\n"
    "                        (extent, flange side, highest point: docs/profiles.md)\n";

void cli_geom_args_default(cli_geom_args *a) {
  a->wheel = "S1002";
  a->rail = "UIC60-MB";
  a->wheel_left = NULL;
  a->rail_left = NULL;
  a->inclination = 1.0 / 40.0;
  wr_wheelset_params_default(&a->ws);
  wr_track_params_default(&a->tr);
  wr_geom_options_default(&a->go);
}

int cli_geom_option(const char *cmd, int argc, char **argv, int *i, cli_geom_args *a) {
  const char *v;
  int r;
  if (cli_flag(argv, *i, "--no-profile-check")) {
    cli_profile_unchecked = 1;
    return 1;
  }
  if ((r = cli_opt(argc, argv, i, "--wheel-left", &v))) {
    return r < 0 ? -1 : (a->wheel_left = v, 1);
  }
  if ((r = cli_opt(argc, argv, i, "--rail-left", &v))) {
    return r < 0 ? -1 : (a->rail_left = v, 1);
  }
  if ((r = cli_opt(argc, argv, i, "--wheel", &v))) {
    return r < 0 ? -1 : (a->wheel = v, 1);
  }
  if ((r = cli_opt(argc, argv, i, "--rail", &v))) {
    return r < 0 ? -1 : (a->rail = v, 1);
  }
  if ((r = cli_opt(argc, argv, i, "--inclination", &v))) {
    return r < 0 || cli_inclination(cmd, v, &a->inclination) ? -1 : 1;
  }
  /* wr_geom_alloc's accepted ranges (WR_GEOM_* of wheelrail/geometry.h), in the options'
   * units (mm, mrad) */
  struct {
    const char *name;
    double *dst;
    double scale;
    cli_range range;
  } num[] = {
      {"--rail-rotation",
       &a->tr.rail_rotation,
       1e-3,
       {-WR_GEOM_RAIL_ROTATION_MAX * 1e3, WR_GEOM_RAIL_ROTATION_MAX * 1e3, 0, 0, "mrad"}},
      {"--gauge",
       &a->tr.gauge,
       1e-3,
       {WR_GEOM_SPACING_MIN * 1e3, WR_GEOM_SPACING_MAX * 1e3, 0, 0, "mm"}},
      {"--gauge-depth", &a->tr.gauge_depth, 1e-3, {0.0, WR_GEOM_GAUGE_DEPTH_MAX * 1e3, 1, 0, "mm"}},
      {"--flange-back",
       &a->ws.flange_back_spacing,
       1e-3,
       {WR_GEOM_SPACING_MIN * 1e3, WR_GEOM_SPACING_MAX * 1e3, 0, 0, "mm"}},
      {"--tape-radius",
       &a->ws.tape_radius,
       1e-3,
       {WR_GEOM_RADIUS_MIN * 1e3, WR_GEOM_RADIUS_MAX * 1e3, 0, 0, "mm"}},
      {"--tape-offset", &a->ws.tape_offset, 1e-3, {0.0, WR_GEOM_TAPE_OFFSET_MAX * 1e3, 1, 0, "mm"}},
      {"--max-gap", &a->go.max_gap, 1e-3, {0.0, INFINITY, 1, 0, "mm"}}};
  for (size_t k = 0; k < sizeof num / sizeof num[0]; ++k) {
    if ((r = cli_opt(argc, argv, i, num[k].name, &v))) {
      double x;
      if (r < 0 || cli_number_in(cmd, num[k].name, v, &num[k].range, &x)) {
        return -1;
      }
      *num[k].dst = x * num[k].scale;
      return 1;
    }
  }
  return 0;
}

wr_geom *cli_geom_build(const cli_geom_args *a) {
  wr_error err;
  wr_error_clear(&err);
  wr_profile *w = NULL, *r = NULL, *wl = NULL, *rl = NULL;
  wr_geom *g = NULL;
  if (cli_load_profile(a->wheel, WR_PROFILE_WHEEL, a->inclination, &w, &err) != WR_OK) {
    cli_fail("wheel", &err);
    goto done;
  }
  if (cli_load_profile(a->rail, WR_PROFILE_RAIL, a->inclination, &r, &err) != WR_OK) {
    cli_fail("rail", &err);
    goto done;
  }
  if (a->wheel_left &&
      cli_load_profile(a->wheel_left, WR_PROFILE_WHEEL, a->inclination, &wl, &err) != WR_OK) {
    cli_fail("left wheel", &err);
    goto done;
  }
  if (a->rail_left &&
      cli_load_profile(a->rail_left, WR_PROFILE_RAIL, a->inclination, &rl, &err) != WR_OK) {
    cli_fail("left rail", &err);
    goto done;
  }
  if (wr_geom_alloc(wl ? wl : w, w, rl ? rl : r, r, &a->ws, &a->tr, &a->go, &g, &err) != WR_OK) {
    cli_fail("wheelset on track", &err);
    g = NULL;
  }
done:
  wr_profile_free(w);
  wr_profile_free(r);
  wr_profile_free(wl);
  wr_profile_free(rl);
  return g;
}

static int progress_shown = 0;
static int progress_tty = -1; /* stderr is a terminal: asked once (the timing loops call often) */

int cli_progress(void *label, size_t done, size_t total) {
  if (progress_tty < 0) {
    progress_tty = isatty(STDERR_FILENO);
  }
  if (progress_tty && (done == total || done % 16 == 0)) {
    fprintf(stderr, "\r%s %zu/%zu", (const char *)label, done, total);
    progress_shown = 1;
  }
  return cli_interrupted ? 1 : 0;
}

void cli_progress_end(void) {
  if (progress_shown) {
    fputc('\n', stderr);
    progress_shown = 0;
  }
}

/* Remove the last component of an absolute path ("/a/b" -> "/a", "/a" -> "/"). */
static void path_up(char *path) {
  char *slash = strrchr(path, '/');
  if (slash != NULL) {
    slash[slash == path] = '\0';
  }
}

/* An installed command: <bindir>/WR_TOOLS_RELDIR from the executable's own path (Linux
 * /proc/self/exe: absolute, symbolic links resolved, so each leading "../" of the relative
 * path removes one component), when that directory exists. */
static int tools_dir_installed(char *buf, size_t n) {
  char dir[PATH_MAX];
  ssize_t len = readlink("/proc/self/exe", dir, sizeof dir - 1);
  if (len <= 0 || dir[0] != '/') {
    return 0;
  }
  dir[len] = '\0';
  path_up(dir); /* the executable's name */
  const char *rel = WR_TOOLS_RELDIR;
  while (strncmp(rel, "../", 3) == 0) {
    path_up(dir);
    rel += 3;
  }
  struct stat st;
  int w = snprintf(buf, n, "%s/%s", strcmp(dir, "/") == 0 ? "" : dir, rel);
  return w > 0 && (size_t)w < n && stat(buf, &st) == 0 && S_ISDIR(st.st_mode);
}

const char *cli_tools_dir(char *buf, size_t n) {
  const char *env = getenv("WHEELRAIL_TOOLS");
  if (env && env[0]) {
    snprintf(buf, n, "%s", env);
  } else if (!tools_dir_installed(buf, n)) {
    snprintf(buf, n, "%s", WR_TOOLS_DIR);
  }
  return buf;
}

/* How often a running child is looked at [ns]. */
#define CLI_CHILD_POLL_NS 10000000L

/* Most arguments a plotting script is given (callers pass a handful). */
#define CLI_PYTHON_MAX_ARGS 60

/* Run argv[0] (searched on PATH, no shell) with argv; stdout and stderr to
 * /dev/null when quiet.  When SIGINT or SIGTERM reaches this process while
 * it waits, the child gets SIGTERM (a Ctrl-C at the terminal reaches it
 * too); a child that then exits with EXIT_INTERRUPTED or by the signal gives
 * CLI_PYTHON_INTERRUPTED.  Else 0 when it exited 0, -1 otherwise. */
static int run_child(const char *const *argv, int quiet) {
  if (cli_interrupted) {
    return CLI_PYTHON_INTERRUPTED;
  }
  fflush(NULL);
  pid_t pid = fork();
  if (pid < 0) {
    return -1;
  }
  if (pid == 0) {
    if (quiet) {
      int fd = open("/dev/null", O_WRONLY);
      if (fd >= 0) {
        dup2(fd, STDOUT_FILENO);
        dup2(fd, STDERR_FILENO);
        close(fd);
      }
    }
    execvp(argv[0], (char *const *)argv);
    _exit(127);
  }
  /* polled, so that a signal that comes just before a blocking wait is not
   * missed */
  int status = 0, stopped = 0;
  for (;;) {
    pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) {
      break;
    }
    if (r < 0 && errno != EINTR) {
      return -1;
    }
    if (cli_interrupted && !stopped) {
      kill(pid, SIGTERM); /* our own child, by its id */
      stopped = 1;
    }
    struct timespec poll = {0, CLI_CHILD_POLL_NS};
    nanosleep(&poll, NULL);
  }
  int by_signal =
      WIFSIGNALED(status) && (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM);
  if (cli_interrupted || by_signal ||
      (WIFEXITED(status) && WEXITSTATUS(status) == EXIT_INTERRUPTED)) {
    return CLI_PYTHON_INTERRUPTED;
  }
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? 0 : -1;
}

/* How the scripts are started: python3 -c BOOT script args.  BOOT runs the
 * script as __main__ with its own directory first on sys.path (as
 * "python3 script" does; not the current directory, which -c would put
 * there), turns SIGTERM into KeyboardInterrupt and ends a KeyboardInterrupt
 * (Ctrl-C) with exit code 130 and no traceback, after the script's own
 * clean-up (tools/wrplot.py removes its temporary PNG). */
static const char py_boot[] =
    "import os, runpy, signal, sys\n"
    "def _term(signum, frame):\n"
    "    raise KeyboardInterrupt\n"
    "signal.signal(signal.SIGTERM, _term)\n"
    "sys.argv = sys.argv[1:]\n"
    "sys.path[0] = os.path.dirname(os.path.abspath(sys.argv[0]))\n"
    "try:\n"
    "    runpy.run_path(sys.argv[0], run_name='__main__')\n"
    "except KeyboardInterrupt:\n"
    "    sys.exit(130)\n";

static int python_ok(const char *py) {
  const char *argv[] = {py, "-c", "import matplotlib, numpy", NULL};
  return run_child(argv, 1);
}

char *cli_path_join(const char *dir, const char *name) {
  size_t n = strlen(dir) + strlen(name) + 2;
  char *p = malloc(n);
  if (p != NULL) {
    snprintf(p, n, "%s/%s", dir, name);
  }
  return p;
}

int cli_run_python(const char *script, const char *const *args) {
  const char *py = getenv("WHEELRAIL_PYTHON");
  const char *cands[] = {py && py[0] ? py : NULL, "/usr/bin/python3", "python3"};
  const char *use = NULL;
  for (size_t k = 0; k < 3 && !use; ++k) {
    if (cands[k]) {
      int r = python_ok(cands[k]);
      if (r == CLI_PYTHON_INTERRUPTED) {
        return r;
      }
      if (r == 0) {
        use = cands[k];
      }
    }
  }
  if (use == NULL) {
    fprintf(stderr,
            "wheelrail: no Python 3 with matplotlib found for the plots "
            "(apt-get install python3-matplotlib, or set WHEELRAIL_PYTHON)\n");
    return -1;
  }
  char dir[PATH_MAX];
  cli_tools_dir(dir, sizeof dir);
  const char *argv[CLI_PYTHON_MAX_ARGS + 5];
  int n = 0;
  argv[n++] = use;
  argv[n++] = "-c";
  argv[n++] = py_boot;
  char *path = cli_path_join(dir, script);
  if (path == NULL) {
    return -1;
  }
  argv[n++] = path;
  for (int k = 0; args[k]; ++k) {
    if (k >= CLI_PYTHON_MAX_ARGS) {
      fprintf(stderr, "wheelrail: too many arguments for %s\n", script);
      free(path);
      return -1;
    }
    argv[n++] = args[k];
  }
  argv[n] = NULL;
  int r = run_child(argv, 0);
  free(path);
  return r;
}

char *cli_temp_dir(const char *prefix) {
  const char *tmp = getenv("TMPDIR");
  if (tmp == NULL || tmp[0] == '\0') {
    tmp = "/tmp";
  }
  size_t n = strlen(tmp) + strlen(prefix) + 9;
  char *dir = malloc(n);
  if (dir == NULL) {
    return NULL;
  }
  snprintf(dir, n, "%s/%s-XXXXXX", tmp, prefix);
  if (mkdtemp(dir) == NULL) {
    free(dir);
    return NULL;
  }
  return dir;
}

int cli_interrupted_plot(const char *done) {
  fprintf(stderr, "wheelrail: interrupted while plotting; %s %s complete, the plots are not\n",
          done, strchr(done, ' ') ? "are" : "is");
  return EXIT_INTERRUPTED;
}

void cli_dirname(const char *path, char *buf, size_t n) {
  const char *slash = strrchr(path, '/');
  if (slash == NULL) {
    snprintf(buf, n, ".");
  } else if (slash == path) {
    snprintf(buf, n, "/");
  } else {
    snprintf(buf, n, "%.*s", (int)(slash - path), path);
  }
}
