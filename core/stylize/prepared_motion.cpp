#include "core/stylize/prepared_motion.h"

#include <cmath>
#include <sstream>

#include "core/motion/treadmill.h"
#include "core/stylize/stylizer.h"

namespace motionstyle {
namespace {

Status check_length(const Clip& clip) {
  const double seconds = clip.frames * clip.frame_time;
  std::ostringstream message;
  if (clip.frames < 2 || seconds < kMinClipSeconds - 1e-9) {
    message << "the clip is too short: " << clip.frames << " frames (" << seconds << " s); at least "
            << kMinClipSeconds << " s is needed";
    return Status::Error(message.str());
  }
  if (seconds > kMaxClipSeconds) {
    message << "the clip is too long: " << seconds << " s; at most " << kMaxClipSeconds << " s";
    return Status::Error(message.str());
  }
  for (size_t i = 0; i < clip.values.size(); ++i) {
    if (!std::isfinite(clip.values[i])) {
      message << "frame " << i / clip.stride() << " has a value that is not a finite number";
      return Status::Error(message.str());
    }
  }
  return Status::Ok();
}

std::vector<Vec3> scaled_positions(const Clip& clip, double scale) {
  std::vector<Vec3> positions = forward_kinematics(clip).positions;
  for (Vec3& p : positions) p = p * scale;
  return positions;
}

// The ankles' and toes' floors of the rig as it is (at the model's size) over those of the
// model's view of it.
void set_floor_shifts(const ClipAnalysis& a, double scale, RigReading* out) {
  const std::vector<Vec3> own = scaled_positions(a.clip, scale);
  const int joints = a.poses.joints;
  const double percentile = ContactThresholds{}.floor_percentile;
  const auto floor = [&](const std::vector<Vec3>& positions, int left, int right) {
    std::vector<double> l, r;
    for (int f = 0; f < a.poses.frames; ++f) {
      l.push_back(positions[static_cast<size_t>(f) * joints + left].y);
      r.push_back(positions[static_cast<size_t>(f) * joints + right].y);
    }
    return floor_height(l, r, percentile);
  };
  const BodyJoints& b = a.body;
  out->ankle_floor_shift = floor(own, b.ankle_left, b.ankle_right) - floor(a.poses.positions, b.ankle_left, b.ankle_right);
  out->toe_floor_shift = floor(own, b.toe_left, b.toe_right) - floor(a.poses.positions, b.toe_left, b.toe_right);
}

}  // namespace

Result<std::shared_ptr<const PreparedMotion>> prepare_motion(const Clip& clip, const JointNameMap& names,
                                                             const ModelScaling& scaling, int window,
                                                             int overlap) {
  if (Status length = check_length(clip); !length.ok()) return length;
  auto legs = hip_height(*clip.skeleton, names);
  if (!legs.ok()) return legs.status();
  if (!(legs.value() > 1e-3)) return Status::Error("the skeleton's legs have no length (hip height 0)");
  // Legs set the scale: a stride is measured against them, and the feet must reach the floor.
  // The trunk and arms then take the model's lengths.
  const double scale = scaling.proportions->hip_height / legs.value();
  RestPoseRetarget retarget;
  if (scaling.rest_pose) {
    auto found = rest_pose_retarget(*clip.skeleton, names, *scaling.rest_pose);
    if (!found.ok()) return found.status();
    retarget = std::move(found).value();
  }
  auto analysis = analyse_clip(clip, names, {}, scale, scaling.proportions.get(), &retarget);
  if (!analysis.ok()) return analysis.status();

  // The contacts the answer keeps are those of the clip as it is, read at its own rate: a
  // 120 fps walk's short stances, read again on the clip resampled to 30 fps, fall under
  // detection's speed threshold or merge.
  auto own_contacts = detect_clip_contacts(clip, names, scale);
  if (!own_contacts.ok()) return own_contacts.status();
  ClipAnalysis& read = analysis.value();
  read.contacts = resample_contacts(own_contacts.value(), clip.frame_time, read.clip.frame_time, read.poses.frames);
  RigReading rig{std::move(retarget)};
  set_floor_shifts(read, scale, &rig);
  for (int side = 0; side < 2; ++side) {
    rig.model_thigh_offset[side] = scaling.proportions->offset[feature_slot(side == 0 ? "UpperLeg_L" : "UpperLeg_R")];
  }
  auto motion = std::make_shared<PreparedMotion>(PreparedMotion{std::move(analysis.value()), names, scale,
                                                                scaling.proportions, std::move(rig), {}, {},
                                                                WindowPlan(0, window, overlap)});
  const ClipAnalysis& a = motion->analysis;
  motion->features = a.features.values;
  scaling.features->normalize(motion->features.data(), a.features.frames);
  motion->hip = normalised_hip(a.hip, scaling.hip_scale);
  motion->plan = WindowPlan(a.hip.frames(), window, overlap);
  return std::shared_ptr<const PreparedMotion>(std::move(motion));
}

HipVelocity hip_from_normalised(const std::vector<float>& hip, const std::vector<float>& hip_scale) {
  HipVelocity h;
  const size_t frames = hip.size() / 4;
  h.velocity.resize(frames);
  h.yaw_rate.resize(frames);
  for (size_t f = 0; f < frames; ++f) {
    const float* v = hip.data() + f * 4;
    h.velocity[f] = {v[0] * hip_scale[0], v[1] * hip_scale[1], v[2] * hip_scale[2]};
    h.yaw_rate[f] = v[3] * hip_scale[3];
  }
  return h;
}

std::vector<float> normalised_hip(const HipVelocity& hip, const std::vector<float>& hip_scale) {
  std::vector<float> out(static_cast<size_t>(hip.frames()) * 4);
  for (int f = 0; f < hip.frames(); ++f) {
    out[f * 4 + 0] = static_cast<float>(hip.velocity[f].x / hip_scale[0]);
    out[f * 4 + 1] = static_cast<float>(hip.velocity[f].y / hip_scale[1]);
    out[f * 4 + 2] = static_cast<float>(hip.velocity[f].z / hip_scale[2]);
    out[f * 4 + 3] = static_cast<float>(hip.yaw_rate[f] / hip_scale[3]);
  }
  return out;
}

Result<ContactLabels> detect_clip_contacts(const Clip& clip, const JointNameMap& names, double position_scale) {
  auto body = BodyJoints::Resolve(*clip.skeleton, names);
  if (!body.ok()) return body.status();
  GlobalPoses poses = forward_kinematics(clip);
  for (Vec3& p : poses.positions) p = p * position_scale;
  walk_off_treadmill(&poses, body.value(), clip.frame_time);
  return detect_contacts(poses, body.value(), clip.frame_time);
}

}  // namespace motionstyle
