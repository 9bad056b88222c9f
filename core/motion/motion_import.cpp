#include "core/motion/motion_import.h"

#include "core/motion/rig_presets.h"

namespace motionstyle {
namespace {

constexpr double kCentimetresPerMetre = 100.0;

}  // namespace

Result<ImportedClip> import_clip(Clip clip, const ImportOptions& options) {
  ImportedClip out;
  if (options.joint_map) {
    out.names = *options.joint_map;
    out.report.rig = "joint_map";
  } else {
    auto rig = match_rig(*clip.skeleton, options.rig);
    if (!rig.ok()) return rig.status();
    out.names = rig.value().names;
    out.report.rig = rig.value().rig;
  }
  UpAxis up = options.up_axis;
  if (up == UpAxis::kAuto) {
    auto detected = detect_up_axis(clip, out.names);
    if (!detected.ok()) return detected.status();
    up = detected.value();
  }
  out.report.up_axis = up;
  out.clip = up == UpAxis::kY ? std::move(clip) : change_up_axis(clip, up, UpAxis::kY);
  // Centimetres inside, so that every threshold in cm (contacts, foot skating) means what it says.
  if (options.units) {
    out.report.unit = *options.units;
  } else if (auto height = hip_height(*out.clip.skeleton, out.names); height.ok()) {
    out.report.unit = guess_length_unit(height.value());
  }
  if (out.report.unit == LengthUnit::kMetres) out.clip = scale_lengths(out.clip, kCentimetresPerMetre);
  return out;
}

Clip export_clip(const Clip& answer, const ImportReport& report, ChannelLayout layout) {
  Clip out = report.unit == LengthUnit::kMetres ? scale_lengths(answer, 1.0 / kCentimetresPerMetre) : answer;
  if (report.up_axis != UpAxis::kY) out = change_up_axis(out, UpAxis::kY, report.up_axis);
  return layout == ChannelLayout::kRotations ? with_rotation_channels(out) : out;
}

}  // namespace motionstyle
