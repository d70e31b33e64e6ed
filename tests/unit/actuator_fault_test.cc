// Tests of the actuator fault model of eq. (4): validation, window edges, breakpoints,
// lock-in-place.
#include "suspsim/actuation/actuator_fault.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace suspsim {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::string ValidationError(const FaultSchedule& f) {
  try {
    Validate(f);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ActuatorFaultTest, AcceptsValidSchedules) {
  EXPECT_NO_THROW(Validate(FaultSchedule{}));
  FaultSchedule f;
  f.heave = {{5.0, 10.0, 0.6, 300.0}, {10.0, 12.0, 0.0, -50.0}};  // touching is not overlapping
  f.pitch = {{5.0, 10.0, 0.6, 100.0}};
  f.front = {{0.0, 1.0, 1.0, 0.0}};
  f.rear = {{3.0, 4.0, 0.25, 0.0}, {1.0, 2.0, 0.5, 1.0}};  // order does not matter
  EXPECT_NO_THROW(Validate(f));
}

TEST(ActuatorFaultTest, RejectsEmptyOrReversedWindows) {
  FaultSchedule f;
  f.heave = {{5.0, 5.0, 0.6, 0.0}};
  EXPECT_THAT(ValidationError(f), AllOf(HasSubstr("faults.heave[0]"), HasSubstr("end_s = 5"),
                                        HasSubstr("start_s = 5")));
  f.heave = {};
  f.rear = {{1.0, 2.0, 1.0, 0.0}, {7.0, 6.0, 1.0, 0.0}};
  EXPECT_THAT(ValidationError(f), AllOf(HasSubstr("faults.rear[1]"), HasSubstr("end_s = 6"),
                                        HasSubstr("not after start_s = 7")));
}

TEST(ActuatorFaultTest, RejectsNonFiniteOrNegativeTimesAndBias) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  FaultSchedule f;
  f.pitch = {{nan, 10.0, 0.6, 0.0}};
  EXPECT_THAT(ValidationError(f), AllOf(HasSubstr("faults.pitch[0]"), HasSubstr("finite")));
  f.pitch = {{0.0, inf, 0.6, 0.0}};
  EXPECT_THAT(ValidationError(f), AllOf(HasSubstr("faults.pitch[0]"), HasSubstr("inf")));
  f.pitch = {{-1.0, 1.0, 0.6, 0.0}};
  EXPECT_THAT(ValidationError(f),
              HasSubstr("faults.pitch[0].start_s = -1: must be finite and >= 0"));
  f.pitch = {{0.0, 1.0, 0.6, nan}};
  EXPECT_THAT(ValidationError(f), AllOf(HasSubstr("faults.pitch[0]"), HasSubstr("bias = nan")));
}

TEST(ActuatorFaultTest, RejectsEffectivenessOutsideUnitInterval) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double mu : {-0.1, 1.0000001, 2.0, nan}) {
    FaultSchedule f;
    f.front = {{1.0, 2.0, 0.5, 0.0}, {3.0, 4.0, mu, 0.0}};
    EXPECT_THAT(ValidationError(f), AllOf(HasSubstr("faults.front[1]"), HasSubstr("effectiveness"),
                                          HasSubstr("[0, 1]")))
        << mu;
  }
  for (const double mu : {0.0, 1.0}) {  // the ends are allowed: lock-in-place and healthy
    FaultSchedule f;
    f.front = {{1.0, 2.0, mu, 0.0}};
    EXPECT_NO_THROW(Validate(f)) << mu;
  }
}

TEST(ActuatorFaultTest, RejectsOverlapNamingChannelAndIndices) {
  FaultSchedule f;
  f.heave = {{5.0, 10.0, 0.6, 300.0}};  // a valid channel before the bad one
  f.pitch = {{1.0, 2.0, 1.0, 0.0}, {5.0, 10.0, 0.6, 100.0}, {9.5, 11.0, 0.5, 0.0}};
  EXPECT_THAT(ValidationError(f),
              AllOf(HasSubstr("faults.pitch[2]"), HasSubstr("overlaps faults.pitch[1]"),
                    HasSubstr("[9.5, 11)"), HasSubstr("[5, 10)")));
  // One window containing another overlaps too, in either order.
  f.pitch = {{0.0, 10.0, 1.0, 0.0}, {2.0, 3.0, 0.5, 0.0}};
  EXPECT_THAT(ValidationError(f), HasSubstr("faults.pitch[1]: [2, 3) overlaps faults.pitch[0]"));
  // Windows on different channels may overlap freely.
  FaultSchedule g;
  g.heave = {{5.0, 10.0, 0.6, 300.0}};
  g.front = {{5.0, 10.0, 0.6, 300.0}};
  EXPECT_NO_THROW(Validate(g));
}

TEST(ActuatorFaultTest, ApplyFaultUsesTheContainingWindow) {
  const std::vector<FaultWindow> w{{1.0, 2.0, 0.5, 10.0}, {3.0, 4.0, 0.25, -20.0}};
  EXPECT_EQ(ApplyFault(w, 0.5, 100.0), 100.0);
  EXPECT_EQ(ApplyFault(w, 1.0, 100.0), 60.0);
  EXPECT_EQ(ApplyFault(w, 2.0, 100.0), 100.0);  // end is exclusive
  EXPECT_EQ(ApplyFault(w, 3.5, 100.0), 5.0);
  EXPECT_EQ(ApplyFault(w, 4.0, 100.0), 100.0);
  EXPECT_EQ(ApplyFault({}, 3.5, 100.0), 100.0);
}

