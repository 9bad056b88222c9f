#include "core/train/style_code_fit.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <nlohmann/json.hpp>

#include "core/train/posture_loss.h"

namespace motionstyle {
namespace {

// Content windows of `split`'s clips (drawn from the training split) paired with a real take of
// each one's content in `style` from `split`, `batch` of them: the rows whose pair exists.
std::pair<WindowBatch, WindowBatch> draw_pairs(const TrainingSet& data, std::mt19937& rng, int style, Split split,
                                               int batch) {
  std::vector<WindowBatch> contents, targets;
  int64_t have = 0;
  for (int attempt = 0; attempt < 64 && have < batch; ++attempt) {
    const WindowBatch content = data.sample(rng, 4 * batch, Split::kTrain, 0.5);
    std::vector<WindowRequest> requests;
    for (int64_t i = 0; i < content.contents.size(0); ++i) {
      requests.push_back({static_cast<int>(content.contents[i].item<int64_t>()), style,
                          content.mirrored[i].item<bool>()});
    }
    auto [target, found] = data.sample_matching(rng, requests, split);
    // Not the style's own windows as contents: the code is to carry the style onto others.
    const torch::Tensor keep =
        torch::nonzero((found > 0) & (content.styles != style)).flatten().slice(0, 0, batch - have);
    if (keep.size(0) == 0) continue;
    const auto pick = [&](const WindowBatch& b) {
      return WindowBatch{b.features.index_select(0, keep), b.hip.index_select(0, keep),
                         b.contacts.index_select(0, keep), b.styles.index_select(0, keep),
                         b.contents.index_select(0, keep), b.mirrored.index_select(0, keep)};
    };
    contents.push_back(pick(content));
    targets.push_back(pick(target));
    have += keep.size(0);
  }
  const auto join = [](const std::vector<WindowBatch>& parts) {
    std::vector<torch::Tensor> f, h, c, s, k, m;
    for (const WindowBatch& b : parts) {
      f.push_back(b.features);
      h.push_back(b.hip);
      c.push_back(b.contacts);
      s.push_back(b.styles);
      k.push_back(b.contents);
      m.push_back(b.mirrored);
    }
    if (f.empty()) return WindowBatch{};
    return WindowBatch{torch::cat(f), torch::cat(h), torch::cat(c), torch::cat(s), torch::cat(k), torch::cat(m)};
  };
  return {join(contents), join(targets)};
}

// The network's performance of `content` with style code `code` [style_dim], as posture
// statistics [B, 2, J, 3]; the hip velocity it decodes is held out of the gradient, as in
// training: posture is the latent's to carry.
torch::Tensor performed_posture(const nn::ModelBundle& models, const PostureMeasure& measure,
                                const WindowBatch& content, const torch::Tensor& code) {
  nn::TransferNet net = models.transfer_net();
  const torch::Tensor h = content.hip;
  nn::TransferCodes codes;
  {
    torch::NoGradGuard no_grad;
    codes.contact_timing = net->encode_contact_timing(torch::sigmoid(models.contact_net()->forward(h)), h);
    codes.trajectory = net->encode_trajectory(h);
  }
  codes.style = code.unsqueeze(0).expand({h.size(0), code.size(0)});
  const nn::TransferOutput out = net->decode(codes, h.size(1));
  return measure.statistics(models.manifold()->decode(out.hip.detach(), out.latent));
}

double loss_of(const nn::ModelBundle& models, const PostureMeasure& measure,
               const std::pair<WindowBatch, WindowBatch>& pairs, const torch::Tensor& code) {
  if (!pairs.first.features.defined()) return std::nan("");
  torch::NoGradGuard no_grad;
  const torch::Tensor found = torch::ones({pairs.first.features.size(0)});
  return posture_loss(performed_posture(models, measure, pairs.first, code), measure.statistics(pairs.second.features),
                      found)
      .item<double>();
}

}  // namespace

Result<StyleCodeFit> fit_style_code(const nn::ModelBundle& models, const TrainingSet& data, const std::string& style,
                                    const StyleCodeFitOptions& options) {
  const auto& labels = data.cache().styles;
  const auto at = std::find(labels.begin(), labels.end(), style);
  if (at == labels.end()) return Status::Error("no style '" + style + "' in the data");
  const int label = static_cast<int>(at - labels.begin());
  nn::TransferNet net = models.transfer_net();
  if (net.is_empty()) return Status::Error("the models have no transfer network");
  const std::vector<std::shared_ptr<torch::nn::Module>> frozen{net.ptr(), models.manifold().ptr(),
                                                                models.contact_net().ptr()};
  for (const auto& module : frozen) {
    module->eval();
    for (auto& p : module->parameters()) p.set_requires_grad(false);
  }
  const PostureMeasure measure(data.feature_stats());
  std::mt19937 rng(options.seed);
  // Fixed pairs to report on: a training draw and the style's validation takes.
  const auto train_pairs = draw_pairs(data, rng, label, Split::kTrain, 4 * options.batch);
  const auto validation_pairs = draw_pairs(data, rng, label, Split::kValidation, 4 * options.batch);
  if (!train_pairs.first.features.defined()) return Status::Error("no training pairs for style '" + style + "'");
  // The start: what the network reads off the style's own takes.
  torch::Tensor code;
  {
    torch::NoGradGuard no_grad;
    code = net->encode_style(train_pairs.second.features).mean(0);
  }
  StyleCodeFit fit;
  fit.style = style;
  fit.train_before = loss_of(models, measure, train_pairs, code);
  fit.validation_before = loss_of(models, measure, validation_pairs, code);
  fit.validation_pairs = validation_pairs.first.features.defined() ? validation_pairs.first.features.size(0) : 0;
  code = code.clone().requires_grad_(true);
  torch::optim::Adam adam({code}, torch::optim::AdamOptions(options.rate));
  for (int step = 0; step < options.steps; ++step) {
    const auto pairs = draw_pairs(data, rng, label, Split::kTrain, options.batch);
    if (!pairs.first.features.defined()) continue;
    const torch::Tensor found = torch::ones({pairs.first.features.size(0)});
    const torch::Tensor loss =
        posture_loss(performed_posture(models, measure, pairs.first, code), measure.statistics(pairs.second.features),
                     found);
    adam.zero_grad();
    loss.backward();
    adam.step();
    if ((step + 1) % 50 == 0) {
      std::fprintf(stderr, "  %s: step %d, posture loss %.4f\n", style.c_str(), step + 1, loss.item<double>());
    }
  }
  const torch::Tensor fitted = code.detach().contiguous();
  fit.train_after = loss_of(models, measure, train_pairs, fitted);
  fit.validation_after = loss_of(models, measure, validation_pairs, fitted);
  fit.code.assign(fitted.data_ptr<float>(), fitted.data_ptr<float>() + fitted.numel());
  return fit;
}

std::string style_code_json(const StyleCodeFit& fit, const StyleCodeFitOptions& options, const std::string& data_hash) {
  nlohmann::json j;
  j["style"] = fit.style;
  j["code"] = fit.code;
  j["fit"] = {{"steps", options.steps}, {"batch", options.batch}, {"rate", options.rate}, {"seed", options.seed},
              {"data_hash", data_hash}};
  j["posture_loss"] = {{"train_before", fit.train_before}, {"train_after", fit.train_after},
                       {"validation_before", fit.validation_before}, {"validation_after", fit.validation_after},
                       {"validation_pairs", fit.validation_pairs}};
  return j.dump(1) + "\n";
}

}  // namespace motionstyle
