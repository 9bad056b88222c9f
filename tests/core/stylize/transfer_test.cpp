#include <gtest/gtest.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "core/evaluation/proportions.h"
#include "core/metrics/foot_skating.h"
#include "core/motion/resample.h"
#include "core/stylize/quality_report.h"
#include "stylizer_test_support.h"

namespace motionstyle::testing {
namespace {

constexpr const char* kWalk = "dataset-2_walk_normal_001";
constexpr const char* kElderly = "dataset-2_walk_elderly_002";
constexpr const char* kWave = "dataset-2_wave-both-hands_feminine_005";
constexpr const char* kTurn = "dataset-2_walk-turn-left_exhausted_004";
constexpr const char* kRun = "dataset-2_run_active_003";

bool all_finite(const Clip& clip) {
  return std::all_of(clip.values.begin(), clip.values.end(), [](double v) { return std::isfinite(v); });
}

TEST(Transfer, KeepsTheContentsSkeletonLengthAndRate) {
  const MotionInput content = sample_input(kWalk);
  TransferRequest request{content, {std::nullopt, "elderly"}, std::nullopt, std::nullopt, {}, 1.0};
  auto result = bundled_stylizer().transfer(request);
  ASSERT_TRUE(result.ok()) << result.message();
  const StylizedMotion& out = result.value();
  EXPECT_EQ(out.clip.skeleton, content.clip.skeleton);  // Hierarchy, offsets, channel order.
  EXPECT_EQ(out.clip.frames, content.clip.frames);
  EXPECT_DOUBLE_EQ(out.clip.frame_time, content.clip.frame_time);
  EXPECT_EQ(out.clip.values.size(), content.clip.values.size());
  EXPECT_TRUE(all_finite(out.clip));
  EXPECT_EQ(static_cast<int>(out.contacts.size()), out.clip.frames);
  EXPECT_GT(mean_pose_distance(out.clip, content.clip), 0.5);  // It did change something.
}

TEST(Transfer, StyleByClipWorksAndUnknownNamesFail) {
  TransferRequest request{sample_input(kWalk), {sample_input(kElderly), ""}, std::nullopt, std::nullopt, {}, 1.0};
  EXPECT_TRUE(bundled_stylizer().transfer(request).ok());
  request.style = {std::nullopt, "grumpy"};
  auto bad = bundled_stylizer().transfer(request);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("grumpy"), std::string::npos);
  // One bundled clip per style label, and the other names are styles by example.
  const auto& labels = bundled_stylizer().style_labels();
  int learnt = 0;
  for (const std::string& name : bundled_stylizer().style_names()) {
    const bool label = std::find(labels.begin(), labels.end(), name) != labels.end();
    EXPECT_EQ(bundled_stylizer().style_learnt(name), label) << name;
    learnt += label;
  }
  EXPECT_EQ(learnt, static_cast<int>(labels.size()));
}

TEST(Transfer, FactorZeroGivesBackTheContentsContactsAndPath) {
  const MotionInput content = sample_input(kWalk);
  TransferRequest request{content, {std::nullopt, "elderly"}, std::nullopt, std::nullopt, {0, 0, 0}, 1.0};
  auto result = bundled_stylizer().transfer(request);
  ASSERT_TRUE(result.ok()) << result.message();
  const ClipAnalysis in = analysed(content.clip), out = analysed(result.value().clip);
  const ContactChangeCounts counts = count_contact_changes(out.contacts, in.contacts);
  EXPECT_GE(counts.precision(), 0.7);
  EXPECT_GE(counts.recall(), 0.8);
  // The predicted H integrates with some drift: within 5% of the distance walked (~9 m here).
  const TrajectoryError e = trajectory_error(out.root, in.root);
  EXPECT_LT(e.xz_cm, 0.05 * path_length(in.root));
  EXPECT_LT(e.angle_rad, 0.1);
}

TEST(Transfer, SpeedScaleChangesThePathLengthAndKeepsTheContacts) {
  const MotionInput content = sample_input(kWalk);
  TransferRequest request{content, {std::nullopt, "normal"}, std::nullopt, std::nullopt, {}, 1.0};
  auto normal = bundled_stylizer().transfer(request);
  // x1.3: at x1.5 the manifold keeps only ~60% of the touch-downs (docs/EVALUATION.md).
  request.speed_scale = 1.3;
  auto fast = bundled_stylizer().transfer(request);
  ASSERT_TRUE(normal.ok() && fast.ok());
  const ClipAnalysis a = analysed(normal.value().clip), b = analysed(fast.value().clip);
  EXPECT_NEAR(path_length(b.root) / path_length(a.root), 1.3, 0.1);
  const ContactChangeCounts counts = count_contact_changes(b.contacts, a.contacts);
  EXPECT_GE(counts.recall(), 0.6);
}

TEST(Transfer, InterpolationIsContinuousInTheFactor) {
  InterpolateRequest request{sample_input(kWalk), {sample_input(kElderly), ""},
                             {{0, 0, 0}, {0.45, 0, 0}, {0.5, 0, 0}, {0.55, 0, 0}, {1, 0, 0}}, 1.0};
  auto result = bundled_stylizer().interpolate(request);
  ASSERT_TRUE(result.ok()) << result.message();
  const auto& steps = result.value();
  ASSERT_EQ(steps.size(), 5u);
  const double whole = mean_pose_distance(steps[0].clip, steps[4].clip);
  EXPECT_GT(whole, 0.5);
  EXPECT_LT(mean_pose_distance(steps[1].clip, steps[2].clip), 0.25 * whole);
  EXPECT_LT(mean_pose_distance(steps[2].clip, steps[3].clip), 0.25 * whole);
}

TEST(Transfer, BatchedRequestsMatchSingleOnesAndFailAlone) {
  const TransferRequest a{sample_input(kWalk), {std::nullopt, "elderly"}, std::nullopt, std::nullopt, {}, 1.0};
  const TransferRequest b{sample_input(kElderly), {std::nullopt, "youthful"}, std::nullopt, std::nullopt, {1, 1, 0}, 1.2};
  TransferRequest bad = a;
  bad.factors.style = 2.0;
  const auto batched = bundled_stylizer().transfer(std::vector<TransferRequest>{a, bad, b});
  ASSERT_EQ(batched.size(), 3u);
  ASSERT_TRUE(batched[0].ok() && batched[2].ok());
  EXPECT_FALSE(batched[1].ok());
  auto single = bundled_stylizer().transfer(b);
  ASSERT_TRUE(single.ok());
  EXPECT_LT(mean_pose_distance(single.value().clip, batched[2].value().clip), 1e-3);
}

TEST(Transfer, OtherFrameRatesComeBackAtTheirOwnRate) {
  const Clip at60 = resample(load_sample(kWalk), 1.0 / 60.0);
  TransferRequest request{{at60, {}}, {std::nullopt, "elderly"}, std::nullopt, std::nullopt, {}, 1.0};
  auto result = bundled_stylizer().transfer(request);
  ASSERT_TRUE(result.ok()) << result.message();
  EXPECT_DOUBLE_EQ(result.value().clip.frame_time, 1.0 / 60.0);
  EXPECT_EQ(result.value().clip.frames, at60.frames);
  EXPECT_TRUE(all_finite(result.value().clip));
}

TEST(Transfer, RejectsClipsTooShortOrMissingJoints) {
  Clip short_clip = load_sample(kWalk);
  short_clip.frames = 10;
  short_clip.values.resize(static_cast<size_t>(10) * short_clip.stride());
  TransferRequest request{{short_clip, {}}, {std::nullopt, "elderly"}, std::nullopt, std::nullopt, {}, 1.0};
  auto too_short = bundled_stylizer().transfer(request);
  ASSERT_FALSE(too_short.ok());
  EXPECT_NE(too_short.message().find("too short"), std::string::npos) << too_short.message();

  request.content = {load_sample(kWalk), JointNameMap(std::map<std::string, std::string>{{"Toes_L", "LeftToeBase"}})};
  auto missing = bundled_stylizer().transfer(request);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.message().find("LeftToeBase"), std::string::npos) << missing.message();
}

