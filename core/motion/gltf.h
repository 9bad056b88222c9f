// glTF 2.0 in and out (.glb, and .gltf with its buffers as data URIs): the animation of a skin's
// joints read as a clip, like a BVH rig, and an answer written back as that animation in a copy of
// the file, meshes, materials and every other animation untouched.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "core/motion/bvh.h"
#include "core/motion/clip.h"

namespace motionstyle {

// What a read file keeps to write an answer into its copy (opaque; shared read-only).
struct GltfSource;

struct GltfClip {
  // The skin's joints as a BVH-like clip: joint axes aligned with the world at rest, OFFSETs
  // from the rest pose, a root with position channels, and position channels on any other joint
  // whose translation is animated. At the animation's own key rate.
  Clip clip;
  std::shared_ptr<const GltfSource> source;
};

// True when `bytes` start like a binary glTF (the "glTF" magic).
bool is_glb(std::string_view bytes);

// Reads the first skin and the first animation that moves its joints. Refuses, with the reason:
// a file that is not glTF 2.0, one that points at external files (only embedded data is read),
// one without a skin or without an animation of its joints, out-of-bounds accessors.
Result<GltfClip> parse_gltf(std::string_view bytes, const BvhLimits& limits = {});

// The file `source` was read from, with its animation replaced by `answer` (a clip on the
// skeleton parse_gltf made, at any frame rate): GLB in, GLB out; .gltf in, .gltf out.
Result<std::string> write_gltf_answer(const GltfSource& source, const Clip& answer);

// Whether the file was binary (.glb) or JSON text (.gltf).
bool source_is_binary(const GltfSource& source);

// A new GLB holding `clip`'s skeleton as a skin of nodes and its motion as an animation, in
// metres (a clip in centimetres, by its hip height, is scaled by 0.01).
std::string format_glb(const Clip& clip);

}  // namespace motionstyle
