// Example-based refinement (core/stylize/posture_refinement.h): the transfer's posture fitted
// toward its style clip, on the bundled models and real clips.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/evaluation/posture_classifier.h"
#include "core/motion/bvh.h"
#include "core/motion/clip.h"
#include "stylizer_test_support.h"

namespace motionstyle::testing {
namespace {

constexpr const char* kWalk = "dataset-2_walk_normal_001";
// A style of dataset 1 that the bundled models (dataset 2's seven styles) never learnt.
constexpr const char* kAngryWalk = "dataset-1_walk_angry_001";

const Stylizer& refining_stylizer() {
  static const std::shared_ptr<const Stylizer> kStylizer = [] {
    StylizerOptions options;
    options.refinement.steps = 120;
    auto s = Stylizer::Load(source_path("models/default"), options);
    if (!s.ok()) throw std::runtime_error(s.message());
    return s.value();
  }();
  return *kStylizer;
}

// Root mean square difference, cm, of two clips' posture statistics (per joint, the mean and
// spread of its local position) averaged over their 2 s windows.
double posture_distance(const Clip& a, const Clip& b) {
  const auto mean_statistics = [](const Clip& clip) {
    const auto windows = posture_statistics(analysed(clip).features);
    std::vector<double> mean(windows.at(0).size(), 0.0);
    for (const auto& w : windows)
      for (size_t i = 0; i < w.size(); ++i) mean[i] += w[i] / windows.size();
    return mean;
  };
  const std::vector<double> x = mean_statistics(a), y = mean_statistics(b);
  double sum = 0;
  for (size_t i = 0; i < x.size(); ++i) sum += (x[i] - y[i]) * (x[i] - y[i]);
  return std::sqrt(sum / x.size());
}

TransferRequest by_clip(const char* content, const char* style, StyleFactors factors = {}) {
  return {sample_input(content), {sample_input(style), ""}, std::nullopt, std::nullopt, factors, 1.0};
}

TEST(PostureRefinement, AClipOfAStyleNeverLearntMovesThePostureTowardIt) {
  auto plain = bundled_stylizer().transfer(by_clip(kWalk, kAngryWalk));
  auto refined = refining_stylizer().transfer(by_clip(kWalk, kAngryWalk));
  ASSERT_TRUE(plain.ok() && refined.ok()) << plain.message() << refined.message();
  const Clip style = load_sample(kAngryWalk), content = load_sample(kWalk);
  const double before = posture_distance(content, style);
  const double closed_plain = 1 - posture_distance(plain.value().clip, style) / before;
  const double closed_refined = 1 - posture_distance(refined.value().clip, style) / before;
  std::printf("posture distance to the angry clip %.2f cm; closed: %.2f by the network, %.2f refined\n", before,
              closed_plain, closed_refined);
  EXPECT_GT(closed_refined, closed_plain + 0.1);
}

TEST(PostureRefinement, KeepsTheContentsContactsAndPath) {
  auto plain = bundled_stylizer().transfer(by_clip(kWalk, kAngryWalk));
  auto refined = refining_stylizer().transfer(by_clip(kWalk, kAngryWalk));
  ASSERT_TRUE(plain.ok() && refined.ok()) << plain.message() << refined.message();
  const ClipAnalysis content = analysed(load_sample(kWalk)), out = analysed(refined.value().clip);
  const ContactChangeCounts counts = count_contact_changes(out.contacts, content.contacts);
  EXPECT_GE(counts.precision(), 0.95);
  EXPECT_GE(counts.recall(), 0.95);
  // The hip velocity is not refined: the path is the network's, within the foot lock's reach.
  const double plain_error = trajectory_error(analysed(plain.value().clip).root, content.root).xz_cm;
  EXPECT_LT(trajectory_error(out.root, content.root).xz_cm, plain_error + 1.0);
}

TEST(PostureRefinement, AClipOfAnotherMotionLendsItsStyleNotItsPose) {
  // A wave as the style of a walk: fitted toward the clip itself, its raised arms would leak
  // into the walk; the target is the walk plus what the style does to the wave.
  constexpr const char* kWave = "dataset-2_wave-both-hands_feminine_005";
  auto plain = bundled_stylizer().transfer(by_clip(kWalk, kWave));
  auto refined = refining_stylizer().transfer(by_clip(kWalk, kWave));
  ASSERT_TRUE(plain.ok() && refined.ok()) << plain.message() << refined.message();
  // The hands' mean height over the hips, cm, averaged over both hands and all frames.
  const auto hand_height = [](const Clip& clip) {
    const GlobalPoses poses = forward_kinematics(clip);
    const int hips = clip.skeleton->find("Hips");
    const int hands[2] = {clip.skeleton->find("Hand_L"), clip.skeleton->find("Hand_R")};
    double sum = 0;
    for (int f = 0; f < poses.frames; ++f)
      for (int hand : hands) sum += poses.position(f, hand).y - poses.position(f, hips).y;
    return sum / (2.0 * poses.frames);
  };
  const double wave = hand_height(load_sample(kWave)), walk = hand_height(plain.value().clip);
  std::printf("hands over the hips: wave %.1f cm, walk %.1f cm, refined walk %.1f cm\n", wave, walk,
              hand_height(refined.value().clip));
  ASSERT_GT(wave - walk, 10.0);
  EXPECT_LT(std::abs(hand_height(refined.value().clip) - walk), 0.1 * (wave - walk));
}

TEST(PostureRefinement, AContentTooLongToFitInTimeIsTheNetworksAlone) {
  // The walk played forwards and backwards in turn, seven times: over 60 s, past
  // limits::kMostRefinedWindows windows.
  Clip walk = load_sample(kWalk);
  const Clip back = time_reversed(walk);
  const size_t once = walk.values.size();
  for (int k = 1; k < 7; ++k) {
    const Clip& next = k % 2 ? back : load_sample(kWalk);
    walk.values.insert(walk.values.end(), next.values.begin(), next.values.begin() + once);
  }
  walk.frames *= 7;
  ASSERT_GT(walk.frames * walk.frame_time, 60.0);
  TransferRequest request{{walk, {}}, {sample_input(kAngryWalk), ""}, std::nullopt, std::nullopt, {}, 1.0};
  auto plain = bundled_stylizer().transfer(request);
  auto refined = refining_stylizer().transfer(request);
  ASSERT_TRUE(plain.ok() && refined.ok()) << plain.message() << refined.message();
  EXPECT_LT(mean_pose_distance(plain.value().clip, refined.value().clip), 1e-3);
}

TEST(PostureRefinement, AtStyleZeroTheAnswerIsTheNetworksAlone) {
  // The goal is the decoded posture moved `style` of the way: at 0 there is nothing to fit.
  auto plain = bundled_stylizer().transfer(by_clip(kWalk, kAngryWalk, {0, 0, 0}));
  auto refined = refining_stylizer().transfer(by_clip(kWalk, kAngryWalk, {0, 0, 0}));
  ASSERT_TRUE(plain.ok() && refined.ok()) << plain.message() << refined.message();
  EXPECT_LT(mean_pose_distance(plain.value().clip, refined.value().clip), 1e-3);
}

TransferRequest by_name(const char* content, const char* style) {
  return {sample_input(content), {std::nullopt, style}, std::nullopt, std::nullopt, {}, 1.0};
}

TEST(PostureRefinement, ANamedStyleByExampleComesNearerItsTakeThanTheNetworksReadingOfIt) {
  // The bundle's "angry" is dataset 1's angry walk, the sample, and its other takes
  // (models/default/styles/angry/): a style the networks never learnt, with a style code fitted
  // to dataset 1's angry takes. This walk's travel and ranges are nearest those of the angry
  // walk to the left (nearest_takes), which it is fitted toward.
  ASSERT_FALSE(refining_stylizer().style_learnt("angry"));
  auto clip_read = bundled_stylizer().transfer(by_clip(kWalk, kAngryWalk));  // The code read off the clip.
  auto code_fitted = bundled_stylizer().transfer(by_name(kWalk, "angry"));   // The fitted code, no fit.
  auto named = refining_stylizer().transfer(by_name(kWalk, "angry"));        // As the server answers.
  auto take = read_bvh_file(source_path("models/default/styles/angry/walk-left.bvh"));
  ASSERT_TRUE(clip_read.ok() && code_fitted.ok() && named.ok() && take.ok());
  const double read = posture_distance(clip_read.value().clip, take.value());
  const double fitted = posture_distance(code_fitted.value().clip, take.value());
  const double answered = posture_distance(named.value().clip, take.value());
  std::printf("posture distance to the angry walk to the left: %.2f cm read off the walk clip, %.2f with the fitted "
              "code, %.2f fitted toward the take too\n", read, fitted, answered);
  EXPECT_LT(fitted, read);
  EXPECT_LT(answered, fitted - 0.3);
}

TEST(PostureRefinement, ANamedStyleByExampleIsFittedTowardItsNearTakesTogether) {
  // The walk's nearest angry take is the walk to the left; the angry walk is within the margin
  // (RefinementOptions::take_margin) and is fitted toward too, at a smaller weight.
  StylizerOptions options;
  options.refinement.steps = 120;
  options.refinement.take_margin = 0;
  auto nearest_alone = Stylizer::Load(source_path("models/default"), options);
  ASSERT_TRUE(nearest_alone.ok()) << nearest_alone.message();
  auto alone = nearest_alone.value()->transfer(by_name(kWalk, "angry"));
  auto together = refining_stylizer().transfer(by_name(kWalk, "angry"));
  auto side_walk = read_bvh_file(source_path("models/default/styles/angry/walk-left.bvh"));
  ASSERT_TRUE(alone.ok() && together.ok() && side_walk.ok());
  const Clip walk = load_sample(kAngryWalk);
  std::printf("to the angry walk / walk to the left: %.2f / %.2f cm the nearest alone, %.2f / %.2f together\n",
              posture_distance(alone.value().clip, walk), posture_distance(alone.value().clip, side_walk.value()),
              posture_distance(together.value().clip, walk), posture_distance(together.value().clip, side_walk.value()));
  EXPECT_LT(posture_distance(together.value().clip, walk), posture_distance(alone.value().clip, walk) - 0.05);
}

// The bundle with its styles by example reduced to their walk (no NAME/ takes).
const Stylizer& walk_only_stylizer() {
  static const std::shared_ptr<const Stylizer> kStylizer = [] {
    namespace fs = std::filesystem;
    const fs::path bundle = source_path("models/default"), copy = fs::path(scratch_dir()) / "walk_only_models";
    fs::create_directories(copy / "styles");
    for (const auto& entry : fs::directory_iterator(bundle)) {
      if (entry.path().extension() == ".ckpt") fs::copy_file(entry.path(), copy / entry.path().filename());
    }
    for (const auto& entry : fs::directory_iterator(bundle / "styles")) {
      if (entry.is_regular_file()) fs::copy_file(entry.path(), copy / "styles" / entry.path().filename());
    }
    StylizerOptions options;
    options.refinement.steps = 120;
    auto s = Stylizer::Load(copy.string(), options);
    if (!s.ok()) throw std::runtime_error(s.message());
    return s.value();
  }();
  return *kStylizer;
}

TEST(PostureRefinement, ANamedStyleByExampleIsFittedTowardItsTakeOfTheContentsMotion) {
  // A wave asked to be angry: fitted toward dataset 1's angry goodbye wave
  // (models/default/styles/angry/bye.bvh), not left to the network as a walk's example leaves
  // it (the fit is gated off between motions).
  constexpr const char* kWave = "dataset-2_wave-both-hands_feminine_005";
  auto take = read_bvh_file(source_path("models/default/styles/angry/bye.bvh"));
  ASSERT_TRUE(take.ok()) << take.message();
  auto with_takes = refining_stylizer().transfer(by_name(kWave, "angry"));
  auto walk_only = walk_only_stylizer().transfer(by_name(kWave, "angry"));
  ASSERT_TRUE(with_takes.ok() && walk_only.ok()) << with_takes.message() << walk_only.message();
  const double before = posture_distance(load_sample(kWave), take.value());
  const double closed_takes = 1 - posture_distance(with_takes.value().clip, take.value()) / before;
  const double closed_walk = 1 - posture_distance(walk_only.value().clip, take.value()) / before;
  std::printf("posture distance to the angry wave %.2f cm; closed: %.2f with the walk alone, %.2f with the wave's take\n",
              before, closed_walk, closed_takes);
  // 0.38 against 0.32 (0.31 with the legs held at 0.3, RefinementOptions::leg_hold): the fit's
  // target is what the style does to the take, not the take's own performance of another wave.
  EXPECT_GT(closed_takes, closed_walk + 0.03);
  // And the content's contacts are kept, as for any answer at default factors.
  const ContactChangeCounts counts =
      count_contact_changes(analysed(with_takes.value().clip).contacts, analysed(load_sample(kWave)).contacts);
  EXPECT_GE(counts.precision(), 0.9);
  EXPECT_GE(counts.recall(), 0.9);
}

TEST(PostureRefinement, ALearntNamedStyleIsTheNetworksAlone) {
  ASSERT_TRUE(refining_stylizer().style_learnt("elderly"));
  auto refined = refining_stylizer().transfer(by_name(kWalk, "elderly"));
  auto plain = bundled_stylizer().transfer(by_name(kWalk, "elderly"));
  ASSERT_TRUE(refined.ok() && plain.ok());
  EXPECT_LT(mean_pose_distance(plain.value().clip, refined.value().clip), 1e-3);
}

TEST(PostureRefinement, AnInterpolationsStepsAreFittedAsTransfersAre) {
  // The steps share the content and the clip: the clip is rendered for them once.
  const InterpolateRequest sweep{sample_input(kWalk), {sample_input(kAngryWalk), ""}, {{0.5, 0, 0}, {1, 0, 0}}, 1.0};
  auto steps = refining_stylizer().interpolate(sweep);
  auto half = refining_stylizer().transfer(by_clip(kWalk, kAngryWalk, {0.5, 0, 0}));
  auto whole = refining_stylizer().transfer(by_clip(kWalk, kAngryWalk, {1, 0, 0}));
  ASSERT_TRUE(steps.ok() && half.ok() && whole.ok()) << steps.message();
  ASSERT_EQ(steps.value().size(), 2u);
  const double half_cm = mean_pose_distance(steps.value()[0].clip, half.value().clip);
  const double whole_cm = mean_pose_distance(steps.value()[1].clip, whole.value().clip);
  std::printf("interpolation against transfers: %.4f and %.4f cm\n", half_cm, whole_cm);
  EXPECT_LT(half_cm, 0.3);  // Batched with other rows than a transfer: rounding.
  EXPECT_LT(whole_cm, 0.3);
}

}  // namespace
}  // namespace motionstyle::testing
