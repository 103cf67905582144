/* io.c -- atomic output files (temporary + rename), mkdir -p, line reader and
 * number parsing shared by the readers.  See wheelrail/io.h. */
#include "wheelrail/io.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/internal.h"

struct wr_afile {
  FILE *fp;
  char *path; /* the file the rename replaces: the target of a symbolic link */
  char *tmp;
  char *user; /* the path as given, for messages */
};

/* Largest number of symbolic links followed from an output path (Linux's
 * MAXSYMLINKS). */
#define WR_AFILE_MAX_LINKS 40

/* A malloc'd copy of s (NULL when out of memory). */
static char *dup_str(const char *s) {
  size_t n = strlen(s) + 1;
  char *d = malloc(n);
  return d ? memcpy(d, s, n) : NULL;
}

/* The file a write to `path` must replace: path itself, or, when path is a
 * symbolic link (a chain of them), the file the last link names -- which may
 * not exist yet (a dangling link creates it).  A relative link target is
 * taken relative to the link's directory.  *out is malloc'd; returns 0, or
 * -1 with errno set (ELOOP for too many links, ENOMEM). */
static int resolve_links(const char *path, char **out) {
  char *cur = dup_str(path);
  if (cur == NULL) {
    errno = ENOMEM;
    return -1;
  }
  for (int k = 0; k <= WR_AFILE_MAX_LINKS; ++k) {
    struct stat ls;
    if (lstat(cur, &ls) != 0 || !S_ISLNK(ls.st_mode)) {
      *out = cur; /* not a link (or not there): the target */
      return 0;
    }
    size_t cap = (size_t)(ls.st_size > 0 ? ls.st_size : 255) + 1;
    char *link = malloc(cap);
    ssize_t len = link ? readlink(cur, link, cap) : -1;
    if (len < 0 || (size_t)len >= cap) { /* no memory, or the link changed under us */
      int e = link == NULL ? ENOMEM : len < 0 ? errno : ELOOP;
      free(link);
      free(cur);
      errno = e;
      return -1;
    }
    link[len] = '\0';
    const char *slash = strrchr(cur, '/');
    char *next;
    if (link[0] == '/' || slash == NULL) {
      next = link;
    } else { /* relative to the link's directory */
      size_t dn = (size_t)(slash - cur) + 1;
      next = malloc(dn + (size_t)len + 1);
      if (next != NULL) {
        memcpy(next, cur, dn);
        memcpy(next + dn, link, (size_t)len + 1);
      }
      free(link);
    }
    free(cur);
    if (next == NULL) {
      errno = ENOMEM;
      return -1;
    }
    cur = next;
  }
  free(cur);
  errno = ELOOP;
  return -1;
}

static void afile_free(wr_afile *af) {
  free(af->path);
  free(af->tmp);
  free(af->user);
  free(af);
}

/* Kind of a non-regular file, for the message. */
static const char *file_type_name(mode_t m) {
  return S_ISDIR(m)    ? "a directory"
         : S_ISCHR(m)  ? "a character device"
         : S_ISBLK(m)  ? "a block device"
         : S_ISFIFO(m) ? "a FIFO (named pipe)"
         : S_ISSOCK(m) ? "a socket"
                       : "not a regular file";
}

