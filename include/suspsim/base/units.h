#pragma once
/// @file units.h
/// SI units everywhere. The suffix of a name carries its unit: a product is a concatenation
/// (`_Ns_per_m`), a quotient uses `_per_`. Conversions from non-SI units happen only at the
/// boundary (scenario loading), through the named constants below.

#include <numbers>

namespace suspsim {

inline constexpr double kGravity_m_per_s2 = 9.81;
inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kKmPerHourToMPerS = 1000.0 / 3600.0;

}  // namespace suspsim
