/* main.c -- the wheelrail command: dispatch to the subcommands.
 * The CLI uses only the public API (include/wheelrail/). */
#include <gsl/gsl_errno.h>
#include <limits.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"

static const char usage[] =
    "wheelrail -- wheel-rail contact mechanics and vehicle dynamics\n"
    "\n"
    "usage: wheelrail <command> [options]\n"
    "\n"
    "commands:\n"
    "  manchester   the Manchester contact benchmark (cases A-1, A-2); with no\n"
    "               options runs everything on the built-in defaults\n"
    "  geometry     contact geometry table of a wheelset over a range of y\n"
    "  conicity     equivalent conicity (EN 15302)\n"
    "  hunting      hunting stability of a suspended wheelset: linear and nonlinear\n"
    "  profile      generate or check wheel and rail profiles\n"
    "\n"
    "Run 'wheelrail <command> --help' for the options of a command;\n"
    "'wheelrail --version' prints the version and where the plot scripts are.\n"
    "Units on the command line: mm and mrad; in the library: SI.\n";

int main(int argc, char **argv) {
  /* the library reports GSL failures as status codes: never abort */
  gsl_set_error_handler_off();
  cli_install_signals();
  if (argc < 2 || strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
    fputs(usage, argc < 2 ? stderr : stdout);
    return argc < 2 ? EXIT_USAGE : EXIT_OK;
  }
  const char *cmd = argv[1];
  if (strcmp(cmd, "--version") == 0) {
    char tools[PATH_MAX];
    printf("wheelrail %s\nplot scripts: %s\n", wr_version(), cli_tools_dir(tools, sizeof tools));
    return EXIT_OK;
  }
  if (strcmp(cmd, "profile") == 0) {
    return cmd_profile(argc - 1, argv + 1);
  }
  if (strcmp(cmd, "geometry") == 0) {
    return cmd_geometry(argc - 1, argv + 1);
  }
  if (strcmp(cmd, "conicity") == 0) {
    return cmd_conicity(argc - 1, argv + 1);
  }
  if (strcmp(cmd, "manchester") == 0) {
    return cmd_manchester(argc - 1, argv + 1);
  }
  if (strcmp(cmd, "hunting") == 0) {
    return cmd_hunting(argc - 1, argv + 1);
  }
  fputs("wheelrail: unknown command \"", stderr);
  wr_fputs_escaped(cmd, stderr);
  fprintf(stderr, "\"\n\n%s", usage);
  return EXIT_USAGE;
}
