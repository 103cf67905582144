/* test_catalogue.c -- the bad-input catalogue: every
 * tests/catalogue/NAME.cases file is a list of cases, each a wheelrail command
 * line with its input files, the exit code it must give, substrings its
 * message must contain and the files it may leave; this program runs them all
 * against $WHEELRAIL_BIN (CTest sets it) and reports each failing case by id
 * with the expected and the actual exit code and message.
 *
 * The record format is described in tests/catalogue/README.md (and in short
 * at the top of each .cases file).  In brief: "case ID" starts a record;
 * "run ARGS" is the command; "file NAME TEXT", "fifo NAME", "symlink NAME
 * TARGET", ... create the inputs in the case's own empty directory, which is
 * the command's working directory; "exit 1|2", "msg TEXT", "creates PATH",
 * "may PATTERN" state what must happen; "on CODE: KEY ..." makes a check
 * depend on the exit code; "pending BRANCH" marks a case that fails today
 * because of a known defect being fixed on BRANCH.
 *
 * Checks made on every case, whatever it says:
 *  - the command exits by itself within its timeout (default 20 s; then the
 *    whole process group is killed and the case is a hang) and not by a signal;
 *  - stdout and stderr carry no sanitizer report and no Python traceback;
 *  - no temporary (a name containing ".tmp.") is left anywhere in the case
 *    directory, no entry appears that the case does not allow, and every
 *    entry made before the run keeps its type (a symlink stays a link, a FIFO
 *    a FIFO), its content and its link target, unless the case says
 *    "changes PATH".
 *
 * Outcome of a case: pass; fail; pending (fails and is tagged "pending
 * BRANCH": counted apart, the test stays green); "pending but passing" (a
 * tagged case that passes: its tag should be removed; still green); skipped
 * (its "needs" is not met, e.g. a memory limit on a sanitizer build).  The
 * program fails when a case without a tag fails, when a .cases file is
 * malformed, or when there are fewer than 200 cases.
 *
 * Cases run two at a time (WR_CATALOGUE_JOBS), each in a forked worker that
 * owns one command and its process group.  WR_CATALOGUE_ONLY=TEXT runs only
 * the cases whose id contains TEXT; WR_CATALOGUE_KEEP=1 keeps the case
 * directories (under build/test_tmp_PID) for inspection. */
#define _XOPEN_SOURCE 700
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <fnmatch.h>
#include <ftw.h>
#include <signal.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/time.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "testutil.h"

enum {
  MIN_CASES = 200,          /* the catalogue's aim: at least the ~200 cases of the probe */
  DEFAULT_TIMEOUT_S = 20,   /* a case that runs longer is a hang */
  DEFAULT_JOBS = 2,         /* the machine has two cores */
  MAX_DECODED = 64 << 20,   /* bound on any decoded text (file contents, {rep:}) */
  REPORT_CHARS = 400,       /* characters of a message quoted in a report */
  FILE_SIZE_LIMIT_MB = 512, /* RLIMIT_FSIZE of a command: a runaway writer is stopped */
  POLL_US = 5000            /* how often the worker looks at its command */
};
static const double DEFAULT_SIGNAL_WITHIN_S = 1.0; /* Ctrl-C honoured within a second */
static const double SANITIZER_SLOWDOWN = 10.0;     /* a -O0 sanitizer build's delays scale */
static const double HANDLER_WAIT_S = 5.0; /* a signal's countdown starts at the latest then */

#if defined(__GNUC__)
#define PRINTF_LIKE __attribute__((format(printf, 2, 3)))
#else
#define PRINTF_LIKE
#endif

/* ---- small growable buffers ---------------------------------------------- */

typedef struct buf {
  char *p;
  size_t n, cap;
} buf;

static void buf_add(buf *b, const void *s, size_t n) {
  if (n > (size_t)PTRDIFF_MAX / 2 || b->n > (size_t)PTRDIFF_MAX / 2) {
    fprintf(stderr, "test_catalogue: buffer too large\n");
    exit(1);
  }
  if (b->n + n + 1 > b->cap) {
    size_t cap = b->cap ? b->cap : 64;
    while (cap < b->n + n + 1) {
      cap *= 2;
    }
    char *p = realloc(b->p, cap);
    if (p == NULL) {
      fprintf(stderr, "test_catalogue: out of memory\n");
      exit(1);
    }
    b->p = p;
    b->cap = cap;
  }
  memcpy(b->p + b->n, s, n);
  b->n += n;
  b->p[b->n] = '\0';
}

static void buf_adds(buf *b, const char *s) {
  buf_add(b, s, strlen(s));
}

static void buf_vprintf(buf *b, const char *fmt, va_list ap) {
  char tmp[4096];
  vsnprintf(tmp, sizeof tmp, fmt, ap);
  buf_adds(b, tmp);
}

static void PRINTF_LIKE buf_printf(buf *b, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  buf_vprintf(b, fmt, ap);
  va_end(ap);
}

static char *xstrdup(const char *s) {
  size_t n = strlen(s);
  char *p = malloc(n + 1);
  if (p == NULL) {
    exit(1);
  }
  memcpy(p, s, n + 1);
  return p;
}

/* Printable form of bytes (control bytes and non-ASCII as \xHH), at most max chars. */
static void quote_bytes(buf *out, const char *s, size_t n, size_t max) {
  buf_add(out, "", 0);
  size_t start = out->n;
  for (size_t i = 0; i < n; ++i) {
    if (out->n - start >= max) {
      buf_adds(out, "...");
      return;
    }
    unsigned char c = (unsigned char)s[i];
    if (c == '\n') {
      buf_adds(out, "\\n");
    } else if (c >= 0x20 && c < 0x7f) {
      buf_add(out, &s[i], 1);
    } else {
      buf_printf(out, "\\x%02x", c);
    }
  }
}

/* ---- the catalogue --------------------------------------------------------- */

typedef struct item {
  char key[16];
  char *arg;
  int cond; /* exit code the check depends on, -1: always */
  int line;
} item;

typedef struct wcase {
  char *id;
  const char *file; /* catalogue file (base name) */
  int line;
  item *it;
  size_t nit;
} wcase;

static wcase *cases;
static size_t ncases;
static int catalogue_errors;

/* keys of a case; setup keys are applied in order before the run */
static const char *const setup_keys[] = {"file", "append",  "fill",  "exec", "mkdir",
                                         "fifo", "symlink", "chmod", "edit", "setup",
                                         "copy", "chardev", NULL};
static const char *const other_keys[] = {"run",     "exit",   "msg",     "nomsg",     "out",
                                         "creates", "may",    "changes", "grep",      "nogrep",
                                         "lines",   "signal", "timeout", "limit-mem", "needs",
                                         "pending", "why",    "env",     "feed",      NULL};

static int key_in(const char *k, const char *const *list) {
  for (size_t i = 0; list[i]; ++i) {
    if (strcmp(k, list[i]) == 0) {
      return 1;
    }
  }
  return 0;
}

static void cat_error(const char *file, int line, const char *msg) {
  printf("FAIL catalogue %s:%d: %s\n", file, line, msg);
  catalogue_errors++;
}

