#pragma once
/// @file riccati.h
/// The discrete algebraic Riccati equation, solved by SLICOT's SB02OD (the generalised Schur
/// method on the extended symplectic pencil; Van Dooren 1981, Benner et al. 1999), not by an
/// iteration of our own:
///
///   X = A' X A - A' X B (R + B' X B)^-1 B' X A + Q,
///
/// then refined by one Newton step (Hewer 1971) whose Stein equation SLICOT's SB03MD solves,
/// kept if it lowers the residual.
///
/// For the Kalman filter (the dual problem) A is the transposed transition matrix, B the
/// transposed output matrix, Q the process and R the measurement noise covariance; X is then
/// the steady-state covariance of the one-step prediction.

#include <Eigen/Core>

namespace suspsim {

/// The stabilising solution X (symmetric, n x n). Throws std::runtime_error with SB02OD's
/// diagnosis when there is none (the pencil has eigenvalues on the unit circle: (A, B) not
/// stabilisable or (Q, A) not detectable there) or R + B' X B is singular.
/// Needs A n x n, B n x m, Q n x n symmetric, R m x m symmetric positive definite.
Eigen::MatrixXd SolveDiscreteRiccati(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                     const Eigen::MatrixXd& q, const Eigen::MatrixXd& r);

}  // namespace suspsim
