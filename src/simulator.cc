#include "suspsim/simulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include <fmt/format.h>
#include <boost/numeric/odeint.hpp>

namespace suspsim {
namespace {

namespace odeint = boost::numeric::odeint;

inline constexpr std::size_t kNumActuatorStates = 2;  // lagged F_uf, F_ur (N)

/// What a sampled-data controller holds between its instants (zero-order hold).
template <class C>
struct HeldControl {
  ControlOutput output;
  typename C::State state_dot{};
};

/// Plant, actuators and controller as one right-hand side over one flat state vector:
/// [x1..x8 of the plant | lagged actuator forces F_uf, F_ur | the controller's own state].
template <class C>
class ClosedLoop {
 public:
  static constexpr std::size_t kControllerStates = std::tuple_size_v<typename C::State>;
  static constexpr bool kActuated = !std::is_same_v<C, Passive>;
  static constexpr std::size_t kActuatorOffset = kNumHalfCarStates;
  // The passive suspension has no actuator and so no lag states: its 8-state vector has the
  // same Dormand-Prince steps as with two zero states (their error is 0 in the max norm), at
  // four fifths of the vector work.
  static constexpr std::size_t kControllerOffset =
      kActuatorOffset + (kActuated ? kNumActuatorStates : 0);
  static constexpr std::size_t kStates = kControllerOffset + kControllerStates;
  using State = std::array<double, kStates>;

  struct Evaluation {
    State dx{};
    RoadInput road;
    ControlOutput control;
    VirtualForces applied;
    WheelForces wheels;
    WheelForces wheel_commands;
  };

  ClosedLoop(const Plant& plant, const C& controller) : plant_(plant), controller_(controller) {}

  static HalfCarState PlantState(const State& xs) noexcept {
    HalfCarState x;
    std::copy_n(xs.begin(), kNumHalfCarStates, x.begin());
    return x;
  }
  static typename C::State ControllerState(const State& xs) noexcept {
    typename C::State cs{};
    std::copy_n(xs.begin() + kControllerOffset, kControllerStates, cs.begin());
    return cs;
  }

  /// The controller on a measurement (used at sampled-data instants).
  HeldControl<C> ComputeHeld(const Measurement& y, const State& xs) const noexcept {
    HeldControl<C> h;
    h.output = controller_.Compute(y, ControllerState(xs), h.state_dot);
    return h;
  }

  /// `regime_t` selects the fault regime: within a step segment it is frozen at the segment's
  /// midpoint, so an RK stage that lands exactly on a window edge still sees the segment's
  /// regime. Logging evaluates with regime_t = t. `held` is the zero-order-hold output in
  /// sampled-data mode, nullptr for continuous-time control on the true state.
  /// Always inlined: in the integrator's right-hand side only dx is used, and inlining lets
  /// the compiler drop the stores of everything else (about a tenth of a passive run).
  [[gnu::always_inline]] inline Evaluation Evaluate(const State& xs, double t, double regime_t,
                                                    const HeldControl<C>* held) const noexcept {
    const HalfCarState x = PlantState(xs);
    typename C::State cs_dot{};
    Evaluation e;
    e.road = Road(t);
    if (held != nullptr) {
      e.control = held->output;
      cs_dot = held->state_dot;
    } else {
      e.control = controller_.Compute(Measurement{t, x}, ControllerState(xs), cs_dot);
    }
    if constexpr (kActuated) {
      const ActuatorConfig& act = plant_.actuators;
      // eq. (4) on the virtual channels, the split of eq. (42), saturation, the actuator lag,
      // then faults on the physical actuators; what reaches the body is recombined by eq. (2).
      const double c = plant_.truth.cg_to_front_axle_m;
      const double d = plant_.truth.cg_to_rear_axle_m;
      const VirtualForces faulted = ApplyVirtualFaults(plant_.faults, regime_t, e.control.command);
      e.wheel_commands = SplitForces(faulted, c, d);
      WheelForces delivered{SaturateForce(act, e.wheel_commands.front_N),
                            SaturateForce(act, e.wheel_commands.rear_N)};
      if (act.has_lag()) {
        const WheelForces lagged{xs[kActuatorOffset], xs[kActuatorOffset + 1]};
        e.dx[kActuatorOffset] = ActuatorForceRate(act, delivered.front_N, lagged.front_N);
        e.dx[kActuatorOffset + 1] = ActuatorForceRate(act, delivered.rear_N, lagged.rear_N);
        delivered = lagged;
      }
      e.wheels = ApplyPhysicalFaults(plant_.faults, regime_t, delivered);
      e.applied = CombineForces(e.wheels, c, d);
    }
    const HalfCarState dx = CalcDerivatives(plant_.truth, plant_.arms, x, e.road, e.wheels);
    std::copy(dx.begin(), dx.end(), e.dx.begin());
    std::copy(cs_dot.begin(), cs_dot.end(), e.dx.begin() + kControllerOffset);
    return e;
  }

