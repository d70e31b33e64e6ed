// Measured roads from CSV files: one track (road.h) or two (two_track.h).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "suspsim/base/validation_error.h"
#include "suspsim/road/road.h"
#include "suspsim/road/two_track.h"

namespace suspsim {
namespace {

// A measured road is resampled only to even out its spacing, so a grid far finer than its rows
// is no information and only memory: 1e7 points (500 km at 5 cm, 240 MB with the spline) is
// the ceiling. Found by fuzz_road: a 3-row file spanning 1310 km asked for 2.6e7 points and
// ran into the fuzzer's timeout (tests/fuzz_regressions/road/).
constexpr double kMaxResampledPoints = 1e7;

constexpr std::string_view kOneTrackFields = "distance_m,height_m";
constexpr std::string_view kTwoTrackFields = "distance_m,left_height_m,right_height_m";

std::string_view Trim(std::string_view s) {
  constexpr std::string_view kSpace = " \t\r\n\v\f";
  const std::size_t first = s.find_first_not_of(kSpace);
  if (first == std::string_view::npos) return {};
  const std::size_t last = s.find_last_not_of(kSpace);
  return s.substr(first, last - first + 1);
}

// Parses the whole of `field` as a double (from_chars: locale-independent, no leading '+').
bool ParseDouble(std::string_view field, double* value) {
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  if (field.empty()) return false;
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, *value);
  return ec == std::errc() && ptr == end;
}

[[noreturn]] void ThrowAtLine(const std::string& file, std::size_t line, std::string_view what) {
  throw std::runtime_error(fmt::format("{}:{}: {}", file, line, what));
}

/// One data row: a distance and one height per track (right_m unused for one track).
struct CsvRow {
  double distance_m;
  double height_m;
  double right_m;
  std::size_t line;
};

// A header line: its first field is not a number.
bool IsHeader(std::string_view content) {
  const std::size_t comma = content.find(',');
  double ignored = 0.0;
  return !ParseDouble(Trim(comma == std::string_view::npos ? content : content.substr(0, comma)),
                      &ignored);
}

// The comma-separated fields of a line, at most 4 (one more than any row may have).
std::vector<std::string_view> SplitFields(std::string_view content) {
  std::vector<std::string_view> fields;
  while (fields.size() < 4) {
    const std::size_t comma = content.find(',');
    fields.push_back(Trim(content.substr(0, comma)));
    if (comma == std::string_view::npos) break;
    content.remove_prefix(comma + 1);
  }
  return fields;
}

double ParseNumber(std::string_view field, std::string_view what, const std::string& file,
                   std::size_t line) {
  double value = 0.0;
  if (!ParseDouble(field, &value)) {
    ThrowAtLine(
        file, line,
        fmt::format("{} '{}' is not a number; allowed: a finite decimal number", what, field));
  }
  if (!std::isfinite(value)) {
    ThrowAtLine(file, line, fmt::format("{} {} is not finite; allowed: finite", what, value));
  }
  return value;
}

// One data line (trimmed, not a comment or the header) of `num_fields` fields (2: distance and
// height; 3: distance and the left and right heights); throws naming the line unless it is that
// many finite numbers. `expected` says which fields and why, for the message.
CsvRow ParseRoadRow(std::string_view content, std::size_t num_fields, std::string_view expected,
                    const std::string& file, std::size_t line) {
  const std::vector<std::string_view> fields = SplitFields(content);
  if (fields.size() != num_fields) {
    ThrowAtLine(file, line,
                fmt::format("expected {} comma-separated fields {}, found {}{}", num_fields,
                            expected, fields.size() > 3 ? "more" : fmt::format("{}", fields.size()),
                            fields.size() == 1 ? fmt::format(" ('{}')", content) : ""));
  }
  CsvRow row{};
  row.line = line;
  row.distance_m = ParseNumber(fields[0], "distance", file, line);
  row.height_m = ParseNumber(fields[1], num_fields == 3 ? "left height" : "height", file, line);
  if (num_fields == 3) row.right_m = ParseNumber(fields[2], "right height", file, line);
  return row;
}

// What the first data row (on `line`) sets: its number of fields (3 only when a second height
// column is allowed, 2 otherwise) and what every row is then expected to hold, for messages.
std::string FieldsOf(std::string_view first_row, bool two_tracks, std::size_t line,
                     std::size_t& num_fields) {
  const std::size_t found = SplitFields(first_row).size();
  num_fields = two_tracks && found == 3 ? 3 : 2;
  if (two_tracks && (found == 2 || found == 3)) {
    return fmt::format("{} (as on line {})", found == 3 ? kTwoTrackFields : kOneTrackFields, line);
  }
  if (two_tracks) return fmt::format("{} or {}", kOneTrackFields, kTwoTrackFields);
  if (found == 3) {
    return fmt::format(
        "{} (a second height column, the right track, is read for a car with two "
        "tracks only: plant.model = \"full\")",
        kOneTrackFields);
  }
  return std::string(kOneTrackFields);
}

// The data rows of a measured-road CSV: blank lines and # comments are skipped, and so is a
// first line that is a header. The first data row sets the number of fields: 2, or 3 when
// `two_tracks` allows a second height column. Throws naming the line unless every row has that
// many fields and the distances increase strictly over at least 2 rows.
std::vector<CsvRow> ReadRoadRows(std::istream& in, const std::string& file, bool two_tracks,
                                 bool& has_right) {
  std::vector<CsvRow> rows;
  std::string text;
  std::size_t line = 0;
  bool header_possible = true;
  std::size_t num_fields = 0;
  std::string expected;
  while (std::getline(in, text)) {
    ++line;
    const std::string_view content = Trim(text);
    if (content.empty() || content.front() == '#') continue;
    if (header_possible) {
      header_possible = false;
      if (IsHeader(content)) continue;
    }
    if (num_fields == 0) expected = FieldsOf(content, two_tracks, line, num_fields);
    const CsvRow row = ParseRoadRow(content, num_fields, expected, file, line);
    if (!rows.empty() && !(row.distance_m > rows.back().distance_m)) {
      ThrowAtLine(file, line,
                  fmt::format("distance {} m is not greater than {} m on line {}; distances "
                              "must be strictly increasing",
                              row.distance_m, rows.back().distance_m, rows.back().line));
    }
    rows.push_back(row);
  }
  if (in.bad()) ThrowAtLine(file, line, "read error");
  const std::string_view need = two_tracks ? kTwoTrackFields : kOneTrackFields;
  if (rows.empty()) {
    ThrowAtLine(file, std::max<std::size_t>(line, 1),
                fmt::format("no data rows; at least 2 rows {} are required",
                            two_tracks ? fmt::format("{} or {}", kOneTrackFields, need)
                                       : std::string(need)));
  }
  if (rows.size() < 2) {
    ThrowAtLine(file, rows.front().line,
                fmt::format("only 1 data row; at least 2 rows {} are required",
                            num_fields == 3 ? kTwoTrackFields : kOneTrackFields));
  }
  has_right = num_fields == 3;
  return rows;
}

double MeanInterval_m(const std::vector<CsvRow>& rows) {
  const double span_m = rows.back().distance_m - rows.front().distance_m;
  return span_m / static_cast<double>(rows.size() - 1);
}

// Rows whose intervals all equal the mean one (to 1e-6 of it) are the samples themselves.
bool EvenlySpaced(const std::vector<CsvRow>& rows) {
  const double mean_interval_m = MeanInterval_m(rows);
  bool uniform = true;
  for (std::size_t k = 1; k < rows.size() && uniform; ++k) {
    const double interval_m = rows[k].distance_m - rows[k - 1].distance_m;
    uniform = std::abs(interval_m - mean_interval_m) <= 1e-6 * mean_interval_m;
  }
  return uniform;
}

// The heights (`height` of each row) interpolated linearly onto a grid of `spacing_m` from the
// first distance; throws naming the last line when the grid would have fewer than 2 or more
// than 1e7 points.
std::vector<double> ResampleRows(const std::vector<CsvRow>& rows, double CsvRow::*height,
                                 double spacing_m, const std::string& file) {
  const double start_m = rows.front().distance_m;
  const double span_m = rows.back().distance_m - start_m;
  if (!(span_m / spacing_m <= kMaxResampledPoints)) {
    ThrowAtLine(file, rows.back().line,
                fmt::format("distances span {} m, more than 1e7 resampled points at spacing_m = "
                            "{} m",
                            span_m, spacing_m));
  }
  const auto num_samples =
      static_cast<std::size_t>(std::floor(span_m / spacing_m * (1.0 + 1e-12))) + 1;
  if (num_samples < 2) {
    ThrowAtLine(file, rows.back().line,
                fmt::format("distances span {} m, less than spacing_m = {} m; at least 2 "
                            "resampled points are required",
                            span_m, spacing_m));
  }
  // Walking the rows once: rows[j].distance_m <= x < rows[j + 1].distance_m.
  std::vector<double> height_m(num_samples);
  std::size_t j = 0;
  for (std::size_t k = 0; k < num_samples; ++k) {
    const double x_m = start_m + static_cast<double>(k) * spacing_m;
    while (j + 2 < rows.size() && rows[j + 1].distance_m <= x_m) ++j;
    const CsvRow& a = rows[j];
    const CsvRow& b = rows[j + 1];
    const double w = std::clamp((x_m - a.distance_m) / (b.distance_m - a.distance_m), 0.0, 1.0);
    height_m[k] = a.*height + w * (b.*height - a.*height);
  }
  return height_m;
}

// One track's profile from the rows' `height` column.
SampledRoad TrackOf(const std::vector<CsvRow>& rows, double CsvRow::*height,
                    const std::string& file, double speed_m_per_s, double wheelbase_m,
                    double spacing_m) {
  SampledRoad road;
  road.start_m = rows.front().distance_m;
  road.speed_m_per_s = speed_m_per_s;
  road.wheelbase_m = wheelbase_m;
  if (EvenlySpaced(rows)) {
    road.spacing_m = MeanInterval_m(rows);
    road.height_m.reserve(rows.size());
    for (const CsvRow& row : rows) road.height_m.push_back(row.*height);
  } else {
    road.spacing_m = spacing_m;
    road.height_m = ResampleRows(rows, height, spacing_m, file);
  }
  PrepareSpline(road);
  return road;
}

// The CSV reader behind the loaders and parsers of one and two tracks; `file` names the source
// in messages. The parameters are checked by the callers.
MeasuredTracks ReadMeasuredTracks(std::istream& in, const std::string& file, bool two_tracks,
                                  double speed_m_per_s, double wheelbase_m, double spacing_m) {
  bool has_right = false;
  const std::vector<CsvRow> rows = ReadRoadRows(in, file, two_tracks, has_right);
  MeasuredTracks tracks{
      .left = TrackOf(rows, &CsvRow::height_m, file, speed_m_per_s, wheelbase_m, spacing_m),
      .right = std::nullopt};
  if (has_right) {
    tracks.right = TrackOf(rows, &CsvRow::right_m, file, speed_m_per_s, wheelbase_m, spacing_m);
  }
  return tracks;
}

[[noreturn]] void ThrowParameter(std::string_view field, double value, std::string_view allowed) {
  throw ValidationError({.key = std::string(field),
                         .value = fmt::format("{}", value),
                         .problem = fmt::format("is invalid; allowed: {}", allowed),
                         .form = ValidationError::Form::kClause,
                         .owner = "LoadMeasuredRoad"});
}

std::ifstream OpenRoadFile(const std::filesystem::path& csv_path) {
  std::ifstream in(csv_path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open", csv_path.string()));
  return in;
}

}  // namespace

void ValidateMeasuredRoadParameters(double speed_m_per_s, double wheelbase_m, double spacing_m) {
  if (!(std::isfinite(speed_m_per_s) && speed_m_per_s >= 0.0)) {
    ThrowParameter("speed_m_per_s", speed_m_per_s, "finite and >= 0");
  }
  if (!(std::isfinite(wheelbase_m) && wheelbase_m >= 0.0)) {
    ThrowParameter("wheelbase_m", wheelbase_m, "finite and >= 0");
  }
  if (!(std::isfinite(spacing_m) && spacing_m > 0.0)) {
    ThrowParameter("spacing_m", spacing_m, "finite and > 0");
  }
}

SampledRoad LoadMeasuredRoad(const std::filesystem::path& csv_path, double speed_m_per_s,
                             double wheelbase_m, double spacing_m) {
  ValidateMeasuredRoadParameters(speed_m_per_s, wheelbase_m, spacing_m);
  std::ifstream in = OpenRoadFile(csv_path);
  return ReadMeasuredTracks(in, csv_path.string(), false, speed_m_per_s, wheelbase_m, spacing_m)
      .left;
}

SampledRoad ParseMeasuredRoad(std::string_view csv_text, std::string_view source_name,
                              double speed_m_per_s, double wheelbase_m, double spacing_m) {
  ValidateMeasuredRoadParameters(speed_m_per_s, wheelbase_m, spacing_m);
  std::istringstream in{std::string(csv_text)};
  return ReadMeasuredTracks(in, std::string(source_name), false, speed_m_per_s, wheelbase_m,
                            spacing_m)
      .left;
}

MeasuredTracks LoadMeasuredTracks(const std::filesystem::path& csv_path, double speed_m_per_s,
                                  double wheelbase_m, double spacing_m) {
  ValidateMeasuredRoadParameters(speed_m_per_s, wheelbase_m, spacing_m);
  std::ifstream in = OpenRoadFile(csv_path);
  return ReadMeasuredTracks(in, csv_path.string(), true, speed_m_per_s, wheelbase_m, spacing_m);
}

MeasuredTracks ParseMeasuredTracks(std::string_view csv_text, std::string_view source_name,
                                   double speed_m_per_s, double wheelbase_m, double spacing_m) {
  ValidateMeasuredRoadParameters(speed_m_per_s, wheelbase_m, spacing_m);
  std::istringstream in{std::string(csv_text)};
  return ReadMeasuredTracks(in, std::string(source_name), true, speed_m_per_s, wheelbase_m,
                            spacing_m);
}

}  // namespace suspsim
