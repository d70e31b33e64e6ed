#pragma once
/// @file html_report.h
/// A self-contained interactive HTML report: one file with its scripts and styles inlined
/// (uPlot for the time series, a small script of suspsim's own for tables and box plots) and
/// the data as JSON, so that it opens offline and travels by e-mail.
///
/// A report is a list of sections: sortable tables, time-series figures (zoom, pan, a legend
/// that toggles each line, the value under the cursor, shaded windows), box plots and text.
/// Every text of a section (titles, cells, labels) is data: the page puts it in with
/// textContent, and the JSON is escaped so that no `</script>` or `<!--` can end the data block.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace suspsim {

/// A table cell: text, or a number (sorted numerically; NaN shows as "–").
using HtmlCell = std::variant<std::string, double>;

/// The number a CSV field spells when the whole field is one (strtod's syntax), else none: what
/// decides whether a table cell is a number.
std::optional<double> WholeFieldNumber(const std::string& field) noexcept;

struct HtmlTable {
  std::string id;  ///< unique in the report: [A-Za-z0-9_-]
  std::string title;
  std::string note;
  std::vector<std::string> columns;
  std::vector<std::vector<HtmlCell>> rows;
  int verdict_column{-1};  ///< a column whose "holds" / "does not hold" cells are coloured
};

/// One line of a time-series figure, with its own samples (decimated when the report is drawn).
struct HtmlLine {
  enum class Kind { kLine, kBound, kPoints };
  std::string label;
  std::string colour;        ///< CSS colour
  std::vector<double> dash;  ///< canvas dash pattern (px); empty: solid
  double width{1.5};         ///< px
  Kind kind{Kind::kLine};
  std::vector<double> t_s;  ///< sample times, increasing
  std::vector<double> value;
};

struct HtmlFigure {
  std::string id;
  std::string title;
  std::string y_label;  ///< with the unit
  std::string note;
  std::vector<HtmlLine> lines;
  std::vector<std::pair<double, double>> shaded_s;  ///< time windows shaded (e.g. the fault)
};

/// Figures that share a time axis: zooming one zooms all, the cursor moves on all.
struct HtmlFigureGroup {
  std::string id;
  std::string title;
  std::string note;
  std::vector<HtmlFigure> figures;
};

/// Box plots: one box per group (quartiles, whiskers at 1.5 IQR, outliers).
struct HtmlBoxPlot {
  std::string id;
  std::string title;
  std::string y_label;
  std::vector<std::pair<std::string, std::vector<double>>> groups;  ///< label, values
};

struct HtmlBoxPlotGroup {
  std::string id;
  std::string title;
  std::string note;
  std::vector<HtmlBoxPlot> charts;
};

struct HtmlText {
  std::string id;
  std::string title;
  std::string text;
  bool preformatted{false};  ///< monospace, lines kept (a TOML file)
};

using HtmlSection = std::variant<HtmlTable, HtmlFigureGroup, HtmlBoxPlotGroup, HtmlText>;

struct HtmlReport {
  std::string title;
  std::string subtitle;
  std::vector<HtmlSection> sections;
};

struct HtmlRenderOptions {
  /// Time columns per figure: a line with more samples is drawn as the minimum and maximum of
  /// each column (in the order they occur), so that no peak is lost; fewer samples are kept.
  std::size_t columns{1600};
};

/// Whether this build has the plotting library to embed (the build found it; see docs/report.md).
bool HtmlReportAvailable() noexcept;
/// What to do about it, for an error message.
const char* HtmlUnavailableMessage() noexcept;

/// The whole page. Throws std::logic_error when this build has no plotting library, and
/// std::invalid_argument for a section id outside [A-Za-z0-9_-] or given twice, or a figure
/// line whose times are not increasing or whose sizes differ.
std::string RenderHtmlReport(const HtmlReport& report, const HtmlRenderOptions& options = {});

/// Renders and writes atomically (a temporary in the same folder, then renamed).
void WriteHtmlReport(const std::filesystem::path& path, const HtmlReport& report,
                     const HtmlRenderOptions& options = {});

/// For one line: the time columns of a figure (2 per column: at 1/4 and 3/4 of its width) and
/// the line's values there (NaN where it has no sample). Exposed for tests.
struct DecimatedGrid {
  std::vector<double> t_s;
};
DecimatedGrid FigureGrid(double t_begin_s, double t_end_s, std::size_t columns);
std::vector<double> DecimateMinMax(const HtmlLine& line, double t_begin_s, double t_end_s,
                                   std::size_t columns);

/// Escapes JSON text for a `<script type="application/json">` block: <, >, & and the line
/// separators U+2028/2029 as \\u escapes (still the same JSON value).
std::string EscapeJsonForScript(const std::string& json);

}  // namespace suspsim