TEST(ActuatorFaultTest, LockInPlaceGivesExactlyTheBias) {
  const std::vector<FaultWindow> w{{5.0, 10.0, 0.0, 321.5}};
  for (const double command : {0.0, 1.0, -4.2e4, 9.9e5}) {
    EXPECT_EQ(ApplyFault(w, 7.0, command), 321.5) << command;
  }
  FaultSchedule f;
  f.heave = w;
  f.rear = {{5.0, 10.0, 0.0, -12.0}};
  const VirtualForces v = ApplyVirtualFaults(f, 5.0, {1000.0, 500.0});
  EXPECT_EQ(v.heave_N, 321.5);
  EXPECT_EQ(v.pitch_Nm, 500.0);  // no pitch fault
  const WheelForces p = ApplyPhysicalFaults(f, 9.999, {800.0, 700.0});
  EXPECT_EQ(p.front_N, 800.0);
  EXPECT_EQ(p.rear_N, -12.0);
}

TEST(ActuatorFaultTest, VirtualAndPhysicalChannelsAreIndependent) {
  FaultSchedule f;
  f.pitch = {{0.0, 1.0, 0.5, 1.0}};
  f.front = {{0.0, 1.0, 0.5, 2.0}};
  const VirtualForces v = ApplyVirtualFaults(f, 0.5, {100.0, 100.0});
  EXPECT_EQ(v.heave_N, 100.0);
  EXPECT_EQ(v.pitch_Nm, 51.0);
  const WheelForces p = ApplyPhysicalFaults(f, 0.5, {100.0, 100.0});
  EXPECT_EQ(p.front_N, 52.0);
  EXPECT_EQ(p.rear_N, 100.0);
}

// The regime looked up once (per simulator segment) applies exactly what ApplyFault does at
// that instant, on every channel, at window edges, inside, outside and for a signed zero.
TEST(ActuatorFaultTest, RegimeAtAnInstantAppliesExactlyApplyFault) {
  FaultSchedule f;
  f.heave = {FaultWindow{1.0, 2.0, 0.6, 300.0}, FaultWindow{3.0, 4.0, 0.0, -50.0}};
  f.pitch = {FaultWindow{1.5, 2.5, 0.3, 100.0}};
  f.front = {FaultWindow{0.5, 1.0, 0.8, 10.0}};
  f.rear = {FaultWindow{2.0, 3.0, 0.0, 0.0}};
  for (const double t : {0.0, 0.5, 0.999, 1.0, 1.5, 1.999, 2.0, 2.5, 3.0, 3.5, 4.0, 9.0}) {
    const FaultRegime r = FaultRegimeAt(f, t);
    for (const double force : {0.0, -0.0, 1234.5, -987.25}) {
      const VirtualForces v = ApplyVirtualFaults(r, {force, -force});
      const VirtualForces v_ref = ApplyVirtualFaults(f, t, {force, -force});
      EXPECT_EQ(v.heave_N, v_ref.heave_N) << "t = " << t;
      EXPECT_EQ(v.pitch_Nm, v_ref.pitch_Nm) << "t = " << t;
      EXPECT_EQ(std::signbit(v.heave_N), std::signbit(v_ref.heave_N)) << "t = " << t;
      const WheelForces w = ApplyPhysicalFaults(r, {force, -force});
      const WheelForces w_ref = ApplyPhysicalFaults(f, t, {force, -force});
      EXPECT_EQ(w.front_N, w_ref.front_N) << "t = " << t;
      EXPECT_EQ(w.rear_N, w_ref.rear_N) << "t = " << t;
    }
  }
  EXPECT_TRUE(FaultRegimeAt(f, 1.0).heave.active);             // [start, end): the start is inside
  EXPECT_FALSE(FaultRegimeAt(f, 2.0).heave.active);            // the end is not
  EXPECT_EQ(FaultRegimeAt(f, 3.5).heave.Apply(777.0), -50.0);  // lock-in-place
}

TEST(ActuatorFaultTest, BreakpointsAreSortedUniqueAndInsideTheHorizon) {
  FaultSchedule f;
  f.heave = {{5.0, 10.0, 0.6, 300.0}};
  f.pitch = {{5.0, 10.0, 0.6, 100.0}};                       // duplicates of the heave edges
  f.front = {{0.0, 2.5, 0.5, 0.0}};                          // 0 is not inside (0, t_end)
  f.rear = {{12.0, 20.0, 0.5, 0.0}, {7.25, 8.0, 1.0, 1.0}};  // 20 is beyond, 15 is the end
  EXPECT_THAT(FaultBreakpoints(f, 15.0), ElementsAre(2.5, 5.0, 7.25, 8.0, 10.0, 12.0));
  // An edge exactly at t_end is not a breakpoint (the run ends there anyway).
  EXPECT_THAT(FaultBreakpoints(f, 12.0), ElementsAre(2.5, 5.0, 7.25, 8.0, 10.0));
  EXPECT_TRUE(FaultBreakpoints(f, 2.0).empty());
  EXPECT_TRUE(FaultBreakpoints(FaultSchedule{}, 15.0).empty());
}

TEST(ActuatorFaultTest, EmptyReportsAnyChannel) {
  FaultSchedule f;
  EXPECT_TRUE(f.empty());
  f.rear = {{1.0, 2.0, 1.0, 0.0}};
  EXPECT_FALSE(f.empty());
}

}  // namespace
}  // namespace suspsim
