// The training loop shared by every model: resumable checkpoints, seeded sampling, progress
// with an ETA, a CSV of losses, and a final evaluation written into the model file.
#pragma once

#include <torch/torch.h>

#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/nn/checkpoint.h"
#include "core/train/training_set.h"

namespace motionstyle {

struct TrainerOptions {
  std::string work_dir;      // Checkpoints in progress, optimiser state, loss CSVs.
  std::string out_dir;       // Where the finished model file goes (e.g. models/default).
  int64_t steps = 1000;
  int batch = 32;
  double learning_rate = 1e-3;
  uint64_t seed = 1;
  int log_every = 50;
  int checkpoint_every = 500;
  // A model file of the same tag to take the weights from when there is no checkpoint to
  // resume (fine-tuning); the step count and the optimiser start afresh. Empty: random init.
  std::string init_weights;
  // Forward passes and losses under CPU autocast to bfloat16 (weights and optimiser stay fp32).
  bool autocast_bf16 = false;
};

using Losses = std::vector<std::pair<std::string, double>>;

// What one model contributes to the loop.
class ModelTrainer {
 public:
  virtual ~ModelTrainer() = default;
  virtual std::string tag() const = 0;                  // File stem and checkpoint tag.
  virtual std::string hyper_parameters() const = 0;     // JSON.
  virtual torch::nn::Module& module() = 0;
  virtual std::vector<torch::Tensor> parameters() = 0;  // What the optimiser updates.
  // One optimisation step's losses (the trainer does the backward pass on the first entry's
  // tensor): returns (total loss tensor, named scalar losses).
  virtual std::pair<torch::Tensor, Losses> loss(const TrainingSet& data, std::mt19937& rng,
                                                int batch, double progress) = 0;
  // Validation metrics as a JSON object (model in eval mode, no gradients).
  virtual std::string evaluate(const TrainingSet& data) = 0;
};

// Trains to `options.steps`, resuming from work_dir/<tag>.ckpt if it is there (otherwise
// starting from options.init_weights if given); writes the
// final model to out_dir/<tag>.ckpt. Returns the final validation metrics (JSON).
Result<std::string> run_training(ModelTrainer& trainer, const TrainingSet& data,
                                 const TrainerOptions& options);

// The header every model file of this training set shares.
nn::CheckpointInfo checkpoint_info_for(const TrainingSet& data, const std::string& tag,
                                       const std::string& hyper_parameters);

}  // namespace motionstyle
