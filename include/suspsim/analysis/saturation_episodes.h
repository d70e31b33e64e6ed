#pragma once
/// @file saturation_episodes.h
/// The stretches of a run in which an actuator was asked for more force than its limit, one
/// episode per actuator and stretch, and which envelope exits fall into one. The prescribed
/// envelope's guarantee needs the force the law asks for: while an actuator is short of it the
/// guarantee is not claimed, so a report names these episodes beside the exits.

#include <span>
#include <string>
#include <vector>

#include "suspsim/analysis/metrics.h"
#include "suspsim/simulation/trajectory.h"

namespace suspsim {

/// One stretch of samples with |command| > the actuator's force limit.
struct SaturationEpisode {
  std::string actuator;  ///< "front", "rear" (half car); "actuator" (quarter car); "fl" ... "rr"
  double start_s{};      ///< first sample saturated
  double end_s{};        ///< last sample saturated
  double peak_command_N{0.0};  ///< max |force asked| over the episode
};

/// The episodes of one actuator, sample by sample (any model).
class SaturationTracker {
 public:
  explicit SaturationTracker(std::string actuator) : actuator_(std::move(actuator)) {}
  /// Whether the actuator is saturated at t_s, with the force asked of it; a finished episode
  /// goes to `out`.
  void Add(double t_s, bool saturated, double command_N, std::vector<SaturationEpisode>& out);
  /// Closes an open episode into `out`.
  void Close(std::vector<SaturationEpisode>& out);

 private:
  std::string actuator_;
  bool open_{false};
  SaturationEpisode current_{};
};

/// The half car's episodes (front and rear actuator) from the samples' saturation flags.
class SaturationEpisodeSink final : public SampleSink {
 public:
  void Begin(const StreamInfo&) override {}
  void Consume(const Sample& s) override;
  /// Closes the open episodes and returns all, sorted by start time. Call once.
  std::vector<SaturationEpisode> Finish();

 private:
  SaturationTracker front_{"front"};
  SaturationTracker rear_{"rear"};
  std::vector<SaturationEpisode> episodes_;
};

/// Sorts episodes by start time (then actuator name, so that the order does not depend on the
/// order the trackers closed them).
void SortByStart(std::vector<SaturationEpisode>& episodes);

/// The time after a saturation episode in which an exit still counts as the episode's, s: an
/// error that the missing force pushed out crosses the bound a little after the force came
/// back. 0.1 s is two time constants of the slowest pole a PPF law here places (k1 = 21 1/s of
/// afppf-ftc's deployed design; back-ppf's 40 1/s is faster).
inline constexpr double kSaturationSettle_s = 0.1;

/// Whether an envelope exit is attributed to saturation: it begins while an actuator is
/// saturated or at most kSaturationSettle_s after an episode ends. An exit that begins later is
/// outside, however long it lasts into a later episode: a drift that a fault's edge saturates
/// in its middle was not caused by it.
bool DuringSaturation(const EnvelopeEpisode& exit, std::span<const SaturationEpisode> episodes);

/// The number of exits not attributed to saturation (DuringSaturation).
std::size_t ExitsOutsideSaturation(std::span<const EnvelopeEpisode> exits,
                                   std::span<const SaturationEpisode> episodes);

}  // namespace suspsim
