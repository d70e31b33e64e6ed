#pragma once
/// @file column_units.h
/// The unit of a trajectory column, read from its name: every name ends with its unit
/// (trajectory_columns.h), so the HDF5 files' `units` attributes need no second table that
/// could drift from the columns.

#include <optional>
#include <string_view>

namespace suspsim {

/// The unit a column name ends with: `_m` "m", `_rad` "rad", `_s` "s", `_N` "N", `_Nm` "N m",
/// `_m_per_s` "m/s", `_rad_per_s` "rad/s", `_m_per_s2` "m/s^2", `_rad_per_s2` "rad/s^2",
/// `_per_s` "1/s", `_per_m` "1/m", `_per_rad` "1/rad"; a name whose last word is not a unit
/// (flags, ratios, normalised errors such as rsd_f, z1, eta1) is "1". std::nullopt when the
/// name ends with a unit this table does not know (e.g. `_kg`, `_N_per_m`): a column added
/// with such a name needs a rule here, and a unit test lists every column the writers emit.
std::optional<std::string_view> ColumnUnit(std::string_view column);

}  // namespace suspsim
