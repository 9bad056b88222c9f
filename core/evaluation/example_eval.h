// Style clips as examples (motionstyle-eval): how far a transfer moves the content's posture
// toward its style clip, in the posture judge's standardised statistics. The method is
// example-based, so a clip of a style the networks never learnt should still act; this row
// says how much it does, whatever the classifier knows of the style.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/evaluation/posture_classifier.h"
#include "core/metrics/contact_metrics.h"
#include "core/stylize/stylizer.h"

namespace motionstyle {

struct ExampleClip {
  const Clip* clip;
  std::string style, content;
};

struct ExamplePair {
  const ExampleClip* content;
  const ExampleClip* style;
  // One clip of each other style (of the style clip's content where there is one): the clips
  // the output should move toward less than toward its own.
  std::vector<const ExampleClip*> others;
};

struct ExampleRow {
  std::string name;
  long pairs = 0;
  // The share of the content-to-clip distance the output closes: 1 - d(output, clip) /
  // d(content, clip), averaged over pairs.
  double closed = 0;
  // The share of pairs whose output closes more of the distance to its own clip than to any
  // of the others.
  double toward_own = 0;
  // What the fit must not cost: the posture judge's verdict (the share naming the style clip's
  // style, where the judge knows it), foot skating (Fv) of outputs and contents, and the
  // content's contacts in the output.
  double posture_accuracy = 0, skating = 0, content_skating = 0;
  long judged = 0;
  ContactChangeCounts contacts;
  std::map<std::string, std::pair<double, long>> closed_by_style;  // Summed, then averaged.
  std::map<std::string, std::pair<double, long>> posture_by_style;  // SA (posture) per style.
};

// The pairs of `contents` and `styles` (validation clips): each content with the next style clip
// of another style in a shuffle by `seed` (with `same_content`, only clips of the content's own
// motion, and contents without one left out), `pairings` times, at most `limit` pairs (0: all).
// With `drawn`, only clips of those styles are drawn as the pairs' style clips (styles a model
// was trained without); each is still compared against a clip of every other style of `styles`.
std::vector<ExamplePair> example_pairs(const std::vector<ExampleClip>& contents, const std::vector<ExampleClip>& styles,
                                       unsigned seed, int pairings, int limit, bool same_content,
                                       const std::vector<std::string>& drawn = {});

// Restyles every pair at style 1.0 (batched `batch` requests at a time) and measures it.
// `labels`: the judge's classes (the stylizer's style labels).
Result<ExampleRow> evaluate_examples(const Stylizer& stylizer, const PostureClassifier& judge,
                                     const std::vector<std::string>& labels, const std::vector<ExamplePair>& pairs,
                                     const std::string& name, int batch = 16);

std::string example_markdown(const std::vector<ExampleRow>& rows);

}  // namespace motionstyle
