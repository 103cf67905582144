/* test_io.c -- the atomic output writer and the bounded line reader
 * (src/core/io.c, wheelrail/io.h, core/internal.h).
 *
 * Checks (what an output may replace; bounded input lines):
 *  - a regular file is replaced, with no temporary left;
 *  - a symbolic link is written through: the file it names gets the new
 *    content, the link stays a link; the same for a relative link into
 *    another directory (the temporary is made there), a chain of links and a
 *    dangling link (its target is created);
 *  - a FIFO, a directory, a link to a FIFO and a link loop are refused
 *    (WR_EIO, a message saying what the path is), left as they were, and
 *    nothing is created next to them;
 *  - a target replaced by a FIFO between open and commit is refused at the
 *    commit and the FIFO survives;
 *  - the line reader returns lines with their length (NUL bytes included),
 *    0 at the end, and refuses a line longer than its bound (WR_ERANGE)
 *    instead of growing without end. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/internal.h"
#include "testutil.h"
#include "wheelrail/io.h"

static int put(const char *path, const char *text, wr_error *err) {
  wr_afile *af;
  FILE *fp;
  wr_status st = wr_afile_open(path, &af, &fp, err);
  if (st != WR_OK) {
    return st;
  }
  fputs(text, fp);
  return wr_afile_commit(af, err);
}

static int content_is(const char *path, const char *text) {
  char *buf = wr_test_read_file(path);
  int same = buf != NULL && strcmp(buf, text) == 0;
  free(buf);
  return same;
}

/* type of path without following a link: 'l' link, 'f' regular file,
 * 'p' FIFO, 'd' directory */
static int is_type(const char *path, char type) {
  struct stat st;
  if (lstat(path, &st) != 0) {
    return 0;
  }
  char t = S_ISLNK(st.st_mode)    ? 'l'
           : S_ISREG(st.st_mode)  ? 'f'
           : S_ISFIFO(st.st_mode) ? 'p'
           : S_ISDIR(st.st_mode)  ? 'd'
                                  : '?';
  return t == type;
}

/* wr_fputs_escaped: control bytes (ESC, CR, DEL, SOH) as \xNN,
 * TAB and printable bytes (UTF-8 included) as they are. */
static void test_escaped(const char *dir) {
  char path[1200];
  snprintf(path, sizeof path, "%s/escaped.txt", dir);
  FILE *fp = fopen(path, "w");
  if (fp != NULL) {
    wr_fputs_escaped("a\tb\x1b[2J\rc\x7f\x01 \xc3\xa9", fp);
    fclose(fp);
  }
  CHECK("wr_fputs_escaped: control bytes as \\xNN, TAB and UTF-8 kept",
        content_is(path, "a\tb\\x1b[2J\\x0dc\\x7f\\x01 \xc3\xa9"));
}

/* wr_parse_decimal: the strict grammar, whole string; 1e999 beyond a double. */
static void test_decimal(void) {
  const char *good[] = {"-.5", "+1.", "5e-1", "12", "1.25E+2", "-0"};
  const double want[] = {-0.5, 1.0, 0.5, 12.0, 125.0, 0.0};
  for (size_t k = 0; k < sizeof good / sizeof good[0]; ++k) {
    double x = NAN;
    char what[128];
    snprintf(what, sizeof what, "wr_parse_decimal(\"%s\") = %g", good[k], want[k]);
    CHECK(what, wr_parse_decimal(good[k], &x) == WR_OK && x == want[k]);
  }
  const char *bad[] = {"0x1", "0x1p3", "inf", "nan", " 1", "1 ", "1e", ".", "", "1_0", "e5", "--1"};
  for (size_t k = 0; k < sizeof bad / sizeof bad[0]; ++k) {
    double x = 7.0;
    char what[128];
    snprintf(what, sizeof what, "wr_parse_decimal(\"%s\"): WR_EPARSE, output untouched", bad[k]);
    CHECK(what, wr_parse_decimal(bad[k], &x) == WR_EPARSE && x == 7.0);
  }
  double x = 7.0;
  CHECK("wr_parse_decimal(\"1e999\"): WR_ERANGE",
        wr_parse_decimal("1e999", &x) == WR_ERANGE && x == 7.0);
  CHECK_STATUS("wr_parse_decimal(NULL)", wr_parse_decimal(NULL, &x), WR_EINVAL);
}

