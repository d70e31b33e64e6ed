#pragma once
/// @file fast_sincos.h
/// Implementation detail (not part of the API): sin and cos of one argument together, for the two
/// hot spots of the right-hand side (the pitch geometry of E1/E2 and the sine road). libm's sincos
/// costs about 170 instructions per call (argument classification, rounding-mode save and restore,
/// its own reduction), which was 40 % of a passive paper run. Here the argument is reduced by the
/// caller (small pitch angles need none; the road's phase is reduced exactly to a quadrant) and the
/// kernels are the fdlibm minimax polynomials on [-pi/4, pi/4] (k_sin.c, k_cos.c, error below 1
/// ulp), so both values cost about 30 instructions. tests/unit/fast_sincos_speed_test.cc checks
/// them against std::sin and std::cos.

#include <cmath>

namespace suspsim::detail {

struct SinCosValue {
  double sin{};
  double cos{};
};

inline constexpr double kQuarterPi = 0.785398163397448309616;

/// x rounded to the nearest integer (ties to even), without a libm call (std::round is one
/// without SSE4.1): adding and subtracting 1.5 * 2^52 rounds in the FPU's default mode. Values
/// of 2^51 and more are integers already.
inline double RoundToInteger(double x) noexcept {
  constexpr double kShift = 6755399441055744.0;                         // 1.5 * 2^52
  return std::abs(x) < 2251799813685248.0 ? (x + kShift) - kShift : x;  // 2^51
}

/// sin and cos for |x| <= pi/4 (fdlibm __kernel_sin / __kernel_cos with a zero tail).
[[gnu::always_inline]] inline SinCosValue SinCosKernel(double x) noexcept {
  constexpr double kS1 = -1.66666666666666324348e-01;
  constexpr double kS2 = 8.33333333332248946124e-03;
  constexpr double kS3 = -1.98412698298579493134e-04;
  constexpr double kS4 = 2.75573137070700676789e-06;
  constexpr double kS5 = -2.50507602534068634195e-08;
  constexpr double kS6 = 1.58969099521155010221e-10;
  constexpr double kC1 = 4.16666666666666019037e-02;
  constexpr double kC2 = -1.38888888888741095749e-03;
  constexpr double kC3 = 2.48015872894767294178e-05;
  constexpr double kC4 = -2.75573143513906633035e-07;
  constexpr double kC5 = 2.08757232129817482790e-09;
  constexpr double kC6 = -1.13596475577881948265e-11;
  const double z = x * x;
  const double rs = kS2 + z * (kS3 + z * (kS4 + z * (kS5 + z * kS6)));
  const double sin = x + z * x * (kS1 + z * rs);
  const double rc = z * (kC1 + z * (kC2 + z * (kC3 + z * (kC4 + z * (kC5 + z * kC6)))));
  // 1 - z/2 + z rc, with the rounding error of 1 - z/2 added back (fdlibm's w + ((1 - w) - hz))
  const double hz = 0.5 * z;
  const double w = 1.0 - hz;
  const double cos = w + (((1.0 - w) - hz) + z * rc);
  return {sin, cos};
}

/// sin and cos of any x: the kernel for |x| <= pi/4 (a pitch angle always is), libm otherwise.
[[gnu::always_inline]] inline SinCosValue SinCos(double x) noexcept {
  if (std::abs(x) <= kQuarterPi) return SinCosKernel(x);
  return {std::sin(x), std::cos(x)};
}

/// sin and cos of 2 pi u for |u| <= 1/2 (a phase in cycles, already reduced to the nearest
/// integer): the quadrant q = round(4 u) is taken out exactly (4 u - q is exact), the rest is
/// in the kernel's range. Like libm within about 1 ulp of the angle 2 pi u.
inline SinCosValue SinCosCycles(double u) noexcept {
  const double quarter = 4.0 * u;  // exact
  const double q = RoundToInteger(quarter);
  const double r = (quarter - q) * (2.0 * kQuarterPi);  // in [-pi/4, pi/4]
  const SinCosValue k = SinCosKernel(r);
  // compared as doubles, not cast to int: a NaN u must give NaN, not undefined behaviour
  if (q == 1.0) return {k.cos, -k.sin};
  if (q == -1.0) return {-k.cos, k.sin};
  if (q == 2.0 || q == -2.0) return {-k.sin, -k.cos};
  return k;
}

}  // namespace suspsim::detail
