#pragma once
/// @file vehicle_columns.h
/// The plant block of the quarter and the full car on a road profile, its logged sample, and
/// the one declaration of each model's trajectory columns, in order, with the unit in each name
/// (as trajectory_columns.h for the half car): the CSV file, the kept trajectory and the window
/// metrics all derive from it.
///
/// The quarter car drives on the profile's front track. The full car's left and right wheels
/// of an axle drive on the same track (the profile's front track for the front axle, its rear
/// track, delayed by the wheelbase over the speed, for the rear), or one side does and the other
/// rolls on a flat road (RoadSides).

#include <array>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "suspsim/base/blocks.h"
#include "suspsim/control/prescribed_performance.h"
#include "suspsim/road/road.h"
#include "suspsim/vehicle/full_car.h"
#include "suspsim/vehicle/quarter_car.h"
#include "suspsim/vehicle/vehicle_model.h"

namespace suspsim {

/// The road under each wheel of a model, from prepared profiles (which must outlive it): the
/// quarter car's wheel on `road`'s front track; the full car's left wheels on `road` and its
/// right wheels on `right` (on `road` too when it is null: a road of one track), the rear wheels
/// on their side's rear track. The full car's sides: both on their tracks, or one of them with
/// the other on a flat road.
template <class Model>
struct TrackRoad {
  const PreparedRoad* road;
  RoadSides sides{RoadSides::kBoth};
  const PreparedRoad* right{nullptr};
  typename Model::Road operator()(double t_s) const noexcept {
    const RoadInput r = road->Evaluate(t_s);
    if constexpr (std::is_same_v<Model, QuarterCar>) {
      return {r.z_front_m, r.zdot_front_m_per_s};
    } else {
      const RoadInput rr = right != nullptr ? right->Evaluate(t_s) : r;
      const double left = sides == RoadSides::kRight ? 0.0 : 1.0;
      const double on_right = sides == RoadSides::kLeft ? 0.0 : 1.0;
      return {
          {left * r.z_front_m, on_right * rr.z_front_m, left * r.z_rear_m, on_right * rr.z_rear_m},
          {left * r.zdot_front_m_per_s, on_right * rr.zdot_front_m_per_s,
           left * r.zdot_rear_m_per_s, on_right * rr.zdot_rear_m_per_s}};
    }
  }
};

template <class Model>
using VehicleRoadPlant = VehiclePlant<Model, TrackRoad<Model>>;
template <class Model>
using VehicleSample = typename VehicleRoadPlant<Model>::Sample;

template <class Model>
class VehicleColumns;

/// t_s, the state, z_s'' and z_u'', the force asked and delivered, the road, the deflection, its
/// ratio to the stroke (RSD), the dynamic tire force and its ratio to the static wheel load
/// (RTF), the heave envelope's upper bound, and 1 while the command exceeds the force limit;
/// with real-car physics (PlantPhysics) the end stop's force and 1 while the wheel is off the
/// road.
template <>
class VehicleColumns<QuarterCar> {
 public:
  VehicleColumns(const QuarterCarParams& truth, const PerformanceEnvelope& heave,
                 const PlantPhysics& physics = {})
      : model_(truth, physics), heave_(heave) {}
  void Begin(const StreamInfo&) noexcept {}
  template <class V>
  void Visit(const VehicleSample<QuarterCar>& s, V&& v) const {
    v("t_s", s.t_s);
    for (std::size_t i = 0; i < s.x.size(); ++i) v(QuarterCar::kStateNames[i], s.x[i]);
    v("z_s_ddot_m_per_s2", s.x_dot[QuarterCar::kBodyRate]);
    v("z_u_ddot_m_per_s2", s.x_dot[QuarterCar::kWheelRate]);
    v("F_cmd_N", s.commanded);
    v("F_N", s.forces);
    v("z_r_m", s.road.z_m);
    v("z_r_dot_m_per_s", s.road.zdot_m_per_s);
    const QuarterCarOutputs out = model_.Outputs(s.x, s.road);
    v("defl_m", out.deflection_m);
    v("rsd", out.rsd);
    v("tire_N", out.tire_force_N);
    v("rtf", out.rtf);
    v("bound_heave_m", heave_.beta_upper * Evaluate(heave_.delta, s.t_s).delta);
    v("saturated", s.saturated ? 1.0 : 0.0);
    if (model_.physics().changes_dynamics()) {
      v("stop_N", out.stop_N);
      v("airborne", out.airborne ? 1.0 : 0.0);
    }
  }

