// Motion-core speed: BVH parsing and writing (MB/s), forward kinematics (frames/s), and the
// whole per-clip analysis the trainer and server run. Run: scripts/bench.sh
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "core/motion/analysis.h"
#include "core/motion/bvh.h"
#include "core/motion/kinematics.h"

namespace motionstyle {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

const std::string& sample_text() {
  static const std::string text =
      read_text(std::string(MOTIONSTYLE_SOURCE_DIR) + "/data/samples/dataset-2_walk_elderly_002.bvh");
  return text;
}

const Clip& sample_clip() {
  static const Clip clip = parse_bvh(sample_text()).value();
  return clip;
}

void BM_ParseBvh(benchmark::State& state) {
  const std::string& text = sample_text();
  for (auto _ : state) {
    auto clip = parse_bvh(text);
    benchmark::DoNotOptimize(clip);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * text.size());
}
BENCHMARK(BM_ParseBvh)->Unit(benchmark::kMillisecond);

void BM_FormatBvh(benchmark::State& state) {
  const Clip& clip = sample_clip();
  size_t bytes = 0;
  for (auto _ : state) {
    const std::string text = format_bvh(clip);
    bytes = text.size();
    benchmark::DoNotOptimize(text.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * bytes);
}
BENCHMARK(BM_FormatBvh)->Unit(benchmark::kMillisecond);

void BM_DecodePoses(benchmark::State& state) {
  const Clip& clip = sample_clip();
  for (auto _ : state) benchmark::DoNotOptimize(decode_poses(clip));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * clip.frames);
}
BENCHMARK(BM_DecodePoses)->Unit(benchmark::kMicrosecond);

void BM_ForwardKinematics(benchmark::State& state) {
  const Clip& clip = sample_clip();
  const PoseSequence poses = decode_poses(clip);
  for (auto _ : state) benchmark::DoNotOptimize(forward_kinematics(*clip.skeleton, poses));
  // Items are frames of the 22-joint skeleton.
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * clip.frames);
}
BENCHMARK(BM_ForwardKinematics)->Unit(benchmark::kMicrosecond);

void BM_AnalyseClip(benchmark::State& state) {
  const Clip& clip = sample_clip();
  for (auto _ : state) benchmark::DoNotOptimize(analyse_clip(clip));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * clip.frames);
}
BENCHMARK(BM_AnalyseClip)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace motionstyle

BENCHMARK_MAIN();
