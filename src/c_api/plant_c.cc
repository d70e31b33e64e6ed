// The true plant of a scenario behind plant_c.h: the same chain as the simulator's closed loop
// (src/simulation/simulator.cc) without the actuator lag: virtual faults (eq. 4), the split of eq.
// (42), saturation, physical faults, the half-car right-hand side.

#include "suspsim/plant_c.h"

#include <algorithm>
#include <cmath>

#include "c_api_error.h"
#include "suspsim/io/scenario_io.h"
#include "suspsim/scenario/scenario.h"

struct suspsim_plant {
  suspsim::Plant plant;
  suspsim::SimulationConfig simulation;
  suspsim::HalfCarState x0{};
};

namespace {

using suspsim::c_api::Fail;
using suspsim::c_api::Guard;

}  // namespace

extern "C" {

suspsim_status suspsim_plant_create_from_scenario(const char* name_or_file, suspsim_plant** out) {
  if (out == nullptr) return Fail(SUSPSIM_ERROR_NULL_ARGUMENT, "out: NULL");
  *out = nullptr;
  if (name_or_file == nullptr) return Fail(SUSPSIM_ERROR_NULL_ARGUMENT, "name_or_file: NULL");
  return Guard([&] {
    const suspsim::Scenario s = suspsim::ResolveScenario(name_or_file);
    suspsim::Validate(s);
    if (s.model != suspsim::VehicleModelKind::kHalf) {
      return Fail(SUSPSIM_ERROR_UNSUPPORTED,
                  "plant.model: the C interface serves the half car; allowed: \"half\"");
    }
    if (s.actuators.has_dynamics()) {
      return Fail(SUSPSIM_ERROR_UNSUPPORTED,
                  "actuators.bandwidth_Hz or actuators.natural_frequency_Hz > 0: the C plant has "
                  "no actuator dynamics; allowed: 0");
    }
    if (s.sensors.has_noise() || s.sensors.delay_s > 0.0 || s.sensors.has_quantisation()) {
      return Fail(SUSPSIM_ERROR_UNSUPPORTED,
                  "sensors: the C plant measures exactly; allowed: no noise, delay or resolution");
    }
    if (s.physics.changes_dynamics()) {
      return Fail(SUSPSIM_ERROR_UNSUPPORTED,
                  "plant.tire_contact or plant.end_stops: the C plant is the paper's linear one; "
                  "allowed: \"bilateral\" and \"none\"");
    }
    if (s.simulation.computation_delay_periods > 0) {
      return Fail(SUSPSIM_ERROR_UNSUPPORTED,
                  "simulation.computation_delay_periods > 0: the host loop owns the timing of "
                  "its commands; allowed: 0");
    }
    *out = new suspsim_plant{suspsim::BuildPlant(s), s.simulation, s.initial_state};
    return SUSPSIM_OK;
  });
}

void suspsim_plant_destroy(suspsim_plant* plant) { delete plant; }

suspsim_status suspsim_plant_get_timing(const suspsim_plant* plant, suspsim_plant_timing* out) {
  if (plant == nullptr) return Fail(SUSPSIM_ERROR_NULL_ARGUMENT, "plant: NULL");
  if (out == nullptr) return Fail(SUSPSIM_ERROR_NULL_ARGUMENT, "out: NULL");
  const suspsim::SimulationConfig& c = plant->simulation;
  *out = {c.duration_s, c.log_period_s, c.control_period_s, c.fixed_step_s};
  return SUSPSIM_OK;
}

suspsim_status suspsim_plant_initial_state(const suspsim_plant* plant,
                                           double x0[SUSPSIM_NUM_STATES]) {
  if (plant == nullptr) return Fail(SUSPSIM_ERROR_NULL_ARGUMENT, "plant: NULL");
  if (x0 == nullptr) return Fail(SUSPSIM_ERROR_NULL_ARGUMENT, "x0: NULL");
  std::copy(plant->x0.begin(), plant->x0.end(), x0);
  return SUSPSIM_OK;
}

suspsim_status suspsim_plant_derivatives(const suspsim_plant* plant, double t_s, double fault_t_s,
                                         const double x[SUSPSIM_NUM_STATES],
                                         const double wheel_forces_N[2],
                                         double dx_out[SUSPSIM_NUM_STATES]) {
  if (plant == nullptr) return Fail(SUSPSIM_ERROR_NULL_ARGUMENT, "plant: NULL");
  if (x == nullptr) return Fail(SUSPSIM_ERROR_NULL_ARGUMENT, "x: NULL");
  if (dx_out == nullptr) return Fail(SUSPSIM_ERROR_NULL_ARGUMENT, "dx_out: NULL");
  const suspsim::Plant& p = plant->plant;
  suspsim::HalfCarState xs;
  std::copy_n(x, SUSPSIM_NUM_STATES, xs.begin());
  suspsim::WheelForces applied{};
  if (wheel_forces_N != nullptr) {  // NULL: no actuator (passive), so no fault either
    const double c = p.truth.cg_to_front_axle_m;
    const double d = p.truth.cg_to_rear_axle_m;
    const suspsim::VirtualForces commanded =
        suspsim::CombineForces({wheel_forces_N[0], wheel_forces_N[1]}, c, d);
    const suspsim::VirtualForces faulted =
        suspsim::ApplyVirtualFaults(p.faults, fault_t_s, commanded);
    const suspsim::WheelForces split = suspsim::SplitForces(faulted, c, d);
    const suspsim::WheelForces saturated{suspsim::SaturateForce(p.actuators, split.front_N),
                                         suspsim::SaturateForce(p.actuators, split.rear_N)};
    applied = suspsim::ApplyPhysicalFaults(p.faults, fault_t_s, saturated);
  }
  const suspsim::RoadInput road = suspsim::EvaluateRoad(p.road, t_s);
  const suspsim::HalfCarState dx = suspsim::CalcDerivatives(p.truth, p.arms, xs, road, applied);
  if (!std::all_of(dx.begin(), dx.end(), [](double v) { return std::isfinite(v); })) {
    return Fail(SUSPSIM_ERROR_NON_FINITE, "plant: the derivative is NaN or infinite");
  }
  std::copy(dx.begin(), dx.end(), dx_out);
  return SUSPSIM_OK;
}

}  // extern "C"
