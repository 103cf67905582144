/* test_read_mem.c -- wr_profile_read_mem (the readers on text in memory, as
 * the fuzz harnesses use them) gives what wr_profile_read gives on the same
 * bytes in a file, for each format, and refuses bad arguments. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "testutil.h"
#include "wheelrail/profile.h"

/* The whole file at path into a malloc'd buffer (*n bytes), or NULL. */
static char *slurp(const char *path, size_t *n) {
  FILE *fp = fopen(path, "rb");
  if (fp == NULL) {
    return NULL;
  }
  char *buf = malloc(1 << 20);
  *n = buf != NULL ? fread(buf, 1, 1 << 20, fp) : 0;
  fclose(fp);
  return buf;
}

static void same_as_file(const wr_profile *gen, const char *ext) {
  char path[1200];
  snprintf(path, sizeof path, "%s/mem.%s", wr_test_tmpdir(), ext);
  wr_error err;
  if (wr_profile_write_as(gen, path, &err) != WR_OK) {
    CHECK(err.msg, 0);
    return;
  }
  size_t n = 0;
  char *buf = slurp(path, &n);
  wr_profile *pf = NULL, *pm = NULL;
  char what[96];
  snprintf(what, sizeof what, ".%s from the file", ext);
  CHECK_STATUS(what, wr_profile_read(path, WR_PROFILE_UNKNOWN, NULL, &pf, &err), WR_OK);
  snprintf(what, sizeof what, ".%s from memory", ext);
  CHECK_STATUS(what, wr_profile_read_mem(path, buf, n, WR_PROFILE_UNKNOWN, NULL, &pm, &err), WR_OK);
  if (pf != NULL && pm != NULL) {
    size_t np = wr_profile_npoints(pf);
    int same = np == wr_profile_npoints(pm) && wr_profile_get_kind(pf) == wr_profile_get_kind(pm) &&
               memcmp(wr_profile_ydata(pf), wr_profile_ydata(pm), np * sizeof(double)) == 0 &&
               memcmp(wr_profile_zdata(pf), wr_profile_zdata(pm), np * sizeof(double)) == 0;
    snprintf(what, sizeof what, ".%s: the same points and kind (exact)", ext);
    CHECK(what, same);
  }
  wr_profile_free(pf);
  wr_profile_free(pm);
  free(buf);
}

int main(void) {
  wr_profile *w = NULL, *r = NULL;
  wr_error err;
  CHECK_STATUS("S1002", wr_profile_generate("S1002", NULL, &w, &err), WR_OK);
  CHECK_STATUS("UIC60", wr_profile_generate("UIC60", NULL, &r, &err), WR_OK);
  if (w != NULL && r != NULL) {
    same_as_file(w, "txt");
    same_as_file(w, "prw");
    same_as_file(r, "prr");
    same_as_file(r, "ban");
    same_as_file(w, "whl");
  }
  wr_profile *p = (wr_profile *)1;
  CHECK_STATUS("empty text",
               wr_profile_read_mem("e.txt", NULL, 0, WR_PROFILE_UNKNOWN, NULL, &p, &err),
               WR_EPROFILE);
  CHECK("  ... no profile, the name in the message", p == NULL && strcmp(err.file, "e.txt") == 0);
  CHECK_STATUS("a line error names the line",
               wr_profile_read_mem("x.txt", "1 2\n3\n", 6, WR_PROFILE_UNKNOWN, NULL, &p, &err),
               WR_EPARSE);
  CHECK_NEAR("  ... line 2", (double)err.line, 2.0, 0.0);
  /* XYPoints beyond a long was an undefined conversion, accepted (regression, found by fuzzing). */
  static const char xy[] = "XYPoints=1e300\nColumnDef=X,Y\n0 0\n";
  CHECK_STATUS("MiniProf XYPoints=1e300",
               wr_profile_read_mem("x.ban", xy, sizeof xy - 1, WR_PROFILE_UNKNOWN, NULL, &p, &err),
               WR_EPARSE);
  CHECK("  ... a bad XYPoints at line 1", err.line == 1 && strstr(err.msg, "XYPoints") != NULL);
  CHECK_STATUS("NULL name", wr_profile_read_mem(NULL, "1 2", 3, WR_PROFILE_UNKNOWN, NULL, &p, &err),
               WR_EINVAL);
  CHECK_STATUS("NULL text", wr_profile_read_mem("x", NULL, 3, WR_PROFILE_UNKNOWN, NULL, &p, &err),
               WR_EINVAL);
  CHECK_STATUS("bad kind", wr_profile_read_mem("x", "1 2", 3, (wr_profile_kind)7, NULL, &p, &err),
               WR_EINVAL);
  wr_profile_free(w);
  wr_profile_free(r);
  return wr_test_done();
}
