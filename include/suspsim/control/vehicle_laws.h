#pragma once
/// @file vehicle_laws.h
/// The control laws that serve every vehicle model of vehicle_model.h beside the half car's
/// own (controllers/): the classical backstepping of backstepping.h, Back-PPF of
/// backstepping_ppf.h, the paper's adaptive fuzzy PPF law of adaptive_fuzzy_ppf.h (printed and
/// consistent) and afppf-ftc of afppf_ftc.h on each of the model's body channels
/// (channel_allocation.h), and skyhook,
/// groundhook and hybrid damping of hook_damping.h at each corner. Each law is built from the
/// NOMINAL model and returns one force per actuator (N, positive pushes the body up and the wheel
/// down).
///
/// On the symmetric full car (SymmetricFullCar) these are the half car's laws: backstepping
/// computes the half car's heave force and pitch moment (and a zero roll moment), and the
/// allocation gives each corner half of the axle force of eq. (42); the hook laws use each
/// axle's gain shared equally by its two corners. tests/unit/vehicle_run_test.cc checks the
/// trajectories against the half car's to 1e-9.

#include <array>
#include <span>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>

#include "suspsim/actuation/channel_allocation.h"
#include "suspsim/base/blocks.h"
#include "suspsim/control/controllers/adaptive_fuzzy_ppf.h"
#include "suspsim/control/controllers/afppf_ftc.h"
#include "suspsim/control/controllers/backstepping.h"
#include "suspsim/control/controllers/backstepping_ppf.h"
#include "suspsim/control/controllers/hook_damping.h"
#include "suspsim/control/prescribed_performance.h"

namespace suspsim {

namespace detail {
/// The nominal model a law is designed on: the constant arms of eq. (1), as the half car's laws
/// (which know the nominal parameters only, not the arms the plant integrates).
inline QuarterCar DesignModel(const QuarterCarParams& p) { return QuarterCar(p); }
inline FullCar DesignModel(const FullCarParams& p) { return FullCar(p, MomentArms::kConstant); }
}  // namespace detail

/// No force: the law of the passive suspension (the actuation delivers nothing either).
template <class Model>
struct VehiclePassive {
  using State = std::array<double, 0>;
  using Measurement = StateMeasurement<typename Model::State>;
  State InitialState() const noexcept { return {}; }
  typename Model::Forces Compute(const Measurement&, const State&, State&) const noexcept {
    return {};
  }
  std::span<const std::string_view> SignalNames() const noexcept { return {}; }
  std::span<const std::string_view> StateNames() const noexcept { return {}; }
};

/// A law on every body channel of the model: each channel's force
///   F_c = law(ChannelInput of c, its kStates adaptive states and their rates),
/// then the allocation of channel_allocation.h. The law's state holds kStates values per channel,
/// heave's first. The laws of backstepping.h and backstepping_ppf.h have none; the adaptive laws
/// (AdaptiveFuzzyPpfChannel, AfppfFtcChannel) keep their weights and estimates there.
template <class Model, class Law>
class VehicleChannelLaw {
 public:
  using Allocation = ChannelAllocation<Model>;
  static constexpr std::size_t kChannelStates = Law::kStates;
  using State = std::array<double, kChannelStates * Allocation::kChannels>;
  using Measurement = StateMeasurement<typename Model::State>;

  VehicleChannelLaw(Law law, const typename Model::Params& nominal)
      : law_(std::move(law)),
        model_(detail::DesignModel(nominal)),
        allocation_(nominal),
        inertia_(allocation_.Inertias()) {
    for (std::size_t c = 0; c < inertia_.size(); ++c) inverse_inertia_[c] = 1.0 / inertia_[c];
  }
  State InitialState() const noexcept { return {}; }
  typename Model::Forces Compute(const Measurement& y, const State& s,
                                 State& s_dot) const noexcept {
    const typename Allocation::Channels loads = Allocation::BodyLoads(model_, y.x);
    typename Allocation::Channels force{};
    for (std::size_t c = 0; c < force.size(); ++c) {
      const ChannelInput in{.channel = c,
                            .t_s = y.t_s,
                            .e = y.x[2 * c],
                            .e_dot = y.x[2 * c + 1],
                            .load = -loads[c],
                            .inertia = inertia_[c],
                            .inverse_inertia = inverse_inertia_[c]};
      force[c] = law_(in, s.data() + c * kChannelStates, s_dot.data() + c * kChannelStates);
    }
    return allocation_.Allocate(force);
  }
  std::span<const std::string_view> SignalNames() const noexcept { return {}; }
  std::span<const std::string_view> StateNames() const noexcept { return {}; }

