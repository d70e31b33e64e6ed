// The quarter and the full car through the same front door as the half car (RunCase with a
// scenario): the symmetric full car on equal tracks runs the half car's trajectory for every
// controller they share, with and without the faults, virtual and physical; scenario files of
// the other models load, save and refuse another model's keys; the metrics follow the columns.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/io/run_case.h"
#include "suspsim/io/scenario_io.h"
#include "suspsim/vehicle/half_car.h"

namespace suspsim {
namespace {

constexpr double kRollInertia = 400.0;
constexpr double kTrack = 1.5;

// The paper's scenario as the symmetric full car: each axle's values shared by its two corners.
Scenario AsFullCar(const Scenario& half) {
  Scenario full = half;
  full.model = VehicleModelKind::kFull;
  full.full.nominal = SymmetricFullCar(half.nominal, kRollInertia, kTrack, kTrack);
  full.full.truth = SymmetricFullCar(half.truth, kRollInertia, kTrack, kTrack);
  const HalfCarState& x = half.initial_state;
  full.full.initial_state = {x[kZs],  x[kZsDot],  x[kPitch],  x[kPitchDot], 0.0,
                             0.0,     x[kZuf],    x[kZufDot], x[kZuf],      x[kZufDot],
                             x[kZur], x[kZurDot], x[kZur],    x[kZurDot]};
  return full;
}

// max |a - b| over max |b| (b's scale), of two equally long series.
double RelativeError(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double scale = 0.0;
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    scale = std::max(scale, std::abs(b[i]));
    worst = std::max(worst, std::abs(a[i] - b[i]));
  }
  return scale > 0.0 ? worst / scale : worst;
}

std::vector<double> HalfColumn(const Trajectory& t, int state) {
  std::vector<double> out;
  for (const Sample& s : t.samples) out.push_back(s.x[static_cast<std::size_t>(state)]);
  return out;
}

struct Case {
  ControllerKind kind;
  const char* faults;  // "none", "virtual", "physical"
  MomentArms arms{MomentArms::kConstant};
};

class FullCarIsTheHalfCar : public ::testing::TestWithParam<Case> {};

TEST_P(FullCarIsTheHalfCar, HeavePitchAndEachAxleTo1e9) {
  Scenario half = BuiltinScenario("paper");
  half.controller.kind = GetParam().kind;
  half.arms = GetParam().arms;
  half.simulation.duration_s = 8.0;
  half.metric_windows = {TimeWindow{"all", 0.0, 8.0}};
  const std::string faults = GetParam().faults;
  if (faults == "none") half.faults = FaultSchedule{};
  if (faults == "physical") {
    half.faults = FaultSchedule{};
    half.faults.front = {FaultWindow{2.0, 5.0, 0.5, 200.0}};
    half.faults.rear = {FaultWindow{3.0, 6.0, 0.7, -150.0}};
  }
  const Scenario full = AsFullCar(half);
  CaseOptions keep;
  keep.keep_trajectory = true;
  const CaseRun h = RunCase(half, keep);
  const CaseRun f = RunCase(full, keep);
  // both reach the end, or both stop at the same sample for the same reason (groundhook alone
  // drives the paper's road into a deflection beyond the validity limit)
  ASSERT_EQ(f.status.reason, h.status.reason) << f.status.message << " / " << h.status.message;
  EXPECT_EQ(f.status.t_s, h.status.t_s);
  const ColumnTrajectory& t = f.model_trajectory;
  ASSERT_EQ(t.num_rows(), h.trajectory.samples.size());
  EXPECT_LT(RelativeError(t.Column("z_s_m"), HalfColumn(h.trajectory, kZs)), 1e-9);
  EXPECT_LT(RelativeError(t.Column("theta_rad"), HalfColumn(h.trajectory, kPitch)), 1e-9);
  for (const char* corner : {"z_u_fl_m", "z_u_fr_m"}) {
    EXPECT_LT(RelativeError(t.Column(corner), HalfColumn(h.trajectory, kZuf)), 1e-9) << corner;
  }
  for (const char* corner : {"z_u_rl_m", "z_u_rr_m"}) {
    EXPECT_LT(RelativeError(t.Column(corner), HalfColumn(h.trajectory, kZur)), 1e-9) << corner;
  }
  // no roll at all: the two sides are the same to the last bit
  for (double phi : t.Column("phi_rad")) ASSERT_EQ(phi, 0.0);
  // and the metrics agree where both models have them
  const WindowMetrics& hm = h.report.windows.front();
  const ModelWindowMetrics& fm = f.report.model_windows.front();
  EXPECT_NEAR(fm.At("rms_z_s_ddot_m_per_s2"), hm.rms_zs_ddot_m_per_s2,
              1e-8 * hm.rms_zs_ddot_m_per_s2 + 1e-15);
  EXPECT_NEAR(fm.At("wk_rms_z_s_ddot_m_per_s2"), hm.wk_rms_zs_ddot_m_per_s2,
              1e-8 * hm.wk_rms_zs_ddot_m_per_s2 + 1e-15);
  EXPECT_NEAR(fm.At("peak_rtf_fl"), hm.peak_abs_rtf_front, 1e-8 * hm.peak_abs_rtf_front);
  EXPECT_NEAR(fm.At("peak_rsd_rr"), hm.peak_abs_rsd_rear, 1e-8 * hm.peak_abs_rsd_rear);
  EXPECT_EQ(f.report.envelope_exits.size(), h.report.envelope_exits.size());
}

INSTANTIATE_TEST_SUITE_P(
    SharedControllers, FullCarIsTheHalfCar,
    ::testing::Values(
        Case{ControllerKind::kPassive, "virtual"}, Case{ControllerKind::kBackstepping, "none"},
        Case{ControllerKind::kBackstepping, "virtual"},
        Case{ControllerKind::kBackstepping, "physical"},
        Case{ControllerKind::kBackstepping, "virtual", MomentArms::kExactCos},
        Case{ControllerKind::kSkyhook, "physical", MomentArms::kExactCos},
        Case{ControllerKind::kBacksteppingPpf, "none"},
        Case{ControllerKind::kBacksteppingPpf, "virtual"},
        Case{ControllerKind::kBacksteppingPpf, "physical", MomentArms::kExactCos},
        Case{ControllerKind::kSkyhook, "none"}, Case{ControllerKind::kSkyhook, "virtual"},
        Case{ControllerKind::kGroundhook, "virtual"}, Case{ControllerKind::kHybrid, "none"},
        Case{ControllerKind::kHybrid, "physical"}, Case{ControllerKind::kAfppfPrinted, "none"},
        Case{ControllerKind::kAfppfPrinted, "virtual"}, Case{ControllerKind::kAfppf, "none"},
        Case{ControllerKind::kAfppf, "virtual"},
        Case{ControllerKind::kAfppf, "physical", MomentArms::kExactCos},
        Case{ControllerKind::kAfppfFtc, "none"}, Case{ControllerKind::kAfppfFtc, "virtual"},
        Case{ControllerKind::kAfppfFtc, "physical"}),
    [](const ::testing::TestParamInfo<Case>& param) {
      std::string name(ControllerName(param.param.kind));
      std::replace(name.begin(), name.end(), '-', '_');  // gtest names are identifiers
      return name + "_" + param.param.faults +
             (param.param.arms == MomentArms::kExactCos ? "_exact_arms" : "");
    });

TEST(FullCarRun, AFaultOnOneSideRollsTheCar) {
  // the check above cannot see roll; an asymmetric car (a stiffer front-left spring, a front
  // anti-roll bar) on the paper's road with its faults does, and the roll stays bounded
  Scenario s = AsFullCar(BuiltinScenario("paper"));
  s.controller.kind = ControllerKind::kBackstepping;
  s.full.truth.spring_N_per_m[kFrontLeft] *= 1.3;
  s.full.truth.anti_roll_front_N_per_m = 8000.0;
  s.simulation.duration_s = 6.0;
  s.metric_windows = {TimeWindow{"all", 0.0, 6.0}};
  CaseOptions keep;
  keep.keep_trajectory = true;
  const CaseRun f = RunCase(s, keep);
  ASSERT_TRUE(f.status.ok()) << f.status.message;
  const double peak_roll = f.report.model_windows.front().At("peak_phi_rad");
  EXPECT_GT(peak_roll, 1e-6);  // it rolls: the stiffer corner pushes harder
  EXPECT_LT(peak_roll, 0.01);  // and backstepping's roll channel holds it
}

// The paper's full car without its faults, `duration_s` long, one window over all of it.
Scenario PaperFullCar(ControllerKind kind, double duration_s) {
  Scenario s = AsFullCar(BuiltinScenario("paper"));
  s.controller.kind = kind;
  s.faults = FaultSchedule{};
  s.simulation.duration_s = duration_s;
  s.metric_windows = {TimeWindow{"all", 0.0, duration_s}};
  return s;
}

CaseRun RunKept(const Scenario& s) {
  CaseOptions keep;
  keep.keep_trajectory = true;
  return RunCase(s, keep);
}

TEST(FullCarRun, ACornerFaultActsOnItsCornerAlone) {
  // in the window, the failing corner delivers mu F + phi of what it was asked, the others all of
  // it; and a fault of the front axle is the same as that fault on both front corners with half
  // the bias each (the same arithmetic, so to the last bit)
  Scenario s = PaperFullCar(ControllerKind::kBackstepping, 4.0);
  s.corner_faults.corners[kFrontLeft] = {FaultWindow{1.0, 3.0, 0.5, 200.0}};
  const CaseRun run = RunKept(s);
  ASSERT_TRUE(run.status.ok()) << run.status.message;
  const ColumnTrajectory& t = run.model_trajectory;
  const std::vector<double> time = t.Column("t_s");
  const std::vector<double> asked_fl = t.Column("F_cmd_fl_N"), got_fl = t.Column("F_fl_N");
  const std::vector<double> asked_fr = t.Column("F_cmd_fr_N"), got_fr = t.Column("F_fr_N");
  int inside = 0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    const bool faulty = time[i] >= 1.0 && time[i] < 3.0;
    inside += faulty ? 1 : 0;
    EXPECT_EQ(got_fl[i], faulty ? 0.5 * asked_fl[i] + 200.0 : asked_fl[i]) << time[i];
    EXPECT_EQ(got_fr[i], asked_fr[i]) << time[i];
  }
  EXPECT_EQ(inside, 2000);
  EXPECT_GT(run.report.model_windows.front().At("peak_phi_rad"), 1e-5);  // it rolls

