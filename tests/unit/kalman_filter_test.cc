// The Kalman filter of the half car (estimation/): the Riccati solver on cases with a closed
// form, the design's identities, and the filter against its own model: on a noise-only run
// whose truth is the nominal discrete model, the estimation error must have the covariance the
// filter predicts and no bias. (The gain against scipy's solver is tests/independent.)
#include "suspsim/estimation/kalman_filter.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "support/estimation_error_stats.h"
#include "suspsim/base/units.h"
#include "suspsim/estimation/kalman_design.h"
#include "suspsim/estimation/riccati.h"
#include "suspsim/simulation/half_car_blocks.h"

namespace suspsim {
namespace {

double DareResidual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& q,
                    const Eigen::MatrixXd& r, const Eigen::MatrixXd& x) {
  const Eigen::MatrixXd axb = a.transpose() * x * b;
  const Eigen::MatrixXd rhs =
      a.transpose() * x * a - axb * (r + b.transpose() * x * b).inverse() * axb.transpose() + q;
  return (x - rhs).norm() / x.norm();
}

TEST(Riccati, ScalarCaseIsTheGoldenRatio) {
  // x = x - x^2 / (1 + x) + 1  <=>  x^2 = x + 1: the positive root (1 + sqrt 5) / 2.
  const Eigen::MatrixXd one = Eigen::MatrixXd::Identity(1, 1);
  const Eigen::MatrixXd x = SolveDiscreteRiccati(one, one, one, one);
  EXPECT_NEAR(x(0, 0), 0.5 * (1.0 + std::sqrt(5.0)), 1e-13);
}

TEST(Riccati, DoubleIntegratorSatisfiesTheEquationAndStabilises) {
  const double h = 0.01;
  Eigen::MatrixXd a(2, 2), b(2, 1);
  a << 1.0, h, 0.0, 1.0;
  b << 0.5 * h * h, h;
  const Eigen::MatrixXd q = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::MatrixXd r = 0.1 * Eigen::MatrixXd::Identity(1, 1);
  const Eigen::MatrixXd x = SolveDiscreteRiccati(a, b, q, r);
  EXPECT_LT(DareResidual(a, b, q, r, x), 1e-12);
  // The closed loop A - B K of the regulator is stable.
  const Eigen::MatrixXd k = (r + b.transpose() * x * b).inverse() * b.transpose() * x * a;
  const Eigen::VectorXcd eig = (a - b * k).eigenvalues();
  for (Eigen::Index i = 0; i < eig.size(); ++i) EXPECT_LT(std::abs(eig(i)), 1.0);
}

TEST(Riccati, AModeNobodySeesOnTheUnitCircleHasNoStabilisingSolution) {
  // An undamped integrator that no input reaches and Q does not weigh.
  Eigen::MatrixXd a(2, 2), b(2, 1), q(2, 2);
  a << 1.0, 0.0, 0.0, 0.5;
  b << 0.0, 1.0;
  q << 0.0, 0.0, 0.0, 1.0;
  const Eigen::MatrixXd r = Eigen::MatrixXd::Identity(1, 1);
  EXPECT_THROW(SolveDiscreteRiccati(a, b, q, r), std::runtime_error);
}

TEST(Riccati, MismatchedShapesAreRejected) {
  EXPECT_THROW(
      SolveDiscreteRiccati(Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(3, 1),
                           Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(1, 1)),
      std::invalid_argument);
}

KalmanDesign PaperDesign(bool wheel_accelerometers, double force_noise_N) {
  VehicleSensorConfig sensors;
  sensors.wheel_accelerometers = wheel_accelerometers;
  EstimatorConfig estimator;
  estimator.force_noise_std_N = force_noise_N;
  return DesignKalman(HalfCarParams{}, sensors, estimator, 1e-3);
}

TEST(KalmanDesign, TheContinuousModelHasTheHalfCarsModes) {
  // The plant block of A is eq. (3) linearised: its eigenvalues are the car's (the body modes
  // near 1 Hz, the wheel hops near 6-7 Hz); the road levels decay at w_c = 2 pi n_c v, the
  // road velocities at w_h = 2 pi n_h v.
  const ContinuousEstimatorModel m =
      LinearEstimatorModel(HalfCarParams{}, VehicleSensorConfig{}, EstimatorConfig{});
  const Eigen::VectorXcd eig = m.a.eigenvalues();
  int body = 0, wheel = 0, road = 0;
  for (Eigen::Index i = 0; i < eig.size(); ++i) {
    const double f_Hz = std::abs(eig(i)) / (2.0 * kPi);
    EXPECT_LT(eig(i).real(), 0.0);
    const bool real = std::abs(eig(i).imag()) < 1e-9;
    if (real && (std::abs(-eig(i).real() - 2.0 * kPi * 0.011 * 20.0) < 1e-9 ||
                 std::abs(-eig(i).real() - 2.0 * kPi * 2.0 * 20.0) < 1e-7)) {
      ++road;
    } else if (f_Hz > 0.5 && f_Hz < 2.0) {
      ++body;
    } else if (f_Hz > 4.0 && f_Hz < 10.0) {
      ++wheel;
    }
  }
  EXPECT_EQ(road, 4);
  EXPECT_EQ(body, 4);   // heave and pitch, each a complex pair
  EXPECT_EQ(wheel, 4);  // front and rear wheel hop
}

// The filter's model is the plant's: at a small state, road and command, A xi + B u is the
// plant's right-hand side with the road heights and velocities of the road states
// (z_r' = r_v - w_c z_r), and C xi + D u is what the sensors read of the true car.
TEST(KalmanDesign, TheModelIsThePlantAndItsSensors) {
  const HalfCarParams p{};
  VehicleSensorConfig sensors;
  sensors.wheel_accelerometers = true;
  const EstimatorConfig estimator{};
  const ContinuousEstimatorModel m = LinearEstimatorModel(p, sensors, estimator);
  const double w_c = 2.0 * kPi * estimator.road_cutoff_cycle_per_m * estimator.road_speed_m_per_s;
  Eigen::VectorXd xi(kNumEstimatorStates);
  xi << 2e-5, -3e-4, 1e-5, 2e-4, -4e-5, 5e-4, 3e-5, -6e-4, 1e-5, -2e-5, 3e-4, -1e-4;
  const Eigen::Vector2d u(3.0, -2.0);
  HalfCarState x{};
  for (int i = 0; i < kNumHalfCarStates; ++i) x[static_cast<std::size_t>(i)] = xi(i);
  const RoadInput road{xi(kRoadFrontState), xi(kRoadRearState),
                       xi(kRoadVelocityFrontState) - w_c * xi(kRoadFrontState),
                       xi(kRoadVelocityRearState) - w_c * xi(kRoadRearState)};
  const HalfCarState x_dot =
      CalcDerivatives(p, MomentArms::kConstant, x, road, WheelForces{u(0), u(1)});
  const Eigen::VectorXd model_dot = m.a * xi + m.b * u;
  for (int i = 0; i < kNumHalfCarStates; ++i) {
    EXPECT_NEAR(model_dot(i), x_dot[static_cast<std::size_t>(i)],
                1e-6 * std::abs(x_dot[static_cast<std::size_t>(i)]) + 1e-12)
        << kStateKeys[static_cast<std::size_t>(i)];
  }
  const VehicleReading truth = VehicleSensorTruth(p, x, x_dot);
  const Eigen::VectorXd model_y = m.c * xi + m.d * u;
  ASSERT_EQ(model_y.size(), kNumVehicleChannels);
  for (int ch = 0; ch < kNumVehicleChannels; ++ch) {
    EXPECT_NEAR(model_y(ch), truth[static_cast<std::size_t>(ch)],
                1e-6 * std::abs(truth[static_cast<std::size_t>(ch)]) + 1e-12)
        << kVehicleChannelKeys[static_cast<std::size_t>(ch)];
  }
}

TEST(KalmanDesign, GainAndCovariancesSatisfyTheirIdentities) {
  const KalmanDesign k = PaperDesign(true, 100.0);
  ASSERT_EQ(k.channels.size(), 6u);
  EXPECT_LT(DareResidual(k.a.transpose(), k.c.transpose(), k.q, k.r, k.predicted_covariance), 1e-9);
  // P+ = P - K C P, and the filter's error dynamics (I - K C) A are stable.
  const Eigen::MatrixXd p_plus = k.predicted_covariance - k.gain * k.c * k.predicted_covariance;
  EXPECT_LT((p_plus - k.filtered_covariance).norm() / k.filtered_covariance.norm(), 1e-9);
  const Eigen::MatrixXd error_dynamics =
      (Eigen::MatrixXd::Identity(kNumEstimatorStates, kNumEstimatorStates) - k.gain * k.c) * k.a;
  const Eigen::VectorXcd eig = error_dynamics.eigenvalues();
  for (Eigen::Index i = 0; i < eig.size(); ++i) EXPECT_LT(std::abs(eig(i)), 1.0);
  // A longer period: Ad(2T) = Ad(T)^2 (exact discretisation).
  const KalmanDesign k2 = DesignKalman(
      HalfCarParams{}, VehicleSensorConfig{.wheel_accelerometers = true}, EstimatorConfig{}, 2e-3);
  EXPECT_LT((k2.a - k.a * k.a).norm(), 1e-12 * k2.a.norm() + 1e-14);
  EXPECT_LT((k2.b - (k.a * k.b + k.b)).norm(), 1e-10 * k2.b.norm());
}

// X with A X + X A' + S = 0 (continuous Lyapunov), or X = A X A' + S (discrete Stein), by
// the Kronecker form: small (12 states, 144 unknowns) and independent of SLICOT.
Eigen::MatrixXd Lyapunov(const Eigen::MatrixXd& a, const Eigen::MatrixXd& s, bool discrete) {
  const Eigen::Index n = a.rows();
  const Eigen::MatrixXd eye = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd kron(n * n, n * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      // vec(A X B') = (B kron A) vec(X), column-major vec
      kron.block(i * n, j * n, n, n) =
          discrete ? Eigen::MatrixXd(a(i, j) * a) : Eigen::MatrixXd(a(i, j) * eye + eye(i, j) * a);
    }
  }
  const Eigen::MatrixXd lhs =
      discrete ? Eigen::MatrixXd(Eigen::MatrixXd::Identity(n * n, n * n) - kron) : kron;
  const Eigen::VectorXd rhs =
      (discrete ? 1.0 : -1.0) * Eigen::Map<const Eigen::VectorXd>(s.data(), n * n);
  const Eigen::VectorXd x = lhs.fullPivLu().solve(rhs);
  return Eigen::Map<const Eigen::MatrixXd>(x.data(), n, n);
}

