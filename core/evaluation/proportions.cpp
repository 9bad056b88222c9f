#include "core/evaluation/proportions.h"

#include <algorithm>
#include <string>

namespace motionstyle {
namespace {

// The joints whose offset from their parent is an arm or leg bone.
bool is_limb_bone(const std::string& joint) {
  static const char* kLimbBones[] = {"LowerArm_L", "Hand_L", "LowerArm_R", "Hand_R", "LowerLeg_L", "Foot_L",
                                     "Toes_L",     "LowerLeg_R", "Foot_R", "Toes_R"};
  return std::find(std::begin(kLimbBones), std::end(kLimbBones), joint) != std::end(kLimbBones);
}

// The end sites that continue a limb (below a hand or a toe).
bool ends_a_limb(const std::string& joint) {
  return joint == "Hand_L" || joint == "Hand_R" || joint == "Toes_L" || joint == "Toes_R";
}

}  // namespace

Clip with_proportions(const Clip& clip, double body_scale, double limb_scale) {
  RawSkeleton raw = clip.skeleton->ToRaw();
  for (RawJoint& joint : raw.joints) {
    const double limb = is_limb_bone(joint.name) ? limb_scale : 1.0;
    joint.offset = joint.offset * (body_scale * limb);
    if (joint.end_site) *joint.end_site = *joint.end_site * (body_scale * (ends_a_limb(joint.name) ? limb_scale : 1.0));
  }
  auto built = Skeleton::Build(raw);
  if (!built.ok()) return clip;  // Built from a valid skeleton with the same structure: cannot fail.
  auto skeleton = std::make_shared<const Skeleton>(std::move(built).value());

  const auto scaled_hip_height = hip_height(*skeleton);
  const auto own_hip_height = hip_height(*clip.skeleton);
  const double raise =
      scaled_hip_height.ok() && own_hip_height.ok() ? scaled_hip_height.value() - body_scale * own_hip_height.value() : 0.0;

  Clip out = clip;
  out.skeleton = skeleton;
  // ToRaw keeps the skeleton's order, so channels sit where they did. A joint's position
  // channels replace its offset, so they are its bone too (every joint has them in this data).
  for (const Skeleton::Joint& joint : skeleton->joints()) {
    const double factor = body_scale * (is_limb_bone(joint.name) ? limb_scale : 1.0);
    for (size_t c = 0; c < joint.channels.size(); ++c) {
      const Channel channel = joint.channels[c];
      if (channel != Channel::kXposition && channel != Channel::kYposition && channel != Channel::kZposition) continue;
      const double lift = channel == Channel::kYposition && joint.parent < 0 ? raise : 0.0;
      for (int f = 0; f < out.frames; ++f) {
        double& v = out.frame(f)[joint.first_channel + c];
        v = v * factor + lift;
      }
    }
  }
  return out;
}

}  // namespace motionstyle
