#include "suspsim/control/controllers/plugin_law.h"

#include <dlfcn.h>

#include <array>
#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "base/require.h"
#include "suspsim/plugin.h"

namespace suspsim {
namespace {

using AbiVersionFn = int (*)();
using CreateFn = void* (*)(const suspsim_plugin_param*, int, const suspsim_plugin_model*, char*,
                           int);
using StepFn = int (*)(void*, double, const double*, const suspsim_plugin_road*, double*, char*,
                       int);
using ResetFn = void (*)(void*);
using DestroyFn = void (*)(void*);

constexpr int kErrorSize = 512;

/// The library and its entry points; dlclose when the last instance is gone.
struct PluginLibrary {
  std::shared_ptr<void> handle;
  CreateFn create{};
  StepFn step{};
  ResetFn reset{};
  DestroyFn destroy{};
};

std::string Who(const std::filesystem::path& path) {
  return fmt::format("plugin '{}'", path.generic_string());
}

template <class F>
F Symbol(void* handle, const char* name, const std::filesystem::path& path) {
  dlerror();  // clear
  void* symbol = dlsym(handle, name);
  if (symbol == nullptr) {
    const char* why = dlerror();
    throw std::invalid_argument(fmt::format("controller.plugin.path: {} has no symbol {}{}{}",
                                            Who(path), name, why != nullptr ? ": " : "",
                                            why != nullptr ? why : ""));
  }
  return reinterpret_cast<F>(symbol);  // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast)
}

PluginLibrary Open(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw std::invalid_argument(fmt::format("controller.plugin.path: {}: no such file", Who(path)));
  }
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw std::invalid_argument(fmt::format("controller.plugin.path: {} cannot be loaded: {}",
                                            Who(path), why != nullptr ? why : "unknown error"));
  }
  PluginLibrary lib;
  lib.handle = std::shared_ptr<void>(handle, [](void* h) { dlclose(h); });
  const auto version = Symbol<AbiVersionFn>(handle, "suspsim_plugin_abi_version", path);
  const int abi = version();
  if (abi != SUSPSIM_PLUGIN_ABI_VERSION) {
    throw std::invalid_argument(fmt::format(
        "controller.plugin.path: {} was built for plugin ABI version {}; this suspsim loads "
        "version {} (rebuild it against this suspsim/plugin.h)",
        Who(path), abi, SUSPSIM_PLUGIN_ABI_VERSION));
  }
  lib.create = Symbol<CreateFn>(handle, "suspsim_plugin_create", path);
  lib.step = Symbol<StepFn>(handle, "suspsim_plugin_step", path);
  lib.reset = Symbol<ResetFn>(handle, "suspsim_plugin_reset", path);
  lib.destroy = Symbol<DestroyFn>(handle, "suspsim_plugin_destroy", path);
  return lib;
}

suspsim_plugin_model ModelOf(const HalfCarParams& p) {
  return {p.sprung_mass_kg,
          p.pitch_inertia_kg_m2,
          p.unsprung_mass_front_kg,
          p.unsprung_mass_rear_kg,
          p.spring_front_N_per_m,
          p.spring_rear_N_per_m,
          p.damper_front_Ns_per_m,
          p.damper_rear_Ns_per_m,
          p.tire_stiffness_front_N_per_m,
          p.tire_stiffness_rear_N_per_m,
          p.tire_damping_front_Ns_per_m,
          p.tire_damping_rear_Ns_per_m,
          p.cg_to_front_axle_m,
          p.cg_to_rear_axle_m,
          p.stroke_limit_m,
          p.gravity_m_per_s2};
}

/// The message a plugin wrote, terminated whatever it did.
std::string MessageOf(std::array<char, kErrorSize>& buffer) {
  buffer.back() = '\0';
  return std::string(buffer.data());
}

class PluginLaw final : public ExternalLaw {
 public:
  PluginLaw(PluginLibrary lib, void* instance, std::filesystem::path path)
      : lib_(std::move(lib)), instance_(instance), path_(std::move(path)) {}
  PluginLaw(const PluginLaw&) = delete;
  PluginLaw& operator=(const PluginLaw&) = delete;
  PluginLaw(PluginLaw&&) = delete;
  PluginLaw& operator=(PluginLaw&&) = delete;
  ~PluginLaw() override { lib_.destroy(instance_); }

  bool Step(double t_s, const HalfCarState& x, const RoadInput& road, WheelForces& forces,
            std::string& error) noexcept override {
    const suspsim_plugin_road r{road.z_front_m, road.z_rear_m, road.zdot_front_m_per_s,
                                road.zdot_rear_m_per_s};
    std::array<double, 2> u{};
    std::array<char, kErrorSize> message{};
    const int status = lib_.step(instance_, t_s, x.data(), &r, u.data(), message.data(),
                                 static_cast<int>(message.size()));
    if (status != 0) {
      try {
        error = fmt::format("its step returned {}: {}", status, MessageOf(message));
      } catch (...) {
      }
      return false;
    }
    forces = {u[0], u[1]};
    return true;
  }
  void Reset() override { lib_.reset(instance_); }
  std::string Name() const override { return Who(path_); }

 private:
  PluginLibrary lib_;
  void* instance_;
  std::filesystem::path path_;
};

}  // namespace

void Validate(const PluginConfig& config) {
  if (config.path.empty()) {
    throw ValidationError("path", "\"\"", "must name a shared library when kind = \"plugin\"");
  }
  std::set<std::string> keys;
  for (const PluginParam& p : config.params) {
    if (!std::isfinite(p.value)) {
      throw ValidationError(fmt::format("params.{}", p.key), detail::ValueText(p.value),
                            "must be finite");
    }
    if (!keys.insert(p.key).second) {
      throw ValidationError(fmt::format("params.{}", p.key), detail::ValueText(p.value),
                            "a key given twice");
    }
  }
}

std::shared_ptr<ExternalLaw> LoadPluginLaw(const PluginConfig& config,
                                           const HalfCarParams& nominal) {
  PluginLibrary lib = Open(config.path);
  std::vector<suspsim_plugin_param> params;
  params.reserve(config.params.size());
  for (const PluginParam& p : config.params) params.push_back({p.key.c_str(), p.value});
  const suspsim_plugin_model model = ModelOf(nominal);
  std::array<char, kErrorSize> message{};
  void* instance = lib.create(params.data(), static_cast<int>(params.size()), &model,
                              message.data(), static_cast<int>(message.size()));
  if (instance == nullptr) {
    throw std::invalid_argument(fmt::format("controller.plugin: {} refused its parameters: {}",
                                            Who(config.path), MessageOf(message)));
  }
  return std::make_shared<PluginLaw>(std::move(lib), instance, config.path);
}

}  // namespace suspsim
