#include "core/evaluation/other_rigs.h"

#include <filesystem>

#include "core/motion/bvh.h"
#include "core/motion/gltf.h"
#include "core/motion/motion_import.h"
#include "core/motion/text_file.h"

namespace motionstyle {

namespace {

Result<Clip> read_clip_file(const std::filesystem::path& file) {
  const std::string extension = file.extension().string();
  if (extension != ".glb" && extension != ".gltf") return read_bvh_file(file.string());
  auto bytes = read_text_file(file.string());
  if (!bytes.ok()) return bytes.status();
  auto gltf = parse_gltf(bytes.value());
  if (!gltf.ok()) return gltf.status();
  return std::move(gltf.value().clip);
}

}  // namespace

Result<OtherRig> load_other_rig(const std::string& path) {
  const std::filesystem::path file(path);
  auto clip = read_clip_file(file);
  if (!clip.ok()) return Status::Error(path + ": " + clip.message());
  auto imported = import_clip(std::move(clip).value());
  if (!imported.ok()) return Status::Error(path + ": " + imported.message());
  return OtherRig{file.stem().string(), imported.value().clip.skeleton, imported.value().names};
}

}  // namespace motionstyle
