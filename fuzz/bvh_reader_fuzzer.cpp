// libFuzzer target: the BVH reader must never crash, hang or half-read, whatever the bytes.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/motion/bvh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // Small limits keep each run fast; the code paths are the same as with the defaults.
  motionstyle::BvhLimits limits;
  limits.max_frames = 2000;
  limits.max_values = 200000;
  auto clip = motionstyle::parse_bvh(text, limits);
  if (clip.ok()) {
    // A parsed clip must be whole: every declared frame present, and it writes back.
    const auto& c = clip.value();
    if (c.values.size() != static_cast<size_t>(c.frames) * c.stride()) __builtin_trap();
    auto again = motionstyle::parse_bvh(motionstyle::format_bvh(c), limits);
    if (!again.ok()) __builtin_trap();
  } else if (clip.message().rfind("line ", 0) != 0) {
    __builtin_trap();  // Every error names its line.
  }
  return 0;
}
