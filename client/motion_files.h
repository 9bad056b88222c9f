// Clip files as the client reads and writes them: BVH, or glTF by extension (.glb, .gltf); the
// motion options that go with them (--up-axis, --rig, --channels, --joint-map, --animation); and answers
// written in the form the output path's extension asks for.
#pragma once

#include <nlohmann/json.hpp>

#include <memory>
#include <string>

#include "core/motion/clip_file.h"
#include "core/motion/gltf.h"
#include "core/motion/motion_import.h"
#include "core/stylize/stylizer.h"

namespace motionstyle {

class Arguments;

// The motion options of a command line, as the request fields they stand for.
struct MotionFileOptions {
  ImportOptions import;
  ChannelLayout layout = ChannelLayout::kInput;
  nlohmann::json joint_map;  // null: none.
  std::string animation;     // --animation: a glTF animation's name or index; empty: the first.
  LoopMode loop = LoopMode::kAuto;  // --loop auto|yes|no.

  // The body fields ("up_axis", "units", "rig", "channels", "animation") that differ from the defaults.
  void add_to(nlohmann::json* body) const;
};

// Reads --up-axis, --units, --rig, --channels, --joint-map and --animation; the error when one is
// not valid.
Result<MotionFileOptions> motion_file_options(Arguments& a);

// A clip file as a Motion object ({"bvh"} or {"gltf"}), with the rig's joint map (an object, or
// null for none).
Result<nlohmann::json> motion_body(const std::string& path, const nlohmann::json& joint_map);

// A clip file read for the engine in-process, and what it takes to answer in its form.
struct LocalMotion {
  MotionInput input;  // Y up, under its rig's names.
  ImportReport report;
  std::shared_ptr<const GltfSource> gltf;  // Set for a glTF file.
};
Result<LocalMotion> read_local_motion(const std::string& path, const MotionFileOptions& options);

// The bytes of the file `path` should hold for an engine answer to `from` (written by the
// extension: .glb, .gltf, else BVH).
Result<std::string> local_answer_file(const std::string& path, const Clip& answer, const LocalMotion& from,
                                      ChannelLayout layout);
// The same for a server's answer motion ({"bvh"} or {"gltf"}).
Result<std::string> remote_answer_file(const std::string& path, const nlohmann::json& motion, ChannelLayout layout);

}  // namespace motionstyle
