// libFuzzer target: the glTF reader must never crash, hang or read outside its buffers, whatever
// the bytes (fuzz::fuzz_gltf).
#include "fuzz/server_fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  motionstyle::fuzz::fuzz_gltf(data, size);
  return 0;
}
