#include "core/stylize/quality_report.h"

#include <nlohmann/json.hpp>

#include "core/metrics/contact_metrics.h"
#include "core/metrics/foot_skating.h"
#include "core/metrics/trajectory_error.h"
#include "core/motion/analysis.h"

namespace motionstyle {

Result<nlohmann::json> quality_report(const Stylizer& stylizer, const MotionInput& motion,
                                      const std::optional<MotionInput>& reference, const std::string& expected_style) {
  auto a = analyse_clip(motion.clip, motion.names);
  if (!a.ok()) return a.status().about("motion");
  // Against the reference's contacts when there is one, else against f_delta(h) (the paper's *).
  auto own = stylizer.contacts(motion);
  auto truth = reference ? stylizer.contacts(*reference) : stylizer.hip_contacts(motion);
  if (!own.ok()) return own.status().about("motion");
  if (!truth.ok()) return truth.status().about(reference ? "reference" : "motion");
  if (truth.value().size() != own.value().size()) {
    return Status::Error(ErrorCode::kUnusableMotion, "reference", "reference: it must have as many frames as the motion");
  }
  nlohmann::json out;
  const ContactChangeCounts counts = count_contact_changes(own.value(), truth.value());
  out["contact_precision"] = counts.precision();
  out["contact_recall"] = counts.recall();
  out["contacts_against"] = reference ? "reference" : "hip_velocity";
  out["foot_skating"] = foot_skating(foot_tracks_above_floor(foot_joints_from_poses(a.value().poses, a.value().body)));
  if (reference) {
    auto r = analyse_clip(reference->clip, reference->names);
    if (!r.ok()) return r.status().about("reference");
    const TrajectoryError e = trajectory_error(a.value().root, r.value().root);
    out["trajectory_xz_cm"] = e.xz_cm;
    out["trajectory_angle"] = e.angle_rad;
  }
  auto scores = stylizer.classify_style(motion);
  if (!scores.ok()) return scores.status().about("motion");
  nlohmann::json style = {{"predicted", scores.value().predicted}, {"scores", nlohmann::json::object()}};
  for (const auto& [label, p] : scores.value().scores) style["scores"][label] = p;
  if (!expected_style.empty()) style["matches"] = scores.value().predicted == expected_style;
  out["style"] = style;
  out["frames"] = motion.clip.frames;
  // For plots of the clip (the paper's Fig. 2): its contacts per frame, and the hip velocity
  // in the body's local frame (x left, y up, z forward; cm per frame at 30 fps).
  nlohmann::json contacts = nlohmann::json::array();
  for (const auto& c : own.value()) contacts.push_back({c[0], c[1]});
  out["contacts"] = contacts;
  nlohmann::json hip = nlohmann::json::array();
  for (const Vec3& v : a.value().hip.velocity) hip.push_back({v.x, v.y, v.z});
  out["hip_velocity"] = hip;
  return out;
}

}  // namespace motionstyle
