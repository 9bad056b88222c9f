#include "core/motion/body_joints.h"

namespace motionstyle {

Result<BodyJoints> BodyJoints::Resolve(const Skeleton& skeleton, const JointNameMap& names) {
  auto found = resolve_joints(skeleton,
                              {"Hips", "UpperLeg_L", "UpperLeg_R", "Foot_L", "Toes_L", "Foot_R",
                               "Toes_R"},
                              names);
  if (!found.ok()) return found.status();
  const std::vector<int>& j = found.value();
  BodyJoints body;
  body.hips = j[0];
  body.upper_leg_left = j[1];
  body.upper_leg_right = j[2];
  body.ankle_left = j[3];
  body.toe_left = j[4];
  body.ankle_right = j[5];
  body.toe_right = j[6];
  return body;
}

}  // namespace motionstyle
