#include "core/stylize/stylizer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <thread>

#include "core/metrics/contact_metrics.h"
#include "core/motion/bvh.h"
#include "core/motion/loop.h"
#include "core/motion/message_text.h"
#include "core/motion/resample.h"
#include "core/stylize/limits.h"
#include "core/stylize/path_correction.h"
#include "core/stylize/posture_refinement.h"
#include "core/stylize/style_code_file.h"
#include "core/stylize/stylizer_impl.h"

namespace motionstyle {
namespace {

// work(i) for every i in [0, n), shared between this thread and one other.
template <typename Work>
void run_on_two_threads(size_t n, const Work& work) {
  std::thread other([&] {
    for (size_t i = 1; i < n; i += 2) work(i);
  });
  for (size_t i = 0; i < n; i += 2) work(i);
  other.join();
}

// One output of the transfer network's pipeline: which content, which codes to mix toward,
// which hip to decode with.
struct TransferJob {
  const PreparedMotion* content;
  const WindowCodes* content_codes;
  torch::Tensor target_style;         // [style_dim]
  const WindowCodes* timing_target;
  // The clip timing_target was encoded from: the content's windows take its contact timing over
  // the same frames, the clip looped on its strides where it is shorter (looped_timing_codes;
  // a run's windows, and those of a clip of the content's length, are taken in turn, is_run).
  const PreparedMotion* timing_motion;
  const WindowCodes* trajectory_target;
  const PreparedMotion* trajectory_motion;  // The clip trajectory_target was encoded from.
  const PreparedMotion* hip_from;     // Replaces the predicted hip when set.
  StyleFactors factors;
  double speed_scale;
  // The refinement toward the style clip: the target posture statistics ([2, J, 3],
  // PostureMeasure, over the windows; undefined: the network's answer as it is), the per-joint
  // pull ([J], style_pull) and the share of the way the fit goes (style factor x same_motion).
  torch::Tensor style_posture, fit_pull;
  double fit_share = 0;
};

// Whether a clip runs: both feet up on kRunFlightFraction of its frames or more (as the
// evaluation reads a run). A run's timing looped on its strides (looped_timing_codes) broke more of the stances
// of a walk it timed than its windows taken in turn (14 of 94 touch-downs against 4 of 87 in
// Transfer.EachStepIsOneStanceInTheWrittenClip): a run's stances are 4-5 frames, and at a walk's
// hip speed the foot lock holds them less well. Runs keep their windows taken in turn.
bool is_run(const ContactLabels& contacts) {
  return flight_fraction(without_brief_runs(contacts)) >= kRunFlightFraction;
}

torch::Tensor cyclic_rows(const torch::Tensor& rows, int64_t count) {
  return rows.index_select(0, torch::arange(count, torch::kInt64).remainder(rows.size(0)));
}

Status check_factors(const StyleFactors& f, double speed_scale) {
  const std::pair<const char*, double> factors[] = {{"style", f.style}, {"contact", f.contact}, {"trajectory", f.trajectory}};
  for (const auto& [name, v] : factors) {
    if (!(v >= 0.0 && v <= 1.0)) {
      return Status::Error(ErrorCode::kInvalidArgument, std::string("factors.") + name,
                           std::string("'factors.") + name + "' must lie in [0, 1]");
    }
  }
  if (!(speed_scale >= limits::kMinSpeedScale && speed_scale <= limits::kMaxSpeedScale)) {
    std::ostringstream m;
    m << "'speed_scale' must lie in [" << limits::kMinSpeedScale << ", " << limits::kMaxSpeedScale << "]";
    return Status::Error(ErrorCode::kInvalidArgument, "speed_scale", m.str());
  }
  return Status::Ok();
}

Status unknown_style(const Stylizer::Impl& impl, const std::string& name, const std::string& field) {
  std::string names;
  for (const auto& [known, style] : impl.styles) names += (names.empty() ? "" : ", ") + known;
  return Status::Error(ErrorCode::kUnknownStyle, field,
                       "unknown style name '" + quoted_prefix(name) + "' (the model's styles: " + names + ")");
}

// One entry of a target style, resolved: a bundled style or a prepared clip, with its weight
// normalised over the mix (a plain clip or name is one entry of weight 1).
struct ResolvedStyle {
  const NamedStyle* named = nullptr;
  // The named style's takes its answer is fitted toward, with weights summing to 1, the nearest
  // the content first (nearest_takes): that one gives the codes, timing and path.
  std::vector<std::pair<const StyleTake*, double>> fitted_takes;
  std::shared_ptr<const PreparedMotion> clip;  // Set when `named` is null.
  double weight = 1.0;
  const StyleTake& nearest_take() const { return *fitted_takes.front().first; }
  const PreparedMotion& motion() const { return named ? *nearest_take().motion : *clip; }
};

// The mean hip velocity of `motion` in its facing frame, cm per frame at 30 fps: x sideways,
// z forwards.
Vec3 mean_hip_velocity(const PreparedMotion& motion) {
  Vec3 mean;
  for (const Vec3& v : motion.analysis.hip.velocity) mean = mean + v;
  return mean * (1.0 / std::max<size_t>(1, motion.analysis.hip.velocity.size()));
}

// How unlike two motions' travel is: the difference of their mean hip velocities over their
// mean speed (plus 1 cm per frame, so that two motions in place are alike): 0 for the same
// travel; from a held-out normal walk, 0.75 to dataset 1's angry run and 1.25 to its bow.
double travel_difference(const Vec3& a, const Vec3& b) {
  const Vec3 d = a - b;
  return std::sqrt(d.x * d.x + d.z * d.z) /
         (1.0 + 0.5 * (std::sqrt(a.x * a.x + a.z * a.z) + std::sqrt(b.x * b.x + b.z * b.z)));
}

// The takes of `style` whose motion is most like `content`'s, so that a bow is fitted toward
// the style's bow and a run toward its run: the same travel (its mean hip velocity: a walk, a
// side-step, a run, standing), then the largest mean pull of the joints (style_pull, the
// measure by which the fit is gated: arms waving as the content's do). The nearest first, then
// those within `margin` of its score, weighted by how near (weights summing to 1); the first
// take alone where there is one, or no content.
std::vector<std::pair<const StyleTake*, double>> nearest_takes(const Stylizer::Impl& impl, const NamedStyle& style,
                                                              const PreparedMotion* content, double margin) {
  if (style.takes.size() == 1 || !content) return {{&style.clip(), 1.0}};
  const torch::Tensor posture = impl.posture_of(*content);
  const Vec3 travel = mean_hip_velocity(*content);
  std::vector<std::pair<const StyleTake*, double>> scored;
  for (const StyleTake& take : style.takes) {
    const double pull = style_pull(posture, take.posture, impl.posture_units, impl.options.refinement).mean().item<double>();
    scored.push_back({&take, pull - travel_difference(travel, mean_hip_velocity(*take.motion))});
  }
  std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  const double best = scored.front().second;
  std::vector<std::pair<const StyleTake*, double>> out{{scored.front().first, 1.0}};
  if (margin <= 0) return out;
  out.front().second = margin;
  double sum = margin;
  for (size_t i = 1; i < scored.size() && scored[i].second > best - margin; ++i) {
    out.push_back({scored[i].first, scored[i].second - best + margin});
    sum += out.back().second;
  }
  for (auto& [take, weight] : out) weight /= sum;
  return out;
}

// The entries of the target `source` at `field` ("style", "target"): clips prepared, names
// looked up (each answered from its take nearest `content`'s motion), a mix's weights checked
// and normalised. Errors name the field (`field`, `field`.name, `field`.mix[i],
// `field`.mix[i].name, `field`.mix[i].weight).
Result<std::vector<ResolvedStyle>> resolve_style(const Stylizer::Impl& impl, const StyleSource& source,
                                                 const std::string& field, const PreparedMotion* content) {
  const auto resolve = [&](const std::optional<MotionInput>& clip, const std::string& name, const std::string& at,
                           ResolvedStyle* out) {
    if (clip) {
      auto motion = impl.prepare(*clip);
      if (!motion.ok()) return motion.status().about(at);
      out->clip = motion.value();
      return Status::Ok();
    }
    auto it = impl.styles.find(name);
    if (it == impl.styles.end()) return unknown_style(impl, name, at + ".name");
    out->named = &it->second;
    out->fitted_takes = nearest_takes(impl, it->second, content, impl.options.refinement.take_margin);
    return Status::Ok();
  };
  std::vector<ResolvedStyle> out(1);
  if (source.mix.empty()) {
    if (Status s = resolve(source.clip, source.name, field, &out[0]); !s.ok()) return s;
    return out;
  }
  std::vector<double> weights;
  for (const WeightedStyle& entry : source.mix) weights.push_back(entry.weight);
  if (Status s = check_style_weights(weights, field); !s.ok()) return s;
  double sum = 0;
  for (double w : weights) sum += w;
  out.resize(source.mix.size());
  for (size_t i = 0; i < source.mix.size(); ++i) {
    const WeightedStyle& entry = source.mix[i];
    const std::string at = field + ".mix[" + std::to_string(i) + "]";
    if (Status s = resolve(entry.clip, entry.name, at, &out[i]); !s.ok()) return s;
    out[i].weight = entry.weight / sum;
  }
  return out;
}

// The entry whose contact timing and trajectory a target gives: the one of the largest weight,
// the first of equal ones.
const ResolvedStyle& leading_style(const std::vector<ResolvedStyle>& styles) {
  size_t lead = 0;
  for (size_t i = 1; i < styles.size(); ++i) {
    if (styles[i].weight > styles[lead].weight) lead = i;
  }
  return styles[lead];
}

// The target's style code [style_dim]: the mean over its windows of an entry's, or the weighted
// mean of a mix's entries' ones. One entry's is its own, untouched by any weight.
template <typename CodesOf>
torch::Tensor target_style_code(const std::vector<ResolvedStyle>& styles, const CodesOf& codes_of) {
  torch::Tensor code = codes_of(styles[0]).mean_style();
  if (styles.size() == 1) return code;
  code = code * styles[0].weight;
  for (size_t i = 1; i < styles.size(); ++i) code.add_(codes_of(styles[i]).mean_style(), styles[i].weight);
  return code;
}

// Slower backwards than this (cm per frame at 30 fps: 15 cm/s), or sideways more than
// backwards, a clip is not a backward walk.
constexpr double kBackwardSpeed = 0.5;

bool walks_backward(const PreparedMotion& motion) {
  const Vec3 mean = mean_hip_velocity(motion);
  return mean.z < -kBackwardSpeed && -mean.z > std::fabs(mean.x);
}

Status check_hip_source(const PreparedMotion& motion, const PreparedMotion& hip_from) {
  if (hip_from.frames() < motion.frames()) {
    return Status::Error(ErrorCode::kUnusableMotion, "hip_from",
                         "hip_from is shorter than the motion (" + std::to_string(hip_from.frames()) + " against " +
                             std::to_string(motion.frames()) + " frames at 30 fps)");
  }
  return Status::Ok();
}

// One file of a bundled style: `style` indexes the style clips (NAME.bvh).
struct TakeFile {
  size_t style;
  std::filesystem::path path;
};

// Every take of every style clip in `files`: NAME.bvh first, then, for a style by example (not
// `learnt`), NAME/*.bvh in name order. A learnt style is answered from its clip alone: the
// networks read it.
template <typename Learnt>
std::vector<TakeFile> take_files(const std::vector<std::filesystem::path>& files, const Learnt& learnt) {
  std::vector<TakeFile> takes;
  for (size_t i = 0; i < files.size(); ++i) {
    takes.push_back({i, files[i]});
    if (learnt(i)) continue;
    std::vector<std::filesystem::path> more;
    std::error_code error;  // No folder: no more takes.
    for (const auto& entry : std::filesystem::directory_iterator(files[i].parent_path() / files[i].stem(), error)) {
      if (entry.path().extension() == ".bvh") more.push_back(entry.path());
    }
    std::sort(more.begin(), more.end());
    for (auto& path : more) takes.push_back({i, std::move(path)});
  }
  return takes;
}

}  // namespace

Stylizer::Stylizer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Stylizer::~Stylizer() = default;

Result<std::shared_ptr<const Stylizer>> Stylizer::Load(const std::string& model_directory,
                                                       const StylizerOptions& options) {
  auto bundle = nn::ModelBundle::Load(model_directory);
  if (!bundle.ok()) return bundle.status();
  if (bundle.value()->transfer_net().is_empty()) {
    return Status::Error(model_directory + " has no transfer_net.ckpt");
  }
  auto impl = std::make_unique<Impl>();
  impl->bundle = bundle.value();
  impl->options = options;
  impl->options.max_batch = std::max(1, options.max_batch);
  impl->options.precision = nn::resolve_precision(options.precision);
  impl->scaling.features = &impl->bundle->feature_stats();
  impl->scaling.hip_scale = impl->bundle->hip_scale();
  impl->posture = std::make_shared<const PostureMeasure>(impl->bundle->feature_stats());
  // Gradients are never taken of the weights (contact editing differentiates with respect to
  // the hip velocity only), and nothing may be written to them from several threads.
  const std::vector<std::shared_ptr<torch::nn::Module>> modules{
      impl->bundle->contact_net().ptr(), impl->bundle->manifold().ptr(), impl->bundle->transfer_net().ptr(),
      impl->bundle->style_classifier().ptr()};
  for (const auto& module : modules) {
    for (auto& p : module->parameters()) p.set_requires_grad(false);
  }

  // The style clips: recordings of the training skeleton, so they also fix its size.
  const std::filesystem::path style_dir = std::filesystem::path(model_directory) / "styles";
  std::vector<std::filesystem::path> files;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(style_dir, error)) {
    if (entry.path().extension() == ".bvh") files.push_back(entry.path());
  }
  if (files.empty()) return Status::Error(style_dir.string() + " holds no style clips (*.bvh)");
  std::sort(files.begin(), files.end());
  const auto& labels = impl->bundle->styles();
  const auto learnt = [&](size_t style) {
    return std::count(labels.begin(), labels.end(), files[style].stem().string()) > 0;
  };
  const std::vector<TakeFile> takes = take_files(files, learnt);
  // Read, prepared and encoded two at a time: a server's start-up waits on this.
  std::vector<std::optional<Clip>> clips(takes.size());
  std::vector<std::optional<StyleTake>> prepared(takes.size());
  std::vector<Status> errors(takes.size(), Status::Ok());
  run_on_two_threads(takes.size(), [&](size_t i) {
    auto clip = read_bvh_file(takes[i].path.string());
    if (!clip.ok()) errors[i] = Status::Error(takes[i].path.string() + ": " + clip.message());
    else clips[i] = std::move(clip).value();
  });
  for (const Status& error : errors) {
    if (!error.ok()) return error;
  }
  // The model skeleton is the first style label's clip (the first file where none is named so):
  // the same whichever other styles' clips are added.
  size_t reference = 0;
  for (size_t i = 0; i < takes.size(); ++i) {
    if (!labels.empty() && takes[i].path == files[takes[i].style] && files[takes[i].style].stem().string() == labels.front()) {
      reference = i;
    }
  }
  const std::string reference_path = takes[reference].path.string();
  auto proportions = rig_proportions(*clips[reference]->skeleton);
  if (!proportions.ok()) return Status::Error(reference_path + ": " + proportions.message());
  impl->scaling.proportions = std::make_shared<const RigProportions>(std::move(proportions).value());
  auto rest_pose = model_rest_pose(*clips[reference]);
  if (!rest_pose.ok()) return Status::Error(reference_path + ": " + rest_pose.message());
  impl->scaling.rest_pose = std::make_shared<const ModelRestPose>(std::move(rest_pose).value());
  run_on_two_threads(takes.size(), [&](size_t i) {
    torch::InferenceMode inference;
    const std::string path = takes[i].path.string();
    try {
      auto motion = impl->prepare({*clips[i], {}});
      if (!motion.ok()) {
        errors[i] = Status::Error(path + ": " + motion.message());
        return;
      }
      StyleTake take{motion.value(), impl->encode({motion.value().get()})[0], impl->posture_of(*motion.value())};
      // A style by example may come with a fitted code (style_code_file.h), every take's window's.
      auto code = read_style_code(files[takes[i].style].string(), take.codes.style.size(1));
      if (!code.ok()) errors[i] = code.status();
      else if (code.value()) take.codes.style = torch::tensor(*code.value()).unsqueeze(0).expand_as(take.codes.style).contiguous();
      prepared[i] = std::move(take);
    } catch (const std::exception& e) {  // Not to escape the other thread; libtorch's first line.
      const std::string what = e.what();
      errors[i] = Status::Error(path + ": " + what.substr(0, what.find('\n')));
    }
  });
  for (size_t i = 0; i < takes.size(); ++i) {
    if (!errors[i].ok()) return errors[i];
    const std::string name = files[takes[i].style].stem().string();
    NamedStyle& style = impl->styles[name];
    style.learnt = learnt(takes[i].style);
    style.takes.push_back(std::move(*prepared[i]));
  }
  impl->posture_units = impl->style_posture_units();
  return std::shared_ptr<const Stylizer>(new Stylizer(std::move(impl)));
}

