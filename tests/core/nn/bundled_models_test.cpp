// The trained models shipped in models/default, run on the real sample clips.
#include <gtest/gtest.h>

#include "core/motion/analysis.h"
#include "core/motion/windows.h"
#include "core/nn/model_bundle.h"
#include "test_support.h"

namespace motionstyle {
namespace {

const nn::ModelBundle& bundled() {
  static const std::shared_ptr<const nn::ModelBundle> models = [] {
    auto loaded = nn::ModelBundle::Load(testing::source_path("models/default"));
    if (!loaded.ok()) throw std::runtime_error(loaded.message());
    return loaded.value();
  }();
  return *models;
}

// A clip's normalised windows: features [W, 60, F], hip [W, 60, 4], and the plan to blend back.
struct ClipWindows {
  ClipAnalysis analysis;
  WindowPlan plan;
  torch::Tensor features, hip;
};

ClipWindows windows_of(const std::string& name) {
  const nn::ModelBundle& m = bundled();
  ClipAnalysis a = analyse_clip(testing::load_sample(name)).value();
  const int frames = a.features.frames, dim = a.features.dimension, window = m.window();
  std::vector<float> features = a.features.values;
  m.feature_stats().normalize(features.data(), frames);
  std::vector<float> hip(static_cast<size_t>(frames) * 4);
  for (int f = 0; f < frames; ++f) {
    const double v[4] = {a.hip.velocity[f].x, a.hip.velocity[f].y, a.hip.velocity[f].z, a.hip.yaw_rate[f]};
    for (int c = 0; c < 4; ++c) hip[f * 4 + c] = static_cast<float>(v[c] / m.hip_scale()[c]);
  }
  WindowPlan plan(frames, window, window / 4);
  torch::Tensor wf = torch::empty({plan.count(), window, dim});
  torch::Tensor wh = torch::empty({plan.count(), window, 4});
  for (int k = 0; k < plan.count(); ++k) {
    plan.extract(features.data(), dim, k, wf[k].data_ptr<float>());
    plan.extract(hip.data(), 4, k, wh[k].data_ptr<float>());
  }
  return {std::move(a), plan, wf, wh};
}

TEST(BundledModels, LoadAndAgreeOnTheirInputs) {
  const nn::ModelBundle& m = bundled();
  EXPECT_EQ(m.styles().size(), 7u);
  EXPECT_EQ(m.window(), 60);
  EXPECT_EQ(m.feature_stats().dimension(), 252);
}

TEST(BundledModels, ContactNetReproducesTheLabelsOfAWalk) {
  torch::InferenceMode guard;
  const ClipWindows w = windows_of("dataset-2_walk_normal_001");
  const torch::Tensor logits = bundled().contact_net()->forward(w.hip).contiguous();
  std::vector<float> blended(static_cast<size_t>(w.plan.frames()) * 2, 0.f);
  for (int k = 0; k < w.plan.count(); ++k) w.plan.accumulate(logits[k].data_ptr<float>(), 2, k, blended.data());
  int correct = 0;
  for (int f = 0; f < w.plan.frames(); ++f) {
    for (int foot = 0; foot < 2; ++foot) correct += (blended[f * 2 + foot] > 0) == (w.analysis.contacts[f][foot] != 0);
  }
  EXPECT_GE(correct / (2.0 * w.plan.frames()), 0.85);
}

TEST(BundledModels, GiveFiniteOutputsOfTheRightShapeOnEverySample) {
  torch::InferenceMode guard;
  const nn::ModelBundle& m = bundled();
  for (const std::string& name : testing::sample_names()) {
    const ClipWindows w = windows_of(name);
    const int64_t n = w.plan.count();
    const torch::Tensor contacts = m.contact_net()->forward(w.hip);
    EXPECT_EQ(contacts.sizes(), (std::vector<int64_t>{n, 60, 2})) << name;
    const nn::LatentDistribution z = m.manifold()->encode(w.features, w.hip);
    const torch::Tensor motion = m.manifold()->decode(w.hip, z.mean);
    EXPECT_EQ(motion.sizes(), (std::vector<int64_t>{n, 60, 252})) << name;
    const torch::Tensor styles = m.style_classifier()->forward(w.features);
    EXPECT_EQ(styles.sizes(), (std::vector<int64_t>{n, 7})) << name;
    for (const torch::Tensor& t : {contacts, z.mean, z.log_var, motion, styles}) {
      EXPECT_TRUE(torch::isfinite(t).all().item<bool>()) << name;
    }
    if (!m.transfer_net().is_empty()) {
      const nn::TransferCodes codes{m.transfer_net()->encode_style(w.features),
                                    m.transfer_net()->encode_contact_timing(torch::sigmoid(contacts), w.hip),
                                    m.transfer_net()->encode_trajectory(w.hip)};
      const nn::TransferOutput out = m.transfer_net()->decode(codes, 60);
      EXPECT_TRUE(torch::isfinite(m.manifold()->decode(out.hip, out.latent)).all().item<bool>()) << name;
    }
  }
}

}  // namespace
}  // namespace motionstyle
