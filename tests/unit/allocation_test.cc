// The hot path allocates nothing: one Compute of every controller, one closed-loop right-hand
// side (road, controller, eq. (4) faults, eq. (42) split, physical faults, plant) and one
// step of each odeint stepper the simulator uses, on a std::array closed-loop state.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <tuple>
#include <variant>
#include <vector>

#include <gtest/gtest.h>
#include <boost/numeric/odeint.hpp>

#include "support/count_allocations.h"
#include "suspsim/actuation/actuator_fault.h"
#include "suspsim/control/controller_config.h"
#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/road/road.h"
#include "suspsim/scenario/scenario.h"
#include "suspsim/vehicle/half_car.h"

namespace suspsim {
namespace {

namespace odeint = boost::numeric::odeint;
using test_support::CountAllocations;

void* volatile g_sink = nullptr;  // keeps the self-test allocations from being elided
volatile double g_value = 0.0;    // keeps results alive

TEST(AllocationTest, CounterSeesAllocations) {
  long long n_unique = 0;
  long long n_vector = 0;
  long long n_none = 0;
  {
    CountAllocations guard;
    auto p = std::make_unique<double>(1.0);
    g_sink = p.get();
    n_unique = guard.num_allocations();
    std::vector<double> v;
    for (int i = 0; i < 3; ++i) v.push_back(i);  // capacities 1, 2, 4
    g_sink = v.data();
    n_vector = guard.num_allocations() - n_unique;
  }
  {
    CountAllocations guard;
    std::array<double, 64> a{};
    g_sink = a.data();
    n_none = guard.num_allocations();
  }
  EXPECT_EQ(n_unique, 1);
  EXPECT_EQ(n_vector, 3);
  EXPECT_EQ(n_none, 0);
  // Aligned and array forms are counted too.
  long long n_aligned = 0;
  {
    CountAllocations guard;
    struct alignas(64) Wide {
      double v[8];
    };
    auto w = std::make_unique<Wide>();
    auto arr = std::make_unique<double[]>(5);
    g_sink = w.get();
    g_sink = arr.get();
    n_aligned = guard.num_allocations();
  }
  EXPECT_EQ(n_aligned, 2);
}

/// A state in the middle of the paper scenario's range, inside every envelope.
HalfCarState TypicalState() { return {0.004, -0.05, 0.01, 0.08, 0.02, 0.6, -0.015, -0.4}; }

template <class C>
typename C::State TypicalControllerState(const C& controller) {
  typename C::State s = controller.InitialState();
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = 0.01 * static_cast<double>(i + 1);
  return s;
}

std::vector<ControllerKind> AllKinds() {
  std::vector<ControllerKind> kinds;
  for (const ControllerInfo& info : ControllerCatalogue()) kinds.push_back(info.kind);
  return kinds;
}

TEST(AllocationTest, ControllerComputeDoesNotAllocate) {
  const Scenario paper = BuiltinScenario("paper");
  const std::vector<ControllerKind> kinds = AllKinds();
  ASSERT_GE(kinds.size(), 5U);  // the paper's five, and any added since
  for (const ControllerKind kind : kinds) {
    ControllerConfig config = paper.controller;
    config.kind = kind;
    if (config.kind == ControllerKind::kPlugin) config.plugin.path = SUSPSIM_SKYHOOK_PLUGIN;
    const AnyController any = MakeController(config, paper.nominal);
    std::visit(
        [&](const auto& controller) {
          using C = std::decay_t<decltype(controller)>;
          const typename C::State s = TypicalControllerState(controller);
          typename C::State s_dot{};
          const Measurement y{1.25, TypicalState()};
          long long n = -1;
          ControlOutput out;
          {
            CountAllocations guard;
            out = controller.Compute(y, s, s_dot);
            n = guard.num_allocations();
          }
          EXPECT_EQ(n, 0) << ControllerName(kind);
          g_value = out.command.heave_N + out.command.pitch_Nm;
        },
        any);
  }
}

/// The closed loop exactly as the simulator composes it, over one std::array.
template <class C>
class TestClosedLoop {
 public:
  static constexpr std::size_t kN = kNumHalfCarStates + std::tuple_size_v<typename C::State>;
  using State = std::array<double, kN>;

  TestClosedLoop(const C& controller, const Scenario& scenario)
      : controller_(controller),
        truth_(scenario.truth),
        arms_(scenario.arms),
        road_(SineRoad{0.2, 2.0, 3.141592653589793}),
        faults_(scenario.faults) {
    faults_.front = {FaultWindow{5.5, 7.0, 0.8, 50.0}};  // both fault paths are exercised
  }

