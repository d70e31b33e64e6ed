#include "suspsim/actuation/actuator_fault.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "suspsim/base/validation_error.h"

namespace suspsim {
namespace {

// Keys under the owner "faults", the schedule's table in a scenario file.
void ValidateChannel(const std::vector<FaultWindow>& windows, std::string_view channel) {
  for (std::size_t i = 0; i < windows.size(); ++i) {
    const FaultWindow& w = windows[i];
    const std::string where = fmt::format("{}[{}]", channel, i);
    const auto fail = [&](std::string_view field, double value, std::string problem,
                          ValidationError::Form form = ValidationError::Form::kRequirement) {
      throw ValidationError({.key = fmt::format("{}.{}", where, field),
                             .value = fmt::format("{}", value),
                             .problem = std::move(problem),
                             .form = form,
                             .owner = "faults"});
    };
    if (!std::isfinite(w.start_s) || w.start_s < 0.0) {
      fail("start_s", w.start_s, "must be finite and >= 0");
    }
    if (!std::isfinite(w.end_s)) fail("end_s", w.end_s, "must be finite");
    if (w.end_s <= w.start_s) {
      fail("end_s", w.end_s, fmt::format("is not after start_s = {}", w.start_s),
           ValidationError::Form::kClause);
    }
    if (!std::isfinite(w.effectiveness) || w.effectiveness < 0.0 || w.effectiveness > 1.0) {
      fail("effectiveness", w.effectiveness, "must be in [0, 1]");
    }
    if (!std::isfinite(w.bias)) fail("bias", w.bias, "must be finite");
    for (std::size_t j = 0; j < i; ++j) {
      const FaultWindow& o = windows[j];
      if (w.start_s < o.end_s && o.start_s < w.end_s) {
        throw ValidationError(
            {.key = where,
             .problem = fmt::format("[{}, {}) overlaps faults.{}[{}] = [{}, {}); windows of one "
                                    "channel must not overlap",
                                    w.start_s, w.end_s, channel, j, o.start_s, o.end_s),
             .owner = "faults"});
      }
    }
  }
}

}  // namespace

void Validate(const FaultSchedule& f) {
  ValidateChannel(f.heave, "heave");
  ValidateChannel(f.pitch, "pitch");
  ValidateChannel(f.front, "front");
  ValidateChannel(f.rear, "rear");
}

double ApplyFault(const std::vector<FaultWindow>& windows, double t_s, double commanded) noexcept {
  for (const FaultWindow& w : windows) {
    if (t_s >= w.start_s && t_s < w.end_s) return w.effectiveness * commanded + w.bias;
  }
  return commanded;
}

namespace {

ChannelFault ChannelFaultAt(const std::vector<FaultWindow>& windows, double t_s) noexcept {
  // the same test as ApplyFault
  for (const FaultWindow& w : windows) {
    if (t_s >= w.start_s && t_s < w.end_s) return {true, w.effectiveness, w.bias};
  }
  return {};
}

}  // namespace

FaultRegime FaultRegimeAt(const FaultSchedule& f, double t_s) noexcept {
  return {ChannelFaultAt(f.heave, t_s), ChannelFaultAt(f.pitch, t_s), ChannelFaultAt(f.front, t_s),
          ChannelFaultAt(f.rear, t_s)};
}

VirtualForces ApplyVirtualFaults(const FaultSchedule& f, double t_s,
                                 const VirtualForces& commanded) noexcept {
  return {.heave_N = ApplyFault(f.heave, t_s, commanded.heave_N),
          .pitch_Nm = ApplyFault(f.pitch, t_s, commanded.pitch_Nm)};
}

WheelForces ApplyPhysicalFaults(const FaultSchedule& f, double t_s,
                                const WheelForces& commanded) noexcept {
  return {.front_N = ApplyFault(f.front, t_s, commanded.front_N),
          .rear_N = ApplyFault(f.rear, t_s, commanded.rear_N)};
}

std::vector<double> FaultBreakpoints(const FaultSchedule& f, double t_end_s) {
  return FaultBreakpoints(f, CornerFaults{}, t_end_s);
}

void Validate(const CornerFaults& faults, const std::array<std::string_view, 4>& names) {
  for (std::size_t i = 0; i < 4; ++i) ValidateChannel(faults.corners[i], names[i]);
}

std::array<ChannelFault, 4> CornerFaultsAt(const CornerFaults& f, double t_s) noexcept {
  std::array<ChannelFault, 4> out;
  for (std::size_t i = 0; i < 4; ++i) out[i] = ChannelFaultAt(f.corners[i], t_s);
  return out;
}

std::vector<double> FaultBreakpoints(const FaultSchedule& f, const CornerFaults& corners,
                                     double t_end_s) {
  std::vector<double> times;
  const auto add = [&](const std::vector<FaultWindow>& channel) {
    for (const FaultWindow& w : channel) {
      for (double t : {w.start_s, w.end_s}) {
        if (t > 0.0 && t < t_end_s) times.push_back(t);
      }
    }
  };
  for (const auto* channel : {&f.heave, &f.pitch, &f.front, &f.rear}) add(*channel);
  for (const auto& channel : corners.corners) add(channel);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

}  // namespace suspsim
