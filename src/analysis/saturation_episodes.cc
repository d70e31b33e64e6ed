#include "suspsim/analysis/saturation_episodes.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace suspsim {

void SaturationTracker::Add(double t_s, bool saturated, double command_N,
                            std::vector<SaturationEpisode>& out) {
  if (!saturated) {
    Close(out);
    return;
  }
  if (!open_) {
    open_ = true;
    current_ = {actuator_, t_s, t_s, 0.0};
  }
  current_.end_s = t_s;
  current_.peak_command_N = std::max(current_.peak_command_N, std::abs(command_N));
}

void SaturationTracker::Close(std::vector<SaturationEpisode>& out) {
  if (!open_) return;
  out.push_back(current_);
  open_ = false;
}

void SaturationEpisodeSink::Consume(const Sample& s) {
  front_.Add(s.t_s, s.saturated_front, s.wheel_commands.front_N, episodes_);
  rear_.Add(s.t_s, s.saturated_rear, s.wheel_commands.rear_N, episodes_);
}

std::vector<SaturationEpisode> SaturationEpisodeSink::Finish() {
  front_.Close(episodes_);
  rear_.Close(episodes_);
  SortByStart(episodes_);
  return std::move(episodes_);
}

void SortByStart(std::vector<SaturationEpisode>& episodes) {
  std::stable_sort(episodes.begin(), episodes.end(),
                   [](const SaturationEpisode& a, const SaturationEpisode& b) {
                     return std::tie(a.start_s, a.actuator) < std::tie(b.start_s, b.actuator);
                   });
}

bool DuringSaturation(const EnvelopeEpisode& exit, std::span<const SaturationEpisode> episodes) {
  return std::any_of(episodes.begin(), episodes.end(), [&exit](const SaturationEpisode& s) {
    return exit.start_s >= s.start_s && exit.start_s <= s.end_s + kSaturationSettle_s;
  });
}

std::size_t ExitsOutsideSaturation(std::span<const EnvelopeEpisode> exits,
                                   std::span<const SaturationEpisode> episodes) {
  return static_cast<std::size_t>(
      std::count_if(exits.begin(), exits.end(),
                    [&](const EnvelopeEpisode& e) { return !DuringSaturation(e, episodes); }));
}

}  // namespace suspsim
