// A clip's frames looped on whole gait cycles: the contact timing of a style clip shorter than
// the content goes on as the clip steps, with no jump in the stepping's phase where it repeats.
#pragma once

#include <vector>

#include "core/motion/contacts.h"

namespace motionstyle {

// For each of `frames` frames, the frame of a clip with `contacts` that plays there: the clip's
// own frames up to some frame, then the span of whole strides back from there (as long as from
// a touch-down of one foot to a later one of the same foot, at most eight strides) over and over, so that each repeat
// starts at the point of the stride where the one before ends. Of those spans, the one whose
// ends move most alike (`hip`, frames x `channels`: the hip velocity, frames around each end
// compared) is used, the longer where two are as alike: a clip that sets off or slows down is
// looped where its stride is steady, and the seam falls where the hips move smoothly, not at a
// touch-down's jolt. A clip in which neither foot touches down twice (it stands, or is under
// one stride) repeats whole; a clip of at least `frames` frames plays as it is.
std::vector<int> gait_looped_frames(const ContactLabels& contacts, const std::vector<float>& hip, int channels,
                                    int frames);

}  // namespace motionstyle