 private:
  Law law_;
  Model model_;
  Allocation allocation_;
  typename Allocation::Channels inertia_;  ///< J_c of the nominal body
  typename Allocation::Channels inverse_inertia_{};
};

/// Backstepping (backstepping.h): s = e' + k1 e, e'' = -e - k1 e' - k2 s, F = l + J e''.
struct BacksteppingChannel {
  static constexpr std::size_t kStates = 0;
  explicit BacksteppingChannel(const BacksteppingGains& g) : gains(g) { Validate(gains); }
  double operator()(const ChannelInput& in, const double*, double*) const noexcept {
    const double s = in.e_dot + gains.k1_per_s * in.e;
    const double e_ddot = -in.e - gains.k1_per_s * in.e_dot - gains.k2_per_s * s;
    return in.load + in.inertia * e_ddot;
  }
  BacksteppingGains gains;
};

/// Back-PPF (backstepping_ppf.h) on the transformed error of eq. (23) in the channel's envelope
/// (heave: `heave`; pitch and roll: `pitch`, both in radians):
///   alpha = e delta'/delta - k1 z/zeta,  s = e' - alpha,  e'' = alpha' - zeta z - k2 s,
///   F = l + J e'',
/// each channel's arithmetic the half car's, operation for operation.
struct BackPpfChannel {
  static constexpr std::size_t kStates = 0;
  explicit BackPpfChannel(const BacksteppingPpfGains& g) : gains(g) { Validate(gains); }
  double operator()(const ChannelInput& in, const double*, double*) const noexcept {
    const double k1 = gains.k1_per_s;
    const PerformanceEnvelope& envelope = in.channel == 0 ? gains.heave : gains.pitch;
    const TransformedError te = TransformError(envelope, in.t_s, in.e, in.e_dot);
    const double z_over_zeta = te.z * te.zeta_inverse;
    const double alpha = te.e * te.rate - k1 * z_over_zeta;
    const double s = te.e_dot - alpha;
    const double alpha_dot = te.r - k1 * (te.w - z_over_zeta * te.zeta_dot * te.zeta_inverse);
    const double e_ddot = alpha_dot - te.zeta * te.z - gains.k2_per_s * s;
    return in.load + in.inertia * e_ddot;
  }
  BacksteppingPpfGains gains;
};

template <class Model>
using VehicleBackstepping = VehicleChannelLaw<Model, BacksteppingChannel>;
template <class Model>
using VehicleBacksteppingPpf = VehicleChannelLaw<Model, BackPpfChannel>;
/// The paper's adaptive fuzzy PPF law (printed or consistent) on every channel; roll takes the
/// pitch channel's gains and envelope.
template <class Model>
using VehicleAdaptiveFuzzyPpf = VehicleChannelLaw<Model, AdaptiveFuzzyPpfChannel>;
/// afppf-ftc for the ideal actuator on every channel; roll takes the pitch channel's gains.
template <class Model>
using VehicleAfppfFtc = VehicleChannelLaw<Model, AfppfFtcChannel>;

/// Skyhook, groundhook or hybrid damping at every corner i (hook_damping.h):
///   F_i = -c_sky,i v_body,i + c_ground,i v_wheel,i,
/// v_body,i the body's vertical velocity over the corner with small-angle arms
/// (z_s' - x_i theta' + y_i phi'). The coefficients are per axle: the quarter car takes the
/// front's, the full car shares each axle's equally between its two corners.
template <class Model>
class VehicleHookDamping {
 public:
  using State = std::array<double, 0>;
  using Measurement = StateMeasurement<typename Model::State>;

  VehicleHookDamping(const HookCoefficients& k, const typename Model::Params& nominal)
      : k_(k), model_(detail::DesignModel(nominal)) {}
  State InitialState() const noexcept { return {}; }
  typename Model::Forces Compute(const Measurement& y, const State&, State&) const noexcept {
    typename Model::Forces u{};
    if constexpr (std::is_same_v<Model, QuarterCar>) {
      u = -k_.sky_front_Ns_per_m * y.x[QuarterCar::kBodyRate] +
          k_.ground_front_Ns_per_m * y.x[QuarterCar::kWheelRate];
    } else {
      for (int i = 0; i < 4; ++i) {
        const bool front = i < 2;
        const double sky = 0.5 * (front ? k_.sky_front_Ns_per_m : k_.sky_rear_Ns_per_m);
        const double ground = 0.5 * (front ? k_.ground_front_Ns_per_m : k_.ground_rear_Ns_per_m);
        const double v_body = y.x[FullCar::kHeaveRate] -
                              model_.LongitudinalArm(i) * y.x[FullCar::kPitchRate] +
                              model_.LateralArm(i) * y.x[FullCar::kRollRate];
        const auto corner = static_cast<std::size_t>(i);
        const std::size_t wheel_rate = static_cast<std::size_t>(FullCar::kWheel0) + 2 * corner + 1;
        u[corner] = -sky * v_body + ground * y.x[wheel_rate];
      }
    }
    return u;
  }
  std::span<const std::string_view> SignalNames() const noexcept { return {}; }
  std::span<const std::string_view> StateNames() const noexcept { return {}; }

 private:
  HookCoefficients k_;
  Model model_;
};

}  // namespace suspsim