wr_status wr_afile_open(const char *path, wr_afile **out, FILE **fp, wr_error *err) {
  *out = NULL;
  *fp = NULL;
  if (path == NULL || path[0] == '\0') {
    return wr_error_set(err, WR_EINVAL, NULL, 0, "empty output file name");
  }
  wr_afile *af = calloc(1, sizeof *af);
  if (af == NULL || (af->user = dup_str(path)) == NULL) {
    free(af);
    return wr_error_set(err, WR_ENOMEM, path, 0, "out of memory");
  }
  if (resolve_links(path, &af->path) != 0) {
    int e = errno;
    afile_free(af);
    return wr_error_set(err, e == ENOMEM ? WR_ENOMEM : WR_EIO, path, 0,
                        "cannot follow the symbolic link: %s", strerror(e));
  }
  /* Only a regular file (or nothing) is replaced: renaming over a device
   * node, a FIFO or a directory would destroy it (as root: /dev/null). */
  struct stat ts;
  if (stat(af->path, &ts) == 0 && !S_ISREG(ts.st_mode)) {
    wr_status s = wr_error_set(err, WR_EIO, path, 0,
                               "is %s, not a regular file: refusing to replace it "
                               "(give the path of a file)",
                               file_type_name(ts.st_mode));
    afile_free(af);
    return s;
  }
  size_t n = strlen(af->path);
  if ((af->tmp = malloc(n + 16)) == NULL) {
    afile_free(af);
    return wr_error_set(err, WR_ENOMEM, path, 0, "out of memory");
  }
  snprintf(af->tmp, n + 16, "%s.tmp.XXXXXX", af->path);
  int fd = mkstemp(af->tmp);
  if (fd < 0) {
    int e = errno;
    afile_free(af);
    return wr_error_set(err, WR_EIO, path, 0, "cannot create output file: %s", strerror(e));
  }
  /* mkstemp creates 0600; results are ordinary files. */
  mode_t mask = umask(0);
  umask(mask);
  (void)fchmod(fd, (mode_t)(0666 & ~mask));
  af->fp = fdopen(fd, "w");
  if (af->fp == NULL) {
    close(fd);
    unlink(af->tmp);
    afile_free(af);
    return wr_error_set(err, WR_EIO, path, 0, "cannot open output file");
  }
  *out = af;
  *fp = af->fp;
  return WR_OK;
}

wr_status wr_afile_commit(wr_afile *af, wr_error *err) {
  if (af == NULL) {
    return wr_error_set(err, WR_EINVAL, NULL, 0, "no output file");
  }
  int bad = ferror(af->fp);
  if (fflush(af->fp) != 0) {
    bad = 1;
  }
  if (fclose(af->fp) != 0) {
    bad = 1;
  }
  if (bad) {
    unlink(af->tmp);
    wr_status s = wr_error_set(err, WR_EIO, af->user, 0, "write error (disk full?)");
    afile_free(af);
    return s;
  }
  struct stat ts; /* the target may have changed since wr_afile_open */
  if (stat(af->path, &ts) == 0 && !S_ISREG(ts.st_mode)) {
    unlink(af->tmp);
    wr_status s =
        wr_error_set(err, WR_EIO, af->user, 0, "is %s, not a regular file: refusing to replace it",
                     file_type_name(ts.st_mode));
    afile_free(af);
    return s;
  }
  if (rename(af->tmp, af->path) != 0) {
    int e = errno;
    unlink(af->tmp);
    wr_status s = wr_error_set(err, WR_EIO, af->user, 0, "cannot rename output: %s", strerror(e));
    afile_free(af);
    return s;
  }
  afile_free(af);
  return WR_OK;
}

void wr_afile_abort(wr_afile *af) {
  if (af == NULL) {
    return;
  }
  fclose(af->fp);
  unlink(af->tmp);
  afile_free(af);
}

const char *wr_afile_tmppath(const wr_afile *af) {
  return af ? af->tmp : NULL;
}

wr_status wr_mkdir_p(const char *path, wr_error *err) {
  size_t n = strlen(path);
  char *buf = malloc(n + 1);
  if (buf == NULL) {
    return wr_error_set(err, WR_ENOMEM, path, 0, "out of memory");
  }
  memcpy(buf, path, n + 1);
  for (size_t i = 1; i <= n; ++i) {
    if (buf[i] == '/' || buf[i] == '\0') {
      char c = buf[i];
      buf[i] = '\0';
      if (mkdir(buf, 0777) != 0 && errno != EEXIST) {
        int e = errno;
        wr_status s =
            wr_error_set(err, WR_EIO, path, 0, "cannot create directory: %s", strerror(e));
        free(buf);
        return s;
      }
      buf[i] = c;
    }
  }
  struct stat st;
  wr_status s = WR_OK;
  if (stat(path, &st) != 0 || !S_ISDIR(st.st_mode)) {
    s = wr_error_set(err, WR_EIO, path, 0, "not a directory");
  }
  free(buf);
  return s;
}