  void operator()(const State& xs, State& dx, double t) const noexcept {
    HalfCarState x;
    std::copy_n(xs.begin(), kNumHalfCarStates, x.begin());
    typename C::State cs{};
    typename C::State cs_dot{};
    std::copy(xs.begin() + kNumHalfCarStates, xs.end(), cs.begin());
    const RoadInput road = EvaluateRoad(road_, t);
    const ControlOutput control = controller_.Compute(Measurement{t, x}, cs, cs_dot);
    const VirtualForces faulted = ApplyVirtualFaults(faults_, t, control.command);
    const WheelForces wheels = ApplyPhysicalFaults(
        faults_, t, SplitForces(faulted, truth_.cg_to_front_axle_m, truth_.cg_to_rear_axle_m));
    const HalfCarState plant_dot = CalcDerivatives(truth_, arms_, x, road, wheels);
    std::copy(plant_dot.begin(), plant_dot.end(), dx.begin());
    std::copy(cs_dot.begin(), cs_dot.end(), dx.begin() + kNumHalfCarStates);
  }

  State InitialState() const {
    State xs{};
    const HalfCarState x = TypicalState();
    std::copy(x.begin(), x.end(), xs.begin());
    const typename C::State cs = TypicalControllerState(controller_);
    std::copy(cs.begin(), cs.end(), xs.begin() + kNumHalfCarStates);
    return xs;
  }

 private:
  const C& controller_;
  HalfCarParams truth_;
  MomentArms arms_;
  RoadProfile road_;
  FaultSchedule faults_;
};

TEST(AllocationTest, ClosedLoopStepDoesNotAllocate) {
  const Scenario paper = BuiltinScenario("paper");
  for (const ControllerKind kind : AllKinds()) {
    ControllerConfig config = paper.controller;
    config.kind = kind;
    if (config.kind == ControllerKind::kPlugin) config.plugin.path = SUSPSIM_SKYHOOK_PLUGIN;
    const AnyController any = MakeController(config, paper.nominal);
    std::visit(
        [&](const auto& controller) {
          using C = std::decay_t<decltype(controller)>;
          using Loop = TestClosedLoop<C>;
          using State = typename Loop::State;
          const Loop loop(controller, paper);
          // odeint takes the system by value and copies it at every stage: pass a reference
          // (the simulator does the same with a lambda capturing `this`), or the copies of the
          // fault schedule's vectors would be what allocates.
          const auto system = [&loop](const State& x, State& dxdt, double time) {
            loop(x, dxdt, time);
          };
          const double t = 6.0;  // inside the paper's virtual fault and the extra front fault
          const double dt = 1e-4;
          State x_rk4 = loop.InitialState();
          State x_dopri = x_rk4;
          State x_dense = x_rk4;
          State dx{};
          State x_out{};
          odeint::runge_kutta4<State> rk4;
          odeint::runge_kutta_dopri5<State> dopri;
          auto dense =
              odeint::make_dense_output(1e-12, 1e-9, 1e-3, odeint::runge_kutta_dopri5<State>());
          dense.initialize(x_dense, t, dt);
          long long n_rhs = -1;
          long long n_rk4 = -1;
          long long n_dopri = -1;
          long long n_dense = -1;
          {
            CountAllocations guard;
            loop(x_rk4, dx, t);
            n_rhs = guard.num_allocations();
          }
          {
            CountAllocations guard;
            rk4.do_step(system, x_rk4, t, dt);
            n_rk4 = guard.num_allocations();
          }
          {
            CountAllocations guard;
            dopri.do_step(system, x_dopri, t, dt);  // first call: also evaluates dx(t)
            dopri.do_step(system, x_dopri, t + dt, dt);
            n_dopri = guard.num_allocations();
          }
          {
            CountAllocations guard;
            dense.do_step(system);
            dense.calc_state(dense.current_time() - 0.5 * dense.current_time_step(), x_out);
            n_dense = guard.num_allocations();
          }
          const std::string name(ControllerName(kind));
          EXPECT_EQ(n_rhs, 0) << name << ": right-hand side";
          EXPECT_EQ(n_rk4, 0) << name << ": runge_kutta4::do_step";
          EXPECT_EQ(n_dopri, 0) << name << ": runge_kutta_dopri5::do_step";
          EXPECT_EQ(n_dense, 0) << name << ": dense-output dopri5 do_step + calc_state";
          // The steps did something (the state moved and stayed finite).
          EXPECT_NE(x_rk4, loop.InitialState()) << name;
          for (double v : x_dopri) EXPECT_TRUE(std::isfinite(v)) << name;
          g_value = x_out[0];
        },
        any);
  }
}

}  // namespace
}  // namespace suspsim
