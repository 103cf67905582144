/* consumer.c -- a program outside the project, built by tests/install/run.sh
 * against the installed wheelrail with pkg-config only (once linked with the
 * static and once with the shared library).
 *
 * Checks: the installed headers compile warning-free under -std=c11 -Wall
 * -Wextra -Wpedantic; the headers' version (WR_VERSION_*) is the library's
 * (wr_version()) and the macros spell the string; the README's Library example
 * runs (S1002 on UIC60-MB, y = 4 mm, yaw = -4.8 mrad).  It prints the roll and
 * delta_r, which run.sh compares between the two builds (the same objects:
 * equal to the last digit). */
#include <stdio.h>
#include <string.h>
#include <wheelrail/wheelrail.h>

#define STR_(x) #x
#define STR(x) STR_(x)

int main(void) {
  const char *spelled = STR(WR_VERSION_MAJOR) "." STR(WR_VERSION_MINOR) "." STR(WR_VERSION_PATCH);
  if (strcmp(wr_version(), WR_VERSION_STRING) != 0 || strcmp(spelled, WR_VERSION_STRING) != 0) {
    fprintf(stderr, "consumer: library %s, headers %s (%s)\n", wr_version(), WR_VERSION_STRING,
            spelled);
    return 1;
  }
  wr_profile *w = NULL, *r = NULL;
  wr_geom *g = NULL;
  wr_error err;
  wr_geom_state st;
  int rc = 1;
  wr_error_clear(&err);
  if (wr_profile_generate("S1002", NULL, &w, &err) == WR_OK &&
      wr_profile_generate("UIC60-MB", NULL, &r, &err) == WR_OK &&
      wr_geom_alloc(w, w, r, r, NULL, NULL, NULL, &g, &err) == WR_OK &&
      wr_geom_solve(g, 0.004, -0.0048, &st) == WR_OK) {
    printf("wheelrail %s: roll %.9g mrad, delta_r %.9g mm\n", wr_version(), st.roll * 1e3,
           st.delta_r * 1e3);
    rc = 0;
  } else {
    char msg[1200];
    wr_error_format(&err, msg, sizeof msg);
    fprintf(stderr, "consumer: %s\n", msg);
  }
  wr_geom_free(g);
  wr_profile_free(r);
  wr_profile_free(w);
  return rc;
}