TEST(Transfer, LongClipsHaveNoSeamsAtWindowBoundaries) {
  const MotionInput content = sample_input(kElderly);  // 455 frames: 11 windows.
  TransferRequest request{content, {std::nullopt, "youthful"}, std::nullopt, std::nullopt, {}, 1.0};
  auto result = bundled_stylizer().transfer(request);
  ASSERT_TRUE(result.ok());
  const Stylizer& s = bundled_stylizer();
  const WindowPlan plan(content.clip.frames, s.window(), s.options().overlap);
  ASSERT_GT(plan.count(), 5);
  const std::vector<double> jumps = frame_jumps(result.value().clip);
  const double own_p99 = percentile(jumps, 0.99);
  // A window hands over where the next one starts and where the previous one ends: the jumps
  // into and out of each overlap.
  double boundary = 0;
  for (int k = 1; k < plan.count(); ++k) {
    boundary = std::max({boundary, jumps[plan.start(k)], jumps[plan.start(k - 1) + plan.window() - 1]});
  }
  EXPECT_LE(boundary, own_p99);
}

// Motions the data lacks or the network bends: the path asked for (the content's, at
// trajectory 0) must hold all the same (issue 12's goals: within 5% of the distance, 10 cm in
// place).
TEST(Transfer, ABackwardWalkWalksBackwardOnItsOwnPathAndSteps) {
  const Clip backward = time_reversed(load_sample(kWalk));
  TransferRequest request{{backward, {}}, {std::nullopt, "elderly"}, std::nullopt, std::nullopt, {1, 0, 0}, 1.0};
  auto result = bundled_stylizer().transfer(request);
  ASSERT_TRUE(result.ok()) << result.message();
  const ClipAnalysis in = analysed(backward), out = analysed(result.value().clip);
  EXPECT_LT(trajectory_error(out.root, in.root).xz_cm, 0.05 * path_length(in.root));
  EXPECT_GT(path_length(out.root), 0.9 * path_length(in.root));
  const ContactChangeCounts counts = count_contact_changes(out.contacts, in.contacts);
  EXPECT_GE(counts.precision(), 0.8);
  EXPECT_GE(counts.recall(), 0.8);
  EXPECT_GT(mean_pose_distance(result.value().clip, backward), 0.5);  // Restyled, not copied.
  // Restyled played forwards and pinned there, its feet still stand where the backward walk
  // is read to stand (a frame off, and each stance's first or last frame slid); the contacts
  // it reports are those of the clip it returns.
  EXPECT_LT(planted_foot_drift(out.poses, out.body, in.contacts), 1.0);
  EXPECT_EQ(result.value().contacts, out.contacts);
}