  Sample MakeSample(const State& xs, double t, const HeldControl<C>* held) const noexcept {
    const Evaluation e = Evaluate(xs, t, t, held);
    Sample s;
    s.t_s = t;
    s.x = PlantState(xs);
    s.zs_ddot_m_per_s2 = e.dx[kZsDot];
    s.pitch_ddot_rad_per_s2 = e.dx[kPitchDot];
    s.road = e.road;
    s.commanded = e.control.command;
    s.applied = e.applied;
    s.wheels = e.wheels;
    s.wheel_commands = e.wheel_commands;
    s.out = CalcOutputs(plant_.truth, s.x, e.road);
    s.signals = e.control.signals;
    s.clamped_heave = e.control.clamped_heave;
    s.clamped_pitch = e.control.clamped_pitch;
    const double limit = plant_.actuators.max_force_N;
    s.saturated_front = limit > 0.0 && std::abs(e.wheel_commands.front_N) > limit;
    s.saturated_rear = limit > 0.0 && std::abs(e.wheel_commands.rear_N) > limit;
    return s;
  }

 private:
  /// EvaluateRoad(plant_.road, t), remembered for the last two times: the road is a pure
  /// function of t and the stages revisit times (RK4's two midpoint stages, Dormand-Prince's
  /// stage 6 and its FSAL derivative at t + h, the sample logged at a step's end), so a hit
  /// returns exactly what the evaluation would.
  RoadInput Road(double t) const noexcept {
    if (t == road_t_[0]) return road_[0];
    if (t == road_t_[1]) return road_[1];
    road_slot_ ^= 1;
    road_t_[road_slot_] = t;
    road_[road_slot_] = EvaluateRoad(plant_.road, t);
    return road_[road_slot_];
  }

  const Plant& plant_;
  const C& controller_;
  // the road cache: one closed loop belongs to one run on one thread
  mutable std::array<double, 2> road_t_{std::numeric_limits<double>::quiet_NaN(),
                                        std::numeric_limits<double>::quiet_NaN()};
  mutable std::array<RoadInput, 2> road_{};
  mutable unsigned road_slot_{0};
};

template <std::size_t N>
bool AllFinite(const std::array<double, N>& v) noexcept {
  // v * 0 is 0 for finite v and NaN for NaN or +-inf: one branch-free (vectorisable) sum
  // instead of a search with a test per element, at every step
  double probe = 0.0;
  for (const double a : v) probe += a * 0.0;
  return probe == 0.0;
}

bool SampleFinite(const Sample& s) noexcept {
  return AllFinite(s.x) && std::isfinite(s.zs_ddot_m_per_s2) &&
         std::isfinite(s.pitch_ddot_rad_per_s2) && std::isfinite(s.commanded.heave_N) &&
         std::isfinite(s.commanded.pitch_Nm) && AllFinite(s.signals);
}

/// Owns the run: segments between discontinuities, the sample clock, the sampled-data clock
/// and the failure checks.
template <class C>
class Run {
 public:
  using Loop = ClosedLoop<C>;
  using State = typename Loop::State;

