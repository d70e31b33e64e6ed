#include "suspsim/estimation/corner_kalman_design.h"

#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include "suspsim/base/units.h"

namespace suspsim {
namespace {

constexpr double kIsoReference_cycle_per_m = 0.1;  // n0 of ISO 8608
constexpr double kStep = 1e-6;                     // of the central differences

// The road under wheel w and the force of actuator w, per model.
void SetRoad(QuarterCarRoad& r, int, double z, double zdot) {
  r.z_m = z;
  r.zdot_m_per_s = zdot;
}
void SetRoad(RoadInput& r, int w, double z, double zdot) {
  (w == 0 ? r.z_front_m : r.z_rear_m) = z;
  (w == 0 ? r.zdot_front_m_per_s : r.zdot_rear_m_per_s) = zdot;
}
void SetRoad(FullCarRoad& r, int w, double z, double zdot) {
  r.z_m[static_cast<std::size_t>(w)] = z;
  r.zdot_m_per_s[static_cast<std::size_t>(w)] = zdot;
}
void SetForce(double& u, int, double f) { u = f; }
void SetForce(WheelForces& u, int w, double f) { (w == 0 ? u.front_N : u.rear_N) = f; }
void SetForce(PerCorner& u, int w, double f) { u[static_cast<std::size_t>(w)] = f; }

/// d f / d(direction) at the equilibrium, f(x, road, u) the model's right-hand side, the
/// direction set by perturb(x, road, u, h).
template <class Model, class Perturb>
Eigen::VectorXd Directional(const Model& model, Perturb&& perturb) {
  using State = typename Model::State;
  State x_plus{}, x_minus{};
  typename Model::Road r_plus{}, r_minus{};
  typename Model::Forces u_plus{}, u_minus{};
  perturb(x_plus, r_plus, u_plus, kStep);
  perturb(x_minus, r_minus, u_minus, -kStep);
  const State f_plus = model.Derivatives(x_plus, r_plus, u_plus);
  const State f_minus = model.Derivatives(x_minus, r_minus, u_minus);
  Eigen::VectorXd out(static_cast<Eigen::Index>(f_plus.size()));
  for (std::size_t i = 0; i < f_plus.size(); ++i) {
    out(static_cast<Eigen::Index>(i)) = (f_plus[i] - f_minus[i]) / (2.0 * kStep);
  }
  return out;
}

/// d h / d x_j (of_rate false) or d h / d x'_j (true) at the equilibrium, h the readings.
template <class Model>
Eigen::VectorXd SensorDirectional(const Model& model, int j, bool of_rate) {
  using State = typename Model::State;
  State x_plus{}, x_minus{}, d_plus{}, d_minus{};
  State& plus = of_rate ? d_plus : x_plus;
  State& minus = of_rate ? d_minus : x_minus;
  plus[static_cast<std::size_t>(j)] = kStep;
  minus[static_cast<std::size_t>(j)] = -kStep;
  const auto h_plus = SensorTruth(model, x_plus, d_plus);
  const auto h_minus = SensorTruth(model, x_minus, d_minus);
  Eigen::VectorXd out(static_cast<Eigen::Index>(h_plus.size()));
  for (std::size_t i = 0; i < h_plus.size(); ++i) {
    out(static_cast<Eigen::Index>(i)) = (h_plus[i] - h_minus[i]) / (2.0 * kStep);
  }
  return out;
}

}  // namespace

template <class Model>
ContinuousEstimatorModel CornerEstimatorModel(const Model& nominal,
                                              const SensorConfigOf<Model>& sensors,
                                              const EstimatorConfig& estimator) {
  constexpr int nx = 2 * Model::kDegreesOfFreedom;
  constexpr int wheels = kCornersOf<Model>;
  constexpr int n = kCornerEstimatorStates<Model>;
  const EstimatorConfig& e = estimator;
  ContinuousEstimatorModel m;
  m.a = Eigen::MatrixXd::Zero(n, n);
  m.b = Eigen::MatrixXd::Zero(n, wheels);
  m.g = Eigen::MatrixXd::Zero(n, wheels);
  const double v = e.road_speed_m_per_s;
  const double w_c = 2.0 * kPi * e.road_cutoff_cycle_per_m * v;
  const double w_h = 2.0 * kPi * e.road_velocity_cutoff_cycle_per_m * v;
  const double q = kPi * kIsoReference_cycle_per_m * std::sqrt(2.0 * e.road_roughness_m3 * v);
  for (int j = 0; j < nx; ++j) {
    m.a.block(0, j, nx, 1) = Directional(
        nominal, [j](auto& x, auto&, auto&, double h) { x[static_cast<std::size_t>(j)] = h; });
  }
  for (int w = 0; w < wheels; ++w) {
    const int level = kRoadLevelState<Model> + w;
    const int velocity = level + wheels;
    m.b.block(0, w, nx, 1) =
        Directional(nominal, [w](auto&, auto&, auto& u, double h) { SetForce(u, w, h); });
    const Eigen::VectorXd by_z =
        Directional(nominal, [w](auto&, auto& r, auto&, double h) { SetRoad(r, w, h, 0.0); });
    const Eigen::VectorXd by_zdot =
        Directional(nominal, [w](auto&, auto& r, auto&, double h) { SetRoad(r, w, 0.0, h); });
    // the road's velocity z_r' = r_v - w_c z_r enters through the tire dampers
    m.a.block(0, level, nx, 1) = by_z - w_c * by_zdot;
    m.a.block(0, velocity, nx, 1) = by_zdot;
    m.a(level, level) = -w_c;
    m.a(level, velocity) = 1.0;
    m.a(velocity, velocity) = -w_h;
    m.g(velocity, w) = w_h * q;
  }
  // Outputs: y = h(x, x') with x' = A x + B u.
  constexpr int channels = 3 * wheels;
  Eigen::MatrixXd h_x = Eigen::MatrixXd::Zero(channels, n);
  Eigen::MatrixXd h_rate = Eigen::MatrixXd::Zero(channels, nx);
  for (int j = 0; j < nx; ++j) {
    h_x.col(j) = SensorDirectional(nominal, j, false);
    h_rate.col(j) = SensorDirectional(nominal, j, true);
  }
  const Eigen::MatrixXd c_all = h_x + h_rate * m.a.topRows(nx);
  const Eigen::MatrixXd d_all = h_rate * m.b.topRows(nx);
  const int rows = sensors.NumUsed();  // the used channels come first
  m.c = c_all.topRows(rows);
  m.d = d_all.topRows(rows);
  return m;
}

template <class Model>
KalmanDesign DesignCornerKalman(const Model& nominal, const SensorConfigOf<Model>& sensors,
                                const EstimatorConfig& estimator, double period_s) {
  Validate(sensors);
  Validate(estimator);
  std::vector<int> channels;
  std::vector<double> noise_std;
  for (int ch = 0; ch < sensors.NumUsed(); ++ch) {
    channels.push_back(ch);
    noise_std.push_back(sensors.noise_std[static_cast<std::size_t>(ch)]);
  }
  return DiscretiseKalman(CornerEstimatorModel(nominal, sensors, estimator), std::move(channels),
                          noise_std, estimator.force_noise_std_N, period_s);
}

#define SUSPSIM_INSTANTIATE(Model)                                                     \
  template ContinuousEstimatorModel CornerEstimatorModel(                              \
      const Model&, const SensorConfigOf<Model>&, const EstimatorConfig&);             \
  template KalmanDesign DesignCornerKalman(const Model&, const SensorConfigOf<Model>&, \
                                           const EstimatorConfig&, double);
SUSPSIM_INSTANTIATE(QuarterCar)
SUSPSIM_INSTANTIATE(HalfCar)
SUSPSIM_INSTANTIATE(FullCar)
#undef SUSPSIM_INSTANTIATE

}  // namespace suspsim
