// The controller core of controller_c.h: one suspsim controller with its internal state,
// stepped as in the simulator's sampled-data mode (control_period_s > 0): the output of a step
// is held, and the controller's own state follows its ODE on that step's measurement up to the
// next step, integrated by classical Runge-Kutta (odeint's runge_kutta4) in sub-steps of at
// most kHoldSubstep_s.

#include "suspsim/controller_c.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <new>
#include <type_traits>
#include <variant>

#include <boost/numeric/odeint.hpp>

#include "c_api_convert.h"
#include "c_api_error.h"
#include "controller_c_internal.h"
#include "suspsim/control/controller_config.h"

namespace suspsim::c_api {
namespace {

/// The longest Runge-Kutta sub-step of the hold (s): the controllers' fastest internal mode
/// (afppf-ftc's observer, 300 rad/s) is then resolved to h w = 0.03, where the method's local
/// error (h w)^5 / 120 is 2e-10 of the state per sub-step.
constexpr double kHoldSubstep_s = 1e-4;

/// One controller type with its state and the last step's measurement (on which the state
/// evolves until the next step). Fixed size: stepping never allocates.
template <class C>
struct Core {
  C controller;
  typename C::State state{};
  Measurement last_y{};
  bool stepped{false};

  explicit Core(const C& c) : controller(c), state(c.InitialState()) {}
  void Reset() noexcept {
    state = controller.InitialState();
    last_y = {};
    stepped = false;
  }

  /// The state dt after the last step, on the held measurement.
  typename C::State Held(double dt) const {
    typename C::State s = state;
    if constexpr (std::tuple_size_v < typename C::State >> 0) {
      if (dt <= 0.0) return s;
      const auto rhs = [this](const typename C::State& x, typename C::State& dxdt, double) {
        static_cast<void>(controller.Compute(last_y, x, dxdt));
      };
      const auto n = static_cast<long>(std::ceil(dt / kHoldSubstep_s - 1e-9));
      const double h = dt / static_cast<double>(std::max(1L, n));
      boost::numeric::odeint::runge_kutta4<typename C::State> stepper;
      for (long i = 0; i < std::max(1L, n); ++i) stepper.do_step(rhs, s, 0.0, h);
    }
    return s;
  }
};

template <class... Cs>
std::variant<Core<Cs>...> CoreVariantOf(std::variant<Cs...>*);
using AnyCore = decltype(CoreVariantOf(static_cast<AnyController*>(nullptr)));

AnyCore MakeCore(const AnyController& controller) {
  return std::visit([](const auto& c) -> AnyCore { return Core<std::decay_t<decltype(c)>>(c); },
                    controller);
}

template <std::size_t N>
bool AllFinite(const std::array<double, N>& v) noexcept {
  return std::all_of(v.begin(), v.end(), [](double a) { return std::isfinite(a); });
}

}  // namespace
}  // namespace suspsim::c_api

struct suspsim_controller {
  suspsim::c_api::AnyCore core;
  suspsim::ControllerKind kind;
  double c_m;  ///< nominal axle distances for the split of eq. (42)
  double d_m;
  suspsim::VirtualForces last_command{};
};

namespace {

using suspsim::c_api::Fail;
using suspsim::c_api::Guard;

}  // namespace

suspsim_status suspsim::c_api::CreateController(const suspsim::ControllerConfig& config,
                                                const suspsim::HalfCarParams& nominal,
                                                suspsim_controller** out) {
  suspsim::Validate(nominal);
  const suspsim::AnyController controller = suspsim::MakeController(config, nominal);
  *out = new suspsim_controller{suspsim::c_api::MakeCore(controller),
                                config.kind,
                                nominal.cg_to_front_axle_m,
                                nominal.cg_to_rear_axle_m,
                                {}};
  return SUSPSIM_OK;
}

