// A plain AdaIN transfer, for comparison (motionstyle-eval): every feature and hip channel of
// the content is renormalised to the style clip's mean and deviation over time. Nothing keeps
// the contact timing or the path apart from the style, so both drift toward the style clip's.
#pragma once

#include "core/stylize/reconstruct.h"

namespace motionstyle {

GeneratedMotion adain_transfer(const ClipAnalysis& content, const ClipAnalysis& style);

}  // namespace motionstyle
