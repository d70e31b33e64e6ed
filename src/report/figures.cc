#include "suspsim/report/figures.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <thread>
#include <utility>

#include <fmt/format.h>

#include "suspsim/io/output.h"
#include "suspsim/report/controller_style.h"

extern char** environ;  // NOLINT: POSIX, for posix_spawnp

namespace suspsim {
namespace {

namespace fs = std::filesystem;

/* ---- styles: one colour (Okabe-Ito palette) and one dash pattern per controller, defined
   identically in every script, so a controller looks the same in every figure ---------------- */

using LineStyle = ControllerLineStyle;

constexpr std::string_view kGuideStyle = R"(lc rgb "#555555" dt (9,5) lw 1.6)";
constexpr std::string_view kFaultFill = "#e6e6e6";
constexpr int kGuideLineStyle = 90;  // style number of bounds and limits

// A zoom row leaves out controllers whose steady-state RMS exceeds this fraction of the passive
// one: they would set the y range and flatten the rest. (RMS, not peak: a short spike at the
// fault switching should not hide a controller that is small the rest of the time.)
constexpr double kOffScaleFraction = 0.3;
// Samples drawn per curve over the whole run (thinning with `every`).
constexpr std::size_t kTargetPointsPerCurve = 1500;
constexpr std::size_t kMaxParallelGnuplot = 2;

constexpr std::string_view kThetaV = "theta_v_norm";
constexpr std::string_view kThetaPsi = "theta_psi_norm";

/* ---- the runs: length, end and steady-state RMS of the columns the figures draw, from the
   trajectories in memory (through TrajectoryRow, so the values are those of the CSVs the scripts
   read) ------------------------------------------------------------------------------------- */

constexpr std::string_view kTimeColumn = "t_s";
// clang-format off
constexpr std::string_view kRequiredColumns[] = {
    "z_s_m", "psi_rad", "z_s_ddot_m_per_s2", "psi_ddot_rad_per_s2", "rsd_f", "rsd_r", "rtf",
    "rtf_f", "rtf_r", "Fv_N", "Fpsi_Nm", "bound_heave_m", "bound_pitch_rad"};
// clang-format on

struct DrawnRun {
  std::string controller;
  bool fault{false};
  std::string csv_in_script;  // as the scripts name it: relative to OUT/figures when possible
  std::size_t num_rows{0};    // rows of the CSV: one per sample
  double t_end_s{0.0};
  std::map<std::string, double, std::less<>> zoom_rms;  // RMS over t >= zoom start
  bool has_zoom_samples{false};
  bool has_theta{false};

