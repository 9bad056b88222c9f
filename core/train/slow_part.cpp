#include "core/train/slow_part.h"

#include <cmath>
#include <vector>

namespace motionstyle {

torch::Tensor slow_part(const torch::Tensor& signal, double sigma_frames) {
  const int64_t radius = static_cast<int64_t>(std::ceil(3 * sigma_frames));
  std::vector<float> taps;
  for (int64_t k = -radius; k <= radius; ++k) taps.push_back(static_cast<float>(std::exp(-0.5 * k * k / (sigma_frames * sigma_frames))));
  const int64_t channels = signal.size(2);
  const torch::Tensor kernel =
      torch::tensor(taps, signal.options().dtype(torch::kFloat32)).view({1, 1, -1}).repeat({channels, 1, 1});
  const auto smooth = [&](const torch::Tensor& x) {  // [B, C, T] -> [B, C, T], zero beyond the ends.
    return torch::conv1d(x, kernel.to(x.dtype()), {}, 1, radius, 1, channels);
  };
  const torch::Tensor x = signal.transpose(1, 2);
  const torch::Tensor weight = smooth(torch::ones_like(x.narrow(0, 0, 1)));
  return (smooth(x) / weight).transpose(1, 2);
}

}  // namespace motionstyle
