// A binary cache of every clip's features, hip velocity and contacts, so that training starts
// in about a second instead of re-reading hundreds of megabytes of BVH.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/motion/feature_mirror.h"
#include "core/train/dataset.h"

namespace motionstyle {

struct CachedClip {
  std::string name;
  int style = 0;    // Index into FeatureCache::styles.
  int content = 0;  // Index into FeatureCache::contents.
  Split split = Split::kTrain;
  int frames = 0;                 // At 30 fps.
  std::vector<float> features;    // frames x FeatureCache::feature_dimension.
  std::vector<float> hip;         // frames x 4: velocity x, y, z (cm/frame), yaw rate (rad/frame).
  std::vector<uint8_t> contacts;  // frames x 2: left, right.
};

struct FeatureCache {
  static constexpr uint32_t kFormatVersion = 1;

  std::string data_hash;             // dataset_hash() of the index it was built from.
  int feature_dimension = 0;
  std::vector<std::string> styles;   // Label names.
  std::vector<std::string> contents;
  FeatureMirror mirror;              // To augment with mirrored copies at load time.
  std::vector<CachedClip> clips;

  long total_frames() const;
};

// Reads and analyses every clip of `index` on `threads` threads. Fails on the first clip that
// does not read, naming it. `progress(done, total)` is called as clips finish (from any thread).
Result<FeatureCache> build_feature_cache(const DatasetIndex& index, int threads,
                                         const std::function<void(int, int)>& progress = {});

Status save_feature_cache(const FeatureCache& cache, const std::string& path);
// Fails, saying why, on a missing, truncated, foreign or other-version file.
Result<FeatureCache> load_feature_cache(const std::string& path);

}  // namespace motionstyle
