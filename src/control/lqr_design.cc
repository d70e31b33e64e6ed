#include "suspsim/control/lqr_design.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <utility>

#include <fmt/format.h>
#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include "base/require.h"
#include "suspsim/base/units.h"
#include "suspsim/base/validation_error.h"
#include "suspsim/estimation/riccati.h"

namespace suspsim {
namespace {

using detail::RequireNonNegative;
using detail::RequirePositive;

constexpr double kIsoReference_cycle_per_m = 0.1;  // n0 of ISO 8608

using StateRow = Eigen::Matrix<double, 1, kLqrNumStates>;

/// A row over x with the given entries at (index, value) pairs.
StateRow Row(std::initializer_list<std::pair<int, double>> entries) {
  StateRow row = StateRow::Zero();
  for (const auto& [index, value] : entries) row(index) = value;
  return row;
}

}  // namespace

LinearHalfCar LinearHalfCarModel(const HalfCarParams& p) {
  Validate(p);
  const double c = p.cg_to_front_axle_m;
  const double d = p.cg_to_rear_axle_m;
  LinearHalfCar m;
  m.a.setZero();
  m.b.setZero();
  m.e.setZero();

  // Kinematics: the deflections' rates are the relative velocities (psi > 0 lowers the front,
  // so the body point over the front axle moves at z_s_dot - c psi_dot), the tires' rates the
  // wheel's velocity less the road's.
  m.a.row(kLqrDeflectionFront) =
      Row({{kLqrHeaveRate, 1.0}, {kLqrPitchRate, -c}, {kLqrWheelFrontRate, -1.0}});
  m.a.row(kLqrDeflectionRear) =
      Row({{kLqrHeaveRate, 1.0}, {kLqrPitchRate, d}, {kLqrWheelRearRate, -1.0}});
  m.a(kLqrTireFront, kLqrWheelFrontRate) = 1.0;
  m.a(kLqrTireRear, kLqrWheelRearRate) = 1.0;
  m.e(kLqrTireFront, 0) = -1.0;
  m.e(kLqrTireRear, 1) = -1.0;

  // The forces between the bodies as rows over x (positive suspension force pulls the body
  // down; positive tire force takes load off the tire), and their road parts.
  const StateRow susp_front = p.spring_front_N_per_m * Row({{kLqrDeflectionFront, 1.0}}) +
                              p.damper_front_Ns_per_m * m.a.row(kLqrDeflectionFront);
  const StateRow susp_rear = p.spring_rear_N_per_m * Row({{kLqrDeflectionRear, 1.0}}) +
                             p.damper_rear_Ns_per_m * m.a.row(kLqrDeflectionRear);
  const StateRow tire_front = Row({{kLqrTireFront, p.tire_stiffness_front_N_per_m},
                                   {kLqrWheelFrontRate, p.tire_damping_front_Ns_per_m}});
  const StateRow tire_rear = Row({{kLqrTireRear, p.tire_stiffness_rear_N_per_m},
                                  {kLqrWheelRearRate, p.tire_damping_rear_Ns_per_m}});
  // The tire damper acts on z_u_dot - z_r_dot: -c_t z_r_dot in the tire force.

  // m_s z_s_ddot = F_uf + F_ur - F_f - F_r
  m.a.row(kLqrHeaveRate) = -(susp_front + susp_rear) / p.sprung_mass_kg;
  m.b.row(kLqrHeaveRate) << 1.0 / p.sprung_mass_kg, 1.0 / p.sprung_mass_kg;
  // I psi_ddot = d F_ur - c F_uf + c F_f - d F_r (eq. 1, constant arms)
  m.a.row(kLqrPitchRate) = (c * susp_front - d * susp_rear) / p.pitch_inertia_kg_m2;
  m.b.row(kLqrPitchRate) << -c / p.pitch_inertia_kg_m2, d / p.pitch_inertia_kg_m2;
  // m_uf z_uf_ddot = -F_uf - F_tf + F_f, with F_tf's road part -c_tf z_rf_dot
  m.a.row(kLqrWheelFrontRate) = (susp_front - tire_front) / p.unsprung_mass_front_kg;
  m.b(kLqrWheelFrontRate, 0) = -1.0 / p.unsprung_mass_front_kg;
  m.e(kLqrWheelFrontRate, 0) = p.tire_damping_front_Ns_per_m / p.unsprung_mass_front_kg;
  m.a.row(kLqrWheelRearRate) = (susp_rear - tire_rear) / p.unsprung_mass_rear_kg;
  m.b(kLqrWheelRearRate, 1) = -1.0 / p.unsprung_mass_rear_kg;
  m.e(kLqrWheelRearRate, 1) = p.tire_damping_rear_Ns_per_m / p.unsprung_mass_rear_kg;

  // y = [z_s_ddot, psi_ddot, deflections, tire deflections]: the accelerations are the body's
  // rows of A and B (so the cost weighs u too), the deflections states.
  m.c.setZero();
  m.d.setZero();
  m.c.row(0) = m.a.row(kLqrHeaveRate);
  m.c.row(1) = m.a.row(kLqrPitchRate);
  m.d.row(0) = m.b.row(kLqrHeaveRate);
  m.d.row(1) = m.b.row(kLqrPitchRate);
  m.c(2, kLqrDeflectionFront) = 1.0;
  m.c(3, kLqrDeflectionRear) = 1.0;
  m.c(4, kLqrTireFront) = 1.0;
  m.c(5, kLqrTireRear) = 1.0;
  return m;
}

void Validate(const LqrWeights& w) {
  RequireNonNegative(w.heave_accel_weight, "heave_accel_weight");
  RequireNonNegative(w.pitch_accel_weight_m2, "pitch_accel_weight_m2");
  RequireNonNegative(w.deflection_front_weight_per_s4, "deflection_front_weight_per_s4");
  RequireNonNegative(w.deflection_rear_weight_per_s4, "deflection_rear_weight_per_s4");
  RequireNonNegative(w.tire_deflection_front_weight_per_s4, "tire_deflection_front_weight_per_s4");
  RequireNonNegative(w.tire_deflection_rear_weight_per_s4, "tire_deflection_rear_weight_per_s4");
  RequireNonNegative(w.force_weight_per_kg2, "force_weight_per_kg2");
  // R = D' Qy D + R_u: D's two acceleration rows are independent, so R > 0 needs both of their
  // weights, or a force weight.
  if (w.force_weight_per_kg2 == 0.0 &&
      (w.heave_accel_weight == 0.0 || w.pitch_accel_weight_m2 == 0.0)) {
    throw ValidationError(
        "force_weight_per_kg2", detail::ValueText(w.force_weight_per_kg2),
        fmt::format("must be > 0 when heave_accel_weight ({}) or pitch_accel_weight_m2 ({}) is 0: "
                    "the force weight R = D' Qy D + R_u is singular otherwise",
                    w.heave_accel_weight, w.pitch_accel_weight_m2));
  }
}

LqrDesign DesignLqr(const HalfCarParams& nominal, const LqrWeights& weights) {
  Validate(weights);
  LqrDesign design;
  design.nominal = nominal;
  design.weights = weights;
  design.model = LinearHalfCarModel(nominal);
  const LinearHalfCar& m = design.model;
  Eigen::Matrix<double, kLqrNumOutputs, 1> q_diag;
  q_diag << weights.heave_accel_weight, weights.pitch_accel_weight_m2,
      weights.deflection_front_weight_per_s4, weights.deflection_rear_weight_per_s4,
      weights.tire_deflection_front_weight_per_s4, weights.tire_deflection_rear_weight_per_s4;
  design.q_y = q_diag.asDiagonal();
  design.r_u = weights.force_weight_per_kg2 *
               Eigen::Matrix<double, kLqrNumInputs, kLqrNumInputs>::Identity();
  design.q = m.c.transpose() * design.q_y * m.c;
  design.s = m.c.transpose() * design.q_y * m.d;
  design.r = m.d.transpose() * design.q_y * m.d + design.r_u;
  design.q = 0.5 * (design.q + design.q.transpose()).eval();
  design.r = 0.5 * (design.r + design.r.transpose()).eval();
  design.x = SolveContinuousRiccati(m.a, m.b, design.q, design.r, design.s);
  design.k = design.r.ldlt().solve(m.b.transpose() * design.x + design.s.transpose());
  return design;
}

LqrPrediction PredictRms(const LqrDesign& design, const LqrGain& k,
                         double road_velocity_intensity_m2_per_s, double delay_s) {
  RequireNonNegative(road_velocity_intensity_m2_per_s, "road_velocity_intensity_m2_per_s");
  RequireNonNegative(delay_s, "delay_s");
  const LinearHalfCar& m = design.model;
  const Eigen::MatrixXd a_cl = m.a - m.b * k;
  const Eigen::VectorXcd poles = a_cl.eigenvalues();
  for (Eigen::Index i = 0; i < poles.size(); ++i) {
    if (!(poles(i).real() < 0.0)) {
      throw std::invalid_argument(
          fmt::format("PredictRms: the closed loop A - B K has the eigenvalue {} {:+}i, not in "
                      "the open left half-plane: no stationary response",
                      poles(i).real(), poles(i).imag()));
    }
  }
  const double w = road_velocity_intensity_m2_per_s;
  const Eigen::VectorXd e_f = m.e.col(0);
  const Eigen::VectorXd e_r = m.e.col(1);
  // x = x_f + x_r, the responses to the front input w(t) and to the rear one w(t - delay).
  const Eigen::MatrixXd p_ff = SolveLyapunov(a_cl, w * e_f * e_f.transpose());
  const Eigen::MatrixXd p_rr = SolveLyapunov(a_cl, w * e_r * e_r.transpose());
  // Y = int_0^inf e^(A s) E_f W E_r' e^(A' s) ds solves A Y + Y A' = -E_f W E_r' (not
  // symmetric: a Sylvester equation with B = A'); M = E[x_f(t) x_r(t)'] = e^(A delay) Y.
  const Eigen::MatrixXd y = SolveSylvester(a_cl, a_cl.transpose(), -w * e_f * e_r.transpose());
  const Eigen::MatrixXd cross = (a_cl * delay_s).exp() * y;
  const Eigen::MatrixXd p = p_ff + p_rr + cross + cross.transpose();

  LqrPrediction out;
  out.state_covariance = 0.5 * (p + p.transpose());
  const Eigen::MatrixXd c_y = m.c - m.d * k;  // y = C x + D u with u = -K x
  const Eigen::MatrixXd cov_y = c_y * out.state_covariance * c_y.transpose();
  const Eigen::MatrixXd cov_u = k * out.state_covariance * k.transpose();
  const auto rms = [](double variance) { return std::sqrt(std::max(variance, 0.0)); };
  out.heave_accel_m_per_s2 = rms(cov_y(0, 0));
  out.pitch_accel_rad_per_s2 = rms(cov_y(1, 1));
  out.deflection_front_m = rms(cov_y(2, 2));
  out.deflection_rear_m = rms(cov_y(3, 3));
  out.tire_deflection_front_m = rms(cov_y(4, 4));
  out.tire_deflection_rear_m = rms(cov_y(5, 5));
  out.force_front_N = rms(cov_u(0, 0));
  out.force_rear_N = rms(cov_u(1, 1));
  out.cost_m2_per_s4 = (design.q_y * cov_y).trace() + (design.r_u * cov_u).trace();
  return out;
}

LqrPrediction PredictRmsOptimal(const LqrDesign& design, double road_velocity_intensity_m2_per_s,
                                double delay_s) {
  return PredictRms(design, design.k, road_velocity_intensity_m2_per_s, delay_s);
}

LqrPrediction PredictRmsPassive(const LqrDesign& design, double road_velocity_intensity_m2_per_s,
                                double delay_s) {
  return PredictRms(design, LqrGain::Zero(), road_velocity_intensity_m2_per_s, delay_s);
}

double IsoRoadVelocityIntensity(double roughness_m3, double speed_m_per_s) {
  RequirePositive(roughness_m3, "roughness_m3");
  RequirePositive(speed_m_per_s, "speed_m_per_s");
  // One-sided in Hz: G_v(f) = (2 pi f)^2 G_d(n = f / V) / V = (2 pi n0)^2 G_d(n0) V. A white
  // process with E[w(t) w(t + s)] = W delta(s) has the two-sided PSD W per Hz, one-sided 2 W.
  const double one_sided = (2.0 * kPi * kIsoReference_cycle_per_m) *
                           (2.0 * kPi * kIsoReference_cycle_per_m) * roughness_m3 * speed_m_per_s;
  return 0.5 * one_sided;
}

}  // namespace suspsim
