// The engine's insides, shared by its source files: the networks, the normalisation and the
// bundled styles, and the batched window passes every operation is built from.
#pragma once

#include <torch/torch.h>

#include <functional>
#include <map>

#include "core/nn/model_bundle.h"
#include "core/stylize/foot_lock.h"
#include "core/stylize/prepared_motion.h"
#include "core/stylize/stylizer.h"
#include "core/train/posture_loss.h"

namespace motionstyle {

// The three codes of each window of one motion.
struct WindowCodes {
  torch::Tensor style;           // [W, style_dim]
  torch::Tensor contact_timing;  // [W, C, T/4]
  torch::Tensor trajectory;      // [W, C, T/4]
  torch::Tensor mean_style() const { return style.mean(0); }
};

// One recording of a bundled style: the clip prepared, its windows' codes and its posture
// statistics (Impl::posture_of).
struct StyleTake {
  std::shared_ptr<const PreparedMotion> motion;
  WindowCodes codes;
  torch::Tensor posture;  // [2, J, 3]
};

struct NamedStyle {
  // takes[0] is the style's clip (NAME.bvh), whose length GET /styles gives. A style
  // by example may hold more takes of other motions (NAME/*.bvh): each answer is fitted toward
  // the takes of the content's motion (nearest_takes), since a walk's posture says little of how
  // the style bows.
  std::vector<StyleTake> takes;
  // Whether the networks learnt this style (one of the bundle's labels), or it is named by its
  // clips alone: an example, fitted toward as a style clip is (posture_refinement.h).
  bool learnt = true;
  const StyleTake& clip() const { return takes.front(); }
};

struct Stylizer::Impl {
  std::shared_ptr<const nn::ModelBundle> bundle;
  ModelScaling scaling;
  StylizerOptions options;
  std::map<std::string, NamedStyle> styles;
  std::shared_ptr<const PostureMeasure> posture;
  torch::Tensor posture_units;  // [2, J, 3]: see posture_refinement.h.

  // Per joint and axis, the mean and spread of `motion`'s local positions averaged over its
  // windows (PostureMeasure): [2, J, 3], cm.
  torch::Tensor posture_of(const PreparedMotion& motion) const;
  // How much each of those statistics varies over the windows of the learnt styles' clips,
  // floored at 0.5 cm: the refinement weighs each difference in these units, as a judge that
  // standardises its inputs reads them (a lean of 2 cm counts as much as a hand's 10).
  torch::Tensor style_posture_units() const;

  Result<std::shared_ptr<const PreparedMotion>> prepare(const MotionInput& input) const;

  // Every window of `motion` as a [W, T, dim] tensor: its normalised features or hip velocity.
  torch::Tensor feature_windows(const PreparedMotion& motion) const;
  torch::Tensor hip_windows(const PreparedMotion& motion) const;
  // Every window of all of `motions`, in order: features [N, T, F] and hip [N, T, 4].
  std::pair<torch::Tensor, torch::Tensor> all_windows(const std::vector<const PreparedMotion*>& motions) const;
  // The hip velocity of `source` cut by the windows of `layout` (source at least as long).
  torch::Tensor hip_windows(const PreparedMotion& source, const WindowPlan& layout) const;

  // What a pass's outputs feed. Bf16 precision applies to the passes that only pose the body;
  // a pass whose outputs decide contacts, paths or verdicts (the transfer network's codes and
  // hip velocity, f_delta, the classifier) stays in fp32, so that bf16's rounding cannot flip a
  // contact near its threshold and move a planted foot by centimetres.
  enum class PassKind { kDecides, kPoses };

  // Runs `pass` over rows [begin, end) of `rows` rows, at most max_batch at a time, and
  // concatenates each of its outputs.
  std::vector<torch::Tensor> in_batches(
      int64_t rows, PassKind kind, const std::function<std::vector<torch::Tensor>(int64_t, int64_t)>& pass) const;

  // The codes of every window of each motion, all windows sharing batches.
  std::vector<WindowCodes> encode(const std::vector<const PreparedMotion*>& motions) const;
  // The contact-timing codes of `timing`'s hip velocity looped on its gait cycles (gait_loop.h)
  // to `layout`'s length and cut by its windows: window k of a content takes what the timing
  // clip does over the same frames, and a short clip goes on stepping in phase. [W, C, T/4].
  torch::Tensor looped_timing_codes(const PreparedMotion& timing, const WindowPlan& layout) const;
  // The manifold's latent mean of every window of each motion.
  std::vector<torch::Tensor> encode_latents(const std::vector<const PreparedMotion*>& motions) const;
  // Manifold decoding of [N, T, 4] hip and [N, K, L] latents, batched: [N, T, F].
  torch::Tensor decode_manifold(const torch::Tensor& hip, const torch::Tensor& latent) const;

  // Window outputs ([W, T, F] features, [W, T, 4] hip, normalised) blended over the plan.
  GeneratedMotion blend(const WindowPlan& plan, const torch::Tensor& features, const torch::Tensor& hip) const;
  // Where f_delta of a hip velocity (cm per frame) says each foot touches, per frame.
  ContactLabels planted_feet(const HipVelocity& hip) const;
  // A generated motion on the input's skeleton, with its detected contacts. With
  // `play_backwards` the input is a clip reversed in time (the engine restyles backward walks
  // played forwards) and the answer is that motion played backwards again. The feet are pinned
  // where `planted` (per model frame) says they touch: the contacts the answer must keep (the
  // content's own, or those asked for, as `labels` says); where it is null, where f_delta of
  // the motion's hip velocity says.
  Result<StylizedMotion> finish(const PreparedMotion& input, const GeneratedMotion& motion,
                                bool play_backwards = false, const ContactLabels* planted = nullptr,
                                PlantedLabels labels = PlantedLabels::kKept) const;
};

}  // namespace motionstyle
