/// @file league.cc
/// The league of `suspsim compare` (sweep/league.h): the runs in a oneTBB arena, one task per
/// scenario and controller, then ranks and the three tables.
#include "suspsim/sweep/league.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

#include <fmt/format.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>
#include <nlohmann/json.hpp>

#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/io/run_case.h"
#include "suspsim/io/scenario_io.h"

namespace suspsim::sweep {
namespace {

constexpr std::array<LeagueMetric, 7> kMetrics{{
    {"rms_zs_ddot_m_per_s2", "RMS heave acc, m/s^2"},
    {"wk_rms_zs_ddot_m_per_s2", "W_k RMS heave acc, m/s^2"},
    {"rms_pitch_ddot_rad_per_s2", "RMS pitch acc, rad/s^2"},
    {"peak_abs_rsd", "peak abs RSD"},
    {"peak_abs_rtf_wheel", "peak abs RTF (wheel)"},
    {"rms_force_N", "RMS force (larger axle), N"},
    {"envelope_exits", "envelope exits"},
}};

/// The ISO 8608 road of `base` with another class and speed, long enough for the run.
LeagueScenario IsoVariant(const Scenario& base, char road_class, int speed_km_per_h) {
  Scenario s = base;
  auto& road = std::get<Iso8608Spec>(s.road);
  road.road_class = road_class;
  road.speed_m_per_s = speed_km_per_h / 3.6;
  road.length_m = std::max(road.length_m,
                           road.speed_m_per_s * s.simulation.duration_s + road.wheelbase_m + 10.0);
  s.name =
      fmt::format("iso8608_{}_{}kmh", static_cast<char>(road_class + ('a' - 'A')), speed_km_per_h);
  s.description = fmt::format("ISO 8608 class {} road at {} km/h", road_class, speed_km_per_h);
  return {s.name, s};
}

/// The values of one run over its window, in kMetrics order, and the episodes of the envelope
/// that overlap the window.
std::vector<double> Score(const RunReport& report) {
  const WindowMetrics& m = report.windows.back();
  int exits = 0;
  for (const EnvelopeEpisode& e : report.envelope_exits) {
    if (e.end_s >= m.window.start_s && e.start_s <= m.window.end_s) ++exits;
  }
  return {m.rms_zs_ddot_m_per_s2,
          m.wk_rms_zs_ddot_m_per_s2,
          m.rms_pitch_ddot_rad_per_s2,
          std::max(m.peak_abs_rsd_front, m.peak_abs_rsd_rear),
          std::max(m.peak_abs_rtf_front, m.peak_abs_rtf_rear),
          std::max(m.rms_front_force_N, m.rms_rear_force_N),
          static_cast<double>(exits)};
}

/// Competition ranks (1, 2, 2, 4) of the controllers of one scenario on metric k: lower is
/// better, a failed run is last (and equal to any other failed one).
void Rank(std::vector<LeagueEntry*>& row, std::size_t k) {
  const auto key = [k](const LeagueEntry* e) {
    const bool failed = !e->cause.empty() || !std::isfinite(e->values[k]);
    return std::pair<bool, double>(failed, failed ? 0.0 : e->values[k]);
  };
  for (LeagueEntry* e : row) {
    int better = 0;
    for (const LeagueEntry* other : row) {
      if (key(other) < key(e)) ++better;
    }
    e->ranks[k] = better + 1;
  }
}

std::string Number(double v) { return std::isfinite(v) ? fmt::format("{}", v) : "nan"; }

}  // namespace

std::span<const LeagueMetric> LeagueMetrics() noexcept { return kMetrics; }

std::vector<LeagueScenario> ShippedLeagueScenarios(const std::filesystem::path& scenarios_dir) {
  std::vector<LeagueScenario> out;
  out.push_back({"paper", BuiltinScenario("paper")});
  const auto load = [&](const char* file) {
    Scenario s = LoadScenarioFile(scenarios_dir / file);
    return LeagueScenario{s.name, s};
  };
  out.push_back(load("bump.toml"));
  const Scenario iso = LoadScenarioFile(scenarios_dir / "iso8608_c_72kmh.toml");
  for (char road_class : {'B', 'C', 'D'}) {
    for (int speed : {50, 72, 100}) out.push_back(IsoVariant(iso, road_class, speed));
  }
  out.push_back(load("physical_fault.toml"));
  for (const char* file : {"deployment/paper.toml", "deployment/bump.toml",
                           "deployment/iso8608_c_72kmh_front_fault.toml"}) {
    LeagueScenario d = load(file);
    d.name = "deployment/" + d.name;
    out.push_back(d);
  }
  return out;
}

LeagueResult RunLeague(const std::vector<LeagueScenario>& scenarios,
                       const std::vector<ControllerKind>& controllers, int threads,
                       const LeagueProgress& progress) {
  if (scenarios.empty() || controllers.empty()) {
    throw std::invalid_argument("compare: no scenario or no controller");
  }
  LeagueResult league;
  for (const LeagueScenario& s : scenarios) {
    if (s.scenario.metric_windows.empty()) {
      throw std::invalid_argument(
          fmt::format("compare: scenario '{}' has no metric window to score", s.name));
    }
    league.scenarios.push_back(s.name);
  }
  for (ControllerKind kind : controllers) league.controllers.emplace_back(ControllerName(kind));
  // every pair's scenario validated and its controller built before any run: a bad plugin
  // path is an error of the input, not a failed run
  std::vector<Scenario> runs;
  for (const LeagueScenario& s : scenarios) {
    for (ControllerKind kind : controllers) {
      Scenario run = s.scenario;
      run.controller.kind = kind;
      Validate(run);
      static_cast<void>(MakeController(run.controller, run.nominal));
      runs.push_back(std::move(run));
    }
  }
  league.entries.resize(runs.size());
  const auto start = std::chrono::steady_clock::now();
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  const int total = static_cast<int>(runs.size());
  tbb::task_arena arena(threads > 0 ? threads : tbb::info::default_concurrency());
  arena.execute([&] {
    tbb::parallel_for(0, total, [&](int i) {
      const std::size_t index = static_cast<std::size_t>(i);
      const CaseRun run = RunCase(runs[index]);
      LeagueEntry& e = league.entries[index];
      e.scenario = league.scenarios[index / controllers.size()];
      e.controller = league.controllers[index % controllers.size()];
      e.window = run.report.windows.back().window.name;
      e.status = std::string(TerminationName(run.status.reason));
      if (!run.status.ok()) e.cause = run.status.message;
      e.values = Score(run.report);
      e.ranks.assign(kMetrics.size(), 0);
      e.wall_time_s = run.report.wall_time_s;
      const int n = ++done;
      if (progress) {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        progress(n, total);
      }
    });
  });
  league.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::size_t nc = controllers.size();
  league.mean_ranks.assign(nc, std::vector<double>(kMetrics.size(), 0.0));
  league.overall_mean_rank.assign(nc, 0.0);
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    std::vector<LeagueEntry*> row;
    for (std::size_t c = 0; c < nc; ++c) row.push_back(&league.entries[s * nc + c]);
    for (std::size_t k = 0; k < kMetrics.size(); ++k) Rank(row, k);
    for (std::size_t c = 0; c < nc; ++c) {
      for (std::size_t k = 0; k < kMetrics.size(); ++k) {
        league.mean_ranks[c][k] += row[c]->ranks[k] / static_cast<double>(scenarios.size());
      }
    }
  }
  for (std::size_t c = 0; c < nc; ++c) {
    for (double r : league.mean_ranks[c]) {
      league.overall_mean_rank[c] += r / static_cast<double>(kMetrics.size());
    }
  }
  return league;
}

