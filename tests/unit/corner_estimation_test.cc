// Output feedback on every vehicle model: the production sensors read the body points'
// kinematics, the one Kalman design written against the VehicleModel concept reproduces the
// half car's hand-written model and the quarter car's textbook matrices, its filter has the
// error covariance it predicts on its own model, and the full car with the estimate runs as the
// half car does with its own.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "support/estimation_error_stats.h"
#include "suspsim/estimation/corner_kalman_design.h"
#include "suspsim/estimation/kalman_filter.h"
#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/io/run_case.h"
#include "suspsim/io/scenario_io.h"
#include "suspsim/sensing/corner_sensor_truth.h"
#include "suspsim/simulation/vehicle_sensing_blocks.h"

namespace suspsim {
namespace {

// max |a - b| over max |b|.
double RelativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  EXPECT_EQ(a.rows(), b.rows());
  EXPECT_EQ(a.cols(), b.cols());
  const double scale = b.cwiseAbs().maxCoeff();
  return (a - b).cwiseAbs().maxCoeff() / (scale > 0.0 ? scale : 1.0);
}

TEST(CornerKalmanDesign, TheHalfCarIsTheHandWrittenModel) {
  const HalfCarParams p;  // the paper's car
  VehicleSensorConfig sensors;
  sensors.wheel_accelerometers = true;
  const EstimatorConfig e;
  const ContinuousEstimatorModel generic =
      CornerEstimatorModel(HalfCar(p, MomentArms::kConstant), sensors, e);
  const ContinuousEstimatorModel hand = LinearEstimatorModel(p, sensors, e);
  // central differences of a model linear but for sin(psi): rounding only
  EXPECT_LT(RelativeDifference(generic.a, hand.a), 1e-9);
  EXPECT_LT(RelativeDifference(generic.b, hand.b), 1e-9);
  EXPECT_LT(RelativeDifference(generic.g, hand.g), 1e-12);
  EXPECT_LT(RelativeDifference(generic.c, hand.c), 1e-9);
  EXPECT_LT(RelativeDifference(generic.d, hand.d), 1e-9);
  const KalmanDesign k_generic =
      DesignCornerKalman(HalfCar(p, MomentArms::kConstant), sensors, e, 1e-3);
  const KalmanDesign k_hand = DesignKalman(p, sensors, e, 1e-3);
  EXPECT_EQ(k_generic.channels, k_hand.channels);
  EXPECT_LT(RelativeDifference(k_generic.gain, k_hand.gain), 1e-7);
  EXPECT_LT(RelativeDifference(k_generic.filtered_covariance, k_hand.filtered_covariance), 1e-7);
}

TEST(CornerKalmanDesign, TheQuarterCarHasTheTextbookMatrices) {
  const QuarterCarParams p;
  const double ms = p.sprung_mass_kg, mu = p.unsprung_mass_kg;
  const double ks = p.spring_N_per_m, cs = p.damper_Ns_per_m;
  const double kt = p.tire_stiffness_N_per_m, ct = p.tire_damping_Ns_per_m;
  SensorConfigOf<QuarterCar> sensors;
  sensors.wheel_accelerometers = true;
  const EstimatorConfig e;
  const ContinuousEstimatorModel m = CornerEstimatorModel(QuarterCar(p), sensors, e);
  ASSERT_EQ(m.a.rows(), 6);  // z_s, z_s', z_u, z_u', z_r, r_v
  const double w_c = 2.0 * kPi * e.road_cutoff_cycle_per_m * e.road_speed_m_per_s;
  Eigen::MatrixXd a(4, 6);
  // z_r' = r_v - w_c z_r enters through the tire damper
  a << 0, 1, 0, 0, 0, 0,                           //
      -ks / ms, -cs / ms, ks / ms, cs / ms, 0, 0,  //
      0, 0, 0, 1, 0, 0,                            //
      ks / mu, cs / mu, -(ks + kt) / mu, -(cs + ct) / mu, (kt - w_c * ct) / mu, ct / mu;
  EXPECT_LT(RelativeDifference(m.a.topRows(4), a), 1e-9);
  // the road: z_r' = r_v - w_c z_r, r_v' = w_h (q w - r_v)
  const double w_h = 2.0 * kPi * e.road_velocity_cutoff_cycle_per_m * e.road_speed_m_per_s;
  const double q = kPi * 0.1 * std::sqrt(2.0 * e.road_roughness_m3 * e.road_speed_m_per_s);
  Eigen::MatrixXd road = Eigen::MatrixXd::Zero(2, 6);
  road << 0, 0, 0, 0, -w_c, 1,  //
      0, 0, 0, 0, 0, -w_h;
  EXPECT_LT(RelativeDifference(m.a.bottomRows(2), road), 1e-15);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(6);
  g(5) = w_h * q;
  EXPECT_LT(RelativeDifference(m.g, g), 1e-15);
  Eigen::VectorXd b(6);
  b << 0, 1 / ms, 0, -1 / mu, 0, 0;
  EXPECT_LT(RelativeDifference(m.b, b), 1e-9);
  // body accelerometer, ride height, wheel accelerometer
  ASSERT_EQ(m.c.rows(), 3);
  EXPECT_LT(RelativeDifference(m.c.row(0), m.a.row(1)), 1e-12);
  Eigen::RowVectorXd ride(6);
  ride << 1, 0, -1, 0, 0, 0;
  EXPECT_LT(RelativeDifference(m.c.row(1), ride), 1e-9);
  EXPECT_LT(RelativeDifference(m.c.row(2), m.a.row(3)), 1e-12);
  Eigen::VectorXd d(3);
  d << 1 / ms, 0, -1 / mu;
  EXPECT_LT(RelativeDifference(m.d, d), 1e-9);
  // without the wheel accelerometer its row is gone
  sensors.wheel_accelerometers = false;
  EXPECT_EQ(CornerEstimatorModel(QuarterCar(p), sensors, e).c.rows(), 2);
}

TEST(CornerKalmanDesign, TheFullCarReadsEachCornersBodyPoint) {
  FullCarParams p;
  p.anti_roll_front_N_per_m = 20000.0;  // couples the corners of an axle
  p.track_rear_m = 1.6;
  const FullCar car(p, MomentArms::kConstant);
  SensorConfigOf<FullCar> sensors;
  sensors.wheel_accelerometers = true;
  const ContinuousEstimatorModel m = CornerEstimatorModel(car, sensors, EstimatorConfig{});
  ASSERT_EQ(m.a.rows(), 14 + 8);
  ASSERT_EQ(m.c.rows(), 12);
  for (int i = 0; i < 4; ++i) {
    const double xi = car.LongitudinalArm(i), yi = car.LateralArm(i);
    // the body point z_s - x_i theta + y_i phi, its acceleration, the wheel's
    const Eigen::RowVectorXd accel = m.a.row(FullCar::kHeaveRate) -
                                     xi * m.a.row(FullCar::kPitchRate) +
                                     yi * m.a.row(FullCar::kRollRate);
    EXPECT_LT(RelativeDifference(m.c.row(i), accel), 1e-9) << "corner " << i;
    Eigen::RowVectorXd ride = Eigen::RowVectorXd::Zero(22);
    ride(FullCar::kHeave) = 1.0;
    ride(FullCar::kPitchAngle) = -xi;
    ride(FullCar::kRollAngle) = yi;
    ride(FullCar::kWheel0 + 2 * i) = -1.0;
    EXPECT_LT(RelativeDifference(m.c.row(4 + i), ride), 1e-9) << "corner " << i;
    EXPECT_LT(RelativeDifference(m.c.row(8 + i), m.a.row(FullCar::kWheel0 + 2 * i + 1)), 1e-12);
    // each actuator acts on its own wheel only
    for (int w = 0; w < 4; ++w) {
      const double expected = w == i ? -1.0 / p.unsprung_mass_kg[static_cast<std::size_t>(i)] : 0.0;
      EXPECT_NEAR(m.b(FullCar::kWheel0 + 2 * i + 1, w), expected, 1e-9);
    }
  }
}

// The body point over corner i along a motion of constant angular accelerations: its height's
// second difference in time is what the accelerometer reads (the exact kinematics).
TEST(CornerSensorTruth, TheFullCarsBodyAccelerometerIsTheSecondDerivativeOfItsPoint) {
  FullCarParams p;
  p.track_front_m = 1.4;
  const FullCar car(p, MomentArms::kExactCos);
  const double theta0 = 0.08, theta_rate = -0.9, theta_acc = 3.0;
  const double phi0 = -0.06, phi_rate = 1.1, phi_acc = -2.0;
  const double z0 = 0.02, z_rate = 0.3, z_acc = 1.5;
  const auto height = [&](int i, double t) {
    const double z = z0 + z_rate * t + 0.5 * z_acc * t * t;
    const double theta = theta0 + theta_rate * t + 0.5 * theta_acc * t * t;
    const double phi = phi0 + phi_rate * t + 0.5 * phi_acc * t * t;
    return z - car.LongitudinalArm(i) * std::sin(theta) + car.LateralArm(i) * std::sin(phi);
  };
  FullCar::State x{}, x_dot{};
  x[FullCar::kHeave] = z0;
  x[FullCar::kHeaveRate] = z_rate;
  x[FullCar::kPitchAngle] = theta0;
  x[FullCar::kPitchRate] = theta_rate;
  x[FullCar::kRollAngle] = phi0;
  x[FullCar::kRollRate] = phi_rate;
  x_dot[FullCar::kHeaveRate] = z_acc;
  x_dot[FullCar::kPitchRate] = theta_acc;
  x_dot[FullCar::kRollRate] = phi_acc;
  x[FullCar::kWheel0 + 2] = 0.01;      // corner 1's wheel
  x_dot[FullCar::kWheel0 + 7] = -4.0;  // corner 3's wheel acceleration
  const SensorReadingOf<FullCar> y = SensorTruth(car, x, x_dot);
  const double h = 1e-4;
  for (int i = 0; i < 4; ++i) {
    const double second = (height(i, h) - 2.0 * height(i, 0.0) + height(i, -h)) / (h * h);
    EXPECT_NEAR(y[static_cast<std::size_t>(i)], second, 1e-6) << "corner " << i;
    EXPECT_DOUBLE_EQ(y[static_cast<std::size_t>(4 + i)],
                     car.SuspensionOf(x).deflection_m[static_cast<std::size_t>(i)]);
  }
  EXPECT_DOUBLE_EQ(y[4 + 1], height(1, 0.0) - 0.01);
  EXPECT_DOUBLE_EQ(y[8 + 3], -4.0);
  EXPECT_DOUBLE_EQ(y[8 + 0], 0.0);
}

// The filter against its own model, as the half car's (kalman_filter_test.cc): on a noise-only
// run whose truth is the nominal discrete model, the error's covariance within 10 % of P+ on
// every state and its mean within 3 standard errors (batch means). 100 Hz, 1e5 periods: some
// 1400 correlation times of the road levels.
template <class Model>
void CheckAgainstOwnModel(const Model& model) {
  using Estimator = CornerKalmanEstimator<Model>;
  using Filter = typename Estimator::Filter;
  constexpr int n = Filter::kN;
  constexpr int p = 3 * kCornersOf<Model>;
  constexpr int nu = kCornersOf<Model>;
  constexpr double period = 1e-2;
  constexpr int steps = 100000;
  SensorConfigOf<Model> sensors;
  sensors.wheel_accelerometers = true;
  const KalmanDesign k = DesignCornerKalman(model, sensors, EstimatorConfig{}, period);
  ASSERT_EQ(k.channels.size(), std::size_t{p});
  Filter filter(k);
  std::mt19937_64 engine(21);
  std::normal_distribution<double> normal;
  const auto root = [](const Eigen::MatrixXd& s) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(s);
    return Eigen::MatrixXd(eig.eigenvectors() *
                           eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal());
  };
  const Eigen::Matrix<double, n, n> q_root = root(k.q);
  const Eigen::Matrix<double, p, p> r_root = root(k.r);
  const Eigen::Matrix<double, n, n> a = k.a;
  const Eigen::Matrix<double, n, nu> b = k.b;
  const Eigen::Matrix<double, p, n> c = k.c;
  const Eigen::Matrix<double, p, nu> d = k.d;
  const auto draw = [&](auto& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) v(i) = normal(engine);
  };
  const int settle = static_cast<int>(std::lround(10.0 / period));
  constexpr int kBatches = 50;
  Eigen::Matrix<double, n, 1> x = Eigen::Matrix<double, n, 1>::Zero();
  filter.Start(typename Model::State{});
  Eigen::Matrix<double, nu, 1> u_prev = Eigen::Matrix<double, nu, 1>::Zero();
  testing::EstimationErrorStats<n> stats(steps, kBatches);
  Eigen::Matrix<double, n, 1> w;
  Eigen::Matrix<double, p, 1> v;
  for (int step = 0; step < settle + steps; ++step) {
    const double t = period * step;
    draw(w);
    draw(v);
    if (step > 0) x = a * x + b * u_prev + q_root * w;
    const Eigen::Matrix<double, p, 1> y = c * x + d * u_prev + r_root * v;
    typename Filter::Reading reading{};
    for (int i = 0; i < p; ++i) reading[static_cast<std::size_t>(i)] = y(i);
    filter.Update(reading);
    // a known command per actuator, so that B and D are exercised
    Eigen::Matrix<double, nu, 1> u;
    for (int i = 0; i < nu; ++i) u(i) = 500.0 * std::sin(2.0 * kPi * (0.7 + 0.4 * i) * t);
    filter.SetCommand(u);
    u_prev = u;
    if (step < settle) continue;
    stats.Add(step - settle, filter.estimate() - x);
  }
  stats.Expect(k.filtered_covariance, 0.10);
}

