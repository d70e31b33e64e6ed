#pragma once
/// @file field_list.h
/// The one field list per configuration type (one list per type drives load, save, dump and key
/// enumeration, so they cannot disagree; the idea of Drake's `Serialize`): each
/// `VisitFields(obj, v)` names every field of `obj` once, with its file key (the field name, so
/// the key carries the unit), and hands it to a visitor. The same lists drive loading
/// (src/io/scenario_io.cc, toml++), saving and `suspsim dump`, and key enumeration (provenance).
/// The file layout they describe is docs/scenario_format.md.
///
/// A visitor `v` provides, for a key `k` of the table it stands for:
///   v.Number(k, double&[, need])               a float (an integer is accepted on loading)
///   v.Integer(k, int& or std::uint64_t&)       an integer
///   v.Text(k, std::string&, need)              a string
///   v.Path(k, std::filesystem::path&, need)    a path (relative ones: to the file's folder)
///   v.Choice(k, T&, std::span<const NamedValue<T>>[, need])  an enum spelled by name
///   v.Table(k, obj)  or  v.Table(k, callable(sub_visitor&))  a sub-table
///   v.TableArray(k, std::vector<T>&)           an array of tables
///   v.NamedArray(k, std::array<double, N>&, names)   a table of N numbers (or an array)
///   v.NumberMap(k, std::vector<PluginParam>&)  a table of numbers under any names
///   v.Variant(k, std::variant<...>&, names, need)    tag key k selects the alternative, whose
///                                                    fields follow in the same table
/// and a `static constexpr bool kLoading` (true only for the loader, for the one default that
/// depends on another value: plant.truth defaults to plant.nominal).

#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "suspsim/scenario/scenario.h"

