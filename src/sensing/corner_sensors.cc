#include "suspsim/sensing/corner_sensors.h"

#include <cmath>
#include <cstddef>
#include <string>

#include <fmt/format.h>

#include "suspsim/base/validation_error.h"

namespace suspsim {

template <int Corners>
void Validate(const CornerSensorConfig<Corners>& s) {
  const std::span<const std::string_view> keys = CornerChannelKeys<Corners>();
  // keys relative to the scenario file's [sensors] table, named by the channel
  const auto reject = [&](const char* table, std::size_t channel, double value,
                          const char* problem) {
    throw ValidationError({.key = fmt::format("vehicle.{}.{}", table, keys[channel]),
                           .value = fmt::format("{}", value),
                           .problem = problem,
                           .owner = "sensors"});
  };
  for (std::size_t i = 0; i < s.noise_std.size(); ++i) {
    const bool used = s.used(static_cast<int>(i));
    if (!std::isfinite(s.noise_std[i]) || s.noise_std[i] < 0.0) {
      reject("noise_std", i, s.noise_std[i], "must be finite and >= 0");
    }
    if (used && s.noise_std[i] == 0.0) {
      reject("noise_std", i, s.noise_std[i],
             "must be > 0 for a channel the estimator uses (its measurement noise covariance "
             "must be positive definite)");
    }
    if (!std::isfinite(s.bias[i])) reject("bias", i, s.bias[i], "must be finite");
    if (!std::isfinite(s.resolution[i]) || s.resolution[i] < 0.0) {
      reject("resolution", i, s.resolution[i], "must be finite and >= 0 (0: not quantised)");
    }
  }
}

template void Validate(const CornerSensorConfig<1>&);
template void Validate(const CornerSensorConfig<2>&);
template void Validate(const CornerSensorConfig<4>&);

}  // namespace suspsim
