#include "suspsim/scenario/scenario.h"
#include "base/quoted.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "suspsim/base/validation_error.h"
#include "suspsim/scenario/field_list.h"

namespace suspsim {
namespace {

/// The spec BuildRoad synthesises: the true wheelbase, long enough for the run.
Iso8608Spec BuiltIso8608Spec(Iso8608Spec spec, double wheelbase_m, double duration_s) {
  spec.wheelbase_m = wheelbase_m;
  spec.length_m = std::max(spec.length_m, spec.speed_m_per_s * duration_s + wheelbase_m + 1.0);
  return spec;
}

/// The road as BuildRoad will build it, but without reading a measured road's file (the
/// loader reads it); the keys are those of the road table.
void ValidateRoad(const RoadConfig& road, double wheelbase_m, double duration_s) {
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

template <std::size_t N>
void ValidateInitialState(const std::array<double, N>& x,
                          const std::array<std::string_view, N>& names) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) {
      throw ValidationError({.key = std::string(names[i]),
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

/// The key of a road of two tracks that was set (for the models that have one track).
std::string_view TwoTrackKey(const RoadTracks& t) {
  return t.coherence != TrackCoherence::kIdentical ? "road.coherence" : "road.track_width_m";
}

/// The full car's road.coherence and road.track_width_m.
void ValidateTracks(const Scenario& s) {
  const RoadTracks& t = s.road_tracks;
  if (!(std::isfinite(t.track_width_m) && t.track_width_m >= 0.0)) {
    throw ValidationError({.key = "road.track_width_m",
                           .value = fmt::format("{}", t.track_width_m),
                           .problem = "is invalid; allowed: finite and >= 0 (0: the true front "
                                      "track width)",
                           .form = ValidationError::Form::kClause});
  }
  if (t.coherence == TrackCoherence::kIdentical && t.track_width_m != 0.0) {
    throw ValidationError({.key = "road.track_width_m",
                           .value = fmt::format("{}", t.track_width_m),
                           .problem = "has no effect on identical tracks; allowed: 0 unless "
                                      "road.coherence is \"independent\" or \"isotropic\"",
                           .form = ValidationError::Form::kClause});
  }
  if (t.coherence != TrackCoherence::kIdentical && !std::holds_alternative<Iso8608Spec>(s.road)) {
    throw ValidationError("road.coherence", "",
                          "a coherence between two synthesised tracks needs road.type = "
                          "\"iso8608\"; allowed: \"identical\" for this road (a measured "
                          "road's second track is its file's third column)");
  }
}

/// What the quarter and the full car do not have yet (the half car has all of it), refused by
/// name so that a file never runs with a part silently ignored.
void ValidateOtherModelParts(const Scenario& s) {
  const std::string_view model = ModelName(s.model);
  const auto refuse = [&](std::string key, std::string_view what) {
    throw ValidationError(
        std::move(key), "",
        fmt::format("{} is not available for plant.model = {} yet; allowed: {}", what,
                    detail::Quoted(model), "the half car's (plant.model = \"half\")"));
  };
  if (!IsAvailableFor(s.model, s.controller.kind)) {
    throw ValidationError(
        "controller.kind", "",
        fmt::format("{} is not available for plant.model = {} yet; allowed: {}",
                    detail::Quoted(ControllerName(s.controller.kind)), detail::Quoted(model),
                    "passive, backstepping, back-ppf, afppf-printed, afppf, afppf-ftc, skyhook, "
                    "groundhook, hybrid"));
  }
  if (s.controller.kind == ControllerKind::kAfppfFtc &&
      s.controller.afppf_ftc.actuator_bandwidth_Hz > 0.0) {
    refuse("controller.afppf_ftc.actuator_bandwidth_Hz",
           "afppf-ftc's deployed design (it models the half car's two actuators)");
  }
  if (s.model != VehicleModelKind::kFull) {
    // set by a program only: not keys of these models' files
    if (!s.corner_faults.empty()) refuse("faults.front_left", "a fault of one corner");
    if (s.road_sides != RoadSides::kBoth) refuse("road.sides", "a road on one side");
    if (!(s.road_tracks == RoadTracks{})) {
      refuse(std::string(TwoTrackKey(s.road_tracks)), "a road of two tracks");
    }
  } else {
    ValidateTracks(s);
  }
  if (s.model == VehicleModelKind::kQuarter) {
    // one actuator: the heave channel is the actuator
    if (!s.faults.pitch.empty()) refuse("faults.pitch", "a pitch channel");
    // set by a program only (`suspsim run --arms`): the quarter car has no pitch or roll arm
    if (s.arms != MomentArms::kConstant) {
      throw ValidationError("plant.arms", "exact",
                            "the quarter car has no pitch or roll arm; allowed: constant");
    }
    if (!s.faults.front.empty()) refuse("faults.front", "a front actuator (use faults.heave)");
    if (!s.faults.rear.empty()) refuse("faults.rear", "a rear actuator (use faults.heave)");
  }
  if (s.actuators.has_servo()) {
    refuse("actuators.natural_frequency_Hz", "the second-order servo");
  }
  // set by a program only: the files of these models have no state noise or the half car's
  // production sensors (theirs are quarter.sensors and full.sensors)
  if (s.sensors.has_noise() || s.sensors.has_quantisation()) {
    refuse("sensors.noise_std", "noise and resolution on the measured state");
  }
  if (!(s.sensors.vehicle == VehicleSensorConfig{})) {
    refuse("sensors.vehicle", "the half car's production sensors");
  }
}

}  // namespace

std::string_view ModelName(VehicleModelKind model) noexcept {
  switch (model) {
    case VehicleModelKind::kQuarter: return "quarter";
    case VehicleModelKind::kFull: return "full";
    case VehicleModelKind::kHalf: break;
  }
  return "half";
}

bool IsAvailableFor(VehicleModelKind model, ControllerKind kind) noexcept {
  if (model == VehicleModelKind::kHalf) return true;
  switch (kind) {
    case ControllerKind::kPassive:
    case ControllerKind::kBackstepping:
    case ControllerKind::kBacksteppingPpf:
    case ControllerKind::kAfppfPrinted:
    case ControllerKind::kAfppf:
    case ControllerKind::kAfppfFtc:
    case ControllerKind::kSkyhook:
    case ControllerKind::kGroundhook:
    case ControllerKind::kHybrid: return true;
    default: return false;
  }
}

bool HasFaults(const Scenario& s) noexcept { return !s.faults.empty() || !s.corner_faults.empty(); }

void RemoveFaults(Scenario& s) noexcept {
  s.faults = FaultSchedule{};
  s.corner_faults = CornerFaults{};
}

double WheelbaseOf(const Scenario& s) noexcept {
  if (s.model == VehicleModelKind::kFull) {
    return s.full.truth.cg_to_front_axle_m + s.full.truth.cg_to_rear_axle_m;
  }
  // the quarter car drives on the front track only; the rear's delay is that of the half car
  return s.truth.cg_to_front_axle_m + s.truth.cg_to_rear_axle_m;
}

void Validate(const Scenario& s) {
  // Each part under its table in a scenario file (field_list.h), in the file's order.
  const bool half = s.model == VehicleModelKind::kHalf;
  if (s.model == VehicleModelKind::kQuarter) {
    ValidateIn("plant.nominal", [&] { Validate(s.quarter.nominal); });
    ValidateIn("plant.truth", [&] { Validate(s.quarter.truth); });
  } else if (s.model == VehicleModelKind::kFull) {
    ValidateIn("plant.nominal", [&] { Validate(s.full.nominal); });
    ValidateIn("plant.truth", [&] { Validate(s.full.truth); });
  } else {
    ValidateIn("plant.nominal", [&] { Validate(s.nominal); });
    ValidateIn("plant.truth", [&] { Validate(s.truth); });
  }
  ValidateIn("plant", [&] { Validate(s.physics); });
  ValidateIn("road", [&] { ValidateRoad(s.road, WheelbaseOf(s), s.simulation.duration_s); });
  ValidateIn("faults", [&] {
    Validate(s.faults);
    Validate(s.corner_faults, kCornerKeys);
  });
  ValidateIn("controller", [&] { Validate(s.controller); });
  ValidateIn("actuators", [&] { Validate(s.actuators); });
  ValidateIn("sensors", [&] {
    Validate(s.sensors);
    if (s.model == VehicleModelKind::kQuarter) Validate(s.quarter.sensors);
    if (s.model == VehicleModelKind::kFull) Validate(s.full.sensors);
  });
  ValidateIn("estimator", [&] { Validate(s.estimator); });
  ValidateIn("simulation", [&] { Validate(s.simulation); });
  // The sensors against the control period: the parts are valid by now, so only these
  // cross-checks can throw, and their keys are already scenario paths. (The half car's
  // parameters stand in for the other models': only the sensors' checks read them.)
  Validate(
      Plant{s.truth, s.arms, s.physics, FlatRoad{}, s.faults, s.actuators, s.sensors, s.estimator},
      s.simulation);
  if (half) {
    // set by a program only: not keys of the half car's files
    if (!s.corner_faults.empty()) {
      throw ValidationError("faults.front_left", "",
                            "a fault of one corner is the full car's; allowed: plant.model = "
                            "\"full\"");
    }
    if (s.road_sides != RoadSides::kBoth) {
      throw ValidationError("road.sides", "",
                            "a road on one side is the full car's; allowed: plant.model = "
                            "\"full\"");
    }
    if (!(s.road_tracks == RoadTracks{})) {
      throw ValidationError(std::string(TwoTrackKey(s.road_tracks)), "",
                            "a road of two tracks is the full car's; allowed: plant.model = "
                            "\"full\"");
    }
  } else {
    ValidateOtherModelParts(s);
  }
  ValidateIn("initial_state", [&] {
    if (s.model == VehicleModelKind::kQuarter) {
      ValidateInitialState(s.quarter.initial_state, QuarterCar::kStateNames);
    } else if (s.model == VehicleModelKind::kFull) {
      ValidateInitialState(s.full.initial_state, FullCar::kStateNames);
    } else {
      ValidateInitialState(s.initial_state, kStateKeys);
    }
  });
  ValidateIn("envelope.heave", [&] { Validate(s.heave_envelope, ""); });
  ValidateIn("envelope.pitch", [&] { Validate(s.pitch_envelope, ""); });
  ValidateIn("metrics.windows", [&] { ValidateWindows(s.metric_windows); });
}

RoadProfile BuildRoad(const RoadConfig& road, const HalfCarParams& truth, double duration_s) {
  return BuildRoad(road, truth.cg_to_front_axle_m + truth.cg_to_rear_axle_m, duration_s);
}

RoadProfile BuildRoad(const RoadConfig& road, double wheelbase, double duration_s) {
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
      return MakeIso8608Profile(BuiltIso8608Spec(spec, wheelbase, duration_s));
    }
    RoadProfile operator()(const MeasuredRoadConfig& m) const {
      return LoadMeasuredRoad(m.csv_path, m.speed_m_per_s, wheelbase, m.spacing_m);
    }
  };
  return std::visit(Builder{wheelbase, duration_s}, road);
}

TrackProfiles BuildTracks(const Scenario& s) {
  const double wheelbase = WheelbaseOf(s);
  const double duration_s = s.simulation.duration_s;
  // one track for the cars of one track per axle (a measured file's third column is refused)
  if (s.model != VehicleModelKind::kFull) {
    return {.left = BuildRoad(s.road, wheelbase, duration_s), .right = std::nullopt};
  }
  if (const auto* m = std::get_if<MeasuredRoadConfig>(&s.road)) {
    MeasuredTracks tracks =
        LoadMeasuredTracks(m->csv_path, m->speed_m_per_s, wheelbase, m->spacing_m);
    TrackProfiles out{.left = std::move(tracks.left), .right = std::nullopt};
    if (tracks.right) out.right = std::move(*tracks.right);
    return out;
  }
  const auto* iso = std::get_if<Iso8608Spec>(&s.road);
  if (iso == nullptr || s.road_tracks.coherence == TrackCoherence::kIdentical) {
    return {.left = BuildRoad(s.road, wheelbase, duration_s), .right = std::nullopt};
  }
  const Iso8608Spec spec = BuiltIso8608Spec(*iso, wheelbase, duration_s);
  CosineSum left = MakeIso8608Cosines(spec);
  const double width =
      s.road_tracks.track_width_m > 0.0 ? s.road_tracks.track_width_m : s.full.truth.track_front_m;
  CosineSum right = MakeRightTrackCosines(spec, left, s.road_tracks.coherence, width);
  return {.left = MakeIso8608Profile(spec, std::move(left)),
          .right = MakeIso8608Profile(spec, std::move(right))};
}

Plant BuildPlant(const Scenario& s) {
  return Plant{
      s.truth,  s.arms,      s.physics, BuildRoad(s.road, s.truth, s.simulation.duration_s),
      s.faults, s.actuators, s.sensors, s.estimator};
}

SimulationResult Simulate(const Scenario& s) {
  Validate(s);
  const AnyController controller = MakeController(s.controller, s.nominal);
  return Simulate(BuildPlant(s), controller, s.simulation, s.initial_state);
}

}  // namespace suspsim
