// Figures 3-11 of the paper, for the HTML report.

#include "suspsim/report/html_time_series.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

#include "suspsim/io/output.h"
#include "suspsim/report/controller_style.h"

namespace suspsim {
namespace {

enum class Guide { kNone, kHeaveEnvelope, kPitchEnvelope, kUnitLimit };

struct Quantity {
  std::string_view figure;  // id stem
  std::string_view title;
  std::string_view column;  // a TrajectoryColumns() name, or a controller signal
  std::string_view y_label;
  Guide guide;
};

// clang-format off
constexpr Quantity kQuantities[] = {
    {"fig03", "Figure 3. Sprung mass vertical displacement", "z_s_m", "z_s (m)", Guide::kHeaveEnvelope},
    {"fig04", "Figure 4. Sprung mass angular displacement", "psi_rad", "ψ (rad)", Guide::kPitchEnvelope},
    {"fig05", "Figure 5. Sprung mass vertical acceleration", "z_s_ddot_m_per_s2", "d²z_s/dt² (m/s²)", Guide::kNone},
    {"fig06", "Figure 6. Sprung mass angular acceleration", "psi_ddot_rad_per_s2", "d²ψ/dt² (rad/s²)", Guide::kNone},
    {"fig07f", "Figure 7. Relative suspension deflection, front", "rsd_f", "RSD_f (–)", Guide::kUnitLimit},
    {"fig07r", "Figure 7. Relative suspension deflection, rear", "rsd_r", "RSD_r (–)", Guide::kUnitLimit},
    {"fig08", "Figure 8. Relative tire force, eq. (13)", "rtf", "RTF (–)", Guide::kUnitLimit},
    {"fig08f", "Figure 8. Relative tire force, front wheel", "rtf_f", "RTF_f (–)", Guide::kUnitLimit},
    {"fig08r", "Figure 8. Relative tire force, rear wheel", "rtf_r", "RTF_r (–)", Guide::kUnitLimit},
    {"fig09", "Figure 9. Control signal F_v (applied)", "Fv_N", "F_v (N)", Guide::kNone},
    {"fig10", "Figure 10. Control signal F_ψ (applied)", "Fpsi_Nm", "F_ψ (N m)", Guide::kNone},
};
constexpr Quantity kWeightNorms[] = {
    {"fig11v", "Figure 11. Norm of the fuzzy weights θ_v", "theta_v_norm", "‖θ_v‖ (–)", Guide::kNone},
    {"fig11psi", "Figure 11. Norm of the fuzzy weights θ_ψ", "theta_psi_norm", "‖θ_ψ‖ (–)", Guide::kNone},
};
// clang-format on

constexpr std::string_view kGuideColour = "#555555";
constexpr std::string_view kExitColour = "#B3261E";

// The values of one column of a run: a trajectory column or a controller signal; none when the
// run has neither.
std::optional<std::vector<double>> ColumnOf(const HtmlRun& run, std::string_view column) {
  const Trajectory& trajectory = *run.trajectory;
  static const std::vector<std::string> columns = TrajectoryColumns();
  const auto it = std::find(columns.begin(), columns.end(), column);
  std::vector<double> values;
  values.reserve(trajectory.samples.size());
  if (it != columns.end()) {
    const auto index = static_cast<std::size_t>(it - columns.begin());
    for (const Sample& s : trajectory.samples) {
      values.push_back(TrajectoryRow(s, run.heave_envelope, run.pitch_envelope)[index]);
    }
    return values;
  }
  const auto& names = trajectory.signal_names;
  const auto sig = std::find(names.begin(), names.end(), column);
  if (sig == names.end()) return std::nullopt;
  const auto index = static_cast<std::size_t>(sig - names.begin());
  for (const Sample& s : trajectory.samples) values.push_back(s.signals[index]);
  return values;
}

std::vector<double> TimesOf(const HtmlRun& run) {
  std::vector<double> t;
  t.reserve(run.trajectory->samples.size());
  for (const Sample& s : run.trajectory->samples) t.push_back(s.t_s);
  return t;
}

HtmlLine ControllerLine(const std::vector<std::string>& controllers, std::size_t index,
                        std::string label, std::vector<double> t, std::vector<double> value) {
  const ControllerLineStyle style = StyleOfController(controllers, index);
  HtmlLine line;
  line.label = std::move(label);
  line.colour = std::string(style.colour);
  line.dash = DashPattern(style.dash, 2.0);
  line.width = style.width;
  line.t_s = std::move(t);
  line.value = std::move(value);
  return line;
}

HtmlLine GuideLine(std::string label, std::vector<double> t, std::vector<double> value) {
  HtmlLine line;
  line.label = std::move(label);
  line.colour = std::string(kGuideColour);
  line.dash = {9.0, 5.0};
  line.width = 1.2;
  line.kind = HtmlLine::Kind::kBound;
  line.t_s = std::move(t);
  line.value = std::move(value);
  return line;
}

// The bounds of the envelope (or the limits at +-1) over the longest run's time.
void AddGuides(HtmlFigure& figure, const Quantity& q, const HtmlRun& longest) {
  if (q.guide == Guide::kNone) return;
  const std::vector<double> t = TimesOf(longest);
  std::vector<double> upper, lower;
  for (const double ti : t) {
    if (q.guide == Guide::kUnitLimit) {
      upper.push_back(1.0);
      lower.push_back(-1.0);
      continue;
    }
    const PerformanceEnvelope& e =
        q.guide == Guide::kHeaveEnvelope ? longest.heave_envelope : longest.pitch_envelope;
    const double delta = Evaluate(e.delta, ti).delta;
    upper.push_back(e.beta_upper * delta);
    lower.push_back(-e.beta_lower * delta);
  }
  const bool envelope = q.guide != Guide::kUnitLimit;
  figure.lines.push_back(GuideLine(envelope ? "bound +β_u δ(t)" : "limit +1", t, upper));
  // |RTF| and |RSD| limits: the lower one only where the quantity is signed
  if (envelope || q.column.substr(0, 3) == "rsd") {
    figure.lines.push_back(GuideLine(envelope ? "bound −β_l δ(t)" : "limit −1", t, lower));
  }
}

// The run's samples inside its exit episodes of `channel`, as markers.
std::optional<HtmlLine> ExitMarkers(const HtmlRun& run, std::string_view channel,
                                    const std::vector<double>& t,
                                    const std::vector<double>& value) {
  std::vector<double> mt, mv;
  for (const EnvelopeEpisode& e : run.exits) {
    if (e.channel != channel) continue;
    const auto first = std::lower_bound(t.begin(), t.end(), e.start_s);
    const auto last = std::upper_bound(first, t.end(), e.end_s);
    for (auto it = first; it != last; ++it) {
      mt.push_back(*it);
      mv.push_back(value[static_cast<std::size_t>(it - t.begin())]);
    }
  }
  if (mt.empty()) return std::nullopt;
  HtmlLine line;
  line.label = fmt::format("exits: {}", run.controller);
  line.colour = std::string(kExitColour);
  line.kind = HtmlLine::Kind::kPoints;
  line.t_s = std::move(mt);
  line.value = std::move(mv);
  return line;
}

std::string FaultCaseId(bool fault) { return fault ? "fault-on" : "fault-off"; }

const HtmlRun* Longest(const std::vector<const HtmlRun*>& runs) {
  const HtmlRun* best = nullptr;
  for (const HtmlRun* r : runs) {
    if (best == nullptr || r->trajectory->samples.size() > best->trajectory->samples.size())
      best = r;
  }
  return best;
}

HtmlFigureGroup FaultCaseGroup(const std::vector<const HtmlRun*>& runs,
                               const std::vector<std::string>& controllers, bool fault,
                               const HtmlTimeSeriesOptions& options) {
  HtmlFigureGroup group;
  group.id = options.id_prefix + "time-" + FaultCaseId(fault);
  group.title = fault ? "Time responses with the actuator fault (panels b)"
                      : "Time responses without the fault (panels a)";
  group.note =
      "Drag to zoom into a time span, shift+drag or shift+wheel to pan, wheel to zoom, "
      "double-click to see the whole run; click a legend entry to hide or show its line. The "
      "figures of this group zoom together." +
      std::string(fault ? " The fault window is shaded." : "");
  const HtmlRun* longest = Longest(runs);
  for (const Quantity& q : kQuantities) {
    HtmlFigure figure;
    figure.id = options.id_prefix + std::string(q.figure) + "-" + FaultCaseId(fault);
    figure.title = fmt::format("{} ({})", q.title, fault ? "b, fault" : "a, no fault");
    figure.y_label = std::string(q.y_label);
    if (fault) figure.shaded_s = options.fault_windows_s;
    std::vector<HtmlLine> exits;
    for (const HtmlRun* run : runs) {
      std::optional<std::vector<double>> value = ColumnOf(*run, q.column);
      if (!value) continue;
      std::vector<double> t = TimesOf(*run);
      const std::string_view channel = q.guide == Guide::kHeaveEnvelope   ? "heave"
                                       : q.guide == Guide::kPitchEnvelope ? "pitch"
                                                                          : "";
      if (!channel.empty()) {
        if (auto m = ExitMarkers(*run, channel, t, *value)) exits.push_back(std::move(*m));
      }
      const auto index = static_cast<std::size_t>(
          std::find(controllers.begin(), controllers.end(), run->controller) - controllers.begin());
      figure.lines.push_back(
          ControllerLine(controllers, index, run->controller, std::move(t), std::move(*value)));
    }
    AddGuides(figure, q, *longest);
    for (HtmlLine& m : exits) figure.lines.push_back(std::move(m));
    if (q.guide == Guide::kHeaveEnvelope || q.guide == Guide::kPitchEnvelope) {
      figure.note = exits.empty() ? "No run leaves the envelope."
                                  : "Red circles: samples outside the envelope.";
    }
    group.figures.push_back(std::move(figure));
  }
  return group;
}

// Figure 11: both fault cases in each figure; the fault run dashed.
std::optional<HtmlFigureGroup> WeightNormGroup(const std::vector<HtmlRun>& runs,
                                               const std::vector<std::string>& controllers,
                                               const HtmlTimeSeriesOptions& options) {
  HtmlFigureGroup group;
  group.id = options.id_prefix + "time-weights";
  group.title = "Adaptive laws: norms of the fuzzy weight vectors (figure 11)";
  group.note = "Solid: without the fault; dashed: with the fault (its window shaded).";
  for (const Quantity& q : kWeightNorms) {
    HtmlFigure figure;
    figure.id = options.id_prefix + std::string(q.figure);
    figure.title = std::string(q.title);
    figure.y_label = std::string(q.y_label);
    figure.shaded_s = options.fault_windows_s;
    for (bool fault : {false, true}) {
      for (const HtmlRun& run : runs) {
        if (run.fault != fault) continue;
        std::optional<std::vector<double>> value = ColumnOf(run, q.column);
        if (!value) continue;
        const auto index = static_cast<std::size_t>(
            std::find(controllers.begin(), controllers.end(), run.controller) -
            controllers.begin());
        HtmlLine line =
            ControllerLine(controllers, index,
                           fmt::format("{} ({})", run.controller, fault ? "fault" : "no fault"),
                           TimesOf(run), std::move(*value));
        line.dash = fault ? std::vector<double>{7.0, 4.0} : std::vector<double>{};
        figure.lines.push_back(std::move(line));
      }
    }
    if (!figure.lines.empty()) group.figures.push_back(std::move(figure));
  }
  if (group.figures.empty()) return std::nullopt;
  return group;
}

}  // namespace

std::vector<HtmlFigureGroup> PaperTimeSeries(const std::vector<HtmlRun>& runs,
                                             const HtmlTimeSeriesOptions& options) {
  std::vector<std::string> names;
  for (const HtmlRun& r : runs) {
    if (r.trajectory == nullptr) {
      throw std::invalid_argument(
          fmt::format("html report: the run of {} has no trajectory", r.controller));
    }
    names.push_back(r.controller);
  }
  const std::vector<std::string> controllers = DrawingOrder(names);  // the gnuplot figures' order
  std::vector<HtmlFigureGroup> groups;
  for (bool fault : {false, true}) {
    std::vector<const HtmlRun*> of_case;
    for (const HtmlRun& r : runs) {
      if (r.fault == fault && !r.trajectory->samples.empty()) of_case.push_back(&r);
    }
    if (!of_case.empty()) groups.push_back(FaultCaseGroup(of_case, controllers, fault, options));
  }
  if (auto weights = WeightNormGroup(runs, controllers, options)) {
    groups.push_back(std::move(*weights));
  }
  return groups;
}

}  // namespace suspsim