  double ZoomRms(std::string_view column) const {
    const auto it = zoom_rms.find(column);
    return it == zoom_rms.end() ? 0.0 : it->second;
  }
};

// Where each of kRequiredColumns is in TrajectoryRow(): the scripts read them and the time from
// the CSV by these names, so a renamed column must fail here rather than in gnuplot.
std::vector<std::size_t> RequiredColumnIndices() {
  const std::vector<std::string> columns = TrajectoryColumns();
  auto index_of = [&columns](std::string_view name) {
    const auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end()) {
      throw std::logic_error(fmt::format("figures: the trajectory CSV has no column '{}'", name));
    }
    return static_cast<std::size_t>(it - columns.begin());
  };
  index_of(kTimeColumn);
  std::vector<std::size_t> indices;
  for (const std::string_view name : kRequiredColumns) indices.push_back(index_of(name));
  return indices;
}

// A run the figures can draw: its samples in memory, its CSV on disk for the scripts.
void CheckRun(const FigureRun& run) {
  if (run.trajectory == nullptr) {
    throw std::invalid_argument(fmt::format("figures: the run of {} (CSV {}) has no trajectory",
                                            run.controller, run.csv.string()));
  }
  if (run.trajectory->samples.empty()) {
    throw std::runtime_error(fmt::format("figures: the run of {} (CSV {}) has no samples",
                                         run.controller, run.csv.string()));
  }
  std::error_code ec;
  if (!fs::is_regular_file(run.csv, ec)) {
    throw std::runtime_error(fmt::format("figures: cannot find the trajectory CSV {}{}",
                                         run.csv.string(), ec ? ": " + ec.message() : ""));
  }
}

bool HasSignal(const Trajectory& trajectory, std::string_view name) {
  const auto& names = trajectory.signal_names;
  return std::find(names.begin(), names.end(), name) != names.end();
}

DrawnRun SummariseRun(const FigureRun& run, const fs::path& figures_dir, double zoom_start_s) {
  CheckRun(run);
  DrawnRun drawn;
  drawn.controller = run.controller;
  drawn.fault = run.fault;
  drawn.has_theta = HasSignal(*run.trajectory, kThetaV) && HasSignal(*run.trajectory, kThetaPsi);

  // Non-finite values (a diverged run) are left out of the RMS, as gnuplot leaves them out.
  const std::vector<std::size_t> indices = RequiredColumnIndices();
  std::vector<double> sum_squares(indices.size(), 0.0);
  std::vector<std::size_t> count(indices.size(), 0);
  for (const Sample& s : run.trajectory->samples) {
    ++drawn.num_rows;
    if (std::isfinite(s.t_s)) drawn.t_end_s = std::max(drawn.t_end_s, s.t_s);
    if (!(s.t_s >= zoom_start_s)) continue;
    drawn.has_zoom_samples = true;
    const auto row = TrajectoryRow(s, run.heave_envelope, run.pitch_envelope);
    for (std::size_t k = 0; k < indices.size(); ++k) {
      const double value = row[indices[k]];
      if (std::isfinite(value)) {
        sum_squares[k] += value * value;
        ++count[k];
      }
    }
  }
  for (std::size_t k = 0; k < indices.size(); ++k) {
    drawn.zoom_rms[std::string(kRequiredColumns[k])] =
        count[k] == 0 ? 0.0 : std::sqrt(sum_squares[k] / static_cast<double>(count[k]));
  }

  // The scripts run in OUT/figures: name the CSV relative to it, so OUT can be moved.
  const fs::path csv = fs::absolute(run.csv).lexically_normal();
  const fs::path relative = csv.lexically_relative(figures_dir);
  drawn.csv_in_script = (relative.empty() ? csv : relative).generic_string();
  return drawn;
}

/* ---- gnuplot text ---------------------------------------------------------------------------- */

// Text shown literally in enhanced mode, as the body of a double-quoted gnuplot string.
std::string LiteralBody(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (std::string_view("_^{}@&~").find(c) != std::string_view::npos) out += "\\\\";
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

// A double-quoted gnuplot string from a body (enhanced text written by this file, or LiteralBody).
std::string Quote(std::string_view body) { return fmt::format("\"{}\"", body); }

// A single-quoted gnuplot string (no escapes but '' for ').
std::string SingleQuoted(std::string_view text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') out += '\'';
    out += c;
  }
  return out + "'";
}

/* ---- figure definitions ---------------------------------------------------------------------- */

struct Quantity {
  std::string_view column;
  std::string_view part;      // panel-title suffix ("front"), "" for a single quantity
  std::string_view ylabel;    // enhanced text, with units
  std::string_view envelope;  // column of the bound drawn at +/- (dashed), "" for none
  double limit{0.0};          // drawn at +/- limit (symmetric) or + limit; 0 for none
  bool symmetric_limit{false};
  bool zoom{true};  // a zoom row below the full-scale row
};

struct PaperFigure {
  std::string_view name;
  std::string_view caption;
  std::vector<Quantity> quantities;
};

std::vector<PaperFigure> TimeResponseFigures() {
  return {
      {"fig03",
       "Figure 3. Sprung mass vertical displacement",
       {{"z_s_m", "", "z_s (m)", "bound_heave_m"}}},
      {"fig04",
       "Figure 4. Sprung mass angular displacement",
       {{"psi_rad", "", "ψ (rad)", "bound_pitch_rad"}}},
      {"fig05",
       "Figure 5. Sprung mass vertical acceleration",
       {{"z_s_ddot_m_per_s2", "", "d^2z_s/dt^2 (m/s^2)", ""}}},
      {"fig06",
       "Figure 6. Sprung mass angular acceleration",
       {{"psi_ddot_rad_per_s2", "", "d^2ψ/dt^2 (rad/s^2)", ""}}},
      {"fig07",
       "Figure 7. Relative suspension deflection",
       {{"rsd_f", "front", "RSD_f (–)", "", 1.0, true},
        {"rsd_r", "rear", "RSD_r (–)", "", 1.0, true}}},
      {"fig08",
       "Figure 8. Relative tire force",
       {{"rtf", "eq. (13)", "RTF (–)", "", 1.0, false},
        {"rtf_f", "front wheel", "RTF_f (–)", "", 1.0, false, false},
        {"rtf_r", "rear wheel", "RTF_r (–)", "", 1.0, false, false}}},
      {"fig09", "Figure 9. Control signal F_v (applied)", {{"Fv_N", "", "F_v (N)", ""}}},
      {"fig10", "Figure 10. Control signal F_ψ (applied)", {{"Fpsi_Nm", "", "F_ψ (N m)", ""}}},
  };
}

/* ---- a figure as panels: what each panel draws, independent of gnuplot syntax ---------------- */

struct Series {
  std::size_t run;
  std::string column;
  int style;       // line style number of the controller
  bool markers;    // fault run in figure 11
  bool zoom_only;  // draw only t >= zoom start (keeps the transient out of the y range)
};

struct Panel {
  std::string title;  // enhanced-text bodies (see Quote)
  std::string ylabel;
  double x_min_s{0.0}, x_max_s{0.0};
  bool shade_fault{false};
  std::vector<Series> series;
  std::optional<std::pair<std::size_t, std::string>> envelope;  // run, column
  double limit{0.0};
  bool symmetric_limit{false};
  bool guides_set_range{true};  // bounds and limits take part in autoscaling
};

struct KeyEntry {
  std::string title;  // enhanced-text body
  std::string how;    // "with lines ls 3" ...
};

struct FigureSpec {
  std::string name;
  std::string caption;  // enhanced-text body
  int rows{0}, cols{0};
  std::vector<Panel> panels;  // row-major
  std::vector<KeyEntry> key;
};

struct Context {
  const std::vector<DrawnRun>& runs;
  const std::vector<std::string>& controllers;  // drawing order, index + 1 = line style
  const FigureOptions& options;
  double t_end_s;
};

int StyleOf(const Context& ctx, const std::string& controller) {
  const auto it = std::find(ctx.controllers.begin(), ctx.controllers.end(), controller);
  return static_cast<int>(it - ctx.controllers.begin()) + 1;
}

// Runs of one fault case in controller order.
std::vector<std::size_t> RunsOf(const Context& ctx, bool fault) {
  std::vector<std::size_t> selected;
  for (const std::string& controller : ctx.controllers) {
    for (std::size_t i = 0; i < ctx.runs.size(); ++i) {
      if (ctx.runs[i].controller == controller && ctx.runs[i].fault == fault) selected.push_back(i);
    }
  }
  return selected;
}

std::string FaultCaseTitle(bool fault) { return fault ? "(b) Actuator fault" : "(a) Fault-free"; }

std::string FaultWindowText(const FigureOptions& options) {
  return fmt::format("fault {:g}–{:g} s", options.fault_start_s, options.fault_end_s);
}

Panel FullPanel(const Context& ctx, const Quantity& q, bool fault) {
  Panel p;
  std::string title = FaultCaseTitle(fault);
  if (fault)
    title +=
        fmt::format(", {:g} s ≤ t < {:g} s", ctx.options.fault_start_s, ctx.options.fault_end_s);
  if (!q.part.empty()) title += fmt::format(" — {}", q.part);
  p.title = title;
  p.ylabel = std::string(q.ylabel);
  p.x_min_s = 0.0;
  p.x_max_s = ctx.t_end_s;
  p.shade_fault = fault;
  for (const std::size_t i : RunsOf(ctx, fault)) {
    p.series.push_back(
        {i, std::string(q.column), StyleOf(ctx, ctx.runs[i].controller), false, false});
  }
  if (!q.envelope.empty() && !p.series.empty())
    p.envelope = {{p.series.front().run, std::string(q.envelope)}};
  p.limit = q.limit;
  p.symmetric_limit = q.symmetric_limit;
  return p;
}

// Steady state, active controllers only, those far above the rest left out (named in the title).
Panel ZoomPanel(const Context& ctx, const Quantity& q, bool fault) {
  Panel p = FullPanel(ctx, q, fault);
  p.x_min_s = std::min(ctx.options.zoom_start_s, ctx.t_end_s);
  p.series.clear();
  p.guides_set_range = false;

  const std::vector<std::size_t> runs = RunsOf(ctx, fault);
  double passive_rms = 0.0;
  std::vector<std::size_t> active;
  for (const std::size_t i : runs) {
    const DrawnRun& run = ctx.runs[i];
    if (run.controller == "passive") {
      passive_rms = std::max(passive_rms, run.ZoomRms(q.column));
    } else if (run.has_zoom_samples) {
      active.push_back(i);
    }
  }
  std::vector<std::size_t> shown;
  for (const std::size_t i : active) {
    if (passive_rms <= 0.0 || ctx.runs[i].ZoomRms(q.column) <= kOffScaleFraction * passive_rms) {
      shown.push_back(i);
    }
  }
  if (shown.empty()) shown = active;  // nothing stands out: show them all

  std::vector<std::string> left_out;
  for (const std::size_t i : runs) {
    if (std::find(shown.begin(), shown.end(), i) == shown.end())
      left_out.push_back(ctx.runs[i].controller);
  }
  for (const std::size_t i : shown) {
    p.series.push_back(
        {i, std::string(q.column), StyleOf(ctx, ctx.runs[i].controller), false, true});
  }

  std::string title =
      fmt::format("{}, zoom {:g}–{:g} s", fault ? "(b) Actuator fault" : "(a) Fault-free",
                  p.x_min_s, p.x_max_s);
  if (!q.part.empty()) title += fmt::format(" — {}", q.part);
  if (!left_out.empty()) {
    std::string names;
    for (const std::string& name : left_out) names += (names.empty() ? "" : ", ") + name;
    title += fmt::format("; not drawn: {}", LiteralBody(names));
  }
  p.title = title;
  return p;
}

std::vector<KeyEntry> ControllerKey(const Context& ctx, const FigureSpec& spec) {
  std::vector<KeyEntry> key;
  std::vector<bool> used(ctx.controllers.size(), false);
  for (const Panel& p : spec.panels) {
    for (const Series& s : p.series) used[static_cast<std::size_t>(s.style - 1)] = true;
  }
  for (std::size_t c = 0; c < ctx.controllers.size(); ++c) {
    if (used[c])
      key.push_back({LiteralBody(ctx.controllers[c]), fmt::format("with lines ls {}", c + 1)});
  }
  return key;
}

FigureSpec TimeResponseFigure(const Context& ctx, const PaperFigure& figure) {
  FigureSpec spec;
  spec.name = std::string(figure.name);
  spec.caption = std::string(figure.caption);
  spec.cols = 2;
  bool any_envelope = false, any_limit = false, symmetric = false;
  for (const Quantity& q : figure.quantities) {
    for (const bool fault : {false, true}) spec.panels.push_back(FullPanel(ctx, q, fault));
    ++spec.rows;
    if (q.zoom) {
      for (const bool fault : {false, true}) spec.panels.push_back(ZoomPanel(ctx, q, fault));
      ++spec.rows;
    }
    any_envelope = any_envelope || !q.envelope.empty();
    if (q.limit != 0.0) {
      any_limit = true;
      symmetric = q.symmetric_limit;
    }
  }
  spec.key = ControllerKey(ctx, spec);
  const std::string guide = fmt::format("with lines ls {}", kGuideLineStyle);
  if (any_envelope) spec.key.push_back({"± bound β δ(t)", guide});
  if (any_limit) spec.key.push_back({symmetric ? "limit ±1" : "limit 1", guide});
  spec.key.push_back(
      {FaultWindowText(ctx.options),
       fmt::format("with boxes fs solid 1.0 border lc rgb \"#aaaaaa\" fc rgb \"{}\"", kFaultFill)});
  return spec;
}

// Figure 11: rows = adaptive controllers, columns = ||theta_v||, ||theta_psi||, both fault cases.
std::optional<FigureSpec> AdaptiveLawFigure(const Context& ctx) {
  FigureSpec spec;
  spec.name = "fig11";
  spec.caption = "Figure 11. Adaptive laws: norms of the fuzzy weight vectors";
  spec.cols = 2;
  for (const std::string& controller : ctx.controllers) {
    std::vector<std::size_t> runs;
    for (const bool fault : {false, true}) {
      for (std::size_t i = 0; i < ctx.runs.size(); ++i) {
        const DrawnRun& r = ctx.runs[i];
        if (r.controller == controller && r.fault == fault && r.has_theta) runs.push_back(i);
      }
    }
    if (runs.empty()) continue;
    ++spec.rows;
    const int style = StyleOf(ctx, controller);
    const std::pair<std::string_view, std::string_view> columns[] = {{kThetaV, "(a) ‖θ_v‖"},
                                                                     {kThetaPsi, "(b) ‖θ_ψ‖"}};
    for (const auto& [column, symbol] : columns) {
      Panel p;
      p.title = fmt::format("{}, {}", symbol, LiteralBody(controller));
      p.ylabel = column == kThetaV ? "‖θ_v‖ (–)" : "‖θ_ψ‖ (–)";
      p.x_max_s = ctx.t_end_s;
      for (const std::size_t i : runs) {
        p.series.push_back({i, std::string(column), style, ctx.runs[i].fault, false});
        p.shade_fault = p.shade_fault || ctx.runs[i].fault;
      }
      spec.panels.push_back(std::move(p));
    }
    for (const bool fault : {false, true}) {
      const bool present = std::any_of(runs.begin(), runs.end(),
                                       [&](std::size_t i) { return ctx.runs[i].fault == fault; });
      if (!present) continue;
      spec.key.push_back({LiteralBody(controller) + (fault ? ", actuator fault" : ", fault-free"),
                          fault ? fmt::format("with linespoints ls {} pt 7 ps 0.9", style)
                                : fmt::format("with lines ls {}", style)});
    }
  }
  if (spec.rows == 0) return std::nullopt;
  spec.key.push_back(
      {FaultWindowText(ctx.options),
       fmt::format("with boxes fs solid 1.0 border lc rgb \"#aaaaaa\" fc rgb \"{}\"", kFaultFill)});
  return spec;
}

/* ---- the script ------------------------------------------------------------------------------ */

using ScriptOut = std::back_insert_iterator<fmt::memory_buffer>;

constexpr int kWidth_px = 1600;

int HeightPx(const FigureSpec& spec) {
  return spec.rows <= 2 ? 1000 : 1000 + 225 * (spec.rows - 2);
}

void WriteScriptHeader(ScriptOut out, const FigureSpec& spec) {
  fmt::format_to(
      out,
      "# {0}.gp: {1}\n"
      "# Written by suspsim (src/report/figures.cc). Run it in this folder: gnuplot {0}.gp\n"
      "# It writes {0}.png and {0}.svg; other names, or '' to skip one:\n"
      "#   gnuplot -e \"png_out='a.png'; svg_out=''\" {0}.gp\n"
      "if (!exists(\"png_out\")) png_out = '{0}.png'\n"
      "if (!exists(\"svg_out\")) svg_out = '{0}.svg'\n"
      "set encoding utf8\n\n",
      spec.name, spec.caption);
}

// The columns of each run's data block ($runN), in the order the panels first need them.
using BlockColumns = std::map<std::size_t, std::vector<std::string>>;

BlockColumns ColumnsOfRuns(const FigureSpec& spec) {
  BlockColumns columns_of_run;
  auto need = [&columns_of_run](std::size_t run, const std::string& column) {
    auto& columns = columns_of_run[run];
    if (std::find(columns.begin(), columns.end(), column) == columns.end())
      columns.push_back(column);
  };
  for (const Panel& p : spec.panels) {
    for (const Series& s : p.series) need(s.run, s.column);
    if (p.envelope) need(p.envelope->first, p.envelope->second);
  }
  return columns_of_run;
}

// The gnuplot column number of `column` in the run's data block (column 1 is t_s).
long ColumnNumber(const BlockColumns& blocks, std::size_t run, const std::string& column) {
  const auto& columns = blocks.at(run);
  return std::find(columns.begin(), columns.end(), column) - columns.begin() + 2;
}

// Data: each CSV read once, by column name, thinned to about kTargetPointsPerCurve samples.
void WriteDataBlocks(ScriptOut out, const Context& ctx, const BlockColumns& blocks) {
  fmt::format_to(out,
                 "# ---- data: t_s and the drawn columns of each run, by name\n"
                 "set datafile separator comma\n");
  for (const auto& [run, columns] : blocks) {
    const DrawnRun& r = ctx.runs[run];
    const std::size_t every = std::max<std::size_t>(1, r.num_rows / kTargetPointsPerCurve);
    fmt::format_to(out, "set table $run{}  # {}, fault {}\nplot {} using \"{}\"", run, r.controller,
                   r.fault ? "on" : "off", SingleQuoted(r.csv_in_script), kTimeColumn);
    for (const std::string& c : columns) fmt::format_to(out, ":\"{}\"", c);
    fmt::format_to(out, " every {} with table\nunset table\n", every);
  }
  fmt::format_to(out, "set datafile separator whitespace\n\n");
}

LineStyle StyleOfController(const Context& ctx, std::size_t c) {
  return suspsim::StyleOfController(ctx.controllers, c);
}

void WriteStyles(ScriptOut out, const Context& ctx) {
  fmt::format_to(
      out, "# ---- styles: one colour and dash pattern per controller, the same in every figure\n");
  for (std::size_t c = 0; c < ctx.controllers.size(); ++c) {
    const LineStyle style = StyleOfController(ctx, c);
    fmt::format_to(out, "set style line {} lc rgb \"{}\" dt {} lw {:g}  # {}\n", c + 1,
                   style.colour, style.dash, style.width, ctx.controllers[c]);
  }
  fmt::format_to(
      out,
      "set style line {} {}  # bounds and limits\n"
      "set key noautotitle\n"
      "set grid lc rgb \"#d0d0d0\" lw 1\n"
      "set format y \"%h\"\n"
      "set offsets 0, 0, graph 0.04, graph 0.04  # curves and limits clear of the frame\n\n",
      kGuideLineStyle, kGuideStyle);
}

// Layout in pixels: caption and key on top, then rows of panels, each with its title above
// and its time axis below. Fixed plot areas keep the panels aligned whatever the tic labels.
constexpr double kTop_px = 88, kBottom_px = 8, kLeft_px = 112, kGap_px = 120, kRight_px = 22;
constexpr double kTitle_px = 28, kAxis_px = 52;

struct PageLayout {
  double w, h;
  double plot_w;  // width of a panel's plot area
  double row_h;   // height of a row of panels, title and time axis included

