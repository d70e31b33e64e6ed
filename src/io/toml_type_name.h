#pragma once
/// @file toml_type_name.h
/// Private: the kind of a TOML value as an error message names it ("expected a number, found a
/// string"), shared by the scenario and the study loaders so that both say the same.

#include <string_view>

#include <toml++/toml.h>

namespace suspsim::detail {

inline std::string_view TypeName(const toml::node& n) noexcept {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    default: return "nothing";
  }
}

}  // namespace suspsim::detail
