// `motionstyle inspect`: what a clip holds, in words or JSON, and the paper's Fig. 2 for it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/motion/clip.h"
#include "core/motion/contacts.h"
#include "core/motion/local_frame.h"

namespace motionstyle {

struct InspectReport {
  std::string file;
  int frames = 0;
  double fps = 0;
  int channels = 0;
  std::vector<std::string> joints;          // In file order.
  std::vector<std::string> missing_joints;  // Model joints the clip lacks (after the name map).
  // How the clip was read (run_inspect): the rig preset or "joint_map", "y" or "z", "cm" or "m".
  std::string rig, up_axis, units;
  // Only when no joint is missing:
  std::optional<double> hip_height_cm;
  std::optional<double> path_length_cm;     // Ground path of the hips.
  std::optional<double> turn_degrees;       // Net change of facing, + = left.
  std::optional<double> mean_speed_cm_s;
  // An in-place cycle's belt speed (treadmill.h); the hip velocity and contacts are then read
  // with the clip walked off the belt, as the model reads it.
  std::optional<double> in_place_stride_cm_s;
  // Its last pose meets its first (loop.h): the cycle's frames, and whether `loop: auto`
  // restyles it as a loop (its length).
  std::optional<int> loop_frames;
  bool restyled_as_loop = false;
  HipVelocity hip;                          // At the clip's own frame rate.
  ContactLabels contacts;                   // Per frame of the clip.
  int steps_left = 0, steps_right = 0;      // Touch-downs.
};

// Analyses the clip at its own frame rate (the contact thresholds are in seconds).
InspectReport inspect_clip(const std::string& file, const Clip& clip, const JointNameMap& names);

std::string report_text(const InspectReport& report);
std::string report_json(const InspectReport& report);

// Runs the subcommand; returns the process exit code.
int run_inspect(const std::vector<std::string>& args);

}  // namespace motionstyle
