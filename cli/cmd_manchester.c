/* cmd_manchester.c -- wheelrail manchester (the benchmark driver lands with
 * the normal-contact models). */
#include <stdio.h>

#include "cli.h"

int cmd_manchester(int argc, char **argv) {
  (void)argc;
  (void)argv;
  fprintf(stderr, "wheelrail manchester: not yet available in this build\n");
  return EXIT_FAIL;
}