// Air runs of one or two frames between two contacts of one foot: a stance that any contact
// detector reads as two steps.
int broken_stances(const ContactLabels& contacts) {
  int broken = 0;
  for (int foot = 0; foot < 2; ++foot) {
    const std::vector<ContactSegment> stances = contact_segments(contacts, foot, static_cast<int>(contacts.size()));
    for (size_t i = 1; i < stances.size(); ++i) broken += stances[i].begin - stances[i - 1].end <= kBriefRunFrames;
  }
  return broken;
}

TEST(Transfer, EachStepIsOneStanceInTheWrittenClip) {
  // Timed by another clip, the feet are pinned where the predicted hip velocity says they touch;
  // written on the skeleton, each stance must still read as one (the leg reaching its pinned
  // ankle, the easing into and out of the pin touching nowhere else). The three pairs of sample
  // clips where it was worst: 37 of 133 touch-downs were broken stances before the hips came
  // down for the legs and the touches beside a stance were lifted, 23 of 114 after; 10 of 93
  // once the foot was made rigid (pivoting on its lower joint) and a planted foot rose no
  // faster than a planted joint moves; 4 of 87 once a touch beside a stance whose own edge
  // reads lifted was lifted too (5 of 89 with the TransferNet that leaves the sway to the style).
  const std::pair<const char*, const char*> pairs[] = {{kElderly, kWalk}, {kElderly, kRun}, {kWalk, kRun}};
  int broken = 0, touch_downs = 0;
  for (const auto& [content, timing] : pairs) {
    TransferRequest request{sample_input(content), {sample_input(timing), ""}, std::nullopt, std::nullopt, {1, 1, 0}, 1.0};
    auto result = bundled_stylizer().transfer(request);
    ASSERT_TRUE(result.ok()) << result.message();
    const ClipAnalysis out = analysed(result.value().clip);
    broken += broken_stances(out.contacts);
    touch_downs += count_touch_downs(out.contacts);
  }
  EXPECT_LT(broken, 0.08 * touch_downs) << broken << " of " << touch_downs;
}

