#include "core/motion/motion_import.h"

#include "core/motion/rig_presets.h"

namespace motionstyle {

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
  if (auto height = hip_height(*out.clip.skeleton, out.names); height.ok()) {
    out.report.unit = guess_length_unit(height.value());
  }
  return out;
}

Clip export_clip(const Clip& answer, const ImportReport& report, ChannelLayout layout) {
  Clip out = report.up_axis == UpAxis::kY ? answer : change_up_axis(answer, UpAxis::kY, report.up_axis);
  return layout == ChannelLayout::kRotations ? with_rotation_channels(out) : out;
}

}  // namespace motionstyle
