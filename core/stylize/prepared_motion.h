// An input clip analysed once for the engine: at 30 fps and at the model's size, with its
// features and hip velocity normalised the way the networks see them and its window plan.
#pragma once

#include <memory>
#include <vector>

#include "core/motion/analysis.h"
#include "core/motion/features.h"
#include "core/motion/windows.h"
#include "core/stylize/reconstruct.h"

namespace motionstyle {

// What the networks' inputs are normalised by: the model bundle's statistics.
struct ModelScaling {
  const NormalizationStats* features = nullptr;
  std::vector<float> hip_scale;   // Per hip channel (x, y, z, yaw rate): h is divided by it.
  // The training skeleton's: inputs are seen at its hip height and on its bone lengths.
  std::shared_ptr<const RigProportions> proportions;
  // Its zero pose and a standing pose: a rig's rest pose is read against them (rest_pose.h).
  std::shared_ptr<const ModelRestPose> rest_pose;
};

struct PreparedMotion {
  ClipAnalysis analysis;     // At 30 fps, positions at the model's size.
  JointNameMap names;
  double position_scale = 1;  // Model cm per input cm: the model's hip height over the input's.
  std::shared_ptr<const RigProportions> model_proportions;  // Moved onto these (analysis.h).
  RigReading rig;  // The rig's rotations turned into the capture's, and back; its floors.
  std::vector<float> features;  // frames x F, normalised.
  std::vector<float> hip;       // frames x 4, divided by the hip scale.
  WindowPlan plan;

  int frames() const { return plan.frames(); }
};

// Fails with a reason the caller can show: missing joints (listed), a skeleton without legs,
// a clip shorter than kMinClipSeconds or longer than kMaxClipSeconds, non-finite values.
Result<std::shared_ptr<const PreparedMotion>> prepare_motion(const Clip& clip, const JointNameMap& names,
                                                             const ModelScaling& scaling, int window,
                                                             int overlap);

// Normalised hip velocity (frames x 4) back to cm per frame and yaw rate.
HipVelocity hip_from_normalised(const std::vector<float>& hip, const std::vector<float>& hip_scale);
std::vector<float> normalised_hip(const HipVelocity& hip, const std::vector<float>& hip_scale);

// Contacts of a clip as its file has them: at its own frame rate, on its own bones, positions
// at the model's size; an in-place cycle's read off its belt. These are the contacts an answer
// keeps (prepare_motion samples them to the model's frames): on the model's bone lengths a
// rig's feet sit otherwise near detection's thresholds, and a CMU walk read there lost a
// stance in eight of its own.
Result<ContactLabels> detect_clip_contacts(const Clip& clip, const JointNameMap& names, double position_scale);

}  // namespace motionstyle
