// motionstyle-eval --pictures DIR: a few transfers drawn (filmstrip.h) for docs/EVALUATION.md,
// each as the content, the output at default factors, and a real clip of the target style doing
// the same thing, so that a reader can see what the numbers say.
#pragma once

#include <string>
#include <vector>

#include "core/motion/analysis.h"
#include "core/stylize/stylizer.h"

namespace motionstyle {

struct PictureClip {
  const Clip* clip;
  const ClipAnalysis* analysis;
  std::string style, content;
};

// Writes DIR/<content>-<style>.svg for each drawn transfer (a normal-style content where there
// is one) and returns the files' names; a transfer without a real clip to compare is left out.
Result<std::vector<std::string>> write_transfer_pictures(const Stylizer& stylizer, const std::vector<PictureClip>& clips,
                                                         const std::string& dir);

}  // namespace motionstyle
