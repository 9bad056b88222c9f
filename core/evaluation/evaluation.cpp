#include "core/evaluation/evaluation.h"

#include <algorithm>
#include <chrono>
#include <deque>
#include <cmath>
#include <map>
#include <random>
#include <sstream>

#include "core/metrics/contact_metrics.h"
#include "core/metrics/foot_skating.h"
#include "core/metrics/motion_fmd.h"
#include "core/metrics/trajectory_error.h"
#include "core/motion/bvh.h"
#include "core/evaluation/adain_baseline.h"
#include "core/evaluation/eval_pictures.h"
#include "core/evaluation/example_eval.h"
#include "core/evaluation/posture_classifier.h"
#include "core/evaluation/other_rigs.h"
#include "core/evaluation/proportions.h"
#include "core/motion/rest_pose.h"
#include "core/stylize/prepared_motion.h"

namespace motionstyle {
namespace {

constexpr const char* kOurs = "Ours";
constexpr const char* kContent = "Content unchanged";
constexpr const char* kAblation = "Ablation: content h into the manifold";
constexpr const char* kAdain = "AdaIN, no decoupling";

Clip first_seconds(const Clip& clip, double seconds) {
  Clip out = clip;
  out.frames = std::min(clip.frames, static_cast<int>(std::lround(seconds / clip.frame_time)));
  out.values.resize(static_cast<size_t>(out.frames) * clip.stride());
  return out;
}

struct EvalClip {
  Clip clip;
  ClipAnalysis analysis;
  std::string style;
  std::string content;  // e.g. "walk".
  std::string name;     // The clip's file name without its extension.
};

bool named_with(const EvalClip& clip, const std::string& prefix) { return clip.name.rfind(prefix, 0) == 0; }

// The rigs of other proportions that the style experiment is repeated on.
struct ProportionVariant {
  const char* name;
  double body_scale, limb_scale;
};
constexpr ProportionVariant kProportionVariants[] = {
    {"Rig x0.85", 0.85, 1.0}, {"Rig x1.15", 1.15, 1.0}, {"Limbs x0.9", 1.0, 0.9}, {"Limbs x1.1", 1.0, 1.1}};

// What one output is held to.
struct Expectation {
  std::optional<RootTrajectory> path;
  const ContactLabels* contacts = nullptr;  // nullptr: f_delta of the output's own hip.
  std::string style;
  const JointNameMap* names = nullptr;  // The output's rig's names, when not the capture's.
};

RootTrajectory path_of(const HipVelocity& hip, const RootTrajectory& start, double speed = 1.0) {
  HipVelocity scaled = hip;
  for (Vec3& v : scaled.velocity) v = v * speed;
  return integrate_hip_velocity(scaled, start.positions[0], start.yaw[0]);
}

RootTrajectory midpoint(const RootTrajectory& a, const RootTrajectory& b) {
  RootTrajectory m = a;
  for (int f = 0; f < std::min(a.frames(), b.frames()); ++f) {
    m.positions[f] = lerp(a.positions[f], b.positions[f], 0.5);
    m.yaw[f] = a.yaw[f] + 0.5 * wrap_angle(b.yaw[f] - a.yaw[f]);
  }
  return m;
}

class Table {
 public:
  Table(const Stylizer& stylizer, const std::map<std::string, GaussianFit>* training_velocities,
        const PostureClassifier* posture, const PostureClassifier* full, const std::vector<std::string>* posture_labels)
      : stylizer_(stylizer), training_(training_velocities), posture_(posture), full_(full), posture_labels_(posture_labels) {}

  int kind_row(const std::string& kind, const std::string& method,
               EvaluationRow::Section section = EvaluationRow::Section::kByKind) {
    const int r = row(kind, method);
    rows_[r].section = section;
    return r;
  }

  int row(const std::string& experiment, const std::string& method, bool has_trajectory = true,
          bool contacts_from_hip = false) {
    for (size_t i = 0; i < rows_.size(); ++i) {
      if (rows_[i].experiment == experiment && rows_[i].method == method) return static_cast<int>(i);
    }
    EvaluationRow r;
    r.experiment = experiment;
    r.method = method;
    r.has_trajectory = has_trajectory;
    r.contacts_from_hip = contacts_from_hip;
    rows_.push_back(r);
    counts_.emplace_back();
    velocities_.emplace_back();
    return static_cast<int>(rows_.size()) - 1;
  }

