/* main.c -- the wheelrail command (placeholder until subcommands land). */
#include <stdio.h>

#include "wheelrail/wheelrail.h"

int main(void) {
  fprintf(stderr, "usage: wheelrail <command> ...\n");
  return 2;
}
