// AtomicFile and WriteFileAtomically (csv_writer.h): the file at the path is either the old one
// or the complete new one, never a partial write: the bytes go to a temporary in the same
// folder, which Commit() renames onto the path; without Commit the temporary is removed and the
// path is untouched.

#include "suspsim/simulation/csv_writer.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "support/temp_folder.h"

namespace suspsim {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void WriteAll(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

/// A fresh folder per test (dir_), removed at the end.
class AtomicFileTest : public testing::TempFolderTest {};

TEST_F(AtomicFileTest, PathKeepsTheOldContentUntilCommit) {
  const fs::path path = dir_ / "summary.json";
  WriteAll(path, "old content\n");
  AtomicFile file(path);
  file.Write("new ");
  file.Write("content\n");
  EXPECT_EQ(ReadAll(path), "old content\n") << "written in place before Commit";
  file.Commit();
  EXPECT_EQ(ReadAll(path), "new content\n");
  EXPECT_EQ(Listing(), "summary.json;") << "a temporary was left behind";
}

TEST_F(AtomicFileTest, WithoutCommitThePathIsUntouchedAndNoTemporaryStays) {
  const fs::path path = dir_ / "runs.csv";
  WriteAll(path, "a,b\n1,2\n");
  {
    AtomicFile file(path);
    file.Write("a,b\n3,");  // then an exception, say: destroyed without Commit
  }
  EXPECT_EQ(ReadAll(path), "a,b\n1,2\n");
  EXPECT_EQ(Listing(), "runs.csv;");
}

// Commit renames a new file onto the path rather than rewriting the old one: a reader that
// opened the old file before still reads all of it, and the path is a new inode.
TEST_F(AtomicFileTest, WriteFileAtomicallyReplacesTheFileInsteadOfRewritingIt) {
  const fs::path path = dir_ / "trajectory.csv";
  const std::string old_text = "t_s,z_s_m\n0,0\n0.001,1e-05\n";
  WriteAll(path, old_text);
  struct stat before {};
  ASSERT_EQ(::stat(path.c_str(), &before), 0);
  const int reader = ::open(path.c_str(), O_RDONLY);
  ASSERT_GE(reader, 0);

  WriteFileAtomically(path, "t_s,z_s_m\n0,0\n");

  std::string seen(old_text.size() + 16, '\0');
  const ssize_t n = ::read(reader, seen.data(), seen.size());
  ::close(reader);
  ASSERT_GE(n, 0);
  seen.resize(static_cast<std::size_t>(n));
  EXPECT_EQ(seen, old_text) << "the open file was rewritten in place";
  struct stat after {};
  ASSERT_EQ(::stat(path.c_str(), &after), 0);
  EXPECT_NE(after.st_ino, before.st_ino);
  EXPECT_EQ(ReadAll(path), "t_s,z_s_m\n0,0\n");
  EXPECT_EQ(Listing(), "trajectory.csv;");
}

TEST_F(AtomicFileTest, AFileThatCannotBeOpenedThrowsAndLeavesNothing) {
  const fs::path path = dir_ / "no_such_folder" / "summary.json";
  EXPECT_THROW(AtomicFile{path}, std::runtime_error);
  EXPECT_EQ(Listing(), "");
}

}  // namespace
}  // namespace suspsim

namespace suspsim {
namespace {

// The CSV number format is printf's "%.10g", which fmt's "{:.10g}" also writes: the same bytes
// at the edges of the format (signed zero, the switch to exponents at 1e-5 and 1e10, rounding
// up into the next power of ten, subnormals, the extremes, non-finite values) and on 1e5
// numbers spread over 24 decades.
TEST(CsvNumberFormat, IsPrintfsTenSignificantDigitsByteForByte) {
  std::vector<double> values = {0.0,
                                -0.0,
                                1e-5,
                                9.99999999949e-6,
                                9.9999999995e-5,
                                1e10,
                                9999999999.5,
                                123456789012.0,
                                0.1,
                                1.0 / 3.0,
                                5e-324,
                                2.2250738585072014e-308,
                                1.7976931348623157e308,
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN()};
  std::mt19937_64 engine(17);
  for (int i = 0; i < 100000; ++i) {
    const double mantissa = static_cast<double>(engine() >> 11) * 0x1.0p-53 - 0.5;
    values.push_back(mantissa * std::pow(10.0, static_cast<int>(engine() % 24) - 12));
  }
  // every finite and non-finite double alike: random bit patterns
  for (int i = 0; i < 300000; ++i) values.push_back(std::bit_cast<double>(engine()));
  // The hard cases of rounding to 10 digits: the doubles nearest to a decimal tie
  // d.ddddddddd5 x 10^e (strtod rounds correctly) and their neighbours, at every decimal
  // exponent, with both signs.
  for (int e = -320; e <= 308; ++e) {
    for (int j = 0; j < 20; ++j) {
      const std::uint64_t prefix = 1'000'000'000 + engine() % 9'000'000'000;
      const std::string tie = fmt::format("{}5e{}", prefix, e - 10);
      const double nearest = std::strtod(tie.c_str(), nullptr);
      for (const double v : {nearest, std::nextafter(nearest, 0.0),
                             std::nextafter(nearest, std::numeric_limits<double>::infinity())}) {
        values.push_back(v);
        values.push_back(-v);
      }
    }
  }
  // exact ties (an integer plus one half) round half to even
  for (std::uint64_t n = 1'000'000'000; n < 1'000'000'000 + 2000; ++n) {
    values.push_back(static_cast<double>(n) + 0.5);
  }
  int checked = 0;
  for (const double v : values) {
    std::string ours;
    detail::AppendCsvNumber(ours, v);
    std::array<char, 40> c{};
    const int n = std::snprintf(c.data(), c.size(), "%.10g", v);
    if (std::isnan(v)) {  // printf's NaN text does not follow the sign everywhere; to_chars's does
      std::array<char, 40> t{};
      const auto r =
          std::to_chars(t.data(), t.data() + t.size(), v, std::chars_format::general, 10);
      ASSERT_EQ(ours, std::string(t.data(), r.ptr));
    } else {
      ASSERT_EQ(ours, std::string(c.data(), static_cast<std::size_t>(n))) << "value " << v;
      ASSERT_EQ(ours, fmt::format("{:.10g}", v));
    }
    ++checked;
  }
  EXPECT_EQ(checked, 100016 + 300000 + 629 * 20 * 6 + 2000);
}

}  // namespace
}  // namespace suspsim
