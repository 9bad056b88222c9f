#include "core/stylize/reconstruct.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/motion/features.h"
#include "core/motion/resample.h"
#include "core/motion/rotation.h"
#include "core/stylize/foot_lock.h"
#include "core/stylize/resampled_legs.h"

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

// The feature joints' world positions of `analysis` (model cm), frames x joints.
std::vector<Vec3> feature_positions(const ClipAnalysis& analysis) {
  const int joints = static_cast<int>(feature_joint_names().size());
  const PoseFeatures& features = analysis.features;
  std::vector<Vec3> out(static_cast<size_t>(features.frames) * joints);
  for (int f = 0; f < features.frames; ++f) {
    const Quat facing = analysis.root.rotation(f);
    for (int k = 0; k < joints; ++k) {
      const float* v = features.frame(f) + k * kFeaturesPerJoint;
      out[static_cast<size_t>(f) * joints + k] = analysis.root.positions[f] + rotate(facing, Vec3{v[0], v[1], v[2]});
    }
  }
  return out;
}

// For each joint of the skeleton, the feature slot of the leg child its bone should point at
// (hip to knee, knee to ankle, ankle to toe), or -1.
std::vector<int> leg_aim_children(const Skeleton& skeleton, const JointNameMap& names, std::vector<int>* child_joint) {
  std::vector<int> aim(skeleton.joint_count(), -1);
  child_joint->assign(skeleton.joint_count(), -1);
  for (const char* side : {"_L", "_R"}) {
    const std::string chain[] = {std::string("UpperLeg") + side, std::string("LowerLeg") + side,
                                 std::string("Foot") + side, std::string("Toes") + side};
    for (int i = 0; i + 1 < 4; ++i) {
      const int j = skeleton.find(names.user_name(chain[i]));
      const int c = skeleton.find(names.user_name(chain[i + 1]));
      if (j < 0 || c < 0 || skeleton.joint(c).parent != j) continue;
      aim[j] = feature_slot(chain[i + 1]);
      (*child_joint)[j] = c;
    }
  }
  return aim;
}

// The skeleton's foot bones, ankle to toe, {left, right} in model cm: 0 for a foot it lacks.
std::array<double, 2> foot_lengths(const Skeleton& skeleton, const std::vector<int>& aim,
                                   const std::vector<int>& aim_child, double position_scale) {
  std::array<double, 2> lengths{0, 0};
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    if (aim[j] < 0) continue;
    const std::string& child = feature_joint_names()[aim[j]];
    if (child.rfind("Toes", 0) != 0) continue;
    lengths[child.back() == 'R' ? 1 : 0] = length(skeleton.joint(aim_child[j]).offset) * position_scale;
  }
  return lengths;
}

Quat rotation_from_features(const float* joint_features) {
  std::array<double, 6> six_d;
  for (int i = 0; i < 6; ++i) six_d[i] = joint_features[3 + i];
  return normalized(quat_from_matrix(matrix_from_six_d(six_d)));
}

// The most the hips come down for the legs to reach their pinned ankles (model cm): past it
// the motion's own hip height wins, and the foot is left short of its pin.
constexpr double kMaxHipDropCm = 4.0;
// Frames over which the hips ease into and out of a drop, so that they never jump.
constexpr int kHipDropEaseFrames = 6;
// The share of a leg's full length that it reaches to: a leg held dead straight looks locked.
constexpr double kReachShare = 0.995;

// How far the hip joint at `hip` must come straight down for a leg of `length` to reach
// `ankle` with kReachShare of it; 0 where it reaches already, or where the ankle lies too far
// sideways for any drop to bring it within reach.
double hip_drop_to_reach(const Vec3& hip, const Vec3& ankle, double length) {
  const double reach = kReachShare * length;
  const Vec3 d = ankle - hip;
  if (dot(d, d) <= reach * reach) return 0.0;
  const double sideways = d.x * d.x + d.z * d.z;
  if (sideways >= reach * reach) return 0.0;
  // The drop that puts the ankle at reach: -d.y - sqrt(reach^2 - sideways), d.y being negative.
  return std::max(0.0, -d.y - std::sqrt(reach * reach - sideways));
}

