// What a whole run costs beyond its integration, as a table: the 15 s paper run (back-ppf, fault
// on) integrated alone (two logged samples), run in this process as `suspsim run` runs it (1 kHz
// log streamed to the metrics, the envelope tracker and, if asked, the trajectory file), and run
// as a process of the CLI; with --long also a 1-hour ISO 8608 class C drive and the shipped
// robustness study. Each pair is timed alternately, the fastest of N rounds kept, so that a
// machine whose speed drifts slows both sides alike.
//   suspsim_stream_ratio [rounds] [--long]      (default 7 rounds)
// Goals (README, "Speed"): whole process <= 1.3x the integration, <= 2.5x with --out; the
// trajectory.csv in <= 40 ms, its HDF5 in <= 10 ms; the drive <= 1.3x 240 times the 15 s drive's
// integration in
// <= 50 MB; the study in <= 40 s on 2 threads.
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/io/run_case.h"
#include "suspsim/io/scenario_io.h"
#include "suspsim/scenario/scenario.h"
#include "suspsim/simulation/simulator.h"

extern char** environ;

namespace {

using namespace suspsim;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Counts the samples, so that the integration cannot be optimised away.
class CountingSink final : public SampleSink {
 public:
  void Begin(const StreamInfo&) override {}
  void Consume(const Sample&) override { ++count; }
  long count{0};
};

/// The integration alone: the plant and controller built outside the clock, two samples logged.
struct Integration {
  explicit Integration(Scenario s) : scenario(std::move(s)) {
    scenario.simulation.log_period_s = scenario.simulation.duration_s;
    controller = MakeController(scenario.controller, scenario.nominal);
    plant = BuildPlant(scenario);
  }
  double Time() const {
    CountingSink sink;
    const auto start = Clock::now();
    Simulate(plant, controller, scenario.simulation, scenario.initial_state, sink);
    const double t = Seconds(start);
    if (sink.count < 2) std::abort();
    return t;
  }
  Scenario scenario;
  AnyController controller;
  Plant plant;
};

double TimeRunCase(const Scenario& s, const CaseOptions& options) {
  const auto start = Clock::now();
  const CaseRun r = RunCase(s, options);
  const double t = Seconds(start);
  if (r.report.windows.empty()) std::abort();
  return t;
}

struct ProcessResult {
  double seconds{};
  long peak_kib{};
};

/// Runs `args` as a child process (stdout and stderr to /dev/null); aborts unless it exits 0.
ProcessResult RunProcess(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  const auto start = Clock::now();
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) std::abort();
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  const double t = Seconds(start);
  posix_spawn_file_actions_destroy(&actions);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    fmt::print(stderr, "{} exited with status {}\n", args[0], status);
    std::abort();
  }
  return {t, usage.ru_maxrss};
}

/// The fastest of `rounds` alternating timings of a and b.
template <class A, class B>
std::pair<double, double> Alternate(int rounds, A&& a, B&& b) {
  double best_a = std::numeric_limits<double>::infinity();
  double best_b = best_a;
  for (int i = 0; i < rounds; ++i) {
    best_a = std::min(best_a, a());
    best_b = std::min(best_b, b());
  }
  return {best_a, best_b};
}

