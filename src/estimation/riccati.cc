/// @file riccati.cc
/// The calls into SLICOT (Fortran 77, column-major like Eigen's default): SB02OD with
/// DICO = 'D' (discrete) or 'C' (continuous), JOBB = 'B' (B and R given), FACT = 'N' (Q and R
/// themselves), UPLO = 'U', JOBL = 'Z' (no cross term, discrete) or 'N' (cross term S,
/// continuous), SORT = 'S' (stable eigenvalues first); SB03MD for the Lyapunov and Stein
/// equations, SB04MD for the Sylvester equation.

#include "suspsim/estimation/riccati.h"

#include <algorithm>
#include <complex>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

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
// SB04MD, the continuous Sylvester equation A X + X B = C (Hessenberg-Schur method).
void sb04md_(const int* n, const int* m, double* a, const int* lda, double* b, const int* ldb,
             double* c, const int* ldc, double* z, const int* ldz, int* iwork, double* dwork,
             const int* ldwork, int* info);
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

/// SB02OD's solution X, its reciprocal condition number and its info.
struct Sb02od {
  Eigen::MatrixXd x;
  double rcond{0.0};
  int info{0};
};

/// SB02OD with JOBB = 'B' (B and R given), FACT = 'N', UPLO = 'U', SORT = 'S' and the cross
/// term L (JOBL = 'N') or none (JOBL = 'Z', l == nullptr); DICO 'D' discrete, 'C' continuous.
/// Q and R are passed symmetric. The arguments are copied: SB02OD may overwrite them while it
/// works.
Sb02od CallSb02od(const char* dico, const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                  const Eigen::MatrixXd& q, const Eigen::MatrixXd& r, const Eigen::MatrixXd* l) {
  const int n = static_cast<int>(a.rows());
  const int m = static_cast<int>(b.cols());
  const int p = 1;  // unused with FACT = 'N'
  const int two_n = 2 * n;
  const int lds = two_n + m;
  const int ldt = two_n + m;
  const int ldu = two_n;
  const int ldwork = std::max({7 * (two_n + 1) + 16, 16 * n, two_n + m, 3 * m}) * 4;
  const double tol = 0.0;  // SB02OD's default: EPS times a norm
  Sb02od out;
  out.x.resize(n, n);
  std::vector<double> alfar(static_cast<std::size_t>(two_n));
  std::vector<double> alfai(static_cast<std::size_t>(two_n));
  std::vector<double> beta(static_cast<std::size_t>(two_n));
  std::vector<double> s_work(static_cast<std::size_t>(lds) * static_cast<std::size_t>(two_n + m));
  std::vector<double> t(static_cast<std::size_t>(ldt) * static_cast<std::size_t>(two_n));
  std::vector<double> u(static_cast<std::size_t>(ldu) * static_cast<std::size_t>(two_n));
  std::vector<int> iwork(static_cast<std::size_t>(std::max({1, m, two_n})));
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  std::vector<int> bwork(static_cast<std::size_t>(two_n));
  Eigen::MatrixXd a_in = a;
  Eigen::MatrixXd b_in = b;
  Eigen::MatrixXd q_in = q;
  Eigen::MatrixXd r_in = r;
  Eigen::MatrixXd l_in = l != nullptr ? *l : Eigen::MatrixXd::Zero(1, 1);
  const int ldl = l != nullptr ? n : 1;
  sb02od_(dico, "B", "N", "U", l != nullptr ? "N" : "Z", "S", &n, &m, &p, a_in.data(), &n,
          b_in.data(), &n, q_in.data(), &n, r_in.data(), &m, l_in.data(), &ldl, &out.rcond,
          out.x.data(), &n, alfar.data(), alfai.data(), beta.data(), s_work.data(), &lds, t.data(),
          &ldt, u.data(), &ldu, &tol, iwork.data(), dwork.data(), &ldwork, bwork.data(), &out.info,
          1, 1, 1, 1, 1, 1);
  return out;
}

/// X - (A' X A - A' X B (R + B' X B)^-1 B' X A + Q), relative to X, in the Frobenius norm.
double Residual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& q,
                const Eigen::MatrixXd& r, const Eigen::MatrixXd& x) {
  const Eigen::MatrixXd axb = a.transpose() * x * b;
  const Eigen::MatrixXd rhs =
      a.transpose() * x * a - axb * (r + b.transpose() * x * b).ldlt().solve(axb.transpose()) + q;
  return (x - rhs).norm() / x.norm();
}

