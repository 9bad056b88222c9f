// Training the transfer network against the frozen manifold decoder and contact net, with the
// paper's losses (Eq. 1-5): L = L_rec + 0.5 L_cyc + 0.5 L_tj + 0.5 L_ctt, alpha_tj = 0.2, plus
// optional terms weighted by TransferLossWeights.
#pragma once

#include <memory>

#include "core/nn/model_bundle.h"
#include "core/nn/transfer_net.h"
#include "core/train/trainer.h"

namespace motionstyle {

struct TransferLossWeights {
  // L_ctt's weight: f_delta(H) against f_delta of the timing source's h (the paper's 0.5).
  double timing = 0.5;
  // L_ctt as binary cross-entropy of f_delta(H)'s logits against the timing source's contacts
  // (f_delta's own verdict on its h, thresholded at 0.5) instead of the squared difference of
  // the probabilities: the squared difference lets H sit near the threshold, where the output's
  // contacts flicker into extra touch-downs.
  bool timing_cross_entropy = false;
  // > 0 adds the paper's L_style (Eq. 4) with this weight; the paper's tables leave it out.
  double style = 0.0;
  // > 0 adds the frozen style classifier's cross-entropy on the output (decoded as the posture
  // loss decodes it) against the style clip's label: a target for every pair, where the posture
  // loss has one only where the data holds the content in the target style.
  double classifier = 0.0;
  // > 0 adds a loss on style mixes, as the engine makes them (a weighted mean of two style
  // codes, weights drawn uniformly): the frozen classifier's cross-entropy on the mix's output
  // against the two labels in those weights. Without it, a classifier loss on single styles
  // teaches every code to commit to one class, and a 50/50 mix reads as one of its two.
  double mix = 0.0;
  // > 0 adds the posture loss on style mixes: the content in a w / 1 - w mix of two style
  // clips' codes (weights drawn per pair, both clips drawn as paired_style draws) against the
  // same mixture of the posture statistics of two real performances of the content, one in each
  // clip's style, where the data holds both. The data says what a mix looks like; a classifier
  // of pure styles reads most mixes as a third style.
  double mix_posture = 0.0;
  // > 0 adds the supervised posture loss: the output of (content c in style s1, style clip of
  // style s2) against a real window of c performed in s2 (the data is a grid of contents x
  // styles), compared by posture statistics (core/train/posture_loss.h).
  double posture = 0.0;
  // The share of pairs whose style clip is of a style the content was taken in, so that the
  // posture loss has a target: on two capture sets, most pairs of one set's content and the
  // other's style have none (dataset 2's waves were never taken in dataset 1's styles).
  double paired_style = 0.0;
  // The posture loss is the squared difference of each statistic in units of its spread between
  // performances of one content and style (within_group_spread; a Gaussian's log-likelihood, as
  // a classifier of style would weigh it), not the mean absolute difference in cm. L1 pushes every
  // statistic equally, so it leaves the few large errors (a hand's range) for last.
  bool posture_gaussian = false;
  // How much the spreads' differences count against the means' in the L1 posture loss: styles
  // differ in range of motion (a hand's swing) as much as in mean pose, and the outputs' range
  // falls short of the real clips' for most styles (docs/EVALUATION.md).
  double posture_spread = 1.0;
  // The hip's height (H's vertical channel) is the style's: the posture loss reaches it (the
  // ground channels stay detached), and H is pulled toward the content's h on the ground
  // channels only. The path and the contact timing keep their own losses.
  bool bounce_from_style = false;
  // The hip's sway and twist are the style's too: the posture loss reaches H's sideways and
  // yaw-rate channels, and on those H is held to the content's h by their slow part only (the
  // split the engine's path correction makes, core/stylize/path_correction.h), which keeps the
  // path. The manifold poses active's trunk and arms from them: decoded with the style clip's
  // sway and twist (their fast part) over the content's path, active transfers read as active
  // by posture 0.80 of the time, against 0.51 with the network's H (docs/EVALUATION.md).
  bool sway_from_style = false;
  // > 0: on the steps whose contact timing is the style clip's, H's vertical channel is held to
  // that clip's h with this weight. The hip's bounce marks the steps, so this supervises the
  // timing directly where f_delta alone lets touch-downs flicker.
  double timing_bounce = 0.0;
  // That hold only on the pairs where the content and the style clip both move
  // (pairs_that_both_move): where one stands, the style clip's bounce marks steps the content's
  // path cannot take, or none where it must.
  bool timing_bounce_moving_only = false;
  // On those steps the posture loss does not reach H (decoded from it detached): the hip's
  // bounce, sway and twist there keep the timing clip's steps, which the posture of a content
  // that stands (a wave, in the style) would flatten.
  bool timing_owns_rhythm = false;
  // > 0: on those steps, the fast part of H's sideways and yaw-rate channels (the stride's sway
  // and twist, what slow_part leaves) is held to that clip's with this weight, on the same pairs
  // as the bounce. With sway_from_style the posture loss moves them too, and on a content that
  // stands it pulls them toward standing still, where the requested steps need them.
  double timing_sway = 0.0;
  // > 0: on those steps, the ground speed's profile within the window (speed over its window
  // mean) is held to the style clip's, for pairs where both move. The path loss keeps the
  // integral; the profile is how the style paces a stride.
  double stride_speed = 0.0;
  // > 0 adds the planted-foot loss (core/train/foot_contact_loss.h) on the same decoded output:
  // feet still wherever f_delta(H) says they touch.
  double foot = 0.0;
};

// `frozen` supplies the manifold decoder, f_delta and (for evaluation) the style classifier.
std::unique_ptr<ModelTrainer> make_transfer_net_trainer(const nn::TransferNetOptions& options,
                                                        std::shared_ptr<const nn::ModelBundle> frozen,
                                                        const TransferLossWeights& weights = {});

}  // namespace motionstyle
