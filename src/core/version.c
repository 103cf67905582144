/* version.c -- the library's version string (wheelrail/version.h), compiled
 * from the same generated header as the macros, so the two agree within one
 * build. */
#include "wheelrail/version.h"

const char *wr_version(void) {
  return WR_VERSION_STRING;
}
