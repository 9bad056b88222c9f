#include "core/metrics/foot_skating.h"

#include <algorithm>
#include <cmath>

namespace motionstyle {

double foot_skating(const std::vector<FootTrack>& tracks, double H) {
  double sum = 0;
  long frames = 0;
  for (const FootTrack& track : tracks) {
    for (size_t f = 0; f < track.height.size(); ++f) {
      const double weight = std::clamp(2.0 - std::pow(2.0, track.height[f] / H), 0.0, 1.0);
      sum += track.speed[f] * weight;
      ++frames;
    }
  }
  return frames == 0 ? 0.0 : sum / frames;
}

}  // namespace motionstyle
