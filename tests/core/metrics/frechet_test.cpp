#include "core/metrics/frechet.h"

#include <gtest/gtest.h>

#include <random>

namespace motionstyle {
namespace {

TEST(Frechet, EigenDecompositionReconstructsTheMatrix) {
  const std::vector<double> m = {4, 1, 0.5, 1, 3, 0.2, 0.5, 0.2, 2};
  std::vector<double> values, vectors;
  symmetric_eigen(m, 3, &values, &vectors);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double r = 0;
      for (int k = 0; k < 3; ++k) r += vectors[i * 3 + k] * values[k] * vectors[j * 3 + k];
      EXPECT_NEAR(r, m[i * 3 + j], 1e-9);
    }
}

TEST(Frechet, KnownAnswersForGaussians) {
  // Same covariance: only the means count. Diagonal covariances: sum of (sqrt a - sqrt b)^2.
  EXPECT_NEAR(frechet_distance({0, 0}, {1, 0, 0, 1}, {3, 4}, {1, 0, 0, 1}), 25.0, 1e-9);
  EXPECT_NEAR(frechet_distance({0, 0}, {4, 0, 0, 9}, {0, 0}, {1, 0, 0, 1}), 1.0 + 4.0, 1e-9);
  EXPECT_NEAR(frechet_distance({1}, {2}, {1}, {2}), 0.0, 1e-9);
}

TEST(Frechet, FitOfSamplesApproachesTheTruth) {
  std::mt19937 rng(4);
  std::normal_distribution<float> n;
  GaussianFit a(2), b(2);
  for (int i = 0; i < 20000; ++i) {
    const float x[2] = {n(rng), 2 * n(rng)};
    const float y[2] = {n(rng) + 1, 2 * n(rng)};
    a.add(x);
    b.add(y);
  }
  EXPECT_NEAR(a.covariance()[3], 4.0, 0.15);
  EXPECT_NEAR(frechet_distance(a.mean(), a.covariance(), b.mean(), b.covariance()), 1.0, 0.1);
}

}  // namespace
}  // namespace motionstyle