  Run(const Plant& plant, const C& controller, const SimulationConfig& config)
      : loop_(plant, controller),
        config_(config),
        noise_(plant.sensors),
        start_(std::chrono::steady_clock::now()) {
    const double t_end = config.duration_s;
    // Passive has no actuator and so no fault (header contract): it must not even be segmented
    // at the fault edges, or its fault-on and fault-off runs would differ by the step pattern.
    if constexpr (!std::is_same_v<C, Passive>) {
      breakpoints_ = FaultBreakpoints(plant.faults, t_end);
    }
    for (double t : RoadBreakpoints(plant.road, t_end)) breakpoints_.push_back(t);
    sampled_ = config.control_period_s > 0.0;
    if (sampled_) {
      const auto n = static_cast<long long>(std::ceil(t_end / config.control_period_s));
      for (long long k = 1; k < n; ++k) {
        breakpoints_.push_back(static_cast<double>(k) * config.control_period_s);
      }
      delay_steps_ = std::lround(plant.sensors.delay_s / config.control_period_s);
      history_.resize(static_cast<std::size_t>(delay_steps_ + 1));
    }
    breakpoints_.push_back(t_end);
    std::sort(breakpoints_.begin(), breakpoints_.end());
    // Merge points closer than a nanosecond-scale tolerance (a fault edge on a control instant).
    std::vector<double> merged;
    for (double t : breakpoints_) {
      if (merged.empty() || !Near(t, merged.back())) merged.push_back(t);
    }
    merged.back() = t_end;
    breakpoints_ = std::move(merged);
    num_samples_ = static_cast<long long>(std::floor(t_end / config.log_period_s + 1e-9)) + 1;
    result_.trajectory.samples.reserve(static_cast<std::size_t>(num_samples_));
    const auto names = controller.SignalNames();
    result_.trajectory.signal_names.assign(names.begin(), names.end());
  }

  SimulationResult Execute(const HalfCarState& x0, const typename C::State& c0) {
    State xs{};
    std::copy(x0.begin(), x0.end(), xs.begin());
    std::copy(c0.begin(), c0.end(), xs.begin() + Loop::kControllerOffset);
    try {
      if (config_.integrator == IntegratorKind::kRungeKutta4) {
        Integrate(xs, [this](State& x, double ta, double tb) { return AdvanceRk4(x, ta, tb); });
      } else {
        auto dense =
            odeint::make_dense_output(config_.absolute_tolerance, config_.relative_tolerance,
                                      config_.max_step_s, odeint::runge_kutta_dopri5<State>());
        Integrate(xs, [this, &dense](State& x, double ta, double tb) {
          return AdvanceDopri(dense, x, ta, tb);
        });
      }
    } catch (const odeint::odeint_error& e) {
      Fail(Termination::kStepSizeCollapse, t_,
           fmt::format("integrator could not adjust the step at t = {:.9g} s: {}", t_, e.what()));
    }
    return Finish();
  }

 private:
  double NextLogTime() const noexcept {
    return static_cast<double>(next_sample_) * config_.log_period_s;
  }
  bool SamplesLeft() const noexcept { return next_sample_ < num_samples_; }
  static bool Near(double a, double b) noexcept {
    return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
  }
  const HeldControl<C>* Held() const noexcept { return sampled_ ? &held_ : nullptr; }

  /// The sampled-data controller at instant t: measurement (delayed, noisy), compute, hold.
  void SampleController(const State& xs, double t) {
    HalfCarState measured = Loop::PlantState(xs);
    if (delay_steps_ > 0) {
      // Ring of the last delay_steps_ + 1 sampled states; before that, x(t < 0) = x0.
      const std::size_t slot = static_cast<std::size_t>(num_control_samples_ % history_.size());
      history_[slot] = measured;
      const long long past = num_control_samples_ - delay_steps_;
      measured =
          past >= 0
              ? history_[static_cast<std::size_t>(past % static_cast<long long>(history_.size()))]
              : initial_state_;
    }
    ++num_control_samples_;
    noise_.Corrupt(measured);
    held_ = loop_.ComputeHeld(Measurement{t, measured}, xs);
  }

  /// Records the sample at time t; false when it is not finite (the run then stops).
  bool Log(const State& xs, double t) {
    const Sample s = loop_.MakeSample(xs, t, Held());
    if (!SampleFinite(s)) {
      Fail(Termination::kNonFinite, t, fmt::format("non-finite state or force at t = {:.9g} s", t));
      return false;
    }
    result_.trajectory.samples.push_back(s);
    result_.trajectory.samples.back().t_s = NextLogTime();
    ++next_sample_;
    return true;
  }

  /// Segment by segment: update the held control at the segment start, log what is due there,
  /// then advance (logging samples inside the segment) to the segment end.
  template <class Advance>
  void Integrate(State& xs, Advance&& advance) {
    initial_state_ = Loop::PlantState(xs);
    double t = 0.0;
    for (double segment_end : breakpoints_) {
      if (sampled_) SampleController(xs, t);
      if (SamplesLeft() && Near(NextLogTime(), t) && !Log(xs, t)) return;
      regime_t_ = 0.5 * (t + segment_end);
      if (!advance(xs, t, segment_end)) return;
      t = segment_end;
    }
    if (SamplesLeft() && Near(NextLogTime(), t)) Log(xs, t);  // the sample at the horizon
  }