/// The solution of SB03MD (JOB = 'X', FACT = 'N') for C: with DICO = 'C' of op(A)' X + X op(A)
/// = C, with DICO = 'D' of op(A)' X op(A) - X = C, and the info it returned (0 on success;
/// n + 1: the equation is singular or nearly so, e.g. A and -A' have close eigenvalues).
struct LyapunovResult {
  Eigen::MatrixXd x;
  int info;
};
LyapunovResult CallLyapunov(const char* dico, const Eigen::MatrixXd& a, const Eigen::MatrixXd& c,
                            const char* trana) {
  const int n = static_cast<int>(a.rows());
  Eigen::MatrixXd a_in = a;
  Eigen::MatrixXd x = 0.5 * (c + c.transpose());  // SB03MD reads one triangle only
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
  sb03md_(dico, "X", "N", trana, &n, a_in.data(), &n, u.data(), &n, x.data(), &n, &scale, &sep,
          &ferr, wr.data(), wi.data(), iwork.data(), dwork.data(), &ldwork, &info, 1, 1, 1, 1);
  if (info < 0) {
    throw std::invalid_argument(fmt::format("SB03MD: argument {} is invalid", -info));
  }
  if (info == 0 && !(scale > 0.0)) info = n + 1;
  if (info == 0) x = x / scale;  // SB03MD scales the solution down to avoid overflow
  return {0.5 * (x + x.transpose()), info};
}

/// One Newton step (Hewer 1971) from x: with L = (R + B' x B)^-1 B' x A and A_L = A - B L, the
/// next iterate solves the Stein equation X = A_L' X A_L + Q + L' R L (SB03MD). Newton's step
/// converges quadratically near the solution, so one step takes the Schur method's
/// solution to the accuracy the equation's conditioning allows.
Eigen::MatrixXd NewtonStep(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                           const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                           const Eigen::MatrixXd& x) {
  const Eigen::MatrixXd l = (r + b.transpose() * x * b).ldlt().solve(b.transpose() * x * a);
  const Eigen::MatrixXd a_l = a - b * l;
  // TRANA = 'N': A_L' X A_L - X = -(Q + L' R L)
  const LyapunovResult next = CallLyapunov("D", a_l, -(q + l.transpose() * r * l), "N");
  return next.info == 0 ? next.x : x;  // else keep the Schur solution
}

std::string ContinuousDiagnosis(int info) {
  switch (info) {
    case 1: return "the extended Hamiltonian pencil is singular";
    case 2: return "the QZ algorithm failed";
    case 3: return "the generalised eigenvalues could not be reordered";
    case 4: return "the eigenvalues changed in the reordering (ill-conditioned)";
    case 5:
      return "the pencil has eigenvalues on the imaginary axis: no stabilising solution "
             "(an undetectable or unstabilisable mode on the imaginary axis)";
    case 6: return "the stable subspace has a singular part: no stabilising solution";
    default: return fmt::format("info = {}", info);
  }
}

/// The gain K = R^-1 (B' X + S') of the continuous equation at x.
Eigen::MatrixXd ContinuousGain(const Eigen::MatrixXd& b, const Eigen::MatrixXd& r,
                               const Eigen::MatrixXd& s, const Eigen::MatrixXd& x) {
  return r.ldlt().solve(b.transpose() * x + s.transpose());
}

/// A' X + X A - (X B + S) R^-1 (B' X + S') + Q in the Frobenius norm, relative to the largest
/// of its terms: a backward error, which a Schur method keeps near the rounding level whatever
/// the scaling of the states (the solution itself may be ill-conditioned; this does not say).
double ContinuousResidual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                          const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                          const Eigen::MatrixXd& s, const Eigen::MatrixXd& x) {
  const Eigen::MatrixXd xa = x * a;
  const Eigen::MatrixXd xbs = x * b + s;
  const Eigen::MatrixXd quadratic = xbs * r.ldlt().solve(xbs.transpose());
  const Eigen::MatrixXd residual = xa.transpose() + xa - quadratic + q;
  const double scale = std::max({q.norm(), 2.0 * xa.norm(), quadratic.norm()});
  return scale > 0.0 ? residual.norm() / scale : residual.norm();
}

/// A X + X A' + C relative to the largest of its terms.
double LyapunovResidual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& c,
                        const Eigen::MatrixXd& x) {
  const Eigen::MatrixXd ax = a * x;
  const double scale = std::max(2.0 * ax.norm(), c.norm());
  const double residual = (ax + ax.transpose() + c).norm();
  return scale > 0.0 ? residual / scale : residual;
}