std::vector<std::string> Stylizer::style_names() const {
  std::vector<std::string> names;
  for (const auto& [name, style] : impl_->styles) names.push_back(name);
  return names;
}
double Stylizer::style_seconds(const std::string& name) const {
  auto it = impl_->styles.find(name);
  return it == impl_->styles.end() ? 0.0 : it->second.clip().motion->frames() * kModelFrameTime;
}
bool Stylizer::style_learnt(const std::string& name) const {
  auto it = impl_->styles.find(name);
  return it != impl_->styles.end() && it->second.learnt;
}

std::vector<ModelDescription> Stylizer::models() const {
  std::vector<ModelDescription> out;
  for (const nn::CheckpointInfo& info : impl_->bundle->infos()) {
    out.push_back({info.tag, static_cast<long>(info.steps), info.data_hash, info.hyper_parameters, info.training});
  }
  return out;
}

const std::vector<std::string>& Stylizer::style_labels() const { return impl_->bundle->styles(); }

const ModelRestPose& Stylizer::rest_pose() const { return *impl_->scaling.rest_pose; }
int Stylizer::window() const { return impl_->bundle->window(); }
int Stylizer::windows_for(int frames) const {
  return WindowPlan(frames, impl_->bundle->window(), impl_->options.overlap).count();
}
const StylizerOptions& Stylizer::options() const { return impl_->options; }

