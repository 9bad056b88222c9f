// The paper's Tables 3 and 5 on the validation split (motionstyle-eval): the style, contact and
// trajectory experiments at factors 1.0 and 0.5, hip scaling and replacement, and projection of
// the baselines' output, next to baselines measured in the same run.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/evaluation/contact_editing_eval.h"
#include "core/evaluation/example_eval.h"
#include "core/evaluation/named_style_eval.h"
#include "core/stylize/stylizer.h"
#include "core/train/dataset.h"

namespace motionstyle {

// Shorter requested paths are not given a path error in %: the clip stands (see XZ instead).
constexpr double kMinimumPathForPercent = 100.0;
// A content clip is "in place" when its root covers less than this over the clip (cm), and a
// "sharp turn" when its facing turns more than this (radians, 45 degrees).
constexpr double kInPlacePathCm = 50.0;
constexpr double kSharpTurnRadians = 0.785;
// A touch-down count is right within this share of the requested count.
constexpr double kTouchDownTolerance = 0.15;

struct EvaluationOptions {
  double seconds = 3.0;  // Every content and style clip is cut to its first this many seconds.
  int limit = 0;         // Pairs to evaluate; 0 = one per validation clip.
  unsigned seed = 1;     // Which clip styles which.
  // Each content restyled this many times, by clips drawn with seeds seed, seed + 1, ...: the
  // per-style figures rest on a few dozen clips each, and one pairing moves them by +-0.1.
  int pairings = 1;
  int requests_per_batch = 16;
  bool contact_editing = true;  // Also run the contact-editing experiments (contact_editing_eval.h).
  std::string pictures_dir;     // When set, a few transfers are drawn there (eval_pictures.h).
  // Only validation clips whose names start with these are contents, and style clips: one
  // capture set's (e.g. "dataset-1_") of a data set of several. Empty: every clip.
  std::string content_prefix, style_prefix;
  // Clip files (BVH or glTF) of other rigs: the style experiment is repeated with every content
  // and style clip retargeted onto each (other_rigs.h).
  std::vector<std::string> other_rigs;
  // Only the style clips as examples (example_eval.h): one transfer per pair, for judging how
  // far style clips act without the whole table.
  bool examples_only = false;
  // Only the named styles (named_style_eval.h): each content asked for the bundle's names.
  bool named_only = false;
  // Styles the model was trained without (motionstyle-train cache --without-styles): the table
  // of style clips as examples draws its style clips from every clip of these (both splits: the
  // model saw none), each compared against the validation clips of the other styles.
  std::vector<std::string> left_out_styles;
};

// One row of the table; sums until finish().
struct EvaluationRow {
  std::string experiment, method;
  bool has_trajectory = true;
  bool contacts_from_hip = false;  // Ct P/R against f_delta(h) of the output (the paper's *).
  // Which table the row is in: the paper's; the style experiment by kind of motion; or the
  // style experiment on rigs of other proportions (proportions.h).
  enum class Section { kMain, kByKind, kProportions };
  Section section = Section::kMain;
  double xz_cm = 0, angle = 0, fmd = 0, style_accuracy = 0, contact_precision = 0, contact_recall = 0,
         foot_skating = 0;
  double posture_accuracy = 0;  // SA by the posture-only classifier (posture_classifier.h).
  double full_accuracy = 0;     // SA by the judge of posture and speeds (motion_statistics).
  // Per target style: {outputs, SA by the bundled classifier, by the posture classifier, by the
  // judge of posture and speeds}.
  std::map<std::string, std::array<double, 4>> by_style;
  // Per target style: the posture classifier's verdicts, and the outputs' movement spread
  // (posture_spread_cm) summed, to tell a pose that did not change from a range that did not.
  std::map<std::string, std::map<std::string, int>> posture_verdicts;
  std::map<std::string, double> spread_by_style;
  double spread_cm = 0;  // posture_spread_cm over every output.
  // XZ over the length of the requested path, in %, for requested paths of at least
  // kMinimumPathForPercent cm; and planted_foot_drift against the requested contacts.
  double path_error_percent = 0, planted_drift_cm = 0;
  // Against the requested contacts: touch-downs of the output over the request's (where it has
  // two or more), and how many outputs are within kTouchDownTolerance of that count; the share of
  // frames in flight of output and request, where the request is a run (kRunFlightFraction).
  double touch_down_ratio = 0, touch_downs_within = 0, flight_output = 0, flight_requested = 0;
  // The touch-downs that f_delta reads in the output's own hip velocity, over the requested:
  // where it is near 1 and touch_down_ratio is not, the feet miscount steps the hip takes.
  double hip_touch_down_ratio = 0;
  long samples = 0, path_samples = 0, drift_samples = 0, touch_down_samples = 0, flight_samples = 0;
};

struct EvaluationReport {
  std::vector<EvaluationRow> rows;
  double data_foot_skating = 0;  // Of the content clips themselves.
  // How often each judge names the style of the real validation clips (cut as the contents).
  double real_accuracy = 0, real_posture_accuracy = 0, real_full_accuracy = 0;
  std::map<std::string, double> real_spread_by_style;  // posture_spread_cm of the real clips.
  std::set<std::string> learnt_styles;  // The bundled classifier's labels: the styles it can name.
  int real_clips = 0;
  std::vector<ContactEditingRow> editing;  // Footstep insertion and switching legs.
  std::vector<ExampleRow> examples;        // Style clips as examples.
  std::optional<NamedStyleReport> named;   // The bundle's style names asked of the contents.
  std::vector<std::string> pictures;       // Files written to EvaluationOptions::pictures_dir.
  int pairs = 0;
  double seconds_taken = 0;
  std::string markdown() const;
};

// `progress(done, total)` after each batch of pairs.
Result<EvaluationReport> evaluate(const Stylizer& stylizer, const DatasetIndex& index,
                                  const EvaluationOptions& options,
                                  const std::function<void(int, int)>& progress = {});

}  // namespace motionstyle