  bool AdvanceRk4(State& xs, double ta, double tb) {
    odeint::runge_kutta4<State> stepper;
    auto system = [this](const State& x, State& dx, double time) {
      ++result_.status.rhs_evaluations;
      dx = loop_.Evaluate(x, time, regime_t_, Held()).dx;
    };
    double t = ta;
    while (!Near(t, tb)) {
      double target = tb;
      bool log_due = false;
      if (SamplesLeft() && NextLogTime() < tb && !Near(NextLogTime(), tb) && NextLogTime() > t) {
        target = NextLogTime();
        log_due = true;
      }
      const double span = target - t;
      const auto n =
          static_cast<long long>(std::max(1.0, std::ceil(span / config_.fixed_step_s - 1e-9)));
      const double h = span / static_cast<double>(n);
      for (long long i = 0; i < n; ++i) {
        stepper.do_step(system, xs, t + static_cast<double>(i) * h, h);
        if (!CheckStep(xs, t + static_cast<double>(i + 1) * h, h)) return false;
      }
      t = target;
      if (log_due && !Log(xs, t)) return false;
    }
    return true;
  }

  /// One adaptive step that does not pass the segment end tb: the road is evaluated at the
  /// true time, so a step across one of its breakpoints would integrate over a kink.
  template <class Dense, class System>
  bool StepWithin(Dense& dense, System& system, double tb) {
    const double t = dense.current_time();
    if (t + dense.current_time_step() > tb) {
      dense.initialize(dense.current_state(), t, tb - t);
    }
    const auto [t_old, t_new] = dense.do_step(system);
    return CheckStep(dense.current_state(), t_new, t_new - t_old);
  }

  template <class Dense>
  bool AdvanceDopri(Dense& dense, State& xs, double ta, double tb) {
    auto system = [this](const State& x, State& dx, double time) {
      ++result_.status.rhs_evaluations;
      dx = loop_.Evaluate(x, time, regime_t_, Held()).dx;
    };
    dense.initialize(xs, ta, std::min({1e-4, config_.max_step_s, tb - ta}));
    State x_log{};
    while (SamplesLeft() && NextLogTime() < tb && !Near(NextLogTime(), tb)) {
      const double t_log = NextLogTime();
      while (dense.current_time() < t_log) {
        if (!StepWithin(dense, system, tb)) return false;
      }
      dense.calc_state(t_log, x_log);
      if (!Log(x_log, t_log)) return false;
    }
    while (dense.current_time() < tb && !Near(dense.current_time(), tb)) {
      if (!StepWithin(dense, system, tb)) return false;
    }
    dense.calc_state(tb, xs);
    return true;
  }

  bool CheckStep(const State& xs, double t, double dt) {
    ++result_.status.steps;
    t_ = t;
    if (!AllFinite(xs)) {
      Fail(Termination::kNonFinite, t, fmt::format("non-finite state at t = {:.9g} s", t));
      return false;
    }
    if (config_.integrator == IntegratorKind::kDormandPrince45 && dt < config_.min_step_s) {
      Fail(Termination::kStepSizeCollapse, t,
           fmt::format("step size {:.3e} s below min_step_s = {:.3e} s at t = {:.9g} s", dt,
                       config_.min_step_s, t));
      return false;
    }
    if (config_.wall_time_budget_s > 0.0 && result_.status.steps % 256 == 0) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      if (elapsed > config_.wall_time_budget_s) {
        Fail(Termination::kWallTimeBudget, t,
             fmt::format("wall-clock budget of {} s exhausted at t = {:.9g} s",
                         config_.wall_time_budget_s, t));
        return false;
      }
    }
    return true;
  }

  void Fail(Termination reason, double t, std::string message) {
    if (result_.status.reason != Termination::kReachedEnd) return;  // keep the first cause
    result_.status.reason = reason;
    result_.status.t_s = t;
    result_.status.message = std::move(message);
  }

  SimulationResult Finish() {
    if (result_.status.ok()) {
      result_.status.t_s =
          result_.trajectory.samples.empty() ? 0.0 : result_.trajectory.samples.back().t_s;
      result_.status.message = "reached the end of the horizon";
    }
    return std::move(result_);
  }

