#include "core/stylize/stylizer_impl.h"

#include <cmath>

#include "core/motion/gait_loop.h"
#include "core/nn/precision.h"

namespace motionstyle {
namespace {

// Below this many windows a pass stays in fp32 even at bf16 precision: casting the weights
// costs more than the faster products save (bench/RESULTS.md: at batch 1 bf16 ran 0.85x).
constexpr int64_t kBf16MinBatch = 4;

torch::Tensor windows_of(const WindowPlan& plan, const std::vector<float>& values, int dimension) {
  torch::Tensor out = torch::empty({plan.count(), plan.window(), dimension});
  float* data = out.data_ptr<float>();
  for (int k = 0; k < plan.count(); ++k) {
    plan.extract(values.data(), dimension, k, data + static_cast<size_t>(k) * plan.window() * dimension);
  }
  return out;
}

std::vector<float> blend_windows(const WindowPlan& plan, const torch::Tensor& windows) {
  const torch::Tensor w = windows.contiguous();
  const int dimension = static_cast<int>(w.size(2));
  std::vector<float> out(static_cast<size_t>(plan.frames()) * dimension, 0.f);
  const float* data = w.data_ptr<float>();
  for (int k = 0; k < plan.count(); ++k) {
    plan.accumulate(data + static_cast<size_t>(k) * plan.window() * dimension, dimension, k, out.data());
  }
  return out;
}

// Rows [offset, offset + windows) of `all` for each motion in turn.
std::vector<torch::Tensor> split_by_motion(const torch::Tensor& all, const std::vector<const PreparedMotion*>& motions) {
  std::vector<torch::Tensor> out;
  int64_t row = 0;
  for (const PreparedMotion* m : motions) {
    out.push_back(all.slice(0, row, row + m->plan.count()));
    row += m->plan.count();
  }
  return out;
}

// Contact detection reads a foot's speed from the frame before, so played backwards a stance
// begins and ends a frame later than played forwards: the same labels, one frame earlier in
// the forward clip, are the stances the reversed answer is read to have.
ContactLabels as_read_backwards(ContactLabels labels) {
  if (labels.size() < 2) return labels;
  labels.erase(labels.begin());
  labels.push_back(labels.back());
  return labels;
}

}  // namespace

std::pair<torch::Tensor, torch::Tensor> Stylizer::Impl::all_windows(
    const std::vector<const PreparedMotion*>& motions) const {
  std::vector<torch::Tensor> features, hips;
  for (const PreparedMotion* m : motions) {
    features.push_back(feature_windows(*m));
    hips.push_back(hip_windows(*m));
  }
  return {torch::cat(features, 0), torch::cat(hips, 0)};
}

Result<std::shared_ptr<const PreparedMotion>> Stylizer::Impl::prepare(const MotionInput& input) const {
  return prepare_motion(input.clip, input.names, scaling, bundle->window(), options.overlap);
}

torch::Tensor Stylizer::Impl::feature_windows(const PreparedMotion& motion) const {
  return windows_of(motion.plan, motion.features, scaling.features->dimension());
}

torch::Tensor Stylizer::Impl::hip_windows(const PreparedMotion& motion) const {
  return windows_of(motion.plan, motion.hip, 4);
}

torch::Tensor Stylizer::Impl::hip_windows(const PreparedMotion& source, const WindowPlan& layout) const {
  return windows_of(layout, source.hip, 4);
}

std::vector<torch::Tensor> Stylizer::Impl::in_batches(
    int64_t rows, PassKind kind, const std::function<std::vector<torch::Tensor>(int64_t, int64_t)>& pass) const {
  const bool bf16_allowed = kind == PassKind::kPoses && options.precision == nn::Precision::kBf16;
  std::vector<std::vector<torch::Tensor>> parts;
  for (int64_t begin = 0; begin < rows; begin += options.max_batch) {
    const int64_t end = std::min(rows, begin + options.max_batch);
    const nn::ScopedBf16Autocast autocast(bf16_allowed && end - begin >= kBf16MinBatch);
    std::vector<torch::Tensor> outputs = pass(begin, end);
    for (torch::Tensor& t : outputs) t = t.to(torch::kFloat32);  // Whatever the precision inside.
    parts.push_back(std::move(outputs));
  }
  std::vector<torch::Tensor> out;
  if (parts.empty()) return out;
  for (size_t i = 0; i < parts[0].size(); ++i) {
    std::vector<torch::Tensor> pieces;
    for (const auto& p : parts) pieces.push_back(p[i]);
    out.push_back(torch::cat(pieces, 0));
  }
  return out;
}

std::vector<WindowCodes> Stylizer::Impl::encode(const std::vector<const PreparedMotion*>& motions) const {
  const auto [all_features, all_hips] = all_windows(motions);
  nn::TransferNet net = bundle->transfer_net();
  nn::ContactNet contact_net = bundle->contact_net();
  const auto codes = in_batches(all_features.size(0), PassKind::kDecides, [&](int64_t begin, int64_t end) {
    const torch::Tensor f = all_features.slice(0, begin, end), h = all_hips.slice(0, begin, end);
    return std::vector<torch::Tensor>{net->encode_style(f),
                                      net->encode_contact_timing(torch::sigmoid(contact_net->forward(h)), h),
                                      net->encode_trajectory(h)};
  });
  const auto style = split_by_motion(codes[0], motions), timing = split_by_motion(codes[1], motions),
             trajectory = split_by_motion(codes[2], motions);
  std::vector<WindowCodes> out;
  for (size_t i = 0; i < motions.size(); ++i) out.push_back({style[i], timing[i], trajectory[i]});
  return out;
}

torch::Tensor Stylizer::Impl::looped_timing_codes(const PreparedMotion& timing, const WindowPlan& layout) const {
  const std::vector<int> source = gait_looped_frames(timing.analysis.contacts, timing.hip, 4, layout.frames());
  std::vector<float> hip(source.size() * 4);
  for (size_t f = 0; f < source.size(); ++f) {
    std::copy_n(timing.hip.data() + static_cast<size_t>(source[f]) * 4, 4, hip.data() + f * 4);
  }
  const torch::Tensor windows = windows_of(layout, hip, 4);
  nn::TransferNet net = bundle->transfer_net();
  nn::ContactNet contact_net = bundle->contact_net();
  return in_batches(windows.size(0), PassKind::kDecides, [&](int64_t begin, int64_t end) {
    const torch::Tensor h = windows.slice(0, begin, end);
    return std::vector<torch::Tensor>{net->encode_contact_timing(torch::sigmoid(contact_net->forward(h)), h)};
  })[0];
}

std::vector<torch::Tensor> Stylizer::Impl::encode_latents(const std::vector<const PreparedMotion*>& motions) const {
  const auto [all_features, all_hips] = all_windows(motions);
  nn::Manifold manifold = bundle->manifold();
  const torch::Tensor latents = in_batches(all_features.size(0), PassKind::kPoses, [&](int64_t begin, int64_t end) {
    return std::vector<torch::Tensor>{
        manifold->encode(all_features.slice(0, begin, end), all_hips.slice(0, begin, end)).mean};
  })[0];
  return split_by_motion(latents, motions);
}

torch::Tensor Stylizer::Impl::posture_of(const PreparedMotion& motion) const {
  return posture->statistics(feature_windows(motion)).mean(0);
}

torch::Tensor Stylizer::Impl::style_posture_units() const {
  std::vector<torch::Tensor> windows;
  // The learnt styles' alone, so that adding styles by example changes no other answer.
  for (const auto& [name, style] : styles) {
    if (style.learnt) windows.push_back(posture->statistics(feature_windows(*style.clip().motion)));
  }
  if (windows.empty()) {
    for (const auto& [name, style] : styles) windows.push_back(posture->statistics(feature_windows(*style.clip().motion)));
  }
  return torch::cat(windows, 0).std(0, /*unbiased=*/false).clamp_min(0.5);
}

torch::Tensor Stylizer::Impl::decode_manifold(const torch::Tensor& hip, const torch::Tensor& latent) const {
  nn::Manifold manifold = bundle->manifold();
  return in_batches(hip.size(0), PassKind::kPoses, [&](int64_t begin, int64_t end) {
    return std::vector<torch::Tensor>{manifold->decode(hip.slice(0, begin, end), latent.slice(0, begin, end))};
  })[0];
}

GeneratedMotion Stylizer::Impl::blend(const WindowPlan& plan, const torch::Tensor& features,
                                      const torch::Tensor& hip) const {
  GeneratedMotion out;
  out.features = blend_windows(plan, features);
  scaling.features->denormalize(out.features.data(), plan.frames());
  out.hip = hip_from_normalised(blend_windows(plan, hip), scaling.hip_scale);
  return out;
}

ContactLabels Stylizer::Impl::planted_feet(const HipVelocity& hip) const {
  std::vector<float> normalised = normalised_hip(hip, scaling.hip_scale);
  const torch::Tensor h = torch::from_blob(normalised.data(), {1, hip.frames(), 4});
  const torch::Tensor down = (bundle->contact_net()->forward(h)[0] > 0).to(torch::kUInt8).contiguous();
  const uint8_t* d = down.data_ptr<uint8_t>();
  ContactLabels out(hip.frames());
  for (int f = 0; f < hip.frames(); ++f) out[f] = {d[2 * f], d[2 * f + 1]};
  // Where H sits on f_delta's threshold for a frame or two (most often where two windows'
  // predictions are blended), the label flickers; a pinned foot would take that step.
  return without_brief_runs(out);
}

Result<StylizedMotion> Stylizer::Impl::finish(const PreparedMotion& input, const GeneratedMotion& motion,
                                              bool play_backwards, const ContactLabels* planted,
                                              PlantedLabels labels) const {
  StylizedMotion out;
  if (options.lock_feet) {
    ContactLabels pinned = planted ? *planted : planted_feet(motion.hip);
    if (play_backwards) pinned = as_read_backwards(std::move(pinned));
    out.clip = reconstruct_clip(input.analysis, motion, input.names, input.position_scale, &pinned, &input.rig,
                                planted ? labels : PlantedLabels::kDecoded);
  } else {
    out.clip = reconstruct_clip(input.analysis, motion, input.names, input.position_scale, nullptr, &input.rig);
  }
  if (play_backwards) out.clip = time_reversed(out.clip);
  // A clip within the input limits always decodes to finite values; should one ever not, the
  // caller gets an error rather than a file full of NaN.
  for (double v : out.clip.values) {
    if (!std::isfinite(v)) return Status::Error(ErrorCode::kInternal, "", "the model produced non-finite values");
  }
  auto contacts = detect_clip_contacts(out.clip, input.names, input.position_scale);
  if (!contacts.ok()) return contacts.status();
  out.contacts = std::move(contacts.value());
  return out;
}

}  // namespace motionstyle