// Touch-downs per second of both feet over the mean interval between successive ones (a count
// over the clip's length is off by a step's share of it on a 3 s clip).
double cadence(const ClipAnalysis& motion) {
  std::vector<int> touch_downs;
  for (int foot = 0; foot < 2; ++foot) {
    for (size_t f = 1; f < motion.contacts.size(); ++f) {
      if (motion.contacts[f][foot] && !motion.contacts[f - 1][foot]) touch_downs.push_back(static_cast<int>(f));
    }
  }
  std::sort(touch_downs.begin(), touch_downs.end());
  if (touch_downs.size() < 2) return 0;
  return (touch_downs.size() - 1) / ((touch_downs.back() - touch_downs.front()) * motion.clip.frame_time);
}

TEST(Transfer, ATimingClipOfAnotherLengthSetsItsOwnCadence) {
  // Timed by a clip shorter than the content, the content's windows took the clip's windows in
  // turn, the stepping's phase jumping at each repeat: a 3 s cut of a brisk walk (1.95 steps a
  // second) gave the 9 s normal walk (1.65) 1.74, a 7 s walk of 1.71 gave 1.97. The clip is now
  // looped on whole strides (gait_loop.h): 1.94 and 1.72.
  Clip brisk = load_sample("dataset-2_walk_youthful_007");
  brisk.values.assign(brisk.frame(60), brisk.frame(150));
  brisk.frames = 90;
  for (const Clip& timing : {brisk, load_sample("dataset-2_walk_masculine_003")}) {
    const double wanted = cadence(analysed(timing));
    TransferRequest request{sample_input(kWalk), {MotionInput{timing, {}}, ""}, std::nullopt, std::nullopt, {1, 1, 0},
                            1.0};
    auto result = bundled_stylizer().transfer(request);
    ASSERT_TRUE(result.ok()) << result.message();
    EXPECT_NEAR(cadence(analysed(result.value().clip)) / wanted, 1.0, 0.05) << wanted;
  }
}

TEST(Transfer, AMotionOnTheSpotStaysOnTheSpot) {
  const MotionInput content = sample_input(kWave);
  TransferRequest request{content, {std::nullopt, "masculine"}, std::nullopt, std::nullopt, {1, 0, 0}, 1.0};
  auto result = bundled_stylizer().transfer(request);
  ASSERT_TRUE(result.ok()) << result.message();
  const ClipAnalysis in = analysed(content.clip), out = analysed(result.value().clip);
  ASSERT_LT(path_length(in.root), 50.0);
  EXPECT_LT(trajectory_error(out.root, in.root).xz_cm, 10.0);
}

