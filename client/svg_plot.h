// The paper's Fig. 2 for one clip as an SVG: hip velocity z and x over time, with each foot's
// contact intervals as bars.
#pragma once

#include <string>
#include <vector>

#include "core/motion/contacts.h"
#include "core/motion/local_frame.h"

namespace motionstyle {

struct HipContactPlot {
  std::string title;
  double frame_time = 1.0 / 30.0;
  HipVelocity hip;         // Local-frame hip velocity, cm per frame.
  ContactLabels contacts;  // Same frame count.
};

// A self-contained SVG document.
std::string render_hip_contact_svg(const HipContactPlot& plot);

}  // namespace motionstyle