  void measure(int index, const Clip& output, const Expectation& expect) {
    const JointNameMap names = expect.names ? *expect.names : JointNameMap{};
    auto a = analyse_clip(output, names);
    if (!a.ok()) return;
    EvaluationRow& r = rows_[index];
    const ClipAnalysis& m = a.value();
    if (expect.path) {
      const TrajectoryError e = trajectory_error(m.root, *expect.path);
      r.xz_cm += e.xz_cm;
      r.angle += e.angle_rad;
      const double length = path_length(*expect.path);
      if (length >= kMinimumPathForPercent) {
        r.path_error_percent += 100.0 * e.xz_cm / length;
        r.path_samples += 1;
      }
    }
    // Prepared once for the engine's judges: f_delta's contacts and the classifier.
    auto prepared = stylizer_.prepare({output, names});
    const ContactLabels from_hip = prepared.ok() ? stylizer_.hip_contacts(*prepared.value()) : ContactLabels{};
    if (expect.contacts) {
      const int requested_touch_downs = count_touch_downs(*expect.contacts);
      if (requested_touch_downs >= 2) {
        const double ratio = static_cast<double>(count_touch_downs(m.contacts)) / requested_touch_downs;
        r.hip_touch_down_ratio += static_cast<double>(count_touch_downs(from_hip)) / requested_touch_downs;
        r.touch_down_ratio += ratio;
        r.touch_downs_within += std::abs(ratio - 1.0) <= kTouchDownTolerance;
        r.touch_down_samples += 1;
      }
      const double requested_flight = flight_fraction(*expect.contacts);
      if (requested_flight >= kRunFlightFraction) {
        r.flight_output += flight_fraction(m.contacts);
        r.flight_requested += requested_flight;
        r.flight_samples += 1;
      }
      const double drift = planted_foot_drift(m.poses, m.body, *expect.contacts);
      if (drift >= 0) {
        r.planted_drift_cm += drift;
        r.drift_samples += 1;
      }
    }
    const ContactLabels& truth = expect.contacts ? *expect.contacts : from_hip;
    if (truth.size() == m.contacts.size()) counts_[index] += count_contact_changes(m.contacts, truth);
    r.foot_skating += foot_skating(foot_tracks_above_floor(foot_joints_from_poses(m.poses, m.body)));
    auto [it, inserted] = velocities_[index].try_emplace(expect.style, joint_velocity_dimension());
    add_joint_velocities(m.features.values.data(), m.features.frames, &it->second);
    const bool recognised = prepared.ok() && stylizer_.classify_style(*prepared.value()).predicted == expect.style;
    // The posture judge learnt one rig, the capture's: it sees every output as the engine sees
    // its inputs, at the capture's size and on its bone lengths, so that it judges the
    // performance rather than the rig.
    const PoseFeatures& judged = prepared.ok() ? prepared.value()->analysis.features : m.features;
    const int posture_verdict = posture_->classify(judged);
    const auto& labels = *posture_labels_;
    const bool posture_recognised = posture_verdict >= 0 && labels[posture_verdict] == expect.style;
    const int full_verdict = full_->classify(judged);
    const bool full_recognised = full_verdict >= 0 && labels[full_verdict] == expect.style;
    r.style_accuracy += recognised;
    r.posture_accuracy += posture_recognised;
    r.full_accuracy += full_recognised;
    std::array<double, 4>& per_style = r.by_style[expect.style];
    per_style[0] += 1;
    per_style[1] += recognised;
    per_style[2] += posture_recognised;
    per_style[3] += full_recognised;
    if (posture_verdict >= 0) ++r.posture_verdicts[expect.style][labels[posture_verdict]];
    const double spread = posture_spread_cm(judged);
    r.spread_by_style[expect.style] += spread;
    r.spread_cm += spread;
    r.samples += 1;
  }

  std::vector<EvaluationRow> finish() {
    std::vector<EvaluationRow> out = rows_;
    for (size_t i = 0; i < out.size(); ++i) {
      EvaluationRow& r = out[i];
      const double n = std::max(1L, r.samples);
      r.xz_cm /= n;
      r.angle /= n;
      r.style_accuracy /= n;
      r.posture_accuracy /= n;
      r.full_accuracy /= n;
      for (auto& [style, counts] : r.by_style) {
        counts[1] /= counts[0];
        counts[2] /= counts[0];
        counts[3] /= counts[0];
        r.spread_by_style[style] /= counts[0];
      }
      r.spread_cm /= n;
      r.foot_skating /= n;
      r.path_error_percent /= std::max(1L, r.path_samples);
      r.planted_drift_cm /= std::max(1L, r.drift_samples);
      r.touch_down_ratio /= std::max(1L, r.touch_down_samples);
      r.hip_touch_down_ratio /= std::max(1L, r.touch_down_samples);
      r.touch_downs_within /= std::max(1L, r.touch_down_samples);
      r.flight_output /= std::max(1L, r.flight_samples);
      r.flight_requested /= std::max(1L, r.flight_samples);
      r.contact_precision = counts_[i].precision();
      r.contact_recall = counts_[i].recall();
      // FMD per target style against that style's training clips, averaged over the styles.
      double fmd = 0;
      int styles = 0;
      for (const auto& [style, fit] : velocities_[i]) {
        auto reference = training_->find(style);
        if (reference == training_->end() || fit.count() < 2L * fit.dimension()) continue;
        fmd += frechet_distance(fit.mean(), fit.covariance(), reference->second.mean(), reference->second.covariance());
        ++styles;
      }
      r.fmd = styles ? fmd / styles : std::nan("");
    }
    return out;
  }