namespace suspsim {

/// Whether a key must appear in a file. Every key is optional (missing keys keep their
/// documented default) except name, road.type, road.csv_path of a measured road,
/// controller.kind, and start_s, end_s (and a window's name) of each fault or metric window.
enum class FieldNeed { kOptional, kRequired };

/// One spelling of an enumerated value.
template <class T>
struct NamedValue {
  T value;
  std::string_view name;
};

inline constexpr std::array<NamedValue<MomentArms>, 2> kMomentArmsNames{{
    {MomentArms::kConstant, "constant"},
    {MomentArms::kExactCos, "exact"},
}};

inline constexpr std::array<NamedValue<IntegratorKind>, 2> kIntegratorNames{{
    {IntegratorKind::kDormandPrince45, "dopri5"},
    {IntegratorKind::kRungeKutta4, "rk4"},
}};

/// Must match ControllerCatalogue() (checked by a unit test).
inline constexpr std::array<NamedValue<ControllerKind>, 11> kControllerKindNames{{
    {ControllerKind::kPassive, "passive"},
    {ControllerKind::kBackstepping, "backstepping"},
    {ControllerKind::kBacksteppingPpf, "back-ppf"},
    {ControllerKind::kAfppfPrinted, "afppf-printed"},
    {ControllerKind::kAfppf, "afppf"},
    {ControllerKind::kAfppfFtc, "afppf-ftc"},
    {ControllerKind::kSkyhook, "skyhook"},
    {ControllerKind::kGroundhook, "groundhook"},
    {ControllerKind::kHybrid, "hybrid"},
    {ControllerKind::kLqr, "lqr"},
    {ControllerKind::kPlugin, "plugin"},
}};

inline constexpr std::array<NamedValue<char>, 8> kIso8608ClassNames{{
    {'A', "A"},
    {'B', "B"},
    {'C', "C"},
    {'D', "D"},
    {'E', "E"},
    {'F', "F"},
    {'G', "G"},
    {'H', "H"},
}};

inline constexpr std::array<NamedValue<TireContact>, 2> kTireContactNames{{
    {TireContact::kBilateral, "bilateral"},
    {TireContact::kUnilateral, "unilateral"},
}};

inline constexpr std::array<NamedValue<Feedback>, 2> kFeedbackNames{{
    {Feedback::kState, "state"},
    {Feedback::kEstimated, "estimated"},
}};

inline constexpr std::array<NamedValue<bool>, 2> kOnOffNames{{
    {false, "off"},
    {true, "on"},
}};

inline constexpr std::array<NamedValue<EndStops>, 2> kEndStopNames{{
    {EndStops::kNone, "none"},
    {EndStops::kProgressive, "progressive"},
}};

inline constexpr std::array<NamedValue<VehicleModelKind>, 3> kVehicleModelNames{{
    {VehicleModelKind::kQuarter, "quarter"},
    {VehicleModelKind::kHalf, "half"},
    {VehicleModelKind::kFull, "full"},
}};

inline constexpr std::array<NamedValue<RoadSides>, 3> kRoadSidesNames{{
    {RoadSides::kBoth, "both"},
    {RoadSides::kLeft, "left"},
    {RoadSides::kRight, "right"},
}};

inline constexpr std::array<NamedValue<TrackCoherence>, 3> kTrackCoherenceNames{{
    {TrackCoherence::kIdentical, "identical"},
    {TrackCoherence::kIndependent, "independent"},
    {TrackCoherence::kIsotropic, "isotropic"},
}};

/// Whether a visitor writes a file (the saver), which leaves out `plant.model` for the half car
/// so that a half car's file reads as it did before the key existed.
template <class V>
inline constexpr bool kWritesFile = requires {
  V::kWritesFile;
};

/// `road.type`, indexed like the alternatives of RoadConfig.
inline constexpr std::array<std::string_view, 5> kRoadTypeNames{"flat", "sine", "bump", "iso8608",
                                                                "measured"};

/// Provenance tags a value may carry.
inline constexpr std::array<std::string_view, 3> kProvenanceSources{"paper", "assumed", "measured"};

/// Flattened into the `plant` table beside `arms`.
template <class V>
void VisitFields(PlantPhysics& p, V& v) {
  v.Choice("tire_contact", p.tire, std::span<const NamedValue<TireContact>>(kTireContactNames));
  v.Choice("end_stops", p.end_stops, std::span<const NamedValue<EndStops>>(kEndStopNames));
  v.Number("end_stop_stiffness_N_per_m", p.end_stop_stiffness_N_per_m);
  v.Number("end_stop_cubic_N_per_m3", p.end_stop_cubic_N_per_m3);
  v.Number("end_stop_damping_Ns_per_m", p.end_stop_damping_Ns_per_m);
  v.Number("validity_deflection_factor", p.validity_deflection_factor);
  v.Number("validity_force_N", p.validity_force_N);
}

template <class V>
void VisitFields(HalfCarParams& p, V& v) {
  v.Number("sprung_mass_kg", p.sprung_mass_kg);
  v.Number("pitch_inertia_kg_m2", p.pitch_inertia_kg_m2);
  v.Number("unsprung_mass_front_kg", p.unsprung_mass_front_kg);
  v.Number("unsprung_mass_rear_kg", p.unsprung_mass_rear_kg);
  v.Number("spring_front_N_per_m", p.spring_front_N_per_m);
  v.Number("spring_rear_N_per_m", p.spring_rear_N_per_m);
  v.Number("damper_front_Ns_per_m", p.damper_front_Ns_per_m);
  v.Number("damper_rear_Ns_per_m", p.damper_rear_Ns_per_m);
  v.Number("tire_stiffness_front_N_per_m", p.tire_stiffness_front_N_per_m);
  v.Number("tire_stiffness_rear_N_per_m", p.tire_stiffness_rear_N_per_m);
  v.Number("tire_damping_front_Ns_per_m", p.tire_damping_front_Ns_per_m);
  v.Number("tire_damping_rear_Ns_per_m", p.tire_damping_rear_Ns_per_m);
  v.Number("cg_to_front_axle_m", p.cg_to_front_axle_m);
  v.Number("cg_to_rear_axle_m", p.cg_to_rear_axle_m);
  v.Number("stroke_limit_m", p.stroke_limit_m);
  v.Number("gravity_m_per_s2", p.gravity_m_per_s2);
}

template <class V>
void VisitFields(QuarterCarParams& p, V& v) {
  v.Number("sprung_mass_kg", p.sprung_mass_kg);
  v.Number("unsprung_mass_kg", p.unsprung_mass_kg);
  v.Number("spring_N_per_m", p.spring_N_per_m);
  v.Number("damper_Ns_per_m", p.damper_Ns_per_m);
  v.Number("tire_stiffness_N_per_m", p.tire_stiffness_N_per_m);
  v.Number("tire_damping_Ns_per_m", p.tire_damping_Ns_per_m);
  v.Number("stroke_limit_m", p.stroke_limit_m);
  v.Number("gravity_m_per_s2", p.gravity_m_per_s2);
}

/// Per-corner values are tables {front_left, front_right, rear_left, rear_right} (or arrays of
/// four numbers in that order).
template <class V>
void VisitFields(FullCarParams& p, V& v) {
  const auto corners = std::span<const std::string_view>(kCornerKeys);
  v.Number("sprung_mass_kg", p.sprung_mass_kg);
  v.Number("pitch_inertia_kg_m2", p.pitch_inertia_kg_m2);
  v.Number("roll_inertia_kg_m2", p.roll_inertia_kg_m2);
  v.Number("cg_to_front_axle_m", p.cg_to_front_axle_m);
  v.Number("cg_to_rear_axle_m", p.cg_to_rear_axle_m);
  v.Number("track_front_m", p.track_front_m);
  v.Number("track_rear_m", p.track_rear_m);
  v.NamedArray("unsprung_mass_kg", p.unsprung_mass_kg, corners);
  v.NamedArray("spring_N_per_m", p.spring_N_per_m, corners);
  v.NamedArray("damper_Ns_per_m", p.damper_Ns_per_m, corners);
  v.NamedArray("tire_stiffness_N_per_m", p.tire_stiffness_N_per_m, corners);
  v.NamedArray("tire_damping_Ns_per_m", p.tire_damping_Ns_per_m, corners);
  v.Number("anti_roll_front_N_per_m", p.anti_roll_front_N_per_m);
  v.Number("anti_roll_rear_N_per_m", p.anti_roll_rear_N_per_m);
  v.Number("stroke_limit_m", p.stroke_limit_m);
  v.Number("gravity_m_per_s2", p.gravity_m_per_s2);
}

/// The `nominal` and `truth` tables of the quarter or full car (truth defaults to nominal, as
/// for the half car).
template <class Model, class V>
void VisitSetup(VehicleSetup<Model>& setup, V& plant) {
  plant.Table("nominal", setup.nominal);
  if constexpr (std::remove_reference_t<decltype(plant)>::kLoading) setup.truth = setup.nominal;
  plant.Table("truth", setup.truth);
}

// ---- road (the wheelbase of bump and ISO 8608 roads is c + d of the true plant: no key) ----

template <class V>
void VisitFields(FlatRoad&, V&) {}

template <class V>
void VisitFields(SineRoad& r, V& v) {
  v.Number("amplitude_m", r.amplitude_m);
  v.Number("frequency_Hz", r.frequency_Hz);
  v.Number("rear_phase_rad", r.rear_phase_rad);
}

template <class V>
void VisitFields(BumpRoad& r, V& v) {
  v.Number("height_m", r.height_m);
  v.Number("length_m", r.length_m);
  v.Number("speed_m_per_s", r.speed_m_per_s);
  v.Number("start_s", r.start_s);
}

template <class V>
void VisitFields(Iso8608Spec& r, V& v) {
  v.Choice("class", r.road_class, std::span<const NamedValue<char>>(kIso8608ClassNames));
  v.Number("speed_m_per_s", r.speed_m_per_s);
  v.Integer("seed", r.seed);
  v.Number("length_m", r.length_m);
  v.Number("n_min_cycle_per_m", r.n_min_cycle_per_m);
  v.Number("n_max_cycle_per_m", r.n_max_cycle_per_m);
  v.Integer("num_components", r.num_components);
  v.Number("spacing_m", r.spacing_m);
}

template <class V>
void VisitFields(MeasuredRoadConfig& r, V& v) {
  v.Path("csv_path", r.csv_path, FieldNeed::kRequired);
  v.Number("speed_m_per_s", r.speed_m_per_s);
  v.Number("spacing_m", r.spacing_m);
}

// ---- faults -----------------------------------------------------------------------------

template <class V>
void VisitFields(FaultWindow& w, V& v) {
  v.Number("start_s", w.start_s, FieldNeed::kRequired);
  v.Number("end_s", w.end_s, FieldNeed::kRequired);
  v.Number("effectiveness", w.effectiveness);
  v.Number("bias", w.bias);
}

template <class V>
void VisitFields(FaultSchedule& f, V& v) {
  v.TableArray("heave", f.heave);
  v.TableArray("pitch", f.pitch);
  v.TableArray("front", f.front);
  v.TableArray("rear", f.rear);
}

// ---- actuators and sensors (all off by default and in the paper) ----------------------

template <class V>
void VisitFields(ActuatorConfig& a, V& v) {
  v.Number("bandwidth_Hz", a.bandwidth_Hz);
  v.Number("max_force_N", a.max_force_N);
  v.Number("max_rate_N_per_s", a.max_rate_N_per_s);
  v.Number("natural_frequency_Hz", a.natural_frequency_Hz);
  v.Number("damping_ratio", a.damping_ratio);
}

template <class V>
void VisitFields(SensorConfig& s, V& v) {
  v.NamedArray("noise_std", s.noise_std, std::span<const std::string_view>(kStateKeys));
  v.Integer("seed", s.seed);
  v.Number("delay_s", s.delay_s);
  v.NamedArray("resolution", s.resolution, std::span<const std::string_view>(kStateKeys));
  v.Choice("feedback", s.feedback, std::span<const NamedValue<Feedback>>(kFeedbackNames));
  v.Table("vehicle", s.vehicle);
}

/// The production sensors of every model, their channels named for its corners.
template <int Corners, class V>
void VisitFields(CornerSensorConfig<Corners>& s, V& v) {
  v.Choice("wheel_accelerometers", s.wheel_accelerometers,
           std::span<const NamedValue<bool>>(kOnOffNames));
  const std::span<const std::string_view> channels = CornerChannelKeys<Corners>();
  v.NamedArray("noise_std", s.noise_std, channels);
  v.NamedArray("bias", s.bias, channels);
  v.NamedArray("resolution", s.resolution, channels);
}

template <class V>
void VisitFields(EstimatorConfig& e, V& v) {
  v.Number("road_roughness_m3", e.road_roughness_m3);
  v.Number("road_speed_m_per_s", e.road_speed_m_per_s);
  v.Number("road_cutoff_cycle_per_m", e.road_cutoff_cycle_per_m);
  v.Number("road_velocity_cutoff_cycle_per_m", e.road_velocity_cutoff_cycle_per_m);
  v.Number("force_noise_std_N", e.force_noise_std_N);
}

// ---- controllers ------------------------------------------------------------------------

/// Flattened: delta_0, delta_inf (m for heave, rad for pitch) and rate_per_s of the
/// performance function sit beside the betas.
template <class V>
void VisitFields(PerformanceEnvelope& e, V& v) {
  v.Number("delta_0", e.delta.delta_0);
  v.Number("delta_inf", e.delta.delta_inf);
  v.Number("rate_per_s", e.delta.rate_per_s);
  v.Number("beta_lower", e.beta_lower);
  v.Number("beta_upper", e.beta_upper);
  v.Number("eta_clamp_fraction", e.eta_clamp_fraction);
  v.Number("eta_knee_fraction", e.eta_knee_fraction);
}

template <class V>
void VisitFields(BacksteppingGains& g, V& v) {
  v.Number("k1_per_s", g.k1_per_s);
  v.Number("k2_per_s", g.k2_per_s);
}

template <class V>
void VisitFields(BacksteppingPpfGains& g, V& v) {
  v.Number("k1_per_s", g.k1_per_s);
  v.Number("k2_per_s", g.k2_per_s);
  v.Table("heave", g.heave);
  v.Table("pitch", g.pitch);
}

template <class V>
void VisitFields(AdaptiveFuzzyPpfGains& g, V& v) {
  v.Number("k1", g.k1);
  v.Number("k2", g.k2);
  v.Number("kappa1_per_s", g.kappa1_per_s);
  v.Number("kappa2_per_s", g.kappa2_per_s);
  v.Number("zeta_v", g.zeta_v);
  v.Number("rho_v", g.rho_v);
  v.Number("zeta_psi", g.zeta_psi);
  v.Number("rho_psi", g.rho_psi);
  v.Table("heave", g.heave);
  v.Table("pitch", g.pitch);
}

template <class V>
void VisitFields(AfppfFtcGains& g, V& v) {
  v.Number("k1_per_s", g.k1_per_s);
  v.Number("k2_per_s", g.k2_per_s);
  v.Number("barrier_rate_heave_per_s", g.barrier_rate_heave_per_s);
  v.Number("barrier_rate_pitch_per_s", g.barrier_rate_pitch_per_s);
  v.Number("observer_bandwidth_per_s", g.observer_bandwidth_per_s);
  v.Number("fuzzy_rate_heave_per_s2", g.fuzzy_rate_heave_per_s2);
  v.Number("fuzzy_rate_pitch_per_s2", g.fuzzy_rate_pitch_per_s2);
  v.Number("fuzzy_leakage_per_s", g.fuzzy_leakage_per_s);
  v.Number("fuzzy_rate_scale_per_s", g.fuzzy_rate_scale_per_s);
  v.Number("mu_rate_heave", g.mu_rate_heave);
  v.Number("mu_rate_pitch", g.mu_rate_pitch);
  v.Number("bias_rate_heave", g.bias_rate_heave);
  v.Number("bias_rate_pitch", g.bias_rate_pitch);
  v.Number("mu_min", g.mu_min);
  v.Number("actuator_bandwidth_Hz", g.actuator_bandwidth_Hz);
  v.Number("actuator_max_force_N", g.actuator_max_force_N);
  v.Number("command_lead_s", g.command_lead_s);
  v.Number("lead_filter_per_s", g.lead_filter_per_s);
  v.Number("position_filter_per_s", g.position_filter_per_s);
  v.Number("auxiliary_gain", g.auxiliary_gain);
  v.Table("heave", g.heave);
  v.Table("pitch", g.pitch);
}

template <class V>
void VisitFields(SkyhookGains& g, V& v) {
  v.Number("front_Ns_per_m", g.front_Ns_per_m);
  v.Number("rear_Ns_per_m", g.rear_Ns_per_m);
}

template <class V>
void VisitFields(GroundhookGains& g, V& v) {
  v.Number("front_Ns_per_m", g.front_Ns_per_m);
  v.Number("rear_Ns_per_m", g.rear_Ns_per_m);
}

template <class V>
void VisitFields(HybridHookGains& g, V& v) {
  v.Number("front_Ns_per_m", g.front_Ns_per_m);
  v.Number("rear_Ns_per_m", g.rear_Ns_per_m);
  v.Number("alpha", g.alpha);
}

template <class V>
void VisitFields(LqrWeights& w, V& v) {
  v.Number("heave_accel_weight", w.heave_accel_weight);
  v.Number("pitch_accel_weight_m2", w.pitch_accel_weight_m2);
  v.Number("deflection_front_weight_per_s4", w.deflection_front_weight_per_s4);
  v.Number("deflection_rear_weight_per_s4", w.deflection_rear_weight_per_s4);
  v.Number("tire_deflection_front_weight_per_s4", w.tire_deflection_front_weight_per_s4);
  v.Number("tire_deflection_rear_weight_per_s4", w.tire_deflection_rear_weight_per_s4);
  v.Number("force_weight_per_kg2", w.force_weight_per_kg2);
}

/// The parameters are free names: NumberMap reads every key of the table as a number.
template <class V>
void VisitFields(PluginConfig& p, V& v) {
  v.Path("path", p.path);
  v.NumberMap("params", p.params);
}

template <class V>
void VisitFields(ControllerConfig& c, V& v) {
  v.Choice("kind", c.kind, std::span<const NamedValue<ControllerKind>>(kControllerKindNames),
           FieldNeed::kRequired);
  v.Table("backstepping", c.backstepping);
  v.Table("back_ppf", c.backstepping_ppf);
  v.Table("afppf", c.afppf);
  v.Table("afppf_ftc", c.afppf_ftc);
  v.Table("skyhook", c.skyhook);
  v.Table("groundhook", c.groundhook);
  v.Table("hybrid", c.hybrid);
  v.Table("lqr", c.lqr);
  v.Table("plugin", c.plugin);
}

// ---- simulation, metrics ----------------------------------------------------------------

template <class V>
void VisitFields(SimulationConfig& c, V& v) {
  v.Choice("integrator", c.integrator,
           std::span<const NamedValue<IntegratorKind>>(kIntegratorNames));
  v.Number("duration_s", c.duration_s);
  v.Number("fixed_step_s", c.fixed_step_s);
  v.Number("relative_tolerance", c.relative_tolerance);
  v.Number("absolute_tolerance", c.absolute_tolerance);
  v.Number("max_step_s", c.max_step_s);
  v.Number("min_step_s", c.min_step_s);
  v.Number("log_period_s", c.log_period_s);
  v.Number("wall_time_budget_s", c.wall_time_budget_s);
  v.Number("control_period_s", c.control_period_s);
  v.Integer("computation_delay_periods", c.computation_delay_periods);
}

template <class V>
void VisitFields(TimeWindow& w, V& v) {
  v.Text("name", w.name, FieldNeed::kRequired);
  v.Number("start_s", w.start_s, FieldNeed::kRequired);
  v.Number("end_s", w.end_s, FieldNeed::kRequired);
}

// ---- the scenario -----------------------------------------------------------------------

template <class V>
void VisitFields(Scenario& s, V& v) {
  v.Text("name", s.name, FieldNeed::kRequired);
  v.Text("description", s.description, FieldNeed::kOptional);
  v.Table("plant", [&s](auto& plant) {
    using PlantVisitor = std::remove_reference_t<decltype(plant)>;
    // Read first: it decides which keys the rest of the table has.
    if (!kWritesFile<PlantVisitor> || s.model != VehicleModelKind::kHalf) {
      plant.Choice("model", s.model,
                   std::span<const NamedValue<VehicleModelKind>>(kVehicleModelNames));
    }
    if (s.model != VehicleModelKind::kHalf) {
      // the quarter and the full car: the half car's tires, end stops and validity limits
      if (s.model == VehicleModelKind::kFull) {
        plant.Choice("arms", s.arms, std::span<const NamedValue<MomentArms>>(kMomentArmsNames));
      }
      VisitFields(s.physics, plant);
      if (s.model == VehicleModelKind::kQuarter) VisitSetup(s.quarter, plant);
      if (s.model == VehicleModelKind::kFull) VisitSetup(s.full, plant);
      return;
    }
    plant.Choice("arms", s.arms, std::span<const NamedValue<MomentArms>>(kMomentArmsNames));
    VisitFields(s.physics, plant);
    plant.Table("nominal", s.nominal);
    // The one default that depends on another value: the true plant is the nominal one
    // unless the file says otherwise, key by key.
    if constexpr (PlantVisitor::kLoading) s.truth = s.nominal;
    plant.Table("truth", s.truth);
  });
  v.Table("road", [&s](auto& road) {
    road.Variant("type", s.road, std::span<const std::string_view>(kRoadTypeNames),
                 FieldNeed::kRequired);
    if (s.model == VehicleModelKind::kFull) {
      road.Choice("sides", s.road_sides, std::span<const NamedValue<RoadSides>>(kRoadSidesNames));
      road.Choice("coherence", s.road_tracks.coherence,
                  std::span<const NamedValue<TrackCoherence>>(kTrackCoherenceNames));
      road.Number("track_width_m", s.road_tracks.track_width_m);
    }
  });
  v.Table("faults", [&s](auto& faults) {
    VisitFields(s.faults, faults);
    if (s.model == VehicleModelKind::kFull) {
      for (std::size_t i = 0; i < kCornerKeys.size(); ++i) {
        faults.TableArray(kCornerKeys[i], s.corner_faults.corners[i]);
      }
    }
  });
  v.Table("actuators", s.actuators);
  if (s.model == VehicleModelKind::kHalf) {
    v.Table("sensors", s.sensors);
  } else {
    // the quarter and the full car: the production sensors and the exact state (its delay)
    v.Table("sensors", [&s](auto& sensors) {
      sensors.Integer("seed", s.sensors.seed);
      sensors.Number("delay_s", s.sensors.delay_s);
      sensors.Choice("feedback", s.sensors.feedback,
                     std::span<const NamedValue<Feedback>>(kFeedbackNames));
      if (s.model == VehicleModelKind::kQuarter) sensors.Table("vehicle", s.quarter.sensors);
      if (s.model == VehicleModelKind::kFull) sensors.Table("vehicle", s.full.sensors);
    });
  }
  v.Table("estimator", s.estimator);
  v.Table("controller", s.controller);
  v.Table("simulation", s.simulation);
  switch (s.model) {
    case VehicleModelKind::kQuarter:
      v.NamedArray("initial_state", s.quarter.initial_state,
                   std::span<const std::string_view>(QuarterCar::kStateNames));
      break;
    case VehicleModelKind::kFull:
      v.NamedArray("initial_state", s.full.initial_state,
                   std::span<const std::string_view>(FullCar::kStateNames));
      break;
    case VehicleModelKind::kHalf:
      v.NamedArray("initial_state", s.initial_state, std::span<const std::string_view>(kStateKeys));
      break;
  }
  v.Table("envelope", [&s](auto& envelope) {
    envelope.Table("heave", s.heave_envelope);
    envelope.Table("pitch", s.pitch_envelope);
  });
  v.Table("metrics", [&s](auto& metrics) { metrics.TableArray("windows", s.metric_windows); });
}

}  // namespace suspsim
