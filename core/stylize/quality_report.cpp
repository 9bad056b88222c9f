#include "core/stylize/quality_report.h"

#include <nlohmann/json.hpp>

#include "core/metrics/contact_metrics.h"
#include "core/metrics/foot_skating.h"
#include "core/metrics/trajectory_error.h"
#include "core/stylize/prepared_motion.h"

namespace motionstyle {

Result<nlohmann::json> quality_report(const Stylizer& stylizer, const MotionInput& motion,
                                      const std::optional<MotionInput>& reference, const std::string& expected_style) {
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
    return Status::Error(ErrorCode::kUnusableMotion, "reference", "reference: it must have as many frames as the motion");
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
  out["frames"] = motion.clip.frames;
  // For plots of the clip (the paper's Fig. 2): its contacts per frame, and the hip velocity
  // in the body's local frame (x left, y up, z forward; cm per frame at 30 fps).
  nlohmann::json contacts = nlohmann::json::array();
  for (const auto& c : own.value()) contacts.push_back({c[0], c[1]});
  out["contacts"] = contacts;
  nlohmann::json hip = nlohmann::json::array();
  for (const Vec3& v : a.hip.velocity) hip.push_back({v.x * to_clip_units, v.y * to_clip_units, v.z * to_clip_units});
  out["hip_velocity"] = hip;
  return out;
}

}  // namespace motionstyle
