// Game loops: a clip whose last pose meets its first (a walk cycle, an idle, often under a
// second long, shorter than the model's window). Restyled as a loop: played several times over,
// restyled whole, and one cycle cut from the middle with its ends joined, so that the answer has
// the input's length and still loops.
#pragma once

#include <optional>

#include "core/motion/clip.h"
#include "core/motion/math.h"
#include "core/motion/skeleton.h"

namespace motionstyle {

// A clip that loops is restyled as one by default (`loop: auto`) when it lasts this long:
// shorter than the model's 2 s window (a game's walk cycle, an idle), and not a twitch.
constexpr double kShortestLoopSeconds = 0.5;
constexpr double kLoopBelowSeconds = 2.0;

// One cycle of a looping clip.
struct LoopCycle {
  int frames = 0;                   // Frames of one cycle: the clip's, less a last frame that repeats the first.
  bool last_repeats_first = false;  // The clip's last frame is its first pose again (as game loops are cut), or
                                    // nearer it than half a frame's move.
  Vec3 travel;                      // How far the hips move over one cycle (world, cm; y is 0).
};

// The clip's cycle when its last pose meets its first: the joints relative to the hips, in the
// hips' facing, within 4% of the straight-leg hip height on average (a walk's frame-to-frame
// change is about that), and the hips' height alike. Empty when the clip does not loop (but
// with `even_if_open`: the user says it loops), is shorter than 4 frames, or lacks Hips, Foot_L
// and Foot_R (under `names`).
std::optional<LoopCycle> find_loop(const Clip& clip, const JointNameMap& names = {}, bool even_if_open = false);

// The cycle played `cycles` times over, each repeat carried on by the cycle's travel.
Clip repeat_loop(const Clip& clip, const LoopCycle& cycle, int cycles);

// An open cycle is cut closed (cut_cycle) when that plays it at most this much faster.
constexpr double kMostClosingSpeedUp = 0.05;

// The `index`th cycle of `repeated` (a clip repeat_loop made, restyled), moved back by the
// travel of the cycles before it, each joint eased over the cycle from its own start towards
// the next cycle's, so that played in a loop it has no seam. It has the input's length again,
// its last frame the first pose again (moved on by the travel): an open cycle of 21 frames or
// more has its frames spread over the whole cycle to make it so; a shorter one stays open.
Clip cut_cycle(const Clip& repeated, const LoopCycle& cycle, int index);

}  // namespace motionstyle
