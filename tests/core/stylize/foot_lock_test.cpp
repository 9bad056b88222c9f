#include "core/stylize/foot_lock.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/motion/features.h"

namespace motionstyle {
namespace {

int slot_of(const char* joint) {
  const auto& names = feature_joint_names();
  return static_cast<int>(std::find(names.begin(), names.end(), joint) - names.begin());
}

// A left foot that steps with its stance hovering: 3 cm up for the ankle and 4 for the toe
// through frames 10-29, where the floor (both feet's other frames) is at 0 for the toe and
// 8 for the ankle. The right foot stands flat on the floor throughout.
struct Feet {
  static constexpr int kFrames = 40;
  const int joints = static_cast<int>(feature_joint_names().size());
  const int ankle_l = slot_of("Foot_L"), toe_l = slot_of("Toes_L"), ankle_r = slot_of("Foot_R"), toe_r = slot_of("Toes_R");
  std::vector<Vec3> tracked = std::vector<Vec3>(static_cast<size_t>(kFrames) * joints);
  ContactLabels planted = ContactLabels(kFrames, {0, 1});

  Feet() {
    for (int f = 0; f < kFrames; ++f) {
      const bool stance = f >= 10 && f < 30;
      planted[f][0] = stance;
      at(f, ankle_l) = {0.3 * f, stance ? 11.0 : 20.0, 0};
      at(f, toe_l) = {0.3 * f + 15, stance ? 4.0 : 12.0, 0};
      at(f, ankle_r) = {20, 8.0, 0};
      at(f, toe_r) = {35, 0.0, 0};
    }
  }
  Vec3& at(int f, int slot) { return tracked[static_cast<size_t>(f) * joints + slot]; }