  Scenario axle = s;
  axle.corner_faults = CornerFaults{};
  axle.faults.front = {FaultWindow{1.0, 3.0, 0.5, 400.0}};
  Scenario corners = s;
  corners.corner_faults.corners[kFrontLeft] = {FaultWindow{1.0, 3.0, 0.5, 200.0}};
  corners.corner_faults.corners[kFrontRight] = {FaultWindow{1.0, 3.0, 0.5, 200.0}};
  const CaseRun a = RunKept(axle);
  const CaseRun c = RunKept(corners);
  EXPECT_EQ(a.model_trajectory.values, c.model_trajectory.values);
}

TEST(FullCarRun, ABumpUnderOneSideRollsTheCarThatWay) {
  // the bump lifts the left wheels: the left body corner rises more than the right, i.e. the car
  // rolls with phi > 0 (phi > 0 lowers the right side) while the left wheels are on the bump
  Scenario s = PaperFullCar(ControllerKind::kPassive, 3.0);
  s.road = BumpRoad{};
  s.road_sides = RoadSides::kLeft;
  const CaseRun run = RunKept(s);
  ASSERT_TRUE(run.status.ok()) << run.status.message;
  const ColumnTrajectory& t = run.model_trajectory;
  const std::vector<double> right_road = t.Column("z_r_fr_m");
  EXPECT_TRUE(std::all_of(right_road.begin(), right_road.end(), [](double z) { return z == 0.0; }));
  const std::vector<double> left_road = t.Column("z_r_fl_m");
  EXPECT_NEAR(*std::max_element(left_road.begin(), left_road.end()), BumpRoad{}.height_m, 1e-6);
  const std::vector<double> phi = t.Column("phi_rad");
  EXPECT_GT(*std::max_element(phi.begin(), phi.end()), 1e-3);
  // on the half car the same key is refused: it has one track per axle
  Scenario half = BuiltinScenario("paper");
  half.road_sides = RoadSides::kLeft;
  EXPECT_THROW(Validate(half), std::invalid_argument);
}

