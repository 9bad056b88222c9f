#include "core/motion/gait_loop.h"

#include <algorithm>

namespace motionstyle {
namespace {

// Frames on each side of a seam whose hip velocities are compared.
constexpr int kSeamFrames = 2;
// Spans of at most this many strides are tried: the search costs strides x this x a span's
// frames, which for a 10 min timing clip and every pair of touch-downs would be billions.
constexpr int kMostLoopedStrides = 8;

// Mean squared difference of the hip velocity around frames a and b (frames x channels).
double seam_jump(const std::vector<float>& hip, int channels, int length, int a, int b) {
  double sum = 0;
  int count = 0;
  for (int k = -kSeamFrames; k <= kSeamFrames; ++k) {
    if (a + k < 0 || b + k < 0 || a + k >= length || b + k >= length) continue;
    for (int c = 0; c < channels; ++c) {
      const double d = hip[static_cast<size_t>(a + k) * channels + c] - hip[static_cast<size_t>(b + k) * channels + c];
      sum += d * d;
      ++count;
    }
  }
  return count > 0 ? sum / count : 0;
}

}  // namespace

std::vector<int> gait_looped_frames(const ContactLabels& labels, const std::vector<float>& hip, int channels,
                                    int frames) {
  const ContactLabels contacts = without_brief_runs(labels);  // A flicker is no touch-down.
  const int length = std::min(static_cast<int>(contacts.size()), static_cast<int>(hip.size()) / std::max(1, channels));
  std::vector<int> out(static_cast<size_t>(frames));
  if (length == 0) return out;
  if (frames <= length) {  // Long enough: the clip as it is.
    for (int f = 0; f < frames; ++f) out[f] = f;
    return out;
  }
  // The span [first, last) of whole strides (as long as from one touch-down of a foot to a later
  // one) whose ends are most alike: its seam may lie anywhere in the stride, as long as the two
  // ends are at the same point of it, so that it need not cut where the hips jolt (a touch-down).
  int first = 0, last = 0;
  double best = 0;
  for (int foot = 0; foot < 2; ++foot) {
    std::vector<int> touch_downs;
    for (int f = 1; f < length; ++f) {
      if (contacts[f][foot] && !contacts[f - 1][foot]) touch_downs.push_back(f);
    }
    for (size_t i = 0; i < touch_downs.size(); ++i) {
      for (size_t j = i + 1; j < touch_downs.size() && j <= i + kMostLoopedStrides; ++j) {
        const int period = touch_downs[j] - touch_downs[i];
        for (int a = touch_downs[i]; a < touch_downs[j] && a + period < length; ++a) {
          const double jump = seam_jump(hip, channels, length, a, a + period);
          const bool alike = last > first && jump <= best * 1.1 + 1e-12 && jump >= best * 0.9;
          if (last <= first || (alike ? period > last - first : jump < best)) first = a, last = a + period, best = jump;
        }
      }
    }
  }
  if (last <= first) first = 0, last = length;  // No whole stride: the clip repeats whole.
  for (int f = 0; f < frames; ++f) out[f] = f < last ? f : first + (f - last) % (last - first);
  return out;
}

}  // namespace motionstyle
