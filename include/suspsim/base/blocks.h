#pragma once
/// @file blocks.h
/// The blocks a closed loop is made of, as concepts. The loop that owns time
/// (closed_loop.h) composes one of each and computes the layout of the one state vector it
/// integrates: [plant | actuation | controller]. Each block is const while the loop runs and
/// keeps its continuous state in that vector, so that every Runge-Kutta stage sees every block
/// at the same instant; the discrete stages of sampled-data control (sensors, estimator) run
/// only at the control instants and keep their own memory (a noise generator, a delay line, a
/// filter's covariance).
///
///   road(t) ──► plant ◄── forces ── actuation ◄── command ── allocation ◄── output ── controller
///                 │                                                                    ▲
///                 └── state ──► sensors (at k T) ──► estimator (at k T) ── measurement ─┘
///
/// In continuous-time control the controller sees the exact plant state at every stage.
/// Nothing here knows a vehicle: the half car's blocks are in half_car_blocks.h, and a test
/// builds a 1-DOF mass-spring plant with a PD controller from the same concepts.

#include <array>
#include <concepts>
#include <cstddef>
#include <span>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace suspsim {

namespace detail {
template <class T>
struct IsBlockState : std::false_type {};
template <std::size_t N>
struct IsBlockState<std::array<double, N>> : std::true_type {};
}  // namespace detail

/// A block's continuous state: a fixed-size array of doubles (N may be 0), integrated by the
/// loop together with every other block's.
template <class T>
concept BlockState = detail::IsBlockState<T>::value;

/// No road input in a measurement.
struct NoRoadInput {};

/// What a controller is given: time, a plant state (the exact one, or the estimate) and, when
/// the measurement has a Road type, the road input under the wheels at that instant (what a
/// tire-deflection or wheel-load sensor gives; only a law that feeds back tire deflection reads
/// it). The loop fills `road` from the plant's RoadAt at the same instant.
template <BlockState X, class Road = NoRoadInput>
struct StateMeasurement {
  double t_s{};
  X x{};
  Road road{};
};

// clang-format 14 would spell the noexcept requirements below "noexcept->".
// clang-format off

/// The true plant (a vehicle model) with the road it drives on.
///   State    its state vector
///   Road     the road input at one instant (heights and their rates under each wheel)
///   Forces   what the actuators apply to it
///   Sample   one logged output sample (see closed_loop.h, SampleParts)
/// RoadAt is a pure function of t; Breakpoints are the instants in (0, t_end) where the road
/// input is not smooth, which the loop makes step boundaries.
template <class P>
concept PlantModel = requires(const P& p, double t, const typename P::State& x,
                              const typename P::Road& road, const typename P::Forces& u) {
  requires BlockState<typename P::State>;
  { p.RoadAt(t) } noexcept -> std::same_as<typename P::Road>;
  { p.Derivatives(x, road, u) } noexcept -> std::same_as<typename P::State>;
  { p.Breakpoints(t) } -> std::same_as<std::vector<double>>;
};

/// A control law: const and pure. Compute maps a measurement and the law's own state to its
/// output and to the state's time derivative; the loop integrates that state. It never mutates
/// itself, so evaluating it at every stage of every trial step of an adaptive integrator is
/// correct.
template <class C>
concept Controller = requires(const C& c, const typename C::Measurement& y,
                              const typename C::State& s, typename C::State& s_dot) {
  requires BlockState<typename C::State>;
  { c.InitialState() } -> std::same_as<typename C::State>;
  { c.Compute(y, s, s_dot) } noexcept;
  { c.SignalNames() } -> std::same_as<std::span<const std::string_view>>;
  { c.StateNames() } -> std::same_as<std::span<const std::string_view>>;
};

/// A controller whose state has a cheaper derivative under a held measurement (the zero-order
/// hold of sampled-data control) than its whole law: Compute(y, s, s_dot, hold) is Compute
/// that also keeps in `hold` what depends on y alone, and hold.Derivative(s, s_dot) then gives
/// Compute(y, s, s_dot)'s s_dot, bit for bit, without the output. The loop computes the law
/// once per control instant that way and integrates the state between instants with the hold.
template <class C>
concept HoldableController =
    Controller<C> && requires(const C& c, const typename C::Measurement& y,
                              const typename C::State& s, typename C::State& s_dot,
                              typename C::Hold& hold) {
  { c.Compute(y, s, s_dot, hold) } noexcept;
  { std::as_const(hold).Derivative(s, s_dot) } noexcept;
};

