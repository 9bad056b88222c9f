// libFuzzer target: see fuzz_request_body in server_fuzz_targets.h.
#include "fuzz/server_fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  motionstyle::fuzz::fuzz_request_body(data, size);
  return 0;
}