  explicit PageLayout(const FigureSpec& spec)
      : w(kWidth_px),
        h(HeightPx(spec)),
        plot_w((w - kLeft_px - kRight_px - (spec.cols - 1) * kGap_px) / spec.cols),
        row_h((h - kTop_px - kBottom_px) / spec.rows) {}

  // The margins that put the plot area at these distances from the left and the top edge.
  std::string Margins(double left_px, double right_px, double top_px, double bottom_px) const {
    return fmt::format(
        "    set lmargin at screen {:.4f}; set rmargin at screen {:.4f}\n"
        "    set tmargin at screen {:.4f}; set bmargin at screen {:.4f}\n",
        left_px / w, right_px / w, 1.0 - top_px / h, 1.0 - bottom_px / h);
  }
};

// Opens the loop over the two images (PNG, then SVG) and the multiplot with the caption.
void WriteImageLoopStart(ScriptOut out, const FigureSpec& spec) {
  fmt::format_to(out,
                 "do for [pass = 1:2] {{\n"
                 "  image = (pass == 1) ? png_out : svg_out\n"
                 "  if (strlen(image) > 0) {{\n"
                 "    if (pass == 1) {{\n"
                 "      set terminal pngcairo size {0},{1} font \",11\"\n"
                 "    }} else {{\n"
                 "      set terminal svg size {0},{1} dynamic font \",11\"\n"
                 "    }}\n"
                 "    set output image\n"
                 "    set multiplot title {2} font \",15\"\n",
                 kWidth_px, HeightPx(spec), Quote(spec.caption));
}

// The key of the whole figure: a strip of dummy curves under the caption; then the settings
// the panels share.
void WriteKeyStrip(ScriptOut out, const FigureSpec& spec, const PageLayout& layout) {
  fmt::format_to(out, "\n    # key\n{}", layout.Margins(kLeft_px, layout.w - kRight_px, 40, 72));
  fmt::format_to(
      out,
      "    unset border; unset tics; unset xlabel; unset ylabel; unset title; unset grid\n"
      "    unset object 1; unset label 1\n"
      "    set xrange [0:1]; set yrange [0:1]\n"
      "    set key center center horizontal maxrows 1 reverse Left samplen 4 width 2\n"
      "    plot ");
  for (std::size_t e = 0; e < spec.key.size(); ++e) {
    fmt::format_to(out, "{}NaN title {} {}", e == 0 ? "" : ", \\\n         ",
                   Quote(spec.key[e].title), spec.key[e].how);
  }
  fmt::format_to(out,
                 "\n    unset key\n"
                 "    set border; set xtics; set ytics nomirror; set grid\n"
                 "    set xlabel \"t (s)\" offset 0,0.6\n");
}

// What a panel's plot command draws: its curves, then the envelope and the limits (which take
// part in the autoscaling only where guides_set_range says so).
std::vector<std::string> PlotElements(const Panel& p, const BlockColumns& blocks) {
  std::vector<std::string> elements;
  if (p.series.empty()) elements.emplace_back("2 notitle");
  for (const Series& s : p.series) {
    const long c = ColumnNumber(blocks, s.run, s.column);
    const std::string y =
        s.zoom_only ? fmt::format("($1 >= {:g} ? ${} : NaN)", p.x_min_s, c) : fmt::format("{}", c);
    elements.push_back(
        s.markers ? fmt::format("$run{} using 1:{} with linespoints ls {} pt 7 ps 0.9 pi {}", s.run,
                                y, s.style, kTargetPointsPerCurve / 15)
                  : fmt::format("$run{} using 1:{} with lines ls {}", s.run, y, s.style));
  }
  const std::string_view scale = p.guides_set_range ? "" : " noautoscale";
  if (p.envelope) {
    const long c = ColumnNumber(blocks, p.envelope->first, p.envelope->second);
    elements.push_back(fmt::format("$run{0} using 1:{1} with lines ls {2}{3}", p.envelope->first, c,
                                   kGuideLineStyle, scale));
    elements.push_back(fmt::format("$run{0} using 1:(-${1}) with lines ls {2}{3}",
                                   p.envelope->first, c, kGuideLineStyle, scale));
  }
  if (p.limit != 0.0) {
    elements.push_back(fmt::format("{:g} with lines ls {}{}", p.limit, kGuideLineStyle, scale));
    if (p.symmetric_limit) {
      elements.push_back(fmt::format("{:g} with lines ls {}{}", -p.limit, kGuideLineStyle, scale));
    }
  }
  return elements;
}

// Panel k of the row-major grid: its place, title, axes, fault shading and plot command.
void WritePanel(ScriptOut out, const Context& ctx, const FigureSpec& spec, const PageLayout& layout,
                std::size_t k, const BlockColumns& blocks) {
  const Panel& p = spec.panels[k];
  // NOLINTNEXTLINE(bugprone-integer-division): the grid row index, truncation intended.
  const double row = static_cast<double>(k / static_cast<std::size_t>(spec.cols));
  const double col = static_cast<double>(k % static_cast<std::size_t>(spec.cols));
  const double left_px = kLeft_px + col * (layout.plot_w + kGap_px);
  const double top_px = kTop_px + row * layout.row_h + kTitle_px;
  fmt::format_to(out, "\n    # panel {}\n{}", k + 1,
                 layout.Margins(left_px, left_px + layout.plot_w, top_px,
                                kTop_px + (row + 1) * layout.row_h - kAxis_px));
  fmt::format_to(out, "    set title {} offset 0,-0.4\n    set ylabel {}\n", Quote(p.title),
                 Quote(p.ylabel));
  fmt::format_to(out, "    set xrange [{:g}:{:g}]\n", p.x_min_s, p.x_max_s);
  if (p.shade_fault) {
    fmt::format_to(out,
                   "    set object 1 rect from {:g}, graph 0 to {:g}, graph 1 behind fc rgb \"{}\" "
                   "fs solid 1.0 noborder\n",
                   ctx.options.fault_start_s, ctx.options.fault_end_s, kFaultFill);
  } else {
    fmt::format_to(out, "    unset object 1\n");
  }
  if (p.series.empty()) {
    fmt::format_to(out,
                   "    set yrange [-1:1]\n    set label 1 \"no run to draw\" at graph 0.5, "
                   "graph 0.5 center\n");
  } else {
    fmt::format_to(out, "    set autoscale y; set autoscale yfix\n    unset label 1\n");
  }
  const std::vector<std::string> elements = PlotElements(p, blocks);
  fmt::format_to(out, "    plot ");
  for (std::size_t e = 0; e < elements.size(); ++e) {
    fmt::format_to(out, "{}{}", e == 0 ? "" : ", \\\n         ", elements[e]);
  }
  fmt::format_to(out, "\n");
}

void WriteImageLoopEnd(ScriptOut out) {
  fmt::format_to(out,
                 "\n    unset multiplot\n"
                 "    set output\n"
                 "  }}\n"
                 "}}\n");
}

// The whole script of one figure: data blocks, styles, then each image's key and panels.
std::string WriteScript(const Context& ctx, const FigureSpec& spec) {
  fmt::memory_buffer b;
  const ScriptOut out = std::back_inserter(b);
  WriteScriptHeader(out, spec);
  const BlockColumns blocks = ColumnsOfRuns(spec);
  WriteDataBlocks(out, ctx, blocks);
  WriteStyles(out, ctx);
  const PageLayout layout(spec);
  WriteImageLoopStart(out, spec);
  WriteKeyStrip(out, spec, layout);
  for (std::size_t k = 0; k < spec.panels.size(); ++k) {
    WritePanel(out, ctx, spec, layout, k, blocks);
  }
  WriteImageLoopEnd(out);
  return fmt::to_string(b);
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file << text;
  file.close();
  if (!file) throw std::runtime_error(fmt::format("figures: cannot write {}", path.string()));
}

/* ---- running gnuplot ------------------------------------------------------------------------- */

// gnuplot with `args`, stdin from /dev/null, stdout and stderr to `log` (or /dev/null).
pid_t SpawnGnuplot(const std::vector<std::string>& args, const std::string& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.empty() ? "/dev/null" : log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>("gnuplot"));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int error = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) {
    throw std::runtime_error(fmt::format("figures: cannot start gnuplot{}: {}",
                                         error == ENOENT ? " (not on PATH)" : "",
                                         std::strerror(error)));
  }
  return pid;
}