/// The output type of a controller's Compute.
template <Controller C>
using ControlOutputOf = decltype(std::declval<const C&>().Compute(
    std::declval<const typename C::Measurement&>(), std::declval<const typename C::State&>(),
    std::declval<typename C::State&>()));

/// The actuators between the controller's command and the plant: faults, saturation, lag.
///   Command    what they are asked for (after the allocation)
///   State      their own continuous state (e.g. lagged forces)
///   Regime     what is constant over a step segment (the fault windows in effect); the loop
///              looks it up once per segment, at its midpoint, and makes every edge of it a
///              step boundary (Breakpoints)
///   Delivered  what they deliver: `forces` for the plant, plus whatever a sample logs
template <class A>
concept Actuation = requires(const A& a, double t, const typename A::Command& u,
                             const typename A::Regime& r, const typename A::State& s,
                             typename A::State& s_dot) {
  requires BlockState<typename A::State>;
  { a.InitialState() } -> std::same_as<typename A::State>;
  { a.RegimeAt(t) } noexcept -> std::same_as<typename A::Regime>;
  { a.Deliver(u, r, s, s_dot) } noexcept -> std::same_as<typename A::Delivered>;
  { a.Breakpoints(t) } -> std::same_as<std::vector<double>>;
};

/// An actuation whose state has a closed form while its command and regime are constant, as
/// they are over every segment of sampled-data control: HoldFrom(u, r, s) is that trajectory
/// from the state s, its At(tau) the state tau seconds later, exactly, and its NextKink() the
/// delay of the first instant where that trajectory is not smooth (infinity if none; the loop
/// ends a step there);
/// AdvancesHeldExactly() says whether the configured dynamics have that form. The loop then
/// takes the actuation's state at each stage from it instead of integrating it.
template <class A>
concept ExactlyHeldActuation =
    Actuation<A> && requires(const A& a, const typename A::Command& u, const typename A::Regime& r,
                             const typename A::State& s, const typename A::HeldTrajectory& held,
                             double tau) {
  { a.AdvancesHeldExactly() } noexcept -> std::same_as<bool>;
  { a.HoldFrom(u, r, s) } noexcept -> std::same_as<typename A::HeldTrajectory>;
  { held.At(tau) } noexcept -> std::same_as<typename A::State>;
  { held.NextKink() } noexcept -> std::same_as<double>;
};

/// The allocation of a controller's output to the actuators' command (e.g. the front/rear split
/// of a heave force and a pitch moment by the axle distances the controller knows).
template <class L, class Output, class Command>
concept ForceAllocation = requires(const L& l, const Output& output) {
  { l.Allocate(output) } noexcept -> std::same_as<Command>;
};

// clang-format on

/// Sensors of sampled-data control, run at each control instant k T: the reading they give of
/// the true state x, or of x and its derivative x_dot (accelerometers), the derivative with the
/// command held over the period that ends at k T. Start is called once with the initial state,
/// before the first instant.
template <class S, class X>
concept SensorModel = requires(S& s, const X& x) {
  s.Start(x);
}
&&(
    requires(S& s, double t, const X& x) {
      { s.Measure(t, x) } -> std::same_as<typename S::Reading>;
    } ||
    requires(S & s, double t, const X& x) {
      { s.Measure(t, x, x) } -> std::same_as<typename S::Reading>;
    });

/// The state estimator of sampled-data control, run after the sensors at each control instant:
/// the plant state the controller is given. An estimator with a Command(command) member is
/// told, after the controller has run, the actuator command that acts until the next instant
/// (after the computation delay).
template <class E, class Reading, class X>
concept StateEstimator = requires(E& e, double t, const Reading& reading, const X& x0) {
  e.Start(x0);
  { e.Estimate(t, reading) } -> std::same_as<X>;
};

/// What the loop tells a sample consumer before the first sample.
struct StreamInfo {
  std::span<const std::string_view> signal_names;  ///< the controller's logged signals
  long long num_samples{0};                        ///< samples of a run that reaches the end
  double log_period_s{0.0};
};

/// Takes the logged samples one by one, in time order: a metric accumulator, a CSV writer, a
/// store. Nothing keeps the whole trajectory unless a consumer does.
template <class K, class Sample>
concept SampleConsumer = requires(K& k, const StreamInfo& info, const Sample& s) {
  k.Begin(info);
  k.Consume(s);
};

}  // namespace suspsim