// Van Loan's Q_d is the exact noise of one period: the discrete model's stationary covariance
// (X = A_d X A_d' + Q_d) equals the continuous one (A X + X A' + G G' = 0), and the road
// height's variance is the closed form of its two-corner model,
// q^2 w_h / (2 w_c (w_c + w_h)).
TEST(KalmanDesign, VanLoanNoiseKeepsTheContinuousStationaryCovariance) {
  EstimatorConfig estimator;
  estimator.force_noise_std_N = 0.0;  // the continuous model has no force noise
  const KalmanDesign k = DesignKalman(HalfCarParams{}, VehicleSensorConfig{}, estimator, 1e-3);
  const ContinuousEstimatorModel m =
      LinearEstimatorModel(HalfCarParams{}, VehicleSensorConfig{}, estimator);
  const Eigen::MatrixXd continuous = Lyapunov(m.a, m.g * m.g.transpose(), false);
  const Eigen::MatrixXd discrete = Lyapunov(k.a, k.q, true);
  EXPECT_LT((continuous - discrete).norm() / continuous.norm(), 1e-6);
  const double v = estimator.road_speed_m_per_s;
  const double w_c = 2.0 * kPi * estimator.road_cutoff_cycle_per_m * v;
  const double w_h = 2.0 * kPi * estimator.road_velocity_cutoff_cycle_per_m * v;
  const double q = kPi * 0.1 * std::sqrt(2.0 * estimator.road_roughness_m3 * v);
  const double road_variance = q * q * w_h / (2.0 * w_c * (w_c + w_h));
  EXPECT_NEAR(continuous(kRoadFrontState, kRoadFrontState), road_variance, 1e-9 * road_variance);
  EXPECT_NEAR(discrete(kRoadRearState, kRoadRearState), road_variance, 1e-6 * road_variance);
}

