// The engine on the bundled model: transfer of a 2 s and a 60 s clip (the cost per frame
// should match: windows are independent), and contact editing against its iteration count.
// Run: scripts/bench.sh
#include <benchmark/benchmark.h>

#include <stdexcept>

#include "core/motion/bvh.h"
#include "core/nn/allocator.h"
#include "core/nn/threads.h"
#include "core/stylize/stylizer.h"

namespace motionstyle {
namespace {

const Stylizer& stylizer() {
  static const std::shared_ptr<const Stylizer> kStylizer = [] {
    nn::configure_allocator();
    nn::configure_threads(1);
    auto s = Stylizer::Load(std::string(MOTIONSTYLE_SOURCE_DIR) + "/models/default");
    if (!s.ok()) throw std::runtime_error(s.message());
    return s.value();
  }();
  return *kStylizer;
}

// A clip of `seconds` at 30 fps: the 15 s elderly walk, repeated as often as needed.
Clip clip_of(double seconds) {
  auto source = read_bvh_file(std::string(MOTIONSTYLE_SOURCE_DIR) + "/data/samples/dataset-2_walk_elderly_002.bvh");
  if (!source.ok()) throw std::runtime_error(source.message());
  const Clip& s = source.value();
  Clip out = s;
  out.frames = static_cast<int>(seconds / s.frame_time + 0.5);
  out.values.clear();
  for (int f = 0; f < out.frames; ++f) {
    const double* row = s.frame(f % s.frames);
    out.values.insert(out.values.end(), row, row + s.stride());
  }
  return out;
}

void BM_Transfer(benchmark::State& state) {
  const Clip content = clip_of(static_cast<double>(state.range(0)));
  const TransferRequest request{{content, {}}, {std::nullopt, "youthful"}, std::nullopt, std::nullopt, {}, 1.0};
  for (auto _ : state) {
    auto result = stylizer().transfer(request);
    if (!result.ok()) state.SkipWithError(result.message().c_str());
    benchmark::DoNotOptimize(result);
  }
  state.counters["frames"] = content.frames;
  state.counters["us_per_frame"] = benchmark::Counter(
      static_cast<double>(content.frames), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert,
      benchmark::Counter::OneK::kIs1000);
}
BENCHMARK(BM_Transfer)->Arg(2)->Arg(60)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_EditContacts(benchmark::State& state) {
  const Clip motion = clip_of(4.0);
  ContactEditRequest request{{motion, {}}, std::nullopt, {{0, 60, 70}}};
  request.iterations = static_cast<int>(state.range(0));
  for (auto _ : state) {
    auto result = stylizer().edit_contacts(request);
    if (!result.ok()) state.SkipWithError(result.message().c_str());
    benchmark::DoNotOptimize(result);
  }
  state.counters["iterations"] = request.iterations;
}
BENCHMARK(BM_EditContacts)->Arg(0)->Arg(50)->Arg(200)->Arg(800)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace motionstyle

BENCHMARK_MAIN();
