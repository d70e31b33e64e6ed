#include "suspsim/estimation/kalman_design.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include "suspsim/base/units.h"
#include "suspsim/base/validation_error.h"
#include "suspsim/estimation/riccati.h"

namespace suspsim {
namespace {

constexpr double kIsoReference_cycle_per_m = 0.1;  // n0 of ISO 8608

void RequireIn(double v, const char* key, bool zero_allowed) {
  if (!std::isfinite(v) || v < 0.0 || (!zero_allowed && v == 0.0)) {
    throw ValidationError(
        {.key = key,
         .value = fmt::format("{}", v),
         .problem = zero_allowed ? "must be finite and >= 0" : "must be finite and > 0",
         .owner = "estimator"});
  }
}

/// The derivative of eq. (3) (constant arms, nominal parameters) in the direction of one plant
/// state, road input or actuator force, by central differences. The model is linear but for
/// sin(psi) in the deflections: with a step of 1e-6 that term's error is below 1e-12 relative,
/// and the linear terms are exact up to rounding.
template <class Perturb>
HalfCarState Directional(const HalfCarParams& p, Perturb&& perturb) {
  constexpr double h = 1e-6;
  HalfCarState x_plus{}, x_minus{};
  RoadInput r_plus{}, r_minus{};
  WheelForces u_plus{}, u_minus{};
  perturb(x_plus, r_plus, u_plus, h);
  perturb(x_minus, r_minus, u_minus, -h);
  const HalfCarState f_plus = CalcDerivatives(p, MomentArms::kConstant, x_plus, r_plus, u_plus);
  const HalfCarState f_minus = CalcDerivatives(p, MomentArms::kConstant, x_minus, r_minus, u_minus);
  HalfCarState out{};
  for (int i = 0; i < kNumHalfCarStates; ++i) out[i] = (f_plus[i] - f_minus[i]) / (2.0 * h);
  return out;
}

}  // namespace

void Validate(const EstimatorConfig& e) {
  RequireIn(e.road_roughness_m3, "road_roughness_m3", false);
  RequireIn(e.road_speed_m_per_s, "road_speed_m_per_s", false);
  RequireIn(e.road_cutoff_cycle_per_m, "road_cutoff_cycle_per_m", false);
  RequireIn(e.road_velocity_cutoff_cycle_per_m, "road_velocity_cutoff_cycle_per_m", false);
  if (e.road_velocity_cutoff_cycle_per_m <= e.road_cutoff_cycle_per_m) {
    throw ValidationError({.key = "road_velocity_cutoff_cycle_per_m",
                           .value = fmt::format("{}", e.road_velocity_cutoff_cycle_per_m),
                           .problem = fmt::format("must be above road_cutoff_cycle_per_m = {}",
                                                  e.road_cutoff_cycle_per_m),
                           .owner = "estimator"});
  }
  RequireIn(e.force_noise_std_N, "force_noise_std_N", true);
}

ContinuousEstimatorModel LinearEstimatorModel(const HalfCarParams& nominal,
                                              const VehicleSensorConfig& sensors,
                                              const EstimatorConfig& estimator) {
  const HalfCarParams& p = nominal;
  const EstimatorConfig& e = estimator;
  constexpr int n = kNumEstimatorStates;
  ContinuousEstimatorModel m;
  m.a = Eigen::MatrixXd::Zero(n, n);
  m.b = Eigen::MatrixXd::Zero(n, 2);
  m.g = Eigen::MatrixXd::Zero(n, 2);
  const double v = e.road_speed_m_per_s;
  const double w_c = 2.0 * kPi * e.road_cutoff_cycle_per_m * v;
  const double w_h = 2.0 * kPi * e.road_velocity_cutoff_cycle_per_m * v;
  const double q = kPi * kIsoReference_cycle_per_m * std::sqrt(2.0 * e.road_roughness_m3 * v);
  for (int j = 0; j < kNumHalfCarStates; ++j) {
    const HalfCarState col =
        Directional(p, [j](HalfCarState& x, RoadInput&, WheelForces&, double h) { x[j] = h; });
    for (int i = 0; i < kNumHalfCarStates; ++i) m.a(i, j) = col[i];
  }
  const HalfCarState by_uf =
      Directional(p, [](HalfCarState&, RoadInput&, WheelForces& u, double h) { u.front_N = h; });
  const HalfCarState by_ur =
      Directional(p, [](HalfCarState&, RoadInput&, WheelForces& u, double h) { u.rear_N = h; });
  const HalfCarState by_zrf =
      Directional(p, [](HalfCarState&, RoadInput& r, WheelForces&, double h) { r.z_front_m = h; });
  const HalfCarState by_zrr =
      Directional(p, [](HalfCarState&, RoadInput& r, WheelForces&, double h) { r.z_rear_m = h; });
  const HalfCarState by_vrf = Directional(
      p, [](HalfCarState&, RoadInput& r, WheelForces&, double h) { r.zdot_front_m_per_s = h; });
  const HalfCarState by_vrr = Directional(
      p, [](HalfCarState&, RoadInput& r, WheelForces&, double h) { r.zdot_rear_m_per_s = h; });
  for (int i = 0; i < kNumHalfCarStates; ++i) {
    m.b(i, 0) = by_uf[i];
    m.b(i, 1) = by_ur[i];
    // the road's velocity z_r' = r_v - w_c z_r enters through the tire dampers
    m.a(i, kRoadFrontState) = by_zrf[i] - w_c * by_vrf[i];
    m.a(i, kRoadRearState) = by_zrr[i] - w_c * by_vrr[i];
    m.a(i, kRoadVelocityFrontState) = by_vrf[i];
    m.a(i, kRoadVelocityRearState) = by_vrr[i];
  }
  for (const auto& [level, velocity, noise] :
       {std::tuple{kRoadFrontState, kRoadVelocityFrontState, 0},
        std::tuple{kRoadRearState, kRoadVelocityRearState, 1}}) {
    m.a(level, level) = -w_c;
    m.a(level, velocity) = 1.0;
    m.a(velocity, velocity) = -w_h;
    m.g(velocity, noise) = w_h * q;
  }

  // Outputs: the accelerations are rows of A and B; the deflections z_s -+ c psi - z_u.
  int rows = 0;
  for (int ch = 0; ch < kNumVehicleChannels; ++ch) rows += sensors.used(ch) ? 1 : 0;
  m.c = Eigen::MatrixXd::Zero(rows, n);
  m.d = Eigen::MatrixXd::Zero(rows, 2);
  const double c = p.cg_to_front_axle_m;
  const double d = p.cg_to_rear_axle_m;
  int row = 0;
  for (int ch = 0; ch < kNumVehicleChannels; ++ch) {
    if (!sensors.used(ch)) continue;
    switch (ch) {
      case kBodyAccelFront:
        m.c.row(row) = m.a.row(kZsDot) - c * m.a.row(kPitchDot);
        m.d.row(row) = m.b.row(kZsDot) - c * m.b.row(kPitchDot);
        break;
      case kBodyAccelRear:
        m.c.row(row) = m.a.row(kZsDot) + d * m.a.row(kPitchDot);
        m.d.row(row) = m.b.row(kZsDot) + d * m.b.row(kPitchDot);
        break;
      case kRideHeightFront:
        m.c(row, kZs) = 1.0;
        m.c(row, kPitch) = -c;
        m.c(row, kZuf) = -1.0;
        break;
      case kRideHeightRear:
        m.c(row, kZs) = 1.0;
        m.c(row, kPitch) = d;
        m.c(row, kZur) = -1.0;
        break;
      case kWheelAccelFront:
        m.c.row(row) = m.a.row(kZufDot);
        m.d.row(row) = m.b.row(kZufDot);
        break;
      default:
        m.c.row(row) = m.a.row(kZurDot);
        m.d.row(row) = m.b.row(kZurDot);
        break;
    }
    ++row;
  }
  return m;
}

KalmanDesign DiscretiseKalman(const ContinuousEstimatorModel& m, std::vector<int> channels,
                              const std::vector<double>& noise_std, double force_noise_std_N,
                              double period_s) {
  if (!std::isfinite(period_s) || period_s <= 0.0) {
    throw std::invalid_argument(fmt::format(
        "the Kalman filter needs sampled-data control: control period {} s must be > 0", period_s));
  }
  const Eigen::Index n = m.a.rows();
  const Eigen::Index nu = m.b.cols();
  if (m.a.cols() != n || m.b.rows() != n || m.g.rows() != n || m.c.cols() != n ||
      m.d.rows() != m.c.rows() || m.d.cols() != nu ||
      static_cast<Eigen::Index>(channels.size()) != m.c.rows() ||
      noise_std.size() != channels.size()) {
    throw std::invalid_argument(
        "DiscretiseKalman: the model's, the channels' and the noises' sizes do not agree");
  }
  KalmanDesign k;
  k.period_s = period_s;
  k.channels = std::move(channels);
  // Zero-order hold: exp([[A, B], [0, 0]] T) = [[Ad, Bd], [0, I]].
  Eigen::MatrixXd hold = Eigen::MatrixXd::Zero(n + nu, n + nu);
  hold.topLeftCorner(n, n) = m.a * period_s;
  hold.topRightCorner(n, nu) = m.b * period_s;
  const Eigen::MatrixXd hold_exp = hold.exp();
  k.a = hold_exp.topLeftCorner(n, n);
  k.b = hold_exp.topRightCorner(n, nu);
  // Van Loan (1978): exp([[-A, G G'], [0, A']] T) = [[., Ad^-1 Qd], [0, Ad']], so Qd is
  // Ad times the upper right block: the integral of e^{A s} G G' e^{A' s} over the period.
  Eigen::MatrixXd van_loan = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  van_loan.topLeftCorner(n, n) = -m.a * period_s;
  van_loan.topRightCorner(n, n) = m.g * m.g.transpose() * period_s;
  van_loan.bottomRightCorner(n, n) = m.a.transpose() * period_s;
  const Eigen::MatrixXd van_loan_exp = van_loan.exp();
  k.q = van_loan_exp.bottomRightCorner(n, n).transpose() * van_loan_exp.topRightCorner(n, n);
  const double force_var = force_noise_std_N * force_noise_std_N;
  k.q += force_var * k.b * k.b.transpose();
  k.q = 0.5 * (k.q + k.q.transpose());
  k.c = m.c;
  k.d = m.d;
  const auto p = static_cast<Eigen::Index>(k.channels.size());
  k.r = Eigen::MatrixXd::Zero(p, p);
  for (Eigen::Index i = 0; i < p; ++i) {
    const double s = noise_std[static_cast<std::size_t>(i)];
    k.r(i, i) = s * s;
  }
  // The force error acts on the accelerometers at once, through D: their noise as the filter
  // sees it. (Its correlation with the process noise, force_var Bd D', is neglected: the
  // filter is then conservative on the accelerometers, not inconsistent.)
  k.r += force_var * k.d * k.d.transpose();
  k.r = 0.5 * (k.r + k.r.transpose());
  // The filter's Riccati equation is the dual of the regulator's: A -> Ad', B -> C'.
  k.predicted_covariance = SolveDiscreteRiccati(k.a.transpose(), k.c.transpose(), k.q, k.r);
  const Eigen::MatrixXd innovation = k.c * k.predicted_covariance * k.c.transpose() + k.r;
  k.gain = (k.predicted_covariance * k.c.transpose()) *
           innovation.llt().solve(Eigen::MatrixXd::Identity(p, p));
  const Eigen::MatrixXd i_kc = Eigen::MatrixXd::Identity(n, n) - k.gain * k.c;
  // Joseph form: symmetric and positive by construction.
  k.filtered_covariance =
      i_kc * k.predicted_covariance * i_kc.transpose() + k.gain * k.r * k.gain.transpose();
  return k;
}

KalmanDesign DesignKalman(const HalfCarParams& nominal, const VehicleSensorConfig& sensors,
                          const EstimatorConfig& estimator, double period_s) {
  Validate(nominal);
  Validate(sensors);
  Validate(estimator);
  std::vector<int> channels;
  std::vector<double> noise_std;
  for (int ch = 0; ch < kNumVehicleChannels; ++ch) {
    if (!sensors.used(ch)) continue;
    channels.push_back(ch);
    noise_std.push_back(sensors.noise_std[static_cast<std::size_t>(ch)]);
  }
  return DiscretiseKalman(LinearEstimatorModel(nominal, sensors, estimator), std::move(channels),
                          noise_std, estimator.force_noise_std_N, period_s);
}

}  // namespace suspsim