TEST(CornerKalmanFilter, QuarterCarErrorCovarianceMatchesTheFilter) {
  CheckAgainstOwnModel(QuarterCar(QuarterCarParams{}));
}
TEST(CornerKalmanFilter, FullCarErrorCovarianceMatchesTheFilter) {
  FullCarParams p;
  p.anti_roll_rear_N_per_m = 15000.0;
  CheckAgainstOwnModel(FullCar(p, MomentArms::kConstant));
}

// The sensors' stage: at rest with no noise the readings are the biases, quantised; the noise
// of an unused wheel channel is never drawn.
TEST(CornerSensors, BiasResolutionAndOnlyTheUsedChannelsNoisy) {
  SensorConfigOf<QuarterCar> config;
  config.bias = {0.013, -0.002, 0.7};
  config.resolution = {0.01, 0.0, 0.0};
  SensorConfig shared;
  CornerSensors<QuarterCar> sensors(QuarterCar(QuarterCarParams{}), config, shared, 1e-3);
  sensors.Start({});
  const SensorReadingOf<QuarterCar> y = sensors.Measure(0.0, {}, {});
  EXPECT_NE(y[1], -0.002);  // noisy
  EXPECT_EQ(y[2], 0.7);     // the wheel accelerometer is not used: bias only, no noise
  EXPECT_NEAR(y[0] / 0.01, std::round(y[0] / 0.01), 1e-9);  // on the 0.01 grid
}