namespace {

// The contacts an answer keeps: the content's own where its contact timing and its path are
// asked for whole (contact and trajectory factors 0, the defaults) and its hip velocity is its
// own; else null (the timing is the model's, read off the hip velocity it made). The content's
// are the detector's, which f_delta(H) only approximates: on motions unlike the training data
// (fighting, gestures) or another rig's capture it misses steps the content takes. On another
// clip's path the content's steps would land off it.
const ContactLabels* kept_contacts(const PreparedMotion& content, const StyleFactors& factors, bool hip_from_another) {
  return factors.contact == 0 && factors.trajectory == 0 && !hip_from_another ? &content.analysis.contacts : nullptr;
}

// A content restyled as a loop: its cycle played over, long enough for the model's windows
// to see the middle cycle whole with a cycle on each side; that cycle is the answer.
struct RepeatedLoop {
  MotionInput input;  // The cycle played `cycles` times over.
  LoopCycle cycle;
  int cycles = 0;
};

// Played over to this length at least.
constexpr double kLoopPlayedSeconds = 6.0;

std::optional<RepeatedLoop> as_loop(const TransferRequest& request) {
  const MotionInput& content = request.content;
  const double seconds = content.clip.frames * content.clip.frame_time;
  const bool auto_length = seconds >= kShortestLoopSeconds && seconds < kLoopBelowSeconds;
  if (content.loop == LoopMode::kNotLoop || (content.loop == LoopMode::kAuto && !auto_length) ||
      request.hip_from || request.trajectory) {
    return std::nullopt;
  }
  auto cycle = find_loop(content.clip, content.names, content.loop == LoopMode::kLoop);
  if (!cycle) return std::nullopt;
  const double cycle_seconds = cycle->frames * content.clip.frame_time;
  const int cycles = std::max(3, static_cast<int>(std::ceil(kLoopPlayedSeconds / cycle_seconds)));
  return RepeatedLoop{{repeat_loop(content.clip, *cycle, cycles), content.names, LoopMode::kNotLoop}, *cycle, cycles};
}

// The middle cycle of a loop's answer, with its contacts, joined to loop without a seam.
StylizedMotion one_cycle(const RepeatedLoop& loop, StylizedMotion answer) {
  const int index = loop.cycles / 2;
  const Clip cut = cut_cycle(answer.clip, loop.cycle, index);
  const int first = index * loop.cycle.frames;
  ContactLabels contacts(answer.contacts.begin() + first, answer.contacts.begin() + first + cut.frames);
  answer.clip = cut;
  answer.contacts = std::move(contacts);
  return answer;
}

// The hip velocity whose path a job asks for, cut by the content's windows: the content's at
// trajectory 0, the trajectory clip's (window k taking window k mod W) at 1, mixed between.
torch::Tensor requested_hip(const Stylizer::Impl& impl, const TransferJob& job) {
  const torch::Tensor own = impl.hip_windows(*job.content);
  if (job.factors.trajectory == 0 || !job.trajectory_motion) return own;
  const torch::Tensor other = cyclic_rows(impl.hip_windows(*job.trajectory_motion), own.size(0));
  return torch::lerp(own, other, job.factors.trajectory).contiguous();
}

// Whether a transfer toward `styles` is refined: by the engine's options, where a style is
// given by a clip or named by one (a style the networks never learnt), or learnt names too
// where asked.
bool refines(const Stylizer::Impl& impl, const std::vector<ResolvedStyle>& styles) {
  const RefinementOptions& o = impl.options.refinement;
  if (o.steps <= 0) return false;
  return o.named_styles || std::any_of(styles.begin(), styles.end(), [](const ResolvedStyle& s) {
           return !s.named || !s.named->learnt;
         });
}

using CodesOf = std::function<const WindowCodes&(const ResolvedStyle&)>;

// One clip a transfer's posture is fitted toward, weighted within its target, with its posture
// statistics (Impl::posture_of).
struct FitExample {
  const PreparedMotion* motion;
  const WindowCodes* codes;
  torch::Tensor posture;
  double weight;
};

// What a job whose target is `entries` is fitted toward: each clip itself, and each named
// style's fitted takes (their postures read once, at load).
std::vector<FitExample> fit_examples(const Stylizer::Impl& impl, const std::vector<ResolvedStyle>& entries,
                                     const CodesOf& codes_of) {
  std::vector<FitExample> out;
  for (const ResolvedStyle& entry : entries) {
    if (!entry.named) {
      out.push_back({&entry.motion(), &codes_of(entry), impl.posture_of(entry.motion()), entry.weight});
      continue;
    }
    for (const auto& [take, weight] : entry.fitted_takes) {
      out.push_back({take->motion.get(), &take->codes, take->posture, weight * entry.weight});
    }
  }
  return out;
}

std::vector<GeneratedMotion> run_transfer_jobs(const Stylizer::Impl& impl, const std::vector<TransferJob>& jobs,
                                               std::vector<torch::Tensor>* postures = nullptr);

// The postures each job in `refined` is fitted toward (posture_refinement.h): the content's
// plus, per style entry (weighted), what that style does to the entry's own motion: the clip's
// posture less the network's rendering of the clip in the content's style. A clip of another
// motion (a wave as the style of a walk) thus gives its style, not its own arms' pose; of the
// same motion, the target is near the clip itself. `styles[k]`: the entries of jobs[k].
void set_posture_targets(const Stylizer::Impl& impl, const std::vector<size_t>& refined,
                         const std::vector<const std::vector<ResolvedStyle>*>& styles, const CodesOf& codes_of,
                         std::vector<TransferJob>* jobs) {
  const RefinementOptions& options = impl.options.refinement;
  // Which jobs have something to fit, decided before the network renders any clip for them.
  std::vector<size_t> fitted;
  std::vector<torch::Tensor> content_postures;
  std::vector<std::vector<FitExample>> examples;  // Per job of `fitted`.
  for (size_t k : refined) {
    TransferJob& job = (*jobs)[k];
    if (job.content->plan.count() > limits::kMostRefinedWindows) continue;
    const torch::Tensor content = impl.posture_of(*job.content);
    std::vector<FitExample> toward = fit_examples(impl, *styles[k], codes_of);
    torch::Tensor clip = torch::zeros_like(content);
    for (const FitExample& e : toward) clip.add_(e.posture, e.weight);
    job.fit_pull = style_pull(content, clip, impl.posture_units, options);
    job.fit_share = job.factors.style * same_motion(job.fit_pull, options);
    if (job.fit_share <= 0) continue;
    fitted.push_back(k);
    content_postures.push_back(content);
    examples.push_back(std::move(toward));
  }
  if (fitted.empty()) return;
  // Each clip rendered once per content (an interpolation's steps share both).
  using Rendering = std::pair<const PreparedMotion*, const WindowCodes*>;  // The clip, the content's codes.
  std::map<Rendering, size_t> rendering_of;
  std::vector<TransferJob> restyling;
  for (size_t i = 0; i < fitted.size(); ++i) {
    const TransferJob& job = (*jobs)[fitted[i]];
    for (const FitExample& e : examples[i]) {
      if (!rendering_of.emplace(Rendering{e.motion, job.content_codes}, restyling.size()).second) continue;
      restyling.push_back({e.motion, e.codes, job.content_codes->mean_style(), e.codes, nullptr, e.codes, e.motion,
                           nullptr, {1, 0, 0}, 1.0, {}, {}, 0});
    }
  }
  std::vector<torch::Tensor> restyled;
  run_transfer_jobs(impl, restyling, &restyled);
  for (size_t i = 0; i < fitted.size(); ++i) {
    TransferJob& job = (*jobs)[fitted[i]];
    job.style_posture = content_postures[i].clone();
    for (const FitExample& e : examples[i]) {
      const torch::Tensor& rendered = restyled[rendering_of.at(Rendering{e.motion, job.content_codes})];
      job.style_posture.add_(e.posture - rendered, e.weight);
    }
  }
}

// The transfer network's latents of every job's windows, moved toward each job's style posture
// (posture_refinement.h) where the engine's options ask for it.
torch::Tensor refined_latents(const Stylizer::Impl& impl, const std::vector<TransferJob>& jobs,
                              const torch::Tensor& hip, const torch::Tensor& latent) {
  const RefinementOptions& options = impl.options.refinement;
  if (options.steps <= 0) return latent;
  // Only the rows of the jobs with something to fit go through the fit.
  std::vector<int64_t> rows;
  std::vector<torch::Tensor> style, strength, pull;
  int64_t first = 0;
  for (const TransferJob& job : jobs) {
    const int64_t n = job.content->plan.count();
    first += n;
    if (!job.style_posture.defined()) continue;  // Nothing to fit (set_posture_targets).
    for (int64_t r = first - n; r < first; ++r) rows.push_back(r);
    style.push_back(job.style_posture.unsqueeze(0).expand({n, -1, -1, -1}));
    strength.push_back(torch::full({n}, job.fit_share));
    pull.push_back(job.fit_pull.unsqueeze(0).expand({n, -1}));
  }
  if (rows.empty()) return latent;
  const torch::Tensor index = torch::tensor(rows, torch::kInt64);
  const torch::Tensor fit_hip = hip.index_select(0, index), fit_latent = latent.index_select(0, index);
  const torch::Tensor all_style = torch::cat(style, 0), all_strength = torch::cat(strength, 0), all_pull = torch::cat(pull, 0);
  nn::Manifold manifold = impl.bundle->manifold();
  const torch::Tensor fitted = impl.in_batches(fit_hip.size(0), Stylizer::Impl::PassKind::kDecides, [&](int64_t begin, int64_t end) {
    return std::vector<torch::Tensor>{refine_latents(*manifold, *impl.posture, impl.posture_units,
                                                     fit_hip.slice(0, begin, end), fit_latent.slice(0, begin, end),
                                                     all_style.slice(0, begin, end), all_strength.slice(0, begin, end),
                                                     all_pull.slice(0, begin, end), options)};
  })[0];
  return latent.index_copy(0, index, fitted);
}

// The transfer network's decode of many jobs' windows as shared batches, then the manifold;
// with `postures`, also each job's decoded posture statistics averaged over its windows.
std::vector<GeneratedMotion> run_transfer_jobs(const Stylizer::Impl& impl, const std::vector<TransferJob>& jobs,
                                               std::vector<torch::Tensor>* postures) {
  std::vector<torch::Tensor> style, timing, trajectory, replaced_hip;
  std::vector<int64_t> replaced_rows;
  // Looped timing codes per (timing clip, content): an interpolation's steps share them.
  std::map<std::pair<const PreparedMotion*, const PreparedMotion*>, torch::Tensor> looped_timing;
  int64_t rows = 0;
  for (const TransferJob& job : jobs) {
    const int64_t n = job.content->plan.count();
    const WindowCodes& c = *job.content_codes;
    const StyleFactors& f = job.factors;
    style.push_back(torch::lerp(c.style, job.target_style.unsqueeze(0).expand_as(c.style), f.style));
    // A clip of the content's length has the content's windows already: its own codes, as
    // encoded with every clip's (the same numbers, not a pass of other batch sizes).
    const bool looped = f.contact > 0 && job.timing_motion && job.timing_motion->frames() != job.content->frames() &&
                        !is_run(job.timing_motion->analysis.contacts);
    torch::Tensor target_timing;
    if (looped) {
      torch::Tensor& codes = looped_timing[{job.timing_motion, job.content}];
      if (!codes.defined()) codes = impl.looped_timing_codes(*job.timing_motion, job.content->plan);
      target_timing = codes;
    } else {
      target_timing = cyclic_rows(job.timing_target->contact_timing, n);
    }
    timing.push_back(torch::lerp(c.contact_timing, target_timing, f.contact));
    trajectory.push_back(torch::lerp(c.trajectory, cyclic_rows(job.trajectory_target->trajectory, n), f.trajectory));
    rows += n;
  }
  const nn::TransferCodes codes{torch::cat(style, 0), torch::cat(timing, 0), torch::cat(trajectory, 0)};
  nn::TransferNet net = impl.bundle->transfer_net();
  const int64_t window = impl.bundle->window();
  const auto decoded = impl.in_batches(rows, Stylizer::Impl::PassKind::kDecides, [&](int64_t begin, int64_t end) {
    const nn::TransferCodes part{codes.style.slice(0, begin, end), codes.contact_timing.slice(0, begin, end),
                                 codes.trajectory.slice(0, begin, end)};
    const nn::TransferOutput out = net->decode(part, window);
    return std::vector<torch::Tensor>{out.hip, out.latent};
  });
  torch::Tensor hip = decoded[0].clone();
  int64_t row = 0;
  for (const TransferJob& job : jobs) {
    const int64_t n = job.content->plan.count();
    torch::Tensor h = hip.slice(0, row, row + n);
    if (job.hip_from) {
      h.copy_(impl.hip_windows(*job.hip_from, job.content->plan));
    } else if (impl.options.keep_path) {
      keep_requested_path(h.data_ptr<float>(), requested_hip(impl, job).data_ptr<float>(), static_cast<int>(n),
                          static_cast<int>(window));
    }
    h.slice(2, 0, 3).mul_(job.speed_scale);
    row += n;
  }
  const torch::Tensor latent = refined_latents(impl, jobs, hip, decoded[1]);
  const torch::Tensor features = impl.decode_manifold(hip, latent);
  std::vector<GeneratedMotion> out;
  row = 0;
  for (const TransferJob& job : jobs) {
    const int64_t n = job.content->plan.count();
    out.push_back(impl.blend(job.content->plan, features.slice(0, row, row + n), hip.slice(0, row, row + n)));
    if (postures) postures->push_back(impl.posture->statistics(features.slice(0, row, row + n)).mean(0));
    row += n;
  }
  return out;
}

}  // namespace

