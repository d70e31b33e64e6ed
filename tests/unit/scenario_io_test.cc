// Tests of the scenario files (scenario_io.h, field_list.h): round trips of the built-in and of
// every shipped scenario, exact number formatting, the documented defaults, provenance, and
// the bad-input suite of tests/scenarios_bad (each file's first line: "# expect: MESSAGE").
#include "suspsim/io/scenario_io.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "suspsim/control/controller_config.h"
#include "suspsim/scenario/field_list.h"

namespace suspsim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const fs::path kSourceDir = SUSPSIM_SOURCE_DIR;

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> TomlFiles(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".toml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The smallest valid file: the three required keys.
constexpr std::string_view kMinimal = R"(name = "minimal"
[road]
type = "sine"
[controller]
kind = "passive"
)";

// The message of the ScenarioError that loading `toml` throws ("" if none).
std::string LoadError(std::string_view toml, std::string_view name = "t.toml") {
  try {
    (void)LoadScenarioString(toml, name);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioIo, BuiltinPaperRoundTripsExactly) {
  const Scenario paper = BuiltinScenario("paper");
  const std::string dumped = SaveScenarioToString(paper);
  const Scenario loaded = LoadScenarioString(dumped, "paper.toml");
  EXPECT_EQ(loaded.nominal, paper.nominal);
  EXPECT_EQ(loaded.truth, paper.truth);
  EXPECT_EQ(loaded.road, paper.road);
  EXPECT_EQ(loaded.faults, paper.faults);
  EXPECT_EQ(loaded.controller, paper.controller);
  EXPECT_EQ(loaded.simulation, paper.simulation);
  EXPECT_EQ(loaded.metric_windows, paper.metric_windows);
  EXPECT_EQ(loaded.provenance, paper.provenance);
  EXPECT_TRUE(loaded == paper);
  EXPECT_EQ(SaveScenarioToString(loaded), dumped);
}

TEST(ScenarioIo, ShippedPaperTomlIsTheBuiltinDump) {
  const fs::path file = kSourceDir / "scenarios" / "paper.toml";
  EXPECT_EQ(ReadText(file), SaveScenarioToString(BuiltinScenario("paper")))
      << "regenerate with: suspsim dump paper > scenarios/paper.toml";
  EXPECT_TRUE(LoadScenarioFile(file) == BuiltinScenario("paper"));
}

TEST(ScenarioIo, EveryShippedScenarioRoundTrips) {
  const auto files = TomlFiles(kSourceDir / "scenarios");
  ASSERT_GE(files.size(), 5u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const Scenario once = LoadScenarioFile(file);
    EXPECT_EQ(once.name, file.stem().string());
    const std::string dumped = SaveScenarioToString(once);
    const Scenario twice = LoadScenarioString(dumped, "elsewhere/dumped.toml");
    EXPECT_TRUE(twice == once);
    EXPECT_EQ(SaveScenarioToString(twice), dumped);
  }
}

TEST(ScenarioIo, ShippedScenariosSayWhatTheyPromise) {
  const fs::path dir = kSourceDir / "scenarios";
  const Scenario paper = BuiltinScenario("paper");

  const Scenario bump = LoadScenarioFile(dir / "bump.toml");
  const auto* b = std::get_if<BumpRoad>(&bump.road);
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->height_m, 0.1);
  EXPECT_EQ(b->length_m, 5.0);
  EXPECT_EQ(b->speed_m_per_s, 45.0 * kKmPerHourToMPerS);
  EXPECT_EQ(b->start_s, 0.5);
  EXPECT_EQ(bump.simulation.duration_s, 5.0);
  EXPECT_TRUE(bump.faults.empty());
  EXPECT_EQ(bump.controller.kind, ControllerKind::kBacksteppingPpf);
  EXPECT_EQ(bump.nominal, paper.nominal);
  EXPECT_EQ(bump.truth, paper.truth);

  const Scenario iso = LoadScenarioFile(dir / "iso8608_c_72kmh.toml");
  const auto* i = std::get_if<Iso8608Spec>(&iso.road);
  ASSERT_NE(i, nullptr);
  EXPECT_EQ(i->road_class, 'C');
  EXPECT_EQ(i->speed_m_per_s, 72.0 * kKmPerHourToMPerS);
  EXPECT_EQ(i->seed, 1u);
  EXPECT_EQ(iso.simulation.duration_s, 15.0);

  const Scenario measured = LoadScenarioFile(dir / "measured_road.toml");
  const auto* m = std::get_if<MeasuredRoadConfig>(&measured.road);
  ASSERT_NE(m, nullptr);
  EXPECT_TRUE(m->csv_path.is_absolute());
  EXPECT_EQ(m->csv_path, (dir / "roads" / "example_measured_road.csv").lexically_normal());

  const Scenario fault = LoadScenarioFile(dir / "physical_fault.toml");
  ASSERT_EQ(fault.faults.front.size(), 1u);
  EXPECT_EQ(fault.faults.front[0], (FaultWindow{5.0, 10.0, 0.5, 200.0}));
  EXPECT_TRUE(fault.faults.heave.empty() && fault.faults.pitch.empty() &&
              fault.faults.rear.empty());
  EXPECT_EQ(fault.controller.kind, ControllerKind::kBacksteppingPpf);
}

