#include "suspsim/control/lq_frontier.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "base/require.h"
#include "suspsim/estimation/riccati.h"

namespace suspsim {
namespace {

using detail::RequireNonNegative;
using detail::RequirePositive;

/// The mean of the front and rear variances of the axis variable, from the state covariance.
double AxisVariance(const HalfCarParams& p, FrontierAxis axis, const LqrStateMatrix& cov) {
  switch (axis) {
    case FrontierAxis::kDeflection:
      return 0.5 * (cov(kLqrDeflectionFront, kLqrDeflectionFront) +
                    cov(kLqrDeflectionRear, kLqrDeflectionRear));
    case FrontierAxis::kTireLoad: {
      // Only the springs' part k_t (z_u - z_r): the tire damper's c_t (z_u_dot - z_r_dot) holds
      // the white road velocity itself and has no finite variance.
      const double kf = p.tire_stiffness_front_N_per_m;
      const double kr = p.tire_stiffness_rear_N_per_m;
      return 0.5 * (kf * kf * cov(kLqrTireFront, kLqrTireFront) +
                    kr * kr * cov(kLqrTireRear, kLqrTireRear));
    }
  }
  throw std::invalid_argument("FrontierAxis: unknown value");
}

PlacedPoint Evaluate(const HalfCarParams& p, const LinearHalfCar& m, const LqrGain& k,
                     FrontierAxis axis, double w) {
  const LqrStateMatrix cov = IndependentRoadCovariance(m, k, w);
  const Eigen::Matrix<double, kLqrNumOutputs, kLqrNumStates> c_y = m.c - m.d * k;
  const Eigen::Matrix<double, kLqrNumOutputs, kLqrNumOutputs> cov_y = c_y * cov * c_y.transpose();
  PlacedPoint e;
  e.rms_heave_accel_m_per_s2 = std::sqrt(std::max(cov_y(0, 0), 0.0));
  e.rms_axis = std::sqrt(std::max(AxisVariance(p, axis, cov), 0.0));
  e.regularisation_m2_per_s4 = kFrontierPitchAccelWeight_m2 * cov_y(1, 1) +
                               kFrontierForceWeight_per_kg2 * (k * cov * k.transpose()).trace();
  if (axis == FrontierAxis::kTireLoad) {
    e.regularisation_m2_per_s4 +=
        kFrontierTireAxisDeflectionWeight_per_s4 * AxisVariance(p, FrontierAxis::kDeflection, cov);
  }
  return e;
}

}  // namespace

LqrGain HookGain(const HookCoefficients& k, const HalfCarParams& nominal) {
  const double c = nominal.cg_to_front_axle_m;
  const double d = nominal.cg_to_rear_axle_m;
  // F_f = -sky_f (z_s_dot - c psi_dot) + ground_f z_uf_dot = -K.row(0) x, the rear alike.
  LqrGain gain = LqrGain::Zero();
  gain(0, kLqrHeaveRate) = k.sky_front_Ns_per_m;
  gain(0, kLqrPitchRate) = -k.sky_front_Ns_per_m * c;
  gain(0, kLqrWheelFrontRate) = -k.ground_front_Ns_per_m;
  gain(1, kLqrHeaveRate) = k.sky_rear_Ns_per_m;
  gain(1, kLqrPitchRate) = k.sky_rear_Ns_per_m * d;
  gain(1, kLqrWheelRearRate) = -k.ground_rear_Ns_per_m;
  return gain;
}

LqrStateMatrix IndependentRoadCovariance(const LinearHalfCar& m, const LqrGain& k,
                                         double road_velocity_intensity_m2_per_s) {
  RequireNonNegative(road_velocity_intensity_m2_per_s, "road_velocity_intensity_m2_per_s");
  const LqrStateMatrix a_cl = m.a - m.b * k;
  const Eigen::VectorXcd poles = a_cl.eigenvalues();
  for (Eigen::Index i = 0; i < poles.size(); ++i) {
    if (!(poles(i).real() < 0.0)) {
      throw std::invalid_argument(fmt::format(
          "IndependentRoadCovariance: the closed loop A - B K has the eigenvalue {} {:+}i, not "
          "in the open left half-plane: no stationary response",
          poles(i).real(), poles(i).imag()));
    }
  }
  // One Lyapunov equation for both inputs: W E E' = W (E_f E_f' + E_r E_r'), so its solution is
  // P_ff + P_rr (linearity), the covariance with the two road velocities uncorrelated.
  const Eigen::MatrixXd p =
      SolveLyapunov(a_cl, road_velocity_intensity_m2_per_s * m.e * m.e.transpose());
  return 0.5 * (p + p.transpose());
}

LqrWeights FrontierWeights(const HalfCarParams& nominal, FrontierAxis axis, double rho) {
  RequirePositive(rho, "rho");
  LqrWeights w;
  w.heave_accel_weight = 1.0;
  w.pitch_accel_weight_m2 = kFrontierPitchAccelWeight_m2;
  w.force_weight_per_kg2 = kFrontierForceWeight_per_kg2;
  w.deflection_front_weight_per_s4 = 0.0;
  w.deflection_rear_weight_per_s4 = 0.0;
  w.tire_deflection_front_weight_per_s4 = 0.0;
  w.tire_deflection_rear_weight_per_s4 = 0.0;
  // rho on the mean of the two variances: rho / 2 on each side's.
  switch (axis) {
    case FrontierAxis::kDeflection:
      w.deflection_front_weight_per_s4 = 0.5 * rho;
      w.deflection_rear_weight_per_s4 = 0.5 * rho;
      break;
    case FrontierAxis::kTireLoad: {
      const double kf = nominal.tire_stiffness_front_N_per_m;
      const double kr = nominal.tire_stiffness_rear_N_per_m;
      w.tire_deflection_front_weight_per_s4 = 0.5 * rho * kf * kf;
      w.tire_deflection_rear_weight_per_s4 = 0.5 * rho * kr * kr;
      w.deflection_front_weight_per_s4 = 0.5 * kFrontierTireAxisDeflectionWeight_per_s4;
      w.deflection_rear_weight_per_s4 = 0.5 * kFrontierTireAxisDeflectionWeight_per_s4;
      break;
    }
  }
  return w;
}

std::vector<double> FrontierRhoGrid(FrontierAxis axis, int points) {
  if (points < 2) {
    throw std::invalid_argument(fmt::format("FrontierRhoGrid: points = {}: must be >= 2", points));
  }
  const bool deflection = axis == FrontierAxis::kDeflection;
  const double lo = deflection ? -1.0 : -9.0;
  const double hi = deflection ? 6.0 : -5.0;
  std::vector<double> rho;
  rho.reserve(static_cast<std::size_t>(points));
  for (int i = 0; i < points; ++i) {
    rho.push_back(std::pow(10.0, lo + (hi - lo) * i / (points - 1)));
  }
  return rho;
}

std::vector<FrontierPoint> TraceLqFrontier(const HalfCarParams& nominal, FrontierAxis axis,
                                           double road_velocity_intensity_m2_per_s, int points) {
  RequirePositive(road_velocity_intensity_m2_per_s, "road_velocity_intensity_m2_per_s");
  std::vector<FrontierPoint> out;
  for (const double rho : FrontierRhoGrid(axis, points)) {
    const LqrDesign design = DesignLqr(nominal, FrontierWeights(nominal, axis, rho));
    const PlacedPoint e =
        Evaluate(nominal, design.model, design.k, axis, road_velocity_intensity_m2_per_s);
    FrontierPoint f;
    f.rho = rho;
    f.rms_heave_accel_m_per_s2 = e.rms_heave_accel_m_per_s2;
    f.rms_axis = e.rms_axis;
    f.regularisation_m2_per_s4 = e.regularisation_m2_per_s4;
    f.k = design.k;
    out.push_back(f);
  }
  return out;
}

PlacedPoint PlaceGain(const HalfCarParams& nominal, const LqrGain& k, FrontierAxis axis,
                      double road_velocity_intensity_m2_per_s) {
  const LinearHalfCar m = LinearHalfCarModel(nominal);
  return Evaluate(nominal, m, k, axis, road_velocity_intensity_m2_per_s);
}

double AccelerationAboveFrontier(const std::vector<FrontierPoint>& frontier,
                                 const PlacedPoint& point) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double x = point.rms_axis;
  for (std::size_t i = 1; i < frontier.size(); ++i) {
    const FrontierPoint& a = frontier[i - 1];
    const FrontierPoint& b = frontier[i];
    const double lo = std::min(a.rms_axis, b.rms_axis);
    const double hi = std::max(a.rms_axis, b.rms_axis);
    if (!(x >= lo && x <= hi) || !(lo > 0.0)) continue;
    // The curve is close to a power law over each interval: interpolate log a in log x.
    const double t = hi > lo ? std::log(x / a.rms_axis) / std::log(b.rms_axis / a.rms_axis) : 0.0;
    const double log_acc = std::log(a.rms_heave_accel_m_per_s2) +
                           t * std::log(b.rms_heave_accel_m_per_s2 / a.rms_heave_accel_m_per_s2);
    return point.rms_heave_accel_m_per_s2 / std::exp(log_acc);
  }
  return nan;
}

double WorstFrontierSlack(const std::vector<FrontierPoint>& frontier, const PlacedPoint& point) {
  double worst = std::numeric_limits<double>::quiet_NaN();
  const double a2 = point.rms_heave_accel_m_per_s2 * point.rms_heave_accel_m_per_s2;
  const double x2 = point.rms_axis * point.rms_axis;
  for (const FrontierPoint& f : frontier) {
    // The whole cost J_rho, regularisation included: only for it is K* the exact optimum (the
    // acceleration-and-axis part alone can be undercut by a gain whose pitch costs less).
    const double optimum = f.rms_heave_accel_m_per_s2 * f.rms_heave_accel_m_per_s2 +
                           f.rho * f.rms_axis * f.rms_axis + f.regularisation_m2_per_s4;
    const double cost = a2 + f.rho * x2 + point.regularisation_m2_per_s4;
    const double slack = (cost - optimum) / optimum;
    if (!(slack >= worst)) worst = slack;  // the first one replaces the NaN
  }
  return worst;
}

}  // namespace suspsim
