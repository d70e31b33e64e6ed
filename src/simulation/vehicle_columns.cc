#include "suspsim/simulation/vehicle_columns.h"

#include <fmt/format.h>

namespace suspsim {

VehicleColumns<FullCar>::VehicleColumns(const FullCarParams& truth, MomentArms arms,
                                        const PerformanceEnvelope& heave,
                                        const PerformanceEnvelope& pitch)
    : model_(truth, arms), heave_(heave), pitch_(pitch) {
  const double wheelbase = truth.cg_to_front_axle_m + truth.cg_to_rear_axle_m;
  const double front_share = truth.cg_to_rear_axle_m / wheelbase;  // of the sprung mass
  for (std::size_t i = 0; i < 4; ++i) {
    const double share = i < 2 ? front_share : 1.0 - front_share;
    static_load_N_[i] =
        (0.5 * share * truth.sprung_mass_kg + truth.unsprung_mass_kg[i]) * truth.gravity_m_per_s2;
    const std::string_view c = kCornerSuffixes[i];
    names_[i] = {fmt::format("F_cmd_{}_N", c), fmt::format("F_{}_N", c),
                 fmt::format("z_r_{}_m", c),   fmt::format("defl_{}_m", c),
                 fmt::format("rsd_{}", c),     fmt::format("tire_{}_N", c),
                 fmt::format("rtf_{}", c)};
  }
}

}  // namespace suspsim