// The full car with the estimate runs as the half car does with its own: the same car (the
// axles shared by their corners), sensors of the axle's noise at each corner, the deployment
// chain with each corner's actuator limits half an axle's. Not equal (the full car's filter has
// a road under each of four wheels, two sensors per axle, and noise draws of its own), so within
// 10 % on what the estimate governs, the body's accelerations, for three noise seeds
// (measured with seed 1: 2.2 % and 0.4 %). Backstepping saturates in this chain (its RMS z_s''
// some 6 m/s^2), so the check sees the chain too:
// with the axle's limits at each of the four corners the full car has twice the force and its
// heave acceleration differs by 43 %.
TEST(CornerEstimation, TheFullCarWithTheEstimateRunsAsTheHalfCar) {
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    Scenario half = DeployedVariant(BuiltinScenario("paper"));
    half.sensors.seed = seed;
    half.controller.kind = ControllerKind::kBackstepping;
    half.simulation.duration_s = 10.0;
    half.metric_windows = {TimeWindow{"5.5-10s", 5.5, 10.0}};
    Scenario full = half;
    full.model = VehicleModelKind::kFull;
    full.full.nominal = SymmetricFullCar(half.nominal, 400.0, 1.5, 1.5);
    full.full.truth = SymmetricFullCar(half.truth, 400.0, 1.5, 1.5);
    full.sensors.vehicle = VehicleSensorConfig{};
    const VehicleSensorConfig& axle = half.sensors.vehicle;
    full.full.sensors.wheel_accelerometers = axle.wheel_accelerometers;
    for (int kind = 0; kind < 3; ++kind) {
      for (int corner = 0; corner < 4; ++corner) {
        const auto from = static_cast<std::size_t>(2 * kind + corner / 2);
        const auto to = static_cast<std::size_t>(4 * kind + corner);
        full.full.sensors.noise_std[to] = axle.noise_std[from];
        full.full.sensors.resolution[to] = axle.resolution[from];
      }
    }
    // four actuators where the half car has two: each corner's limits are half an axle's
    full.actuators.max_force_N = 0.5 * half.actuators.max_force_N;
    full.actuators.max_rate_N_per_s = 0.5 * half.actuators.max_rate_N_per_s;
    const CaseRun h = RunCase(half);
    const CaseRun f = RunCase(full);
    ASSERT_TRUE(h.status.ok());
    ASSERT_TRUE(f.status.ok());
    const WindowMetrics& hw = h.report.windows.at(0);
    const ModelWindowMetrics& fw = f.report.model_windows.at(0);
    EXPECT_NEAR(fw.At("rms_z_s_ddot_m_per_s2") / hw.rms_zs_ddot_m_per_s2, 1.0, 0.10)
        << "seed " << seed;
    EXPECT_NEAR(fw.At("rms_theta_ddot_rad_per_s2") / hw.rms_pitch_ddot_rad_per_s2, 1.0, 0.10)
        << "seed " << seed;
  }
}

