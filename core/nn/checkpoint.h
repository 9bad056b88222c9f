// Self-describing, versioned model files: a JSON header (what the model is, its
// hyper-parameters, normalisation statistics, skeleton, training data and steps) followed by the
// weights and a checksum. Loading a file of another version, tag or skeleton fails saying so.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/motion/features.h"
#include "core/motion/status.h"

namespace torch::nn {
class Module;
}

namespace motionstyle::nn {

constexpr uint32_t kCheckpointFormatVersion = 1;

struct CheckpointInfo {
  std::string tag;                      // Which model: "contact_net", "manifold", ...
  uint32_t format_version = kCheckpointFormatVersion;
  std::string hyper_parameters;         // The model's options, as a JSON object.
  NormalizationStats features;          // Pose-feature mean and std (training split).
  std::vector<float> hip_scale;         // Divisor per hip channel (x, y, z, yaw rate).
  std::vector<std::string> joints;      // Feature joint names, in feature order.
  std::vector<std::string> styles;      // Style label names, in label order.
  std::string data_hash;                // dataset_hash() of the training data.
  int64_t steps = 0;                    // Optimiser steps taken.
  int window = 60;                      // Frames per training window (30 fps).
  std::string training;                 // Free-form JSON: losses, wall time, seed, ...
};

// Writes header and weights through a temporary file and a rename.
Status save_checkpoint(const std::string& path, const CheckpointInfo& info,
                       const torch::nn::Module& module);

// A model file read into memory and checked (magic, format version, checksum of the whole
// file), its header parsed: read once, then both described and loaded.
struct CheckpointFile {
  std::string path;
  CheckpointInfo info;
  std::string weights;  // The serialised weights, as stored.
};
Result<CheckpointFile> read_checkpoint(const std::string& path);

// Reads and checks the header only: magic, format version, checksum of the whole file.
Result<CheckpointInfo> read_checkpoint_info(const std::string& path);

// Loads the weights into `module`, which must have been built from the file's hyper-parameters.
// `expected_tag` guards against loading, say, a manifold file as a contact net. On failure the
// module's weights are unspecified: load into a freshly built module and drop it on error.
Status load_checkpoint_weights(const std::string& path, const std::string& expected_tag,
                               torch::nn::Module& module);
// The same from a file already read.
Status load_checkpoint_weights(const CheckpointFile& file, const std::string& expected_tag,
                               torch::nn::Module& module);

// For fine-tuning a larger model from a smaller one's file: every tensor the file holds is
// loaded (shapes checked), and those it lacks keep their initialisation; their names are
// returned. The file must not hold tensors the model lacks.
Result<std::vector<std::string>> load_checkpoint_weights_into_larger(const std::string& path,
                                                                      const std::string& expected_tag,
                                                                      torch::nn::Module& module);

}  // namespace motionstyle::nn
