/// @file sweep/sweep_figures.cc
/// The figures of a study: data files computed here (box-plot values, histogram bins, the
/// worst runs' thinned time histories) and one gnuplot script per figure, run by gnuplot.

#include "suspsim/sweep/sweep_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "suspsim/report/gnuplot_process.h"
#include "suspsim/sweep/engine.h"
#include "suspsim/sweep/summary.h"

namespace suspsim::sweep {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kTargetPointsPerCurve = 1500;
// Okabe-Ito, then more; one colour per case, in case order.
constexpr std::string_view kColours[] = {"#000000", "#E69F00", "#0072B2", "#009E73",
                                         "#D55E00", "#CC79A7", "#56B4E9", "#882255",
                                         "#999933", "#F0E442", "#44AA99", "#AA4499"};

double Parse(const std::string& field) {
  if (field.empty()) return std::numeric_limits<double>::quiet_NaN();
  char* end = nullptr;
  const double x = std::strtod(field.c_str(), &end);
  return end == field.c_str() + field.size() ? x : std::numeric_limits<double>::quiet_NaN();
}

std::string Quote(const fs::path& p) {
  std::string out = "'";
  for (const char ch : p.string()) out += ch == '\'' ? std::string("''") : std::string(1, ch);
  return out + "'";
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file << text;
  file.close();
  if (!file) throw std::runtime_error(fmt::format("sweep figures: cannot write {}", path.string()));
}

/// A script drawing `body` into NAME.png and NAME.svg (in the script's folder).
std::string Script(const fs::path& dir, std::string_view name, int width, int height,
                   std::string_view body) {
  return fmt::format(
      "# suspsim sweep figure (rerun here with: gnuplot {0}.gp)\n"
      "cd {1}\n"
      "set terminal pngcairo size {2},{3} font \",11\"\n"
      "set output '{0}.png'\n"
      "{4}\n"
      "set terminal svg size {2},{3} dynamic font \",11\"\n"
      "set output '{0}.svg'\n"
      "{4}\n"
      "set output\n",
      name, Quote(dir), width, height, body);
}

struct CaseRows {
  std::string name;  // "afppf/on"
  std::vector<const std::vector<std::string>*> ok_rows;
};

std::vector<CaseRows> OkRowsByCase(const RunsTable& table) {
  const std::size_t controller = table.Column("controller");
  const std::size_t fault = table.Column("fault");
  const std::size_t status = table.Column("status");
  std::vector<CaseRows> cases;
  for (const auto& row : table.rows) {
    const std::string name = row[controller] + "/" + row[fault];
    auto it =
        std::find_if(cases.begin(), cases.end(), [&](const CaseRows& c) { return c.name == name; });
    if (it == cases.end()) {
      cases.push_back({name, {}});
      it = cases.end() - 1;
    }
    if (row[status] == TerminationName(Termination::kReachedEnd)) it->ok_rows.push_back(&row);
  }
  return cases;
}

fs::path Boxplots(const fs::path& dir, const RunsTable& table, const std::vector<CaseRows>& cases,
                  const std::string& window) {
  const std::size_t acc = table.Column("rms_zs_ddot_m_per_s2@" + window);
  const std::size_t pitch = table.Column("rms_pitch_ddot_rad_per_s2@" + window);
  const std::size_t rsd_f = table.Column("peak_abs_rsd_front@" + window);
  const std::size_t rsd_r = table.Column("peak_abs_rsd_rear@" + window);
  const std::size_t rtf_f = table.Column("peak_abs_rtf_front@" + window);
  const std::size_t rtf_r = table.Column("peak_abs_rtf_rear@" + window);
  std::string data =
      "# case\trms_zs_ddot_m_per_s2\trms_pitch_ddot_rad_per_s2\tpeak_abs_rsd\tpeak_abs_rtf_wheel\n";
  for (const CaseRows& c : cases) {
    for (const auto* row : c.ok_rows) {
      const auto& r = *row;
      data += fmt::format("{}\t{}\t{}\t{}\t{}\n", c.name, r[acc], r[pitch],
                          std::max(Parse(r[rsd_f]), Parse(r[rsd_r])),
                          std::max(Parse(r[rtf_f]), Parse(r[rtf_r])));
    }
  }
  WriteText(dir / "boxplots.dat", data);
  struct Panel {
    int column;
    std::string_view label;
    bool log;
    bool limit;
  };
  constexpr Panel kPanels[] = {{2, "RMS heave acceleration (m/s^2)", true, false},
                               {3, "RMS pitch acceleration (rad/s^2)", true, false},
                               {4, "peak |RSD| (limit 1)", false, true},
                               {5, "peak per-wheel RTF (limit 1)", false, true}};
  const auto with_rows = std::count_if(cases.begin(), cases.end(),
                                       [](const CaseRows& c) { return !c.ok_rows.empty(); });
  std::string body = fmt::format(
      "set datafile separator tab\n"
      "set xrange [0.5:{}.5]\n"
      "set style fill solid 0.35 border -1\n"
      "set style boxplot outliers pointtype 7\n"
      "set pointsize 0.4\n"
      "set xtics rotate by -30 left\n"
      "set grid ytics\n"
      "set multiplot layout 2,2 title 'Window {}: distribution over the runs per case (box: "
      "quartiles, whiskers: 1.5 IQR)'\n",
      with_rows, window);
  for (const Panel& p : kPanels) {
    body += fmt::format("set title '{}'\n{}", p.label,
                        p.log ? "set logscale y\n" : "unset logscale y\n");
    body += fmt::format(
        "plot 'boxplots.dat' using (1.0):{}:(0.5):1 with boxplot lc rgb '#0072B2' notitle{}\n",
        p.column, p.limit ? ", 1 with lines lc rgb '#555555' dt 2 notitle" : "");
  }
  body += "unset multiplot\n";
  fs::path script = dir / "boxplots.gp";
  WriteText(script, Script(dir, "boxplots", 1600, 1100, body));
  RunGnuplotScript(script, {}, {dir / "boxplots.png", dir / "boxplots.svg"});
  return script;
}

fs::path Histograms(const fs::path& dir, const RunsTable& table, const std::vector<CaseRows>& cases,
                    const std::string& window) {
  const std::string column = "rms_zs_ddot_m_per_s2@" + window;
  const std::size_t acc = table.Column(column);
  std::string data;
  std::string body =
      "set style fill solid 0.5 border -1\n"
      "set grid ytics\n"
      "set xlabel 'RMS heave acceleration (m/s^2)'\n"
      "set ylabel 'runs'\n";
  const int n = static_cast<int>(cases.size());
  const int cols = std::min(n, 3);
  const int rows = (n + cols - 1) / cols;
  body += fmt::format("set multiplot layout {},{} title 'Distribution of {} over the runs'\n", rows,
                      cols, column);
  int block = 0;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    std::vector<double> values;
    for (const auto* row : cases[c].ok_rows) {
      const double x = Parse((*row)[acc]);
      if (std::isfinite(x)) values.push_back(x);
    }
    if (values.empty()) continue;
    const auto [lo_it, hi_it] = std::minmax_element(values.begin(), values.end());
    double lo = *lo_it, hi = *hi_it;
    if (hi <= lo) {
      lo -= 0.5 * std::max(std::abs(lo), 1e-12);
      hi += 0.5 * std::max(std::abs(hi), 1e-12);
    }
    const int bins = std::clamp(
        static_cast<int>(std::ceil(std::sqrt(static_cast<double>(values.size())))), 5, 40);
    const double width = (hi - lo) / bins;
    std::vector<long> counts(static_cast<std::size_t>(bins), 0);
    for (double x : values) {
      const int b = std::min(bins - 1, static_cast<int>((x - lo) / width));
      ++counts[static_cast<std::size_t>(b)];
    }
    data += fmt::format("# {}\n", cases[c].name);
    for (int b = 0; b < bins; ++b) {
      data += fmt::format("{}\t{}\n", lo + (b + 0.5) * width, counts[static_cast<std::size_t>(b)]);
    }
    data += "\n\n";
    body += fmt::format(
        "set title '{}'\nset boxwidth {} absolute\n"
        "plot 'histograms.dat' index {} using 1:2 with boxes lc rgb '{}' notitle\n",
        cases[c].name, width, block, kColours[c % std::size(kColours)]);
    ++block;
  }
  body += "unset multiplot\n";
  WriteText(dir / "histograms.dat", data);
  fs::path script = dir / "histograms.gp";
  WriteText(script, Script(dir, "histograms", 1600, 360 * rows + 100, body));
  RunGnuplotScript(script, {}, {dir / "histograms.png", dir / "histograms.svg"});
  return script;
}

