// Feet held still where the motion says they are planted: the decoded joint positions of a
// generated motion slide a little (the manifold's per-frame errors), which reads as foot skating
// and blurs the contact timing. Each contact segment's ankle and toe are pinned to their mean
// ground position, easing in and out, and the knee is placed by two-bone IK so the leg reaches.
#pragma once

#include <array>
#include <vector>

#include "core/motion/contacts.h"
#include "core/motion/math.h"

namespace motionstyle {

// Frames eased between the decoded and the pinned positions at each end of a contact segment.
constexpr int kFootLockBlendFrames = 3;

// What the labels given to the foot lock are.
enum class PlantedLabels {
  // f_delta's reading of the decoded hip velocity: only stances the decoded feet are near are pinned.
  kDecoded,
  // Contacts the answer must keep (the content's own): every stance pinned, a foot decoded in
  // the air brought down.
  kKept,
  // Contacts an edit asked for: every stance pinned, and each swing carries the foot from one
  // pin to the next over its whole length, clear of the floor. The decoded legs of an edit may
  // stand where it asks them to swing, and a pin eased in over a few frames would drag the foot
  // there along the ground.
  kEdited,
};

// Pins, in `tracked` (frames x feature joints, world, model cm), the ankle and toe of each foot
// over every segment where `planted` says it touches and the decoded ankle is near the floor:
// their ground-plane (x, z) held at the segment's mean, and the foot lowered where the lower of
// the two is more than 1 cm above its floor or rises faster than 0.5 cm a frame. Beside a stance, a frame where the easing leaves the
// foot touching, cut off from the stance by one in the air, is lifted clear, so that no stance
// reads as two steps. Away from its stances, a foot that lingers low and slow is lifted clear of
// the floor, so that it takes no step the labels do not.
// With labels to keep (kKept, kEdited), a swing of two frames or more that reads as touching
// throughout, and a swing the clip cuts short at its start or end, are lifted clear wherever
// they read as touching, so that their lift-off and touch-down are kept.
// With `foot_lengths` ({left, right}, model cm; 0 for as decoded), each foot is then made rigid
// at that length from ankle to toe, as the skeleton will write it: the lower joint holds and the
// other moves along the foot, so that a heel rising off a planted toe pivots on it.
// `labels` says what `planted` holds (PlantedLabels). An edit's swing is carried as the
// content's own swing nearest in length is (`content_swings`): its foot's ground travel from pin
// to pin at that swing's pace, and its ankle and toe each at least that swing's height above
// their floors (a run's swing rises 30 cm; at a walk's heel strike the toe is still up). Where the content has no
// swing, the pace is a smoothstep and the height a parabola 4 cm high at mid-swing.
struct SwingProfile {
  // Per frame of the swing: the ankle's and the toe's height above their floors (cm), and the
  // share of the swing's ground travel done (0 to 1).
  std::vector<double> ankle, toe, progress;
};
using SwingProfiles = std::vector<SwingProfile>;
void lock_planted_feet(std::vector<Vec3>* tracked, int frames, const ContactLabels& planted,
                       const std::array<double, 2>& foot_lengths = {0, 0},
                       PlantedLabels labels = PlantedLabels::kDecoded, const SwingProfiles& content_swings = {});

// Each swing of `contacts` (the frames between two stances of one foot) in `positions` (frames
// x feature joints, world, model cm).
SwingProfiles swing_profiles(const std::vector<Vec3>& positions, int frames, const ContactLabels& contacts);

// Where the knee goes for the hip at `hip` to put the ankle at `ankle` with bones of lengths
// `thigh` and `shin`, bending toward `pole` (the decoded knee). An ankle out of reach leaves the
// leg straight toward it.
Vec3 two_bone_knee(const Vec3& hip, const Vec3& ankle, const Vec3& pole, double thigh, double shin);

}  // namespace motionstyle
