// Fixed-length windows over a clip, with overlap, and the weights to blend them back.
#pragma once

#include <vector>

namespace motionstyle {

// Where the windows of a clip start. The models see `window` frames at a time; consecutive
// windows overlap by at least `overlap` frames and the last one ends on the clip's last frame.
// A clip shorter than one window gets one window, padded by repeating its edge frames.
class WindowPlan {
 public:
  WindowPlan(int frames, int window, int overlap);

  int frames() const { return frames_; }
  int window() const { return window_; }
  int count() const { return static_cast<int>(starts_.size()); }
  int start(int index) const { return starts_[index]; }

  // The blending weight of frame `local` of window `index`: linear ramps at the window's inner
  // edges, normalised so that the weights of the windows covering each clip frame sum to 1.
  float weight(int index, int local) const;

  // Copies window `index` of `values` (frames x dimension) into `out_window` (window x
  // dimension), repeating the first/last frame where the window runs past the clip.
  void extract(const float* values, int dimension, int index, float* out_window) const;

  // Adds window `index` (window x dimension), weighted, into `out_values` (frames x dimension,
  // zeroed by the caller before the first window).
  void accumulate(const float* window_values, int dimension, int index, float* out_values) const;

 private:
  float raw_weight(int index, int local) const;

  int frames_, window_, overlap_;
  std::vector<int> starts_;
  std::vector<float> weight_sum_;  // Per clip frame: the sum of raw weights covering it.
};

}  // namespace motionstyle
