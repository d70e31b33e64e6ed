#pragma once
/// @file closed_loop.h
/// The one loop that owns time. It composes the blocks of blocks.h into one right-hand side
/// over one flat state vector [plant | actuation | controller], integrates it with Boost.Odeint,
/// steps exactly onto every discontinuity (the road's kinks, the actuation's fault-window edges,
/// the control instants of sampled-data control), hands a sample to a consumer at a fixed
/// period, and reports numerical failure as a status with its time: a failure is a result, not
/// a crash, and the samples before it have been consumed.
///
/// The plant makes its own samples: after each logged evaluation the loop calls
/// plant.MakeSample(SampleParts{...}) and checks IsFinite(sample) (found by argument-dependent
/// lookup) and, if the plant has it, plant.PhysicalViolation(sample) (a non-empty text stops the
/// run as physically invalid); the sample's `t_s` is then set to the exact log time
/// k * log_period_s.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <boost/numeric/odeint.hpp>

#include "suspsim/base/blocks.h"
#include "suspsim/simulation/delay_line.h"
#include "suspsim/simulation/simulation_config.h"

namespace suspsim {

/// Sensors of sampled-data control that read the exact state (no noise, no delay).
template <BlockState X>
struct ExactStateSensors {
  using Reading = X;
  void Start(const X&) noexcept {}
  X Measure(double, const X& x) noexcept { return x; }
};

/// The estimator that passes a state reading through: full-state feedback.
template <BlockState X>
struct StateFeedback {
  void Start(const X&) noexcept {}
  X Estimate(double, const X& reading) noexcept { return reading; }
};

/// Everything a logged sample is made of, at one instant, for P::MakeSample.
template <class X, class Road, class Output, class Delivered>
struct SampleParts {
  double t_s;
  const X& x;
  const X& x_dot;  ///< the plant's state derivative
  const Road& road;
  const Output& control;
  const Delivered& delivered;
};

namespace detail {

// The texts of the loop's failure statuses (compiled, so that no formatting library appears in
// this header).
std::string NonFiniteSampleMessage(double t_s);
std::string NonFiniteStateMessage(double t_s);
std::string StepSizeCollapseMessage(double dt_s, double min_step_s, double t_s);
std::string WallTimeBudgetMessage(double budget_s, double t_s);
std::string IntegratorErrorMessage(double t_s, const char* what);
std::string PhysicallyInvalidMessage(const std::string& what, double t_s);
inline constexpr std::string_view kReachedEndMessage = "reached the end of the horizon";

/// odeint's step adjuster without its two `pow` calls for a step at the maximum already: an
/// accepted step's next size is min(dt * factor, max_dt), where factor > 1 whenever it grows
/// (error < 0.5: factor >= 0.9 * 0.5^(-1/5)), and dt otherwise; at dt == max_dt both are
/// max_dt, exactly what this returns. (Most steps of a smooth run are at the maximum.)
class MaxStepAwareAdjuster : public boost::numeric::odeint::default_step_adjuster<double, double> {
  using Base = boost::numeric::odeint::default_step_adjuster<double, double>;

 public:
  explicit MaxStepAwareAdjuster(double max_dt) : Base(max_dt), max_dt_(max_dt) {}
  double increase_step(double dt, double error, int stepper_order) const {
    if (dt == max_dt_) return dt;
    // The base grows dt by 0.9 error^(-1/order) >= 0.9 * 0.5^(-1/order) (1.034 for order 5)
    // when error < 0.5, then clips at max_dt: a step within 3 % of the maximum (a step
    // shortened to land on a control instant) comes back as max_dt, what the base returns.
    if (error < 0.5 && stepper_order <= 5 && max_dt_ > 0.0 && dt * 1.03 >= max_dt_) {
      return max_dt_;
    }
    return Base::increase_step(dt, error, stepper_order);
  }

