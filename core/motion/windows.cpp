#include "core/motion/windows.h"

#include <algorithm>
#include <cstring>

namespace motionstyle {

WindowPlan::WindowPlan(int frames, int window, int overlap)
    : frames_(frames), window_(std::max(1, window)), overlap_(std::clamp(overlap, 0, window_ - 1)) {
  if (frames_ <= window_) {
    starts_.push_back(0);
  } else {
    // Spread the windows evenly so that no overlap is smaller than asked for.
    const int hop = window_ - overlap_;
    const int count = (frames_ - window_ + hop - 1) / hop + 1;
    for (int k = 0; k < count; ++k) {
      starts_.push_back(static_cast<int>(static_cast<long>(k) * (frames_ - window_) / (count - 1)));
    }
  }
  weight_sum_.assign(std::max(frames_, 0), 0.f);
  for (int k = 0; k < count(); ++k) {
    for (int i = 0; i < window_ && starts_[k] + i < frames_; ++i) {
      weight_sum_[starts_[k] + i] += raw_weight(k, i);
    }
  }
}

float WindowPlan::raw_weight(int index, int local) const {
  if (overlap_ == 0) return 1.f;
  float w = 1.f;
  // Ramps at the window's inner edges; the clip's own first and last frames are not faded.
  if (index > 0) w = std::min(w, (local + 0.5f) / overlap_);
  if (index + 1 < count()) w = std::min(w, (window_ - local - 0.5f) / overlap_);
  return w;
}

float WindowPlan::weight(int index, int local) const {
  const int frame = starts_[index] + local;
  if (frame >= frames_) return 0.f;  // Padding past the clip's end.
  return raw_weight(index, local) / weight_sum_[frame];
}

void WindowPlan::extract(const float* values, int dimension, int index, float* out_window) const {
  for (int i = 0; i < window_; ++i) {
    const int frame = std::clamp(starts_[index] + i, 0, frames_ - 1);
    std::memcpy(out_window + static_cast<size_t>(i) * dimension,
                values + static_cast<size_t>(frame) * dimension, sizeof(float) * dimension);
  }
}

void WindowPlan::accumulate(const float* window_values, int dimension, int index,
                            float* out_values) const {
  for (int i = 0; i < window_; ++i) {
    const int frame = starts_[index] + i;
    if (frame >= frames_) break;
    const float w = weight(index, i);
    const float* src = window_values + static_cast<size_t>(i) * dimension;
    float* dst = out_values + static_cast<size_t>(frame) * dimension;
    for (int d = 0; d < dimension; ++d) dst[d] += w * src[d];
  }
}

}  // namespace motionstyle
