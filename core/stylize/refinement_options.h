// How far the engine fits each transfer's posture to its style clip (posture_refinement.h), on
// its own so that the engine's public header needs no libtorch.
#pragma once

namespace motionstyle {

// The server's and the client's default steps: clips of a style the networks never learnt
// close 0.42 of the posture distance to the clip (0.22 without), at about 1.5 s more per 3 s
// clip on one core (docs/EVALUATION.md; 240 steps close 0.43 and read dataset 1's names by
// example better, at twice that). The engine's own default is 0 (off).
constexpr int kDefaultRefineSteps = 120;

struct RefinementOptions {
  int steps = 0;         // Adam steps on the latent; 0 leaves the transfer network's answer.
  // Whether the styles the networks learnt are refined too when named, not only styles given as
  // clips and the bundle's styles by example (named clips of styles the networks never learnt).
  bool named_styles = false;
  double rate = 1.0;     // Adam's rate, in latent units.
  // A joint whose range (mean spread over axes, cm) is r times the other clip's is pulled by
  // exp(-|ln r| / content_ratio_scale): at 1 (ln 2 = 0.69) a doubled range halves the pull.
  double content_ratio_scale = 0.69;
  // And by exp(-d / content_offset_units) where its mean position differs between the clips by
  // d units (posture units, posture_refinement.h) on its farthest axis: a hand raised in one
  // clip only. 0: not.
  double content_offset_units = 0.0;
  // Whether the legs' mean pose is fitted too (their motion about it is held either way):
  // with it, dataset-1 walks as style clips on dataset-2 walks closed 0.38 of the posture
  // distance at 40 steps, without 0.34.
  bool fit_legs = true;
  // Weight of the legs' frame-by-frame motion about their mean pose held to the network's
  // answer, against the posture fit's 1 (both mean absolute differences, in units of how much
  // each statistic varies between styles). The foot lock pins the feet after the fit either
  // way; held harder, the legs also hold back the trunk and arms that share their latent.
  // Dataset 1's thirteen names by their own set's judge (191 answers): 0.53 at 1, 0.57 at 0.6,
  // 0.61 at 0.3, 0.59 at 0.1; but at 0.3 a wave fitted toward angry's wave gives up part of
  // its waving hand's range and comes no nearer that wave than the network's answer (0.31 of
  // the distance closed against 0.32; 0.38 at 0.6), its legs nearer it than at 0.6.
  // docs/EVALUATION.md, sixteenth and seventeenth sessions.
  double leg_hold = 0.6;
  // The fit's strength by the joints' mean pull (same_motion): none at or below
  // other_motion_pull, full at or above same_motion_pull. Clips of one motion (walks by two
  // performers) gave a median of 0.88 on dataset 2, dataset-1 walks on dataset-2 walks 0.76
  // (their styles change the ranges more), clips of any two motions 0.51-0.58. Fitted without
  // this gate, clips of any motion pulled their own pose in: the posture judge's SA over such
  // pairs fell from 0.93 to 0.80; with it, to 0.90.
  double other_motion_pull = 0.5, same_motion_pull = 0.7;
  double latent_weight = 0.0;  // Keeps the latent near its start: weight on mean squared change.
  // A named style by example is fitted toward its take nearest the content's motion and toward
  // the others whose nearness (nearest_takes) is within this of it, weighted by how near: one
  // take per motion is its performer's manner as much as the style's. Dataset 1's thirteen names
  // on 191 held-out contents, by a judge of their own set: 0.49 at 0 (the nearest alone), 0.53
  // at 0.4, 0.48 at 0.8, 0.44 at 1.6 (docs/EVALUATION.md, fifteenth session).
  double take_margin = 0.4;
};

}  // namespace motionstyle