// The exact state delayed by the sensors (sensors.delay_s, the quarter and the full car's one
// sensing option without the filter): for a memoryless law regulating to rest from rest,
// reading the state two periods late is computing on time and acting two periods late, so the
// run equals the one with computation_delay_periods = 2, sample by sample; and it is not the
// run without delay.
TEST(CornerEstimation, ASensorDelayOfTheStateIsAComputationDelayForAMemorylessLaw) {
  for (const char* file : {"/scenarios/quarter/paper.toml", "/scenarios/full/paper.toml"}) {
    Scenario s = LoadScenarioFile(std::string(SUSPSIM_SOURCE_DIR) + file);
    s.controller.kind = ControllerKind::kBackstepping;
    s.simulation.duration_s = 3.0;
    s.simulation.control_period_s = 1e-3;
    Scenario sensed = s;
    sensed.sensors.delay_s = 2e-3;
    Scenario computed = s;
    computed.simulation.computation_delay_periods = 2;
    CaseOptions keep;
    keep.keep_trajectory = true;
    const CaseRun a = RunCase(sensed, keep);
    const CaseRun b = RunCase(computed, keep);
    const CaseRun none = RunCase(s, keep);
    ASSERT_TRUE(a.status.ok()) << file;
    ASSERT_TRUE(b.status.ok()) << file;
    ASSERT_EQ(a.model_trajectory.values.size(), b.model_trajectory.values.size());
    ASSERT_GT(a.model_trajectory.num_rows(), 3000u);
    const std::vector<double> za = a.model_trajectory.Column("z_s_ddot_m_per_s2");
    const std::vector<double> zb = b.model_trajectory.Column("z_s_ddot_m_per_s2");
    const std::vector<double> z0 = none.model_trajectory.Column("z_s_ddot_m_per_s2");
    double scale = 0.0, worst = 0.0, off = 0.0;
    for (std::size_t k = 0; k < za.size(); ++k) {
      scale = std::max(scale, std::abs(zb[k]));
      worst = std::max(worst, std::abs(za[k] - zb[k]));
      off = std::max(off, std::abs(za[k] - z0[k]));
    }
    EXPECT_LE(worst, 1e-9 * scale) << file;
    EXPECT_GT(off, 1e-3 * scale) << file;
  }
}

// A scenario file of the full car carries its own sensors, saved and loaded unchanged.
TEST(CornerEstimation, TheFullCarsSensorsRoundTripThroughTheFile) {
  Scenario s = DeployedVariant(BuiltinScenario("paper"));
  s.model = VehicleModelKind::kFull;
  s.sensors.vehicle = VehicleSensorConfig{};
  s.provenance.clear();
  s.full.sensors.wheel_accelerometers = true;
  s.full.sensors.noise_std[5] = 7e-4;
  s.full.sensors.bias[2] = 0.02;
  s.full.sensors.resolution[11] = 0.05;
  const std::string text = SaveScenarioToString(s);
  EXPECT_NE(text.find("ride_height_fr_m = 0.0007"), std::string::npos);
  const Scenario back = LoadScenarioString(text, "round_trip.toml");
  EXPECT_EQ(back.full.sensors, s.full.sensors);
  EXPECT_EQ(back.sensors.feedback, Feedback::kEstimated);
}

}  // namespace
}  // namespace suspsim
