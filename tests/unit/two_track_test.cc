// Roads of two tracks: the coherence model, the right track's synthesis (its spectrum, and its
// coherence to the left measured from the sampled profiles), measured files with two height
// columns, and the full car on them.
#include "suspsim/road/two_track.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/io/run_case.h"
#include "suspsim/scenario/scenario.h"

namespace suspsim {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kTwoPi = 2.0 * 3.141592653589793;

TEST(TrackCoherence, IsotropicRoadIsXTimesK1) {
  // gamma = x K1(x), x = 2 pi n B; reference values of x K1(x) from tables of K1
  // (K1(1) = 0.60190723019723, K1(0.5) = 1.65644112000330)
  const double width = 1.5;
  const auto at_x = [width](double x) {
    return TrackCoherenceAt(TrackCoherence::kIsotropic, x / (kTwoPi * width), width);
  };
  EXPECT_NEAR(at_x(1.0), 0.60190723019723, 1e-12);
  EXPECT_NEAR(at_x(0.5), 0.5 * 1.65644112000330, 1e-12);
  // long waves lift both tracks alike, short ones are independent
  EXPECT_DOUBLE_EQ(TrackCoherenceAt(TrackCoherence::kIsotropic, 0.0, width), 1.0);
  EXPECT_NEAR(at_x(1e-6), 1.0, 1e-10);
  EXPECT_LT(at_x(20.0), 1e-7);
  EXPECT_EQ(at_x(1e4), 0.0);
  // the half-coherence point quoted in two_track.h: n B = 0.200
  EXPECT_NEAR(TrackCoherenceAt(TrackCoherence::kIsotropic, 0.20008 / width, width), 0.5, 1e-4);
  // it falls monotonically
  double previous = 1.0;
  for (double x = 0.1; x < 10.0; x += 0.1) {
    EXPECT_LT(at_x(x), previous) << x;
    previous = at_x(x);
  }
  EXPECT_EQ(TrackCoherenceAt(TrackCoherence::kIdentical, 0.3, width), 1.0);
  EXPECT_EQ(TrackCoherenceAt(TrackCoherence::kIndependent, 0.3, width), 0.0);
}

Iso8608Spec LongSpec() {
  Iso8608Spec spec;
  spec.road_class = 'C';
  spec.length_m = 16000.0;
  spec.spacing_m = 0.25;
  spec.n_max_cycle_per_m = 1.0;
  spec.num_components = 1000;
  spec.seed = 7;
  return spec;
}

TEST(RightTrack, EachTrackKeepsTheIsoSpectrumAndTheCommonPartIsGamma) {
  const Iso8608Spec spec = LongSpec();
  const CosineSum left = MakeIso8608Cosines(spec);
  const double width = 1.5;
  EXPECT_EQ(MakeRightTrackCosines(spec, left, TrackCoherence::kIdentical, width), left);
  const CosineSum right = MakeRightTrackCosines(spec, left, TrackCoherence::kIsotropic, width);
  // per left component: a common part gamma A (the left's phase) and an own part
  // sqrt(1 - gamma^2) A, whose powers add up to the left's, A^2
  std::size_t j = 0;
  for (std::size_t i = 0; i < left.amplitude_m.size(); ++i) {
    const double n = left.frequency_cycle_per_m[i];
    const double gamma = TrackCoherenceAt(TrackCoherence::kIsotropic, n, width);
    double power = 0.0;
    bool common = false;
    while (j < right.amplitude_m.size() && right.frequency_cycle_per_m[j] == n) {
      if (right.phase_rad[j] == left.phase_rad[i]) {
        common = true;
        EXPECT_NEAR(right.amplitude_m[j], gamma * left.amplitude_m[i], 1e-15 * left.amplitude_m[i]);
      }
      power += right.amplitude_m[j] * right.amplitude_m[j];
      ++j;
    }
    EXPECT_EQ(common, gamma > 0.0) << i;
    EXPECT_NEAR(power, left.amplitude_m[i] * left.amplitude_m[i],
                1e-14 * left.amplitude_m[i] * left.amplitude_m[i])
        << i;
  }
  EXPECT_EQ(j, right.amplitude_m.size());
  // independent tracks share no phase with the left
  const CosineSum own = MakeRightTrackCosines(spec, left, TrackCoherence::kIndependent, width);
  ASSERT_EQ(own.phase_rad.size(), left.phase_rad.size());
  for (std::size_t i = 0; i < own.phase_rad.size(); ++i) {
    EXPECT_NE(own.phase_rad[i], left.phase_rad[i]);
    EXPECT_EQ(own.amplitude_m[i], left.amplitude_m[i]);
  }
  EXPECT_THAT([&] { MakeRightTrackCosines(spec, left, TrackCoherence::kIsotropic, 0.0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("track_width_m")));
}

/// Hann-windowed DFT coefficient of x[start .. start + segment) at bin k.
std::complex<double> WindowedBin(const std::vector<double>& x, std::size_t start,
                                 std::size_t segment, std::size_t k) {
  std::complex<double> a{};
  for (std::size_t q = 0; q < segment; ++q) {
    const double u = static_cast<double>(q) / static_cast<double>(segment);
    const double hann = 0.5 - 0.5 * std::cos(kTwoPi * u);
    a += hann * std::polar(1.0, -kTwoPi * static_cast<double>(k) * u) * x[start + q];
  }
  return a;
}

/// Welch's estimate of the real coherence Re S_LR / sqrt(S_LL S_RR) of two sampled tracks at
/// bin k of Hann-windowed segments with half overlap.
double EstimatedCoherence(const std::vector<double>& l, const std::vector<double>& r,
                          std::size_t segment, std::size_t k) {
  std::complex<double> s_lr{};
  double s_ll = 0.0;
  double s_rr = 0.0;
  for (std::size_t start = 0; start + segment <= l.size(); start += segment / 2) {
    const std::complex<double> a_l = WindowedBin(l, start, segment, k);
    const std::complex<double> a_r = WindowedBin(r, start, segment, k);
    s_lr += a_l * std::conj(a_r);
    s_ll += std::norm(a_l);
    s_rr += std::norm(a_r);
  }
  return s_lr.real() / std::sqrt(s_ll * s_rr);
}

/// What Welch's estimate at bin k of a segment of `segment` samples spaced `dx` tends to for the
/// construction of MakeRightTrackCosines, and its spread. Component i (amplitude A_i) enters
/// the bin with the window's power P_i at its frequency, so the cross-spectrum is
/// sum_i A_i^2 P_i (gamma_i + sqrt(1 - gamma_i^2) cos(phi_i - psi_i)): its mean weighs gamma
/// by w_i = A_i^2 P_i / sum_j A_j^2 P_j, and the random phases add a spread
/// sqrt(sum_i w_i^2 (1 - gamma_i^2) / 2) (few components in a bin: a wide spread).
struct WelchExpectation {
  double mean;
  double spread;
};
WelchExpectation ExpectedCoherence(const CosineSum& left, double width, std::size_t segment,
                                   double dx, std::size_t k) {
  const double length = static_cast<double>(segment) * dx;
  const double n_k = static_cast<double>(k) / length;
  std::vector<double> weight(left.amplitude_m.size());
  double total = 0.0;
  for (std::size_t i = 0; i < weight.size(); ++i) {
    std::complex<double> a{};
    const double offset = left.frequency_cycle_per_m[i] - n_k;
    for (std::size_t q = 0; q < segment; ++q) {
      const double u = static_cast<double>(q) / static_cast<double>(segment);
      a += (0.5 - 0.5 * std::cos(kTwoPi * u)) * std::polar(1.0, kTwoPi * offset * u * length);
    }
    weight[i] = left.amplitude_m[i] * left.amplitude_m[i] * std::norm(a);
    total += weight[i];
  }
  double mean = 0.0;
  double variance = 0.0;
  for (std::size_t i = 0; i < weight.size(); ++i) {
    const double gamma =
        TrackCoherenceAt(TrackCoherence::kIsotropic, left.frequency_cycle_per_m[i], width);
    const double w = weight[i] / total;
    mean += w * gamma;
    variance += w * w * (1.0 - gamma * gamma) / 2.0;
  }
  return {mean, std::sqrt(variance)};
}

TEST(RightTrack, TheSampledTracksHaveTheModelsCoherence) {
  // 16 km of class C on two tracks 1.5 m apart, sampled every 0.25 m, 10000 components: Welch's
  // estimate over 100 m segments at 0.05 ... 0.4 cycle/m is within 4 spreads of what the model
  // gives through that window (which is x K1(x) to within the window's width), and near 0 for
  // independent tracks. The spread of a finite cosine sum is that of its few components per
  // frequency bin (0.03 to 0.05 here).
  Iso8608Spec spec = LongSpec();
  spec.num_components = 10000;
  const CosineSum left = MakeIso8608Cosines(spec);
  const double width = 1.5;
  const SampledRoad l = MakeIso8608Road(spec, left);
  const SampledRoad iso =
      MakeIso8608Road(spec, MakeRightTrackCosines(spec, left, TrackCoherence::kIsotropic, width));
  const SampledRoad own =
      MakeIso8608Road(spec, MakeRightTrackCosines(spec, left, TrackCoherence::kIndependent, width));
  const std::size_t segment = 400;  // 100 m
  for (const std::size_t k : {5U, 10U, 20U, 40U}) {
    const double n = static_cast<double>(k) / 100.0;
    const WelchExpectation expected = ExpectedCoherence(left, width, segment, 0.25, k);
    const double model = TrackCoherenceAt(TrackCoherence::kIsotropic, n, width);
    EXPECT_NEAR(expected.mean, model, 0.05) << n;
    EXPECT_LT(expected.spread, 0.06) << n;
    EXPECT_NEAR(EstimatedCoherence(l.height_m, iso.height_m, segment, k), expected.mean,
                4.0 * expected.spread)
        << n;
    EXPECT_NEAR(EstimatedCoherence(l.height_m, own.height_m, segment, k), 0.0,
                4.0 * expected.spread / std::sqrt(0.5))
        << n;
  }
}

TEST(MeasuredTracks, ASecondHeightColumnIsTheRightTrack) {
  const std::string two = "distance_m,left_m,right_m\n0,0,0.01\n1,0.02,0.03\n2,0.01,-0.01\n";
  const MeasuredTracks t = ParseMeasuredTracks(two, "two.csv", 10.0, 2.7);
  ASSERT_TRUE(t.right.has_value());
  EXPECT_EQ(t.left.height_m, (std::vector<double>{0.0, 0.02, 0.01}));
  EXPECT_EQ(t.right->height_m, (std::vector<double>{0.01, 0.03, -0.01}));
  EXPECT_EQ(t.right->spacing_m, t.left.spacing_m);
  // one column: one track, as LoadMeasuredRoad reads it
  const std::string one = "0,0\n1,0.02\n2,0.01\n";
  const MeasuredTracks single = ParseMeasuredTracks(one, "one.csv", 10.0, 2.7);
  EXPECT_FALSE(single.right.has_value());
  EXPECT_EQ(single.left, ParseMeasuredRoad(one, "one.csv", 10.0, 2.7));
  // every row has the first row's fields, named with its line
  EXPECT_THAT([] { ParseMeasuredTracks("0,0,0\n1,0.02\n", "mixed.csv", 10.0, 2.7); },
              ThrowsMessage<std::runtime_error>(
                  HasSubstr("mixed.csv:2: expected 3 comma-separated fields "
                            "distance_m,left_height_m,right_height_m (as on line 1), found 2")));
  EXPECT_THAT([] { ParseMeasuredTracks("0,0,x\n1,0.02,0\n", "bad.csv", 10.0, 2.7); },
              ThrowsMessage<std::runtime_error>(HasSubstr("bad.csv:1: right height 'x'")));
  // a road of one track refuses the second column, saying who reads it
  EXPECT_THAT([&] { ParseMeasuredRoad(two, "two.csv", 10.0, 2.7); },
              ThrowsMessage<std::runtime_error>(
                  HasSubstr("two.csv:2: expected 2 comma-separated fields distance_m,height_m (a "
                            "second height column, the right track, is read for a car with two "
                            "tracks only")));
}

// The paper's full car, passive, on the class C road at 72 km/h for 4 s.
Scenario FullCarOnIsoC(TrackCoherence coherence) {
  Scenario s = BuiltinScenario("paper");
  s.model = VehicleModelKind::kFull;
  s.full.nominal = SymmetricFullCar(s.nominal, 400.0, 1.5, 1.5);  // I_x 400 kg m^2, 1.5 m tracks
  s.full.truth = s.full.nominal;
  s.faults = FaultSchedule{};
  s.controller.kind = ControllerKind::kPassive;
  Iso8608Spec iso;
  iso.road_class = 'C';
  iso.speed_m_per_s = 20.0;
  s.road = iso;
  s.road_tracks.coherence = coherence;
  s.simulation.duration_s = 4.0;
  s.metric_windows = {TimeWindow{"all", 0.0, 4.0}};
  return s;
}

TEST(FullCarOnTwoTracks, RollGrowsAsTheTracksDecorrelate) {
  // identical tracks do not roll the car at all; tracks of the isotropic road roll it, and
  // independent ones more, since they differ at every wavelength
  const auto roll = [](TrackCoherence c) {
    const CaseRun run = RunCase(FullCarOnIsoC(c));
    EXPECT_TRUE(run.status.ok()) << run.status.message;
    return run.report.model_windows.front().At("rms_phi_ddot_rad_per_s2");
  };
  const double identical = roll(TrackCoherence::kIdentical);
  const double isotropic = roll(TrackCoherence::kIsotropic);
  const double independent = roll(TrackCoherence::kIndependent);
  EXPECT_EQ(identical, 0.0);
  EXPECT_GT(isotropic, 1e-3);
  EXPECT_GT(independent, 1.2 * isotropic);
}

TEST(FullCarOnTwoTracks, AMeasuredFileOfTwoEqualColumnsIsTheRoadOfOneTrack) {
  // the same heights in both columns drive the car as the file of one column (to the last bit,
  // without any roll); a dip in the left column alone rolls it
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::filesystem::path one = dir / "suspsim_two_track_one.csv";
  const std::filesystem::path two = dir / "suspsim_two_track_two.csv";
  const std::filesystem::path dip = dir / "suspsim_two_track_dip.csv";
  {
    std::ofstream a(one), b(two), c(dip);
    for (int k = 0; k <= 400; ++k) {
      const double x = 0.25 * k;
      const double h = 0.01 * std::sin(kTwoPi * x / 13.5);
      const double left_dip = std::abs(x - 40.0) < 0.75 ? -0.02 : 0.0;
      a << x << ',' << h << '\n';
      b << x << ',' << h << ',' << h << '\n';
      c << x << ',' << h + left_dip << ',' << h << '\n';
    }
  }
  Scenario s = FullCarOnIsoC(TrackCoherence::kIdentical);  // passive
  const auto run = [&s](const std::filesystem::path& csv) {
    s.road = MeasuredRoadConfig{.csv_path = csv, .speed_m_per_s = 15.0, .spacing_m = 0.05};
    CaseOptions keep;
    keep.keep_trajectory = true;
    CaseRun r = RunCase(s, keep);
    EXPECT_TRUE(r.status.ok()) << r.status.message;
    return r;
  };
  const CaseRun a = run(one);
  const CaseRun b = run(two);
  const CaseRun c = run(dip);
  EXPECT_EQ(a.model_trajectory.values, b.model_trajectory.values);
  for (double phi : b.model_trajectory.Column("phi_rad")) ASSERT_EQ(phi, 0.0);
  EXPECT_GT(c.report.model_windows.front().At("peak_phi_dot_rad_per_s"), 1e-6);
  std::filesystem::remove(one);
  std::filesystem::remove(two);
  std::filesystem::remove(dip);
}

TEST(FullCarOnTwoTracks, TheKeysAreTheFullCarsAndNeedASynthesisedRoad) {
  Scenario s = FullCarOnIsoC(TrackCoherence::kIsotropic);
  EXPECT_NO_THROW(Validate(s));
  s.road = BumpRoad{};
  EXPECT_THAT([&] { Validate(s); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("road.coherence")));
  s = FullCarOnIsoC(TrackCoherence::kIdentical);
  s.road_tracks.track_width_m = 2.0;  // no effect on identical tracks: refused, not ignored
  EXPECT_THAT([&] { Validate(s); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("road.track_width_m = 2")));
  s.road_tracks.track_width_m = -1.0;
  EXPECT_THAT([&] { Validate(s); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("road.track_width_m")));
  Scenario half = BuiltinScenario("paper");
  half.road_tracks.coherence = TrackCoherence::kIndependent;
  EXPECT_THAT([&] { Validate(half); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("the full car's")));
}

}  // namespace
}  // namespace suspsim
