/* read.c -- profile file readers and writers (docs/profiles.md has the user's view).
 *
 * Formats, chosen by the extension of the path:
 *  - plain table (any other extension): exactly two numbers per line,
 *    "y_mm z_mm", separated by blanks/tabs or one ',' or ';'; '#' starts a
 *    comment (whole line or after the numbers); blank lines are ignored.  A
 *    first comment "# wheel profile..." or "# rail profile..." (as wheelrail
 *    writes it) gives the kind when the caller leaves it unknown.
 *  - SIMPACK .prw (wheel) / .prr (rail): '!' comments; "header.begin ...
 *    header.end" with "type = 0|1" (rail|wheel); "spline.begin ... spline.end"
 *    with the processing flags and the block "point.begin <y z [weight]>
 *    point.end".  The flags are applied in the order SIMPACK numbers them in
 *    its own files ("! 1: ... ! 7: ..."):
 *      1 point.dist.min  drop a point closer than this to the last kept one
 *      2 shift.y/z       y += shift.y, z += shift.z
 *      3 rotate          rotate the points by +rotate about +x of the
 *                        right-handed (x, y, z) frame: +y turns toward +z
 *      4 bound.y/z.min/max  drop points outside [min, max] (active when min < max)
 *      5 mirror.y/z      y = -y, z = -z
 *      6 inversion       reverse the point order
 *      7 units.len.f / units.ang.f  user units per metre / per radian: lengths
 *                        (points, shifts, bounds, point.dist.min) are divided
 *                        by units.len.f and rotate by units.ang.f.
 *    approx.smooth (SIMPACK's own smoothing) and the per-point weight are
 *    read but not applied: wr_profile_options.smooth is this library's
 *    smoothing.
 *  - MiniProf .ban (rail) / .whl (wheel): "Key=Value" header lines up to
 *    "ColumnDef=X,Y", then one "X Y" pair per line; a leading '"' (MiniProf's
 *    marker) is ignored.  y = -X, z = Y (checked on the benchmark rail:
 *    MBench_UIC60_v3.ban equals MBench_UIC60_v3.prr).  XYPoints, when given,
 *    must equal the number of points read.  Non-zero XOffset/YOffset/Tilt are
 *    refused (WR_EUNSUP): we have no file that shows whether the points
 *    already include them.  For .whl files the same axes are ASSUMED (no
 *    sample wheel file was available); a wheel whose highest point in z (the
 *    flange tip) does not come out on the low-y side is refused, so a file
 *    with another convention fails instead of being read mirrored.
 *
 * Every file is read line by line with the checks that matter for files from
 * other tools: CRLF endings are accepted, a UTF-8 byte-order mark at the start
 * is skipped, lines up to WR_LINE_MAX bytes are read (a longer one, e.g.
 * from /dev/zero, is refused before it fills the memory), and a NUL byte or a
 * bare carriage return inside a line is an error.  Every error names the file
 * and, where one applies, the line (wr_error.file, wr_error.line).
 *
 * Writers write through wr_afile (temporary file + rename), so a failed write
 * leaves the previous file, or nothing.  Numbers are written in mm with
 * WR_PROFILE_DIGITS significant digits (1e-9 relative: below 1 nm for a
 * 100 mm coordinate), and reading a written file gives the same points to
 * that precision. */
#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "core/internal.h"
#include "profile/profile_internal.h"
#include "wheelrail/io.h"

#define WR_PROFILE_DIGITS 10

/* Bytes of a file's text quoted in a message (control bytes escaped). */
#define WR_SHOWN 60
#define SHOWN(s, buf) wr_escape((s), WR_SHOWN, (buf), sizeof(buf))

/* Most points a profile file may hold: measured profiles have hundreds to a
 * few thousand; a file beyond this is not a profile (or not meant to be
 * read whole) and is refused before it fills the memory (24 bytes a point). */
#define WR_PROFILE_MAX_POINTS 1000000

/* ---- growing point list ------------------------------------------------ */

typedef struct pts {
  double *y, *z;
  long *line;
  size_t n, cap;
} pts;

/* 0, -1 out of memory, -2 more than WR_PROFILE_MAX_POINTS points */
static int pts_push(pts *p, double y, double z, long line) {
  if (p->n >= WR_PROFILE_MAX_POINTS) {
    return -2;
  }
  if (p->n == p->cap) {
    size_t cap = p->cap ? 2 * p->cap : 512;
    double *ny = realloc(p->y, cap * sizeof *ny);
    if (ny == NULL) {
      return -1;
    }
    p->y = ny;
    double *nz = realloc(p->z, cap * sizeof *nz);
    if (nz == NULL) {
      return -1;
    }
    p->z = nz;
    long *nl = realloc(p->line, cap * sizeof *nl);
    if (nl == NULL) {
      return -1;
    }
    p->line = nl;
    p->cap = cap;
  }
  p->y[p->n] = y;
  p->z[p->n] = z;
  p->line[p->n] = line;
  p->n++;
  return 0;
}

/* The error of a failed pts_push at line `line`. */
static wr_status push_error(wr_error *err, const char *path, long line, int r) {
  if (r == -2) {
    return wr_error_set(err, WR_ERANGE, path, line,
                        "more than %d points: not a profile (the readers' limit)",
                        WR_PROFILE_MAX_POINTS);
  }
  return wr_error_set(err, WR_ENOMEM, path, line, "out of memory");
}