 private:
  double max_dt_;  // the base's get_max_dt() is not const
};

template <std::size_t N>
bool AllFinite(const std::array<double, N>& v) noexcept {
  // v * 0 is 0 for finite v and NaN for NaN or +-inf: one branch-free (vectorisable) sum
  // instead of a search with a test per element, at every step
  double probe = 0.0;
  for (const double a : v) probe += a * 0.0;
  return probe == 0.0;
}

/// C's Hold, or nothing for a controller without one.
template <class C>
struct ControllerHoldOf {
  struct type {};
};
template <HoldableController C>
struct ControllerHoldOf<C> {
  using type = typename C::Hold;
};

/// A's HeldTrajectory, or nothing for an actuation without a closed form.
template <class A>
struct HeldTrajectoryOf {
  struct type {};
};
template <ExactlyHeldActuation A>
struct HeldTrajectoryOf<A> {
  using type = typename A::HeldTrajectory;
};

/// The blocks as one right-hand side over one flat state vector
/// [plant | actuation | controller].
template <PlantModel P, Controller C, class L, Actuation A>
requires ForceAllocation < L, ControlOutputOf<C>,
typename A::Command > class LoopSystem {
 public:
  using X = typename P::State;
  using Road = typename P::Road;
  using Output = ControlOutputOf<C>;
  using Delivered = typename A::Delivered;
  using Regime = typename A::Regime;
  using Measurement = typename C::Measurement;
  static constexpr std::size_t kPlantStates = std::tuple_size_v<X>;
  static constexpr std::size_t kActuationOffset = kPlantStates;
  static constexpr std::size_t kControllerOffset =
      kActuationOffset + std::tuple_size_v<typename A::State>;
  static constexpr std::size_t kStates = kControllerOffset + std::tuple_size_v<typename C::State>;
  using State = std::array<double, kStates>;

  /// Whether the loop advances the actuation's state in closed form over each segment of
  /// sampled-data control (ExactlyHeldActuation) instead of integrating it.
  static constexpr bool kExactlyHeldActuation = ExactlyHeldActuation<A>;

  /// What a sampled-data controller holds between its instants (zero-order hold): its output,
  /// and the measurement of the instant, on which its own state evolves until the next one.
  /// With an exactly held actuation, also the segment's start and the actuation's state there,
  /// from which every stage's actuation state follows in closed form.
  struct Held {
    Output output;
    Measurement measurement{};
    typename detail::ControllerHoldOf<C>::type controller{};  ///< HoldableController's hold
    bool exact_actuation{false};
    double segment_start_s{0.0};
    typename detail::HeldTrajectoryOf<A>::type actuation{};
  };
  /// What an evaluation yields besides the state derivative: what a logged sample needs.
  struct Evaluation {
    Road road;
    Output control;
    Delivered delivered;
  };

  LoopSystem(const P& plant, const C& controller, const L& allocation, const A& actuation)
      : plant_(plant), controller_(controller), allocation_(allocation), actuation_(actuation) {}

  const P& plant() const noexcept { return plant_; }
  const C& controller() const noexcept { return controller_; }
  const A& actuation() const noexcept { return actuation_; }

  State InitialState(const X& x0) const {
    State xs{};
    std::copy(x0.begin(), x0.end(), xs.begin());
    const auto a0 = actuation_.InitialState();
    std::copy(a0.begin(), a0.end(), xs.begin() + kActuationOffset);
    const auto c0 = controller_.InitialState();
    std::copy(c0.begin(), c0.end(), xs.begin() + kControllerOffset);
    return xs;
  }

  static X PlantState(const State& xs) noexcept { return Slice<X>(xs, 0); }

  /// The actuator command of a controller output (the allocation).
  typename A::Command Allocate(const Output& output) const noexcept {
    return allocation_.Allocate(output);
  }

  /// Whether the controller's measurement carries the road input (StateMeasurement's Road).
  static constexpr bool kMeasuresRoad = requires(Measurement m, const Road& r) { m.road = r; };
  /// The measurement of state x at t, with the road input there if the measurement carries it
  /// (the road is evaluated only then).
  Measurement MeasurementAt(double t, const X& x) const noexcept {
    if constexpr (kMeasuresRoad) {
      return Measurement{t, x, RoadAt(t)};
    } else {
      return Measurement{t, x};
    }
  }

  /// The controller on a measurement (at a sampled-data instant).
  Held ComputeHeld(const Measurement& y, const State& xs) const noexcept {
    Held h;
    typename C::State unused{};
    if constexpr (HoldableController<C>) {
      h.output = controller_.Compute(y, ControllerState(xs), unused, h.controller);
    } else {
      h.output = controller_.Compute(y, ControllerState(xs), unused);
    }
    h.measurement = y;
    return h;
  }

  /// Starts a segment of sampled-data control at (xs, t) in `regime`: an exactly held
  /// actuation advances from its state there.
  void StartSegment(Held& held, const Regime& regime, const State& xs, double t) const noexcept {
    if constexpr (kExactlyHeldActuation) {
      held.exact_actuation = actuation_.AdvancesHeldExactly();
      if (!held.exact_actuation) return;
      held.segment_start_s = t;
      held.actuation =
          actuation_.HoldFrom(allocation_.Allocate(held.output), regime, ActuationState(xs));
    }
  }
  /// The delay after the segment's start of the held actuation's first kink (infinity if none).
  double HeldKink(const Held& held) const noexcept {
    if constexpr (kExactlyHeldActuation) {
      if (held.exact_actuation) return held.actuation.NextKink();
    }
    return std::numeric_limits<double>::infinity();
  }
  /// Whether a new held command leaves the plant's derivative as it was: with an exactly held
  /// actuation the forces on the plant are its state's (the command acts through the state's
  /// trajectory), and that state is continuous, so at a control instant that is no road or
  /// regime breakpoint the plant's derivative is the one the last segment ended with.
  static bool PlantDerivativeContinuesAcrossCommands(const Held& held) noexcept {
    return held.exact_actuation;  // set by StartSegment for an exactly held actuation only
  }
  /// Ends the segment at t: the exactly held actuation's state there, written into xs (the
  /// integrator left it where the segment started).
  void EndSegment(const Held& held, State& xs, double t) const noexcept {
    if constexpr (kExactlyHeldActuation) {
      if (held.exact_actuation) {
        const auto as = held.actuation.At(t - held.segment_start_s);
        std::copy(as.begin(), as.end(), xs.begin() + kActuationOffset);
      }
    }
  }

  /// The state derivative dx at (xs, t), and in `*e` (unless null) what else a sample logs.
  /// `regime` is the actuation's regime, frozen over a step segment at its midpoint, so an RK
  /// stage that lands exactly on a window edge still sees the segment's regime; a sample is
  /// evaluated with the regime at its time (the one of the segment it starts, at an edge, as
  /// the windows are [start, end)). `held` is the zero-order-hold output in
  /// sampled-data mode, nullptr for continuous-time control on the exact state. dx must not
  /// alias xs. Always inlined, and every intermediate is a local initialised by its value: with
  /// e == nullptr (the integrators' right-hand side) nothing but dx is stored.
  ///
  /// `plant_dx_from` (not null only where the plant's derivative is known to be continuous: see
  /// PlantDerivativeContinuesAcrossCommands) gives the plant's part of dx instead of the
  /// plant's right-hand side.
  [[gnu::always_inline]] inline void Evaluate(const State& xs, double t, const Regime& regime,
                                              const Held* held, State& dx, Evaluation* e,
                                              const State* plant_dx_from = nullptr) const noexcept {
    const X x = PlantState(xs);
    const Road road = RoadAt(t);
    typename C::State cs_dot{};
    const Output control = held != nullptr ? held->output
                                           : controller_.Compute(MeasurementWithRoad(t, x, road),
                                                                 ControllerState(xs), cs_dot);
    // Zero-order hold of a controller with a state: the state's own ODE, driven by the held
    // measurement, is integrated with everything else (exactly, to the integrator's
    // tolerance), not by one forward-Euler step of the instant's derivative.
    if constexpr (std::tuple_size_v < typename C::State >> 0) {
      if (held != nullptr) {
        if constexpr (HoldableController<C>) {
          held->controller.Derivative(ControllerState(xs), cs_dot);
        } else {
          static_cast<void>(controller_.Compute(held->measurement, ControllerState(xs), cs_dot));
        }
      }
    }
    typename A::State as_dot{};
    const typename A::Command command = allocation_.Allocate(control);
    typename A::State as = ActuationState(xs);
    bool exact_actuation = false;
    if constexpr (kExactlyHeldActuation) {
      if (held != nullptr && held->exact_actuation) {
        as = held->actuation.At(t - held->segment_start_s);
        exact_actuation = true;
      }
    }
    const Delivered delivered = actuation_.Deliver(command, regime, as, as_dot);
    if (exact_actuation) as_dot = {};  // not integrated: its closed form is exact
    if (plant_dx_from != nullptr) {
      std::copy_n(plant_dx_from->begin(), kPlantStates, dx.begin());
    } else {
      const X plant_dx = plant_.Derivatives(x, road, delivered.forces);
      std::copy(plant_dx.begin(), plant_dx.end(), dx.begin());
    }
    std::copy(as_dot.begin(), as_dot.end(), dx.begin() + kActuationOffset);
    std::copy(cs_dot.begin(), cs_dot.end(), dx.begin() + kControllerOffset);
    if (e != nullptr) {
      e->road = road;
      e->control = control;
      e->delivered = delivered;
    }
  }

  /// The plant's sample at (xs, t) from the evaluation there.
  auto MakeSample(const State& xs, double t, const State& dx, const Evaluation& e) const noexcept {
    const X x = PlantState(xs);
    const X x_dot = PlantState(dx);
    return plant_.MakeSample(
        SampleParts<X, Road, Output, Delivered>{t, x, x_dot, e.road, e.control, e.delivered});
  }

 private:
  template <class T>
  static T Slice(const State& xs, std::size_t offset) noexcept {
    T out{};
    std::copy_n(xs.begin() + offset, std::tuple_size_v<T>, out.begin());
    return out;
  }
  static Measurement MeasurementWithRoad(double t, const X& x, const Road& road) noexcept {
    if constexpr (kMeasuresRoad) {
      return Measurement{t, x, road};
    } else {
      return Measurement{t, x};
    }
  }
  static typename C::State ControllerState(const State& xs) noexcept {
    return Slice<typename C::State>(xs, kControllerOffset);
  }
  static typename A::State ActuationState(const State& xs) noexcept {
    return Slice<typename A::State>(xs, kActuationOffset);
  }

  /// plant_.RoadAt(t), remembered for the last two times: the road is a pure function of t and
  /// the stages revisit times (RK4's two midpoint stages, Dormand-Prince's stage 6 and its FSAL
  /// derivative at t + h, the sample logged at a step's end), so a hit returns exactly what the
  /// evaluation would.
  Road RoadAt(double t) const noexcept {
    if (t == road_t_[0]) return road_[0];
    if (t == road_t_[1]) return road_[1];
    road_slot_ ^= 1;
    road_t_[road_slot_] = t;
    road_[road_slot_] = plant_.RoadAt(t);
    return road_[road_slot_];
  }

  const P& plant_;
  const C& controller_;
  const L& allocation_;
  const A& actuation_;
  // the road cache: one system belongs to one run on one thread
  mutable std::array<double, 2> road_t_{std::numeric_limits<double>::quiet_NaN(),
                                        std::numeric_limits<double>::quiet_NaN()};
  mutable std::array<Road, 2> road_{};
  mutable unsigned road_slot_{0};
};

/// Owns one run: segments between discontinuities, the sample clock, the sampled-data clock
/// (sensors, estimator, zero-order hold) and the failure checks.
template <class System, class Sensors, class Estimator, class Consumer>
class LoopRun {
 public:
  using State = typename System::State;
  using X = typename System::X;
  using Held = typename System::Held;
  using Evaluation = typename System::Evaluation;
  /// A controller that can fail (an outside law) says so through Failure(): the loop stops
  /// with kControllerError and the failure's time and message.
  static constexpr bool kControllerMayFail = requires(const System& s) {
    s.controller().Failure();
  };

