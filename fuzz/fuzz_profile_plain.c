/* fuzz_profile_plain.c -- libFuzzer harness: plain "y_mm z_mm" profile tables
 * (src/profile/read.c) through wr_profile_read_mem.  docs/fuzzing.md. */
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size) {
  wr_fuzz_profile(data, size, "fuzz.txt");
  return 0;
}
