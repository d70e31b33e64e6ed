// The linear-quadratic optimal active suspension (control/lqr_design.h) and the continuous
// matrix equations it rests on (estimation/riccati.h): the linear model against a numerical
// Jacobian of the plant's own CalcDerivatives, the Riccati solution (residual, symmetry,
// definiteness, a stable loop, optimality against perturbed gains, a scalar closed form), the
// Lyapunov/Sylvester solvers, the delayed-road RMS prediction against a frequency-domain
// integral, and the weights' validation. LqrDesignJson writes the design for the independent
// check against scipy (tests/python/lqr_scipy_check.py).
#include "suspsim/control/lqr_design.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "suspsim/estimation/riccati.h"
#include "suspsim/vehicle/half_car.h"

namespace suspsim {
namespace {

using ::testing::HasSubstr;

// ISO 8608 class C (G_d(n0) = 256e-6 m^3) at 20 m/s, the nominal car's wheelbase time.
constexpr double kClassC_m3 = 256e-6;
constexpr double kSpeed_m_per_s = 20.0;

double WheelbaseDelay_s(const HalfCarParams& p = {}) {
  return (p.cg_to_front_axle_m + p.cg_to_rear_axle_m) / kSpeed_m_per_s;
}

// ---- The model against the plant's own right-hand side ----------------------------------

/// x_new' = f(x_new, u, w) through CalcDerivatives (constant arms): the road-relative state is
/// mapped to the plant's state with the road heights at 0 (the dynamics see relative positions
/// only), the derivative mapped back.
Eigen::Matrix<double, 8, 1> RoadRelativeRhs(const HalfCarParams& p,
                                            const Eigen::Matrix<double, 8, 1>& x,
                                            const Eigen::Vector2d& u, const Eigen::Vector2d& w) {
  const double c = p.cg_to_front_axle_m;
  const double d = p.cg_to_rear_axle_m;
  const double z_uf = x(kLqrTireFront);
  const double z_ur = x(kLqrTireRear);
  const double front_body = x(kLqrDeflectionFront) + z_uf;  // z_s - c psi
  const double rear_body = x(kLqrDeflectionRear) + z_ur;    // z_s + d psi
  HalfCarState s{};
  s[kPitch] = (rear_body - front_body) / (c + d);
  s[kZs] = (d * front_body + c * rear_body) / (c + d);
  s[kZuf] = z_uf;
  s[kZur] = z_ur;
  s[kZsDot] = x(kLqrHeaveRate);
  s[kPitchDot] = x(kLqrPitchRate);
  s[kZufDot] = x(kLqrWheelFrontRate);
  s[kZurDot] = x(kLqrWheelRearRate);
  const RoadInput road{
      .z_front_m = 0.0, .z_rear_m = 0.0, .zdot_front_m_per_s = w(0), .zdot_rear_m_per_s = w(1)};
  const HalfCarState ds =
      CalcDerivatives(p, MomentArms::kConstant, s, road, {.front_N = u(0), .rear_N = u(1)});
  Eigen::Matrix<double, 8, 1> dx;
  dx(kLqrDeflectionFront) = ds[kZs] - c * ds[kPitch] - ds[kZuf];
  dx(kLqrDeflectionRear) = ds[kZs] + d * ds[kPitch] - ds[kZur];
  dx(kLqrTireFront) = ds[kZuf] - w(0);
  dx(kLqrTireRear) = ds[kZur] - w(1);
  dx(kLqrHeaveRate) = ds[kZsDot];
  dx(kLqrPitchRate) = ds[kPitchDot];
  dx(kLqrWheelFrontRate) = ds[kZufDot];
  dx(kLqrWheelRearRate) = ds[kZurDot];
  return dx;
}

/// The largest entry-wise difference relative to the entry, where the entry is nonzero; a zero
/// entry must be matched to 1e-12 of its row's largest entry.
double WorstRelativeDifference(const Eigen::MatrixXd& numeric, const Eigen::MatrixXd& exact,
                               const Eigen::MatrixXd& row_scale) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i < exact.rows(); ++i) {
    for (Eigen::Index j = 0; j < exact.cols(); ++j) {
      const double diff = std::abs(numeric(i, j) - exact(i, j));
      if (exact(i, j) != 0.0) {
        worst = std::max(worst, diff / std::abs(exact(i, j)));
      } else {
        const double scale = row_scale.row(i).cwiseAbs().maxCoeff();
        worst = std::max(worst, 1e-3 * diff / std::max(scale, 1e-300));
      }
    }
  }
  return worst;
}