std::string LeagueCsv(const LeagueResult& league) {
  std::string out = "scenario,window,controller,status";
  for (const LeagueMetric& m : kMetrics) out += fmt::format(",{}", m.key);
  for (const LeagueMetric& m : kMetrics) out += fmt::format(",rank_{}", m.key);
  out += ",wall_time_s\n";
  for (const LeagueEntry& e : league.entries) {
    out += fmt::format("{},{},{},{}", e.scenario, e.window, e.controller, e.status);
    for (double v : e.values) {
      out += ',';
      out += Number(v);
    }
    for (int r : e.ranks) out += fmt::format(",{}", r);
    out += fmt::format(",{}\n", e.wall_time_s);
  }
  return out;
}

std::string LeagueMarkdown(const LeagueResult& league) {
  const std::size_t nc = league.controllers.size();
  std::string out = fmt::format(
      "# League table\n\n{} controllers x {} scenarios, each over the scenario's last metric "
      "window, faults as the scenario says. Lower is better on every metric; rank 1 is the "
      "best on a scenario, a run that stopped early ranks last.\n\n## Mean rank over the "
      "scenarios\n\n| controller | overall |",
      nc, league.scenarios.size());
  for (const LeagueMetric& m : kMetrics) out += fmt::format(" {} |", m.title);
  out += "\n|---|---|";
  for (std::size_t k = 0; k < kMetrics.size(); ++k) out += "---|";
  out += "\n";
  std::vector<std::size_t> order(nc);
  for (std::size_t c = 0; c < nc; ++c) order[c] = c;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return league.overall_mean_rank[a] < league.overall_mean_rank[b];
  });
  for (std::size_t c : order) {
    out += fmt::format("| {} | {:.2f} |", league.controllers[c], league.overall_mean_rank[c]);
    for (double r : league.mean_ranks[c]) out += fmt::format(" {:.2f} |", r);
    out += "\n";
  }
  for (std::size_t s = 0; s < league.scenarios.size(); ++s) {
    const LeagueEntry& first = league.entries[s * nc];
    out += fmt::format("\n## {} (window {})\n\n| controller | status |", league.scenarios[s],
                       first.window);
    for (const LeagueMetric& m : kMetrics) out += fmt::format(" {} |", m.title);
    out += "\n|---|---|";
    for (std::size_t k = 0; k < kMetrics.size(); ++k) out += "---:|";
    out += "\n";
    for (std::size_t c = 0; c < nc; ++c) {
      const LeagueEntry& e = league.entries[s * nc + c];
      out += fmt::format("| {} | {} |", e.controller, e.status);
      for (std::size_t k = 0; k < kMetrics.size(); ++k) {
        out += fmt::format(" {:.4g} ({}) |", e.values[k], e.ranks[k]);
      }
      out += "\n";
    }
  }
  out += fmt::format("\n{} runs in {:.1f} s.\n", league.entries.size(), league.wall_time_s);
  return out;
}