TEST(Transfer, ATurnTurnsAsFarAsTheContent) {
  const MotionInput content = sample_input(kTurn);
  TransferRequest request{content, {std::nullopt, "youthful"}, std::nullopt, std::nullopt, {1, 0, 0}, 1.0};
  auto result = bundled_stylizer().transfer(request);
  ASSERT_TRUE(result.ok()) << result.message();
  const ClipAnalysis in = analysed(content.clip), out = analysed(result.value().clip);
  ASSERT_GT(heading_change(in.root), 1.0);
  EXPECT_NEAR(heading_change(out.root), heading_change(in.root), 0.1);
  EXPECT_LT(trajectory_error(out.root, in.root).xz_cm, 0.05 * path_length(in.root));
}

// Users' rigs rarely have the capture's proportions. Seen on the capture's bone lengths, a user
// whose content and style clips both have limbs 10% shorter gets what the capture's own rig
// gets: the same pose about the hips (compared on the capture's lengths), the same path, the
// feet on the rig's floor.
TEST(Transfer, ARigWithShorterLimbsIsRestyledAsTheCapturesOwn) {
  const Clip walk = load_sample(kWalk), elderly = load_sample(kElderly);
  const auto restyle = [](const Clip& content, const Clip& style) {
    TransferRequest request{{content, {}}, {MotionInput{style, {}}, ""}, std::nullopt, std::nullopt, {1, 0, 0}, 1.0};
    auto result = bundled_stylizer().transfer(request);
    if (!result.ok()) throw std::runtime_error(result.message());
    return result.value().clip;
  };
  const Clip short_walk = with_proportions(walk, 1.0, 0.9);
  const Clip own = restyle(walk, elderly), other = restyle(short_walk, with_proportions(elderly, 1.0, 0.9));
  const RigProportions capture = rig_proportions(*walk.skeleton).value();
  const double scale = capture.hip_height / hip_height(*short_walk.skeleton).value();
  const ClipAnalysis a = analysed(own);
  auto b = analyse_clip(other, {}, {}, scale, &capture);
  ASSERT_TRUE(b.ok()) << b.message();
  const int hips = walk.skeleton->find("Hips");
  const std::vector<int> joints = resolve_joints(*walk.skeleton, feature_joint_names()).value();
  double sum = 0;
  for (int f = 0; f < a.poses.frames; ++f) {
    for (const int j : joints) {
      sum += length((a.poses.position(f, j) - a.poses.position(f, hips)) -
                    (b.value().poses.position(f, j) - b.value().poses.position(f, hips)));
    }
  }
  // Measured: 0.59 cm; 1.07 with the rig scaled to the capture's hip height but not moved onto
  // its bone lengths (the style clip's trunk then reads 11% long).
  EXPECT_LT(sum / (a.poses.frames * joints.size()), 0.8);
  const ClipAnalysis in = analysed(short_walk), out = analysed(other);
  EXPECT_LT(trajectory_error(out.root, in.root).xz_cm, 0.02 * path_length(in.root));
  const auto lowest_toe = [&](const ClipAnalysis& c) {
    double y = 1e9;
    for (int f = 0; f < c.poses.frames; ++f) y = std::min({y, c.poses.position(f, c.body.toe_left).y, c.poses.position(f, c.body.toe_right).y});
    return y;
  };
  EXPECT_NEAR(lowest_toe(out), lowest_toe(in), 1.5);
}

