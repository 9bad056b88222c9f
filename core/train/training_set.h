// Windows of the cached training data as batches of tensors, with normalisation statistics
// computed on the training split and mirroring augmentation.
#pragma once

#include <torch/torch.h>

#include <random>
#include <utility>
#include <vector>

#include "core/motion/features.h"
#include "core/train/feature_cache.h"

namespace motionstyle {

// One batch of windows: everything normalised the way the networks see it.
struct WindowBatch {
  torch::Tensor features;  // [B, T, F] normalised pose features.
  torch::Tensor hip;       // [B, T, 4] hip velocity divided by hip_scale.
  torch::Tensor contacts;  // [B, T, 2] float 0/1.
  torch::Tensor styles;    // [B] int64 style label.
  torch::Tensor contents;  // [B] int64 content label.
  torch::Tensor mirrored;  // [B] bool: the window was mirrored (left and right swapped).
};

// What sample_matching() should draw, one entry per window.
struct WindowRequest {
  int content = 0;  // Content label.
  int style = 0;    // Style label.
  bool mirrored = false;
};

// Normalisation statistics taken from models already trained, in place of the cache's own: a
// fine-tune on wider data must see its windows the way the frozen networks it trains against
// (or starts from) were taught to.
struct PinnedStatistics {
  NormalizationStats features;
  std::vector<float> hip_scale;  // Per hip channel, as TrainingSet::hip_scale().
};

class TrainingSet {
 public:
  // `window` frames per sample; clips shorter than that are left out of sampling. Normalised by
  // the training split's own statistics, or by `pinned` where given. `style_balance` in [0, 1]
  // weighs the training windows a sample() draws from: 0 all alike, 1 each style alike (a style
  // with few clips drawn as often as one with many); between, each style's share grows as its
  // window count to the power 1 - style_balance.
  TrainingSet(FeatureCache cache, int window, const PinnedStatistics* pinned = nullptr,
              double style_balance = 0);

  int window() const { return window_; }
  const FeatureCache& cache() const { return cache_; }
  const NormalizationStats& feature_stats() const { return feature_stats_; }
  const std::vector<float>& hip_scale() const { return hip_scale_; }
  // Clips of a split that are at least one window long.
  const std::vector<int>& clips(Split split) const {
    return split == Split::kTrain ? train_clips_ : validation_clips_;
  }

  // `batch` windows drawn uniformly over all window positions of the split; each is mirrored
  // with probability `mirror_probability`.
  WindowBatch sample(std::mt19937& rng, int batch, Split split, double mirror_probability) const;

  // A style window for each window of `content`: with probability `paired`, of a style drawn
  // alike among those with a training take of that window's content (so that a real target
  // of the pair exists: sample_matching finds it), from any of that style's clips; otherwise
  // drawn as sample() draws. Each is mirrored with probability `mirror_probability`.
  WindowBatch sample_styles_for(std::mt19937& rng, const WindowBatch& content, double paired,
                                double mirror_probability) const;

  // One window per request, drawn uniformly over the window positions of the split's clips of
  // that (content, style): the real performance of a content in another style, since the data
  // is a grid of contents x styles. Returns the batch and, per request, whether such a clip
  // exists ([B] float 1/0; a window of a missing pair is left zero).
  std::pair<WindowBatch, torch::Tensor> sample_matching(std::mt19937& rng,
                                                        const std::vector<WindowRequest>& requests,
                                                        Split split) const;

  // Every non-overlapping window of the split, in order (for evaluation), `batch` at a time.
  std::vector<WindowBatch> sequential(Split split, int batch) const;

  // One window, normalised: clip index, first frame, mirrored or not.
  void window_into(int clip, int start, bool mirrored, float* out_features, float* out_hip,
                   float* out_contacts) const;

 private:
  // Window `start` of `clip` as row `i` of `b`, with its labels.
  void put_window(WindowBatch& b, int i, int clip, int start, bool mirrored) const;

  FeatureCache cache_;
  int window_;
  NormalizationStats feature_stats_;
  std::vector<float> hip_scale_;
  std::vector<int> train_clips_, validation_clips_;
  std::vector<long> train_offsets_, validation_offsets_;  // Cumulative window counts.
  // Cumulative draw weights of the training clips, with style_balance > 0 (else empty).
  std::vector<double> train_weight_offsets_;
  // The same lists per (content, style) pair, keyed content * styles + style, for each split.
  struct PairWindows {
    std::vector<int> clips;
    std::vector<long> offsets;
  };
  std::vector<PairWindows> train_pairs_, validation_pairs_;
  std::vector<PairWindows> train_styles_;          // Per style: its training clips.
  std::vector<std::vector<int>> styles_of_content_;  // Per content: the styles it was taken in (training).
};

}  // namespace motionstyle
