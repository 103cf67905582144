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
  char *path;
  char *tmp;
};

wr_status wr_afile_open(const char *path, wr_afile **out, FILE **fp, wr_error *err) {
  *out = NULL;
  *fp = NULL;
  if (path == NULL || path[0] == '\0') {
    return wr_error_set(err, WR_EINVAL, NULL, 0, "empty output file name");
  }
  wr_afile *af = calloc(1, sizeof *af);
  size_t n = strlen(path);
  if (af == NULL || (af->path = malloc(n + 1)) == NULL || (af->tmp = malloc(n + 16)) == NULL) {
    if (af != NULL) {
      free(af->path);
    }
    free(af);
    return wr_error_set(err, WR_ENOMEM, path, 0, "out of memory");
  }
  memcpy(af->path, path, n + 1);
  snprintf(af->tmp, n + 16, "%s.tmp.XXXXXX", path);
  int fd = mkstemp(af->tmp);
  if (fd < 0) {
    int e = errno;
    free(af->path);
    free(af->tmp);
    free(af);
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
    free(af->path);
    free(af->tmp);
    free(af);
    return wr_error_set(err, WR_EIO, path, 0, "cannot open output file");
  }
  *out = af;
  *fp = af->fp;
  return WR_OK;
}

static void afile_free(wr_afile *af) {
  free(af->path);
  free(af->tmp);
  free(af);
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
    wr_status s = wr_error_set(err, WR_EIO, af->path, 0, "write error (disk full?)");
    afile_free(af);
    return s;
  }
  if (rename(af->tmp, af->path) != 0) {
    int e = errno;
    unlink(af->tmp);
    wr_status s = wr_error_set(err, WR_EIO, af->path, 0, "cannot rename output: %s", strerror(e));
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

const char *wr_afile_tmppath(const wr_afile *af) { return af ? af->tmp : NULL; }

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
        wr_status s = wr_error_set(err, WR_EIO, path, 0, "cannot create directory: %s", strerror(e));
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

void wr_linereader_init(wr_linereader *lr, FILE *fp) {
  lr->fp = fp;
  lr->buf = NULL;
  lr->cap = 0;
  lr->lineno = 0;
}

char *wr_linereader_next(wr_linereader *lr) {
  ssize_t len = getline(&lr->buf, &lr->cap, lr->fp);
  if (len < 0) {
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

const char *wr_skip_blanks(const char *p) {
  while (*p == ' ' || *p == '\t') {
    ++p;
  }
  return p;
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
