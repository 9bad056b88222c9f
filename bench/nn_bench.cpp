// Network speed on this CPU: forward time per window of each model at batch 1, 8 and 32, its
// FLOPs per window (counted from the layer shapes), and the GFLOP/s that reaches, next to a
// large matrix multiply measured in the same run (the roofline); each in fp32 (bf16:0) and
// under bf16 autocast (bf16:1, core/nn/precision.h). Run: scripts/bench.sh
#include <benchmark/benchmark.h>

#include "core/nn/allocator.h"
#include "core/nn/contact_net.h"
#include "core/nn/inference_transformer.h"
#include "core/nn/manifold.h"
#include "core/nn/precision.h"
#include "core/nn/style_classifier.h"
#include "core/nn/threads.h"
#include "core/nn/transfer_net.h"

namespace motionstyle::nn {
namespace {

constexpr int64_t kFrames = 60;

// Multiply-adds counted as 2 FLOPs. Only the matrix work: activations and norms are noise.
double linear_flops(int64_t rows, int64_t in, int64_t out) { return 2.0 * rows * in * out; }
double conv_flops(int64_t t_out, int64_t in, int64_t out, int64_t k) { return 2.0 * t_out * in * out * k; }
double attention_flops(int64_t tq, int64_t tk, int64_t d) {
  return linear_flops(tq, d, d) + 2 * linear_flops(tk, d, d) + 2.0 * 2 * tq * tk * d + linear_flops(tq, d, d);
}
double encoder_layer_flops(int64_t t, int64_t d, int64_t ff) {
  return attention_flops(t, t, d) + linear_flops(t, d, ff) + linear_flops(t, ff, d);
}

double contact_net_flops(const ContactNetOptions& o) {
  double f = conv_flops(kFrames, o.hip_channels, o.hidden, o.kernel) + conv_flops(kFrames, o.hidden, 2, 1);
  for (size_t i = 0; i < o.dilations.size(); ++i) {
    f += conv_flops(kFrames, o.hidden, o.hidden, o.kernel) + conv_flops(kFrames, o.hidden, o.hidden, 1);
  }
  return f;
}

double manifold_decode_flops(const ManifoldOptions& o) {
  const int64_t t = kFrames, d = o.model_dim, k = o.latent_tokens;
  double f = linear_flops(t, o.hip_channels, d) + linear_flops(k, o.latent_dim, d) + linear_flops(t, d, o.feature_dim);
  f += o.decoder_layers * (encoder_layer_flops(t, d, o.feedforward) + attention_flops(t, k, d));
  return f;
}

double manifold_encode_flops(const ManifoldOptions& o) {
  const int64_t t = kFrames, d = o.model_dim;
  return linear_flops(t, o.feature_dim + o.hip_channels, d) + o.encoder_layers * encoder_layer_flops(t, d, o.feedforward) +
         2 * linear_flops(o.latent_tokens, d, o.latent_dim);
}

double classifier_flops(const StyleClassifierOptions& o) {
  return conv_flops(kFrames / 2, o.feature_dim, o.hidden, 5) + conv_flops(kFrames / 4, o.hidden, o.hidden, 5) +
         conv_flops(kFrames / 4, o.hidden, o.hidden, 3) + linear_flops(1, o.hidden, o.styles);
}

double transfer_flops(const TransferNetOptions& o) {
  const int64_t t = kFrames, q = kFrames / 4, d = o.model_dim, c = o.code_channels;
  double f = conv_flops(t / 2, o.feature_dim, d, 5) + conv_flops(q, d, d, 5);             // style
  f += conv_flops(t / 2, 2 + o.hip_channels, c, 5) + conv_flops(q, c, c, 5);              // timing
  f += conv_flops(t / 2, o.hip_channels, c, 5) + conv_flops(q, c, c, 5);                  // trajectory
  f += conv_flops(q, 2 * c, d, 3) + conv_flops(q, d, d, 3) + linear_flops(1, o.style_dim, 4 * d);
  f += o.layers * encoder_layer_flops(t, d, o.feedforward) + linear_flops(t, d, o.hip_channels);
  return f;
}

void report(benchmark::State& state, double flops_per_window) {
  const double windows = static_cast<double>(state.iterations()) * state.range(0);
  state.counters["windows/s"] = benchmark::Counter(windows, benchmark::Counter::kIsRate);
  state.counters["MFLOP/window"] = flops_per_window / 1e6;
  state.counters["GFLOP/s"] = benchmark::Counter(windows * flops_per_window / 1e9, benchmark::Counter::kIsRate);
}

void setup() {
  static const bool done = [] { configure_allocator(); configure_threads(1); return true; }();
  (void)done;
}

void BM_MatMul1024(benchmark::State& state) {
  setup();
  torch::InferenceMode guard;
  const torch::Tensor a = torch::randn({1024, 1024}), b = torch::randn({1024, 1024});
  for (auto _ : state) benchmark::DoNotOptimize(torch::mm(a, b));
  state.counters["GFLOP/s"] = benchmark::Counter(state.iterations() * 2.0 * 1024 * 1024 * 1024 / 1e9, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MatMul1024)->Unit(benchmark::kMillisecond);

// The same product in bfloat16 (oneDNN): what the bf16 path can reach on this CPU.
void BM_MatMul1024Bf16(benchmark::State& state) {
  setup();
  torch::InferenceMode guard;
  const torch::Tensor a = torch::randn({1024, 1024}).to(torch::kBFloat16), b = torch::randn({1024, 1024}).to(torch::kBFloat16);
  for (auto _ : state) benchmark::DoNotOptimize(torch::mm(a, b));
  state.counters["GFLOP/s"] = benchmark::Counter(state.iterations() * 2.0 * 1024 * 1024 * 1024 / 1e9, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MatMul1024Bf16)->Unit(benchmark::kMillisecond);

void BM_ContactNet(benchmark::State& state) {
  setup();
  torch::InferenceMode guard;
  const ScopedBf16Autocast precision(state.range(1) == 1);
  ContactNet net;
  net->eval();
  const torch::Tensor hip = torch::randn({state.range(0), kFrames, 4});
  for (auto _ : state) benchmark::DoNotOptimize(net->forward(hip));
  report(state, contact_net_flops(net->options()));
}
BENCHMARK(BM_ContactNet)->ArgsProduct({{1, 8, 16, 32}, {0, 1}})->ArgNames({"batch", "bf16"})->Unit(benchmark::kMillisecond);

void BM_ManifoldDecode(benchmark::State& state) {
  setup();
  torch::InferenceMode guard;
  const ScopedBf16Autocast precision(state.range(1) == 1);
  Manifold net;
  net->eval();
  const torch::Tensor hip = torch::randn({state.range(0), kFrames, 4});
  const torch::Tensor z = torch::randn({state.range(0), 4, 32});
  for (auto _ : state) benchmark::DoNotOptimize(net->decode(hip, z));
  report(state, manifold_decode_flops(net->options()));
}
BENCHMARK(BM_ManifoldDecode)->ArgsProduct({{1, 8, 16, 32}, {0, 1}})->ArgNames({"batch", "bf16"})->Unit(benchmark::kMillisecond);

void BM_ManifoldEncode(benchmark::State& state) {
  setup();
  torch::InferenceMode guard;
  const ScopedBf16Autocast precision(state.range(1) == 1);
  Manifold net;
  net->eval();
  const torch::Tensor x = torch::randn({state.range(0), kFrames, 252});
  const torch::Tensor hip = torch::randn({state.range(0), kFrames, 4});
  for (auto _ : state) benchmark::DoNotOptimize(net->encode(x, hip).mean);
  report(state, manifold_encode_flops(net->options()));
}
BENCHMARK(BM_ManifoldEncode)->ArgsProduct({{1, 8, 16, 32}, {0, 1}})->ArgNames({"batch", "bf16"})->Unit(benchmark::kMillisecond);

void BM_StyleClassifier(benchmark::State& state) {
  setup();
  torch::InferenceMode guard;
  const ScopedBf16Autocast precision(state.range(1) == 1);
  StyleClassifier net;
  net->eval();
  const torch::Tensor x = torch::randn({state.range(0), kFrames, 252});
  for (auto _ : state) benchmark::DoNotOptimize(net->forward(x));
  report(state, classifier_flops(net->options()));
}
BENCHMARK(BM_StyleClassifier)->ArgsProduct({{1, 8, 16, 32}, {0, 1}})->ArgNames({"batch", "bf16"})->Unit(benchmark::kMillisecond);

void BM_TransferNet(benchmark::State& state) {
  setup();
  torch::InferenceMode guard;
  const ScopedBf16Autocast precision(state.range(1) == 1);
  TransferNet net;
  net->eval();
  const torch::Tensor x = torch::randn({state.range(0), kFrames, 252});
  const torch::Tensor hip = torch::randn({state.range(0), kFrames, 4});
  const torch::Tensor p = torch::rand({state.range(0), kFrames, 2});
  for (auto _ : state) {
    const TransferCodes codes{net->encode_style(x), net->encode_contact_timing(p, hip), net->encode_trajectory(hip)};
    benchmark::DoNotOptimize(net->decode(codes, kFrames).hip);
  }
  report(state, transfer_flops(net->options()));
}
BENCHMARK(BM_TransferNet)->ArgsProduct({{1, 8, 16, 32}, {0, 1}})->ArgNames({"batch", "bf16"})->Unit(benchmark::kMillisecond);

// The manifold's decoder layers alone (d 128, 4 heads, ff 256, 3 layers; 60 queries over 4
// latent tokens), through libtorch's modules (ours:0) and through run_decoder (ours:1, what
// the models run in eval mode): the gain of the inference path, in one run.
void BM_DecoderLayers(benchmark::State& state) {
  setup();
  torch::InferenceMode guard;
  const ScopedBf16Autocast precision(state.range(1) == 1);
  const ManifoldOptions o;
  torch::nn::TransformerDecoder decoder = transformer_decoder(o.model_dim, o.heads, o.feedforward, 0.0, o.decoder_layers);
  decoder->eval();
  const torch::Tensor queries = torch::randn({kFrames, state.range(0), o.model_dim});
  const torch::Tensor memory = torch::randn({o.latent_tokens, state.range(0), o.model_dim});
  for (auto _ : state) {
    benchmark::DoNotOptimize(state.range(2) == 1 ? run_decoder(decoder, queries, memory) : decoder->forward(queries, memory));
  }
  report(state, o.decoder_layers * (encoder_layer_flops(kFrames, o.model_dim, o.feedforward) +
                                    attention_flops(kFrames, o.latent_tokens, o.model_dim)));
}
BENCHMARK(BM_DecoderLayers)->ArgsProduct({{1, 8, 16}, {0, 1}, {0, 1}})->ArgNames({"batch", "bf16", "ours"})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace motionstyle::nn

BENCHMARK_MAIN();