static void parse_catalogue(const char *path, const char *base) {
  FILE *fp = fopen(path, "r");
  if (fp == NULL) {
    cat_error(base, 0, "cannot open");
    return;
  }
  char *line = NULL;
  size_t cap = 0;
  ssize_t len;
  int lineno = 0;
  wcase *cur = NULL;
  while ((len = getline(&line, &cap, fp)) >= 0) {
    lineno++;
    while (len > 0 && (line[len - 1] == '\n' || line[len - 1] == '\r' || line[len - 1] == ' ' ||
                       line[len - 1] == '\t')) {
      line[--len] = '\0';
    }
    char *s = line;
    while (*s == ' ' || *s == '\t') {
      ++s;
    }
    if (*s == '\0' || *s == '#') {
      continue;
    }
    int cond = -1;
    if (strncmp(s, "on ", 3) == 0) {
      char *end;
      long c = strtol(s + 3, &end, 10);
      if (end == s + 3 || *end != ':' || c < 0 || c > 255) {
        cat_error(base, lineno, "\"on CODE:\" needs an exit code 0..255 and a colon");
        continue;
      }
      cond = (int)c;
      s = end + 1;
      while (*s == ' ') {
        ++s;
      }
    }
    size_t kl = strcspn(s, " \t");
    char key[16];
    if (kl == 0 || kl >= sizeof key) {
      cat_error(base, lineno, "expected a key");
      continue;
    }
    memcpy(key, s, kl);
    key[kl] = '\0';
    char *arg = s + kl;
    while (*arg == ' ' || *arg == '\t') {
      ++arg;
    }
    if (strcmp(key, "case") == 0) {
      if (cond >= 0 || *arg == '\0' || strpbrk(arg, " \t/")) {
        cat_error(base, lineno, "case needs one id (no blanks or slashes)");
        cur = NULL;
        continue;
      }
      for (size_t k = 0; k < ncases; ++k) {
        if (strcmp(cases[k].id, arg) == 0) {
          cat_error(base, lineno, "duplicate case id");
        }
      }
      wcase *nc = realloc(cases, (ncases + 1) * sizeof *cases);
      if (nc == NULL) {
        exit(1);
      }
      cases = nc;
      cur = &cases[ncases++];
      memset(cur, 0, sizeof *cur);
      cur->id = xstrdup(arg);
      cur->file = base;
      cur->line = lineno;
      continue;
    }
    if (cur == NULL) {
      cat_error(base, lineno, "a key outside a case");
      continue;
    }
    if (!key_in(key, setup_keys) && !key_in(key, other_keys)) {
      char m[64];
      snprintf(m, sizeof m, "unknown key \"%s\"", key);
      cat_error(base, lineno, m);
      continue;
    }
    item *ni = realloc(cur->it, (cur->nit + 1) * sizeof *ni);
    if (ni == NULL) {
      exit(1);
    }
    cur->it = ni;
    item *x = &cur->it[cur->nit++];
    snprintf(x->key, sizeof x->key, "%s", key);
    x->arg = xstrdup(arg);
    x->cond = cond;
    x->line = lineno;
  }
  free(line);
  fclose(fp);
}

static int cmp_str(const void *a, const void *b) {
  return strcmp(*(char *const *)a, *(char *const *)b);
}

static void load_catalogue(const char *dir) {
  DIR *d = opendir(dir);
  if (d == NULL) {
    cat_error(dir, 0, "cannot open the catalogue directory");
    return;
  }
  char **names = NULL;
  size_t n = 0;
  struct dirent *e;
  while ((e = readdir(d)) != NULL) {
    size_t l = strlen(e->d_name);
    if (l > 6 && strcmp(e->d_name + l - 6, ".cases") == 0) {
      char **nn = realloc(names, (n + 1) * sizeof *names);
      if (nn == NULL) {
        exit(1);
      }
      names = nn;
      names[n++] = xstrdup(e->d_name);
    }
  }
  closedir(d);
  qsort(names, n, sizeof *names, cmp_str);
  for (size_t i = 0; i < n; ++i) {
    char path[2048];
    snprintf(path, sizeof path, "%s/%s", dir, names[i]);
    parse_catalogue(path, names[i]); /* names[i] is kept: the cases point to it */
  }
  free(names);
}

/* ---- text decoding: escapes and placeholders ------------------------------- */

static const char *case_dir; /* the worker's case directory (absolute) */

/* Decode s[0..n) into out: \n \t \r \0 \\ \s (blank) \' \" \{ \} \xHH escapes,
 * {dir} (the case directory), {src} (tests/catalogue in the source tree) and {rep:N:TEXT} (TEXT,
 * itself decoded, N times). 0 on success; -1 with a message in err. */
static int decode_n(const char *s, size_t n, buf *out, char *err, size_t errn) {
  for (size_t i = 0; i < n; ++i) {
    char c = s[i];
    if (c == '\\') {
      if (i + 1 >= n) {
        snprintf(err, errn, "a backslash at the end");
        return -1;
      }
      char e = s[++i], v;
      switch (e) {
        case 'n':
          v = '\n';
          break;
        case 't':
          v = '\t';
          break;
        case 'r':
          v = '\r';
          break;
        case '0':
          v = '\0';
          break;
        case 's':
          v = ' ';
          break;
        case '\\':
        case '\'':
        case '"':
        case '{':
        case '}':
          v = e;
          break;
        case 'x': {
          unsigned x = 0;
          int k;
          for (k = 0; k < 2 && i + 1 < n; ++k) {
            char h = s[i + 1];
            unsigned d = h >= '0' && h <= '9'   ? (unsigned)(h - '0')
                         : h >= 'a' && h <= 'f' ? (unsigned)(h - 'a' + 10)
                         : h >= 'A' && h <= 'F' ? (unsigned)(h - 'A' + 10)
                                                : 16u;
            if (d == 16u) {
              break;
            }
            x = x * 16u + d;
            ++i;
          }
          if (k != 2) {
            snprintf(err, errn, "\\x needs two hex digits");
            return -1;
          }
          v = (char)x;
          break;
        }
        default:
          snprintf(err, errn, "unknown escape \\%c", e);
          return -1;
      }
      buf_add(out, &v, 1);
    } else if (c == '{' && n - i >= 5 && strncmp(s + i, "{dir}", 5) == 0) {
      buf_adds(out, case_dir);
      i += 4;
    } else if (c == '{' && n - i >= 5 && strncmp(s + i, "{src}", 5) == 0) {
      buf_adds(out, WR_SOURCE_DIR "/tests/catalogue");
      i += 4;
    } else if (c == '{' && n - i >= 5 && strncmp(s + i, "{rep:", 5) == 0) {
      size_t j = i + 5;
      unsigned long count = 0;
      while (j < n && s[j] >= '0' && s[j] <= '9') {
        count = count * 10u + (unsigned long)(s[j++] - '0');
      }
      if (j >= n || s[j] != ':' || count > MAX_DECODED) {
        snprintf(err, errn, "{rep:N:TEXT} needs a count and a colon");
        return -1;
      }
      size_t start = ++j;
      int depth = 1;
      for (; j < n; ++j) {
        if (s[j] == '\\') {
          ++j;
        } else if (s[j] == '{') {
          depth++;
        } else if (s[j] == '}' && --depth == 0) {
          break;
        }
      }
      if (j >= n) {
        snprintf(err, errn, "{rep: without its closing brace");
        return -1;
      }
      buf inner = {0};
      if (decode_n(s + start, j - start, &inner, err, errn) != 0) {
        free(inner.p);
        return -1;
      }
      if (inner.n * count > MAX_DECODED) {
        free(inner.p);
        snprintf(err, errn, "{rep:} expands beyond %d bytes", MAX_DECODED);
        return -1;
      }
      for (unsigned long k = 0; k < count; ++k) {
        buf_add(out, inner.p ? inner.p : "", inner.n);
      }
      free(inner.p);
      i = j;
    } else {
      buf_add(out, &c, 1);
    }
  }
  return 0;
}

static int decode(const char *s, buf *out, char *err, size_t errn) {
  out->n = 0;
  buf_add(out, "", 0);
  return decode_n(s, strlen(s), out, err, errn);
}

/* Split into words on blanks; '...' and "..." group (quotes removed, escapes
 * kept for decode).  Each word decoded.  Returns the count, -1 on error. */
