// Pictures for docs/EVALUATION.md: clips drawn as stick figures, a row per clip, a few frames
// across, each frame seen from the side and from the front in the body's own facing frame (so a
// lean, a stoop or a wide stance shows, whatever way the clip walks). Plain SVG, no libraries.
#pragma once

#include <string>
#include <vector>

#include "core/motion/analysis.h"

namespace motionstyle {

struct FilmstripRow {
  std::string label;           // Written at the left of the row.
  const ClipAnalysis* motion;  // At 30 fps, as analyse_clip gives it; its skeleton's bones are drawn.
};

// `frames_across` frames spread evenly over the shortest row.
std::string filmstrip_svg(const std::string& title, const std::vector<FilmstripRow>& rows, int frames_across = 5);

}  // namespace motionstyle
