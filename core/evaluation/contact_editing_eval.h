// The contact-editing experiments of motionstyle-eval: a footstep planted into each clip, and
// each clip's legs switched (Stylizer::edit_contacts), judged on the contacts detected in the
// written result.
#pragma once

#include <string>
#include <vector>

#include "core/metrics/contact_metrics.h"
#include "core/stylize/stylizer.h"

namespace motionstyle {

struct ContactEditingRow {
  std::string method;
  bool has_step = false;  // The footstep row: the step and other-foot figures apply.
  long clips = 0;
  // Footstep insertion: the share of the step's planted frames on which the foot touches, and
  // of its frames (swing and stance) on which the foot does what was asked.
  double planted = 0, step_agreement = 0;
  ContactChangeCounts other_foot;  // The foot that was not edited, against its own contacts.
  double agreement_before = 0, agreement_after = 0;  // Over both feet, against the request.
  ContactChangeCounts changes;                       // Both feet, against the request.
  // Foot skating (Fv, core/metrics/foot_skating.h) of the results and of the inputs, each the
  // mean over the clips: the edit should not make the feet slide more than the input's do.
  double skating = 0, input_skating = 0;
  // Switching legs: the share of clips whose result's touch-downs per foot are within one of
  // each other (or no further apart than the request's), and the mean |left - right| of the
  // results' and of the requests' touch-downs.
  double even_steps = 0, step_imbalance = 0, requested_imbalance = 0;
};

struct EditingClip {
  const Clip* clip;
  const ContactLabels* contacts;  // Detected on `clip`.
};

// Rows "Footstep insertion" and "Switching legs", averaged over `clips`. The footstep is the
// left foot's, landing in the middle third of the clip where that foot is in the air (the middle
// of the clip if it never is), planted for kEditedStepFrames.
constexpr int kEditedStepFrames = 8;
Result<std::vector<ContactEditingRow>> evaluate_contact_editing(const Stylizer& stylizer,
                                                                const std::vector<EditingClip>& clips);

std::string contact_editing_markdown(const std::vector<ContactEditingRow>& rows);

}  // namespace motionstyle