wr_status wr_read_line(FILE *fp, char **buf, size_t *cap, size_t max, size_t *len) {
  size_t n = 0;
  int c;
  *len = 0;
  while ((c = getc(fp)) != EOF) {
    if (n + 2 > *cap) {
      if (n >= max) {
        return WR_ERANGE; /* the line is longer than max bytes */
      }
      size_t ncap = *cap ? 2 * *cap : 256;
      if (ncap > max + 2) {
        ncap = max + 2;
      }
      char *nb = realloc(*buf, ncap);
      if (nb == NULL) {
        return WR_ENOMEM;
      }
      *buf = nb;
      *cap = ncap;
    }
    (*buf)[n++] = (char)c;
    if (c == '\n') {
      break;
    }
  }
  if (ferror(fp)) {
    return WR_EIO;
  }
  if (n == 0) {
    return WR_OK; /* end of file: *len = 0 */
  }
  (*buf)[n] = '\0';
  *len = n;
  return WR_OK;
}

void wr_linereader_init(wr_linereader *lr, FILE *fp) {
  lr->fp = fp;
  lr->buf = NULL;
  lr->cap = 0;
  lr->lineno = 0;
  lr->status = WR_OK;
}

char *wr_linereader_next(wr_linereader *lr) {
  size_t len;
  wr_status st = wr_read_line(lr->fp, &lr->buf, &lr->cap, WR_LINE_MAX, &len);
  lr->status = st;
  if (st != WR_OK || len == 0) {
    return NULL;
  }
  lr->lineno++;
  while (len > 0 && (lr->buf[len - 1] == '\n' || lr->buf[len - 1] == '\r')) {
    lr->buf[--len] = '\0';
  }
  return lr->buf;
}

void wr_linereader_free(wr_linereader *lr) {
  free(lr->buf);
  lr->buf = NULL;
  lr->cap = 0;
}

/* Byte c as shown in a message, into out (no NUL): c itself, or \xNN for a
 * control byte (< 0x20 but TAB, and 0x7f).  Returns the bytes written (1 or 4). */
static size_t escape_byte(unsigned char c, char out[4]) {
  static const char hex[] = "0123456789abcdef";
  if ((c < 0x20 && c != '\t') || c == 0x7f) {
    out[0] = '\\';
    out[1] = 'x';
    out[2] = hex[c >> 4];
    out[3] = hex[c & 15];
    return 4;
  }
  out[0] = (char)c;
  return 1;
}

void wr_fputs_escaped(const char *s, FILE *fp) {
  char e[4];
  for (; *s; ++s) {
    fwrite(e, 1, escape_byte((unsigned char)*s, e), fp);
  }
}

const char *wr_escape(const char *s, size_t max, char *buf, size_t n) {
  size_t k = 0, i = 0;
  if (n == 0) {
    return buf;
  }
  for (; s[i] != '\0' && i < max && k + 5 < n; ++i) {
    k += escape_byte((unsigned char)s[i], buf + k);
  }
  if (s[i] != '\0' && k + 4 <= n) {
    memcpy(buf + k, "...", 3);
    k += 3;
  }
  buf[k < n ? k : n - 1] = '\0';
  return buf;
}

const char *wr_skip_blanks(const char *p) {
  while (*p == ' ' || *p == '\t') {
    ++p;
  }
  return p;
}

static const char *skip_digits(const char *p, int *count) {
  *count = 0;
  while (*p >= '0' && *p <= '9') {
    ++p;
    ++*count;
  }
  return p;
}

wr_status wr_parse_decimal(const char *s, double *out) {
  if (s == NULL || out == NULL) {
    return WR_EINVAL;
  }
  const char *p = s;
  int whole, frac = 0, ex;
  p += *p == '+' || *p == '-';
  p = skip_digits(p, &whole);
  if (*p == '.') {
    p = skip_digits(p + 1, &frac);
  }
  if (whole + frac == 0) {
    return WR_EPARSE;
  }
  if (*p == 'e' || *p == 'E') {
    ++p;
    p += *p == '+' || *p == '-';
    p = skip_digits(p, &ex);
    if (ex == 0) {
      return WR_EPARSE;
    }
  }
  if (*p != '\0') {
    return WR_EPARSE;
  }
  double x = strtod(s, NULL); /* the grammar above is a subset of strtod's */
  if (!isfinite(x)) {
    return WR_ERANGE;
  }
  *out = x;
  return WR_OK;
}

int wr_parse_double(const char **p, double *out) {
  const char *s = wr_skip_blanks(*p);
  char *end = NULL;
  errno = 0;
  double v = strtod(s, &end);
  if (end == s) {
    return -1;
  }
  if (!isfinite(v)) {
    return -2;
  }
  *out = v;
  *p = end;
  return 0;
}
