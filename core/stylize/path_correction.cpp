#include "core/stylize/path_correction.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace motionstyle {

void keep_requested_path(float* hip, const float* requested, int windows, int frames, double sigma_frames) {
  constexpr int kChannels = 4;
  constexpr int kGroundChannels[] = {0, 2, 3};
  const int radius = static_cast<int>(std::ceil(3.0 * sigma_frames));
  std::vector<double> kernel(2 * radius + 1);
  for (int d = -radius; d <= radius; ++d) kernel[d + radius] = std::exp(-0.5 * d * d / (sigma_frames * sigma_frames));
  std::vector<double> difference(frames);
  for (int w = 0; w < windows; ++w) {
    float* h = hip + static_cast<size_t>(w) * frames * kChannels;
    const float* r = requested + static_cast<size_t>(w) * frames * kChannels;
    for (int c : kGroundChannels) {
      for (int t = 0; t < frames; ++t) difference[t] = r[t * kChannels + c] - h[t * kChannels + c];
      for (int t = 0; t < frames; ++t) {
        double sum = 0, weight = 0;
        for (int u = std::max(0, t - radius); u <= std::min(frames - 1, t + radius); ++u) {
          sum += kernel[u - t + radius] * difference[u];
          weight += kernel[u - t + radius];
        }
        h[t * kChannels + c] += static_cast<float>(sum / weight);
      }
    }
  }
}

}  // namespace motionstyle
