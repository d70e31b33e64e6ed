#pragma once
/// @file lq_frontier.h
/// The linear-quadratic trade-off curves ("frontiers") of the nominal half car: the least RMS
/// heave acceleration a linear state feedback can reach for a given RMS suspension deflection or
/// RMS dynamic tire load, traced by LQ designs of the cost
///
///   J_rho = E[z_s_ddot^2] + rho E[(v_f^2 + v_r^2) / 2] + (regularisation)
///
/// (v the axis variable: suspension deflection, or tire load k_t times tire deflection), and any
/// gain placed against them. The road is a white vertical velocity of intensity W under each
/// tire, the two uncorrelated (no wheelbase delay): the problem the static LQ gain is optimal
/// for. docs/baselines.md gives the argument and the numbers.

#include <vector>

#include "suspsim/control/controllers/hook_damping.h"
#include "suspsim/control/lqr_design.h"
#include "suspsim/vehicle/half_car.h"

namespace suspsim {

/// The variable that the heave acceleration is traded against.
enum class FrontierAxis {
  kDeflection,  ///< RMS suspension deflection sqrt((var_f + var_r) / 2), m
  kTireLoad,    ///< RMS dynamic tire load sqrt((var_f + var_r) / 2) of k_t (z_u - z_r), N
};

/// The regularisation of every frontier design, part of its cost J_rho. The heave acceleration
/// does not see the differential force F_f = -F_r (it moves no heave), so without a pitch weight
/// R = D' Qy D is singular and the infimum is a cheap-control limit of unbounded gains; weights
/// below 1e-2 m^2 make the Riccati solution inaccurate at the stiff end, so the pitch stays
/// weighted (1 rad/s^2 of pitch counts as 0.1 m/s^2 of heave) and the force needs no weight. On
/// the tire-load axis the body's height over the road is in no cost (a free-floating body has
/// zero acceleration): the Riccati pencil has an undetectable mode at zero, and a small
/// suspension deflection weight keeps the body on the car. docs/baselines.md gives their share.
inline constexpr double kFrontierPitchAccelWeight_m2 = 1e-2;
inline constexpr double kFrontierForceWeight_per_kg2 = 0.0;
inline constexpr double kFrontierTireAxisDeflectionWeight_per_s4 = 1e-2;  ///< on the mean

/// The hook law F = -c_sky v_body + c_ground v_wheel per axle as a gain of the LQ state, u = -K x
/// (v_body front z_s_dot - c psi_dot, rear z_s_dot + d psi_dot with the nominal c, d).
LqrGain HookGain(const HookCoefficients& k, const HalfCarParams& nominal);

/// The stationary covariance of x' = (A - B K) x + E w with the front and rear road velocities
/// independent white noises of intensity W each: A_cl P + P A_cl' + W E E' = 0, i.e. P_ff + P_rr
/// of PredictRms without the cross term. Throws std::invalid_argument if A - B K is not stable
/// or W is negative or not finite.
LqrStateMatrix IndependentRoadCovariance(const LinearHalfCar& model, const LqrGain& k,
                                         double road_velocity_intensity_m2_per_s);

/// Where a gain lies: its RMS heave acceleration and axis value on the independent-input road.
struct PlacedPoint {
  double rms_heave_accel_m_per_s2{};
  double rms_axis{};  ///< m (kDeflection) or N (kTireLoad)
  /// The regularisation terms of J_rho at this gain, (m/s^2)^2 (independent of rho).
  double regularisation_m2_per_s4{};
};

/// One LQ design of the curve.
struct FrontierPoint {
  double rho{};  ///< the axis weight: 1/s^4 (kDeflection) or (m/s^2)^2 / N^2 (kTireLoad)
  double rms_heave_accel_m_per_s2{};
  double rms_axis{};
  /// The regularisation's part of the design's cost, (m/s^2)^2 (pitch and force terms).
  double regularisation_m2_per_s4{};
  LqrGain k;
};

/// The weights of the frontier design at rho for the axis (heave weight 1, the axis weight rho/2
/// per side, times k_t^2 for the tire load, plus the regularisation above), so that the cost is
/// J_rho = E[z_s_ddot^2] + rho (axis RMS)^2 + regularisation.
LqrWeights FrontierWeights(const HalfCarParams& nominal, FrontierAxis axis, double rho);

/// The rho grid of TraceLqFrontier: `points` values log-spaced over [1e-1, 1e6] 1/s^4
/// (kDeflection) or [1e-9, 1e-5] (m/s^2)^2/N^2 (kTireLoad), from a nearly free body (a few
/// mm/s^2) to a nearly rigid suspension or a tire-load-first design (2 m/s^2 and more); beyond
/// them the gains exceed 1e7 N/m and the Riccati solution loses its accuracy. Throws if
/// points < 2.
std::vector<double> FrontierRhoGrid(FrontierAxis axis, int points);

/// The curve, one LQ design per rho of FrontierRhoGrid (rho ascending: the axis value falls, the
/// acceleration rises). Throws std::invalid_argument on bad parameters or W <= 0.
std::vector<FrontierPoint> TraceLqFrontier(const HalfCarParams& nominal, FrontierAxis axis,
                                           double road_velocity_intensity_m2_per_s, int points);

/// The gain's point on the same road (throws std::invalid_argument if A - B K is not stable).
PlacedPoint PlaceGain(const HalfCarParams& nominal, const LqrGain& k, FrontierAxis axis,
                      double road_velocity_intensity_m2_per_s);

/// The point's RMS acceleration over the frontier's at the same axis value (log-log
/// interpolation between the traced points): 1 on the curve, > 1 above it. NaN when the axis
/// value lies outside the traced range.
double AccelerationAboveFrontier(const std::vector<FrontierPoint>& frontier,
                                 const PlacedPoint& point);

/// min over the frontier's rho of [J_rho(point) - J_rho(K*)] / J_rho(K*), J_rho = a^2 + rho x^2
/// + regularisation, with (a, x) the point and (a*, x*) the design K* at rho. The LQ inequality
/// J_rho(K) >= J_rho(K*) makes it >= 0 (within rounding) for every stabilising static state
/// feedback: no such gain lies below any of the curve's supporting lines. NaN for an empty
/// frontier.
double WorstFrontierSlack(const std::vector<FrontierPoint>& frontier, const PlacedPoint& point);

}  // namespace suspsim
