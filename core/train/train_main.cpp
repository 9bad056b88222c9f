// motionstyle-train: builds the training set's feature cache (and, with the models, trains).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "core/train/feature_cache.h"

namespace motionstyle {
namespace {

const char* kUsage =
    "usage: motionstyle-train cache --data PATH --out FILE [--threads N]\n"
    "  PATH is the unpacked Bandai-Namco folder (holding data/) or a CSV manifest with the\n"
    "  columns path, style, content. Writes the binary feature cache and reports how long\n"
    "  it takes to load again.\n";

int run_cache(const std::vector<std::string>& args) {
  std::string data, out;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--data" && i + 1 < args.size()) data = args[++i];
    else if (args[i] == "--out" && i + 1 < args.size()) out = args[++i];
    else if (args[i] == "--threads" && i + 1 < args.size()) threads = std::stoi(args[++i]);
    else {
      std::cerr << "motionstyle-train cache: unexpected argument '" << args[i] << "'\n" << kUsage;
      return 2;
    }
  }
  if (data.empty() || out.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  auto index = index_dataset(data);
  if (!index.ok()) {
    std::cerr << "motionstyle-train: " << index.message() << "\n";
    return 1;
  }
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto cache = build_feature_cache(index.value(), threads, [&](int done, int total) {
    if (done % 100 == 0 || done == total) {
      const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
      std::fprintf(stderr, "\r  analysed %d/%d clips, %.0f s elapsed, ETA %.0f s   ", done, total,
                   elapsed, elapsed / done * (total - done));
    }
  });
  std::fprintf(stderr, "\n");
  if (!cache.ok()) {
    std::cerr << "motionstyle-train: " << cache.message() << "\n";
    return 1;
  }
  const double build_s = std::chrono::duration<double>(Clock::now() - start).count();
  if (Status s = save_feature_cache(cache.value(), out); !s.ok()) {
    std::cerr << "motionstyle-train: " << s.message() << "\n";
    return 1;
  }
  const auto load_start = Clock::now();
  auto loaded = load_feature_cache(out);
  const double load_s = std::chrono::duration<double>(Clock::now() - load_start).count();
  if (!loaded.ok()) {
    std::cerr << "motionstyle-train: " << loaded.message() << "\n";
    return 1;
  }
  int validation = 0;
  for (const CachedClip& clip : loaded.value().clips) validation += clip.split == Split::kValidation;
  std::printf("wrote %s: %zu clips (%d validation), %ld frames, data hash %s\n", out.c_str(),
              loaded.value().clips.size(), validation, loaded.value().total_frames(),
              loaded.value().data_hash.c_str());
  std::printf("built in %.1f s on %d threads; loads in %.2f s\n", build_s, threads, load_s);
  return 0;
}

}  // namespace
}  // namespace motionstyle

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + std::min(argc, 2), argv + argc);
  const std::string command = argc > 1 ? argv[1] : "";
  if (command == "cache") return motionstyle::run_cache(args);
  if (command == "-h" || command == "--help") {
    std::cout << motionstyle::kUsage;
    return 0;
  }
  std::cerr << motionstyle::kUsage;
  return 2;
}
