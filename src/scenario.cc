#include "suspsim/scenario.h"
#include "quoted.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "suspsim/field_list.h"
#include "suspsim/scenario_io.h"
#include "suspsim/validation_error.h"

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
  // the eta clamp and the gains of controllers the paper does not have carry no tag.
  const auto is_paper_controller = [](const std::string& key) {
    return key.starts_with("controller.backstepping.") || key.starts_with("controller.back_ppf.") ||
           key.starts_with("controller.afppf.");
  };
  for (const std::string& key : ScenarioNumericKeys(s)) {
    if (key.starts_with("simulation.") || key.starts_with("metrics.") || key == "sensors.seed" ||
        key.ends_with(".eta_clamp_fraction") ||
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

/// The spec BuildRoad synthesises: the true wheelbase, long enough for the run.
Iso8608Spec BuiltIso8608Spec(Iso8608Spec spec, double wheelbase_m, double duration_s) {
  spec.wheelbase_m = wheelbase_m;
  spec.length_m = std::max(spec.length_m, spec.speed_m_per_s * duration_s + wheelbase_m + 1.0);
  return spec;
}

/// The road as BuildRoad will build it, but without reading a measured road's file (the
/// loader reads it); the keys are those of the road table.
void ValidateRoad(const RoadConfig& road, const HalfCarParams& truth, double duration_s) {
  const double wheelbase_m = truth.cg_to_front_axle_m + truth.cg_to_rear_axle_m;
  if (const auto* sine = std::get_if<SineRoad>(&road)) {
    Validate(RoadProfile{*sine});
  } else if (const auto* bump = std::get_if<BumpRoad>(&road)) {
    BumpRoad built = *bump;
    built.wheelbase_m = wheelbase_m;
    Validate(RoadProfile{built});
  } else if (const auto* iso = std::get_if<Iso8608Spec>(&road)) {
    // checked before the extension, which would hide a bad length
    if (!(std::isfinite(iso->length_m) && iso->length_m > 0.0)) {
      throw ValidationError({.key = "length_m",
                             .value = fmt::format("{}", iso->length_m),
                             .problem = "is invalid; allowed: finite and > 0 (extended to cover "
                                        "the run when shorter)",
                             .form = ValidationError::Form::kClause});
    }
    Validate(BuiltIso8608Spec(*iso, wheelbase_m, duration_s));
  } else if (const auto* measured = std::get_if<MeasuredRoadConfig>(&road)) {
    ValidateMeasuredRoadParameters(measured->speed_m_per_s, wheelbase_m, measured->spacing_m);
  }
}

void ValidateInitialState(const HalfCarState& x) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) {
      throw ValidationError({.key = std::string(kStateKeys[i]),
                             .value = fmt::format("{}", x[i]),
                             .problem = "is invalid; allowed: finite",
                             .form = ValidationError::Form::kClause});
    }
  }
}

/// Keys under metrics.windows.
void ValidateWindows(const std::vector<TimeWindow>& windows) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < windows.size(); ++i) {
    const TimeWindow& w = windows[i];
    const std::string item = fmt::format("[{}]", i);
    if (w.name.empty()) {
      throw ValidationError(item + ".name", "", "empty name; allowed: a non-empty string");
    }
    if (!names.insert(w.name).second) {
      throw ValidationError(item + ".name", "",
                            fmt::format("{} names an earlier window too; allowed: a name used once",
                                        detail::Quoted(w.name)));
    }
    if (!(std::isfinite(w.start_s) && w.start_s >= 0.0)) {
      throw ValidationError({.key = item + ".start_s",
                             .value = fmt::format("{}", w.start_s),
                             .problem = "is invalid; allowed: finite and >= 0",
                             .form = ValidationError::Form::kClause});
    }
    if (!(std::isfinite(w.end_s) && w.end_s > w.start_s)) {
      throw ValidationError(
          {.key = item + ".end_s",
           .value = fmt::format("{}", w.end_s),
           .problem =
               fmt::format("is not after start_s = {}; allowed: finite and > start_s", w.start_s),
           .form = ValidationError::Form::kClause});
    }
  }
}

}  // namespace

std::vector<std::string_view> BuiltinScenarioNames() { return {"paper"}; }

Scenario BuiltinScenario(std::string_view name) {
  if (name == "paper") return MakePaperScenario();
  throw std::invalid_argument(fmt::format("unknown built-in scenario '{}': allowed are {}", name,
                                          fmt::join(BuiltinScenarioNames(), ", ")));
}

void Validate(const Scenario& s) {
  // Each part under its table in a scenario file (field_list.h), in the file's order.
  ValidateIn("plant.nominal", [&] { Validate(s.nominal); });
  ValidateIn("plant.truth", [&] { Validate(s.truth); });
  ValidateIn("road", [&] { ValidateRoad(s.road, s.truth, s.simulation.duration_s); });
  ValidateIn("faults", [&] { Validate(s.faults); });
  ValidateIn("controller", [&] { Validate(s.controller); });
  ValidateIn("actuators", [&] { Validate(s.actuators); });
  ValidateIn("sensors", [&] { Validate(s.sensors); });
  ValidateIn("simulation", [&] { Validate(s.simulation); });
  // The sensors against the control period: the parts are valid by now, so only these
  // cross-checks can throw, and their keys are already scenario paths.
  Validate(Plant{s.truth, s.arms, FlatRoad{}, s.faults, s.actuators, s.sensors}, s.simulation);
  ValidateIn("initial_state", [&] { ValidateInitialState(s.initial_state); });
  ValidateIn("envelope.heave", [&] { Validate(s.heave_envelope, ""); });
  ValidateIn("envelope.pitch", [&] { Validate(s.pitch_envelope, ""); });
  ValidateIn("metrics.windows", [&] { ValidateWindows(s.metric_windows); });
}

RoadProfile BuildRoad(const RoadConfig& road, const HalfCarParams& truth, double duration_s) {
  const double wheelbase = truth.cg_to_front_axle_m + truth.cg_to_rear_axle_m;
  struct Builder {
    double wheelbase;
    double duration_s;
    RoadProfile operator()(const FlatRoad& r) const { return r; }
    RoadProfile operator()(const SineRoad& r) const { return r; }
    RoadProfile operator()(BumpRoad r) const {
      r.wheelbase_m = wheelbase;
      return r;
    }
    RoadProfile operator()(const Iso8608Spec& spec) const {
      return MakeIso8608Road(BuiltIso8608Spec(spec, wheelbase, duration_s));
    }
    RoadProfile operator()(const MeasuredRoadConfig& m) const {
      return LoadMeasuredRoad(m.csv_path, m.speed_m_per_s, wheelbase, m.spacing_m);
    }
  };
  return std::visit(Builder{wheelbase, duration_s}, road);
}

Plant BuildPlant(const Scenario& s) {
  return Plant{s.truth,  s.arms,      BuildRoad(s.road, s.truth, s.simulation.duration_s),
               s.faults, s.actuators, s.sensors};
}

SimulationResult Simulate(const Scenario& s) {
  Validate(s);
  const AnyController controller = MakeController(s.controller, s.nominal);
  return Simulate(BuildPlant(s), controller, s.simulation, s.initial_state);
}

}  // namespace suspsim