std::vector<Result<StylizedMotion>> Stylizer::transfer(const std::vector<TransferRequest>& requests) const {
  torch::InferenceMode inference;
  // Prepare every clip; a request with a bad one fails alone.
  struct Prepared {
    std::shared_ptr<const PreparedMotion> content, trajectory, hip_from;
    std::vector<ResolvedStyle> style;
    bool reversed = false;  // The content was restyled played backwards.
    std::optional<RepeatedLoop> loop;  // The content was restyled as a loop, played over.
  };
  std::vector<Result<StylizedMotion>> results(requests.size(), Status::Error(ErrorCode::kInternal, "", "not run"));
  std::vector<Prepared> prepared(requests.size());
  std::vector<size_t> runnable;
  for (size_t i = 0; i < requests.size(); ++i) {
    const TransferRequest& r = requests[i];
    Prepared& p = prepared[i];
    const auto take = [&](const MotionInput& input, const std::string& what,
                          std::shared_ptr<const PreparedMotion>* out) {
      auto motion = impl_->prepare(input);
      if (!motion.ok()) {
        results[i] = motion.status().about(what);
        return false;
      }
      *out = motion.value();
      return true;
    };
    if (Status s = check_factors(r.factors, r.speed_scale); !s.ok()) {
      results[i] = s;
      continue;
    }
    p.loop = as_loop(r);
    if (!take(p.loop ? p.loop->input : r.content, "content", &p.content)) continue;
    if (!p.loop && impl_->options.reverse_backward_motion && r.factors.trajectory == 0 && !r.hip_from &&
        walks_backward(*p.content)) {
      if (!take({time_reversed(r.content.clip), r.content.names}, "content", &p.content)) continue;
      p.reversed = true;
    }
    auto style = resolve_style(*impl_, r.style, "style", p.content.get());
    if (!style.ok()) {
      results[i] = style.status();
      continue;
    }
    p.style = std::move(style).value();
    if (r.trajectory && !take(*r.trajectory, "trajectory", &p.trajectory)) continue;
    if (r.hip_from) {
      if (!take(*r.hip_from, "hip_from", &p.hip_from)) continue;
      if (Status s = check_hip_source(*p.content, *p.hip_from); !s.ok()) {
        results[i] = s;
        continue;
      }
    }
    runnable.push_back(i);
  }
  if (runnable.empty()) return results;

  // Encode every distinct clip's windows together.
  std::vector<const PreparedMotion*> motions;
  std::map<const PreparedMotion*, size_t> index;
  const auto add = [&](const std::shared_ptr<const PreparedMotion>& m) {
    if (m && !index.count(m.get())) {
      index[m.get()] = motions.size();
      motions.push_back(m.get());
    }
  };
  for (size_t i : runnable) {
    add(prepared[i].content);
    for (const ResolvedStyle& style : prepared[i].style) add(style.clip);
    add(prepared[i].trajectory);
  }
  const std::vector<WindowCodes> codes = impl_->encode(motions);

  std::vector<TransferJob> jobs;
  std::vector<const std::vector<ResolvedStyle>*> job_styles;
  std::vector<size_t> refined;
  const CodesOf codes_of = [&](const ResolvedStyle& s) -> const WindowCodes& {
    return s.named ? s.nearest_take().codes : codes[index.at(s.clip.get())];
  };
  for (size_t i : runnable) {
    const Prepared& p = prepared[i];
    const ResolvedStyle& lead = leading_style(p.style);
    const WindowCodes* target = &codes_of(lead);
    const WindowCodes* trajectory = p.trajectory ? &codes[index.at(p.trajectory.get())] : target;
    const PreparedMotion* trajectory_motion = p.trajectory ? p.trajectory.get() : &lead.motion();
    jobs.push_back({p.content.get(), &codes[index.at(p.content.get())], target_style_code(p.style, codes_of), target,
                    &lead.motion(), trajectory, trajectory_motion, p.hip_from.get(), requests[i].factors,
                    requests[i].speed_scale, {}, {}, 0});
    job_styles.push_back(&p.style);
    if (refines(*impl_, p.style)) refined.push_back(jobs.size() - 1);
  }
  set_posture_targets(*impl_, refined, job_styles, codes_of, &jobs);
  const std::vector<GeneratedMotion> generated = run_transfer_jobs(*impl_, jobs);
  for (size_t k = 0; k < runnable.size(); ++k) {
    const Prepared& p = prepared[runnable[k]];
    results[runnable[k]] = impl_->finish(*p.content, generated[k], p.reversed,
                                         kept_contacts(*p.content, requests[runnable[k]].factors, p.hip_from != nullptr));
    if (p.loop && results[runnable[k]].ok()) results[runnable[k]] = one_cycle(*p.loop, std::move(results[runnable[k]].value()));
  }
  return results;
}

