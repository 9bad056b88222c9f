#include "core/metrics/contact_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "core/motion/resample.h"

namespace motionstyle {
namespace {

struct Change {
  int frame;
  int foot;
  bool touch_down;
};

std::vector<Change> changes_of(const ContactLabels& labels) {
  std::vector<Change> out;
  for (size_t f = 1; f < labels.size(); ++f) {
    for (int foot = 0; foot < 2; ++foot) {
      if (labels[f][foot] != labels[f - 1][foot]) {
        out.push_back({static_cast<int>(f), foot, labels[f][foot] != 0});
      }
    }
  }
  return out;
}

// How many of `from` have a change of the same foot and kind within `tolerance` in `to`.
long matched(const std::vector<Change>& from, const std::vector<Change>& to, int tolerance) {
  long n = 0;
  for (const Change& a : from) {
    for (const Change& b : to) {
      if (a.foot == b.foot && a.touch_down == b.touch_down && std::abs(a.frame - b.frame) <= tolerance) {
        ++n;
        break;
      }
    }
  }
  return n;
}

}  // namespace

ContactChangeCounts& ContactChangeCounts::operator+=(const ContactChangeCounts& o) {
  predicted += o.predicted;
  predicted_matched += o.predicted_matched;
  truth += o.truth;
  truth_matched += o.truth_matched;
  return *this;
}

double ContactChangeCounts::precision() const {
  return predicted == 0 ? (truth == 0 ? 1.0 : 0.0) : static_cast<double>(predicted_matched) / predicted;
}

double ContactChangeCounts::recall() const {
  return truth == 0 ? 1.0 : static_cast<double>(truth_matched) / truth;
}

int contact_change_tolerance(double frame_time) {
  return std::max(1, static_cast<int>(std::lround(kContactChangeTolerance * kModelFrameTime / frame_time)));
}

ContactChangeCounts count_contact_changes(const ContactLabels& predicted, const ContactLabels& truth,
                                          int tolerance) {
  const auto p = changes_of(predicted);
  const auto t = changes_of(truth);
  ContactChangeCounts c;
  c.predicted = static_cast<long>(p.size());
  c.truth = static_cast<long>(t.size());
  c.predicted_matched = matched(p, t, tolerance);
  c.truth_matched = matched(t, p, tolerance);
  return c;
}

int count_touch_downs(const ContactLabels& labels) {
  int touch_downs = 0;
  const int frames = static_cast<int>(labels.size());
  for (int foot = 0; foot < 2; ++foot) {
    for (const ContactSegment& stance : contact_segments(labels, foot, frames)) touch_downs += stance.begin > 0;
  }
  return touch_downs;
}

double flight_fraction(const ContactLabels& labels) {
  if (labels.empty()) return 0.0;
  long airborne = 0;
  for (const auto& frame : labels) airborne += !frame[0] && !frame[1];
  return static_cast<double>(airborne) / labels.size();
}

}  // namespace motionstyle
