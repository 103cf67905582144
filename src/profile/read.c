/* read.c -- profile file readers and writers.
 *
 * Formats (docs/profiles.md):
 *  - plain table: two numbers per line, "y_mm z_mm", separated by blanks or a
 *    comma; '#' starts a comment; blank lines are ignored.
 *  - SIMPACK .prw (wheel) / .prr (rail): "header.begin ... header.end",
 *    "spline.begin ... point.begin <y z lines> point.end ... spline.end", '!'
 *    comments.  The processing flags of the spline block are applied in
 *    SIMPACK's numbered order: shift.y/shift.z, rotate, bound.y/z (active when
 *    min < max), mirror.y/mirror.z, inversion; lengths are divided by
 *    units.len.f (user length per metre), angles by units.ang.f.
 *  - MiniProf .ban (rail) / .whl (wheel): "Key=Value" header lines, then the
 *    data after "ColumnDef=X,Y": X Y per line, a leading '"' marks a point and
 *    is ignored.  MiniProf's X axis points the other way: y = -X, z = Y
 *    (checked on the benchmark rail: MBench_UIC60_v3.ban equals the .prr).
 * Every parse error names the file and the line. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "core/internal.h"
#include "profile/profile_internal.h"
#include "wheelrail/io.h"

typedef struct pts {
  double *y, *z;
  long *line;
  size_t n, cap;
} pts;

static int pts_push(pts *p, double y, double z, long line) {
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

/* Parse "a b" or "a, b" (rest must be blank or a comment starting with one of
 * `comment`); 0 ok, -1 no number, -2 non-finite, -3 trailing garbage. */
static int parse_pair(const char *s, double *a, double *b, const char *comment) {
  const char *p = s;
  int r = wr_parse_double(&p, a);
  if (r) {
    return r;
  }
  p = wr_skip_blanks(p);
  if (*p == ',' || *p == ';') {
    ++p;
  }
  r = wr_parse_double(&p, b);
  if (r) {
    return r;
  }
  p = wr_skip_blanks(p);
  if (*p == ',' || *p == ';') {
    ++p; /* tolerate further columns only if they are numbers */
    double c;
    while (wr_parse_double(&p, &c) == 0) {
      p = wr_skip_blanks(p);
      if (*p == ',' || *p == ';') {
        ++p;
      }
    }
    p = wr_skip_blanks(p);
  }
  if (*p != '\0' && strchr(comment, *p) == NULL) {
    return -3;
  }
  return 0;
}

static wr_status pair_error(wr_error *err, const char *path, long line, int r, const char *txt) {
  switch (r) {
    case -2: return wr_error_set(err, WR_EDOM, path, line, "non-finite number in \"%.60s\"", txt);
    case -3: return wr_error_set(err, WR_EPARSE, path, line, "unexpected text after two numbers in \"%.60s\"", txt);
    default: return wr_error_set(err, WR_EPARSE, path, line, "expected two numbers \"y z\", got \"%.60s\"", txt);
  }
}

static int is_blank(const char *s) {
  s = wr_skip_blanks(s);
  return *s == '\0';
}

static wr_status read_plain(FILE *fp, const char *path, pts *out, wr_error *err) {
  wr_linereader lr;
  wr_linereader_init(&lr, fp);
  char *s;
  wr_status st = WR_OK;
  while ((s = wr_linereader_next(&lr)) != NULL) {
    const char *t = wr_skip_blanks(s);
    if (*t == '#' || *t == '\0') {
      continue;
    }
    double y, z;
    int r = parse_pair(t, &y, &z, "#");
    if (r) {
      st = pair_error(err, path, lr.lineno, r, t);
      break;
    }
    if (pts_push(out, y * 1e-3, z * 1e-3, lr.lineno)) {
      st = wr_error_set(err, WR_ENOMEM, path, lr.lineno, "out of memory");
      break;
    }
  }
  wr_linereader_free(&lr);
  return st;
}

