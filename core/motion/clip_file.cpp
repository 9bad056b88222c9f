#include "core/motion/clip_file.h"

#include <cctype>

#include "core/motion/bvh.h"
#include "core/motion/text_file.h"

namespace motionstyle {
namespace {

bool ends_with_any_case(const std::string& text, const std::string& tail) {
  if (text.size() < tail.size()) return false;
  for (size_t i = 0; i < tail.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(text[text.size() - tail.size() + i])) != tail[i]) return false;
  }
  return true;
}

}  // namespace

bool is_gltf_path(const std::string& path) {
  return ends_with_any_case(path, ".glb") || ends_with_any_case(path, ".gltf");
}

Result<Clip> read_clip_file(const std::string& path, std::shared_ptr<const GltfSource>* source,
                            const GltfAnimationChoice& animation) {
  auto bytes = read_text_file(path);
  if (!bytes.ok()) return bytes.status();
  if (!is_gltf_path(path)) {
    auto bvh = parse_bvh(bytes.value());
    if (!bvh.ok()) return Status::Error(path + ": " + bvh.message());
    return bvh;
  }
  auto gltf = parse_gltf(bytes.value(), {}, animation);
  if (!gltf.ok()) return Status::Error(path + ": " + gltf.message());
  if (source) *source = gltf.value().source;
  return std::move(gltf.value().clip);
}

}  // namespace motionstyle
