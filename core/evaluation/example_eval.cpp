#include "core/evaluation/example_eval.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "core/metrics/foot_skating.h"
#include "core/motion/analysis.h"
#include "core/stylize/prepared_motion.h"

namespace motionstyle {
namespace {

// Root mean square difference of two standardised statistics vectors.
double distance(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum / std::max<size_t>(1, a.size()));
}

}  // namespace

std::vector<ExamplePair> example_pairs(const std::vector<ExampleClip>& contents, const std::vector<ExampleClip>& styles,
                                       unsigned seed, int pairings, int limit, bool same_content,
                                       const std::vector<std::string>& drawn) {
  // One clip per style to compare against: of a given content where the style has one.
  const auto clip_of = [&](const std::string& style, const std::string& content) -> const ExampleClip* {
    const ExampleClip* any = nullptr;
    for (const ExampleClip& c : styles) {
      if (c.style != style) continue;
      if (c.content == content) return &c;
      if (!any) any = &c;
    }
    return any;
  };
  std::vector<std::string> style_names;
  for (const ExampleClip& c : styles) {
    if (std::find(style_names.begin(), style_names.end(), c.style) == style_names.end()) style_names.push_back(c.style);
  }
  std::vector<ExamplePair> pairs;
  for (int pairing = 0; pairing < std::max(1, pairings); ++pairing) {
    std::vector<size_t> order(styles.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::mt19937 rng(seed + static_cast<unsigned>(pairing));
    std::shuffle(order.begin(), order.end(), rng);
    size_t next = 0;
    for (const ExampleClip& content : contents) {
      for (size_t step = 0; step < order.size(); ++step) {
        const ExampleClip& s = styles[order[(next + step) % order.size()]];
        if (s.style == content.style || (same_content && s.content != content.content)) continue;
        if (!drawn.empty() && std::find(drawn.begin(), drawn.end(), s.style) == drawn.end()) continue;
        next = (next + step + 1) % std::max<size_t>(1, order.size());
        ExamplePair pair{&content, &s, {}};
        for (const std::string& other : style_names) {
          if (other != s.style) pair.others.push_back(clip_of(other, s.content));
        }
        pairs.push_back(std::move(pair));
        break;
      }
    }
  }
  if (limit > 0 && static_cast<int>(pairs.size()) > limit) pairs.resize(limit);
  return pairs;
}

Result<ExampleRow> evaluate_examples(const Stylizer& stylizer, const PostureClassifier& judge,
                                     const std::vector<std::string>& labels, const std::vector<ExamplePair>& pairs,
                                     const std::string& name, int batch) {
  // Every clip is judged as the engine sees it: moved onto the capture's size and bone lengths.
  std::map<const Clip*, std::vector<double>> judged;
  const auto statistics_of = [&](const Clip& clip) -> Result<std::vector<double>> {
    auto found = judged.find(&clip);
    if (found != judged.end()) return found->second;
    auto prepared = stylizer.prepare({clip, {}});
    if (!prepared.ok()) return prepared.status();
    return judged[&clip] = judge.standardised(prepared.value()->analysis.features);
  };
  ExampleRow row;
  row.name = name;
  for (size_t first = 0; first < pairs.size(); first += batch) {
    const size_t last = std::min(pairs.size(), first + static_cast<size_t>(batch));
    std::vector<TransferRequest> requests;
    for (size_t p = first; p < last; ++p) {
      requests.push_back({{*pairs[p].content->clip, {}}, {MotionInput{*pairs[p].style->clip, {}}, ""}, std::nullopt,
                          std::nullopt, {1, 0, 0}, 1});
    }
    const auto results = stylizer.transfer(requests);
    for (size_t p = first; p < last; ++p) {
      const auto& result = results[p - first];
      if (!result.ok()) return Status::Error("transfer failed: " + result.message());
      auto output = stylizer.prepare({result.value().clip, {}});
      if (!output.ok()) return output.status();
      const ClipAnalysis& judged = output.value()->analysis;
      const std::vector<double> out = judge.standardised(judged.features);
      auto content = statistics_of(*pairs[p].content->clip);
      if (!content.ok()) return content.status();
      const auto closed = [&](const ExampleClip& target) -> Result<double> {
        auto s = statistics_of(*target.clip);
        if (!s.ok()) return s.status();
        const double before = distance(content.value(), s.value());
        return before > 0 ? 1.0 - distance(out, s.value()) / before : 0.0;
      };
      if (out.empty() || content.value().empty()) continue;
      auto own = closed(*pairs[p].style);
      if (!own.ok()) return own.status();
      bool most = true;
      for (const ExampleClip* other : pairs[p].others) {
        auto c = closed(*other);
        if (!c.ok()) return c.status();
        most = most && own.value() > c.value();
      }
      auto written = analyse_clip(result.value().clip);
      auto original = analyse_clip(*pairs[p].content->clip);
      if (!written.ok() || !original.ok()) return Status::Error("unreadable output or content");
      const auto skating = [](const ClipAnalysis& a) {
        return foot_skating(foot_tracks_above_floor(foot_joints_from_poses(a.poses, a.body)));
      };
      row.skating += skating(written.value());
      row.content_skating += skating(original.value());
      row.contacts += count_contact_changes(written.value().contacts, original.value().contacts);
      if (std::find(labels.begin(), labels.end(), pairs[p].style->style) != labels.end()) {
        const int verdict = judge.classify(judged.features);
        const bool right = verdict >= 0 && labels[verdict] == pairs[p].style->style;
        row.posture_accuracy += right;
        row.judged += 1;
        auto& per_style = row.posture_by_style[pairs[p].style->style];
        per_style.first += right;
        per_style.second += 1;
      }
      row.closed += own.value();
      row.toward_own += most;
      auto& per_style = row.closed_by_style[pairs[p].style->style];
      per_style.first += own.value();
      per_style.second += 1;
      row.pairs += 1;
    }
  }
  row.closed /= std::max(1L, row.pairs);
  row.toward_own /= std::max(1L, row.pairs);
  row.skating /= std::max(1L, row.pairs);
  row.content_skating /= std::max(1L, row.pairs);
  row.posture_accuracy /= std::max(1L, row.judged);
  for (auto& [style, sum] : row.closed_by_style) sum.first /= sum.second;
  for (auto& [style, sum] : row.posture_by_style) sum.first /= sum.second;
  return row;
}

std::string example_markdown(const std::vector<ExampleRow>& rows) {
  std::ostringstream out;
  out.precision(3);
  out << "\nStyle clips as examples (style 1.0): the share of the posture distance from the content to its "
         "style clip that the output closes (the posture judge's statistics, standardised, averaged over "
         "windows), and the share of pairs whose output closes more of it toward its own clip than toward a "
         "clip of any other style; what it costs: the posture judge's SA (of style clips whose style it "
         "knows), the content's contacts in the output (P / R), and foot skating (Fv) of the outputs against "
         "the contents'.\n\n| Style clips | pairs | distance closed | toward its own clip most | SA (posture) | "
         "Ct P | Ct R | Fv | Fv of the contents |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const ExampleRow& r : rows) {
    out << "| " << r.name << " | " << r.pairs << " | " << r.closed << " | " << r.toward_own << " | ";
    if (r.judged > 0) out << r.posture_accuracy; else out << "-";
    out << " | " << r.contacts.precision() << " | " << r.contacts.recall() << " | " << r.skating << " | "
        << r.content_skating << " |\n";
  }
  // One table per row and figure: each style clip's style, its value and (pairs).
  const auto by_style = [&](const std::string& title, const std::map<std::string, std::pair<double, long>>& values) {
    if (values.empty()) return;
    out << "\n" << title << ":\n\n|";
    for (const auto& [style, v] : values) out << " " << style << " |";
    out << "\n|";
    for (size_t i = 0; i < values.size(); ++i) out << "---|";
    out << "\n|";
    for (const auto& [style, v] : values) out << " " << v.first << " (" << v.second << ") |";
    out << "\n";
  };
  for (const ExampleRow& r : rows) {
    by_style(r.name + ", distance closed by style clip's style", r.closed_by_style);
    by_style(r.name + ", SA (posture) by style clip's style", r.posture_by_style);
  }
  return out.str();
}

}  // namespace motionstyle