void Row(const std::string& what, double seconds, double reference_s, const std::string& goal,
         bool met) {
  fmt::print("| {} | {:.1f} ms | {:.2f}x | {} | {} |\n", what, 1e3 * seconds, seconds / reference_s,
             goal, met ? "met" : "not met");
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  int rounds = 7;
  bool long_runs = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--long") == 0) {
      long_runs = true;
    } else {
      rounds = std::max(1, std::atoi(argv[i]));
    }
  }
  const std::string cli = SUSPSIM_CLI_PATH;
  const std::filesystem::path source = SUSPSIM_SOURCE_DIR;
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / fmt::format("suspsim_stream_ratio_{}", ::getpid());
  std::filesystem::create_directories(out);

  Scenario paper = BuiltinScenario("paper");
  paper.controller.kind = ControllerKind::kBacksteppingPpf;
  const Integration integration(paper);

  fmt::print("| what | time | / integration | goal | |\n|---|---:|---:|---|---|\n");
  const auto [i1, in_process] = Alternate(
      rounds, [&] { return integration.Time(); }, [&] { return TimeRunCase(paper, {}); });
  Row("integration alone (15 s, back-ppf, fault on)", i1, i1, "", true);
  Row("RunCase in process, no output", in_process, i1, "", true);
  // A run writing `file`, and the file's own cost: the run less the run without output, scaled
  // by the integration of its own pair (the machine's speed drifts).
  const auto file_rows = [&](const std::filesystem::path& file, const CaseOptions& options,
                             double goal_s) {
    const auto [i, with_file] = Alternate(
        rounds, [&] { return integration.Time(); }, [&] { return TimeRunCase(paper, options); });
    const std::string name = file.filename().string();
    Row("RunCase in process, " + name, with_file, i, "", true);
    const double file_s = with_file - in_process * i / i1;
    fmt::print("| the {} itself ({:.1f} MB) | {:.1f} ms | | <= {:.0f} ms | {} |\n", name,
               static_cast<double>(std::filesystem::file_size(file)) * 1e-6, 1e3 * file_s,
               1e3 * goal_s, file_s <= goal_s ? "met" : "not met");
  };
  CaseOptions csv;
  csv.trajectory_csv = out / "trajectory.csv";
  file_rows(csv.trajectory_csv, csv, 0.040);
  CaseOptions hdf5;
  hdf5.trajectory_hdf5 = out / "trajectory.h5";
  TimeRunCase(paper, hdf5);  // loads libhdf5 outside the clock, as a long run would
  file_rows(hdf5.trajectory_hdf5, hdf5, 0.010);

  const std::vector<std::string> run_args = {cli,        "run",     "paper", "--controller",
                                             "back-ppf", "--fault", "on",    "-q"};
  std::vector<std::string> out_args = run_args;
  out_args.insert(out_args.end(), {"--out", (out / "run").string()});
  const auto [i3, process] = Alternate(
      rounds, [&] { return integration.Time(); }, [&] { return RunProcess(run_args).seconds; });
  Row("`suspsim run ... -q` (whole process)", process, i3, "<= 1.3x", process <= 1.3 * i3);
  const auto [i4, process_out] = Alternate(
      rounds, [&] { return integration.Time(); }, [&] { return RunProcess(out_args).seconds; });
  Row("`suspsim run ... --out DIR -q` (whole process)", process_out, i4, "<= 2.5x",
      process_out <= 2.5 * i4);
  const auto [i5, start] = Alternate(
      rounds, [&] { return integration.Time(); },
      [&] {
        return RunProcess({cli, "--version"}).seconds;
      });
  Row("`suspsim --version` (process start alone)", start, i5, "", true);
  const auto [i6, empty] = Alternate(
      rounds, [&] { return integration.Time(); },
      [&] { return RunProcess({"/bin/true"}).seconds; });
  Row("`/bin/true` (the machine's floor for a process)", empty, i6, "", true);

  if (long_runs) {
    const std::string iso = (source / "scenarios/iso8608_c_72kmh.toml").string();
    Scenario drive = LoadScenarioFile(iso);
    drive.controller.kind = ControllerKind::kBacksteppingPpf;
    const Integration drive15(drive);
    long peak_kib = 0;
    const auto [j, hour] = Alternate(
        2, [&] { return drive15.Time(); },
        [&] {
          const ProcessResult r =
              RunProcess({cli, "run", iso, "--controller", "back-ppf", "--duration", "3600", "-q"});
          peak_kib = std::max(peak_kib, r.peak_kib);
          return r.seconds;
        });
    fmt::print(
        "| 1-hour drive: peak resident memory (as the parent's wait4 sees it) | {:.1f} MB | "
        "| <= 50 MB | {} |\n",
        static_cast<double>(peak_kib) / 1024.0, peak_kib <= 50 * 1024 ? "met" : "not met");
    fmt::print("| ISO 8608 C, 72 km/h, back-ppf, 15 s: integration alone | {:.1f} ms | | | |\n",
               1e3 * j);
    Row("1-hour drive, metrics only (whole process) / (240 x the 15 s)", hour, 240.0 * j, "<= 1.3x",
        hour <= 1.3 * 240.0 * j);

    const auto study_start = Clock::now();
    RunProcess({cli, "sweep", (source / "studies/paper-robustness.toml").string(), "--threads", "2",
                "--no-figures", "-q", "--out", (out / "study").string()});
    const double study_s = Seconds(study_start);
    fmt::print(
        "| studies/paper-robustness.toml (1000 draws x 6 cases, 2 threads) | {:.1f} s | | "
        "<= 40 s | {} |\n",
        study_s, study_s <= 40.0 ? "met" : "not met");
  }
  std::filesystem::remove_all(out);
  return 0;
}