  LoopRun(const System& system, Sensors& sensors, Estimator& estimator,
          const SimulationConfig& config, Consumer& consumer)
      : system_(system),
        sensors_(sensors),
        estimator_(estimator),
        config_(config),
        consumer_(consumer),
        start_(std::chrono::steady_clock::now()) {
    MakeBreakpoints();
    if (sampled_)
      command_delay_ = DelayLine<typename System::Output>(config.computation_delay_periods);
    num_samples_ =
        static_cast<long long>(std::floor(config.duration_s / config.log_period_s + 1e-9)) + 1;
  }

  SimulationStatus Execute(const X& x0) {
    State xs = system_.InitialState(x0);
    consumer_.Begin(
        StreamInfo{system_.controller().SignalNames(), num_samples_, config_.log_period_s});
    try {
      if (config_.integrator == IntegratorKind::kRungeKutta4) {
        Integrate(xs, [this](State& x, double ta, double tb) { return AdvanceRk4(x, ta, tb); });
      } else {
        IntegrateDopri(xs);
      }
    } catch (const boost::numeric::odeint::odeint_error& e) {
      Fail(Termination::kStepSizeCollapse, t_, IntegratorErrorMessage(t_, e.what()));
    }
    if (status_.ok()) {
      status_.t_s = last_logged_t_;
      status_.message = std::string(kReachedEndMessage);
    }
    return std::move(status_);
  }

