/* fuzz_profile_miniprof.c -- libFuzzer harness: MiniProf .ban/.whl profiles
 * (src/profile/read.c) through wr_profile_read_mem, as a rail and as a wheel
 * file (.whl adds the flange-side check).  docs/fuzzing.md. */
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size) {
  wr_fuzz_profile(data, size, "fuzz.ban");
  wr_fuzz_profile(data, size, "fuzz.whl");
  return 0;
}
