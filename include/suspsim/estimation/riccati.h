#pragma once
/// @file riccati.h
/// The algebraic Riccati equations and the linear matrix equations around them, all solved by
/// SLICOT, not by iterations of our own. The discrete algebraic Riccati equation, by SB02OD (the
/// generalised Schur method on the extended symplectic pencil; Van Dooren 1981, Benner et al.
/// 1999):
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

/// The stabilising solution X (symmetric, n x n) of the continuous algebraic Riccati equation
/// with a cross term,
///
///   A' X + X A - (X B + S) R^-1 (B' X + S') + Q = 0,
///
/// by SB02OD (DICO = 'C', JOBB = 'B', JOBL = 'N'), refined by one Newton step (Kleinman 1968)
/// when that lowers the residual. The optimal state feedback of the cost x'Qx + 2x'Su + u'Ru is
/// then u = -R^-1 (B' X + S') x. Throws std::runtime_error with SB02OD's diagnosis when there
/// is no stabilising solution (the Hamiltonian pencil has eigenvalues on the imaginary axis:
/// (A, B) not stabilisable or the weighted pair not detectable there), when A - B K is not
/// stable, or when the residual stays above 1e-9 relative to the equation's terms.
/// Needs A n x n, B n x m, Q n x n symmetric, R m x m symmetric positive definite, S n x m.
Eigen::MatrixXd SolveContinuousRiccati(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                       const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                                       const Eigen::MatrixXd& s);

/// X (symmetric) of the continuous Lyapunov equation A X + X A' + C = 0, by SB03MD
/// (DICO = 'C', TRANA = 'T': SB03MD solves op(A)' X + X op(A) = scale C, so op(A) = A' gives
/// this form, the one of a stationary covariance). C must be symmetric (n x n). Throws
/// std::runtime_error when A and -A' have (nearly) common eigenvalues, so that X is not unique,
/// or the residual exceeds 1e-9 relative to the equation's terms.
Eigen::MatrixXd SolveLyapunov(const Eigen::MatrixXd& a, const Eigen::MatrixXd& c);

/// X (n x m) of the Sylvester equation A X + X B = C, by SB04MD (the Hessenberg-Schur method).
/// A n x n, B m x m, C n x m. Throws std::runtime_error when A and -B have (nearly) common
/// eigenvalues or the residual exceeds 1e-9 relative to the equation's terms.
Eigen::MatrixXd SolveSylvester(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                               const Eigen::MatrixXd& c);

}  // namespace suspsim
