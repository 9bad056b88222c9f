#include "core/nn/precision.h"

#include <ATen/autocast_mode.h>

#include <fstream>
#include <sstream>

namespace motionstyle::nn {

Result<Precision> parse_precision(const std::string& text) {
  if (text == "auto") return Precision::kAuto;
  if (text == "fp32") return Precision::kFp32;
  if (text == "bf16") return Precision::kBf16;
  return Status::Error(ErrorCode::kInvalidArgument, "precision",
                       "precision must be auto, fp32 or bf16, not '" + text.substr(0, 32) + "'");
}

const char* precision_name(Precision precision) {
  switch (precision) {
    case Precision::kAuto: return "auto";
    case Precision::kFp32: return "fp32";
    case Precision::kBf16: return "bf16";
  }
  return "fp32";
}

bool cpu_has_native_bf16() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("flags", 0) != 0) continue;
    std::istringstream flags(line.substr(line.find(':') + 1));
    std::string flag;
    while (flags >> flag) {
      if (flag == "avx512_bf16" || flag == "amx_bf16") return true;
    }
    return false;  // Every core lists the same flags.
  }
  return false;
}

Precision resolve_precision(Precision requested) {
  if (requested != Precision::kAuto) return requested;
  return cpu_has_native_bf16() ? Precision::kBf16 : Precision::kFp32;
}

ScopedBf16Autocast::ScopedBf16Autocast(bool enabled) : enabled_(enabled) {
  if (!enabled_) return;
  was_enabled_ = at::autocast::is_cpu_enabled();
  at::autocast::set_autocast_cpu_dtype(at::kBFloat16);
  at::autocast::set_cpu_enabled(true);
  at::autocast::increment_nesting();
}

ScopedBf16Autocast::~ScopedBf16Autocast() {
  if (!enabled_) return;
  // The cache holds bf16 copies of the weights cast inside this scope.
  if (at::autocast::decrement_nesting() == 0) at::autocast::clear_cache();
  at::autocast::set_cpu_enabled(was_enabled_);
}

}  // namespace motionstyle::nn