TEST(ScenarioIo, NumbersRoundTripBitForBit) {
  // Random finite doubles over the whole exponent range, through save and load.
  std::mt19937_64 bits(20240601);
  Scenario s = BuiltinScenario("paper");
  for (int trial = 0; trial < 300; ++trial) {
    for (double& x : s.initial_state) {
      do {
        x = std::bit_cast<double>(bits());
      } while (!std::isfinite(x));
    }
    s.road = SineRoad{std::bit_cast<double>(bits() >> 2), 2.0, -0.0};
    const Scenario loaded = LoadScenarioString(SaveScenarioToString(s), "random.toml");
    for (std::size_t k = 0; k < s.initial_state.size(); ++k) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(loaded.initial_state[k]),
                std::bit_cast<std::uint64_t>(s.initial_state[k]))
          << s.initial_state[k];
    }
    ASSERT_TRUE(loaded.road == s.road);
    ASSERT_TRUE(std::signbit(std::get<SineRoad>(loaded.road).rear_phase_rad));
  }
}

TEST(ScenarioIo, FloatsAreAlwaysWrittenAsTomlFloats) {
  Scenario s = BuiltinScenario("paper");
  s.truth.sprung_mass_kg = 1350.0;
  s.provenance.clear();
  const std::string out = SaveScenarioToString(s);
  EXPECT_THAT(out, HasSubstr("sprung_mass_kg = 1350.0\n"));
  EXPECT_THAT(out, HasSubstr("relative_tolerance = 1e-09\n"));
  EXPECT_THAT(out, HasSubstr("wall_time_budget_s = 0.0\n"));
}

TEST(ScenarioIo, MissingKeysTakeThePaperNominalValues) {
  const Scenario s = LoadScenarioString(kMinimal, "minimal.toml");
  const Scenario paper = BuiltinScenario("paper");
  EXPECT_EQ(s.name, "minimal");
  EXPECT_EQ(s.description, "");
  EXPECT_EQ(s.nominal, paper.nominal);
  EXPECT_EQ(s.truth, paper.nominal);  // the plant is the model unless the file says otherwise
  EXPECT_EQ(s.arms, MomentArms::kConstant);
  EXPECT_EQ(s.road, RoadConfig{SineRoad{}});
  EXPECT_TRUE(s.faults.empty());
  EXPECT_EQ(s.controller.kind, ControllerKind::kPassive);
  EXPECT_EQ(s.controller.backstepping, paper.controller.backstepping);
  EXPECT_EQ(s.controller.backstepping_ppf, paper.controller.backstepping_ppf);
  EXPECT_EQ(s.controller.afppf, paper.controller.afppf);
  EXPECT_EQ(s.simulation, paper.simulation);
  EXPECT_EQ(s.initial_state, paper.initial_state);
  EXPECT_EQ(s.heave_envelope, paper.heave_envelope);
  EXPECT_EQ(s.pitch_envelope, paper.pitch_envelope);
  EXPECT_EQ(s.actuators, ActuatorConfig{});
  EXPECT_EQ(s.sensors, SensorConfig{});
  ASSERT_EQ(s.metric_windows.size(), 1u);
  EXPECT_EQ(s.metric_windows[0], (TimeWindow{"all", 0.0, 15.0}));
  EXPECT_TRUE(s.provenance.empty());
}