static void pts_free(pts *p) {
  free(p->y);
  free(p->z);
  free(p->line);
}

static const char *ext_of(const char *path) {
  const char *dot = strrchr(path, '.');
  const char *slash = strrchr(path, '/');
  if (dot == NULL || (slash != NULL && dot < slash)) {
    return "";
  }
  return dot + 1;
}

typedef enum fmt { FMT_PLAIN, FMT_SIMPACK, FMT_MINIPROF } fmt;

static fmt format_of(const char *path) {
  const char *ext = ext_of(path);
  if (strcasecmp(ext, "prw") == 0 || strcasecmp(ext, "prr") == 0) {
    return FMT_SIMPACK;
  }
  if (strcasecmp(ext, "ban") == 0 || strcasecmp(ext, "whl") == 0) {
    return FMT_MINIPROF;
  }
  return FMT_PLAIN;
}

/* The kind an extension implies (UNKNOWN for the plain format). */
static wr_profile_kind kind_of_ext(const char *path) {
  const char *ext = ext_of(path);
  if (strcasecmp(ext, "prw") == 0 || strcasecmp(ext, "whl") == 0) {
    return WR_PROFILE_WHEEL;
  }
  if (strcasecmp(ext, "prr") == 0 || strcasecmp(ext, "ban") == 0) {
    return WR_PROFILE_RAIL;
  }
  return WR_PROFILE_UNKNOWN;
}

/* ---- line reader -------------------------------------------------------- */

/* The reader's warnings: WR_PROFILE_MAX_WARNINGS - 1 kept, then a count. */
typedef struct warns {
  char **msg;
  size_t n;
  long more; /* warnings beyond the kept ones */
} warns;

typedef struct rd {
  FILE *fp;
  const char *path;
  char *buf;
  size_t cap;
  long lineno;
  warns w;
} rd;

/* Note a warning "path:line: text" (dropped silently only when out of memory:
 * a warning must not make a readable file fail). */
