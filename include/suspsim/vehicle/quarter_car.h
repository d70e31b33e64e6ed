#pragma once
/// @file quarter_car.h
/// The 2-DOF quarter car: one corner of a vehicle, the body's share m_s over one wheel m_u, a
/// suspension spring k_s and damper c_s in parallel with an actuator between them, and a tire
/// as a spring k_t and damper c_t to the road (the model of most active-suspension papers and
/// textbooks, e.g. Hrovat 1997, Automatica 33(10); Rajamani, Vehicle Dynamics, ch. 9). About the
/// static equilibrium, z up:
///   m_s z_s'' = -k_s (z_s - z_u) - c_s (z_s' - z_u') + F
///   m_u z_u'' =  k_s (z_s - z_u) + c_s (z_s' - z_u') - k_t (z_u - z_r) - c_t (z_u' - z_r') - F
/// with F the actuator force, positive pushing the body up and the wheel down. With a
/// PlantPhysics (plant_physics.h) the end stop's force joins the suspension's beyond the stroke
/// limit z_M, and a unilateral tire takes at most the static wheel load (m_s + m_u) g off the
/// road: the wheel leaves it.

#include <array>
#include <string_view>

#include <Eigen/Core>

#include "suspsim/vehicle/plant_physics.h"

namespace suspsim {

/// Physical parameters. Defaults: the paper's half car's front axle as a quarter car, its
/// sprung mass the share over that axle (m_s d / (c + d) = 1200 x 1.5 / 2.7 kg).
struct QuarterCarParams {
  double sprung_mass_kg{1200.0 * 1.5 / 2.7};  ///< m_s
  double unsprung_mass_kg{100.0};             ///< m_u
  double spring_N_per_m{15000.0};             ///< k_s
  double damper_Ns_per_m{1500.0};             ///< c_s
  double tire_stiffness_N_per_m{150000.0};    ///< k_t
  double tire_damping_Ns_per_m{1100.0};       ///< c_t
  double stroke_limit_m{0.3};                 ///< z_M: RSD = deflection / z_M
  double gravity_m_per_s2{9.81};              ///< for the static wheel load of the RTF
  bool operator==(const QuarterCarParams&) const = default;
};

/// Throws std::invalid_argument naming the field, its value and the allowed range when a mass,
/// stiffness, limit or g is not finite and positive, or a damping is negative or not finite.
void Validate(const QuarterCarParams& params);

/// The road under the wheel.
struct QuarterCarRoad {
  double z_m{};
  double zdot_m_per_s{};
};

/// Derived outputs with the parameters given.
struct QuarterCarOutputs {
  double deflection_m{};  ///< z_s - z_u
  double rsd{};           ///< deflection / z_M
  /// k_t (z_u - z_r) + c_t (z_u' - z_r'), positive = load taken off; with a unilateral tire at
  /// most the static wheel load (the road does not pull)
  double tire_force_N{};
  double rtf{};          ///< tire force / static wheel load (m_s + m_u) g
  double stop_N{};       ///< the end stop's force (N, positive pulls the body down), 0 within z_M
  bool airborne{false};  ///< a unilateral tire off the road (the tire force is the static load)
};

class QuarterCar {
 public:
  static constexpr std::string_view kName{"quarter"};
  static constexpr int kDegreesOfFreedom = 2;
  /// State x = (z_s, z_s', z_u, z_u'): m, m/s. (Names of their own: the half car's kZs, ... are
  /// in the same namespace.)
  enum Index : int { kBody = 0, kBodyRate = 1, kWheel = 2, kWheelRate = 3 };
  using State = std::array<double, 4>;
  using Params = QuarterCarParams;
  /// The state's names in files (unit-suffixed), in state order.
  static constexpr std::array<std::string_view, 4> kStateNames{"z_s_m", "z_s_dot_m_per_s", "z_u_m",
                                                               "z_u_dot_m_per_s"};
  using Road = QuarterCarRoad;
  using Forces = double;  ///< the actuator force F, N
  using Matrix = Eigen::Matrix<double, 2, 2>;

  /// Throws std::invalid_argument for invalid parameters or physics.
  explicit QuarterCar(const QuarterCarParams& params, const PlantPhysics& physics = {});

  State Derivatives(const State& x, const Road& road, double force_N) const noexcept {
    const double deflection = x[kBody] - x[kWheel];
    const double rate = x[kBodyRate] - x[kWheelRate];
    double suspension = p_.spring_N_per_m * deflection + p_.damper_Ns_per_m * rate;
    if (physics_.end_stops != EndStops::kNone) {
      suspension += EndStopForce(physics_, deflection, rate, p_.stroke_limit_m);
    }
    // a linear (bilateral) tire's force passes as it is
    const double tire =
        ContactTireForce(physics_,
                         p_.tire_stiffness_N_per_m * (x[kWheel] - road.z_m) +
                             p_.tire_damping_Ns_per_m * (x[kWheelRate] - road.zdot_m_per_s),
                         static_load_N_);
    return {x[kBodyRate], (-suspension + force_N) * inverse_sprung_mass_, x[kWheelRate],
            (suspension - tire - force_N) * inverse_unsprung_mass_};
  }

  QuarterCarOutputs Outputs(const State& x, const Road& road) const noexcept;

  /// M, C, K of q = (z_s, z_u).
  Matrix MassMatrix() const;
  Matrix DampingMatrix() const;
  Matrix StiffnessMatrix() const;

  /// Kinetic energy plus the springs' potential (J), with the road at zero.
  double MechanicalEnergy(const State& x) const noexcept;

  const QuarterCarParams& params() const noexcept { return p_; }
  const PlantPhysics& physics() const noexcept { return physics_; }
  /// (m_s + m_u) g, N.
  double StaticLoad() const noexcept { return static_load_N_; }

 private:
  QuarterCarParams p_;
  PlantPhysics physics_;
  double static_load_N_{};
  // 1/m_s and 1/m_u (1/kg): a multiplication in the right-hand side instead of a division,
  // whose latency was 40 % of a passive run's time
  double inverse_sprung_mass_{};
  double inverse_unsprung_mass_{};
};

}  // namespace suspsim
