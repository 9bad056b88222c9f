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

namespace {

double ground_distance(const Vec3& a, const Vec3& b) { return std::hypot(a.x - b.x, a.z - b.z); }

// The farthest joint `j` gets on the ground from where it was at frame `begin`, over [begin, end).
double wander(const GlobalPoses& poses, int j, int begin, int end) {
  double farthest = 0;
  for (int f = begin; f < end; ++f) farthest = std::max(farthest, ground_distance(poses.position(f, j), poses.position(begin, j)));
  return farthest;
}

}  // namespace

double planted_foot_drift(const GlobalPoses& poses, const BodyJoints& body, const ContactLabels& planted) {
  const int frames = std::min(poses.frames, static_cast<int>(planted.size()));
  const int ankles[2] = {body.ankle_left, body.ankle_right}, toes[2] = {body.toe_left, body.toe_right};
  double sum = 0;
  int stances = 0;
  for (int foot = 0; foot < 2; ++foot) {
    for (const ContactSegment& stance : contact_segments(planted, foot, frames)) {
      if (stance.frames() < kMinimumStanceFrames) continue;
      sum += std::min(wander(poses, ankles[foot], stance.begin, stance.end),
                      wander(poses, toes[foot], stance.begin, stance.end));
      ++stances;
    }
  }
  return stances == 0 ? -1.0 : sum / stances;
}

}  // namespace motionstyle
