/// @file riccati.cc
/// The calls into SLICOT (Fortran 77, column-major like Eigen's default): SB02OD with
/// DICO = 'D' (discrete), JOBB = 'B' (B and R given), FACT = 'N' (Q and R themselves),
/// UPLO = 'U', JOBL = 'Z' (no cross term), SORT = 'S' (stable eigenvalues first).

#include "suspsim/estimation/riccati.h"

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <Eigen/Cholesky>

extern "C" {
// SLICOT's SB02OD as gfortran exports it: every argument by reference, the lengths of the six
// character arguments appended by value.
void sb02od_(const char* dico, const char* jobb, const char* fact, const char* uplo,
             const char* jobl, const char* sort, const int* n, const int* m, const int* p,
             double* a, const int* lda, double* b, const int* ldb, double* q, const int* ldq,
             double* r, const int* ldr, const double* l, const int* ldl, double* rcond, double* x,
             const int* ldx, double* alfar, double* alfai, double* beta, double* s, const int* lds,
             double* t, const int* ldt, double* u, const int* ldu, const double* tol, int* iwork,
             double* dwork, const int* ldwork, int* bwork, int* info, std::size_t, std::size_t,
             std::size_t, std::size_t, std::size_t, std::size_t);
// SB03MD, the Lyapunov and Stein equations: with DICO = 'D', TRANA = 'N' it solves
// A' X A - X = scale C.
void sb03md_(const char* dico, const char* job, const char* fact, const char* trana, const int* n,
             double* a, const int* lda, double* u, const int* ldu, double* c, const int* ldc,
             double* scale, double* sep, double* ferr, double* wr, double* wi, int* iwork,
             double* dwork, const int* ldwork, int* info, std::size_t, std::size_t, std::size_t,
             std::size_t);
}

