// Contact precision and recall (the paper's §5.1): do a motion's touch-downs and lift-offs
// happen when they should?
#pragma once

#include "core/motion/contacts.h"

namespace motionstyle {

// Contact changes are matched within this many frames (0.1 s at 30 fps): about the blur of
// the contact labels themselves at heel strike and toe-off (docs/contacts.md).
constexpr int kContactChangeTolerance = 3;

// That tolerance (0.1 s) in frames of a clip at `frame_time` seconds a frame: 3 at 30 fps, 12 at
// 120, so that a clip's own-rate labels are matched as loosely in time as the model's.
int contact_change_tolerance(double frame_time);

// Counts, so that scores can be summed over many clips before dividing.
struct ContactChangeCounts {
  long predicted = 0;          // Contact changes (touch-down or lift-off, per foot) predicted.
  long predicted_matched = 0;  // ...of which a true change of the same kind and foot is near.
  long truth = 0;              // True contact changes.
  long truth_matched = 0;      // ...of which a predicted change is near.

  ContactChangeCounts& operator+=(const ContactChangeCounts& o);
  // Share of predicted changes that are right; 1 when nothing was predicted and nothing was due.
  double precision() const;
  // Share of true changes that were predicted; 1 when there were none.
  double recall() const;
};

// Frame 0 has no change by definition; both label sequences must have the same length.
ContactChangeCounts count_contact_changes(const ContactLabels& predicted, const ContactLabels& truth,
                                          int tolerance = kContactChangeTolerance);

// Touch-downs over both feet: frames at which a foot comes down after being off the ground
// (a contact already there at frame 0 is not one).
int count_touch_downs(const ContactLabels& labels);

// The share of frames in which neither foot touches: a run's flight phases.
double flight_fraction(const ContactLabels& labels);

// Contacts are a run's when flight_fraction reaches this: real runs show 0.15 (elderly) to 0.65
// (active); walks ~0.04, from the labels' blur at heel strike and toe-off.
constexpr double kRunFlightFraction = 0.1;

}  // namespace motionstyle
