/* fuzz_profile_simpack.c -- libFuzzer harness: SIMPACK .prw/.prr profiles
 * (src/profile/read.c) through wr_profile_read_mem, as a wheel and as a rail
 * file (the extension gives the kind when the header has no type).
 * docs/fuzzing.md. */
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size) {
  wr_fuzz_profile(data, size, "fuzz.prw");
  wr_fuzz_profile(data, size, "fuzz.prr");
  return 0;
}
