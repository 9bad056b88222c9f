#include "core/motion/loop.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/motion/body_joints.h"
#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"

namespace motionstyle {
namespace {

// Within this share of the hip height (mean joint distance, hips-relative) a clip's last pose
// meets its first; within the smaller one it is the first pose again.
constexpr double kLoopCloses = 0.04;
constexpr double kLoopRepeats = 0.005;
// ... or within this many of the clip's median frame-to-frame changes.
constexpr double kLoopStepsClose = 1.5;
// ... and is the first pose again within this share of one.
constexpr double kLoopRepeatsSteps = 0.5;

// The top-most joint with position channels: the one that carries the body's travel.
int travelling_joint(const Skeleton& skeleton) {
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    for (Channel c : skeleton.joint(j).channels) {
      if (c < Channel::kXrotation) return j;
    }
  }
  return -1;
}

// Adds `shift` (in the joint's parent frame) to joint `j`'s position channels of one frame.
void shift_position(const Skeleton& skeleton, int j, const Vec3& shift, double* row) {
  const Skeleton::Joint& joint = skeleton.joint(j);
  for (size_t c = 0; c < joint.channels.size(); ++c) {
    const Channel channel = joint.channels[c];
    if (channel == Channel::kXposition) row[joint.first_channel + c] += shift.x;
    if (channel == Channel::kYposition) row[joint.first_channel + c] += shift.y;
    if (channel == Channel::kZposition) row[joint.first_channel + c] += shift.z;
  }
}

// The world travel in the travelling joint's parent frame (at the clip's first frame).
Vec3 in_parent_frame(const GlobalPoses& poses, const Skeleton& skeleton, int j, const Vec3& travel) {
  const int parent = skeleton.joint(j).parent;
  return parent < 0 ? travel : rotate(conjugate(poses.rotation(0, parent)), travel);
}

}  // namespace

std::optional<LoopCycle> find_loop(const Clip& clip, const JointNameMap& names, bool even_if_open) {
  if (clip.frames < 4 || travelling_joint(*clip.skeleton) < 0) return std::nullopt;
  auto body = BodyJoints::Resolve(*clip.skeleton, names);
  auto legs = hip_height(*clip.skeleton, names);
  if (!body.ok() || !legs.ok() || !(legs.value() > 0)) return std::nullopt;
  const GlobalPoses poses = forward_kinematics(clip);
  const int hips = body.value().hips, last = clip.frames - 1;
  // Over the body: the hips and what hangs from them (not a static scene root above them).
  std::vector<int> body_joints;
  for (int j = 0; j < poses.joints; ++j) {
    int a = j;
    while (a >= 0 && a != hips) a = clip.skeleton->joint(a).parent;
    if (a == hips) body_joints.push_back(j);
  }
  // Mean joint distance between two frames' poses, about the hips.
  const auto pose_distance = [&](int f, int g) {
    double sum = 0;
    for (const int j : body_joints) {
      sum += length((poses.position(f, j) - poses.position(f, hips)) - (poses.position(g, j) - poses.position(g, hips)));
    }
    return sum / std::max<size_t>(1, body_joints.size());
  };
  const double distance = pose_distance(last, 0);
  // A loop cut one frame short of its first pose is a frame's move away from it: a run's is
  // larger than a walk's, so the ends meet within the clip's own typical frame-to-frame change
  // too (Xbot's 0.71 s run: 6 cm).
  std::vector<double> steps;
  for (int f = 1; f < clip.frames; ++f) steps.push_back(pose_distance(f, f - 1));
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  const double frame_step = steps[steps.size() / 2];
  const double tolerance = std::max(kLoopCloses * legs.value(), kLoopStepsClose * frame_step);
  const double height_change = std::fabs(poses.position(last, hips).y - poses.position(0, hips).y);
  const bool closes = distance <= tolerance && height_change <= tolerance;
  if (!closes && !even_if_open) return std::nullopt;

  LoopCycle cycle;
  // Nearer its first pose than half a frame's move, the last frame is that pose again: played
  // as a frame of its own, the loop would stand still for most of a frame at every seam (Xbot's
  // walk: its last frame a fifth of a frame's move short of its first, its planted foot stalled
  // on a belt that runs on).
  cycle.last_repeats_first = distance < kLoopRepeats * legs.value() || distance < kLoopRepeatsSteps * frame_step;
  cycle.frames = cycle.last_repeats_first ? clip.frames - 1 : clip.frames;
  Vec3 travel = poses.position(last, hips) - poses.position(0, hips);
  // A last frame one step short of the first pose: the cycle closes one frame's move later.
  if (!cycle.last_repeats_first) travel += poses.position(last, hips) - poses.position(last - 1, hips);
  cycle.travel = {travel.x, 0, travel.z};
  return cycle;
}

