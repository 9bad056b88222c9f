#include "core/motion/rest_pose.h"

#include <algorithm>
#include <cmath>

#include "core/motion/features.h"
#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"

namespace motionstyle {
namespace {

// Each joint's rotation is read off the bone it turns: the joint it aims at. Joints that aim at
// nothing the model knows (the head, hands, toes) turn as their parent does; the hips are the
// body's frame.
const std::vector<std::pair<std::string, std::string>>& aim_joints() {
  static const std::vector<std::pair<std::string, std::string>> kAims = {
      {"Spine", "Chest"},           {"Chest", "Neck"},           {"Neck", "Head"},
      {"Shoulder_L", "UpperArm_L"}, {"UpperArm_L", "LowerArm_L"}, {"LowerArm_L", "Hand_L"},
      {"Shoulder_R", "UpperArm_R"}, {"UpperArm_R", "LowerArm_R"}, {"LowerArm_R", "Hand_R"},
      {"UpperLeg_L", "LowerLeg_L"}, {"LowerLeg_L", "Foot_L"},     {"Foot_L", "Toes_L"},
      {"UpperLeg_R", "LowerLeg_R"}, {"LowerLeg_R", "Foot_R"},     {"Foot_R", "Toes_R"}};
  return kAims;
}

// A rest bone this close in direction (cos 8 degrees) to the capture's is taken as the same.
constexpr double kSameDirection = 0.99;
// A rig stands when its trunk and legs are within ~35 degrees of vertical at rest.
constexpr double kUpright = 0.82;

int slot_of(const std::string& name) {
  const auto& names = feature_joint_names();
  return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
}

Vec3 unit(const Vec3& v) {
  const double n = length(v);
  return n > 1e-12 ? v * (1.0 / n) : Vec3{};
}

// Left, up and forward (x, y, z of the model's local frame) of a body whose feature joints are
// at `at` (per slot).
Mat3 body_frame(const std::vector<Vec3>& at) {
  const Vec3 up = unit(at[slot_of("Neck")] - at[slot_of("Hips")]);
  const Vec3 across = at[slot_of("UpperLeg_L")] - at[slot_of("UpperLeg_R")];
  const Vec3 left = unit(across - up * dot(across, up));
  const Vec3 forward = cross(left, up);
  Mat3 m;
  for (int r = 0; r < 3; ++r) {
    const double row[3] = {r == 0 ? left.x : r == 1 ? left.y : left.z, r == 0 ? up.x : r == 1 ? up.y : up.z,
                           r == 0 ? forward.x : r == 1 ? forward.y : forward.z};
    for (int c = 0; c < 3; ++c) m(r, c) = row[c];
  }
  return m;
}

Mat3 transposed(const Mat3& m) {
  Mat3 t;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) t(r, c) = m(c, r);
  return t;
}

// The shortest rotation turning direction `from` onto `to` (about any perpendicular axis when
// they are opposite).
Quat shortest_arc(const Vec3& from, const Vec3& to) {
  const Vec3 a = unit(from), b = unit(to);
  const Vec3 axis = cross(a, b);
  const double sine = length(axis), cosine = dot(a, b);
  if (sine < 1e-9) {
    if (cosine > 0) return Quat::Identity();
    const Vec3 other = std::fabs(a.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    return Quat::FromAxisAngle(unit(cross(a, other)), M_PI);
  }
  return Quat::FromAxisAngle(axis * (1.0 / sine), std::atan2(sine, cosine));
}

// Per feature slot, the direction to its aim joint, given the slots' positions; zero for joints
// without one.
std::vector<Vec3> aim_directions(const std::vector<Vec3>& at) {
  std::vector<Vec3> out(at.size());
  for (const auto& [joint, aim] : aim_joints()) out[slot_of(joint)] = unit(at[slot_of(aim)] - at[slot_of(joint)]);
  return out;
}

Result<std::vector<int>> feature_joints_of(const Skeleton& skeleton, const JointNameMap& names) {
  return resolve_joints(skeleton, feature_joint_names(), names);
}

}  // namespace

std::vector<Vec3> zero_pose_positions(const Skeleton& skeleton) {
  // No rotation anywhere: a joint's place is the sum of the offsets above it.
  std::vector<Vec3> rest(skeleton.joint_count());
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const int parent = skeleton.joint(j).parent;
    rest[j] = (parent >= 0 ? rest[parent] : Vec3{}) + skeleton.joint(j).offset;
  }
  return rest;
}

