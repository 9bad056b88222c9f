// Which way is up in a clip, and turning a Z-up clip (Blender's world axes, 3ds Max, Unreal) into
// the Y-up convention of the model and back, so that an answer drops into the tool it came from.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/motion/clip.h"

namespace motionstyle {

enum class UpAxis { kAuto, kY, kZ };

std::string_view up_axis_name(UpAxis axis);               // "auto", "y", "z"
std::optional<UpAxis> up_axis_from_name(std::string_view name);

// Length units of a clip, read off its size: a person's straight-leg hip height is 70-110 cm,
// so one under 3 is in metres.
enum class LengthUnit { kCentimetres, kMetres };
std::string_view length_unit_name(LengthUnit unit);       // "cm", "m"
// "cm", "m"; "auto" (or anything else) gives nullopt.
std::optional<LengthUnit> length_unit_from_name(std::string_view name);
LengthUnit guess_length_unit(double hip_height);
// Every length times `factor`: OFFSETs, End Sites and position channels (metres to centimetres
// is 100).
Clip scale_lengths(const Clip& clip, double factor);

// The up axis the body says: the mean direction from the ankles to the hips over the clip,
// +Y or +Z. Fails, saying which way the body points, when that is another axis or down (a clip
// lying on its side, upside down); a clip whose direction is unclear (lying, crawling) is taken
// as Y-up. `names` finds Hips, Foot_L and Foot_R.
Result<UpAxis> detect_up_axis(const Clip& clip, const JointNameMap& names = {});

// The same motion in other axes: a change of basis of every offset, position channel and
// joint rotation, so the rest pose and every local rotation mean what they meant (what Blender's
// BVH exporter does when it writes its Z-up world). Same skeleton layout and channel order.
Clip change_up_axis(const Clip& clip, UpAxis from, UpAxis to);

}  // namespace motionstyle
