#pragma once
// Private validation helpers shared by the parameter and gain checks: they throw
// ValidationError with the field, its value and the allowed range.

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "suspsim/base/validation_error.h"

namespace suspsim::detail {

/// A number as the messages show it (shortest form that reads back: 0.005, -1350, nan, inf).
inline std::string ValueText(double value) { return fmt::format("{}", value); }

inline void RequirePositive(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw ValidationError(field, ValueText(value), "must be finite and > 0");
  }
}

inline void RequireNonNegative(double value, const char* field) {
  if (!std::isfinite(value) || value < 0.0) {
    throw ValidationError(field, ValueText(value), "must be finite and >= 0");
  }
}

}  // namespace suspsim::detail