/* SIMPACK: "key = value ! comment" -> key, value (in place). */
static int simpack_kv(char *s, char **key, char **val) {
  char *bang = strchr(s, '!');
  if (bang) {
    *bang = '\0';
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
  double len_f, ang_f, shift_y, shift_z, rotate;
  double by_min, by_max, bz_min, bz_max;
  int mirror_y, mirror_z, inversion, type;
} simpack_flags;

static wr_status simpack_number(const char *path, long line, const char *key, const char *val,
                                double *out, wr_error *err) {
  const char *p = val;
  if (wr_parse_double(&p, out) != 0 || !is_blank(p)) {
    return wr_error_set(err, WR_EPARSE, path, line, "bad value \"%s\" for %s", val, key);
  }
  return WR_OK;
}

static wr_status read_simpack(FILE *fp, const char *path, pts *out, simpack_flags *f, wr_error *err) {
  wr_linereader lr;
  wr_linereader_init(&lr, fp);
  f->len_f = 1000.0; /* SIMPACK's default unit is mm */
  f->ang_f = 1.0;
  f->shift_y = f->shift_z = f->rotate = 0.0;
  f->by_min = f->bz_min = 1.0;
  f->by_max = f->bz_max = 0.0;
  f->mirror_y = f->mirror_z = f->inversion = 0;
  f->type = -1;
  int in_points = 0, seen_points = 0, seen_end = 0;
  wr_status st = WR_OK;
  char *s;
  while (st == WR_OK && (s = wr_linereader_next(&lr)) != NULL) {
    char *t = (char *)wr_skip_blanks(s);
    if (*t == '!' || *t == '\0') {
      continue;
    }
    if (in_points) {
      if (strncmp(t, "point.end", 9) == 0) {
        in_points = 0;
        seen_end = 1;
        continue;
      }
      double y, z;
      int r = parse_pair(t, &y, &z, "!");
      if (r) {
        st = pair_error(err, path, lr.lineno, r, t);
        break;
      }
      if (pts_push(out, y, z, lr.lineno)) {
        st = wr_error_set(err, WR_ENOMEM, path, lr.lineno, "out of memory");
      }
      continue;
    }
    if (strncmp(t, "point.begin", 11) == 0) {
      if (seen_points) {
        st = wr_error_set(err, WR_EPARSE, path, lr.lineno, "second point.begin block");
        break;
      }
      in_points = seen_points = 1;
      continue;
    }
    char *key, *val;
    if (!simpack_kv(t, &key, &val)) {
      continue; /* block markers such as header.begin, spline.end */
    }
    double v;
    struct { const char *name; double *dst; } dkeys[] = {
        {"units.len.f", &f->len_f}, {"units.ang.f", &f->ang_f}, {"shift.y", &f->shift_y},
        {"shift.z", &f->shift_z},   {"rotate", &f->rotate},     {"bound.y.min", &f->by_min},
        {"bound.y.max", &f->by_max}, {"bound.z.min", &f->bz_min}, {"bound.z.max", &f->bz_max}};
    int done = 0;
    for (size_t i = 0; i < sizeof dkeys / sizeof dkeys[0]; ++i) {
      if (strcmp(key, dkeys[i].name) == 0) {
        st = simpack_number(path, lr.lineno, key, val, dkeys[i].dst, err);
        done = 1;
        break;
      }
    }
    if (done) {
      continue;
    }
    struct { const char *name; int *dst; } ikeys[] = {
        {"mirror.y", &f->mirror_y}, {"mirror.z", &f->mirror_z}, {"inversion", &f->inversion},
        {"type", &f->type}};
    for (size_t i = 0; i < sizeof ikeys / sizeof ikeys[0]; ++i) {
      if (strcmp(key, ikeys[i].name) == 0) {
        st = simpack_number(path, lr.lineno, key, val, &v, err);
        if (st == WR_OK) {
          *ikeys[i].dst = (int)v;
        }
        break;
      }
    }
  }
  long last = lr.lineno;
  wr_linereader_free(&lr);
  if (st != WR_OK) {
    return st;
  }
  if (!seen_points) {
    return wr_error_set(err, WR_EPARSE, path, last, "no point.begin block: not a SIMPACK profile");
  }
  if (!seen_end) {
    return wr_error_set(err, WR_EPARSE, path, last, "point.begin without point.end (truncated file?)");
  }
  if (!(f->len_f > 0.0) || !(f->ang_f > 0.0)) {
    return wr_error_set(err, WR_EPARSE, path, 0, "units.len.f and units.ang.f must be positive");
  }
  /* SIMPACK processing order: 2 shift, 3 rotate, 4 bounds, 5 mirror, 6 inversion, 7 units. */
  double ca = cos(f->rotate / f->ang_f), sa = sin(f->rotate / f->ang_f);
  size_t k = 0;
  for (size_t i = 0; i < out->n; ++i) {
    double y = out->y[i] + f->shift_y, z = out->z[i] + f->shift_z;
    double yr = ca * y - sa * z, zr = sa * y + ca * z;
    if (f->by_min < f->by_max && (yr < f->by_min || yr > f->by_max)) {
      continue;
    }
    if (f->bz_min < f->bz_max && (zr < f->bz_min || zr > f->bz_max)) {
      continue;
    }
    if (f->mirror_y) {
      yr = -yr;
    }
    if (f->mirror_z) {
      zr = -zr;
    }
    out->y[k] = yr / f->len_f;
    out->z[k] = zr / f->len_f;
    out->line[k] = out->line[i];
    ++k;
  }
  out->n = k;
  if (f->inversion) {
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

static wr_status read_miniprof(FILE *fp, const char *path, pts *out, wr_error *err) {
  wr_linereader lr;
  wr_linereader_init(&lr, fp);
  int in_data = 0;
  wr_status st = WR_OK;
  char *s;
  while ((s = wr_linereader_next(&lr)) != NULL) {
    char *t = (char *)wr_skip_blanks(s);
    if (!in_data) {
      if (strncasecmp(t, "ColumnDef=", 10) == 0) {
        const char *cd = wr_skip_blanks(t + 10);
        if (strncasecmp(cd, "X,Y", 3) != 0) {
          st = wr_error_set(err, WR_EUNSUP, path, lr.lineno, "unsupported MiniProf ColumnDef \"%s\" (need X,Y)", cd);
          break;
        }
        in_data = 1;
      } else if (*t != '\0' && strchr(t, '=') == NULL) {
        st = wr_error_set(err, WR_EPARSE, path, lr.lineno, "expected \"Key=Value\" in MiniProf header, got \"%.60s\"", t);
        break;
      }
      continue;
    }
    if (*t == '"') {
      t = (char *)wr_skip_blanks(t + 1);
    }
    if (*t == '\0') {
      continue;
    }
    double x, y;
    int r = parse_pair(t, &x, &y, "");
    if (r) {
      st = pair_error(err, path, lr.lineno, r, t);
      break;
    }
    if (pts_push(out, -x * 1e-3, y * 1e-3, lr.lineno)) {
      st = wr_error_set(err, WR_ENOMEM, path, lr.lineno, "out of memory");
      break;
    }
  }
  long last = lr.lineno;
  wr_linereader_free(&lr);
  if (st == WR_OK && !in_data) {
    st = wr_error_set(err, WR_EPARSE, path, last, "no ColumnDef line: not a MiniProf file");
  }
  return st;
}

wr_status wr_profile_read(const char *path, wr_profile_kind kind, const wr_profile_options *opt,
                          wr_profile **out, wr_error *err) {
  *out = NULL;
  FILE *fp = fopen(path, "r");
  if (fp == NULL) {
    return wr_error_set(err, WR_EIO, path, 0, "cannot open: %s", strerror(errno));
  }
  pts p = {0};
  const char *ext = ext_of(path);
  wr_status st;
  if (strcasecmp(ext, "prw") == 0 || strcasecmp(ext, "prr") == 0) {
    simpack_flags f;
    st = read_simpack(fp, path, &p, &f, err);
    if (kind == WR_PROFILE_UNKNOWN) {
      kind = f.type == 1 ? WR_PROFILE_WHEEL : f.type == 0 ? WR_PROFILE_RAIL
             : strcasecmp(ext, "prw") == 0 ? WR_PROFILE_WHEEL : WR_PROFILE_RAIL;
    }
  } else if (strcasecmp(ext, "ban") == 0 || strcasecmp(ext, "whl") == 0) {
    st = read_miniprof(fp, path, &p, err);
    if (kind == WR_PROFILE_UNKNOWN) {
      kind = strcasecmp(ext, "whl") == 0 ? WR_PROFILE_WHEEL : WR_PROFILE_RAIL;
    }
  } else {
    st = read_plain(fp, path, &p, err);
  }
  if (st == WR_OK && ferror(fp)) {
    st = wr_error_set(err, WR_EIO, path, 0, "read error");
  }
  fclose(fp);
  if (st == WR_OK) {
    st = wr_profile_from_points(kind, p.y, p.z, p.n, opt, path, p.line, out, err);
  }
  pts_free(&p);
  return st;
}

static void write_header(FILE *fp, const wr_profile *p, const char *comment) {
  fprintf(fp, "%s %s profile%s%s, written by wheelrail\n", comment,
          p->kind == WR_PROFILE_WHEEL ? "wheel" : p->kind == WR_PROFILE_RAIL ? "rail" : "",
          p->name[0] ? ": " : "", p->name);
}

static wr_status write_points(const wr_profile *p, const char *path, int format, wr_error *err) {
  wr_afile *af;
  FILE *fp;
  wr_status st = wr_afile_open(path, &af, &fp, err);
  if (st != WR_OK) {
    return st;
  }
  if (format == 0) {
    write_header(fp, p, "#");
    fprintf(fp, "# local convention: %s\n# columns: y_mm z_mm\n",
            p->kind == WR_PROFILE_WHEEL
                ? "y = 0 at the tape circle, flange at y < 0, z positive toward the flange tip"
                : "origin at the highest point, gauge side at y < 0, z positive downward");
    for (size_t i = 0; i < p->n; ++i) {
      fprintf(fp, "%.9g %.9g\n", p->y[i] * 1e3, p->z[i] * 1e3);
    }
  } else if (format == 1) {
    write_header(fp, p, "!");
    fprintf(fp, "header.begin\n  version = 1\n  type = %d\nheader.end\n",
            p->kind == WR_PROFILE_WHEEL ? 1 : 0);
    fprintf(fp, "spline.begin\n  approx.smooth = 0.0\n  units.len.f = 1000.\n  units.ang.f = 1.\n"
                "  point.begin\n");
    for (size_t i = 0; i < p->n; ++i) {
      fprintf(fp, "    %.9g %.9g\n", p->y[i] * 1e3, p->z[i] * 1e3);
    }
    fprintf(fp, "  point.end\nspline.end\n");
  } else {
    fprintf(fp, "Filename=%s\nProgramName=wheelrail\nXYPoints=%zu\nColumnDef=X,Y\n", p->name, p->n);
    for (size_t i = 0; i < p->n; ++i) {
      fprintf(fp, "%.9g\t%.9g\n", -p->y[i] * 1e3, p->z[i] * 1e3);
    }
  }
  return wr_afile_commit(af, err);
}

wr_status wr_profile_write(const wr_profile *p, const char *path, wr_error *err) {
  return write_points(p, path, 0, err);
}

wr_status wr_profile_write_as(const wr_profile *p, const char *path, wr_error *err) {
  const char *ext = ext_of(path);
  if (strcasecmp(ext, "prw") == 0 || strcasecmp(ext, "prr") == 0) {
    return write_points(p, path, 1, err);
  }
  if (strcasecmp(ext, "ban") == 0 || strcasecmp(ext, "whl") == 0) {
    return write_points(p, path, 2, err);
  }
  return write_points(p, path, 0, err);
}
