// A clip file as users bring it: BVH, or glTF by its extension (.glb, .gltf).
#pragma once

#include <memory>
#include <string>

#include "core/motion/clip.h"
#include "core/motion/gltf.h"
#include "core/motion/status.h"

namespace motionstyle {

// Whether `path` names a glTF file (.glb or .gltf, any case).
bool is_gltf_path(const std::string& path);

// A BVH or glTF file as it is (the glTF's rig and `animation` of it; `gltf`, when given, gets the
// file it was read from); errors start with the path.
Result<Clip> read_clip_file(const std::string& path, std::shared_ptr<const GltfSource>* gltf = nullptr,
                            const GltfAnimationChoice& animation = {});

}  // namespace motionstyle