static void rd_warn(rd *r, const char *format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
static void rd_warn(rd *r, const char *format, ...) {
  if (r->w.n + 1 >= WR_PROFILE_MAX_WARNINGS) {
    r->w.more++;
    return;
  }
  char text[600];
  va_list ap;
  va_start(ap, format);
  vsnprintf(text, sizeof text, format, ap);
  va_end(ap);
  size_t n = strlen(r->path) + strlen(text) + 32;
  char *m = malloc(n);
  char **list = m ? realloc(r->w.msg, (r->w.n + 2) * sizeof *list) : NULL;
  if (list == NULL) {
    free(m);
    return;
  }
  r->w.msg = list;
  snprintf(m, n, "%s:%ld: %s", r->path, r->lineno, text);
  list[r->w.n++] = m;
}

/* Hand the warnings to the profile p (or free them when p is NULL). */
static void rd_give_warnings(rd *r, wr_profile *p) {
  if (r->w.more > 0) {
    char text[80];
    snprintf(text, sizeof text, "%ld more warning(s) not shown", r->w.more);
    size_t n = strlen(r->path) + strlen(text) + 4;
    char *m = malloc(n);
    char **list = m ? realloc(r->w.msg, (r->w.n + 1) * sizeof *list) : NULL;
    if (list != NULL) {
      snprintf(m, n, "%s: %s", r->path, text);
      r->w.msg = list;
      list[r->w.n++] = m;
    } else {
      free(m);
    }
  }
  if (p != NULL) {
    p->warnings = r->w.msg;
    p->nwarnings = r->w.n;
  } else {
    for (size_t i = 0; i < r->w.n; ++i) {
      free(r->w.msg[i]);
    }
    free(r->w.msg);
  }
  r->w.msg = NULL;
  r->w.n = 0;
}

/* Next line without its line ending in *line (owned by r), or *line = NULL at
 * the end of the file.  Errors: WR_EIO (read error, e.g. a directory),
 * WR_EPARSE (NUL byte, bare carriage return). */
static wr_status rd_next(rd *r, char **line, wr_error *err) {
  *line = NULL;
  errno = 0;
  size_t len;
  wr_status st = wr_read_line(r->fp, &r->buf, &r->cap, WR_LINE_MAX, &len);
  if (st == WR_OK && len == 0) {
    return WR_OK; /* end of file */
  }
  if (st == WR_EIO) {
    int e = errno;
    return wr_error_set(err, WR_EIO, r->path, r->lineno + 1, "read error: %s",
                        e ? strerror(e) : "unknown");
  }
  if (st == WR_ENOMEM) {
    return wr_error_set(err, WR_ENOMEM, r->path, r->lineno + 1, "out of memory reading the line");
  }
  if (st == WR_ERANGE) {
    return wr_error_set(err, WR_EPARSE, r->path, r->lineno + 1,
                        "line longer than %zu bytes: not a profile file (binary data?)",
                        (size_t)WR_LINE_MAX);
  }
  r->lineno++;
  char *s = r->buf;
  if (memchr(s, '\0', len) != NULL) {
    return wr_error_set(err, WR_EPARSE, r->path, r->lineno,
                        "NUL byte in the line: not a text file (binary, or UTF-16?)");
  }
  while (len > 0 && (s[len - 1] == '\n' || s[len - 1] == '\r')) {
    s[--len] = '\0';
  }
  if (r->lineno == 1 && (unsigned char)s[0] == 0xEF && (unsigned char)s[1] == 0xBB &&
      (unsigned char)s[2] == 0xBF) {
    s += 3; /* UTF-8 byte-order mark */
  }
  if (strchr(s, '\r') != NULL) {
    return wr_error_set(
        err, WR_EPARSE, r->path, r->lineno,
        "carriage return inside a line (old Mac line endings?): convert to LF or CRLF");
  }
  *line = s;
  return WR_OK;
}

/* ---- numbers ----------------------------------------------------------- */

enum { NUM_OK = 0, NUM_NONE = -1, NUM_NONFINITE = -2 };

/* A decimal number at *p (blanks skipped).  Hexadecimal floats are not numbers
 * here; nan and inf are recognised so that the message can say so. */
static int parse_num(const char **p, double *out) {
  const char *s = wr_skip_blanks(*p);
  const char *d = (*s == '+' || *s == '-') ? s + 1 : s;
  if (d[0] == '0' && (d[1] == 'x' || d[1] == 'X')) {
    return NUM_NONE;
  }
  char *end = NULL;
  double v = strtod(s, &end);
  if (end == s) {
    return NUM_NONE;
  }
  *p = end;
  if (!isfinite(v)) {
    return NUM_NONFINITE;
  }
  *out = v;
  return NUM_OK;
}

enum { ROW_OK = 0, ROW_NONE = -1, ROW_NONFINITE = -2, ROW_GARBAGE = -3, ROW_ONE = -4 };

static int at_end(const char *p, const char *comment) {
  p = wr_skip_blanks(p);
  return *p == '\0' || (comment != NULL && *p != '\0' && strchr(comment, *p) != NULL);
}

/* A row of min..max numbers separated by blanks or one ',' / ';' each, then
 * the end of the line or a comment character.  Returns the count read in *n. */
static int parse_row(const char *s, double *v, int min, int max, const char *comment, int *n) {
  const char *p = s;
  *n = 0;
  for (int k = 0; k < max; ++k) {
    if (k > 0) {
      const char *q = wr_skip_blanks(p);
      int sep = q != p;
      if (*q == ',' || *q == ';') {
        ++q;
        sep = 1;
      }
      if (at_end(q, comment)) {
        return k >= min ? ROW_OK : ROW_ONE;
      }
      if (!sep) {
        return ROW_GARBAGE; /* "1.5abc" or "1.5-2": numbers must be separated */
      }
      p = q;
    }
    int r = parse_num(&p, &v[k]);
    if (r == NUM_NONFINITE) {
      return ROW_NONFINITE;
    }
    if (r == NUM_NONE) {
      if (k == 0) {
        return ROW_NONE;
      }
      return at_end(p, comment) ? ROW_ONE : ROW_GARBAGE;
    }
    *n = k + 1;
  }
  return at_end(p, comment) ? ROW_OK : ROW_GARBAGE;
}

static wr_status row_error(wr_error *err, const char *path, long line, int r, const char *raw,
                           const char *want) {
  char e[WR_ESCAPED_SIZE(WR_SHOWN)];
  const char *txt = SHOWN(raw, e);
  switch (r) {
    case ROW_NONFINITE:
      return wr_error_set(err, WR_EDOM, path, line, "not a finite number in \"%s\"", txt);
    case ROW_GARBAGE:
      return wr_error_set(err, WR_EPARSE, path, line, "unexpected text in \"%s\" (expected %s)",
                          txt, want);
    case ROW_ONE:
      return wr_error_set(err, WR_EPARSE, path, line, "only one number in \"%s\" (expected %s)",
                          txt, want);
    default:
      return wr_error_set(err, WR_EPARSE, path, line, "expected %s, got \"%s\"", want, txt);
  }
}

/* ---- plain table ------------------------------------------------------- */

/* The kind a plain table's first comment states, as wheelrail writes it
 * ("# wheel profile...", "# rail profile..."), else UNKNOWN. */
static wr_profile_kind kind_of_comment(const char *t) {
  t = wr_skip_blanks(t + 1);
  if (strncmp(t, "wheel profile", 13) == 0) {
    return WR_PROFILE_WHEEL;
  }
  if (strncmp(t, "rail profile", 12) == 0) {
    return WR_PROFILE_RAIL;
  }
  return WR_PROFILE_UNKNOWN;
}

static wr_status read_plain(rd *r, pts *out, wr_profile_kind *kind, wr_error *err) {
  char *s;
  wr_status st;
  int first = 1;
  *kind = WR_PROFILE_UNKNOWN;
  while ((st = rd_next(r, &s, err)) == WR_OK && s != NULL) {
    const char *t = wr_skip_blanks(s);
    if (*t == '#' && first) {
      *kind = kind_of_comment(t);
    }
    if (*t == '#' || *t == '\0') {
      first = first && *t == '\0';
      continue;
    }
    first = 0;
    double v[2];
    int n, e = parse_row(t, v, 2, 2, "#", &n);
    if (e != ROW_OK) {
      return row_error(err, r->path, r->lineno, e, t, "two numbers \"y_mm z_mm\"");
    }
    int pr = pts_push(out, v[0] * 1e-3, v[1] * 1e-3, r->lineno);
    if (pr != 0) {
      return push_error(err, r->path, r->lineno, pr);
    }
  }
  return st;
}

/* ---- SIMPACK ----------------------------------------------------------- */

/* "key = value ! comment" -> key, value (in place; '!' inside quotes is kept). */
static int simpack_kv(char *s, char **key, char **val) {
  int quote = 0;
  for (char *c = s; *c; ++c) {
    if (*c == '\'' || *c == '"') {
      quote = !quote;
    } else if (*c == '!' && !quote) {
      *c = '\0';
      break;
    }
  }
  char *eq = strchr(s, '=');
  if (eq == NULL) {
    return 0;
  }
  *eq = '\0';
  char *k = (char *)wr_skip_blanks(s);
  char *e = eq;
  while (e > k && isspace((unsigned char)e[-1])) {
    *--e = '\0';
  }
  char *v = (char *)wr_skip_blanks(eq + 1);
  e = v + strlen(v);
  while (e > v && isspace((unsigned char)e[-1])) {
    *--e = '\0';
  }
  *key = k;
  *val = v;
  return 1;
}

typedef struct simpack_flags {
  double dist_min, shift_y, shift_z, rotate;
  double by_min, by_max, bz_min, bz_max;
  double len_f, ang_f;
  int mirror_y, mirror_z, inversion;
  int type; /* header type: 0 rail, 1 wheel, -1 not given */
} simpack_flags;

static wr_status simpack_number(const char *path, long line, const char *key, const char *val,
                                double *out, wr_error *err) {
  const char *p = val;
  int r = parse_num(&p, out);
  if (r != NUM_OK || !at_end(p, NULL)) {
    char e[WR_ESCAPED_SIZE(WR_SHOWN)], f[WR_ESCAPED_SIZE(WR_SHOWN)];
    return wr_error_set(err, WR_EPARSE, path, line,
                        "bad value \"%s\" for %s (expected a finite number)", SHOWN(val, e),
                        SHOWN(key, f));
  }
  return WR_OK;
}

static wr_status simpack_flag(const char *path, long line, const char *key, const char *val,
                              int *out, wr_error *err) {
  double v = 0.0;
  wr_status st = simpack_number(path, line, key, val, &v, err);
  if (st != WR_OK) {
    return st;
  }
  if (v != 0.0 && v != 1.0) {
    char e[WR_ESCAPED_SIZE(WR_SHOWN)];
    return wr_error_set(err, WR_EPARSE, path, line, "bad value \"%s\" for %s (expected 0 or 1)",
                        SHOWN(val, e), key);
  }
  *out = (int)v;
  return WR_OK;
}

typedef enum sp_block { SP_NONE, SP_HEADER, SP_SPLINE, SP_POINTS } sp_block;

/* Keys of SIMPACK profile files that do not change the points (SIMPACK's own
 * files have them; approx.smooth is SIMPACK's smoothing, not applied): read
 * without a word.  Any other key not handled is warned about. */
static int simpack_known_key(const char *key) {
  static const char *const known[] = {"version",    "approx.smooth", "comment",  "file",
                                      "file.mtime", "units.len",     "units.ang"};
  for (size_t i = 0; i < sizeof known / sizeof known[0]; ++i) {
    if (strcmp(key, known[i]) == 0) {
      return 1;
    }
  }
  return 0;
}

static int is_marker(const char *t, const char *word) {
  size_t n = strlen(word);
  return strncmp(t, word, n) == 0 && at_end(t + n, "!");
}

static wr_status read_simpack(rd *r, pts *out, simpack_flags *f, wr_error *err) {
  f->dist_min = 0.0;
  f->shift_y = f->shift_z = f->rotate = 0.0;
  f->by_min = f->bz_min = 1.0; /* min > max: bound inactive (SIMPACK's default) */
  f->by_max = f->bz_max = 0.0;
  f->len_f = 1000.0; /* SIMPACK's default unit is mm */
  f->ang_f = 1.0;
  f->mirror_y = f->mirror_z = f->inversion = 0;
  f->type = -1;
  long points_line = 0, lenf_line = 0, angf_line = 0;
  int seen_points = 0, seen_end = 0;
  sp_block blk = SP_NONE, outer = SP_NONE;
  wr_status st;
  char *s;
  while ((st = rd_next(r, &s, err)) == WR_OK && s != NULL) {
    char *t = (char *)wr_skip_blanks(s);
    if (*t == '!' || *t == '\0') {
      continue;
    }
    if (blk == SP_POINTS) {
      if (is_marker(t, "point.end")) {
        blk = outer;
        seen_end = 1;
        continue;
      }
      double v[3]; /* y z [weight] */
      int n, e = parse_row(t, v, 2, 3, "!", &n);
      if (e != ROW_OK) {
        return row_error(err, r->path, r->lineno, e, t, "\"y z\" or \"y z weight\"");
      }
      int pr = pts_push(out, v[0], v[1], r->lineno);
      if (pr != 0) {
        return push_error(err, r->path, r->lineno, pr);
      }
      continue;
    }
    if (is_marker(t, "point.begin")) {
      if (seen_points) {
        return wr_error_set(err, WR_EPARSE, r->path, r->lineno,
                            "second point.begin block (the first began at line %ld)", points_line);
      }
      outer = blk;
      blk = SP_POINTS;
      seen_points = 1;
      points_line = r->lineno;
      continue;
    }
    if (is_marker(t, "header.begin")) {
      blk = SP_HEADER;
      continue;
    }
    if (is_marker(t, "spline.begin")) {
      blk = SP_SPLINE;
      continue;
    }
    if (is_marker(t, "header.end") || is_marker(t, "spline.end")) {
      blk = SP_NONE;
      continue;
    }
    char *key, *val;
    if (!simpack_kv(t, &key, &val)) {
      if (*wr_skip_blanks(t) == '\0') {
        continue; /* only a comment after all */
      }
      char e[WR_ESCAPED_SIZE(WR_SHOWN)];
      return wr_error_set(err, WR_EPARSE, r->path, r->lineno,
                          "unexpected line in a SIMPACK profile: \"%s\"", SHOWN(t, e));
    }
    if (strcmp(key, "type") == 0) {
      /* "type" is the profile type in the header but the original data file
       * type in the spline block: only the header's says wheel or rail. */
      if (blk == SP_HEADER) {
        st = simpack_flag(r->path, r->lineno, key, val, &f->type, err);
      }
    } else if (strcmp(key, "mirror.y") == 0) {
      st = simpack_flag(r->path, r->lineno, key, val, &f->mirror_y, err);
    } else if (strcmp(key, "mirror.z") == 0) {
      st = simpack_flag(r->path, r->lineno, key, val, &f->mirror_z, err);
    } else if (strcmp(key, "inversion") == 0) {
      st = simpack_flag(r->path, r->lineno, key, val, &f->inversion, err);
    } else {
      struct {
        const char *name;
        double *dst;
        long *line;
      } dkeys[] = {{"point.dist.min", &f->dist_min, NULL}, {"shift.y", &f->shift_y, NULL},
                   {"shift.z", &f->shift_z, NULL},         {"rotate", &f->rotate, NULL},
                   {"bound.y.min", &f->by_min, NULL},      {"bound.y.max", &f->by_max, NULL},
                   {"bound.z.min", &f->bz_min, NULL},      {"bound.z.max", &f->bz_max, NULL},
                   {"units.len.f", &f->len_f, &lenf_line}, {"units.ang.f", &f->ang_f, &angf_line}};
      size_t i = 0;
      for (; i < sizeof dkeys / sizeof dkeys[0]; ++i) {
        if (strcmp(key, dkeys[i].name) == 0) {
          st = simpack_number(r->path, r->lineno, key, val, dkeys[i].dst, err);
          if (dkeys[i].line != NULL) {
            *dkeys[i].line = r->lineno;
          }
          break;
        }
      }
      if (i == sizeof dkeys / sizeof dkeys[0] && !simpack_known_key(key)) {
        char e[WR_ESCAPED_SIZE(WR_SHOWN)];
        rd_warn(r, "unknown SIMPACK key \"%s\" ignored (it does not change the points here)",
                SHOWN(key, e));
      }
    }
    if (st != WR_OK) {
      return st;
    }
  }
  if (st != WR_OK) {
    return st;
  }
  long last = r->lineno;
  if (!seen_points) {
    return wr_error_set(err, WR_EPARSE, r->path, last,
                        "no point.begin ... point.end block: not a SIMPACK profile");
  }
  if (!seen_end) {
    return wr_error_set(err, WR_EPARSE, r->path, last,
                        "point.begin at line %ld has no point.end (truncated file?)", points_line);
  }
  if (!(f->len_f > 0.0)) {
    return wr_error_set(err, WR_EPARSE, r->path, lenf_line, "units.len.f must be positive");
  }
  if (!(f->ang_f > 0.0)) {
    return wr_error_set(err, WR_EPARSE, r->path, angf_line, "units.ang.f must be positive");
  }
  /* The processing steps, in SIMPACK's numbered order. */
  double ca = cos(f->rotate / f->ang_f), sa = sin(f->rotate / f->ang_f);
  int bound_y = f->by_min < f->by_max, bound_z = f->bz_min < f->bz_max;
  size_t k = 0;
  double ylast = 0.0, zlast = 0.0;
  for (size_t i = 0; i < out->n; ++i) {
    double y0 = out->y[i], z0 = out->z[i];
    if (f->dist_min > 0.0 && k > 0 && hypot(y0 - ylast, z0 - zlast) < f->dist_min) {
      continue; /* 1 */
    }
    double y = y0 + f->shift_y, z = z0 + f->shift_z;   /* 2 */
    double yr = ca * y - sa * z, zr = sa * y + ca * z; /* 3 */
    if ((bound_y && (yr < f->by_min || yr > f->by_max)) ||
        (bound_z && (zr < f->bz_min || zr > f->bz_max))) {
      continue; /* 4 */
    }
    ylast = y0;
    zlast = z0;
    out->y[k] = (f->mirror_y ? -yr : yr) / f->len_f; /* 5, 7 */
    out->z[k] = (f->mirror_z ? -zr : zr) / f->len_f;
    out->line[k] = out->line[i];
    ++k;
  }
  out->n = k;
  if (f->inversion) { /* 6 */
    for (size_t i = 0, j = k ? k - 1 : 0; i < j; ++i, --j) {
      double ty = out->y[i], tz = out->z[i];
      long tl = out->line[i];
      out->y[i] = out->y[j];
      out->z[i] = out->z[j];
      out->line[i] = out->line[j];
      out->y[j] = ty;
      out->z[j] = tz;
      out->line[j] = tl;
    }
  }
  return WR_OK;
}

/* ---- MiniProf ---------------------------------------------------------- */

/* Value of "Key=Value" without blanks around it (in place). */
static char *mp_value(char *t) {
  char *v = (char *)wr_skip_blanks(strchr(t, '=') + 1);
  char *e = v + strlen(v);
  while (e > v && isspace((unsigned char)e[-1])) {
    *--e = '\0';
  }
  return v;
}

static int mp_key_is(const char *t, const char *key) {
  size_t n = strlen(key);
  if (strncasecmp(t, key, n) != 0) {
    return 0;
  }
  return *wr_skip_blanks(t + n) == '=';
}

static wr_status read_miniprof(rd *r, pts *out, wr_error *err) {
  int in_data = 0;
  long xy_points = -1, xy_line = 0;
  wr_status st;
  char *s;
  while ((st = rd_next(r, &s, err)) == WR_OK && s != NULL) {
    char *t = (char *)wr_skip_blanks(s);
    if (!in_data) {
      if (*t == '\0') {
        continue;
      }
      if (strchr(t, '=') == NULL) {
        char e[WR_ESCAPED_SIZE(WR_SHOWN)];
        return wr_error_set(err, WR_EPARSE, r->path, r->lineno,
                            "expected \"Key=Value\" in the MiniProf header, got \"%s\"",
                            SHOWN(t, e));
      }
      if (mp_key_is(t, "ColumnDef")) {
        char *cd = mp_value(t), canon[16];
        size_t m = 0;
        for (const char *c = cd; *c && m + 1 < sizeof canon; ++c) {
          if (!isspace((unsigned char)*c)) {
            canon[m++] = (char)toupper((unsigned char)*c);
          }
        }
        canon[m] = '\0';
        if (strcmp(canon, "X,Y") != 0) {
          char e[WR_ESCAPED_SIZE(WR_SHOWN)];
          return wr_error_set(err, WR_EUNSUP, r->path, r->lineno,
                              "unsupported MiniProf ColumnDef \"%s\" (only X,Y is read)",
                              SHOWN(cd, e));
        }
        in_data = 1;
      } else if (mp_key_is(t, "XYPoints")) {
        const char *v = mp_value(t);
        double x;
        const char *p = v;
        char e[WR_ESCAPED_SIZE(WR_SHOWN)];
        if (*v != '\0') {
          if (parse_num(&p, &x) != NUM_OK || !at_end(p, NULL) || x < 0 || x != floor(x) ||
              x >= (double)LONG_MAX) { /* (long)x is undefined past LONG_MAX */
            return wr_error_set(err, WR_EPARSE, r->path, r->lineno,
                                "bad XYPoints value \"%s\" (expected a point count)", SHOWN(v, e));
          }
          /* range first: converting a double beyond long is undefined */
          if (x > WR_PROFILE_MAX_POINTS) {
            return wr_error_set(err, WR_EPARSE, r->path, r->lineno,
                                "XYPoints value \"%s\" beyond the readers' limit of %d points",
                                SHOWN(v, e), WR_PROFILE_MAX_POINTS);
          }
          xy_points = (long)x;
          xy_line = r->lineno;
        }
      } else if (mp_key_is(t, "XOffset") || mp_key_is(t, "YOffset") || mp_key_is(t, "Tilt")) {
        char key[16];
        size_t kl = strcspn(t, " \t=");
        snprintf(key, sizeof key, "%.*s", (int)(kl < 15 ? kl : 15), t);
        const char *v = mp_value(t);
        double x = 0.0;
        const char *p = v;
        char e[WR_ESCAPED_SIZE(WR_SHOWN)];
        if (*v != '\0' && (parse_num(&p, &x) != NUM_OK || !at_end(p, NULL))) {
          return wr_error_set(err, WR_EPARSE, r->path, r->lineno, "bad %s value \"%s\"", key,
                              SHOWN(v, e));
        }
        if (x != 0.0) {
          return wr_error_set(err, WR_EUNSUP, r->path, r->lineno,
                              "MiniProf %s=%s is not supported (only 0 or empty): it is not known "
                              "whether the points already include it",
                              key, SHOWN(v, e));
        }
      }
      continue;
    }
    if (*t == '"') {
      t = (char *)wr_skip_blanks(t + 1);
    }
    if (*t == '\0') {
      continue;
    }
    double v[2];
    int n, e = parse_row(t, v, 2, 2, NULL, &n);
    if (e != ROW_OK) {
      return row_error(err, r->path, r->lineno, e, t, "two numbers \"X Y\" [mm]");
    }
    int pr = pts_push(out, -v[0] * 1e-3, v[1] * 1e-3, r->lineno);
    if (pr != 0) {
      return push_error(err, r->path, r->lineno, pr);
    }
  }
  if (st != WR_OK) {
    return st;
  }
  if (!in_data) {
    return wr_error_set(err, WR_EPARSE, r->path, r->lineno,
                        "no ColumnDef line: not a MiniProf file");
  }
  if (xy_points >= 0 && (size_t)xy_points != out->n) {
    return wr_error_set(err, WR_EPARSE, r->path, xy_line,
                        "XYPoints=%ld but the file has %zu points (truncated or edited file?)",
                        xy_points, out->n);
  }
  return WR_OK;
}

/* The assumed .whl axes put the flange (largest z) on the low-y side. */
static wr_status miniprof_wheel_check(const char *path, const pts *p, wr_error *err) {
  if (p->n == 0) {
    return WR_OK;
  }
  size_t imax = 0;
  double ylo = p->y[0], yhi = p->y[0];
  for (size_t i = 1; i < p->n; ++i) {
    if (p->z[i] > p->z[imax]) {
      imax = i;
    }
    ylo = fmin(ylo, p->y[i]);
    yhi = fmax(yhi, p->y[i]);
  }
  if (p->y[imax] > 0.5 * (ylo + yhi)) {
    return wr_error_set(err, WR_EUNSUP, path, p->line[imax],
                        "MiniProf wheel: the flange tip (largest Y) is not on the flange side "
                        "(y = -X < 0): this file does not follow the assumed convention y = -X, "
                        "z = Y; convert it to a plain \"y_mm z_mm\" table");
  }
  return WR_OK;
}

/* ---- entry points ------------------------------------------------------ */

static wr_status read_stream(FILE *fp, const char *path, wr_profile_kind kind,
                             const wr_profile_options *opt, wr_profile **out, wr_error *err);

wr_status wr_profile_read(const char *path, wr_profile_kind kind, const wr_profile_options *opt,
                          wr_profile **out, wr_error *err) {
  if (out == NULL || path == NULL) {
    return wr_error_set(err, WR_EINVAL, path, 0, "NULL argument");
  }
  *out = NULL;
  if (kind != WR_PROFILE_UNKNOWN && kind != WR_PROFILE_WHEEL && kind != WR_PROFILE_RAIL) {
    return wr_error_set(err, WR_EINVAL, path, 0, "invalid profile kind %d", (int)kind);
  }
  FILE *fp = fopen(path, "r");
  if (fp == NULL) {
    return wr_error_set(err, WR_EIO, path, 0, "cannot open: %s", strerror(errno));
  }
  return read_stream(fp, path, kind, opt, out, err);
}

/* The reading of wr_profile_read from an open stream (closed here). */
static wr_status read_stream(FILE *fp, const char *path, wr_profile_kind kind,
                             const wr_profile_options *opt, wr_profile **out, wr_error *err) {
  rd r = {fp, path, NULL, 0, 0, {NULL, 0, 0}};
  pts p = {0};
  wr_status st;
  fmt f = format_of(path);
  if (f == FMT_SIMPACK) {
    simpack_flags fl;
    st = read_simpack(&r, &p, &fl, err);
    wr_profile_kind fk = fl.type == 1   ? WR_PROFILE_WHEEL
                         : fl.type == 0 ? WR_PROFILE_RAIL
                                        : kind_of_ext(path);
    if (st == WR_OK && kind != WR_PROFILE_UNKNOWN && fl.type >= 0 && kind != fk) {
      st = wr_error_set(err, WR_EINVAL, path, 0,
                        "the file is a %s profile (header type = %d), "
                        "but a %s was asked for",
                        fk == WR_PROFILE_WHEEL ? "wheel" : "rail", fl.type,
                        kind == WR_PROFILE_WHEEL ? "wheel" : "rail");
    }
    if (kind == WR_PROFILE_UNKNOWN) {
      kind = fk;
    }
  } else if (f == FMT_MINIPROF) {
    st = read_miniprof(&r, &p, err);
    if (kind == WR_PROFILE_UNKNOWN) {
      kind = kind_of_ext(path);
    }
    if (st == WR_OK && strcasecmp(ext_of(path), "whl") == 0) {
      st = miniprof_wheel_check(path, &p, err);
    }
  } else {
    wr_profile_kind ck;
    st = read_plain(&r, &p, &ck, err);
    if (kind == WR_PROFILE_UNKNOWN) {
      kind = ck; /* the header comment's, if any */
    }
  }
  long last = r.lineno;
  free(r.buf);
  fclose(fp);
  if (st == WR_OK && p.n == 0) {
    st =
        wr_error_set(err, WR_EPROFILE, path, last,
                     last == 0 ? "empty file: no profile points" : "no profile points in the file");
  }
  if (st == WR_OK) {
    st = wr_profile_from_points(kind, p.y, p.z, p.n, opt, path, p.line, out, err);
  }
  rd_give_warnings(&r, st == WR_OK ? *out : NULL);
  pts_free(&p);
  return st;
}

wr_status wr_profile_read_mem(const char *name, const void *buf, size_t n, wr_profile_kind kind,
                              const wr_profile_options *opt, wr_profile **out, wr_error *err) {
  if (out == NULL || name == NULL || (buf == NULL && n > 0)) {
    return wr_error_set(err, WR_EINVAL, name, 0, "NULL argument");
  }
  *out = NULL;
  if (kind != WR_PROFILE_UNKNOWN && kind != WR_PROFILE_WHEEL && kind != WR_PROFILE_RAIL) {
    return wr_error_set(err, WR_EINVAL, name, 0, "invalid profile kind %d", (int)kind);
  }
  static char empty[1];
  /* A read-only stream: fmemopen does not write to buf in mode "r". */
  FILE *fp = fmemopen(n > 0 ? (void *)buf : empty, n, "r");
  if (fp == NULL) {
    return wr_error_set(err, WR_ENOMEM, name, 0, "cannot open the text as a stream: %s",
                        strerror(errno));
  }
  return read_stream(fp, name, kind, opt, out, err);
}

/* The name as one safe header line: control characters become blanks. */
static void clean_name(const wr_profile *p, char *buf, size_t n) {
  snprintf(buf, n, "%s", p->name);
  for (char *c = buf; *c; ++c) {
    if ((unsigned char)*c < 0x20 || *c == 0x7f) {
      *c = ' ';
    }
  }
}

static const char *kind_word(wr_profile_kind k) {
  return k == WR_PROFILE_WHEEL ? "wheel" : k == WR_PROFILE_RAIL ? "rail" : "unknown kind";
}

static wr_status write_points(const wr_profile *p, const char *path, fmt f, wr_profile_kind kind,
                              wr_error *err) {
  if (p == NULL) {
    return wr_error_set(err, WR_EINVAL, path, 0, "no profile to write");
  }
  wr_afile *af;
  FILE *fp;
  wr_status st = wr_afile_open(path, &af, &fp, err);
  if (st != WR_OK) {
    return st;
  }
  char name[sizeof p->name];
  clean_name(p, name, sizeof name);
  const int D = WR_PROFILE_DIGITS;
  if (f == FMT_PLAIN) {
    fprintf(fp, "# %s profile%s%s, written by wheelrail\n", kind_word(kind), name[0] ? ": " : "",
            name);
    if (kind != WR_PROFILE_UNKNOWN) {
      fprintf(fp, "# local convention: %s\n",
              kind == WR_PROFILE_WHEEL
                  ? "y = 0 at the tape circle, flange at y < 0, z positive toward the flange tip"
                  : "origin at the highest point, gauge side at y < 0, z positive downward");
    }
    fprintf(fp, "# columns: y_mm z_mm\n");
    for (size_t i = 0; i < p->n; ++i) {
      fprintf(fp, "%.*g %.*g\n", D, p->y[i] * 1e3, D, p->z[i] * 1e3);
    }
  } else if (f == FMT_SIMPACK) {
    /* All processing flags neutral: the points are already in the local frame. */
    fprintf(fp, "! SIMPACK %s profile%s%s, written by wheelrail\n", kind_word(kind),
            name[0] ? ": " : "", name);
    fprintf(fp,
            "header.begin\n  version = 1\n  type = %d  ! 0=rail profile, 1=wheel profile\n"
            "header.end\n",
            kind == WR_PROFILE_WHEEL ? 1 : 0);
    fprintf(fp,
            "spline.begin\n"
            "  approx.smooth = 0.0\n"
            "  point.dist.min = 0.0\n"
            "  shift.y = 0.0\n  shift.z = 0.0\n  rotate = 0.0\n"
            "  bound.y.min = 1.0\n  bound.y.max = 0.0\n"
            "  bound.z.min = 1.0\n  bound.z.max = 0.0\n"
            "  mirror.y = 0\n  mirror.z = 0\n  inversion = 0\n"
            "  units.len.f = 1000.\n  units.ang.f = 1.\n"
            "  point.begin\n");
    for (size_t i = 0; i < p->n; ++i) {
      fprintf(fp, "    %.*g %.*g\n", D, p->y[i] * 1e3, D, p->z[i] * 1e3);
    }
    fprintf(fp, "  point.end\nspline.end\n");
  } else {
    fprintf(fp,
            "Filename=%s\nProgramName=wheelrail\nXYPoints=%zu\nXOffset=0.0000\nYOffset=0.0000\n"
            "ColumnDef=X,Y\n\n",
            name, p->n);
    for (size_t i = 0; i < p->n; ++i) {
      fprintf(fp, "%.*g\t%.*g\n", D, -p->y[i] * 1e3, D, p->z[i] * 1e3);
    }
  }
  return wr_afile_commit(af, err);
}

wr_status wr_profile_write(const wr_profile *p, const char *path, wr_error *err) {
  return write_points(p, path, FMT_PLAIN, p ? p->kind : WR_PROFILE_UNKNOWN, err);
}

wr_status wr_profile_write_as(const wr_profile *p, const char *path, wr_error *err) {
  if (p == NULL || path == NULL) {
    return wr_error_set(err, WR_EINVAL, path, 0, "NULL argument");
  }
  fmt f = format_of(path);
  wr_profile_kind ek = kind_of_ext(path), kind = p->kind;
  if (f != FMT_PLAIN) {
    if (kind != WR_PROFILE_UNKNOWN && kind != ek) {
      return wr_error_set(err, WR_EINVAL, path, 0,
                          "a %s profile cannot be written as .%s (a %s format)", kind_word(kind),
                          ext_of(path), kind_word(ek));
    }
    kind = ek;
  }
  return write_points(p, path, f, kind, err);
}