 private:
  /// Every instant a step must end on: the actuation's regime edges, the road's kinks, the
  /// control instants and the horizon, sorted, with points closer than a nanosecond-scale
  /// tolerance merged (a fault edge on a control instant).
  void MakeBreakpoints() {
    const double t_end = config_.duration_s;
    breakpoints_ = system_.actuation().Breakpoints(t_end);
    for (double t : system_.plant().Breakpoints(t_end)) breakpoints_.push_back(t);
    breakpoints_.push_back(t_end);
    std::sort(breakpoints_.begin(), breakpoints_.end());
    irregular_ = breakpoints_;
    sampled_ = config_.control_period_s > 0.0;
    if (sampled_) {
      // the control instants, in order already: merged, not sorted again
      const auto irregular = static_cast<std::ptrdiff_t>(breakpoints_.size());
      const auto n = static_cast<long long>(std::ceil(t_end / config_.control_period_s));
      for (long long k = 1; k < n; ++k) {
        breakpoints_.push_back(static_cast<double>(k) * config_.control_period_s);
      }
      std::inplace_merge(breakpoints_.begin(), breakpoints_.begin() + irregular,
                         breakpoints_.end());
    }
    std::vector<double> merged;
    for (double t : breakpoints_) {
      if (merged.empty() || !Near(t, merged.back())) merged.push_back(t);
    }
    merged.back() = t_end;
    breakpoints_ = std::move(merged);
  }

