#include "core/motion/clip.h"

#include <algorithm>
#include <cmath>

namespace motionstyle {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

bool is_rotation(Channel c) { return c >= Channel::kXrotation; }
int axis_of(Channel c) { return static_cast<int>(c) % 3; }

}  // namespace

PoseSequence decode_poses(const Clip& clip) {
  const Skeleton& skeleton = *clip.skeleton;
  PoseSequence poses;
  poses.frames = clip.frames;
  poses.joints = skeleton.joint_count();
  poses.frame_time = clip.frame_time;
  poses.rotations.resize(static_cast<size_t>(poses.frames) * poses.joints);
  poses.translations.resize(poses.rotations.size());
  for (int f = 0; f < clip.frames; ++f) {
    const double* row = clip.frame(f);
    for (int j = 0; j < poses.joints; ++j) {
      const Skeleton::Joint& joint = skeleton.joint(j);
      Vec3 translation = joint.offset;
      Quat rotation;
      const double* values = row + joint.first_channel;
      for (size_t c = 0; c < joint.channels.size(); ++c) {
        const Channel channel = joint.channels[c];
        if (is_rotation(channel)) {
          const int axis = axis_of(channel);
          const Vec3 unit{axis == 0 ? 1.0 : 0.0, axis == 1 ? 1.0 : 0.0, axis == 2 ? 1.0 : 0.0};
          rotation = rotation * Quat::FromAxisAngle(unit, values[c] * kDegToRad);
        } else {
          (axis_of(channel) == 0 ? translation.x
                                 : axis_of(channel) == 1 ? translation.y : translation.z) =
              values[c];
        }
      }
      poses.rotation(f, j) = normalized(rotation);
      poses.translation(f, j) = translation;
    }
  }
  return poses;
}

Clip encode_poses(std::shared_ptr<const Skeleton> skeleton, const PoseSequence& poses,
                  const double* first_frame_hint) {
  Clip clip;
  clip.skeleton = std::move(skeleton);
  clip.frame_time = poses.frame_time;
  clip.frames = poses.frames;
  const Skeleton& sk = *clip.skeleton;
  clip.values.assign(static_cast<size_t>(clip.frames) * sk.channel_count(), 0.0);
  for (int f = 0; f < clip.frames; ++f) {
    double* row = clip.frame(f);
    const double* hint_row = f > 0 ? clip.frame(f - 1) : first_frame_hint;
    for (int j = 0; j < sk.joint_count(); ++j) {
      const Skeleton::Joint& joint = sk.joint(j);
      double* values = row + joint.first_channel;
      if (joint.order) {
        // Gather the previous angles in rotation-axis order as the continuity hint.
        std::array<double, 3> hint{0, 0, 0};
        std::array<int, 3> slot{};
        int r = 0;
        for (size_t c = 0; c < joint.channels.size(); ++c) {
          if (!is_rotation(joint.channels[c])) continue;
          slot[r] = static_cast<int>(c);
          if (hint_row) hint[r] = hint_row[joint.first_channel + c] * kDegToRad;
          ++r;
        }
        const auto angles = euler_from_quat(poses.rotation(f, j), *joint.order, hint);
        for (int k = 0; k < 3; ++k) values[slot[k]] = angles[k] / kDegToRad;
      }
      const Vec3& t = poses.translation(f, j);
      for (size_t c = 0; c < joint.channels.size(); ++c) {
        const Channel channel = joint.channels[c];
        if (is_rotation(channel)) continue;
        const int axis = axis_of(channel);
        values[c] = axis == 0 ? t.x : axis == 1 ? t.y : t.z;
      }
    }
  }
  return clip;
}

Clip time_reversed(const Clip& clip) {
  Clip out = clip;
  for (int f = 0; f < clip.frames; ++f) {
    std::copy_n(clip.frame(clip.frames - 1 - f), clip.stride(), out.frame(f));
  }
  return out;
}

}  // namespace motionstyle