// The filter is told the command as the actuators will deliver it: saturated at their limit.
TEST(KalmanFilter, TheEstimatorSaturatesTheCommandItIsTold) {
  const KalmanDesign k =
      DesignKalman(HalfCarParams{}, VehicleSensorConfig{}, EstimatorConfig{}, 1e-3);
  ActuatorConfig actuators;
  actuators.max_force_N = 6000.0;
  HalfCarKalmanEstimator told_too_much(k, actuators);
  HalfCarKalmanEstimator told_the_limit(k, actuators);
  KalmanFilter unlimited(k);
  for (auto* e : {&told_too_much, &told_the_limit}) e->Start(HalfCarState{});
  unlimited.Start(HalfCarState{});
  const VehicleReading y{};
  told_too_much.Estimate(0.0, y);
  told_the_limit.Estimate(0.0, y);
  unlimited.Update(y);
  told_too_much.Command(WheelForces{10000.0, -9000.0});
  told_the_limit.Command(WheelForces{6000.0, -6000.0});
  unlimited.Command(WheelForces{10000.0, -9000.0});
  const HalfCarState a = told_too_much.Estimate(1e-3, y);
  const HalfCarState b = told_the_limit.Estimate(1e-3, y);
  const HalfCarState c = unlimited.Update(y);
  for (std::size_t i = 0; i < kNumHalfCarStates; ++i) EXPECT_EQ(a[i], b[i]) << i;
  EXPECT_NE(a[kZsDot], c[kZsDot]);
}

