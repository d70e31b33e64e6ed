#pragma once
/// @file corner_sensors.h
/// The production sensors of every vehicle model, per corner (wheel): a vertical accelerometer
/// on the body above the wheel, a suspension deflection (ride height) sensor, and optionally a
/// vertical accelerometer on the wheel. None measures the absolute heave, a velocity or the
/// road; a Kalman filter reconstructs the state from them (docs/estimation.md).
///
/// The channels are ordered by kind, then by corner: the body accelerometers of corners
/// 0..N-1, the ride heights, the wheel accelerometers. For the half car (N = 2: front, rear)
/// that is vehicle_sensors.h's VehicleChannel order; the quarter car has N = 1, the full car
/// N = 4 (FL, FR, RL, RR).

#include <array>
#include <cstddef>
#include <span>
#include <string_view>

namespace suspsim {

/// The kinds of channel, each of N corners, in channel order.
enum CornerChannelKind : int { kBodyAccelKind = 0, kRideHeightKind = 1, kWheelAccelKind = 2 };

/// The sensors of a car of `Corners` corners. Each reading is the true value plus its bias plus
/// white Gaussian noise, then quantised. The defaults are typical automotive parts
/// (docs/estimation.md): MEMS accelerometers of 0.05 m/s^2 noise in the suspension band,
/// ride-height sensors of 0.5 mm, wheel accelerometers of 0.5 m/s^2.
template <int Corners>
struct CornerSensorConfig {
  static constexpr int kCorners = Corners;
  static constexpr int kChannels = 3 * Corners;
  using Values = std::array<double, kChannels>;

  bool wheel_accelerometers{false};   ///< the wheel channels exist (read and used)
  Values noise_std = DefaultNoise();  ///< per channel, its unit
  Values bias{};                      ///< a constant offset per channel, unknown to the estimator
  Values resolution{};                ///< the quantum per channel; 0: not quantised
  bool operator==(const CornerSensorConfig&) const = default;

  /// Channel `channel` is read (the body accelerometers and ride heights always, the wheels' if
  /// set). The used channels are the first NumUsed().
  bool used(int channel) const noexcept { return channel < 2 * Corners || wheel_accelerometers; }
  int NumUsed() const noexcept { return wheel_accelerometers ? kChannels : 2 * Corners; }

  static constexpr Values DefaultNoise() noexcept {
    constexpr std::size_t n = Corners;
    Values v{};
    for (std::size_t i = 0; i < n; ++i) {
      v[kBodyAccelKind * n + i] = 0.05;
      v[kRideHeightKind * n + i] = 5e-4;
      v[kWheelAccelKind * n + i] = 0.5;
    }
    return v;
  }
};

/// The channels' names with their units: the keys of a scenario file's [sensors.vehicle] tables.
inline constexpr std::array<std::string_view, 3> kQuarterCarChannelKeys{
    "body_accel_m_per_s2", "ride_height_m", "wheel_accel_m_per_s2"};
inline constexpr std::array<std::string_view, 6> kHalfCarChannelKeys{
    "body_accel_front_m_per_s2", "body_accel_rear_m_per_s2",   "ride_height_front_m",
    "ride_height_rear_m",        "wheel_accel_front_m_per_s2", "wheel_accel_rear_m_per_s2"};
inline constexpr std::array<std::string_view, 12> kFullCarChannelKeys{
    "body_accel_fl_m_per_s2",  "body_accel_fr_m_per_s2",  "body_accel_rl_m_per_s2",
    "body_accel_rr_m_per_s2",  "ride_height_fl_m",        "ride_height_fr_m",
    "ride_height_rl_m",        "ride_height_rr_m",        "wheel_accel_fl_m_per_s2",
    "wheel_accel_fr_m_per_s2", "wheel_accel_rl_m_per_s2", "wheel_accel_rr_m_per_s2"};

/// The keys of a car of `Corners` corners (1, 2 or 4).
template <int Corners>
constexpr std::span<const std::string_view> CornerChannelKeys() noexcept {
  static_assert(Corners == 1 || Corners == 2 || Corners == 4, "a quarter, half or full car");
  if constexpr (Corners == 1) return kQuarterCarChannelKeys;
  if constexpr (Corners == 2) return kHalfCarChannelKeys;
  if constexpr (Corners == 4) return kFullCarChannelKeys;
}

/// Throws ValidationError (owner "sensors", key "vehicle.<table>.<channel>"): noise and
/// resolution finite and >= 0, bias finite, and every used channel's noise > 0 (a Kalman filter
/// needs R > 0). Instantiated for 1, 2 and 4 corners.
template <int Corners>
void Validate(const CornerSensorConfig<Corners>& sensors);

}  // namespace suspsim