Result<StylizedMotion> Stylizer::transfer(const TransferRequest& request) const {
  return std::move(transfer(std::vector<TransferRequest>{request})[0]);
}

Result<std::vector<StylizedMotion>> Stylizer::interpolate(const InterpolateRequest& request) const {
  if (request.steps.empty() || static_cast<int>(request.steps.size()) > limits::kMaxInterpolationSteps) {
    return Status::Error(ErrorCode::kInvalidArgument, "steps",
                         "'steps' must hold 1 to " + std::to_string(limits::kMaxInterpolationSteps) + " factor sets");
  }
  for (size_t i = 0; i < request.steps.size(); ++i) {
    if (Status s = check_factors(request.steps[i], request.speed_scale); !s.ok()) {
      return s.field() == "speed_scale" ? s : s.about("steps[" + std::to_string(i) + "]");
    }
  }
  torch::InferenceMode inference;
  auto content = impl_->prepare(request.content);
  if (!content.ok()) return content.status().about("content");
  auto target = resolve_style(*impl_, request.target, "target", content.value().get());
  if (!target.ok()) return target.status();
  // The content's windows and those of the target's clips, encoded together.
  std::vector<const PreparedMotion*> motions{content.value().get()};
  std::map<const PreparedMotion*, size_t> index;
  for (const ResolvedStyle& style : target.value()) {
    if (style.clip && !index.count(style.clip.get())) {
      index[style.clip.get()] = motions.size();
      motions.push_back(style.clip.get());
    }
  }
  const std::vector<WindowCodes> codes = impl_->encode(motions);
  const CodesOf codes_of = [&](const ResolvedStyle& s) -> const WindowCodes& {
    return s.named ? s.nearest_take().codes : codes[index.at(s.clip.get())];
  };
  const ResolvedStyle& lead = leading_style(target.value());
  const WindowCodes& target_codes = codes_of(lead);
  const torch::Tensor target_style = target_style_code(target.value(), codes_of);
  std::vector<TransferJob> jobs;
  std::vector<const std::vector<ResolvedStyle>*> job_styles;
  std::vector<size_t> refined;
  for (const StyleFactors& f : request.steps) {
    jobs.push_back({content.value().get(), &codes[0], target_style, &target_codes, &lead.motion(), &target_codes,
                    &lead.motion(), nullptr, f, request.speed_scale, {}, {}, 0});
    job_styles.push_back(&target.value());
    if (refines(*impl_, target.value())) refined.push_back(jobs.size() - 1);
  }
  set_posture_targets(*impl_, refined, job_styles, codes_of, &jobs);
  std::vector<StylizedMotion> out;
  const std::vector<GeneratedMotion> generated = run_transfer_jobs(*impl_, jobs);
  for (size_t k = 0; k < generated.size(); ++k) {
    const GeneratedMotion& g = generated[k];
    auto result = impl_->finish(*content.value(), g, false, kept_contacts(*content.value(), request.steps[k], false));
    if (!result.ok()) return result.status();
    out.push_back(std::move(result.value()));
  }
  return out;
}