TEST(ScenarioIo, TruthDefaultsToNominalKeyByKey) {
  const Scenario s = LoadScenarioString(std::string(kMinimal) + R"(
[plant.nominal]
sprung_mass_kg = 1000
spring_front_N_per_m = 20000.0
[plant.truth]
spring_front_N_per_m = 22000.0
[simulation]
duration_s = 4.0
)",
                                        "t.toml");
  EXPECT_EQ(s.nominal.sprung_mass_kg, 1000.0);  // an integer is a number too
  EXPECT_EQ(s.truth.sprung_mass_kg, 1000.0);
  EXPECT_EQ(s.truth.spring_front_N_per_m, 22000.0);
  EXPECT_EQ(s.truth.pitch_inertia_kg_m2, 600.0);
  ASSERT_EQ(s.metric_windows.size(), 1u);
  EXPECT_EQ(s.metric_windows[0].end_s, 4.0);  // the default window is the whole run
}

TEST(ScenarioIo, ProvenanceIsReadAndWrittenBack) {
  const Scenario s = LoadScenarioString(
      "initial_state = [0.01, 0, 0, 0, 0, 0, { value = 0.0, source = \"paper\" }, 0]\n" +
          std::string(kMinimal) + R"(
[plant.truth]
sprung_mass_kg = { value = 1350.0, source = "measured" }
pitch_inertia_kg_m2 = { value = 675, source = "assumed" }
)",
      "t.toml");
  EXPECT_EQ(s.truth.sprung_mass_kg, 1350.0);
  EXPECT_EQ(s.truth.pitch_inertia_kg_m2, 675.0);
  EXPECT_EQ(s.initial_state[kZs], 0.01);
  const std::map<std::string, std::string> expected{{"plant.truth.sprung_mass_kg", "measured"},
                                                    {"plant.truth.pitch_inertia_kg_m2", "assumed"},
                                                    {"initial_state.z_ur_m", "paper"}};
  EXPECT_EQ(s.provenance, expected);
  EXPECT_EQ(ScenarioProvenance(s), expected);
  const std::string out = SaveScenarioToString(s);
  EXPECT_THAT(out, HasSubstr("sprung_mass_kg = { value = 1350.0, source = \"measured\" }\n"));
  EXPECT_THAT(out, HasSubstr("z_ur_m = { value = 0.0, source = \"paper\" }\n"));
  EXPECT_THAT(out, HasSubstr("z_s_m = 0.01\n"));
}

