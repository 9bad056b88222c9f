// The style transfer engine (the paper's §4, docs/design.md §4): loaded once from a model directory,
// read-only afterwards and safe to share between threads. Every operation takes whole clips of
// any length (1 s to 10 minutes), cuts them into overlapping windows, runs the windows of all
// the requests it is given as shared batches, blends them back and returns clips on the
// caller's own skeleton, channel layout and frame rate. No libtorch in this header.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/metrics/contact_metrics.h"
#include "core/motion/clip.h"
#include "core/motion/contacts.h"
#include "core/motion/loop.h"
#include "core/motion/rest_pose.h"
#include "core/motion/skeleton.h"
#include "core/motion/status.h"
#include "core/nn/precision.h"
#include "core/stylize/refinement_options.h"

namespace motionstyle {

struct PreparedMotion;  // prepared_motion.h: a clip as the networks and the metrics read it.

// How far each factor moves from the content's code (0) to the target's (1).
struct StyleFactors {
  double style = 1.0;
  double contact = 0.0;
  double trajectory = 0.0;
};

// Whether a content is restyled as a loop (core/motion/loop.h): kAuto when its last pose meets
// its first and it lasts kShortestLoopSeconds to kLoopBelowSeconds (loop.h). Never with a
// hip_from or trajectory clip, whose frames must line up with the content's.
enum class LoopMode { kAuto, kLoop, kNotLoop };

// A motion as the engine takes it: a clip and, for rigs whose joints are named otherwise, the
// model-to-rig name map.
struct MotionInput {
  Clip clip;
  JointNameMap names;
  LoopMode loop = LoopMode::kAuto;
};

// One entry of a style mix: a clip or a bundled style's name, and how much of the mix it is.
struct WeightedStyle {
  std::optional<MotionInput> clip;
  std::string name;     // Used when `clip` is empty.
  double weight = 1.0;  // Finite and >= 0; the mix's weights are normalised to sum 1.
};

// The most entries a style mix may have.
constexpr int kMaxStyleMixEntries = 8;

// A target style: a clip, the name of one of the style clips bundled with the model, or a mix
// of several of either.
struct StyleSource {
  std::optional<MotionInput> clip;
  std::string name;  // Used when `clip` and `mix` are empty.
  // When not empty (1 to kMaxStyleMixEntries entries, weights summing to more than 0), the
  // target is this mix and `clip` and `name` are unused: its style code is the weighted mean
  // of the entries' style codes; the contact timing and trajectory targets (what the contact
  // and trajectory factors move toward) are those of the entry of the largest weight, the
  // first of equal ones. A mix of one entry is that entry's style exactly.
  std::vector<WeightedStyle> mix = {};
};

struct TransferRequest {
  MotionInput content;
  StyleSource style;
  // Target of the trajectory factor; the style clip (of a mix, the entry of the largest
  // weight) when absent.
  std::optional<MotionInput> trajectory;
  // Decode with this clip's hip velocity instead of the predicted one (hip replacement: its
  // path and, with it, its contact timing). At least as long as the content.
  std::optional<MotionInput> hip_from;
  StyleFactors factors;
  // Scales the hip velocity's magnitude before the manifold decoder: faster or slower over the
  // ground with the same contact timing.
  double speed_scale = 1.0;
};

struct InterpolateRequest {
  MotionInput content;
  StyleSource target;
  std::vector<StyleFactors> steps;
  double speed_scale = 1.0;
};

// A footstep: the foot swings in over the ~10 frames before `start` (at 30 fps), lands at
// `start` and stays planted until `end` (the motion's own frame numbers, both included).
struct Footstep {
  int foot = 0;  // 0 left, 1 right.
  int start = 0;
  int end = 0;
};

struct ContactEditRequest {
  MotionInput motion;
  // The wanted contacts per frame of the motion, or, when empty, the motion's own contacts
  // with `footsteps` planted on top, or (`swap_legs`) with each foot taking the other's.
  std::optional<ContactLabels> contacts;
  std::vector<Footstep> footsteps;
  bool swap_legs = false;
  double lambda = 1.0;  // Weight of keeping the ground path (Eq. 6).
  double sigma = 0.1;   // Weight of staying near the original hip velocity.
  int iterations = 200;
};

struct ProjectRequest {
  MotionInput motion;
  double speed_scale = 1.0;
  std::optional<MotionInput> hip_from;  // At least as long as the motion.
};

struct StylizedMotion {
  Clip clip;               // On the input's skeleton, at the input's frame rate.
  ContactLabels contacts;  // Detected on `clip`, per frame.
};

struct ContactEditResult {
  StylizedMotion motion;
  ContactLabels requested;         // What was asked, per frame of the motion.
  double agreement_before = 0;     // Share of foot-frames where the input matched the request.
  double agreement_after = 0;      // ...and where the result does.
  ContactChangeCounts changes;     // The result's contact changes against the request's.
};

struct StyleScores {
  std::string predicted;
  std::vector<std::pair<std::string, double>> scores;  // Per style label, summing to 1.
};

// One network of the loaded model, as its file describes it.
struct ModelDescription {
  std::string tag;              // contact_net, manifold, style_classifier, transfer_net.
  long steps = 0;
  std::string data_hash;
  std::string hyper_parameters;  // JSON object.
  std::string training;          // JSON: losses, validation metrics, wall time, ...
};

struct StylizerOptions {
  int max_batch = 16;  // Windows per forward pass (bench/RESULTS.md: past ~8-16 it gets slower).
  int overlap = 20;    // Frames shared by neighbouring windows, blended with linear ramps.
  // Pin the feet of every generated motion where f_delta of its hip velocity says they touch
  // (core/stylize/foot_lock.h); off gives the manifold's decoded feet as they are.
  bool lock_feet = true;
  // Keep the requested path (the content's at trajectory 0) whatever the transfer network
  // predicts, by correcting the slow part of its hip velocity (core/stylize/path_correction.h).
  bool keep_path = true;
  // The networks have seen forward locomotion only: a content clip that walks backwards (at
  // trajectory 0, its hips not replaced) is restyled played forwards, and its answer played
  // backwards again.
  bool reverse_backward_motion = true;
  // The networks' arithmetic (core/nn/precision.h); Load turns kAuto into what the CPU has.
  nn::Precision precision = nn::Precision::kFp32;
  // Each transfer's posture fitted toward its style clip's (core/stylize/posture_refinement.h).
  RefinementOptions refinement;
};

class Stylizer {
 public:
  // Loads the networks of `model_directory` and the style clips in its styles/ folder (one
  // BVH per style name), or says what is missing or does not fit.
  static Result<std::shared_ptr<const Stylizer>> Load(const std::string& model_directory,
                                                      const StylizerOptions& options = {});
  ~Stylizer();

