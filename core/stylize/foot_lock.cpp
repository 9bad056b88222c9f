#include "core/stylize/foot_lock.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/motion/contacts.h"
#include "core/motion/features.h"
#include "core/motion/resample.h"

namespace motionstyle {
namespace {

// A segment is pinned only when the decoded ankle sits this close to the clip's floor on
// average (cm): where f_delta says "planted" but the foot is in the air, pinning would drag it.
constexpr double kMaxPlantedAnkleHeight = 6.0;
// In a pinned stance the lower of the ankle and the toe is held at most this far above its
// floor (cm): a decoded foot that hovers a few cm up through its stance reads, to any contact
// detector, as steps broken by frames in the air.
constexpr double kPlantedClearance = 1.0;
// The most the lower joint of a pinned foot rises in a frame (cm; 15 cm/s at 30 fps), well
// under contact detection's 30 cm/s.
constexpr double kMaxPlantedRise = 0.5;
// A swinging foot that lingers near the floor, slowly, reads as a touch-down the hip velocity
// did not take (a shuffle). Away from its stances such a foot is lifted until the lower of the
// ankle and the toe is this far above its floor (cm), past contact detection's 3 cm.
constexpr double kSwingClearance = 3.5;
// Slower than this (cm per frame; 45 cm/s at 30 fps) a low swinging foot is lingering; faster,
// it is a low swing, which detection does not read as contact and which is left alone.
constexpr double kLingeringSpeed = 1.5;
// An edited swing's arc where the content has no swing to copy (it stands): the lower of the
// ankle and the toe at least this far above its floor at mid-swing (cm), on a parabola that is
// 0 at lift-off and touch-down. Foot skating counts a moving foot below 2.5 cm; a real walk's
// toe clears its floor by 1.5-3 cm at mid-swing.
constexpr double kEditedSwingArc = 4.0;
// A swing of the labels to keep, between two stances, shorter than this (frames) is a flicker
// of the detector (a foot at its speed threshold), and is not lifted when it reads as touching.
constexpr int kShortestLostSwing = 2;
// Swings shorter than this (frames) are not arched: a foot lifted for a frame or two between
// two stances is a flicker of the labels, not a step.
constexpr int kShortestArchedSwing = 4;

// One joint's floor over both feet and every frame, as contact detection takes it.
double floor_of(const std::vector<Vec3>& tracked, int frames, int joints, int left, int right) {
  std::vector<double> left_heights, right_heights;
  for (int f = 0; f < frames; ++f) {
    left_heights.push_back(tracked[static_cast<size_t>(f) * joints + left].y);
    right_heights.push_back(tracked[static_cast<size_t>(f) * joints + right].y);
  }
  return floor_height(left_heights, right_heights, ContactThresholds{}.floor_percentile);
}

struct Floors {
  double ankle = 0, toe = 0;
};

// How far the lower of the foot's two joints is above its floor at frame `f`.
double clearance(const std::vector<Vec3>& tracked, int joints, int f, const int slots[2], const Floors& floors) {
  return std::min(tracked[static_cast<size_t>(f) * joints + slots[0]].y - floors.ankle,
                  tracked[static_cast<size_t>(f) * joints + slots[1]].y - floors.toe);
}

// Raises the foot of `slots` at each frame by the largest of `lift` within the blend length,
// tapering linearly with the distance in frames: a lift eased in and out, never applied to a
// frame where `held(f)` says the foot stays down.
template <typename Held>
void apply_eased_lift(std::vector<Vec3>* tracked, int frames, int joints, const std::vector<double>& lift,
                      const int slots[2], const Held& held) {
  for (int f = 0; f < frames; ++f) {
    if (held(f)) continue;
    double up = 0;
    for (int k = -kFootLockBlendFrames; k <= kFootLockBlendFrames; ++k) {
      if (f + k < 0 || f + k >= frames) continue;
      const double weight = 1.0 - static_cast<double>(std::abs(k)) / (kFootLockBlendFrames + 1);
      up = std::max(up, lift[f + k] * weight);
    }
    for (int j = 0; j < 2; ++j) (*tracked)[static_cast<size_t>(f) * joints + slots[j]].y += up;
  }
}

// Lifts the frames of `foot`'s swing that linger low and slow, away from its stances and
// their blend frames, eased over the blend length and never into a stance.
void lift_lingering_swing(std::vector<Vec3>* tracked, int frames, int joints, const ContactLabels& planted,
                          int foot, const int slots[2], const Floors& floors) {
  const auto at = [&](int f, int slot) -> Vec3& { return (*tracked)[static_cast<size_t>(f) * joints + slot]; };
  const auto touches = [&](int f) { return f < static_cast<int>(planted.size()) && planted[f][foot]; };
  const auto near_stance = [&](int f) {
    for (int g = std::max(0, f - kFootLockBlendFrames); g <= std::min(frames - 1, f + kFootLockBlendFrames); ++g) {
      if (touches(g)) return true;
    }
    return false;
  };
  std::vector<double> lift(static_cast<size_t>(frames), 0.0);
  for (int f = 0; f < frames && frames > 1; ++f) {
    if (near_stance(f)) continue;
    const int a = f > 0 ? f - 1 : 0, b = f > 0 ? f : 1;
    const double speed = std::max(length(at(b, slots[0]) - at(a, slots[0])), length(at(b, slots[1]) - at(a, slots[1])));
    if (speed >= kLingeringSpeed) continue;
    lift[f] = std::max(0.0, kSwingClearance - clearance(*tracked, joints, f, slots, floors));
  }
  apply_eased_lift(tracked, frames, joints, lift, slots, touches);
}

// Whether contact detection (ContactThresholds' defaults, at the model's 30 fps) reads the foot
// of `slots` as touching at frame `f`: either joint low and slow.
bool reads_as_contact(const std::vector<Vec3>& tracked, int frames, int joints, int f, const int slots[2],
                      const Floors& floors) {
  const ContactThresholds thresholds;
  const double max_speed = thresholds.speed_cm_per_s * kModelFrameTime;
  const int a = f > 0 ? f - 1 : 0, b = f > 0 ? f : std::min(1, frames - 1);
  const double floor[2] = {floors.ankle, floors.toe};
  for (int j = 0; j < 2; ++j) {
    const Vec3& p = tracked[static_cast<size_t>(f) * joints + slots[j]];
    const double speed = length(tracked[static_cast<size_t>(b) * joints + slots[j]] -
                                tracked[static_cast<size_t>(a) * joints + slots[j]]);
    if (p.y - floor[j] < thresholds.height_cm && speed < max_speed) return true;
  }
  return false;
}

// Lifts the swings of `foot`, by the labels, that read as touching throughout, clear of the
// floor wherever they do: labels to keep say when the foot lifts, and a swing of a few frames
// between two pinned stances (a walker's shuffle; at a 120 fps capture's rate a lift of 10-20
// frames is 2-5 of the model's), kept low and slow by the pins' easing, reads as one long
// stance, its lift-off and touch-down lost. A swing that reads as in the air anywhere is left
// alone: lifting the rest of it would only move its ends by a frame or two. Before the first
// stance and after the last, the clip cuts the swing short, and any frame of it may be the
// touch-down (lift-off) the content has there (a bow whose foot settles at frame 3): every
// one that reads as touching is lifted.
void lift_lost_swings(std::vector<Vec3>* tracked, int frames, int joints, const ContactLabels& planted, int foot,
                      const int slots[2], const Floors& floors) {
  const auto touches = [&](int f) { return f < static_cast<int>(planted.size()) && planted[f][foot]; };
  int first = 0, last = frames - 1;
  while (first < frames && !touches(first)) ++first;
  if (first == frames) return;  // Never down: no stance to cut a swing short.
  while (!touches(last)) --last;
  std::vector<double> lift(static_cast<size_t>(frames), 0.0);
  const auto lift_if_touching = [&](int f) {
    if (reads_as_contact(*tracked, frames, joints, f, slots, floors)) {
      lift[f] = std::max(0.0, kSwingClearance - clearance(*tracked, joints, f, slots, floors));
    }
  };
  for (int f = 0; f < first; ++f) lift_if_touching(f);
  for (int f = last + 1; f < frames; ++f) lift_if_touching(f);
  for (int begin = first; begin <= last; ++begin) {
    if (touches(begin)) continue;
    int end = begin;
    while (!touches(end)) ++end;
    bool lost = end - begin >= kShortestLostSwing;
    for (int f = begin; f < end && lost; ++f) lost = reads_as_contact(*tracked, frames, joints, f, slots, floors);
    for (int f = begin; f < end && lost; ++f) lift_if_touching(f);
    begin = end;
  }
  for (int f = 0; f < frames; ++f) {
    for (int j = 0; j < 2; ++j) (*tracked)[static_cast<size_t>(f) * joints + slots[j]].y += lift[f];
  }
}

// A pinned stance, and how far the pin moved each of the foot's two joints on the ground at the
// stance's first and last frame.
struct PinnedStance {
  ContactSegment segment;
  std::array<Vec3, 2> shift_first, shift_last;
};

// Pins the foot of `slots` over each of `stances` whose decoded ankle is near the floor (every
// one unless `labels` are f_delta's reading):
// lowered to the planted clearance and held at its mean ground position, eased in and out over
// the blend frames (an edit's: held still at its mean position inside the stance only, the
// swings then carry_swings'). Returns the stances pinned.
std::vector<PinnedStance> pin_stances(std::vector<Vec3>* tracked, int frames, int joints,
                                      const std::vector<ContactSegment>& stances, const int slots[2],
                                      const Floors& floors, double floor, PlantedLabels labels) {
  const auto at = [&](int f, int slot) -> Vec3& { return (*tracked)[static_cast<size_t>(f) * joints + slot]; };
  const bool every_stance = labels != PlantedLabels::kDecoded, pin_inside_only = labels == PlantedLabels::kEdited;
  std::vector<PinnedStance> pinned;
  for (const ContactSegment& segment : stances) {
    const int start = segment.begin, end = segment.end - 1;  // Inclusive, as the easing counts.
    double height = 0;
    for (int f = start; f <= end; ++f) height += at(f, slots[0]).y - floor;
    if (!every_stance && height / segment.frames() > kMaxPlantedAnkleHeight) continue;
    PinnedStance stance{segment, {}, {}};
    // How far the foot comes down at each frame of the stance, eased in and out like the pin.
    std::vector<double> lowering(static_cast<size_t>(segment.frames()));
    for (int f = start; f <= end; ++f) {
      lowering[f - start] = std::max(0.0, clearance(*tracked, joints, f, slots, floors) - kPlantedClearance);
    }
    // Nor may the foot rise faster than a planted joint moves: a toe rising a cm in a frame, its
    // heel already up, reads as lifted off mid-stance.
    for (int f = start + 1; f <= end; ++f) {
      const double before = clearance(*tracked, joints, f - 1, slots, floors) - lowering[f - 1 - start];
      const double now = clearance(*tracked, joints, f, slots, floors) - lowering[f - start];
      lowering[f - start] += std::max(0.0, now - before - kMaxPlantedRise);
    }
    for (int f = std::max(0, start - kFootLockBlendFrames); f <= std::min(frames - 1, end + kFootLockBlendFrames); ++f) {
      const int outside = f < start ? start - f : f > end ? f - end : 0;
      const double weight = 1.0 - static_cast<double>(outside) / (kFootLockBlendFrames + 1);
      const double down = lowering[std::clamp(f, start, end) - start] * weight;
      for (int j = 0; j < 2; ++j) at(f, slots[j]).y -= down;
    }
    for (int j = 0; j < 2; ++j) {
      Vec3 mean;
      for (int f = start; f <= end; ++f) mean += at(f, slots[j]);
      mean = mean * (1.0 / segment.frames());
      stance.shift_first[j] = {mean.x - at(start, slots[j]).x, 0, mean.z - at(start, slots[j]).z};
      stance.shift_last[j] = {mean.x - at(end, slots[j]).x, 0, mean.z - at(end, slots[j]).z};
      // Inside the segment: pinned; the blend frames on either side ease toward it.
      const int blend = pin_inside_only ? 0 : kFootLockBlendFrames;
      for (int f = std::max(0, start - blend); f <= std::min(frames - 1, end + blend); ++f) {
        const int outside = f < start ? start - f : f > end ? f - end : 0;
        const double weight = 1.0 - static_cast<double>(outside) / (kFootLockBlendFrames + 1);
        Vec3& p = at(f, slots[j]);
        p.x += (mean.x - p.x) * weight;
        p.z += (mean.z - p.z) * weight;
        // An edit's stance is one still, flat foot: the decoded foot may roll or slap any way
        // there, and a heel pivot made rigid from it drags the toe.
        if (pin_inside_only) p.y = mean.y;
      }
    }
    pinned.push_back(stance);
  }
  return pinned;
}

// Where an edited swing `span` frames from lift-off to touch-down is at `u` of the way, as the
// content's swing nearest in length (stretched to fit) is, or the smoothstep and parabola.
struct SwingPoint {
  std::array<double, 2> height{};  // Ankle and toe above their floors, cm.
  double progress = 0;
};
SwingPoint swing_point(const SwingProfiles& content_swings, int span, double u) {
  const SwingProfile* nearest = nullptr;
  const auto span_of = [](const SwingProfile& p) { return static_cast<int>(p.progress.size()) + 1; };
  for (const SwingProfile& swing : content_swings) {
    if (!nearest || std::abs(span_of(swing) - span) < std::abs(span_of(*nearest) - span)) nearest = &swing;
  }
  if (!nearest) {
    const double arc = kEditedSwingArc * 4 * u * (1 - u);
    return {{arc, arc}, u * u * (3 - 2 * u)};
  }
  // The swing's frames lie at u = 1/(n+1) ... n/(n+1); lift-off at 0 and touch-down at 1.
  const int n = static_cast<int>(nearest->progress.size());
  const double x = u * (n + 1) - 1;
  const int below = static_cast<int>(std::floor(x));
  const auto at = [&](const std::vector<double>& v, int i, double before, double after) {
    return i < 0 ? before : i >= n ? after : v[i];
  };
  const auto blend = [&](const std::vector<double>& v, double before, double after) {
    const double a = at(v, below, before, after), b = at(v, below + 1, before, after);
    return a + (b - a) * (x - below);
  };
  return {{std::max(0.0, blend(nearest->ankle, 0.0, 0.0)), std::max(0.0, blend(nearest->toe, 0.0, 0.0))},
          blend(nearest->progress, 0.0, 1.0)};
}

// The median number of frames from lift-off to touch-down of `content_swings`, 0 if none.
int median_span(const SwingProfiles& content_swings) {
  std::vector<int> spans;
  for (const SwingProfile& swing : content_swings) spans.push_back(static_cast<int>(swing.progress.size()) + 1);
  if (spans.empty()) return 0;
  std::nth_element(spans.begin(), spans.begin() + spans.size() / 2, spans.end());
  return spans[spans.size() / 2];
}

// Carries the foot of `slots` through each swing between two of `pinned` (in time order): each
// joint goes on the ground from its pin to the next at the pace of the content's swing nearest
// in length, and each of the two rises at least as high as that swing's did. The decoded
// legs of an edit may stand or swing anywhere in between.
void carry_swings(std::vector<Vec3>* tracked, int frames, int joints, const std::vector<PinnedStance>& pinned,
                  const int slots[2], const Floors& floors, const SwingProfiles& content_swings) {
  const auto at = [&](int f, int slot) -> Vec3& { return (*tracked)[static_cast<size_t>(f) * joints + slot]; };
  if (pinned.empty()) return;
  const double floor[2] = {floors.ankle, floors.toe};
  const auto raise_to = [&](int f, const SwingPoint& point) {
    for (int j = 0; j < 2; ++j) {
      Vec3& p = at(f, slots[j]);
      p.y += std::max(0.0, point.height[j] - (p.y - floor[j]));
    }
  };
  // Before the first pin and after the last, the swing's other end lies outside the clip: the
  // foot keeps the pin's whole shift (eased out over a few frames, it would be dragged along the
  // ground), and rises as a swing of the content's median length does at that distance from it.
  const int span = median_span(content_swings);
  const auto carry_open_swing = [&](int pin, int direction, const std::array<Vec3, 2>& shift) {
    for (int f = pin + direction; f >= 0 && f < frames; f += direction) {
      for (int j = 0; j < 2; ++j) at(f, slots[j]) += shift[j];
      const int from_pin = std::abs(f - pin);
      if (span == 0 || from_pin >= span) continue;
      const double u = direction < 0 ? 1.0 - static_cast<double>(from_pin) / span : static_cast<double>(from_pin) / span;
      raise_to(f, swing_point(content_swings, span, u));
    }
  };
  carry_open_swing(pinned.front().segment.begin, -1, pinned.front().shift_first);
  carry_open_swing(pinned.back().segment.end - 1, 1, pinned.back().shift_last);
  for (size_t i = 0; i + 1 < pinned.size(); ++i) {
    const int lift_off = pinned[i].segment.end - 1, touch_down = pinned[i + 1].segment.begin;
    const int span = touch_down - lift_off;
    const std::array<Vec3, 2> from{at(lift_off, slots[0]), at(lift_off, slots[1])};
    const std::array<Vec3, 2> to{at(touch_down, slots[0]), at(touch_down, slots[1])};
    for (int f = lift_off + 1; f < touch_down; ++f) {
      const double u = static_cast<double>(f - lift_off) / span;
      const SwingPoint point = swing_point(content_swings, span, u);
      for (int j = 0; j < 2; ++j) {
        Vec3& p = at(f, slots[j]);
        p.x = from[j].x + (to[j].x - from[j].x) * point.progress;
        p.z = from[j].z + (to[j].z - from[j].z) * point.progress;
      }
      if (span - 1 < kShortestArchedSwing) continue;
      raise_to(f, point);
    }
  }
}

// The blend frames beside `stance`, on the side of `direction` (-1 before, 1 after), that read
// as touching, nearest first: `joined` those reached from the stance's own edge through
// touching frames only, `cut_off` the others. Half pinned by the easing, a foot that comes down
// early touches, lifts for a frame and touches again, which any contact detector counts as two
// steps; easing out, the same after the stance. The edge itself may read as lifted (the pin's
// last step onto its mean moves it faster than a planted foot): then every touch beside it is
// cut off. Touches further out are the lingering swing's to lift.
struct TouchesBeside {
  std::vector<int> joined, cut_off;
};
TouchesBeside touches_beside(const std::vector<Vec3>& tracked, int frames, int joints, const ContactSegment& stance,
                             int direction, const int slots[2], const Floors& floors) {
  TouchesBeside out;
  // Every frame so far, from the stance's edge outward, reads as touching.
  bool joined = reads_as_contact(tracked, frames, joints, direction < 0 ? stance.begin : stance.end - 1, slots, floors);
  for (int k = 1; k <= kFootLockBlendFrames; ++k) {
    const int f = direction < 0 ? stance.begin - k : stance.end - 1 + k;
    if (f < 0 || f >= frames) break;
    const bool touching = reads_as_contact(tracked, frames, joints, f, slots, floors);
    joined = joined && touching;
    if (joined) out.joined.push_back(f);
    else if (touching) out.cut_off.push_back(f);
  }
  return out;
}

// Within this difference of their heights above their floors (cm), the ankle and the toe share
// the change that makes the foot rigid; past it, the lower joint holds still.
constexpr double kPivotBlendCm = 1.0;

// Sets the distance from the ankle to the toe of `slots` to `foot_length` at every frame, as the
// skeleton's foot bone has it when the clip is written (the toe is aimed from the ankle): the
// joint nearer its floor holds, the other moves along the foot. A heel rising off a planted toe
// then pivots on the toe instead of dragging it, and the lifts below see the feet as written.
void make_foot_rigid(std::vector<Vec3>* tracked, int frames, int joints, const int slots[2], const Floors& floors,
                     double foot_length) {
  for (int f = 0; f < frames; ++f) {
    Vec3& ankle = (*tracked)[static_cast<size_t>(f) * joints + slots[0]];
    Vec3& toe = (*tracked)[static_cast<size_t>(f) * joints + slots[1]];
    const double distance = length(toe - ankle);
    if (distance < 1e-6) continue;
    const Vec3 along = (toe - ankle) * (1.0 / distance);
    const double excess = distance - foot_length;
    // The ankle's share: 1 where the toe is the lower by kPivotBlendCm, 0 where the ankle is.
    const double ankle_share =
        std::clamp(0.5 + ((ankle.y - floors.ankle) - (toe.y - floors.toe)) / (2 * kPivotBlendCm), 0.0, 1.0);
    ankle += along * (excess * ankle_share);
    toe += along * (-excess * (1.0 - ankle_share));
  }
}

// Lifts each touch cut off beside a stance clear of the floor, so that it is not a step; eased
// over the blend length like a lingering swing's lift, and never into the stance or the frames
// that join it.
void lift_touches_beside(std::vector<Vec3>* tracked, int frames, int joints, const std::vector<ContactSegment>& stances,
                         const int slots[2], const Floors& floors) {
  std::vector<double> lift(static_cast<size_t>(frames), 0.0);
  std::vector<bool> held(static_cast<size_t>(frames), false);
  for (const ContactSegment& stance : stances) {
    for (int f = stance.begin; f < stance.end; ++f) held[f] = true;
    for (const int direction : {-1, 1}) {
      const TouchesBeside t = touches_beside(*tracked, frames, joints, stance, direction, slots, floors);
      for (const int f : t.joined) held[f] = true;
      for (const int f : t.cut_off) lift[f] = std::max(0.0, kSwingClearance - clearance(*tracked, joints, f, slots, floors));
    }
  }
  apply_eased_lift(tracked, frames, joints, lift, slots, [&](int f) { return held[f]; });
}

}  // namespace

SwingProfiles swing_profiles(const std::vector<Vec3>& positions, int frames, const ContactLabels& contacts) {
  const int joints = static_cast<int>(feature_joint_names().size());
  const int feet[2][2] = {{feature_slot("Foot_L"), feature_slot("Toes_L")}, {feature_slot("Foot_R"), feature_slot("Toes_R")}};
  const Floors floors{floor_of(positions, frames, joints, feet[0][0], feet[1][0]),
                      floor_of(positions, frames, joints, feet[0][1], feet[1][1])};
  const auto ground = [&](int f, int slot) {
    const Vec3& p = positions[static_cast<size_t>(f) * joints + slot];
    return Vec3{p.x, 0, p.z};
  };
  SwingProfiles out;
  for (int foot = 0; foot < 2; ++foot) {
    const std::vector<ContactSegment> stances = contact_segments(contacts, foot, frames);
    for (size_t i = 0; i + 1 < stances.size(); ++i) {
      const int lift_off = stances[i].end - 1, touch_down = stances[i + 1].begin;
      if (touch_down - lift_off - 1 < kShortestArchedSwing) continue;
      SwingProfile swing;
      double travelled = 0;
      for (int f = lift_off + 1; f <= touch_down; ++f) {
        travelled += length(ground(f, feet[foot][0]) - ground(f - 1, feet[foot][0]));
        if (f == touch_down) break;
        swing.ankle.push_back(positions[static_cast<size_t>(f) * joints + feet[foot][0]].y - floors.ankle);
        swing.toe.push_back(positions[static_cast<size_t>(f) * joints + feet[foot][1]].y - floors.toe);
        swing.progress.push_back(travelled);
      }
      // A foot that barely moves (a step on the spot) is carried at the smoothstep's pace.
      for (size_t k = 0; k < swing.progress.size(); ++k) {
        const double u = static_cast<double>(k + 1) / (swing.progress.size() + 1);
        swing.progress[k] = travelled > 1.0 ? swing.progress[k] / travelled : u * u * (3 - 2 * u);
      }
      out.push_back(std::move(swing));
    }
  }
  return out;
}

void lock_planted_feet(std::vector<Vec3>* tracked, int frames, const ContactLabels& planted,
                       const std::array<double, 2>& foot_lengths, PlantedLabels labels,
                       const SwingProfiles& content_swings) {
  const int joints = static_cast<int>(feature_joint_names().size());
  const int feet[2][2] = {{feature_slot("Foot_L"), feature_slot("Toes_L")}, {feature_slot("Foot_R"), feature_slot("Toes_R")}};
  const auto at = [&](int f, int slot) -> Vec3& { return (*tracked)[static_cast<size_t>(f) * joints + slot]; };
  double floor = 1e300;
  for (int f = 0; f < frames; ++f) floor = std::min({floor, at(f, feet[0][0]).y, at(f, feet[1][0]).y});
  const Floors floors{floor_of(*tracked, frames, joints, feet[0][0], feet[1][0]),
                      floor_of(*tracked, frames, joints, feet[0][1], feet[1][1])};

  for (int foot = 0; foot < 2; ++foot) {
    const std::vector<PinnedStance> pinned_stances =
        pin_stances(tracked, frames, joints, contact_segments(planted, foot, frames), feet[foot], floors, floor, labels);
    if (labels == PlantedLabels::kEdited) carry_swings(tracked, frames, joints, pinned_stances, feet[foot], floors, content_swings);
    std::vector<ContactSegment> pinned;
    for (const PinnedStance& stance : pinned_stances) pinned.push_back(stance.segment);
    if (foot_lengths[foot] > 0) make_foot_rigid(tracked, frames, joints, feet[foot], floors, foot_lengths[foot]);
    lift_touches_beside(tracked, frames, joints, pinned, feet[foot], floors);
    lift_lingering_swing(tracked, frames, joints, planted, foot, feet[foot], floors);
    if (labels != PlantedLabels::kDecoded) lift_lost_swings(tracked, frames, joints, planted, foot, feet[foot], floors);
  }
}

Vec3 two_bone_knee(const Vec3& hip, const Vec3& ankle, const Vec3& pole, double thigh, double shin) {
  const Vec3 to_ankle = ankle - hip;
  const double reach = length(to_ankle);
  if (reach < 1e-6) return pole;
  const Vec3 along = to_ankle * (1.0 / reach);
  const double d = std::clamp(reach, std::fabs(thigh - shin) + 1e-6, thigh + shin - 1e-6);
  // The knee's distance along the hip-ankle line, and its distance from that line.
  const double a = (thigh * thigh - shin * shin + d * d) / (2 * d);
  const double r = std::sqrt(std::max(0.0, thigh * thigh - a * a));
  Vec3 bend = (pole - hip) - along * dot(pole - hip, along);
  if (length(bend) < 1e-6) bend = cross(along, Vec3{1, 0, 0});
  if (length(bend) < 1e-6) bend = cross(along, Vec3{0, 0, 1});
  return hip + along * a + bend * (r / length(bend));
}

}  // namespace motionstyle