int main(void) {
  char dir[1024], sub[1100], a[1200], b[1200], c[1200], what[2048];
  snprintf(dir, sizeof dir, "%s/io", wr_test_tmpdir());
  wr_error err;
  wr_mkdir_p(dir, &err);
  snprintf(sub, sizeof sub, "%s/sub", dir);
  wr_mkdir_p(sub, &err);
  test_escaped(dir);
  test_decimal();

  /* a regular file */
  snprintf(a, sizeof a, "%s/plain.csv", dir);
  CHECK_STATUS("a new regular file is written", put(a, "one\n", &err), WR_OK);
  CHECK_STATUS("an existing regular file is replaced", put(a, "two\n", &err), WR_OK);
  CHECK("  with the new content, no temporary left",
        content_is(a, "two\n") && wr_test_count_tmp(dir) == 0);

  /* a symbolic link to a regular file in another directory, relative */
  snprintf(a, sizeof a, "%s/target.csv", sub);
  put(a, "old\n", &err);
  snprintf(b, sizeof b, "%s/link.csv", dir);
  unlink(b);
  CHECK("symlink link.csv -> sub/target.csv made", symlink("sub/target.csv", b) == 0);
  CHECK_STATUS("writing through the (relative) link", put(b, "new\n", &err), WR_OK);
  CHECK("  the link stays a link", is_type(b, 'l'));
  CHECK("  the file it names has the new content", content_is(a, "new\n"));
  CHECK("  no temporary in either directory",
        wr_test_count_tmp(dir) == 0 && wr_test_count_tmp(sub) == 0);

  /* a chain of links, absolute */
  snprintf(c, sizeof c, "%s/link2.csv", dir);
  unlink(c);
  CHECK("symlink link2.csv -> link.csv (absolute) made", symlink(b, c) == 0);
  CHECK_STATUS("writing through a chain of two links", put(c, "chain\n", &err), WR_OK);
  CHECK("  both stay links, the file has the new content",
        is_type(b, 'l') && is_type(c, 'l') && content_is(a, "chain\n"));

  /* a dangling link: the target is created */
  snprintf(a, sizeof a, "%s/made.csv", sub);
  unlink(a);
  snprintf(b, sizeof b, "%s/dangling.csv", dir);
  unlink(b);
  symlink("sub/made.csv", b);
  CHECK_STATUS("writing through a dangling link", put(b, "made\n", &err), WR_OK);
  CHECK("  creates the file it names; the link stays a link",
        is_type(b, 'l') && is_type(a, 'f') && content_is(a, "made\n"));

  /* a FIFO: refused, left alone (never opened: a write would block) */
  snprintf(a, sizeof a, "%s/fifo", dir);
  unlink(a);
  CHECK("FIFO made", mkfifo(a, 0600) == 0);
  wr_error_clear(&err);
  int st = put(a, "x\n", &err);
  snprintf(what, sizeof what, "a FIFO as output: WR_EIO, the message says so [%s]", err.msg);
  CHECK(what,
        st == WR_EIO && strstr(err.msg, "FIFO") != NULL && strstr(err.msg, "refusing") != NULL);
  CHECK("  the FIFO is still a FIFO, no temporary", is_type(a, 'p') && wr_test_count_tmp(dir) == 0);
  snprintf(b, sizeof b, "%s/fifolink", dir);
  unlink(b);
  symlink(a, b);
  wr_error_clear(&err);
  st = put(b, "x\n", &err);
  CHECK("a link to a FIFO: WR_EIO naming the link, the FIFO and the link untouched",
        st == WR_EIO && strstr(err.file, "fifolink") != NULL && is_type(a, 'p') && is_type(b, 'l'));

  /* a directory */
  wr_error_clear(&err);
  st = put(sub, "x\n", &err);
  snprintf(what, sizeof what, "a directory as output: WR_EIO \"a directory\" [%s]", err.msg);
  CHECK(what, st == WR_EIO && strstr(err.msg, "a directory") != NULL);
  CHECK("  it is still a directory, no temporary next to it",
        is_type(sub, 'd') && wr_test_count_tmp(dir) == 0);

  /* a loop of links */
  snprintf(a, sizeof a, "%s/loop1", dir);
  snprintf(b, sizeof b, "%s/loop2", dir);
  unlink(a);
  unlink(b);
  symlink("loop2", a);
  symlink("loop1", b);
  wr_error_clear(&err);
  st = put(a, "x\n", &err);
  snprintf(what, sizeof what, "a loop of links: WR_EIO [%s]", err.msg);
  CHECK(what, st == WR_EIO && is_type(a, 'l') && wr_test_count_tmp(dir) == 0);

  /* the target becomes a FIFO between open and commit */
  snprintf(a, sizeof a, "%s/race.csv", dir);
  put(a, "r\n", &err);
  wr_afile *af;
  FILE *fp;
  CHECK_STATUS("open race.csv", wr_afile_open(a, &af, &fp, &err), WR_OK);
  if (af != NULL) {
    fputs("late\n", fp);
    unlink(a);
    mkfifo(a, 0600);
    wr_error_clear(&err);
    st = wr_afile_commit(af, &err);
    CHECK("a target turned FIFO before the commit: WR_EIO, the FIFO survives, no temporary",
          st == WR_EIO && is_type(a, 'p') && wr_test_count_tmp(dir) == 0);
  }

  /* the bounded line reader */
  snprintf(a, sizeof a, "%s/lines.txt", dir);
  FILE *wf = fopen(a, "w");
  if (wf) {
    fputs("ab\n", wf);
    fputc('\0', wf);
    fputs("c\nlast", wf);
    for (int i = 0; i < 5000; ++i) {
      fputc(i == 0 ? '\n' : 'x', wf);
    }
    fclose(wf);
  }
  FILE *rf = fopen(a, "r");
  char *buf = NULL;
  size_t cap = 0, len = 99;
  if (rf) {
    CHECK("line 1 \"ab\\n\"", wr_read_line(rf, &buf, &cap, 1000, &len) == WR_OK && len == 3 &&
                                  strcmp(buf, "ab\n") == 0);
    CHECK("line 2 with a NUL byte: length 3",
          wr_read_line(rf, &buf, &cap, 1000, &len) == WR_OK && len == 3 && buf[0] == '\0');
    CHECK("line 3 \"last\\n\"", wr_read_line(rf, &buf, &cap, 1000, &len) == WR_OK && len == 5);
    CHECK_STATUS("line 4 (4999 bytes) beyond a bound of 1000: WR_ERANGE",
                 wr_read_line(rf, &buf, &cap, 1000, &len), WR_ERANGE);
    CHECK("  the buffer stayed within the bound", cap <= 1002);
    fclose(rf);
  }
  rf = fopen(a, "r");
  if (rf) {
    int n = 0;
    while (wr_read_line(rf, &buf, &cap, WR_LINE_MAX, &len) == WR_OK && len > 0) {
      ++n;
    }
    CHECK("the whole file within WR_LINE_MAX: 4 lines, then the end (len 0)", n == 4 && len == 0);
    fclose(rf);
  }
  free(buf);
  return wr_test_done();
}
