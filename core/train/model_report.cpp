#include "core/train/model_report.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/metrics/contact_metrics.h"
#include "core/metrics/foot_skating.h"
#include "core/metrics/frechet.h"
#include "core/metrics/motion_fmd.h"
#include "core/motion/rotation.h"

namespace motionstyle {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

// Denormalised features of window `i` of a [B, T, F] tensor.
std::vector<float> window_features(const torch::Tensor& batch, int i, const NormalizationStats& stats) {
  const torch::Tensor w = batch[i].contiguous();
  std::vector<float> values(w.data_ptr<float>(), w.data_ptr<float>() + w.numel());
  stats.denormalize(values.data(), static_cast<int>(w.size(0)));
  return values;
}

ContactLabels labels_of(const torch::Tensor& contacts, int i) {
  const torch::Tensor c = contacts[i].contiguous();
  ContactLabels labels(c.size(0));
  for (int64_t f = 0; f < c.size(0); ++f) {
    labels[f] = {static_cast<uint8_t>(c[f][0].item<float>() > 0.5f), static_cast<uint8_t>(c[f][1].item<float>() > 0.5f)};
  }
  return labels;
}

// Mean joint position error (cm) and rotation error (degrees) between two feature windows.
std::pair<double, double> reconstruction_errors(const std::vector<float>& a, const std::vector<float>& b, int frames) {
  const int joints = static_cast<int>(feature_joint_names().size());
  double position = 0, rotation = 0;
  for (int f = 0; f < frames; ++f) {
    for (int j = 0; j < joints; ++j) {
      const float* x = a.data() + (static_cast<size_t>(f) * joints + j) * kFeaturesPerJoint;
      const float* y = b.data() + (static_cast<size_t>(f) * joints + j) * kFeaturesPerJoint;
      position += std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) + (x[2] - y[2]) * (x[2] - y[2]));
      std::array<double, 6> rx, ry;
      for (int i = 0; i < 6; ++i) { rx[i] = x[3 + i]; ry[i] = y[3 + i]; }
      rotation += angle_between(quat_from_matrix(matrix_from_six_d(rx)), quat_from_matrix(matrix_from_six_d(ry)));
    }
  }
  const double n = static_cast<double>(frames) * joints;
  return {position / n, rotation / n * kRadToDeg};
}

nlohmann::json measure_contact_net(const nn::ModelBundle& models, const std::vector<WindowBatch>& batches) {
  nlohmann::json out;
  for (double scale : {1.0, 0.5, 1.5}) {
    double correct = 0, total = 0;
    for (const WindowBatch& b : batches) {
      const torch::Tensor predicted = (models.contact_net()->forward(b.hip * scale) > 0).to(torch::kFloat);
      correct += (predicted == b.contacts).to(torch::kFloat).sum().item<double>();
      total += static_cast<double>(b.contacts.numel());
    }
    char key[32];
    std::snprintf(key, sizeof key, "accuracy_h_scaled_%.1f", scale);
    out[key] = correct / std::max(1.0, total);
  }
  return out;
}

nlohmann::json measure_manifold(const nn::ModelBundle& models, const std::vector<WindowBatch>& batches,
                                const ReportOptions& options) {
  const NormalizationStats& stats = models.feature_stats();
  const int velocity_dims = joint_velocity_dimension();
  ContactChangeCounts counts;
  GaussianFit data_velocities(velocity_dims), sample_velocities(velocity_dims);
  std::vector<FootTrack> data_tracks, sample_tracks;
  double position_error = 0, rotation_error = 0;
  long windows = 0;
  torch::manual_seed(options.seed);
  for (const WindowBatch& b : batches) {
    const int n = static_cast<int>(b.hip.size(0));
    const int frames = static_cast<int>(b.hip.size(1));
    const nn::LatentDistribution posterior = models.manifold()->encode(b.features, b.hip);
    const torch::Tensor reconstructed = models.manifold()->decode(b.hip, posterior.mean);
    for (int i = 0; i < n; ++i) {
      const std::vector<float> truth = window_features(b.features, i, stats);
      const auto [p, r] = reconstruction_errors(window_features(reconstructed, i, stats), truth, frames);
      position_error += p;
      rotation_error += r;
      add_joint_velocities(truth.data(), frames, &data_velocities);
      for (FootTrack& t : foot_tracks_above_floor(foot_joints_from_features(truth.data(), frames))) data_tracks.push_back(std::move(t));
    }
    for (int s = 0; s < options.prior_samples; ++s) {
      const torch::Tensor sampled = models.manifold()->decode(b.hip, torch::randn_like(posterior.mean));
      for (int i = 0; i < n; ++i) {
        const std::vector<float> motion = window_features(sampled, i, stats);
        const FootJoints feet = foot_joints_from_features(motion.data(), frames);
        counts += count_contact_changes(detect_contacts(feet, 1.0 / 30.0), labels_of(b.contacts, i));
        add_joint_velocities(motion.data(), frames, &sample_velocities);
        for (FootTrack& t : foot_tracks_above_floor(feet)) sample_tracks.push_back(std::move(t));
      }
    }
    windows += n;
  }
  return {{"protocol", "each validation window's hip velocity, " + std::to_string(options.prior_samples) +
                           " latents from the prior; contact changes matched within " +
                           std::to_string(kContactChangeTolerance) + " frames"},
          {"windows", windows},
          {"contact_precision", counts.precision()},
          {"contact_recall", counts.recall()},
          {"foot_skating", foot_skating(sample_tracks)},
          {"foot_skating_data", foot_skating(data_tracks)},
          {"fmd_joint_velocity", frechet_distance(sample_velocities.mean(), sample_velocities.covariance(),
                                                  data_velocities.mean(), data_velocities.covariance())},
          {"reconstruction_position_cm", position_error / std::max(1L, windows)},
          {"reconstruction_rotation_deg", rotation_error / std::max(1L, windows)}};
}

nlohmann::json measure_classifier(const nn::ModelBundle& models, const std::vector<WindowBatch>& batches) {
  double correct = 0, total = 0;
  for (const WindowBatch& b : batches) {
    correct += (models.style_classifier()->forward(b.features).argmax(1) == b.styles).sum().item<double>();
    total += static_cast<double>(b.styles.size(0));
  }
  return {{"accuracy", correct / std::max(1.0, total)}, {"windows", total}};
}

int64_t parameter_count(const torch::nn::Module& module) {
  int64_t n = 0;
  for (const auto& p : module.parameters()) n += p.numel();
  return n;
}

}  // namespace

std::string measure_models(const nn::ModelBundle& models, const TrainingSet& data, const ReportOptions& options) {
  torch::InferenceMode guard;
  const std::vector<WindowBatch> batches = data.sequential(Split::kValidation, 64);
  nlohmann::json report;
  report["validation_clips"] = data.clips(Split::kValidation).size();
  report["contact_net"] = measure_contact_net(models, batches);
  report["manifold"] = measure_manifold(models, batches, options);
  report["style_classifier"] = measure_classifier(models, batches);
  report["parameters"] = {{"contact_net", parameter_count(*models.contact_net())},
                          {"manifold", parameter_count(*models.manifold())},
                          {"style_classifier", parameter_count(*models.style_classifier())}};
  if (!models.transfer_net().is_empty()) {
    report["parameters"]["transfer_net"] = parameter_count(*models.transfer_net());
  }
  return report.dump(2);
}

}  // namespace motionstyle