Result<ModelRestPose> model_rest_pose(const Clip& clip) {
  auto joints = feature_joints_of(*clip.skeleton, {});
  if (!joints.ok()) return joints.status();
  const std::vector<int>& slots = joints.value();
  const std::vector<Vec3> zero = zero_pose_positions(*clip.skeleton);
  std::vector<Vec3> zero_at;
  for (int j : slots) zero_at.push_back(zero[j]);

  const GlobalPoses poses = forward_kinematics(clip);
  const int hips = slots[slot_of("Hips")], left = slots[slot_of("Foot_L")], right = slots[slot_of("Foot_R")];
  int standing = 0;
  double highest = -1e30;
  for (int f = 0; f < poses.frames; ++f) {
    const double height = poses.position(f, hips).y - std::min(poses.position(f, left).y, poses.position(f, right).y);
    if (height > highest) highest = height, standing = f;
  }
  ModelRestPose out;
  std::vector<Vec3> standing_at;
  for (int j : slots) {
    standing_at.push_back(poses.position(standing, j));
    out.standing_rotation.push_back(poses.rotation(standing, j));
  }
  out.zero_pose_aim = aim_directions(zero_at);
  out.standing_aim = aim_directions(standing_at);
  out.zero_pose_body = body_frame(zero_at);
  out.standing_body = body_frame(standing_at);
  return out;
}

Result<RestPoseRetarget> rest_pose_retarget(const Skeleton& skeleton, const JointNameMap& names,
                                            const ModelRestPose& model) {
  auto joints = feature_joints_of(skeleton, names);
  if (!joints.ok()) return joints.status();
  const std::vector<Vec3> zero = zero_pose_positions(skeleton);
  std::vector<Vec3> rest_at;
  for (int j : joints.value()) rest_at.push_back(zero[j]);
  const std::vector<Vec3> rest_aim = aim_directions(rest_at);
  const Mat3 rest_body = body_frame(rest_at);

  const size_t slots = rest_at.size();
  RestPoseRetarget out;
  out.to_model.assign(slots, Quat::Identity());
  // The capture's own rig (under any names): its bones rest where the model's do.
  bool same = true;
  for (int c = 0; c < 2; ++c) same = same && dot(rest_body.column(c), model.zero_pose_body.column(c)) > kSameDirection;
  for (size_t s = 0; s < slots; ++s) {
    if (length(rest_aim[s]) > 0) same = same && dot(rest_aim[s], model.zero_pose_aim[s]) > kSameDirection;
  }
  if (same) return out;
  // A rest pose that does not stand says nothing of what its rotations mean: left as it is.
  const Vec3 thigh_l = rest_at[slot_of("Foot_L")] - rest_at[slot_of("UpperLeg_L")];
  const Vec3 thigh_r = rest_at[slot_of("Foot_R")] - rest_at[slot_of("UpperLeg_R")];
  const bool stands = rest_body.column(1).y > kUpright && unit(thigh_l).y < -kUpright && unit(thigh_r).y < -kUpright;
  if (!stands) return out;

  // The body as a whole: the model's standing frame turned onto the rig's rest frame.
  const Quat body = normalized(quat_from_matrix(rest_body * transposed(model.standing_body)));
  // Per joint, the world turn C taking the model's standing bone onto the rig's resting one:
  // then world_model = world_rig * rest_rig^-1 * C * standing_model, and rest_rig (the zero
  // pose) has no rotation.
  std::vector<Quat> turn(slots, body);
  const auto& names_list = feature_joint_names();
  for (size_t s = 0; s < slots; ++s) {
    if (names_list[s] == "Hips") continue;
    // The collars rest as the capture's do on every rig we know, but their joints sit elsewhere
    // (CMU's on the neck, its collar bone rising 26 degrees to the shoulder): matched by
    // direction, a rig at rest would read as a shrug, and an answer give its shoulders back
    // level with the neck. They turn with the chest instead.
    const bool collar = names_list[s].rfind("Shoulder", 0) == 0;
    if (length(rest_aim[s]) > 0 && !collar) {
      turn[s] = normalized(shortest_arc(rotate(body, model.standing_aim[s]), rest_aim[s]) * body);
    } else {
      // Aims at nothing the model knows: turned as its nearest feature ancestor (listed earlier).
      int parent = skeleton.joint(joints.value()[s]).parent;
      int parent_slot = -1;
      while (parent >= 0 && parent_slot < 0) {
        const auto found = std::find(joints.value().begin(), joints.value().end(), parent);
        if (found != joints.value().end()) parent_slot = static_cast<int>(found - joints.value().begin());
        else parent = skeleton.joint(parent).parent;
      }
      if (parent_slot >= 0) turn[s] = turn[parent_slot];
    }
  }
  for (size_t s = 0; s < slots; ++s) out.to_model[s] = normalized(turn[s] * model.standing_rotation[s]);
  out.identity = false;
  return out;
}

