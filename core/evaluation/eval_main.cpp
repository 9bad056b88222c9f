// motionstyle-eval: the paper's Tables 3 and 5 on the validation split, as a Markdown table.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "core/nn/allocator.h"
#include "core/nn/threads.h"
#include "core/evaluation/evaluation.h"

namespace {

const char* kUsage =
    "usage: motionstyle-eval --data PATH [--models DIR] [--seconds S] [--limit N] [--seed N]\n"
    "                        [--pairings N] [--threads N] [--out FILE] [--no-foot-lock]\n"
    "                        [--no-path-correction] [--no-reversal] [--precision P]\n"
    "                        [--no-contact-editing] [--pictures DIR]\n"
    "                        [--contents-of PREFIX] [--style-clips-of PREFIX]\n"
    "                        [--other-rigs FILE,FILE] [--examples-only] [--named-only] [--refine-steps N]\n"
    "                        [--refine-rate F] [--refine-content-scale F] [--refine-offset-units F]\n"
    "                        [--refine-leg-hold F] [--refine-motion-gate LOW HIGH] [--refine-named]\n"
    "                        [--left-out-styles A,B]\n"
    "  PATH: the unpacked Bandai-Namco folder or a CSV manifest (path, style, content). Every\n"
    "  validation clip of at least S seconds (default 3) is cut to S seconds and restyled by\n"
    "  another validation clip of another style (--pairings N: N times, drawn with --seed and\n"
    "  the N - 1 seeds after it; judge training runs on 3 or more, as one pairing moves a\n"
    "  style's figure by +-0.1); FMD is against the training clips of the\n"
    "  target style. Prints the table; --out also writes it to FILE. --no-foot-lock: the\n"
    "  manifold's decoded feet as they are (StylizerOptions::lock_feet off).\n"
    "  --no-path-correction: the transfer network's hip velocity as predicted\n"
    "  (StylizerOptions::keep_path off). --no-reversal: backward walks restyled as they are\n"
    "  (StylizerOptions::reverse_backward_motion off). --precision: auto, fp32 (default) or\n"
    "  bf16, the networks' arithmetic (core/nn/precision.h). --no-contact-editing: leave out\n"
    "  the footstep and switching-legs experiments (the slowest part). --pictures: draw a few\n"
    "  transfers as SVG into DIR (docs/eval/ for docs/EVALUATION.md, which links them there).\n"
    "  --left-out-styles: styles the model was trained without (motionstyle-train cache\n"
    "  --without-styles): the examples table's style clips are every clip of those styles.\n"
    "  --contents-of, --style-clips-of: only validation clips whose names start with PREFIX\n"
    "  are contents, or style clips (one capture set's of several: PATH A,B and dataset-1_).\n"
    "  --other-rigs: clip files (BVH or glTF) of other rigs; the style experiment is repeated\n"
    "  with every content and style clip retargeted onto each rig (rows \"Rig NAME\").\n"
    "  --examples-only: only the table of style clips as examples (how far each output moves\n"
    "  toward its style clip). --named-only: only the table of named styles (each content asked for\n"
    "  the bundle's style names in turn, --pairings times). --refine-*: the engine's fit of each output's posture toward its\n"
    "  style clip (core/stylize/refinement_options.h; off unless --refine-steps N > 0).\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace motionstyle;
  std::string data, models = "models/default", out;
  EvaluationOptions options;
  StylizerOptions engine;
  int threads = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--data" && has_value) data = argv[++i];
    else if (a == "--models" && has_value) models = argv[++i];
    else if (a == "--seconds" && has_value) options.seconds = std::stod(argv[++i]);
    else if (a == "--limit" && has_value) options.limit = std::stoi(argv[++i]);
    else if (a == "--contents-of" && has_value) options.content_prefix = argv[++i];
    else if (a == "--style-clips-of" && has_value) options.style_prefix = argv[++i];
    else if (a == "--left-out-styles" && has_value) {
      std::stringstream list(argv[++i]);
      for (std::string name; std::getline(list, name, ',');) options.left_out_styles.push_back(name);
    }
    else if (a == "--other-rigs" && has_value) {
      std::stringstream list(argv[++i]);
      for (std::string path; std::getline(list, path, ',');) {
        if (!path.empty()) options.other_rigs.push_back(path);
      }
    }
    else if (a == "--seed" && has_value) options.seed = static_cast<unsigned>(std::stoul(argv[++i]));
    else if (a == "--pairings" && has_value) options.pairings = std::stoi(argv[++i]);
    else if (a == "--threads" && has_value) threads = std::stoi(argv[++i]);
    else if (a == "--out" && has_value) out = argv[++i];
    else if (a == "--no-foot-lock") engine.lock_feet = false;
    else if (a == "--no-path-correction") engine.keep_path = false;
    else if (a == "--no-reversal") engine.reverse_backward_motion = false;
    else if (a == "--refine-steps" && has_value) engine.refinement.steps = std::stoi(argv[++i]);
    else if (a == "--refine-rate" && has_value) engine.refinement.rate = std::stod(argv[++i]);
    else if (a == "--refine-legs") engine.refinement.fit_legs = true;
    else if (a == "--refine-named") engine.refinement.named_styles = true;
    else if (a == "--refine-motion-gate" && i + 2 < argc) {
      engine.refinement.other_motion_pull = std::stod(argv[++i]);
      engine.refinement.same_motion_pull = std::stod(argv[++i]);
    }
    else if (a == "--refine-offset-units" && has_value) engine.refinement.content_offset_units = std::stod(argv[++i]);
    else if (a == "--refine-leg-hold" && has_value) engine.refinement.leg_hold = std::stod(argv[++i]);
    else if (a == "--refine-latent-weight" && has_value) engine.refinement.latent_weight = std::stod(argv[++i]);
    else if (a == "--refine-take-margin" && has_value) engine.refinement.take_margin = std::stod(argv[++i]);
    else if (a == "--refine-content-scale" && has_value) engine.refinement.content_ratio_scale = std::stod(argv[++i]);
    else if (a == "--no-contact-editing") options.contact_editing = false;
    else if (a == "--examples-only") options.examples_only = true;
    else if (a == "--named-only") options.named_only = true;
    else if (a == "--pictures" && has_value) options.pictures_dir = argv[++i];
    else if (a == "--precision" && has_value) {
      auto p = nn::parse_precision(argv[++i]);
      if (!p.ok()) {
        std::cerr << "motionstyle-eval: " << p.message() << "\n";
        return 2;
      }
      engine.precision = p.value();
    }
    else {
      std::cerr << "motionstyle-eval: unexpected argument '" << a << "'\n" << kUsage;
      return 2;
    }
  }
  if (data.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  nn::configure_allocator();
  nn::configure_threads(threads);
  auto index = index_dataset(data);
  if (!index.ok()) {
    std::cerr << "motionstyle-eval: " << index.message() << "\n";
    return 1;
  }
  auto stylizer = Stylizer::Load(models, engine);
  if (!stylizer.ok()) {
    std::cerr << "motionstyle-eval: " << stylizer.message() << "\n";
    return 1;
  }
  auto report = evaluate(*stylizer.value(), index.value(), options, [](int done, int total) {
    std::fprintf(stderr, "\r  %d/%d pairs   ", done, total);
  });
  std::fprintf(stderr, "\n");
  if (!report.ok()) {
    std::cerr << "motionstyle-eval: " << report.message() << "\n";
    return 1;
  }
  const std::string table = report.value().markdown();
  std::cout << table;
  if (!out.empty()) std::ofstream(out) << table;
  return 0;
}