  // The left foot comes down early, where it will stand: low and still at frames 7 and 8 (read
  // as touching at 8, its speed measured from 7), up again at 9, before its stance at 10.
  void touch_early() {
    for (int f : {7, 8}) {
      at(f, ankle_l) = {0.3 * 19.5, 9.0, 0};
      at(f, toe_l) = {0.3 * 19.5 + 15, 5.0, 0};
    }
  }
  // The lower of the left foot's two joints, above its floor.
  double left_clearance(int f) { return std::min(at(f, ankle_l).y - 8.0, at(f, toe_l).y); }
};

TEST(FootLock, AHoveringStanceComesDownToItsFloorAndStaysPut) {
  Feet feet;
  lock_planted_feet(&feet.tracked, Feet::kFrames, feet.planted);
  for (int f = 10; f < 30; ++f) {
    // The lower of the two (here the ankle, 3 cm up against the toe's 4) at 1 cm, the foot
    // lowered as a whole so that its pitch is kept; pinned on the ground at the stance's mean.
    EXPECT_NEAR(feet.at(f, feet.ankle_l).y, 9.0, 1e-9) << f;
    EXPECT_NEAR(feet.at(f, feet.toe_l).y, 2.0, 1e-9) << f;
    EXPECT_NEAR(feet.at(f, feet.ankle_l).x, 0.3 * 19.5, 1e-9) << f;
  }
  // The swing away from the stance and its easing is untouched, and so is a foot already down.
  EXPECT_EQ(feet.at(2, feet.ankle_l).y, 20.0);
  EXPECT_EQ(feet.at(35, feet.toe_l).y, 12.0);
  for (int f = 0; f < Feet::kFrames; ++f) EXPECT_EQ(feet.at(f, feet.toe_r).y, 0.0) << f;
  // The easing: a frame before the stance comes down part of the way.
  EXPECT_LT(feet.at(9, feet.ankle_l).y, 20.0);
  EXPECT_GT(feet.at(9, feet.ankle_l).y, 20.0 - 2.0);
}

TEST(FootLock, AStanceHighInTheAirIsLeftAlone) {
  Feet feet;
  for (int f = 10; f < 30; ++f) feet.at(f, feet.ankle_l).y = 8.0 + 10.0;  // 10 cm up: not a stance.
  const std::vector<Vec3> before = feet.tracked;
  lock_planted_feet(&feet.tracked, Feet::kFrames, feet.planted);
  for (int f = 0; f < Feet::kFrames; ++f) {
    EXPECT_EQ(feet.at(f, feet.ankle_l).y, before[static_cast<size_t>(f) * feet.joints + feet.ankle_l].y) << f;
    EXPECT_EQ(feet.at(f, feet.toe_l).y, before[static_cast<size_t>(f) * feet.joints + feet.toe_l].y) << f;
  }
}

TEST(FootLock, ASwingThatLingersLowAndSlowIsLiftedClearAndAFastLowOneIsNot) {
  Feet feet;
  // Frames 33-39 of the left foot's swing: slow and 1 cm above the floors (the ankle at 9, the
  // toe at 1). The right foot sweeps low but fast (2 cm per frame) in the air from frame 20 on.
  for (int f = 33; f < Feet::kFrames; ++f) {
    feet.at(f, feet.ankle_l) = {12.0, 9.0, 0};
    feet.at(f, feet.toe_l) = {27.0, 1.0, 0};
  }
  for (int f = 20; f < Feet::kFrames; ++f) {
    feet.planted[f][1] = 0;
    feet.at(f, feet.ankle_r) = {20.0 + 2.0 * (f - 20), 9.0, 0};
    feet.at(f, feet.toe_r) = {35.0 + 2.0 * (f - 20), 1.0, 0};
  }
  lock_planted_feet(&feet.tracked, Feet::kFrames, feet.planted);
  // From frame 34 (the stance's blend frames end at 32) the left foot is 3.5 cm clear.
  for (int f = 34; f < Feet::kFrames; ++f) {
    EXPECT_NEAR(feet.at(f, feet.toe_l).y, 3.5, 1e-9) << f;
    EXPECT_NEAR(feet.at(f, feet.ankle_l).y, 11.5, 1e-9) << f;
  }
  // Eased in: frame 31, in the stance's blend, rises less than the full 2.5 cm.
  EXPECT_LT(feet.at(31, feet.toe_l).y, 12.0 + 2.5);
  for (int f = 24; f < Feet::kFrames; ++f) EXPECT_EQ(feet.at(f, feet.toe_r).y, 1.0) << f;
}

TEST(FootLock, AnEarlyTouchBesideAStanceIsLiftedSoThatItIsNotAStep) {
  Feet feet;
  feet.touch_early();
  lock_planted_feet(&feet.tracked, Feet::kFrames, feet.planted);
  EXPECT_GE(feet.left_clearance(8), 3.5 - 1e-9);  // Past contact detection's 3 cm.
  // Eased onto its neighbours outside the stance: frame 7 rises part of the way.
  EXPECT_GT(feet.left_clearance(7), 1.0);
  EXPECT_LT(feet.left_clearance(7), 3.5);
  for (int f = 10; f < 30; ++f) {  // The stance as the labels gave it.
    EXPECT_NEAR(feet.at(f, feet.ankle_l).x, 0.3 * 19.5, 1e-9) << f;
    EXPECT_NEAR(feet.left_clearance(f), 1.0, 1e-9) << f;
  }
}

TEST(FootLock, ATouchBesideAStanceWhoseFirstFrameReadsLiftedIsLiftedToo) {
  Feet feet;
  // Frames 8 and 9 still at the stance's height, 2 and 5 cm ahead of where it will stand:
  // eased toward the pin, 9 sits still enough to touch, and the stance's first frame, the
  // pin's last 1.25 cm step, reads as lifted: a touch, a frame in the air, then the stance.
  feet.at(8, feet.ankle_l) = {0.3 * 19.5 + 2, 11.0, 0};
  feet.at(8, feet.toe_l) = {0.3 * 19.5 + 17, 4.0, 0};
  feet.at(9, feet.ankle_l) = {0.3 * 19.5 + 5, 11.0, 0};
  feet.at(9, feet.toe_l) = {0.3 * 19.5 + 20, 4.0, 0};
  lock_planted_feet(&feet.tracked, Feet::kFrames, feet.planted);
  EXPECT_GE(feet.left_clearance(9), 3.5 - 1e-9);
  for (int f = 10; f < 30; ++f) EXPECT_NEAR(feet.left_clearance(f), 1.0, 1e-9) << f;  // The stance as it was.
}

// The clip starts with the left foot's last few frames of a swing, decoded down already: the
// content's touch-down at frame 3 (a foot settling) is kept only if those frames read lifted.
TEST(FootLock, ASwingCutShortByTheClipsStartIsLiftedWhereLabelsAreKept) {
  Feet feet;
  for (int f = 0; f < Feet::kFrames; ++f) {
    feet.planted[f][0] = f >= 3;
    feet.at(f, feet.ankle_l) = {6.0, 9.0, 0};
    feet.at(f, feet.toe_l) = {21.0, 1.0, 0};
  }
  Feet kept = feet, decoded = feet;
  lock_planted_feet(&kept.tracked, Feet::kFrames, kept.planted, {0, 0}, PlantedLabels::kKept);
  for (int f = 0; f < 3; ++f) EXPECT_NEAR(kept.left_clearance(f), 3.5, 1e-9) << f;
  for (int f = 3; f < Feet::kFrames; ++f) EXPECT_NEAR(kept.left_clearance(f), 1.0, 1e-9) << f;
  // f_delta's reading is the network's, not a contact to keep: that foot stays down.
  lock_planted_feet(&decoded.tracked, Feet::kFrames, decoded.planted);
  for (int f = 0; f < 3; ++f) EXPECT_LT(decoded.left_clearance(f), 3.0) << f;
}

TEST(FootLock, AHeelRisingOffAPlantedToePivotsOnTheToeAtTheFootsLength) {
  Feet feet;
  // The toe is the lower joint (3 cm up against the ankle's 4), and over the stance's last
  // four frames the heel rises 2 cm a frame while the toe stays down.
  for (int f = 10; f < 30; ++f) {
    feet.at(f, feet.toe_l).y = 3.0;
    feet.at(f, feet.ankle_l).y = 12.0 + (f >= 26 ? 2.0 * (f - 25) : 0.0);
  }
  const double foot_length = std::hypot(15.0, 9.0);  // The decoded foot's, standing flat.
  lock_planted_feet(&feet.tracked, Feet::kFrames, feet.planted, {foot_length, length(Vec3{15, -8, 0})});
  for (int f = 10; f < 30; ++f) {
    // The toe holds still at the planted clearance, where its pin puts it...
    EXPECT_NEAR(feet.at(f, feet.toe_l).y, 1.0, 1e-9) << f;
    EXPECT_NEAR(feet.at(f, feet.toe_l).x, 0.3 * 19.5 + 15, 1e-9) << f;
  }
  // ...and the heel turns up about it, the foot as long as the skeleton's, at every frame.
  EXPECT_GT(feet.at(29, feet.ankle_l).y, feet.at(25, feet.ankle_l).y + 3.0);
  for (int f = 0; f < Feet::kFrames; ++f) {
    EXPECT_NEAR(length(feet.at(f, feet.toe_l) - feet.at(f, feet.ankle_l)), foot_length, 1e-9) << f;
  }
}

TEST(FootLock, APlantedFootRisesNoFasterThanAPlantedJointMoves) {
  Feet feet;
  // Mid-stance the decoded foot jumps 2 cm up in a frame, its toe from the floor to 2 cm up:
  // lowered to the planted clearance alone, it would still rise a cm in that frame.
  for (int f = 10; f < 30; ++f) {
    feet.at(f, feet.toe_l).y = f < 20 ? 0.0 : 2.0;
    feet.at(f, feet.ankle_l).y = f < 20 ? 10.0 : 12.0;
  }
  lock_planted_feet(&feet.tracked, Feet::kFrames, feet.planted);
  for (int f = 11; f < 30; ++f) {
    EXPECT_LE(feet.at(f, feet.toe_l).y - feet.at(f - 1, feet.toe_l).y, 0.5 + 1e-9) << f;
  }
  EXPECT_NEAR(feet.at(29, feet.toe_l).y, 1.0, 1e-9);  // Caught up by the stance's end.
}

// An edit asks the left foot to stand at frames 0-9 and 30-39 and swing between, where the
// decoded foot (as the decoded legs of a switch often do) stands still on the floor at x = 30.
TEST(FootLock, AnEditedSwingCarriesTheFootFromPinToPinAtTheContentsPaceAndHeight) {
  Feet feet;
  for (int f = 0; f < Feet::kFrames; ++f) {
    const bool stance = f < 10 || f >= 30;
    feet.planted[f][0] = stance;
    feet.at(f, feet.ankle_l) = {f < 10 ? 0.0 : f >= 30 ? 60.0 : 30.0, 8.0, 0};
    feet.at(f, feet.toe_l) = {feet.at(f, feet.ankle_l).x + 15, 0.0, 0};
  }
  // The content's one swing, 20 frames from lift-off to touch-down: ankle and toe rise on arcs
  // 12 and 6 cm high, the foot covering its ground slowly at first.
  SwingProfile swing;
  for (int k = 1; k < 20; ++k) {
    const double u = k / 20.0;
    swing.ankle.push_back(12 * 4 * u * (1 - u));
    swing.toe.push_back(6 * 4 * u * (1 - u));
    swing.progress.push_back(u * u);
  }
  lock_planted_feet(&feet.tracked, Feet::kFrames, feet.planted, {0, 0}, PlantedLabels::kEdited, {swing});
  // Each stance one still foot, at its decoded place.
  for (int f = 1; f < 10; ++f) {
    EXPECT_NEAR(length(feet.at(f, feet.ankle_l) - feet.at(0, feet.ankle_l)), 0.0, 1e-9) << f;
    EXPECT_NEAR(length(feet.at(f, feet.toe_l) - feet.at(0, feet.toe_l)), 0.0, 1e-9) << f;
  }
  EXPECT_NEAR(feet.at(30, feet.ankle_l).x, 60.0, 1e-9);
  EXPECT_NEAR(feet.at(35, feet.ankle_l).x, 60.0, 1e-9);
  // Between, at the content swing's pace (x from 0 to 60 as u squared) and at least its height.
  for (int f = 10; f < 30; ++f) {
    const double u = (f - 9) / 21.0;
    SCOPED_TRACE(f);
    EXPECT_GT(feet.at(f, feet.ankle_l).x, feet.at(f - 1, feet.ankle_l).x - 1e-9);
    EXPECT_NEAR(feet.at(f, feet.ankle_l).x, 60.0 * u * u, 1.5);
    EXPECT_GT(feet.at(f, feet.ankle_l).y - 8.0, 12 * 4 * u * (1 - u) - 1.0);
    EXPECT_GT(feet.at(f, feet.toe_l).y, 6 * 4 * u * (1 - u) - 1.0);
  }
  // Labels of a transfer leave a still decoded foot where it is: no swing is made up.
  Feet kept;
  for (int f = 0; f < Feet::kFrames; ++f) {
    kept.planted[f][0] = f < 10 || f >= 30;
    kept.at(f, kept.ankle_l) = {30.0, 8.0, 0};
    kept.at(f, kept.toe_l) = {45.0, 0.0, 0};
  }
  lock_planted_feet(&kept.tracked, Feet::kFrames, kept.planted, {0, 0}, PlantedLabels::kKept, {swing});
  EXPECT_NEAR(kept.at(20, kept.ankle_l).x, 30.0, 1e-9);
}

// The content's swings: one per run of frames between two stances of a foot, with its heights
// above the floors and its share of the ground covered.
TEST(FootLock, SwingProfilesReadTheContentsOwnSwings) {
  Feet feet;
  ContactLabels contacts(Feet::kFrames, {0, 1});
  for (int f = 0; f < Feet::kFrames; ++f) {
    contacts[f][0] = f < 10 || f >= 30;
    const double u = std::clamp((f - 9) / 21.0, 0.0, 1.0);
    feet.at(f, feet.ankle_l) = {100 * u, 8.0 + 10 * std::sin(M_PI * u), 0};
    feet.at(f, feet.toe_l) = {100 * u + 15, 5 * std::sin(M_PI * u), 0};
  }
  const SwingProfiles swings = swing_profiles(feet.tracked, Feet::kFrames, contacts);
  ASSERT_EQ(swings.size(), 1u);
  ASSERT_EQ(swings[0].progress.size(), 20u);
  EXPECT_NEAR(swings[0].ankle[9], 10 * std::sin(M_PI * 10 / 21.0), 1e-9);
  EXPECT_NEAR(swings[0].toe[9], 5 * std::sin(M_PI * 10 / 21.0), 1e-9);
  EXPECT_NEAR(swings[0].progress[9], 10 / 21.0, 1e-9);
}

}  // namespace
}  // namespace motionstyle
