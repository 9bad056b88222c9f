#include "core/metrics/motion_fmd.h"

#include <vector>

#include "core/motion/features.h"

namespace motionstyle {

int joint_velocity_dimension() { return static_cast<int>(feature_joint_names().size()) * 3; }

void add_joint_velocities(const float* features, int frames, GaussianFit* fit) {
  const int joints = static_cast<int>(feature_joint_names().size());
  std::vector<float> v(joints * 3);
  for (int f = 0; f < frames; ++f) {
    for (int j = 0; j < joints; ++j) {
      const float* joint = features + (static_cast<size_t>(f) * joints + j) * kFeaturesPerJoint;
      for (int c = 0; c < 3; ++c) v[j * 3 + c] = joint[9 + c];
    }
    fit->add(v.data());
  }
}

}  // namespace motionstyle
