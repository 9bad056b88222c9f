// Named styles (motionstyle-eval): every bundled style name, learnt or by example, asked of
// held-out contents and judged by the posture judge; the table a user of GET /styles reads.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/evaluation/posture_classifier.h"
#include "core/metrics/contact_metrics.h"
#include "core/stylize/stylizer.h"

namespace motionstyle {

// A posture judge of one capture set's styles alone (dataset 1's 13, dataset 2's 7), as a judge
// written for that set reads answers: a name is judged among its own set's styles, so that old is
// not confused with dataset 2's elderly.
struct SetJudge {
  std::string set;                  // "dataset-1", ...
  std::vector<std::string> labels;  // Its classes.
  PostureClassifier judge;
};

struct NamedStyleContent {
  const Clip* clip;
  std::string style;  // Its own style: never asked of it.
};

struct NamedStyleFigures {
  bool learnt = false;  // Stylizer::style_learnt.
  long outputs = 0;
  double posture_accuracy = 0;     // The posture judge names the style asked for.
  double classifier_accuracy = 0;  // The bundled classifier does (styles it learnt only).
  double full_accuracy = 0;        // The judge of posture and speeds does.
  double set_accuracy = 0;         // The posture judge of the name's own set does (SetJudge).
  long set_outputs = 0;            // ...of the outputs whose name a set judge knows.
  std::map<std::string, int> other_verdicts;  // The posture judge's other verdicts, counted.
};

struct NamedStyleReport {
  long outputs = 0;
  std::map<std::string, NamedStyleFigures> by_style;  // Averaged by finish.
  NamedStyleFigures overall;
  ContactChangeCounts contacts;  // The content's contacts in the output.
  double skating = 0, content_skating = 0;  // Fv of outputs and contents.
};

// Each content asked for `pairings` of the bundle's names (other than its own style), taken in
// turn from a shuffle by `seed` so that every name is asked about equally often; batched
// `batch` requests at a time. `labels`: the classes of both judges (`full_judge` reads posture
// and speeds).
Result<NamedStyleReport> evaluate_named_styles(const Stylizer& stylizer, const PostureClassifier& judge,
                                               const PostureClassifier& full_judge, const std::vector<SetJudge>& set_judges,
                                               const std::vector<std::string>& labels,
                                               const std::vector<NamedStyleContent>& contents, unsigned seed,
                                               int pairings, int batch = 16);

std::string named_style_markdown(const NamedStyleReport& report);

}  // namespace motionstyle
