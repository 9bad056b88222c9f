// libFuzzer target: see fuzz_http_request in server_fuzz_targets.h.
#include "fuzz/server_fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  motionstyle::fuzz::fuzz_http_request(data, size);
  return 0;
}
