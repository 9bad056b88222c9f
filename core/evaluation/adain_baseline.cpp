#include "core/evaluation/adain_baseline.h"

#include <cmath>

namespace motionstyle {
namespace {

struct MeanStd {
  std::vector<double> mean, std;
};

MeanStd statistics(const std::vector<float>& values, int dimension) {
  const size_t frames = values.size() / dimension;
  MeanStd s{std::vector<double>(dimension, 0.0), std::vector<double>(dimension, 0.0)};
  for (size_t f = 0; f < frames; ++f)
    for (int d = 0; d < dimension; ++d) s.mean[d] += values[f * dimension + d];
  for (double& m : s.mean) m /= std::max<size_t>(1, frames);
  for (size_t f = 0; f < frames; ++f)
    for (int d = 0; d < dimension; ++d) s.std[d] += std::pow(values[f * dimension + d] - s.mean[d], 2);
  for (double& v : s.std) v = std::sqrt(v / std::max<size_t>(1, frames));
  return s;
}

std::vector<float> renormalise(const std::vector<float>& content, const std::vector<float>& style, int dimension) {
  const MeanStd c = statistics(content, dimension), s = statistics(style, dimension);
  std::vector<float> out(content.size());
  for (size_t i = 0; i < content.size(); ++i) {
    const int d = static_cast<int>(i % dimension);
    const double unit = c.std[d] > 1e-6 ? (content[i] - c.mean[d]) / c.std[d] : 0.0;
    out[i] = static_cast<float>(unit * s.std[d] + s.mean[d]);
  }
  return out;
}

std::vector<float> hip_values(const HipVelocity& h) {
  std::vector<float> v;
  for (int f = 0; f < h.frames(); ++f) {
    v.insert(v.end(), {static_cast<float>(h.velocity[f].x), static_cast<float>(h.velocity[f].y),
                       static_cast<float>(h.velocity[f].z), static_cast<float>(h.yaw_rate[f])});
  }
  return v;
}

}  // namespace

GeneratedMotion adain_transfer(const ClipAnalysis& content, const ClipAnalysis& style) {
  GeneratedMotion out;
  out.features = renormalise(content.features.values, style.features.values, content.features.dimension);
  const std::vector<float> hip = renormalise(hip_values(content.hip), hip_values(style.hip), 4);
  for (size_t f = 0; f < hip.size() / 4; ++f) {
    out.hip.velocity.push_back({hip[f * 4], hip[f * 4 + 1], hip[f * 4 + 2]});
    out.hip.yaw_rate.push_back(hip[f * 4 + 3]);
  }
  return out;
}

}  // namespace motionstyle
