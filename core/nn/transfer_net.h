// The style transfer network (the paper's Fig. 3): a style encoder (z_s), a contact-timing
// encoder (z_ct) and a trajectory CNN over hip velocity only (z_tj); z_ct and z_tj are fused
// into a content feature, modulated by z_s through AdaIN, and a transformer predicts the hip
// velocity H and the latent z that the frozen manifold decoder turns into motion.
#pragma once

#include <torch/torch.h>

#include "core/nn/layers.h"

namespace motionstyle::nn {

struct TransferNetOptions {
  int64_t feature_dim = 252;
  int64_t hip_channels = 4;
  int64_t style_dim = 128;        // z_s.
  int64_t code_channels = 64;     // Channels of z_ct and z_tj (each at a quarter of the frame rate).
  int64_t model_dim = 128;
  int64_t heads = 4;
  int64_t layers = 2;
  int64_t feedforward = 256;
  int64_t latent_tokens = 4;      // Must match the manifold's latent.
  int64_t latent_dim = 32;
  int64_t max_frames = 240;
  double dropout = 0.1;
  // z_s also scales and shifts the transformer's output per channel and adds an offset to the
  // latent, both zero at initialisation: through the two AdaINs alone the style reaches the
  // latent only after the content's features have been mixed over time, and the outputs'
  // posture stays near the average of a style (a latent fitted to the real clip on the
  // content's own h comes within 0.35 cm of its posture, the network within 1.25; but the
  // fitted latents lie far from those the encoder gives real motion, RMS 2.4 against 0.3:
  // `motionstyle-train probe`).
  bool style_to_output = false;
  // > 1: the trajectory encoder reads h averaged over this many frames (odd; 31 is about a
  // walker's stride), so z_tj carries the path without the stride's rise and fall. It tested
  // whether the content's own steps reach H through z_tj when the timing is another clip's
  // (f_delta(H) counts 1.19x the requested touch-downs): with it H counted the same, and style
  // and path were worse (docs/EVALUATION.md, sixth session). 0: h as it is, as in the paper.
  int64_t trajectory_smoothing = 0;
};

// What the three encoders extract; each factor interpolates between two clips' codes.
struct TransferCodes {
  torch::Tensor style;           // z_s  [B, style_dim]
  torch::Tensor contact_timing;  // z_ct [B, code_channels, T/4]
  torch::Tensor trajectory;      // z_tj [B, code_channels, T/4]
};

struct TransferOutput {
  torch::Tensor hip;     // H [B, T, 4], normalised like the manifold's condition.
  torch::Tensor latent;  // z [B, latent_tokens, latent_dim].
};

class TransferNetImpl : public torch::nn::Module {
 public:
  explicit TransferNetImpl(const TransferNetOptions& options = {});

  torch::Tensor encode_style(const torch::Tensor& features);  // [B, T, F] -> z_s
  // contact_probability [B, T, 2] = sigmoid(f_delta(hip)); hip [B, T, 4] -> z_ct. The hip
  // velocity is divided by its own RMS over the window first, so z_ct sees timing, not speed.
  torch::Tensor encode_contact_timing(const torch::Tensor& contact_probability, const torch::Tensor& hip);
  torch::Tensor encode_trajectory(const torch::Tensor& hip);  // [B, T, 4] -> z_tj
  TransferOutput decode(const TransferCodes& codes, int64_t frames);

  const TransferNetOptions& options() const { return options_; }

 private:
  TransferNetOptions options_;
  torch::nn::Sequential style_convs_{nullptr}, timing_convs_{nullptr}, trajectory_convs_{nullptr};
  torch::nn::Linear style_out_{nullptr}, style_to_adain_{nullptr};
  torch::nn::Conv1d fuse1_{nullptr}, fuse2_{nullptr};
  torch::nn::TransformerEncoder transformer_{nullptr};
  PositionalEncoding positions_{nullptr};
  torch::nn::Linear hip_head_{nullptr}, latent_head_{nullptr};
  torch::nn::Linear style_to_output_{nullptr}, style_to_latent_{nullptr};  // With style_to_output.
};
TORCH_MODULE(TransferNet);

// Linear interpolation of two clips' codes: 0 keeps `from`, 1 takes `to`, per factor.
TransferCodes mix_codes(const TransferCodes& from, const TransferCodes& to, double style,
                        double contact_timing, double trajectory);

}  // namespace motionstyle::nn
