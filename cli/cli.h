/* cli.h -- shared pieces of the wheelrail command: option parsing, profile
 * loading by file or standard name, error reporting, progress, interrupts,
 * and running the plotting scripts. */
#ifndef WR_CLI_H
#define WR_CLI_H

#include <signal.h>
#include <stddef.h>
#include <stdio.h>

#include "wheelrail/wheelrail.h"

/* exit codes */
enum { EXIT_OK = 0, EXIT_FAIL = 1, EXIT_USAGE = 2, EXIT_INTERRUPTED = 130 };

extern volatile sig_atomic_t cli_interrupted;
void cli_install_signals(void);

/* cli_fail, cli_failf and cli_usage_error write their whole text through
 * wr_fputs_escaped (wheelrail/io.h; their own line ends excepted), so that an
 * argument or a file line quoted in a message cannot move the cursor or
 * recolour the terminal. */

/* Print "wheelrail: <what>: <message>" for an error report. */
int cli_fail(const char *what, const wr_error *err);
int cli_failf(const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;
int cli_usage_error(const char *cmd, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Option scanning: cli_opt(argc, argv, &i, "--name", &value) returns 1 when
 * argv[i] is --name VALUE or --name=VALUE (advancing i), 0 otherwise;
 * -1 when the value is missing (message printed). */
int cli_opt(int argc, char **argv, int *i, const char *name, const char **value);
int cli_flag(char **argv, int i, const char *name);

/* Numbers: the one parser of every numeric option.  0 ok; -1 (usage error
 * printed, naming the option) unless s is a decimal number and nothing else:
 * [+-] digits [. digits] [e [+-] digits] -- no blanks, hexadecimal, inf, nan
 * or trailing text -- within the range of a double. */
int cli_number(const char *cmd, const char *opt, const char *s, double *out);

/* Accepted values of an option, in its unit: lo < x (lo <= x when lo_in) and
 * x < hi (x <= hi when hi_in); +-INFINITY for no bound. */
typedef struct cli_range {
  double lo, hi;
  int lo_in, hi_in;
  const char *unit; /* "mm", "" */
} cli_range;
int cli_in_range(const cli_range *r, double x);
/* The usage error "<opt>: <s> is out of range: accepted [lo, hi) unit"; returns EXIT_USAGE. */
int cli_range_error(const char *cmd, const char *opt, const char *s, const cli_range *r);
/* cli_number, then the range: 0 ok, -1 (usage error printed) otherwise. */
int cli_number_in(const char *cmd, const char *opt, const char *s, const cli_range *r, double *out);
/* Inclination "1:40", "1/40" or a slope "0.025", in [0, 0.2] (1:5; the rail
 * cants wr_profile_generate accepts). */
int cli_inclination(const char *cmd, const char *s, double *out);
/* The next item of a sep-separated list being split in place: returns the
 * item at *cursor (possibly empty: "1,,2" has an empty second item) and ends
 * it, NULL after the last one.  Start with *cursor = a writable copy. */
char *cli_next_item(char **cursor, char sep);
/* List "1:6" (step 1), "1:0.5:6" or "1,2,3.5" of any length, into *out
 * (malloc'd, *n values; the caller frees it).  More than max values, an
 * empty list or an empty element ("1,,2", "1::6") is a usage error naming
 * the option (nothing is cut off or skipped); 0 ok, -1 (message printed)
 * otherwise. */
int cli_list(const char *cmd, const char *opt, const char *s, double **out, size_t max, size_t *n);

/* A wheel or rail given as a file or a standard name; generated rails get
 * the inclination.  A file's reader warnings are printed on stderr, and,
 * unless cli_profile_unchecked (--no-profile-check), the profile must pass
 * wr_profile_check_plausible (else WR_EPROFILE, the message saying what
 * looks wrong and naming the option). */
extern int cli_profile_unchecked;
wr_status cli_load_profile(const char *spec, wr_profile_kind kind, double inclination,
                           wr_profile **out, wr_error *err);
/* The same for a file only (profile check). */
wr_status cli_load_file(const char *path, wr_profile_kind kind, wr_profile **out, wr_error *err);

/* The geometry options shared by geometry/conicity/manchester; the numbers
 * are range-checked here with wr_geom_alloc's ranges (a usage error naming
 * the option and the range). */
typedef struct cli_geom_args {
  const char *wheel, *rail, *wheel_left, *rail_left;
  double inclination;
  wr_wheelset_params ws;
  wr_track_params tr;
  wr_geom_options go;
} cli_geom_args;
void cli_geom_args_default(cli_geom_args *a);
/* 1 when argv[*i] was a geometry option (consumed), 0 when not, -1 on error. */
int cli_geom_option(const char *cmd, int argc, char **argv, int *i, cli_geom_args *a);
/* Build the wheelset on the track; prints the error and returns NULL on failure. */
wr_geom *cli_geom_build(const cli_geom_args *a);
extern const char *const cli_geom_usage;

/* Progress on a terminal (stderr is a tty): "\r<label> done/total". */
int cli_progress(void *label, size_t done, size_t total);
void cli_progress_end(void);

/* The directory of the plotting scripts, in buf: $WHEELRAIL_TOOLS when set; for an
 * installed command <prefix>/share/wheelrail/tools, found from its own path; otherwise
 * (the build tree) the source tree's tools/. */
const char *cli_tools_dir(char *buf, size_t n);

/* Run <tools dir>/<script> with the Python that has matplotlib (checked and run
 * with fork/execvp: no shell); args NULL-terminated.  Returns 0 when the
 * script succeeded, CLI_PYTHON_INTERRUPTED when SIGINT/SIGTERM came (the
 * script is stopped: no traceback), -1 otherwise. */
enum { CLI_PYTHON_INTERRUPTED = -130 };
int cli_run_python(const char *script, const char *const *args);
/* Message for an interrupt while plotting ("<done> is complete") and EXIT_INTERRUPTED. */
int cli_interrupted_plot(const char *done);

/* "dir/name", malloc'd (NULL when out of memory): paths of any length. */
char *cli_path_join(const char *dir, const char *name);
/* A new private directory $TMPDIR/<prefix>-XXXXXX (default /tmp), malloc'd;
 * NULL on failure. */
char *cli_temp_dir(const char *prefix);

/* Directory of the file path (for temporary side files), in buf. */
void cli_dirname(const char *path, char *buf, size_t n);

int cmd_profile(int argc, char **argv);
int cmd_geometry(int argc, char **argv);
int cmd_conicity(int argc, char **argv);
int cmd_manchester(int argc, char **argv);
int cmd_hunting(int argc, char **argv);

#endif
