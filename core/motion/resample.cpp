#include "core/motion/resample.h"

#include <algorithm>
#include <cmath>

#include "core/motion/rotation.h"

namespace motionstyle {

PoseSequence resample(const PoseSequence& poses, double frame_time) {
  PoseSequence out;
  out.joints = poses.joints;
  out.frame_time = frame_time;
  if (poses.frames == 0) return out;
  const double duration = (poses.frames - 1) * poses.frame_time;
  // The slack of a hundredth of a frame keeps files that write 1/30 s as 0.0333333 from losing
  // their last frame to rounding; the sample past the end is clamped to the last frame.
  out.frames = static_cast<int>(std::floor(duration / frame_time + 0.01)) + 1;
  out.rotations.resize(static_cast<size_t>(out.frames) * out.joints);
  out.translations.resize(out.rotations.size());
  for (int k = 0; k < out.frames; ++k) {
    const double position = k * frame_time / poses.frame_time;
    const int i = std::min(static_cast<int>(std::floor(position)), poses.frames - 1);
    const int next = std::min(i + 1, poses.frames - 1);
    const double t = std::clamp(position - i, 0.0, 1.0);
    for (int j = 0; j < out.joints; ++j) {
      out.rotation(k, j) = slerp(poses.rotation(i, j), poses.rotation(next, j), t);
      out.translation(k, j) = lerp(poses.translation(i, j), poses.translation(next, j), t);
    }
  }
  return out;
}

Clip resample(const Clip& clip, double frame_time) {
  if (std::fabs(frame_time - clip.frame_time) < 1e-12) return clip;
  return encode_poses(clip.skeleton, resample(decode_poses(clip), frame_time), clip.frame(0));
}

}  // namespace motionstyle
