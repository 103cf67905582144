/* test_version.c -- wheelrail/version.h and wr_version().
 *
 * Checks: wr_version() (the library's version) is the headers' WR_VERSION_STRING,
 * and the macros MAJOR.MINOR.PATCH spell that string (all generated from
 * project(VERSION) in CMakeLists.txt; tests/install/run.sh checks the installed
 * command and wheelrail.pc against it). */
#include <stdio.h>
#include <string.h>

#include "testutil.h"
#include "wheelrail/version.h"

int main(void) {
  char spelled[64];
  snprintf(spelled, sizeof spelled, "%d.%d.%d", WR_VERSION_MAJOR, WR_VERSION_MINOR,
           WR_VERSION_PATCH);
  CHECK("wr_version() is WR_VERSION_STRING", strcmp(wr_version(), WR_VERSION_STRING) == 0);
  CHECK("WR_VERSION_MAJOR.MINOR.PATCH spell WR_VERSION_STRING",
        strcmp(spelled, WR_VERSION_STRING) == 0);
  printf("wheelrail %s\n", wr_version());
  return wr_test_done();
}
