#pragma once
// The statistics of an estimator's error over a noise-only run, against the covariance the
// filter predicts: the sample covariance of every state's error, and its mean against the
// standard error from batch means (the errors are correlated in time, so the naive standard
// error would be too small).
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>
#include <Eigen/Core>

namespace suspsim::testing {

/// N states, fixed sizes: Add allocates nothing, so that millions of steps stay cheap under
/// sanitizers.
template <int N>
class EstimationErrorStats {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;
  EstimationErrorStats(int steps, int batches)
      : batch_means_(Eigen::MatrixXd::Zero(N, batches)),
        steps_(steps),
        per_batch_(steps / batches) {
    if (batches < 2 || steps % batches != 0) {
      throw std::invalid_argument("EstimationErrorStats: steps must be a multiple of batches >= 2");
    }
  }

  /// The error of sample `k` (0 .. steps - 1).
  void Add(int k, const Vector& e) {
    sum_ += e;
    sum_sq_ += e * e.transpose();
    batch_means_.col(k / per_batch_) += e / per_batch_;
  }

  /// Every state's error variance within `variance_tolerance` of covariance's diagonal, and its
  /// mean within 3 standard errors.
  void Expect(const Eigen::MatrixXd& covariance, double variance_tolerance) const {
    const Vector mean = sum_ / steps_;
    const Eigen::MatrixXd cov = sum_sq_ / steps_ - mean * mean.transpose();
    const auto batches = static_cast<double>(batch_means_.cols());
    for (int i = 0; i < N; ++i) {
      EXPECT_NEAR(cov(i, i) / covariance(i, i), 1.0, variance_tolerance) << "state " << i;
      const Eigen::ArrayXd batch = batch_means_.row(i).array();
      const double se = std::sqrt((batch - batch.mean()).square().sum() / (batches - 1) / batches);
      EXPECT_LT(std::abs(mean(i)), 3.0 * se) << "state " << i << " mean " << mean(i);
    }
  }

 private:
  Vector sum_ = Vector::Zero();
  Eigen::Matrix<double, N, N> sum_sq_ = Eigen::Matrix<double, N, N>::Zero();
  Eigen::MatrixXd batch_means_;
  int steps_;
  int per_batch_;
};

}  // namespace suspsim::testing
