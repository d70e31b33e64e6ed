#include "suspsim/io/builtin_scenarios.h"

#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

#include <fmt/format.h>

#include "suspsim/base/units.h"
#include "suspsim/io/scenario_io.h"

namespace suspsim {
namespace {

/// docs/paper_scenario.md, value by value.
Scenario MakePaperScenario() {
  Scenario s;
  s.name = "paper";
  s.description =
      "Seed paper, section 4: sine road 0.2 m at 2 Hz, rear in anti-phase, 150 kg of "
      "passengers, +10 % springs, -10 % dampers, fault mu = 0.6 and bias 300 N / 100 N m "
      "on F_v / F_psi for 5 s <= t < 10 s";
  s.nominal = HalfCarParams{};  // Table 1
  s.truth = s.nominal;
  s.truth.sprung_mass_kg = 1350.0;         // + 150 kg passengers (assumed)
  s.truth.pitch_inertia_kg_m2 = 675.0;     // + 12.5 % like the mass (assumed)
  s.truth.spring_front_N_per_m = 16500.0;  // + 10 % (assumed)
  s.truth.spring_rear_N_per_m = 16500.0;
  s.truth.damper_front_Ns_per_m = 1350.0;  // - 10 % (assumed)
  s.truth.damper_rear_Ns_per_m = 1350.0;
  s.arms = MomentArms::kConstant;
  s.road = SineRoad{0.2, 2.0, kPi};
  s.faults.heave = {FaultWindow{5.0, 10.0, 0.6, 300.0}};
  s.faults.pitch = {FaultWindow{5.0, 10.0, 0.6, 100.0}};
  s.controller.kind = ControllerKind::kAfppf;
  s.simulation = SimulationConfig{};  // Dormand-Prince rtol 1e-9, atol 1e-12, 1 ms max step
  s.heave_envelope = PerformanceEnvelope{{0.058, 0.006, 1.2}, 0.98, 0.98, 0.999};
  s.pitch_envelope = PerformanceEnvelope{{kPi / 10.0, kPi / 100.0, 1.2}, 0.98, 0.98, 0.999};
  s.controller.backstepping_ppf.heave = s.heave_envelope;
  s.controller.backstepping_ppf.pitch = s.pitch_envelope;
  s.controller.afppf.heave = s.heave_envelope;
  s.controller.afppf.pitch = s.pitch_envelope;
  s.metric_windows = {
      {"0-15s", 0.0, 15.0}, {"2-15s", 2.0, 15.0}, {"5-10s", 5.0, 10.0}, {"5.5-10s", 5.5, 10.0}};
  // Provenance: the paper's own value unless docs/paper_scenario.md marks it assumed (ideal
  // actuators and sensors are the paper's). Solver settings, metric windows, the noise seed,
  // the eta clamp, the gains of controllers the paper does not have, and the options of a real
  // car the paper has not (end stops, validity limits, sensor resolution, the servo) carry no tag.
  const auto is_paper_controller = [](const std::string& key) {
    return key.starts_with("controller.backstepping.") || key.starts_with("controller.back_ppf.") ||
           key.starts_with("controller.afppf.");
  };
  for (const std::string& key : ScenarioNumericKeys(s)) {
    if (key.starts_with("simulation.") || key.starts_with("metrics.") || key == "sensors.seed" ||
        key.starts_with("plant.end_stop_") || key.starts_with("plant.validity_") ||
        key.starts_with("sensors.resolution.") || key.starts_with("sensors.vehicle.") ||
        key.starts_with("estimator.") || key == "actuators.natural_frequency_Hz" ||
        key == "actuators.damping_ratio" || key.ends_with(".eta_clamp_fraction") ||
        key.ends_with(".eta_knee_fraction") ||
        (key.starts_with("controller.") && !is_paper_controller(key))) {
      continue;
    }
    s.provenance[key] = key.starts_with("initial_state.") ? "assumed" : "paper";
  }
  for (const char* key :
       {"plant.nominal.stroke_limit_m", "plant.truth.stroke_limit_m", "plant.truth.sprung_mass_kg",
        "plant.truth.pitch_inertia_kg_m2", "plant.truth.spring_front_N_per_m",
        "plant.truth.spring_rear_N_per_m", "plant.truth.damper_front_Ns_per_m",
        "plant.truth.damper_rear_Ns_per_m", "faults.heave[0].bias", "faults.pitch[0].bias",
        "simulation.duration_s", "controller.afppf.heave.beta_lower",
        "controller.afppf.heave.beta_upper", "controller.afppf.pitch.beta_lower",
        "controller.afppf.pitch.beta_upper"}) {
    s.provenance[key] = "assumed";
  }
  return s;
}

}  // namespace

std::vector<std::string_view> BuiltinScenarioNames() { return {"paper"}; }

Scenario DeployedVariant(Scenario ideal) {
  Scenario s = std::move(ideal);
  s.name += "_deployed";
  s.description +=
      "; deployment chain: unilateral tires, end stops, 1 kHz control with one "
      "period of delay, 30 Hz +-6 kN 100 kN/s actuators, Kalman estimate from "
      "accelerometers and ride heights";
  s.physics.tire = TireContact::kUnilateral;
  s.physics.end_stops = EndStops::kProgressive;
  s.simulation.control_period_s = 1e-3;
  s.simulation.computation_delay_periods = 1;
  s.actuators.bandwidth_Hz = 30.0;
  s.actuators.max_force_N = 6000.0;
  s.actuators.max_rate_N_per_s = 1e5;
  s.sensors.feedback = Feedback::kEstimated;
  s.sensors.vehicle = VehicleSensorConfig{};
  s.sensors.vehicle.wheel_accelerometers = true;
  s.sensors.vehicle.noise_std = {0.05, 0.05, 5e-4, 5e-4, 0.5, 0.5};
  s.sensors.vehicle.resolution = {0.01, 0.01, 1e-4, 1e-4, 0.05, 0.05};
  s.estimator = EstimatorConfig{};
  // The filter's force error stands for what its model does not know: here a lag of 30 Hz
  // (about 300 N of a 5 kN force at the paper road's 2 Hz) and faults of tens of percent
  // (1.9 kN on the paper's case); at the default 100 N the filter explains a fault away.
  s.estimator.force_noise_std_N = 500.0;
  if (const auto* bump = std::get_if<BumpRoad>(&s.road)) {
    s.estimator.road_speed_m_per_s = bump->speed_m_per_s;
  } else if (const auto* iso = std::get_if<Iso8608Spec>(&s.road)) {
    s.estimator.road_speed_m_per_s = iso->speed_m_per_s;
  }
  for (const char* key :
       {"plant.end_stop_stiffness_N_per_m", "plant.end_stop_cubic_N_per_m3",
        "plant.end_stop_damping_Ns_per_m", "simulation.control_period_s", "actuators.bandwidth_Hz",
        "actuators.max_force_N", "actuators.max_rate_N_per_s", "estimator.road_roughness_m3",
        "estimator.road_speed_m_per_s", "estimator.road_cutoff_cycle_per_m",
        "estimator.road_velocity_cutoff_cycle_per_m", "estimator.force_noise_std_N"}) {
    s.provenance[key] = "assumed";
  }
  for (std::size_t i = 0; i < kNumVehicleChannels; ++i) {
    const std::string channel(kVehicleChannelKeys[i]);
    s.provenance["sensors.vehicle.noise_std." + channel] = "assumed";
    s.provenance["sensors.vehicle.resolution." + channel] = "assumed";
  }
  // afppf-ftc is designed for the actuators and the loop it is deployed with
  return WithFtcForItsChain(std::move(s));
}

Scenario WithFtcForItsChain(Scenario s) {
  s.controller.afppf_ftc =
      ForActuators(s.controller.afppf_ftc,
                   FtcChain{.actuator_bandwidth_Hz = s.actuators.bandwidth_Hz,
                            .actuator_max_force_N = s.actuators.max_force_N,
                            .control_period_s = s.simulation.control_period_s,
                            .computation_delay_periods = s.simulation.computation_delay_periods});
  return s;
}

Scenario BuiltinScenario(std::string_view name) {
  if (name == "paper") return MakePaperScenario();
  throw std::invalid_argument(fmt::format("unknown built-in scenario '{}': allowed are {}", name,
                                          fmt::join(BuiltinScenarioNames(), ", ")));
}

}  // namespace suspsim
