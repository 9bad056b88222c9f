// Which arithmetic the networks run in. fp32 everywhere; bf16 (CPU autocast: matrix products
// and convolutions in bfloat16 through oneDNN, accumulation and everything else in fp32) where
// the CPU multiplies bf16 natively (AVX512-BF16 or AMX-BF16), which is where it pays.
#pragma once

#include <string>

#include "core/motion/status.h"

namespace motionstyle::nn {

enum class Precision { kAuto, kFp32, kBf16 };

// "auto", "fp32" or "bf16"; anything else is an error naming the choices.
Result<Precision> parse_precision(const std::string& text);
const char* precision_name(Precision precision);

// Whether /proc/cpuinfo lists avx512_bf16 or amx_bf16 (false where it cannot be read).
bool cpu_has_native_bf16();

// kAuto becomes bf16 where the CPU has it natively, fp32 elsewhere; the others stay.
Precision resolve_precision(Precision requested);

// CPU autocast to bfloat16 on this thread for as long as it lives; nothing when disabled.
// Autocast state is per thread, so each worker enters its own.
class ScopedBf16Autocast {
 public:
  explicit ScopedBf16Autocast(bool enabled);
  ~ScopedBf16Autocast();
  ScopedBf16Autocast(const ScopedBf16Autocast&) = delete;
  ScopedBf16Autocast& operator=(const ScopedBf16Autocast&) = delete;

 private:
  bool enabled_;
  bool was_enabled_ = false;
};

}  // namespace motionstyle::nn