// The exit code, or -1 when the process did not exit normally; nullopt while it runs.
std::optional<int> Poll(pid_t pid, bool block) {
  int status = 0;
  pid_t done = 0;
  do {
    done = waitpid(pid, &status, block ? 0 : WNOHANG);
  } while (done < 0 && errno == EINTR);
  if (done == 0) return std::nullopt;
  if (done < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Job {
  std::string figure;
  fs::path script, log;
  std::vector<std::pair<fs::path, fs::path>> images;  // written by gnuplot, final name
  pid_t pid{-1};
};

std::string ReadLog(const fs::path& log) {
  std::ifstream in(log, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  std::string s = std::move(text).str();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  constexpr std::size_t kMaxChars = 4000;  // the end of a long log: the error comes last
  if (s.size() > kMaxChars) s = "..." + s.substr(s.size() - kMaxChars);
  return s;
}

// The error text when the job failed; renames its images into place when it succeeded.
std::optional<std::string> Finish(const Job& job, int exit_code) {
  std::error_code ignored;
  std::optional<std::string> error;
  if (exit_code != 0) {
    error = fmt::format("gnuplot failed on {} (exit status {}): {}", job.script.string(), exit_code,
                        ReadLog(job.log));
  } else {
    for (const auto& [written, final_name] : job.images) {
      if (fs::file_size(written, ignored) == 0 || ignored) {
        error = fmt::format("gnuplot wrote no {} for {}: {}", final_name.filename().string(),
                            job.script.string(), ReadLog(job.log));
        break;
      }
    }
  }
  if (error) {
    for (const auto& image : job.images) fs::remove(image.first, ignored);
    return fmt::format("figures: {}: {}", job.figure, *error);
  }
  for (const auto& [written, final_name] : job.images) {
    std::error_code ec;
    fs::rename(written, final_name, ec);
    if (ec) {
      return fmt::format("figures: {}: cannot rename {} to {}: {}", job.figure, written.string(),
                         final_name.string(), ec.message());
    }
  }
  // Keep the log only when gnuplot said something (warnings).
  if (fs::file_size(job.log, ignored) == 0) fs::remove(job.log, ignored);
  return std::nullopt;
}

std::vector<std::string> ControllerOrder(const std::vector<FigureRun>& runs) {
  std::vector<std::string> names;
  names.reserve(runs.size());
  for (const FigureRun& r : runs) names.push_back(r.controller);
  return DrawingOrder(names);
}

std::vector<DrawnRun> SummariseRuns(const std::vector<FigureRun>& runs, const fs::path& figures_dir,
                                    double zoom_start_s) {
  std::vector<DrawnRun> drawn;
  drawn.reserve(runs.size());
  for (const FigureRun& run : runs) drawn.push_back(SummariseRun(run, figures_dir, zoom_start_s));
  return drawn;
}

// The common end of the time axes: the latest end of a run.
double EndOfRuns(const std::vector<DrawnRun>& runs) {
  double t_end_s = 0.0;
  for (const DrawnRun& run : runs) t_end_s = std::max(t_end_s, run.t_end_s);
  if (!(t_end_s > 0.0)) throw std::runtime_error("figures: the runs end at t = 0");
  return t_end_s;
}

// Figures 3..10 and, when a run has the weight norms, figure 11.
std::vector<FigureSpec> PaperFigureSpecs(const Context& ctx, const fs::path& figures_dir) {
  std::vector<FigureSpec> specs;
  for (const PaperFigure& figure : TimeResponseFigures())
    specs.push_back(TimeResponseFigure(ctx, figure));
  if (std::optional<FigureSpec> fig11 = AdaptiveLawFigure(ctx)) {
    specs.push_back(std::move(*fig11));
  } else {
    // No adaptive run: remove a figure 11 left by an earlier call, which would not match.
    std::error_code ignored;
    for (const char* extension : {".gp", ".png", ".svg", ".log"}) {
      fs::remove(figures_dir / (std::string("fig11") + extension), ignored);
    }
  }
  return specs;
}

// Writes each figure's script; returns the gnuplot jobs that render their images.
std::vector<Job> WriteScripts(const Context& ctx, const std::vector<FigureSpec>& specs,
                              const fs::path& figures_dir) {
  std::vector<Job> jobs;
  for (const FigureSpec& spec : specs) {
    Job job;
    job.figure = spec.name;
    job.script = figures_dir / (spec.name + ".gp");
    job.log = figures_dir / (spec.name + ".log");
    WriteText(job.script, WriteScript(ctx, spec));
    if (ctx.options.png)
      job.images.emplace_back(figures_dir / (spec.name + ".png.part"),
                              figures_dir / (spec.name + ".png"));
    if (ctx.options.svg)
      job.images.emplace_back(figures_dir / (spec.name + ".svg.part"),
                              figures_dir / (spec.name + ".svg"));
    jobs.push_back(std::move(job));
  }
  return jobs;
}

// gnuplot on the job's script in the figures folder, writing the images to their .part names.
void StartJob(Job& job, const fs::path& figures_dir, const FigureOptions& options) {
  std::string setup =
      fmt::format("cd {}; png_out = {}; svg_out = {}", SingleQuoted(figures_dir.string()),
                  SingleQuoted(options.png ? job.figure + ".png.part" : ""),
                  SingleQuoted(options.svg ? job.figure + ".svg.part" : ""));
  job.pid = SpawnGnuplot({"-e", setup, job.script.string()}, job.log.string());
}

// Finishes the running jobs that have exited (their errors appended); true when one had.
bool ReapJobs(std::vector<Job*>& running, std::vector<std::string>& errors) {
  bool progressed = false;
  for (auto it = running.begin(); it != running.end();) {
    const std::optional<int> code = Poll((*it)->pid, false);
    if (!code) {
      ++it;
      continue;
    }
    if (std::optional<std::string> error = Finish(**it, *code)) errors.push_back(std::move(*error));
    it = running.erase(it);
    progressed = true;
  }
  return progressed;
}

// Runs the jobs, at most kMaxParallelGnuplot at a time; after a failure, starts no more but lets
// the running ones finish, then throws the first failure.
void RenderImages(std::vector<Job>& jobs, const fs::path& figures_dir,
                  const FigureOptions& options) {
  std::vector<std::string> errors;
  std::vector<Job*> running;
  std::size_t next = 0;
  while ((errors.empty() && next < jobs.size()) || !running.empty()) {
    while (errors.empty() && next < jobs.size() && running.size() < kMaxParallelGnuplot) {
      try {
        Job& job = jobs[next++];
        StartJob(job, figures_dir, options);
        running.push_back(&job);
      } catch (const std::exception& e) {
        errors.emplace_back(e.what());
      }
    }
    const bool progressed = ReapJobs(running, errors);
    if (!progressed && !running.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!errors.empty()) {
    std::string message = errors.front();
    if (errors.size() > 1) message += fmt::format(" (and {} more failures)", errors.size() - 1);
    throw std::runtime_error(message);
  }
}

}  // namespace

std::vector<fs::path> WritePaperFigures(const fs::path& out_dir, const std::vector<FigureRun>& runs,
                                        const FigureOptions& options) {
  if (runs.empty()) throw std::runtime_error("figures: no runs to draw");
  if (!(options.fault_end_s >= options.fault_start_s) || !std::isfinite(options.zoom_start_s)) {
    throw std::runtime_error(
        "figures: the fault window must have start <= end and the zoom start be finite");
  }
  const fs::path figures_dir = fs::absolute(out_dir / "figures").lexically_normal();
  fs::create_directories(figures_dir);

  const std::vector<DrawnRun> drawn = SummariseRuns(runs, figures_dir, options.zoom_start_s);
  const std::vector<std::string> controllers = ControllerOrder(runs);
  const Context ctx{drawn, controllers, options, EndOfRuns(drawn)};
  std::vector<Job> jobs = WriteScripts(ctx, PaperFigureSpecs(ctx, figures_dir), figures_dir);
  if (!options.png && !options.svg) return {};
  RenderImages(jobs, figures_dir, options);

  std::vector<fs::path> images;
  for (const Job& job : jobs) {
    for (const auto& image : job.images) images.push_back(image.second);
  }
  return images;
}

bool GnuplotAvailable() {
  try {
    const pid_t pid = SpawnGnuplot({"-e", "set terminal pngcairo; set terminal svg"}, "");
    return Poll(pid, true) == 0;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace suspsim
