#include "suspsim/vehicle/full_car.h"

#include <string>

#include "base/require.h"
#include "suspsim/vehicle/detail/fast_sincos.h"

namespace suspsim {
namespace {

// The other corner of the same axle.
constexpr int Partner(int i) noexcept { return i ^ 1; }
constexpr bool IsLeft(int i) noexcept { return (i & 1) == 0; }
constexpr bool IsFront(int i) noexcept { return i < 2; }

using Vector7 = Eigen::Matrix<double, 7, 1>;

}  // namespace

void Validate(const FullCarParams& p) {
  using detail::RequireNonNegative;
  using detail::RequirePositive;
  RequirePositive(p.sprung_mass_kg, "sprung_mass_kg");
  RequirePositive(p.pitch_inertia_kg_m2, "pitch_inertia_kg_m2");
  RequirePositive(p.roll_inertia_kg_m2, "roll_inertia_kg_m2");
  RequirePositive(p.cg_to_front_axle_m, "cg_to_front_axle_m");
  RequirePositive(p.cg_to_rear_axle_m, "cg_to_rear_axle_m");
  RequirePositive(p.track_front_m, "track_front_m");
  RequirePositive(p.track_rear_m, "track_rear_m");
  for (int i = 0; i < 4; ++i) {
    const std::string corner(kCornerKeys[i]);
    RequirePositive(p.unsprung_mass_kg[i], ("unsprung_mass_kg." + corner).c_str());
    RequirePositive(p.spring_N_per_m[i], ("spring_N_per_m." + corner).c_str());
    RequireNonNegative(p.damper_Ns_per_m[i], ("damper_Ns_per_m." + corner).c_str());
    RequirePositive(p.tire_stiffness_N_per_m[i], ("tire_stiffness_N_per_m." + corner).c_str());
    RequireNonNegative(p.tire_damping_Ns_per_m[i], ("tire_damping_Ns_per_m." + corner).c_str());
  }
  RequireNonNegative(p.anti_roll_front_N_per_m, "anti_roll_front_N_per_m");
  RequireNonNegative(p.anti_roll_rear_N_per_m, "anti_roll_rear_N_per_m");
  RequirePositive(p.stroke_limit_m, "stroke_limit_m");
  RequirePositive(p.gravity_m_per_s2, "gravity_m_per_s2");
}

FullCarParams SymmetricFullCar(const HalfCarParams& a, double roll_inertia_kg_m2,
                               double track_front_m, double track_rear_m) {
  FullCarParams p;
  p.sprung_mass_kg = a.sprung_mass_kg;
  p.pitch_inertia_kg_m2 = a.pitch_inertia_kg_m2;
  p.roll_inertia_kg_m2 = roll_inertia_kg_m2;
  p.cg_to_front_axle_m = a.cg_to_front_axle_m;
  p.cg_to_rear_axle_m = a.cg_to_rear_axle_m;
  p.track_front_m = track_front_m;
  p.track_rear_m = track_rear_m;
  const auto split = [](double front, double rear) {
    return PerCorner{front / 2, front / 2, rear / 2, rear / 2};
  };
  p.unsprung_mass_kg = split(a.unsprung_mass_front_kg, a.unsprung_mass_rear_kg);
  p.spring_N_per_m = split(a.spring_front_N_per_m, a.spring_rear_N_per_m);
  p.damper_Ns_per_m = split(a.damper_front_Ns_per_m, a.damper_rear_Ns_per_m);
  p.tire_stiffness_N_per_m = split(a.tire_stiffness_front_N_per_m, a.tire_stiffness_rear_N_per_m);
  p.tire_damping_Ns_per_m = split(a.tire_damping_front_Ns_per_m, a.tire_damping_rear_Ns_per_m);
  p.anti_roll_front_N_per_m = p.anti_roll_rear_N_per_m = 0.0;
  p.stroke_limit_m = a.stroke_limit_m;
  p.gravity_m_per_s2 = a.gravity_m_per_s2;
  return p;
}

FullCar::FullCar(const FullCarParams& params, MomentArms arms, const PlantPhysics& physics)
    : p_(params), arms_(arms), physics_(physics) {
  Validate(params);
  Validate(physics);
  const double wheelbase = p_.cg_to_front_axle_m + p_.cg_to_rear_axle_m;
  const double front_share = p_.cg_to_rear_axle_m / wheelbase;  // of the sprung mass
  for (int i = 0; i < 4; ++i) {
    x_[i] = IsFront(i) ? p_.cg_to_front_axle_m : -p_.cg_to_rear_axle_m;
    const double track = IsFront(i) ? p_.track_front_m : p_.track_rear_m;
    y_[i] = IsLeft(i) ? 0.5 * track : -0.5 * track;
    const double share = IsFront(i) ? front_share : 1.0 - front_share;
    static_load_N_[i] =
        (0.5 * share * p_.sprung_mass_kg + p_.unsprung_mass_kg[i]) * p_.gravity_m_per_s2;
  }
}

double FullCar::DynamicTireForce(const State& x, const Road& road, int corner) const noexcept {
  const int i = corner;
  const int w = kWheel0 + 2 * i;
  return p_.tire_stiffness_N_per_m[i] * (x[w] - road.z_m[i]) +
         p_.tire_damping_Ns_per_m[i] * (x[w + 1] - road.zdot_m_per_s[i]);
}

PerCorner FullCar::TireForcesOf(const State& x, const Road& road) const noexcept {
  PerCorner f{};
  for (int i = 0; i < 4; ++i) {
    f[i] = ContactTireForce(physics_, DynamicTireForce(x, road, i), static_load_N_[i]);
  }
  return f;
}

bool FullCar::Airborne(const State& x, const Road& road, int corner) const noexcept {
  const int i = corner;
  return IsAirborne(physics_, DynamicTireForce(x, road, i), static_load_N_[i]);
}

FullCar::Suspension FullCar::SuspensionOf(const State& x) const noexcept {
  const detail::SinCosValue pitch = detail::SinCos(x[kPitchAngle]);
  const detail::SinCosValue roll = detail::SinCos(x[kRollAngle]);
  Suspension s;
  PerCorner& rate = s.rate_m_per_s;
  for (int i = 0; i < 4; ++i) {
    const int w = kWheel0 + 2 * i;
    s.deflection_m[i] = x[kHeave] - x_[i] * pitch.sin + y_[i] * roll.sin - x[w];
    rate[i] = x[kHeaveRate] - x_[i] * pitch.cos * x[kPitchRate] + y_[i] * roll.cos * x[kRollRate] -
              x[w + 1];
  }
  for (int i = 0; i < 4; ++i) {
    const double bar = IsFront(i) ? p_.anti_roll_front_N_per_m : p_.anti_roll_rear_N_per_m;
    s.force_N[i] = p_.spring_N_per_m[i] * s.deflection_m[i] + p_.damper_Ns_per_m[i] * rate[i] +
                   bar * (s.deflection_m[i] - s.deflection_m[Partner(i)]);
  }
  if (physics_.end_stops != EndStops::kNone) {
    for (int i = 0; i < 4; ++i) {
      // the stop's values are an axle's (as the half car's): each corner has half of it
      s.stop_N[i] = 0.5 * EndStopForce(physics_, s.deflection_m[i], rate[i], p_.stroke_limit_m);
      s.force_N[i] += s.stop_N[i];
    }
  }
  return s;
}

FullCar::State FullCar::Derivatives(const State& x, const Road& road,
                                    const Forces& u) const noexcept {
  const Suspension s = SuspensionOf(x);
  double heave = 0.0, pitch = 0.0, roll = 0.0;
  State dx{};
  for (int i = 0; i < 4; ++i) {
    const double net = u[i] - s.force_N[i];  // up on the body
    heave += net;
    pitch -= x_[i] * net;
    roll += y_[i] * net;
    const int w = kWheel0 + 2 * i;
    const double tire = ContactTireForce(physics_, DynamicTireForce(x, road, i), static_load_N_[i]);
    dx[w] = x[w + 1];
    dx[w + 1] = (s.force_N[i] - u[i] - tire) / p_.unsprung_mass_kg[i];
  }
  if (arms_ == MomentArms::kExactCos) {
    pitch *= detail::SinCos(x[kPitchAngle]).cos;
    roll *= detail::SinCos(x[kRollAngle]).cos;
  }
  dx[kHeave] = x[kHeaveRate];
  dx[kHeaveRate] = heave / p_.sprung_mass_kg;
  dx[kPitchAngle] = x[kPitchRate];
  dx[kPitchRate] = pitch / p_.pitch_inertia_kg_m2;
  dx[kRollAngle] = x[kRollRate];
  dx[kRollRate] = roll / p_.roll_inertia_kg_m2;
  return dx;
}

namespace {

// d delta_i / d q at small angles.
Vector7 Gradient(const FullCar& car, int i) {
  Vector7 g = Vector7::Zero();
  g[0] = 1.0;
  g[1] = -car.LongitudinalArm(i);
  g[2] = car.LateralArm(i);
  g[3 + i] = -1.0;
  return g;
}

}  // namespace

FullCar::Matrix FullCar::MassMatrix() const {
  Vector7 m;
  m << p_.sprung_mass_kg, p_.pitch_inertia_kg_m2, p_.roll_inertia_kg_m2, p_.unsprung_mass_kg[0],
      p_.unsprung_mass_kg[1], p_.unsprung_mass_kg[2], p_.unsprung_mass_kg[3];
  Matrix diagonal = m.asDiagonal();
  return diagonal;
}

FullCar::Matrix FullCar::DampingMatrix() const {
  Matrix c = Matrix::Zero();
  for (int i = 0; i < 4; ++i) {
    const Vector7 g = Gradient(*this, i);
    c += p_.damper_Ns_per_m[i] * g * g.transpose();
    c(3 + i, 3 + i) += p_.tire_damping_Ns_per_m[i];
  }
  return c;
}

FullCar::Matrix FullCar::StiffnessMatrix() const {
  Matrix k = Matrix::Zero();
  for (int i = 0; i < 4; ++i) {
    const Vector7 g = Gradient(*this, i);
    k += p_.spring_N_per_m[i] * g * g.transpose();
    k(3 + i, 3 + i) += p_.tire_stiffness_N_per_m[i];
  }
  const Vector7 front_bar = Gradient(*this, kFrontLeft) - Gradient(*this, kFrontRight);
  const Vector7 rear_bar = Gradient(*this, kRearLeft) - Gradient(*this, kRearRight);
  k += p_.anti_roll_front_N_per_m * front_bar * front_bar.transpose();
  k += p_.anti_roll_rear_N_per_m * rear_bar * rear_bar.transpose();
  return k;
}

double FullCar::MechanicalEnergy(const State& x) const noexcept {
  const Suspension s = SuspensionOf(x);
  double e = 0.5 * p_.sprung_mass_kg * x[kHeaveRate] * x[kHeaveRate] +
             0.5 * p_.pitch_inertia_kg_m2 * x[kPitchRate] * x[kPitchRate] +
             0.5 * p_.roll_inertia_kg_m2 * x[kRollRate] * x[kRollRate];
  for (int i = 0; i < 4; ++i) {
    const int w = kWheel0 + 2 * i;
    e += 0.5 * p_.unsprung_mass_kg[i] * x[w + 1] * x[w + 1] +
         0.5 * p_.spring_N_per_m[i] * s.deflection_m[i] * s.deflection_m[i] +
         0.5 * p_.tire_stiffness_N_per_m[i] * x[w] * x[w];
  }
  const double front = s.deflection_m[kFrontLeft] - s.deflection_m[kFrontRight];
  const double rear = s.deflection_m[kRearLeft] - s.deflection_m[kRearRight];
  e += 0.5 * p_.anti_roll_front_N_per_m * front * front +
       0.5 * p_.anti_roll_rear_N_per_m * rear * rear;
  return e;
}

}  // namespace suspsim