  /// Dormand-Prince 5(4) with error control (odeint), steps at most max_step_s.
  void IntegrateDopri(State& xs) {
    namespace odeint = boost::numeric::odeint;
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

  /// Whether t is one of the road's or the actuation's breakpoints (times asked in order).
  bool IrregularAt(double t) noexcept {
    while (next_irregular_ < irregular_.size() && irregular_[next_irregular_] < t &&
           !Near(irregular_[next_irregular_], t)) {
      ++next_irregular_;
    }
    return next_irregular_ < irregular_.size() && Near(irregular_[next_irregular_], t);
  }

  double NextLogTime() const noexcept {
    return static_cast<double>(next_sample_) * config_.log_period_s;
  }
  bool SamplesLeft() const noexcept { return next_sample_ < num_samples_; }
  static bool Near(double a, double b) noexcept {
    return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
  }
  const Held* HeldControl() const noexcept { return sampled_ ? &held_ : nullptr; }
  double NextControlTime() const noexcept {
    return static_cast<double>(num_control_samples_) * config_.control_period_s;
  }

  /// The sampled-data controller at instant t: sensors, estimator, compute, hold. With a
  /// computation delay of n periods, the output held from t is the one computed n instants
  /// before (a zero output before that); the controller's own state evolves on the measurement
  /// of t.
  /// An estimator that takes the command is then told the one that acts from t.
  void SampleController(const State& xs, double t) {
    const auto reading = Read(xs, t);
    ++num_control_samples_;
    given_ = estimator_.Estimate(t, reading);
    held_ = system_.ComputeHeld(system_.MeasurementAt(t, given_), xs);
    held_.output = command_delay_.Push(held_.output);
    if constexpr (requires { estimator_.Command(system_.Allocate(held_.output)); }) {
      estimator_.Command(system_.Allocate(held_.output));
    }
  }

  /// What the sensors read at t: of the state, or (accelerometers) of the state and its
  /// derivative, with the command held over the period that ends at t.
  auto Read(const State& xs, double t) {
    const X x = System::PlantState(xs);
    if constexpr (requires { sensors_.Measure(t, x, x); }) {
      // the regime of the period that ends at t: a fault starting at t is not read yet; the
      // derivative the last segment's last step ended with is that one already
      if (!end_derivative_valid_) {
        system_.Evaluate(xs, t, regime_, HeldControl(), end_derivative_, nullptr);
      }
      return sensors_.Measure(t, x, System::PlantState(end_derivative_));
    } else {
      return sensors_.Measure(t, x);
    }
  }

  /// Where the piece of a segment that starts at t ends: at the held actuation's next kink
  /// when that lies inside the segment by more than the breakpoints' merge tolerance, else at
  /// the segment's end.
  double PieceEnd(double t, double segment_end) const noexcept {
    const double kink = t + system_.HeldKink(held_);
    if (kink - t > 1e-9 && !Near(kink, segment_end) && kink < segment_end) return kink;
    return segment_end;
  }

  /// Hands the sample at time t to the consumer; false when it is not finite (the run then
  /// stops).
  bool Log(const State& xs, double t) {
    State dx;
    Evaluation e;
    system_.Evaluate(xs, t, system_.actuation().RegimeAt(t), HeldControl(), dx, &e);
    return Log(xs, t, dx, e);
  }
  /// The sample at the start t of a segment, evaluated in the segment's regime: the
  /// derivative there is the one the segment's integration starts from, kept for it.
  bool LogSegmentStart(const State& xs, double t, bool plant_derivative_continues) {
    Evaluation e;
    system_.Evaluate(xs, t, regime_, HeldControl(), start_derivative_, &e,
                     plant_derivative_continues ? &end_derivative_ : nullptr);
    start_derivative_valid_ = true;
    return Log(xs, t, start_derivative_, e);
  }
  /// The same with the system already evaluated at (xs, t).
  bool Log(const State& xs, double t, const State& dx, const Evaluation& e) {
    auto sample = system_.MakeSample(xs, t, dx, e);
    if (!IsFinite(sample)) {
      Fail(Termination::kNonFinite, t, NonFiniteSampleMessage(t));
      return false;
    }
    // A plant that knows where its model stops being physical says so at each logged sample.
    if constexpr (requires { system_.plant().PhysicalViolation(sample); }) {
      std::string violation = system_.plant().PhysicalViolation(sample);
      if (!violation.empty()) {
        Fail(Termination::kPhysicallyInvalid, t, PhysicallyInvalidMessage(violation, t));
        return false;
      }
    }
    if constexpr (requires { sample.given = given_; }) sample.given = given_;
    sample.t_s = NextLogTime();
    last_logged_t_ = sample.t_s;
    consumer_.Consume(sample);
    ++next_sample_;
    return true;
  }

  /// Segment by segment: update the held control at the segment start, log what is due there,
  /// then advance (logging samples inside the segment) to the segment end.
  template <class Advance>
  void Integrate(State& xs, Advance&& advance) {
    if (sampled_) {
      sensors_.Start(System::PlantState(xs));
      estimator_.Start(System::PlantState(xs));
    }
    double t = 0.0;
    for (const double segment_end : breakpoints_) {
      // The controller runs at its instants k * control_period_s only: a road or fault
      // breakpoint between two instants starts a segment but keeps the held command (as a
      // real sampled-data loop, and the C interface's host loop, would).
      // the plant's derivative is continuous across a new command only off the road's and
      // the regime's breakpoints (the previous segment's end is this one's start)
      const bool smooth_start = end_derivative_valid_ && !IrregularAt(t);
      if (sampled_ && Near(t, NextControlTime())) SampleController(xs, t);
      regime_ = system_.actuation().RegimeAt(0.5 * (t + segment_end));
      double end = t;
      bool first_piece = true;
      while (end != segment_end) {
        // A held actuation's kink inside the segment (a rate limit letting go) ends a piece
        // of it, with the same hold and regime, so that no step integrates across it. The
        // right-hand side is continuous there (only the actuation's closed form changes its
        // branch, and its state is continuous): the last piece's final derivative holds.
        if (sampled_) system_.StartSegment(held_, regime_, xs, t);
        end = sampled_ ? PieceEnd(t, segment_end) : segment_end;
        start_derivative_valid_ = !first_piece && end_derivative_valid_;
        if (start_derivative_valid_) start_derivative_ = end_derivative_;
        first_piece = false;
        if (SamplesLeft() && Near(NextLogTime(), t) &&
            !LogSegmentStart(
                xs, t, smooth_start && System::PlantDerivativeContinuesAcrossCommands(held_))) {
          return;
        }
        end_derivative_valid_ = false;
        if (!advance(xs, t, end)) return;
        if (sampled_) system_.EndSegment(held_, xs, end);
        t = end;
      }
    }
    if (SamplesLeft() && Near(NextLogTime(), t)) Log(xs, t);  // the sample at the horizon
  }

  auto RightHandSide() {
    return [this](const State& x, State& dx, double time) {
      ++status_.rhs_evaluations;
      system_.Evaluate(x, time, regime_, HeldControl(), dx, nullptr);
    };
  }

  bool AdvanceRk4(State& xs, double ta, double tb) {
    boost::numeric::odeint::runge_kutta4<State> stepper;
    auto system = RightHandSide();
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
  template <class Dense, class Sys>
  bool StepWithin(Dense& dense, Sys& system, double tb) {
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
    Evaluation last;  // the evaluation of the last stage, at (x_new, t_new) after an accepted step
    auto system = [this, &last](const State& x, State& dx, double time) {
      ++status_.rhs_evaluations;
      system_.Evaluate(x, time, regime_, HeldControl(), dx, &last);
    };
    // Two state and derivative buffers, swapped after each accepted step (no copies).
    std::array<State, 2> x{xs, State{}};
    std::array<State, 2> dxdt{};
    std::size_t now = 0;
    const long long steps_before = status_.steps;
    // the right-hand side may jump at ta: a fresh derivative, unless the sample logged there
    // has just evaluated it
    if (start_derivative_valid_) {
      dxdt[now] = start_derivative_;
    } else {
      system(x[now], dxdt[now], ta);
    }
    double t = ta;
    double dt = FirstStep(ta, tb);
    while (!Near(t, tb)) {
      const bool log_due = SamplesLeft() && NextLogTime() < tb && !Near(NextLogTime(), tb);
      const double target = log_due ? NextLogTime() : tb;
      while (!Near(t, target)) {
        if (!DopriStepTowards(stepper, system, x, dxdt, now, t, dt, target)) return false;
      }
      if (log_due) {
        // the last stage of the accepted step was evaluated at exactly (x[now], t)
        if (!Log(x[now], t, dxdt[now], last)) return false;
      }
    }
    xs = x[now];
    last_step_ = dt;
    // the FSAL derivative at (xs, tb) with this segment's hold and regime, for the sensors
    end_derivative_ = dxdt[now];
    end_derivative_valid_ = status_.steps > steps_before;
    return true;
  }

  /// The first step of a segment: 1e-4 s (within the maximum step and the segment). In
  /// sampled-data control a segment starts at every control instant, and the step the last
  /// segment proposed is kept instead, so that a period of 1 ms costs one or two steps instead
  /// of three; the error control rejects it where a road kink or a fault edge needs a shorter
  /// one. Continuous-time runs, the paper's, keep the 1e-4 s start.
  double FirstStep(double ta, double tb) const noexcept {
    const double first = sampled_ && last_step_ > 0.0 ? last_step_ : 1e-4;
    return std::min({first, config_.max_step_s, tb - ta});
  }

  /// One accepted Dormand-Prince step from t towards target (landing on it when it is near).
  template <class Controlled, class Sys>
  bool DopriStepTowards(Controlled& stepper, Sys& system, std::array<State, 2>& x,
                        std::array<State, 2>& dxdt, std::size_t& now, double& t, double& dt,
                        double target) {
    const double remaining = target - t;
    // Land on the target: shorten a step that would pass it, and stretch one that would
    // leave a sliver (< 1 % of the step) before it, within the maximum step.
    const bool clipped = remaining <= dt * 1.01 && remaining <= config_.max_step_s;
    double h = clipped ? remaining : dt;
    boost::numeric::odeint::failed_step_checker fail_checker;  // throws after 500 rejected tries
    const double t_old = t;
    bool rejected = false;
    while (stepper.try_step(system, x[now], dxdt[now], t, x[1 - now], dxdt[1 - now], h) ==
           boost::numeric::odeint::fail) {
      rejected = true;
      fail_checker();
    }
    now = 1 - now;
    if (!CheckStep(x[now], t, t - t_old)) return false;
    // A step shortened to land on the target, accepted at once, says nothing against the
    // step proposed before it: keep that one (the suggestion after it is based on the
    // shortened length and would shrink the steps at every log time).
    dt = clipped && !rejected ? std::max(h, dt) : h;
    return true;
  }

  template <class Dense>
  bool AdvanceDopriDense(Dense& dense, State& xs, double ta, double tb) {
    auto system = RightHandSide();
    dense.initialize(xs, ta, FirstStep(ta, tb));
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
    last_step_ = dense.current_time_step();
    return true;
  }

  bool CheckStep(const State& xs, double t, double dt) {
    ++status_.steps;
    t_ = t;
    if constexpr (kControllerMayFail) {
      if (system_.controller().Failure() != nullptr) {
        Fail(Termination::kControllerError, t, {});
        return false;
      }
    }
    if (!AllFinite(xs)) {
      Fail(Termination::kNonFinite, t, NonFiniteStateMessage(t));
      return false;
    }
    if (config_.integrator == IntegratorKind::kDormandPrince45 && dt < config_.min_step_s) {
      Fail(Termination::kStepSizeCollapse, t, StepSizeCollapseMessage(dt, config_.min_step_s, t));
      return false;
    }
    if (config_.wall_time_budget_s > 0.0 && status_.steps % 256 == 0) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      if (elapsed > config_.wall_time_budget_s) {
        Fail(Termination::kWallTimeBudget, t, WallTimeBudgetMessage(config_.wall_time_budget_s, t));
        return false;
      }
    }
    return true;
  }

  void Fail(Termination reason, double t, std::string message) {
    if (status_.reason != Termination::kReachedEnd) return;  // keep the first cause
    // an outside law's failure is the cause of what follows from its NaN command
    if constexpr (kControllerMayFail) {
      if (const auto* failure = system_.controller().Failure()) {
        reason = Termination::kControllerError;
        t = failure->t_s;
        message = failure->message;
      }
    }
    status_.reason = reason;
    status_.t_s = t;
    status_.message = std::move(message);
  }

  const System& system_;
  Sensors& sensors_;
  Estimator& estimator_;
  const SimulationConfig& config_;
  Consumer& consumer_;
  std::chrono::steady_clock::time_point start_;
  std::vector<double> breakpoints_;
  std::vector<double> irregular_;  // the road's and the actuation's breakpoints, in order
  std::size_t next_irregular_{0};
  bool sampled_{false};
  long long num_control_samples_{0};
  Held held_{};
  X given_{};  // what the controller was given at the last instant
  // the outputs computed and not yet acting (the computation delay; a zero output before the
  // first has come through)
  DelayLine<typename System::Output> command_delay_;
  long long num_samples_{0};
  long long next_sample_{0};
  double last_logged_t_{0.0};
  typename System::Regime regime_{};  // of the current segment
  double t_{0.0};
  double last_step_{0.0};  // the step the last Dormand-Prince segment proposed
  // the state derivative at the start of this segment, when its sample has evaluated it
  State start_derivative_{};
  bool start_derivative_valid_{false};
  // the state derivative at the end of the last segment, when its integration left one
  State end_derivative_{};
  bool end_derivative_valid_{false};
  SimulationStatus status_;
};

}  // namespace detail

/// Simulates the closed loop of `plant`, `controller`, `allocation` and `actuation` from the
/// plant state x0 for config.duration_s, handing every logged sample to `consumer` (Begin, then
/// Consume per sample). In sampled-data control (config.control_period_s > 0) the controller
/// is given, at each instant, estimator.Estimate(t, sensors.Measure(t, x)) and its output is
/// held; in continuous-time control the exact state at every stage. The settings must be
/// valid (Validate(SimulationConfig)); the blocks validate themselves when built.
template <PlantModel P, Controller C, class L, Actuation A, class S, class E, class K>
requires ForceAllocation < L, ControlOutputOf<C>,
typename A::Command >
    &&SensorModel<S, typename P::State>&& StateEstimator<E, typename S::Reading, typename P::State>
        SimulationStatus SimulateClosedLoop(const P& plant, const C& controller,
                                            const L& allocation, const A& actuation, S& sensors,
                                            E& estimator, const SimulationConfig& config,
                                            const typename P::State& x0, K& consumer) {
  using System = detail::LoopSystem<P, C, L, A>;
  const System system(plant, controller, allocation, actuation);
  detail::LoopRun<System, S, E, K> run(system, sensors, estimator, config, consumer);
  return run.Execute(x0);
}

/// The same with the exact state measured (full-state feedback in sampled-data control too).
template <PlantModel P, Controller C, class L, Actuation A, class K>
requires ForceAllocation < L, ControlOutputOf<C>,
typename A::Command >
    SimulationStatus SimulateClosedLoop(const P& plant, const C& controller, const L& allocation,
                                        const A& actuation, const SimulationConfig& config,
                                        const typename P::State& x0, K& consumer) {
  ExactStateSensors<typename P::State> sensors;
  StateFeedback<typename P::State> estimator;
  return SimulateClosedLoop(plant, controller, allocation, actuation, sensors, estimator, config,
                            x0, consumer);
}

}  // namespace suspsim