TEST(ScenarioIo, PaperProvenanceFollowsTheSpec) {
  const auto p = ScenarioProvenance(BuiltinScenario("paper"));
  EXPECT_EQ(p.at("plant.nominal.sprung_mass_kg"), "paper");
  EXPECT_EQ(p.at("plant.truth.sprung_mass_kg"), "assumed");
  EXPECT_EQ(p.at("plant.truth.tire_stiffness_front_N_per_m"), "paper");
  EXPECT_EQ(p.at("plant.nominal.stroke_limit_m"), "assumed");
  EXPECT_EQ(p.at("road.amplitude_m"), "paper");
  EXPECT_EQ(p.at("faults.heave[0].effectiveness"), "paper");
  EXPECT_EQ(p.at("faults.heave[0].bias"), "assumed");
  EXPECT_EQ(p.at("faults.pitch[0].bias"), "assumed");
  EXPECT_EQ(p.at("controller.afppf.kappa1_per_s"), "paper");
  EXPECT_EQ(p.at("controller.back_ppf.heave.beta_upper"), "paper");
  EXPECT_EQ(p.at("controller.afppf.heave.beta_upper"), "assumed");
  EXPECT_EQ(p.at("simulation.duration_s"), "assumed");
  EXPECT_EQ(p.at("initial_state.z_s_m"), "assumed");
  EXPECT_FALSE(p.contains("simulation.relative_tolerance"));
  EXPECT_FALSE(p.contains("envelope.heave.eta_clamp_fraction"));
  for (const auto& [key, source] : p) {  // only the paper's controllers have paper gains
    if (!key.starts_with("controller.")) continue;
    EXPECT_TRUE(key.starts_with("controller.backstepping.") ||
                key.starts_with("controller.back_ppf.") || key.starts_with("controller.afppf."))
        << key;
  }
}

TEST(ScenarioIo, ProvenanceOfRemovedValuesIsDropped) {
  Scenario s = BuiltinScenario("paper");
  s.faults = FaultSchedule{};
  const auto p = ScenarioProvenance(s);
  EXPECT_FALSE(p.contains("faults.heave[0].bias"));
  EXPECT_TRUE(p.contains("plant.truth.sprung_mass_kg"));
}

TEST(ScenarioIo, InitialStateAsArrayOrTable) {
  const Scenario a = LoadScenarioString(
      "initial_state = [0.01, 0, 0.02, 0, 0, 0, 0, -0.5]\n" + std::string(kMinimal), "a.toml");
  const Scenario t = LoadScenarioString(std::string(kMinimal) + R"(
[initial_state]
z_s_m = 0.01
psi_rad = 0.02
z_ur_dot_m_per_s = -0.5
)",
                                        "t.toml");
  EXPECT_EQ(a.initial_state, t.initial_state);
  EXPECT_EQ(a.initial_state[kPitch], 0.02);
}

TEST(ScenarioIo, RelativeCsvPathIsTakenFromTheFilesFolder) {
  const std::string toml = R"(name = "m"
[road]
type = "measured"
csv_path = "roads/example_measured_road.csv"
[controller]
kind = "passive"
)";
  const fs::path folder = kSourceDir / "scenarios";
  const Scenario s = LoadScenarioString(toml, (folder / "inline.toml").string());
  EXPECT_EQ(std::get<MeasuredRoadConfig>(s.road).csv_path,
            (folder / "roads" / "example_measured_road.csv").lexically_normal());
}

TEST(ScenarioIo, StringsAreEscaped) {
  Scenario s = BuiltinScenario("paper");
  s.description = "quote \" backslash \\ newline \n tab \t bell \x07 unicode \xc2\xb5";
  const Scenario loaded = LoadScenarioString(SaveScenarioToString(s), "s.toml");
  EXPECT_EQ(loaded.description, s.description);
}

TEST(ScenarioIo, EveryRoadTypeRoundTrips) {
  for (const RoadConfig& road :
       {RoadConfig{FlatRoad{}}, RoadConfig{SineRoad{0.05, 1.5, 0.0}},
        RoadConfig{BumpRoad{0.08, 3.0, 10.0, 1.0, 2.7}},
        RoadConfig{Iso8608Spec{'D', 25.0, 500.0, 2.7, 7, 0.02, 2.0, 500, 0.1}},
        RoadConfig{MeasuredRoadConfig{
            kSourceDir / "scenarios" / "roads" / "example_measured_road.csv", 12.0, 0.1}}}) {
    Scenario s = BuiltinScenario("paper");
    s.road = road;
    const Scenario loaded = LoadScenarioString(SaveScenarioToString(s), "r.toml");
    EXPECT_TRUE(loaded.road == road) << SaveScenarioToString(s);
  }
}

