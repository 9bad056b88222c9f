#include <gtest/gtest.h>

#include "core/metrics/contact_metrics.h"
#include "core/metrics/foot_skating.h"
#include "core/motion/resample.h"
#include "core/stylize/prepared_motion.h"

#include "stylizer_test_support.h"

namespace motionstyle::testing {
namespace {

constexpr const char* kWalk = "dataset-2_walk_normal_001";

TEST(EditContacts, AFootstepInASwingPlantsTheFootWhereTheManifoldAloneDoesNot) {
  const MotionInput motion = sample_input(kWalk);
  auto own = bundled_stylizer().contacts(motion);
  ASSERT_TRUE(own.ok());
  // The middle of the walk's left swing at frames 131-148 (the right foot is planted).
  for (int f = 131; f <= 147; ++f) ASSERT_EQ(own.value()[f][0], 0) << f;
  ContactEditRequest request{motion, std::nullopt, {{0, 136, 142}}};
  auto edited = bundled_stylizer().edit_contacts(request);
  auto projected = bundled_stylizer().project(ProjectRequest{motion, 1.0, std::nullopt});
  ASSERT_TRUE(edited.ok() && projected.ok());
  int planted_edited = 0, planted_projected = 0;
  for (int f = 136; f <= 142; ++f) {
    planted_edited += edited.value().motion.contacts[f][0];
    planted_projected += projected.value().contacts[f][0];
  }
  EXPECT_GT(planted_edited, planted_projected);
}

TEST(EditContacts, SwitchingLegsMovesTheContactsTowardTheRequest) {
  const MotionInput motion = sample_input(kWalk);
  auto own = bundled_stylizer().contacts(motion);
  ASSERT_TRUE(own.ok());
  ContactLabels swapped = own.value();
  for (auto& c : swapped) std::swap(c[0], c[1]);
  ContactEditRequest request{motion, swapped, {}};
  auto result = bundled_stylizer().edit_contacts(request);
  ASSERT_TRUE(result.ok()) << result.message();
  EXPECT_GT(result.value().agreement_after, result.value().agreement_before + 0.1);
}

double skating_of(const Clip& clip) {
  const ClipAnalysis a = analysed(clip);
  return foot_skating(foot_tracks_above_floor(foot_joints_from_poses(a.poses, a.body)));
}

int touch_downs_of(const ContactLabels& labels, int foot) {
  ContactLabels one = labels;
  for (auto& c : one) c[1 - foot] = 0;
  return count_touch_downs(one);
}

// The decoded legs of a switch stand where the request swings them; the foot lock carries each
// swing from pin to pin at the content's pace and height, so the answers slide no more than
// their inputs over these walks (0.36x-1.8x per walk; before, 1.3-2.2x each, and 9 left and 12
// right touch-downs where 9 and 10 were asked) and step as evenly as asked.
TEST(EditContacts, SwitchingLegsKeepsTheFeetStillAndTheStepsEven) {
  double skating_in = 0, skating_out = 0;
  for (const char* name : {kWalk, "dataset-2_walk_youthful_007", "dataset-2_walk_masculine_003"}) {
    SCOPED_TRACE(name);
    const MotionInput motion = sample_input(name);
    ContactEditRequest request{motion, std::nullopt, {}};
    request.swap_legs = true;
    auto result = bundled_stylizer().edit_contacts(request);
    ASSERT_TRUE(result.ok()) << result.message();
    const ContactEditResult& r = result.value();
    skating_in += skating_of(motion.clip);
    skating_out += skating_of(r.motion.clip);
    EXPECT_GE(r.changes.precision(), 0.9);
    EXPECT_GE(r.changes.recall(), 0.9);
    const int asked = std::abs(touch_downs_of(r.requested, 0) - touch_downs_of(r.requested, 1));
    EXPECT_LE(std::abs(touch_downs_of(r.motion.contacts, 0) - touch_downs_of(r.motion.contacts, 1)), std::max(1, asked));
  }
  EXPECT_LE(skating_out, 1.1 * skating_in);
}

TEST(EditContacts, SwapLegsAsksForEachFootTheOthersContacts) {
  const MotionInput motion = sample_input(kWalk);
  auto own = bundled_stylizer().contacts(motion);
  ASSERT_TRUE(own.ok());
  ContactEditRequest request{motion, std::nullopt, {}};
  request.swap_legs = true;
  request.iterations = 0;
  auto result = bundled_stylizer().edit_contacts(request);
  ASSERT_TRUE(result.ok()) << result.message();
  ASSERT_EQ(result.value().requested.size(), own.value().size());
  for (size_t f = 0; f < own.value().size(); ++f) {
    EXPECT_EQ(result.value().requested[f][0], own.value()[f][1]) << f;
    EXPECT_EQ(result.value().requested[f][1], own.value()[f][0]) << f;
  }
}

TEST(EditContacts, AFootstepIsASwingThenAPlant) {
  const MotionInput motion = sample_input(kWalk);
  ContactEditRequest request{motion, std::nullopt, {{1, 100, 110}}};
  request.iterations = 5;
  auto result = bundled_stylizer().edit_contacts(request);
  ASSERT_TRUE(result.ok()) << result.message();
  const ContactLabels& wanted = result.value().requested;
  for (int f = 90; f < 100; ++f) EXPECT_EQ(wanted[f][1], 0) << f;
  for (int f = 100; f <= 110; ++f) EXPECT_EQ(wanted[f][1], 1) << f;
  EXPECT_EQ(static_cast<int>(result.value().motion.contacts.size()), motion.clip.frames);
}

TEST(EditContacts, BadRequestsSayWhatIsWrong) {
  const MotionInput motion = sample_input(kWalk);
  ContactEditRequest request{motion, std::nullopt, {{0, 50, 20}}};
  auto reversed = bundled_stylizer().edit_contacts(request);
  ASSERT_FALSE(reversed.ok());
  EXPECT_NE(reversed.message().find("footsteps[0]"), std::string::npos);
  request.footsteps.clear();
  request.contacts = ContactLabels(5);
  auto wrong_length = bundled_stylizer().edit_contacts(request);
  ASSERT_FALSE(wrong_length.ok());
  EXPECT_NE(wrong_length.message().find("5 frames"), std::string::npos);
}

TEST(Project, KeepsTheMotionsPathAndContacts) {
  const MotionInput motion = sample_input(kWalk);
  auto result = bundled_stylizer().project(ProjectRequest{motion, 1.0, std::nullopt});
  ASSERT_TRUE(result.ok()) << result.message();
  const ClipAnalysis in = analysed(motion.clip), out = analysed(result.value().clip);
  EXPECT_LT(trajectory_error(out.root, in.root).xz_cm, 2.0);
  const ContactChangeCounts counts = count_contact_changes(out.contacts, in.contacts);
  EXPECT_GE(counts.precision(), 0.7);
  EXPECT_GE(counts.recall(), 0.8);
  EXPECT_LT(mean_pose_distance(out.clip, motion.clip), 10.0);
}

TEST(Project, HipReplacementFollowsTheOtherClipsPath) {
  const MotionInput motion = sample_input("dataset-2_walk_youthful_007");  // 212 frames.
  const MotionInput other = sample_input("dataset-2_walk-turn-left_exhausted_004");
  Clip cut = motion.clip;  // As long as the hip source (143 frames).
  cut.frames = other.clip.frames;
  cut.values.resize(static_cast<size_t>(cut.frames) * cut.stride());
  const MotionInput cut_input{cut, {}};
  auto result = bundled_stylizer().project(ProjectRequest{cut_input, 1.0, other});
  ASSERT_TRUE(result.ok()) << result.message();
  const ClipAnalysis in = analysed(cut), source = analysed(other.clip), out = analysed(result.value().clip);
  const RootTrajectory wanted = integrate_hip_velocity(source.hip, in.root.positions[0], in.root.yaw[0]);
  EXPECT_LT(trajectory_error(out.root, wanted).xz_cm, 2.0);

  // A hip source shorter than the motion is refused.
  auto too_short = bundled_stylizer().project(ProjectRequest{motion, 1.0, other});
  ASSERT_FALSE(too_short.ok());
  EXPECT_NE(too_short.message().find("shorter"), std::string::npos);
}

TEST(ClassifyStyle, NamesTheStyleOfABundledStyleClip) {
  auto scores = bundled_stylizer().classify_style(sample_input("dataset-2_walk_elderly_002"));
  ASSERT_TRUE(scores.ok());
  EXPECT_EQ(scores.value().predicted, "elderly");
  double sum = 0;
  for (const auto& [label, p] : scores.value().scores) sum += p;
  EXPECT_NEAR(sum, 1.0, 1e-4);
}

TEST(Contacts, APreparedClipAnswersAsTheClipDoesAtAnyRate) {
  // POST /metrics prepares a clip once and asks it every question. At the model's rate the
  // contacts are read off the prepared analysis, at others detected again: both must be what
  // detection on the clip itself gives; f_delta's contacts must come back on the clip's own
  // frames and agree with the feet (f_delta is right on 0.99 of validation frames).
  const Stylizer& stylizer = bundled_stylizer();
  for (const Clip& clip : {load_sample(kWalk), resample(load_sample(kWalk), 1.0 / 60.0)}) {
    const MotionInput motion{clip, {}};
    auto prepared = stylizer.prepare(motion);
    ASSERT_TRUE(prepared.ok()) << prepared.message();
    auto contacts = stylizer.contacts(motion, *prepared.value());
    ASSERT_TRUE(contacts.ok()) << contacts.message();
    EXPECT_EQ(contacts.value(), detect_clip_contacts(clip, {}, prepared.value()->position_scale).value());
    const ContactLabels from_hip = stylizer.hip_contacts(*prepared.value());
    ASSERT_EQ(from_hip.size(), static_cast<size_t>(clip.frames));
    int agree = 0;
    for (int f = 0; f < clip.frames; ++f) agree += (from_hip[f][0] == contacts.value()[f][0]) + (from_hip[f][1] == contacts.value()[f][1]);
    EXPECT_GT(agree, 0.9 * 2 * clip.frames);
    EXPECT_EQ(stylizer.classify_style(*prepared.value()).predicted, "normal");
  }
}

}  // namespace
}  // namespace motionstyle::testing
