#pragma once
/// @file channel_allocation.h
/// The body's channels of each vehicle model and their allocation to the actuators, with the
/// geometry it is built from (the nominal one for a controller, the true one for the faults of
/// the actuation): the quarter car has one channel (heave) on one actuator; the full car three
/// (heave, pitch, roll) on four, the fourth mode of the corners being warp, which moves no
/// body coordinate.
///
/// The full car's allocation is eq. (42) per axle and a roll split: for heave force H, pitch
/// moment P and roll moment R (a roll moment R > 0 raises the left side),
///   F_f = (d H - P)/(c + d),   F_r = (c H + P)/(c + d)              (eq. 42, the axle forces)
///   R_f = r_f R + W,           R_r = (1 - r_f) R - W                (the axles' roll moments)
///   u_FL = F_f/2 + R_f/t_f,    u_FR = F_f/2 - R_f/t_f,  likewise rear with t_r,
/// with the warp W = 0 for a controller's command and the front share r_f = 1/2 of the roll
/// moment. ToModes is its inverse: H = sum u, P = d F_r - c F_f (eq. 2), R = R_f + R_r,
/// W = R_f - r_f R. On a symmetric car with equal commands left and right, the corners carry
/// half of the half car's axle forces exactly (R = W = 0).

#include <array>
#include <string_view>
#include <tuple>
#include <type_traits>

#include "suspsim/vehicle/full_car.h"
#include "suspsim/vehicle/quarter_car.h"

namespace suspsim {

namespace detail {
/// Actuator i of a model's forces (a quarter car's is one number); const for const forces.
template <class Forces>
auto& ForceOf(Forces& f, int i) noexcept {
  if constexpr (std::is_same_v<std::remove_const_t<Forces>, double>) {
    static_cast<void>(i);
    return f;
  } else {
    return f[static_cast<std::size_t>(i)];
  }
}
template <class Forces>
inline constexpr int kNumActuators = static_cast<int>(std::tuple_size_v<Forces>);
template <>
inline constexpr int kNumActuators<double> = 1;

}  // namespace detail

template <class Model>
class ChannelAllocation;

template <>
class ChannelAllocation<QuarterCar> {
 public:
  static constexpr int kChannels = 1;
  static constexpr std::array<std::string_view, 1> kChannelNames{"heave"};
  using Channels = std::array<double, 1>;
  using Modes = std::array<double, 1>;  ///< the heave force (N)
  using Forces = QuarterCar::Forces;

  explicit ChannelAllocation(const QuarterCarParams& p) noexcept : m_s_(p.sprung_mass_kg) {}

  /// The body's inertia per channel (kg).
  Channels Inertias() const noexcept { return {m_s_}; }
  /// The suspension's force on the body (N, up), from the constant-arm geometry of `model`.
  static Channels BodyLoads(const QuarterCar& model, const QuarterCar::State& x) noexcept {
    const QuarterCarParams& p = model.params();
    return {-(p.spring_N_per_m * (x[QuarterCar::kBody] - x[QuarterCar::kWheel]) +
              p.damper_Ns_per_m * (x[QuarterCar::kBodyRate] - x[QuarterCar::kWheelRate]))};
  }
  Forces Allocate(const Channels& c) const noexcept { return c[0]; }
  Modes ToModes(Forces u) const noexcept { return {u}; }
  Forces FromModes(const Modes& m) const noexcept { return m[0]; }

 private:
  double m_s_;
};

template <>
class ChannelAllocation<FullCar> {
 public:
  static constexpr int kChannels = 3;
  static constexpr std::array<std::string_view, 3> kChannelNames{"heave", "pitch", "roll"};
  using Channels = std::array<double, 3>;  ///< H (N), P (N m), R (N m)
  using Modes = std::array<double, 4>;     ///< H, P, R and the warp W (N m)
  using Forces = FullCar::Forces;
  static constexpr double kRollFrontShare = 0.5;  ///< r_f

  explicit ChannelAllocation(const FullCarParams& p) noexcept
      : c_(p.cg_to_front_axle_m),
        d_(p.cg_to_rear_axle_m),
        t_f_(p.track_front_m),
        t_r_(p.track_rear_m),
        inertias_{p.sprung_mass_kg, p.pitch_inertia_kg_m2, p.roll_inertia_kg_m2} {}

  /// m (kg), I_y and I_x (kg m^2).
  Channels Inertias() const noexcept { return inertias_; }
  /// The suspension's generalised forces on heave, pitch and roll (N, N m) with the constant
  /// arms of eq. (1): -sum f_i, sum x_i f_i, -sum y_i f_i, f_i pulling corner i's body down.
  static Channels BodyLoads(const FullCar& model, const FullCar::State& x) noexcept {
    const FullCar::Suspension s = model.SuspensionOf(x);
    Channels q{};
    for (int i = 0; i < 4; ++i) {
      q[0] -= s.force_N[i];
      q[1] += model.LongitudinalArm(i) * s.force_N[i];
      q[2] -= model.LateralArm(i) * s.force_N[i];
    }
    return q;
  }

  Forces Allocate(const Channels& ch) const noexcept {
    return FromModes({ch[0], ch[1], ch[2], 0.0});
  }

  Forces FromModes(const Modes& m) const noexcept {
    const double wheelbase = c_ + d_;
    const double front = (d_ * m[0] - m[1]) / wheelbase;
    const double rear = (c_ * m[0] + m[1]) / wheelbase;
    const double roll_front = kRollFrontShare * m[2] + m[3];
    const double roll_rear = (1.0 - kRollFrontShare) * m[2] - m[3];
    return {0.5 * front + roll_front / t_f_, 0.5 * front - roll_front / t_f_,
            0.5 * rear + roll_rear / t_r_, 0.5 * rear - roll_rear / t_r_};
  }
  Modes ToModes(const Forces& u) const noexcept {
    const double front = u[kFrontLeft] + u[kFrontRight];
    const double rear = u[kRearLeft] + u[kRearRight];
    const double roll_front = 0.5 * t_f_ * (u[kFrontLeft] - u[kFrontRight]);
    const double roll_rear = 0.5 * t_r_ * (u[kRearLeft] - u[kRearRight]);
    const double roll = roll_front + roll_rear;
    return {front + rear, d_ * rear - c_ * front, roll, roll_front - kRollFrontShare * roll};
  }

 private:
  double c_, d_, t_f_, t_r_;
  Channels inertias_;
};

}  // namespace suspsim
