#include "core/evaluation/other_rigs.h"

#include <filesystem>

#include "core/motion/clip_file.h"
#include "core/motion/motion_import.h"

namespace motionstyle {

Result<OtherRig> load_other_rig(const std::string& path) {
  const std::filesystem::path file(path);
  auto clip = read_clip_file(path);
  if (!clip.ok()) return clip.status();
  auto imported = import_clip(std::move(clip).value());
  if (!imported.ok()) return Status::Error(path + ": " + imported.message());
  return OtherRig{file.stem().string(), imported.value().clip.skeleton, imported.value().names};
}

}  // namespace motionstyle