TEST(LqrModel, MatchesTheJacobianOfCalcDerivatives) {
  const HalfCarParams p;
  const LinearHalfCar m = LinearHalfCarModel(p);
  // The model is linear but for sin(psi) in the deflections: with central differences at the
  // equilibrium that term errs by h^2 / 6 relative, and the linear terms only by rounding.
  constexpr double h = 1e-7;
  const Eigen::Matrix<double, 8, 1> zero_x = Eigen::Matrix<double, 8, 1>::Zero();
  const Eigen::Vector2d zero2 = Eigen::Vector2d::Zero();
  Eigen::MatrixXd a_num(8, 8), b_num(8, 2), e_num(8, 2);
  for (int j = 0; j < 8; ++j) {
    Eigen::Matrix<double, 8, 1> dx = zero_x;
    dx(j) = h;
    a_num.col(j) =
        (RoadRelativeRhs(p, dx, zero2, zero2) - RoadRelativeRhs(p, -dx, zero2, zero2)) / (2.0 * h);
  }
  for (int j = 0; j < 2; ++j) {
    Eigen::Vector2d dv = zero2;
    dv(j) = 1.0;  // forces in N: a step of 1 N is as small relative to the plant's scale
    b_num.col(j) =
        (RoadRelativeRhs(p, zero_x, dv, zero2) - RoadRelativeRhs(p, zero_x, -dv, zero2)) / 2.0;
    dv(j) = h;
    e_num.col(j) =
        (RoadRelativeRhs(p, zero_x, zero2, dv) - RoadRelativeRhs(p, zero_x, zero2, -dv)) /
        (2.0 * h);
  }
  EXPECT_LT(WorstRelativeDifference(a_num, m.a, m.a), 1e-9) << "A:\n" << m.a << "\n" << a_num;
  EXPECT_LT(WorstRelativeDifference(b_num, m.b, m.b), 1e-9) << "B:\n" << m.b << "\n" << b_num;
  EXPECT_LT(WorstRelativeDifference(e_num, m.e, m.e), 1e-9) << "E:\n" << m.e << "\n" << e_num;
  // The tire dampers put the road velocity into the wheels' equations.
  EXPECT_DOUBLE_EQ(m.e(kLqrWheelFrontRate, 0), p.tire_damping_front_Ns_per_m / 100.0);
  EXPECT_DOUBLE_EQ(m.e(kLqrWheelRearRate, 1), p.tire_damping_rear_Ns_per_m / 100.0);
  // The outputs' accelerations are the body rows.
  EXPECT_EQ(m.c.row(0), m.a.row(kLqrHeaveRate));
  EXPECT_EQ(m.d.row(1), m.b.row(kLqrPitchRate));
}

TEST(LqrModel, PassiveCarIsStable) {
  const Eigen::VectorXcd eig = LinearHalfCarModel({}).a.eigenvalues();
  for (Eigen::Index i = 0; i < eig.size(); ++i) EXPECT_LT(eig(i).real(), 0.0);
}

// ---- The continuous matrix equations -----------------------------------------------------

