#include "core/stylize/reconstruct.h"

#include <algorithm>
#include <cmath>

#include "core/motion/features.h"
#include "core/motion/resample.h"
#include "core/motion/rotation.h"
#include "core/stylize/foot_lock.h"

namespace motionstyle {
namespace {

// For each joint of the skeleton, its slot in the feature vector, or -1.
std::vector<int> feature_slots(const Skeleton& skeleton, const JointNameMap& names) {
  std::vector<int> slots(skeleton.joint_count(), -1);
  const auto& feature_names = feature_joint_names();
  for (size_t k = 0; k < feature_names.size(); ++k) {
    const int j = skeleton.find(names.user_name(feature_names[k]));
    if (j >= 0) slots[j] = static_cast<int>(k);
  }
  return slots;
}

// How much a joint's decoded position follows its own previous position plus its decoded
// velocity rather than the decoded position alone: the velocities are smoother, the positions
// do not drift.
constexpr double kVelocityTrust = 0.6;

// The shortest rotation taking the direction of `from` to that of `to`.
Quat rotation_between(const Vec3& from, const Vec3& to) {
  const double lengths = length(from) * length(to);
  if (lengths < 1e-9) return Quat::Identity();
  const Vec3 axis = cross(from, to);
  const double sine = length(axis) / lengths, cosine = dot(from, to) / lengths;
  if (sine < 1e-9) return Quat::Identity();  // Parallel; the antiparallel case does not arise for legs.
  return Quat::FromAxisAngle(axis * (1.0 / length(axis)), std::atan2(sine, cosine));
}

// World positions (model cm) of the feature joints, frames x joints: the decoded local
// positions placed on the integrated root, filtered toward the decoded velocities.
std::vector<Vec3> tracked_positions(const GeneratedMotion& motion, const RootTrajectory& root, int frames) {
  const int joints = static_cast<int>(feature_joint_names().size());
  const int dimension = joints * kFeaturesPerJoint;
  std::vector<Vec3> out(static_cast<size_t>(frames) * joints);
  for (int f = 0; f < frames; ++f) {
    const Quat facing = root.rotation(f);
    for (int k = 0; k < joints; ++k) {
      const float* v = motion.features.data() + static_cast<size_t>(f) * dimension + k * kFeaturesPerJoint;
      const Vec3 decoded = root.positions[f] + rotate(facing, Vec3{v[0], v[1], v[2]});
      Vec3& p = out[static_cast<size_t>(f) * joints + k];
      if (f == 0) {
        p = decoded;
      } else {
        const Vec3 moved = out[static_cast<size_t>(f - 1) * joints + k] + rotate(facing, Vec3{v[9], v[10], v[11]});
        p = lerp(decoded, moved, kVelocityTrust);
      }
    }
  }
  return out;
}

// For each joint of the skeleton, the feature slot of the leg child its bone should point at
// (hip to knee, knee to ankle, ankle to toe), or -1.
std::vector<int> leg_aim_children(const Skeleton& skeleton, const JointNameMap& names, std::vector<int>* child_joint) {
  std::vector<int> aim(skeleton.joint_count(), -1);
  child_joint->assign(skeleton.joint_count(), -1);
  const auto& feature_names = feature_joint_names();
  const auto slot = [&](const std::string& name) {
    return static_cast<int>(std::find(feature_names.begin(), feature_names.end(), name) - feature_names.begin());
  };
  for (const char* side : {"_L", "_R"}) {
    const std::string chain[] = {std::string("UpperLeg") + side, std::string("LowerLeg") + side,
                                 std::string("Foot") + side, std::string("Toes") + side};
    for (int i = 0; i + 1 < 4; ++i) {
      const int j = skeleton.find(names.user_name(chain[i]));
      const int c = skeleton.find(names.user_name(chain[i + 1]));
      if (j < 0 || c < 0 || skeleton.joint(c).parent != j) continue;
      aim[j] = slot(chain[i + 1]);
      (*child_joint)[j] = c;
    }
  }
  return aim;
}

Quat rotation_from_features(const float* joint_features) {
  std::array<double, 6> six_d;
  for (int i = 0; i < 6; ++i) six_d[i] = joint_features[3 + i];
  return normalized(quat_from_matrix(matrix_from_six_d(six_d)));
}

}  // namespace

Clip reconstruct_clip(const ClipAnalysis& input, const GeneratedMotion& motion, const JointNameMap& names,
                      double position_scale, const ContactLabels* planted) {
  const Skeleton& skeleton = *input.clip.skeleton;
  const std::vector<int> slots = feature_slots(skeleton, names);
  const int hips = input.body.hips;
  const int dimension = static_cast<int>(feature_joint_names().size()) * kFeaturesPerJoint;
  const int frames = std::min(motion.frames(), input.clip.frames);
  const RootTrajectory root =
      integrate_hip_velocity(motion.hip, input.root.positions[0], input.root.yaw[0]);
  const double to_input_units = 1.0 / position_scale;
  std::vector<Vec3> tracked = tracked_positions(motion, root, frames);
  if (planted) lock_planted_feet(&tracked, frames, *planted);
  const int tracked_joints = static_cast<int>(feature_joint_names().size());
  std::vector<int> aim_child;
  const std::vector<int> aim = leg_aim_children(skeleton, names, &aim_child);
  // For each thigh (hip joint) of the skeleton: the ankle's feature slot and joint, or -1.
  std::vector<int> thigh_ankle(skeleton.joint_count(), -1), thigh_ankle_joint(skeleton.joint_count(), -1);
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const int knee = aim_child[j];
    if (aim[j] < 0 || knee < 0 || aim[knee] < 0 || aim_child[knee] < 0) continue;
    if (feature_joint_names()[aim[j]].rfind("LowerLeg", 0) != 0) continue;
    thigh_ankle[j] = aim[knee];
    thigh_ankle_joint[j] = aim_child[knee];
  }
  const auto tracked_at = [&](int f, int slot) {
    return tracked[static_cast<size_t>(f) * tracked_joints + slot] * to_input_units;
  };

