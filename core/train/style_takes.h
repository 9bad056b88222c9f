// The takes of a style by example (the engine's NAME/*.bvh beside NAME.bvh, stylizer_impl.h):
// each of the style's training-split takes, cut to its middle, written compactly, so that an
// answer is fitted toward the style's take of the content's own motion (its bow for a bow).
#pragma once

#include <string>
#include <vector>

#include "core/motion/status.h"
#include "core/train/dataset.h"

namespace motionstyle {

struct StyleTakeOptions {
  double seconds = 3.0;  // Each take's middle this long at most (the evaluation's clip length).
  // Shorter takes are left out: too short for a window's posture (dataset 1's normal dash is
  // 20 frames).
  double min_seconds = 1.5;
  int decimals = 2;      // Channel values' decimals: 0.01 degrees and 0.01 cm.
};

struct WrittenTake {
  std::string style, clip, path;
  int frames = 0;
};

// Writes OUT/STYLE/CONTENT.bvh for every training-split clip of each of `styles` (as the index
// labels them) other than `skip` (the clip already bundled as OUT/STYLE.bvh, by name; a clip of
// a content taken twice keeps its first take; clips under min_seconds are left out). A style the index lacks is an error naming it.
Result<std::vector<WrittenTake>> write_style_takes(const DatasetIndex& index, const std::vector<std::string>& styles,
                                                   const std::vector<std::string>& skip, const std::string& out,
                                                   const StyleTakeOptions& options);

}  // namespace motionstyle