Status check_style_weights(const std::vector<double>& weights, const std::string& field) {
  const std::string mix = field + ".mix";
  if (weights.empty() || static_cast<int>(weights.size()) > kMaxStyleMixEntries) {
    return Status::Error(ErrorCode::kInvalidArgument, mix,
                         "'" + mix + "' must hold 1 to " + std::to_string(kMaxStyleMixEntries) + " styles");
  }
  double sum = 0;
  for (size_t i = 0; i < weights.size(); ++i) {
    if (!(std::isfinite(weights[i]) && weights[i] >= 0)) {
      const std::string at = mix + "[" + std::to_string(i) + "].weight";
      return Status::Error(ErrorCode::kInvalidArgument, at, "'" + at + "' must be a finite number >= 0");
    }
    sum += weights[i];
  }
  if (!(sum > 0 && std::isfinite(sum))) {
    return Status::Error(ErrorCode::kInvalidArgument, mix,
                         "the weights of '" + mix + "' must sum to a finite number above 0");
  }
  return Status::Ok();
}

std::vector<Result<StylizedMotion>> Stylizer::project(const std::vector<ProjectRequest>& requests) const {
  torch::InferenceMode inference;
  std::vector<Result<StylizedMotion>> results(requests.size(), Status::Error(ErrorCode::kInternal, "", "not run"));
  std::vector<std::shared_ptr<const PreparedMotion>> motions(requests.size()), hips(requests.size());
  std::vector<const PreparedMotion*> runnable;
  std::vector<size_t> runnable_index;
  for (size_t i = 0; i < requests.size(); ++i) {
    if (Status s = check_factors({}, requests[i].speed_scale); !s.ok()) {
      results[i] = s;
      continue;
    }
    auto m = impl_->prepare(requests[i].motion);
    if (!m.ok()) {
      results[i] = m.status().about("motion");
      continue;
    }
    motions[i] = m.value();
    if (requests[i].hip_from) {
      auto h = impl_->prepare(*requests[i].hip_from);
      if (!h.ok()) {
        results[i] = h.status().about("hip_from");
        continue;
      }
      if (Status s = check_hip_source(*motions[i], *h.value()); !s.ok()) {
        results[i] = s;
        continue;
      }
      hips[i] = h.value();
    }
    runnable.push_back(motions[i].get());
    runnable_index.push_back(i);
  }
  if (runnable.empty()) return results;
  const std::vector<torch::Tensor> latents = impl_->encode_latents(runnable);
  std::vector<torch::Tensor> hip_parts;
  for (size_t k = 0; k < runnable.size(); ++k) {
    const size_t i = runnable_index[k];
    torch::Tensor h = hips[i] ? impl_->hip_windows(*hips[i], runnable[k]->plan) : impl_->hip_windows(*runnable[k]);
    h.slice(2, 0, 3).mul_(requests[i].speed_scale);
    hip_parts.push_back(h);
  }
  const torch::Tensor hip = torch::cat(hip_parts, 0);
  const torch::Tensor features = impl_->decode_manifold(hip, torch::cat(latents, 0));
  int64_t row = 0;
  for (size_t k = 0; k < runnable.size(); ++k) {
    const int64_t n = runnable[k]->plan.count();
    const GeneratedMotion g =
        impl_->blend(runnable[k]->plan, features.slice(0, row, row + n), hip.slice(0, row, row + n));
    // Where f_delta reads the contacts, not the motion's own: projection cleans up other
    // tools' output, whose feet may slide where they should stand.
    results[runnable_index[k]] = impl_->finish(*runnable[k], g);
    row += n;
  }
  return results;
}

