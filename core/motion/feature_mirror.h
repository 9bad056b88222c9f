// Mirroring directly on features, hip velocity and contacts: the augmentation the trainer uses,
// equal to computing them from the mirrored clip but without touching BVH data again.
#pragma once

#include <vector>

#include "core/motion/contacts.h"
#include "core/motion/features.h"
#include "core/motion/local_frame.h"
#include "core/motion/mirror.h"

namespace motionstyle {

// For each feature joint: its partner's slot and the local reflection of its frame.
struct FeatureMirror {
  std::vector<int> partner;       // Feature-joint slot of the mirror-image joint.
  std::vector<Vec3> reflection;   // As MirrorPlan::reflection, per feature joint.

  // `joints`: the skeleton indices the features were computed over.
  static FeatureMirror FromPlan(const MirrorPlan& plan, const std::vector<int>& joints);

  // frames x (joints * kFeaturesPerJoint) features of a clip -> those of the mirrored clip.
  void mirror_features(const float* features, int frames, float* out_features) const;
};

// x -> -x and yaw rate -> -yaw rate.
HipVelocity mirror_hip_velocity(const HipVelocity& h);
// Left and right swapped.
ContactLabels mirror_contacts(const ContactLabels& contacts);

}  // namespace motionstyle
