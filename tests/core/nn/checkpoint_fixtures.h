// Checkpoint headers for tests: plausible statistics for the 21-joint feature layout.
#pragma once

#include <string>

#include "core/nn/checkpoint.h"

namespace motionstyle::nn::testing {

inline CheckpointInfo checkpoint_info(const std::string& tag, const std::string& hyper_parameters,
                                      float mean = 0.f, float std = 1.f) {
  CheckpointInfo info;
  info.tag = tag;
  info.hyper_parameters = hyper_parameters;
  info.features = NormalizationStats(std::vector<float>(252, mean), std::vector<float>(252, std));
  info.hip_scale = {1, 1, 1, 1};
  info.joints = feature_joint_names();
  info.styles = {"a", "b"};
  info.data_hash = "0123456789abcdef";
  return info;
}

}  // namespace motionstyle::nn::testing
