// Speed goal of the HTML report (docs/report.md): report.html of `suspsim paper` (twelve 15 s
// runs, figures 3-11 decimated to 1600 columns, every table) built and rendered in < 2 s beyond
// the runs. The runs are made once, outside the timing; what is timed is PaperHtmlReport (the
// columns and figures from the trajectories) plus RenderHtmlReport (decimation, JSON, the page).
#include <benchmark/benchmark.h>

#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/report/html_reports.h"
#include "suspsim/report/paper.h"

namespace {

using namespace suspsim;

void BM_PaperHtmlReport(benchmark::State& state) {
  if (!HtmlReportAvailable()) {
    state.SkipWithError(HtmlUnavailableMessage());
    return;
  }
  const Scenario scenario = BuiltinScenario("paper");
  const std::vector<PaperCase> cases = RunPaperCases(scenario);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string page = RenderHtmlReport(PaperHtmlReport(cases, scenario));
    bytes = page.size();
    benchmark::DoNotOptimize(page.data());
  }
  state.counters["MB"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_PaperHtmlReport)->Unit(benchmark::kMillisecond);

}  // namespace