// bf16 arithmetic (--precision bf16) must stay close to fp32. Measured on this model: mean
// joint difference 0.4-1.1 mm; the largest 2-44 mm and 1-13 degrees where a contact decision
// near its threshold flips (issue 15's 1 mm / 0.5 degree bound on every joint is not met, so
// fp32 stays the default). A broken bf16 path (wrong casts, autocast left on) moves it by cm.
TEST(Transfer, Bf16StaysWithinMillimetresOfFp32AndMovesNoFootByACentimetre) {
  // Only the passes that pose the body run in bf16; contacts and paths are decided in fp32.
  // Measured with the bundle of 2026-12-17 (step 23000): mean 0.2-1.0 mm; feet at most 4.2 mm;
  // largest 5-14 mm (a knee, whose swivel the foot lock leaves ill-conditioned, and the hands)
  // and 1.0-4.1 degrees. Rounding the manifold's weights alone to bf16, in fp32 arithmetic,
  // moves joints up to 8.4 mm and 2.1 degrees, so these bounds are bf16's, not this code's.
  // With every pass in bf16 (the TransferNet's H and f_delta too) the wave's hands moved 3.2 cm
  // and 10.7 degrees: this test fails then.
  StylizerOptions options;
  options.precision = nn::Precision::kBf16;
  auto bf16 = Stylizer::Load(source_path("models/default"), options);
  ASSERT_TRUE(bf16.ok()) << bf16.message();
  EXPECT_EQ(bf16.value()->options().precision, nn::Precision::kBf16);
  for (const char* name : {kWalk, kWave, kTurn}) {
    const MotionInput content = sample_input(name);
    TransferRequest request{content, {std::nullopt, "elderly"}, std::nullopt, std::nullopt, {1, 0, 0}, 1.0};
    auto reference = bundled_stylizer().transfer(request);
    auto low = bf16.value()->transfer(request);
    ASSERT_TRUE(reference.ok() && low.ok());
    const Clip& a = reference.value().clip;
    const Clip& b = low.value().clip;
    const double mean = mean_pose_distance(a, b);
    EXPECT_LT(mean, 0.2) << name;
    EXPECT_LT(largest_pose_difference(a, b, {"Foot", "Toes"}).cm, 1.0) << name;
    const LargestPoseDifference largest = largest_pose_difference(a, b);
    EXPECT_LT(largest.cm, 2.5) << name;
    EXPECT_LT(largest.degrees, 8.0) << name;
    EXPECT_GT(mean, 0.0) << name << ": bf16 changed nothing, so it did not run";
  }
}

}  // namespace
}  // namespace motionstyle::testing

namespace motionstyle::testing {
namespace {

TEST(Transfer, AGameLoopShorterThanASecondIsRestyledAsALoop) {
  for (const bool in_place : {true, false}) {
    SCOPED_TRACE(in_place ? "in place" : "travelling");
    const Clip loop = game_walk_loop(in_place);
    ASSERT_LT(loop.frames * loop.frame_time, kMinClipSeconds + 0.2);
    TransferRequest request{{loop, {}}, {std::nullopt, "elderly"}, std::nullopt, std::nullopt, {}, 1.0};
    auto result = bundled_stylizer().transfer(request);
    ASSERT_TRUE(result.ok()) << result.message();
    const Clip& out = result.value().clip;
    EXPECT_EQ(out.frames, loop.frames);
    EXPECT_EQ(static_cast<int>(result.value().contacts.size()), out.frames);
    EXPECT_GT(mean_pose_distance(out, loop), 0.5);  // Restyled.
    // It still loops: its last frame is its first, moved on as the input's is.
    const GlobalPoses in = forward_kinematics(loop);
    const int last = out.frames - 1, hips = loop.skeleton->find("Hips");
    const Vec3 travel = in.position(last, hips) - in.position(0, hips);
    const auto seam = [&](const Clip& clip) {
      const GlobalPoses answer = forward_kinematics(clip);
      double gap = 0;
      for (int j = hips; j < answer.joints; ++j) gap = std::max(gap, length(answer.position(last, j) - travel - answer.position(0, j)));
      return gap;
    };
    EXPECT_LT(seam(out), 1.0);
    // Told it is not a loop, it is restyled as a clip of its own, and its ends part.
    request.content.loop = LoopMode::kNotLoop;
    auto plain = bundled_stylizer().transfer(request);
    ASSERT_TRUE(plain.ok()) << plain.message();
    std::printf("seam: as a loop %.2f cm, as a clip %.2f cm\n", seam(out), seam(plain.value().clip));
    EXPECT_GT(seam(plain.value().clip), 2 * seam(out));
  }
}

TEST(Transfer, AGameLoopShorterThanASecondIsMeasuredAsItPlays) {
  // POST /metrics and `motionstyle metrics` on a loop under the model's shortest clip: read with
  // its cycle played over, the figures of one cycle reported on the loop's own frames.
  Clip loop = game_walk_loop(false);
  loop.frame_time = 1.0 / 36;  // Its 34 frames in 0.92 s.
  ASSERT_LT(loop.frames * loop.frame_time, kMinClipSeconds);
  TransferRequest request{{loop, {}}, {std::nullopt, "elderly"}, std::nullopt, std::nullopt, {}, 1.0};
  auto answer = bundled_stylizer().transfer(request);
  ASSERT_TRUE(answer.ok()) << answer.message();
  auto report = quality_report(bundled_stylizer(), {answer.value().clip, {}}, MotionInput{loop, {}}, "");
  ASSERT_TRUE(report.ok()) << report.message();
  const nlohmann::json& r = report.value();
  EXPECT_GE(r.at("measured_as_loop").at("cycles").get<int>(), 3);
  EXPECT_EQ(r.at("frames").get<int>(), loop.frames);
  EXPECT_EQ(r.at("contacts").size(), static_cast<size_t>(loop.frames));
  EXPECT_GE(r.at("contact_precision").get<double>(), 0.9);
  EXPECT_GE(r.at("contact_recall").get<double>(), 0.9);
  // A clip as short that does not loop is still refused, and so is a loop told it is not one.
  Clip cut = load_sample(kWalk);
  cut.frames = 25;  // Three quarters of a stride.
  cut.frame_time = loop.frame_time;
  cut.values.resize(static_cast<size_t>(cut.frames) * cut.stride());
  auto refused = quality_report(bundled_stylizer(), {cut, {}}, std::nullopt, "");
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.message().find("too short"), std::string::npos) << refused.message();
  EXPECT_FALSE(quality_report(bundled_stylizer(), {loop, {}, LoopMode::kNotLoop}, std::nullopt, "").ok());
}

}  // namespace
}  // namespace motionstyle::testing