// The drop at each frame: the largest needed nearby, tapering linearly with the distance in
// frames, and never more than `most`.
std::vector<double> eased_hip_drop(const std::vector<double>& needed, double most) {
  const int frames = static_cast<int>(needed.size());
  std::vector<double> out(needed.size(), 0.0);
  for (int f = 0; f < frames; ++f) {
    for (int k = -kHipDropEaseFrames; k <= kHipDropEaseFrames; ++k) {
      if (f + k < 0 || f + k >= frames) continue;
      const double weight = 1.0 - static_cast<double>(std::abs(k)) / (kHipDropEaseFrames + 1);
      out[f] = std::max(out[f], std::min(needed[f + k], most) * weight);
    }
  }
  return out;
}

}  // namespace

namespace {

// A rig of another rest pose stands on its feet otherwise than the capture: the decoder gives
// the capture's feet (their ankles and toes at the capture's heights when planted). Each foot
// joint is moved up or down onto the input's own floor of it, as the rig has it.
void set_feet_on_input_floors(const ClipAnalysis& input, const RigReading& rig, int frames, std::vector<Vec3>* tracked) {
  const int joints = static_cast<int>(feature_joint_names().size());
  const double percentile = ContactThresholds{}.floor_percentile;
  const auto floor_of = [](const auto& height_at, int frame_count, int left, int right, double p) {
    std::vector<double> l, r;
    for (int f = 0; f < frame_count; ++f) {
      l.push_back(height_at(f, left));
      r.push_back(height_at(f, right));
    }
    return floor_height(l, r, p);
  };
  const auto decoded = [&](int f, int slot) { return (*tracked)[static_cast<size_t>(f) * joints + slot].y; };
  const auto read = [&](int f, int j) { return input.poses.position(f, j).y; };
  const BodyJoints& b = input.body;
  const int input_frames = input.poses.frames;
  const double ankle = floor_of(read, input_frames, b.ankle_left, b.ankle_right, percentile) + rig.ankle_floor_shift -
                       floor_of(decoded, frames, feature_slot("Foot_L"), feature_slot("Foot_R"), percentile);
  const double toe = floor_of(read, input_frames, b.toe_left, b.toe_right, percentile) + rig.toe_floor_shift -
                     floor_of(decoded, frames, feature_slot("Toes_L"), feature_slot("Toes_R"), percentile);
  for (int f = 0; f < frames; ++f) {
    for (const char* name : {"Foot_L", "Foot_R"}) (*tracked)[static_cast<size_t>(f) * joints + feature_slot(name)].y += ankle;
    for (const char* name : {"Toes_L", "Toes_R"}) (*tracked)[static_cast<size_t>(f) * joints + feature_slot(name)].y += toe;
  }
}

}  // namespace

