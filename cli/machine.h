/* machine.h -- the description of the computer a timing was measured on
 * (CPU model from /proc/cpuinfo, cores online, RAM from /proc/meminfo, the
 * compiler and flags the library was built with: WR_COMPILER_ID and
 * WR_COMPILE_FLAGS, defined by CMakeLists.txt).  Application code shared by
 * the CLI and the benchmark programs: the library never reads the machine,
 * its callers pass the text (wr_mb_options.machine). */
#ifndef WR_CLI_MACHINE_H
#define WR_CLI_MACHINE_H

#include <stddef.h>

/* The CPU model name into buf (n bytes), "unknown" when not found. */
void machine_cpu_model(char *buf, size_t n);

/* The machine as Markdown list lines, each ending in a newline:
 * "* CPU: <model>, <n> logical cores online; runs use one core (single thread)",
 * "* RAM: <GiB> GiB", "* program: wheelrail ..., compiled with <id>, flags "<flags>"";
 * truncated to n bytes (always terminated). */
void machine_describe(char *buf, size_t n);

#endif
