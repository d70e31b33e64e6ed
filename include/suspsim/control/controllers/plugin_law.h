#pragma once
/// @file plugin_law.h
/// A controller in a shared library (the C ABI of suspsim/plugin.h), loaded with dlopen.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "suspsim/control/controllers/external_controller.h"

namespace suspsim {

/// One number of [controller.plugin.params].
struct PluginParam {
  std::string key;
  double value{};
  bool operator==(const PluginParam&) const = default;
};

/// [controller.plugin]: the library and the numbers its create function is given.
struct PluginConfig {
  std::filesystem::path path;  ///< absolute once loaded (relative ones: to the scenario's folder)
  std::vector<PluginParam> params;
  bool operator==(const PluginConfig&) const = default;
};

/// Throws ValidationError unless the path is set and every parameter is finite and the keys
/// are unique.
void Validate(const PluginConfig& config);

/// Loads the library (once per process and path: dlopen counts references), checks its ABI
/// version and its five symbols and creates one instance from the parameters and the nominal
/// model. Throws std::invalid_argument naming the plugin's path on a missing file or symbol, an
/// ABI version mismatch or an error of its create function.
std::shared_ptr<ExternalLaw> LoadPluginLaw(const PluginConfig& config,
                                           const HalfCarParams& nominal);

}  // namespace suspsim
