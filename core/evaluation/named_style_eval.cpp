#include "core/evaluation/named_style_eval.h"

#include <algorithm>
#include <random>
#include <sstream>

#include "core/metrics/foot_skating.h"
#include "core/motion/analysis.h"
#include "core/stylize/prepared_motion.h"

namespace motionstyle {
namespace {

double skating_of(const ClipAnalysis& a) {
  return foot_skating(foot_tracks_above_floor(foot_joints_from_poses(a.poses, a.body)));
}

void count(NamedStyleFigures* f, bool posture_right, bool full_right, bool classifier_right,
           const std::string& verdict, const std::string& asked) {
  f->outputs += 1;
  f->posture_accuracy += posture_right;
  f->full_accuracy += full_right;
  f->classifier_accuracy += classifier_right;
  if (verdict != asked) ++f->other_verdicts[verdict];
}

// Scores an output asked for `asked` by the judge of the set that has that style, if any.
void count_by_set(NamedStyleFigures* f, const std::vector<SetJudge>& judges, const PoseFeatures& output,
                  const std::string& asked) {
  for (const SetJudge& s : judges) {
    const auto label = std::find(s.labels.begin(), s.labels.end(), asked);
    if (label == s.labels.end()) continue;
    f->set_outputs += 1;
    f->set_accuracy += s.judge.classify(output) == static_cast<int>(label - s.labels.begin());
    return;
  }
}

void average(NamedStyleFigures* f) {
  f->set_accuracy /= std::max(1L, f->set_outputs);
  const double n = std::max(1L, f->outputs);
  f->posture_accuracy /= n;
  f->full_accuracy /= n;
  f->classifier_accuracy /= n;
}

std::string most_common(const std::map<std::string, int>& verdicts) {
  std::string best = "-";
  int best_count = 0;
  for (const auto& [verdict, n] : verdicts) {
    if (n > best_count) {
      best = verdict;
      best_count = n;
    }
  }
  return best;
}

}  // namespace

Result<NamedStyleReport> evaluate_named_styles(const Stylizer& stylizer, const PostureClassifier& judge,
                                               const PostureClassifier& full_judge, const std::vector<SetJudge>& set_judges,
                                               const std::vector<std::string>& labels,
                                               const std::vector<NamedStyleContent>& contents, unsigned seed,
                                               int pairings, int batch) {
  std::vector<std::string> names = stylizer.style_names();
  std::mt19937 rng(seed);
  std::shuffle(names.begin(), names.end(), rng);
  struct Ask {
    const NamedStyleContent* content;
    std::string name;
  };
  std::vector<Ask> asks;
  size_t next = 0;
  for (int pairing = 0; pairing < std::max(1, pairings); ++pairing) {
    for (const NamedStyleContent& content : contents) {
      for (size_t step = 0; step < names.size(); ++step) {
        const std::string& name = names[(next + step) % names.size()];
        if (name == content.style) continue;
        asks.push_back({&content, name});
        next = (next + step + 1) % names.size();
        break;
      }
    }
  }
  NamedStyleReport report;
  std::map<const Clip*, ClipAnalysis> analysed;  // Each content's own contacts and skating, once.
  for (size_t first = 0; first < asks.size(); first += batch) {
    const size_t last = std::min(asks.size(), first + static_cast<size_t>(batch));
    std::vector<TransferRequest> requests;
    for (size_t a = first; a < last; ++a) {
      requests.push_back({{*asks[a].content->clip, {}}, {std::nullopt, asks[a].name}, std::nullopt, std::nullopt,
                          {1, 0, 0}, 1});
    }
    const auto results = stylizer.transfer(requests);
    for (size_t a = first; a < last; ++a) {
      const auto& result = results[a - first];
      if (!result.ok()) return Status::Error("transfer as " + asks[a].name + " failed: " + result.message());
      // Judged as the engine sees every clip: on the capture's size and bone lengths.
      auto output = stylizer.prepare({result.value().clip, {}});
      if (!output.ok()) return output.status();
      const int verdict = judge.classify(output.value()->analysis.features);
      const std::string said = verdict >= 0 ? labels[verdict] : "-";
      const int full_verdict = full_judge.classify(output.value()->analysis.features);
      const bool full_right = full_verdict >= 0 && labels[full_verdict] == asks[a].name;
      const bool classifier_right = stylizer.style_learnt(asks[a].name) &&
                                    stylizer.classify_style(*output.value()).predicted == asks[a].name;
      report.by_style[asks[a].name].learnt = stylizer.style_learnt(asks[a].name);
      count(&report.by_style[asks[a].name], said == asks[a].name, full_right, classifier_right, said, asks[a].name);
      count(&report.overall, said == asks[a].name, full_right, classifier_right, said, asks[a].name);
      count_by_set(&report.by_style[asks[a].name], set_judges, output.value()->analysis.features, asks[a].name);
      count_by_set(&report.overall, set_judges, output.value()->analysis.features, asks[a].name);
      auto written = analyse_clip(result.value().clip);
      if (!written.ok()) return written.status();
      auto original = analysed.find(asks[a].content->clip);
      if (original == analysed.end()) {
        auto a_content = analyse_clip(*asks[a].content->clip);
        if (!a_content.ok()) return a_content.status();
        original = analysed.emplace(asks[a].content->clip, std::move(a_content).value()).first;
      }
      report.contacts += count_contact_changes(written.value().contacts, original->second.contacts);
      report.skating += skating_of(written.value());
      report.content_skating += skating_of(original->second);
      report.outputs += 1;
    }
  }
  for (auto& [name, figures] : report.by_style) average(&figures);
  average(&report.overall);
  report.skating /= std::max(1L, report.outputs);
  report.content_skating /= std::max(1L, report.outputs);
  return report;
}

std::string named_style_markdown(const NamedStyleReport& report) {
  std::ostringstream out;
  out.precision(3);
  out << "\nNamed styles (GET /styles; style 1.0): each held-out content asked for the bundle's names in turn, "
         "judged by the posture judge, by a judge of posture and speeds (the same statistics and each joint's "
         "velocity's), by a posture judge of the name's own capture set alone (its styles only, as a judge "
         "written for that set reads them), and by the bundled classifier for the styles it learnt; the content's "
         "contacts in the output (P / R) and foot skating (Fv) of the outputs against the contents'.\n\n"
         "| outputs | SA (posture) | SA (posture and speeds) | SA (posture, own set's judge) | SA (classifier, learnt "
         "styles) | Ct P | Ct R | Fv | Fv of the contents |\n|---|---|---|---|---|---|---|---|---|\n";
  long learnt_outputs = 0;
  double learnt_right = 0;
  for (const auto& [name, f] : report.by_style) {
    if (!f.learnt) continue;
    learnt_outputs += f.outputs;
    learnt_right += f.classifier_accuracy * f.outputs;
  }
  out << "| " << report.outputs << " | " << report.overall.posture_accuracy << " | " << report.overall.full_accuracy
      << " | " << report.overall.set_accuracy << " | ";
  if (learnt_outputs > 0) out << learnt_right / learnt_outputs; else out << "-";
  out << " | " << report.contacts.precision() << " | " << report.contacts.recall() << " | " << report.skating
      << " | " << report.content_skating << " |\n\nBy name (learnt: the networks were trained on it; else a "
         "style by example, its clip fitted toward):\n\n| name | learnt | outputs | SA (posture) | SA (posture and speeds) | "
         "SA (posture, own set's judge) | SA (classifier) | the posture judge's other verdict |\n"
         "|---|---|---|---|---|---|---|---|\n";
  for (const auto& [name, f] : report.by_style) {
    const bool learnt = f.learnt;
    out << "| " << name << " | " << (learnt ? "yes" : "no") << " | " << f.outputs << " | " << f.posture_accuracy
        << " | " << f.full_accuracy << " | ";
    if (f.set_outputs > 0) out << f.set_accuracy; else out << "-";
    out << " | ";
    if (learnt) out << f.classifier_accuracy; else out << "-";
    out << " | " << most_common(f.other_verdicts) << " |\n";
  }
  return out.str();
}

}  // namespace motionstyle
