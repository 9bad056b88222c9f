// Everything the models and tools derive from a clip, computed once in a fixed order:
// resample to 30 fps, forward kinematics, root and facing, hip velocity, contacts, features.
#pragma once

#include "core/motion/contacts.h"
#include "core/motion/features.h"
#include "core/motion/local_frame.h"
#include "core/motion/rest_pose.h"
#include "core/motion/rig_proportions.h"

namespace motionstyle {

struct ClipAnalysis {
  Clip clip;              // The input resampled to 30 fps (the input itself if it was).
  double source_frame_time;  // The input's frame time and length, to resample results back.
  int source_frames;
  GlobalPoses poses;
  BodyJoints body;
  RootTrajectory root;
  HipVelocity hip;
  ContactLabels contacts;
  PoseFeatures features;  // Over feature_joint_names().
  // An in-place cycle's belt (treadmill.h), model cm per frame at 30 fps; zero for a clip that
  // travels. The poses and everything read from them are those carried along against it.
  Vec3 treadmill_belt;
};

// World poses of `clip` (at its own rate) as the model sees them: forward kinematics, the
// feature joints' rotations turned by `retarget`, positions times `position_scale`, moved onto
// `model_proportions` (both optional; see analyse_clip).
Result<GlobalPoses> model_view_poses(const Clip& clip, const JointNameMap& names, double position_scale,
                                     const RigProportions* model_proportions, const RestPoseRetarget* retarget);

// Fails with the list of missing joints when the clip lacks one the model needs. An in-place
// cycle is read walked off its belt (treadmill.h).
// `position_scale` multiplies every world position after forward kinematics (before root, hip
// velocity, contacts and features): the ratio of the model skeleton's hip height to the clip's,
// so that a rig of other proportions is seen at the model's size. With `model_proportions`, the
// poses are then moved onto the model skeleton's bone lengths (rig_proportions.h), so that only
// the performance, not the rig, differs from the capture the networks learnt. With `retarget`,
// the feature joints' world rotations are turned into the capture skeleton's (rest_pose.h), so
// that the features read a rig of another rest pose as the capture's.
Result<ClipAnalysis> analyse_clip(const Clip& clip, const JointNameMap& names = {},
                                  const ContactThresholds& thresholds = {},
                                  double position_scale = 1.0,
                                  const RigProportions* model_proportions = nullptr,
                                  const RestPoseRetarget* retarget = nullptr);

}  // namespace motionstyle