std::string LeagueJson(const LeagueResult& league) {
  nlohmann::ordered_json j;
  j["scenarios"] = league.scenarios;
  j["controllers"] = league.controllers;
  std::vector<std::string> keys(kMetrics.size());
  for (std::size_t k = 0; k < kMetrics.size(); ++k) keys[k] = kMetrics[k].key;
  j["metrics"] = keys;
  nlohmann::ordered_json ranks = nlohmann::ordered_json::object();
  for (std::size_t c = 0; c < league.controllers.size(); ++c) {
    nlohmann::ordered_json r;
    r["overall"] = league.overall_mean_rank[c];
    for (std::size_t k = 0; k < kMetrics.size(); ++k) r[keys[k]] = league.mean_ranks[c][k];
    ranks[league.controllers[c]] = r;
  }
  j["mean_ranks"] = ranks;
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  for (const LeagueEntry& e : league.entries) {
    nlohmann::ordered_json r;
    r["scenario"] = e.scenario;
    r["window"] = e.window;
    r["controller"] = e.controller;
    r["status"] = e.status;
    if (!e.cause.empty()) r["cause"] = e.cause;
    for (std::size_t k = 0; k < kMetrics.size(); ++k) {
      r[keys[k]] = std::isfinite(e.values[k]) ? nlohmann::ordered_json(e.values[k])
                                              : nlohmann::ordered_json(nullptr);
      r[fmt::format("rank_{}", keys[k])] = e.ranks[k];
    }
    runs.push_back(r);
  }
  j["runs"] = runs;
  return j.dump(2) + "\n";
}

std::string LeagueRankMatrixCsv(const LeagueResult& league, std::size_t metric) {
  std::string out = "controller";
  for (const std::string& s : league.scenarios) out += fmt::format(",{}", s);
  out += "\n";
  const std::size_t nc = league.controllers.size();
  for (std::size_t c = 0; c < nc; ++c) {
    out += league.controllers[c];
    for (std::size_t s = 0; s < league.scenarios.size(); ++s) {
      out += fmt::format(",{}", league.entries[s * nc + c].ranks.at(metric));
    }
    out += "\n";
  }
  return out;
}

std::string LeagueMeanRanksCsv(const LeagueResult& league) {
  std::string out = "controller,overall";
  for (const LeagueMetric& m : kMetrics) out += fmt::format(",{}", m.key);
  out += "\n";
  for (std::size_t c = 0; c < league.controllers.size(); ++c) {
    out += fmt::format("{},{}", league.controllers[c], league.overall_mean_rank[c]);
    for (double r : league.mean_ranks[c]) out += fmt::format(",{}", r);
    out += "\n";
  }
  return out;
}

std::string LeagueGnuplotScript(const LeagueResult& league) {
  const std::size_t nc = league.controllers.size();
  const std::size_t ns = league.scenarios.size();
  return fmt::format(
      R"(# Written by suspsim compare. Run it in this folder: gnuplot league.gp
set datafile separator ','
set terminal pngcairo size 1600,{0} font ',10' noenhanced
set output 'league.png'
set multiplot layout 1,2 title 'League: {1} controllers x {2} scenarios (rank 1 = best)'
set title 'rank on W_k-weighted RMS heave acceleration'
set xtics rotate by 40 right
set cbrange [0.5:{1}.5]
set palette defined (0 '#1a9850', 0.5 '#ffffbf', 1 '#d73027')
set yrange [] reverse
plot 'league_ranks.csv' matrix rowheaders columnheaders using 1:2:3 with image notitle,      '' matrix rowheaders columnheaders using 1:2:(sprintf('%d', $3)) with labels notitle
unset xtics
set xtics nomirror
set title 'mean rank over the scenarios'
set datafile columnheaders
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.8 border -1
set yrange [0:{1}] noreverse
set xtics rotate by 40 right
set key top left
plot 'league_mean_ranks.csv' using 2:xtic(1) title 'overall', '' using 3 title 'RMS heave',      '' using 4 title 'W_k heave', '' using 7 title 'peak RTF', '' using 8 title 'force'
unset multiplot
)",
      std::max<std::size_t>(620, 60 + 40 * nc), nc, ns);
}

}  // namespace suspsim::sweep