Result<StylizedMotion> Stylizer::project(const ProjectRequest& request) const {
  return std::move(project(std::vector<ProjectRequest>{request})[0]);
}

Result<std::shared_ptr<const PreparedMotion>> Stylizer::prepare(const MotionInput& motion) const {
  return impl_->prepare(motion);
}

Result<StyleScores> Stylizer::classify_style(const MotionInput& motion) const {
  auto m = impl_->prepare(motion);
  if (!m.ok()) return m.status();
  return classify_style(*m.value());
}

StyleScores Stylizer::classify_style(const PreparedMotion& motion) const {
  torch::InferenceMode inference;
  nn::StyleClassifier classifier = impl_->bundle->style_classifier();
  const torch::Tensor windows = impl_->feature_windows(motion);
  const torch::Tensor probabilities =
      torch::softmax(impl_->in_batches(windows.size(0), Impl::PassKind::kDecides, [&](int64_t begin, int64_t end) {
        return std::vector<torch::Tensor>{classifier->forward(windows.slice(0, begin, end))};
      })[0], 1).mean(0);
  StyleScores scores;
  const auto& labels = style_labels();
  for (size_t s = 0; s < labels.size(); ++s) {
    scores.scores.emplace_back(labels[s], probabilities[static_cast<int64_t>(s)].item<double>());
  }
  scores.predicted = labels[probabilities.argmax().item<int64_t>()];
  return scores;
}

