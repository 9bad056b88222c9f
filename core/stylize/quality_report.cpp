#include "core/stylize/quality_report.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

#include "core/metrics/contact_metrics.h"
#include "core/metrics/foot_skating.h"
#include "core/metrics/trajectory_error.h"
#include "core/motion/loop.h"
#include "core/motion/resample.h"
#include "core/stylize/prepared_motion.h"

namespace motionstyle {
namespace {

// A game loop too short for the model (Xbot's run cycle lasts 0.67 s) is measured as it plays:
// its cycle played over, as a transfer restyles it (loop.h), and read there. `cycles` is 0 for
// a clip measured as it is.
struct MeasuredClip {
  MotionInput input;
  int cycles = 0;
  int cycle_frames = 0;
};

MeasuredClip as_measured(const MotionInput& clip, int cycles) {
  const double seconds = clip.clip.frames * clip.clip.frame_time;
  if (seconds >= kMinClipSeconds || clip.loop == LoopMode::kNotLoop) return {clip};
  const auto cycle = find_loop(clip.clip, clip.names, clip.loop == LoopMode::kLoop);
  if (!cycle || cycle->frames * clip.clip.frame_time * 3 < kMinClipSeconds) return {clip};
  if (cycles == 0) cycles = std::max(3, static_cast<int>(std::ceil(2 * kMinClipSeconds / (cycle->frames * clip.clip.frame_time))));
  return {{repeat_loop(clip.clip, *cycle, cycles), clip.names, LoopMode::kNotLoop}, cycles, cycle->frames};
}

// The `count` frames of a loop played over that begin its second cycle (`values` at `frame_time`
// a frame), or all of `values` for a clip measured as it is.
template <typename T>
std::vector<T> middle_cycle(const std::vector<T>& values, const MeasuredClip& clip, double frame_time, int count) {
  if (clip.cycles == 0) return values;
  const int first = static_cast<int>(std::lround(clip.cycle_frames * clip.input.clip.frame_time / frame_time));
  const int begin = std::min(first, static_cast<int>(values.size()));
  const int end = std::min(begin + count, static_cast<int>(values.size()));
  return std::vector<T>(values.begin() + begin, values.begin() + end);
}

}  // namespace

Result<nlohmann::json> quality_report(const Stylizer& stylizer, const MotionInput& given_motion,
                                      const std::optional<MotionInput>& given_reference,
                                      const std::string& expected_style) {
  const MeasuredClip measured = as_measured(given_motion, 0);
  const MotionInput& motion = measured.input;
  std::optional<MeasuredClip> measured_reference;
  if (given_reference) {
    if (given_reference->clip.frames != given_motion.clip.frames) {
      return Status::Error(ErrorCode::kUnusableMotion, "reference", "reference: it must have as many frames as the motion");
    }
    measured_reference = as_measured(*given_reference, measured.cycles);
  }
  const std::optional<MotionInput> reference =
      measured_reference ? std::optional<MotionInput>(measured_reference->input) : std::nullopt;
  // Each clip is prepared once, and every figure is read from it.
  auto prepared = stylizer.prepare(motion);
  if (!prepared.ok()) return prepared.status().about("motion");
  const PreparedMotion& m = *prepared.value();
  std::shared_ptr<const PreparedMotion> prepared_reference;
  if (reference) {
    auto r = stylizer.prepare(*reference);
    if (!r.ok()) return r.status().about("reference");
    prepared_reference = std::move(r).value();
  }
  // Against the reference's contacts when there is one, else against f_delta(h) (the paper's *).
  auto own = stylizer.contacts(motion, m);
  if (!own.ok()) return own.status().about("motion");
  Result<ContactLabels> truth = reference ? stylizer.contacts(*reference, *prepared_reference) : stylizer.hip_contacts(m);
  if (!truth.ok()) return truth.status().about(reference ? "reference" : "motion");
  if (truth.value().size() != own.value().size()) {
    return Status::Error(ErrorCode::kUnusableMotion, "reference",
                         "reference: it must have as many frames as the motion, and loop as it does");
  }
  // Distances in the clip's own units; the prepared analysis is at the model's size.
  const double to_clip_units = 1.0 / m.position_scale;
  const ClipAnalysis& a = m.analysis;
  nlohmann::json out;
  const ContactChangeCounts counts = count_contact_changes(own.value(), truth.value(),
                                                                  contact_change_tolerance(motion.clip.frame_time));
  out["contact_precision"] = counts.precision();
  out["contact_recall"] = counts.recall();
  out["contacts_against"] = reference ? "reference" : "hip_velocity";
  // At the model's size, so that the 2.5 cm height scale of foot skating means the same on every rig.
  out["foot_skating"] = foot_skating(foot_tracks_above_floor(foot_joints_from_poses(a.poses, a.body)));
  if (reference) {
    // Each root path at its own rig's model-size scale, compared in the motion's units.
    RootTrajectory reference_root = prepared_reference->analysis.root;
    const double reference_to_motion = m.position_scale / prepared_reference->position_scale;
    for (Vec3& p : reference_root.positions) p = p * reference_to_motion;
    const TrajectoryError e = trajectory_error(a.root, reference_root);
    out["trajectory_xz_cm"] = e.xz_cm * to_clip_units;
    out["trajectory_angle"] = e.angle_rad;
  }
  const StyleScores scores = stylizer.classify_style(m);
  nlohmann::json style = {{"predicted", scores.predicted}, {"scores", nlohmann::json::object()}};
  for (const auto& [label, p] : scores.scores) style["scores"][label] = p;
  if (!expected_style.empty()) style["matches"] = scores.predicted == expected_style;
  out["style"] = style;
  out["frames"] = given_motion.clip.frames;
  if (measured.cycles > 0) out["measured_as_loop"] = {{"cycles", measured.cycles}, {"cycle_frames", measured.cycle_frames}};
  // For plots of the clip (the paper's Fig. 2): its contacts per frame, and the hip velocity
  // in the body's local frame (x left, y up, z forward; cm per frame at 30 fps).
  nlohmann::json contacts = nlohmann::json::array();
  for (const auto& c : middle_cycle(own.value(), measured, motion.clip.frame_time, given_motion.clip.frames)) {
    contacts.push_back({c[0], c[1]});
  }
  out["contacts"] = contacts;
  // As many as resampling the clip itself to the model's rate gives (resample.h).
  const int model_frames =
      static_cast<int>(std::floor((given_motion.clip.frames - 1) * given_motion.clip.frame_time / kModelFrameTime + 1e-9)) + 1;
  nlohmann::json hip = nlohmann::json::array();
  for (const Vec3& v : middle_cycle(a.hip.velocity, measured, kModelFrameTime,
                                    measured.cycles > 0 ? model_frames : a.hip.frames())) {
    hip.push_back({v.x * to_clip_units, v.y * to_clip_units, v.z * to_clip_units});
  }
  out["hip_velocity"] = hip;
  return out;
}

}  // namespace motionstyle