static int split_words(const char *s, char ***words, char *err, size_t errn) {
  *words = NULL;
  int n = 0;
  const char *p = s;
  for (;;) {
    while (*p == ' ' || *p == '\t') {
      ++p;
    }
    if (*p == '\0') {
      break;
    }
    buf raw = {0};
    buf_add(&raw, "", 0);
    char q = 0;
    for (; *p && (q || (*p != ' ' && *p != '\t')); ++p) {
      if (q && *p == q) {
        q = 0;
      } else if (!q && (*p == '\'' || *p == '"')) {
        q = *p;
      } else if (*p == '\\' && p[1]) {
        buf_add(&raw, p, 2);
        ++p;
      } else {
        buf_add(&raw, p, 1);
      }
    }
    if (q) {
      free(raw.p);
      snprintf(err, errn, "unclosed quote");
      return -1;
    }
    buf dec = {0};
    if (decode(raw.p, &dec, err, errn) != 0) {
      free(raw.p);
      free(dec.p);
      return -1;
    }
    free(raw.p);
    char **nw = realloc(*words, (size_t)(n + 2) * sizeof *nw);
    if (nw == NULL) {
      exit(1);
    }
    *words = nw;
    (*words)[n++] = dec.p;
    (*words)[n] = NULL;
  }
  return n;
}

static void free_words(char **w) {
  for (size_t i = 0; w && w[i]; ++i) {
    free(w[i]);
  }
  free(w);
}

/* "NAME REST": the first word (decoded) and the raw rest of the line. */
static int name_and_rest(const char *arg, buf *name, const char **rest, char *err, size_t errn) {
  size_t l = strcspn(arg, " \t");
  char *w = malloc(l + 1);
  if (w == NULL) {
    exit(1);
  }
  memcpy(w, arg, l);
  w[l] = '\0';
  int r = decode(w, name, err, errn);
  free(w);
  *rest = arg + l;
  while (**rest == ' ' || **rest == '\t') {
    ++*rest;
  }
  if (r == 0 && name->n == 0) {
    snprintf(err, errn, "a name is needed");
    r = -1;
  }
  return r;
}

/* ---- files: snapshot of a case directory ----------------------------------- */

typedef struct entry {
  char *path; /* relative to the case directory */
  mode_t type;
  off_t size;
  uint64_t hash;
  char *link;
} entry;

typedef struct snap {
  entry *e;
  size_t n;
} snap;

static snap *walk_target;
static size_t walk_prefix;

static uint64_t hash_file(const char *path) {
  uint64_t h = 1469598103934665603ull; /* FNV-1a */
  int fd = open(path, O_RDONLY | O_NONBLOCK);
  if (fd < 0) {
    return 0;
  }
  char b[65536];
  ssize_t r;
  while ((r = read(fd, b, sizeof b)) > 0) {
    for (ssize_t i = 0; i < r; ++i) {
      h = (h ^ (unsigned char)b[i]) * 1099511628211ull;
    }
  }
  close(fd);
  return h;
}

static int walk_cb(const char *fpath, const struct stat *sb, int flag, struct FTW *ftw) {
  (void)flag;
  if (ftw->level == 0) {
    return 0;
  }
  entry *ne = realloc(walk_target->e, (walk_target->n + 1) * sizeof *ne);
  if (ne == NULL) {
    exit(1);
  }
  walk_target->e = ne;
  entry *x = &walk_target->e[walk_target->n++];
  memset(x, 0, sizeof *x);
  x->path = xstrdup(fpath + walk_prefix);
  x->type = sb->st_mode & S_IFMT;
  x->size = sb->st_size;
  if (S_ISREG(sb->st_mode)) {
    x->hash = hash_file(fpath);
  } else if (S_ISLNK(sb->st_mode)) {
    char t[4096];
    ssize_t l = readlink(fpath, t, sizeof t - 1);
    t[l > 0 ? l : 0] = '\0';
    x->link = xstrdup(t);
  }
  return 0;
}

static void take_snap(const char *dir, snap *s) {
  s->e = NULL;
  s->n = 0;
  walk_target = s;
  walk_prefix = strlen(dir) + 1;
  nftw(dir, walk_cb, 32, FTW_PHYS);
}

static const entry *snap_find(const snap *s, const char *path) {
  for (size_t i = 0; i < s->n; ++i) {
    if (strcmp(s->e[i].path, path) == 0) {
      return &s->e[i];
    }
  }
  return NULL;
}

static const char *type_name(mode_t t) {
  return t == S_IFREG    ? "a regular file"
         : t == S_IFDIR  ? "a directory"
         : t == S_IFLNK  ? "a symlink"
         : t == S_IFIFO  ? "a FIFO"
         : t == S_IFCHR  ? "a character device"
         : t == S_IFSOCK ? "a socket"
                         : "something else";
}

/* A path for a report: long ones elided in the middle. */
static const char *short_path(const char *p, char *out, size_t n) {
  size_t l = strlen(p), keep = n > 8 ? (n - 6) / 2 : 1;
  if (l < n) {
    return p;
  }
  snprintf(out, n, "%.*s ... %s", (int)keep, p, p + l - keep);
  return out;
}

static int rm_cb(const char *fpath, const struct stat *sb, int flag, struct FTW *ftw) {
  (void)sb;
  (void)ftw;
  if (flag == FTW_DP) {
    rmdir(fpath);
  } else {
    unlink(fpath);
  }
  return 0;
}

static int chmod_cb(const char *fpath, const struct stat *sb, int flag, struct FTW *ftw) {
  (void)ftw;
  if (flag == FTW_D && S_ISDIR(sb->st_mode)) {
    chmod(fpath, 0700);
  }
  return 0;
}

static void remove_tree(const char *dir) {
  nftw(dir, chmod_cb, 32, FTW_PHYS);
  nftw(dir, rm_cb, 32, FTW_PHYS | FTW_DEPTH);
}

static int read_file(const char *path, buf *out) {
  out->n = 0;
  buf_add(out, "", 0);
  int fd = open(path, O_RDONLY | O_NONBLOCK);
  if (fd < 0) {
    return -1;
  }
  struct stat st;
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    close(fd);
    return -1;
  }
  char b[65536];
  ssize_t r;
  while ((r = read(fd, b, sizeof b)) > 0) {
    buf_add(out, b, (size_t)r);
  }
  close(fd);
  return 0;
}

static int write_bytes(const char *path, const char *p, size_t n, int append) {
  int fd = open(path, O_WRONLY | O_CREAT | (append ? O_APPEND : O_TRUNC), 0644);
  if (fd < 0) {
    return -1;
  }
  size_t done = 0;
  while (done < n) {
    ssize_t w = write(fd, p + done, n - done);
    if (w <= 0) {
      close(fd);
      return -1;
    }
    done += (size_t)w;
  }
  return close(fd);
}

static int mkdir_p(const char *path) {
  char *b = xstrdup(path);
  for (char *p = b + 1; *p; ++p) {
    if (*p == '/') {
      *p = '\0';
      mkdir(b, 0755);
      *p = '/';
    }
  }
  int r = mkdir(b, 0755) == 0 || errno == EEXIST ? 0 : -1;
  free(b);
  return r;
}

/* ---- running the command ------------------------------------------------------ */

static const char *bin;
static int sanitized; /* the binary is built with ASan */

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void sleep_us(long us) {
  struct timespec ts = {0, us * 1000L};
  nanosleep(&ts, NULL);
}

typedef struct run_spec {
  char **argv; /* without the binary */
  char **env;  /* NAME=VALUE */
  const char *out, *err;
  double timeout;
  long limit_mb; /* RLIMIT_AS, 0: none */
  int sig;       /* signal to send, 0: none */
  double sig_at;
  int sig_group;
  const char *sig_after; /* the countdown starts when this path exists (NULL: at the start) */
  const char *feed_path; /* FIFO fed by a writer process */
  const char *feed_data;
  size_t feed_len;
} run_spec;

typedef struct run_result {
  int exited, code, signaled, termsig, timed_out;
  double elapsed, after_signal; /* seconds; after_signal: from the signal to the exit */
} run_result;

/* Has process pid installed a handler for sig (Linux: SigCgt in /proc/PID/status)? */
static int catches(pid_t pid, int sig) {
  char path[64], line[256];
  snprintf(path, sizeof path, "/proc/%ld/status", (long)pid);
  FILE *fp = fopen(path, "r");
  int yes = 0;
  while (fp && fgets(line, sizeof line, fp)) {
    if (strncmp(line, "SigCgt:", 7) == 0) {
      unsigned long long mask = strtoull(line + 7, NULL, 16);
      yes = (int)((mask >> (sig - 1)) & 1ull);
    }
  }
  if (fp) {
    fclose(fp);
  }
  return yes;
}