  Loop loop_;
  const SimulationConfig& config_;
  SensorNoise noise_;
  std::chrono::steady_clock::time_point start_;
  std::vector<double> breakpoints_;
  bool sampled_{false};
  long delay_steps_{0};
  long long num_control_samples_{0};
  std::vector<HalfCarState> history_;  // sized once: no allocation while running
  HalfCarState initial_state_{};
  HeldControl<C> held_{};
  long long num_samples_{0};
  long long next_sample_{0};
  double regime_t_{0.0};
  double t_{0.0};
  SimulationResult result_;
};

void RequirePositive(double v, const char* field) {
  if (!std::isfinite(v) || v <= 0.0) {
    throw std::invalid_argument(
        fmt::format("simulation.{} = {}: must be finite and > 0", field, v));
  }
}

}  // namespace

std::string_view TerminationName(Termination t) noexcept {
  switch (t) {
    case Termination::kReachedEnd: return "reached_end";
    case Termination::kNonFinite: return "non_finite";
    case Termination::kStepSizeCollapse: return "step_size_collapse";
    case Termination::kWallTimeBudget: return "wall_time_budget";
  }
  return "unknown";
}

void Validate(const SimulationConfig& c) {
  RequirePositive(c.duration_s, "duration_s");
  RequirePositive(c.fixed_step_s, "fixed_step_s");
  RequirePositive(c.relative_tolerance, "relative_tolerance");
  RequirePositive(c.absolute_tolerance, "absolute_tolerance");
  RequirePositive(c.max_step_s, "max_step_s");
  RequirePositive(c.min_step_s, "min_step_s");
  RequirePositive(c.log_period_s, "log_period_s");
  if (c.log_period_s > c.duration_s) {
    throw std::invalid_argument(
        fmt::format("simulation.log_period_s = {}: must not exceed duration_s = {}", c.log_period_s,
                    c.duration_s));
  }
  if (c.duration_s / c.log_period_s > 1e8) {
    throw std::invalid_argument(
        fmt::format("simulation.log_period_s = {}: more than 1e8 samples over duration_s = {}",
                    c.log_period_s, c.duration_s));
  }
  if (!std::isfinite(c.wall_time_budget_s) || c.wall_time_budget_s < 0.0) {
    throw std::invalid_argument(
        fmt::format("simulation.wall_time_budget_s = {}: must be finite and >= 0 (0: no budget)",
                    c.wall_time_budget_s));
  }
  if (!std::isfinite(c.control_period_s) || c.control_period_s < 0.0 ||
      c.control_period_s > c.duration_s) {
    throw std::invalid_argument(fmt::format(
        "simulation.control_period_s = {}: must be in [0, duration_s = {}] (0: continuous)",
        c.control_period_s, c.duration_s));
  }
  if (c.control_period_s > 0.0 && c.duration_s / c.control_period_s > 1e8) {
    throw std::invalid_argument(fmt::format(
        "simulation.control_period_s = {}: more than 1e8 control instants", c.control_period_s));
  }
}

void Validate(const Plant& plant, const SimulationConfig& config) {
  Validate(config);
  Validate(plant.truth);
  Validate(plant.faults);
  Validate(plant.actuators);
  Validate(plant.sensors);
  const bool sampled = config.control_period_s > 0.0;
  if (!sampled && (plant.sensors.has_noise() || plant.sensors.delay_s > 0.0)) {
    throw std::invalid_argument(
        "sensors: noise and delay act on sampled measurements; set simulation.control_period_s "
        "> 0");
  }
  if (sampled && plant.sensors.delay_s > 0.0) {
    const double steps = plant.sensors.delay_s / config.control_period_s;
    if (std::abs(steps - std::round(steps)) > 1e-6) {
      throw std::invalid_argument(fmt::format(
          "sensors.delay_s = {}: must be a multiple of simulation.control_period_s = {}",
          plant.sensors.delay_s, config.control_period_s));
    }
  }
}

SimulationResult Simulate(const Plant& plant, const AnyController& controller,
                          const SimulationConfig& config, const HalfCarState& x0) {
  Validate(plant, config);
  return std::visit(
      [&](const auto& c) {
        using C = std::decay_t<decltype(c)>;
        Run<C> run(plant, c, config);
        return run.Execute(x0, c.InitialState());
      },
      controller);
}

}  // namespace suspsim