TEST(FullCarRun, RollOutsideItsEnvelopeIsReportedAsRoll) {
  // the PPF laws regulate roll in the pitch channel's envelope, and the run reports roll's exits
  // under its own name: a bump under the left wheels of the passive car leaves a narrow envelope,
  // while on the same bump under both sides roll stays exactly 0 and never leaves it
  Scenario s = PaperFullCar(ControllerKind::kPassive, 3.0);
  s.road = BumpRoad{};
  s.pitch_envelope.delta = {.delta_0 = 1e-3, .delta_inf = 1e-4, .rate_per_s = 1.2};
  s.road_sides = RoadSides::kLeft;
  const CaseRun one_side = RunCase(s);
  ASSERT_TRUE(one_side.status.ok()) << one_side.status.message;
  const auto rolls = [](const CaseRun& run) {
    return std::count_if(run.report.envelope_exits.begin(), run.report.envelope_exits.end(),
                         [](const EnvelopeEpisode& e) { return e.channel == "roll"; });
  };
  EXPECT_GE(rolls(one_side), 1);
  s.road_sides = RoadSides::kBoth;
  const CaseRun both = RunCase(s);
  ASSERT_TRUE(both.status.ok()) << both.status.message;
  EXPECT_EQ(rolls(both), 0);
}

