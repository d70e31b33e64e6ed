// The HTML page: the report as JSON inside the page, the browser code around it.

#include "suspsim/report/html_report.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "report/html_assets.h"
#include "suspsim/simulation/csv_writer.h"

namespace suspsim {

std::optional<double> WholeFieldNumber(const std::string& field) noexcept {
  if (field.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(field.c_str(), &end);
  if (end != field.c_str() + field.size()) return std::nullopt;
  return v;
}
namespace {

using Json = nlohmann::ordered_json;

// Values with `digits` significant digits: what a reader of a plot can see, and a third of the
// bytes of a full double.
double Rounded(double v, int digits) {
  if (!std::isfinite(v)) return v;  // NaN and Inf become null in the JSON: a gap
  return std::strtod(fmt::format("{:.{}g}", v, digits).c_str(), nullptr);
}

Json Numbers(const std::vector<double>& values, int digits) {
  Json a = Json::array();
  for (const double v : values) {
    if (std::isfinite(v)) {
      a.push_back(Rounded(v, digits));
    } else {
      a.push_back(nullptr);
    }
  }
  return a;
}

void CheckId(const std::string& id, std::set<std::string>& seen) {
  const bool valid = !id.empty() && std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
  if (!valid) {
    throw std::invalid_argument(
        fmt::format("html report: the id '{}' is not one of [A-Za-z0-9_-]+", id));
  }
  if (!seen.insert(id).second) {
    throw std::invalid_argument(fmt::format("html report: the id '{}' is given twice", id));
  }
}

void CheckLine(const HtmlFigure& figure, const HtmlLine& line) {
  if (line.t_s.size() != line.value.size()) {
    throw std::invalid_argument(
        fmt::format("html report: figure '{}', line '{}': {} times but {} values", figure.id,
                    line.label, line.t_s.size(), line.value.size()));
  }
  for (std::size_t i = 1; i < line.t_s.size(); ++i) {
    if (!(line.t_s[i] >= line.t_s[i - 1])) {
      throw std::invalid_argument(
          fmt::format("html report: figure '{}', line '{}': the times decrease at sample {}",
                      figure.id, line.label, i));
    }
  }
}

const char* KindName(HtmlLine::Kind kind) {
  switch (kind) {
    case HtmlLine::Kind::kBound: return "bound";
    case HtmlLine::Kind::kPoints: return "points";
    case HtmlLine::Kind::kLine: break;
  }
  return "line";
}

// Figures of one group share a time axis; each gets a grid over its own lines' time span,
// stored once per distinct span in `grids`.
struct Grids {
  struct Span {
    double begin, end;
    std::size_t columns;
    bool operator==(const Span&) const = default;
  };
  Json arrays = Json::array();
  std::vector<Span> spans;  // of arrays[i]

  std::size_t Index(double begin, double end, std::size_t columns) {
    const Span span{begin, end, columns};
    const auto it = std::find(spans.begin(), spans.end(), span);
    if (it != spans.end()) return static_cast<std::size_t>(it - spans.begin());
    spans.push_back(span);
    arrays.push_back(Numbers(FigureGrid(begin, end, columns).t_s, 7));
    return spans.size() - 1;
  }
};

Json FigureJson(const HtmlFigure& figure, Grids& grids, const HtmlRenderOptions& options) {
  double begin = std::numeric_limits<double>::infinity();
  double end = -begin;
  std::size_t most = 0;
  for (const HtmlLine& line : figure.lines) {
    CheckLine(figure, line);
    if (line.t_s.empty()) continue;
    begin = std::min(begin, line.t_s.front());
    end = std::max(end, line.t_s.back());
    most = std::max(most, line.t_s.size());
  }
  if (!(end > begin)) {  // no samples, or one instant: a unit span keeps the axis drawable
    begin = std::isfinite(begin) ? begin : 0.0;
    end = begin + 1.0;
  }
  // at least two samples per column of the longest line, so that its curve has no gaps
  const std::size_t columns = std::max<std::size_t>(1, std::min(options.columns, most / 2));
  Json j;
  j["id"] = figure.id;
  j["title"] = figure.title;
  j["y_label"] = figure.y_label;
  j["note"] = figure.note;
  j["grid"] = grids.Index(begin, end, columns);
  Json shaded = Json::array();
  for (const auto& [a, b] : figure.shaded_s) shaded.push_back({a, b});
  j["shaded"] = shaded;
  Json series = Json::array();
  for (const HtmlLine& line : figure.lines) {
    Json s;
    s["label"] = line.label;
    s["colour"] = line.colour;
    s["dash"] = line.dash;
    s["width"] = line.width;
    s["kind"] = KindName(line.kind);
    s["y"] = Numbers(DecimateMinMax(line, begin, end, columns), 5);
    series.push_back(std::move(s));
  }
  j["series"] = std::move(series);
  return j;
}

Json CellJson(const HtmlCell& cell) {
  if (const auto* text = std::get_if<std::string>(&cell)) return *text;
  const double v = std::get<double>(cell);
  if (!std::isfinite(v)) return nullptr;
  return v;
}

struct SectionJson {
  Grids& grids;
  const HtmlRenderOptions& options;
  std::set<std::string>& ids;

  Json operator()(const HtmlTable& t) const {
    CheckId(t.id, ids);
    Json j{{"kind", "table"}, {"id", t.id}, {"title", t.title}, {"note", t.note}};
    j["columns"] = t.columns;
    Json rows = Json::array();
    for (const auto& row : t.rows) {
      if (row.size() != t.columns.size()) {
        throw std::invalid_argument(
            fmt::format("html report: table '{}' has a row of {} cells "
                        "for {} columns",
                        t.id, row.size(), t.columns.size()));
      }
      Json r = Json::array();
      for (const HtmlCell& c : row) r.push_back(CellJson(c));
      rows.push_back(std::move(r));
    }
    j["rows"] = std::move(rows);
    j["verdict_column"] = t.verdict_column;
    return j;
  }
  Json operator()(const HtmlFigureGroup& g) const {
    CheckId(g.id, ids);
    Json j{{"kind", "figures"}, {"id", g.id}, {"title", g.title}, {"note", g.note}};
    Json figures = Json::array();
    for (const HtmlFigure& f : g.figures) {
      CheckId(f.id, ids);
      figures.push_back(FigureJson(f, grids, options));
    }
    j["figures"] = std::move(figures);
    return j;
  }
  Json operator()(const HtmlBoxPlotGroup& g) const {
    CheckId(g.id, ids);
    Json j{{"kind", "distributions"}, {"id", g.id}, {"title", g.title}, {"note", g.note}};
    Json charts = Json::array();
    for (const HtmlBoxPlot& c : g.charts) {
      CheckId(c.id, ids);
      Json groups = Json::array();
      for (const auto& [label, values] : c.groups) {
        groups.push_back({{"label", label}, {"values", Numbers(values, 6)}});
      }
      charts.push_back(
          {{"id", c.id}, {"title", c.title}, {"y_label", c.y_label}, {"groups", groups}});
    }
    j["charts"] = std::move(charts);
    return j;
  }
  Json operator()(const HtmlText& t) const {
    CheckId(t.id, ids);
    return Json{{"kind", "text"},
                {"id", t.id},
                {"title", t.title},
                {"text", t.text},
                {"pre", t.preformatted}};
  }
};

}  // namespace

bool HtmlReportAvailable() noexcept { return detail::kHtmlAssetsPresent; }

const char* HtmlUnavailableMessage() noexcept {
  return "this build of suspsim has no HTML report: the plotting library (uPlot, in "
         "web/node_modules) was missing when it was configured; run scripts/setup.sh, then "
         "configure and build again";
}

DecimatedGrid FigureGrid(double t_begin_s, double t_end_s, std::size_t columns) {
  DecimatedGrid grid;
  grid.t_s.reserve(2 * columns);
  const double width = (t_end_s - t_begin_s) / static_cast<double>(columns);
  for (std::size_t c = 0; c < columns; ++c) {
    const double left = t_begin_s + width * static_cast<double>(c);
    grid.t_s.push_back(left + 0.25 * width);
    grid.t_s.push_back(left + 0.75 * width);
  }
  return grid;
}

std::vector<double> DecimateMinMax(const HtmlLine& line, double t_begin_s, double t_end_s,
                                   std::size_t columns) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> out(2 * columns, nan);
  const double width = (t_end_s - t_begin_s) / static_cast<double>(columns);
  // per column: the index of the first sample, of the minimum and of the maximum
  std::vector<std::size_t> lo(columns, SIZE_MAX), hi(columns, SIZE_MAX);
  for (std::size_t i = 0; i < line.t_s.size(); ++i) {
    const double v = line.value[i];
    if (!std::isfinite(v)) continue;
    const double at = (line.t_s[i] - t_begin_s) / width;
    const auto c = static_cast<std::size_t>(
        std::clamp(at, 0.0, static_cast<double>(columns) - 1.0));  // t_end falls in the last
    if (lo[c] == SIZE_MAX || v < line.value[lo[c]]) lo[c] = i;
    if (hi[c] == SIZE_MAX || v > line.value[hi[c]]) hi[c] = i;
  }
  for (std::size_t c = 0; c < columns; ++c) {
    if (lo[c] == SIZE_MAX) continue;
    if (line.kind == HtmlLine::Kind::kPoints) {  // one marker per column: the largest |value|
      const double a = line.value[lo[c]], b = line.value[hi[c]];
      out[2 * c] = std::abs(a) > std::abs(b) ? a : b;
      continue;
    }
    // the extremes in the order they occur, so that the drawn curve goes the way the line goes
    const std::size_t first = std::min(lo[c], hi[c]), second = std::max(lo[c], hi[c]);
    out[2 * c] = line.value[first];
    out[2 * c + 1] = line.value[second];
  }
  return out;
}

std::string EscapeJsonForScript(const std::string& json) {
  std::string out;
  out.reserve(json.size() + json.size() / 16);
  for (std::size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (c == '<') {
      out += "\\u003c";
    } else if (c == '>') {
      out += "\\u003e";
    } else if (c == '&') {
      out += "\\u0026";
    } else if (c == '\xE2' && i + 2 < json.size() && json[i + 1] == '\x80' &&
               (json[i + 2] == '\xA8' || json[i + 2] == '\xA9')) {
      out += json[i + 2] == '\xA8' ? "\\u2028" : "\\u2029";
      i += 2;
    } else {
      out += c;
    }
  }
  return out;
}

std::string RenderHtmlReport(const HtmlReport& report, const HtmlRenderOptions& options) {
  if (!HtmlReportAvailable()) throw std::logic_error(HtmlUnavailableMessage());
  if (options.columns == 0) throw std::invalid_argument("html report: columns must be > 0");
  Grids grids;
  std::set<std::string> ids;
  Json sections = Json::array();
  for (const HtmlSection& section : report.sections) {
    sections.push_back(std::visit(SectionJson{grids, options, ids}, section));
  }
  Json data;
  data["title"] = report.title;
  data["subtitle"] = report.subtitle;
  data["generator"] =
      fmt::format("suspsim {}; plots by uPlot {}", SUSPSIM_VERSION, detail::kUplotVersion);
  data["grids"] = std::move(grids.arrays);
  data["sections"] = std::move(sections);
  // invalid UTF-8 (a scenario file is not required to be valid UTF-8) becomes U+FFFD
  const std::string json = data.dump(-1, ' ', false, Json::error_handler_t::replace);

  std::string page;
  page.reserve(json.size() + 80000);
  page +=
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<meta name=\"generator\" content=\"suspsim\">\n<title>suspsim report</title>\n<style>\n";
  page += detail::kUplotCss;
  page += "\n</style>\n<style>\n";
  page += detail::kReportCss;
  page +=
      "\n</style>\n</head>\n<body>\n<noscript>This report draws its tables and plots with "
      "JavaScript; allow scripts for this file.</noscript>\n"
      "<script type=\"application/json\" id=\"suspsim-data\">";
  page += EscapeJsonForScript(json);
  page += "</script>\n<script>\n";
  page += detail::kUplotJs;
  page += "\n</script>\n<script>\n";
  page += detail::kReportJs;
  page += "\n</script>\n</body>\n</html>\n";
  return page;
}

void WriteHtmlReport(const std::filesystem::path& path, const HtmlReport& report,
                     const HtmlRenderOptions& options) {
  WriteFileAtomically(path, RenderHtmlReport(report, options));
}

}  // namespace suspsim
