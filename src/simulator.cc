#include "suspsim/simulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include <boost/numeric/odeint.hpp>
#include <fmt/format.h>

namespace suspsim {
namespace {

namespace odeint = boost::numeric::odeint;

/// Plant, actuators and controller as one right-hand side over one flat state vector:
/// [x1..x8 of the plant, the controller's own state].
template <class C>
class ClosedLoop {
 public:
  static constexpr std::size_t kControllerStates = std::tuple_size_v<typename C::State>;
  static constexpr std::size_t kStates = kNumHalfCarStates + kControllerStates;
  using State = std::array<double, kStates>;

  struct Evaluation {
    State dx{};
    RoadInput road;
    ControlOutput control;
    VirtualForces applied;
    WheelForces wheels;
  };

  ClosedLoop(const Plant& plant, const C& controller)
      : plant_(plant),
        controller_(controller),
        actuated_(!std::is_same_v<C, Passive>) {}

  /// `regime_t` selects the fault regime: within a step segment it is frozen at the segment's
  /// midpoint, so an RK stage that lands exactly on a window edge still sees the segment's
  /// regime. Logging evaluates with regime_t = t.
  Evaluation Evaluate(const State& xs, double t, double regime_t) const noexcept {
    HalfCarState x;
    std::copy_n(xs.begin(), kNumHalfCarStates, x.begin());
    typename C::State cs{};
    typename C::State cs_dot{};
    std::copy_n(xs.begin() + kNumHalfCarStates, kControllerStates, cs.begin());

    Evaluation e;
    e.road = EvaluateRoad(plant_.road, t);
    e.control = controller_.Compute(Measurement{t, x}, cs, cs_dot);
    if (actuated_) {
      // eq. (4) on the virtual channels, the split of eq. (42), then faults on the physical
      // actuators; what reaches the body is recombined by eq. (2).
      const double c = plant_.truth.cg_to_front_axle_m;
      const double d = plant_.truth.cg_to_rear_axle_m;
      const VirtualForces faulted = ApplyVirtualFaults(plant_.faults, regime_t, e.control.command);
      e.wheels = ApplyPhysicalFaults(plant_.faults, regime_t, SplitForces(faulted, c, d));
      e.applied = CombineForces(e.wheels, c, d);
    }
    const HalfCarState dx = CalcDerivatives(plant_.truth, plant_.arms, x, e.road, e.wheels);
    std::copy(dx.begin(), dx.end(), e.dx.begin());
    std::copy(cs_dot.begin(), cs_dot.end(), e.dx.begin() + kNumHalfCarStates);
    return e;
  }

  Sample MakeSample(const State& xs, double t) const noexcept {
    const Evaluation e = Evaluate(xs, t, t);
    Sample s;
    s.t_s = t;
    std::copy_n(xs.begin(), kNumHalfCarStates, s.x.begin());
    s.zs_ddot_m_per_s2 = e.dx[kZsDot];
    s.pitch_ddot_rad_per_s2 = e.dx[kPitchDot];
    s.road = e.road;
    s.commanded = e.control.command;
    s.applied = e.applied;
    s.wheels = e.wheels;
    s.out = CalcOutputs(plant_.truth, s.x, e.road);
    s.signals = e.control.signals;
    s.clamped_heave = e.control.clamped_heave;
    s.clamped_pitch = e.control.clamped_pitch;
    return s;
  }

 private:
  const Plant& plant_;
  const C& controller_;
  bool actuated_;
};

template <std::size_t N>
bool AllFinite(const std::array<double, N>& v) noexcept {
  return std::all_of(v.begin(), v.end(), [](double a) { return std::isfinite(a); });
}

bool SampleFinite(const Sample& s) noexcept {
  return AllFinite(s.x) && std::isfinite(s.zs_ddot_m_per_s2) &&
         std::isfinite(s.pitch_ddot_rad_per_s2) && std::isfinite(s.commanded.heave_N) &&
         std::isfinite(s.commanded.pitch_Nm) && AllFinite(s.signals);
}

/// Owns the run: segments between discontinuities, the sample clock, the failure checks.
template <class C>
class Run {
 public:
  using Loop = ClosedLoop<C>;
  using State = typename Loop::State;