namespace motionstyle::testing {
namespace {

// An in-place export (treadmill.h): restyled walked off its belt and put back on it, so the
// answer walks on the spot as the input does, its planted feet sliding with the belt, and steps
// when the input steps.
TEST(Transfer, AnInPlaceWalkIsRestyledOnTheSpotWithItsSteps) {
  const std::pair<const char*, Clip> clips[] = {
      {"a walk on the spot", on_treadmill(load_sample("dataset-2_walk_normal_001"))},
      {"a game loop in place", game_walk_loop(true)}};
  for (const auto& [name, in_place] : clips) {
    SCOPED_TRACE(name);
    TransferRequest request{{in_place, {}}, {std::nullopt, "elderly"}, std::nullopt, std::nullopt, {}, 1.0};
    auto result = bundled_stylizer().transfer(request);
    ASSERT_TRUE(result.ok()) << result.message();
    const Clip& out = result.value().clip;
    const ClipAnalysis in = analysed(in_place), answer = analysed(out);
    const double belt = length(in.treadmill_belt);
    ASSERT_GT(belt, 0.0);
    EXPECT_NEAR(length(answer.treadmill_belt), belt, 0.2 * belt);
    // On the spot: the hips' net travel (read walked off, less the belt's carry) a small part of the belt's.
    const Vec3 travel = answer.poses.position(answer.poses.frames - 1, answer.body.hips) -
                        answer.poses.position(0, answer.body.hips) + answer.treadmill_belt * (answer.poses.frames - 1.0);
    EXPECT_LT(std::hypot(travel.x, travel.z), 0.1 * belt * (answer.poses.frames - 1));
    const ContactChangeCounts counts = count_contact_changes(answer.contacts, in.contacts);
    std::printf("%s: belt %.0f -> %.0f cm/s, contacts P/R %.2f/%.2f\n", name, belt * 30,
                length(answer.treadmill_belt) * 30, counts.precision(), counts.recall());
    EXPECT_GE(counts.precision(), 0.9);
    EXPECT_GE(counts.recall(), 0.9);
  }
}

}  // namespace
}  // namespace motionstyle::testing
