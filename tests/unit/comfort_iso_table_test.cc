// The ISO 2631-1 weightings of comfort.h against the standard's tabulated weighting factors at
// the one-third-octave centres from 0.5 to 80 Hz: the analogue formula (all of Wk, Wd, We) and
// the digital cascade at T = 1 ms.
//
// Where the numbers come from: ISO 2631-1:1997, Table 3 (principal frequency weightings: Wk,
// Wd) and Table 4 (additional frequency weightings: We), weighting factors x 1000. They were
// read in an open Python implementation that carries both tables in full (an ISO2631Analyzer
// class); the Wk and Wd columns agree with two other open implementations that carry them.
// Every entry was cross-checked against the analogue formula of comfort.h before use: each
// one is the formula rounded to the printed precision (three significant figures, integers
// from 100 up), but for three. Wk at 1.25 Hz and 16 Hz are printed 484 and 768 where the
// formula gives 484.55 and 768.70: one unit low in the last digit (0.01 dB). Wd at 10 Hz is
// printed 212 in every copy seen, where the formula gives 201.7; 1/f between the neighbours
// 253 (8 Hz) and 161 (12.5 Hz) also gives 202, and so does We one octave lower (202 at 5 Hz:
// the same a-v transition at half the corner frequency). That entry is taken to be a misprint
// of 202; see TheWd10HzEntryIsTheTablesOutlier.
//
// Tolerances. A realised weighting is held to +-1 dB (+12.2 % / -10.9 %) of the nominal one,
// the tolerance commonly quoted for ISO 2631-1 weightings (the wording of the standard itself
// is not reproduced here). The tests apply it to the analogue and to the digital weighting.
// Because the formula reproduces the table much more closely than that, they also hold the
// analogue formula to the table's own precision (one unit in the last printed digit, at most
// 1 %; a whole unit rather than half of one because of the two Wk entries above), met at every
// entry but the outlier, and the digital filter to that precision widened by the 2 % comfort.h
// states for T = 1 ms. The tight bounds see more: Q4 = 0.5 instead of 0.63 moves Wd by -2.0 dB
// at 2 Hz and We by -2.0 dB at 1 Hz (outside +-1 dB from 1 to 4 Hz and from 0.5 to 2 Hz), and
// by more than the table's precision at most entries below 30 Hz.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "suspsim/analysis/comfort.h"