TEST(KalmanDesign, RejectsASensorWithoutNoiseAndAContinuousLoop) {
  VehicleSensorConfig sensors;
  sensors.noise_std[kRideHeightRear] = 0.0;
  EXPECT_THROW(DesignKalman(HalfCarParams{}, sensors, EstimatorConfig{}, 1e-3),
               std::invalid_argument);
  EXPECT_THROW(DesignKalman(HalfCarParams{}, VehicleSensorConfig{}, EstimatorConfig{}, 0.0),
               std::invalid_argument);
  EstimatorConfig bad;
  bad.road_speed_m_per_s = -1.0;
  EXPECT_THROW(DesignKalman(HalfCarParams{}, VehicleSensorConfig{}, bad, 1e-3),
               std::invalid_argument);
}

// Draws from N(0, S) for a positive semi-definite S (Q of the road is of rank 2 plus the force
// term): S = V diag(l) V', x = V sqrt(l) n.
template <int N>
class GaussianDraw {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;
  GaussianDraw(const Eigen::MatrixXd& s, std::uint64_t seed) : engine_(seed) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(s);
    root_ = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  }
  Vector operator()() {
    Vector n;
    for (Eigen::Index i = 0; i < N; ++i) n(i) = normal_(engine_);
    return root_ * n;
  }

 private:
  Eigen::Matrix<double, N, N> root_;
  std::mt19937_64 engine_;
  std::normal_distribution<double> normal_;
};

// One noise-only run of `steps` periods after 10 s of settling (the slowest error mode, the
// road level, decays at w_c = 1.4 rad/s): the sample covariance of the error of every state
// within 10 % of the filter's P+, and its mean within 3 standard errors (batch means over 50
// batches: the errors are correlated in time, so the naive standard error would be too small).
void CheckAgainstOwnModel(double period_s, int steps) {
  VehicleSensorConfig sensors;
  sensors.wheel_accelerometers = true;
  const KalmanDesign k = DesignKalman(HalfCarParams{}, sensors, EstimatorConfig{}, period_s);
  ASSERT_EQ(k.channels.size(), std::size_t{kNumVehicleChannels});
  KalmanFilter filter(k);
  constexpr int n = kNumEstimatorStates;
  constexpr int p = kNumVehicleChannels;  // all six channels
  GaussianDraw<n> process(k.q, 11);
  GaussianDraw<p> measurement(k.r, 12);
  // fixed sizes: the loop allocates nothing, so that 4e6 steps stay cheap under sanitizers
  const Eigen::Matrix<double, n, n> a = k.a;
  const Eigen::Matrix<double, n, 2> b = k.b;
  const Eigen::Matrix<double, p, n> c = k.c;
  const Eigen::Matrix<double, p, 2> d = k.d;
  const int settle = static_cast<int>(std::lround(10.0 / period_s));
  constexpr int kBatches = 50;
  Eigen::Matrix<double, n, 1> x = Eigen::Matrix<double, n, 1>::Zero();
  filter.Start(HalfCarState{});
  Eigen::Vector2d u_prev = Eigen::Vector2d::Zero();
  testing::EstimationErrorStats<n> stats(steps, kBatches);
  for (int step = 0; step < settle + steps; ++step) {
    const double t = period_s * step;
    if (step > 0) x = a * x + b * u_prev + process();
    const Eigen::Matrix<double, p, 1> y = c * x + d * u_prev + measurement();
    VehicleReading reading{};
    for (std::size_t i = 0; i < k.channels.size(); ++i) {
      reading[static_cast<std::size_t>(k.channels[i])] = y(static_cast<Eigen::Index>(i));
    }
    filter.Update(reading);
    // a known command, so that B and D are exercised
    const Eigen::Vector2d u(600.0 * std::sin(2.0 * kPi * 1.3 * t), -400.0 * std::cos(kPi * t));
    filter.Command(WheelForces{u(0), u(1)});
    u_prev = u;
    if (step < settle) continue;
    stats.Add(step - settle, filter.estimate() - x);
  }
  stats.Expect(k.filtered_covariance, 0.10);
}

// 1e5 steps of 10 ms are 1000 s, some 1400 correlation times of the road level: the 10 % bound
// is then about 3 standard errors of a variance estimate. 1e5 steps of 1 ms (100 s) would
// leave the level states' variance with a standard error near 12 %, and 1e6 steps still leave
// the pitch (the difference of the two road levels) about 2 standard errors from the bound:
// at 1 kHz the same check runs 4e6 steps (4000 s).
TEST(KalmanFilter, ErrorCovarianceAndBiasMatchTheFilterAt100Hz) {
  CheckAgainstOwnModel(1e-2, 100000);
}
TEST(KalmanFilter, ErrorCovarianceAndBiasMatchTheFilterAt1kHz) {
  CheckAgainstOwnModel(1e-3, 4000000);
}

}  // namespace
}  // namespace suspsim
