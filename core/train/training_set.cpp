#include "core/train/training_set.h"

#include <algorithm>
#include <cmath>

namespace motionstyle {
namespace {

WindowBatch make_batch(int batch, int window, int dimension) {
  WindowBatch b;
  b.features = torch::empty({batch, window, dimension});
  b.hip = torch::empty({batch, window, 4});
  b.contacts = torch::empty({batch, window, 2});
  b.styles = torch::empty({batch}, torch::kInt64);
  b.contents = torch::empty({batch}, torch::kInt64);
  b.mirrored = torch::empty({batch}, torch::kBool);
  return b;
}

// Clip `clip` (of `frames` frames) joins a list of sampleable clips and its cumulative window counts.
void append_clip(int clip, int frames, int window, std::vector<int>& clips, std::vector<long>& offsets) {
  clips.push_back(clip);
  offsets.push_back((offsets.empty() ? 0 : offsets.back()) + frames - window + 1);
}

// A window position drawn uniformly over all of a list's windows: (clip, first frame).
std::pair<int, int> draw_window(std::mt19937& rng, const std::vector<int>& clips,
                                const std::vector<long>& offsets) {
  std::uniform_int_distribution<long> position(0, offsets.back() - 1);
  const long p = position(rng);
  const size_t k = std::upper_bound(offsets.begin(), offsets.end(), p) - offsets.begin();
  return {clips[k], static_cast<int>(p - (k == 0 ? 0 : offsets[k - 1]))};
}

// A clip drawn by its weight, then a window position uniformly within it.
std::pair<int, int> draw_weighted_window(std::mt19937& rng, const std::vector<int>& clips,
                                         const std::vector<long>& offsets,
                                         const std::vector<double>& weight_offsets) {
  std::uniform_real_distribution<double> position(0, weight_offsets.back());
  const size_t k = std::min(clips.size() - 1, static_cast<size_t>(std::upper_bound(weight_offsets.begin(),
                                                                                   weight_offsets.end(), position(rng)) -
                                                                  weight_offsets.begin()));
  const long windows = offsets[k] - (k == 0 ? 0 : offsets[k - 1]);
  std::uniform_int_distribution<long> start(0, windows - 1);
  return {clips[k], static_cast<int>(start(rng))};
}

}  // namespace

TrainingSet::TrainingSet(FeatureCache cache, int window, const PinnedStatistics* pinned,
                         double style_balance)
    : cache_(std::move(cache)), window_(window) {
  const size_t pairs = cache_.contents.size() * cache_.styles.size();
  train_pairs_.resize(pairs);
  validation_pairs_.resize(pairs);
  std::vector<double> hip_sum_squares(4, 0.0);
  long hip_frames = 0;
  for (size_t i = 0; i < cache_.clips.size(); ++i) {
    const CachedClip& clip = cache_.clips[i];
    const bool train = clip.split == Split::kTrain;
    if (train) {
      feature_stats_.accumulate(clip.features.data(), clip.frames, cache_.feature_dimension);
      for (int f = 0; f < clip.frames; ++f) {
        for (int c = 0; c < 4; ++c) hip_sum_squares[c] += clip.hip[f * 4 + c] * clip.hip[f * 4 + c];
      }
      hip_frames += clip.frames;
    }
    if (clip.frames < window_) continue;
    const int index = static_cast<int>(i);
    append_clip(index, clip.frames, window_, train ? train_clips_ : validation_clips_,
                train ? train_offsets_ : validation_offsets_);
    PairWindows& pair = (train ? train_pairs_ : validation_pairs_)[clip.content * cache_.styles.size() + clip.style];
    append_clip(index, clip.frames, window_, pair.clips, pair.offsets);
  }
  train_styles_.resize(cache_.styles.size());
  styles_of_content_.resize(cache_.contents.size());
  for (int clip : train_clips_) {
    const CachedClip& c = cache_.clips[clip];
    append_clip(clip, c.frames, window_, train_styles_[c.style].clips, train_styles_[c.style].offsets);
    std::vector<int>& styles = styles_of_content_[c.content];
    if (std::find(styles.begin(), styles.end(), c.style) == styles.end()) styles.push_back(c.style);
  }
  feature_stats_.finalize();
  // The hip velocity is only scaled, never shifted, so that scaling h by a factor (speed
  // control) scales the network input by the same factor.
  for (int c = 0; c < 4; ++c) {
    hip_scale_.push_back(std::max(1e-4f, static_cast<float>(std::sqrt(hip_sum_squares[c] / std::max(1L, hip_frames)))));
  }
  if (pinned) {
    feature_stats_ = pinned->features;
    hip_scale_ = pinned->hip_scale;
  }
  if (style_balance > 0 && !train_clips_.empty()) {
    std::vector<double> style_windows(cache_.styles.size(), 0.0);
    for (size_t k = 0; k < train_clips_.size(); ++k) {
      style_windows[cache_.clips[train_clips_[k]].style] += train_offsets_[k] - (k == 0 ? 0 : train_offsets_[k - 1]);
    }
    double total = 0;
    for (size_t k = 0; k < train_clips_.size(); ++k) {
      const double windows = train_offsets_[k] - (k == 0 ? 0 : train_offsets_[k - 1]);
      total += windows * std::pow(style_windows[cache_.clips[train_clips_[k]].style], -style_balance);
      train_weight_offsets_.push_back(total);
    }
  }
}

void TrainingSet::window_into(int clip_index, int start, bool mirrored, float* out_features,
                              float* out_hip, float* out_contacts) const {
  const CachedClip& clip = cache_.clips[clip_index];
  const int dimension = cache_.feature_dimension;
  const float* source = clip.features.data() + static_cast<size_t>(start) * dimension;
  if (mirrored) {
    cache_.mirror.mirror_features(source, window_, out_features);
  } else {
    std::copy(source, source + static_cast<size_t>(window_) * dimension, out_features);
  }
  feature_stats_.normalize(out_features, window_);
  for (int f = 0; f < window_; ++f) {
    const float* h = clip.hip.data() + static_cast<size_t>(start + f) * 4;
    const uint8_t* c = clip.contacts.data() + static_cast<size_t>(start + f) * 2;
    const float sign = mirrored ? -1.f : 1.f;  // Mirroring flips x and the yaw rate.
    out_hip[f * 4 + 0] = sign * h[0] / hip_scale_[0];
    out_hip[f * 4 + 1] = h[1] / hip_scale_[1];
    out_hip[f * 4 + 2] = h[2] / hip_scale_[2];
    out_hip[f * 4 + 3] = sign * h[3] / hip_scale_[3];
    out_contacts[f * 2 + 0] = mirrored ? c[1] : c[0];
    out_contacts[f * 2 + 1] = mirrored ? c[0] : c[1];
  }
}

void TrainingSet::put_window(WindowBatch& b, int i, int clip, int start, bool mirrored) const {
  window_into(clip, start, mirrored, b.features[i].data_ptr<float>(), b.hip[i].data_ptr<float>(),
              b.contacts[i].data_ptr<float>());
  b.styles[i] = cache_.clips[clip].style;
  b.contents[i] = cache_.clips[clip].content;
  b.mirrored[i] = mirrored;
}

WindowBatch TrainingSet::sample(std::mt19937& rng, int batch, Split split,
                                double mirror_probability) const {
  const auto& list = clips(split);
  const auto& offsets = split == Split::kTrain ? train_offsets_ : validation_offsets_;
  WindowBatch b = make_batch(batch, window_, cache_.feature_dimension);
  std::bernoulli_distribution mirror(mirror_probability);
  const bool weighted = split == Split::kTrain && !train_weight_offsets_.empty();
  for (int i = 0; i < batch; ++i) {
    const auto [clip, start] = weighted ? draw_weighted_window(rng, list, offsets, train_weight_offsets_)
                                        : draw_window(rng, list, offsets);
    put_window(b, i, clip, start, mirror(rng));
  }
  return b;
}

WindowBatch TrainingSet::sample_styles_for(std::mt19937& rng, const WindowBatch& content, double paired,
                                           double mirror_probability) const {
  const int batch = static_cast<int>(content.contents.size(0));
  WindowBatch b = make_batch(batch, window_, cache_.feature_dimension);
  std::bernoulli_distribution mirror(mirror_probability), pair(paired);
  const bool weighted = !train_weight_offsets_.empty();
  for (int i = 0; i < batch; ++i) {
    const std::vector<int>& styles = styles_of_content_[content.contents[i].item<int64_t>()];
    std::pair<int, int> drawn;
    if (!styles.empty() && pair(rng)) {
      const int style = styles[std::uniform_int_distribution<size_t>(0, styles.size() - 1)(rng)];
      drawn = draw_window(rng, train_styles_[style].clips, train_styles_[style].offsets);
    } else {
      drawn = weighted ? draw_weighted_window(rng, train_clips_, train_offsets_, train_weight_offsets_)
                       : draw_window(rng, train_clips_, train_offsets_);
    }
    put_window(b, i, drawn.first, drawn.second, mirror(rng));
  }
  return b;
}

std::pair<WindowBatch, torch::Tensor> TrainingSet::sample_matching(
    std::mt19937& rng, const std::vector<WindowRequest>& requests, Split split) const {
  const auto& pairs = split == Split::kTrain ? train_pairs_ : validation_pairs_;
  const int batch = static_cast<int>(requests.size());
  WindowBatch b = make_batch(batch, window_, cache_.feature_dimension);
  b.features.zero_();
  b.hip.zero_();
  b.contacts.zero_();
  torch::Tensor found = torch::zeros({batch});
  for (int i = 0; i < batch; ++i) {
    const WindowRequest& r = requests[i];
    b.styles[i] = r.style;
    b.contents[i] = r.content;
    b.mirrored[i] = r.mirrored;
    const size_t styles = cache_.styles.size();
    if (r.content < 0 || r.style < 0 || static_cast<size_t>(r.style) >= styles) continue;
    const size_t key = static_cast<size_t>(r.content) * styles + static_cast<size_t>(r.style);
    if (key >= pairs.size() || pairs[key].clips.empty()) continue;
    const auto [clip, start] = draw_window(rng, pairs[key].clips, pairs[key].offsets);
    window_into(clip, start, r.mirrored, b.features[i].data_ptr<float>(), b.hip[i].data_ptr<float>(),
                b.contacts[i].data_ptr<float>());
    found[i] = 1.0f;
  }
  return {std::move(b), found};
}

std::vector<WindowBatch> TrainingSet::sequential(Split split, int batch) const {
  std::vector<std::pair<int, int>> windows;  // (clip, start)
  for (int clip : clips(split)) {
    for (int s = 0; s + window_ <= cache_.clips[clip].frames; s += window_) windows.emplace_back(clip, s);
  }
  std::vector<WindowBatch> out;
  for (size_t first = 0; first < windows.size(); first += batch) {
    const int n = static_cast<int>(std::min<size_t>(batch, windows.size() - first));
    WindowBatch b = make_batch(n, window_, cache_.feature_dimension);
    for (int i = 0; i < n; ++i) {
      put_window(b, i, windows[first + i].first, windows[first + i].second, false);
    }
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace motionstyle