namespace suspsim {
namespace {

constexpr double kT1kHz_s = 1e-3;
constexpr double kOneDb = 1.0;           // the tolerance of a realised weighting, dB
constexpr double kDigitalStated = 0.02;  // comfort.h: digital within 2 % of analogue at 1 kHz

// One row of the table: the one-third-octave centre and the weighting factors x 1000.
struct Row {
  double f_Hz, wk, wd, we;
};

// ISO 2631-1:1997, Table 3 (Wk, Wd) and Table 4 (We), 0.5 to 80 Hz.
constexpr std::array<Row, 23> kTable = {{
    {0.5, 418, 853, 862},    {0.63, 459, 944, 939},   {0.8, 477, 992, 941},
    {1.0, 482, 1011, 880},   {1.25, 484, 1008, 772},  {1.6, 494, 968, 632},
    {2.0, 531, 890, 512},    {2.5, 631, 776, 409},    {3.15, 804, 642, 323},
    {4.0, 967, 512, 253},    {5.0, 1039, 409, 202},   {6.3, 1054, 323, 160},
    {8.0, 1036, 253, 125},   {10.0, 988, 212, 100},   {12.5, 902, 161, 80.1},
    {16.0, 768, 125, 62.5},  {20.0, 636, 100, 50.0},  {25.0, 513, 80.0, 39.9},
    {31.5, 405, 63.2, 31.6}, {40.0, 314, 49.4, 24.7}, {50.0, 246, 38.8, 19.4},
    {63.0, 186, 29.5, 14.8}, {80.0, 132, 21.1, 10.5},
}};

// The Wd entry at 10 Hz that disagrees with the formula (see the file comment).
constexpr double kWdOutlier_Hz = 10.0;

struct Column {
  Iso2631Weighting weighting;
  const char* name;
  double Row::*factor_x1000;
};
constexpr std::array<Column, 3> kColumns = {{
    {Iso2631Weighting::kWk, "Wk", &Row::wk},
    {Iso2631Weighting::kWd, "Wd", &Row::wd},
    {Iso2631Weighting::kWe, "We", &Row::we},
}};

bool IsOutlier(const Column& c, const Row& row) {
  return c.weighting == Iso2631Weighting::kWd && row.f_Hz == kWdOutlier_Hz;
}

// One unit in the last printed digit of a factor x 1000, relative to it: the printed values
// have three significant figures, and are integers from 100 up (1039 has four).
double PrintedUnitRelative(double factor_x1000) {
  const double unit = std::min(1.0, std::pow(10.0, std::floor(std::log10(factor_x1000)) - 2.0));
  return unit / factor_x1000;
}

double Decibels(double ratio) { return 20.0 * std::log10(ratio); }

std::string Where(const Column& c, const Row& row) {
  return std::string(c.name) + " at " + std::to_string(row.f_Hz) + " Hz";
}

TEST(WeightingIsoTable, AnalogueIsWithinOneDecibelOfTheTable) {
  for (const Column& c : kColumns) {
    for (const Row& row : kTable) {
      const double table = row.*c.factor_x1000 / 1000.0;
      const double analogue = AnalogueWeightingMagnitude(c.weighting, row.f_Hz);
      EXPECT_LE(std::abs(Decibels(analogue / table)), kOneDb) << Where(c, row);
    }
  }
}

// Tighter than the 1 dB tolerance: the formula reproduces each printed entry to within a unit
// in its last digit (largest share of that unit used: 0.70, Wk at 16 Hz).
TEST(WeightingIsoTable, AnalogueReproducesTheTableToItsPrecision) {
  for (const Column& c : kColumns) {
    for (const Row& row : kTable) {
      if (IsOutlier(c, row)) continue;
      const double table = row.*c.factor_x1000 / 1000.0;
      const double analogue = AnalogueWeightingMagnitude(c.weighting, row.f_Hz);
      EXPECT_LE(std::abs(analogue / table - 1.0), PrintedUnitRelative(row.*c.factor_x1000))
          << Where(c, row) << ": formula " << 1000.0 * analogue << ", table "
          << row.*c.factor_x1000;
    }
  }
}

// The one entry off the formula: 212 printed, 201.7 computed (-0.43 dB, inside the 1 dB
// tolerance, so only the tight tests skip it).
TEST(WeightingIsoTable, TheWd10HzEntryIsTheTablesOutlier) {
  const double analogue_x1000 = 1000.0 * AnalogueWeightingMagnitude(Iso2631Weighting::kWd, 10.0);
  EXPECT_NEAR(analogue_x1000, 202.0, 0.5);
  EXPECT_NEAR(Decibels(analogue_x1000 / 212.0), -0.43, 0.01);
  // We one octave lower (f3 = f4 = 2 Hz for Wd, 1 Hz for We) has the value the entry should
  // have, and the table prints it so.
  EXPECT_NEAR(1000.0 * AnalogueWeightingMagnitude(Iso2631Weighting::kWe, 5.0), 202.0, 0.5);
}

TEST(WeightingIsoTable, DigitalAt1kHzIsWithinOneDecibelOfTheTable) {
  for (const Column& c : kColumns) {
    const WeightingFilter filter(c.weighting, kT1kHz_s);
    for (const Row& row : kTable) {
      const double table = row.*c.factor_x1000 / 1000.0;
      EXPECT_LE(std::abs(Decibels(filter.MagnitudeAt(row.f_Hz) / table)), kOneDb) << Where(c, row);
    }
  }
}

// The digital cascade within the table's precision widened by the stated 2 % (achieved: 1.42 %
// from the analogue at 80 Hz, the digital magnitude being the lower one there).
TEST(WeightingIsoTable, DigitalAt1kHzIsWithinTheStatedAccuracyOfTheTable) {
  for (const Column& c : kColumns) {
    const WeightingFilter filter(c.weighting, kT1kHz_s);
    for (const Row& row : kTable) {
      if (IsOutlier(c, row)) continue;
      const double table = row.*c.factor_x1000 / 1000.0;
      const double bound = kDigitalStated + PrintedUnitRelative(row.*c.factor_x1000);
      EXPECT_LE(std::abs(filter.MagnitudeAt(row.f_Hz) / table - 1.0), bound)
          << Where(c, row) << ": digital " << 1000.0 * filter.MagnitudeAt(row.f_Hz) << ", table "
          << row.*c.factor_x1000;
    }
  }
}

}  // namespace
}  // namespace suspsim
