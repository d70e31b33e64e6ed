#pragma once
/// @file lqr_design.h
/// The linear-quadratic (H2) optimal active suspension of the half car: the linear model of
/// eq. (3) with constant arms (MomentArms::kConstant) in road-relative coordinates, the cost
/// E[y' Qy y + u' R_u u] on the body's accelerations, the suspension and tire deflections and
/// the forces, its Riccati solution (SLICOT's SB02OD, estimation/riccati.h) and the stationary
/// RMS of every output on a white road-velocity input whose rear copy is the front one delayed
/// by the wheelbase time (exact, by Lyapunov and Sylvester equations). docs/baselines.md
/// derives the model, the cost and the prediction.

#include <Eigen/Core>

#include "suspsim/vehicle/half_car.h"

namespace suspsim {

/// The road-relative state of the linear model (all measured from the static equilibrium).
enum LqrStateIndex : int {
  kLqrDeflectionFront = 0,  ///< z_s - c psi - z_uf, m (front suspension deflection)
  kLqrDeflectionRear = 1,   ///< z_s + d psi - z_ur, m (rear suspension deflection)
  kLqrTireFront = 2,        ///< z_uf - z_rf, m (front tire deflection; > 0 unloads the tire)
  kLqrTireRear = 3,         ///< z_ur - z_rr, m (rear tire deflection)
  kLqrHeaveRate = 4,        ///< z_s_dot, m/s
  kLqrPitchRate = 5,        ///< psi_dot, rad/s
  kLqrWheelFrontRate = 6,   ///< z_uf_dot, m/s
  kLqrWheelRearRate = 7,    ///< z_ur_dot, m/s
  kLqrNumStates = 8
};
/// The inputs u = [F_uf, F_ur] (N, positive pushes the body up, reaction on the wheel) and the
/// disturbances w = [z_rf_dot, z_rr_dot] (m/s, the road's vertical velocity under each tire).
inline constexpr int kLqrNumInputs = 2;
inline constexpr int kLqrNumDisturbances = 2;
/// The weighted outputs y = [z_s_ddot, psi_ddot, deflection front, rear, tire deflection front,
/// rear] (m/s^2, rad/s^2, m, m, m, m).
inline constexpr int kLqrNumOutputs = 6;

using LqrStateMatrix = Eigen::Matrix<double, kLqrNumStates, kLqrNumStates>;
using LqrInputMatrix = Eigen::Matrix<double, kLqrNumStates, kLqrNumInputs>;
using LqrGain = Eigen::Matrix<double, kLqrNumInputs, kLqrNumStates>;

/// x' = A x + B u + E w of the half car (constant arms, small angles). The tire dampers put the
/// road velocity into the wheels' equations too: E's wheel rows are c_t / m_u.
struct LinearHalfCar {
  LqrStateMatrix a;
  LqrInputMatrix b;
  Eigen::Matrix<double, kLqrNumStates, kLqrNumDisturbances> e;
  /// y = C x + D u (the body accelerations are rows of A and B).
  Eigen::Matrix<double, kLqrNumOutputs, kLqrNumStates> c;
  Eigen::Matrix<double, kLqrNumOutputs, kLqrNumInputs> d;
};
/// The linear model of the given (nominal) parameters; Validate(params) first.
LinearHalfCar LinearHalfCarModel(const HalfCarParams& params);

/// The weights of the cost J = E[y' Qy y + u' R_u u], Qy = diag of the six output weights,
/// R_u = force weight times the identity. The cost is in (m/s^2)^2: the heave acceleration's
/// weight is 1 and every other weight converts its output into an equivalent heave acceleration,
/// as in the quarter-car cost E[z_s_ddot^2 + rho_1 deflection^2 + rho_2 tire deflection^2] of
/// Hrovat (1997, Automatica 33(10), section 3), whose structure this is. The default values are
/// not the paper's: each is (1 m/s^2 / reference)^2, normalising the output by a reference
/// value assumed here (docs/baselines.md): pitch acceleration 1 rad/s^2; suspension deflection
/// z_M / 3 = 0.1 m (three standard deviations to the stroke limit of half_car.h); tire deflection
/// a third of the static one of the nominal car (m g / k_t: 50.1 mm front, 31.1 mm rear), at
/// which a Gaussian tire load lifts the wheel 0.13 % of the time.
struct LqrWeights {
  double heave_accel_weight{1.0};                      ///< on z_s_ddot^2, dimensionless
  double pitch_accel_weight_m2{1.0};                   ///< on psi_ddot^2: (1 m/s^2 / 1 rad/s^2)^2
  double deflection_front_weight_per_s4{100.0};        ///< (1 m/s^2 / 0.1 m)^2
  double deflection_rear_weight_per_s4{100.0};         ///< (1 m/s^2 / 0.1 m)^2
  double tire_deflection_front_weight_per_s4{3580.0};  ///< (1 m/s^2 / 16.71 mm)^2
  double tire_deflection_rear_weight_per_s4{9330.0};   ///< (1 m/s^2 / 10.36 mm)^2
  /// On F_uf^2 + F_ur^2. Zero by default, as in Hrovat's cost: the acceleration term already
  /// weighs the force (R = D' Qy D > 0 with both acceleration weights positive).
  double force_weight_per_kg2{0.0};