extern "C" {

void suspsim_half_car_params_default(suspsim_half_car_params* params) {
  if (params != nullptr) *params = suspsim::c_api::ToC(suspsim::HalfCarParams{});
}

void suspsim_controller_config_default(suspsim_controller_config* config) {
  if (config != nullptr) *config = suspsim::c_api::ToC(suspsim::ControllerConfig{});
}

suspsim_status suspsim_controller_create(const suspsim_controller_config* config,
                                         const suspsim_half_car_params* nominal,
                                         suspsim_controller** out) {
  if (out == nullptr) return Fail(SUSPSIM_ERROR_NULL_ARGUMENT, "out: NULL");
  *out = nullptr;
  if (config == nullptr) return Fail(SUSPSIM_ERROR_NULL_ARGUMENT, "config: NULL");
  if (nominal == nullptr) return Fail(SUSPSIM_ERROR_NULL_ARGUMENT, "nominal: NULL");
  return Guard([&] {
    return suspsim::c_api::CreateController(suspsim::c_api::ToCpp(*config),
                                            suspsim::c_api::ToCpp(*nominal), out);
  });
}

suspsim_status suspsim_controller_step(suspsim_controller* controller, double t_s,
                                       const double state[SUSPSIM_NUM_STATES],
                                       double forces_out[2]) {
  if (controller != nullptr && suspsim::ReadsRoadInput(controller->kind)) {
    // a fixed text: step never allocates, not even to fail
    return Fail(SUSPSIM_ERROR_INVALID_ARGUMENT,
                "step: this controller (lqr or a plugin) reads the road under the wheels; step "
                "it with suspsim_controller_step_with_road");
  }
  constexpr std::array<double, 4> kNoRoad{};
  return suspsim_controller_step_with_road(controller, t_s, state, kNoRoad.data(), forces_out);
}

int suspsim_controller_reads_road(const suspsim_controller* controller) {
  if (controller == nullptr) return -1;
  return suspsim::ReadsRoadInput(controller->kind) ? 1 : 0;
}

suspsim_status suspsim_controller_step_with_road(suspsim_controller* controller, double t_s,
                                                 const double state[SUSPSIM_NUM_STATES],
                                                 const double road[4], double forces_out[2]) {
  if (controller == nullptr) return Fail(SUSPSIM_ERROR_NULL_ARGUMENT, "controller: NULL");
  if (state == nullptr) return Fail(SUSPSIM_ERROR_NULL_ARGUMENT, "state: NULL");
  if (road == nullptr) return Fail(SUSPSIM_ERROR_NULL_ARGUMENT, "road: NULL");
  if (forces_out == nullptr) return Fail(SUSPSIM_ERROR_NULL_ARGUMENT, "forces_out: NULL");
  suspsim::Measurement y{t_s, {}};
  std::copy_n(state, SUSPSIM_NUM_STATES, y.x.begin());
  y.road = suspsim::RoadInput{road[0], road[1], road[2], road[3]};
  if (!std::isfinite(t_s) || !suspsim::c_api::AllFinite(y.x) ||
      !suspsim::c_api::AllFinite(std::array<double, 4>{road[0], road[1], road[2], road[3]})) {
    return Fail(SUSPSIM_ERROR_NON_FINITE, "step: time, state or road is NaN or infinite");
  }
  return std::visit(
      [&](auto& core) -> suspsim_status {
        auto next = core.state;
        if (core.stepped) {
          const double dt = t_s - core.last_y.t_s;
          if (dt < 0.0) {
            return Fail(SUSPSIM_ERROR_INVALID_ARGUMENT,
                        "step: t_s is before the previous step's time");
          }
          next = core.Held(dt);
        }
        auto next_dot = next;
        const suspsim::ControlOutput u = core.controller.Compute(y, next, next_dot);
        const suspsim::WheelForces w =
            !suspsim::DrivesActuators(controller->kind)
                ? suspsim::WheelForces{}
                : suspsim::SplitForces(u.command, controller->c_m, controller->d_m);
        if (!std::isfinite(w.front_N) || !std::isfinite(w.rear_N) ||
            !suspsim::c_api::AllFinite(next) || !suspsim::c_api::AllFinite(next_dot)) {
          return Fail(SUSPSIM_ERROR_NON_FINITE, "step: the controller produced NaN or Inf");
        }
        core.state = next;
        core.last_y = y;
        core.stepped = true;
        controller->last_command = u.command;
        forces_out[0] = w.front_N;
        forces_out[1] = w.rear_N;
        return SUSPSIM_OK;
      },
      controller->core);
}

suspsim_status suspsim_controller_last_command(const suspsim_controller* controller,
                                               double virtual_out[2]) {
  if (controller == nullptr) return Fail(SUSPSIM_ERROR_NULL_ARGUMENT, "controller: NULL");
  if (virtual_out == nullptr) return Fail(SUSPSIM_ERROR_NULL_ARGUMENT, "virtual_out: NULL");
  virtual_out[0] = controller->last_command.heave_N;
  virtual_out[1] = controller->last_command.pitch_Nm;
  return SUSPSIM_OK;
}

suspsim_status suspsim_controller_reset(suspsim_controller* controller) {
  if (controller == nullptr) return Fail(SUSPSIM_ERROR_NULL_ARGUMENT, "controller: NULL");
  std::visit([](auto& core) { core.Reset(); }, controller->core);
  controller->last_command = {};
  return SUSPSIM_OK;
}

int suspsim_controller_num_states(const suspsim_controller* controller) {
  if (controller == nullptr) return -1;
  return std::visit([](const auto& core) { return static_cast<int>(core.state.size()); },
                    controller->core);
}

suspsim_status suspsim_controller_get_state(const suspsim_controller* controller, double* out,
                                            int capacity) {
  if (controller == nullptr) return Fail(SUSPSIM_ERROR_NULL_ARGUMENT, "controller: NULL");
  if (out == nullptr && capacity > 0) return Fail(SUSPSIM_ERROR_NULL_ARGUMENT, "out: NULL");
  std::visit(
      [&](const auto& core) {
        const int n = std::min(capacity, static_cast<int>(core.state.size()));
        for (int i = 0; i < n; ++i) out[i] = core.state[static_cast<std::size_t>(i)];
      },
      controller->core);
  return SUSPSIM_OK;
}

const char* suspsim_controller_name(const suspsim_controller* controller) {
  if (controller == nullptr) return "";
  return suspsim::ControllerName(controller->kind).data();
}

void suspsim_controller_destroy(suspsim_controller* controller) { delete controller; }

}  // extern "C"