  // The input's own local transforms are the template: unknown joints and offsets stay as they are.
  PoseSequence poses = decode_poses(input.clip);
  poses.frames = frames;
  poses.rotations.resize(static_cast<size_t>(frames) * poses.joints);
  poses.translations.resize(static_cast<size_t>(frames) * poses.joints);
  std::vector<Quat> world_rotation(skeleton.joint_count());
  std::vector<Vec3> world_position(skeleton.joint_count());
  for (int f = 0; f < frames; ++f) {
    const float* row = motion.features.data() + static_cast<size_t>(f) * dimension;
    const Quat facing = root.rotation(f);
    for (int j = 0; j < skeleton.joint_count(); ++j) {
      const int parent = skeleton.joint(j).parent;
      const Quat parent_rotation = parent >= 0 ? world_rotation[parent] : Quat::Identity();
      const Vec3 parent_position = parent >= 0 ? world_position[parent] : Vec3{};
      if (slots[j] >= 0) {
        world_rotation[j] = facing * rotation_from_features(row + slots[j] * kFeaturesPerJoint);
        poses.rotation(f, j) = normalized(conjugate(parent_rotation) * world_rotation[j]);
      } else {
        world_rotation[j] = normalized(parent_rotation * poses.rotation(f, j));
      }
      if (j == hips && slots[j] >= 0) {
        const float* p = row + slots[j] * kFeaturesPerJoint;
        const Vec3 world = (root.positions[f] + rotate(facing, Vec3{p[0], p[1], p[2]})) * to_input_units;
        poses.translation(f, j) = rotate(conjugate(parent_rotation), world - parent_position);
        world_position[j] = world;
      } else {
        world_position[j] = parent_position + rotate(parent_rotation, poses.translation(f, j));
      }
      if (aim[j] >= 0) {
        // Legs follow the decoded joint positions, which carry the contacts more faithfully
        // than the chain of decoded rotations: turn the bone onto its child's position. With
        // the feet pinned, the thigh turns onto the knee that lets the shin reach the ankle.
        const Vec3 bone = rotate(world_rotation[j], poses.translation(f, aim_child[j]));
        Vec3 target = tracked_at(f, aim[j]);
        if (planted && thigh_ankle[j] >= 0) {
          const double thigh = length(poses.translation(f, aim_child[j]));
          const double shin = length(skeleton.joint(thigh_ankle_joint[j]).offset);
          target = two_bone_knee(world_position[j], tracked_at(f, thigh_ankle[j]), target, thigh, shin);
        }
        const Vec3 wanted = target - world_position[j];
        world_rotation[j] = normalized(rotation_between(bone, wanted) * world_rotation[j]);
        poses.rotation(f, j) = normalized(conjugate(parent_rotation) * world_rotation[j]);
      }
    }
  }
  Clip out = encode_poses(input.clip.skeleton, poses, input.clip.frames > 0 ? input.clip.frame(0) : nullptr);
  if (input.source_frame_time == out.frame_time) return out;
  out = resample(out, input.source_frame_time);
  // Resampling there and back can lose the last frame or two: hold the last pose, so the
  // result has the input's length exactly.
  const size_t stride = out.stride();
  out.values.resize(static_cast<size_t>(input.source_frames) * stride);
  for (int f = out.frames; f < input.source_frames; ++f) {
    std::copy_n(out.values.data() + static_cast<size_t>(f - 1) * stride, stride, out.values.data() + f * stride);
  }
  out.frames = input.source_frames;
  return out;
}

}  // namespace motionstyle