/// One Newton step (Kleinman 1968) from x: with K = R^-1 (B' x + S') and A_K = A - B K, the
/// next iterate solves A_K' X + X A_K + Q - S K - K' S' + K' R K = 0, the cost of the gain K.
/// Converges quadratically near the solution; returns x itself if the Lyapunov solve fails.
Eigen::MatrixXd KleinmanStep(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                             const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                             const Eigen::MatrixXd& s, const Eigen::MatrixXd& x) {
  const Eigen::MatrixXd k = ContinuousGain(b, r, s, x);
  const Eigen::MatrixXd a_k = a - b * k;
  const Eigen::MatrixXd sk = s * k;
  const Eigen::MatrixXd q_k = q - sk - sk.transpose() + k.transpose() * r * k;
  // TRANA = 'N': A_K' X + X A_K = -Q_K.
  const LyapunovResult next = CallLyapunov("C", a_k, -q_k, "N");
  return next.info == 0 ? next.x : x;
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
  const Eigen::MatrixXd q_in = 0.5 * (q + q.transpose());
  const Eigen::MatrixXd r_in = 0.5 * (r + r.transpose());
  const Sb02od solved = CallSb02od("D", a, b, q_in, r_in, nullptr);
  const int info = solved.info;
  Eigen::MatrixXd x = solved.x;
  if (info < 0) {
    throw std::invalid_argument(fmt::format("SB02OD: argument {} is invalid", -info));
  }
  if (info > 0) throw std::runtime_error("discrete Riccati equation: " + Diagnosis(info));
  x = 0.5 * (x + x.transpose());
  // SB02OD's generalised Schur method leaves a residual near 1e-9 on the half car's filter
  // (eigenvalues near 1 at 1 kHz, noise levels six decades apart); one Newton step refines it,
  // and is kept only if it lowers the residual.
  Eigen::MatrixXd refined = NewtonStep(a, b, q_in, r_in, x);
  if (Residual(a, b, q_in, r_in, refined) < Residual(a, b, q_in, r_in, x)) {
    return refined;
  }
  return x;
}

}  // namespace suspsim

