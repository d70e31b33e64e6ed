#pragma once
/// @file full_car.h
/// The 7-DOF full car: a sprung body with heave z_s, pitch theta and roll phi on four corners,
/// each with an unsprung mass, a suspension spring and damper with an actuator in parallel, and a
/// tire (spring and damper) to its own road track; optional anti-roll bars front and rear. The
/// half car's geometry (errata E1/E2) extended by roll: corner i sits at x_i ahead of the centre of
/// gravity (c front, -d rear) and y_i to its left (+t/2 left, -t/2 right); theta > 0 lowers the
/// front, phi > 0 lowers the right side. The body point over corner i is at
///   z_s - x_i sin(theta) + y_i sin(phi)
/// and its deflection delta_i = that - z_ui. With the constant arms of eq. (1) the body's pitch
/// and roll moments use the arms x_i and y_i; with the exact (virtual-work) arms
/// x_i cos(theta) and y_i cos(phi), which conserves the energy below exactly.
/// Corners are indexed FL, FR, RL, RR.

#include <array>
#include <string_view>

#include <Eigen/Core>

#include "suspsim/vehicle/half_car.h"
#include "suspsim/vehicle/plant_physics.h"

namespace suspsim {

enum FullCarCorner : int { kFrontLeft = 0, kFrontRight = 1, kRearLeft = 2, kRearRight = 3 };
using PerCorner = std::array<double, 4>;
/// The corners' names, in corner order: the keys of a per-corner table in a scenario file.
inline constexpr std::array<std::string_view, 4> kCornerKeys{"front_left", "front_right",
                                                             "rear_left", "rear_right"};
/// The same as column suffixes.
inline constexpr std::array<std::string_view, 4> kCornerSuffixes{"fl", "fr", "rl", "rr"};

/// Defaults: the paper's half car with each axle's values shared equally by its two corners (so
/// that a symmetric full car on equal tracks is the half car, section 2 of docs/model.md), a
/// roll inertia of 400 kg m^2 and tracks of 1.5 m (assumed: a mid-size saloon), no anti-roll bar.
struct FullCarParams {
  double sprung_mass_kg{1200.0};
  double pitch_inertia_kg_m2{600.0};  ///< I_y
  double roll_inertia_kg_m2{400.0};   ///< I_x
  double cg_to_front_axle_m{1.2};     ///< c
  double cg_to_rear_axle_m{1.5};      ///< d
  double track_front_m{1.5};
  double track_rear_m{1.5};
  PerCorner unsprung_mass_kg{50.0, 50.0, 50.0, 50.0};
  PerCorner spring_N_per_m{7500.0, 7500.0, 7500.0, 7500.0};
  PerCorner damper_Ns_per_m{750.0, 750.0, 750.0, 750.0};
  PerCorner tire_stiffness_N_per_m{75000.0, 75000.0, 100000.0, 100000.0};
  PerCorner tire_damping_Ns_per_m{550.0, 550.0, 600.0, 600.0};
  /// Anti-roll bars as a spring between the left and right deflections of an axle:
  /// potential k_bar (delta_left - delta_right)^2 / 2 (0: none).
  double anti_roll_front_N_per_m{0.0};
  double anti_roll_rear_N_per_m{0.0};
  double stroke_limit_m{0.3};
  double gravity_m_per_s2{9.81};
  bool operator==(const FullCarParams&) const = default;
};

/// Throws std::invalid_argument naming the field (with its corner), its value and the allowed
/// range, as Validate(HalfCarParams) does.
void Validate(const FullCarParams& params);

/// The full car whose two sides are each half of `axles` (masses, springs, dampers and tires of
/// each axle shared equally), with the given roll inertia and tracks.
FullCarParams SymmetricFullCar(const HalfCarParams& axles, double roll_inertia_kg_m2,
                               double track_front_m, double track_rear_m);

/// The road under each corner: heights and rates.
struct FullCarRoad {
  PerCorner z_m{};
  PerCorner zdot_m_per_s{};
};

class FullCar {
 public:
  static constexpr std::string_view kName{"full"};
  static constexpr int kDegreesOfFreedom = 7;
  /// q = (z_s, theta, phi, z_fl, z_fr, z_rl, z_rr); the state interleaves each with its rate.
  /// (Names of their own: the half car's kZs, kPitch, ... are in the same namespace.)
  enum Index : int {
    kHeave = 0,
    kHeaveRate = 1,
    kPitchAngle = 2,
    kPitchRate = 3,
    kRollAngle = 4,
    kRollRate = 5,
    kWheel0 = 6  ///< z_u of corner i at kWheel0 + 2 i, its rate one after
  };
  using State = std::array<double, 14>;
  using Params = FullCarParams;
  /// The state's names in files (unit-suffixed), in state order.
  static constexpr std::array<std::string_view, 14> kStateNames{
      "z_s_m",    "z_s_dot_m_per_s",    "theta_rad", "theta_dot_rad_per_s",
      "phi_rad",  "phi_dot_rad_per_s",  "z_u_fl_m",  "z_u_fl_dot_m_per_s",
      "z_u_fr_m", "z_u_fr_dot_m_per_s", "z_u_rl_m",  "z_u_rl_dot_m_per_s",
      "z_u_rr_m", "z_u_rr_dot_m_per_s"};
  using Road = FullCarRoad;
  using Forces = PerCorner;  ///< actuator forces per corner, N, positive pushes the body up
  using Matrix = Eigen::Matrix<double, 7, 7>;