TEST(ContinuousRiccati, ScalarCaseHasItsClosedForm) {
  // 2 a x - (x b + s)^2 / r + q = 0  <=>  b^2 x^2 + 2 (b s - a r) x + s^2 - q r = 0; the larger
  // root makes a - b (b x + s) / r negative.
  for (const auto& [a, b, q, r, s] : std::vector<std::array<double, 5>>{
           {1.0, 1.0, 1.0, 1.0, 0.0}, {-0.5, 2.0, 3.0, 0.5, 0.4}, {2.0, -1.5, 0.7, 4.0, -0.9}}) {
    const double lin = a * r - b * s;
    const double x_exact = (lin + std::sqrt(lin * lin - b * b * (s * s - q * r))) / (b * b);
    const Eigen::MatrixXd x = SolveContinuousRiccati(
        Eigen::MatrixXd::Constant(1, 1, a), Eigen::MatrixXd::Constant(1, 1, b),
        Eigen::MatrixXd::Constant(1, 1, q), Eigen::MatrixXd::Constant(1, 1, r),
        Eigen::MatrixXd::Constant(1, 1, s));
    EXPECT_NEAR(x(0, 0), x_exact, 1e-13 * std::abs(x_exact)) << a << " " << b << " " << s;
    EXPECT_LT(a - b * (b * x(0, 0) + s) / r, 0.0);
  }
  // a = 1, b = 1, q = 1, r = 1: x = 1 + sqrt 2.
  const Eigen::MatrixXd one = Eigen::MatrixXd::Identity(1, 1);
  EXPECT_NEAR(SolveContinuousRiccati(one, one, one, one, Eigen::MatrixXd::Zero(1, 1))(0, 0),
              1.0 + std::sqrt(2.0), 1e-14);
}

TEST(ContinuousRiccati, AnUnreachableUnweightedIntegratorHasNoStabilisingSolution) {
  Eigen::MatrixXd a(2, 2), b(2, 1), q(2, 2);
  a << 0.0, 0.0, 0.0, -1.0;
  b << 0.0, 1.0;
  q << 0.0, 0.0, 0.0, 1.0;
  EXPECT_THROW(
      SolveContinuousRiccati(a, b, q, Eigen::MatrixXd::Identity(1, 1), Eigen::MatrixXd::Zero(2, 1)),
      std::runtime_error);
  EXPECT_THROW(SolveContinuousRiccati(a, b, q, -Eigen::MatrixXd::Identity(1, 1),
                                      Eigen::MatrixXd::Zero(2, 1)),
               std::invalid_argument);
}

TEST(Lyapunov, ScalarAndRandomCases) {
  EXPECT_NEAR(SolveLyapunov(Eigen::MatrixXd::Constant(1, 1, -2.0),
                            Eigen::MatrixXd::Constant(1, 1, 3.0))(0, 0),
              0.75, 1e-15);
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd a = Eigen::MatrixXd::NullaryExpr(6, 6, [&] { return normal(rng); });
  a -= 4.0 * Eigen::MatrixXd::Identity(6, 6);  // asymmetric; a Lyapunov solution needs no stability
  const Eigen::MatrixXd g = Eigen::MatrixXd::NullaryExpr(6, 2, [&] { return normal(rng); });
  const Eigen::MatrixXd c = g * g.transpose();
  const Eigen::MatrixXd x = SolveLyapunov(a, c);
  EXPECT_LT((a * x + x * a.transpose() + c).norm() / c.norm(), 1e-13);
  EXPECT_LT((x - x.transpose()).norm(), 1e-15 * x.norm());
  // Eigenvalues +1 and -1: A X + X A' is singular.
  Eigen::MatrixXd singular(2, 2);
  singular << 1.0, 0.0, 0.0, -1.0;
  EXPECT_THROW(SolveLyapunov(singular, Eigen::MatrixXd::Identity(2, 2)), std::runtime_error);
}

TEST(Sylvester, RandomCaseAndSingularCase) {
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  const Eigen::MatrixXd a = Eigen::MatrixXd::NullaryExpr(5, 5, [&] { return normal(rng); }) +
                            3.0 * Eigen::MatrixXd::Identity(5, 5);
  const Eigen::MatrixXd b = Eigen::MatrixXd::NullaryExpr(3, 3, [&] { return normal(rng); }) +
                            3.0 * Eigen::MatrixXd::Identity(3, 3);
  const Eigen::MatrixXd c = Eigen::MatrixXd::NullaryExpr(5, 3, [&] { return normal(rng); });
  const Eigen::MatrixXd x = SolveSylvester(a, b, c);
  EXPECT_LT((a * x + x * b - c).norm() / c.norm(), 1e-13);
  // A = 1, B = -1: A X + X B = 0 X.
  EXPECT_THROW(SolveSylvester(Eigen::MatrixXd::Identity(1, 1), -Eigen::MatrixXd::Identity(1, 1),
                              Eigen::MatrixXd::Identity(1, 1)),
               std::runtime_error);
}

