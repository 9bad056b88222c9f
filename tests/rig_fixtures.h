// Skeletons of other naming schemes made from a real capture clip, where no free clip of that
// rig exists: the Bandai-Namco joints renamed to a preset's names, the static joint_Root dropped
// (the hips become the root) unless the scheme has one, the scheme's extra spine and hip joints
// put in with no offset and no rotation, and an animated finger that the model does not know.
#pragma once

#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/motion/kinematics.h"
#include "core/motion/rig_presets.h"

namespace motionstyle::testing {

struct RigFixtureShape {
  std::string prefix;                                       // Namespace, e.g. "mixamorig:".
  std::vector<std::pair<std::string, std::string>> extras;  // Extra joint name -> the model joint below it.
  std::string finger;                                       // Extra joint under Hand_L.
};

inline RigFixtureShape rig_fixture_shape(const std::string& rig) {
  if (rig == "mixamo") return {"mixamorig:", {{"Spine1", "Chest"}}, "LeftHandIndex1"};
  if (rig == "cmu") return {"", {{"Spine", "Chest"}, {"LHipJoint", "UpperLeg_L"}, {"RHipJoint", "UpperLeg_R"}, {"Neck1", "Head"}}, "LeftFingerBase"};
  if (rig == "unreal") return {"", {{"spine_02", "Chest"}}, "index_01_l"};
  if (rig == "rigify") return {"", {{"DEF-spine.002", "Chest"}, {"DEF-spine.005", "Head"}}, "DEF-f_index.01.L"};
  if (rig == "blender") return {"", {{"spine.002", "Chest"}, {"spine.005", "Head"}}, "f_index.01.L"};
  return {};
}

inline constexpr double kFixtureFingerAmplitude = 0.4;  // radians

// The finger's rotation at frame f: what an answer must give back unchanged.
inline Quat fixture_finger_rotation(int f) {
  return Quat::FromAxisAngle({0, 0, 1}, kFixtureFingerAmplitude * std::sin(f / 7.0));
}

inline Clip clip_as_rig(const Clip& clip, const std::string& rig) {
  const RigPreset* preset = nullptr;
  for (const RigPreset& p : rig_presets()) {
    if (p.name == rig) preset = &p;
  }
  const RigFixtureShape shape = rig_fixture_shape(rig);
  std::map<std::string, std::string> rename;
  for (const auto& [model, name] : preset->model_to_rig) rename[model] = shape.prefix + name;
  const bool keep_scene_root = rename.count("joint_Root") > 0;

  const Skeleton& source = *clip.skeleton;
  const PoseSequence poses = decode_poses(clip);
  const GlobalPoses world = forward_kinematics(source, poses);
  const std::vector<Channel> rotations = {Channel::kZrotation, Channel::kXrotation, Channel::kYrotation};

  // New joints in order, each with where its pose comes from: a source joint, or none (rest).
  RawSkeleton raw;
  std::vector<int> from_source;
  std::vector<int> new_index(source.joint_count(), -1);
  for (int j = 0; j < source.joint_count(); ++j) {
    const Skeleton::Joint& joint = source.joint(j);
    if (joint.parent < 0 && !keep_scene_root) continue;
    int parent = joint.parent < 0 ? -1 : new_index[joint.parent];
    for (const auto& [extra, below] : shape.extras) {
      if (below != joint.name) continue;
      raw.joints.push_back({shape.prefix + extra, parent, Vec3{}, rotations, std::nullopt});
      from_source.push_back(-1);
      parent = static_cast<int>(raw.joints.size()) - 1;
    }
    raw.joints.push_back({rename.count(joint.name) ? rename[joint.name] : joint.name, parent, joint.offset,
                          joint.channels, joint.end_site});
    from_source.push_back(j);
    new_index[j] = static_cast<int>(raw.joints.size()) - 1;
    if (joint.name == "Hand_L") {
      raw.joints.push_back({shape.prefix + shape.finger, new_index[j], Vec3{4, 0, 0}, rotations, Vec3{3, 0, 0}});
      from_source.push_back(-2);
    }
  }
  auto skeleton = std::make_shared<const Skeleton>(Skeleton::Build(raw).value());

  PoseSequence out;
  out.frames = poses.frames;
  out.joints = skeleton->joint_count();
  out.frame_time = poses.frame_time;
  out.rotations.resize(static_cast<size_t>(out.frames) * out.joints);
  out.translations.resize(out.rotations.size());
  for (int f = 0; f < out.frames; ++f) {
    for (int j = 0; j < out.joints; ++j) {
      const int s = from_source[j];
      if (s == -2) {
        out.rotation(f, j) = fixture_finger_rotation(f);
        out.translation(f, j) = skeleton->joint(j).offset;
      } else if (s < 0) {
        out.rotation(f, j) = Quat::Identity();
        out.translation(f, j) = Vec3{};
      } else if (skeleton->joint(j).parent < 0) {
        out.rotation(f, j) = world.rotation(f, s);
        out.translation(f, j) = world.position(f, s);
      } else {
        out.rotation(f, j) = poses.rotation(f, s);
        out.translation(f, j) = poses.translation(f, s);
      }
    }
  }
  return encode_poses(skeleton, out);
}

}  // namespace motionstyle::testing