namespace suspsim {
namespace {

std::string Diagnosis(int info) {
  switch (info) {
    case 1: return "the extended symplectic pencil is singular";
    case 2: return "the QZ algorithm failed";
    case 3: return "the generalised eigenvalues could not be reordered";
    case 4: return "the eigenvalues changed in the reordering (ill-conditioned)";
    case 5:
      return "the pencil has eigenvalues on the unit circle: no stabilising solution "
             "(an undetectable or unstabilisable mode on the unit circle)";
    case 6: return "the stable subspace has a singular part: no stabilising solution";
    default: return fmt::format("info = {}", info);
  }
}

/// X - (A' X A - A' X B (R + B' X B)^-1 B' X A + Q), relative to X, in the Frobenius norm.
double Residual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& q,
                const Eigen::MatrixXd& r, const Eigen::MatrixXd& x) {
  const Eigen::MatrixXd axb = a.transpose() * x * b;
  const Eigen::MatrixXd rhs =
      a.transpose() * x * a - axb * (r + b.transpose() * x * b).ldlt().solve(axb.transpose()) + q;
  return (x - rhs).norm() / x.norm();
}

/// One Newton step (Hewer 1971) from x: with L = (R + B' x B)^-1 B' x A and A_L = A - B L, the
/// next iterate solves the Stein equation X = A_L' X A_L + Q + L' R L (SB03MD). Newton's step
/// converges quadratically near the solution, so one step takes the Schur method's
/// solution to the accuracy the equation's conditioning allows.
Eigen::MatrixXd NewtonStep(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                           const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                           const Eigen::MatrixXd& x) {
  const int n = static_cast<int>(a.rows());
  const Eigen::MatrixXd l = (r + b.transpose() * x * b).ldlt().solve(b.transpose() * x * a);
  Eigen::MatrixXd a_l = a - b * l;
  Eigen::MatrixXd c = -(q + l.transpose() * r * l);
  c = 0.5 * (c + c.transpose());
  Eigen::MatrixXd u(n, n);
  std::vector<double> wr(static_cast<std::size_t>(n));
  std::vector<double> wi(static_cast<std::size_t>(n));
  std::vector<int> iwork(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
  const int ldwork = 4 * n * n + 10 * n;
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  double scale = 1.0;
  double sep = 0.0;
  double ferr = 0.0;
  int info = 0;
  sb03md_("D", "X", "N", "N", &n, a_l.data(), &n, u.data(), &n, c.data(), &n, &scale, &sep, &ferr,
          wr.data(), wi.data(), iwork.data(), dwork.data(), &ldwork, &info, 1, 1, 1, 1);
  if (info != 0 || !(scale > 0.0)) return x;  // keep the Schur solution
  const Eigen::MatrixXd next = c / scale;
  return 0.5 * (next + next.transpose());
}

}  // namespace

Eigen::MatrixXd SolveDiscreteRiccati(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                     const Eigen::MatrixXd& q, const Eigen::MatrixXd& r) {
  const auto n_rows = a.rows();
  const auto m_cols = b.cols();
  if (a.cols() != n_rows || b.rows() != n_rows || q.rows() != n_rows || q.cols() != n_rows ||
      r.rows() != m_cols || r.cols() != m_cols || n_rows == 0 || m_cols == 0) {
    throw std::invalid_argument(fmt::format(
        "SolveDiscreteRiccati: A {}x{}, B {}x{}, Q {}x{}, R {}x{} do not fit together", a.rows(),
        a.cols(), b.rows(), b.cols(), q.rows(), q.cols(), r.rows(), r.cols()));
  }
  const int n = static_cast<int>(n_rows);
  const int m = static_cast<int>(m_cols);
  const int p = 1;  // unused with FACT = 'N'
  const int two_n = 2 * n;
  const int lds = two_n + m;
  const int ldt = two_n + m;
  const int ldu = two_n;
  const int ldl = 1;
  const int ldwork = std::max({7 * (two_n + 1) + 16, 16 * n, two_n + m, 3 * m}) * 4;
  const double l_unused = 0.0;
  const double tol = 0.0;  // SB02OD's default: EPS times a norm
  double rcond = 0.0;
  Eigen::MatrixXd x(n, n);
  std::vector<double> alfar(static_cast<std::size_t>(two_n));
  std::vector<double> alfai(static_cast<std::size_t>(two_n));
  std::vector<double> beta(static_cast<std::size_t>(two_n));
  std::vector<double> s(static_cast<std::size_t>(lds) * static_cast<std::size_t>(two_n + m));
  std::vector<double> t(static_cast<std::size_t>(ldt) * static_cast<std::size_t>(two_n));
  std::vector<double> u(static_cast<std::size_t>(ldu) * static_cast<std::size_t>(two_n));
  std::vector<int> iwork(static_cast<std::size_t>(std::max({1, m, two_n})));
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  std::vector<int> bwork(static_cast<std::size_t>(two_n));
  int info = 0;
  // SB02OD may overwrite A, B, Q and R while it works (it restores them): it gets copies.
  Eigen::MatrixXd a_in = a;
  Eigen::MatrixXd b_in = b;
  Eigen::MatrixXd q_in = 0.5 * (q + q.transpose());
  Eigen::MatrixXd r_in = 0.5 * (r + r.transpose());
  sb02od_("D", "B", "N", "U", "Z", "S", &n, &m, &p, a_in.data(), &n, b_in.data(), &n, q_in.data(),
          &n, r_in.data(), &m, &l_unused, &ldl, &rcond, x.data(), &n, alfar.data(), alfai.data(),
          beta.data(), s.data(), &lds, t.data(), &ldt, u.data(), &ldu, &tol, iwork.data(),
          dwork.data(), &ldwork, bwork.data(), &info, 1, 1, 1, 1, 1, 1);
  if (info < 0) {
    throw std::invalid_argument(fmt::format("SB02OD: argument {} is invalid", -info));
  }
  if (info > 0) throw std::runtime_error("discrete Riccati equation: " + Diagnosis(info));
  x = 0.5 * (x + x.transpose());
  // SB02OD's generalised Schur method leaves a residual near 1e-9 on the half car's filter
  // (eigenvalues near 1 at 1 kHz, noise levels six decades apart); one Newton step refines it,
  // and is kept only if it lowers the residual.
  Eigen::MatrixXd refined = NewtonStep(a_in, b_in, q_in, r_in, x);
  if (Residual(a_in, b_in, q_in, r_in, refined) < Residual(a_in, b_in, q_in, r_in, x)) {
    return refined;
  }
  return x;
}

}  // namespace suspsim