// `s` with Back-PPF and with afppf-ftc.
std::pair<CaseRun, CaseRun> BackPpfAndFtc(Scenario s) {
  s.controller.kind = ControllerKind::kBacksteppingPpf;
  CaseRun ppf = RunCase(s);
  s.controller.kind = ControllerKind::kAfppfFtc;
  return {std::move(ppf), RunCase(s)};
}

TEST(FullCarRun, AdaptiveLawsHoldRollUnderACornerFault) {
  // the case of scenarios/full/one_sided_bump_corner_fault.toml on the paper's symmetric full car
  // (a bump under the left wheels, the front-left actuator at mu 0.5 with a 200 N bias from
  // 0.4 s to 3 s): afppf-ftc's roll channel keeps roll inside its envelope
  // and its RMS roll acceleration below Back-PPF's, channel by channel as on the half car
  Scenario s = PaperFullCar(ControllerKind::kBacksteppingPpf, 5.0);
  s.road = BumpRoad{};
  s.road_sides = RoadSides::kLeft;
  s.corner_faults.corners[kFrontLeft] = {FaultWindow{0.4, 3.0, 0.5, 200.0}};
  const auto [ppf, ftc] = BackPpfAndFtc(s);
  ASSERT_TRUE(ppf.status.ok()) << ppf.status.message;
  ASSERT_TRUE(ftc.status.ok()) << ftc.status.message;
  EXPECT_TRUE(ftc.report.envelope_exits.empty());
  const double roll_ppf = ppf.report.model_windows.front().At("rms_phi_ddot_rad_per_s2");
  const double roll_ftc = ftc.report.model_windows.front().At("rms_phi_ddot_rad_per_s2");
  EXPECT_GT(roll_ftc, 0.0);
  EXPECT_LT(roll_ftc, 0.5 * roll_ppf);
}

