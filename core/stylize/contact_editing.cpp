// Contact editing (the paper's Eq. 6): find the hip velocity h' that minimises
//   lambda |proj(h') - proj(h)|^2 + |f_delta(h') - c_t|^2 + sigma |h' - h0|^2
// from h' = h0, with f_delta frozen (h0 = h, except around requested footsteps: see
// footstep_start), then decode h' through the manifold with the motion's own
// latent so that the legs follow the new timing.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/motion/resample.h"
#include "core/nn/hip_path.h"
#include "core/stylize/limits.h"
#include "core/stylize/stylizer_impl.h"

namespace motionstyle {
namespace {

constexpr double kLearningRate = 0.05;  // Adam, on the normalised hip velocity.
constexpr int kSwingFrames = 10;       // A footstep's swing before it lands: about 1/3 s.
constexpr int kControlSpacing = 4;      // Frames between the control points of the change to h.

Result<ContactLabels> requested_contacts(const ContactEditRequest& request, const ContactLabels& own) {
  const int frames = request.motion.clip.frames;
  if (request.contacts) {
    if (static_cast<int>(request.contacts->size()) != frames) {
      return Status::Error(ErrorCode::kInvalidArgument, "contacts",
                           "contacts: " + std::to_string(request.contacts->size()) + " frames given for a motion of " +
                               std::to_string(frames));
    }
    return *request.contacts;
  }
  if (request.swap_legs) {
    ContactLabels swapped = own;
    for (auto& c : swapped) std::swap(c[0], c[1]);
    return swapped;
  }
  if (request.footsteps.empty()) {
    return Status::Error(ErrorCode::kInvalidArgument, "contacts", "give contacts, footsteps or swap_legs");
  }
  ContactLabels wanted = own;
  for (size_t i = 0; i < request.footsteps.size(); ++i) {
    const Footstep& step = request.footsteps[i];
    const std::string field = "footsteps[" + std::to_string(i) + "]";
    if (step.foot != 0 && step.foot != 1) {
      return Status::Error(ErrorCode::kInvalidArgument, field + ".foot", field + ": foot must be left or right");
    }
    if (step.start < 0 || step.end < step.start || step.end >= frames) {
      return Status::Error(ErrorCode::kInvalidArgument, field,
                           field + ": start and end must satisfy 0 <= start <= end < " + std::to_string(frames));
    }
    // A step: the foot swings in for the frames before it lands, then stays planted.
    for (int f = std::max(0, step.start - kSwingFrames); f < step.start; ++f) wanted[f][step.foot] = 0;
    for (int f = step.start; f <= step.end; ++f) wanted[f][step.foot] = 1;
  }
  return wanted;
}

torch::Tensor as_tensor(const ContactLabels& labels) {
  torch::Tensor out = torch::empty({1, static_cast<int64_t>(labels.size()), 2});
  auto a = out.accessor<float, 3>();
  for (size_t t = 0; t < labels.size(); ++t) {
    a[0][t][0] = labels[t][0];
    a[0][t][1] = labels[t][1];
  }
  return out;
}

// A starting hip velocity for footsteps: around each requested step, the hip velocity of one of
// the motion's own steps of that foot (the stance run closest in length, with its swing in),
// stretched to fit and blended in over a few frames. Eq. 6 then refines it. Starting from the
// original h, the optimiser finds a nearby h that f_delta reads as a step but the manifold
// does not; a real step's h is one the manifold knows.
std::vector<float> footstep_start(const PreparedMotion& motion, const std::vector<Footstep>& steps) {
  std::vector<float> hip = motion.hip;
  const ContactLabels& own = motion.analysis.contacts;
  const int frames = motion.frames();
  const double to_model = motion.analysis.source_frame_time / kModelFrameTime;
  constexpr int kAfter = 3, kBlend = 3;
  for (const Footstep& step : steps) {
    const int start = static_cast<int>(std::lround(step.start * to_model));
    const int end = std::min(frames - 1, static_cast<int>(std::lround(step.end * to_model)));
    // The donor: a stance run of the same foot with a swing before it.
    int best_a = -1, best_b = -1;
    for (int f = kSwingFrames; f < frames; ++f) {
      if (!own[f][step.foot] || own[f - 1][step.foot]) continue;
      int b = f;
      while (b + 1 < frames && own[b + 1][step.foot]) ++b;
      if (b + kAfter >= frames) continue;
      if (best_a < 0 || std::abs((b - f) - (end - start)) < std::abs((best_b - best_a) - (end - start))) {
        best_a = f;
        best_b = b;
      }
    }
    if (best_a < 0) continue;
    const int donor_first = best_a - kSwingFrames, donor_last = best_b + kAfter;
    const int first = std::max(0, start - kSwingFrames), last = std::min(frames - 1, end + kAfter);
    for (int t = first; t <= last; ++t) {
      const double u = last > first ? static_cast<double>(t - first) / (last - first) : 0.0;
      const double d = donor_first + u * (donor_last - donor_first);
      const int d0 = static_cast<int>(d), d1 = std::min(d0 + 1, frames - 1);
      const double w = std::min({1.0, (t - first + 1.0) / kBlend, (last - t + 1.0) / kBlend});
      for (int c = 0; c < 4; ++c) {
        const double donor = motion.hip[d0 * 4 + c] * (1 - (d - d0)) + motion.hip[d1 * 4 + c] * (d - d0);
        hip[t * 4 + c] = static_cast<float>(w * donor + (1 - w) * motion.hip[t * 4 + c]);
      }
    }
  }
  return hip;
}

double agreement(const ContactLabels& a, const ContactLabels& b) {
  const size_t n = std::min(a.size(), b.size());
  if (n == 0) return 0;
  long same = 0;
  for (size_t f = 0; f < n; ++f) same += (a[f][0] == b[f][0]) + (a[f][1] == b[f][1]);
  return same / (2.0 * n);
}

}  // namespace

Result<ContactEditResult> Stylizer::edit_contacts(const ContactEditRequest& request) const {
  if (request.iterations < 0 || request.iterations > limits::kMaxEditIterations) {
    return Status::Error(ErrorCode::kInvalidArgument, "iterations",
                         "'iterations' must lie in [0, " + std::to_string(limits::kMaxEditIterations) + "]");
  }
  const std::pair<const char*, double> weights[] = {{"lambda", request.lambda}, {"sigma", request.sigma}};
  for (const auto& [name, value] : weights) {
    if (!(value >= 0 && value <= limits::kMaxEditWeight)) {
      std::ostringstream m;
      m << "'" << name << "' must lie in [0, " << limits::kMaxEditWeight << "]";
      return Status::Error(ErrorCode::kInvalidArgument, name, m.str());
    }
  }
  auto prepared = impl_->prepare(request.motion);
  if (!prepared.ok()) return prepared.status().about("motion");
  const PreparedMotion& motion = *prepared.value();
  auto own = detect_clip_contacts(request.motion.clip, request.motion.names, motion.position_scale);
  if (!own.ok()) return own.status();
  auto wanted = requested_contacts(request, own.value());
  if (!wanted.ok()) return wanted.status();

  const int frames = motion.frames();
  const ContactLabels wanted_labels = resample_contacts(wanted.value(), motion.analysis.source_frame_time, kModelFrameTime, frames);
  const torch::Tensor target = as_tensor(wanted_labels);
  const torch::Tensor original = torch::from_blob(const_cast<float*>(motion.hip.data()), {1, frames, 4}).clone();
  std::vector<float> start_values = motion.hip;
  if (!request.contacts) start_values = footstep_start(motion, request.footsteps);
  const torch::Tensor start = torch::from_blob(start_values.data(), {1, frames, 4}).clone();
  const auto& s = impl_->scaling.hip_scale;
  const torch::Tensor scale = torch::tensor(std::vector<float>(s.begin(), s.end())).view({1, 1, 4});
  nn::ContactNet contact_net = impl_->bundle->contact_net();
  // The change to h is smooth: linear between control points kControlSpacing frames apart.
  // Left free per frame, it finds tiny rapid wiggles that fool f_delta but that no real
  // motion has, and the manifold (rightly) does not turn them into steps.
  const int64_t controls = frames / kControlSpacing + 2;
  torch::Tensor change = torch::zeros({1, 4, controls});
  const auto smooth = [&](const torch::Tensor& c) {
    namespace F = torch::nn::functional;
    return F::interpolate(c, F::InterpolateFuncOptions().size(std::vector<int64_t>{frames}).mode(torch::kLinear).align_corners(true))
        .transpose(1, 2);
  };
  torch::Tensor hip = original.clone();
  {
    torch::AutoGradMode grad(true);
    const torch::Tensor original_path = nn::project_hip_path(original * scale) / 10.0;  // In 10 cm.
    change.set_requires_grad(true);
    torch::optim::Adam optimiser({change}, torch::optim::AdamOptions(kLearningRate));
    for (int i = 0; i < request.iterations; ++i) {
      optimiser.zero_grad();
      hip = start + smooth(change);
      const torch::Tensor path = nn::project_hip_path(hip * scale) / 10.0;
      // The contact term as cross-entropy on f_delta's logits rather than the squared error of
      // its probabilities: where the wanted contact is far from the current one the sigmoid is
      // saturated and the squared error has almost no gradient.
      const torch::Tensor loss = request.lambda * (path - original_path).pow(2).mean() +
                                 torch::binary_cross_entropy_with_logits(contact_net->forward(hip), target) +
                                 request.sigma * (hip - start).pow(2).mean();
      loss.backward();
      optimiser.step();
    }
    hip = start + smooth(change);
  }

  torch::InferenceMode inference;
  const torch::Tensor edited = hip.detach().contiguous();
  const std::vector<float> edited_values(edited.data_ptr<float>(), edited.data_ptr<float>() + edited.numel());
  PreparedMotion with_edited_hip = motion;
  with_edited_hip.hip = edited_values;
  const torch::Tensor latents = impl_->encode_latents({&motion})[0];
  const torch::Tensor hip_windows = impl_->hip_windows(with_edited_hip);
  const torch::Tensor features = impl_->decode_manifold(hip_windows, latents);
  // The feet are pinned as asked, not where f_delta of the edited h reads them: the edit moves
  // f_delta most of the way, and a foot pinned by its misses would slide or step unevenly.
  auto result = impl_->finish(motion, impl_->blend(motion.plan, features, hip_windows), false, &wanted_labels,
                              PlantedLabels::kEdited);
  if (!result.ok()) return result.status();

  ContactEditResult out;
  out.requested = wanted.value();
  out.agreement_before = agreement(own.value(), out.requested);
  out.agreement_after = agreement(result.value().contacts, out.requested);
  out.changes = count_contact_changes(result.value().contacts, out.requested,
                                      contact_change_tolerance(motion.analysis.source_frame_time));
  out.motion = std::move(result.value());
  return out;
}

}  // namespace motionstyle
