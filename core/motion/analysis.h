// Everything the models and tools derive from a clip, computed once in a fixed order:
// resample to 30 fps, forward kinematics, root and facing, hip velocity, contacts, features.
#pragma once

#include "core/motion/contacts.h"
#include "core/motion/features.h"
#include "core/motion/local_frame.h"

namespace motionstyle {

struct ClipAnalysis {
  Clip clip;              // The input resampled to 30 fps (the input itself if it was).
  double source_frame_time;  // The input's frame time, to resample results back.
  GlobalPoses poses;
  BodyJoints body;
  RootTrajectory root;
  HipVelocity hip;
  ContactLabels contacts;
  PoseFeatures features;  // Over feature_joint_names().
};

// Fails with the list of missing joints when the clip lacks one the model needs.
Result<ClipAnalysis> analyse_clip(const Clip& clip, const JointNameMap& names = {},
                                  const ContactThresholds& thresholds = {});

}  // namespace motionstyle