Clip repeat_loop(const Clip& clip, const LoopCycle& cycle, int cycles) {
  const Skeleton& skeleton = *clip.skeleton;
  const int mover = travelling_joint(skeleton);
  const Vec3 step = in_parent_frame(forward_kinematics(clip), skeleton, mover, cycle.travel);
  Clip out = clip;
  out.frames = cycle.frames * cycles;
  out.values.resize(static_cast<size_t>(out.frames) * clip.stride());
  for (int c = 0; c < cycles; ++c) {
    for (int f = 0; f < cycle.frames; ++f) {
      double* row = out.frame(c * cycle.frames + f);
      std::copy_n(clip.frame(f), clip.stride(), row);
      shift_position(skeleton, mover, step * static_cast<double>(c), row);
    }
  }
  return out;
}

Clip cut_cycle(const Clip& repeated, const LoopCycle& cycle, int index) {
  const Skeleton& skeleton = *repeated.skeleton;
  const int mover = travelling_joint(skeleton);
  const GlobalPoses world = forward_kinematics(repeated);
  const Vec3 step = in_parent_frame(world, skeleton, mover, cycle.travel);
  const PoseSequence all = decode_poses(repeated);
  const int first = index * cycle.frames, next = first + cycle.frames;
  const int frames = cycle.frames + (cycle.last_repeats_first ? 1 : 0);
  // An open cycle (its last frame the one before its first, as Xbot's run is cut) of enough
  // frames is cut closed: its frames spread over the whole cycle, a frame's worth faster, so
  // that its last is its first pose again, moved on by the travel. A player that wraps at the
  // last keyframe (three.js, glTF viewers) then shows no seam where the input jumped a frame's
  // motion. A short cycle stays open: 11 frames (Babylon.js's Walking.glb at 10 fps) would play
  // 10% faster, its planted feet off their belt.
  const bool closing = !cycle.last_repeats_first && frames >= 2 && 1.0 / (frames - 1) <= kMostClosingSpeedUp;
  const double source_per_frame = closing ? static_cast<double>(cycle.frames) / (frames - 1) : 1.0;
  PoseSequence poses;
  poses.frames = frames;
  poses.joints = all.joints;
  poses.frame_time = all.frame_time;
  poses.rotations.resize(static_cast<size_t>(frames) * all.joints);
  poses.translations.resize(poses.rotations.size());
  for (int j = 0; j < all.joints; ++j) {
    // What the next cycle's start lacks of this one's, eased in over the cycle: at its end the
    // joint arrives where this cycle began (and, for the travelling joint, one travel on).
    const Quat seam = normalized(all.rotation(first, j) * conjugate(all.rotation(next, j)));
    const Vec3 carried = j == mover ? step : Vec3{};
    const Vec3 gap = all.translation(next, j) - all.translation(first, j) - carried;
    const Vec3 back = j == mover ? step * static_cast<double>(index) : Vec3{};
    for (int f = 0; f < frames; ++f) {
      const double source = f * source_per_frame;
      const int below = std::min(static_cast<int>(source), cycle.frames);
      const int above = std::min(below + 1, cycle.frames);
      const double u = source - below;
      const Quat rotation = slerp(all.rotation(first + below, j), all.rotation(first + above, j), u);
      const Vec3 translation = all.translation(first + below, j) * (1 - u) + all.translation(first + above, j) * u;
      const double t = source / cycle.frames;
      poses.rotation(f, j) = normalized(slerp(Quat::Identity(), seam, t) * rotation);
      poses.translation(f, j) = translation - gap * t - back;
    }
  }
  return encode_poses(repeated.skeleton, poses, repeated.frame(first));
}

}  // namespace motionstyle
