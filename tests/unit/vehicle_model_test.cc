// The vehicle models against mechanics: M, C and K as written equal the Jacobian of the
// dynamics the simulator integrates; the undamped eigenfrequencies; the quarter car's transfer
// function from road velocity to body acceleration, analytically and through the closed loop;
// energy conservation without damping. The eigenfrequencies are also written for numpy
// (tests/python/modal_numpy_check.py) when SUSPSIM_MODAL_JSON names a file.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <span>
#include <string_view>
#include <type_traits>
#include <vector>

#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include "suspsim/actuation/ideal_actuation.h"
#include "suspsim/estimation/kalman_design.h"
#include "suspsim/simulation/closed_loop.h"
#include "suspsim/simulation/half_car_blocks.h"
#include "suspsim/simulation/simulation_config.h"
#include "suspsim/simulation/vehicle_sensing_blocks.h"
#include "suspsim/vehicle/full_car.h"
#include "suspsim/vehicle/half_car_model.h"
#include "suspsim/vehicle/quarter_car.h"
#include "suspsim/vehicle/vehicle_model.h"

namespace suspsim {
namespace {

static_assert(VehicleModel<QuarterCar>);
static_assert(VehicleModel<HalfCar>);
static_assert(VehicleModel<FullCar>);

// A full car with nothing symmetric and both anti-roll bars.
FullCarParams AsymmetricFullCar() {
  FullCarParams p;
  p.unsprung_mass_kg = {48.0, 52.0, 45.0, 55.0};
  p.spring_N_per_m = {7000.0, 8000.0, 9000.0, 9500.0};
  p.damper_Ns_per_m = {700.0, 800.0, 900.0, 950.0};
  p.tire_stiffness_N_per_m = {74000.0, 76000.0, 99000.0, 101000.0};
  p.tire_damping_Ns_per_m = {540.0, 560.0, 590.0, 610.0};
  p.track_front_m = 1.55;
  p.track_rear_m = 1.45;
  p.anti_roll_front_N_per_m = 12000.0;
  p.anti_roll_rear_N_per_m = 5000.0;
  return p;
}

FullCarParams Undamped(FullCarParams p) {
  p.damper_Ns_per_m = {0.0, 0.0, 0.0, 0.0};
  p.tire_damping_Ns_per_m = {0.0, 0.0, 0.0, 0.0};
  return p;
}

template <VehicleModel V>
constexpr int kStates = 2 * V::kDegreesOfFreedom;
template <VehicleModel V>
using StateMatrix = Eigen::Matrix<double, kStates<V>, kStates<V>>;

// The Jacobian of Derivatives at rest, by central differences (h = 1e-5: the models are linear
// but for the half car's sin psi, whose error at that h is 1.7e-11 relative).
template <VehicleModel V>
StateMatrix<V> Jacobian(const V& model) {
  constexpr double h = 1e-5;
  StateMatrix<V> a;
  for (int j = 0; j < kStates<V>; ++j) {
    typename V::State plus{}, minus{};
    plus[j] = h;
    minus[j] = -h;
    const auto fp = model.Derivatives(plus, {}, {});
    const auto fm = model.Derivatives(minus, {}, {});
    for (int i = 0; i < kStates<V>; ++i) a(i, j) = (fp[i] - fm[i]) / (2.0 * h);
  }
  return a;
}

// [0 I; -M^-1 K  -M^-1 C] in the interleaved layout (q_0, q_0', q_1, q_1', ...).
template <VehicleModel V>
StateMatrix<V> FromMatrices(const V& model) {
  constexpr int n = V::kDegreesOfFreedom;
  using Matrix = Eigen::Matrix<double, n, n>;
  const Matrix m_inv = model.MassMatrix().inverse();
  const Matrix mk = -m_inv * model.StiffnessMatrix();
  const Matrix mc = -m_inv * model.DampingMatrix();
  StateMatrix<V> a = StateMatrix<V>::Zero();
  for (int i = 0; i < n; ++i) {
    a(2 * i, 2 * i + 1) = 1.0;
    for (int j = 0; j < n; ++j) {
      a(2 * i + 1, 2 * j) = mk(i, j);
      a(2 * i + 1, 2 * j + 1) = mc(i, j);
    }
  }
  return a;
}

template <VehicleModel V>
void ExpectMatricesAreTheDynamics(const V& model) {
  const StateMatrix<V> from_dynamics = Jacobian(model);
  const StateMatrix<V> from_matrices = FromMatrices(model);
  const double scale = from_matrices.cwiseAbs().maxCoeff();
  for (int i = 0; i < kStates<V>; ++i) {
    for (int j = 0; j < kStates<V>; ++j) {
      EXPECT_NEAR(from_dynamics(i, j), from_matrices(i, j), 1e-9 * scale) << i << "," << j;
    }
  }
}

// Undamped angular eigenfrequencies (rad/s), ascending: from the dynamics (|Im| of the
// Jacobian's eigenvalues, each pair once) and from K v = w^2 M v.
template <VehicleModel V>
std::vector<double> FrequenciesOfDynamics(const V& model) {
  Eigen::EigenSolver<StateMatrix<V>> solver(Jacobian(model));
  std::vector<double> w;
  for (int i = 0; i < kStates<V>; ++i) {
    const double im = solver.eigenvalues()[i].imag();
    if (im > 0.0) w.push_back(im);
  }
  std::sort(w.begin(), w.end());
  return w;
}

template <VehicleModel V>
std::vector<double> FrequenciesOfMatrices(const V& model) {
  using Matrix = Eigen::Matrix<double, V::kDegreesOfFreedom, V::kDegreesOfFreedom>;
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> solver(model.StiffnessMatrix(),
                                                          model.MassMatrix());
  std::vector<double> w;
  for (int i = 0; i < V::kDegreesOfFreedom; ++i) w.push_back(std::sqrt(solver.eigenvalues()[i]));
  return w;
}

QuarterCarParams UndampedQuarter() {
  QuarterCarParams p;
  p.damper_Ns_per_m = 0.0;
  p.tire_damping_Ns_per_m = 0.0;
  return p;
}

HalfCarParams UndampedHalf() {
  HalfCarParams p;
  p.damper_front_Ns_per_m = p.damper_rear_Ns_per_m = 0.0;
  p.tire_damping_front_Ns_per_m = p.tire_damping_rear_Ns_per_m = 0.0;
  return p;
}

template <VehicleModel V>
nlohmann::json ModalJson(const V& model) {
  nlohmann::json j;
  const auto matrix = [](const auto& m) {
    nlohmann::json rows = nlohmann::json::array();
    for (int i = 0; i < m.rows(); ++i) {
      nlohmann::json row = nlohmann::json::array();
      for (int k = 0; k < m.cols(); ++k) row.push_back(m(i, k));
      rows.push_back(row);
    }
    return rows;
  };
  j["mass"] = matrix(model.MassMatrix());
  j["stiffness"] = matrix(model.StiffnessMatrix());
  j["frequencies_of_dynamics_rad_per_s"] = FrequenciesOfDynamics(model);
  return j;
}

TEST(VehicleModels, MatricesAreTheDynamicsTheSimulatorIntegrates) {
  ExpectMatricesAreTheDynamics(QuarterCar(QuarterCarParams{}));
  ExpectMatricesAreTheDynamics(HalfCar(HalfCarParams{}, MomentArms::kConstant));
  ExpectMatricesAreTheDynamics(HalfCar(HalfCarParams{}, MomentArms::kExactCos));
  HalfCarParams asymmetric;  // nothing equal front and rear
  asymmetric.spring_rear_N_per_m = 21000.0;
  asymmetric.damper_rear_Ns_per_m = 1900.0;
  asymmetric.unsprung_mass_rear_kg = 85.0;
  ExpectMatricesAreTheDynamics(HalfCar(asymmetric, MomentArms::kConstant));
  ExpectMatricesAreTheDynamics(HalfCar::SmallAngle(asymmetric));
  ExpectMatricesAreTheDynamics(FullCar(FullCarParams{}, MomentArms::kConstant));
  ExpectMatricesAreTheDynamics(FullCar(AsymmetricFullCar(), MomentArms::kConstant));
  ExpectMatricesAreTheDynamics(FullCar(AsymmetricFullCar(), MomentArms::kExactCos));
}

TEST(VehicleModels, SmallAngleHalfCarTakesRoadAndForcesAsTheSimulatorsHalfCar) {
  HalfCarParams p;
  p.spring_rear_N_per_m = 21000.0;
  const HalfCar exact(p, MomentArms::kConstant);
  const HalfCar linear = HalfCar::SmallAngle(p);
  const RoadInput roads[] = {
      {1.0, 0.0, 0.0, 0.0}, {0.0, 1.0, 0.0, 0.0}, {0.0, 0.0, 1.0, 0.0}, {0.0, 0.0, 0.0, 1.0}};
  for (const RoadInput& road : roads) {
    const auto a = exact.Derivatives({}, road, {});
    const auto b = linear.Derivatives({}, road, {});
    for (int i = 0; i < 8; ++i) EXPECT_NEAR(a[i], b[i], 1e-12 * (1.0 + std::abs(a[i]))) << i;
  }
  for (const WheelForces u : {WheelForces{1000.0, 0.0}, WheelForces{0.0, 1000.0}}) {
    const auto a = exact.Derivatives({}, {}, u);
    const auto b = linear.Derivatives({}, {}, u);
    for (int i = 0; i < 8; ++i) EXPECT_NEAR(a[i], b[i], 1e-12 * (1.0 + std::abs(a[i]))) << i;
  }
}

TEST(VehicleModels, UndampedEigenfrequencies) {
  const QuarterCar quarter(UndampedQuarter());
  const HalfCar half(UndampedHalf(), MomentArms::kConstant);
  const auto check = [](const std::vector<double>& a, const std::vector<double>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-9 * b[i]) << i;
  };
  check(FrequenciesOfDynamics(quarter), FrequenciesOfMatrices(quarter));
  check(FrequenciesOfDynamics(half), FrequenciesOfMatrices(half));
  const FullCar full(Undamped(AsymmetricFullCar()), MomentArms::kConstant);
  check(FrequenciesOfDynamics(full), FrequenciesOfMatrices(full));
  // the symmetric full car has the half car's four modes (its sides are the half car's halves)
  // and three of its own: roll and the two wheels' anti-phase hop
  const FullCar symmetric(SymmetricFullCar(UndampedHalf(), 400.0, 1.5, 1.5), MomentArms::kConstant);
  const std::vector<double> of_full = FrequenciesOfMatrices(symmetric);
  for (const double w : FrequenciesOfMatrices(half)) {
    EXPECT_TRUE(std::any_of(of_full.begin(), of_full.end(), [w](double v) {
      return std::abs(v - w) <= 1e-9 * w;
    })) << w;
  }
  // the quarter car's two modes in closed form: w^2 = (b -+ sqrt(b^2 - 4 ks kt / (ms mu))) / 2,
  // b = ks/ms + (ks + kt)/mu
  const QuarterCarParams& p = quarter.params();
  const double b = p.spring_N_per_m / p.sprung_mass_kg +
                   (p.spring_N_per_m + p.tire_stiffness_N_per_m) / p.unsprung_mass_kg;
  const double c =
      p.spring_N_per_m * p.tire_stiffness_N_per_m / (p.sprung_mass_kg * p.unsprung_mass_kg);
  const double disc = std::sqrt(b * b - 4.0 * c);
  check(FrequenciesOfDynamics(quarter), {std::sqrt((b - disc) / 2), std::sqrt((b + disc) / 2)});