namespace suspsim {

Eigen::MatrixXd SolveContinuousRiccati(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                       const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                                       const Eigen::MatrixXd& s) {
  const auto n_rows = a.rows();
  const auto m_cols = b.cols();
  if (a.cols() != n_rows || b.rows() != n_rows || q.rows() != n_rows || q.cols() != n_rows ||
      r.rows() != m_cols || r.cols() != m_cols || s.rows() != n_rows || s.cols() != m_cols ||
      n_rows == 0 || m_cols == 0) {
    throw std::invalid_argument(
        fmt::format("SolveContinuousRiccati: A {}x{}, B {}x{}, Q {}x{}, R {}x{}, S {}x{} do not "
                    "fit together",
                    a.rows(), a.cols(), b.rows(), b.cols(), q.rows(), q.cols(), r.rows(), r.cols(),
                    s.rows(), s.cols()));
  }
  const Eigen::MatrixXd r_sym = 0.5 * (r + r.transpose());
  const Eigen::LDLT<Eigen::MatrixXd> r_ldlt(r_sym);
  if (r_ldlt.info() != Eigen::Success || !r_ldlt.isPositive() ||
      !(r_ldlt.vectorD().minCoeff() > 0.0)) {
    throw std::invalid_argument("SolveContinuousRiccati: R is not positive definite");
  }
  const Sb02od solved = CallSb02od("C", a, b, 0.5 * (q + q.transpose()), r_sym, &s);
  const int info = solved.info;
  const double rcond = solved.rcond;
  Eigen::MatrixXd x = solved.x;
  if (info < 0) {
    throw std::invalid_argument(fmt::format("SB02OD: argument {} is invalid", -info));
  }
  if (info > 0) {
    throw std::runtime_error("continuous Riccati equation: " + ContinuousDiagnosis(info));
  }
  x = 0.5 * (x + x.transpose());
  const Eigen::MatrixXd q_sym = 0.5 * (q + q.transpose());
  // The Schur solution's residual grows with the spread of the Hamiltonian's eigenvalues (the
  // half car's span three decades); one Newton step restores it, kept only if it helps.
  double residual = ContinuousResidual(a, b, q_sym, r_sym, s, x);
  const Eigen::MatrixXd refined = KleinmanStep(a, b, q_sym, r_sym, s, x);
  const double refined_residual = ContinuousResidual(a, b, q_sym, r_sym, s, refined);
  if (refined_residual < residual) {
    x = refined;
    residual = refined_residual;
  }
  if (!(residual <= 1e-9)) {
    throw std::runtime_error(fmt::format(
        "continuous Riccati equation: the solution's residual is {:.3g} relative to the "
        "equation's terms (SB02OD's reciprocal condition number {:.3g}): ill-conditioned",
        residual, rcond));
  }
  const Eigen::VectorXcd poles = (a - b * ContinuousGain(b, r_sym, s, x)).eigenvalues();
  for (Eigen::Index i = 0; i < poles.size(); ++i) {
    if (!(poles(i).real() < 0.0)) {
      throw std::runtime_error(fmt::format(
          "continuous Riccati equation: the closed loop A - B K has the eigenvalue {} {:+}i, "
          "not in the open left half-plane: no stabilising solution",
          poles(i).real(), poles(i).imag()));
    }
  }
  return x;
}

Eigen::MatrixXd SolveLyapunov(const Eigen::MatrixXd& a, const Eigen::MatrixXd& c) {
  if (a.rows() != a.cols() || c.rows() != a.rows() || c.cols() != a.rows() || a.rows() == 0) {
    throw std::invalid_argument(fmt::format("SolveLyapunov: A {}x{}, C {}x{} do not fit together",
                                            a.rows(), a.cols(), c.rows(), c.cols()));
  }
  const Eigen::MatrixXd c_sym = 0.5 * (c + c.transpose());
  // TRANA = 'T': op(A) = A', so SB03MD's op(A)' X + X op(A) = scale C reads A X + X A' = -C.
  const LyapunovResult result = CallLyapunov("C", a, -c_sym, "T");
  if (result.info != 0) {
    throw std::runtime_error(
        result.info == a.rows() + 1
            ? std::string("Lyapunov equation A X + X A' + C = 0: A and -A' have common or close "
                          "eigenvalues, so the solution is not unique (A is not stable)")
            : fmt::format("Lyapunov equation A X + X A' + C = 0: SB03MD's QR algorithm failed "
                          "(info = {})",
                          result.info));
  }
  const double residual = LyapunovResidual(a, c_sym, result.x);
  if (!(residual <= 1e-9)) {
    throw std::runtime_error(fmt::format(
        "Lyapunov equation A X + X A' + C = 0: the solution's residual is {:.3g} relative to the "
        "equation's terms: ill-conditioned",
        residual));
  }
  return result.x;
}

Eigen::MatrixXd SolveSylvester(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                               const Eigen::MatrixXd& c) {
  if (a.rows() != a.cols() || b.rows() != b.cols() || c.rows() != a.rows() ||
      c.cols() != b.rows() || a.rows() == 0 || b.rows() == 0) {
    throw std::invalid_argument(
        fmt::format("SolveSylvester: A {}x{}, B {}x{}, C {}x{} do not fit together", a.rows(),
                    a.cols(), b.rows(), b.cols(), c.rows(), c.cols()));
  }
  const int n = static_cast<int>(a.rows());
  const int m = static_cast<int>(b.rows());
  Eigen::MatrixXd a_in = a;  // overwritten by its Hessenberg form
  Eigen::MatrixXd b_in = b;  // overwritten by the Schur form of B'
  Eigen::MatrixXd x = c;     // overwritten by the solution
  Eigen::MatrixXd z(m, m);
  std::vector<int> iwork(static_cast<std::size_t>(4 * n));
  const int ldwork = 2 * std::max({1, 2 * n * n + 8 * n, 5 * m, n + m});
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  int info = 0;
  sb04md_(&n, &m, a_in.data(), &n, b_in.data(), &m, x.data(), &n, z.data(), &m, iwork.data(),
          dwork.data(), &ldwork, &info);
  if (info < 0) {
    throw std::invalid_argument(fmt::format("SB04MD: argument {} is invalid", -info));
  }
  if (info > 0) {
    throw std::runtime_error(
        info <= m ? fmt::format("Sylvester equation A X + X B = C: the QR algorithm failed on B "
                                "(info = {})",
                                info)
                  : fmt::format("Sylvester equation A X + X B = C: a singular system in column "
                                "{} of X: A and -B have common or close eigenvalues",
                                info - m));
  }
  const Eigen::MatrixXd ax = a * x;
  const Eigen::MatrixXd xb = x * b;
  const double scale = std::max({ax.norm(), xb.norm(), c.norm()});
  const double residual = (ax + xb - c).norm() / (scale > 0.0 ? scale : 1.0);
  if (!(residual <= 1e-9)) {
    throw std::runtime_error(fmt::format(
        "Sylvester equation A X + X B = C: the solution's residual is {:.3g} relative to the "
        "equation's terms: ill-conditioned",
        residual));
  }
  return x;
}

}  // namespace suspsim