Result<ContactLabels> Stylizer::contacts(const MotionInput& motion) const {
  auto m = impl_->prepare(motion);
  if (!m.ok()) return m.status();
  return contacts(motion, *m.value());
}

Result<ContactLabels> Stylizer::contacts(const MotionInput& motion, const PreparedMotion& prepared) const {
  // At the model's rate the clip was not resampled (resample.h), so the prepared analysis
  // holds them already, found the same way.
  const ClipAnalysis& a = prepared.analysis;
  if (std::fabs(a.source_frame_time - kModelFrameTime) < 1e-12 &&
      static_cast<int>(a.contacts.size()) == motion.clip.frames) {
    return a.contacts;
  }
  return detect_clip_contacts(motion.clip, motion.names, prepared.position_scale);
}

Result<ContactLabels> Stylizer::hip_contacts(const MotionInput& motion) const {
  auto m = impl_->prepare(motion);
  if (!m.ok()) return m.status();
  return hip_contacts(*m.value());
}

ContactLabels Stylizer::hip_contacts(const PreparedMotion& p) const {
  torch::InferenceMode inference;
  const torch::Tensor hip = torch::from_blob(const_cast<float*>(p.hip.data()), {1, p.frames(), 4});
  const torch::Tensor down = (impl_->bundle->contact_net()->forward(hip)[0] > 0).to(torch::kUInt8).contiguous();
  const uint8_t* d = down.data_ptr<uint8_t>();
  // Back to the clip's own frames: the nearest model frame of each.
  const int source_frames = p.analysis.source_frames;
  const double source_frame_time = p.analysis.source_frame_time;
  ContactLabels out(source_frames);
  for (int f = 0; f < source_frames; ++f) {
    const int t = std::clamp(static_cast<int>(std::lround(f * source_frame_time / kModelFrameTime)), 0,
                             p.frames() - 1);
    out[f] = {d[t * 2], d[t * 2 + 1]};
  }
  return out;
}

}  // namespace motionstyle
