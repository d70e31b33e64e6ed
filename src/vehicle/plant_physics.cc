#include "suspsim/vehicle/plant_physics.h"

#include "base/require.h"

namespace suspsim {

void Validate(const PlantPhysics& p) {
  // Keys of the `plant` table of a scenario file; 0 switches a validity limit off.
  detail::RequireNonNegative(p.end_stop_stiffness_N_per_m, "end_stop_stiffness_N_per_m");
  detail::RequireNonNegative(p.end_stop_cubic_N_per_m3, "end_stop_cubic_N_per_m3");
  detail::RequireNonNegative(p.end_stop_damping_Ns_per_m, "end_stop_damping_Ns_per_m");
  detail::RequireNonNegative(p.validity_deflection_factor, "validity_deflection_factor");
  detail::RequireNonNegative(p.validity_force_N, "validity_force_N");
}

}  // namespace suspsim
