// Fréchet distance between Gaussians fitted to feature vectors (FMD, the paper's §5.1).
#pragma once

#include <vector>

namespace motionstyle {

// Mean and covariance of d-dimensional samples, accumulated one vector at a time.
class GaussianFit {
 public:
  explicit GaussianFit(int dimension = 0);
  void add(const float* sample);
  void add(const GaussianFit& other);
  long count() const { return count_; }
  int dimension() const { return dimension_; }
  std::vector<double> mean() const;
  std::vector<double> covariance() const;  // d x d, row-major, divided by n - 1.

 private:
  int dimension_;
  long count_ = 0;
  std::vector<double> sum_, sum_products_;
};

// |mu_a - mu_b|^2 + tr(S_a + S_b - 2 (S_a^1/2 S_b S_a^1/2)^1/2).
double frechet_distance(const std::vector<double>& mean_a, const std::vector<double>& cov_a,
                        const std::vector<double>& mean_b, const std::vector<double>& cov_b);

// Eigen-decomposition of a symmetric d x d matrix (cyclic Jacobi): eigenvalues, and
// eigenvectors as the columns of a row-major matrix.
void symmetric_eigen(const std::vector<double>& matrix, int d, std::vector<double>* out_values,
                     std::vector<double>* out_vectors);

}  // namespace motionstyle