TEST(VehicleScenarioFiles, AKeyOfAnotherModelIsRefusedWithItsLineAndTheAllowedKeys) {
  const std::string text =
      "name = \"q\"\n"
      "[plant]\n"
      "model = \"quarter\"\n"
      "[plant.nominal]\n"
      "sprung_mass_kg = 300\n"
      "roll_inertia_kg_m2 = 400\n"
      "[road]\n"
      "type = \"flat\"\n"
      "[controller]\n"
      "kind = \"skyhook\"\n";
  try {
    LoadScenarioString(text, "quarter.toml");
    FAIL() << "a roll inertia on a quarter car was accepted";
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("quarter.toml:6"), std::string::npos) << what;
    EXPECT_NE(what.find("plant.nominal.roll_inertia_kg_m2"), std::string::npos) << what;
    EXPECT_NE(what.find("allowed: sprung_mass_kg, unsprung_mass_kg"), std::string::npos) << what;
  }
  // the half car's arms and tire model are not keys of the quarter car either
  try {
    LoadScenarioString(
        "name = \"q\"\n[plant]\nmodel = \"quarter\"\narms = \"exact\"\n"
        "[road]\ntype = \"flat\"\n[controller]\nkind = \"passive\"\n",
        "arms.toml");
    FAIL() << "arms on a quarter car was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("arms.toml:4: plant.arms: unknown key"), std::string::npos)
        << e.what();
  }
}

TEST(VehicleScenarioFiles, SaveAndLoadGiveTheSameScenario) {
  for (const VehicleModelKind model : {VehicleModelKind::kQuarter, VehicleModelKind::kFull}) {
    Scenario s = BuiltinScenario("paper");
    s.model = model;
    s.controller.kind = ControllerKind::kSkyhook;
    s.quarter.truth.sprung_mass_kg = 700.0;
    s.full.truth.spring_N_per_m[kRearRight] = 8100.0;
    s.full.initial_state[FullCar::kRollAngle] = 0.01;
    s.physics.validity_force_N = 2.0e5;
    if (model == VehicleModelKind::kQuarter) s.faults.pitch.clear();
    const std::string text = SaveScenarioToString(s);
    EXPECT_NE(text.find(fmt::format("model = \"{}\"", ModelName(model))), std::string::npos);
    const Scenario back = LoadScenarioString(text, "saved.toml");
    EXPECT_EQ(back.model, s.model);
    EXPECT_EQ(back.physics.validity_force_N, 2.0e5);
    if (model == VehicleModelKind::kQuarter) {
      EXPECT_EQ(back.quarter.truth, s.quarter.truth);
      EXPECT_EQ(back.quarter.nominal, s.quarter.nominal);
    } else {
      EXPECT_EQ(back.full.truth, s.full.truth);
      EXPECT_EQ(back.full.initial_state, s.full.initial_state);
    }
  }
  // the half car's file has no model key: it reads as it did before the key existed
  EXPECT_EQ(SaveScenarioToString(BuiltinScenario("paper")).find("model ="), std::string::npos);
}