// ---- The design ----------------------------------------------------------------------

double CareResidual(const LqrDesign& d) {
  const LinearHalfCar& m = d.model;
  const Eigen::MatrixXd xbs = d.x * m.b + d.s;
  const Eigen::MatrixXd res =
      m.a.transpose() * d.x + d.x * m.a - xbs * d.r.inverse() * xbs.transpose() + d.q;
  return res.norm() / (m.a.transpose() * d.x).norm();
}

TEST(LqrDesign, SolvesTheRiccatiEquationWithASymmetricPositiveDefiniteX) {
  const LqrDesign d = DesignLqr({});
  EXPECT_LT(CareResidual(d), 1e-11);
  EXPECT_LT((d.x - d.x.transpose()).norm(), 1e-14 * d.x.norm());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(d.x);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  // The gain is the one of the solution, and the loop is stable.
  const Eigen::MatrixXd k = d.r.inverse() * (d.model.b.transpose() * d.x + d.s.transpose());
  EXPECT_LT((k - d.k).norm(), 1e-12 * d.k.norm());
  const Eigen::VectorXcd poles = (d.model.a - d.model.b * d.k).eigenvalues();
  for (Eigen::Index i = 0; i < poles.size(); ++i) EXPECT_LT(poles(i).real(), 0.0);
  // The cost's matrices: Q = C'QyC, S = C'QyD, R = D'QyD + R_u.
  const LinearHalfCar& m = d.model;
  EXPECT_LT((d.q - m.c.transpose() * d.q_y * m.c).norm(), 1e-12 * d.q.norm());
  EXPECT_LT((d.s - m.c.transpose() * d.q_y * m.d).norm(), 1e-12 * d.s.norm());
  EXPECT_LT((d.r - m.d.transpose() * d.q_y * m.d - d.r_u).norm(), 1e-12 * d.r.norm());
}

/// The infinite-horizon cost trace(X_K Sigma) of the gain K from initial states of covariance
/// Sigma, by the Lyapunov equation A_K' X_K + X_K A_K + Q - S K - K'S' + K'R K = 0.
double InitialStateCost(const LqrDesign& d, const LqrGain& k, const Eigen::MatrixXd& sigma) {
  const Eigen::MatrixXd a_k = d.model.a - d.model.b * k;
  const Eigen::MatrixXd sk = d.s * k;
  const Eigen::MatrixXd q_k = d.q - sk - sk.transpose() + k.transpose() * d.r * k;
  // SolveLyapunov solves A X + X A' + C = 0: pass A_K'.
  return (SolveLyapunov(a_k.transpose(), q_k) * sigma).trace();
}

TEST(LqrDesign, OptimalGainCostsLessThanPerturbedGains) {
  const LqrDesign d = DesignLqr({});
  const double w = IsoRoadVelocityIntensity(kClassC_m3, kSpeed_m_per_s);
  const Eigen::MatrixXd sigma = Eigen::MatrixXd::Identity(8, 8);
  const double j_road = PredictRmsOptimal(d, w, 0.0).cost_m2_per_s4;
  const double j_init = InitialStateCost(d, d.k, sigma);
  std::mt19937 rng(2024);
  std::normal_distribution<double> normal;
  for (const double size : {1e-3, 1e-2, 1e-1}) {
    for (int trial = 0; trial < 20; ++trial) {
      LqrGain delta = LqrGain::NullaryExpr([&] { return normal(rng); });
      // Perturb each entry relative to its gain column's scale (states differ in units).
      for (int j = 0; j < 8; ++j) delta.col(j) *= d.k.col(j).norm();
      delta *= size;
      for (const double sign : {1.0, -1.0}) {
        const LqrGain k = d.k + sign * delta;
        // White road at both wheels (no delay: one signal): the LQ gain is optimal for any
        // disturbance covariance, so also here.
        EXPECT_GT(PredictRms(d, k, w, 0.0).cost_m2_per_s4, j_road) << size << " " << trial;
        EXPECT_GT(InitialStateCost(d, k, sigma), j_init) << size << " " << trial;
      }
    }
  }
}

