#include "core/evaluation/contact_editing_eval.h"

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "core/metrics/foot_skating.h"
#include "core/motion/analysis.h"

namespace motionstyle {
namespace {

// Footstep's comment: the foot swings in over about this many frames before it lands.
constexpr int kSwingFramesBeforeStep = 10;

Footstep footstep_for(const ContactLabels& contacts) {
  const int frames = static_cast<int>(contacts.size());
  Footstep step;
  step.foot = 0;
  step.start = frames / 2;
  for (int f = frames / 3; f < 2 * frames / 3; ++f) {
    if (!contacts[f][0]) {
      step.start = f + 2;
      break;
    }
  }
  step.start = std::clamp(step.start, kSwingFramesBeforeStep, std::max(kSwingFramesBeforeStep, frames - kEditedStepFrames));
  step.end = std::min(frames - 1, step.start + kEditedStepFrames - 1);
  return step;
}

// `labels` with one foot's column cleared, so that contact changes count only the other foot.
ContactLabels without_foot(ContactLabels labels, int foot) {
  for (auto& frame : labels) frame[foot] = 0;
  return labels;
}

// Fv of a clip of the capture skeleton, as the style rows measure it.
Result<double> skating_of(const Clip& clip) {
  auto analysis = analyse_clip(clip);
  if (!analysis.ok()) return analysis.status();
  return foot_skating(foot_tracks_above_floor(foot_joints_from_poses(analysis.value().poses, analysis.value().body)));
}

// |left touch-downs - right touch-downs|.
int touch_down_imbalance(const ContactLabels& labels) {
  return std::abs(count_touch_downs(without_foot(labels, 1)) - count_touch_downs(without_foot(labels, 0)));
}

}  // namespace

Result<std::vector<ContactEditingRow>> evaluate_contact_editing(const Stylizer& stylizer,
                                                                const std::vector<EditingClip>& clips) {
  ContactEditingRow footstep, switching;
  footstep.method = "Footstep insertion";
  footstep.has_step = true;
  switching.method = "Switching legs";
  for (const EditingClip& c : clips) {
    if (static_cast<int>(c.contacts->size()) < 2 * kSwingFramesBeforeStep + kEditedStepFrames) continue;
    ContactEditRequest insert;
    insert.motion = {*c.clip, {}};
    const Footstep step = footstep_for(*c.contacts);
    insert.footsteps = {step};
    auto inserted = stylizer.edit_contacts(insert);
    if (!inserted.ok()) return Status::Error("footstep insertion: " + inserted.message());
    const ContactEditResult& r = inserted.value();
    const ContactLabels& got = r.motion.contacts;
    if (got.size() != r.requested.size()) return Status::Error("footstep insertion: the result has another frame count");
    int planted = 0, agreed = 0;
    const int first = std::max(0, step.start - kSwingFramesBeforeStep);
    for (int f = first; f <= step.end; ++f) {
      agreed += got[f][step.foot] == r.requested[f][step.foot];
      if (f >= step.start) planted += got[f][step.foot];
    }
    footstep.planted += static_cast<double>(planted) / (step.end - step.start + 1);
    footstep.step_agreement += static_cast<double>(agreed) / (step.end - first + 1);
    footstep.other_foot += count_contact_changes(without_foot(got, step.foot), without_foot(*c.contacts, step.foot));
    footstep.agreement_before += r.agreement_before;
    footstep.agreement_after += r.agreement_after;
    footstep.changes += r.changes;
    auto input_skating = skating_of(*c.clip), inserted_skating = skating_of(r.motion.clip);
    if (!input_skating.ok() || !inserted_skating.ok()) return Status::Error("footstep insertion: the result cannot be analysed");
    footstep.input_skating += input_skating.value();
    footstep.skating += inserted_skating.value();
    footstep.clips += 1;

    ContactEditRequest swap;
    swap.motion = {*c.clip, {}};
    swap.swap_legs = true;
    auto swapped = stylizer.edit_contacts(swap);
    if (!swapped.ok()) return Status::Error("switching legs: " + swapped.message());
    switching.agreement_before += swapped.value().agreement_before;
    switching.agreement_after += swapped.value().agreement_after;
    switching.changes += swapped.value().changes;
    auto swapped_skating = skating_of(swapped.value().motion.clip);
    if (!swapped_skating.ok()) return Status::Error("switching legs: the result cannot be analysed");
    switching.input_skating += input_skating.value();
    switching.skating += swapped_skating.value();
    const int imbalance = touch_down_imbalance(swapped.value().motion.contacts);
    const int requested = touch_down_imbalance(swapped.value().requested);
    switching.even_steps += imbalance <= std::max(1, requested);
    switching.step_imbalance += imbalance;
    switching.requested_imbalance += requested;
    switching.clips += 1;
  }
  for (ContactEditingRow* row : {&footstep, &switching}) {
    const double n = std::max(1L, row->clips);
    row->planted /= n;
    row->step_agreement /= n;
    row->agreement_before /= n;
    row->agreement_after /= n;
    row->skating /= n;
    row->input_skating /= n;
    row->even_steps /= n;
    row->step_imbalance /= n;
    row->requested_imbalance /= n;
  }
  return std::vector<ContactEditingRow>{footstep, switching};
}

std::string contact_editing_markdown(const std::vector<ContactEditingRow>& rows) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(3);
  out << "\nContact editing (edit_contacts, default lambda and sigma) on each content clip: a left"
         " footstep of " << kEditedStepFrames << " frames landing where that foot was in the air in the"
         " middle third of the clip; and the legs switched. Planted: share of the step's frames on"
         " which the foot touches; step frames: share of its swing and stance frames that do what was"
         " asked; other foot: the unedited foot's contact changes against its own; agreement: both"
         " feet, per frame, against the request, before and after; Ct P/R: both feet's contact"
         " changes against the request; Fv: foot skating of the results and of the inputs; even steps"
         " (switching legs): share of results whose touch-downs per foot are within one of each other"
         " (or no further apart than the request's), with the mean |left - right| of the results and"
         " of the requests.\n\n"
      << "| Edit | clips | Planted | Step frames | Other foot P | Other foot R | Agreement before | after | Ct P | Ct R"
         " | Fv | Fv input | Even steps | L-R result / requested |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ContactEditingRow& r : rows) {
    out << "| " << r.method << " | " << r.clips << " | ";
    if (r.has_step) {
      out << r.planted << " | " << r.step_agreement << " | " << r.other_foot.precision() << " | "
          << r.other_foot.recall() << " | ";
    } else {
      out << "- | - | - | - | ";
    }
    out << r.agreement_before << " | " << r.agreement_after << " | " << r.changes.precision() << " | "
        << r.changes.recall() << " | " << r.skating << " | " << r.input_skating << " | ";
    if (r.has_step) {
      out << "- | - |\n";
    } else {
      out << r.even_steps << " | " << r.step_imbalance << " / " << r.requested_imbalance << " |\n";
    }
  }
  return out.str();
}

}  // namespace motionstyle