TEST(VehicleScenarioFiles, ALawTheModelDoesNotHaveYetIsRefusedByName) {
  Scenario s = BuiltinScenario("paper");
  s.model = VehicleModelKind::kFull;
  s.controller.kind = ControllerKind::kLqr;
  try {
    Validate(s);
    FAIL() << "lqr ran on the full car";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("controller.kind"), std::string::npos) << what;
    EXPECT_NE(what.find("allowed: passive, backstepping, back-ppf, afppf-printed, afppf, "
                        "afppf-ftc, skyhook"),
              std::string::npos)
        << what;
  }
  // afppf-ftc's deployed design models the half car's two actuators: refused by its key
  s.controller.kind = ControllerKind::kAfppfFtc;
  EXPECT_NO_THROW(Validate(s));
  s.controller.afppf_ftc.actuator_bandwidth_Hz = 30.0;
  try {
    Validate(s);
    FAIL() << "the deployed afppf-ftc ran on the full car";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("controller.afppf_ftc.actuator_bandwidth_Hz"),
              std::string::npos)
        << e.what();
  }
  s.controller.afppf_ftc.actuator_bandwidth_Hz = 0.0;
  s.controller.kind = ControllerKind::kSkyhook;
  s.model = VehicleModelKind::kQuarter;  // one actuator: no pitch channel to fault
  EXPECT_THROW(Validate(s), std::invalid_argument);
  s.faults.pitch.clear();
  EXPECT_NO_THROW(Validate(s));
  s.arms = MomentArms::kExactCos;  // nor a pitch arm (`suspsim run --arms exact`)
  EXPECT_THROW(Validate(s), std::invalid_argument);
}

TEST(QuarterCarRun, SkyhookDampsTheBodyOnTheBump) {
  // the quarter car's body over the paper's bump: skyhook's RMS heave acceleration is below the
  // passive suspension's, and the passive car's static deflection returns to 0 after the bump
  Scenario s = BuiltinScenario("paper");
  s.model = VehicleModelKind::kQuarter;
  s.faults = FaultSchedule{};
  s.road = BumpRoad{};
  s.simulation.duration_s = 5.0;
  s.metric_windows = {TimeWindow{"all", 0.0, 5.0}};
  s.controller.kind = ControllerKind::kPassive;
  const CaseRun passive = RunCase(s);
  s.controller.kind = ControllerKind::kSkyhook;
  const CaseRun sky = RunCase(s);
  ASSERT_TRUE(passive.status.ok());
  ASSERT_TRUE(sky.status.ok());
  const double a_passive = passive.report.model_windows.front().At("rms_z_s_ddot_m_per_s2");
  const double a_sky = sky.report.model_windows.front().At("rms_z_s_ddot_m_per_s2");
  EXPECT_GT(a_passive, 0.0);
  EXPECT_LT(a_sky, 0.8 * a_passive);
  // the wheel stays on the road (peak RTF < 1), so no lift-off time is counted
  EXPECT_LT(passive.report.model_windows.front().At("peak_rtf"), 1.0);
  EXPECT_EQ(passive.report.model_windows.front().At("liftoff_time_s"), 0.0);
}

TEST(QuarterCarRun, AfppfFtcBeatsBackPpfUnderTheHeaveFault) {
  // the shipped quarter-car paper case (its heave fault mu 0.6 from 5 s to 10 s, with the front
  // axle's share of the bias): over the steady faulty window 5.5-10 s afppf-ftc's RMS body
  // acceleration is below the paper's 0.319 of Back-PPF's (0.265 when written), without an
  // envelope exit, on the one heave channel
  Scenario s = LoadScenarioFile(std::string(SUSPSIM_SOURCE_DIR) + "/scenarios/quarter/paper.toml");
  const auto [ppf, ftc] = BackPpfAndFtc(s);
  ASSERT_TRUE(ppf.status.ok()) << ppf.status.message;
  ASSERT_TRUE(ftc.status.ok()) << ftc.status.message;
  EXPECT_TRUE(ftc.report.envelope_exits.empty());
  const auto faulty = [](const CaseRun& run) {
    for (const ModelWindowMetrics& w : run.report.model_windows) {
      if (w.window.name == "5.5-10s") return w.At("rms_z_s_ddot_m_per_s2");
    }
    ADD_FAILURE() << "no 5.5-10s window";
    return 0.0;
  };
  EXPECT_GT(faulty(ftc), 0.0);
  EXPECT_LT(faulty(ftc), 0.319 * faulty(ppf));
}

}  // namespace
}  // namespace suspsim
