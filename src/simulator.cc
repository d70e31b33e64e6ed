#include "suspsim/simulator.h"
#include "half_car_inline.h"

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

// The trajectory vector grows from at most kReservedSamples, so that a run that stops early does
// not hold the whole reservation (the cap on the samples a run may log is in Validate).
constexpr long long kReservedSamples = 1 << 20;

/// odeint's step adjuster without its two `pow` calls for a step at the maximum already: an
/// accepted step's next size is min(dt * factor, max_dt), where factor > 1 whenever it grows
/// (error < 0.5: factor >= 0.9 * 0.5^(-1/5)), and dt otherwise; at dt == max_dt both are
/// max_dt, exactly what this returns. (The paper's runs are at the 1 ms maximum nearly always.)
class MaxStepAwareAdjuster : public odeint::default_step_adjuster<double, double> {
 public:
  explicit MaxStepAwareAdjuster(double max_dt)
      : odeint::default_step_adjuster<double, double>(max_dt), max_dt_(max_dt) {}
  double increase_step(double dt, double error, int stepper_order) const {
    if (dt == max_dt_) return dt;
    return odeint::default_step_adjuster<double, double>::increase_step(dt, error, stepper_order);
  }

 private:
  double max_dt_;  // the base's get_max_dt() is not const
};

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

  /// What an evaluation of the closed loop yields besides the state derivative: the signals
  /// a logged sample needs.
  struct Evaluation {
    RoadInput road;
    ControlOutput control;
    VirtualForces applied;
    WheelForces wheels;
    WheelForces wheel_commands;
  };

  ClosedLoop(const Plant& plant, const C& controller)
      : plant_(plant), controller_(controller), road_eval_(plant.road) {}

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

  /// The state derivative dx at (xs, t), and in `*e` (unless null) what else a sample logs.
  /// `regime` is the fault regime: within a step segment it is frozen at the segment's
  /// midpoint, so an RK stage that lands exactly on a window edge still sees the segment's
  /// regime. Logging evaluates with the regime at the sample's time. `held` is the zero-order-hold
  /// output in sampled-data mode, nullptr for continuous-time control on the true state. dx must
  /// not alias xs. Always inlined, and every intermediate is a local initialised by its value: with
  /// e == nullptr (the integrators' right-hand side) nothing but dx is stored.
  [[gnu::always_inline]] inline void Evaluate(const State& xs, double t, const FaultRegime& regime,
                                              const HeldControl<C>* held, State& dx,
                                              Evaluation* e) const noexcept {
    const HalfCarState x = PlantState(xs);
    const RoadInput road = Road(t);
    typename C::State cs_dot{};
    const ControlOutput control =
        held != nullptr ? held->output
                        : controller_.Compute(Measurement{t, x}, ControllerState(xs), cs_dot);
    if (held != nullptr) cs_dot = held->state_dot;
    WheelForces wheels{};
    if constexpr (kActuated) {
      const ActuatorConfig& act = plant_.actuators;
      // The controller's allocation, eq. (42) with the axle distances it knows (nominal); the
      // virtual-channel faults of eq. (4) act on what the actuators realise on the true body,
      // F = mu F_realised + phi, and are split back in the true geometry; then saturation, the
      // actuator lag and faults on the physical actuators; what reaches the body is recombined
      // by eq. (2) with the true distances (the plant's own CalcDerivatives does the same).
      const double c = plant_.truth.cg_to_front_axle_m;
      const double d = plant_.truth.cg_to_rear_axle_m;
      const HalfCarParams& nominal = controller_.nominal();
      WheelForces wheel_commands =
          SplitForces(control.command, nominal.cg_to_front_axle_m, nominal.cg_to_rear_axle_m);
      if (regime.heave.active || regime.pitch.active) {
        wheel_commands =
            SplitForces(ApplyVirtualFaults(regime, CombineForces(wheel_commands, c, d)), c, d);
      }
      WheelForces delivered{SaturateForce(act, wheel_commands.front_N),
                            SaturateForce(act, wheel_commands.rear_N)};
      if (act.has_lag()) {
        const WheelForces lagged{xs[kActuatorOffset], xs[kActuatorOffset + 1]};
        dx[kActuatorOffset] = ActuatorForceRate(act, delivered.front_N, lagged.front_N);
        dx[kActuatorOffset + 1] = ActuatorForceRate(act, delivered.rear_N, lagged.rear_N);
        delivered = lagged;
      } else {
        dx[kActuatorOffset] = 0.0;  // the lag states stay at zero, unused
        dx[kActuatorOffset + 1] = 0.0;
      }
      wheels = ApplyPhysicalFaults(regime, delivered);
      if (e != nullptr) {
        e->wheel_commands = wheel_commands;
        e->applied = CombineForces(wheels, c, d);
      }
    }
    const HalfCarState plant_dx = detail::DerivativesOf(plant_.truth, plant_.arms, x, road, wheels);
    std::copy(plant_dx.begin(), plant_dx.end(), dx.begin());
    std::copy(cs_dot.begin(), cs_dot.end(), dx.begin() + kControllerOffset);
    if (e != nullptr) {
      e->road = road;
      e->control = control;
      e->wheels = wheels;
    }
  }

  /// The logged sample at (xs, t) from the evaluation there (Evaluate(xs, t, t, held, ...)).
  Sample MakeSample(const State& xs, double t, const State& dx,
                    const Evaluation& e) const noexcept {
    Sample s;
    s.t_s = t;
    s.x = PlantState(xs);
    s.zs_ddot_m_per_s2 = dx[kZsDot];
    s.pitch_ddot_rad_per_s2 = dx[kPitchDot];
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
  /// EvaluateRoad(plant_.road, t) (by the prepared road), remembered for the last two times: the
  /// road is a pure function of t and the stages revisit times (RK4's two midpoint stages,
  /// Dormand-Prince's stage 6 and its FSAL derivative at t + h, the sample logged at a step's end),
  /// so a hit returns exactly what the evaluation would.
  RoadInput Road(double t) const noexcept {
    if (t == road_t_[0]) return road_[0];
    if (t == road_t_[1]) return road_[1];
    road_slot_ ^= 1;
    road_t_[road_slot_] = t;
    road_[road_slot_] = road_eval_.Evaluate(t);
    return road_[road_slot_];
  }

  const Plant& plant_;
  const C& controller_;
  PreparedRoad road_eval_;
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
        faults_(plant.faults),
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
    result_.trajectory.samples.reserve(
        static_cast<std::size_t>(std::min(num_samples_, kReservedSamples)));
    const auto names = controller.SignalNames();
    result_.trajectory.signal_names.assign(names.begin(), names.end());
  }

  /// Dormand-Prince 5(4) with error control (odeint), steps at most max_step_s.
  void IntegrateDopri(State& xs) {
    using Dopri = odeint::runge_kutta_dopri5<State>;
    using ErrorChecker = odeint::default_error_checker<double, typename Dopri::algebra_type,
                                                       typename Dopri::operations_type>;
    using Controlled = odeint::controlled_runge_kutta<Dopri, ErrorChecker, MaxStepAwareAdjuster,
                                                      odeint::initially_resizer,
                                                      odeint::explicit_error_stepper_fsal_tag>;
    // what make_controlled(atol, rtol, max_step, Dopri()) builds, with the adjuster above
    Controlled controlled(ErrorChecker(config_.absolute_tolerance, config_.relative_tolerance),
                          MaxStepAwareAdjuster(config_.max_step_s), Dopri());
    if (config_.log_period_s >= config_.max_step_s) {
      // Steps no longer than the log period can land on every log time at no extra cost:
      // the sample is then the step's end and its last stage (FSAL) is reused.
      Integrate(xs, [this, &controlled](State& x, double ta, double tb) {
        return AdvanceDopriOntoLogTimes(controlled, x, ta, tb);
      });
    } else {
      // Several samples per step: interpolate them from the dense output (what
      // make_dense_output(atol, rtol, max_step, Dopri()) builds, with the same adjuster).
      odeint::dense_output_runge_kutta<Controlled, odeint::explicit_controlled_stepper_fsal_tag>
          dense(controlled);
      Integrate(xs, [this, &dense](State& x, double ta, double tb) {
        return AdvanceDopriDense(dense, x, ta, tb);
      });
    }
  }

  SimulationResult Execute(const HalfCarState& x0, const typename C::State& c0) {
    State xs{};
    std::copy(x0.begin(), x0.end(), xs.begin());
    std::copy(c0.begin(), c0.end(), xs.begin() + Loop::kControllerOffset);
    try {
      if (config_.integrator == IntegratorKind::kRungeKutta4) {
        Integrate(xs, [this](State& x, double ta, double tb) { return AdvanceRk4(x, ta, tb); });
      } else {
        IntegrateDopri(xs);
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
  double NextControlTime() const noexcept {
    return static_cast<double>(num_control_samples_) * config_.control_period_s;
  }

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
    State dx;
    typename Loop::Evaluation e;
    loop_.Evaluate(xs, t, FaultRegimeAt(faults_, t), Held(), dx, &e);
    return Log(xs, t, dx, e);
  }
  /// The same with the closed loop already evaluated at (xs, t).
  bool Log(const State& xs, double t, const State& dx, const typename Loop::Evaluation& e) {
    const Sample s = loop_.MakeSample(xs, t, dx, e);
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
      // The controller runs at its instants k * control_period_s only: a road or fault
      // breakpoint between two instants starts a segment but keeps the held command (as a
      // real sampled-data loop, and the C interface's host loop, would).
      if (sampled_ && Near(t, NextControlTime())) SampleController(xs, t);
      if (SamplesLeft() && Near(NextLogTime(), t) && !Log(xs, t)) return;
      regime_ = FaultRegimeAt(faults_, 0.5 * (t + segment_end));
      if (!advance(xs, t, segment_end)) return;
      t = segment_end;
    }
    if (SamplesLeft() && Near(NextLogTime(), t)) Log(xs, t);  // the sample at the horizon
  }

  bool AdvanceRk4(State& xs, double ta, double tb) {
    odeint::runge_kutta4<State> stepper;
    auto system = [this](const State& x, State& dx, double time) {
      ++result_.status.rhs_evaluations;
      loop_.Evaluate(x, time, regime_, Held(), dx, nullptr);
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

  /// Dormand-Prince from ta to tb with every step ending on a log time or before it: each
  /// sample is a step's end state, and its evaluation is the step's last (FSAL) stage, kept
  /// whole, so logging costs no right-hand side of its own (one in seven without this).
  template <class Controlled>
  bool AdvanceDopriOntoLogTimes(Controlled& stepper, State& xs, double ta, double tb) {
    using Evaluation = typename Loop::Evaluation;
    Evaluation last;  // the evaluation of the last stage, at (x_new, t_new) after an accepted step
    auto system = [this, &last](const State& x, State& dx, double time) {
      ++result_.status.rhs_evaluations;
      loop_.Evaluate(x, time, regime_, Held(), dx, &last);
    };
    // Two state and derivative buffers, swapped after each accepted step (no copies).
    std::array<State, 2> x{xs, State{}};
    std::array<State, 2> dxdt{};
    std::size_t now = 0;
    system(x[now], dxdt[now], ta);  // the right-hand side may jump at ta: a fresh derivative
    double t = ta;
    double dt = std::min({1e-4, config_.max_step_s, tb - ta});
    while (!Near(t, tb)) {
      const bool log_due = SamplesLeft() && NextLogTime() < tb && !Near(NextLogTime(), tb);
      const double target = log_due ? NextLogTime() : tb;
      while (!Near(t, target)) {
        const double remaining = target - t;
        // Land on the target: shorten a step that would pass it, and stretch one that would
        // leave a sliver (< 1 % of the step) before it, within the maximum step.
        const bool clipped = remaining <= dt * 1.01 && remaining <= config_.max_step_s;
        double h = clipped ? remaining : dt;
        odeint::failed_step_checker fail_checker;  // throws after 500 rejected tries
        const double t_old = t;
        bool rejected = false;
        while (stepper.try_step(system, x[now], dxdt[now], t, x[1 - now], dxdt[1 - now], h) ==
               odeint::fail) {
          rejected = true;
          fail_checker();
        }
        now = 1 - now;
        if (!CheckStep(x[now], t, t - t_old)) return false;
        // A step shortened to land on the target, accepted at once, says nothing against the
        // step proposed before it: keep that one (the suggestion after it is based on the
        // shortened length and would shrink the steps at every log time).
        dt = clipped && !rejected ? std::max(h, dt) : h;
      }
      if (log_due) {
        // the last stage of the accepted step was evaluated at exactly (x[now], t)
        if (!Log(x[now], t, dxdt[now], last)) return false;
      }
    }
    xs = x[now];
    return true;
  }

  template <class Dense>
  bool AdvanceDopriDense(Dense& dense, State& xs, double ta, double tb) {
    auto system = [this](const State& x, State& dx, double time) {
      ++result_.status.rhs_evaluations;
      loop_.Evaluate(x, time, regime_, Held(), dx, nullptr);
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
  const FaultSchedule& faults_;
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
  FaultRegime regime_{};  // of the current segment
  double t_{0.0};
  SimulationResult result_;
};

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