fs::path WorstRuns(const fs::path& dir, const Study& study, const RunsTable& table,
                   const std::vector<CaseRows>& cases, const std::string& window) {
  const std::size_t acc = table.Column("rms_zs_ddot_m_per_s2@" + window);
  const std::size_t run_col = table.Column("run");
  std::string data;
  std::vector<std::pair<std::string, std::size_t>> curves;  // title, case index
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const std::vector<std::string>* worst = nullptr;
    for (const auto* row : cases[c].ok_rows) {
      if (worst == nullptr || Parse((*row)[acc]) > Parse((*worst)[acc])) worst = row;
    }
    if (worst == nullptr) continue;
    const long run = std::atol((*worst)[run_col].c_str());
    const StudyCase* study_case = nullptr;
    for (const StudyCase& sc : study.cases) {
      if (fmt::format("{}/{}", CaseControllerName(sc), sc.fault ? "on" : "off") == cases[c].name) {
        study_case = &sc;
      }
    }
    if (study_case == nullptr) continue;
    const SimulationResult result = SimulateCase(study, run, *study_case);
    const auto& samples = result.trajectory.samples;
    const std::size_t every = std::max<std::size_t>(1, samples.size() / kTargetPointsPerCurve);
    data +=
        fmt::format("# {} run {}: t_s z_s_m psi_rad z_s_ddot_m_per_s2 Fv_N\n", cases[c].name, run);
    for (std::size_t i = 0; i < samples.size(); i += every) {
      const Sample& s = samples[i];
      data += fmt::format("{}\t{}\t{}\t{}\t{}\n", s.t_s, s.x[kZs], s.x[kPitch], s.zs_ddot_m_per_s2,
                          s.applied.heave_N);
    }
    data += "\n\n";
    curves.emplace_back(fmt::format("{} (run {})", cases[c].name, run), c);
  }
  WriteText(dir / "worst_runs.dat", data);
  struct Row {
    int column;
    std::string_view label;
  };
  constexpr Row kRows[] = {{2, "heave z_s (m)"},
                           {3, "pitch psi (rad)"},
                           {4, "heave acceleration (m/s^2)"},
                           {5, "applied F_v (N)"}};
  std::string body =
      "set grid\nset key outside right top vertical\n"
      "set multiplot layout 4,1 title 'Worst run of each case (largest RMS heave acceleration in "
      "window " +
      window + ")'\n";
  for (const Row& r : kRows) {
    body += fmt::format("set ylabel '{}'\n{}plot ", r.label,
                        r.column == 5 ? "set xlabel 't (s)'\n" : "");
    for (std::size_t k = 0; k < curves.size(); ++k) {
      body += fmt::format(
          "{}'worst_runs.dat' index {} using 1:{} with lines lw 1.5 lc rgb '{}' title '{}'",
          k == 0 ? "" : ", \\\n     ", k, r.column,
          kColours[curves[k].second % std::size(kColours)], curves[k].first);
    }
    body += "\n";
  }
  body += "unset multiplot\n";
  fs::path script = dir / "worst_runs.gp";
  WriteText(script, Script(dir, "worst_runs", 1600, 1400, body));
  RunGnuplotScript(script, {}, {dir / "worst_runs.png", dir / "worst_runs.svg"});
  return script;
}

}  // namespace

std::vector<fs::path> WriteSweepFigures(const fs::path& out_dir, const Study& study,
                                        const RunsTable& table) {
  const fs::path dir = out_dir / "figures";
  fs::create_directories(dir);
  if (study.base.metric_windows.empty()) return {};
  const std::string window = study.base.metric_windows.front().name;
  const std::vector<CaseRows> cases = OkRowsByCase(table);
  bool any_ok = false;
  for (const CaseRows& c : cases) any_ok = any_ok || !c.ok_rows.empty();
  if (!any_ok) return {};
  std::vector<fs::path> images;
  for (const fs::path& script :
       {Boxplots(dir, table, cases, window), Histograms(dir, table, cases, window),
        WorstRuns(dir, study, table, cases, window)}) {
    images.push_back(fs::path(script).replace_extension(".png"));
    images.push_back(fs::path(script).replace_extension(".svg"));
  }
  return images;
}

}  // namespace suspsim::sweep