TEST(ScenarioIo, ControllerNamesMatchTheCatalogue) {
  const auto catalogue = ControllerCatalogue();
  ASSERT_EQ(catalogue.size(), kControllerKindNames.size());
  for (std::size_t i = 0; i < catalogue.size(); ++i) {
    EXPECT_EQ(catalogue[i].kind, kControllerKindNames[i].value);
    EXPECT_EQ(catalogue[i].name, kControllerKindNames[i].name);
  }
}

TEST(ScenarioIo, KeysAreUniqueAndCarryTheirPath) {
  const auto keys = ScenarioNumericKeys(BuiltinScenario("paper"));
  const std::set<std::string> unique(keys.begin(), keys.end());
  EXPECT_EQ(unique.size(), keys.size());
  EXPECT_TRUE(unique.contains("plant.truth.sprung_mass_kg"));
  EXPECT_TRUE(unique.contains("faults.pitch[0].bias"));
  EXPECT_TRUE(unique.contains("controller.back_ppf.pitch.delta_0"));
  EXPECT_TRUE(unique.contains("sensors.noise_std.psi_rad"));
  EXPECT_TRUE(unique.contains("metrics.windows[3].end_s"));
}

TEST(ScenarioIo, ResolvesNamesAndFiles) {
  EXPECT_TRUE(ResolveScenario("paper") == BuiltinScenario("paper"));
  EXPECT_EQ(ResolveScenario((kSourceDir / "scenarios" / "bump.toml").string()).name, "bump");
  EXPECT_THROW((void)ResolveScenario("no-such-scenario"), std::invalid_argument);
  try {
    (void)ResolveScenario("/no/such/file.toml");
    ADD_FAILURE() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(), "/no/such/file.toml: cannot open; allowed: a readable TOML file");
  }
}

TEST(ScenarioIo, ErrorCarriesFileLineAndKey) {
  try {
    (void)LoadScenarioString(std::string(kMinimal) + "[simulation]\nduration_s = -1.0\n",
                             "dir/e.toml");
    ADD_FAILURE() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), "dir/e.toml");
    EXPECT_EQ(e.line(), 7);
    EXPECT_EQ(e.key(), "simulation.duration_s");
    EXPECT_STREQ(e.what(), "dir/e.toml:7: simulation.duration_s: value -1: must be finite and > 0");
  }
}

TEST(ScenarioIo, AStringIsNotAScenario) {
  EXPECT_THAT(LoadError("name = \"x\"\n[road]\ntype = 3\n"),
              StartsWith("t.toml:3: road.type: expected a string, found an integer"));
  EXPECT_EQ(LoadError(kMinimal), "");
}

// Each file of tests/scenarios_bad is one broken scenario; its first line says the exact
// message, with {dir} for the folder.
TEST(ScenarioIo, BadInputSuiteGivesTheExactMessages) {
  const fs::path dir = kSourceDir / "tests" / "scenarios_bad";
  const auto files = TomlFiles(dir);
  ASSERT_GE(files.size(), 25u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    std::ifstream in(file);
    std::string first;
    std::getline(in, first);
    constexpr std::string_view kTag = "# expect: ";
    ASSERT_THAT(first, StartsWith(kTag));
    std::string expected = first.substr(kTag.size());
    for (std::size_t at; (at = expected.find("{dir}")) != std::string::npos;) {
      expected.replace(at, 5, dir.string());
    }
    // FILE:LINE: key: ... with FILE the path as given
    ASSERT_THAT(expected, StartsWith(file.filename().string() + ":"));
    try {
      (void)LoadScenarioFile(file);
      ADD_FAILURE() << "loaded without error";
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.what(), (dir / expected).string());
      EXPECT_GT(e.line(), 0);
      EXPECT_FALSE(e.key().empty());
      EXPECT_THAT(expected, HasSubstr(fmt::format(":{}: {}: ", e.line(), e.key())));
    }
  }
}

}  // namespace
}  // namespace suspsim