 private:
  const Stylizer& stylizer_;
  const std::map<std::string, GaussianFit>* training_;
  const PostureClassifier* posture_;
  const PostureClassifier* full_;
  const std::vector<std::string>* posture_labels_;
  std::vector<EvaluationRow> rows_;
  std::vector<ContactChangeCounts> counts_;
  std::vector<std::map<std::string, GaussianFit>> velocities_;
};

// One request of a batch, and where its output goes.
struct Planned {
  int row;
  Expectation expect;
  int also_row = -1;  // A second row the same output counts in, if any.
};

// The verdict other than `style` that the posture classifier gave most often to outputs meant to
// be `style`; "-" if it gave none.
std::string most_common_other(const std::map<std::string, std::map<std::string, int>>& verdicts,
                              const std::string& style) {
  std::string best = "-";
  int best_count = 0;
  const auto found = verdicts.find(style);
  if (found == verdicts.end()) return best;
  for (const auto& [verdict, count] : found->second) {
    if (verdict != style && count > best_count) {
      best = verdict;
      best_count = count;
    }
  }
  return best;
}

}  // namespace

Result<EvaluationReport> evaluate(const Stylizer& stylizer, const DatasetIndex& index,
                                  const EvaluationOptions& options,
                                  const std::function<void(int, int)>& progress) {
  const auto started = std::chrono::steady_clock::now();
  // Training clips: the FMD reference per style, and the posture classifier's examples.
  std::map<std::string, GaussianFit> training;
  std::vector<EvalClip> validation, left_out_clips;
  std::vector<std::vector<float>> posture_samples, full_samples;
  std::vector<int> posture_labels;
  // Per capture set (the clip name's prefix): its training windows and their styles, for SetJudge.
  std::map<std::string, std::vector<std::vector<float>>> set_windows;
  std::map<std::string, std::vector<std::string>> set_window_styles;
  // The posture judge tells apart the classifier's styles and every other style of the data
  // (the bundle's styles by example among them), which the bundled classifier cannot name.
  std::vector<std::string> labels = stylizer.style_labels();
  for (const std::string& style : index.styles) {
    if (std::find(labels.begin(), labels.end(), style) == labels.end()) labels.push_back(style);
  }
  for (const ClipEntry& entry : index.clips) {
    auto clip = read_bvh_file(entry.path);
    if (!clip.ok()) return Status::Error(entry.path + ": " + clip.message());
    const bool is_validation = split_of(entry.name) == Split::kValidation;
    const bool left_out = std::find(options.left_out_styles.begin(), options.left_out_styles.end(), entry.style) !=
                          options.left_out_styles.end();
    if (left_out && !is_validation) {  // A style clip the model never saw, as the validation clips are.
      const Clip style_clip = first_seconds(clip.value(), options.seconds);
      auto analysis = analyse_clip(style_clip);
      if (style_clip.frames * style_clip.frame_time >= options.seconds - 0.5 * style_clip.frame_time && analysis.ok()) {
        left_out_clips.push_back({style_clip, std::move(analysis.value()), entry.style, entry.content, entry.name});
      }
    }
    const Clip cut = is_validation ? first_seconds(clip.value(), options.seconds) : clip.value();
    if (is_validation && cut.frames * cut.frame_time < options.seconds - 0.5 * cut.frame_time) continue;
    auto analysis = analyse_clip(cut);
    if (!analysis.ok()) return Status::Error(entry.path + ": " + analysis.message());
    if (is_validation) {
      validation.push_back({cut, std::move(analysis.value()), entry.style, entry.content, entry.name});
    } else {
      auto [it, inserted] = training.try_emplace(entry.style, joint_velocity_dimension());
      add_joint_velocities(analysis.value().features.values.data(), analysis.value().features.frames, &it->second);
      const auto label = std::find(labels.begin(), labels.end(), entry.style);
      if (label == labels.end()) continue;
      const std::string set = entry.name.substr(0, entry.name.find('_'));
      for (auto& w : posture_statistics(analysis.value().features)) {
        set_windows[set].push_back(w);
        set_window_styles[set].push_back(entry.style);
        posture_samples.push_back(std::move(w));
        posture_labels.push_back(static_cast<int>(label - labels.begin()));
      }
      for (auto& w : motion_statistics(analysis.value().features)) full_samples.push_back(std::move(w));
    }
  }
  const PostureClassifier posture =
      PostureClassifier::Train(posture_samples, posture_labels, static_cast<int>(labels.size()));
  // The judge of the full-feature row: posture and speeds. The content's hip velocity is
  // the answer's at default factors, so what it adds to the posture judge is how fast the limbs move.
  const PostureClassifier full = PostureClassifier::Train(full_samples, posture_labels, static_cast<int>(labels.size()),
                                                          JudgedStatistics::kPostureAndSpeeds);
  std::vector<SetJudge> set_judges;
  if (set_windows.size() > 1) {  // One set alone: its judge is the posture judge.
    for (const auto& [set, windows] : set_windows) {
      std::vector<std::string> set_labels = set_window_styles[set];
      std::sort(set_labels.begin(), set_labels.end());
      set_labels.erase(std::unique(set_labels.begin(), set_labels.end()), set_labels.end());
      std::vector<int> indices;
      for (const std::string& style : set_window_styles[set]) {
        indices.push_back(static_cast<int>(std::lower_bound(set_labels.begin(), set_labels.end(), style) - set_labels.begin()));
      }
      const int classes = static_cast<int>(set_labels.size());
      set_judges.push_back({set, std::move(set_labels), PostureClassifier::Train(windows, indices, classes)});
    }
  }
  if (validation.size() < 2) return Status::Error("fewer than two validation clips of the required length");

  // Pairs: each validation clip as content, styled by the next one (in a shuffled order) of
  // another style; with several pairings, once per pairing, each shuffled by its own seed.
  std::vector<std::pair<int, int>> pairs;
  size_t first_pairing = 0;  // The first pairing's pairs: contact editing needs each content once.
  for (int pairing = 0; pairing < std::max(1, options.pairings); ++pairing) {
    std::vector<int> order(validation.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::mt19937 rng(options.seed + static_cast<unsigned>(pairing));
    std::shuffle(order.begin(), order.end(), rng);
    for (size_t k = 0; k < order.size(); ++k) {
      if (!named_with(validation[order[k]], options.content_prefix)) continue;
      for (size_t step = 1; step < order.size(); ++step) {
        const int s = order[(k + step) % order.size()];
        if (validation[s].style != validation[order[k]].style && named_with(validation[s], options.style_prefix)) {
          pairs.emplace_back(order[k], s);
          break;
        }
      }
    }
    if (pairing == 0) first_pairing = pairs.size();
  }
  if (options.limit > 0 && static_cast<int>(pairs.size()) > options.limit) pairs.resize(options.limit);
  first_pairing = std::min(first_pairing, pairs.size());

  EvaluationReport report;
  report.learnt_styles.insert(stylizer.style_labels().begin(), stylizer.style_labels().end());
  if (!options.examples_only) {
    std::vector<NamedStyleContent> contents;
    for (const EvalClip& c : validation) {
      if (named_with(c, options.content_prefix)) contents.push_back({&c.clip, c.style});
    }
    auto named = evaluate_named_styles(stylizer, posture, full, set_judges, labels, contents, options.seed, options.pairings,
                                       options.requests_per_batch);
    if (!named.ok()) return named.status();
    report.named = std::move(named).value();
    if (options.named_only) {
      report.pairs = static_cast<int>(report.named->outputs);
      report.seconds_taken = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      return report;
    }
  }
  if (!options.named_only) {
    std::vector<ExampleClip> contents, styles;
    for (const EvalClip& c : validation) {
      if (named_with(c, options.content_prefix)) contents.push_back({&c.clip, c.style, c.content});
      if (named_with(c, options.style_prefix)) styles.push_back({&c.clip, c.style, c.content});
    }
    for (const EvalClip& c : left_out_clips) styles.push_back({&c.clip, c.style, c.content});
    std::string of = options.style_prefix.empty() ? "" : " of " + options.style_prefix + "*";
    if (!options.left_out_styles.empty()) {
      of = " and every clip of the styles left out by training (";
      for (size_t i = 0; i < options.left_out_styles.size(); ++i) of += (i ? ", " : "") + options.left_out_styles[i];
      of += ")";
    }
    for (const bool same_content : {false, true}) {
      auto examples = evaluate_examples(
          stylizer, posture, labels,
          example_pairs(contents, styles, options.seed, options.pairings, options.limit, same_content,
                        options.left_out_styles),
          (same_content ? "validation clips" + of + " of the content's motion" : "validation clips" + of),
          options.requests_per_batch);
      if (!examples.ok()) return examples.status();
      report.examples.push_back(std::move(examples).value());
    }
  }
  if (options.examples_only) {
    report.pairs = static_cast<int>(report.examples[0].pairs);
    report.seconds_taken = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return report;
  }

  Table table(stylizer, &training, &posture, &full, &labels);
  // Rows in the order of the table.
  const int style1 = table.row("Style 1.0", kOurs);
  const int style1_content = table.row("Style 1.0", kContent);
  const int style1_ablation = table.row("Style 1.0", kAblation);
  const int style1_adain = table.row("Style 1.0", kAdain);
  const int style05 = table.row("Style 0.5", kOurs);
  const int contact1 = table.row("Contact 1.0", kOurs);
  // The same outputs but for the pairs that ask a content which travels to take the timing of a
  // clip that stands: no output keeps both that path and those (no) steps.
  const int contact1_feasible = table.row("Contact 1.0", "Ours, but locomotion timed by a clip that stands");
  const int contact1_content = table.row("Contact 1.0", kContent);
  const int contact1_ablation = table.row("Contact 1.0", kAblation);
  const int contact1_adain = table.row("Contact 1.0", kAdain);
  const int contact05 = table.row("Contact 0.5", kOurs, true, true);
  const int trajectory1 = table.row("Trajectory 1.0", kOurs);
  const int trajectory1_content = table.row("Trajectory 1.0", kContent);
  const int trajectory1_adain = table.row("Trajectory 1.0", kAdain);
  const int trajectory05 = table.row("Trajectory 0.5", kOurs);
  const int scaling05 = table.row("Hip editing", "Scaling x0.5");
  const int scaling15 = table.row("Hip editing", "Scaling x1.5");
  const int replacing = table.row("Hip editing", "Replacing (style clip's h)");
  const int projected_content = table.row("Projection", "Content, projected", true, false);
  const int projected_adain = table.row("Projection", "AdaIN output, projected", true, true);
  const int projected_ablation = table.row("Projection", "Ablation output, projected", true, true);
  // The style experiment again, by kind of content motion, and on clips played backwards.
  const int locomotion = table.kind_row("Locomotion", kOurs);
  const int locomotion_content = table.kind_row("Locomotion", kContent);
  const int in_place = table.kind_row("In place", kOurs);
  const int in_place_content = table.kind_row("In place", kContent);
  // What the manifold alone keeps of a gesture's range: the content projected onto it.
  const int in_place_projected = table.kind_row("In place", "Content, projected");
  const int turns = table.kind_row("Sharp turns", kOurs);
  const int turns_content = table.kind_row("Sharp turns", kContent);
  const int reversed = table.kind_row("Time-reversed locomotion", kOurs);
  const int reversed_content = table.kind_row("Time-reversed locomotion", kContent);
  // Contact 1.0 by what each clip of the pair does: the style clip's steps can only be taken
  // where the content's path has room for them, so these four are told apart.
  const auto timing_rows = [&](const std::string& kind) {
    return std::pair{table.kind_row("Contact 1.0, " + kind, kOurs), table.kind_row("Contact 1.0, " + kind, kContent)};
  };
  const std::pair<int, int> timing_by_kind[2][2] = {
      {timing_rows("locomotion from locomotion"), timing_rows("locomotion from in place")},
      {timing_rows("in place from locomotion"), timing_rows("in place from in place")}};
  // The style experiment on rigs of other proportions: {Ours, Content unchanged} per variant.
  std::vector<std::pair<int, int>> proportion_rows;
  for (const ProportionVariant& v : kProportionVariants) {
    proportion_rows.emplace_back(table.kind_row(v.name, kOurs, EvaluationRow::Section::kProportions),
                                 table.kind_row(v.name, kContent, EvaluationRow::Section::kProportions));
  }

  // ... and on rigs of other rest poses and names: {Ours, Content unchanged} per rig.
  std::vector<OtherRig> other_rigs;
  std::vector<std::pair<int, int>> rig_rows;
  for (const std::string& path : options.other_rigs) {
    auto rig = load_other_rig(path);
    if (!rig.ok()) return rig.status();
    other_rigs.push_back(std::move(rig).value());
    const std::string name = "Rig " + other_rigs.back().name;
    rig_rows.emplace_back(table.kind_row(name, kOurs, EvaluationRow::Section::kProportions),
                          table.kind_row(name, kContent, EvaluationRow::Section::kProportions));
  }

  double data_skating = 0;
  const int batch_pairs = std::max(1, options.requests_per_batch / 8);
  for (size_t first = 0; first < pairs.size(); first += batch_pairs) {
    const size_t last = std::min(pairs.size(), first + batch_pairs);
    std::vector<TransferRequest> requests;
    std::vector<Planned> planned;
    std::vector<ProjectRequest> projections;
    std::vector<Planned> projected;
    // Clips made from the pairs' (played backwards, other proportions). A deque: the
    // expectations point at their contacts until the batch is measured.
    std::deque<EvalClip> made;
    for (size_t p = first; p < last; ++p) {
      const EvalClip& c = validation[pairs[p].first];
      const EvalClip& s = validation[pairs[p].second];
      const MotionInput content{c.clip, {}}, style{s.clip, {}};
      const RootTrajectory& content_path = c.analysis.root;
      const RootTrajectory style_path = path_of(s.analysis.hip, content_path);
      const Expectation keep{content_path, &c.analysis.contacts, s.style};
      const auto add = [&](int row, StyleFactors f, double speed, std::optional<MotionInput> hip_from,
                           Expectation e) {
        requests.push_back({content, {style, ""}, std::nullopt, std::move(hip_from), f, speed});
        planned.push_back({row, std::move(e)});
      };
      add(style1, {1, 0, 0}, 1, std::nullopt, keep);
      add(style1_ablation, {1, 0, 0}, 1, content, keep);
      add(style05, {0.5, 0, 0}, 1, std::nullopt, keep);
      const bool stands = path_length(content_path) < kInPlacePathCm;
      const bool style_stands = path_length(s.analysis.root) < kInPlacePathCm;
      add(contact1, {1, 1, 0}, 1, std::nullopt, {content_path, &s.analysis.contacts, s.style});
      if (stands || !style_stands) planned.back().also_row = contact1_feasible;
      add(contact1_ablation, {1, 1, 0}, 1, content, {content_path, &s.analysis.contacts, s.style});
      add(contact05, {1, 0.5, 0}, 1, std::nullopt, {content_path, nullptr, s.style});
      add(trajectory1, {1, 0, 1}, 1, std::nullopt, {style_path, &c.analysis.contacts, s.style});
      add(trajectory05, {1, 0, 0.5}, 1, std::nullopt, {midpoint(content_path, style_path), &c.analysis.contacts, s.style});
      add(scaling05, {1, 0, 0}, 0.5, std::nullopt, {path_of(c.analysis.hip, content_path, 0.5), &c.analysis.contacts, s.style});
      add(scaling15, {1, 0, 0}, 1.5, std::nullopt, {path_of(c.analysis.hip, content_path, 1.5), &c.analysis.contacts, s.style});
      add(replacing, {1, 0, 0}, 1, style, {style_path, &s.analysis.contacts, s.style});

      const int kind = stands ? in_place : locomotion;
      add(kind, {1, 0, 0}, 1, std::nullopt, keep);
      table.measure(stands ? in_place_content : locomotion_content, c.clip, keep);
      if (stands) {
        projections.push_back({content, 1.0, std::nullopt});
        projected.push_back({in_place_projected, keep});
      }
      {
        const auto [timing_ours, timing_content] = timing_by_kind[stands][style_stands];
        const Expectation timing{content_path, &s.analysis.contacts, s.style};
        add(timing_ours, {1, 1, 0}, 1, std::nullopt, timing);
        table.measure(timing_content, c.clip, timing);
      }
      if (heading_change(content_path) > kSharpTurnRadians) {
        add(turns, {1, 0, 0}, 1, std::nullopt, keep);
        table.measure(turns_content, c.clip, keep);
      }
      for (size_t v = 0; v < std::size(kProportionVariants); ++v) {
        const ProportionVariant& variant = kProportionVariants[v];
        Clip content_clip = with_proportions(c.clip, variant.body_scale, variant.limb_scale);
        auto a = analyse_clip(content_clip);
        if (!a.ok()) return Status::Error(std::string(variant.name) + " clip: " + a.message());
        made.push_back({std::move(content_clip), std::move(a.value()), c.style, c.content, c.name});
        const EvalClip& m = made.back();
        const Clip style_clip = with_proportions(s.clip, variant.body_scale, variant.limb_scale);
        const Expectation e{m.analysis.root, &m.analysis.contacts, s.style};
        const MotionInput style_input{style_clip, {}};
        requests.push_back({{m.clip, {}}, {style_input, ""}, std::nullopt, std::nullopt, {1, 0, 0}, 1});
        planned.push_back({proportion_rows[v].first, e});
        // The content as it is, judged against its own style: how well the judges know real
        // clips of these proportions.
        table.measure(proportion_rows[v].second, m.clip, {m.analysis.root, &m.analysis.contacts, c.style});
      }
      for (size_t k = 0; k < other_rigs.size(); ++k) {
        const OtherRig& rig = other_rigs[k];
        // Through the engine's own rest pose, so that the engine reads the clip back as it was.
        auto content_clip = retarget_clip(c.clip, rig.skeleton, rig.names, stylizer.rest_pose());
        auto style_clip = retarget_clip(s.clip, rig.skeleton, rig.names, stylizer.rest_pose());
        if (!content_clip.ok() || !style_clip.ok()) {
          return Status::Error(rig.name + ": " + (content_clip.ok() ? style_clip : content_clip).message());
        }
        auto a = analyse_clip(content_clip.value(), rig.names);
        if (!a.ok()) return Status::Error(rig.name + " clip: " + a.message());
        made.push_back({std::move(content_clip).value(), std::move(a.value()), c.style, c.content, c.name});
        const EvalClip& m = made.back();
        const Expectation e{m.analysis.root, &m.analysis.contacts, s.style, &rig.names};
        requests.push_back({{m.clip, rig.names}, {MotionInput{style_clip.value(), rig.names}, ""}, std::nullopt,
                            std::nullopt, {1, 0, 0}, 1});
        planned.push_back({rig_rows[k].first, e});
        table.measure(rig_rows[k].second, m.clip, {m.analysis.root, &m.analysis.contacts, c.style, &rig.names});
      }
      if (!stands) {
        Clip back = time_reversed(c.clip);
        auto a = analyse_clip(back);
        if (!a.ok()) return Status::Error("time-reversed clip: " + a.message());
        made.push_back({std::move(back), std::move(a.value()), c.style, c.content, c.name});
        const EvalClip& b = made.back();
        const Expectation back_keep{b.analysis.root, &b.analysis.contacts, s.style};
        requests.push_back({{b.clip, {}}, {style, ""}, std::nullopt, std::nullopt, {1, 0, 0}, 1});
        planned.push_back({reversed, back_keep});
        table.measure(reversed_content, b.clip, back_keep);
      }

      // The baselines that need no network.
      table.measure(style1_content, c.clip, keep);
      table.measure(contact1_content, c.clip, {content_path, &s.analysis.contacts, s.style});
      table.measure(trajectory1_content, c.clip, {style_path, &c.analysis.contacts, s.style});
      const Clip adain = reconstruct_clip(c.analysis, adain_transfer(c.analysis, s.analysis), {}, 1.0);
      table.measure(style1_adain, adain, keep);
      table.measure(contact1_adain, adain, {content_path, &s.analysis.contacts, s.style});
      table.measure(trajectory1_adain, adain, {style_path, &c.analysis.contacts, s.style});
      projections.push_back({content, 1.0, std::nullopt});
      projected.push_back({projected_content, keep});
      projections.push_back({{adain, {}}, 1.0, std::nullopt});
      projected.push_back({projected_adain, {content_path, nullptr, s.style}});
      data_skating += foot_skating(foot_tracks_above_floor(foot_joints_from_poses(c.analysis.poses, c.analysis.body)));
    }
    const auto results = stylizer.transfer(requests);
    for (size_t i = 0; i < results.size(); ++i) {
      if (!results[i].ok()) return Status::Error("transfer failed: " + results[i].message());
      table.measure(planned[i].row, results[i].value().clip, planned[i].expect);
      if (planned[i].also_row >= 0) table.measure(planned[i].also_row, results[i].value().clip, planned[i].expect);
      if (planned[i].row == style1_ablation) {
        projections.push_back({{results[i].value().clip, {}}, 1.0, std::nullopt});
        projected.push_back({projected_ablation, {planned[i].expect.path, nullptr, planned[i].expect.style}});
      }
    }
    const auto projections_out = stylizer.project(projections);
    for (size_t i = 0; i < projections_out.size(); ++i) {
      if (!projections_out[i].ok()) return Status::Error("projection failed: " + projections_out[i].message());
      table.measure(projected[i].row, projections_out[i].value().clip, projected[i].expect);
    }
    if (progress) progress(static_cast<int>(last), static_cast<int>(pairs.size()));
  }

  if (options.contact_editing) {
    std::vector<EditingClip> contents;
    for (size_t p = 0; p < first_pairing; ++p) {
      const EvalClip& content = validation[pairs[p].first];
      contents.push_back({&content.clip, &content.analysis.contacts});
    }
    auto editing = evaluate_contact_editing(stylizer, contents);
    if (!editing.ok()) return editing.status();
    report.editing = std::move(editing).value();
  }
  if (!options.pictures_dir.empty()) {
    std::vector<PictureClip> clips;
    for (const EvalClip& c : validation) clips.push_back({&c.clip, &c.analysis, c.style, c.content});
    auto pictures = write_transfer_pictures(stylizer, clips, options.pictures_dir);
    if (!pictures.ok()) return pictures.status();
    report.pictures = std::move(pictures).value();
  }
  std::map<std::string, int> real_per_style;
  for (const EvalClip& c : validation) {
    report.real_spread_by_style[c.style] += posture_spread_cm(c.analysis.features);
    ++real_per_style[c.style];
    auto verdict = stylizer.classify_style({c.clip, {}});
    report.real_accuracy += verdict.ok() && verdict.value().predicted == c.style;
    const int p = posture.classify(c.analysis.features);
    report.real_posture_accuracy += p >= 0 && labels[p] == c.style;
    const int q = full.classify(c.analysis.features);
    report.real_full_accuracy += q >= 0 && labels[q] == c.style;
  }
  for (auto& [style, spread] : report.real_spread_by_style) spread /= real_per_style[style];
  report.real_clips = static_cast<int>(validation.size());
  report.real_accuracy /= std::max<size_t>(1, validation.size());
  report.real_posture_accuracy /= std::max<size_t>(1, validation.size());
  report.real_full_accuracy /= std::max<size_t>(1, validation.size());
  report.rows = table.finish();
  report.pairs = static_cast<int>(pairs.size());
  report.data_foot_skating = data_skating / std::max<size_t>(1, pairs.size());
  report.seconds_taken = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return report;
}

std::string EvaluationReport::markdown() const {
  std::ostringstream out;
  if (rows.empty()) return (named ? named_style_markdown(*named) : "") + example_markdown(examples);
  out.setf(std::ios::fixed);
  out << "| Experiment | Method | XZ (cm) | Angle (rad) | FMD | SA | SA (posture) | Ct P | Ct R | Fv |\n"
      << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const EvaluationRow& r : rows) {
    if (r.section != EvaluationRow::Section::kMain) continue;
    const char* star = r.contacts_from_hip ? "*" : "";
    out.precision(2);
    out << "| " << r.experiment << " | " << r.method << " | " << r.xz_cm << " | ";
    out.precision(3);
    out << r.angle << " | ";
    out.precision(1);
    out << r.fmd << " | ";
    out.precision(3);
    out << r.style_accuracy << " | " << r.posture_accuracy << " | " << r.contact_precision << star << " | "
        << r.contact_recall << star << " | ";
    out.precision(2);
    out << r.foot_skating << " |\n";
  }
  out.precision(2);
  out << "\nFv of the data (the content clips themselves): " << data_foot_skating << ". " << pairs
      << " pairs; " << std::lround(seconds_taken) << " s.\n";
  out.precision(3);
  out << "\nThe judges on the " << real_clips << " real validation clips (cut as the contents): the bundled"
         " classifier names their style " << real_accuracy << " of the time, the posture-only classifier "
      << real_posture_accuracy << ", the judge of posture and speeds " << real_full_accuracy << ".\n";
  for (const EvaluationRow& r : rows) {
    const bool hip_replaced = r.method == "Replacing (style clip's h)";
    if (!(r.experiment == "Style 1.0" && r.method == kOurs) && !hip_replaced) continue;
    out << "\n" << r.experiment << ", " << r.method
        << ", by target style: SA by the bundled classifier / by the posture classifier / by the judge of"
           " posture and speeds (" << r.full_accuracy << " overall); what the posture"
           " classifier most often named instead; the joints' spread about their mean pose (cm), against"
           " the real clips of that style.\n\n| |";
    for (const auto& [style, counts] : r.by_style) out << " " << style << " |";
    out << "\n|---|";
    for (size_t i = 0; i < r.by_style.size(); ++i) out << "---|";
    out << "\n| SA |";
    for (const auto& [style, counts] : r.by_style) {
      if (learnt_styles.count(style)) out << " " << counts[1] << " / " << counts[2] << " / " << counts[3] << " |";
      else out << " - / " << counts[2] << " / " << counts[3] << " |";
    }
    out << "\n| posture classifier's other verdict |";
    for (const auto& [style, counts] : r.by_style) out << " " << most_common_other(r.posture_verdicts, style) << " |";
    out << "\n| spread: output / real |";
    out.precision(2);
    for (const auto& [style, counts] : r.by_style) {
      const auto real = real_spread_by_style.find(style);
      out << " " << r.spread_by_style.at(style) << " / "
          << (real == real_spread_by_style.end() ? 0.0 : real->second) << " |";
    }
    out.precision(3);
    out << "\n";
  }
  out << "\nThe style experiment (style 1.0) by kind of content motion. Path error: XZ over the length"
         " of the requested path (paths of " << std::lround(kMinimumPathForPercent) << " cm or more). Drift: how far a"
         " foot planted in the requested contacts moves on the ground during the stance. Spread: how far"
         " the joints range about their mean pose (the posture judge's standard deviations, averaged)."
         " Touch-downs: the output's over the requested contacts' (clips with 2 or more), and the share"
         " of clips within 15%; f_delta(h): the touch-downs that the contact net reads in the output's"
         " own hip velocity, over the requested (near 1 where the touch-downs are not: the feet"
         " miscount the steps the hip takes). Flight: frames with both feet up, output / requested, where the"
         " request is a run (10% of frames or more; clips in brackets).\n\n"
      << "| Motion | Method | clips | XZ (cm) | Path error (%) | Drift (cm) | SA | Ct P | Ct R | Fv | Spread (cm) | Touch-downs | within 15% | f_delta(h) | Flight (%) |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const EvaluationRow& r : rows) {
    if (r.section != EvaluationRow::Section::kByKind) continue;
    out.precision(2);
    out << "| " << r.experiment << " | " << r.method << " | " << r.samples << " | " << r.xz_cm << " | ";
    out.precision(1);
    if (r.path_samples > 0) out << r.path_error_percent; else out << "-";
    out.precision(2);
    out << " | " << r.planted_drift_cm << " | ";
    out.precision(3);
    out << r.style_accuracy << " | " << r.contact_precision << " | " << r.contact_recall << " | ";
    out.precision(2);
    out << r.foot_skating << " | " << r.spread_cm << " | ";
    if (r.touch_down_samples > 0) {
      out << r.touch_down_ratio << " | " << r.touch_downs_within << " | " << r.hip_touch_down_ratio << " | ";
    } else {
      out << "- | - | - | ";
    }
    out.precision(1);
    if (r.flight_samples > 0) {
      out << 100.0 * r.flight_output << " / " << 100.0 * r.flight_requested << " (" << r.flight_samples << ")";
    } else {
      out << "-";
    }
    out << " |\n";
  }
  out << "\nThe style experiment (style 1.0) on rigs of other proportions made from the same clips"
         " (content and style alike): scaled as a whole, or with arms and legs shortened or"
         " lengthened (the root raised by the legs' change). XZ and Fv are in the rig's own cm; the"
         " posture judge, which learnt the capture's rig only, sees each clip moved onto the"
         " capture's size and bone lengths (as the engine sees its inputs, core/motion/rig_proportions.h)."
         " The first row is the capture's"
         " own proportions (the main table's Style 1.0 row).\n\n"
      << "| Rig | Method | clips | XZ (cm) | Path error (%) | SA | SA (posture) | Ct P | Ct R | Fv | Drift (cm) | Spread (cm) |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const EvaluationRow& r : rows) {
    if (r.section != EvaluationRow::Section::kProportions && !(r.experiment == "Style 1.0" && r.method == kOurs)) continue;
    out.precision(2);
    out << "| " << (r.section == EvaluationRow::Section::kMain ? "As captured" : r.experiment) << " | " << r.method
        << " | " << r.samples << " | " << r.xz_cm << " | ";
    out.precision(1);
    if (r.path_samples > 0) out << r.path_error_percent; else out << "-";
    out.precision(3);
    out << " | " << r.style_accuracy << " | " << r.posture_accuracy << " | " << r.contact_precision << " | "
        << r.contact_recall << " | ";
    out.precision(2);
    out << r.foot_skating << " | " << r.planted_drift_cm << " | " << r.spread_cm << " |\n";
  }
  if (!editing.empty()) out << contact_editing_markdown(editing);
  if (named) out << named_style_markdown(*named);
  out << example_markdown(examples);
  if (!pictures.empty()) {
    out << "\nSome transfers drawn: the content, the output at default factors (style 1.0) and a real"
           " clip of the target style doing the same thing.\n\n";
    for (const std::string& file : pictures) out << "![" << file << "](" << "eval/" << file << ")\n\n";
  }
  return out.str();
}

}  // namespace motionstyle
