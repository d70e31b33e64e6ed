#pragma once
/// @file two_track.h
/// Roads with a left and a right track, for a car with two sides (the full car): the left track
/// is the road's own profile (road.h); the right one is the same profile, an ISO 8608 profile
/// of its own with a chosen coherence to the left (docs/model.md, "Two tracks"), or a measured
/// profile's second height column. The rear wheels follow the front ones on their side's track
/// by the wheelbase over the speed, as on one track.

#include <filesystem>
#include <optional>
#include <string_view>

#include "suspsim/road/road.h"

namespace suspsim {

/// How an ISO 8608 right track relates to the left one, through the coherence gamma(n) between
/// the two tracks' heights at spatial frequency n (the cross-spectrum over the auto-spectrum,
/// both tracks having the same; real for a surface symmetric in the lateral frequency, and in
/// MakeRightTrackCosines, whose common part keeps the left's phase):
///  - kIdentical: gamma = 1, the right track is the left track (the road of one track);
///  - kIndependent: gamma = 0, two independent profiles of the same class;
///  - kIsotropic: the road surface is an isotropic random field with the ISO profile spectrum
///    Gd(n) ~ n^-2 on every line (Dodds and Robson 1973; Robson 1979), which gives
///    gamma(n) = x K1(x), x = 2 pi n B, for tracks B apart (K1 the modified Bessel function of
///    the second kind): 1 at long wavelengths, falling to 0.5 at n B = 0.200 and to 0.1 at
///    n B = 0.512.
enum class TrackCoherence { kIdentical, kIndependent, kIsotropic };

/// The right track's relation to the left one.
struct RoadTracks {
  TrackCoherence coherence{TrackCoherence::kIdentical};
  /// B, the lateral distance of the two tracks (m); 0: the car's own (the full car's front
  /// track width)
  double track_width_m{0.0};
  bool operator==(const RoadTracks&) const = default;
};

/// gamma(n) of `coherence` for tracks `track_width_m` apart (see TrackCoherence), in [0, 1].
double TrackCoherenceAt(TrackCoherence coherence, double n_cycle_per_m,
                        double track_width_m) noexcept;

/// The right track's cosines to the left track's `left` = MakeIso8608Cosines(spec): per left
/// component i (amplitude A_i, frequency n_i, phase phi_i), a common part and an independent one,
///   gamma_i A_i cos(2 pi n_i s + phi_i) + sqrt(1 - gamma_i^2) A_i cos(2 pi n_i s + psi_i),
/// gamma_i = TrackCoherenceAt(n_i), so that each track has the ISO spectrum and their
/// cross-spectrum is gamma Gd (Liu, Wang, Shan and He 2015). The phases psi_i are the draws
/// num_components, ..., 2 num_components - 1 of the spec's generator (the left track has the
/// first num_components). A part with a zero weight is left out. kIdentical gives `left`.
/// Throws ValidationError (owner "RoadTracks") unless track_width_m is finite and > 0.
CosineSum MakeRightTrackCosines(const Iso8608Spec& spec, const CosineSum& left,
                                TrackCoherence coherence, double track_width_m);

/// A measured road of one or two tracks: `right` is present when the file has a second height
/// column.
struct MeasuredTracks {
  SampledRoad left;
  std::optional<SampledRoad> right;
};

/// Reads a measured road as LoadMeasuredRoad does (road.h), with rows of either
/// `distance_m,height_m` (one track: the right is absent) or
/// `distance_m,left_height_m,right_height_m` (two tracks, splined on the same grid). Every data
/// row has the first data row's number of fields; otherwise "FILE:LINE: ..." names the row.
MeasuredTracks LoadMeasuredTracks(const std::filesystem::path& csv_path, double speed_m_per_s,
                                  double wheelbase_m, double spacing_m = 0.05);
/// The same rules for CSV text in memory; `source_name` stands for FILE in the messages.
MeasuredTracks ParseMeasuredTracks(std::string_view csv_text, std::string_view source_name,
                                   double speed_m_per_s, double wheelbase_m,
                                   double spacing_m = 0.05);

}  // namespace suspsim
