#include "core/motion/feature_mirror.h"

#include <algorithm>

namespace motionstyle {

FeatureMirror FeatureMirror::FromPlan(const MirrorPlan& plan, const std::vector<int>& joints) {
  FeatureMirror m;
  for (size_t k = 0; k < joints.size(); ++k) {
    const int partner_joint = plan.partner[joints[k]];
    const auto it = std::find(joints.begin(), joints.end(), partner_joint);
    m.partner.push_back(it == joints.end() ? static_cast<int>(k)
                                           : static_cast<int>(it - joints.begin()));
    m.reflection.push_back(plan.reflection[joints[k]]);
  }
  return m;
}

void FeatureMirror::mirror_features(const float* features, int frames, float* out_features) const {
  const int joints = static_cast<int>(partner.size());
  const int dimension = joints * kFeaturesPerJoint;
  for (int f = 0; f < frames; ++f) {
    const float* in = features + static_cast<size_t>(f) * dimension;
    float* out = out_features + static_cast<size_t>(f) * dimension;
    for (int k = 0; k < joints; ++k) {
      const float* src = in + k * kFeaturesPerJoint;
      float* dst = out + partner[k] * kFeaturesPerJoint;
      // The local frame mirrors like the world: x -> -x. A rotation R becomes M R S, so each
      // 6D column c_i becomes S_ii * M c_i.
      const float s0 = static_cast<float>(reflection[k].x);
      const float s1 = static_cast<float>(reflection[k].y);
      dst[0] = -src[0]; dst[1] = src[1]; dst[2] = src[2];
      dst[3] = -s0 * src[3]; dst[4] = s0 * src[4]; dst[5] = s0 * src[5];
      dst[6] = -s1 * src[6]; dst[7] = s1 * src[7]; dst[8] = s1 * src[8];
      dst[9] = -src[9]; dst[10] = src[10]; dst[11] = src[11];
    }
  }
}

HipVelocity mirror_hip_velocity(const HipVelocity& h) {
  HipVelocity out = h;
  for (Vec3& v : out.velocity) v.x = -v.x;
  for (double& w : out.yaw_rate) w = -w;
  return out;
}

ContactLabels mirror_contacts(const ContactLabels& contacts) {
  ContactLabels out = contacts;
  for (auto& c : out) std::swap(c[0], c[1]);
  return out;
}

}  // namespace motionstyle
