#pragma once
// Private validation helpers shared by the parameter and gain checks: they throw
// std::invalid_argument naming the field, its value and the allowed range.

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace suspsim::detail {

inline void RequirePositive(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw std::invalid_argument(fmt::format("{} = {}: must be finite and > 0", field, value));
  }
}

inline void RequireNonNegative(double value, const char* field) {
  if (!std::isfinite(value) || value < 0.0) {
    throw std::invalid_argument(fmt::format("{} = {}: must be finite and >= 0", field, value));
  }
}

}  // namespace suspsim::detail