TEST(LqrDesign, RejectsBadWeightsNamingTheField) {
  const auto message = [](const LqrWeights& w) {
    try {
      DesignLqr({}, w);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  LqrWeights w;
  w.deflection_rear_weight_per_s4 = -1.0;
  EXPECT_THAT(message(w), HasSubstr("deflection_rear_weight_per_s4 = -1: must be finite and >= 0"));
  w = {};
  w.pitch_accel_weight_m2 = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(message(w), HasSubstr("pitch_accel_weight_m2 = nan: must be finite and >= 0"));
  w = {};
  w.tire_deflection_front_weight_per_s4 = std::numeric_limits<double>::infinity();
  EXPECT_THAT(message(w), HasSubstr("tire_deflection_front_weight_per_s4 = inf"));
  w = {};
  w.heave_accel_weight = 0.0;
  EXPECT_THAT(message(w), HasSubstr("force_weight_per_kg2 = 0: must be > 0 when"));
  w.force_weight_per_kg2 = 1e-8;
  EXPECT_EQ(message(w), "no error");
  HalfCarParams bad;
  bad.sprung_mass_kg = -1.0;
  EXPECT_THROW(DesignLqr(bad), std::invalid_argument);
}

// ---- The RMS prediction against the frequency domain ---------------------------------

/// Gauss-Legendre nodes and weights on [-1, 1] (Newton's method on P_n).
void GaussLegendre(int n, std::vector<double>& nodes, std::vector<double>& weights) {
  nodes.assign(static_cast<std::size_t>(n), 0.0);
  weights.assign(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double dp = 0.0;
    for (int iter = 0; iter < 100; ++iter) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double step = p1 / dp;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    nodes[static_cast<std::size_t>(i)] = x;
    weights[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - x * x) * dp * dp);
  }
}

/// The variances of the outputs rows of `out` (y = out x) by
///   var = (W / pi) int_0^inf |G_f(jw) + G_r(jw) e^(-jw tau)|^2 dw,
/// G = out (jw I - A_cl)^-1 E, evaluated through the modes of A_cl. On [0, w_max] Gauss-Legendre
/// panels narrow enough for the resonances and for e^(-jw tau); beyond it, with w = w_max / t,
/// the two direct terms alone where the delayed cross term oscillates and decays like w^-2
/// (its integral there is O(1 / (tau w_max^2)), below 1e-9 relative here), all of it without a
/// delay.
Eigen::VectorXd FrequencyDomainVariances(const Eigen::MatrixXd& a_cl, const Eigen::MatrixXd& e,
                                         const Eigen::MatrixXd& out, double w_intensity,
                                         double tau) {
  const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> modes(a_cl.cast<std::complex<double>>());
  const Eigen::MatrixXcd v = modes.eigenvectors();
  const Eigen::VectorXcd lambda = modes.eigenvalues();
  const Eigen::MatrixXcd out_v = out.cast<std::complex<double>>() * v;
  const Eigen::MatrixXcd vin_e = v.partialPivLu().solve(e.cast<std::complex<double>>());
  const Eigen::Index n_out = out.rows();
  const auto gains = [&](double omega, Eigen::VectorXcd& g_f, Eigen::VectorXcd& g_r) {
    const std::complex<double> jw(0.0, omega);
    Eigen::VectorXcd resolvent(lambda.size());
    for (Eigen::Index k = 0; k < lambda.size(); ++k) resolvent(k) = 1.0 / (jw - lambda(k));
    g_f = out_v * resolvent.cwiseProduct(vin_e.col(0));
    g_r = out_v * resolvent.cwiseProduct(vin_e.col(1));
  };
  std::vector<double> gl_x, gl_w;
  GaussLegendre(16, gl_x, gl_w);
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(n_out);
  Eigen::VectorXcd g_f(n_out), g_r(n_out);
  const double w_max = 1e5;
  double lo = 0.0;
  while (lo < w_max) {
    // Resonances below 300 rad/s; above, an eighth of the delay's shortest period, 2 pi / 0.135 s.
    const double width = lo < 300.0 ? 0.25 : 6.0;
    const double hi = std::min(lo + width, w_max);
    for (std::size_t i = 0; i < gl_x.size(); ++i) {
      const double omega = 0.5 * (lo + hi) + 0.5 * (hi - lo) * gl_x[i];
      gains(omega, g_f, g_r);
      const std::complex<double> delay = std::exp(std::complex<double>(0.0, -omega * tau));
      sum += 0.5 * (hi - lo) * gl_w[i] * (g_f + g_r * delay).cwiseAbs2();
    }
    lo = hi;
  }
  for (int panel = 0; panel < 64; ++panel) {
    const double t_lo = panel / 64.0;
    const double t_hi = (panel + 1) / 64.0;
    for (std::size_t i = 0; i < gl_x.size(); ++i) {
      const double t = 0.5 * (t_lo + t_hi) + 0.5 * (t_hi - t_lo) * gl_x[i];
      const double omega = w_max / t;
      gains(omega, g_f, g_r);
      // Without a delay the cross term does not oscillate and is integrated here too.
      const Eigen::VectorXd tail = tau == 0.0 ? Eigen::VectorXd((g_f + g_r).cwiseAbs2())
                                              : Eigen::VectorXd(g_f.cwiseAbs2() + g_r.cwiseAbs2());
      sum += 0.5 * (t_hi - t_lo) * gl_w[i] * (w_max / (t * t)) * tail;
    }
  }
  return w_intensity / std::numbers::pi * sum;
}

void ExpectPredictionMatchesFrequencyDomain(const LqrDesign& d, const LqrGain& k, double w,
                                            double tau) {
  const LqrPrediction pred = PredictRms(d, k, w, tau);
  const Eigen::MatrixXd a_cl = d.model.a - d.model.b * k;
  Eigen::MatrixXd out(8, 8);
  out.topRows(6) = d.model.c - d.model.d * k;
  out.bottomRows(2) = -k;
  const Eigen::VectorXd var = FrequencyDomainVariances(a_cl, d.model.e, out, w, tau);
  const std::array<double, 8> rms{pred.heave_accel_m_per_s2,    pred.pitch_accel_rad_per_s2,
                                  pred.deflection_front_m,      pred.deflection_rear_m,
                                  pred.tire_deflection_front_m, pred.tire_deflection_rear_m,
                                  pred.force_front_N,           pred.force_rear_N};
  const bool passive = k.isZero();
  for (int i = 0; i < 8; ++i) {
    if (passive && i >= 6) {
      EXPECT_EQ(rms[static_cast<std::size_t>(i)], 0.0);
      continue;
    }
    const double lyapunov = rms[static_cast<std::size_t>(i)] * rms[static_cast<std::size_t>(i)];
    EXPECT_NEAR(lyapunov, var(i), 1e-6 * var(i)) << "output " << i << " tau " << tau;
  }
  // The covariance as a whole, through the states themselves.
  const Eigen::VectorXd state_var =
      FrequencyDomainVariances(a_cl, d.model.e, Eigen::MatrixXd::Identity(8, 8), w, tau);
  for (int i = 0; i < 8; ++i) {
    EXPECT_NEAR(pred.state_covariance(i, i), state_var(i), 1e-6 * state_var(i)) << "state " << i;
  }
}

TEST(LqrPrediction, MatchesTheFrequencyDomainIntegralWithTheWheelbaseDelay) {
  const LqrDesign d = DesignLqr({});
  const double w = IsoRoadVelocityIntensity(kClassC_m3, kSpeed_m_per_s);
  for (const double tau : {WheelbaseDelay_s(), 0.0, 0.05}) {
    ExpectPredictionMatchesFrequencyDomain(d, d.k, w, tau);
    ExpectPredictionMatchesFrequencyDomain(d, LqrGain::Zero(), w, tau);
  }
}

TEST(LqrPrediction, RoadIntensityAndInputChecks) {
  // (2 pi 0.1)^2 256e-6 20 / 2.
  EXPECT_NEAR(IsoRoadVelocityIntensity(kClassC_m3, kSpeed_m_per_s),
              0.5 * std::pow(2.0 * std::numbers::pi * 0.1, 2) * 256e-6 * 20.0, 1e-18);
  const LqrDesign d = DesignLqr({});
  EXPECT_THROW(PredictRms(d, d.k, -1.0, 0.1), std::invalid_argument);
  EXPECT_THROW(PredictRms(d, d.k, 1.0, std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
  LqrGain destabilising = LqrGain::Zero();
  destabilising(0, kLqrDeflectionFront) = -1e6;  // a negative spring of 1000 N/mm at the front
  EXPECT_THROW(PredictRms(d, destabilising, 1.0, 0.1), std::invalid_argument);
}

TEST(LqrPrediction, NominalCarOnClassCAt20MetresPerSecond) {
  const LqrDesign d = DesignLqr({});
  const double w = IsoRoadVelocityIntensity(kClassC_m3, kSpeed_m_per_s);
  const double tau = WheelbaseDelay_s();
  const LqrPrediction passive = PredictRmsPassive(d, w, tau);
  const LqrPrediction lqr = PredictRmsOptimal(d, w, tau);
  const auto print = [](const char* name, const LqrPrediction& p) {
    fmt::print(
        "{:8}: heave {:.4f} m/s^2, pitch {:.4f} rad/s^2, deflection {:.2f}/{:.2f} mm, tire "
        "{:.3f}/{:.3f} mm, force {:.0f}/{:.0f} N, cost {:.4f} (m/s^2)^2\n",
        name, p.heave_accel_m_per_s2, p.pitch_accel_rad_per_s2, 1e3 * p.deflection_front_m,
        1e3 * p.deflection_rear_m, 1e3 * p.tire_deflection_front_m, 1e3 * p.tire_deflection_rear_m,
        p.force_front_N, p.force_rear_N, p.cost_m2_per_s4);
  };
  fmt::print("W = {:.6g} m^2/s, tau = {:.4f} s\nK =\n", w, tau);
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 8; ++j) fmt::print(" {:12.6g}", d.k(i, j));
    fmt::print("\n");
  }
  print("passive", passive);
  print("lqr", lqr);
  const Eigen::VectorXcd poles = (d.model.a - d.model.b * d.k).eigenvalues();
  for (Eigen::Index i = 0; i < poles.size(); ++i) {
    fmt::print("pole {:.4f} {:+.4f}i\n", poles(i).real(), poles(i).imag());
  }
  EXPECT_LT(lqr.heave_accel_m_per_s2, passive.heave_accel_m_per_s2);
  EXPECT_LT(lqr.cost_m2_per_s4, passive.cost_m2_per_s4);
}

// ---- The design for the independent check against scipy -------------------------------

nlohmann::json Rows(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

TEST(LqrDesignJson, WritesTheDesignForScipy) {
  // The path the ctest fixture reads (independent.lqr_scipy); anywhere else a temporary file.
  const char* env = std::getenv("SUSPSIM_LQR_JSON");
  const std::filesystem::path path =
      env != nullptr ? std::filesystem::path(env)
                     : std::filesystem::path(::testing::TempDir()) / "suspsim_lqr_design.json";
  std::filesystem::remove(path);  // a failed run must not leave an old file to pass
  nlohmann::json designs = nlohmann::json::array();
  LqrWeights soft;
  soft.force_weight_per_kg2 = 1e-8;
  soft.tire_deflection_front_weight_per_s4 = 1e5;
  for (const LqrWeights& w : {LqrWeights{}, soft}) {
    const LqrDesign d = DesignLqr({}, w);
    designs.push_back({{"a", Rows(d.model.a)},
                       {"b", Rows(d.model.b)},
                       {"q", Rows(d.q)},
                       {"r", Rows(d.r)},
                       {"s", Rows(d.s)},
                       {"x", Rows(d.x)},
                       {"k", Rows(d.k)}});
  }
  {
    std::ofstream file(path);
    file << nlohmann::json{{"designs", designs}}.dump(1) << "\n";
    ASSERT_TRUE(file.good()) << path;
  }
  const auto back = nlohmann::json::parse(std::ifstream(path));
  ASSERT_EQ(back.at("designs").size(), 2U);
  // nlohmann writes doubles so that they read back exactly.
  EXPECT_EQ(back["designs"][0]["k"][0][0].get<double>(), DesignLqr({}).k(0, 0));
}

}  // namespace
}  // namespace suspsim