  Run(const Plant& plant, const C& controller, const SimulationConfig& config)
      : loop_(plant, controller), config_(config), start_(std::chrono::steady_clock::now()) {
    breakpoints_ = FaultBreakpoints(plant.faults, config.duration_s);
    for (double t : RoadBreakpoints(plant.road, config.duration_s)) breakpoints_.push_back(t);
    breakpoints_.push_back(config.duration_s);
    std::sort(breakpoints_.begin(), breakpoints_.end());
    breakpoints_.erase(std::unique(breakpoints_.begin(), breakpoints_.end()), breakpoints_.end());
    num_samples_ = static_cast<long long>(std::floor(config.duration_s / config.log_period_s +
                                                     1e-9)) + 1;
    result_.trajectory.samples.reserve(static_cast<std::size_t>(num_samples_));
    const auto names = controller.SignalNames();
    result_.trajectory.signal_names.assign(names.begin(), names.end());
  }

  SimulationResult Execute(const HalfCarState& x0, const typename C::State& c0) {
    State xs{};
    std::copy(x0.begin(), x0.end(), xs.begin());
    std::copy(c0.begin(), c0.end(), xs.begin() + kNumHalfCarStates);
    if (!Log(xs)) return Finish();
    try {
      if (config_.integrator == IntegratorKind::kRungeKutta4) {
        IntegrateRk4(xs);
      } else {
        IntegrateDopri(xs);
      }
    } catch (const odeint::odeint_error& e) {
      Fail(Termination::kStepSizeCollapse, t_,
           fmt::format("integrator could not adjust the step at t = {:.6f} s: {}", t_, e.what()));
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

  /// Records the sample due now; false when it is not finite (the run then stops).
  bool Log(const State& xs) {
    const double t = NextLogTime();
    const Sample s = loop_.MakeSample(xs, t);
    if (!SampleFinite(s)) {
      Fail(Termination::kNonFinite, t,
           fmt::format("non-finite state or force at t = {:.6f} s", t));
      return false;
    }
    result_.trajectory.samples.push_back(s);
    ++next_sample_;
    return true;
  }

  bool CheckStep(const State& xs, double t, double dt) {
    ++result_.status.steps;
    t_ = t;
    if (!AllFinite(xs)) {
      Fail(Termination::kNonFinite, t, fmt::format("non-finite state at t = {:.6f} s", t));
      return false;
    }
    if (config_.integrator == IntegratorKind::kDormandPrince45 && dt < config_.min_step_s) {
      Fail(Termination::kStepSizeCollapse, t,
           fmt::format("step size {:.3e} s below min_step_s = {:.3e} s at t = {:.6f} s", dt,
                       config_.min_step_s, t));
      return false;
    }
    if (config_.wall_time_budget_s > 0.0 && result_.status.steps % 256 == 0) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      if (elapsed > config_.wall_time_budget_s) {
        Fail(Termination::kWallTimeBudget, t,
             fmt::format("wall-clock budget of {} s exhausted at t = {:.6f} s",
                         config_.wall_time_budget_s, t));
        return false;
      }
    }
    return true;
  }

  void IntegrateRk4(State& xs) {
    odeint::runge_kutta4<State> stepper;
    double t = 0.0;
    for (double segment_end : breakpoints_) {
      regime_t_ = 0.5 * (t + segment_end);
      auto system = [this](const State& x, State& dx, double time) {
        ++result_.status.rhs_evaluations;
        dx = loop_.Evaluate(x, time, regime_t_).dx;
      };
      while (t < segment_end && !Near(t, segment_end)) {
        double target = segment_end;
        bool log_due = false;
        if (SamplesLeft() && NextLogTime() <= segment_end + 1e-9 * std::max(1.0, segment_end)) {
          target = Near(NextLogTime(), segment_end) ? segment_end : NextLogTime();
          log_due = true;
        }
        const double span = target - t;
        const auto n = static_cast<long long>(std::max(1.0, std::ceil(span / config_.fixed_step_s - 1e-9)));
        const double h = span / static_cast<double>(n);
        for (long long i = 0; i < n; ++i) {
          stepper.do_step(system, xs, t + static_cast<double>(i) * h, h);
          if (!CheckStep(xs, t + static_cast<double>(i + 1) * h, h)) return;
        }
        t = target;
        if (log_due && !Log(xs)) return;
      }
      t = segment_end;
    }
  }

  void IntegrateDopri(State& xs) {
    auto dense = odeint::make_dense_output(config_.absolute_tolerance, config_.relative_tolerance,
                                           config_.max_step_s,
                                           odeint::runge_kutta_dopri5<State>());
    double t = 0.0;
    State x_log{};
    for (double segment_end : breakpoints_) {
      regime_t_ = 0.5 * (t + segment_end);
      auto system = [this](const State& x, State& dx, double time) {
        ++result_.status.rhs_evaluations;
        dx = loop_.Evaluate(x, time, regime_t_).dx;
      };
      dense.initialize(xs, t, std::min({1e-4, config_.max_step_s, segment_end - t}));
      const double seg_tol = 1e-9 * std::max(1.0, segment_end);
      while (SamplesLeft() && NextLogTime() <= segment_end + seg_tol) {
        const double t_log = std::min(NextLogTime(), segment_end);
        while (dense.current_time() < t_log) {
          const auto [t_old, t_new] = dense.do_step(system);
          if (!CheckStep(dense.current_state(), t_new, t_new - t_old)) return;
        }
        dense.calc_state(t_log, x_log);
        if (!Log(x_log)) return;
      }
      while (dense.current_time() < segment_end) {
        const auto [t_old, t_new] = dense.do_step(system);
        if (!CheckStep(dense.current_state(), t_new, t_new - t_old)) return;
      }
      dense.calc_state(segment_end, xs);
      t = segment_end;
    }
  }

  void Fail(Termination reason, double t, std::string message) {
    if (result_.status.reason != Termination::kReachedEnd) return;  // keep the first cause
    result_.status.reason = reason;
    result_.status.t_s = t;
    result_.status.message = std::move(message);
  }

  SimulationResult Finish() {
    if (result_.status.ok()) {
      result_.status.t_s = result_.trajectory.samples.empty()
                               ? 0.0
                               : result_.trajectory.samples.back().t_s;
      result_.status.message = "reached the end of the horizon";
    }
    return std::move(result_);
  }

  Loop loop_;
  const SimulationConfig& config_;
  std::chrono::steady_clock::time_point start_;
  std::vector<double> breakpoints_;
  long long num_samples_{0};
  long long next_sample_{0};
  double regime_t_{0.0};
  double t_{0.0};
  SimulationResult result_;
};

void RequirePositive(double v, const char* field) {
  if (!std::isfinite(v) || v <= 0.0) {
    throw std::invalid_argument(fmt::format("simulation.{} = {}: must be finite and > 0", field, v));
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
    throw std::invalid_argument(fmt::format(
        "simulation.log_period_s = {}: must not exceed duration_s = {}", c.log_period_s,
        c.duration_s));
  }
  if (c.duration_s / c.log_period_s > 1e8) {
    throw std::invalid_argument(fmt::format(
        "simulation.log_period_s = {}: more than 1e8 samples over duration_s = {}",
        c.log_period_s, c.duration_s));
  }
  if (!std::isfinite(c.wall_time_budget_s) || c.wall_time_budget_s < 0.0) {
    throw std::invalid_argument(fmt::format(
        "simulation.wall_time_budget_s = {}: must be finite and >= 0 (0: no budget)",
        c.wall_time_budget_s));
  }
}

SimulationResult Simulate(const Plant& plant, const AnyController& controller,
                          const SimulationConfig& config, const HalfCarState& x0) {
  Validate(config);
  Validate(plant.truth);
  Validate(plant.faults);
  return std::visit(
      [&](const auto& c) {
        using C = std::decay_t<decltype(c)>;
        Run<C> run(plant, c, config);
        return run.Execute(x0, c.InitialState());
      },
      controller);
}

}  // namespace suspsim