 private:
  QuarterCar model_;
  PerformanceEnvelope heave_;
};

/// t_s, the state, the body's accelerations z_s'', theta'', phi'', then per corner (suffixes fl,
/// fr, rl, rr) the force asked and delivered, the road height, the deflection, RSD, the dynamic
/// tire force and RTF (against the corner's static load: its share of the sprung mass by the
/// axle distances, halved, plus its unsprung mass, times g), the envelopes' upper bounds, and
/// the saturation flag; with real-car physics, per corner the end stop's force and 1 while the
/// wheel is off the road.
template <>
class VehicleColumns<FullCar> {
 public:
  VehicleColumns(const FullCarParams& truth, MomentArms arms, const PerformanceEnvelope& heave,
                 const PerformanceEnvelope& pitch, const PlantPhysics& physics = {});
  void Begin(const StreamInfo&) noexcept {}
  template <class V>
  void Visit(const VehicleSample<FullCar>& s, V&& v) const {
    v("t_s", s.t_s);
    for (std::size_t i = 0; i < s.x.size(); ++i) v(FullCar::kStateNames[i], s.x[i]);
    v("z_s_ddot_m_per_s2", s.x_dot[FullCar::kHeaveRate]);
    v("theta_ddot_rad_per_s2", s.x_dot[FullCar::kPitchRate]);
    v("phi_ddot_rad_per_s2", s.x_dot[FullCar::kRollRate]);
    const FullCar::Suspension susp = model_.SuspensionOf(s.x);
    const FullCarParams& p = model_.params();
    const PerCorner tire = model_.TireForcesOf(s.x, s.road);
    for (std::size_t i = 0; i < 4; ++i) {
      const std::array<std::string, 9>& n = names_[i];
      v(n[0], s.commanded[i]);
      v(n[1], s.forces[i]);
      v(n[2], s.road.z_m[i]);
      v(n[3], susp.deflection_m[i]);
      v(n[4], susp.deflection_m[i] / p.stroke_limit_m);
      v(n[5], tire[i]);
      v(n[6], tire[i] / model_.StaticLoads()[i]);
    }
    v("bound_heave_m", heave_.beta_upper * Evaluate(heave_.delta, s.t_s).delta);
    v("bound_pitch_rad", pitch_.beta_upper * Evaluate(pitch_.delta, s.t_s).delta);
    v("saturated", s.saturated ? 1.0 : 0.0);
    if (model_.physics().changes_dynamics()) {
      for (std::size_t i = 0; i < 4; ++i) {
        v(names_[i][7], susp.stop_N[i]);
        v(names_[i][8], model_.Airborne(s.x, s.road, static_cast<int>(i)) ? 1.0 : 0.0);
      }
    }
  }

 private:
  FullCar model_;
  PerformanceEnvelope heave_;
  PerformanceEnvelope pitch_;
  std::array<std::array<std::string, 9>, 4> names_;  // per corner, in Visit's order
};

/// The names of a model's columns, in order.
template <class Model, class Columns>
std::vector<std::string> ColumnNames(const Columns& columns) {
  std::vector<std::string> names;
  columns.Visit(VehicleSample<Model>{},
                [&](std::string_view name, double) { names.emplace_back(name); });
  return names;
}

}  // namespace suspsim
