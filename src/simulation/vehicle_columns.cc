#include "suspsim/simulation/vehicle_columns.h"

#include <fmt/format.h>

namespace suspsim {

VehicleColumns<FullCar>::VehicleColumns(const FullCarParams& truth, MomentArms arms,
                                        const PerformanceEnvelope& heave,
                                        const PerformanceEnvelope& pitch,
                                        const PlantPhysics& physics)
    : model_(truth, arms, physics), heave_(heave), pitch_(pitch) {
  for (std::size_t i = 0; i < 4; ++i) {
    const std::string_view c = kCornerSuffixes[i];
    names_[i] = {
        fmt::format("F_cmd_{}_N", c), fmt::format("F_{}_N", c),    fmt::format("z_r_{}_m", c),
        fmt::format("defl_{}_m", c),  fmt::format("rsd_{}", c),    fmt::format("tire_{}_N", c),
        fmt::format("rtf_{}", c),     fmt::format("stop_{}_N", c), fmt::format("airborne_{}", c)};
  }
}

}  // namespace suspsim
