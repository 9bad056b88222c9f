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

std::vector<FootTrack> foot_tracks_above_floor(const FootJoints& feet) {
  std::vector<FootTrack> tracks;
  for (int pair = 0; pair < 2; ++pair) {  // Ankles (0, 2), then toes (1, 3).
    const int a = pair, b = pair + 2;
    std::vector<double> both(feet.height[a]);
    both.insert(both.end(), feet.height[b].begin(), feet.height[b].end());
    if (both.empty()) continue;
    std::nth_element(both.begin(), both.begin() + both.size() / 20, both.end());
    const double floor = both[both.size() / 20];
    for (int k : {a, b}) {
      FootTrack t;
      for (double h : feet.height[k]) t.height.push_back(h - floor);
      t.speed = feet.speed[k];
      tracks.push_back(std::move(t));
    }
  }
  return tracks;
}

}  // namespace motionstyle