  // Batched: the windows of all requests share forward passes. One result per request, in
  // order; a bad request fails alone.
  std::vector<Result<StylizedMotion>> transfer(const std::vector<TransferRequest>& requests) const;
  Result<StylizedMotion> transfer(const TransferRequest& request) const;
  // All steps of the sweep decoded as one batch.
  Result<std::vector<StylizedMotion>> interpolate(const InterpolateRequest& request) const;
  // The paper's Eq. 6: the hip velocity that gives the wanted contacts while keeping near the
  // original path, then decoded through the manifold with the motion's own latent.
  Result<ContactEditResult> edit_contacts(const ContactEditRequest& request) const;
  // Encode and decode through the manifold (clean-up of other tools' output), optionally with
  // scaled or replaced hip velocity.
  std::vector<Result<StylizedMotion>> project(const std::vector<ProjectRequest>& requests) const;
  Result<StylizedMotion> project(const ProjectRequest& request) const;
  // The style classifier's verdict over the clip's windows.
  Result<StyleScores> classify_style(const MotionInput& motion) const;
  // Contacts of a clip as the engine detects them from its feet (per frame, at its rate).
  Result<ContactLabels> contacts(const MotionInput& motion) const;
  // The contacts its hip velocity implies: f_delta(h) > 0.5 (per frame, at its rate). What a
  // motion's own contacts are compared with when there is no reference (the paper's *).
  Result<ContactLabels> hip_contacts(const MotionInput& motion) const;

  // The same three questions of a clip prepared once (resampled, measured at the model's size,
  // normalised), for callers that ask several: POST /metrics prepares each clip once.
  Result<std::shared_ptr<const PreparedMotion>> prepare(const MotionInput& motion) const;
  StyleScores classify_style(const PreparedMotion& motion) const;
  // `motion` is what `prepared` was prepared from.
  Result<ContactLabels> contacts(const MotionInput& motion, const PreparedMotion& prepared) const;
  ContactLabels hip_contacts(const PreparedMotion& motion) const;

  // The bundled style clips' names (for {"name": ...}), each one's length in seconds, and
  // whether the networks learnt it (else it is a style by example: its clip is fitted toward).
  std::vector<std::string> style_names() const;
  double style_seconds(const std::string& name) const;
  bool style_learnt(const std::string& name) const;
  std::vector<ModelDescription> models() const;
  // The style classifier's labels.
  const std::vector<std::string>& style_labels() const;
  // The capture skeleton's rest pose that other rigs are retargeted through (rest_pose.h).
  const ModelRestPose& rest_pose() const;
  int window() const;
  // How many windows a clip of `frames` frames (at 30 fps) is cut into.
  int windows_for(int frames) const;
  const StylizerOptions& options() const;

  struct Impl;

 private:
  explicit Stylizer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Why the weights of a style mix at `field` ("style", "target") are refused, naming the field
// (`field`.mix, `field`.mix[i].weight): fewer than 1 or more than kMaxStyleMixEntries, one that
// is not finite or is below 0, or a sum that is not above 0 or is not finite. Ok when fine.
Status check_style_weights(const std::vector<double>& weights, const std::string& field);

// Limits on input clips, in seconds.
constexpr double kMinClipSeconds = 1.0;
constexpr double kMaxClipSeconds = 600.0;

}  // namespace motionstyle