Result<Clip> retarget_clip(const Clip& clip, std::shared_ptr<const Skeleton> rig, const JointNameMap& rig_names,
                           const ModelRestPose& model) {
  auto source_joints = feature_joints_of(*clip.skeleton, {});
  if (!source_joints.ok()) return source_joints.status();
  auto rig_joints = feature_joints_of(*rig, rig_names);
  if (!rig_joints.ok()) return rig_joints.status();
  auto retarget = rest_pose_retarget(*rig, rig_names, model);
  if (!retarget.ok()) return retarget.status();
  auto source_legs = hip_height(*clip.skeleton);
  if (!source_legs.ok()) return source_legs.status();
  auto rig_legs = hip_height(*rig, rig_names);
  if (!rig_legs.ok()) return rig_legs.status();
  const double scale = rig_legs.value() / source_legs.value();

  std::vector<int> slot_of_joint(rig->joint_count(), -1);
  for (size_t s = 0; s < rig_joints.value().size(); ++s) slot_of_joint[rig_joints.value()[s]] = static_cast<int>(s);
  const int source_hips = source_joints.value()[slot_of("Hips")];
  const GlobalPoses source = forward_kinematics(clip);
  PoseSequence poses;
  poses.frames = clip.frames;
  poses.joints = rig->joint_count();
  poses.frame_time = clip.frame_time;
  poses.rotations.assign(static_cast<size_t>(poses.frames) * poses.joints, Quat::Identity());
  poses.translations.resize(poses.rotations.size());
  std::vector<Quat> world_rotation(poses.joints);
  std::vector<Vec3> world_position(poses.joints);
  for (int f = 0; f < poses.frames; ++f) {
    for (int j = 0; j < poses.joints; ++j) {
      const int parent = rig->joint(j).parent;
      const Quat parent_rotation = parent >= 0 ? world_rotation[parent] : Quat::Identity();
      const Vec3 parent_position = parent >= 0 ? world_position[parent] : Vec3{};
      const int slot = slot_of_joint[j];
      world_rotation[j] = slot >= 0 ? normalized(source.rotation(f, source_joints.value()[slot]) *
                                                 conjugate(retarget.value().to_model[slot]))
                                    : parent_rotation;
      poses.rotation(f, j) = normalized(conjugate(parent_rotation) * world_rotation[j]);
      if (slot == slot_of("Hips")) {
        world_position[j] = source.position(f, source_hips) * scale;
        poses.translation(f, j) = rotate(conjugate(parent_rotation), world_position[j] - parent_position);
      } else {
        poses.translation(f, j) = rig->joint(j).offset;
        world_position[j] = parent_position + rotate(parent_rotation, poses.translation(f, j));
      }
    }
  }
  return encode_poses(std::move(rig), poses);
}

}  // namespace motionstyle
