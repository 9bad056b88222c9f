// Clips of other rigs than the capture's, restyled: real CMU capture (tests/data/cmu), and a
// T-posed rig of Mixamo's names and rest pose made here.
#include <gtest/gtest.h>

#include "core/metrics/contact_metrics.h"
#include "core/motion/clip_file.h"
#include "core/motion/motion_import.h"
#include "core/stylize/prepared_motion.h"
#include "core/motion/rest_pose.h"
#include "stylizer_test_support.h"

namespace motionstyle::testing {
namespace {

const ModelRestPose& capture_rest_pose() {
  static const ModelRestPose kRest =
      model_rest_pose(read_bvh_file(source_path("models/default/styles/active.bvh")).value()).value();
  return kRest;
}

// A rig's clip file (BVH or glTF) as the service reads it.
ImportedClip read_rig_clip(const std::string& relative) {
  auto clip = read_clip_file(source_path(relative));
  if (!clip.ok()) throw std::runtime_error(clip.message());
  auto imported = import_clip(std::move(clip).value());
  if (!imported.ok()) throw std::runtime_error(imported.message());
  return std::move(imported).value();
}

StylizedMotion restyle(const MotionInput& content, const std::string& style) {
  TransferRequest request{content, {std::nullopt, style}, std::nullopt, std::nullopt, {1, 0, 0}, 1.0};
  auto result = bundled_stylizer().transfer(request);
  if (!result.ok()) throw std::runtime_error(result.message());
  return std::move(result).value();
}

// A rig of Mixamo's joint names in Mixamo's rest pose (a T-pose: trunk up, arms out along X,
// legs down, facing +Z; a Spine1 between Spine and Spine2), with the capture's bone lengths.
Clip t_posed_rig_clip() {
  RawSkeleton raw;
  const auto add = [&](const std::string& name, int parent, Vec3 offset) {
    std::vector<Channel> channels{Channel::kZrotation, Channel::kXrotation, Channel::kYrotation};
    if (parent < 0) channels.insert(channels.begin(), {Channel::kXposition, Channel::kYposition, Channel::kZposition});
    raw.joints.push_back({name, parent, offset, channels, std::nullopt});
    return static_cast<int>(raw.joints.size()) - 1;
  };
  const int hips = add("Hips", -1, {0, 0, 0});
  const int spine = add("Spine", hips, {0, 15.74, 0});
  const int spine1 = add("Spine1", spine, {0, 4.5, 0});
  const int chest = add("Spine2", spine1, {0, 4.5, 0});
  const int neck = add("Neck", chest, {0, 16.38, 0});
  add("Head", neck, {0, 6.46, 0});
  for (const double side : {1.0, -1.0}) {
    const std::string s = side > 0 ? "Left" : "Right";
    const int shoulder = add(s + "Shoulder", chest, {side * 4.98, 12.99, 0});
    const int arm = add(s + "Arm", shoulder, {side * 5.35, 0, 0});
    const int fore = add(s + "ForeArm", arm, {side * 24.33, 0, 0});
    add(s + "Hand", fore, {side * 22.29, 0, 0});
    const int up = add(s + "UpLeg", hips, {side * 6.47, -2.19, 0});
    const int leg = add(s + "Leg", up, {0, -39.08, 0});
    const int foot = add(s + "Foot", leg, {0, -40.99, 0});
    add(s + "ToeBase", foot, {0, -4.0, 11.05});
  }
  auto skeleton = Skeleton::Build(raw);
  if (!skeleton.ok()) throw std::runtime_error(skeleton.message());
  Clip clip;
  clip.skeleton = std::make_shared<const Skeleton>(std::move(skeleton).value());
  clip.frames = 1;
  clip.values.assign(clip.stride(), 0.0);
  return clip;
}

// Where the feet stand: the low 5th percentile, over frames, of the lowest foot joint (a single
// frame's toe dipping through the floor, as capture has, does not move it).
double feet_floor(const ClipAnalysis& a) {
  std::vector<double> lowest;
  for (int f = 0; f < a.poses.frames; ++f) {
    double y = 1e9;
    for (const int j : {a.body.ankle_left, a.body.ankle_right, a.body.toe_left, a.body.toe_right}) {
      y = std::min(y, a.poses.position(f, j).y);
    }
    lowest.push_back(y);
  }
  return percentile(lowest, 0.05);
}

TEST(OtherRigs, TheSameMotionOnAMixamoRestPoseIsRestyledAsOnTheCapturesOwnRig) {
  const Clip walk = load_sample("dataset-2_walk_normal_001");
  const ImportedClip rig = import_clip(t_posed_rig_clip()).value();
  EXPECT_EQ(rig.report.rig, "mixamo");
  const RestPoseRetarget turn = rest_pose_retarget(*rig.clip.skeleton, rig.names, capture_rest_pose()).value();
  EXPECT_FALSE(turn.identity);
  auto on_rig = retarget_clip(walk, rig.clip.skeleton, rig.names, capture_rest_pose());
  ASSERT_TRUE(on_rig.ok()) << on_rig.message();
  // The retargeted clip is the same motion: its feet where the capture's are.
  const ClipAnalysis walk_a = analysed(walk), rig_a = analyse_clip(on_rig.value(), rig.names).value();
  EXPECT_LT(trajectory_error(rig_a.root, walk_a.root).xz_cm, 1.0);

  const Clip own = restyle({walk, {}}, "elderly").clip;
  const Clip other = restyle({on_rig.value(), rig.names}, "elderly").clip;
  const ClipAnalysis a = analysed(own), b = analyse_clip(other, rig.names).value();
  const auto ja = resolve_joints(*own.skeleton, feature_joint_names()).value();
  const auto jb = resolve_joints(*other.skeleton, feature_joint_names(), rig.names).value();
  double sum = 0;
  for (int f = 0; f < a.poses.frames; ++f) {
    for (size_t s = 0; s < ja.size(); ++s) sum += length(a.poses.position(f, ja[s]) - b.poses.position(f, jb[s]));
  }
  // Measured 1.4 cm (the two rigs' shoulders and hips are built differently); without the
  // rest-pose retargeting the T-posed rig's answer is a broken body, tens of cm off.
  EXPECT_LT(sum / (a.poses.frames * ja.size()), 2.0);
  const ContactChangeCounts counts = count_contact_changes(b.contacts, a.contacts);
  EXPECT_GE(counts.precision(), 0.95);
  EXPECT_GE(counts.recall(), 0.95);
}

TEST(OtherRigs, TheCapturesOwnRigNeedsNoRetargeting) {
  const Clip walk = load_sample("dataset-2_walk_normal_001");
  EXPECT_TRUE(rest_pose_retarget(*walk.skeleton, {}, capture_rest_pose()).value().identity);
}

// CMU subject 131 (tests/data/cmu/README.md): 120 fps, CMU's units, its own rest pose and helper
// joints. Restyled by name at default factors, its contacts, floor and path are kept.
TEST(OtherRigs, ARealCmuWalkKeepsItsContactsFloorAndPath) {
  for (const char* file : {"tests/data/cmu/131_01.bvh", "tests/data/cmu/131_02.bvh"}) {
    SCOPED_TRACE(file);
    const ImportedClip cmu = read_rig_clip(file);
    EXPECT_EQ(cmu.report.rig, "cmu");
    EXPECT_EQ(cmu.report.unit.name, "cmu");
    EXPECT_NEAR(cmu.report.hip_height_cm, 80, 8);
    const Clip out = restyle({cmu.clip, cmu.names}, "elderly").clip;
    EXPECT_EQ(out.frames, cmu.clip.frames);
    EXPECT_DOUBLE_EQ(out.frame_time, cmu.clip.frame_time);
    const ClipAnalysis in = analyse_clip(cmu.clip, cmu.names).value(), answer = analyse_clip(out, cmu.names).value();
    // Read at the file's own 120 fps, and matched within 0.1 s (12 frames), as `motionstyle
    // metrics` reads and matches them.
    const ContactChangeCounts counts = count_contact_changes(detect_clip_contacts(out, cmu.names, 1.0).value(),
                                                             detect_clip_contacts(cmu.clip, cmu.names, 1.0).value(),
                                                             contact_change_tolerance(cmu.clip.frame_time));
    std::printf("contacts P/R %.3f/%.3f, path %.1f%% of %.0f cm\n", counts.precision(), counts.recall(),
                100 * trajectory_error(answer.root, in.root).xz_cm / path_length(in.root), path_length(in.root));
    // Measured 1.00 / 0.88 (131_01) and 1.00 / 0.96 (131_02). 131_01's misses are stances and
    // lifts of 2-5 frames (17-42 ms), shorter than one of the model's frames.
    EXPECT_GE(counts.precision(), 0.9);
    EXPECT_GE(counts.recall(), 0.86);
    EXPECT_NEAR(feet_floor(answer), feet_floor(in), 1.0);
    EXPECT_LT(trajectory_error(answer.root, in.root).xz_cm, 0.06 * path_length(in.root));
    // The trunk stands as the input's does (it lay ~100 degrees over before the rest pose was
    // read).
    const auto trunk_angle = [&](const ClipAnalysis& c) {
      double sum = 0;
      const int hips = c.body.hips, head = c.clip.skeleton->find(cmu.names.user_name("Head"));
      for (int f = 0; f < c.poses.frames; ++f) {
        const Vec3 up = c.poses.position(f, head) - c.poses.position(f, hips);
        sum += std::acos(up.y / length(up));
      }
      return sum / c.poses.frames * 180 / M_PI;
    };
    EXPECT_NEAR(trunk_angle(answer), trunk_angle(in), 8.0);
    // The shoulders stay above the neck's base as CMU's rest puts them (7.7 cm in these walks):
    // read by the collar bone's direction, they came back level with it (-0.1 and 0.3 cm); now
    // 5.4 and 5.8 as elderly.
    const auto shoulders_above_neck = [&](const ClipAnalysis& c) {
      const Skeleton& rig = *c.clip.skeleton;
      const int left = rig.find("LeftShoulder"), right = rig.find("RightShoulder"), neck = rig.find("lowerneck");
      double sum = 0;
      for (int f = 0; f < c.poses.frames; ++f) {
        sum += (c.poses.position(f, left).y + c.poses.position(f, right).y) / 2 - c.poses.position(f, neck).y;
      }
      return sum / c.poses.frames;
    };
    EXPECT_NEAR(shoulders_above_neck(answer), shoulders_above_neck(in), 3.0);
  }
}

// Rigify's metarig animated in Blender from a capture walk and written by Blender's exporters
// (tests/data/blender_metarig): its own names, rest pose, bone rolls, Z up (the BVH) and metres.
TEST(OtherRigs, ABlenderMetarigWalkKeepsItsContactsFloorAndPath) {
  const std::pair<const char*, ImportedClip> files[] = {
      {"bvh", read_rig_clip("tests/data/blender_metarig/metarig_walk.bvh")},
      {"glb", read_rig_clip("tests/data/blender_metarig/metarig_walk.glb")}};
  for (const auto& [kind, rig] : files) {
    SCOPED_TRACE(kind);
    EXPECT_EQ(rig.report.rig, "blender");
    EXPECT_EQ(rig.report.unit.name, "m");
    EXPECT_EQ(rig.report.up_axis, std::string(kind) == "bvh" ? UpAxis::kZ : UpAxis::kY);
    EXPECT_NEAR(rig.report.hip_height_cm, 80.1, 8.0);  // The capture's, which it was scaled to.
    const Clip out = restyle({rig.clip, rig.names}, "elderly").clip;
    EXPECT_EQ(out.frames, rig.clip.frames);
    EXPECT_DOUBLE_EQ(out.frame_time, rig.clip.frame_time);
    EXPECT_EQ(out.skeleton->joint_count(), rig.clip.skeleton->joint_count());
    const ClipAnalysis in = analyse_clip(rig.clip, rig.names).value(), answer = analyse_clip(out, rig.names).value();
    // Matched within 0.1 s, as `motionstyle metrics` matches them.
    const ContactChangeCounts counts =
        count_contact_changes(answer.contacts, in.contacts, contact_change_tolerance(rig.clip.frame_time));
    std::printf("%s: contacts P/R %.2f/%.2f, floor %.2f cm, path %.1f%% of %.0f cm\n", kind, counts.precision(),
                counts.recall(), feet_floor(answer) - feet_floor(in),
                100 * trajectory_error(answer.root, in.root).xz_cm / path_length(in.root), path_length(in.root));
    EXPECT_GE(counts.precision(), 0.9);
    EXPECT_GE(counts.recall(), 0.9);
    EXPECT_NEAR(feet_floor(answer), feet_floor(in), 1.0);
    EXPECT_LT(trajectory_error(answer.root, in.root).xz_cm, 0.05 * path_length(in.root));
    // The fingers the model does not know keep the input's animation.
    const int finger = rig.clip.skeleton->find("f_index.02.L");
    ASSERT_GE(finger, 0);
    const PoseSequence a = decode_poses(rig.clip), b = decode_poses(out);
    for (int f = 0; f < out.frames; f += 10) {
      EXPECT_NEAR(std::fabs(dot(a.rotation(f, finger), b.rotation(f, finger))), 1.0, 1e-6);
    }
  }
}

// A capture walk retargeted onto a rig of another rest pose reads, as the engine prepares it,
// as the capture itself: read off the rig's bones, Rigify's spine (resting 15 degrees over) put
// every joint above the hips 3.9 cm off, and its wider hips every leg joint 1.7-1.9 cm (CMU's
// 3.9); the posture judge read the retargeted capture as its own style in 0 of 12 clips.
TEST(OtherRigs, ACaptureWalkRetargetedOntoARigIsPreparedAsTheCapture) {
  const Clip walk = load_sample("dataset-2_walk_normal_001");
  const auto prepared_walk = bundled_stylizer().prepare({walk, {}}).value();
  for (const char* file : {"tests/data/blender_metarig/metarig_walk.bvh", "tests/data/cmu/131_01.bvh"}) {
    SCOPED_TRACE(file);
    const ImportedClip rig = read_rig_clip(file);
    const Clip on_rig = retarget_clip(walk, rig.clip.skeleton, rig.names, capture_rest_pose()).value();
    const auto prepared = bundled_stylizer().prepare({on_rig, rig.names}).value();
    const PoseFeatures& a = prepared_walk->analysis.features;
    const PoseFeatures& b = prepared->analysis.features;
    ASSERT_EQ(a.frames, b.frames);
    const auto& names = feature_joint_names();
    for (size_t j = 0; j < names.size(); ++j) {
      double position = 0, rotation = 0;
      for (int f = 0; f < a.frames; ++f) {
        const size_t at = (static_cast<size_t>(f) * names.size() + j) * kFeaturesPerJoint;
        for (int k = 0; k < 3; ++k) position += std::fabs(a.values[at + k] - b.values[at + k]) / 3;
        for (int k = 6; k < 12; ++k) rotation += std::fabs(a.values[at + k] - b.values[at + k]) / 6;
      }
      position /= a.frames;
      rotation /= a.frames;
      SCOPED_TRACE(names[j]);
      EXPECT_LT(position, 0.05);  // cm
      EXPECT_LT(rotation, 0.002);
    }
  }
}

}  // namespace
}  // namespace motionstyle::testing
