// The few joints the motion algorithms need by role, looked up by name once per skeleton.
#pragma once

#include "core/motion/skeleton.h"

namespace motionstyle {

struct BodyJoints {
  int hips = -1;
  int upper_leg_left = -1;
  int upper_leg_right = -1;
  int ankle_left = -1;   // Foot_L: the ankle joint.
  int toe_left = -1;     // Toes_L.
  int ankle_right = -1;
  int toe_right = -1;

  // Finds the joints on `skeleton` (through `names`), or lists the missing ones.
  static Result<BodyJoints> Resolve(const Skeleton& skeleton, const JointNameMap& names = {});
};

}  // namespace motionstyle