  if (const char* path = std::getenv("SUSPSIM_MODAL_JSON")) {
    nlohmann::json j;
    j["quarter"] = ModalJson(quarter);
    j["half"] = ModalJson(half);
    j["full"] = ModalJson(full);
    std::ofstream(path) << j.dump(2);
  }
}

// Road velocity v_r to body acceleration z_s'': z_r = v_r / s, so
//   H(s) = s (c_s s + k_s)(c_t s + k_t) / [(m_s s^2 + c_s s + k_s)(m_u s^2 + (c_s + c_t) s + k_s
//          + k_t) - (c_s s + k_s)^2].
std::complex<double> AnalyticBodyAccelerationPerRoadVelocity(const QuarterCarParams& p, double w) {
  const std::complex<double> s(0.0, w);
  const auto suspension = p.damper_Ns_per_m * s + p.spring_N_per_m;
  const auto tire = p.tire_damping_Ns_per_m * s + p.tire_stiffness_N_per_m;
  const auto den =
      (p.sprung_mass_kg * s * s + suspension) * (p.unsprung_mass_kg * s * s + suspension + tire) -
      suspension * suspension;
  return s * suspension * tire / den;
}

// The same from the model's own equations: the state's response to the road, x = (jw I - A)^-1
// (b_z z_r + b_v v_r) with z_r = v_r / (jw), and z_s'' = row 1 of (A x + b).
std::complex<double> ModelBodyAccelerationPerRoadVelocity(const QuarterCar& model, double w) {
  using C4 = Eigen::Matrix<std::complex<double>, 4, 1>;
  const Eigen::Matrix4d a = Jacobian(model);
  const auto road_column = [&model](QuarterCarRoad road) {
    const auto f = model.Derivatives({}, road, 0.0);
    return Eigen::Vector4d(f[0], f[1], f[2], f[3]);
  };
  const std::complex<double> jw(0.0, w);
  const C4 b = road_column({1.0, 0.0}).cast<std::complex<double>>() / jw +
               road_column({0.0, 1.0}).cast<std::complex<double>>();
  const Eigen::Matrix4cd lhs = jw * Eigen::Matrix4cd::Identity() - a.cast<std::complex<double>>();
  const C4 x = lhs.partialPivLu().solve(b);
  return (a.cast<std::complex<double>>() * x + b)(QuarterCar::kBodyRate);
}

TEST(QuarterCarModel, TransferFunctionFromRoadVelocityToBodyAcceleration) {
  const QuarterCarParams p;
  const QuarterCar model(p);
  for (const double f_hz : {0.1, 0.5, 1.0, 1.4, 2.0, 4.0, 8.0, 10.0, 15.0, 30.0}) {
    const double w = 2.0 * std::numbers::pi * f_hz;
    const auto analytic = AnalyticBodyAccelerationPerRoadVelocity(p, w);
    const auto of_model = ModelBodyAccelerationPerRoadVelocity(model, w);
    EXPECT_NEAR(std::abs(of_model - analytic), 0.0, 1e-6 * std::abs(analytic)) << f_hz << " Hz";
  }
}

/* ---- through the closed loop: the library's loop with a force-free controller ------------ */

template <class Forces>
struct NoForce {
  using State = std::array<double, 0>;
  using Measurement = StateMeasurement<QuarterCar::State>;
  State InitialState() const noexcept { return {}; }
  double Compute(const Measurement&, const State&, State&) const noexcept { return 0.0; }
  std::span<const std::string_view> SignalNames() const noexcept { return {}; }
  std::span<const std::string_view> StateNames() const noexcept { return {}; }
};

template <class Forces>
using IdealActuator = IdealActuation<Forces>;
template <class Forces>
using Direct = IdentityAllocation<Forces>;

// A skyhook damper on each axle of the half car, from its own body point's velocity, N s/m.
struct HalfSkyhook {
  using State = std::array<double, 0>;
  using Measurement = StateMeasurement<HalfCarState>;
  double c, d, gain_Ns_per_m;
  State InitialState() const noexcept { return {}; }
  WheelForces Compute(const Measurement& y, const State&, State&) const noexcept {
    return {-gain_Ns_per_m * (y.x[kZsDot] - c * y.x[kPitchDot]),
            -gain_Ns_per_m * (y.x[kZsDot] + d * y.x[kPitchDot])};
  }
  std::span<const std::string_view> SignalNames() const noexcept { return {}; }
  std::span<const std::string_view> StateNames() const noexcept { return {}; }
};

template <class Sample>
struct Keep {
  std::vector<Sample>& samples;
  void Begin(const StreamInfo&) {}
  void Consume(const Sample& s) { samples.push_back(s); }
};

TEST(QuarterCarModel, ClosedLoopSineResponseMatchesTheTransferFunction) {
  const QuarterCarParams p;
  const double f_hz = 2.0, w = 2.0 * std::numbers::pi * f_hz, amplitude_m = 0.01;
  const auto road = [=](double t) {
    return QuarterCarRoad{amplitude_m * std::sin(w * t), amplitude_m * w * std::cos(w * t)};
  };
  const VehiclePlant plant(QuarterCar(p), road);
  using Plant = std::remove_const_t<decltype(plant)>;
  SimulationConfig config;
  config.duration_s = 20.0;
  config.relative_tolerance = 1e-11;
  config.absolute_tolerance = 1e-14;
  Validate(config);
  std::vector<Plant::Sample> samples;
  Keep<Plant::Sample> keep{samples};
  const SimulationStatus status =
      SimulateClosedLoop(plant, NoForce<double>{}, Direct<double>{}, IdealActuator<double>{},
                         config, QuarterCar::State{}, keep);
  ASSERT_TRUE(status.ok()) << status.message;
  // the steady state over the last 10 periods (transients decay as exp(-2 t)): projections of
  // z_s'' on sin and cos give its amplitude and phase
  double s_part = 0.0, c_part = 0.0;
  int n = 0;
  for (const auto& s : samples) {
    if (s.t_s < 15.0 - 1e-9 || s.t_s >= 20.0 - 1e-9) continue;
    s_part += s.x_dot[QuarterCar::kBodyRate] * std::sin(w * s.t_s);
    c_part += s.x_dot[QuarterCar::kBodyRate] * std::cos(w * s.t_s);
    ++n;
  }
  ASSERT_EQ(n, 5000);
  // z_s'' = Re(H v_hat e^{jwt}) with v_r = A w cos(wt): v_hat = A w
  const std::complex<double> measured(2.0 * c_part / n, 2.0 * s_part / n);
  const std::complex<double> expected =
      std::conj(AnalyticBodyAccelerationPerRoadVelocity(p, w)) * amplitude_m * w;
  EXPECT_NEAR(std::abs(measured - expected), 0.0, 1e-6 * std::abs(expected));
}

template <VehicleModel V>
double EnergyDrift(const V& model, const typename V::State& x0, double duration_s) {
  const auto flat = [](double) { return typename V::Road{}; };
  const VehiclePlant plant(model, flat);
  using Plant = std::remove_const_t<decltype(plant)>;
  struct ZeroLaw {
    using State = std::array<double, 0>;
    using Measurement = StateMeasurement<typename V::State>;
    State InitialState() const noexcept { return {}; }
    typename V::Forces Compute(const Measurement&, const State&, State&) const noexcept {
      return {};
    }
    std::span<const std::string_view> SignalNames() const noexcept { return {}; }
    std::span<const std::string_view> StateNames() const noexcept { return {}; }
  };
  SimulationConfig config;
  config.duration_s = duration_s;
  config.relative_tolerance = 1e-12;
  config.absolute_tolerance = 1e-15;
  Validate(config);
  std::vector<typename Plant::Sample> samples;
  Keep<typename Plant::Sample> keep{samples};
  const SimulationStatus status =
      SimulateClosedLoop(plant, ZeroLaw{}, Direct<typename V::Forces>{},
                         IdealActuator<typename V::Forces>{}, config, x0, keep);
  EXPECT_TRUE(status.ok()) << status.message;
  const double e0 = model.MechanicalEnergy(x0);
  double worst = 0.0;
  for (const auto& s : samples) worst = std::max(worst, std::abs(model.MechanicalEnergy(s.x) - e0));
  return worst / e0;
}

TEST(VehicleModels, EnergyIsConservedWithoutDamping) {
  EXPECT_LT(EnergyDrift(QuarterCar(UndampedQuarter()), {0.05, 0.0, -0.01, 0.3}, 10.0), 1e-8);
  // the exact arms conserve the half car's energy exactly (errata E2)
  EXPECT_LT(EnergyDrift(HalfCar(UndampedHalf(), MomentArms::kExactCos),
                        {0.05, 0.0, 0.04, 0.1, -0.01, 0.2, 0.02, 0.0}, 10.0),
            1e-8);
  FullCar::State x0{};
  x0[FullCar::kHeave] = 0.05;
  x0[FullCar::kPitchRate] = 0.1;
  x0[FullCar::kRollAngle] = 0.03;
  x0[FullCar::kWheel0 + 1] = 0.2;
  x0[FullCar::kWheel0 + 6] = -0.01;
  EXPECT_LT(EnergyDrift(FullCar(Undamped(AsymmetricFullCar()), MomentArms::kExactCos), x0, 10.0),
            1e-8);
  // with damping it is not: the check can fail
  EXPECT_GT(EnergyDrift(QuarterCar(QuarterCarParams{}), {0.05, 0.0, -0.01, 0.3}, 1.0), 0.5);
}

// With I = m_s c d the body's mass splits into m_s d/(c+d) over the front axle and m_s c/(c+d)
// over the rear with no coupling (dynamic index 1): at small angles the half car is two
// independent quarter cars, one per axle, whatever the roads and the actuator forces. Here c = d,
// two different roads, and a skyhook force on each axle from its own body point's velocity.
HalfCarParams SplittableHalfCar() {
  HalfCarParams p;
  p.cg_to_front_axle_m = p.cg_to_rear_axle_m = 1.35;
  p.pitch_inertia_kg_m2 = p.sprung_mass_kg * 1.35 * 1.35;
  p.unsprung_mass_rear_kg = 80.0;  // the axles differ, so that a mix-up shows
  p.damper_rear_Ns_per_m = 1900.0;
  return p;
}

// The quarter car over one axle of a splittable half car.
QuarterCarParams QuarterCarOf(const HalfCarParams& p, bool front_axle) {
  const double c = p.cg_to_front_axle_m, d = p.cg_to_rear_axle_m;
  QuarterCarParams q;
  q.sprung_mass_kg = p.sprung_mass_kg * (front_axle ? d : c) / (c + d);
  q.unsprung_mass_kg = front_axle ? p.unsprung_mass_front_kg : p.unsprung_mass_rear_kg;
  q.spring_N_per_m = front_axle ? p.spring_front_N_per_m : p.spring_rear_N_per_m;
  q.damper_Ns_per_m = front_axle ? p.damper_front_Ns_per_m : p.damper_rear_Ns_per_m;
  q.tire_stiffness_N_per_m =
      front_axle ? p.tire_stiffness_front_N_per_m : p.tire_stiffness_rear_N_per_m;
  q.tire_damping_Ns_per_m =
      front_axle ? p.tire_damping_front_Ns_per_m : p.tire_damping_rear_Ns_per_m;
  return q;
}

constexpr double kSkyhookGain_Ns_per_m = 2500.0;

struct QuarterSkyhook {
  using State = std::array<double, 0>;
  using Measurement = StateMeasurement<QuarterCar::State>;
  State InitialState() const noexcept { return {}; }
  double Compute(const Measurement& y, const State&, State&) const noexcept {
    return -kSkyhookGain_Ns_per_m * y.x[QuarterCar::kBodyRate];
  }
  std::span<const std::string_view> SignalNames() const noexcept { return {}; }
  std::span<const std::string_view> StateNames() const noexcept { return {}; }
};

// Runs the half car and its two quarter cars on two different roads; `run(plant, law, x0,
// keep)` closes each loop (with the exact state or with an estimate); each signal of the
// quarter cars against the half car's at its axle, within `tolerance` of its own largest
// magnitude.
template <class Run>
void CheckSplit(double road_scale_m, const SimulationConfig& config, double tolerance, Run run) {
  const HalfCarParams p = SplittableHalfCar();
  const double c = p.cg_to_front_axle_m, d = p.cg_to_rear_axle_m;
  const double w_f = 2.0 * std::numbers::pi * 1.5, w_r = 2.0 * std::numbers::pi * 3.1;
  const double a_f = 2.0 * road_scale_m, a_r = road_scale_m;
  const auto front_road = [=](double t) {
    return QuarterCarRoad{a_f * std::sin(w_f * t), a_f * w_f * std::cos(w_f * t)};
  };
  const auto rear_road = [=](double t) {
    return QuarterCarRoad{a_r * std::sin(w_r * t + 0.4), a_r * w_r * std::cos(w_r * t + 0.4)};
  };

  // the half car
  const auto roads = [=](double t) {
    const QuarterCarRoad f = front_road(t), r = rear_road(t);
    return RoadInput{f.z_m, r.z_m, f.zdot_m_per_s, r.zdot_m_per_s};
  };
  const VehiclePlant half(HalfCar::SmallAngle(p), roads);
  std::vector<typename decltype(half)::Sample> half_samples;
  Keep<typename decltype(half)::Sample> keep_half{half_samples};
  ASSERT_TRUE(run(half, HalfSkyhook{c, d, kSkyhookGain_Ns_per_m}, config, keep_half).ok());

  // the two quarter cars
  const auto quarter_run = [&](const QuarterCarParams& q, auto road) {
    const VehiclePlant plant(QuarterCar(q), road);
    std::vector<typename decltype(plant)::Sample> samples;
    Keep<typename decltype(plant)::Sample> keep{samples};
    EXPECT_TRUE(run(plant, QuarterSkyhook{}, config, keep).ok());
    return samples;
  };
  const auto qf = quarter_run(QuarterCarOf(p, true), front_road);
  const auto qr = quarter_run(QuarterCarOf(p, false), rear_road);

  ASSERT_EQ(half_samples.size(), qf.size());
  ASSERT_EQ(half_samples.size(), qr.size());
  const auto check = [&](auto of_half, auto of_quarter, const auto& quarter, const char* what) {
    double scale = 0.0, worst = 0.0;
    for (std::size_t k = 0; k < quarter.size(); ++k) {
      scale = std::max(scale, std::abs(of_quarter(quarter[k])));
      worst = std::max(worst, std::abs(of_half(half_samples[k]) - of_quarter(quarter[k])));
    }
    EXPECT_GT(scale, 0.0) << what;
    EXPECT_LE(worst, tolerance * scale) << what << ": " << worst << " of " << scale;
  };
  using HS = typename decltype(half)::Sample;
  check([c](const HS& s) { return s.x[kZs] - c * s.x[kPitch]; },
        [](const auto& s) { return s.x[QuarterCar::kBody]; }, qf, "front body point");
  check([d](const HS& s) { return s.x[kZs] + d * s.x[kPitch]; },
        [](const auto& s) { return s.x[QuarterCar::kBody]; }, qr, "rear body point");
  check([](const HS& s) { return s.x[kZuf]; },
        [](const auto& s) { return s.x[QuarterCar::kWheel]; }, qf, "front wheel");
  check([](const HS& s) { return s.x[kZur]; },
        [](const auto& s) { return s.x[QuarterCar::kWheel]; }, qr, "rear wheel");
  check([c](const HS& s) { return s.x_dot[kZsDot] - c * s.x_dot[kPitchDot]; },
        [](const auto& s) { return s.x_dot[QuarterCar::kBodyRate]; }, qf,
        "front body acceleration");
  check([d](const HS& s) { return s.x_dot[kZsDot] + d * s.x_dot[kPitchDot]; },
        [](const auto& s) { return s.x_dot[QuarterCar::kBodyRate]; }, qr, "rear body acceleration");
  check([](const HS& s) { return s.forces.front_N; }, [](const auto& s) { return s.forces; }, qf,
        "front actuator force");
  check([](const HS& s) { return s.forces.rear_N; }, [](const auto& s) { return s.forces; }, qr,
        "rear actuator force");
}

TEST(VehicleModels, HalfCarWithUnitDynamicIndexSplitsIntoTwoQuarterCars) {
  SimulationConfig config;
  config.duration_s = 5.0;
  config.relative_tolerance = 1e-12;
  config.absolute_tolerance = 1e-15;
  Validate(config);
  CheckSplit(0.01, config, 1e-9,
             [](const auto& plant, const auto& law, const auto& cfg, auto& keep) {
               using Forces = typename std::remove_cvref_t<decltype(plant)>::Forces;
               using State = typename std::remove_cvref_t<decltype(plant)>::State;
               return SimulateClosedLoop(plant, law, Direct<Forces>{}, IdealActuator<Forces>{}, cfg,
                                         State{}, keep);
             });
}

// The same split with output feedback at 1 kHz: the half car's own sensors and Kalman filter
// (half_car_blocks.h, the hand-written design) against each quarter car's (the design written
// against the VehicleModel concept). The filter's model decouples as the car does (the road
// under each axle independent, the force errors per actuator), so the half car's filter is the
// two quarter cars' filters (TheSplitCarsFilterIsTheQuarterCarsFilters). What differs: the
// sensors' noise draws (one stream against two), so the noise is set to 1e-12 of each
// channel's unit; with ride heights that nearly exact the two Riccati equations are
// ill-conditioned and their gains agree to some 1e-6 (measured: the actuator forces to 6.5e-6
// of their largest), hence 1e-4. (The gains themselves, with the default noise, are compared
// to 1e-8 by TheSplitCarsFilterIsTheQuarterCarsFilters.)
TEST(VehicleModels, TheSplitHoldsWithTheKalmanEstimate) {
  SimulationConfig config;
  config.duration_s = 5.0;
  config.relative_tolerance = 1e-12;
  config.absolute_tolerance = 1e-15;
  config.control_period_s = 1e-3;
  Validate(config);
  SensorConfig shared;
  shared.feedback = Feedback::kEstimated;
  const EstimatorConfig estimator;
  const ActuatorConfig ideal;
  CheckSplit(
      1e-3, config, 1e-4, [&](const auto& plant, const auto& law, const auto& cfg, auto& keep) {
        using Plant = std::remove_cvref_t<decltype(plant)>;
        using Model = std::remove_cvref_t<decltype(plant.model())>;
        using Forces = typename Plant::Forces;
        if constexpr (std::is_same_v<Model, HalfCar>) {
          SensorConfig s = shared;
          s.vehicle.wheel_accelerometers = true;
          s.vehicle.noise_std.fill(1e-12);
          const KalmanDesign k =
              DesignKalman(plant.model().params(), s.vehicle, estimator, cfg.control_period_s);
          HalfCarVehicleSensors sensors(plant.model().params(), s, cfg.control_period_s);
          HalfCarKalmanEstimator filter(k, ideal);
          return SimulateClosedLoop(plant, law, Direct<Forces>{}, IdealActuator<Forces>{}, sensors,
                                    filter, cfg, HalfCarState{}, keep);
        } else {
          SensorConfigOf<QuarterCar> s;
          s.wheel_accelerometers = true;
          s.noise_std.fill(1e-12);
          const KalmanDesign k =
              DesignCornerKalman(plant.model(), s, estimator, cfg.control_period_s);
          CornerSensors<QuarterCar> sensors(plant.model(), s, shared, cfg.control_period_s);
          CornerKalmanEstimator<QuarterCar> filter(k, ideal);
          return SimulateClosedLoop(plant, law, Direct<Forces>{}, IdealActuator<Forces>{}, sensors,
                                    filter, cfg, QuarterCar::State{}, keep);
        }
      });
}

// The filters themselves, with the sensors' default noise: the split half car's gain, read at
// the front axle's body point (z_s - c psi and its rate), wheel and road, is the front quarter
// car's gain on the front channels and zero on the rear's, to 1e-8 of each channel's largest
// gain; the same for the rear axle.
TEST(VehicleModels, TheSplitCarsFilterIsTheQuarterCarsFilters) {
  const HalfCarParams p = SplittableHalfCar();
  VehicleSensorConfig sensors;
  sensors.wheel_accelerometers = true;
  const EstimatorConfig estimator;
  const KalmanDesign half = DesignKalman(p, sensors, estimator, 1e-3);
  for (const bool front : {true, false}) {
    SensorConfigOf<QuarterCar> quarter_sensors;
    quarter_sensors.wheel_accelerometers = true;
    for (int kind = 0; kind < 3; ++kind) {
      quarter_sensors.noise_std[static_cast<std::size_t>(kind)] =
          sensors.noise_std[static_cast<std::size_t>(2 * kind + (front ? 0 : 1))];
    }
    const KalmanDesign quarter =
        DesignCornerKalman(QuarterCar(QuarterCarOf(p, front)), quarter_sensors, estimator, 1e-3);
    const double arm = front ? -p.cg_to_front_axle_m : p.cg_to_rear_axle_m;
    // the half car's gain rows of the quarter car's states
    Eigen::MatrixXd rows(6, half.gain.cols());
    rows.row(0) = half.gain.row(kZs) + arm * half.gain.row(kPitch);
    rows.row(1) = half.gain.row(kZsDot) + arm * half.gain.row(kPitchDot);
    rows.row(2) = half.gain.row(front ? kZuf : kZur);
    rows.row(3) = half.gain.row(front ? kZufDot : kZurDot);
    rows.row(4) = half.gain.row(front ? kRoadFrontState : kRoadRearState);
    rows.row(5) = half.gain.row(front ? kRoadVelocityFrontState : kRoadVelocityRearState);
    for (int kind = 0; kind < 3; ++kind) {
      const int own = 2 * kind + (front ? 0 : 1), other = 2 * kind + (front ? 1 : 0);
      // each channel's column in its own unit, against its largest entry
      const double scale = quarter.gain.col(kind).cwiseAbs().maxCoeff();
      for (int r = 0; r < 6; ++r) {
        EXPECT_NEAR(rows(r, own), quarter.gain(r, kind), 1e-8 * scale)
            << (front ? "front" : "rear") << " state " << r << " channel " << kind;
        EXPECT_NEAR(rows(r, other), 0.0, 1e-8 * scale) << "state " << r << " channel " << other;
      }
    }
  }
}

// Equal left and right tracks, symmetric parameters, no anti-roll bar: the full car is the half
// car (each corner half of its axle), in the simulator's geometry (sin theta, constant arms and
// exact ones), with a skyhook force per axle shared by its two corners. Roll stays exactly zero.
TEST(VehicleModels, SymmetricFullCarOnEqualTracksIsTheHalfCar) {
  for (const MomentArms arms : {MomentArms::kConstant, MomentArms::kExactCos}) {
    const HalfCarParams p;
    const double c = p.cg_to_front_axle_m, d = p.cg_to_rear_axle_m;
    constexpr double kSky = 2500.0;  // N s/m per axle
    const double w_f = 2.0 * std::numbers::pi * 1.5;
    const auto axle_road = [=](double t) {
      return std::array<double, 4>{0.03 * std::sin(w_f * t), 0.02 * std::sin(2.3 * w_f * t),
                                   0.03 * w_f * std::cos(w_f * t),
                                   0.02 * 2.3 * w_f * std::cos(2.3 * w_f * t)};
    };
    const auto half_road = [=](double t) {
      const auto r = axle_road(t);
      return RoadInput{r[0], r[1], r[2], r[3]};
    };
    const auto full_road = [=](double t) {
      const auto r = axle_road(t);
      return FullCarRoad{{r[0], r[0], r[1], r[1]}, {r[2], r[2], r[3], r[3]}};
    };
    struct FullSkyhook {
      using State = std::array<double, 0>;
      using Measurement = StateMeasurement<FullCar::State>;
      double c, d;
      State InitialState() const noexcept { return {}; }
      PerCorner Compute(const Measurement& y, const State&, State&) const noexcept {
        const double front = -kSky * (y.x[FullCar::kHeaveRate] - c * y.x[FullCar::kPitchRate]);
        const double rear = -kSky * (y.x[FullCar::kHeaveRate] + d * y.x[FullCar::kPitchRate]);
        return {front / 2, front / 2, rear / 2, rear / 2};
      }
      std::span<const std::string_view> SignalNames() const noexcept { return {}; }
      std::span<const std::string_view> StateNames() const noexcept { return {}; }
    };
    SimulationConfig config;
    config.duration_s = 5.0;
    config.relative_tolerance = 1e-12;
    config.absolute_tolerance = 1e-15;
    Validate(config);
    const VehiclePlant half(HalfCar(p, arms), half_road);
    std::vector<decltype(half)::Sample> hs;
    Keep<decltype(half)::Sample> keep_half{hs};
    ASSERT_TRUE(SimulateClosedLoop(half, HalfSkyhook{c, d, kSky}, Direct<WheelForces>{},
                                   IdealActuator<WheelForces>{}, config, HalfCarState{}, keep_half)
                    .ok());
    const VehiclePlant full(FullCar(SymmetricFullCar(p, 400.0, 1.5, 1.5), arms), full_road);
    std::vector<decltype(full)::Sample> fs;
    Keep<decltype(full)::Sample> keep_full{fs};
    ASSERT_TRUE(SimulateClosedLoop(full, FullSkyhook{c, d}, Direct<PerCorner>{},
                                   IdealActuator<PerCorner>{}, config, FullCar::State{}, keep_full)
                    .ok());
    ASSERT_EQ(hs.size(), fs.size());
    const std::pair<int, int> pairs[] = {
        {kZs, FullCar::kHeave},       {kPitch, FullCar::kPitchAngle}, {kZuf, FullCar::kWheel0},
        {kZuf, FullCar::kWheel0 + 2}, {kZur, FullCar::kWheel0 + 4},   {kZur, FullCar::kWheel0 + 6},
        {kZsDot, FullCar::kHeaveRate}};
    for (const auto& [h, f] : pairs) {
      double scale = 0.0, worst = 0.0;
      for (std::size_t k = 0; k < hs.size(); ++k) {
        scale = std::max(scale, std::abs(hs[k].x[h]));
        worst = std::max(worst, std::abs(hs[k].x[h] - fs[k].x[f]));
      }
      EXPECT_GT(scale, 0.0);
      EXPECT_LE(worst, 1e-9 * scale)
          << "half " << h << " / full " << f << ", arms " << static_cast<int>(arms);
    }
    double roll = 0.0;
    for (const auto& s : fs)
      roll =
          std::max({roll, std::abs(s.x[FullCar::kRollAngle]), std::abs(s.x[FullCar::kRollRate])});
    EXPECT_EQ(roll, 0.0);
  }
}

TEST(FullCarModel, AntiRollBarsStiffenRollOnly) {
  FullCarParams soft = Undamped(FullCarParams{});
  FullCarParams stiff = soft;
  stiff.anti_roll_front_N_per_m = 20000.0;
  stiff.anti_roll_rear_N_per_m = 10000.0;
  const FullCar a(soft, MomentArms::kConstant), b(stiff, MomentArms::kConstant);
  // heave and pitch: the same stiffness; roll: k_bar (y_l - y_r)^2 more on each axle
  const auto ka = a.StiffnessMatrix(), kb = b.StiffnessMatrix();
  EXPECT_DOUBLE_EQ(kb(0, 0), ka(0, 0));
  EXPECT_DOUBLE_EQ(kb(1, 1), ka(1, 1));
  EXPECT_NEAR(kb(2, 2) - ka(2, 2), 20000.0 * 1.5 * 1.5 + 10000.0 * 1.5 * 1.5, 1e-6);
  const auto fa = FrequenciesOfMatrices(a), fb = FrequenciesOfMatrices(b);
  EXPECT_GT(fb.back(), fa.back());  // a wheel-hop mode in anti-phase stiffens too
}

TEST(FullCarModel, RejectsBadParametersNamingTheCorner) {
  FullCarParams p;
  p.spring_N_per_m[kRearRight] = 0.0;
  try {
    FullCar car(p, MomentArms::kConstant);
    FAIL() << "accepted a zero spring";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("spring_N_per_m.rear_right"), std::string::npos)
        << e.what();
  }
}

TEST(QuarterCarModel, RejectsBadParameters) {
  QuarterCarParams p;
  p.unsprung_mass_kg = -1.0;
  EXPECT_THROW(QuarterCar{p}, std::invalid_argument);
  p = QuarterCarParams{};
  p.tire_damping_Ns_per_m = std::nan("");
  EXPECT_THROW(QuarterCar{p}, std::invalid_argument);
}

}  // namespace
}  // namespace suspsim