static pid_t start_feeder(const run_spec *rs) {
  pid_t f = fork();
  if (f == 0) {
    signal(SIGPIPE, SIG_IGN);
    int fd = open(rs->feed_path, O_WRONLY);
    if (fd >= 0) {
      size_t done = 0;
      while (done < rs->feed_len) {
        ssize_t w = write(fd, rs->feed_data + done, rs->feed_len - done);
        if (w <= 0) {
          break;
        }
        done += (size_t)w;
      }
      close(fd);
    }
    _exit(0);
  }
  return f;
}

static void run_command(const run_spec *rs, run_result *rr) {
  memset(rr, 0, sizeof *rr);
  rr->after_signal = -1.0;
  size_t na = 0;
  while (rs->argv[na]) {
    ++na;
  }
  char **argv = calloc(na + 2, sizeof *argv);
  if (argv == NULL) {
    exit(1);
  }
  argv[0] = (char *)bin;
  memcpy(argv + 1, rs->argv, na * sizeof *argv);
  fflush(stdout);
  pid_t feeder = rs->feed_path ? start_feeder(rs) : -1;
  double t0 = now_s();
  pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    if (chdir(case_dir) != 0) {
      _exit(125);
    }
    setenv("TMPDIR", case_dir, 1);
    for (size_t i = 0; rs->env && rs->env[i]; ++i) {
      putenv(rs->env[i]);
    }
    int in = open("/dev/null", O_RDONLY);
    int o = open(rs->out, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int e = open(rs->err, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || o < 0 || e < 0 || dup2(in, 0) < 0 || dup2(o, 1) < 0 || dup2(e, 2) < 0) {
      _exit(125);
    }
    struct rlimit rl = {0, 0};
    setrlimit(RLIMIT_CORE, &rl);
    rl.rlim_cur = rl.rlim_max = (rlim_t)FILE_SIZE_LIMIT_MB << 20;
    setrlimit(RLIMIT_FSIZE, &rl);
    if (rs->limit_mb > 0) {
      rl.rlim_cur = rl.rlim_max = (rlim_t)rs->limit_mb << 20;
      setrlimit(RLIMIT_AS, &rl);
    }
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    signal(SIGPIPE, SIG_DFL);
    execv(bin, argv);
    _exit(127);
  }
  free(argv);
  if (pid < 0) {
    rr->exited = 1;
    rr->code = 126;
    return;
  }
  setpgid(pid, pid); /* both sides, so that the group exists before any kill */
  double t_sig = -1.0, t_ref = -1.0;
  siginfo_t si;
  for (;;) {
    memset(&si, 0, sizeof si);
    if (waitid(P_PID, (id_t)pid, &si, WEXITED | WNOHANG | WNOWAIT) == 0 && si.si_pid == pid) {
      break;
    }
    double t = now_s() - t0;
    /* The countdown starts when the path appears, or else when the command
     * catches the signal (not before: a slow start, e.g. under a sanitizer,
     * would be killed by the default action), at the latest after a while. */
    if (rs->sig && t_ref < 0.0 &&
        (rs->sig_after ? access(rs->sig_after, F_OK) == 0
                       : catches(pid, rs->sig) || t > HANDLER_WAIT_S)) {
      t_ref = now_s();
    }
    if (rs->sig && t_sig < 0.0 && t_ref >= 0.0 && now_s() - t_ref >= rs->sig_at) {
      kill(rs->sig_group ? -pid : pid, rs->sig);
      t_sig = now_s();
    }
    if (t > rs->timeout) {
      rr->timed_out = 1;
      kill(-pid, SIGKILL);
      break;
    }
    sleep_us(POLL_US);
  }
  double t_end = now_s();
  /* the command has ended (not yet reaped): end what it left in its group */
  kill(-pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  if (feeder > 0) {
    kill(feeder, SIGKILL);
    waitpid(feeder, NULL, 0);
  }
  rr->elapsed = t_end - t0;
  if (t_sig >= 0.0) {
    rr->after_signal = t_end - t_sig;
  }
  if (!rr->timed_out && WIFEXITED(status)) {
    rr->exited = 1;
    rr->code = WEXITSTATUS(status);
  } else if (!rr->timed_out && WIFSIGNALED(status)) {
    rr->signaled = 1;
    rr->termsig = WTERMSIG(status);
  }
}

/* ---- one case ------------------------------------------------------------------ */

typedef struct outcome {
  int skipped, failed;
  buf why; /* what failed (or why skipped) */
} outcome;

static void PRINTF_LIKE failf(outcome *o, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  o->failed = 1;
  buf_adds(&o->why, "    ");
  buf_vprintf(&o->why, fmt, ap);
  buf_adds(&o->why, "\n");
  va_end(ap);
}

static int parse_codes(const char *s, unsigned char set[256]) {
  memset(set, 0, 256);
  int any = 0;
  while (*s) {
    char *end;
    long c = strtol(s, &end, 10);
    if (end == s || c < 0 || c > 255) {
      return -1;
    }
    set[c] = 1;
    any = 1;
    s = end;
    if (*s == '|') {
      ++s;
    } else if (*s != '\0') {
      return -1;
    }
  }
  return any ? 0 : -1;
}

static const char *sig_name(int s) {
  return s == SIGINT    ? "INT"
         : s == SIGTERM ? "TERM"
         : s == SIGKILL ? "KILL"
         : s == SIGSEGV ? "SEGV"
         : s == SIGABRT ? "ABRT"
         : s == SIGBUS  ? "BUS"
         : s == SIGFPE  ? "FPE"
         : s == SIGXFSZ ? "XFSZ"
         : s == SIGPIPE ? "PIPE"
                        : "?";
}

/* The line-wise edits (affine, lines, swap, delete, insert) of text into out. */
static int edit_lines(const buf *text, char **w, buf *out, char *err, size_t errn) {
  const char *op = w[0];
  double a[6] = {1, 0, 0, 0, 1, 0};
  long l1 = w[1] ? strtol(w[1], NULL, 10) : 0, l2 = w[1] && w[2] ? strtol(w[2], NULL, 10) : 0;
  int affine = strcmp(op, "affine") == 0;
  for (int k = 0; affine && k < 6; ++k) {
    if (!w[k + 1]) {
      snprintf(err, errn, "edit affine needs 6 numbers");
      return -1;
    }
    a[k] = strtod(w[k + 1], NULL);
  }
  /* the lines, each NUL-terminated in a copy */
  buf copy = {0};
  buf_add(&copy, text->p, text->n);
  char **ln = NULL;
  size_t nl = 0;
  for (char *p = copy.p; p && *p;) {
    char *e = strchr(p, '\n');
    char **nn = realloc(ln, (nl + 1) * sizeof *ln);
    if (nn == NULL) {
      exit(1);
    }
    ln = nn;
    ln[nl++] = p;
    if (e) {
      *e = '\0';
    }
    p = e ? e + 1 : NULL;
  }
  for (size_t i = 0; i < nl; ++i) {
    long no = (long)i + 1;
    if ((strcmp(op, "lines") == 0 && (no < l1 || no > l2)) ||
        (strcmp(op, "delete") == 0 && no == l1)) {
      continue;
    }
    if (strcmp(op, "insert") == 0 && no == l1) {
      for (int k = 2; w[k]; ++k) {
        buf_adds(out, w[k]);
        buf_adds(out, w[k + 1] ? " " : "");
      }
      buf_adds(out, "\n");
    }
    const char *src = ln[i];
    if (strcmp(op, "swap") == 0 && (no == l1 || no == l2) && l1 >= 1 && l2 >= 1 &&
        (size_t)l1 <= nl && (size_t)l2 <= nl) {
      src = ln[(no == l1 ? l2 : l1) - 1];
    }
    double y, z;
    char tail[8];
    if (affine && sscanf(src, "%lf %lf%7s", &y, &z, tail) == 2) {
      buf_printf(out, "%.10g %.10g\n", a[0] * y + a[1] * z + a[2], a[3] * y + a[4] * z + a[5]);
    } else {
      buf_adds(out, src);
      buf_adds(out, "\n");
    }
  }
  free(ln);
  free(copy.p);
  return 0;
}

/* Apply an "edit NAME OP ARGS" to a text file (no NUL bytes). */
static int edit_file(const char *path, char **w, char *err, size_t errn) {
  buf text = {0}, out = {0};
  if (read_file(path, &text) != 0) {
    snprintf(err, errn, "edit: cannot read %s", path);
    return -1;
  }
  buf_add(&out, "", 0);
  const char *op = w[0];
  int rc = 0;
  if (strcmp(op, "truncate") == 0 && w[1]) {
    size_t n = (size_t)strtoul(w[1], NULL, 10);
    buf_add(&out, text.p, n < text.n ? n : text.n);
  } else if (strcmp(op, "subst") == 0 && w[1] && w[2]) {
    const char *p = text.p, *hit;
    size_t ol = strlen(w[1]);
    int found = 0;
    while (ol > 0 && (hit = strstr(p, w[1])) != NULL) {
      buf_add(&out, p, (size_t)(hit - p));
      buf_adds(&out, w[2]);
      p = hit + ol;
      found = 1;
    }
    buf_adds(&out, p);
    if (!found) {
      snprintf(err, errn, "edit subst: \"%s\" not found", w[1]);
      rc = -1;
    }
  } else if (strcmp(op, "affine") == 0 || strcmp(op, "lines") == 0 || strcmp(op, "swap") == 0 ||
             strcmp(op, "delete") == 0 || strcmp(op, "insert") == 0) {
    rc = edit_lines(&text, w, &out, err, errn);
  } else {
    snprintf(err, errn, "edit: unknown operation \"%s\"", op);
    rc = -1;
  }
  if (rc == 0 && write_bytes(path, out.p, out.n, 0) != 0) {
    snprintf(err, errn, "edit: cannot write %s", path);
    rc = -1;
  }
  free(text.p);
  free(out.p);
  return rc;
}

static int is_root(void) {
  return geteuid() == 0;
}

/* "setup ARGS": wheelrail ARGS in the case directory, which must exit 0. */
static int setup_command(const char *arg, const char *logbase, char *err, size_t errn) {
  char **w;
  if (split_words(arg, &w, err, errn) < 0) {
    return -1;
  }
  char o1[2100], e1[2100];
  snprintf(o1, sizeof o1, "%s.setup.out", logbase);
  snprintf(e1, sizeof e1, "%s.setup.err", logbase);
  run_spec rs;
  memset(&rs, 0, sizeof rs);
  rs.argv = w ? w : calloc(1, sizeof *w);
  rs.out = o1;
  rs.err = e1;
  rs.timeout = DEFAULT_TIMEOUT_S;
  run_result rr;
  run_command(&rs, &rr);
  free_words(rs.argv);
  if (!rr.exited || rr.code != 0) {
    snprintf(err, errn, "setup \"%s\" did not exit 0", arg);
    return -1;
  }
  return 0;
}

/* "fill NAME SIZE TEXT": SIZE bytes of TEXT repeated. */
static int setup_fill(const char *name, const char *rest, char *err, size_t errn) {
  char *end;
  unsigned long size = strtoul(rest, &end, 10);
  buf text = {0};
  if (decode(end, &text, err, errn) != 0) {
    free(text.p);
    return -1;
  }
  const char *t = text.p;
  size_t tn = text.n;
  while (tn && *t == ' ') { /* the blank after the size */
    ++t;
    --tn;
  }
  int r = 0;
  if (tn == 0 || size > (unsigned long)FILE_SIZE_LIMIT_MB << 20) {
    snprintf(err, errn, "fill NAME SIZE TEXT (SIZE at most %d MB)", FILE_SIZE_LIMIT_MB);
    r = -1;
  } else {
    char chunk[65536];
    size_t cn = 0;
    while (cn + tn <= sizeof chunk) {
      memcpy(chunk + cn, t, tn);
      cn += tn;
    }
    int fd = open(name, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    for (size_t left = size; fd >= 0 && left > 0 && r == 0;) {
      size_t k = left < cn ? left : cn;
      r = write(fd, chunk, k) == (ssize_t)k ? 0 : -1;
      left -= k;
    }
    if (fd < 0 || close(fd) != 0) {
      r = -1;
    }
  }
  free(text.p);
  return r;
}

/* One setup item on NAME (already decoded) with the rest of its line.
 * 0 ok, 1 skip, -1 error (message in err, else errno). */
static int setup_item(const item *x, const char *name, const char *rest, char *err, size_t errn) {
  const char *k = x->key;
  if (strcmp(k, "mkdir") == 0) {
    return mkdir_p(name);
  }
  if (strcmp(k, "fifo") == 0) {
    return mkfifo(name, 0644);
  }
  if (strcmp(k, "chmod") == 0) {
    return chmod(name, (mode_t)strtoul(rest, NULL, 8));
  }
  if (strcmp(k, "chardev") == 0) {
    unsigned ma = 0, mi = 0;
    if (sscanf(rest, "%u %u", &ma, &mi) != 2) {
      snprintf(err, errn, "chardev NAME MAJOR MINOR");
      return -1;
    }
    return mknod(name, S_IFCHR | 0666, makedev(ma, mi)) == 0 ? 0 : 1;
  }
  if (strcmp(k, "fill") == 0) {
    return setup_fill(name, rest, err, errn);
  }
  if (strcmp(k, "edit") == 0) {
    char **w;
    int n = split_words(rest, &w, err, errn), r = -1;
    if (n <= 0) {
      snprintf(err, errn, "edit NAME OP ...");
    } else {
      r = edit_file(name, w, err, errn);
    }
    free_words(n >= 0 ? w : NULL);
    return r;
  }
  buf text = {0};
  int r = decode(rest, &text, err, errn);
  if (r == 0 && strcmp(k, "symlink") == 0) {
    r = symlink(text.p, name);
  } else if (r == 0 && strcmp(k, "copy") == 0) {
    buf data = {0};
    r = read_file(text.p, &data) == 0 ? write_bytes(name, data.p, data.n, 0) : -1;
    free(data.p);
  } else if (r == 0) { /* file, append, exec */
    r = write_bytes(name, text.p, text.n, strcmp(k, "append") == 0);
    if (r == 0 && strcmp(k, "exec") == 0) {
      r = chmod(name, 0755);
    }
  }
  free(text.p);
  return r;
}

/* The setup keys, in order.  0 ok, 1 skip (message in o), -1 error. */
static int do_setup(const wcase *c, outcome *o, const char *logbase) {
  char err[512];
  for (size_t i = 0; i < c->nit; ++i) {
    const item *x = &c->it[i];
    if (!key_in(x->key, setup_keys)) {
      continue;
    }
    buf name = {0};
    const char *rest;
    err[0] = '\0';
    errno = 0;
    int r = strcmp(x->key, "setup") == 0 ? setup_command(x->arg, logbase, err, sizeof err)
            : name_and_rest(x->arg, &name, &rest, err, sizeof err) != 0
                ? -1
                : setup_item(x, name.p, rest, err, sizeof err);
    free(name.p);
    if (r > 0) {
      buf_printf(&o->why, "    skipped: cannot make a character device (not root?)\n");
      return 1;
    }
    if (r != 0) {
      failf(o, "setup failed at %s:%d (%s %s): %s", c->file, x->line, x->key, x->arg,
            err[0] ? err : strerror(errno));
      return -1;
    }
  }
  return 0;
}

static int needs_met(const wcase *c, outcome *o) {
  for (size_t i = 0; i < c->nit; ++i) {
    const item *x = &c->it[i];
    const char *why = NULL;
    if (strcmp(x->key, "limit-mem") == 0 && sanitized) {
      why = "a memory limit cannot be set on a sanitizer build";
    } else if (strcmp(x->key, "needs") == 0) {
      if (strcmp(x->arg, "root") == 0 && !is_root()) {
        why = "needs root";
      } else if (strcmp(x->arg, "nonroot") == 0 && is_root()) {
        why = "needs a user other than root (root ignores permissions)";
      } else if (strcmp(x->arg, "sanitizer") == 0 && !sanitized) {
        why = "needs a sanitizer build";
      } else if (strcmp(x->arg, "nosanitizer") == 0 && sanitized) {
        why = "not on a sanitizer build";
      }
    }
    if (why) {
      buf_printf(&o->why, "    skipped: %s\n", why);
      return 0;
    }
  }
  return 1;
}

static int file_lines(const buf *b) {
  int n = 0;
  for (size_t i = 0; i < b->n; ++i) {
    n += b->p[i] == '\n';
  }
  return n;
}

static int applies(const item *x, const run_result *rr) {
  return x->cond < 0 || (rr->exited && rr->code == x->cond);
}

/* Does path match an allowed pattern (creates/may), or is it a directory on
 * the way to one? */
static int allowed(const wcase *c, const run_result *rr, const char *path, mode_t type) {
  char err[256];
  size_t pl = strlen(path);
  for (size_t i = 0; i < c->nit; ++i) {
    const item *x = &c->it[i];
    if ((strcmp(x->key, "creates") != 0 && strcmp(x->key, "may") != 0 &&
         strcmp(x->key, "changes") != 0) ||
        !applies(x, rr)) {
      continue;
    }
    buf pat = {0};
    if (decode(x->arg, &pat, err, sizeof err) != 0) {
      free(pat.p);
      continue;
    }
    int ok = fnmatch(pat.p, path, 0) == 0 ||
             (type == S_IFDIR && strncmp(pat.p, path, pl) == 0 && pat.p[pl] == '/');
    free(pat.p);
    if (ok) {
      return 1;
    }
  }
  return 0;
}

static void check_files(const wcase *c, const run_result *rr, const snap *before, const snap *after,
                        outcome *o) {
  char err[256], sp[160];
  for (size_t i = 0; i < after->n; ++i) {
    const entry *a = &after->e[i];
    const char *base = strrchr(a->path, '/');
    if (strstr(base ? base : a->path, ".tmp.") != NULL) {
      failf(o, "temporary left behind: %s", short_path(a->path, sp, sizeof sp));
      continue;
    }
    const entry *b = snap_find(before, a->path);
    if (b == NULL) {
      if (!allowed(c, rr, a->path, a->type)) {
        failf(o, "left behind: %s (%s)", short_path(a->path, sp, sizeof sp), type_name(a->type));
      }
      continue;
    }
    int may_change = 0;
    for (size_t k = 0; k < c->nit; ++k) {
      buf pat = {0};
      if (strcmp(c->it[k].key, "changes") == 0 && applies(&c->it[k], rr) &&
          decode(c->it[k].arg, &pat, err, sizeof err) == 0 && fnmatch(pat.p, a->path, 0) == 0) {
        may_change = 1;
      }
      free(pat.p);
    }
    if (a->type != b->type) {
      failf(o, "%s was %s, is now %s", a->path, type_name(b->type), type_name(a->type));
    } else if (a->type == S_IFLNK && strcmp(a->link, b->link) != 0) {
      failf(o, "symlink %s pointed to %s, now to %s", a->path, b->link, a->link);
    } else if (!may_change && a->type == S_IFREG && (a->hash != b->hash || a->size != b->size)) {
      failf(o, "%s was changed (%ld -> %ld bytes)", a->path, (long)b->size, (long)a->size);
    }
  }
  for (size_t i = 0; i < before->n; ++i) {
    if (snap_find(after, before->e[i].path) == NULL) {
      failf(o, "%s (%s) was removed", before->e[i].path, type_name(before->e[i].type));
    }
  }
}

static int contains_any(const buf *hay, const char *alts) {
  /* alternatives separated by " || " */
  const char *p = alts;
  for (;;) {
    const char *sep = strstr(p, " || ");
    size_t l = sep ? (size_t)(sep - p) : strlen(p);
    if (l == 0) {
      return 1;
    }
    for (size_t i = 0; i + l <= hay->n; ++i) {
      if (memcmp(hay->p + i, p, l) == 0) {
        return 1;
      }
    }
    if (!sep) {
      return 0;
    }
    p = sep + 4;
  }
}

/* What a case expects of the run, besides its items. */
typedef struct expect {
  unsigned char codes[256]; /* the allowed exit codes */
  double within;            /* seconds from the signal to the exit */
} expect;

/* The "signal INT|TERM AT [WITHIN] [group] [after PATH]" item into rs and ex. */
static int read_signal(const char *arg, run_spec *rs, expect *ex) {
  char err[256], **w;
  int k = split_words(arg, &w, err, sizeof err), bad = k < 2;
  if (!bad) {
    rs->sig = strcmp(w[0], "INT") == 0 ? SIGINT : strcmp(w[0], "TERM") == 0 ? SIGTERM : 0;
    rs->sig_at = strtod(w[1], NULL);
    bad = rs->sig == 0;
    for (int j = 2; j < k; ++j) {
      if (strcmp(w[j], "group") == 0) {
        rs->sig_group = 1;
      } else if (strcmp(w[j], "after") == 0 && j + 1 < k) {
        rs->sig_after = xstrdup(w[++j]);
      } else {
        char *end;
        ex->within = strtod(w[j], &end);
        bad |= *end != '\0';
      }
    }
  }
  free_words(k >= 0 ? w : NULL);
  return bad ? -1 : 0;
}

/* The run's parameters and expectations from the case's items; -1 (a failure
 * in o) when the case is malformed. */
static int read_spec(const wcase *c, run_spec *rs, expect *ex, outcome *o) {
  char err[512];
  int have_run = 0, have_exit = 0;
  size_t nenv = 0;
  char **env = calloc(c->nit + 1, sizeof *env);
  rs->env = env;
  ex->within = DEFAULT_SIGNAL_WITHIN_S;
  rs->timeout = DEFAULT_TIMEOUT_S;
  for (size_t i = 0; i < c->nit; ++i) {
    const item *x = &c->it[i];
    const char *bad = NULL;
    err[0] = '\0';
    if (strcmp(x->key, "run") == 0) {
      if (split_words(x->arg, &rs->argv, err, sizeof err) < 0) {
        bad = "run ARGS";
      } else if (rs->argv == NULL) { /* "run" alone: the command without arguments */
        rs->argv = calloc(1, sizeof *rs->argv);
      }
      have_run = 1;
    } else if (strcmp(x->key, "exit") == 0) {
      bad = parse_codes(x->arg, ex->codes) != 0 ? "exit CODE|CODE..." : NULL;
      have_exit = 1;
    } else if (strcmp(x->key, "timeout") == 0) {
      rs->timeout = strtod(x->arg, NULL);
    } else if (strcmp(x->key, "limit-mem") == 0) {
      rs->limit_mb = strtol(x->arg, NULL, 10);
    } else if (strcmp(x->key, "env") == 0) {
      buf e = {0};
      if (decode(x->arg, &e, err, sizeof err) != 0 || strchr(e.p, '=') == NULL) {
        bad = "env NAME=VALUE";
      }
      env[nenv++] = e.p;
    } else if (strcmp(x->key, "feed") == 0) {
      buf name = {0}, feed = {0};
      const char *rest;
      if (name_and_rest(x->arg, &name, &rest, err, sizeof err) != 0 ||
          decode(rest, &feed, err, sizeof err) != 0) {
        bad = "feed FIFO TEXT";
      }
      rs->feed_path = name.p;
      rs->feed_data = feed.p;
      rs->feed_len = feed.n;
    } else if (strcmp(x->key, "signal") == 0 && read_signal(x->arg, rs, ex) != 0) {
      bad = "signal INT|TERM AT [WITHIN] [group] [after PATH]";
    }
    if (bad) {
      failf(o, "catalogue %s:%d: %s %s", c->file, x->line, bad, err);
      return -1;
    }
  }
  if (!have_run || !have_exit) {
    failf(o, "catalogue %s:%d: a case needs run and exit", c->file, c->line);
    return -1;
  }
  return 0;
}

/* The checks every case makes: exit code, hang, crash, signal timing, no
 * sanitizer report or traceback. */
static void check_run(const run_spec *rs, const run_result *rr, const expect *ex, const buf *so,
                      const buf *se, outcome *o) {
  buf exp = {0};
  for (int k = 0; k < 256; ++k) {
    if (ex->codes[k]) {
      buf_printf(&exp, "%s%d", exp.n ? "|" : "", k);
    }
  }
  if (rr->timed_out) {
    failf(o, "exit: expected %s, got a hang (killed after %.0f s)", exp.p, rs->timeout);
  } else if (rr->signaled) {
    failf(o, "exit: expected %s, got killed by signal %d (SIG%s)", exp.p, rr->termsig,
          sig_name(rr->termsig));
  } else if (!ex->codes[rr->code]) {
    failf(o, "exit: expected %s, got %d", exp.p, rr->code);
  }
  free(exp.p);
  /* A command that ended before the signal is judged by its exit code alone. */
  double within = ex->within * (sanitized ? SANITIZER_SLOWDOWN : 1.0);
  if (rs->sig && !rr->timed_out && rr->after_signal > within) {
    failf(o, "took %.2f s after SIG%s (at most %.2f s)", rr->after_signal, sig_name(rs->sig),
          within);
  }
  static const char *const never[] = {"AddressSanitizer", "LeakSanitizer",
                                      "runtime error:", "Traceback (most recent call last)", NULL};
  for (size_t k = 0; never[k]; ++k) {
    if (contains_any(se, never[k]) || contains_any(so, never[k])) {
      failf(o, "the output has \"%s\"", never[k]);
    }
  }
}

/* "has/lacks TEXT" of a failed text check. */
static void fail_text(outcome *o, const char *where, int has, const buf *t) {
  buf q = {0};
  quote_bytes(&q, t->p, t->n, 200);
  failf(o, "%s %s \"%s\"", where, has ? "has" : "lacks", q.p);
  free(q.p);
}

/* grep, nogrep, lines PATH TEXT */
static void check_file_item(const wcase *c, const item *x, outcome *o) {
  char err[512];
  buf name = {0}, content = {0}, t = {0};
  const char *rest;
  if (name_and_rest(x->arg, &name, &rest, err, sizeof err) != 0 ||
      decode(rest, &t, err, sizeof err) != 0) {
    failf(o, "catalogue %s:%d: %s", c->file, x->line, err);
  } else if (read_file(name.p, &content) != 0) {
    failf(o, "%s: cannot read %s", x->key, name.p);
  } else if (strcmp(x->key, "lines") == 0) {
    int want = atoi(t.p), got = file_lines(&content);
    if (got < want) {
      failf(o, "%s has %d lines, expected at least %d", name.p, got, want);
    }
  } else {
    int has = contains_any(&content, t.p);
    if (strcmp(x->key, "grep") == 0 ? !has : has) {
      fail_text(o, name.p, has, &t);
    }
  }
  free(name.p);
  free(content.p);
  free(t.p);
}

/* The case's own checks: msg, nomsg, out, creates, grep, nogrep, lines. */
static void check_items(const wcase *c, const run_result *rr, const buf *so, const buf *se,
                        outcome *o) {
  char err[512], sp[160];
  for (size_t i = 0; i < c->nit; ++i) {
    const item *x = &c->it[i];
    if (!applies(x, rr) || rr->timed_out || rr->signaled) {
      continue;
    }
    buf t = {0};
    int text =
        strcmp(x->key, "msg") == 0 || strcmp(x->key, "nomsg") == 0 || strcmp(x->key, "out") == 0;
    if ((text || strcmp(x->key, "creates") == 0) && decode(x->arg, &t, err, sizeof err) != 0) {
      failf(o, "catalogue %s:%d: %s", c->file, x->line, err);
    } else if (text) {
      int has = contains_any(strcmp(x->key, "out") == 0 ? so : se, t.p);
      if (strcmp(x->key, "nomsg") == 0 ? has : !has) {
        fail_text(o, strcmp(x->key, "out") == 0 ? "stdout" : "stderr", has, &t);
      }
    } else if (strcmp(x->key, "creates") == 0) {
      struct stat st;
      if (lstat(t.p, &st) != 0) {
        failf(o, "missing output %s", short_path(t.p, sp, sizeof sp));
      }
    } else if (strcmp(x->key, "grep") == 0 || strcmp(x->key, "nogrep") == 0 ||
               strcmp(x->key, "lines") == 0) {
      check_file_item(c, x, o);
    }
    free(t.p);
  }
}

static void run_case(const wcase *c, const char *root, outcome *o) {
  char dir[2048], logbase[2048], outp[2100], errp[2100];
  snprintf(dir, sizeof dir, "%s/c/%s", root, c->id);
  snprintf(logbase, sizeof logbase, "%s/log/%s", root, c->id);
  snprintf(outp, sizeof outp, "%s.out", logbase);
  snprintf(errp, sizeof errp, "%s.err", logbase);
  case_dir = dir;
  if (!needs_met(c, o)) {
    o->skipped = 1;
    return;
  }
  if (mkdir_p(dir) != 0 || chdir(dir) != 0) {
    failf(o, "cannot make the case directory %s", dir);
    return;
  }
  run_spec rs;
  expect ex;
  memset(&rs, 0, sizeof rs);
  memset(&ex, 0, sizeof ex);
  rs.out = outp;
  rs.err = errp;
  if (read_spec(c, &rs, &ex, o) != 0) {
    return;
  }
  int s = do_setup(c, o, logbase);
  if (s != 0) {
    o->skipped = s > 0;
    return;
  }
  snap before, after;
  take_snap(dir, &before);
  run_result rr;
  run_command(&rs, &rr);
  take_snap(dir, &after);
  buf so = {0}, se = {0};
  read_file(outp, &so);
  read_file(errp, &se);
  check_run(&rs, &rr, &ex, &so, &se, o);
  check_items(c, &rr, &so, &se, o);
  if (!rr.timed_out) {
    check_files(c, &rr, &before, &after, o);
  }
  if (o->failed) {
    buf m = {0};
    quote_bytes(&m, se.p, se.n, REPORT_CHARS);
    buf_printf(&o->why, "    stderr: \"%s\"\n", m.p);
    if (so.n) {
      m.n = 0;
      quote_bytes(&m, so.p, so.n, REPORT_CHARS / 2);
      buf_printf(&o->why, "    stdout: \"%s\"\n", m.p);
    }
    free(m.p);
  }
  free(so.p);
  free(se.p);
  /* the worker exits after one case: what the case allocated goes with it */
}

/* ---- the driver ------------------------------------------------------------------ */

static const char *case_pending(const wcase *c) {
  for (size_t i = 0; i < c->nit; ++i) {
    if (strcmp(c->it[i].key, "pending") == 0) {
      return c->it[i].arg;
    }
  }
  return NULL;
}

static int binary_is_sanitized(const char *path) {
  buf b = {0};
  FILE *fp = fopen(path, "rb");
  if (fp == NULL) {
    return 0;
  }
  char chunk[65536];
  size_t r;
  while ((r = fread(chunk, 1, sizeof chunk, fp)) > 0) {
    buf_add(&b, chunk, r);
  }
  fclose(fp);
  const char *pat = "__asan_init";
  size_t pl = strlen(pat);
  int found = 0;
  for (size_t i = 0; i + pl <= b.n && !found; ++i) {
    found = memcmp(b.p + i, pat, pl) == 0;
  }
  free(b.p);
  return found;
}

enum { R_PASS, R_FAIL, R_PENDING, R_PENDING_PASS, R_SKIP };

enum { MAX_GROUPS = 32 }; /* catalogue files */

typedef struct group {
  char name[64];
  int n[5];
} group;

/* One worker per case, at most jobs at a time; result[k] and took[k] filled
 * (result -1: not run, filtered out by only). */
static void run_all(const char *root, int jobs, const char *only, int *result, double *took) {
  pid_t *worker = calloc((size_t)jobs, sizeof *worker);
  size_t *slot_case = calloc((size_t)jobs, sizeof *slot_case);
  double *slot_t0 = calloc((size_t)jobs, sizeof *slot_t0);
  size_t next = 0, running = 0;
  for (;;) {
    while (running < (size_t)jobs && next < ncases) {
      size_t k = next++;
      if (only && strstr(cases[k].id, only) == NULL) {
        result[k] = -1;
        continue;
      }
      int slot = 0;
      while (worker[slot] != 0) {
        ++slot;
      }
      fflush(stdout);
      pid_t w = fork();
      if (w == 0) {
        outcome o;
        memset(&o, 0, sizeof o);
        buf_add(&o.why, "", 0);
        run_case(&cases[k], root, &o);
        char rp[1200];
        snprintf(rp, sizeof rp, "%s/res/%s", root, cases[k].id);
        write_bytes(rp, o.why.p, o.why.n, 0);
        _exit(o.skipped ? 3 : o.failed ? 1 : 0);
      }
      worker[slot] = w;
      slot_case[slot] = k;
      slot_t0[slot] = now_s();
      running++;
    }
    int status;
    pid_t w = running ? wait(&status) : -1;
    if (w < 0) {
      break;
    }
    for (int slot = 0; slot < jobs; ++slot) {
      if (worker[slot] == w) {
        size_t k = slot_case[slot];
        int code = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
        const char *pend = case_pending(&cases[k]);
        result[k] = code == 3   ? R_SKIP
                    : code == 0 ? (pend ? R_PENDING_PASS : R_PASS)
                                : (pend ? R_PENDING : R_FAIL);
        took[k] = now_s() - slot_t0[slot];
        worker[slot] = 0;
        running--;
      }
    }
  }
  free(worker);
  free(slot_case);
  free(slot_t0);
}

/* One line per case (with what failed); counts per file into groups. */
static void print_cases(const char *root, const int *result, group *groups, size_t *ng,
                        int total[5]) {
  for (size_t k = 0; k < ncases; ++k) {
    if (result[k] < 0) {
      continue;
    }
    const wcase *c = &cases[k];
    char rp[1200];
    snprintf(rp, sizeof rp, "%s/res/%s", root, c->id);
    buf why = {0};
    read_file(rp, &why);
    const char *pend = case_pending(c);
    int r = result[k];
    total[r]++;
    size_t g = 0;
    while (g < *ng && strcmp(groups[g].name, c->file) != 0) {
      ++g;
    }
    if (g == *ng && *ng < MAX_GROUPS) {
      snprintf(groups[g].name, sizeof groups[g].name, "%s", c->file);
      memset(groups[g].n, 0, sizeof groups[g].n);
      ++*ng;
    }
    if (g < *ng) {
      groups[g].n[r]++;
    }
    if (r == R_PASS) {
      printf("ok   %s\n", c->id);
    } else if (r == R_PENDING_PASS) {
      printf("ok   %s -- pending but passing: remove the tag \"pending %s\" (%s:%d)\n", c->id, pend,
             c->file, c->line);
    } else {
      printf("%s %s [%s:%d]%s%s%s\n%s",
             r == R_FAIL      ? "FAIL"
             : r == R_PENDING ? "pend"
                              : "skip",
             c->id, c->file, c->line, pend ? " (pending " : "", pend ? pend : "", pend ? ")" : "",
             why.p);
    }
    free(why.p);
  }
}

/* The table per file, the pending cases by branch, the slowest cases. */
static void print_summary(const int *result, double *took, const group *groups, size_t ng) {
  printf("\n%-20s %6s %6s %6s %8s %8s %6s\n", "file", "cases", "pass", "FAIL", "pending", "pend-ok",
         "skip");
  for (size_t g = 0; g < ng; ++g) {
    const int *n = groups[g].n;
    printf("%-20s %6d %6d %6d %8d %8d %6d\n", groups[g].name,
           n[R_PASS] + n[R_FAIL] + n[R_PENDING] + n[R_PENDING_PASS] + n[R_SKIP], n[R_PASS],
           n[R_FAIL], n[R_PENDING], n[R_PENDING_PASS], n[R_SKIP]);
  }
  for (size_t k = 0; k < ncases; ++k) {
    const char *p = case_pending(&cases[k]);
    int first = p != NULL && result[k] == R_PENDING;
    for (size_t j = 0; j < k && first; ++j) { /* the branch's first pending case */
      const char *q = case_pending(&cases[j]);
      first = !(q && strcmp(q, p) == 0 && result[j] == R_PENDING);
    }
    if (!first) {
      continue;
    }
    printf("pending, to be fixed by %s:", p);
    for (size_t j = k; j < ncases; ++j) {
      const char *q = case_pending(&cases[j]);
      if (q && strcmp(q, p) == 0 && result[j] == R_PENDING) {
        printf(" %s", cases[j].id);
      }
    }
    printf("\n");
  }
  printf("slowest:");
  for (int s = 0; s < 5; ++s) {
    size_t best = ncases;
    for (size_t k = 0; k < ncases; ++k) {
      if (took[k] > 0.0 && (best == ncases || took[k] > took[best])) {
        best = k;
      }
    }
    if (best < ncases) {
      printf("%s %s %.1f s", s ? "," : "", cases[best].id, took[best]);
      took[best] = -took[best];
    }
  }
  printf("\n");
}

int main(void) {
  bin = getenv("WHEELRAIL_BIN");
  if (bin == NULL || access(bin, X_OK) != 0) {
    printf("skip: WHEELRAIL_BIN not set or not executable (run through ctest)\n");
    return 77;
  }
  sanitized = binary_is_sanitized(bin);
  load_catalogue(WR_SOURCE_DIR "/tests/catalogue");
  const char *only = getenv("WR_CATALOGUE_ONLY");
  const char *jobs_env = getenv("WR_CATALOGUE_JOBS");
  int jobs = jobs_env ? atoi(jobs_env) : DEFAULT_JOBS;
  if (jobs < 1) {
    jobs = 1;
  }
  char root[1024], sub[1100];
  snprintf(root, sizeof root, "%s/catalogue", wr_test_tmpdir());
  snprintf(sub, sizeof sub, "%s/log", root);
  mkdir_p(sub);
  snprintf(sub, sizeof sub, "%s/res", root);
  mkdir_p(sub);
  signal(SIGPIPE, SIG_IGN);
  printf("catalogue: %zu cases, binary %s%s, %d at a time%s\n", ncases, bin,
         sanitized ? " (sanitizer build)" : "", jobs, is_root() ? ", as root" : "");
  double t0 = now_s();
  int *result = calloc(ncases + 1, sizeof *result);
  double *took = calloc(ncases + 1, sizeof *took);
  run_all(root, jobs, only, result, took);
  group groups[MAX_GROUPS];
  size_t ng = 0;
  int total[5] = {0};
  print_cases(root, result, groups, &ng, total);
  print_summary(result, took, groups, ng);
  printf(
      "%d cases run in %.1f s: %d pass, %d FAIL, %d pending, %d pending but passing, %d "
      "skipped\n",
      total[R_PASS] + total[R_FAIL] + total[R_PENDING] + total[R_PENDING_PASS] + total[R_SKIP],
      now_s() - t0, total[R_PASS], total[R_FAIL], total[R_PENDING], total[R_PENDING_PASS],
      total[R_SKIP]);
  if (getenv("WR_CATALOGUE_KEEP") == NULL) {
    remove_tree(root);
    rmdir(wr_test_tmpdir());
  } else {
    printf("case directories kept in %s/c\n", root);
  }
  CHECK("the catalogue files are well formed", catalogue_errors == 0);
  if (only == NULL) {
    char what[128];
    snprintf(what, sizeof what, "at least %d cases (the catalogue's aim): %zu", MIN_CASES, ncases);
    CHECK(what, ncases >= MIN_CASES);
  }
  CHECK("every case without a pending tag passes", total[R_FAIL] == 0);
  free(result);
  free(took);
  return wr_test_done();
}