  /// Throws what Validate(FullCarParams) and Validate(PlantPhysics) throw. With `physics`, each
  /// corner has an end stop beside its suspension and its tire's unilateral contact against the
  /// corner's static load (plant_physics.h, StaticLoads). The stop's stiffness and damping are
  /// an axle's, as the half car's, so each corner's stop gives half of EndStopForce.
  FullCar(const FullCarParams& params, MomentArms arms, const PlantPhysics& physics = {});

  State Derivatives(const State& x, const Road& road, const Forces& u) const noexcept;

  /// Deflections delta_i (m), their rates (m/s) and suspension forces (N, positive pulls the
  /// body down: spring, damper, anti-roll bar and, with end stops, the stop) per corner.
  struct Suspension {
    PerCorner deflection_m{};
    PerCorner rate_m_per_s{};
    PerCorner force_N{};
    PerCorner stop_N{};  ///< the end stop's part of force_N
  };
  Suspension SuspensionOf(const State& x) const noexcept;
  /// The tire forces per corner (N, positive = load taken off the tire): k_t (z_u - z_r) +
  /// c_t (z_u' - z_r'), with a unilateral tire at most the corner's static load.
  PerCorner TireForcesOf(const State& x, const Road& road) const noexcept;
  /// Each corner's static wheel load: its axle's share of the sprung mass by the axle
  /// distances, halved, plus its unsprung mass, times g (N).
  const PerCorner& StaticLoads() const noexcept { return static_load_N_; }
  /// Whether corner i's unilateral tire is off the road at (x, road).
  bool Airborne(const State& x, const Road& road, int corner) const noexcept;
  const PlantPhysics& physics() const noexcept { return physics_; }

  /// M, C, K of the small-angle motion.
  Matrix MassMatrix() const;
  Matrix DampingMatrix() const;
  Matrix StiffnessMatrix() const;

  double MechanicalEnergy(const State& x) const noexcept;

  /// x_i and y_i of corner i (m).
  double LongitudinalArm(int corner) const noexcept { return x_[corner]; }
  double LateralArm(int corner) const noexcept { return y_[corner]; }
  const FullCarParams& params() const noexcept { return p_; }

 private:
  /// corner i's tire force without the contact's limit
  double DynamicTireForce(const State& x, const Road& road, int corner) const noexcept;

  FullCarParams p_;
  MomentArms arms_;
  PlantPhysics physics_;
  PerCorner x_{};  // ahead of the centre of gravity
  PerCorner y_{};  // to its left
  PerCorner static_load_N_{};
};

}  // namespace suspsim