  bool operator==(const LqrWeights&) const = default;
};

/// Throws std::invalid_argument (ValidationError) naming the field when a weight is negative or
/// not finite, or when R = D' Qy D + R_u is singular: the force weight and at least one of the
/// acceleration weights zero (with a zero force weight both acceleration weights must be > 0).
void Validate(const LqrWeights& weights);

/// The design: the model, the cost's matrices x'Qx + 2 x'S u + u'R u (Q = C'QyC, S = C'QyD,
/// R = D'QyD + R_u), the stabilising solution X of A'X + XA - (XB + S) R^-1 (B'X + S') + Q = 0
/// and the optimal gain K = R^-1 (B'X + S'), u = -K x.
struct LqrDesign {
  HalfCarParams nominal;
  LqrWeights weights;
  LinearHalfCar model;
  Eigen::Matrix<double, kLqrNumOutputs, kLqrNumOutputs> q_y;
  Eigen::Matrix<double, kLqrNumInputs, kLqrNumInputs> r_u;
  LqrStateMatrix q;
  Eigen::Matrix<double, kLqrNumInputs, kLqrNumInputs> r;
  LqrInputMatrix s;
  LqrStateMatrix x;
  LqrGain k;
};

/// Validates both arguments (std::invalid_argument naming the field), then solves the Riccati
/// equation (std::runtime_error when SLICOT finds no stabilising solution).
LqrDesign DesignLqr(const HalfCarParams& nominal, const LqrWeights& weights = {});

/// The stationary RMS of the closed loop's outputs under the road model of PredictRms.
struct LqrPrediction {
  double heave_accel_m_per_s2{};
  double pitch_accel_rad_per_s2{};
  double deflection_front_m{};
  double deflection_rear_m{};
  double tire_deflection_front_m{};
  double tire_deflection_rear_m{};
  double force_front_N{};
  double force_rear_N{};
  /// E[y' Qy y + u' R_u u] of the design's weights, (m/s^2)^2.
  double cost_m2_per_s4{};
  /// The stationary covariance of x, P = P_ff + P_rr + M + M'.
  LqrStateMatrix state_covariance;
};

/// The stationary RMS of the loop x' = (A - B K) x + E_f w(t) + E_r w(t - delay) for a white
/// road velocity w of two-sided intensity W (E[w(t) w(t + s)] = W delta(s), m^2/s) under the
/// front tire and the same signal, delay_s later, under the rear one (delay = wheelbase /
/// speed). Exact: A_cl P_ff + P_ff A_cl' + E_f W E_f' = 0, the same for P_rr, and the
/// cross-covariance M = E[x_f x_r'] = e^(A_cl delay) Y with A_cl Y + Y A_cl' + E_f W E_r' = 0.
/// Any gain K: K = 0 is the passive car, design.k the optimum. Throws std::invalid_argument if
/// W or the delay is negative or not finite, or A - B K is not stable.
LqrPrediction PredictRms(const LqrDesign& design, const LqrGain& k,
                         double road_velocity_intensity_m2_per_s, double delay_s);
/// PredictRms with the optimal gain design.k.
LqrPrediction PredictRmsOptimal(const LqrDesign& design, double road_velocity_intensity_m2_per_s,
                                double delay_s);
/// PredictRms with K = 0: the passive suspension of the nominal car.
LqrPrediction PredictRmsPassive(const LqrDesign& design, double road_velocity_intensity_m2_per_s,
                                double delay_s);

/// The two-sided intensity W (m^2/s) of the road's vertical velocity at speed V for an ISO 8608
/// road G_d(n) = G_d(n0) (n / n0)^-2, n0 = 0.1 cycle/m: the one-sided temporal PSD of the
/// velocity is (2 pi n0)^2 G_d(n0) V (m^2/s per Hz, white), and W is half of it.
double IsoRoadVelocityIntensity(double roughness_m3, double speed_m_per_s);

}  // namespace suspsim