Clip reconstruct_clip(const ClipAnalysis& input, const GeneratedMotion& motion, const JointNameMap& names,
                      double position_scale, const ContactLabels* planted, const RigReading* rig,
                      PlantedLabels labels) {
  const RestPoseRetarget* retarget = rig ? &rig->retarget : nullptr;
  const Skeleton& skeleton = *input.clip.skeleton;
  const std::vector<int> slots = feature_slots(skeleton, names);
  const int hips = input.body.hips;
  const int dimension = static_cast<int>(feature_joint_names().size()) * kFeaturesPerJoint;
  const int frames = std::min(motion.frames(), input.clip.frames);
  RootTrajectory root = integrate_hip_velocity(motion.hip, input.root.positions[0], input.root.yaw[0]);
  const double to_input_units = 1.0 / position_scale;
  std::vector<Vec3> tracked = tracked_positions(motion, root, frames);
  const int tracked_joints = static_cast<int>(feature_joint_names().size());
  if (rig && !rig->retarget.identity) set_feet_on_input_floors(input, *rig, frames, &tracked);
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
  // A rig of another rest pose was read with its thighs where the capture's hips put them
  // (rig_proportions.h); its legs hang from its own hip joints, so each leg's decoded joints are
  // moved across by the difference between the two as the hips are posed (on the ground plane:
  // the floors are set above), before the feet are pinned, so that a pinned foot stays still.
  const bool own_hips = rig && !rig->retarget.identity;
  std::vector<int> leg_side(tracked_joints, -1);
  for (int s = 0; s < tracked_joints; ++s) {
    const std::string& name = feature_joint_names()[s];
    if (is_leg_joint(name)) leg_side[s] = name.back() == 'R' ? 1 : 0;
  }
  std::array<Vec3, 2> leg_shift{};

  // The input's own local transforms are the template: unknown joints and offsets stay as they are.
  PoseSequence poses = decode_poses(input.clip);
  poses.frames = frames;
  poses.rotations.resize(static_cast<size_t>(frames) * poses.joints);
  poses.translations.resize(static_cast<size_t>(frames) * poses.joints);
  std::vector<Quat> world_rotation(skeleton.joint_count());
  std::vector<Vec3> world_position(skeleton.joint_count());
  const auto thigh_length = [&](int f, int thigh) { return length(poses.translation(f, aim_child[thigh])); };
  const auto shin_length = [&](int thigh) { return length(skeleton.joint(thigh_ankle_joint[thigh]).offset); };
  // 0 for the left leg's thigh, 1 for the right's.
  const auto foot_of = [&](int thigh) { return feature_joint_names()[aim[thigh]].back() == 'R' ? 1 : 0; };
  // Frame f's pose, its hips `drop` lower (input units).
  const auto pose_frame = [&](int f, double drop) {
    const float* row = motion.features.data() + static_cast<size_t>(f) * dimension;
    const Quat facing = root.rotation(f);
    for (int j = 0; j < skeleton.joint_count(); ++j) {
      const int parent = skeleton.joint(j).parent;
      const Quat parent_rotation = parent >= 0 ? world_rotation[parent] : Quat::Identity();
      const Vec3 parent_position = parent >= 0 ? world_position[parent] : Vec3{};
      if (slots[j] >= 0) {
        world_rotation[j] = facing * rotation_from_features(row + slots[j] * kFeaturesPerJoint);
        if (retarget && !retarget->identity) {
          world_rotation[j] = normalized(world_rotation[j] * conjugate(retarget->to_model[slots[j]]));
        }
        poses.rotation(f, j) = normalized(conjugate(parent_rotation) * world_rotation[j]);
      } else {
        world_rotation[j] = normalized(parent_rotation * poses.rotation(f, j));
      }
      if (j == hips && slots[j] >= 0) {
        const float* p = row + slots[j] * kFeaturesPerJoint;
        Vec3 world = (root.positions[f] + rotate(facing, Vec3{p[0], p[1], p[2]})) * to_input_units;
        world.y -= drop;
        poses.translation(f, j) = rotate(conjugate(parent_rotation), world - parent_position);
        world_position[j] = world;
      } else {
        world_position[j] = parent_position + rotate(parent_rotation, poses.translation(f, j));
      }
      if (own_hips && slots[j] >= 0 && leg_side[slots[j]] >= 0 &&
          feature_joint_names()[slots[j]].rfind("UpperLeg", 0) == 0) {
        const int side = leg_side[slots[j]];
        const Quat model_hips = world_rotation[hips] * rig->retarget.to_model[slots[hips]];
        const Vec3 model_thigh = world_position[hips] + rotate(model_hips, rig->model_thigh_offset[side]) * to_input_units;
        const Vec3 across = world_position[j] - model_thigh;
        leg_shift[side] = {across.x, 0, across.z};
      }
      if (aim[j] >= 0) {
        // Legs follow the decoded joint positions, which carry the contacts more faithfully
        // than the chain of decoded rotations: turn the bone onto its child's position. With
        // the feet pinned, the thigh turns onto the knee that lets the shin reach the ankle.
        const Vec3 bone = rotate(world_rotation[j], poses.translation(f, aim_child[j]));
        Vec3 target = tracked_at(f, aim[j]);
        if (planted && thigh_ankle[j] >= 0) {
          target = two_bone_knee(world_position[j], tracked_at(f, thigh_ankle[j]), target, thigh_length(f, j),
                                 shin_length(j));
        }
        const Vec3 wanted = target - world_position[j];
        world_rotation[j] = normalized(rotation_between(bone, wanted) * world_rotation[j]);
        poses.rotation(f, j) = normalized(conjugate(parent_rotation) * world_rotation[j]);
      }
    }
  };
  if (own_hips) {
    // The hips and trunk alone place the thighs, whatever the legs' targets: a first pass finds
    // each frame's shift.
    for (int f = 0; f < frames; ++f) {
      pose_frame(f, 0.0);
      for (int slot = 0; slot < tracked_joints; ++slot) {
        if (leg_side[slot] >= 0) tracked[static_cast<size_t>(f) * tracked_joints + slot] += leg_shift[leg_side[slot]] * position_scale;
      }
    }
  }
  if (planted) {
    SwingProfiles content_swings;
    if (labels == PlantedLabels::kEdited) {
      content_swings = swing_profiles(feature_positions(input), input.features.frames, input.contacts);
    }
    lock_planted_feet(&tracked, frames, *planted, foot_lengths(skeleton, aim, aim_child, position_scale), labels,
                      content_swings);
  }
  // An in-place cycle's answer goes back onto its belt, its feet pinned on the ground sliding
  // with it as the input's do.
  const Vec3& belt = input.treadmill_belt;
  if (belt.x != 0 || belt.z != 0) {
    for (int f = 0; f < frames; ++f) {
      root.positions[f] += belt * static_cast<double>(f);
      for (int s = 0; s < tracked_joints; ++s) tracked[static_cast<size_t>(f) * tracked_joints + s] += belt * static_cast<double>(f);
    }
  }
  std::vector<double> drop(static_cast<size_t>(frames), 0.0);
  if (planted) {
    // A pinned ankle can lie a little beyond the leg's reach (the decoded hips are a little
    // high for it). The leg then points at it but stops short, its foot dragged along with the
    // hips, and any contact detector reads that foot as lifting off mid-stance. So the hips come
    // down as far as the planted legs need.
    std::vector<double> needed(static_cast<size_t>(frames), 0.0);
    for (int f = 0; f < frames; ++f) {
      pose_frame(f, 0.0);
      for (int j = 0; j < skeleton.joint_count(); ++j) {
        if (thigh_ankle[j] < 0 || f >= static_cast<int>(planted->size()) || !(*planted)[f][foot_of(j)]) continue;
        needed[f] = std::max(needed[f], hip_drop_to_reach(world_position[j], tracked_at(f, thigh_ankle[j]),
                                                          thigh_length(f, j) + shin_length(j)));
      }
    }
    drop = eased_hip_drop(needed, kMaxHipDropCm * to_input_units);
  }
  for (int f = 0; f < frames; ++f) pose_frame(f, drop[f]);
  Clip out = encode_poses(input.clip.skeleton, poses, input.clip.frames > 0 ? input.clip.frame(0) : nullptr);
  if (input.source_frame_time == out.frame_time) return out;
  const Clip model_rate = out;
  out = resample(out, input.source_frame_time);
  keep_ankle_paths_between_frames(model_rate, input.body, &out);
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
