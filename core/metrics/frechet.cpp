#include "core/metrics/frechet.h"

#include <algorithm>
#include <cmath>

namespace motionstyle {
namespace {

std::vector<double> multiply(const std::vector<double>& a, const std::vector<double>& b, int d) {
  std::vector<double> out(static_cast<size_t>(d) * d, 0.0);
  for (int i = 0; i < d; ++i)
    for (int k = 0; k < d; ++k) {
      const double v = a[i * d + k];
      if (v == 0) continue;
      for (int j = 0; j < d; ++j) out[i * d + j] += v * b[k * d + j];
    }
  return out;
}

// The square root of a symmetric positive semi-definite matrix (negative rounding clipped).
std::vector<double> matrix_sqrt(const std::vector<double>& m, int d) {
  std::vector<double> values, vectors;
  symmetric_eigen(m, d, &values, &vectors);
  std::vector<double> out(static_cast<size_t>(d) * d, 0.0);
  for (int k = 0; k < d; ++k) {
    const double s = std::sqrt(std::max(0.0, values[k]));
    for (int i = 0; i < d; ++i)
      for (int j = 0; j < d; ++j) out[i * d + j] += vectors[i * d + k] * s * vectors[j * d + k];
  }
  return out;
}

}  // namespace

GaussianFit::GaussianFit(int dimension)
    : dimension_(dimension), sum_(dimension, 0.0), sum_products_(static_cast<size_t>(dimension) * dimension, 0.0) {}

void GaussianFit::add(const float* sample) {
  for (int i = 0; i < dimension_; ++i) {
    sum_[i] += sample[i];
    for (int j = 0; j < dimension_; ++j) sum_products_[i * dimension_ + j] += static_cast<double>(sample[i]) * sample[j];
  }
  ++count_;
}

void GaussianFit::add(const GaussianFit& other) {
  for (size_t i = 0; i < sum_.size(); ++i) sum_[i] += other.sum_[i];
  for (size_t i = 0; i < sum_products_.size(); ++i) sum_products_[i] += other.sum_products_[i];
  count_ += other.count_;
}

std::vector<double> GaussianFit::mean() const {
  std::vector<double> m(dimension_);
  for (int i = 0; i < dimension_; ++i) m[i] = count_ ? sum_[i] / count_ : 0.0;
  return m;
}

std::vector<double> GaussianFit::covariance() const {
  const std::vector<double> m = mean();
  std::vector<double> c(static_cast<size_t>(dimension_) * dimension_, 0.0);
  if (count_ < 2) return c;
  for (int i = 0; i < dimension_; ++i)
    for (int j = 0; j < dimension_; ++j) {
      c[i * dimension_ + j] = (sum_products_[i * dimension_ + j] - count_ * m[i] * m[j]) / (count_ - 1);
    }
  return c;
}

void symmetric_eigen(const std::vector<double>& matrix, int d, std::vector<double>* out_values,
                     std::vector<double>* out_vectors) {
  std::vector<double> a = matrix;
  std::vector<double>& v = *out_vectors;
  v.assign(static_cast<size_t>(d) * d, 0.0);
  for (int i = 0; i < d; ++i) v[i * d + i] = 1.0;
  for (int sweep = 0; sweep < 100; ++sweep) {
    double off = 0;
    for (int p = 0; p < d; ++p)
      for (int q = p + 1; q < d; ++q) off += a[p * d + q] * a[p * d + q];
    if (off < 1e-22) break;
    for (int p = 0; p < d; ++p) {
      for (int q = p + 1; q < d; ++q) {
        const double apq = a[p * d + q];
        if (std::fabs(apq) < 1e-300) continue;
        const double theta = (a[q * d + q] - a[p * d + p]) / (2 * apq);
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (int k = 0; k < d; ++k) {  // Rotate columns p and q.
          const double akp = a[k * d + p], akq = a[k * d + q];
          a[k * d + p] = c * akp - s * akq;
          a[k * d + q] = s * akp + c * akq;
        }
        for (int k = 0; k < d; ++k) {  // Rotate rows p and q.
          const double apk = a[p * d + k], aqk = a[q * d + k];
          a[p * d + k] = c * apk - s * aqk;
          a[q * d + k] = s * apk + c * aqk;
        }
        for (int k = 0; k < d; ++k) {
          const double vkp = v[k * d + p], vkq = v[k * d + q];
          v[k * d + p] = c * vkp - s * vkq;
          v[k * d + q] = s * vkp + c * vkq;
        }
      }
    }
  }
  out_values->resize(d);
  for (int i = 0; i < d; ++i) (*out_values)[i] = a[i * d + i];
}

double frechet_distance(const std::vector<double>& mean_a, const std::vector<double>& cov_a,
                        const std::vector<double>& mean_b, const std::vector<double>& cov_b) {
  const int d = static_cast<int>(mean_a.size());
  double distance = 0;
  for (int i = 0; i < d; ++i) distance += (mean_a[i] - mean_b[i]) * (mean_a[i] - mean_b[i]);
  const std::vector<double> root_a = matrix_sqrt(cov_a, d);
  const std::vector<double> inner = multiply(multiply(root_a, cov_b, d), root_a, d);
  const std::vector<double> root_inner = matrix_sqrt(inner, d);
  for (int i = 0; i < d; ++i) distance += cov_a[i * d + i] + cov_b[i * d + i] - 2 * root_inner[i * d + i];
  return distance;
}

}  // namespace motionstyle
